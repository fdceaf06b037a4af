#!/usr/bin/env bash
# Bare-metal proof (docs/embedded.md, recipe B): the Cortex-M4F firmware in fw/ runs the
# paper barge's analysis under qemu-system-arm (mps2-an386, semihosting); its output must equal,
# bit for bit, the same workload run on x86_64; code size and measured stack are printed. Then
# the C library for the same target: panic-never build, installed, link probe.
# `firmware.sh prepare` only installs the tools (apt: never beside another apt), `firmware.sh
# run` only builds and runs (CI runs it in the background, beside the ARM step); no argument
# does both.
set -euo pipefail
cd "$(dirname "$0")/.."
phase=${1:-all}
export DEBIAN_FRONTEND=noninteractive
# shellcheck source=../scripts/cross.sh
. scripts/cross.sh
cross_prepare thumbv7em-none-eabihf
TOOLS=$PWD/target/cross-tools
QEMU=$TOOLS/qemu/usr/bin/qemu-system-arm
if [ ! -x "$QEMU" ]; then
  # qemu-system-arm unpacked privately: installing it would remove the image's qemu-utils.
  deps=()
  for p in $(apt-cache depends qemu-system-arm | awk '$1=="Depends:"{print $2}' | grep -v -e '^qemu-system' -e '^<'); do
    [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || deps+=("$p")
  done
  [ "${#deps[@]}" -eq 0 ] || apt-get install -y -qq --no-install-recommends "${deps[@]}"
  mkdir -p "$TOOLS/debs"
  (cd "$TOOLS/debs" && apt-get download -qq qemu-system-arm)
  dpkg-deb -x "$TOOLS"/debs/qemu-system-arm_*.deb "$TOOLS/qemu"
fi
[ "$phase" != prepare ] || exit 0
cross_env thumbv7em-none-eabihf
(cd fw && /usr/bin/cargo build --release --locked -Z build-std=core --target-dir ../target/debian -q)
elf=target/debian/thumbv7em-none-eabihf/release/ssmlp-fw
set +e
timeout 900 "$QEMU" -M mps2-an386 -cpu cortex-m4 -nographic \
    -semihosting-config enable=on,target=native -kernel "$elf" > target/fw.txt
rc=$?
set -e
cat target/fw.txt
[ "$rc" -eq 0 ] || { echo "FAIL: firmware exit code $rc" >&2; exit 1; }
# The core alone (-p ssmlp-core): no other crate of the workspace in the feature resolution.
cargo run -p ssmlp-core --release --locked -q --example fw_workload > target/fw-host.txt
if ! diff <(grep -v '^fw:' target/fw.txt) target/fw-host.txt; then
  echo "FAIL: firmware results differ from x86_64" >&2
  exit 1
fi
echo "firmware: results bit-identical to x86_64 ($(wc -l < target/fw-host.txt) lines)"
# Code size from the ELF section headers: text = .vector_table + .text + .rodata.
text=0; data=0; bss=0
while read -r name size; do
  case "$name" in
    .vector_table|.text|.rodata) text=$((text + 16#$size)) ;;
    .data) data=$((data + 16#$size)) ;;
    .bss|.uninit) bss=$((bss + 16#$size)) ;;
  esac
done < <(readelf -SW "$elf" | awk '{ sub(/^ *\[ *[0-9]+\] */, ""); print $1, $5 }')
echo "firmware size: text=$text data=$data bss=$bss bytes"

# The C library for the same target, as scripts/install-c-library.sh installs it: no panic
# path (the panic-never build), and linked with every header function kept it needs nothing
# at all from outside (core's mem* come with it on bare metal).
cross_panic_never thumbv7em-none-eabihf
xprefix=$(mktemp -d)
bash scripts/install-c-library.sh --target thumbv7em-none-eabihf --prefix "$xprefix" | tail -1
attrs=$(readelf -A "$xprefix/lib/libssmlp.a")
grep -q 'Tag_CPU_arch: v7E-M' <<<"$attrs" && grep -q 'Tag_FP_arch: VFPv4-D16' <<<"$attrs" || \
  { echo "FAIL: the installed library is not for a Cortex-M4F" >&2; exit 1; }
exports=$(grep -oE '\bssmlp_[a-z0-9_]+\(' include/ssmlp.h | tr -d '(' | sort -u)
uflags=$(for s in $exports; do printf -- '-u %s ' "$s"; done)
# shellcheck disable=SC2086
probe=$(ld.lld-22 --gc-sections --error-limit=0 $uflags "$xprefix/lib/libssmlp.a" \
          -o target/bare-link-probe 2>&1) || true
undef=$(grep -oE 'undefined symbol: [A-Za-z0-9_]+' <<<"$probe" | sort -u || true)
[ -z "$undef" ] || { echo "FAIL: the bare-metal library needs: $undef" >&2; exit 1; }
defined=$(nm --defined-only target/bare-link-probe)
for f in $exports; do grep -q " T $f\$" <<<"$defined" || { echo "FAIL: $f not linked" >&2; exit 1; }; done
echo "bare-metal library: installed for v7E-M with VFPv4-D16, every header function links, needs nothing"
rm -rf "$xprefix"
