//! Measured claims about running where it must:
//! peak stack of each C entry point by a painted stack, the whole pipeline on a 64 KiB
//! thread, reentrancy from eight C threads, and a C++ caller.

mod common;
use common::*;
use std::process::Command;

#[test]
fn stack_use_is_measured_and_the_pipeline_fits_64_kib() {
    // Plain build only: sanitizers and valgrind do not support user-provided thread stacks.
    let exe = build_c("stack_usage.c", "", &[]);
    let out = run(&mut Command::new(&exe));
    print!("{out}");
    let lines: Vec<_> = out.lines().map(fields).collect();
    let entry = |name: &str| {
        let m = lines
            .iter()
            .find(|m| m.get("entry").map(String::as_str) == Some(name))
            .unwrap_or_else(|| panic!("no {name}"));
        num(m, "stack_bytes")
    };
    let base = entry("thread_baseline");
    for name in [
        "soil_impedance",
        "lu6_solve",
        "equilibrium_and_still_water_loads",
        "tide_reaction",
        "surge_damping",
    ] {
        assert!(
            entry(name) - base < 16.0 * 1024.0,
            "{name}: {} bytes",
            entry(name) - base
        );
    }
    assert!(entry("section_coefficients_n60") - base < 56.0 * 1024.0);
    // The wave stage keeps its workspace and bulk outputs in the caller's memory; what is
    // left on the stack is per-section scratch (the test prints it).
    for name in [
        "wave_hydrodynamics",
        "wave_responses_and_motion_at",
        "wave_loads",
        "wave_recorded_sweep_and_loads",
        "spectra_statistics_and_design_hs",
        "wave_condition_and_workspace",
    ] {
        assert!(
            entry(name) - base < 48.0 * 1024.0,
            "{name}: {} bytes",
            entry(name) - base
        );
    }
    let status = lines
        .iter()
        .find(|m| m.contains_key("simulation_status"))
        .unwrap();
    assert_eq!(
        status["simulation_status"], "0",
        "the measured calls succeeded"
    );
    // The time domain: building a model keeps its scratch, the wave stage's workspace and
    // the model in the caller's memory, and the stack holds what one section and
    // one load case need on top of the build's own bookkeeping; a simulation's state is the
    // caller's too, so stepping needs little.
    assert!(
        entry("simulation_model_build") - base < 56.0 * 1024.0,
        "{}",
        entry("simulation_model_build") - base
    );
    assert!(
        entry("simulation_init_step_results") - base < 16.0 * 1024.0,
        "{}",
        entry("simulation_init_step_results") - base
    );
    let small = lines
        .iter()
        .find(|m| m.contains_key("small_stack"))
        .unwrap();
    assert!(
        num(small, "peak") > 0.0 && num(small, "peak") < 65536.0,
        "{small:?}"
    );
}

#[test]
fn eight_threads_give_the_serial_results() {
    let out = run_c_example_checked("threads.c");
    let m = fields(out.lines().next().unwrap());
    assert_eq!(m["threads"], "8");
    assert_eq!(m["mismatches"], "0");
    assert_eq!(m["wave_failures"], "0");
}

#[test]
fn a_cpp_caller_links_through_the_header() {
    let exe = out_dir().join("soil_impedance_cpp");
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "g++".into());
    if !common::have_tool(&cxx, "the C++ example") {
        return;
    }
    let o = Command::new(cxx)
        .args([
            "-std=c++17",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-I",
        ])
        .arg(root().join("include"))
        .arg(root().join("c-examples/soil_impedance_cpp.cpp"))
        .arg(staticlib())
        .arg("-o")
        .arg(&exe)
        .output()
        .expect("run g++");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m = fields(run(&mut Command::new(&exe)).trim());
    assert_eq!(m["status"], "0");
    assert!(at_sig(num(&m, "k33_kip_ft"), 2.2740e5, 5));
    assert_eq!(m["lu_status"], "0");
    // K x = K e3 has the solution e3 (heave only).
    assert!((num(&m, "x3") - 1.0).abs() < 1e-9);
    assert_eq!(m["name"], "SSMLP_STATUS_OK");
}
