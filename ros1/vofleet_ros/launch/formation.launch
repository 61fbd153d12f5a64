<!-- A vofleet scenario through ROS: the world simulator and one controller per robot.

     roslaunch vofleet_ros formation.launch scenario:=/path/to/scenario.yaml

     The world publishes /clock (so every node runs on the scenario's time), each robot's
     /<name>/odom and TF, /obstacles and /world/markers; the fleet node starts
     /<name>/leader or /<name>/follower for each robot of the file, each in its namespace. -->
<launch>
  <arg name="scenario" doc="path of a scenario file (e.g. scenarios/paper_0deg.yaml)"/>
  <arg name="real_time_factor" default="1.0" doc="simulated s per wall s; 0 = as fast as possible"/>
  <arg name="lockstep" default="true" doc="the world waits for every controller's cmd_vel at each step"/>
  <arg name="lockstep_timeout_s" default="0.5" doc="wall s the world waits for a controller's command at a step"/>
  <arg name="input_sync_s" default="0.2" doc="wall s a controller's tick waits for the inputs stamped at it"/>
  <arg name="leader_timeout_s" default="0.5" doc="a follower brakes when its leader is older than this (s)"/>
  <arg name="metrics_path" default="" doc="write the metrics JSON of the run here"/>
  <arg name="exit_when_done" default="false" doc="end the launch when the run is over"/>
  <arg name="rviz" default="false" doc="start RViz (Debian package rviz) with rviz/formation.rviz"/>

  <param name="/use_sim_time" value="true"/>

  <!-- Every parameter is set here: the parameter server keeps those of an earlier launch. -->
  <node pkg="vofleet_ros" type="world" name="world" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_timeout_s" value="$(arg lockstep_timeout_s)"/>
    <param name="wait_for_controllers" value="true"/>
    <param name="startup_timeout_s" value="60.0"/>
    <param name="cmd_vel_timeout_s" value="0.5"/>
    <param name="frame_id" value="map"/>
    <param name="metrics_path" value="$(arg metrics_path)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
  </node>

  <node pkg="vofleet_ros" type="fleet" name="fleet" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="rate_hz" value="0.0"/>
    <param name="odom_timeout_s" value="0.5"/>
    <param name="input_sync_s" value="$(arg input_sync_s)"/>
    <param name="leader_timeout_s" value="$(arg leader_timeout_s)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find vofleet_ros)/rviz/formation.rviz"/>
</launch>
