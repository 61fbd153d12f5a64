# Plain timing executable (no framework): it reads a scene file written by
# `vofleet bench` (python/vofleet/bench/scenes.py), so that the scenes are defined once.
add_executable(vofleet_bench vofleet_bench.cpp)
target_link_libraries(vofleet_bench PRIVATE vofleet::vofleet)
vofleet_warnings(vofleet_bench)

# What acceleration limits cost Controller::update(): one seeded yard, with and without limits,
# in one run (issue 20). vofleet::control alone.
add_executable(vofleet_accel_bench accel_bench.cpp)
target_link_libraries(vofleet_accel_bench PRIVATE vofleet::control)
vofleet_warnings(vofleet_accel_bench)

# Smoke runs, so that the executable cannot rot: four robots swap on a circle without contact,
# every replayed planner call gives the command the step executed, and the calls are tallied by
# status; and four pass each other through a door in a wall (the scene file's walls) the same
# way. (Timings are printed, never checked. The scenes are the ones `vofleet bench` writes
# for circle and doorway n=4; tests/python/test_bench.py keeps them the same.)
if(VOFLEET_BUILD_TESTS)
  add_test(NAME vofleet_bench_smoke
           COMMAND vofleet_bench ${CMAKE_CURRENT_SOURCE_DIR}/smoke_circle4.txt --repeats 1 --by-status)
  set_tests_properties(vofleet_bench_smoke PROPERTIES PASS_REGULAR_EXPRESSION
    "\"completed\": true, \"arrived\": 4,.*\"overlaps\": 0,.*\"replay_mismatches\": 0,.*\"planner_by_status\": {\"free\": {\"calls\": [1-9][0-9]*, \"samples\": 1.0, \"us_per_call\": [0-9.]+}")
  add_test(NAME vofleet_bench_smoke_walls
           COMMAND vofleet_bench ${CMAKE_CURRENT_SOURCE_DIR}/smoke_doorway4.txt --repeats 1)
  set_tests_properties(vofleet_bench_smoke_walls PROPERTIES PASS_REGULAR_EXPRESSION
    "\"completed\": true, \"arrived\": 4,.*\"overlaps\": 0,.*\"replay_mismatches\": 0,")
  # A few cycles, so that the accel bench cannot rot either.
  add_test(NAME vofleet_accel_bench_smoke COMMAND vofleet_accel_bench --cycles 50 --repeats 1)
  set_tests_properties(vofleet_accel_bench_smoke PROPERTIES PASS_REGULAR_EXPRESSION "ratio of the means")
endif()
