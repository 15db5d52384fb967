# Integration and image tests (unit tests live beside the code in src/<module>/).

# --- mesa_diff_test (tests/mesa/): softgl compared with Mesa's OSMesa/llvmpipe ------------
# OSMesa is linked into this test binary only. Registered by hand rather than through
# softgl_add_test so that each test also gets LSAN_OPTIONS with the suppressions for leaks
# inside libOSMesa/LLVM (tests/mesa/lsan.supp); ASan stays on.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(softgl_mesa_diff_test
  mesa/mesa_diff_test.cpp mesa/osmesa_renderer.cpp mesa/softgl_renderer.cpp)
target_link_libraries(softgl_mesa_diff_test PRIVATE softgl_raster softgl_shader softgl_math
  softgl_util PkgConfig::OSMESA GTest::gtest GTest::gtest_main softgl_warnings)
target_compile_definitions(softgl_mesa_diff_test PRIVATE SOFTGL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(softgl_mesa_diff_test DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SOFTGL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
             ENVIRONMENT_MODIFICATION
             "LSAN_OPTIONS=string_append::suppressions=${CMAKE_CURRENT_SOURCE_DIR}/mesa/lsan.supp"
             LABELS mesa)
# --- end mesa_diff_test -------------------------------------------------------------------

# --- Raster oracle tests: the reference rasterizer (reference_raster.*) and the pipeline
# --- checked against it and against analytic expectations (tests/raster/).
softgl_add_test(softgl_raster_test
  SOURCES reference_raster.cpp
          raster/coverage_test.cpp
          raster/watertight_test.cpp
          raster/clipping_test.cpp
          raster/perspective_test.cpp
          raster/depth_precision_test.cpp
          raster/painter_test.cpp
          raster/lines_points_test.cpp
          raster/bad_input_test.cpp
          raster/state_test.cpp
          raster/threads_test.cpp
          raster/coarse_depth_test.cpp
          raster/simd_test.cpp
          raster/direct_color_test.cpp
          raster/vertex_processor_test.cpp
          raster/fast_clear_test.cpp
          raster/setup_batch_test.cpp
          raster/deferred_shading_test.cpp
  LIBS softgl_raster softgl_shader softgl_math softgl_util)
target_include_directories(softgl_raster_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The SIMD builds of the triangle kernel, the batch set-up and the fragment-stage lanes define
# nothing outside their own namespaces.
add_test(NAME raster_kernel_symbols
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/raster/check_kernel_symbols.sh
          $<TARGET_OBJECTS:softgl_raster> $<TARGET_OBJECTS:softgl_shader>
  COMMAND_EXPAND_LISTS)
# --- end of raster oracle tests

# --- Golden images of every catalog entry and end-to-end tests of the softgl command
# --- (golden_test.cpp with tests/golden/ and its README.md, cli_e2e_test.cpp).
softgl_add_test(softgl_golden_test SOURCES golden_test.cpp LIBS softgl_app)
target_compile_definitions(softgl_golden_test PRIVATE
  SOFTGL_GOLDEN_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden_failures")
# stb_image reads back the GIFs `softgl animate` and `softgl gallery` write.
softgl_add_test(softgl_cli_e2e_test SOURCES cli_e2e_test.cpp LIBS softgl_app PkgConfig::STB)
target_compile_definitions(softgl_cli_e2e_test PRIVATE SOFTGL_BINARY="$<TARGET_FILE:softgl>"
  SOFTGL_CLI_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli_e2e")
add_dependencies(softgl_cli_e2e_test softgl)  # the tests run the binary
# --- end of golden and softgl command tests

# --- Module layering: no module includes a header of a module above it (ARCHITECTURE.md).
add_test(NAME module_dependencies_point_downward
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_module_deps.sh ${PROJECT_SOURCE_DIR})

# --- GL layer (tests/gl/, issue #4): its own CMakeLists.txt.
add_subdirectory(gl)
# --- GLU (tests/glu/, issue #4): its own CMakeLists.txt, once it exists.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/glu/CMakeLists.txt)
  add_subdirectory(glu)
endif()
# --- Texturing and pixel transfer (tests/texture/, issue #4): its own CMakeLists.txt.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/texture/CMakeLists.txt)
  add_subdirectory(texture)
endif()
# --- OSMesa API and installation (tests/osmesa/, tests/install/, issue #4): own CMakeLists.txt.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/osmesa/CMakeLists.txt)
  add_subdirectory(osmesa)
endif()
