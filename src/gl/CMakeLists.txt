# gl/: the classic OpenGL C API (GL 1.x fixed function + GL 1.5 buffers), GLU and the
# OSMesa-compatible context, as a state machine on top of raster/ (issue #4). Globbed, so a new
# area (x.cpp, api_x.cpp, glu_x.cpp) needs no edit here.
file(GLOB GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# In-tree users (tests, app) link this static library.
add_library(softgl_gl STATIC ${GL_SOURCES})
target_link_libraries(softgl_gl PUBLIC softgl_raster softgl_shader softgl_math softgl_util
  PRIVATE softgl_warnings softgl_opt)
set_target_properties(softgl_gl PROPERTIES SOFTGL_HOT ON)

# libsoftgl.so: what a GL program links instead of -lGL -lGLU / -lOSMesa. The CMake target is
# softgl_gl_shared because the target `softgl` is the command-line executable (src/app); the
# file is libsoftgl.so either way.
add_library(softgl_gl_shared SHARED ${GL_SOURCES})
# Only the entry points are exported: <GL/gl.h>, <GL/glu.h> and <GL/osmesa.h> declare them
# with visibility("default") (GLAPI); everything else, including the static modules linked
# in, stays hidden so that a program's own symbols never collide with softgl's internals.
set_target_properties(softgl_gl_shared PROPERTIES OUTPUT_NAME softgl
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON SOFTGL_HOT ON)
target_link_options(softgl_gl_shared PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(softgl_gl_shared PRIVATE softgl_raster softgl_shader softgl_math
  softgl_util softgl_warnings softgl_opt)

# --- Installation: libsoftgl.so (+ soname links), a self-contained libsoftgl.a, the CMake
# --- package softgl (target softgl::softgl, and softgl::softgl_static) and softgl.pc.
# GL programs use the system's <GL/gl.h>, <GL/glu.h> and <GL/osmesa.h> (Debian: libgl-dev,
# libglu1-mesa-dev, libosmesa6-dev); softgl installs no headers of its own.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
find_package(Threads REQUIRED)
set_target_properties(softgl_gl_shared PROPERTIES EXPORT_NAME softgl)
# libsoftgl.a: the objects of softgl_gl and of every module below it, so that -lsoftgl alone
# resolves; it needs only the C++ runtime, libm and threads besides.
add_library(softgl_gl_archive STATIC $<TARGET_OBJECTS:softgl_gl> $<TARGET_OBJECTS:softgl_raster>
  $<TARGET_OBJECTS:softgl_shader> $<TARGET_OBJECTS:softgl_math> $<TARGET_OBJECTS:softgl_util>)
set_target_properties(softgl_gl_archive PROPERTIES OUTPUT_NAME softgl EXPORT_NAME softgl_static
  LINKER_LANGUAGE CXX)
target_link_libraries(softgl_gl_archive INTERFACE stdc++ m Threads::Threads)
install(TARGETS softgl_gl_shared softgl_gl_archive EXPORT softglTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(SOFTGL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/softgl)
install(EXPORT softglTargets NAMESPACE softgl:: DESTINATION ${SOFTGL_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/softglConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/softglConfig.cmake INSTALL_DESTINATION ${SOFTGL_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/softglConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/softglConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/softglConfigVersion.cmake DESTINATION ${SOFTGL_CMAKE_DIR})
# softgl.pc finds its prefix from its own place (${pcfiledir}), so the installed tree can move
# (cmake --install --prefix DIR included).
file(RELATIVE_PATH SOFTGL_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" SOFTGL_PC_TO_PREFIX "${SOFTGL_PC_TO_PREFIX}")
configure_file(softgl.pc.in ${CMAKE_CURRENT_BINARY_DIR}/softgl.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/softgl.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
