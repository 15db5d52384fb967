# gl/: the classic OpenGL C API (GL 1.x fixed function + GL 1.5 buffers), GLU and the
# OSMesa-compatible context, as a state machine on top of raster/ (issue #4). Globbed, so a new
# area (x.cpp, api_x.cpp, glu_x.cpp) needs no edit here.
file(GLOB GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# In-tree users (tests, app) link this static library.
add_library(softgl_gl STATIC ${GL_SOURCES})
target_link_libraries(softgl_gl PUBLIC softgl_raster softgl_shader softgl_math softgl_util
  PRIVATE softgl_warnings softgl_opt)

# libsoftgl.so: what a GL program links instead of -lGL -lGLU / -lOSMesa. The CMake target is
# softgl_gl_shared because the target `softgl` is the command-line executable (src/app); the
# file is libsoftgl.so either way.
add_library(softgl_gl_shared SHARED ${GL_SOURCES})
# Only the entry points are exported: <GL/gl.h>, <GL/glu.h> and <GL/osmesa.h> declare them
# with visibility("default") (GLAPI); everything else, including the static modules linked
# in, stays hidden so that a program's own symbols never collide with softgl's internals.
set_target_properties(softgl_gl_shared PROPERTIES OUTPUT_NAME softgl
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(softgl_gl_shared PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(softgl_gl_shared PRIVATE softgl_raster softgl_shader softgl_math
  softgl_util softgl_warnings softgl_opt)
