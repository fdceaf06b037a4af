//! `ssmlp`: the command-line program. For now it runs the built-in case of the paper: the
//! box barge grounded at the bow on a 10 ft × 59.06 ft shelf. It prints, in the paper's units,
//! the grounded state for the Table 2 drafts (ground reaction, centre, still-water bending,
//! rule moment, freeing force, tide), then the soil impedance of the contact patch for each
//! Table 1 soil and embedment 0–6 ft.

use ssmlp_core::conventions::Vec3;
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::loading::Loading;
use ssmlp_core::rules::rule_bending;
use ssmlp_core::soil::{self, foundation, ContactPatch, Soil, SoilKind};
use ssmlp_core::statics::grounding::lost_buoyancy;
use ssmlp_core::statics::salvage::{freeing_force, refloat_rise, Bottom};
use ssmlp_core::statics::{equilibrium, still_water_loads, Grounding, Observation, Scenario};
use ssmlp_core::units::{ft_to_m, FOOT_M, KIP_N};
use ssmlp_core::units::{m_to_ft, n_to_long_tons, nm_to_long_ton_ft};

const KIP_PER_FT: f64 = KIP_N / FOOT_M;
const KIP_FT: f64 = KIP_N * FOOT_M;

/// The grounded barge of the paper's Table 2: reaction, centre, still-water moments.
fn statics() -> Result<(), ssmlp_core::Error> {
    let env = Environment::default();
    let hull = Hull::box_barge(ft_to_m(177.15), ft_to_m(59.06), ft_to_m(13.153), 41)?;
    let t = ft_to_m(8.98);
    let gyr = [
        0.35 * ft_to_m(59.06),
        0.25 * ft_to_m(177.15),
        0.25 * ft_to_m(177.15),
    ];
    let loading = Loading::displacement_at(&hull, &env, t, t, true, ft_to_m(6.58), gyr)?;
    println!(
        "weight {:.0} LT (free-floating displacement at 8.98 ft, uniform); shelf 78.6–88.6 ft fwd",
        n_to_long_tons(loading.total_mass(&hull) * env.gravity_m_s2)
    );
    println!();
    println!(
        "{:<4} {:>8} {:>8} {:>11} {:>10} {:>14} {:>14} {:>17}",
        "row", "T_f ft", "T_a ft", "R LT", "x_R ft", "BM mid LT·ft", "BM max LT·ft", "status"
    );
    let shelf = Scenario::Shelf {
        x_start: ft_to_m(78.575),
        x_end: ft_to_m(88.575),
    };
    for (row, (tf, ta)) in [(8.45, 9.29), (6.80, 10.06), (5.70, 10.60)]
        .into_iter()
        .enumerate()
    {
        let (r, x, _) = lost_buoyancy(&hull, &loading, &env, ft_to_m(ta), ft_to_m(tf))?;
        let g = Grounding {
            scenario: shelf,
            observation: Observation::Drafts {
                aft: ft_to_m(ta),
                fwd: ft_to_m(tf),
            },
            contact_breadth: 0.0,
        };
        let (mid, max, status) = match equilibrium(&hull, &loading, &env, &g) {
            Ok(eq) => {
                let sl = still_water_loads(&hull, &loading, &env, &eq)?;
                let lt_ft = |v: f64| format!("{:.0}", nm_to_long_ton_ft(v));
                (lt_ft(sl.moment[20]), lt_ft(sl.max_moment()), "ok")
            }
            Err(ssmlp_core::Error::ReactionOutsideContact { .. }) => {
                ("-".into(), "-".into(), "centre off shelf")
            }
            Err(e) => return Err(e),
        };
        println!(
            "{:<4} {:>8.2} {:>8.2} {:>11.1} {:>10.2} {:>14} {:>14} {:>17}",
            row + 1,
            tf,
            ta,
            n_to_long_tons(r),
            m_to_ft(x),
            mid,
            max,
            status
        );
    }
    let g = Grounding {
        scenario: shelf,
        observation: Observation::Drafts {
            aft: ft_to_m(10.60),
            fwd: ft_to_m(5.70),
        },
        contact_breadth: 0.0,
    };
    let eq = equilibrium(&hull, &loading, &env, &g)?;
    let rule = rule_bending(ft_to_m(177.15), ft_to_m(59.06), 1.0)?;
    println!();
    println!(
        "IACS/ABS wave sagging moment {:.0} LT·ft (L = 54 m is below the rule's 90 m: C1 extrapolated, flagged)",
        nm_to_long_ton_ft(rule.wave_sag)
    );
    for (bottom, name) in [(Bottom::Sand, "sand"), (Bottom::Rock, "rock")] {
        let f = freeing_force(eq.reaction, bottom, f64::NAN, 0.0, 0.0, 0.0)?;
        println!(
            "freeing force on {name} (typical μ = {:.1}; override it), row 3: {:.0} LT = {:.0} short tons = {:.0} kN",
            f.mu, f.total_lt, f.total_short_tons, f.total_kn
        );
    }
    println!(
        "refloat: the water must rise {:.2} ft from the row 3 state",
        m_to_ft(refloat_rise(&hull, &loading, &env, &g)?)
    );
    println!();
    Ok(())
}

fn main() {
    println!(
        "ssmlp {} — paper box barge, bow on a shelf",
        env!("CARGO_PKG_VERSION")
    );
    if let Err(e) = statics() {
        eprintln!("error: {e:?}");
        std::process::exit(2);
    }
    println!("contact patch 10.0 ft along x 59.06 ft across; static stiffness and dashpots");
    println!("at the centre of the contact base (ship axes), and pitch K55 at the centre of");
    println!("gravity (83.5 ft aft of the patch, KG = 6.58 ft assumed: the paper gives none).");
    println!();
    println!(
        "{:<10} {:>4} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9} {:>9} {:>11}",
        "soil",
        "E ft",
        "K11 kip/ft",
        "K22 kip/ft",
        "K33 kip/ft",
        "K44 k·ft",
        "K55 k·ft",
        "K66 k·ft",
        "C33 k·s/ft",
        "a0 @2r/s",
        "K55 cog"
    );
    for kind in SoilKind::ALL {
        for e_ft in [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0] {
            let patch = ContactPatch {
                length_m: ft_to_m(10.0),
                breadth_m: ft_to_m(59.06),
                embedment_m: ft_to_m(e_ft),
                position: Vec3::new(ft_to_m(83.5), 0.0, -ft_to_m(6.58)),
            };
            let soil = Soil::preset(kind);
            let (k, kw) = match (
                soil::impedance(&soil, &patch, 0.0),
                soil::impedance(&soil, &patch, 2.0),
            ) {
                (Ok(k), Ok(kw)) => (k, kw),
                (Err(e), _) | (_, Err(e)) => {
                    eprintln!("error: {e:?}");
                    std::process::exit(2);
                }
            };
            let b = k.at_base;
            println!(
                "{:<10} {:>4.0} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>9.1} {:>9.4} {:>11.4e}",
                format!("{kind:?}"),
                e_ft,
                b[0][0].re / KIP_PER_FT,
                b[1][1].re / KIP_PER_FT,
                b[2][2].re / KIP_PER_FT,
                b[3][3].re / KIP_FT,
                b[4][4].re / KIP_FT,
                b[5][5].re / KIP_FT,
                k.foundation.dashpot[foundation::Z] / KIP_PER_FT,
                kw.foundation.a0,
                k.about_reference[4][4].re / KIP_FT,
            );
        }
    }
    println!();
    println!("flags: L/B = 5.9 is beyond the fitted aspect ratios (extrapolated); ψ capped at 2.5 for clay and sand.");
}
