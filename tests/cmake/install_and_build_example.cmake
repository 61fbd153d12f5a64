# Installs the built library into a temporary prefix, configures examples/ against it as an
# outside project would (find_package(vofleet)), builds it and runs the example; then builds
# the simulation's example once more with pkg-config (vofleet.pc) and the compiler alone.
# Arguments: SOURCE_DIR, BUILD_DIR, WORK_DIR, CMAKE_GENERATOR.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run_step("configure examples" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/examples" -B "${WORK_DIR}/build"
  -G "${CMAKE_GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run_step("build examples" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run_step("run formation_demo" "${WORK_DIR}/build/formation_demo")
message(STATUS "${last_output}")
run_step("run firmware_loop" "${WORK_DIR}/build/firmware_loop")
message(STATUS "${last_output}")

file(GLOB_RECURSE pc_files "${prefix}/*/vofleet.pc")
if(NOT pc_files)
  message(FATAL_ERROR "no vofleet.pc installed")
endif()
get_filename_component(pc_dir "${pc_files}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
run_step("pkg-config --cflags --libs vofleet" pkg-config --cflags --libs vofleet)
string(STRIP "${last_output}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
run_step("c++ with pkg-config" c++ -O2 "${SOURCE_DIR}/examples/formation_demo.cpp" ${flags} -std=c++17
  -o "${WORK_DIR}/formation_demo_pc")
run_step("run formation_demo (pkg-config)" "${WORK_DIR}/formation_demo_pc")
