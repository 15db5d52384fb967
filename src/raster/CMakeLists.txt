# The triangle kernel (tile_rasterizer_simd.inc) and the batch set-up (setup_simd.inc) are built
# once per instruction set; each build lives in its own namespace (sgl::simd_<name>) and is
# flattened, so no inline function is shared between builds compiled with different -m flags
# (tests/raster checks the objects' symbols). -ffp-contract=off keeps a*b+c two roundings in every build: the builds must give
# the same pixels. The scalar build is kept free of auto-vectorisation: it is the reference.
set(SOFTGL_KERNEL_SOURCES tile_rasterizer_scalar.cpp tile_rasterizer_vector.cpp setup_scalar.cpp
  setup_vector.cpp)
set_source_files_properties(tile_rasterizer_scalar.cpp setup_scalar.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-tree-vectorize;-fno-tree-slp-vectorize")
# -Wno-psabi: GCC notes that 32-byte vector arguments changed ABI in GCC 4.6; every function
# taking them here is inline and local to this build, so no ABI is involved.
set_source_files_properties(tile_rasterizer_vector.cpp setup_vector.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
# The avx512 target (util/simd_target.h) runs the AVX2 kernel: its lanes are a quad's four
# doubles, which AVX2 already holds in one register.
if(SOFTGL_X86_BUILDS)
  list(APPEND SOFTGL_KERNEL_SOURCES tile_rasterizer_avx2.cpp setup_avx2.cpp)
  set_source_files_properties(tile_rasterizer_avx2.cpp setup_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off;-mavx2")
endif()
set_source_files_properties(tile_rasterizer.cpp setup.cpp PROPERTIES
  COMPILE_DEFINITIONS "SGL_HAVE_AVX2_BUILD=${SOFTGL_X86_BUILDS}")

add_library(softgl_raster STATIC
  binner.cpp clipper.cpp fragment_ops.cpp framebuffer.cpp pipeline.cpp primitive_assembly.cpp
  setup.cpp tile_rasterizer.cpp vertex_processor.cpp ${SOFTGL_KERNEL_SOURCES})
target_link_libraries(softgl_raster PUBLIC softgl_shader softgl_math softgl_util)
set_target_properties(softgl_raster PROPERTIES SOFTGL_HOT ON)
