# Consumer tests of the installed graspspan package (see run.sh):
#   cmake -S ffi-tests -B build -DCMAKE_PREFIX_PATH=<prefix> -DGRASPSPAN_DATA_DIR=<repo>/tests/data
cmake_minimum_required(VERSION 3.16)
project(graspspan_ffi_tests LANGUAGES C CXX)

find_package(graspspan 0.1 REQUIRED CONFIG)
set(GRASPSPAN_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../tests/data" CACHE PATH "Reference set")

set(STRICT -Wall -Wextra -Wpedantic -Werror)
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# Test support, built once per mode; it needs the header, not the library.
get_target_property(GRASPSPAN_INCLUDE graspspan::graspspan INTERFACE_INCLUDE_DIRECTORIES)
add_library(support_asan STATIC data.c alloc_counter_stub.c)
target_include_directories(support_asan PUBLIC ${GRASPSPAN_INCLUDE})
target_compile_options(support_asan PRIVATE -std=c99 ${STRICT} ${SANITIZE})
target_link_libraries(support_asan PUBLIC m)
add_library(support_plain STATIC data.c alloc_counter.c)
target_include_directories(support_plain PUBLIC ${GRASPSPAN_INCLUDE})
target_compile_options(support_plain PRIVATE -std=c99 ${STRICT})
target_link_libraries(support_plain PUBLIC m)

# C99 under AddressSanitizer + UndefinedBehaviorSanitizer: the static library
# with threads, the shared one, and the static one without Rust's std (which
# has no *_parallel batches: GRASPSPAN_PARALLEL is not defined for it).
foreach(lib graspspan graspspan_shared graspspan_nostd)
  add_executable(test_c_asan_${lib} test_c.c)
  target_compile_options(test_c_asan_${lib} PRIVATE -std=c99 ${STRICT} ${SANITIZE})
  target_link_options(test_c_asan_${lib} PRIVATE ${SANITIZE})
  target_link_libraries(test_c_asan_${lib} PRIVATE support_asan graspspan::${lib})
  add_test(NAME c99_asan_ubsan_${lib} COMMAND test_c_asan_${lib} ${GRASPSPAN_DATA_DIR})

  # The same test with the malloc interposer: no library call allocates.
  add_executable(test_c_noalloc_${lib} test_c.c)
  target_compile_options(test_c_noalloc_${lib} PRIVATE -std=c99 ${STRICT})
  target_link_libraries(test_c_noalloc_${lib} PRIVATE support_plain graspspan::${lib})
  add_test(NAME c99_noalloc_${lib} COMMAND test_c_noalloc_${lib} ${GRASPSPAN_DATA_DIR})
endforeach()

# The C batch benchmark of ffi-tests/bench.sh, built with the tests so that
# it keeps compiling; here only run once over the reference set (it must
# read it and get no error status; it times, and judges nothing).
add_executable(bench_batch bench_batch.c data.c)
target_compile_options(bench_batch PRIVATE -std=c99 -O2 ${STRICT})
target_link_libraries(bench_batch PRIVATE graspspan::graspspan m)
add_test(NAME c_batch_benchmark_runs COMMAND bench_batch ${GRASPSPAN_DATA_DIR}/grasps.txt 1)

# C++17 through graspspan.hpp, no exceptions, no RTTI, sanitizers on.
add_executable(test_cpp test_cpp.cpp)
set_target_properties(test_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_cpp PRIVATE ${STRICT} -fno-exceptions -fno-rtti ${SANITIZE})
target_link_options(test_cpp PRIVATE ${SANITIZE})
target_link_libraries(test_cpp PRIVATE support_asan graspspan::graspspan)
add_test(NAME cpp17_asan_ubsan COMMAND test_cpp ${GRASPSPAN_DATA_DIR})

# The same C++ test as C++20: graspspan::Span is std::span there.
add_executable(test_cpp20 test_cpp.cpp)
set_target_properties(test_cpp20 PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_cpp20 PRIVATE ${STRICT} -fno-exceptions -fno-rtti ${SANITIZE})
target_link_options(test_cpp20 PRIVATE ${SANITIZE})
target_link_libraries(test_cpp20 PRIVATE support_asan graspspan::graspspan)
add_test(NAME cpp20_asan_ubsan COMMAND test_cpp20 ${GRASPSPAN_DATA_DIR})

# Strided batches read from Eigen matrices in place (libeigen3-dev), C++17.
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(TARGET Eigen3::Eigen)
  add_executable(test_eigen test_eigen.cpp)
  set_target_properties(test_eigen PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(test_eigen PRIVATE ${STRICT} -fno-exceptions -fno-rtti ${SANITIZE})
  target_link_options(test_eigen PRIVATE ${SANITIZE})
  target_link_libraries(test_eigen PRIVATE support_asan graspspan::graspspan Eigen3::Eigen)
  add_test(NAME eigen_strided COMMAND test_eigen ${GRASPSPAN_DATA_DIR})
else()
  message(WARNING "Eigen3 not found (libeigen3-dev): test_eigen is not available")
endif()

# Every entry point from several threads at once, under ThreadSanitizer.
find_package(Threads REQUIRED)
add_library(support_tsan STATIC data.c alloc_counter_stub.c)
target_include_directories(support_tsan PUBLIC ${GRASPSPAN_INCLUDE})
target_compile_options(support_tsan PRIVATE -std=c99 ${STRICT} -fsanitize=thread)
target_link_libraries(support_tsan PUBLIC m)
add_executable(test_threads test_threads.cpp)
set_target_properties(test_threads PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_threads PRIVATE ${STRICT} -fno-exceptions -fno-rtti -fsanitize=thread -g)
target_link_options(test_threads PRIVATE -fsanitize=thread)
target_link_libraries(test_threads PRIVATE support_tsan graspspan::graspspan Threads::Threads)
add_test(NAME threads_tsan COMMAND test_threads ${GRASPSPAN_DATA_DIR})

# A C program linking graspspan_nostd beside another Rust static library
# (built by run.sh from other_rust/lib.rs with std): no duplicate symbols.
set(GRASPSPAN_OTHER_RUST_LIB "" CACHE FILEPATH "A second Rust static library (with std)")
if(GRASPSPAN_OTHER_RUST_LIB)
  add_executable(two_rust_libs two_rust_libs.c)
  target_compile_options(two_rust_libs PRIVATE -std=c99 ${STRICT})
  target_link_libraries(two_rust_libs PRIVATE graspspan::graspspan_nostd ${GRASPSPAN_OTHER_RUST_LIB}
                        Threads::Threads ${CMAKE_DL_LIBS} m)
endif()

# The header alone compiles as C99 and C++17 (no other include needed).
add_library(header_c99 OBJECT header_only.c)
target_compile_options(header_c99 PRIVATE -std=c99 ${STRICT})
target_link_libraries(header_c99 PRIVATE graspspan::graspspan)
add_library(header_cpp17 OBJECT header_only.cpp)
set_target_properties(header_cpp17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(header_cpp17 PRIVATE ${STRICT})
target_link_libraries(header_cpp17 PRIVATE graspspan::graspspan)

# ---------------------------------------------------------------------------
# Bullet and FCL harnesses checked against a qhull peer (harness/).
# Distribution packages: libbullet-dev, libfcl-dev, libqhull-dev. The targets
# are EXCLUDE_FROM_ALL so that a machine without them still builds the tests
# above; run.sh builds them explicitly (cmake --build ... --target
# bullet_harness fcl_harness) and fails if they cannot be built. Optimised
# (-O2) in every build type: they print timings. Library headers are
# SYSTEM includes (imported targets are; Bullet's directory is marked so).
# ---------------------------------------------------------------------------
find_package(Bullet QUIET)
find_package(fcl QUIET CONFIG)
find_package(Qhull QUIET CONFIG)
set(GRASPSPAN_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../models" CACHE PATH "Meshes (.obj) for the harnesses")
set(HARNESS_FLAGS ${STRICT} -O2)

if(TARGET Qhull::qhull_r)
  add_library(harness_common STATIC EXCLUDE_FROM_ALL harness/evaluate.cpp harness/qhull_peer.cpp)
  set_target_properties(harness_common PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(harness_common PRIVATE ${HARNESS_FLAGS})
  target_include_directories(harness_common PUBLIC harness)
  find_package(Threads REQUIRED)
  target_link_libraries(harness_common PUBLIC graspspan::graspspan Qhull::qhull_r Threads::Threads)

  if(BULLET_FOUND)
    add_executable(bullet_harness EXCLUDE_FROM_ALL harness/bullet_harness.cpp)
    set_target_properties(bullet_harness PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    target_compile_options(bullet_harness PRIVATE ${HARNESS_FLAGS})
    target_compile_definitions(bullet_harness PRIVATE GRASPSPAN_MODELS_DIR="${GRASPSPAN_MODELS_DIR}")
    target_include_directories(bullet_harness SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
    target_link_libraries(bullet_harness PRIVATE harness_common ${BULLET_LIBRARIES})
  else()
    message(WARNING "Bullet not found (libbullet-dev): bullet_harness is not available")
  endif()

  if(TARGET fcl)
    add_executable(fcl_harness EXCLUDE_FROM_ALL harness/fcl_harness.cpp)
    set_target_properties(fcl_harness PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    target_compile_options(fcl_harness PRIVATE ${HARNESS_FLAGS})
    target_compile_definitions(fcl_harness PRIVATE GRASPSPAN_MODELS_DIR="${GRASPSPAN_MODELS_DIR}")
    target_link_libraries(fcl_harness PRIVATE harness_common fcl)
  else()
    message(WARNING "FCL not found (libfcl-dev): fcl_harness is not available")
  endif()
else()
  message(WARNING "qhull_r not found (libqhull-dev): the Bullet and FCL harnesses are not available")
endif()
