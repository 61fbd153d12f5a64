# The GoogleTest suite. Without GoogleTest it is left out with a warning and the tests below
# still run; with VOFLEET_REQUIRE_TEST_TOOLS (make test) a missing GoogleTest is fatal.
find_package(GTest)
if(GTest_FOUND)
  include(GoogleTest)
  file(GLOB VOFLEET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_*.cpp)
  add_executable(vofleet_tests ${VOFLEET_TEST_SOURCES})
  target_link_libraries(vofleet_tests PRIVATE vofleet::vofleet GTest::gtest GTest::gtest_main)
  vofleet_warnings(vofleet_tests)
  gtest_discover_tests(vofleet_tests DISCOVERY_TIMEOUT 60)
else()
  string(CONCAT missing "GoogleTest not found: the C++ unit tests (vofleet_tests) are not "
    "built. To build them: apt-get install googletest libgtest-dev (Debian), or set GTest_DIR "
    "to GoogleTest's CMake package.")
  if(VOFLEET_REQUIRE_TEST_TOOLS)
    message(FATAL_ERROR "${missing}" " VOFLEET_REQUIRE_TEST_TOOLS is on (make test): a missing "
      "test tool is an error there.")
  endif()
  message(WARNING "${missing}" " To leave out every test: -DBUILD_TESTING=OFF.")
endif()

# The example is configured and built against the installed package, then run.
add_test(NAME install_and_build_example
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/install_and_build_example.cmake)

# vofleet::control and the firmware example cross-built for aarch64 without FCL (not run).
# Without the cross compiler the test is skipped, or fails with VOFLEET_REQUIRE_TEST_TOOLS.
add_test(NAME cross_build_control_aarch64
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cross_aarch64
    -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
    -DREQUIRE_TOOLS=${VOFLEET_REQUIRE_TEST_TOOLS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cross_build_control.cmake)
set_tests_properties(cross_build_control_aarch64 PROPERTIES SKIP_REGULAR_EXPRESSION "^SKIPPED: ")
