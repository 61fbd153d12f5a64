"""vofleet_ros: the vofleet controllers as rospy nodes (world, leader, follower, fleet).

The modules ``control`` and ``world_model`` use core types only; ``convert`` turns ROS messages
into core types and back; ``*_node`` are the nodes, started by the scripts of the same name.
"""
