# The Debian package of the control library (make deb, tools/build-deb.sh), and the CMake
# package's manners, as a firmware team meets them:
#  - the package depends on Eigen only (no FCL) and holds the headers, the static library, the
#    CMake package and the pkg-config file;
#  - unpacked into a scratch root, examples/firmware_loop.cpp builds against it both with
#    find_package(vofleet REQUIRED COMPONENTS control) and with pkg-config, and runs;
#  - find_package(vofleet COMPONENTS sim) fails there, saying the installation is control only;
#  - as a subproject (add_subdirectory) vofleet sets no CMAKE_BUILD_TYPE and installs nothing
#    unless VOFLEET_INSTALL asks for it; a shared build's library has the SOVERSION 0.1.
# Arguments: SOURCE_DIR, WORK_DIR, CMAKE_GENERATOR.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

include("${CMAKE_CURRENT_LIST_DIR}/steps.cmake")

run_step("tools/build-deb.sh" "${SOURCE_DIR}/tools/build-deb.sh" "${WORK_DIR}/build" "${WORK_DIR}/dist")
file(GLOB debs "${WORK_DIR}/dist/libvofleet-control-dev_*.deb")
list(LENGTH debs count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one libvofleet-control-dev package, got: ${debs}")
endif()
run_step("dpkg-deb --field" dpkg-deb --field "${debs}" Depends)
if(last_output MATCHES "fcl" OR NOT last_output MATCHES "libeigen3-dev")
  message(FATAL_ERROR "the package's dependencies should be Eigen's headers alone: ${last_output}")
endif()
set(root "${WORK_DIR}/root")
run_step("dpkg-deb -x" dpkg-deb -x "${debs}" "${root}")
file(GLOB_RECURSE pc_files "${root}/*/vofleet-control.pc")
file(GLOB_RECURSE libs "${root}/*/libvofleet_control.a")
file(GLOB_RECURSE configs "${root}/*/vofleetConfig.cmake")
if(NOT pc_files OR NOT libs OR NOT configs OR NOT EXISTS "${root}/usr/include/vofleet/controller.hpp")
  message(FATAL_ERROR "the package lacks the pkg-config file, the library, the CMake package or the headers")
endif()
file(GLOB_RECURSE sim_files "${root}/*/sim.hpp" "${root}/*/libvofleet.a" "${root}/*/vofleet.pc")
if(sim_files)
  message(FATAL_ERROR "the control package holds the simulation: ${sim_files}")
endif()

# 1. find_package with COMPONENTS control.
function(consumer dir components)
  file(MAKE_DIRECTORY "${dir}")
  file(WRITE "${dir}/CMakeLists.txt"
    "cmake_minimum_required(VERSION 3.18)\n"
    "project(consumer LANGUAGES CXX)\n"
    "find_package(vofleet 0.1 REQUIRED COMPONENTS ${components})\n"
    "add_executable(firmware_loop \"${SOURCE_DIR}/examples/firmware_loop.cpp\")\n"
    "target_link_libraries(firmware_loop PRIVATE vofleet::control)\n")
endfunction()
consumer("${WORK_DIR}/with_cmake" control)
run_step("configure with find_package(vofleet COMPONENTS control)" "${CMAKE_COMMAND}" -S "${WORK_DIR}/with_cmake"
  -B "${WORK_DIR}/with_cmake/build" -G "${CMAKE_GENERATOR}" "-DCMAKE_PREFIX_PATH=${root}/usr"
  -DCMAKE_BUILD_TYPE=Release)
run_step("build" "${CMAKE_COMMAND}" --build "${WORK_DIR}/with_cmake/build")
run_step("run firmware_loop (CMake)" "${WORK_DIR}/with_cmake/build/firmware_loop")

# 2. COMPONENTS sim on a control-only installation: fails, saying why.
consumer("${WORK_DIR}/with_sim" "control sim")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${WORK_DIR}/with_sim" -B "${WORK_DIR}/with_sim/build"
  -G "${CMAKE_GENERATOR}" "-DCMAKE_PREFIX_PATH=${root}/usr" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# CMake wraps the message at a width, where depends on the path's length: compare it flattened.
string(REGEX REPLACE "[ \n]+" " " flat "${out}${err}")
if(rc EQUAL 0 OR NOT flat MATCHES "control only: it has no component sim")
  message(FATAL_ERROR "find_package(vofleet COMPONENTS sim) on a control-only installation: rc ${rc}\n${out}\n${err}")
endif()
message(STATUS "find_package(vofleet COMPONENTS sim) fails on the control package: ok")

# 3. pkg-config, with nothing but the compiler.
build_with_pkg_config(vofleet-control "${root}" "${SOURCE_DIR}/examples/firmware_loop.cpp" "${WORK_DIR}/firmware_loop_pc")

# 4. As a subproject: no build type forced, no install rules unless asked.
function(parent dir install)
  file(MAKE_DIRECTORY "${dir}")
  file(WRITE "${dir}/CMakeLists.txt"
    "cmake_minimum_required(VERSION 3.18)\n"
    "project(parent LANGUAGES CXX)\n"
    "set(VOFLEET_CONTROL_ONLY ON CACHE BOOL \"\")\n"
    "add_subdirectory(\"${SOURCE_DIR}\" vofleet)\n"
    "add_executable(firmware_loop \"${SOURCE_DIR}/examples/firmware_loop.cpp\")\n"
    "target_link_libraries(firmware_loop PRIVATE vofleet::control)\n"
    "install(TARGETS firmware_loop DESTINATION bin)\n")
  run_step("configure a parent (VOFLEET_INSTALL ${install}, ${ARGN})" "${CMAKE_COMMAND}" -S "${dir}"
    -B "${dir}/build" -G "${CMAKE_GENERATOR}" -DVOFLEET_INSTALL=${install} ${ARGN})
  run_step("build the parent" "${CMAKE_COMMAND}" --build "${dir}/build")
  run_step("install the parent" "${CMAKE_COMMAND}" --install "${dir}/build" --prefix "${dir}/prefix")
endfunction()
parent("${WORK_DIR}/parent" OFF)
file(STRINGS "${WORK_DIR}/parent/build/CMakeCache.txt" build_type REGEX "^CMAKE_BUILD_TYPE:")
if(NOT build_type MATCHES "^CMAKE_BUILD_TYPE:[A-Z]*=$")
  message(FATAL_ERROR "as a subproject vofleet set the parent's build type: ${build_type}")
endif()
if(EXISTS "${WORK_DIR}/parent/prefix/include/vofleet" OR NOT EXISTS "${WORK_DIR}/parent/prefix/bin/firmware_loop")
  message(FATAL_ERROR "as a subproject vofleet installed its files unasked (or the parent's were not installed)")
endif()
# Asked for (VOFLEET_INSTALL ON), it installs; built shared, the library carries its SOVERSION.
parent("${WORK_DIR}/parent_installs" ON -DBUILD_SHARED_LIBS=ON -DCMAKE_BUILD_TYPE=Release)
file(GLOB_RECURSE shared "${WORK_DIR}/parent_installs/prefix/*/libvofleet_control.so.*")
if(NOT EXISTS "${WORK_DIR}/parent_installs/prefix/include/vofleet/controller.hpp" OR NOT shared)
  message(FATAL_ERROR "with VOFLEET_INSTALL ON the subproject did not install its headers and shared library")
endif()
list(GET shared 0 one)
run_step("readelf -d" readelf -d "${one}")
if(NOT last_output MATCHES "SONAME[^\n]*libvofleet_control\\.so\\.0\\.1\\]")
  message(FATAL_ERROR "libvofleet_control.so has not the SOVERSION 0.1:\n${last_output}")
endif()
run_step("run the parent's firmware_loop (shared)" "${WORK_DIR}/parent_installs/build/firmware_loop")
message(STATUS "as a subproject: no build type, installs only when asked; SOVERSION 0.1: ok")
