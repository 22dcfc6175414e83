#!/usr/bin/env bash
# Builds graspspan's C library and installs it, or removes an installation:
#   scripts/install.sh [--libdir DIR] PREFIX              (e.g. /usr/local)
#   scripts/install.sh [--libdir DIR] --uninstall PREFIX
# DIR is relative to PREFIX (default lib; e.g. lib/x86_64-linux-gnu) or an
# absolute path inside it. DESTDIR, if set, is prepended to every installed
# path but not to the paths written into the pkg-config and CMake files
# (staged installs for packaging). Installs
#   PREFIX/include/graspspan.h, graspspan.hpp
#   LIBDIR/libgraspspan.a                 with threads (Rust std)
#   LIBDIR/libgraspspan.so.X.Y.Z          soname libgraspspan.so.X (X >= 1) or
#                                         libgraspspan.so.0.Y (0.x), plus links
#   LIBDIR/libgraspspan_nostd.a           without Rust's std: no *_parallel
#                                         batches, nothing but libc's abort,
#                                         links beside other Rust libraries
#   LIBDIR/pkgconfig/graspspan.pc, graspspan-nostd.pc
#   LIBDIR/cmake/graspspan/graspspanConfig.cmake, graspspanConfigVersion.cmake
#   PREFIX/share/doc/graspspan/LICENSE-MIT, LICENSE-APACHE
# The libraries are built with
#   cargo rustc --release --features capi,std --crate-type staticlib
#   cargo rustc --release --features capi,std --crate-type cdylib (+ soname)
#   cargo rustc --release --features capi,panic-handler --crate-type staticlib
# and the system libraries a static link needs are the ones rustc prints
# (--print native-static-libs) on this machine. Respects CARGO_TARGET_DIR.
set -euo pipefail
usage() {
  echo "usage: $0 [--libdir DIR] [--uninstall] PREFIX" >&2
  exit 2
}
libdir_arg=lib
uninstall=0
prefix_arg=
while [ $# -gt 0 ]; do
  case "$1" in
    --libdir) [ $# -ge 2 ] || usage; libdir_arg="$2"; shift 2 ;;
    --libdir=*) libdir_arg="${1#--libdir=}"; shift ;;
    --uninstall) uninstall=1; shift ;;
    -h | --help) usage ;;
    -*) echo "unknown option $1" >&2; usage ;;
    *) [ -z "$prefix_arg" ] || usage; prefix_arg="$1"; shift ;;
  esac
done
[ -n "$prefix_arg" ] || usage
case "$prefix_arg" in
  /*) prefix="${prefix_arg%/}" ;;
  *) prefix="$(pwd)/${prefix_arg%/}" ;;
esac
[ -n "$prefix" ] || prefix=/
# The library directory relative to the prefix (the .pc and CMake files
# locate it from there).
case "$libdir_arg" in
  "$prefix"/*) librel="${libdir_arg#"$prefix"/}" ;;
  /*) echo "--libdir $libdir_arg is not inside $prefix" >&2; exit 2 ;;
  *) librel="$libdir_arg" ;;
esac
librel="${librel%/}"
case "/$librel/" in
  */../* | */./* | //) echo "--libdir must name a directory below PREFIX" >&2; exit 2 ;;
esac
libdir="$prefix/$librel"
dest="${DESTDIR:-}"

root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
version="$(sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)"
major="${version%%.*}"
minor="${version#*.}"
minor="${minor%%.*}"
# Semver: 0.x releases break at the minor version, later ones at the major.
if [ "$major" = 0 ]; then abi="0.$minor"; else abi="$major"; fi
case "$(uname -s)" in
  Darwin)
    shared_built=libgraspspan.dylib
    shared_file="libgraspspan.$version.dylib"
    shared_links=("libgraspspan.$abi.dylib" libgraspspan.dylib)
    soname_flag="-Wl,-install_name,$libdir/libgraspspan.$abi.dylib" ;;
  *)
    shared_built=libgraspspan.so
    shared_file="libgraspspan.so.$version"
    shared_links=("libgraspspan.so.$abi" libgraspspan.so)
    soname_flag="-Wl,-soname,libgraspspan.so.$abi" ;;
esac

installed_files=(
  "$prefix/include/graspspan.h"
  "$prefix/include/graspspan.hpp"
  "$libdir/libgraspspan.a"
  "$libdir/libgraspspan_nostd.a"
  "$libdir/$shared_file"
  "${shared_links[@]/#/$libdir/}"
  "$libdir/pkgconfig/graspspan.pc"
  "$libdir/pkgconfig/graspspan-nostd.pc"
  "$libdir/cmake/graspspan/graspspanConfig.cmake"
  "$libdir/cmake/graspspan/graspspanConfigVersion.cmake"
  "$prefix/share/doc/graspspan/LICENSE-MIT"
  "$prefix/share/doc/graspspan/LICENSE-APACHE"
)

if [ "$uninstall" = 1 ]; then
  for f in "${installed_files[@]}"; do
    if [ -e "$dest$f" ] || [ -L "$dest$f" ]; then
      rm -f "$dest$f"
      echo "removed $dest$f"
    fi
  done
  # Only the directories this script creates for graspspan alone.
  for d in "$libdir/cmake/graspspan" "$prefix/share/doc/graspspan"; do
    rmdir "$dest$d" 2>/dev/null || true
  done
  echo "graspspan $version uninstalled from $dest$prefix"
  exit 0
fi

target_dir="${CARGO_TARGET_DIR:-$root/target}"
release="$target_dir/release"
stage="$(mktemp -d "${TMPDIR:-/tmp}/graspspan-install.XXXXXX")"
trap 'rm -rf "$stage"' EXIT

# Builds one library and records the system libraries rustc says a static
# link of it needs (cargo replays the note when nothing is rebuilt).
build() {
  local features="$1" crate_type="$2" out="$3"
  shift 3
  cargo rustc --release --features "$features" --crate-type "$crate_type" -- \
    --print native-static-libs "$@" 2>"$stage/build.log" || {
    cat "$stage/build.log" >&2
    exit 1
  }
  sed -n 's/.*native-static-libs: *//p' "$stage/build.log" | tail -n 1 >"$stage/$out.libs"
}
build capi,std staticlib full
cp "$release/libgraspspan.a" "$stage/libgraspspan.a"
build capi,panic-handler staticlib nostd
cp "$release/libgraspspan.a" "$stage/libgraspspan_nostd.a"
build capi,std cdylib shared -C "link-arg=$soname_flag"
cp "$release/$shared_built" "$stage/$shared_file"
full_libs="$(cat "$stage/full.libs")"
nostd_libs="$(cat "$stage/nostd.libs")"

# "-lm -lc" as CMake wants it: "m;c" (other flags are passed through).
cmake_list() {
  local out="" w
  for w in $1; do
    out="$out${out:+;}${w#-l}"
  done
  printf '%s' "$out"
}
# The prefix as seen from LIBDIR/cmake/graspspan.
up="../.."
IFS=/ read -r -a parts <<<"$librel"
for _ in "${parts[@]}"; do up="$up/.."; done

subst() {
  sed -e "s|@PREFIX@|$prefix|g" -e "s|@LIBREL@|$librel|g" -e "s|@VERSION@|$version|g" \
    -e "s|@ABI@|$abi|g" -e "s|@NATIVE_LIBS@|$full_libs|g" -e "s|@NOSTD_LIBS@|$nostd_libs|g" \
    -e "s|@CMAKE_NATIVE_LIBS@|$(cmake_list "$full_libs")|g" \
    -e "s|@CMAKE_NOSTD_LIBS@|$(cmake_list "$nostd_libs")|g" \
    -e "s|@PREFIX_FROM_CONFIG@|$up|g" -e "s|@SHARED_FILE@|$shared_file|g" \
    -e "s|@SHARED_SONAME@|${shared_links[0]}|g" "$1" |
    sed -e '/^Libs.private: *$/d'
}
subst packaging/graspspan.pc.in >"$stage/graspspan.pc"
subst packaging/graspspan-nostd.pc.in >"$stage/graspspan-nostd.pc"
subst packaging/graspspanConfig.cmake.in >"$stage/graspspanConfig.cmake"
subst packaging/graspspanConfigVersion.cmake.in >"$stage/graspspanConfigVersion.cmake"

install -d "$dest$prefix/include" "$dest$libdir/pkgconfig" "$dest$libdir/cmake/graspspan" \
  "$dest$prefix/share/doc/graspspan"
install -m 644 include/graspspan.h include/graspspan.hpp "$dest$prefix/include/"
install -m 644 "$stage/libgraspspan.a" "$stage/libgraspspan_nostd.a" "$dest$libdir/"
install -m 755 "$stage/$shared_file" "$dest$libdir/"
ln -sf "$shared_file" "$dest$libdir/${shared_links[0]}"
ln -sf "${shared_links[0]}" "$dest$libdir/${shared_links[1]}"
install -m 644 "$stage/graspspan.pc" "$stage/graspspan-nostd.pc" "$dest$libdir/pkgconfig/"
install -m 644 "$stage/graspspanConfig.cmake" "$stage/graspspanConfigVersion.cmake" \
  "$dest$libdir/cmake/graspspan/"
install -m 644 LICENSE-MIT LICENSE-APACHE "$dest$prefix/share/doc/graspspan/"
echo "graspspan $version installed into $dest$prefix (libraries in $dest$libdir)"
