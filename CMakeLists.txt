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

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(NOT VOFLEET_CONTROL_ONLY)
  find_package(fcl 0.6 REQUIRED)
  find_package(Threads REQUIRED)  # the simulation's control phase (WorldConfig::threads)
endif()

configure_file(cpp/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/vofleet/version.hpp @ONLY)

# vofleet::control: what a robot's own computer runs (kinematics, Pure Pursuit, formations,
# detours, the VO planner). Eigen and the standard library only: it builds for an ARM board
# without FCL.
# Every source of cpp/src but the two of the simulation part below.
set(VOFLEET_SIMULATION_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/collision_world.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/simulation.cpp)
file(GLOB VOFLEET_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/*.cpp)
list(REMOVE_ITEM VOFLEET_CONTROL_SOURCES ${VOFLEET_SIMULATION_SOURCES})
add_library(vofleet_control ${VOFLEET_CONTROL_SOURCES})
add_library(vofleet::control ALIAS vofleet_control)
target_compile_features(vofleet_control PUBLIC cxx_std_17)
set_target_properties(vofleet_control PROPERTIES
  CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME control)
target_include_directories(vofleet_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vofleet_control PUBLIC Eigen3::Eigen)
# The planner's pass over every sample at once (VoPlanner::cone_filter) vectorises only when
# GCC may evaluate a comparison whether or not its branch is taken. Nothing here reads the
# floating-point exception flags, and no computed value changes (Clang assumes this already).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(vofleet_control PRIVATE -fno-trapping-math)
endif()

# vofleet::vofleet: the controllers plus the simulation and the FCL collision world. The
# public headers need Eigen only; FCL is private to the collision world.
set(VOFLEET_INSTALL_TARGETS vofleet_control)
if(NOT VOFLEET_CONTROL_ONLY)
  add_library(vofleet ${VOFLEET_SIMULATION_SOURCES})
  add_library(vofleet::vofleet ALIAS vofleet)
  set_target_properties(vofleet PROPERTIES
    CXX_EXTENSIONS OFF
    POSITION_INDEPENDENT_CODE ON
    EXPORT_NAME vofleet)
  target_link_libraries(vofleet PUBLIC vofleet_control PRIVATE fcl Threads::Threads)
  list(APPEND VOFLEET_INSTALL_TARGETS vofleet)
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
foreach(target IN LISTS VOFLEET_INSTALL_TARGETS)
  vofleet_warnings(${target})
endforeach()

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
  find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  file(GLOB VOFLEET_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/src/*.cpp)
  pybind11_add_module(_core ${VOFLEET_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE vofleet::vofleet)
  target_compile_definitions(_core PRIVATE VOFLEET_VERSION_STRING="${PROJECT_VERSION}")
  vofleet_warnings(_core)
  install(TARGETS _core LIBRARY DESTINATION vofleet COMPONENT python)
endif()

# The C++ package for firmware: find_package(vofleet) + vofleet::vofleet.
if(NOT SKBUILD)
  install(TARGETS ${VOFLEET_INSTALL_TARGETS} EXPORT vofleetTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY cpp/include/vofleet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/vofleet/version.hpp
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vofleet)
  set(VOFLEET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vofleet)
  install(EXPORT vofleetTargets NAMESPACE vofleet:: DESTINATION ${VOFLEET_CMAKE_DIR})
  configure_package_config_file(cmake/vofleetConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/vofleetConfig.cmake INSTALL_DESTINATION ${VOFLEET_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vofleetConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vofleetConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/vofleetConfigVersion.cmake DESTINATION ${VOFLEET_CMAKE_DIR})
endif()
