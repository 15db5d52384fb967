# --- GLU (tests/glu/, issue #4): src/gl/glu.cpp and glu_quadric.cpp.
# Mesa's libGLU is a test-only dependency: it is linked into glu_trace_mesa only.
pkg_check_modules(SGL_MESA_GLU REQUIRED IMPORTED_TARGET glu)

# The quadric source: glu_quadric.cc while the glNormal3f/glTexCoord2f entry points it calls
# are not in libsoftgl yet (src/gl globs *.cpp only), glu_quadric.cpp once they are.
set(GLU_QUADRIC_SOURCE ${PROJECT_SOURCE_DIR}/src/gl/glu_quadric.cpp)
if(NOT EXISTS ${GLU_QUADRIC_SOURCE})
  set(GLU_QUADRIC_SOURCE ${PROJECT_SOURCE_DIR}/src/gl/glu_quadric.cc)
endif()
set(GLU_SOURCES ${PROJECT_SOURCE_DIR}/src/gl/glu.cpp ${GLU_QUADRIC_SOURCE})

# softgl_glu_trace_test: the GL call streams of Mesa's libGLU and of softgl's GLU, recorded
# by glu_trace_program.cpp's stubs and compared (glu_trace_test.cpp). Both programs export
# their stubs (ENABLE_EXPORTS = -rdynamic) so that libGLU's gl* references bind to them.
foreach(impl mesa softgl)
  add_executable(glu_trace_${impl} glu_trace_program.cpp)
  set_target_properties(glu_trace_${impl} PROPERTIES ENABLE_EXPORTS ON)
  target_link_libraries(glu_trace_${impl} PRIVATE softgl_warnings)
endforeach()
target_link_libraries(glu_trace_mesa PRIVATE PkgConfig::SGL_MESA_GLU)
target_sources(glu_trace_softgl PRIVATE ${GLU_SOURCES})
softgl_add_test(softgl_glu_trace_test SOURCES glu_trace_test.cpp)
target_compile_definitions(softgl_glu_trace_test PRIVATE
  GLU_TRACE_MESA="$<TARGET_FILE:glu_trace_mesa>"
  GLU_TRACE_SOFTGL="$<TARGET_FILE:glu_trace_softgl>")
add_dependencies(softgl_glu_trace_test glu_trace_mesa glu_trace_softgl)

# softgl_glu_quadric_test: properties of the quadrics that follow from the GLU spec alone
# (positions on the surface, outward normals, front faces, texture range) and bad input,
# recorded by the test's own GL stubs around the quadric source compiled in.
softgl_add_test(softgl_glu_quadric_test SOURCES glu_quadric_test.cpp ${GLU_QUADRIC_SOURCE})

# softgl_glu_test: gluPerspective/LookAt/Ortho2D/PickMatrix on softgl's matrix stacks and
# gluProject/UnProject, against glm; through softgl's OSMesa context (softgl_gl).
softgl_add_test(softgl_glu_test SOURCES glu_test.cpp LIBS softgl_gl glm::glm)
# --- end of GLU tests
