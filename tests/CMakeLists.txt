# Integration and image tests (unit tests live beside the code in src/<module>/).

# --- Raster oracle tests: the reference rasterizer (reference_raster.*) and the pipeline
# --- checked against it and against analytic expectations (tests/raster/).
softgl_add_test(softgl_raster_test
  SOURCES reference_raster.cpp
          raster/coverage_test.cpp
          raster/watertight_test.cpp
          raster/clipping_test.cpp
          raster/perspective_test.cpp
  LIBS softgl_raster softgl_shader softgl_math softgl_util)
target_include_directories(softgl_raster_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# --- end of raster oracle tests

# --- Golden images of the core scenes and end-to-end tests of the softgl command
# --- (golden_test.cpp with tests/golden/, cli_e2e_test.cpp).
softgl_add_test(softgl_golden_test SOURCES golden_test.cpp LIBS softgl_app)
target_compile_definitions(softgl_golden_test PRIVATE
  SOFTGL_GOLDEN_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden_failures")
softgl_add_test(softgl_cli_e2e_test SOURCES cli_e2e_test.cpp LIBS softgl_app)
target_compile_definitions(softgl_cli_e2e_test PRIVATE SOFTGL_BINARY="$<TARGET_FILE:softgl>"
  SOFTGL_CLI_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli_e2e")
add_dependencies(softgl_cli_e2e_test softgl)  # the tests run the binary
# --- end of golden and softgl command tests
