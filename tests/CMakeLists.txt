# The GoogleTest suites. Without GoogleTest they are left out with a warning and the tests below
# still run; with VOFLEET_REQUIRE_TEST_TOOLS (make test) a missing GoogleTest is fatal.
#
# Two executables: vofleet_control_tests, the tests that need vofleet::control alone (the
# controllers, the planner, the geometry; no simulation, no FCL), which also build and run for
# the robot's board (cmake/cross_build_control.cmake runs them under qemu-user), and
# vofleet_tests, every other test_*.cpp. A new test file goes to vofleet_tests unless it is named
# below. The control executable links the allocation counter (cpp/allocation_counter.cpp), which
# replaces malloc and operator new for the whole process: the allocation tests are there.
if(VOFLEET_GTEST_SOURCE_DIR)
  # GoogleTest built here from its sources (Debian's googletest package ships them in
  # /usr/src/googletest): a cross build cannot link the host's libraries.
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(${VOFLEET_GTEST_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  set(GTest_FOUND TRUE)
else()
  find_package(GTest)
endif()
if(GTest_FOUND)
  include(GoogleTest)
  set(VOFLEET_CONTROL_TEST_SOURCES
    test_allocation_counter.cpp
    test_controller.cpp
    test_detour.cpp
    test_diff_drive.cpp
    test_fields.cpp
    test_formation.cpp
    test_geometry.cpp
    test_pure_pursuit.cpp
    test_vo_cones.cpp
    test_vo_fallback.cpp
    test_vo_lattice.cpp
    test_vo_params.cpp
    test_vo_planner.cpp
    test_vo_planner_search.cpp)
  list(TRANSFORM VOFLEET_CONTROL_TEST_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/cpp/)
  add_executable(vofleet_control_tests ${VOFLEET_CONTROL_TEST_SOURCES}
    ${CMAKE_CURRENT_SOURCE_DIR}/cpp/allocation_counter.cpp)
  target_link_libraries(vofleet_control_tests PRIVATE vofleet::control GTest::gtest GTest::gtest_main)
  vofleet_warnings(vofleet_control_tests)
  # A cross build's binary runs on the target only: cross_build_control.cmake runs it there.
  if(NOT CMAKE_CROSSCOMPILING)
    gtest_discover_tests(vofleet_control_tests DISCOVERY_TIMEOUT 60)
  endif()
  if(NOT VOFLEET_CONTROL_ONLY)
    file(GLOB VOFLEET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_*.cpp)
    list(REMOVE_ITEM VOFLEET_TEST_SOURCES ${VOFLEET_CONTROL_TEST_SOURCES})
    add_executable(vofleet_tests ${VOFLEET_TEST_SOURCES})
    target_link_libraries(vofleet_tests PRIVATE vofleet::vofleet GTest::gtest GTest::gtest_main)
    vofleet_warnings(vofleet_tests)
    gtest_discover_tests(vofleet_tests DISCOVERY_TIMEOUT 60)
  endif()
else()
  string(CONCAT missing "GoogleTest not found: the C++ unit tests (vofleet_tests, "
    "vofleet_control_tests) are not built. To build them: apt-get install googletest libgtest-dev "
    "(Debian), or set GTest_DIR to GoogleTest's CMake package.")
  if(VOFLEET_REQUIRE_TEST_TOOLS)
    message(FATAL_ERROR "${missing}" " VOFLEET_REQUIRE_TEST_TOOLS is on (make test): a missing "
      "test tool is an error there.")
  endif()
  message(WARNING "${missing}" " To leave out every test: -DBUILD_TESTING=OFF.")
endif()

# Control only (firmware, VOFLEET_BUILD_CONTROL_TESTS): the tests below build the full tree.
if(VOFLEET_CONTROL_ONLY)
  return()
endif()

# The example is configured and built against the installed package, then run.
add_test(NAME install_and_build_example
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/install_and_build_example.cmake)

# The Debian package of the control library (make deb), built against, with find_package
# COMPONENTS and pkg-config; the CMake package's manners as a subproject.
add_test(NAME debian_package_control
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/debian_package
    -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/debian_package.cmake)

# vofleet::control, its tests (vofleet_control_tests) and the firmware example cross-built for
# aarch64 without FCL, against GoogleTest built from Debian's sources, and run under qemu-user.
# Without the cross compiler, GoogleTest's sources or qemu the test is skipped, or fails with
# VOFLEET_REQUIRE_TEST_TOOLS.
add_test(NAME cross_build_control_aarch64
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cross_aarch64
    -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
    -DREQUIRE_TOOLS=${VOFLEET_REQUIRE_TEST_TOOLS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cross_build_control.cmake)
set_tests_properties(cross_build_control_aarch64 PROPERTIES SKIP_REGULAR_EXPRESSION "^SKIPPED: ")
