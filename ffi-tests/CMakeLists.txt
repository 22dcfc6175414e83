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

# C99 under AddressSanitizer + UndefinedBehaviorSanitizer, static and shared.
foreach(lib graspspan graspspan_shared)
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

# C++17 through graspspan.hpp, no exceptions, no RTTI, sanitizers on.
add_executable(test_cpp test_cpp.cpp)
set_target_properties(test_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_cpp PRIVATE ${STRICT} -fno-exceptions -fno-rtti ${SANITIZE})
target_link_options(test_cpp PRIVATE ${SANITIZE})
target_link_libraries(test_cpp PRIVATE support_asan graspspan::graspspan)
add_test(NAME cpp17_asan_ubsan COMMAND test_cpp ${GRASPSPAN_DATA_DIR})

# The header alone compiles as C99 and C++17 (no other include needed).
add_library(header_c99 OBJECT header_only.c)
target_compile_options(header_c99 PRIVATE -std=c99 ${STRICT})
target_link_libraries(header_c99 PRIVATE graspspan::graspspan)
add_library(header_cpp17 OBJECT header_only.cpp)
set_target_properties(header_cpp17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(header_cpp17 PRIVATE ${STRICT})
target_link_libraries(header_cpp17 PRIVATE graspspan::graspspan)
