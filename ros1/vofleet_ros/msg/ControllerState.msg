# What a vofleet controller (leader or follower node) did at one control tick; published on
# <robot>/controller_state at every tick, beside the command on <robot>/cmd_vel.
# A follower holds its slot only while its leader's controller_state is fresh; a leader with
# leader_slowdown slows down for the largest distance_to_target of its followers' fresh states.

Header header                   # stamp: the tick; frame_id: the frame of `target`
string robot
string role                     # leader, follower or independent (as in the metrics)

# The planner's PlanStatus (FREE .. BRAKING, the same numbers), or STOPPED when the node brakes to a stop
# because an input is missing or older than its timeout (`reason` says which).
uint8 FREE=0
uint8 AVOIDING=1
uint8 NO_ADMISSIBLE=2
uint8 INVALID_INPUT=3
uint8 BRAKING=4
uint8 STOPPED=5
uint8 status
string reason                   # why the node stopped; empty otherwise

geometry_msgs/Twist preferred   # Pure Pursuit or slot tracker command (m/s, rad/s)
geometry_msgs/Twist command     # the command published on cmd_vel (m/s, rad/s)
geometry_msgs/Point target      # look-ahead point or slot (m)
geometry_msgs/Point steer_target  # the target, or the detour point round an obstacle (m)
int32 samples_evaluated         # VO samples whose cones were tested
float64 distance_to_target      # leader: to the look-ahead point, follower: to the slot (m)
bool reached                    # leader: its goal has been reached
