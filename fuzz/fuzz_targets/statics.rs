//! Hulls, loading, hydrostatics, grounding and the salvage sums: random hulls from arrays,
//! box and ship forms, every bit pattern in the scalars, short buffers.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ssmlp_ffi::*;
use ssmlp_fuzz::{finite, ok_finite_or_untouched, Input};
use std::ptr::null_mut;

fuzz_target!(|data: &[u8]| {
    let mut i = Input::bytes(data);
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    unsafe { ssmlp_environment_default(&mut env, std::ptr::null_mut()) };
    let mut hull: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    let (l, b, d) = (i.value(1.0, 300.0), i.value(1.0, 50.0), i.value(1.0, 30.0));
    let ok = match i.u8() % 3 {
        0 => unsafe { ssmlp_hull_box(l, b, d, i.count(70), &mut *hull, std::ptr::null_mut()) },
        1 => unsafe {
            ssmlp_hull_ship_form(
                l,
                b,
                d,
                i.value(0.1, 1.0) * d,
                i.value(0.4, 1.0),
                i.value(0.5, 1.0),
                i.value(0.8, 1.0),
                i.count(70),
                &mut *hull,
                std::ptr::null_mut(),
            )
        },
        _ => {
            let n = i.count(20);
            let mut x0 = -0.5 * l;
            let x: Vec<f64> = (0..n)
                .map(|_| {
                    x0 += i.value(-1.0, 20.0);
                    x0
                })
                .collect();
            let np: Vec<usize> = (0..n).map(|_| 1 + i.count(4)).collect();
            let total: usize = np.iter().sum();
            let z: Vec<f64> = (0..total)
                .map(|k| d * (k % 5) as f64 / 4.0 + i.value(-0.1, 0.1))
                .collect();
            let y: Vec<f64> = (0..total).map(|_| i.value(-0.1, 25.0)).collect();
            unsafe {
                ssmlp_hull_from_arrays(
                    x.as_ptr(),
                    np.as_ptr(),
                    n,
                    z.as_ptr(),
                    y.as_ptr(),
                    -0.5 * l,
                    x0,
                    d,
                    &mut *hull,
                    null_mut(),
                )
            }
        }
    };
    if ok != SsmlpStatus::Ok {
        return;
    }
    let t = i.value(0.0, 1.0) * d;
    let mut shape = SsmlpSectionShape {
        beam_m: 0.0,
        draft_m: 0.0,
        area_m2: 0.0,
    };
    if unsafe { ssmlp_hull_section(&*hull, i.count(70), t, &mut shape, std::ptr::null_mut()) }
        == SsmlpStatus::Ok
    {
        assert!(finite(&[shape.beam_m, shape.draft_m, shape.area_m2]));
    }
    let mut hs: SsmlpHydrostatics = Default::default();
    if unsafe {
        ssmlp_hydrostatics(
            &*hull,
            &env,
            t,
            i.value(0.0, 1.0) * d,
            &mut hs,
            std::ptr::null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        assert!(
            finite(&[hs.volume_m3, hs.lcb_m, hs.vcb_m, hs.i_l_m4, hs.km_t_m])
                || hs.volume_m3 == 0.0
        );
    }
    let gyr = [i.value(0.0, b), i.value(0.0, l), i.value(0.0, l)];
    let mut loading: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
    let st = match i.u8() % 2 {
        0 => unsafe {
            ssmlp_loading_displacement(
                &*hull,
                &env,
                t,
                t,
                i.count(1) as i32,
                i.value(0.0, d),
                gyr.as_ptr(),
                &mut *loading,
                std::ptr::null_mut(),
            )
        },
        _ => unsafe {
            ssmlp_loading_uniform(
                &*hull,
                i.value(1e3, 1e8),
                i.value(0.0, d),
                gyr.as_ptr(),
                &mut *loading,
                std::ptr::null_mut(),
            )
        },
    };
    if st != SsmlpStatus::Ok {
        return;
    }
    let copy = *loading;
    let st = unsafe {
        ssmlp_loading_add_item(
            &*hull,
            &copy,
            i.value(-1e6, 1e6),
            i.value(-l, l),
            i.value(-l, l),
            &mut *loading,
            std::ptr::null_mut(),
        )
    };
    let numbers = |l: &SsmlpLoading| {
        let mut v = l.mass_per_length_kg_m.to_vec();
        v.extend([
            l.kg_m,
            l.gyradius_roll_m,
            l.gyradius_pitch_m,
            l.gyradius_yaw_m,
        ]);
        v
    };
    ok_finite_or_untouched("loading_add_item", st, &numbers(&copy), &numbers(&loading));
    let (mut ta, mut tf) = (0.0, 0.0);
    if unsafe {
        ssmlp_free_floating(
            &*hull,
            &*loading,
            &env,
            &mut ta,
            &mut tf,
            std::ptr::null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        assert!(finite(&[ta, tf]));
    }
    let g = SsmlpGrounding {
        scenario: i.code(3),
        observation: i.code(1),
        x1_m: i.value(-0.5 * l, 0.5 * l),
        x2_m: i.value(-0.5 * l, 0.5 * l),
        contact_length_m: i.value(0.0, 0.3 * l),
        contact_breadth_m: i.value(0.0, b),
        embedment_m: i.value(0.0, 3.0),
        draft_aft_m: i.value(0.0, d),
        draft_fwd_m: i.value(0.0, d),
        depth1_m: i.value(0.0, d),
        depth2_m: i.value(0.0, d),
    };
    let (mut r, mut x) = (-7.0, -7.0);
    let st = unsafe {
        ssmlp_lost_buoyancy(
            &*hull,
            &*loading,
            &env,
            g.draft_aft_m,
            g.draft_fwd_m,
            &mut r,
            &mut x,
            std::ptr::null_mut(),
        )
    };
    ok_finite_or_untouched("lost_buoyancy", st, &[-7.0, -7.0], &[r, x]);
    let mut eq = SsmlpEquilibrium::default();
    let mut diag = SsmlpDiagnostics::default();
    if unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &env, &g, &mut eq, &mut diag) }
        == SsmlpStatus::Ok
    {
        assert!(finite(&[
            eq.reaction_n,
            eq.reaction_x_m,
            eq.patch_length_m,
            eq.patch_breadth_m
        ]));
        let cap = i.count(70);
        let (mut sh, mut mo) = (vec![0.0; cap.max(1)], vec![0.0; cap.max(1)]);
        let mut n = 0usize;
        let mut closure = [0.0; 2];
        if unsafe {
            ssmlp_still_water_loads(
                &*hull,
                &*loading,
                &env,
                &eq,
                sh.as_mut_ptr(),
                mo.as_mut_ptr(),
                cap,
                &mut n,
                closure.as_mut_ptr(),
                std::ptr::null_mut(),
            )
        } == SsmlpStatus::Ok
        {
            assert!(finite(&sh[..n]) && finite(&mo[..n]));
        }
        let mut s = SsmlpStabilityAground::default();
        let st =
            unsafe { ssmlp_stability_aground(&eq, i.value(0.0, d), &mut s, std::ptr::null_mut()) };
        ok_finite_or_untouched(
            "stability_aground",
            st,
            &[0.0; 4],
            &[
                s.kg_virtual_m,
                s.gm_virtual_m,
                s.gm_virtual_km_m,
                s.righting_per_rad_nm,
            ],
        );
        let rises: Vec<f64> = (0..i.count(8)).map(|_| i.value(-3.0, 3.0)).collect();
        let mut out = vec![-7.0; rises.len().max(1)];
        let mut refloat = -7.0;
        let st = unsafe {
            ssmlp_tide_reaction(
                &*hull,
                &*loading,
                &env,
                &g,
                rises.as_ptr(),
                rises.len(),
                out.as_mut_ptr(),
                &mut refloat,
                &mut diag,
            )
        };
        let mut got = out[..rises.len()].to_vec();
        got.push(refloat);
        ok_finite_or_untouched("tide_reaction", st, &vec![-7.0; rises.len() + 1], &got);
        let (mut dr, mut nx) = (-7.0, -7.0);
        let st = unsafe {
            ssmlp_lightering_change(
                &*hull,
                &*loading,
                &env,
                &g,
                i.value(-1e6, 1e6),
                i.value(-l, l),
                &mut dr,
                &mut nx,
                std::ptr::null_mut(),
            )
        };
        if st == SsmlpStatus::NoNeutralPoint {
            assert!(dr.is_finite() && nx == -7.0, "lightering_change: {dr} {nx}");
        } else {
            ok_finite_or_untouched("lightering_change", st, &[-7.0, -7.0], &[dr, nx]);
        }
    }
    let mut ff = SsmlpFreeingForce::default();
    if unsafe {
        ssmlp_freeing_force(
            i.value(0.0, 1e8),
            i.code(4),
            i.value(-1.0, 1.0),
            i.value(-0.2, 0.2),
            i.value(0.0, 1e5),
            i.value(0.0, 1e4),
            &mut ff,
            std::ptr::null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        assert!(finite(&[ff.total_n, ff.total_lt]));
    }
    let mut rb: SsmlpRuleBending = unsafe { std::mem::zeroed() };
    let st = unsafe { ssmlp_rule_bending(l, b, i.value(0.3, 1.1), &mut rb, std::ptr::null_mut()) };
    ok_finite_or_untouched(
        "rule_bending",
        st,
        &[0.0; 4],
        &[rb.c1, rb.wave_hog_nm, rb.wave_sag_nm, rb.still_water_hog_nm],
    );
    let cap = i.count(70);
    let mut m = vec![-7.0; cap.max(1)];
    let mut n = 0usize;
    let mut rr = -7.0;
    let st = unsafe {
        ssmlp_paik_pedersen(
            &*hull,
            &env,
            t,
            t,
            i.value(-l, l),
            i.value(-3.0, 3.0),
            m.as_mut_ptr(),
            cap,
            &mut n,
            &mut rr,
            std::ptr::null_mut(),
        )
    };
    if st == SsmlpStatus::Ok {
        assert!(n <= cap && finite(&m[..n]) && rr.is_finite());
    } else {
        assert!(
            rr == -7.0 && m.iter().all(|v| *v == -7.0),
            "paik_pedersen: {st:?}"
        );
    }
});
