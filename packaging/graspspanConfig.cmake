# CMake package of graspspan's C API, installed by scripts/install.sh into
# <prefix>/lib/cmake/graspspan/. Use:
#   find_package(graspspan 0.1 REQUIRED)   # with -DCMAKE_PREFIX_PATH=<prefix>
#   target_link_libraries(app PRIVATE graspspan::graspspan)
# Targets:
#   graspspan::graspspan         static library (the default; no runtime dependency)
#   graspspan::graspspan_shared  shared library (libgraspspan.so)
# Both carry the include directory (graspspan.h, graspspan.hpp).
get_filename_component(_graspspan_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)

if(NOT TARGET graspspan::graspspan)
  add_library(graspspan::graspspan STATIC IMPORTED)
  set_target_properties(graspspan::graspspan PROPERTIES
    IMPORTED_LOCATION "${_graspspan_prefix}/lib/libgraspspan.a"
    INTERFACE_INCLUDE_DIRECTORIES "${_graspspan_prefix}/include"
    # System libraries Rust's std needs (`rustc --print native-static-libs`).
    INTERFACE_LINK_LIBRARIES "gcc_s;util;rt;pthread;m;dl;c"
    IMPORTED_LINK_INTERFACE_LANGUAGES "C")
endif()

if(NOT TARGET graspspan::graspspan_shared AND EXISTS "${_graspspan_prefix}/lib/libgraspspan.so")
  add_library(graspspan::graspspan_shared SHARED IMPORTED)
  set_target_properties(graspspan::graspspan_shared PROPERTIES
    IMPORTED_LOCATION "${_graspspan_prefix}/lib/libgraspspan.so"
    IMPORTED_SONAME "libgraspspan.so"
    INTERFACE_INCLUDE_DIRECTORIES "${_graspspan_prefix}/include")
endif()

unset(_graspspan_prefix)
