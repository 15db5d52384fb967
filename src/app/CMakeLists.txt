# app: the softgl command and the core's demo scenes. The top of the module graph: it links
# the modules below it (util, math, shader, raster) and nothing links to it except tests.
find_package(CLI11 CONFIG REQUIRED)

# Everything but main(), so that tests can render the scenes and run the CLI in-process.
add_library(softgl_app STATIC cli.cpp core_geometry.cpp core_scenes.cpp)
target_link_libraries(softgl_app
  PUBLIC softgl_raster softgl_shader softgl_math softgl_util
  PRIVATE CLI11::CLI11)

add_executable(softgl main.cpp)
target_link_libraries(softgl PRIVATE softgl_app)

if(SOFTGL_BUILD_TESTS)
  softgl_add_test(softgl_app_test SOURCES core_geometry_test.cpp cli_test.cpp LIBS softgl_app)
endif()
