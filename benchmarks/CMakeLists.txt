# Plain timing executable (no framework): it reads a scene file written by
# `vofleet bench` (python/vofleet/bench.py), so that the scenes are defined once.
add_executable(vofleet_bench vofleet_bench.cpp)
target_link_libraries(vofleet_bench PRIVATE vofleet::vofleet)
vofleet_warnings(vofleet_bench)
