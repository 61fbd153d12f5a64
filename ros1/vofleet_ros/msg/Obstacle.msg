# One obstacle, in the frame of the ObstacleArray that carries it (SI units, REP 103).
#
# A static obstacle (category STATIC) is a CIRCLE, a BOX or a convex POLYGON and does not
# move. A moving obstacle (category HUMAN) is a disc (shape CIRCLE) moving with `velocity`;
# the planner assumes it keeps that velocity over its horizon.

uint8 STATIC=0
uint8 HUMAN=1
uint8 category

uint8 CIRCLE=0
uint8 BOX=1
uint8 POLYGON=2
uint8 shape

string name                       # may be empty
geometry_msgs/Point position      # centre of a circle or box (m); z = 0
geometry_msgs/Vector3 velocity    # m/s in the array's frame; zero for STATIC
float64 radius                    # CIRCLE: radius (m), > 0
float64 length                    # BOX: size along `yaw` (m), > 0
float64 width                     # BOX: size across (m), > 0
float64 yaw                       # BOX: heading of its length (rad)
geometry_msgs/Point[] vertices    # POLYGON: >= 3 corners of a convex polygon (m)
