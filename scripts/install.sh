#!/usr/bin/env bash
# Builds graspspan's C library and installs it into a prefix:
#   scripts/install.sh PREFIX        (e.g. scripts/install.sh "$HOME/.local")
# Installs
#   PREFIX/include/graspspan.h, graspspan.hpp
#   PREFIX/lib/libgraspspan.a, libgraspspan.so
#   PREFIX/lib/pkgconfig/graspspan.pc
#   PREFIX/lib/cmake/graspspan/graspspanConfig.cmake, graspspanConfigVersion.cmake
# The library is built with the commands fixed by the project (issue 2):
#   cargo rustc --release --features capi --crate-type staticlib
#   cargo rustc --release --features capi --crate-type cdylib  (+ a soname)
# Respects CARGO_TARGET_DIR (default: target/).
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: $0 PREFIX" >&2
  exit 2
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$1"
prefix="$(cd "$1" && pwd)"
target_dir="${CARGO_TARGET_DIR:-$root/target}"
cd "$root"

version="$(sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)"
# System libraries Rust's std needs when linked statically, as printed by
# `rustc --print native-static-libs` for x86_64/aarch64 Linux with glibc.
native_libs="-lgcc_s -lutil -lrt -lpthread -lm -ldl -lc"

cargo rustc --release --features capi --crate-type staticlib
install -d "$prefix/lib" "$prefix/include" "$prefix/lib/pkgconfig" "$prefix/lib/cmake/graspspan"
install -m 644 "$target_dir/release/libgraspspan.a" "$prefix/lib/libgraspspan.a"
cargo rustc --release --features capi --crate-type cdylib -- -C link-arg=-Wl,-soname,libgraspspan.so
install -m 755 "$target_dir/release/libgraspspan.so" "$prefix/lib/libgraspspan.so"

install -m 644 include/graspspan.h include/graspspan.hpp "$prefix/include/"
sed -e "s|@PREFIX@|$prefix|" -e "s|@VERSION@|$version|" -e "s|@NATIVE_LIBS@|$native_libs|" \
  packaging/graspspan.pc.in >"$prefix/lib/pkgconfig/graspspan.pc"
install -m 644 packaging/graspspanConfig.cmake "$prefix/lib/cmake/graspspan/"
sed -e "s|@VERSION@|$version|" packaging/graspspanConfigVersion.cmake.in \
  >"$prefix/lib/cmake/graspspan/graspspanConfigVersion.cmake"
echo "graspspan $version installed into $prefix"
