<!-- One robot's controller on its own machine (real robots: one launch per robot).

     roslaunch vofleet_ros robot.launch scenario:=/path/to/file.yaml robot:=robot2 role:=follower \
         cmd_vel:=/robot2/base/cmd_vel

     The node reads its robot's parameters from the scenario file, publishes on
     /<robot>/cmd_vel (remapped to the base with cmd_vel:=) and reads every robot's
     /<name>/odom: publish each robot's pose, in one frame shared by all, on /<name>/odom. -->
<launch>
  <arg name="scenario" doc="path of the scenario file (the same on every robot)"/>
  <arg name="robot" doc="this robot's name in the scenario"/>
  <arg name="role" doc="leader (the robot follows a path) or follower (it has a leader)"/>
  <arg name="cmd_vel" default="cmd_vel" doc="the base's command topic"/>
  <arg name="use_scenario_obstacles" default="true"
       doc="static obstacles from the scenario file (false: from /obstacles)"/>
  <arg name="leader_timeout_s" default="0.5" doc="followers brake when the leader is older than this (s)"/>

  <group ns="$(arg robot)">
    <!-- clear_params: what an earlier run (or dynamic_reconfigure) left on the server is not taken. -->
    <node pkg="vofleet_ros" type="$(arg role)" name="$(arg role)" output="screen" required="true" clear_params="true">
      <param name="scenario" value="$(arg scenario)"/>
      <param name="robot" value="$(arg robot)"/>
      <param name="use_scenario_obstacles" value="$(arg use_scenario_obstacles)"/>
      <param name="rate_hz" value="0.0"/>
      <param name="odom_timeout_s" value="0.5"/>
      <param name="input_sync_s" value="0.2"/>
      <param if="$(eval role == 'follower')" name="leader_timeout_s" value="$(arg leader_timeout_s)"/>
      <remap from="cmd_vel" to="$(arg cmd_vel)"/>
    </node>
  </group>
</launch>
