# The C++ examples, built against an installed vofleet:
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=/path/to/prefix
cmake_minimum_required(VERSION 3.18)
project(vofleet_examples LANGUAGES CXX)

if(NOT TARGET vofleet::vofleet)
  find_package(vofleet 0.1 REQUIRED)
endif()

add_executable(formation_demo formation_demo.cpp)
target_link_libraries(formation_demo PRIVATE vofleet::vofleet)
