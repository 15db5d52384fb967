# --- GL layer (tests/gl/, issue #4): error semantics and matrices through the C API
# --- (softgl_gl_test), and the differential suite below (softgl_gl_diff_test).
softgl_add_test(softgl_gl_test SOURCES gl_api_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
softgl_add_test(softgl_gl_attrib_test SOURCES gl_attrib_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
# Fixed function's inline colour (Program::directColor) against its fragment stage.
softgl_add_test(softgl_gl_direct_test SOURCES fixed_function_direct_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
target_include_directories(softgl_gl_direct_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Fixed function's vertex batches (SIMD lanes) against vertex().
softgl_add_test(softgl_gl_vertices_test SOURCES fixed_function_vertices_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
# --- Error semantics, behaviour and stress through the C API (gl_test_util.h shared).
softgl_add_test(softgl_gl_errors_test SOURCES gl_errors_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
softgl_add_test(softgl_gl_semantics_test SOURCES gl_semantics_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
softgl_add_test(softgl_gl_stress_test SOURCES gl_stress_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
# --- GL differential suite (issue #4): every programs/NAME.c is linked with harness.c twice,
# --- glprog_NAME_mesa (Mesa's libOSMesa + libGLU) and glprog_NAME_softgl (libsoftgl, which
# --- provides GL, GLU and OSMesa); softgl_gl_diff_test compares their images as
# --- expectations.txt says. A program marked `pending` there gets its softgl executable
# --- only as an explicit target (EXCLUDE_FROM_ALL: `ninja glprog_NAME_softgl` to try it),
# --- because the entry points it calls may not exist yet.
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
set(GL_DIFF_EXPECTATIONS ${CMAKE_CURRENT_SOURCE_DIR}/expectations.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GL_DIFF_EXPECTATIONS})
file(STRINGS ${GL_DIFF_EXPECTATIONS} GL_DIFF_PENDING_LINES REGEX "^[A-Za-z0-9_]+[ \t]+pending")
set(GL_DIFF_PENDING "")
foreach(line IN LISTS GL_DIFF_PENDING_LINES)
  string(REGEX MATCH "^[A-Za-z0-9_]+" name "${line}")
  list(APPEND GL_DIFF_PENDING ${name})
endforeach()
set(GL_DIFF_C_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
add_library(glprog_harness OBJECT harness.c)
set_target_properties(glprog_harness PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_compile_options(glprog_harness PRIVATE ${GL_DIFF_C_WARNINGS})
file(GLOB GL_DIFF_PROGRAMS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.c)
set(GL_DIFF_TARGETS "")
foreach(src IN LISTS GL_DIFF_PROGRAMS)
  get_filename_component(name ${src} NAME_WE)
  foreach(impl mesa softgl)
    set(exe glprog_${name}_${impl})
    if(impl STREQUAL "softgl" AND name IN_LIST GL_DIFF_PENDING)
      add_executable(${exe} EXCLUDE_FROM_ALL ${src} $<TARGET_OBJECTS:glprog_harness>)
    else()
      add_executable(${exe} ${src} $<TARGET_OBJECTS:glprog_harness>)
      list(APPEND GL_DIFF_TARGETS ${exe})
    endif()
    set_target_properties(${exe} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/programs)
    target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${exe} PRIVATE ${GL_DIFF_C_WARNINGS})
    if(impl STREQUAL "mesa")
      target_link_libraries(${exe} PRIVATE PkgConfig::OSMESA PkgConfig::GLU m)
    else()
      target_link_libraries(${exe} PRIVATE softgl_gl_shared m)
    endif()
  endforeach()
endforeach()
softgl_add_test(softgl_gl_diff_test SOURCES gl_diff_test.cpp LIBS softgl_util)
target_compile_definitions(softgl_gl_diff_test PRIVATE
  GL_DIFF_EXPECTATIONS="${GL_DIFF_EXPECTATIONS}"
  GL_DIFF_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/programs"
  GL_DIFF_PROGRAM_DIR="${CMAKE_CURRENT_BINARY_DIR}/programs"
  GL_DIFF_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/gl_diff")
add_dependencies(softgl_gl_diff_test ${GL_DIFF_TARGETS})
# --- end of GL layer tests
