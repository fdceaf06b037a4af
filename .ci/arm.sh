#!/usr/bin/env bash
# ARM Linux proof (docs/embedded.md, recipe A): cross-build the static library for aarch64 and
# armv7hf with Debian's rustc-web (scripts/cross.sh), run the core's unit tests under qemu-user,
# link the C examples with the cross gcc, run them under qemu and compare their output with
# the x86_64 run; then the panic-never build, and the library as scripts/install-c-library.sh
# installs it for the triple, linked with pkg-config only.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=../scripts/cross.sh
. scripts/cross.sh
cross_prepare aarch64-unknown-linux-gnu armv7-unknown-linux-gnueabihf
/usr/bin/rustc --version

examples=(bits soil_impedance section_coefficients section_close_fit barge_aground barge_free_floating tanker_aground abi_layout)
# An example of c-examples/, or a program of the tests (tests/c/: bits, abi_layout).
src_of() { if [ -f "c-examples/$1.c" ]; then echo "c-examples/$1.c"; else echo "tests/c/$1.c"; fi; }
mkdir -p target/arm
# Reference outputs on x86_64 (the same release-lto library the tests use).
cargo rustc -p ssmlp-ffi --locked --profile release-lto --features panic-handler --crate-type staticlib -q
for e in "${examples[@]}"; do
  # -ffp-contract=off: the examples' own arithmetic (a heading in radians, say) must not be
  # fused into FMAs on one side only, or the inputs the library sees differ by an ulp.
  cc -O2 -ffp-contract=off -Iinclude "$(src_of "$e")" target/release-lto/libssmlp_ffi.a -lm -o "target/arm/$e-x86_64"
  "target/arm/$e-x86_64" > "target/arm/$e-x86_64.txt"
done

for pair in "aarch64-unknown-linux-gnu aarch64-linux-gnu qemu-aarch64" \
            "armv7-unknown-linux-gnueabihf arm-linux-gnueabihf qemu-arm"; do
  set -- $pair
  triple=$1; prefix=$2; qemu=$3
  cross_env "$triple"
  echo "=== $triple: core tests under $qemu"
  t0=$(date +%s)
  # The core's unit tests (its integration tests in core/tests/ run natively: under
  # emulation their time-domain records would take most of CI's budget; the C examples below
  # compare ARM with x86_64 on the whole pipeline).
  cross_cargo test -p ssmlp-core --lib --locked --target "$triple" --no-run -q
  t1=$(date +%s)
  set +e
  cross_cargo test -p ssmlp-core --lib --locked --target "$triple" -q > "target/arm/test-$triple.log" 2>&1
  rc=$?
  set -e
  echo "built in $((t1 - t0)) s, ran in $(($(date +%s) - t1)) s"
  grep -E '^test result|FAILED|panicked' "target/arm/test-$triple.log" || true
  [ "$rc" -eq 0 ] || { tail -40 "target/arm/test-$triple.log"; echo "FAIL: core tests on $triple" >&2; exit 1; }
  echo "=== $triple: static library and C examples"
  t0=$(date +%s)
  cross_cargo rustc -p ssmlp-ffi --locked --profile release-lto --features panic-handler \
      --crate-type staticlib --target "$triple" -q
  echo "library built in $(($(date +%s) - t0)) s"
  lib=target/debian/$triple/release-lto/libssmlp_ffi.a
  for e in "${examples[@]}"; do
    # libm before the library: on armv7 Rust's compiler_builtins also defines sqrt (with
    # unwind tables that want rust_eh_personality), and the first archive that defines a
    # symbol wins.
    "$prefix-gcc" -O2 -ffp-contract=off -Iinclude "$(src_of "$e")" -lm "$lib" -lm -o "target/arm/$e-$triple"
    t0=$(date +%s)
    "$qemu" -L "/usr/$prefix" "target/arm/$e-$triple" > "target/arm/$e-$triple.txt"
    t=$(($(date +%s) - t0))
    # abi_layout prints sizes and offsets, which differ on 32-bit ARM by design; all the
    # numerical examples must print exactly what x86_64 prints (bits.c prints every result
    # with %a, so for it "identical" means bit-identical).
    if [ "$e" != abi_layout ]; then
      if cmp -s "target/arm/$e-x86_64.txt" "target/arm/$e-$triple.txt"; then
        echo "$e: output identical to x86_64 ($(wc -l < "target/arm/$e-$triple.txt") lines, $t s)"
      else
        diff "target/arm/$e-x86_64.txt" "target/arm/$e-$triple.txt" | sed -n 1,20p || true
        echo "FAIL: $e on $triple differs from x86_64" >&2
        exit 1
      fi
    fi
  done
  echo "=== $triple: no panic path in the library"
  cross_panic_never "$triple"
  echo "=== $triple: installed as a C library, an example built with pkg-config only"
  xprefix=$(mktemp -d)
  bash scripts/install-c-library.sh --target "$triple" --prefix "$xprefix" | tail -1
  pc="PKG_CONFIG_PATH=$xprefix/lib/pkgconfig pkg-config"
  # shellcheck disable=SC2046
  "$prefix-gcc" -std=c99 -O2 -ffp-contract=off -Wall -Wextra -Werror c-examples/barge_aground.c \
      $(env $pc --cflags --libs ssmlp) -lm -o "target/arm/installed-$triple"
  # shellcheck disable=SC2046
  "$prefix-gcc" -std=c99 -O2 -ffp-contract=off -Wall -Wextra -Werror c-examples/barge_aground.c \
      $(env $pc --cflags ssmlp) -lm "$xprefix/lib/libssmlp.a" -lm -o "target/arm/installed-static-$triple"
  "$qemu" -L "/usr/$prefix" -E "LD_LIBRARY_PATH=$xprefix/lib" "target/arm/installed-$triple" \
      > "target/arm/installed-$triple.txt"
  "$qemu" -L "/usr/$prefix" "target/arm/installed-static-$triple" > "target/arm/installed-static-$triple.txt"
  for kind in installed installed-static; do
    cmp -s "target/arm/barge_aground-x86_64.txt" "target/arm/$kind-$triple.txt" || \
      { echo "FAIL: $kind barge_aground on $triple differs from x86_64" >&2; exit 1; }
  done
  needs=$("$prefix-readelf" -d "target/arm/installed-$triple")
  grep -q 'NEEDED.*libssmlp.so.2' <<<"$needs" || { echo "FAIL: not linked to libssmlp.so" >&2; exit 1; }
  # On 32-bit ARM the unwind index of the precompiled compiler_builtins names the EHABI
  # personality routines; nothing ever unwinds (panic = abort, and no panic path), and
  # libgcc, which gcc links into every program, defines them.
  for sym in $(nm -D --undefined-only "$xprefix/lib/libssmlp.so" | awk '$1 == "U" {print $2}'); do
    case "$sym" in
      memcpy|memmove|memset|memcmp|bcmp) ;;
      __aeabi_unwind_cpp_pr[012]) [ "$triple" = armv7-unknown-linux-gnueabihf ] || { echo "FAIL: libssmlp.so on $triple needs $sym" >&2; exit 1; } ;;
      *) echo "FAIL: libssmlp.so on $triple needs $sym" >&2; exit 1 ;;
    esac
  done
  echo "installed library: shared and static builds print what x86_64 prints; the .so needs only mem* (and on armv7 libgcc's EHABI personality names)"
  rm -rf "$xprefix"
done
echo "arm: all examples identical"
