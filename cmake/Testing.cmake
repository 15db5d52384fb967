# softgl_add_test(NAME SOURCES a.cpp b.cpp LIBS lib...): one GoogleTest binary, each TEST
# registered with CTest through gtest_discover_tests. Tests run from the build folder with
# SOFTGL_SOURCE_DIR pointing at the source tree (for golden images and test data).
include(GoogleTest)
function(softgl_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main softgl_warnings)
  target_compile_definitions(${name} PRIVATE SOFTGL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SOFTGL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
