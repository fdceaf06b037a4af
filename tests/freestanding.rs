//! The static library needs nothing from libc: a program with no libc, its own mem*
//! routines and `_start`, links it and runs the soil impedance and the LU solve (c-abi.md §2
//! item 5). Linux x86_64, aarch64 and armv7 only (raw syscalls).

mod common;
use common::*;
use std::process::Command;

#[test]
#[cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64", target_arch = "arm")
))]
fn freestanding_program_links_and_runs_without_libc() {
    let exe = out_dir().join("freestanding");
    let out = Command::new(cc())
        .args([
            "-std=gnu99",
            "-O2",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-ffreestanding",
            "-fno-builtin",
            "-fno-stack-protector",
            "-nostdlib",
            "-static",
            "-Wl,--gc-sections",
            "-I",
        ])
        .arg(root().join("include"))
        .arg(root().join("tests/c/freestanding.c"))
        .arg(staticlib())
        .arg("-lgcc")
        .arg("-o")
        .arg(&exe)
        .output()
        .expect("run cc");
    assert!(
        out.status.success(),
        "link failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = run(&mut Command::new(&exe));
    assert!(stdout.contains("freestanding k33_kip_ft=2273"), "{stdout}");
    assert!(stdout.contains("freestanding lu6=ok"), "{stdout}");
    // The full analysis, waves included, without libc: the program checks its own numbers
    // (exit code above) and prints them.
    assert!(
        stdout.contains("freestanding waves heave_sq_e12="),
        "{stdout}"
    );
}
