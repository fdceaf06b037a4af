//! Statics against the paper's barge (statics.md §5.1, §7) and exact oracles.

use super::grounding::{equilibrium, Grounding, Observation, Scenario};
use super::loads::still_water_loads;
use super::salvage::*;
use crate::environment::Environment;
use crate::hull::Hull;
use crate::loading::Loading;
use crate::testutil::Rng;
use crate::units::{ft_to_m, long_tons_to_n, m_to_ft, n_to_long_tons, nm_to_long_ton_ft};

fn barge() -> (Hull, Loading, Environment) {
    let env = Environment::default();
    let hull = Hull::box_barge(ft_to_m(177.15), ft_to_m(59.06), ft_to_m(13.153), 41).unwrap();
    let t = ft_to_m(8.98);
    let loading = Loading::displacement_at(
        &hull,
        &env,
        t,
        t,
        true,
        ft_to_m(6.58),
        [0.35 * 18.0, 0.25 * 54.0, 0.25 * 54.0],
    )
    .unwrap();
    (hull, loading, env)
}

/// The barge on one pinnacle at `x` (83.5 ft forward of midships in the tests), 10 ft of
/// contact, with 8.98 − 2.5 ft of water over it: the keel there 2.5 ft above its
/// free-floating height.
fn pinnacle_at_83_5_ft(x: f64) -> Grounding {
    Grounding {
        scenario: Scenario::Pinnacle {
            x,
            length: ft_to_m(10.0),
        },
        observation: Observation::Depths {
            first: ft_to_m(8.98 - 2.5),
            second: 0.0,
        },
        contact_breadth: 0.0,
    }
}

fn bow_shelf(obs: Observation) -> Grounding {
    Grounding {
        scenario: Scenario::Shelf {
            x_start: ft_to_m(88.575 - 10.0),
            x_end: ft_to_m(88.575),
        },
        observation: obs,
        contact_breadth: 0.0,
    }
}

#[test]
fn barge_table2_reactions_from_drafts() {
    // statics.md §5.1: drafts (T_f / T_a) → R within 3 % of 32 / 162 / 247 LT (3 %: the
    // paper's drafts are printed to 0.01 ft and row 1 fits ~40 LT better, see §5.1).
    let (hull, loading, env) = barge();
    for ((tf, ta), want) in [
        ((8.45, 9.29), 32.0),
        ((6.80, 10.06), 162.0),
        ((5.70, 10.60), 247.0),
    ] {
        let g = bow_shelf(Observation::Drafts {
            aft: ft_to_m(ta),
            fwd: ft_to_m(tf),
        });
        match equilibrium(&hull, &loading, &env, &g) {
            Ok(eq) => {
                let r = n_to_long_tons(eq.reaction);
                if want > 100.0 {
                    assert!((r / want - 1.0).abs() <= 0.03, "{tf}/{ta}: R = {r} LT");
                } else {
                    assert!((r / want - 1.0).abs() <= 0.3, "{tf}/{ta}: R = {r} LT");
                }
                // Moment balance: R x_R = W x_G − Δ x_B.
                let b = eq.hydro.displacement * env.gravity_m_s2;
                assert!(
                    (eq.reaction * eq.reaction_x - (eq.weight * eq.lcg - b * eq.hydro.lcb)).abs()
                        < 1e-6 * eq.weight
                );
                assert!((eq.distribution.total() - eq.reaction).abs() < 1e-6 * eq.weight);
                // Still-water loads close at both ends.
                let sl = still_water_loads(&hull, &loading, &env, &eq).unwrap();
                assert!(sl.closure_shear.abs() < 1e-9 && sl.closure_moment.abs() < 1e-9);
            }
            Err(crate::Error::ReactionOutsideContact { x, .. }) => {
                // Row 1's drafts put the centre of a 32 LT reaction off the 10 ft shelf (the
                // printed drafts are not precise enough for it): that is the paper's rule.
                assert!(want < 100.0, "{tf}/{ta}: centre {} ft outside", m_to_ft(x));
            }
            Err(e) => panic!("{e:?}"),
        }
    }
}

#[test]
fn depths_and_drafts_agree() {
    // R from drafts equals R from the water depths that those drafts imply (shelf ends; two
    // pinnacles), for random grounded waterlines.
    let (hull, loading, env) = barge();
    let mut rng = Rng::new(21);
    let t0 = ft_to_m(8.98);
    for _ in 0..50 {
        let (ta, tf) = (t0 + rng.range(0.0, 0.6), t0 - rng.range(0.3, 1.0));
        let (xa, xb) = (ft_to_m(rng.range(20.0, 70.0)), ft_to_m(88.575));
        for scenario in [
            Scenario::Shelf {
                x_start: xa,
                x_end: xb,
            },
            Scenario::TwoPinnacles { x1: xa, x2: xb },
        ] {
            let g = Grounding {
                scenario,
                observation: Observation::Drafts { aft: ta, fwd: tf },
                contact_breadth: 0.0,
            };
            let Ok(a) = equilibrium(&hull, &loading, &env, &g) else {
                continue;
            };
            let depths = Observation::Depths {
                first: hull.waterline_at(xa, ta, tf),
                second: hull.waterline_at(xb, ta, tf),
            };
            let b = equilibrium(
                &hull,
                &loading,
                &env,
                &Grounding {
                    observation: depths,
                    ..g
                },
            )
            .unwrap();
            assert!(
                (a.reaction - b.reaction).abs() < 1e-9 * a.weight
                    && (a.reaction_x - b.reaction_x).abs() < 1e-9
            );
        }
    }
    // One pinnacle: the depth solve puts the reaction at the pinnacle; the drafts it finds
    // give back the same reaction centred there.
    let g = Grounding {
        scenario: Scenario::Pinnacle {
            x: ft_to_m(83.5),
            length: ft_to_m(2.0),
        },
        observation: Observation::Depths {
            first: ft_to_m(8.98 - 2.0),
            second: 0.0,
        },
        contact_breadth: ft_to_m(59.06),
    };
    let p = equilibrium(&hull, &loading, &env, &g).unwrap();
    assert!(p.iterations > 0 && p.residual <= 1e-12);
    let d = Observation::Drafts {
        aft: p.hydro.draft_aft,
        fwd: p.hydro.draft_fwd,
    };
    let q = equilibrium(
        &hull,
        &loading,
        &env,
        &Grounding {
            observation: d,
            ..g
        },
    )
    .unwrap();
    assert!((q.reaction - p.reaction).abs() < 1e-9 * p.weight);
    assert!((q.reaction_x - ft_to_m(83.5)).abs() < 1e-6);
}

#[test]
fn tide_stiffness_and_the_cumulative_table2_reading() {
    // statics.md §2.3, §5.1: single contact at 83.5 ft: k = ρg/(1/A_w + d²/I_L) = 81.5 LT/ft
    // with BM_L (80.9 with the Navy MT1 at KG = 8 ft); falls of 2.0 and 3.0 ft (the cumulative
    // reading of Table 2) give 162 and 243–247 LT (3 %).
    let (hull, loading, env) = barge();
    let x = ft_to_m(83.5);
    let r_at = |fall_ft: f64| {
        let g = Grounding {
            scenario: Scenario::Pinnacle {
                x,
                length: ft_to_m(10.0),
            },
            observation: Observation::Depths {
                first: ft_to_m(8.98 - fall_ft),
                second: 0.0,
            },
            contact_breadth: 0.0,
        };
        n_to_long_tons(equilibrium(&hull, &loading, &env, &g).unwrap().reaction)
    };
    let k = (r_at(0.11) - r_at(0.01)) / 0.1;
    assert!((k / 81.5 - 1.0).abs() < 0.005, "k = {k} LT/ft");
    assert!((k / 80.9 - 1.0).abs() < 0.01);
    assert!((r_at(2.0) / 162.0 - 1.0).abs() < 0.03);
    let r3 = r_at(3.0);
    assert!(r3 > 243.0 * 0.97 && r3 < 247.0 * 1.03, "{r3}");
    // A rising tide from a grounded state: R falls, and refloat when the rise reaches the
    // computed level.
    let g = Grounding {
        scenario: Scenario::Pinnacle {
            x,
            length: ft_to_m(10.0),
        },
        observation: Observation::Depths {
            first: ft_to_m(8.98 - 2.0),
            second: 0.0,
        },
        contact_breadth: 0.0,
    };
    let rise = refloat_rise(&hull, &loading, &env, &g).unwrap();
    assert!(
        (m_to_ft(rise) - 2.0).abs() < 1e-6,
        "refloat rise {} ft",
        m_to_ft(rise)
    );
    let half = tide_equilibrium(&hull, &loading, &env, &g, 0.5 * rise).unwrap();
    assert!((n_to_long_tons(half.reaction) / (0.5 * r_at(2.0)) - 1.0).abs() < 0.01);
    assert!(tide_equilibrium(&hull, &loading, &env, &g, 1.01 * rise).is_err());
}

#[test]
fn lightering_and_the_neutral_loading_point() {
    // statics.md §2.4: barge on one contact at 83.5 ft: x_n = 31.0 ft aft of midships (Navy
    // MT1 with KG = 8 ft); removing 10 LT at midships lowers R by 2.7 LT, at the stern raises
    // it by 5.0 LT (5 %: the Navy MT1 vs exact hydrostatics).
    let (hull, loading, env) = barge();
    let x = ft_to_m(83.5);
    let g = pinnacle_at_83_5_ft(x);
    let eq = equilibrium(&hull, &loading, &env, &g).unwrap();
    let navy = neutral_loading_point_navy(&eq, x, ft_to_m(8.0));
    // 0.1 ft: statics.md's 31.0 ft is a hand value from the level 8.98 ft hydrostatics; here
    // the grounded waterline's are used.
    assert!((m_to_ft(navy) + 31.0).abs() < 0.1, "{} ft", m_to_ft(navy));
    let ten = crate::units::long_tons_to_kg(10.0);
    let mid = n_to_long_tons(lightering_change(&hull, &loading, &env, &g, ten, 0.0).unwrap());
    let stern = n_to_long_tons(
        lightering_change(&hull, &loading, &env, &g, ten, ft_to_m(-88.575)).unwrap(),
    );
    assert!((mid + 2.7).abs() < 0.05 * 2.7, "midships {mid}");
    assert!((stern - 5.0).abs() < 0.05 * 5.0, "stern {stern}");
    // Exact hydrostatics: removing a small weight at the exact neutral point changes nothing.
    let xn = neutral_loading_point(&eq, x).unwrap();
    let dn = lightering_change(&hull, &loading, &env, &g, 1000.0, xn).unwrap();
    assert!(
        dn.abs() < 1e-3 * 1000.0 * env.gravity_m_s2,
        "ΔR = {dn} N at the neutral point"
    );
    // Right over the contact: ΔR = −w.
    let over = lightering_change(&hull, &loading, &env, &g, 1000.0, x).unwrap();
    assert!((over + 1000.0 * env.gravity_m_s2).abs() < 1e-6 * 1000.0 * env.gravity_m_s2);
}

#[test]
fn box_point_loads_give_the_closed_form_moments() {
    // A box in balance, then grounded on a pinnacle by a depth: the loads are exactly the
    // Paik–Pedersen configuration, so max BM = −(4/27) R L at 2/3 L (FP), +R L/8 (midships).
    let env = Environment::default();
    let hull = Hull::box_barge(60.0, 12.0, 6.0, 61).unwrap();
    let loading =
        Loading::displacement_at(&hull, &env, 3.0, 3.0, true, 3.0, [4.0, 15.0, 15.0]).unwrap();
    for (x, depth, want) in [(30.0, 2.6, -4.0 / 27.0), (0.0, 2.8, 1.0 / 8.0)] {
        let g = Grounding {
            scenario: Scenario::Pinnacle { x, length: 0.5 },
            observation: Observation::Depths {
                first: depth,
                second: 0.0,
            },
            contact_breadth: 12.0,
        };
        let eq = equilibrium(&hull, &loading, &env, &g).unwrap();
        let sl = still_water_loads(&hull, &loading, &env, &eq).unwrap();
        let m = sl.max_moment() / (eq.reaction * 60.0);
        assert!((m / want - 1.0).abs() < 1e-8, "x {x}: M/(RL) = {m}");
        assert!(sl.closure_shear.abs() < 1e-9 && sl.closure_moment.abs() < 1e-9);
    }
}

#[test]
fn loads_close_for_random_hulls_and_loadings() {
    let env = Environment::default();
    let mut rng = Rng::new(7);
    for _ in 0..40 {
        let n = 10 + (rng.next_u64() % 40) as usize;
        let l = rng.range(40.0, 200.0);
        let mut x = [0.0; 64];
        let mut np = [0usize; 64];
        let mut z = [0.0; 64 * 4];
        let mut y = [0.0; 64 * 4];
        for i in 0..n {
            x[i] = -0.5 * l + l * i as f64 / (n - 1) as f64;
            np[i] = 4;
            let b = rng.range(4.0, 15.0) * (1.0 - 0.8 * libm::pow(2.0 * x[i] / l, 4.0));
            for j in 0..4 {
                z[4 * i + j] = 3.0 * j as f64;
                y[4 * i + j] = b * (0.3 + 0.7 * libm::sqrt(j as f64 / 3.0));
            }
        }
        let Ok(hull) = Hull::from_arrays(
            &x[..n],
            &np[..n],
            &z[..4 * n],
            &y[..4 * n],
            x[0],
            x[n - 1],
            9.0,
        ) else {
            continue;
        };
        let t = rng.range(3.0, 6.0);
        let mut loading = Loading::displacement_at(
            &hull,
            &env,
            t,
            t,
            rng.uniform() < 0.5,
            4.0,
            [4.0, 10.0, 10.0],
        )
        .unwrap();
        loading
            .add_item(&hull, rng.range(-1e5, 1e6), x[1], x[n / 2])
            .ok();
        let (ta, tf) = (t - rng.range(0.0, 0.5), t - rng.range(0.3, 1.5));
        let g = Grounding {
            scenario: Scenario::Shelf {
                x_start: x[n - 1] - 0.3 * l,
                x_end: x[n - 1],
            },
            observation: Observation::Drafts { aft: ta, fwd: tf },
            contact_breadth: 0.0,
        };
        match equilibrium(&hull, &loading, &env, &g) {
            Ok(eq) => {
                let sl = still_water_loads(&hull, &loading, &env, &eq).unwrap();
                assert!(
                    sl.closure_shear.abs() < 1e-10 && sl.closure_moment.abs() < 1e-10,
                    "{} {}",
                    sl.closure_shear,
                    sl.closure_moment
                );
                assert_eq!(sl.shear[0], 0.0);
            }
            Err(crate::Error::ReactionOutsideContact { .. } | crate::Error::NotAground { .. }) => {}
            Err(e) => panic!("{e:?}"),
        }
    }
}

#[test]
fn stability_and_freeing_force() {
    // statics.md §2.5: the two methods agree on the righting moment; §2.7 worked example:
    // R = 247 LT, μ = 0.3 → 74 LT (83 short tons, 738 kN).
    let (hull, loading, env) = barge();
    let g = bow_shelf(Observation::Drafts {
        aft: ft_to_m(10.60),
        fwd: ft_to_m(5.70),
    });
    let eq = equilibrium(&hull, &loading, &env, &g).unwrap();
    let kg = ft_to_m(6.58);
    let s = stability_aground(&eq, kg).unwrap();
    let rm1 = (eq.weight - eq.reaction) * s.gm_virtual;
    let rm2 = eq.weight * s.gm_virtual_km;
    assert!((rm1 - rm2).abs() < 1e-9 * rm1.abs());
    assert!(s.kg_virtual > kg);
    let f = freeing_force(long_tons_to_n(247.0), Bottom::Sand, 0.3, 0.0, 0.0, 0.0).unwrap();
    assert!(
        (f.total_lt - 74.1).abs() < 0.05
            && (f.total_short_tons - 83.0).abs() < 0.05
            && (f.total_kn - 738.3).abs() < 0.5
    );
    // μ = 0 asks for the bottom's typical value; a NaN μ is a mistake, refused.
    assert!(freeing_force(
        long_tons_to_n(247.0),
        Bottom::Rock,
        f64::NAN,
        0.05,
        2e4,
        50.0
    )
    .is_err());
    let t = freeing_force(long_tons_to_n(247.0), Bottom::Rock, 0.0, 0.05, 2e4, 50.0).unwrap();
    assert_eq!(t.mu, Bottom::Rock.typical_friction());
    assert!((t.total - (t.friction + t.slope + 1e6)).abs() < 1e-6);
    assert!(freeing_force(-1.0, Bottom::Sand, 0.3, 0.0, 0.0, 0.0).is_err());
}

#[test]
fn bad_scenarios_are_named() {
    let (hull, loading, env) = barge();
    let off = Grounding {
        scenario: Scenario::Pinnacle {
            x: 100.0,
            length: 1.0,
        },
        observation: Observation::Drafts { aft: 3.0, fwd: 2.5 },
        contact_breadth: 0.0,
    };
    assert!(matches!(
        equilibrium(&hull, &loading, &env, &off),
        Err(crate::Error::Invalid {
            field: crate::Field::ContactPosition,
            ..
        })
    ));
    let afloat = bow_shelf(Observation::Drafts { aft: 3.0, fwd: 3.0 });
    assert!(matches!(
        equilibrium(&hull, &loading, &env, &afloat),
        Err(crate::Error::NotAground { .. })
    ));
    // Drafts that put the centre of reaction aft of a bow shelf.
    let wrong = bow_shelf(Observation::Drafts {
        aft: ft_to_m(7.0),
        fwd: ft_to_m(8.0),
    });
    assert!(matches!(
        equilibrium(&hull, &loading, &env, &wrong),
        Err(crate::Error::ReactionOutsideContact { .. })
    ));
    let nan = bow_shelf(Observation::Drafts {
        aft: f64::NAN,
        fwd: 2.0,
    });
    assert!(equilibrium(&hull, &loading, &env, &nan).is_err());
    let _ = nm_to_long_ton_ft(0.0);
}

#[test]
fn a_rising_tide_on_a_shelf_ends_on_the_shelf_edge() {
    // Parallel rise first; once the centre of reaction would leave the shelf, the ship pivots
    // on its forward edge (the reaction then acts there), until it floats free.
    let (hull, loading, env) = barge();
    let g = bow_shelf(Observation::Drafts {
        aft: ft_to_m(10.60),
        fwd: ft_to_m(5.70),
    });
    let base = equilibrium(&hull, &loading, &env, &g).unwrap();
    let rise = refloat_rise(&hull, &loading, &env, &g).unwrap();
    let mut last = base.reaction;
    let mut pivoted = false;
    for k in 1..20 {
        let h = rise * k as f64 / 20.0;
        let eq = tide_equilibrium(&hull, &loading, &env, &g, h).unwrap();
        assert!(eq.reaction < last, "R must fall as the water rises");
        last = eq.reaction;
        if (eq.reaction_x - ft_to_m(88.575)).abs() < 1e-9 {
            pivoted = true;
        } else {
            assert!(eq.reaction_x >= ft_to_m(78.575) && eq.reaction_x <= ft_to_m(88.575));
        }
    }
    assert!(
        pivoted,
        "the centre should reach the shelf edge before refloating"
    );
}

#[test]
fn lightening_together_is_one_removal_of_the_sum_and_lifting_the_reaction_floats_her() {
    // statics.md §2.3–2.4 on the barge on one pinnacle at 83.5 ft, 2.5 ft above the keel's
    // free-floating height: nothing removed is the plain ship; two removals are one removal
    // of their combined mass at their centre; removing exactly the reaction over the pinnacle
    // leaves the drafts unchanged (the moment about the pinnacle is the same), so she floats
    // with no rise of the water at all.
    let (hull, loading, env) = barge();
    let x = ft_to_m(83.5);
    let g = pinnacle_at_83_5_ft(x);
    let none = lightened(&hull, &loading, &env, &g, &[]).unwrap();
    let rise = refloat_rise(&hull, &loading, &env, &g).unwrap();
    assert_eq!(none.change, 0.0);
    assert!(!none.refloats);
    assert!((none.refloat_rise - rise).abs() <= 1e-12 * hull.depth);
    let (a, b) = (
        Removal {
            mass: 20_000.0,
            x: ft_to_m(60.0),
        },
        Removal {
            mass: 30_000.0,
            x: ft_to_m(-40.0),
        },
    );
    let both = lightened(&hull, &loading, &env, &g, &[a, b]).unwrap();
    let sum = Removal {
        mass: a.mass + b.mass,
        x: (a.mass * a.x + b.mass * b.x) / (a.mass + b.mass),
    };
    let one = lightened(&hull, &loading, &env, &g, &[sum]).unwrap();
    let w = env.gravity_m_s2 * sum.mass;
    // 1e-9 of the weight removed: the same equilibrium up to the order of the sums.
    assert!(
        (both.change - one.change).abs() < 1e-9 * w,
        "{both:?} {one:?}"
    );
    assert!((both.refloat_rise - one.refloat_rise).abs() < 1e-9 * hull.depth);
    let single = lightening(&hull, &loading, &env, &g, a);
    assert!(
        (single - lightering_change(&hull, &loading, &env, &g, a.mass, a.x).unwrap()).abs()
            < 1e-9 * w
    );
    let eq = equilibrium(&hull, &loading, &env, &g).unwrap();
    let all = lightened(
        &hull,
        &loading,
        &env,
        &g,
        &[Removal {
            mass: eq.reaction / env.gravity_m_s2,
            x,
        }],
    )
    .unwrap();
    // 1e-9 of the depth: round-off of the two hydrostatic solves (the threshold `lightened`
    // itself takes for afloat).
    assert!(all.refloat_rise.abs() < 1e-9 * hull.depth, "{all:?}");
    assert!(all.refloats && (all.change + eq.reaction).abs() < 1e-9 * eq.reaction);
    // More than the reaction forward: she floats, and would with the water lower.
    let more = lightened(
        &hull,
        &loading,
        &env,
        &g,
        &[Removal {
            mass: 2.0 * eq.reaction / env.gravity_m_s2,
            x,
        }],
    )
    .unwrap();
    assert!(more.refloats && more.refloat_rise < 0.0, "{more:?}");
    assert!((more.change + eq.reaction).abs() < 1e-9 * eq.reaction);
    // Taking off more than she weighs is refused, naming the mass.
    let err = lightened(
        &hull,
        &loading,
        &env,
        &g,
        &[Removal {
            mass: 2.0 * eq.weight / env.gravity_m_s2,
            x: 0.0,
        }],
    )
    .unwrap_err();
    assert!(
        matches!(
            err,
            crate::error::Error::Invalid {
                field: crate::error::Field::Mass,
                ..
            }
        ),
        "{err:?}"
    );
}

fn lightening(hull: &Hull, loading: &Loading, env: &Environment, g: &Grounding, r: Removal) -> f64 {
    lightened(hull, loading, env, g, &[r]).unwrap().change
}
