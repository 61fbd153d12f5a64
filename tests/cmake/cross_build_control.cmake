# Builds vofleet::control and the firmware example once more with Debian's cross compiler for
# aarch64 (g++-aarch64-linux-gnu), without FCL: proof that the controllers build for a
# robot's ARM board. The binary is not run. Arguments: SOURCE_DIR, WORK_DIR, CMAKE_GENERATOR,
# REQUIRE_TOOLS. Without the cross compiler it prints a line starting with "SKIPPED: " (the
# test's SKIP_REGULAR_EXPRESSION) and stops, unless REQUIRE_TOOLS is on: then it fails.
find_program(CROSS_CXX aarch64-linux-gnu-g++)
if(NOT CROSS_CXX)
  set(missing "aarch64-linux-gnu-g++ not found (apt-get install g++-aarch64-linux-gnu)")
  if(REQUIRE_TOOLS)
    message(FATAL_ERROR "${missing}; VOFLEET_REQUIRE_TEST_TOOLS is on, so this is an error")
  endif()
  message("SKIPPED: ${missing}")
  return()
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}" -G "${CMAKE_GENERATOR}"
    -DCMAKE_SYSTEM_NAME=Linux -DCMAKE_SYSTEM_PROCESSOR=aarch64
    "-DCMAKE_CXX_COMPILER=${CROSS_CXX}" -DCMAKE_BUILD_TYPE=Release
    -DVOFLEET_CONTROL_ONLY=ON -DVOFLEET_BUILD_EXAMPLES=ON -DVOFLEET_WARNINGS_AS_ERRORS=ON
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cross configure failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}" --target firmware_loop
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cross build failed (${rc}):\n${out}\n${err}")
endif()
# The ELF header's e_machine (bytes 18-19, little endian) is 0xb7 for aarch64.
file(READ "${WORK_DIR}/examples/firmware_loop" header LIMIT 20 HEX)
string(SUBSTRING "${header}" 0 8 magic)
string(SUBSTRING "${header}" 36 4 machine)
if(NOT magic STREQUAL "7f454c46" OR NOT machine STREQUAL "b700")
  message(FATAL_ERROR "firmware_loop is not an aarch64 ELF binary (magic ${magic}, machine ${machine})")
endif()
message(STATUS "built an aarch64 ELF: ${WORK_DIR}/examples/firmware_loop")
