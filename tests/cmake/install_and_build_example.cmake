# Installs the built library into a temporary prefix, configures examples/ against it as an
# outside project would (find_package(vofleet)), builds it and runs the example; then builds
# the simulation's example once more with pkg-config (vofleet.pc) and the compiler alone.
# Arguments: SOURCE_DIR, BUILD_DIR, WORK_DIR, CMAKE_GENERATOR.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

include("${CMAKE_CURRENT_LIST_DIR}/steps.cmake")

run_step("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run_step("configure examples" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/examples" -B "${WORK_DIR}/build"
  -G "${CMAKE_GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run_step("build examples" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run_step("run formation_demo" "${WORK_DIR}/build/formation_demo")
message(STATUS "${last_output}")
run_step("run firmware_loop" "${WORK_DIR}/build/firmware_loop")
message(STATUS "${last_output}")

build_with_pkg_config(vofleet "${prefix}" "${SOURCE_DIR}/examples/formation_demo.cpp" "${WORK_DIR}/formation_demo_pc")
