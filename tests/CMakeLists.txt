# Integration and image tests (unit tests live beside the code in src/<module>/).

# --- Raster oracle tests: the reference rasterizer (reference_raster.*) and the pipeline
# --- checked against it and against analytic expectations (tests/raster/).
softgl_add_test(softgl_raster_test
  SOURCES reference_raster.cpp
          raster/coverage_test.cpp
          raster/watertight_test.cpp
  LIBS softgl_raster softgl_shader softgl_math softgl_util)
target_include_directories(softgl_raster_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# --- end of raster oracle tests
