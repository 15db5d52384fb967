add_library(softgl_raster STATIC
  binner.cpp clipper.cpp fragment_ops.cpp framebuffer.cpp pipeline.cpp primitive_assembly.cpp
  setup.cpp tile_rasterizer.cpp vertex_processor.cpp)
target_link_libraries(softgl_raster PUBLIC softgl_shader softgl_math softgl_util)
