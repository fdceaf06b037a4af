#!/usr/bin/env bash
# Install ssmlp as a C library under a prefix, as C projects expect it:
#   PREFIX/lib/libssmlp.a                 the static library (release-lto profile, panic handler;
#                                         no std, no allocation, needs only mem* from libc)
#   PREFIX/lib/libssmlp.so.MAJOR.MINOR.0  on Linux, the same as a shared library (soname
#                                         libssmlp.so.MAJOR), with the libssmlp.so.MAJOR and
#                                         libssmlp.so links; `-lssmlp` then links it, and
#                                         PREFIX/lib/libssmlp.a links the static one
#   PREFIX/include/ssmlp.h                the header
#   PREFIX/lib/pkgconfig/ssmlp.pc         for `pkg-config --cflags --libs ssmlp`
#   PREFIX/lib/cmake/ssmlp/ssmlpConfig.cmake
#                                         for CMake's `find_package(ssmlp)`: the targets
#                                         ssmlp::ssmlp (shared where there is one) and
#                                         ssmlp::static
#   PREFIX/share/ssmlp/fortran/ssmlp.f90  the Fortran module's source (compile it with your
#                                         compiler: `gfortran -c ssmlp.f90`)
# Usage: bash scripts/install-c-library.sh [--prefix DIR] [--target TRIPLE]
#   --prefix DIR     default /usr/local; DESTDIR is put in front of it, for packaging
#   --target TRIPLE  cross-compile with Debian's rustc-web, the recipes CI proves
#                    (scripts/cross.sh installs its packages when missing, as root):
#                    aarch64-unknown-linux-gnu, armv7-unknown-linux-gnueabihf (static and
#                    shared), thumbv7em-none-eabihf (Cortex-M4F bare metal: static only)
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=/usr/local
target=""
while [ $# -gt 0 ]; do
  case "$1" in
    --prefix) prefix=${2:?--prefix needs a folder}; shift 2 ;;
    --prefix=*) prefix=${1#*=}; shift ;;
    --target) target=${2:?--target needs a triple}; shift 2 ;;
    --target=*) target=${1#*=}; shift ;;
    -h|--help) sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "install-c-library.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$prefix" in /*) ;; *) prefix=$PWD/$prefix ;; esac
version=$(awk -F'"' '/^version = /{print $2; exit}' Cargo.toml)
major=${version%%.*}
features=(-p ssmlp-ffi --locked --profile release-lto --features panic-handler)
soname=(-C "link-arg=-Wl,-soname,libssmlp.so.$major")

# Build: the host with the rustup toolchain, a target with the cross recipe.
if [ -z "$target" ]; then
  cargo rustc "${features[@]}" --crate-type staticlib --target-dir target/install
  static=target/install/release-lto/libssmlp_ffi.a
  shared=""
  if [ "$(uname -s)" = Linux ]; then
    cargo rustc "${features[@]}" --crate-type cdylib --target-dir target/install-shared -- "${soname[@]}"
    shared=target/install-shared/release-lto/libssmlp_ffi.so
  fi
else
  # shellcheck source=cross.sh
  . scripts/cross.sh
  cross_packages "$target" >/dev/null
  cross_prepare "$target"
  cross_env "$target"
  # shellcheck disable=SC2046
  cross_cargo rustc "${features[@]}" --crate-type staticlib --target "$target" $(cross_build_std "$target")
  static=target/debian/$target/release-lto/libssmlp_ffi.a
  shared=""
  if [ -n "$(cross_cc "$target")" ]; then
    # The shared library has its own folder: a cdylib build would otherwise relink the
    # static library's artefacts in place.
    /usr/bin/cargo rustc "${features[@]}" --crate-type cdylib --target "$target" \
      --target-dir target/debian-shared -- "${soname[@]}"
    shared=target/debian-shared/$target/release-lto/libssmlp_ffi.so
  fi
fi

root="${DESTDIR:-}$prefix"
install -d "$root/lib/pkgconfig" "$root/lib/cmake/ssmlp" "$root/include" "$root/share/ssmlp/fortran"
install -m 644 "$static" "$root/lib/libssmlp.a"
made="libssmlp.a"
if [ -n "$shared" ]; then
  install -m 755 "$shared" "$root/lib/libssmlp.so.$version"
  ln -sf "libssmlp.so.$version" "$root/lib/libssmlp.so.$major"
  ln -sf "libssmlp.so.$major" "$root/lib/libssmlp.so"
  made+=", libssmlp.so.$version"
fi
install -m 644 include/ssmlp.h "$root/include/ssmlp.h"
install -m 644 c-examples/fortran/ssmlp.f90 "$root/share/ssmlp/fortran/ssmlp.f90"
cat > "$root/lib/pkgconfig/ssmlp.pc" <<PC
prefix=$prefix
libdir=\${prefix}/lib
includedir=\${prefix}/include

Name: ssmlp
Description: Stranded Ship Motion and Loads Program, C ABI (no std, no allocation)
Version: $version
Cflags: -I\${includedir}
Libs: -L\${libdir} -lssmlp
PC
# CMake: the package's folder is found from this file's own place, so the prefix can move.
kind=STATIC
[ -z "$shared" ] || kind=SHARED
cat > "$root/lib/cmake/ssmlp/ssmlpConfig.cmake" <<CMAKE
# ssmlp $version${target:+ for $target}: find_package(ssmlp) gives ssmlp::ssmlp and ssmlp::static.
get_filename_component(_ssmlp_prefix "\${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
if(NOT TARGET ssmlp::static)
  add_library(ssmlp::static STATIC IMPORTED)
  set_target_properties(ssmlp::static PROPERTIES
    IMPORTED_LOCATION "\${_ssmlp_prefix}/lib/libssmlp.a"
    INTERFACE_INCLUDE_DIRECTORIES "\${_ssmlp_prefix}/include")
endif()
if(NOT TARGET ssmlp::ssmlp)
  if("$kind" STREQUAL "SHARED")
    add_library(ssmlp::ssmlp SHARED IMPORTED)
    set_target_properties(ssmlp::ssmlp PROPERTIES
      IMPORTED_LOCATION "\${_ssmlp_prefix}/lib/libssmlp.so.$version"
      IMPORTED_SONAME "libssmlp.so.$major"
      INTERFACE_INCLUDE_DIRECTORIES "\${_ssmlp_prefix}/include")
  else()
    add_library(ssmlp::ssmlp STATIC IMPORTED)
    set_target_properties(ssmlp::ssmlp PROPERTIES
      IMPORTED_LOCATION "\${_ssmlp_prefix}/lib/libssmlp.a"
      INTERFACE_INCLUDE_DIRECTORIES "\${_ssmlp_prefix}/include")
  endif()
endif()
unset(_ssmlp_prefix)
CMAKE
cat > "$root/lib/cmake/ssmlp/ssmlpConfigVersion.cmake" <<CMAKE
# Same major version, at least this one (the C ABI's rule: minor releases only add).
set(PACKAGE_VERSION "$version")
if(PACKAGE_FIND_VERSION_MAJOR STREQUAL "$major" AND NOT PACKAGE_FIND_VERSION VERSION_GREATER PACKAGE_VERSION)
  set(PACKAGE_VERSION_COMPATIBLE TRUE)
  if(PACKAGE_FIND_VERSION VERSION_EQUAL PACKAGE_VERSION)
    set(PACKAGE_VERSION_EXACT TRUE)
  endif()
else()
  set(PACKAGE_VERSION_COMPATIBLE FALSE)
endif()
CMAKE
echo "installed $made${target:+ ($target)}, ssmlp.h, ssmlp.pc, the CMake package and the Fortran module under $root"
