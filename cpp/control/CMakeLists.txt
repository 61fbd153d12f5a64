# vofleet::control: what a robot's own computer runs (kinematics, Pure Pursuit, formations and
# reshaping, detours, the VO planner, the per-robot Controller). Eigen and the standard library
# only: it builds for an ARM board without FCL. Nothing here includes a header of cpp/sim.
configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/vofleet/version.hpp @ONLY)

file(GLOB VOFLEET_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vofleet_control ${VOFLEET_CONTROL_SOURCES})
add_library(vofleet::control ALIAS vofleet_control)
target_compile_features(vofleet_control PUBLIC cxx_std_17)
set_target_properties(vofleet_control PROPERTIES
  CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME control)
target_include_directories(vofleet_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vofleet_control PUBLIC Eigen3::Eigen)
# The planner's pass over every sample at once (VoPlanner::cone_filter) vectorises only when
# GCC may evaluate a comparison whether or not its branch is taken. Nothing here reads the
# floating-point exception flags, and no computed value changes (Clang assumes this already).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(vofleet_control PRIVATE -fno-trapping-math)
endif()
vofleet_warnings(vofleet_control)
