# Texturing and pixel transfer (issue #4): the sampler against Mesa's llvmpipe
# (softgl_sampler_mesa_test: links OSMesa and softgl_shader only, no softgl GL symbols),
# the sampler's hand-computed cases and the texture / pixel-store / glReadPixels C API through
# softgl's OSMesa context (softgl_texture_api_test).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Registered by hand (not softgl_add_test) to give LSan the suppressions for leaks inside
# libOSMesa/LLVM, as tests/mesa does.
add_executable(softgl_sampler_mesa_test sampler_mesa_test.cpp)
target_link_libraries(softgl_sampler_mesa_test PRIVATE softgl_shader softgl_math softgl_util
  PkgConfig::OSMESA GTest::gtest GTest::gtest_main softgl_warnings)
gtest_discover_tests(softgl_sampler_mesa_test DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT_MODIFICATION
             "LSAN_OPTIONS=string_append::suppressions=${PROJECT_SOURCE_DIR}/tests/mesa/lsan.supp"
             LABELS mesa)
softgl_add_test(softgl_texture_api_test SOURCES texture_api_test.cpp sampler_test.cpp
  LIBS softgl_gl softgl_raster softgl_shader softgl_math softgl_util)
# glu_image_diff.c built against Mesa and against libsoftgl: identical text output.
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
foreach(impl mesa softgl)
  add_executable(glu_image_diff_${impl} glu_image_diff.c)
  set_target_properties(glu_image_diff_${impl} PROPERTIES C_STANDARD 11)
endforeach()
target_link_libraries(glu_image_diff_mesa PRIVATE PkgConfig::OSMESA PkgConfig::GLU)
target_link_libraries(glu_image_diff_softgl PRIVATE softgl_gl_shared)
add_test(NAME glu_image_diff_matches_mesa
  COMMAND bash -c "diff <('$<TARGET_FILE:glu_image_diff_mesa>') <('$<TARGET_FILE:glu_image_diff_softgl>')")
set_tests_properties(glu_image_diff_matches_mesa PROPERTIES LABELS mesa
  ENVIRONMENT_MODIFICATION
  "LSAN_OPTIONS=string_append::suppressions=${PROJECT_SOURCE_DIR}/tests/mesa/lsan.supp")
