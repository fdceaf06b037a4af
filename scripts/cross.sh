# The cross-compiling recipes (docs/embedded.md): sourced by scripts/install-c-library.sh,
# .ci/arm.sh and .ci/firmware.sh, so the library a C integrator installs for a target is
# built the way CI proves it. Debian's rustc-web builds every target (its ARM standard
# libraries unpacked into a private sysroot for the Linux ones; -Z build-std=core from
# rust-web-src for bare metal), so nothing is downloaded but Debian packages.
#
#   cross_prepare TRIPLE...   install what the triples need (apt, only what is missing) and,
#                             for the ARM Linux ones, unpack the sysroot
#   cross_env TRIPLE          export RUSTC and the target's flags, linker and qemu runner
#   cross_cargo ARGS...       Debian's cargo on its own target folder (target/debian, or
#                             $CROSS_TARGET_DIR)
#   cross_cc TRIPLE           the target's C compiler (empty for bare metal)
#   cross_panic_never TRIPLE  build the library with the panic-never handler for the triple
#                             (after cross_env) and fail if a panic path survives
#   CROSS_TRIPLES             the triples these recipes know

CROSS_TRIPLES="aarch64-unknown-linux-gnu armv7-unknown-linux-gnueabihf thumbv7em-none-eabihf"
CROSS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
CROSS_TOOLS=$CROSS_ROOT/target/cross-tools

# The Debian packages of a triple.
cross_packages() {
  case "$1" in
    aarch64-unknown-linux-gnu) echo rustc-web cargo-web gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user ;;
    armv7-unknown-linux-gnueabihf) echo rustc-web cargo-web gcc-arm-linux-gnueabihf libc6-dev-armhf-cross qemu-user ;;
    thumbv7em-none-eabihf) echo rustc-web cargo-web rust-web-src lld-22 ;;
    *) echo "cross.sh: unknown target $1 (known: $CROSS_TRIPLES)" >&2; return 2 ;;
  esac
}

# Debian's architecture of an ARM Linux triple (none for bare metal).
cross_debian_arch() {
  case "$1" in
    aarch64-unknown-linux-gnu) echo arm64 ;;
    armv7-unknown-linux-gnueabihf) echo armhf ;;
  esac
}

cross_cc() {
  case "$1" in
    aarch64-unknown-linux-gnu) echo aarch64-linux-gnu-gcc ;;
    armv7-unknown-linux-gnueabihf) echo arm-linux-gnueabihf-gcc ;;
  esac
}

cross_prepare() {
  local t p missing=() linux=0
  for t in "$@"; do
    for p in $(cross_packages "$t"); do
      dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
    done
    [ -z "$(cross_debian_arch "$t")" ] || linux=1
  done
  if [ "${#missing[@]}" -gt 0 ]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends $(printf '%s\n' "${missing[@]}" | sort -u)
  fi
  [ "$linux" -eq 0 ] || cross_sysroot
}

# Debian's standard library of rustc-web for both ARM architectures, unpacked (not installed:
# it would need the foreign architectures' whole dependency chain) into one sysroot that
# serves both Linux triples. Only this sysroot is replaced: the firmware's qemu shares
# target/cross-tools and may be running beside it.
cross_sysroot() {
  local v a f foreign
  v=$(dpkg-query -W -f='${Version}' rustc-web)
  [ "$(cat "$CROSS_TOOLS/xsysroot/.version" 2>/dev/null)" != "$v" ] || return 0
  foreign=$(dpkg --print-foreign-architectures)
  for a in arm64 armhf; do grep -qx "$a" <<<"$foreign" || dpkg --add-architecture "$a"; done
  apt-get update -qq
  rm -rf "$CROSS_TOOLS/xsysroot" "$CROSS_TOOLS/arm-debs" && mkdir -p "$CROSS_TOOLS/arm-debs"
  (cd "$CROSS_TOOLS/arm-debs" && apt-get download -qq "libstd-rust-web-dev:arm64=$v" "libstd-rust-web-dev:armhf=$v")
  for f in "$CROSS_TOOLS"/arm-debs/libstd-rust-web-dev_*.deb; do dpkg-deb -x "$f" "$CROSS_TOOLS/xsysroot"; done
  echo "$v" > "$CROSS_TOOLS/xsysroot/.version"
}

cross_env() {
  export RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc
  local sr=$CROSS_TOOLS/xsysroot/usr
  case "$1" in
    aarch64-unknown-linux-gnu)
      export RUSTDOCFLAGS="--sysroot=$sr"
      export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUSTFLAGS="--sysroot=$sr"
      export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
      export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="timeout 600 qemu-aarch64 -L /usr/aarch64-linux-gnu"
      ;;
    armv7-unknown-linux-gnueabihf)
      export RUSTDOCFLAGS="--sysroot=$sr"
      export CARGO_TARGET_ARMV7_UNKNOWN_LINUX_GNUEABIHF_RUSTFLAGS="--sysroot=$sr"
      export CARGO_TARGET_ARMV7_UNKNOWN_LINUX_GNUEABIHF_LINKER=arm-linux-gnueabihf-gcc
      export CARGO_TARGET_ARMV7_UNKNOWN_LINUX_GNUEABIHF_RUNNER="timeout 600 qemu-arm -L /usr/arm-linux-gnueabihf"
      ;;
    thumbv7em-none-eabihf)
      # -Z build-std=core on a stable compiler: Debian ships the library's source for it.
      export RUSTC_BOOTSTRAP=1
      export CARGO_TARGET_THUMBV7EM_NONE_EABIHF_LINKER=ld.lld-22
      ;;
    *) echo "cross.sh: unknown target $1 (known: $CROSS_TRIPLES)" >&2; return 2 ;;
  esac
}

cross_cargo() { /usr/bin/cargo "$@" --target-dir "${CROSS_TARGET_DIR:-$CROSS_ROOT/target/debian}"; }

# Extra cargo flags a triple's build needs (bare metal builds its own core).
cross_build_std() {
  [ "$1" != thumbv7em-none-eabihf ] || echo "-Z build-std=core"
}

# The panic-never proof (docs/c-abi.md §2 item 4) for a cross target: the library built with
# a panic handler that calls an undefined symbol, in its own target folder, must not refer to
# it.
cross_panic_never() {
  local lib symbols
  # shellcheck disable=SC2046
  CROSS_TARGET_DIR=target/debian-panic-never cross_cargo rustc -p ssmlp-ffi --locked \
      --profile release-lto --features panic-never --crate-type staticlib --target "$1" \
      $(cross_build_std "$1") -q
  lib=target/debian-panic-never/$1/release-lto/libssmlp_ffi.a
  symbols=$(readelf -sW "$lib")
  if grep -q ssmlp_ffi_panic_path_reachable <<<"$symbols"; then
    echo "FAIL: a panic path is reachable on $1" >&2
    return 1
  fi
  echo "$1: no reference to ssmlp_ffi_panic_path_reachable"
}
