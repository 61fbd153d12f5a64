# Every obstacle a robot must avoid at one instant: the world node publishes the scenario's
# static obstacles and its humans on /obstacles at every step (frame: map).
Header header
vofleet_ros/Obstacle[] obstacles
