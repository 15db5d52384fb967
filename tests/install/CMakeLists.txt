# --- Installation (tests/install/): cmake --install into a temporary prefix, then a GL program
# --- built against it with find_package(softgl) and with pkg-config (install_test.sh).
# Sanitizer builds install an instrumented library, so the example gets the same flags.
set(SOFTGL_INSTALL_TEST_FLAGS "")
if(SOFTGL_SANITIZE)
  set(SOFTGL_INSTALL_TEST_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME install_and_build_against_softgl
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/example ${CMAKE_CURRENT_BINARY_DIR}/work
          ${CMAKE_C_COMPILER} "${SOFTGL_INSTALL_TEST_FLAGS}")
set_tests_properties(install_and_build_against_softgl PROPERTIES LABELS install TIMEOUT 120)
