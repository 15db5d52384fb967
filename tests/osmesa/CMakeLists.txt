# --- The OSMesa API (tests/osmesa/, issue #4): src/gl/osmesa.cpp through its C entry points.
# softgl_osmesa_test: buffer addressing, queries, depth and colour buffers, bad input, contexts
# and threads, against the static library.
softgl_add_test(softgl_osmesa_test SOURCES osmesa_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
# softgl_osmesa_procs_test: OSMesaGetProcAddress against `nm -D` of libsoftgl.so and the
# functions the GL headers declare.
find_file(SOFTGL_GL_H GL/gl.h REQUIRED)
find_file(SOFTGL_GLEXT_H GL/glext.h REQUIRED)
find_file(SOFTGL_GLU_H GL/glu.h REQUIRED)
find_file(SOFTGL_OSMESA_H GL/osmesa.h REQUIRED)
softgl_add_test(softgl_osmesa_procs_test SOURCES osmesa_procs_test.cpp
  LIBS softgl_gl_shared ${CMAKE_DL_LIBS})
target_compile_definitions(softgl_osmesa_procs_test PRIVATE
  SOFTGL_SHARED_LIB="$<TARGET_FILE:softgl_gl_shared>"
  SOFTGL_GL_H="${SOFTGL_GL_H}" SOFTGL_GLEXT_H="${SOFTGL_GLEXT_H}" SOFTGL_GLU_H="${SOFTGL_GLU_H}"
  SOFTGL_OSMESA_H="${SOFTGL_OSMESA_H}")
# osmesa_probe.c built against Mesa's libOSMesa and against libsoftgl: identical output.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
foreach(impl mesa softgl)
  add_executable(osmesa_probe_${impl} osmesa_probe.c)
  set_target_properties(osmesa_probe_${impl} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_compile_options(osmesa_probe_${impl} PRIVATE -Wall -Wextra)
endforeach()
target_link_libraries(osmesa_probe_mesa PRIVATE PkgConfig::OSMESA)
target_link_libraries(osmesa_probe_softgl PRIVATE softgl_gl_shared)
add_test(NAME osmesa_probe_matches_mesa
  COMMAND bash -c "diff <('$<TARGET_FILE:osmesa_probe_mesa>') <('$<TARGET_FILE:osmesa_probe_softgl>')")
set_tests_properties(osmesa_probe_matches_mesa PROPERTIES LABELS mesa
  ENVIRONMENT_MODIFICATION
  "LSAN_OPTIONS=string_append::suppressions=${PROJECT_SOURCE_DIR}/tests/mesa/lsan.supp")
# --- end of OSMesa tests

# --- Installation tests (tests/install/), added from here so that tests/CMakeLists.txt needs
# --- only the one line for tests/osmesa.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../install ${PROJECT_BINARY_DIR}/tests/install)
