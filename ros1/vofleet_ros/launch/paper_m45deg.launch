<!-- The paper's scenario with the humans approaching at -45 deg (Table III of the paper; see
     scenarios/paper_m45deg.yaml). roslaunch vofleet_ros paper_m45deg.launch [rviz:=true] -->
<launch>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="metrics_path" default=""/>
  <arg name="exit_when_done" default="false"/>
  <arg name="rviz" default="false"/>
  <include file="$(find vofleet_ros)/launch/formation.launch">
    <arg name="scenario" value="$(find vofleet_ros)/scenarios/paper_m45deg.yaml"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="metrics_path" value="$(arg metrics_path)"/>
    <arg name="exit_when_done" value="$(arg exit_when_done)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
