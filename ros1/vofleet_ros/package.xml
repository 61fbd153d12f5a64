<?xml version="1.0"?>
<package format="3">
  <name>vofleet_ros</name>
  <!-- The version is CMakeLists.txt's project(vofleet VERSION ...) at the top of the
       repository; CMakeLists.txt here and tests/ros/test_package.py check that they agree. -->
  <version>0.1.0</version>
  <description>
    vofleet's leader-follower V formations with Velocity Obstacle avoidance as rospy nodes:
    a world simulator, a leader (Pure Pursuit + VO) and a follower (slot tracking + VO), all
    calling the vofleet C++ core through its Python binding.
  </description>
  <maintainer email="vofleet@example.org">vofleet developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- The messages: generated at build time, needed by every package that uses them. -->
  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>

  <!-- What the nodes import (tests/ros/test_package.py checks that every import is here). -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <exec_depend>dynamic_reconfigure</exec_depend>

  <test_depend>rostest</test_depend>
</package>
