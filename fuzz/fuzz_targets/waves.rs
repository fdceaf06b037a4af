//! The wave stage: conditions, hydrodynamics, responses, motions at a point and sectional
//! loads, with random drafts, bodies, contacts, grids and capacities (small hulls: a
//! frequency of a 9-station hull costs about a millisecond).
#![no_main]
use libfuzzer_sys::fuzz_target;
use ssmlp_ffi::*;
use ssmlp_fuzz::Input;
use std::ptr::null_mut;
use std::sync::Mutex;

fn ok(z: &SsmlpComplex) -> bool {
    z.re.is_finite() && z.im.is_finite()
}

/// One initialised workspace for the whole run (libFuzzer is single-threaded here).
static WS: Mutex<Option<Box<SsmlpWaveWorkspace>>> = Mutex::new(None);

fuzz_target!(|data: &[u8]| {
    let mut i = Input::bytes(data);
    let mut guard = WS.lock().unwrap_or_else(|e| e.into_inner());
    let ws = guard.get_or_insert_with(|| {
        let mut w: Box<SsmlpWaveWorkspace> = unsafe { Box::new_zeroed().assume_init() };
        let st = unsafe {
            ssmlp_wave_workspace_init(
                SSMLP_ABI_VERSION_MAJOR,
                std::mem::size_of::<SsmlpWaveWorkspace>(),
                &mut *w,
                std::ptr::null_mut(),
            )
        };
        assert_eq!(st, SsmlpStatus::Ok);
        w
    });
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    unsafe { ssmlp_environment_default(&mut env, std::ptr::null_mut()) };
    let mut hull: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    let (l, b, d) = (i.value(2.0, 200.0), i.value(1.0, 40.0), i.value(1.0, 25.0));
    let n_st = 2 + i.count(7);
    let st = if i.u8().is_multiple_of(2) {
        unsafe { ssmlp_hull_box(l, b, d, n_st, &mut *hull, std::ptr::null_mut()) }
    } else {
        unsafe {
            ssmlp_hull_ship_form(
                l,
                b,
                d,
                i.value(0.1, 1.0) * d,
                i.value(0.5, 0.95),
                i.value(0.6, 0.95),
                i.value(0.85, 0.999),
                n_st,
                &mut *hull,
                std::ptr::null_mut(),
            )
        }
    };
    if st != SsmlpStatus::Ok {
        return;
    }
    let t = i.value(0.05, 1.0) * d;
    let gyr = [i.value(0.0, b), i.value(0.0, l), i.value(0.0, l)];
    let mut loading: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
    if unsafe {
        ssmlp_loading_displacement(
            &*hull,
            &env,
            t,
            t,
            1,
            i.value(0.0, d),
            gyr.as_ptr(),
            &mut *loading,
            std::ptr::null_mut(),
        )
    } != SsmlpStatus::Ok
    {
        return;
    }
    let mut cond: SsmlpCondition = unsafe { std::mem::zeroed() };
    let mut diag = SsmlpDiagnostics::default();
    if unsafe { ssmlp_condition_floating(&*hull, &*loading, &env, t, t, &mut cond, &mut diag) }
        != SsmlpStatus::Ok
    {
        return;
    }
    cond.n_contacts = i.count(3) as u32;
    for c in cond.contacts.iter_mut() {
        if unsafe { ssmlp_soil_preset(i.code(3), &mut c.soil, std::ptr::null_mut()) }
            != SsmlpStatus::Ok
        {
            c.soil = SsmlpSoil {
                shear_modulus_pa: i.value(1e4, 1e10),
                poisson_ratio: i.value(-0.5, 0.49),
                density_kg_m3: i.value(100.0, 4000.0),
                hysteretic_damping: i.value(0.0, 0.5),
            };
        }
        c.length_m = i.value(0.0, l);
        c.breadth_m = i.value(0.0, b);
        c.embedment_m = i.value(0.0, 5.0);
        c.x_m = i.value(-l, l);
        c.y_m = i.value(-b, b);
        c.z_m = i.value(-1.0, d);
        c.static_reaction_n = i.value(-1.0, 1e8);
        c.static_reaction_x_m = c.x_m + i.value(-1.0, 1.0) * c.length_m;
    }
    cond.draft_aft_m = i.value(0.0, 1.5) * t;
    cond.draft_fwd_m = i.value(0.0, 1.5) * t;
    cond.reference_x_m = i.value(-l, l);
    cond.reference_height_m = i.value(-d, d);
    cond.roll_damping_fraction = if i.u8() < 60 { i.value(0.0, 1.0) } else { 0.0 };
    cond.n_multipoles = if i.u8() < 30 { i.count(70) as u32 } else { 0 };
    // Either section method (now and then an unknown code), a depth (now and then below the
    // draft), a smallest gap and a shelf.
    cond.sections = match i.u8() {
        0..=9 => u32::from(i.u8()),
        10..=127 => SSMLP_SECTIONS_LEWIS,
        _ => SSMLP_SECTIONS_CLOSE_FIT,
    };
    if i.u8() < 100 {
        cond.env.water_depth_m = i.value(0.5, 3.0) * t;
    }
    cond.min_gap_m = if i.u8() < 60 { i.value(-0.1, 0.5) * t } else { 0.0 };
    if i.u8() < 60 {
        cond.shelf_aft_x_m = i.value(-l, l);
        cond.shelf_fwd_x_m = cond.shelf_aft_x_m + i.value(-1.0, l);
    }
    cond.body.mass_kg *= i.value(0.5, 2.0);
    let nw = 1 + i.count(1);
    let nh = 1 + i.count(1);
    let omegas: Vec<f64> = (0..nw).map(|_| i.value(0.01, 6.0)).collect();
    let heads: Vec<f64> = (0..nh).map(|_| i.value(-7.0, 7.0)).collect();
    let need = nw * nh;
    let cap = need - usize::from(i.u8() < 20);
    let mut hydro: Vec<SsmlpHydrodynamics> = vec![unsafe { std::mem::zeroed() }; need];
    let mut len = 0;
    let grid = SsmlpWaveGrid {
        omegas_rad_s: omegas.as_ptr(),
        n_omegas: nw,
        headings_rad: heads.as_ptr(),
        n_headings: nh,
    };
    let no_record = SsmlpWaveRecord {
        strips: null_mut(),
        n_strips: 0,
        forces: null_mut(),
        n_forces: 0,
    };
    if unsafe {
        ssmlp_wave_hydrodynamics(
            &*hull,
            &cond,
            &grid,
            &mut **ws,
            hydro.as_mut_ptr(),
            cap,
            &mut len,
            std::ptr::null(),
            &mut diag,
        )
    } != SsmlpStatus::Ok
    {
        return;
    }
    for h in &hydro {
        assert!(h
            .added_mass
            .iter()
            .chain(h.damping.iter())
            .flatten()
            .all(|v| v.is_finite()));
        assert!(h.exciting.iter().all(ok));
    }
    let mut resp: Vec<SsmlpResponse> = vec![unsafe { std::mem::zeroed() }; need];
    if unsafe {
        ssmlp_wave_responses(
            &*hull,
            &cond,
            &grid,
            hydro.as_ptr(),
            resp.as_mut_ptr(),
            need,
            &mut len,
            &mut diag,
        )
    } != SsmlpStatus::Ok
    {
        return;
    }
    for r in &resp {
        assert!(
            r.motion.iter().all(ok)
                && r.contact_force.iter().flatten().all(ok)
                && r.rcond.is_finite()
        );
    }
    let mut g = [SsmlpComplex::default(); 6];
    if unsafe {
        ssmlp_wave_motion_at(
            &*hull,
            &cond,
            &resp[0],
            i.value(-l, l),
            i.value(-b, b),
            i.value(0.0, d),
            g.as_mut_ptr(),
            std::ptr::null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        assert!(g.iter().all(ok));
    }
    let mut loads: Vec<SsmlpSectionalLoads> = vec![unsafe { std::mem::zeroed() }; need];
    if unsafe {
        ssmlp_wave_loads(
            &*hull,
            &*loading,
            &cond,
            &SsmlpWaveSweep {
                grid,
                hydro: hydro.as_ptr(),
                responses: resp.as_ptr(),
                record: no_record,
            },
            i.value(-d, 2.0 * d),
            &mut **ws,
            loads.as_mut_ptr(),
            need,
            &mut len,
            null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        for x in &loads {
            assert!(x
                .vertical_shear
                .iter()
                .chain(x.vertical_moment.iter())
                .chain(x.horizontal_shear.iter())
                .chain(x.horizontal_moment.iter())
                .chain(x.torsion.iter())
                .all(ok));
            assert!(x.closure.iter().all(|v| v.is_finite()));
        }
    }
    // The recorded path: the sweep with its record (sometimes too short), then the loads
    // from the record (sometimes of the wrong length): a status or finite loads.
    let (mut ls, mut lf) = (0, 0);
    if unsafe {
        ssmlp_wave_record_lengths(
            hull.n_stations as usize,
            nw,
            nh,
            &mut ls,
            &mut lf,
            std::ptr::null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        let mut strips = vec![SsmlpStripRecord::default(); ls];
        let mut forces = vec![SsmlpStationForce::default(); lf];
        let short = usize::from(i.u8() < 20);
        let mut hydro_rec: Vec<SsmlpHydrodynamics> = vec![unsafe { std::mem::zeroed() }; need];
        if unsafe {
            ssmlp_wave_hydrodynamics(
                &*hull,
                &cond,
                &grid,
                &mut **ws,
                hydro_rec.as_mut_ptr(),
                need,
                &mut len,
                &SsmlpWaveRecord {
                    strips: strips.as_mut_ptr(),
                    n_strips: ls - short.min(ls),
                    forces: forces.as_mut_ptr(),
                    n_forces: lf,
                },
                null_mut(),
            )
        } == SsmlpStatus::Ok
        {
            let wrong = usize::from(i.u8() < 20);
            let mut fast: Vec<SsmlpSectionalLoads> = vec![unsafe { std::mem::zeroed() }; need];
            if unsafe {
                ssmlp_wave_loads(
                    &*hull,
                    &*loading,
                    &cond,
                    &SsmlpWaveSweep {
                        grid,
                        hydro: hydro_rec.as_ptr(),
                        responses: resp.as_ptr(),
                        record: SsmlpWaveRecord {
                            strips: strips.as_mut_ptr(),
                            n_strips: ls,
                            forces: forces.as_mut_ptr(),
                            n_forces: lf - wrong.min(lf),
                        },
                    },
                    i.value(-d, 2.0 * d),
                    null_mut(),
                    fast.as_mut_ptr(),
                    need,
                    &mut len,
                    null_mut(),
                )
            } == SsmlpStatus::Ok
            {
                for x in &fast {
                    assert!(x.vertical_moment.iter().chain(x.torsion.iter()).all(ok));
                    assert!(x.closure.iter().all(|v| v.is_finite()));
                }
            }
        }
    }
    let mut gc: SsmlpCondition = unsafe { std::mem::zeroed() };
    let eq = SsmlpEquilibrium {
        reaction_n: i.value(0.0, 1e7),
        reaction_x_m: i.value(-l, l),
        patch_length_m: i.value(0.0, l),
        patch_breadth_m: i.value(0.0, b),
        patch_embedment_m: i.value(0.0, 4.0),
        patch_x_m: i.value(-l, l),
        ..Default::default()
    };
    let soil = cond.contacts[0].soil;
    let numbers = |c: &SsmlpCondition| {
        let mut v = vec![
            c.draft_aft_m,
            c.draft_fwd_m,
            c.reference_x_m,
            c.reference_height_m,
            c.body.mass_kg,
            c.body.cog_x_m,
            c.body.cog_z_m,
            c.body.gyradius_roll_m,
            c.body.gyradius_pitch_m,
            c.body.gyradius_yaw_m,
        ];
        for k in &c.contacts[..(c.n_contacts as usize).min(c.contacts.len())] {
            v.extend([
                k.length_m,
                k.breadth_m,
                k.embedment_m,
                k.x_m,
                k.y_m,
                k.z_m,
                k.static_reaction_n,
                k.static_reaction_x_m,
            ]);
        }
        v
    };
    let before = numbers(&gc);
    let st = unsafe {
        ssmlp_condition_grounded(&*hull, &*loading, &env, &eq, &soil, &mut gc, &mut diag)
    };
    ssmlp_fuzz::ok_finite_or_untouched("condition_grounded", st, &before, &numbers(&gc));
});
