add_library(softgl_math STATIC mat.cpp quat.cpp transform.cpp)
target_link_libraries(softgl_math PUBLIC softgl_util)
if(SOFTGL_BUILD_TESTS)
  softgl_add_test(softgl_math_test SOURCES vec_test.cpp mat_test.cpp quat_test.cpp transform_test.cpp
                  LIBS softgl_math glm::glm)
endif()
