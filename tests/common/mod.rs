//! Shared helpers for the tests that build and run the C examples: the static library, the
//! compiler invocation, and `key=value` output parsing.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The workspace root.
pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The release (LTO, panic = abort) static library: `$SSMLP_STATICLIB` when `.ci/run` built
/// it, otherwise built here by a nested cargo into `target/capi`.
pub fn staticlib() -> &'static Path {
    static LIB: OnceLock<PathBuf> = OnceLock::new();
    LIB.get_or_init(|| {
        if let Some(p) = std::env::var_os("SSMLP_STATICLIB") {
            let p = PathBuf::from(p);
            assert!(
                p.is_file(),
                "SSMLP_STATICLIB={} does not exist",
                p.display()
            );
            return p;
        }
        let target_dir = root().join("target").join("capi");
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = Command::new(cargo)
            .current_dir(root())
            .args([
                "rustc",
                "-p",
                "ssmlp-ffi",
                "--profile",
                "release-lto",
                "--features",
                "panic-handler",
                "--crate-type",
                "staticlib",
                "--target-dir",
            ])
            .arg(&target_dir)
            .status()
            .expect("run cargo to build the static library");
        assert!(status.success(), "building the static library failed");
        target_dir.join("release-lto").join("libssmlp_ffi.a")
    })
}

/// The variable that turns every skipped check into a failure (CI sets it: nothing may go
/// unchecked where CI runs).
pub const REQUIRE_TOOLS: &str = "SSMLP_REQUIRE_TOOLS";

/// Whether the optional tool `program` runs (`program --version`). When it does not, the
/// test says so loudly on stderr (`SKIPPED: <program> not found: <what> is not checked`)
/// and skips that check, or fails when [`REQUIRE_TOOLS`] is set.
pub fn have_tool(program: &str, what: &str) -> bool {
    let ok = Command::new(program)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var_os(REQUIRE_TOOLS).is_none(),
            "{program} not found and {REQUIRE_TOOLS} is set: {what} must be checked here"
        );
        // Straight to the process's stderr: the test harness captures `eprintln!` of a
        // passing test, and a skip must be seen.
        use std::io::Write as _;
        let _ = writeln!(
            std::io::stderr().lock(),
            "SKIPPED: {program} not found: {what} is not checked"
        );
    }
    ok
}

/// The C compiler: `$CC` or `cc`.
pub fn cc() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".into())
}

/// Where test binaries go.
pub fn out_dir() -> PathBuf {
    let d = root().join("target").join("c-examples");
    std::fs::create_dir_all(&d).expect("create target/c-examples");
    d
}

/// The source of C program `name`: an example of `c-examples/`, or a program the tests build
/// for themselves in `tests/c/` (the ABI layout probe, the bit-exact printout, the
/// freestanding link, the stack painter, the threads).
pub fn c_source(name: &str) -> PathBuf {
    let example = root().join("c-examples").join(name);
    if example.exists() {
        example
    } else {
        root().join("tests/c").join(name)
    }
}

/// Compile C program `name` ([`c_source`]; with `-std=c99 -Wall -Wextra -Werror -pedantic`)
/// plus `extra` flags into `target/c-examples/<stem><suffix>`, linked with the static library.
pub fn build_c(name: &str, suffix: &str, extra: &[&str]) -> PathBuf {
    let src = c_source(name);
    let stem = Path::new(name)
        .file_stem()
        .unwrap()
        .to_string_lossy()
        .to_string();
    let exe = out_dir().join(format!("{stem}{suffix}"));
    let out = Command::new(cc())
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-O1",
        ])
        .args(extra)
        .arg("-I")
        .arg(root().join("include"))
        .arg(&src)
        .arg(staticlib())
        .arg("-lm")
        .arg("-o")
        .arg(&exe)
        .output()
        .expect("run the C compiler");
    assert!(
        out.status.success(),
        "compiling {name} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    exe
}

/// Run a program and return its stdout; fails the test on a non-zero exit.
pub fn run(cmd: &mut Command) -> String {
    let out = cmd.output().expect("run the program");
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\nstdout:\n{}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

/// Build and run a C example three ways — plain, with AddressSanitizer and UBSan, and under
/// valgrind (`--error-exitcode=1`) — and check that all three print the same; returns it.
pub fn run_c_example_checked(name: &str) -> String {
    run_c_example_checked_with(name, &[])
}

/// [`run_c_example_checked`] with command-line arguments.
pub fn run_c_example_checked_with(name: &str, args: &[&str]) -> String {
    let plain = build_c(name, "", &[]);
    let output = run(Command::new(&plain).args(args));
    let asan = build_c(
        name,
        "-asan",
        &[
            "-fsanitize=address,undefined",
            "-fno-sanitize-recover=all",
            "-fno-omit-frame-pointer",
        ],
    );
    let sanitized = run(Command::new(&asan)
        .args(args)
        .env("ASAN_OPTIONS", "detect_leaks=1"));
    assert_eq!(
        output, sanitized,
        "{name}: sanitized build printed something else"
    );
    if have_tool("valgrind", &format!("{name} under valgrind")) {
        let under = run(Command::new("valgrind")
            .args(["-q", "--error-exitcode=1"])
            .arg(&plain)
            .args(args));
        assert_eq!(output, under, "{name}: output under valgrind differs");
    }
    output
}

/// One output line's `key=value` pairs (values may be "quoted").
pub fn fields(line: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    let mut rest = line.trim();
    while let Some(eq) = rest.find('=') {
        // Bare words before the key (labels such as `bad_input`) are kept with no value.
        let mut words: Vec<&str> = rest[..eq].split_whitespace().collect();
        let key = words.pop().unwrap_or_default().to_string();
        for w in words {
            map.insert(w.to_string(), String::new());
        }
        let after = &rest[eq + 1..];
        let (value, next) = if let Some(q) = after.strip_prefix('"') {
            let end = q.find('"').expect("closing quote");
            (q[..end].to_string(), &q[end + 1..])
        } else {
            let end = after.find(' ').unwrap_or(after.len());
            (after[..end].to_string(), &after[end..])
        };
        map.insert(key, value);
        rest = next.trim_start();
    }
    map
}

/// A numeric field.
pub fn num(map: &BTreeMap<String, String>, key: &str) -> f64 {
    map.get(key)
        .unwrap_or_else(|| panic!("no {key} in {map:?}"))
        .parse()
        .unwrap_or_else(|_| panic!("{key} is not a number in {map:?}"))
}

/// Relative agreement at `sig` significant figures of the printed reference value `b`.
pub fn at_sig(a: f64, b: f64, sig: i32) -> bool {
    let e = b.abs().log10().floor();
    (a - b).abs() <= 0.5 * 10f64.powf(e - f64::from(sig - 1)) * (1.0 + 1e-9)
}

/// The C ABI's default environment (sea water, standard gravity, deep).
pub fn abi_env() -> ssmlp_ffi::SsmlpEnvironment {
    let mut e = ssmlp_ffi::SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    // SAFETY: `e` is a live local.
    let st = unsafe { ssmlp_ffi::ssmlp_environment_default(&mut e, std::ptr::null_mut()) };
    assert_eq!(st, ssmlp_ffi::SsmlpStatus::Ok);
    e
}

/// The paper's box barge through the C ABI (177.15 × 59.06 × 13.153 ft, `n_stations`
/// stations) with a uniform loading of its displacement at 8.98 ft, KG 6.58 ft.
pub fn abi_barge(n_stations: usize) -> (Box<ssmlp_ffi::SsmlpHull>, Box<ssmlp_ffi::SsmlpLoading>) {
    use ssmlp_ffi::*;
    const FT: f64 = 0.3048;
    let e = abi_env();
    // SAFETY: all-zero bytes are valid for these plain-number structs.
    let mut hull: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    // SAFETY: `hull` is live and writable.
    let st = unsafe {
        ssmlp_hull_box(
            177.15 * FT,
            59.06 * FT,
            13.153 * FT,
            n_stations,
            &mut *hull,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    // SAFETY: as above.
    let mut loading: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
    let gyr = [6.3, 13.5, 13.5];
    let t = 8.98 * FT;
    // SAFETY: live locals of the right sizes.
    let st = unsafe {
        ssmlp_loading_displacement(
            &*hull,
            &e,
            t,
            t,
            1,
            6.58 * FT,
            gyr.as_ptr(),
            &mut *loading,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    (hull, loading)
}

/// A zeroed `T` built on the heap, never on the stack (the C ABI's workspaces are several
/// megabytes; a test thread has 2 MB).
///
/// # Safety
/// `T` must be valid as all-zero bytes (the C ABI's plain structs are).
pub unsafe fn heap_zeroed<T>() -> Box<T> {
    let layout = std::alloc::Layout::new::<T>();
    assert!(layout.size() > 0);
    // SAFETY: the layout has a non-zero size; the caller vouches that zero bytes are a T.
    unsafe {
        let p = std::alloc::alloc_zeroed(layout).cast::<T>();
        if p.is_null() {
            std::alloc::handle_alloc_error(layout);
        }
        Box::from_raw(p)
    }
}
