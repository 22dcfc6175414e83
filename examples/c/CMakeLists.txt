# The C example, built against the installed package:
#   scripts/install.sh "$PREFIX"
#   cmake -S examples/c -B build/example -DCMAKE_PREFIX_PATH="$PREFIX"
#   cmake --build build/example && build/example/grasp
# It links graspspan::graspspan_nostd, the static library without Rust's std
# (a 155 KB program in a Release build); -DGRASPSPAN_LIBRARY=graspspan::graspspan
# links the one with the *_parallel batches (and Rust's std: 2.1 MB), and
# graspspan::graspspan_shared the shared library.
cmake_minimum_required(VERSION 3.16)
project(graspspan_example LANGUAGES C)

find_package(graspspan 0.1 REQUIRED)
set(GRASPSPAN_LIBRARY graspspan::graspspan_nostd CACHE STRING "graspspan target to link")

add_executable(grasp grasp.c)
set_target_properties(grasp PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(grasp PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(grasp PRIVATE ${GRASPSPAN_LIBRARY})
