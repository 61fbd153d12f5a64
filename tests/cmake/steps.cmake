# Steps shared by the test scripts of tests/cmake (include()d from them).

# Runs a command; a failure ends the script with its output. The output is in last_output.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

# Builds `source` into `output` with the compiler and the flags of pkg-config file `pc`, found
# under `root`, alone (no CMake), then runs it. The headers need C++17, given after the flags
# (FCL's own say -std=c++11).
function(build_with_pkg_config pc root source output)
  file(GLOB_RECURSE pc_files "${root}/*/${pc}.pc")
  if(NOT pc_files)
    message(FATAL_ERROR "no ${pc}.pc under ${root}")
  endif()
  list(GET pc_files 0 pc_file)
  get_filename_component(pc_dir "${pc_file}" DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
  run_step("pkg-config --cflags --libs ${pc}" pkg-config --cflags --libs ${pc})
  string(STRIP "${last_output}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  run_step("c++ with pkg-config ${pc}" c++ -O2 "${source}" ${flags} -std=c++17 -o "${output}")
  run_step("run ${output}" "${output}")
endfunction()
