<!-- The world simulator alone: drive the robots of a scenario from your own nodes (or by hand,
     rostopic pub /robot1/cmd_vel geometry_msgs/Twist '{linear: {x: 0.3}}' -r 10).

     roslaunch vofleet_ros world.launch scenario:=/path/to/scenario.yaml -->
<launch>
  <arg name="scenario" doc="path of a scenario file"/>
  <arg name="real_time_factor" default="1.0" doc="simulated s per wall s; 0 = as fast as possible"/>
  <arg name="lockstep" default="false" doc="wait for every answering robot's cmd_vel at each step"/>
  <arg name="wait_for_controllers" default="false" doc="start once every robot's cmd_vel has a publisher"/>
  <arg name="cmd_vel_timeout_s" default="0.5" doc="a robot whose last cmd_vel is older stops (s)"/>
  <arg name="metrics_path" default=""/>
  <arg name="exit_when_done" default="false"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="vofleet_ros" type="world" name="world" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="wait_for_controllers" value="$(arg wait_for_controllers)"/>
    <param name="lockstep_timeout_s" value="0.5"/>
    <param name="startup_timeout_s" value="60.0"/>
    <param name="cmd_vel_timeout_s" value="$(arg cmd_vel_timeout_s)"/>
    <param name="frame_id" value="map"/>
    <param name="metrics_path" value="$(arg metrics_path)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
  </node>
</launch>
