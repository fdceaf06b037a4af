//! A bounded, seeded fuzz of the wave-stage C entry points: random
//! and nasty doubles in conditions, contacts, frequencies, headings, spectra and tables;
//! short buffers; NULLs; an uninitialised workspace. The rules: no crash or hang; a success
//! never carries a NaN or infinity; a failure leaves struct outputs untouched and bulk
//! outputs zeroed.

// Every unsafe block below passes pointers to live locals or boxes of the right size.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use ssmlp::adversarial::Input;
use ssmlp_ffi::*;
use std::ptr::{null, null_mut};

fn c_finite(z: &SsmlpComplex) -> bool {
    z.re.is_finite() && z.im.is_finite()
}

fn zeroed<T>() -> Box<T> {
    // SAFETY (test): the FFI structs are plain f64/u32/i32/u64 data; zero is valid.
    unsafe { common::heap_zeroed() }
}

/// The grid of `om` × `mu`.
fn grid(om: &[f64], mu: &[f64]) -> SsmlpWaveGrid {
    SsmlpWaveGrid {
        omegas_rad_s: om.as_ptr(),
        n_omegas: om.len(),
        headings_rad: mu.as_ptr(),
        n_headings: mu.len(),
    }
}

/// A sweep of grid `g` with its hydrodynamics, responses and perhaps a record.
fn sweep(
    g: SsmlpWaveGrid,
    hydro: &[SsmlpHydrodynamics],
    resp: &[SsmlpResponse],
    record: Option<SsmlpWaveRecord>,
) -> SsmlpWaveSweep {
    SsmlpWaveSweep {
        grid: g,
        hydro: hydro.as_ptr(),
        responses: resp.as_ptr(),
        record: record.unwrap_or(SsmlpWaveRecord {
            strips: null_mut(),
            n_strips: 0,
            forces: null_mut(),
            n_forces: 0,
        }),
    }
}

#[test]
fn wave_stage_survives_adversarial_input() {
    let mut rng = Input::seeded(0x005e_ed0f_5ea5);
    let mut env: SsmlpEnvironment = *zeroed();
    unsafe { ssmlp_environment_default(&mut env, std::ptr::null_mut()) };
    let mut hull: Box<SsmlpHull> = zeroed();
    let mut loading: Box<SsmlpLoading> = zeroed();
    let mut ws: Box<SsmlpWaveWorkspace> = zeroed();
    // Not initialised: refused, never read.
    let mut cond: SsmlpCondition = *zeroed();
    let mut h = vec![*zeroed::<SsmlpHydrodynamics>(); 4];
    let mut len = 0usize;
    let om = [1.0];
    let mu = [0.0];
    assert_eq!(
        unsafe {
            ssmlp_wave_hydrodynamics(
                &*hull,
                &cond,
                &grid(&om, &mu),
                &mut *ws,
                h.as_mut_ptr(),
                4,
                &mut len,
                null(),
                null_mut(),
            )
        },
        SsmlpStatus::InvalidArgument
    );
    assert_eq!(
        unsafe {
            ssmlp_wave_workspace_init(
                SSMLP_ABI_VERSION_MAJOR + 1,
                std::mem::size_of::<SsmlpWaveWorkspace>(),
                &mut *ws,
                std::ptr::null_mut(),
            )
        },
        SsmlpStatus::VersionMismatch
    );
    assert_eq!(
        unsafe {
            ssmlp_wave_workspace_init(SSMLP_ABI_VERSION_MAJOR, 8, &mut *ws, std::ptr::null_mut())
        },
        SsmlpStatus::VersionMismatch
    );
    assert_eq!(
        unsafe {
            ssmlp_wave_workspace_init(
                SSMLP_ABI_VERSION_MAJOR,
                std::mem::size_of::<SsmlpWaveWorkspace>(),
                &mut *ws,
                std::ptr::null_mut(),
            )
        },
        SsmlpStatus::Ok
    );
    let mut successes = 0;
    for round in 0..60 {
        // A small box hull (fast in debug builds), sometimes a ship form.
        let (l, b, d) = (
            rng.value_or_nasty(5.0, 200.0, 40),
            rng.value_or_nasty(2.0, 40.0, 40),
            rng.value_or_nasty(2.0, 25.0, 40),
        );
        let n_st = 3 + (rng.u64() % 9) as usize;
        let st = if round % 3 == 0 {
            unsafe {
                ssmlp_hull_ship_form(
                    l,
                    b,
                    d,
                    rng.value_or_nasty(0.2, 0.9, 20) * d,
                    rng.value_or_nasty(0.5, 0.9, 20),
                    rng.value_or_nasty(0.6, 0.95, 20),
                    rng.value_or_nasty(0.9, 0.999, 20),
                    n_st,
                    &mut *hull,
                    std::ptr::null_mut(),
                )
            }
        } else {
            unsafe { ssmlp_hull_box(l, b, d, n_st, &mut *hull, std::ptr::null_mut()) }
        };
        if st != SsmlpStatus::Ok {
            continue;
        }
        let t = rng.value_or_nasty(0.1, 0.9, 30) * d;
        let gyr = [
            rng.value_or_nasty(0.1, 0.5, 30) * b,
            rng.value_or_nasty(0.1, 0.4, 30) * l,
            rng.value_or_nasty(0.1, 0.4, 30) * l,
        ];
        let st = unsafe {
            ssmlp_loading_displacement(
                &*hull,
                &env,
                t,
                t,
                1,
                rng.value_or_nasty(0.1, 1.0, 30) * d,
                gyr.as_ptr(),
                &mut *loading,
                std::ptr::null_mut(),
            )
        };
        if st != SsmlpStatus::Ok {
            continue;
        }
        let mut d0 = SsmlpDiagnostics::default();
        let st =
            unsafe { ssmlp_condition_floating(&*hull, &*loading, &env, t, t, &mut cond, &mut d0) };
        if st != SsmlpStatus::Ok {
            continue;
        }
        // Perturb the condition: contacts, reference point, damping, multipoles.
        let n_c = (rng.u64() % 4) as u32; // 3 is too many
        cond.n_contacts = n_c;
        for c in cond.contacts.iter_mut() {
            let kind = (rng.u64() % 5) as i32 - 1; // -1 and 4 invalid
            if unsafe { ssmlp_soil_preset(kind, &mut c.soil, std::ptr::null_mut()) }
                != SsmlpStatus::Ok
            {
                c.soil.shear_modulus_pa = rng.value_or_nasty(1e5, 1e9, 4);
                c.soil.poisson_ratio = rng.value_or_nasty(0.0, 0.49, 4);
                c.soil.density_kg_m3 = rng.value_or_nasty(1000.0, 3000.0, 4);
            }
            c.length_m = rng.value_or_nasty(0.5, 0.3 * l, 10);
            c.breadth_m = rng.value_or_nasty(0.5, b, 10);
            c.embedment_m = rng.value_or_nasty(0.0, 3.0, 10);
            c.x_m = rng.value_or_nasty(-0.5 * l, 0.5 * l, 10);
            c.y_m = if rng.u64() % 4 == 0 {
                rng.value_or_nasty(-b, b, 10)
            } else {
                0.0
            };
            c.z_m = rng.value_or_nasty(0.0, 1.0, 10);
            c.static_reaction_n = rng.value_or_nasty(0.0, 0.2, 10) * cond.body.mass_kg * 9.81;
            c.static_reaction_x_m = c.x_m + rng.value_or_nasty(-0.5, 0.5, 10) * c.length_m;
        }
        cond.reference_x_m = rng.value_or_nasty(-0.5 * l, 0.5 * l, 20);
        cond.reference_height_m = rng.value_or_nasty(-d, d, 20);
        cond.roll_damping_fraction = if rng.u64() % 3 == 0 {
            rng.value_or_nasty(0.0, 0.3, 5)
        } else {
            0.0
        };
        cond.n_multipoles = if rng.u64() % 5 == 0 {
            (rng.u64() % 80) as u32
        } else {
            0
        };
        cond.draft_aft_m = rng.value_or_nasty(0.5, 1.2, 20) * t;
        let nw = 1 + (rng.u64() % 3) as usize;
        let nh = 1 + (rng.u64() % 3) as usize;
        let omegas: Vec<f64> = (0..nw).map(|_| rng.value_or_nasty(0.05, 5.0, 15)).collect();
        let heads: Vec<f64> = (0..nh).map(|_| rng.value_or_nasty(-7.0, 7.0, 15)).collect();
        let need = nw * nh;
        let cap = if rng.u64() % 6 == 0 { need - 1 } else { need };
        let mut hydro = vec![*zeroed::<SsmlpHydrodynamics>(); need];
        let mut diag = SsmlpDiagnostics::default();
        let gr = grid(&omegas, &heads);
        let st = unsafe {
            ssmlp_wave_hydrodynamics(
                &*hull,
                &cond,
                &gr,
                &mut *ws,
                hydro.as_mut_ptr(),
                cap,
                &mut len,
                null(),
                &mut diag,
            )
        };
        assert_eq!(len, need);
        if st != SsmlpStatus::Ok {
            assert!(
                hydro
                    .iter()
                    .all(|x| x.exciting.iter().all(|z| z.re == 0.0 && z.im == 0.0)),
                "{st:?}"
            );
            assert_eq!(diag.status, st as i32);
            continue;
        }
        for x in &hydro {
            assert!(x.added_mass.iter().flatten().all(|v| v.is_finite()));
            assert!(x.damping.iter().flatten().all(|v| v.is_finite()));
            assert!(x.exciting.iter().all(c_finite));
        }
        let mut resp = vec![*zeroed::<SsmlpResponse>(); need];
        // Every byte is written: the padding field comes back 0 over a 0xAA fill.
        for r in resp.iter_mut() {
            r.reserved = 0xAAAA_AAAA;
        }
        let st = unsafe {
            ssmlp_wave_responses(
                &*hull,
                &cond,
                &gr,
                hydro.as_ptr(),
                resp.as_mut_ptr(),
                need,
                &mut len,
                &mut diag,
            )
        };
        if st != SsmlpStatus::Ok {
            assert!(resp.iter().all(|r| r.rcond == 0.0), "{st:?}");
            continue;
        }
        for r in &resp {
            assert_eq!(r.reserved, 0);
            assert!(r.motion.iter().all(c_finite) && r.rcond.is_finite());
            assert!(r.contact_force.iter().flatten().all(c_finite));
        }
        let mut g = [SsmlpComplex::default(); 6];
        let st = unsafe {
            ssmlp_wave_motion_at(
                &*hull,
                &cond,
                &resp[0],
                rng.value_or_nasty(-l, l, 5),
                0.0,
                rng.value_or_nasty(0.0, d, 5),
                g.as_mut_ptr(),
                std::ptr::null_mut(),
            )
        };
        if st == SsmlpStatus::Ok {
            assert!(g.iter().all(c_finite));
        }
        let mut loads = vec![*zeroed::<SsmlpSectionalLoads>(); need];
        let st = unsafe {
            ssmlp_wave_loads(
                &*hull,
                &*loading,
                &cond,
                &sweep(gr, &hydro, &resp, None),
                rng.value_or_nasty(0.0, d, 10),
                &mut *ws,
                loads.as_mut_ptr(),
                need,
                &mut len,
                &mut diag,
            )
        };
        if st == SsmlpStatus::Ok {
            successes += 1;
            for x in &loads {
                assert!(x
                    .vertical_moment
                    .iter()
                    .chain(x.torsion.iter())
                    .all(c_finite));
                assert!(x.closure.iter().all(|v| v.is_finite()));
            }
        } else {
            assert!(loads.iter().all(|x| x.n_stations == 0), "{st:?}");
        }
        // The recorded path on the same inputs, with record buffers sometimes too short:
        // either refused with zeroed outputs, or the same loads as the re-solving path.
        let (mut ls, mut lf) = (0, 0);
        let n_st = hull.n_stations as usize;
        assert_eq!(
            unsafe {
                ssmlp_wave_record_lengths(n_st, nw, nh, &mut ls, &mut lf, std::ptr::null_mut())
            },
            SsmlpStatus::Ok
        );
        let short = rng.u64() % 8 == 0;
        let mut strips = vec![SsmlpStripRecord::default(); ls];
        let mut forces = vec![SsmlpStationForce::default(); lf];
        let mut hydro_rec = vec![*zeroed::<SsmlpHydrodynamics>(); need];
        let st_rec = unsafe {
            ssmlp_wave_hydrodynamics(
                &*hull,
                &cond,
                &gr,
                &mut *ws,
                hydro_rec.as_mut_ptr(),
                need,
                &mut len,
                &SsmlpWaveRecord {
                    strips: strips.as_mut_ptr(),
                    n_strips: if short { ls.saturating_sub(1) } else { ls },
                    forces: forces.as_mut_ptr(),
                    n_forces: lf,
                },
                &mut diag,
            )
        };
        if st_rec != SsmlpStatus::Ok {
            assert!(short || ls == 0, "{st_rec:?}");
            assert!(hydro_rec.iter().all(|x| x.added_mass[2][2] == 0.0));
            continue;
        }
        assert_eq!(hydro_rec, hydro, "recording changed the hydrodynamics");
        let mut fast = vec![*zeroed::<SsmlpSectionalLoads>(); need];
        let mut again = vec![*zeroed::<SsmlpSectionalLoads>(); need];
        // Both load paths at one load axis: (status, diagnostics) of ssmlp_wave_loads solving
        // again (into `again`) and from the record (into `fast`).
        let record = SsmlpWaveRecord {
            strips: strips.as_mut_ptr(),
            n_strips: ls,
            forces: forces.as_mut_ptr(),
            n_forces: lf,
        };
        let mut both_paths =
            |axis: f64, again: &mut [SsmlpSectionalLoads], fast: &mut [SsmlpSectionalLoads]| {
                let (mut d_solve, mut d_rec) =
                    (SsmlpDiagnostics::default(), SsmlpDiagnostics::default());
                let mut len = 0usize;
                let st_solve = unsafe {
                    ssmlp_wave_loads(
                        &*hull,
                        &*loading,
                        &cond,
                        &sweep(gr, &hydro, &resp, None),
                        axis,
                        &mut *ws,
                        again.as_mut_ptr(),
                        need,
                        &mut len,
                        &mut d_solve,
                    )
                };
                let st_rec = unsafe {
                    ssmlp_wave_loads(
                        &*hull,
                        &*loading,
                        &cond,
                        &sweep(gr, &hydro, &resp, Some(record)),
                        axis,
                        null_mut(),
                        fast.as_mut_ptr(),
                        need,
                        &mut len,
                        &mut d_rec,
                    )
                };
                ((st_solve, d_solve), (st_rec, d_rec))
            };
        let axis = rng.value_or_nasty(0.0, d, 10);
        let ((st_again, _), (st_fast, _)) = both_paths(axis, &mut again, &mut fast);
        assert_eq!(
            st_fast, st_again,
            "the two load paths disagree on the status"
        );
        if st_fast == SsmlpStatus::Ok {
            for (a, b) in again.iter().zip(&fast) {
                let peak = a
                    .vertical_moment
                    .iter()
                    .map(|z| z.re.hypot(z.im))
                    .fold(0.0, f64::max);
                for (p, q) in a.vertical_moment.iter().zip(&b.vertical_moment) {
                    assert!((p.re - q.re).hypot(p.im - q.im) <= 1e-12 * peak + 1e-300);
                }
            }
            // A non-finite load axis is refused by both paths, naming axis_z_m (5th).
            for bad in [f64::NAN, f64::INFINITY] {
                let ((st_solve, d_solve), (st_rec, d_rec)) = both_paths(bad, &mut again, &mut fast);
                assert_eq!(
                    (st_solve, st_rec),
                    (SsmlpStatus::InvalidLoadAxis, SsmlpStatus::InvalidLoadAxis)
                );
                assert_eq!((d_solve.arg_index, d_rec.arg_index), (5, 5));
            }
        } else {
            assert!(fast.iter().all(|x| x.n_stations == 0));
        }
    }
    assert!(successes > 5, "too few successful rounds: {successes}");
    // NULLs are refused, not dereferenced.
    let empty = grid(&[], &[]);
    assert_eq!(
        unsafe {
            ssmlp_wave_hydrodynamics(
                null(),
                null(),
                &empty,
                null_mut(),
                null_mut(),
                0,
                null_mut(),
                &SsmlpWaveRecord {
                    strips: null_mut(),
                    n_strips: 0,
                    forces: null_mut(),
                    n_forces: 0,
                },
                null_mut(),
            )
        },
        SsmlpStatus::NullArgument
    );
    assert_eq!(
        unsafe {
            ssmlp_wave_loads(
                null(),
                null(),
                null(),
                null(),
                0.0,
                null_mut(),
                null_mut(),
                0,
                null_mut(),
                null_mut(),
            )
        },
        SsmlpStatus::NullArgument
    );
    assert_eq!(
        unsafe {
            ssmlp_wave_record_lengths(41, 2, 2, null_mut(), null_mut(), std::ptr::null_mut())
        },
        SsmlpStatus::NullArgument
    );
    let (mut a, mut b) = (0, 0);
    assert_eq!(
        unsafe {
            ssmlp_wave_record_lengths(usize::MAX, 2, 2, &mut a, &mut b, std::ptr::null_mut())
        },
        SsmlpStatus::InvalidCount
    );
    assert_eq!(
        unsafe { ssmlp_wave_workspace_init(0, 0, null_mut(), std::ptr::null_mut()) },
        SsmlpStatus::NullArgument
    );
}

#[test]
fn spectra_and_statistics_survive_adversarial_input() {
    let mut rng = Input::seeded(0xabcdef);
    for _ in 0..3000 {
        let spectrum = SsmlpSpectrum {
            kind: (rng.u64() % 9) as i32 - 1,
            reserved: 0,
            hs_m: rng.value_or_nasty(0.1, 15.0, 6),
            period_s: rng.value_or_nasty(2.0, 20.0, 6),
            gamma: rng.value_or_nasty(1.0, 7.0, 6),
            wind_speed_m_s: rng.value_or_nasty(1.0, 40.0, 6),
        };
        let n = (rng.u64() % 12) as usize;
        let omegas: Vec<f64> = (0..n)
            .map(|i| 0.1 + 0.3 * i as f64 + if rng.u64() % 30 == 0 { f64::NAN } else { 0.0 })
            .collect();
        let rao: Vec<f64> = (0..n).map(|_| rng.value_or_nasty(0.0, 5.0, 10)).collect();
        let tn = (rng.u64() % 6) as usize;
        let tw: Vec<f64> = (0..tn)
            .map(|i| rng.value_or_nasty(0.0, 1.0, 10) + i as f64)
            .collect();
        let td: Vec<f64> = (0..tn).map(|_| rng.value_or_nasty(0.0, 3.0, 10)).collect();
        let mut s = SsmlpStatistics {
            rms: -7.0,
            ..Default::default()
        };
        let mut d = SsmlpDiagnostics::default();
        let st = unsafe {
            ssmlp_response_statistics(
                omegas.as_ptr(),
                rao.as_ptr(),
                n,
                &spectrum,
                tw.as_ptr(),
                td.as_ptr(),
                tn,
                rng.value_or_nasty(9.0, 10.0, 20),
                rng.value_or_nasty(100.0, 1e5, 10),
                &mut s,
                &mut d,
            )
        };
        if st == SsmlpStatus::Ok {
            assert!(
                [
                    s.m0,
                    s.m2,
                    s.m4,
                    s.rms,
                    s.most_probable_maximum,
                    s.zero_crossing_period_s,
                    s.bandwidth
                ]
                .iter()
                .all(|v| v.is_finite()),
                "{s:?}"
            );
        } else {
            assert_eq!(s.rms, -7.0);
        }
        let mut density = -1.0;
        let st = unsafe {
            ssmlp_spectrum_density(
                &spectrum,
                tw.as_ptr(),
                td.as_ptr(),
                tn,
                rng.value_or_nasty(0.0, 5.0, 5),
                9.81,
                &mut density,
                std::ptr::null_mut(),
            )
        };
        if st == SsmlpStatus::Ok {
            assert!(density.is_finite() && density >= 0.0, "{density}");
        } else {
            assert_eq!(density, -1.0);
        }
        let (mut hs, mut found) = (-1.0, 7u32);
        let st = unsafe {
            ssmlp_hs_at_design(
                omegas.as_ptr(),
                rao.as_ptr(),
                n,
                &spectrum,
                9.81,
                rng.value_or_nasty(100.0, 1e5, 10),
                (rng.u64() % 4) as i32,
                rng.value_or_nasty(-5.0, 5.0, 10),
                rng.value_or_nasty(-20.0, 20.0, 10),
                rng.value_or_nasty(0.1, 30.0, 10),
                &mut hs,
                &mut found,
                &mut d,
            )
        };
        if st == SsmlpStatus::Ok {
            assert!(found <= 1);
            if found == 1 {
                assert!(hs.is_finite() && hs >= 0.0);
            }
        } else {
            assert_eq!((hs, found), (-1.0, 7));
        }
    }
}
