# Installs the built library into a temporary prefix, configures examples/ against it as an
# outside project would (find_package(vofleet)), builds it and runs the example.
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
