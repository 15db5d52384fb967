# builtin_lanes.inc is built once per instruction set, like raster's triangle kernel (see
# src/raster/CMakeLists.txt): -ffp-contract=off in each, so that every build gives the same
# colours.
set(SOFTGL_LANES_SOURCES builtin_lanes_vector.cpp)
set_source_files_properties(builtin_lanes_vector.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
if(SOFTGL_X86_BUILDS)
  list(APPEND SOFTGL_LANES_SOURCES builtin_lanes_avx2.cpp builtin_lanes_avx512.cpp)
  set_source_files_properties(builtin_lanes_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi;-mavx2")
  set_source_files_properties(builtin_lanes_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi;-mavx2;-mavx512f;-mavx512vl;-mavx512dq")
endif()
set_source_files_properties(builtin_programs.cpp PROPERTIES
  COMPILE_DEFINITIONS "SGL_HAVE_X86_BUILDS=${SOFTGL_X86_BUILDS}")
add_library(softgl_shader STATIC shader.cpp builtin_programs.cpp texture.cpp
  ${SOFTGL_LANES_SOURCES})
target_link_libraries(softgl_shader PUBLIC softgl_math softgl_util)
set_target_properties(softgl_shader PROPERTIES SOFTGL_HOT ON)
if(SOFTGL_BUILD_TESTS)
  softgl_add_test(softgl_shader_test SOURCES builtin_programs_test.cpp LIBS softgl_shader)
endif()
