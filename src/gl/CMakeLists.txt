# gl/: the classic OpenGL state machine and C API on top of raster/ (issue #4).
add_library(softgl_gl STATIC context.cpp api.cpp osmesa.cpp)
target_link_libraries(softgl_gl PUBLIC softgl_raster softgl_shader softgl_math softgl_util
  PRIVATE softgl_warnings softgl_opt)

# The shared library a GL program links instead of -lGL / -lOSMesa. Named softgl_gl for now
# because the target name `softgl` is the command-line executable (src/app); the final library
# name is still open (issue #4).
add_library(softgl_gl_shared SHARED context.cpp api.cpp osmesa.cpp)
set_target_properties(softgl_gl_shared PROPERTIES OUTPUT_NAME softgl_gl)
target_link_libraries(softgl_gl_shared PRIVATE softgl_raster softgl_shader softgl_math
  softgl_util softgl_warnings softgl_opt)
