# Builds vofleet::control, its tests (vofleet_control_tests) and the firmware example once more
# with Debian's cross compiler for aarch64 (g++-aarch64-linux-gnu), without FCL, against
# GoogleTest built from Debian's sources (googletest: /usr/src/googletest), and runs the tests and
# the example under qemu-user (qemu-user-static) with the target's libraries
# (-L /usr/aarch64-linux-gnu): the controllers build for a robot's ARM board and pass their tests
# there, the allocation test included. Arguments: SOURCE_DIR, WORK_DIR, CMAKE_GENERATOR,
# REQUIRE_TOOLS. A missing tool prints a line starting with "SKIPPED: " (the test's
# SKIP_REGULAR_EXPRESSION) and stops, unless REQUIRE_TOOLS is on: then it fails.
#
# Emulation makes the seeded property tests about ten times slower, so under qemu they run
# VOFLEET_PROPERTY_CASES cases (QEMU_PROPERTY_CASES in the environment, default 1000) instead of
# their 2000 to 5000; every other test runs as natively.
set(SYSROOT /usr/aarch64-linux-gnu)
set(GTEST_SOURCES /usr/src/googletest)
find_program(CROSS_CXX aarch64-linux-gnu-g++)
find_program(CROSS_CC aarch64-linux-gnu-gcc)
find_program(QEMU NAMES qemu-aarch64-static qemu-aarch64)
set(missing "")
if(NOT CROSS_CXX OR NOT CROSS_CC)
  list(APPEND missing "aarch64-linux-gnu-g++ (apt-get install g++-aarch64-linux-gnu)")
endif()
if(NOT EXISTS "${GTEST_SOURCES}/CMakeLists.txt")
  list(APPEND missing "GoogleTest's sources in ${GTEST_SOURCES} (apt-get install googletest)")
endif()
if(NOT QEMU)
  list(APPEND missing "qemu-aarch64-static (apt-get install qemu-user-static)")
endif()
if(NOT EXISTS "${SYSROOT}/lib/libstdc++.so.6")
  list(APPEND missing "the aarch64 libraries in ${SYSROOT} (apt-get install g++-aarch64-linux-gnu)")
endif()
if(missing)
  list(JOIN missing ", " missing)
  if(REQUIRE_TOOLS)
    message(FATAL_ERROR "not found: ${missing}; VOFLEET_REQUIRE_TEST_TOOLS is on, so this is an error")
  endif()
  message("SKIPPED: not found: ${missing}")
  return()
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}" -G "${CMAKE_GENERATOR}"
    -DCMAKE_SYSTEM_NAME=Linux -DCMAKE_SYSTEM_PROCESSOR=aarch64
    "-DCMAKE_CXX_COMPILER=${CROSS_CXX}" "-DCMAKE_C_COMPILER=${CROSS_CC}" -DCMAKE_BUILD_TYPE=Release
    -DVOFLEET_CONTROL_ONLY=ON -DVOFLEET_BUILD_EXAMPLES=ON -DVOFLEET_WARNINGS_AS_ERRORS=ON
    -DVOFLEET_BUILD_CONTROL_TESTS=ON "-DVOFLEET_GTEST_SOURCE_DIR=${GTEST_SOURCES}"
    -DVOFLEET_REQUIRE_TEST_TOOLS=ON
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cross configure failed (${rc}):\n${out}\n${err}")
endif()
# Two jobs: the test machines have two cores, and ctest may run another test beside this one.
execute_process(
  COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}" --parallel 2 --target firmware_loop vofleet_control_tests
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cross build failed (${rc}):\n${out}\n${err}")
endif()
set(firmware "${WORK_DIR}/examples/firmware_loop")
set(tests "${WORK_DIR}/tests/vofleet_control_tests")
# The ELF header's e_machine (bytes 18-19, little endian) is 0xb7 for aarch64.
foreach(binary IN ITEMS "${firmware}" "${tests}")
  file(READ "${binary}" header LIMIT 20 HEX)
  string(SUBSTRING "${header}" 0 8 magic)
  string(SUBSTRING "${header}" 36 4 machine)
  if(NOT magic STREQUAL "7f454c46" OR NOT machine STREQUAL "b700")
    message(FATAL_ERROR "${binary} is not an aarch64 ELF binary (magic ${magic}, machine ${machine})")
  endif()
endforeach()
message(STATUS "built aarch64 ELF binaries: ${firmware}, ${tests}")

# The firmware loop on the emulated board: it exits 1 unless the robot arrived without contact.
execute_process(COMMAND "${QEMU}" -L "${SYSROOT}" "${firmware}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "qemu-aarch64 firmware_loop (times are the emulator's, not a board's):\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware_loop failed under qemu-aarch64 (${rc})")
endif()

set(cases "$ENV{QEMU_PROPERTY_CASES}")
if(NOT cases)
  set(cases 1000)
endif()
string(TIMESTAMP started "%s")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "VOFLEET_PROPERTY_CASES=${cases}"
    "${QEMU}" -L "${SYSROOT}" "${tests}" --gtest_brief=1
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(TIMESTAMP finished "%s")
math(EXPR seconds "${finished} - ${started}")
message(STATUS "qemu-aarch64 vofleet_control_tests (VOFLEET_PROPERTY_CASES=${cases}, ${seconds} s):\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vofleet_control_tests failed under qemu-aarch64 (${rc})")
endif()
# The run must have been the tests, not an empty binary: GoogleTest's closing line counts them.
if(NOT out MATCHES "\\[  PASSED  \\] [1-9][0-9]* tests")
  message(FATAL_ERROR "vofleet_control_tests under qemu-aarch64 passed no test")
endif()
