# --- GL layer (tests/gl/, issue #4): error semantics and matrices through the C API
# --- (softgl_gl_test), and the differential test: gl_program.cpp built twice, against
# --- Mesa's libOSMesa and against softgl's shared library, images compared (softgl_gl_diff_test).
softgl_add_test(softgl_gl_test SOURCES gl_api_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
add_executable(gl_program_mesa gl_program.cpp)
target_link_libraries(gl_program_mesa PRIVATE PkgConfig::OSMESA softgl_warnings)
add_executable(gl_program_softgl gl_program.cpp)
target_link_libraries(gl_program_softgl PRIVATE softgl_gl_shared softgl_warnings)
softgl_add_test(softgl_gl_diff_test SOURCES gl_diff_test.cpp)
target_compile_definitions(softgl_gl_diff_test PRIVATE
  GL_PROGRAM_MESA="$<TARGET_FILE:gl_program_mesa>"
  GL_PROGRAM_SOFTGL="$<TARGET_FILE:gl_program_softgl>"
  SOFTGL_GL_DIFF_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/gl_diff")
add_dependencies(softgl_gl_diff_test gl_program_mesa gl_program_softgl)
# --- end of GL layer tests
