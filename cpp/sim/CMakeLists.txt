# vofleet::vofleet: the simulation on top of vofleet::control: the social-force humans, the
# sensing model, the neighbour index, the FCL collision world, the simulation and its metrics.
# The public headers (vofleet/sim/*.hpp) need Eigen only; FCL is private to the collision world.
file(GLOB VOFLEET_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vofleet ${VOFLEET_SIM_SOURCES})
add_library(vofleet::vofleet ALIAS vofleet)
set_target_properties(vofleet PROPERTIES
  CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME vofleet)
target_include_directories(vofleet PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vofleet PUBLIC vofleet_control PRIVATE fcl Threads::Threads)
vofleet_warnings(vofleet)
