# scene/: node hierarchy, bones, cameras, geometry, half-edge meshes, picking, the legacygl
# layer. Sources are globbed so that each file pair (x.h/x.cpp + x_test.cpp) is self-contained.
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB SCENE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM SCENE_SOURCES ${SCENE_TESTS} "")
if(NOT SCENE_SOURCES)
  return()
endif()
add_library(softgl_scene STATIC ${SCENE_SOURCES})
target_link_libraries(softgl_scene PUBLIC softgl_raster softgl_shader softgl_math softgl_util)
if(SOFTGL_BUILD_TESTS AND SCENE_TESTS)
  softgl_add_test(softgl_scene_test SOURCES ${SCENE_TESTS} LIBS softgl_scene glm::glm)
endif()
