# The C++ examples, built against an installed vofleet:
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=/path/to/prefix
cmake_minimum_required(VERSION 3.18)
project(vofleet_examples LANGUAGES CXX)

if(NOT TARGET vofleet::control)
  find_package(vofleet 0.1 REQUIRED)
endif()

# Firmware: the controllers alone (vofleet::control, Eigen only).
add_executable(firmware_loop firmware_loop.cpp)
target_link_libraries(firmware_loop PRIVATE vofleet::control)

# The simulation (vofleet::vofleet), absent from a control-only installation.
if(TARGET vofleet::vofleet)
  add_executable(formation_demo formation_demo.cpp)
  target_link_libraries(formation_demo PRIVATE vofleet::vofleet)
endif()
