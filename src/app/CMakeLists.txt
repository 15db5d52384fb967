# app: the softgl command, the catalog (app/catalog.h) and its three sections: the core's
# scenes, the assignment's tasks and the lecture's demos. The top of the module graph: it
# links every module below it and nothing links to it except tests.
find_package(CLI11 CONFIG REQUIRED)

# Everything but main() and the tests, so that tests can render the entries and run the CLI
# in-process. Globbed, so a new section or helper file (x.cpp, with x_test.cpp beside it)
# needs no edit here.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM APP_SOURCES ${APP_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(softgl_app STATIC ${APP_SOURCES})
target_link_libraries(softgl_app
  PUBLIC softgl_raster softgl_shader softgl_math softgl_util
  PRIVATE CLI11::CLI11)
# scene/ and io/ define their libraries only once they have sources.
foreach(lib softgl_io softgl_scene)
  if(TARGET ${lib})
    target_link_libraries(softgl_app PUBLIC ${lib})
  endif()
endforeach()

add_executable(softgl main.cpp)
target_link_libraries(softgl PRIVATE softgl_app)

if(SOFTGL_BUILD_TESTS AND APP_TESTS)
  softgl_add_test(softgl_app_test SOURCES ${APP_TESTS} LIBS softgl_app)
endif()
