#!/usr/bin/env bash
# Consumer tests of the C ABI, the way a user builds against it:
#  1. the Rust tests of the extern "C" functions (tests/capi.rs, with the
#     parallel batches: --features capi,std; skipped when
#     GRASPSPAN_FFI_SKIP_RUST_TESTS=1, as scripts/ci.sh's ffi step sets after
#     its test step ran them);
#  2. the committed header equals cbindgen's output (skipped with a note when
#     cbindgen is not on PATH, a failure when CI is set);
#  3. the crate package holds what users need and nothing else;
#  4. the libraries installed into a temporary prefix (scripts/install.sh);
#  5. ffi-tests/ configured with find_package(graspspan) against that prefix,
#     built, and run: C99 under ASan+UBSan and C99 with the malloc
#     interposer, each against the static library, the shared one and the
#     one without Rust's std; C++17 and C++20 via graspspan.hpp; strided
#     batches from Eigen matrices; every entry point from several threads at
#     once under ThreadSanitizer; libgraspspan_nostd.a beside a second Rust
#     static library in one C program;
#     the threaded test again with the library itself built with
#     -Zsanitizer=thread (pinned nightly), and a racy control it must catch;
#  6. the Bullet and FCL harnesses (ffi-tests/harness/): contacts from ray
#     casts and fingertip distance queries on models/, checked against a
#     qhull peer and long-double certificate checks;
#  7. examples/c built with the CMake package (without and with Rust's std:
#     sizes printed) and with pkg-config, and run;
#  8. the README's consumer programs (find_package C++17, pkg-config C99),
#     extracted from README.md, built out of tree and run;
#  9. a DESTDIR staging install with --libdir, a consumer built against the
#     staged tree (CMake and pkg-config with PKG_CONFIG_SYSROOT_DIR), and
#     --uninstall leaving nothing behind.
# Ends with "N passed, M failed"; exits non-zero on any failure.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
work="$(mktemp -d "${TMPDIR:-/tmp}/graspspan-ffi.XXXXXX")"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
passed=0
failed=0

pass() { passed=$((passed + 1)); echo "PASS: $*"; }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
  exit $?
}
# Runs a test program and adds the counts of its "N passed, M failed" line.
run_counted() {
  local name="$1"
  shift
  local out rc line
  out="$("$@" 2>&1)"
  rc=$?
  printf '%s\n' "$out" | tail -n 40
  line="$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)"
  if [ -z "$line" ]; then
    fail "$name (exit $rc, no result line)"
    return
  fi
  local p f
  p="${line%% passed*}"
  f="${line#*passed, }"
  f="${f%% failed}"
  passed=$((passed + p))
  failed=$((failed + f))
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
    fail "$name (exit $rc)"
  fi
  echo "$name: $line"
}

echo "=== Rust tests of the C entry points"
if [ "${GRASPSPAN_FFI_SKIP_RUST_TESTS:-0}" = 1 ]; then
  echo "(skipped: GRASPSPAN_FFI_SKIP_RUST_TESTS=1, the caller ran them)"
  out="" rc=0
elif out="$(cargo test --release --features capi,std --test capi 2>&1)"; then rc=0; else rc=$?; fi
printf '%s\n' "$out" | grep -E '^test |test result|panicked' | tail -n 30
line="$(printf '%s\n' "$out" | grep -E '^test result:' | tail -n 1)"
if [ -n "$line" ]; then
  p="$(printf '%s' "$line" | sed -E 's/.* ([0-9]+) passed.*/\1/')"
  f="$(printf '%s' "$line" | sed -E 's/.* ([0-9]+) failed.*/\1/')"
  passed=$((passed + p))
  failed=$((failed + f))
fi
[ "$rc" -eq 0 ] || [ -n "$line" ] || fail "cargo test --features capi,std --test capi (exit $rc)"

echo "=== header in sync with cbindgen"
if command -v cbindgen >/dev/null 2>&1; then
  if cbindgen -q --config cbindgen.toml --output include/graspspan.h --verify; then
    pass "include/graspspan.h is cbindgen's output"
  else
    fail "include/graspspan.h differs from cbindgen's output"
  fi
elif [ -n "${CI:-}" ] && [ "${CI}" != "false" ] && [ "${CI}" != "0" ]; then
  # CI installs cbindgen (scripts/ci.sh provision): its absence there is a broken setup,
  # not a reason to leave the header unchecked.
  fail "cbindgen not on PATH with CI=${CI}: the header cannot be checked"
else
  echo "(cbindgen not on PATH: header check skipped outside CI; install it with"
  echo " cargo install cbindgen --version 0.29.4 --locked, as scripts/ci.sh provision does)"
fi

# The listing runs on a copy of the files git shows (tracked and untracked,
# not ignored; a tracked file deleted from the tree is left out, as cargo
# leaves it out), where cargo walks the directory without git. Listed in
# place, through git's index and status, it once left out the committed
# header while the header was on disk (the header check just before and the
# install just after read it). tar's warnings go to the step's log with
# cargo's, which is printed when the listing fails. Without git (an
# unpacked tarball) cargo walks the tree in place.
package_list() {
  if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    local tree="$work/package-tree"
    mkdir -p "$tree" &&
      git -C "$root" ls-files -z --cached --others --exclude-standard |
      tar -C "$root" --null --ignore-failed-read -T - -cf - |
      tar -C "$tree" -xf - &&
      (cd "$tree" && cargo package --list --allow-dirty)
  else
    cargo package --list --allow-dirty
  fi
}
echo "=== crate package contents (cargo package --list)"
if list="$(package_list 2>"$work/package.log")"; then
  leaked="$(printf '%s\n' "$list" | grep -E '^(models|tests|ffi-tests|fuzz|python|benches|docs|\.ci|examples/(firmware|c-firmware|support)|target)/|\.(obj|stl|ply)$' || true)"
  missing=""
  for f in Cargo.toml README.md LICENSE-MIT LICENSE-APACHE src/lib.rs src/capi.rs include/graspspan.h \
           include/graspspan.hpp scripts/install.sh packaging/graspspan.pc.in examples/c/grasp.c; do
    printf '%s\n' "$list" | grep -qx "$f" || missing="$missing $f"
  done
  if [ -z "$leaked" ] && [ -z "$missing" ]; then
    pass "crate package: $(printf '%s\n' "$list" | wc -l) files, no meshes, tests, harnesses, firmware or CI"
  else
    fail "crate package: unwanted [$(echo $leaked)] missing [$missing ]"
  fi
else
  cat "$work/package.log"
  fail "cargo package --list"
fi

echo "=== install into $prefix"
if scripts/install.sh "$prefix" >"$work/install.log" 2>&1; then
  pass "scripts/install.sh"
else
  tail -n 30 "$work/install.log"
  fail "scripts/install.sh"
  finish
fi

echo "=== ffi-tests (CMake, find_package(graspspan))"
# A second Rust static library with std, to link beside libgraspspan_nostd.a.
other="$work/libother_rust.a"
if ! rustc --edition 2021 -O -C panic=abort --crate-type staticlib --crate-name other_rust \
     ffi-tests/other_rust/lib.rs -o "$other" >"$work/other.log" 2>&1; then
  cat "$work/other.log"
  fail "second Rust static library (ffi-tests/other_rust)"
  other=""
fi
if cmake -S ffi-tests -B "$work/ffi" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Debug \
     -DGRASPSPAN_DATA_DIR="$root/tests/data" -DGRASPSPAN_OTHER_RUST_LIB="$other" \
     >"$work/ffi-configure.log" 2>&1 \
   && cmake --build "$work/ffi" -j 2 >"$work/ffi-build.log" 2>&1; then
  pass "ffi-tests configure and build (-Werror; C99, C++17, C++20, Eigen, TSan)"
  for t in test_c_asan_graspspan test_c_asan_graspspan_shared test_c_asan_graspspan_nostd \
           test_c_noalloc_graspspan test_c_noalloc_graspspan_shared test_c_noalloc_graspspan_nostd \
           test_cpp test_cpp20 test_eigen test_threads; do
    echo "--- $t"
    if [ -x "$work/ffi/$t" ]; then
      run_counted "$t" "$work/ffi/$t" "$root/tests/data"
    else
      fail "$t was not built (test_eigen needs libeigen3-dev)"
    fi
  done
  echo "--- two_rust_libs"
  if [ -x "$work/ffi/two_rust_libs" ]; then
    run_counted two_rust_libs "$work/ffi/two_rust_libs"
  else
    fail "two_rust_libs was not built"
  fi
  # The C batch benchmark (ffi-tests/bench.sh times it): built with the
  # tests, here run once over the reference set for its exit status.
  if [ -x "$work/ffi/bench_batch" ] \
     && "$work/ffi/bench_batch" "$root/tests/data/grasps.txt" 1 >"$work/bench.out" 2>&1 \
     && grep -q "^batch (C): 2800 grasps" "$work/bench.out"; then
    pass "C batch benchmark runs over the reference set"
  else
    cat "$work/bench.out" 2>/dev/null | tail -n 5
    fail "C batch benchmark (bench_batch) did not build or run"
  fi
  # The control: with libgraspspan.a, which carries Rust's std, the same
  # link fails on the second copy of std's runtime symbols.
  if [ -n "$other" ] && ! cc -std=c99 -I "$prefix/include" ffi-tests/two_rust_libs.c "$prefix/lib/libgraspspan.a" \
       "$other" -lpthread -ldl -lm -o "$work/two_std" >"$work/two_std.log" 2>&1 \
     && grep -q "multiple definition of .rust_eh_personality" "$work/two_std.log"; then
    pass "control: libgraspspan.a (with std) beside a second Rust library clashes on rust_eh_personality"
  else
    fail "control: libgraspspan.a beside a second Rust library did not clash as expected"
  fi
else
  cat "$work/ffi-configure.log" "$work/ffi-build.log" | tail -n 40
  fail "ffi-tests configure and build"
fi

echo "=== threads under ThreadSanitizer with the library instrumented too"
# test_threads above instruments the C++ side only. Here the library itself
# (and Rust's std) is built with -Zsanitizer=thread on the pinned nightly of
# scripts/ci-verify.sh (installed if missing, with rust-src for build-std),
# and linked with that toolchain's ThreadSanitizer runtime, which also
# serves the GCC-instrumented test; a deliberately racy control program must
# be caught, or the clean run would prove nothing.
nightly="${GRASPSPAN_NIGHTLY:-nightly-2026-05-20}"
host="$(rustc -vV | sed -n 's/^host: //p')"
tsan_dir="${CARGO_TARGET_DIR:-$root/target}/tsan"
if { rustc "+$nightly" -V >/dev/null 2>&1 && rustup component list --toolchain "$nightly" --installed | grep -q rust-src; } \
   || rustup toolchain install "$nightly" --profile minimal --component rust-src >"$work/nightly.log" 2>&1; then
  if RUSTFLAGS="-Zsanitizer=thread" CARGO_TARGET_DIR="$tsan_dir" cargo "+$nightly" rustc -Zbuild-std=std,panic_abort \
       --target "$host" --release --features capi,std --crate-type staticlib >"$work/tsan-lib.log" 2>&1; then
    tsan_rt="$(rustc "+$nightly" --print sysroot)/lib/rustlib/$host/lib/librustc-nightly_rt.tsan.a"
    # Compiled with GCC's instrumentation, linked without GCC's runtime.
    tsan_cxx() {
      g++ -std=c++17 -Wall -Wextra -Werror -fno-exceptions -fno-rtti -fsanitize=thread -g \
        -DGRASPSPAN_PARALLEL -I include -I ffi-tests -c "$1" -o "$2"
    }
    tsan_link() {
      g++ "$@" "$tsan_dir/$host/release/libgraspspan.a" -Wl,--whole-archive "$tsan_rt" \
        -Wl,--no-whole-archive -lutil -lrt -lpthread -lm -ldl
    }
    if gcc -std=c99 -c -fsanitize=thread -I include ffi-tests/data.c -o "$work/data-tsan.o" \
       && gcc -std=c99 -c ffi-tests/alloc_counter_stub.c -o "$work/stub-tsan.o" \
       && tsan_cxx ffi-tests/test_threads.cpp "$work/threads-tsan.o" \
       && tsan_cxx ffi-tests/tsan_race_control.cpp "$work/race-tsan.o" \
       && tsan_link "$work/threads-tsan.o" "$work/data-tsan.o" "$work/stub-tsan.o" \
            -o "$work/test_threads_rust_tsan" 2>"$work/tsan-link.log" \
       && tsan_link "$work/race-tsan.o" -o "$work/tsan_race_control" 2>>"$work/tsan-link.log"; then
      echo "--- test_threads, library instrumented"
      run_counted test_threads_rust_tsan "$work/test_threads_rust_tsan" "$root/tests/data"
      TSAN_OPTIONS=exitcode=66 "$work/tsan_race_control" >"$work/race.out" 2>&1
      rc=$?
      if [ "$rc" -eq 66 ] && grep -q "ThreadSanitizer: data race" "$work/race.out" \
         && grep -q "graspspan_filter_batch_indexed" "$work/race.out"; then
        pass "control: a race inside the library on a shared output is reported by ThreadSanitizer"
      else
        tail -n 20 "$work/race.out"
        fail "control: ThreadSanitizer did not report the race on a shared output (exit $rc)"
      fi
    else
      grep -v 'warning' "$work/tsan-link.log" | tail -n 20
      fail "link against the instrumented library"
    fi
  else
    tail -n 20 "$work/tsan-lib.log"
    fail "library built with -Zsanitizer=thread ($nightly)"
  fi
else
  tail -n 5 "$work/nightly.log"
  fail "install $nightly with rust-src (for -Zsanitizer=thread)"
fi

echo "=== harnesses: Bullet and FCL contacts against a qhull peer (ffi-tests/harness)"
# Built on request (EXCLUDE_FROM_ALL): they need libbullet-dev, libfcl-dev and
# libqhull-dev. 10^4 grasps each, every check on every grasp (qhull8 on all;
# qhull32 on a uniform sample of 100 and wherever neither qhull8 force closure
# nor a certificate proof decides it): about 2.5 CPU minutes per harness.
# GRASPSPAN_HARNESS_GRASPS / _QHULL32 / _QHULL8 / _QHULL_CROSS / _SEED change
# the run; GRASPSPAN_HARNESS_THREADS (default 2) sets qhull's threads. Every
# check is hard, including GJK-versus-qhull agreement outside the band.
if cmake --build "$work/ffi" --target bullet_harness fcl_harness -j 2 >"$work/harness-build.log" 2>&1; then
  pass "harness build (C++17, -Werror; Bullet, FCL, qhull_r)"
  for h in bullet_harness fcl_harness; do
    echo "--- $h"
    run_counted "$h" "$work/ffi/$h"
  done
else
  tail -n 40 "$work/harness-build.log"
  fail "harness build (needs libbullet-dev libfcl-dev libqhull-dev)"
fi

echo "=== examples/c with the CMake package (sizes of the static program)"
size_of() { stat -c %s "$1"; }
for lib in graspspan_nostd graspspan; do
  b="$work/example-$lib"
  if cmake -S examples/c -B "$b" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
       -DGRASPSPAN_LIBRARY="graspspan::$lib" >"$b.log" 2>&1 \
     && cmake --build "$b" >>"$b.log" 2>&1 && "$b/grasp" >/dev/null; then
    strip -o "$b/grasp.stripped" "$b/grasp"
    pass "examples/c via CMake, graspspan::$lib: $(size_of "$b/grasp") bytes, $(size_of "$b/grasp.stripped") stripped"
  else
    tail -n 30 "$b.log"
    fail "examples/c via CMake, graspspan::$lib"
  fi
done
if [ -x "$work/example-graspspan_nostd/grasp" ] \
   && ! nm "$work/example-graspspan_nostd/grasp" | grep -qE ' [TtWw] .*(rust_begin_unwind|__rust_alloc|std[0-9]+thread)'; then
  pass "examples/c without Rust's std: no Rust runtime in the program"
else
  fail "examples/c without Rust's std carries Rust runtime symbols"
fi

echo "=== examples/c with pkg-config"
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
# The shared library (found through an rpath here; ldconfig for /usr/local).
if cc -std=c99 -Wall -Wextra -Wpedantic -Werror examples/c/grasp.c \
     $(pkg-config --cflags --libs graspspan) -Wl,-rpath,"$(pkg-config --variable=libdir graspspan)" \
     -o "$work/grasp-pc" && "$work/grasp-pc" >/dev/null \
   && readelf -d "$work/grasp-pc" | grep -q 'NEEDED.*libgraspspan\.so\.0\.1\]'; then
  pass "examples/c via pkg-config, shared, NEEDED libgraspspan.so.0.1 ($(pkg-config --modversion graspspan))"
else
  fail "examples/c via pkg-config, shared"
fi
# Static, without Rust's std.
if cc -std=c99 -Wall -Wextra -Wpedantic -Werror examples/c/grasp.c \
     $(pkg-config --cflags --libs --static graspspan-nostd) -o "$work/grasp-pc-nostd" \
   && "$work/grasp-pc-nostd" >/dev/null && ! readelf -d "$work/grasp-pc-nostd" | grep -q libgraspspan; then
  pass "examples/c via pkg-config graspspan-nostd, static"
else
  fail "examples/c via pkg-config graspspan-nostd"
fi
# The static library with threads, the way a static link asks for it.
if cc -std=c99 -Wall -Wextra -Wpedantic -Werror examples/c/grasp.c $(pkg-config --cflags graspspan) \
     "$(pkg-config --variable=libdir graspspan)/libgraspspan.a" \
     $(pkg-config --libs-only-other --libs-only-l --static graspspan | sed 's/-lgraspspan//') \
     -o "$work/grasp-pc-static" && "$work/grasp-pc-static" >/dev/null; then
  pass "examples/c with libgraspspan.a and pkg-config's Libs.private"
else
  fail "examples/c with libgraspspan.a and pkg-config's Libs.private"
fi
unset PKG_CONFIG_PATH

# Copies the fenced block after "<!-- file: NAME -->" in README.md to DIR/NAME.
readme_file() {
  awk -v name="$1" '
    $0 == "<!-- file: " name " -->" { want = 1; next }
    want && /^```/ { if (inside) exit; inside = 1; next }
    inside { print }
  ' README.md >"$2/$1"
  [ -s "$2/$1" ]
}

echo "=== the README's consumer programs, out of tree"
consumer="$work/readme-consumer"
mkdir -p "$consumer"
if readme_file CMakeLists.txt "$consumer" && readme_file hello.cpp "$consumer" \
   && readme_file hello.c "$consumer"; then
  if (cd "$consumer" && cmake -S . -B build -DCMAKE_PREFIX_PATH="$prefix" >build.log 2>&1 \
        && cmake --build build >>build.log 2>&1 && ./build/hello) >"$work/readme-cmake.out" 2>&1; then
    pass "README find_package program (C++17): $(tail -n 1 "$work/readme-cmake.out")"
  else
    tail -n 30 "$consumer/build.log" "$work/readme-cmake.out"
    fail "README find_package program"
  fi
  if (cd "$consumer" && export PKG_CONFIG_PATH="$prefix/lib/pkgconfig" \
        && cc -std=c99 -Wall -Wextra -Wpedantic -Werror hello.c \
             $(pkg-config --cflags --libs graspspan) -Wl,-rpath,"$prefix/lib" -o hello-c && ./hello-c) \
       >"$work/readme-pc.out" 2>&1; then
    pass "README pkg-config program (C99): $(tail -n 1 "$work/readme-pc.out")"
  else
    cat "$work/readme-pc.out"
    fail "README pkg-config program"
  fi
else
  fail "README.md: consumer files not found (<!-- file: ... --> blocks)"
fi

echo "=== DESTDIR staging install, --libdir, out-of-tree consumer, --uninstall"
stage="$work/stage"
staged_prefix=/opt/graspspan-test
multiarch=lib/x86_64-linux-gnu
if DESTDIR="$stage" scripts/install.sh --libdir "$multiarch" "$staged_prefix" >"$work/stage.log" 2>&1 \
   && [ -z "$(find "$stage" -mindepth 1 -maxdepth 1 ! -name opt)" ] \
   && [ -L "$stage$staged_prefix/$multiarch/libgraspspan.so" ] \
   && grep -qx "prefix=$staged_prefix" "$stage$staged_prefix/$multiarch/pkgconfig/graspspan.pc" \
   && ! grep -rq "$stage" "$stage$staged_prefix/$multiarch/pkgconfig" "$stage$staged_prefix/$multiarch/cmake"; then
  pass "DESTDIR install: everything under DESTDIR, no DESTDIR in the .pc or CMake files"
else
  tail -n 20 "$work/stage.log"
  fail "DESTDIR install"
fi
out_of_tree="$work/out-of-tree"
mkdir -p "$out_of_tree"
cp "$consumer/CMakeLists.txt" "$consumer/hello.cpp" "$consumer/hello.c" "$out_of_tree/" 2>/dev/null
if (cd "$out_of_tree" && cmake -S . -B build -DCMAKE_PREFIX_PATH="$stage$staged_prefix" >build.log 2>&1 \
      && cmake --build build >>build.log 2>&1 && ./build/hello) >"$work/staged-cmake.out" 2>&1; then
  pass "out-of-tree find_package consumer against the staged tree"
else
  tail -n 30 "$out_of_tree/build.log" "$work/staged-cmake.out"
  fail "out-of-tree find_package consumer against the staged tree"
fi
if (cd "$out_of_tree" && export PKG_CONFIG_SYSROOT_DIR="$stage" \
      PKG_CONFIG_PATH="$stage$staged_prefix/$multiarch/pkgconfig" \
      && cc -std=c99 -Wall -Werror hello.c $(pkg-config --cflags --libs --static graspspan-nostd) -o hello-nostd \
      && ./hello-nostd) >"$work/staged-pc.out" 2>&1; then
  pass "out-of-tree pkg-config consumer against the staged tree (PKG_CONFIG_SYSROOT_DIR)"
else
  cat "$work/staged-pc.out"
  fail "out-of-tree pkg-config consumer against the staged tree"
fi
if DESTDIR="$stage" scripts/install.sh --libdir "$multiarch" --uninstall "$staged_prefix" >>"$work/stage.log" 2>&1 \
   && [ -z "$(find "$stage" ! -type d)" ]; then
  pass "--uninstall removes every installed file"
else
  find "$stage" ! -type d
  fail "--uninstall"
fi

finish
