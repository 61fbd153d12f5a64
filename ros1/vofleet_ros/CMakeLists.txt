cmake_minimum_required(VERSION 3.13)
project(vofleet_ros)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

# The version is written once, in the project() line of the repository's CMakeLists.txt;
# package.xml must carry the same (catkin reads it from there, so it can not be generated).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../../CMakeLists.txt" _vofleet_project
     REGEX "^project\\(vofleet VERSION [0-9.]+")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" VOFLEET_VERSION "${_vofleet_project}")
catkin_package_xml()
if(NOT VOFLEET_VERSION)
  message(FATAL_ERROR "vofleet_ros: no project(vofleet VERSION x.y.z) in ../../CMakeLists.txt")
endif()
if(NOT vofleet_ros_VERSION STREQUAL VOFLEET_VERSION)
  message(FATAL_ERROR "vofleet_ros: package.xml has version ${vofleet_ros_VERSION} but "
                      "CMakeLists.txt's project() has ${VOFLEET_VERSION}: make them agree")
endif()

catkin_python_setup()

add_message_files(FILES Obstacle.msg ObstacleArray.msg ControllerState.msg FormationSlots.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)

# Plain install(), not catkin_install_python(): the scripts keep their `#!/usr/bin/env python3`,
# so they run with the python3 first on the PATH (the venv where vofleet is installed), and in
# the devel space roslaunch finds them in scripts/ (catkin's relays would pin /usr/bin/python3).
install(PROGRAMS scripts/world scripts/leader scripts/follower scripts/fleet scripts/dynparam
        DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# scenarios/ is a link to the repository's scenarios/: the paper launch files name them. The
# files themselves are installed (install(DIRECTORY) would copy the link, dangling there).
get_filename_component(_scenarios "${CMAKE_CURRENT_SOURCE_DIR}/scenarios" REALPATH)
install(DIRECTORY "${_scenarios}/" DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scenarios)

# The launch tests: `catkin_make run_tests` runs them with rostest (tools/ros-test.sh does).
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/formation.test)
endif()
