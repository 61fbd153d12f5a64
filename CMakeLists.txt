cmake_minimum_required(VERSION 3.18)

# The version lives here and only here: the Python package, the generated header and the
# catkin package.xml all take it from this line.
project(vofleet VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(VOFLEET_TOP_LEVEL ON)
else()
  set(VOFLEET_TOP_LEVEL OFF)
endif()

# Tests: CTest's standard switch BUILD_TESTING (the cache option include(CTest) would make),
# defined here at the top level only. VOFLEET_BUILD_TESTS is vofleet's own switch within it:
# on by default at the top level, off as a subproject (whose parent's BUILD_TESTING is about the
# parent's tests), and forced off whenever BUILD_TESTING is off.
include(CMakeDependentOption)
if(VOFLEET_TOP_LEVEL)
  option(BUILD_TESTING "Build the tests" ON)
endif()
cmake_dependent_option(VOFLEET_BUILD_TESTS "Build vofleet's tests (when BUILD_TESTING is on)"
  ${VOFLEET_TOP_LEVEL} "BUILD_TESTING" OFF)
# A test tool that is missing leaves its tests out, so that the library builds without them:
# GoogleTest with a configure warning, the aarch64 cross compiler as a skipped ctest test.
# `make test` turns this on: there a missing tool is an error, so that CI cannot pass with
# tests left out. -DBUILD_TESTING=ON does not do it: that is the default, and a configure
# cannot tell the default from a value given on the command line once it is in the cache.
option(VOFLEET_REQUIRE_TEST_TOOLS "Fail, not skip, when a test tool is missing" OFF)
option(VOFLEET_BUILD_EXAMPLES "Build the C++ examples" OFF)
option(VOFLEET_BUILD_PYTHON "Build the pybind11 module vofleet._core" OFF)
option(VOFLEET_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(VOFLEET_BUILD_BENCHMARKS "Build the C++ benchmarks in benchmarks/" OFF)
# Firmware: only vofleet::control (no FCL, no simulation, tests or Python), for example when
# cross-compiling for a robot's ARM board. VOFLEET_BUILD_CONTROL_TESTS adds vofleet_control_tests,
# the tests that need vofleet::control alone, to run on the board (or under qemu-user).
option(VOFLEET_CONTROL_ONLY "Build and install only vofleet::control" OFF)
option(VOFLEET_BUILD_CONTROL_TESTS "With VOFLEET_CONTROL_ONLY: build vofleet_control_tests too" OFF)
# GoogleTest from its sources instead of find_package(GTest), for a cross build, where the host's
# libraries do not link (Debian's googletest package: /usr/src/googletest).
set(VOFLEET_GTEST_SOURCE_DIR "" CACHE PATH "Build GoogleTest from these sources (empty: find_package)")
if(VOFLEET_CONTROL_ONLY)
  if(NOT VOFLEET_BUILD_CONTROL_TESTS)
    set(VOFLEET_BUILD_TESTS OFF)
  endif()
  set(VOFLEET_BUILD_PYTHON OFF)
  set(VOFLEET_BUILD_BENCHMARKS OFF)
endif()

# Install rules (libraries, headers, the CMake package, pkg-config files) at the top level; as a
# subproject (add_subdirectory, FetchContent) only when the parent asks for them.
option(VOFLEET_INSTALL "Install vofleet's libraries, headers, CMake package and pkg-config files"
  ${VOFLEET_TOP_LEVEL})

# The build type is the parent's business when vofleet is a subproject.
if(VOFLEET_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(NOT VOFLEET_CONTROL_ONLY)
  find_package(fcl 0.6 REQUIRED)
  find_package(Threads REQUIRED)  # the simulation's control phase (WorldConfig::threads)
endif()

# Warnings on our own targets only, never pushed on the directory.
function(vofleet_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wno-sign-conversion)
    if(VOFLEET_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

# The two libraries, each in its folder (headers in include/vofleet/ there):
# vofleet::control (cpp/control): what a robot's own computer runs; Eigen and the standard library.
# vofleet::vofleet (cpp/sim): humans, sensing, the neighbour index, the FCL collision world and
# the simulation, on top of vofleet::control; headers vofleet/sim/*.hpp.
set(VOFLEET_INSTALL_TARGETS vofleet_control)
set(VOFLEET_SIM_PC "")
add_subdirectory(cpp/control)
if(NOT VOFLEET_CONTROL_ONLY)
  add_subdirectory(cpp/sim)
  list(APPEND VOFLEET_INSTALL_TARGETS vofleet)
  set(VOFLEET_SIM_PC vofleet)
endif()
# Shared builds (BUILD_SHARED_LIBS): the ABI may change with every minor version before 1.0, as
# the CMake package's version compatibility (SameMinorVersion) says.
set_target_properties(${VOFLEET_INSTALL_TARGETS} PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

if(VOFLEET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(VOFLEET_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(VOFLEET_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(VOFLEET_BUILD_PYTHON)
  add_subdirectory(python/src)
endif()

# The C++ package: find_package(vofleet [COMPONENTS control sim]) with vofleet::control (the
# controllers, for firmware) and vofleet::vofleet (the simulation, component sim), and a
# pkg-config file for each (vofleet-control, vofleet). A control-only installation
# (VOFLEET_CONTROL_ONLY) has the component control alone.
if(VOFLEET_INSTALL AND NOT SKBUILD)
  install(TARGETS ${VOFLEET_INSTALL_TARGETS} EXPORT vofleetTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY cpp/control/include/vofleet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  if(NOT VOFLEET_CONTROL_ONLY)
    install(DIRECTORY cpp/sim/include/vofleet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/vofleet/version.hpp
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vofleet)
  set(VOFLEET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vofleet)
  install(EXPORT vofleetTargets NAMESPACE vofleet:: DESTINATION ${VOFLEET_CMAKE_DIR})
  if(VOFLEET_CONTROL_ONLY)
    set(VOFLEET_COMPONENTS control)
  else()
    set(VOFLEET_COMPONENTS control sim)
  endif()
  configure_package_config_file(cmake/vofleetConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/vofleetConfig.cmake INSTALL_DESTINATION ${VOFLEET_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vofleetConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vofleetConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/vofleetConfigVersion.cmake DESTINATION ${VOFLEET_CMAKE_DIR})
  # pkg-config: the prefix found from the file's own place, so that an unpacked or moved
  # installation works as well as the one at CMAKE_INSTALL_PREFIX.
  set(VOFLEET_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  file(RELATIVE_PATH VOFLEET_PC_TO_PREFIX "/root/${VOFLEET_PC_DIR}" "/root")
  string(REGEX REPLACE "/$" "" VOFLEET_PC_TO_PREFIX "${VOFLEET_PC_TO_PREFIX}")
  set(VOFLEET_PC_PREFIX "\${pcfiledir}/${VOFLEET_PC_TO_PREFIX}")
  # A static libvofleet needs FCL and the threads on the consumer's link line, --static or not.
  if(BUILD_SHARED_LIBS)
    set(VOFLEET_PC_STATIC_REQUIRES "")
    set(VOFLEET_PC_STATIC_LIBS "")
  else()
    set(VOFLEET_PC_STATIC_REQUIRES ", fcl")
    set(VOFLEET_PC_STATIC_LIBS " -pthread")
  endif()
  foreach(pc vofleet-control ${VOFLEET_SIM_PC})
    configure_file(cmake/${pc}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc @ONLY)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc DESTINATION ${VOFLEET_PC_DIR})
  endforeach()
endif()

# make deb: a Debian package of what is installed (CPack). Built control-only it is the firmware
# package, libvofleet-control-dev: headers, the static library, the CMake package and the
# pkg-config file, needing Eigen's headers and nothing else (no FCL).
if(VOFLEET_TOP_LEVEL AND VOFLEET_INSTALL AND NOT SKBUILD)
  if(VOFLEET_CONTROL_ONLY)
    set(CPACK_PACKAGE_NAME libvofleet-control-dev)
    set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.3)")
    set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "vofleet's controllers for robot firmware (C++17, Eigen only)")
  else()
    set(CPACK_PACKAGE_NAME libvofleet-dev)
    set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.3), libfcl-dev (>= 0.6)")
    set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "vofleet's controllers and simulation (C++17, Eigen, FCL)")
  endif()
  set(CPACK_PACKAGE_VENDOR "vofleet developers")
  set(CPACK_PACKAGE_CONTACT "vofleet developers <vofleet@example.org>")
  set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
  set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
  set(CPACK_DEBIAN_PACKAGE_LICENSE BSD-3-Clause)
  set(CPACK_GENERATOR DEB)
  include(CPack)
endif()
