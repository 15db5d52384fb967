add_library(softgl_util STATIC error.cpp string_printf.cpp image.cpp gif_writer.cpp thread_pool.cpp
  simd_target.cpp)
set_source_files_properties(simd_target.cpp PROPERTIES
  COMPILE_DEFINITIONS "SGL_HAVE_X86_BUILDS=${SOFTGL_X86_BUILDS}")
find_package(Threads REQUIRED)
target_include_directories(softgl_util PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(softgl_util PUBLIC softgl_warnings softgl_opt Threads::Threads PRIVATE PkgConfig::STB)

if(SOFTGL_BUILD_TESTS)
  # The GIF test decodes with stb_image, an independent decoder.
  softgl_add_test(softgl_util_test SOURCES gif_writer_test.cpp LIBS softgl_util PkgConfig::STB)
endif()
