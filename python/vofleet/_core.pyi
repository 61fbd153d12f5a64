# Generated from vofleet._core by tools/stubs.py (make stubs): do not edit.
"""
vofleet core: leader-follower formation control of differential-drive robots with a sampling Velocity Obstacle planner in (v, w). SI units throughout (m, s, rad).
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AccelerationStats', 'Circle', 'CollisionCounts', 'CollisionStep', 'CollisionWorld', 'ConfigError', 'Contact', 'ContactClass', 'ControlFlag', 'ControlOutput', 'Controller', 'ControllerConfig', 'Corridor', 'DetourDisc', 'DetourParams', 'DetourState', 'DiffDriveParams', 'ExternalCommand', 'FormationConfig', 'FormationErrorStats', 'FormationSeries', 'FormationShape', 'FormationSide', 'Human', 'HumanConfig', 'HumanModel', 'HumanSeries', 'LeaderSlowdownParams', 'MovingDisc', 'PlanResult', 'PlanStatus', 'PlannerRobot', 'Pose2', 'PurePursuit', 'PurePursuitParams', 'PursuitCommand', 'Reciprocity', 'Recording', 'ReshapeEvent', 'ReshapeParams', 'ReshapingFormation', 'RobotConfig', 'RobotMetrics', 'RobotRole', 'RobotSeries', 'RobotState', 'RunMetrics', 'RunState', 'SensingParams', 'ShapeKind', 'Simulation', 'SlotCommand', 'SlotOffset', 'SlotTrackerParams', 'SocialForceParams', 'StaticObstacle', 'StaticObstacleKind', 'Twist', 'VelocityWindow', 'VoCone', 'VoParams', 'VoPlanner', 'WheelSpeeds', 'WorldConfig', 'acceleration_stats', 'apply_limits', 'arc_displacement', 'assign_slots', 'box_polygon', 'clamp_to_limits', 'column_formation', 'controller_config', 'detour_target', 'diamond_formation', 'dynamic_window', 'followers_error', 'forward_kinematics', 'in_truncated_cone', 'integrate', 'inverse_kinematics', 'leader_speed_scale', 'line_formation', 'make_convex_polygon', 'measure_corridor', 'neighbour_position', 'point_obstacle_distance', 'point_polygon_distance', 'point_segment_distance', 'polygon_contains', 'radius_file_limit_m', 'reciprocal_apex', 'robot_roles', 'robot_symmetry_seed', 'segment_polygon_distance', 'segment_segment_distance', 'shape_slots', 'shape_width_m', 'slot_position', 'steer_towards', 'stream_seed', 'track_slot', 'truncated_cone', 'v_formation', 'v_slot', 'velocity_vector', 'wedge_formation', 'wrap_angle']
class ConfigError(ValueError):
    """
    A configuration value is out of range. A ValueError; the message names the field, what is expected and the value, and `field` holds the field's name.
    """
class Pose2:
    """
    Pose in the world frame: x, y in m, theta in rad (counter-clockwise from +x, REP 103).
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, x: typing.SupportsFloat | typing.SupportsIndex = 0.0, y: typing.SupportsFloat | typing.SupportsIndex = 0.0, theta: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def heading(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Unit vector (cos theta, sin theta).
        """
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (x, y) in m.
        """
    @property
    def theta(self) -> float:
        """
        rad
        """
    @theta.setter
    def theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x(self) -> float:
        """
        m
        """
    @x.setter
    def x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        """
        m
        """
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Twist:
    """
    A unicycle command (v, w).
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, v: typing.SupportsFloat | typing.SupportsIndex = 0.0, w: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def v(self) -> float:
        """
        m/s, positive forwards
        """
    @v.setter
    def v(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w(self) -> float:
        """
        rad/s, positive counter-clockwise
        """
    @w.setter
    def w(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class WheelSpeeds:
    """
    Angular speeds of the two wheels (rad/s), positive driving forwards.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, left: typing.SupportsFloat | typing.SupportsIndex = 0.0, right: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def left(self) -> float:
        """
        rad/s
        """
    @left.setter
    def left(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def right(self) -> float:
        """
        rad/s
        """
    @right.setter
    def right(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DiffDriveParams:
    """
    Geometry and limits of a differential-drive robot. Defaults are the paper's Table I (track width 0.5 m, v_max 0.5 m/s, w_max 1 rad/s).
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, wheel_radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.1, track_width_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, v_max_mps: typing.SupportsFloat | typing.SupportsIndex = 0.5, v_min_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, w_max_radps: typing.SupportsFloat | typing.SupportsIndex = 1.0, wheel_speed_max_radps: typing.SupportsFloat | typing.SupportsIndex = ..., accel_max_mps2: typing.SupportsFloat | typing.SupportsIndex = ..., angular_accel_max_radps2: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def has_acceleration_limits(self) -> bool:
        ...
    def validate(self, prefix: str = 'drive') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def accel_max_mps2(self) -> float:
        """
        largest |dv/dt| (m/s^2); > 0, inf = no limit
        """
    @accel_max_mps2.setter
    def accel_max_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angular_accel_max_radps2(self) -> float:
        """
        largest |dw/dt| (rad/s^2); > 0, inf = no limit
        """
    @angular_accel_max_radps2.setter
    def angular_accel_max_radps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_width_m(self) -> float:
        """
        track width L of eq (1), (2), the paper's 'wheelbase' (m); > 0
        """
    @track_width_m.setter
    def track_width_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_max_mps(self) -> float:
        """
        largest forward speed (m/s); > 0
        """
    @v_max_mps.setter
    def v_max_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_min_mps(self) -> float:
        """
        most negative speed (reverse); 0 = never reverses (m/s); <= 0
        """
    @v_min_mps.setter
    def v_min_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w_max_radps(self) -> float:
        """
        largest |w| (rad/s); > 0
        """
    @w_max_radps.setter
    def w_max_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius_m(self) -> float:
        """
        wheel radius R of eq (1), (2) (m); > 0
        """
    @wheel_radius_m.setter
    def wheel_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_speed_max_radps(self) -> float:
        """
        largest |wheel speed|, a limit beyond those of v and w (rad/s); > 0, inf = no limit
        """
    @wheel_speed_max_radps.setter
    def wheel_speed_max_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VelocityWindow:
    """
    Commands reachable within one step: v in [v_lo, v_hi] (m/s), w in [w_lo, w_hi] (rad/s).
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, v_lo: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_hi: typing.SupportsFloat | typing.SupportsIndex = 0.0, w_lo: typing.SupportsFloat | typing.SupportsIndex = 0.0, w_hi: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def contains(self, twist: Twist, eps: typing.SupportsFloat | typing.SupportsIndex = 1e-09) -> bool:
        """
        True when the command lies in the window, within eps.
        """
    @property
    def v_hi(self) -> float:
        """
        m/s
        """
    @v_hi.setter
    def v_hi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_lo(self) -> float:
        """
        m/s
        """
    @v_lo.setter
    def v_lo(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w_hi(self) -> float:
        """
        rad/s
        """
    @w_hi.setter
    def w_hi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w_lo(self) -> float:
        """
        rad/s
        """
    @w_lo.setter
    def w_lo(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class AccelerationStats:
    """
    The accelerations a robot executed, one command change at a time, against its drive's limits (tolerance 1e-9).
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def add(self, previous: Twist, next: Twist, dt_s: typing.SupportsFloat | typing.SupportsIndex, params: DiffDriveParams) -> None:
        """
        Adds the step from `previous` to `next` over dt_s (s).
        """
    @property
    def max_angular_radps2(self) -> float:
        """
        Largest |dw/dt| (rad/s^2)
        """
    @max_angular_radps2.setter
    def max_angular_radps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_linear_mps2(self) -> float:
        """
        Largest |dv/dt| (m/s^2)
        """
    @max_linear_mps2.setter
    def max_linear_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def steps(self) -> int:
        """
        Steps seen
        """
    @steps.setter
    def steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def steps_over_limit(self) -> int:
        """
        Steps whose change exceeded a limit
        """
    @steps_over_limit.setter
    def steps_over_limit(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Circle:
    """
    A disc: a static circular obstacle, or the footprint of a robot or human.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m
        """
    @center.setter
    def center(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def radius_m(self) -> float:
        """
        m; > 0
        """
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StaticObstacleKind:
    """
    The shape of a StaticObstacle.
    
    Members:
    
      circle
    
      box
    
      polygon
    """
    __members__: typing.ClassVar[dict[str, StaticObstacleKind]]
    box: typing.ClassVar[StaticObstacleKind]
    circle: typing.ClassVar[StaticObstacleKind]
    polygon: typing.ClassVar[StaticObstacleKind]
    @typing.overload
    def __eq__(self, other: StaticObstacleKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: StaticObstacleKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class StaticObstacle:
    """
    A static obstacle: a circle, an oriented box or a convex polygon. Build one with StaticObstacle.circle / .box / .polygon. A box's vertices (its corners) follow from its box_* fields and are kept in step with them.
    """
    name: str
    @staticmethod
    def box(center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], length_m: typing.SupportsFloat | typing.SupportsIndex, width_m: typing.SupportsFloat | typing.SupportsIndex, yaw_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, name: str = '') -> StaticObstacle:
        """
        The rectangle of length_m along yaw_rad and width_m across (m), centred at center (m).
        """
    @staticmethod
    def circle(center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius_m: typing.SupportsFloat | typing.SupportsIndex, name: str = '') -> StaticObstacle:
        """
        A circle of radius_m (m) at center (m).
        """
    @staticmethod
    def make_box(center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], length_m: typing.SupportsFloat | typing.SupportsIndex, width_m: typing.SupportsFloat | typing.SupportsIndex, yaw_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, name: str = '') -> StaticObstacle:
        """
        Same as StaticObstacle.box.
        """
    @staticmethod
    def make_circle(center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius_m: typing.SupportsFloat | typing.SupportsIndex, name: str = '') -> StaticObstacle:
        """
        Same as StaticObstacle.circle.
        """
    @staticmethod
    def make_polygon(vertices: typing.Any, name: str = '') -> StaticObstacle:
        """
        Same as StaticObstacle.polygon.
        """
    @staticmethod
    def polygon(vertices: typing.Any, name: str = '') -> StaticObstacle:
        """
        A convex polygon from (N, 2) vertices (m) in either orientation; raises ConfigError unless they form a simple strictly convex polygon.
        """
    def __getstate__(self) -> tuple[StaticObstacleKind, str, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], float, float, float, numpy.typing.NDArray[numpy.float64]]:
        ...
    def __init__(self, kind: StaticObstacleKind = StaticObstacleKind.circle, name: str = '', circle_center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., circle_radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, box_center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., box_length_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, box_width_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, box_yaw_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, vertices: typing.Any = ()) -> None:
        """
        All fields as keywords; prefer the circle / box / polygon factories, which check their input.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def validate(self, prefix: str = 'obstacle') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def box_center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Centre of a box (m)
        """
    @box_center.setter
    def box_center(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def box_length_m(self) -> float:
        """
        Size of a box along box_yaw_rad (m); > 0
        """
    @box_length_m.setter
    def box_length_m(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def box_width_m(self) -> float:
        """
        Size of a box across (m); > 0
        """
    @box_width_m.setter
    def box_width_m(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def box_yaw_rad(self) -> float:
        """
        Heading of a box's length (rad)
        """
    @box_yaw_rad.setter
    def box_yaw_rad(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def circle_center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Centre of a circle (m); the C++ field circle.center
        """
    @circle_center.setter
    def circle_center(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def circle_radius_m(self) -> float:
        """
        Radius of a circle (m); > 0. The C++ field circle.radius_m
        """
    @circle_radius_m.setter
    def circle_radius_m(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kind(self) -> StaticObstacleKind:
        """
        StaticObstacleKind
        """
    @kind.setter
    def kind(self, arg1: StaticObstacleKind) -> None:
        ...
    @property
    def vertices(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 2) vertices (m): the polygon, or a box's corners (read-only copy; assign to change a polygon's)
        """
    @vertices.setter
    def vertices(self, arg1: typing.Any) -> None:
        ...
class PurePursuitParams:
    """
    Pure Pursuit (eq 3, 4).
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, lookahead_m: typing.SupportsFloat | typing.SupportsIndex = 1.0, time_constant_s: typing.SupportsFloat | typing.SupportsIndex = 1.0, goal_tolerance_m: typing.SupportsFloat | typing.SupportsIndex = 0.1, station_keeping_m: typing.SupportsFloat | typing.SupportsIndex = 0.3) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'pursuit') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def goal_tolerance_m(self) -> float:
        """
        the last waypoint counts as reached within this distance (m); > 0
        """
    @goal_tolerance_m.setter
    def goal_tolerance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lookahead_m(self) -> float:
        """
        look-ahead distance Ld of eq (4): the target point is this far ahead on the path (m); > 0
        """
    @lookahead_m.setter
    def lookahead_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def station_keeping_m(self) -> float:
        """
        once at its goal, a robot pushed farther than this from it (by its own avoidance) drives back to within goal_tolerance_m; 0 = off: it stays where it was pushed (m); >= 0
        """
    @station_keeping_m.setter
    def station_keeping_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def time_constant_s(self) -> float:
        """
        t in v = min(d / t, v_max), eq (4) (s); > 0
        """
    @time_constant_s.setter
    def time_constant_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PursuitCommand:
    """
    The output of one Pure Pursuit update.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, command: Twist = ..., target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., distance_to_goal_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, reached: bool = False) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def command(self) -> Twist:
        """
        Preferred (v, w), within the drive's limits
        """
    @command.setter
    def command(self, arg0: Twist) -> None:
        ...
    @property
    def distance_to_goal_m(self) -> float:
        """
        Straight-line distance to the last waypoint (m)
        """
    @distance_to_goal_m.setter
    def distance_to_goal_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reached(self) -> bool:
        """
        The last waypoint is reached (latched)
        """
    @reached.setter
    def reached(self, arg0: bool) -> None:
        ...
    @property
    def target(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The look-ahead point (m)
        """
    @target.setter
    def target(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class PurePursuit:
    """
    Follows a polyline of waypoints; the look-ahead point moves monotonically along it.
    """
    def __init__(self, path: typing.Any, params: PurePursuitParams = ...) -> None:
        """
        path: (N, 2) waypoints (m), at least one; raises ConfigError otherwise.
        """
    def __repr__(self) -> str:
        ...
    def reset(self) -> None:
        ...
    def update(self, pose: Pose2, drive: DiffDriveParams) -> PursuitCommand:
        """
        eq (3), (4): the preferred command towards the look-ahead point, clamped to the drive's limits; a stop once the goal is within goal_tolerance_m.
        """
    @property
    def params(self) -> PurePursuitParams:
        ...
    @property
    def path(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 2) waypoints (m), a read-only copy
        """
    @property
    def reached(self) -> bool:
        """
        The goal is reached (latched)
        """
    @property
    def segment(self) -> int:
        """
        Index of the path segment the robot is projected on
        """
class DetourParams:
    """
    Steering round a static obstacle that blocks the straight line to the target.
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, enabled: bool = True, extra_clearance_m: typing.SupportsFloat | typing.SupportsIndex = 0.2, min_distance_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, standing_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.1, keep_right_round_groups: bool = True, oncoming_turn_rad: typing.SupportsFloat | typing.SupportsIndex = 1.0, oncoming_wall_range_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, oncoming_clear_m: typing.SupportsFloat | typing.SupportsIndex = 1.0, oncoming_range_m: typing.SupportsFloat | typing.SupportsIndex = 6.0, oncoming_width_m: typing.SupportsFloat | typing.SupportsIndex = 1.5, oncoming_min_cos: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'detour') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def enabled(self) -> bool:
        """
        detour round blocking static obstacles
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def extra_clearance_m(self) -> float:
        """
        the straight line to the target is blocked when it passes closer than the robot's radius plus the planner's safety margin plus this to a static obstacle (m); >= 0
        """
    @extra_clearance_m.setter
    def extra_clearance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def keep_right_round_groups(self) -> bool:
        """
        a group of two or more standing robots and humans (a jam: gaps a robot does not fit through) is gone round keeping right, whichever side deviates less; off: the side that deviates less, as for a single obstacle
        """
    @keep_right_round_groups.setter
    def keep_right_round_groups(self, arg0: bool) -> None:
        ...
    @property
    def min_distance_m(self) -> float:
        """
        the detour point is never closer than this to the robot, so the turn stays smooth (m); > 0
        """
    @min_distance_m.setter
    def min_distance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def oncoming_clear_m(self) -> float:
        """
        the turn is halved (down to 0.05 rad, then none) until the turned direction keeps the robot's radius plus the planner's safety margin from every static obstacle over this distance; 0 = always the whole turn (m); >= 0
        """
    @oncoming_clear_m.setter
    def oncoming_clear_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def oncoming_min_cos(self) -> float:
        """
        and drives towards the robot: faster than standing_speed_mps, and the cosine between its velocity and the reverse of that direction is at least this (0.5: within 60 degrees); in [0, 1]
        """
    @oncoming_min_cos.setter
    def oncoming_min_cos(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def oncoming_range_m(self) -> float:
        """
        oncoming traffic is ahead within this distance along the direction to the target (m); > 0
        """
    @oncoming_range_m.setter
    def oncoming_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def oncoming_turn_rad(self) -> float:
        """
        keep right of oncoming traffic near walls, for a robot that drives alone (not a follower, nor a leader that hears its followers' error): while another robot (a disc flagged reciprocating; humans keep to no rule) ahead drives towards the robot and a static obstacle is within oncoming_wall_range_m, the direction to the target (after any detour) is turned right by this; 0 = off (rad); >= 0, <= 1.57079632679
        """
    @oncoming_turn_rad.setter
    def oncoming_turn_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def oncoming_wall_range_m(self) -> float:
        """
        keeping right of oncoming traffic applies while a static obstacle is within this distance of the robot's centre; 0 = everywhere, in the open too (m); >= 0
        """
    @oncoming_wall_range_m.setter
    def oncoming_wall_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def oncoming_width_m(self) -> float:
        """
        and within this distance either side of that direction (centres) (m); > 0
        """
    @oncoming_width_m.setter
    def oncoming_width_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def standing_speed_mps(self) -> float:
        """
        robots and humans slower than this are gone round like static obstacles (m/s); >= 0
        """
    @standing_speed_mps.setter
    def standing_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DetourDisc:
    """
    A standing robot or human to go round, with an id that stays the same from one call to the next.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, id: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m
        """
    @center.setter
    def center(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def id(self) -> int:
        ...
    @id.setter
    def id(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def radius_m(self) -> float:
        ...
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DetourState:
    """
    Which side a robot passes the obstacle it is going round, kept between calls.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, obstacle: typing.SupportsInt | typing.SupportsIndex = -1, disc: bool = False, side: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def disc(self) -> bool:
        """
        `obstacle` names a disc
        """
    @disc.setter
    def disc(self, arg0: bool) -> None:
        ...
    @property
    def obstacle(self) -> int:
        """
        The static's index or the disc's id, -1 when not detouring
        """
    @obstacle.setter
    def obstacle(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def side(self) -> int:
        """
        +1 passes with the obstacle on its right (goes left), -1 the other way
        """
    @side.setter
    def side(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class SlotOffset:
    """
    A slot's offset in the leader's frame (m): forward_m ahead, left_m to the leader's left.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, forward_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, left_m: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def forward_m(self) -> float:
        """
        m
        """
    @forward_m.setter
    def forward_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def left_m(self) -> float:
        """
        m
        """
    @left_m.setter
    def left_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FormationSide:
    """
    Which arm of the V a slot sits on, seen from the leader looking forwards.
    
    Members:
    
      left
    
      right
    """
    __members__: typing.ClassVar[dict[str, FormationSide]]
    left: typing.ClassVar[FormationSide]
    right: typing.ClassVar[FormationSide]
    @typing.overload
    def __eq__(self, other: FormationSide) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: FormationSide) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SlotTrackerParams:
    """
    The follower's slot tracker.
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, time_constant_s: typing.SupportsFloat | typing.SupportsIndex = 1.0, arrival_tolerance_m: typing.SupportsFloat | typing.SupportsIndex = 0.05) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'tracker') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def arrival_tolerance_m(self) -> float:
        """
        within this distance of its slot a follower stops (m); >= 0
        """
    @arrival_tolerance_m.setter
    def arrival_tolerance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def time_constant_s(self) -> float:
        """
        t in v = min(l / t, v_max) (s); > 0
        """
    @time_constant_s.setter
    def time_constant_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LeaderSlowdownParams:
    """
    A leader slows down while its followers lag: its preferred (v, w) is scaled by s = max(min_speed_fraction, 1 / (1 + gain_per_m * max(0, e - dead_band_m))), e the largest formation error of its followers (m).
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, gain_per_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, dead_band_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, min_speed_fraction: typing.SupportsFloat | typing.SupportsIndex = 0.2) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'leader_slowdown') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def dead_band_m(self) -> float:
        """
        e0: errors up to this cost no speed (m); >= 0
        """
    @dead_band_m.setter
    def dead_band_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gain_per_m(self) -> float:
        """
        k: how fast the speed falls with the error beyond the dead band; 0 (the default) = off (1/m); >= 0
        """
    @gain_per_m.setter
    def gain_per_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_speed_fraction(self) -> float:
        """
        the floor of s: the leader never drives slower than this fraction of its preferred command; > 0, <= 1
        """
    @min_speed_fraction.setter
    def min_speed_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SlotCommand:
    """
    The output of one slot-tracker update.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, command: Twist = ..., distance_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, heading_error_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def command(self) -> Twist:
        """
        Preferred (v, w), within the drive's limits
        """
    @command.setter
    def command(self, arg0: Twist) -> None:
        ...
    @property
    def distance_m(self) -> float:
        """
        eq (9): l, the distance to the slot = formation error (m)
        """
    @distance_m.setter
    def distance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_error_rad(self) -> float:
        """
        eq (11), corrected: alpha = wrap(theta_T - theta_F) (rad)
        """
    @heading_error_rad.setter
    def heading_error_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Reciprocity:
    """
    How the planner treats other robots (discs flagged reciprocating); humans are always plain velocity obstacles.
    
    Members:
    
      vo : They do not react: the velocity obstacle (eq 12)
    
      rvo : Each takes half of the avoidance: apex at (v_A + v_B) / 2
    
      hrvo : Hybrid (Snape et al. 2011): the RVO on the side already passed on, the VO on the other
    """
    __members__: typing.ClassVar[dict[str, Reciprocity]]
    hrvo: typing.ClassVar[Reciprocity]
    rvo: typing.ClassVar[Reciprocity]
    vo: typing.ClassVar[Reciprocity]
    @typing.overload
    def __eq__(self, other: Reciprocity) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Reciprocity) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class VoParams:
    """
    Every knob of the VO planner, with its unit and default.
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, horizon_s: typing.SupportsFloat | typing.SupportsIndex = 2.25, static_horizon_s: typing.SupportsFloat | typing.SupportsIndex = 2.0, safety_margin_m: typing.SupportsFloat | typing.SupportsIndex = 0.1, linear_samples: typing.SupportsInt | typing.SupportsIndex = 11, angular_samples: typing.SupportsInt | typing.SupportsIndex = 21, weight_command: typing.SupportsFloat | typing.SupportsIndex = 1.0, weight_heading: typing.SupportsFloat | typing.SupportsIndex = 0.5, weight_keep_right: typing.SupportsFloat | typing.SupportsIndex = 0.3, weight_slowdown: typing.SupportsFloat | typing.SupportsIndex = 1.0, arc_segments: typing.SupportsInt | typing.SupportsIndex = 3, arc_inflation: bool = True, neighbour_range_m: typing.SupportsFloat | typing.SupportsIndex = 10.0, passive_safety: bool = True, neighbours_may_stop: bool = True, reciprocity: Reciprocity = Reciprocity.vo, weight_slot: typing.SupportsFloat | typing.SupportsIndex = 0.0, slot_lookahead_s: typing.SupportsFloat | typing.SupportsIndex = 1.0, position_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, velocity_sigma_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, uncertainty_k: typing.SupportsFloat | typing.SupportsIndex = 2.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def grid_samples(self) -> int:
        """
        linear_samples * angular_samples.
        """
    def uncertainty_inflation_m(self) -> float:
        """
        k * (position_sigma_m + velocity_sigma_mps * horizon_s / 2) (m).
        """
    def validate(self, prefix: str = 'vo') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def angular_samples(self) -> int:
        """
        number of w values sampled across the window; >= 2
        """
    @angular_samples.setter
    def angular_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def arc_inflation(self) -> bool:
        """
        inflate each piece's cone by its arc-to-chord deviation
        """
    @arc_inflation.setter
    def arc_inflation(self, arg0: bool) -> None:
        ...
    @property
    def arc_segments(self) -> int:
        """
        straight pieces a sample's arc is checked as (1 = classic VO); >= 1, <= 16
        """
    @arc_segments.setter
    def arc_segments(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon_s(self) -> float:
        """
        truncation time tau of the cones of moving discs (s); > 0
        """
    @horizon_s.setter
    def horizon_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def linear_samples(self) -> int:
        """
        number of v values sampled across the window; >= 2
        """
    @linear_samples.setter
    def linear_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def neighbour_range_m(self) -> float:
        """
        obstacles farther than this are ignored (m); > 0
        """
    @neighbour_range_m.setter
    def neighbour_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def neighbours_may_stop(self) -> bool:
        """
        a command must also keep out of contact during the control period with every moving disc held where it is now, as if it stopped at once (a robot braking ahead, a person stopping)
        """
    @neighbours_may_stop.setter
    def neighbours_may_stop(self, arg0: bool) -> None:
        ...
    @property
    def passive_safety(self) -> bool:
        """
        stop when the no-admissible fallback would touch sooner than stopping takes
        """
    @passive_safety.setter
    def passive_safety(self, arg0: bool) -> None:
        ...
    @property
    def position_sigma_m(self) -> float:
        """
        sensing uncertainty the planner is told: sigma of each coordinate of a moving disc's perceived position (see `sensing`) (m); >= 0
        """
    @position_sigma_m.setter
    def position_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reciprocity(self) -> Reciprocity:
        """
        other robots are avoided as velocity obstacles that do not react (vo), as reciprocal ones taking half of the avoidance (rvo), or as hybrid reciprocal ones (hrvo, Snape et al. 2011); humans are always vo
        """
    @reciprocity.setter
    def reciprocity(self, arg0: Reciprocity) -> None:
        ...
    @property
    def safety_margin_m(self) -> float:
        """
        added to the sum of radii of robot and obstacle (m); >= 0
        """
    @safety_margin_m.setter
    def safety_margin_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slot_lookahead_s(self) -> float:
        """
        look-ahead time of weight_slot's term; <= horizon_s (s); > 0
        """
    @slot_lookahead_s.setter
    def slot_lookahead_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def static_horizon_s(self) -> float:
        """
        truncation time of the cones of static obstacles (s); > 0
        """
    @static_horizon_s.setter
    def static_horizon_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uncertainty_k(self) -> float:
        """
        every moving disc's margin grows by uncertainty_k * (position_sigma_m + velocity_sigma_mps * horizon_s / 2): k sigmas of the position error at the middle of the horizon; static obstacles are not inflated; >= 0
        """
    @uncertainty_k.setter
    def uncertainty_k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_sigma_mps(self) -> float:
        """
        the same for its perceived velocity (m/s); >= 0
        """
    @velocity_sigma_mps.setter
    def velocity_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def weight_command(self) -> float:
        """
        penalty weight of the distance to the preferred (v, w); >= 0
        """
    @weight_command.setter
    def weight_command(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def weight_heading(self) -> float:
        """
        penalty weight of the deviation from the target direction; >= 0
        """
    @weight_heading.setter
    def weight_heading(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def weight_keep_right(self) -> float:
        """
        penalty weight of driving left of the target direction (robots meeting head on pass left to left); >= 0
        """
    @weight_keep_right.setter
    def weight_keep_right(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def weight_slot(self) -> float:
        """
        followers: penalty weight of the distance between where a sample is at slot_lookahead_s and where the slot will be then (predicted from the leader's (v, w)), per v_max * slot_lookahead_s metres; 0 = off; >= 0
        """
    @weight_slot.setter
    def weight_slot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def weight_slowdown(self) -> float:
        """
        penalty weight of the speed lost against the preferred command (going round beats creeping to a standstill); >= 0
        """
    @weight_slowdown.setter
    def weight_slowdown(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MovingDisc:
    """
    A disc moving at constant velocity over the horizon: another robot or a human.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, id: typing.SupportsInt | typing.SupportsIndex = -1, reciprocating: bool = False) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def id(self) -> int:
        """
        The caller's identity for it, stable across calls (-1: unknown)
        """
    @id.setter
    def id(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m
        """
    @position.setter
    def position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def radius_m(self) -> float:
        """
        m; > 0
        """
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reciprocating(self) -> bool:
        """
        Another robot running this planner (takes its share under rvo, hrvo, and at most half the gap within a control period in every mode); false for humans
        """
    @reciprocating.setter
    def reciprocating(self, arg0: bool) -> None:
        ...
    @property
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m/s
        """
    @velocity.setter
    def velocity(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class PlannerRobot:
    """
    What the planner knows of the robot it plans for.
    """
    pose: Pose2
    def __getstate__(self) -> dict:
        ...
    def __init__(self, pose: Pose2 = ..., current: Twist = ..., radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.3) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def current(self) -> Twist:
        """
        The command being executed (for the dynamic window)
        """
    @current.setter
    def current(self, arg0: Twist) -> None:
        ...
    @property
    def radius_m(self) -> float:
        """
        Footprint radius (m)
        """
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PlanStatus:
    """
    What the planner did with the preferred command.
    
    Members:
    
      free : The preferred command is admissible and returned unchanged
    
      avoiding : The preferred command is in a cone; the best admissible sample is returned
    
      no_admissible : Every sample is in a cone: the one with the longest time to collision
    
      invalid_input : Non-finite or negative input: the command is a stop
    
      braking : The fallback's sample touches sooner than stopping takes: the stop (passive_safety)
    """
    __members__: typing.ClassVar[dict[str, PlanStatus]]
    avoiding: typing.ClassVar[PlanStatus]
    braking: typing.ClassVar[PlanStatus]
    free: typing.ClassVar[PlanStatus]
    invalid_input: typing.ClassVar[PlanStatus]
    no_admissible: typing.ClassVar[PlanStatus]
    @typing.overload
    def __eq__(self, other: PlanStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: PlanStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class PlanResult:
    """
    The output of VoPlanner.plan.
    """
    status: PlanStatus
    def __getstate__(self) -> dict:
        ...
    def __init__(self, command: Twist = ..., status: PlanStatus = PlanStatus.free, samples_evaluated: typing.SupportsInt | typing.SupportsIndex = 0, obstacles_considered: typing.SupportsInt | typing.SupportsIndex = 0, time_to_collision_s: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def command(self) -> Twist:
        """
        The safe (v, w)
        """
    @command.setter
    def command(self, arg0: Twist) -> None:
        ...
    @property
    def obstacles_considered(self) -> int:
        """
        Moving discs and static obstacles within range
        """
    @obstacles_considered.setter
    def obstacles_considered(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def samples_evaluated(self) -> int:
        """
        Samples whose cones were tested
        """
    @samples_evaluated.setter
    def samples_evaluated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def time_to_collision_s(self) -> float:
        """
        With no_admissible and braking: the longest time to first contact with the margins of any sample (s), capped at the horizon
        """
    @time_to_collision_s.setter
    def time_to_collision_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class VoCone:
    """
    The shape of a truncated velocity obstacle in velocity space (m/s), for drawing: apex at the obstacle's velocity, legs tangent to the cap (radius r / tau, centred at v_B + p / tau).
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def apex(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @apex.setter
    def apex(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def cap_center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @cap_center.setter
    def cap_center(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def cap_radius(self) -> float:
        ...
    @cap_radius.setter
    def cap_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def left(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Unit direction of the left leg
        """
    @left.setter
    def left(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def overlapping(self) -> bool:
        """
        The discs overlap already: the legs are meaningless
        """
    @overlapping.setter
    def overlapping(self, arg0: bool) -> None:
        ...
    @property
    def right(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Unit direction of the right leg
        """
    @right.setter
    def right(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class VoPlanner:
    """
    Samples (v, w), rejects those in a truncated velocity obstacle (eq 12) of any moving disc or static obstacle, and returns the admissible sample of least penalty.
    """
    def __init__(self, params: VoParams = ..., drive: DiffDriveParams = ...) -> None:
        """
        Raises ConfigError when a parameter is out of range.
        """
    def __repr__(self) -> str:
        ...
    def plan(self, robot: PlannerRobot, preferred: Twist, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], moving: collections.abc.Sequence[MovingDisc] = [], statics: collections.abc.Sequence[StaticObstacle] = [], dt_s: typing.SupportsFloat | typing.SupportsIndex = 0.1, slot_ahead: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] | None = None) -> PlanResult:
        """
        The safe command for `robot` given its preferred command, the point it heads for (`target`, m), moving discs and static obstacles; dt_s (s) is the control period (for the dynamic window). `slot_ahead` (m): where the robot's slot will be slot_lookahead_s from now, for the slot term (None: no slot term).
        """
    @property
    def drive(self) -> DiffDriveParams:
        ...
    @property
    def params(self) -> VoParams:
        ...
class ShapeKind:
    """
    The kind of a formation shape.
    
    Members:
    
      v : eq (5), (6): pairs behind the leader, right then left
    
      line : abreast: beside the leader, right then left
    
      column : file: straight behind the leader
    
      wedge : a filled triangle behind the leader
    
      diamond : diamonds of four chained behind the leader
    
      offsets : explicit offsets, one per follower
    """
    __members__: typing.ClassVar[dict[str, ShapeKind]]
    column: typing.ClassVar[ShapeKind]
    diamond: typing.ClassVar[ShapeKind]
    line: typing.ClassVar[ShapeKind]
    offsets: typing.ClassVar[ShapeKind]
    v: typing.ClassVar[ShapeKind]
    wedge: typing.ClassVar[ShapeKind]
    @typing.overload
    def __eq__(self, other: ShapeKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ShapeKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class FormationShape:
    """
    One shape of a formation (leader's frame, m).
    """
    kind: ShapeKind
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, kind: ShapeKind = ShapeKind.v, offsets: collections.abc.Sequence[SlotOffset] = [], spacing_m: typing.SupportsFloat | typing.SupportsIndex = 1.5, angle_rad: typing.SupportsFloat | typing.SupportsIndex = 0.5235987755982988) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'shape') -> None:
        ...
    @property
    def angle_rad(self) -> float:
        """
        the V only: phi of eq (5), (6) (rad); finite
        """
    @angle_rad.setter
    def angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def offsets(self) -> list[SlotOffset]:
        """
        `offsets` only: one SlotOffset per follower (a list of copies)
        """
    @offsets.setter
    def offsets(self, arg1: collections.abc.Sequence[SlotOffset]) -> None:
        ...
    @property
    def spacing_m(self) -> float:
        """
        distance between neighbouring robots; the V: d of eq (5), (6) (m); > 0
        """
    @spacing_m.setter
    def spacing_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Corridor:
    """
    The free corridor round the leader's line of travel (m).
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, left_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, right_m: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def left_m(self) -> float:
        """
        Free distance to the left (m)
        """
    @left_m.setter
    def left_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def right_m(self) -> float:
        """
        Free distance to the right (m)
        """
    @right_m.setter
    def right_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width_m(self) -> float:
        """
        left_m + right_m (m)
        """
class ReshapeParams:
    """
    When and how a formation reshapes.
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, lookahead_m: typing.SupportsFloat | typing.SupportsIndex = 4.0, margin_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, hysteresis_m: typing.SupportsFloat | typing.SupportsIndex = 0.4, hold_s: typing.SupportsFloat | typing.SupportsIndex = 2.0, range_m: typing.SupportsFloat | typing.SupportsIndex = 5.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'reshape') -> None:
        ...
    @property
    def hold_s(self) -> float:
        """
        after a switch the shape is held at least this long (s); >= 0
        """
    @hold_s.setter
    def hold_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hysteresis_m(self) -> float:
        """
        a wider shape (earlier in the list) comes back only when the corridor exceeds its need by this (m); >= 0
        """
    @hysteresis_m.setter
    def hysteresis_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lookahead_m(self) -> float:
        """
        the corridor is measured this far ahead of the leader along its heading (m); > 0
        """
    @lookahead_m.setter
    def lookahead_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def margin_m(self) -> float:
        """
        free space wanted each side beyond the robots' footprints: a shape fits when the corridor is at least its width + 2 (footprint radius + margin_m) (m); >= 0
        """
    @margin_m.setter
    def margin_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_m(self) -> float:
        """
        obstacles farther than this to a side of the line of travel do not narrow the corridor (m); > 0
        """
    @range_m.setter
    def range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ReshapingFormation:
    """
    The shapes of one formation and the choice between them (shape 0 preferred, the last the last resort); update() measures the corridor and reshapes.
    """
    def __init__(self, shapes: collections.abc.Sequence[FormationShape], followers: typing.SupportsInt | typing.SupportsIndex, footprint_radius_m: typing.SupportsFloat | typing.SupportsIndex, params: ReshapeParams = ...) -> None:
        ...
    def assigned_slot(self, follower: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    def required_width_m(self, shape: typing.SupportsInt | typing.SupportsIndex) -> float:
        ...
    def reset(self) -> None:
        ...
    def shape_slots(self, shape: typing.SupportsInt | typing.SupportsIndex) -> list[SlotOffset]:
        ...
    def slot(self, follower: typing.SupportsInt | typing.SupportsIndex) -> SlotOffset:
        """
        Follower k's slot now
        """
    def update(self, leader: Pose2, follower_positions: typing.Any, statics: collections.abc.Sequence[StaticObstacle], time_s: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        One cycle; True when the shape changed.
        """
    @property
    def behind_m(self) -> float:
        ...
    @property
    def corridor(self) -> Corridor:
        """
        The last corridor measured
        """
    @property
    def followers(self) -> int:
        ...
    @property
    def shape(self) -> int:
        """
        Index of the current shape
        """
    @property
    def shape_count(self) -> int:
        ...
class ControllerConfig:
    """
    Everything one robot's controller needs, with its capacities.
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, drive: DiffDriveParams = ..., pursuit: PurePursuitParams = ..., tracker: SlotTrackerParams = ..., vo: VoParams = ..., detour: DetourParams = ..., leader_slowdown: LeaderSlowdownParams = ..., radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, avoidance: bool = True, speed_spread: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_neighbours: typing.SupportsInt | typing.SupportsIndex = 10, max_statics: typing.SupportsInt | typing.SupportsIndex = 16, max_polygon_vertices: typing.SupportsInt | typing.SupportsIndex = 16, symmetry_seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def symmetry_scale(self) -> float:
        """
        1 - speed_spread * u: the factor of the preferred command
        """
    def validate(self, prefix: str = 'controller') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def avoidance(self) -> bool:
        """
        false: preferred commands go straight to the wheels (no VO, no detour)
        """
    @avoidance.setter
    def avoidance(self, arg0: bool) -> None:
        ...
    @property
    def detour(self) -> DetourParams:
        """
        DetourParams: steering round a blocking obstacle
        """
    @detour.setter
    def detour(self, arg0: DetourParams) -> None:
        ...
    @property
    def drive(self) -> DiffDriveParams:
        """
        DiffDriveParams: geometry and limits of the drive
        """
    @drive.setter
    def drive(self, arg0: DiffDriveParams) -> None:
        ...
    @property
    def leader_slowdown(self) -> LeaderSlowdownParams:
        """
        A path follower that leads: slow down while its followers lag (off by default)
        """
    @leader_slowdown.setter
    def leader_slowdown(self, arg0: LeaderSlowdownParams) -> None:
        ...
    @property
    def max_neighbours(self) -> int:
        """
        moving discs used per call; beyond it the nearest are kept; >= 1
        """
    @max_neighbours.setter
    def max_neighbours(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_polygon_vertices(self) -> int:
        """
        larger polygons become their enclosing circle when statics are truncated; >= 3
        """
    @max_polygon_vertices.setter
    def max_polygon_vertices(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_statics(self) -> int:
        """
        static obstacles used per call; beyond it the nearest are kept; >= 1
        """
    @max_statics.setter
    def max_statics(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def pursuit(self) -> PurePursuitParams:
        """
        PurePursuitParams of a path follower
        """
    @pursuit.setter
    def pursuit(self, arg0: PurePursuitParams) -> None:
        ...
    @property
    def radius_m(self) -> float:
        """
        footprint radius (m); > 0
        """
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_spread(self) -> float:
        """
        seeded symmetry breaking: the preferred command (v and w) is scaled by a factor drawn once from [1 - speed_spread, 1] (seed: the world's symmetry_seed and the robot's name), so that robots started in perfect symmetry (a Circle swap) do not all meet at once and freeze; 0 = off; >= 0, <= 0.5
        """
    @speed_spread.setter
    def speed_spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def symmetry_seed(self) -> int:
        """
        seed of the speed_spread draw: give every robot its own; >= 0
        """
    @symmetry_seed.setter
    def symmetry_seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tracker(self) -> SlotTrackerParams:
        """
        SlotTrackerParams of a follower
        """
    @tracker.setter
    def tracker(self, arg0: SlotTrackerParams) -> None:
        ...
    @property
    def vo(self) -> VoParams:
        """
        VoParams of the planner
        """
    @vo.setter
    def vo(self, arg0: VoParams) -> None:
        ...
class ControlFlag:
    """
    Bits of ControlOutput.flags.
    
    Members:
    
      neighbours_truncated
    
      statics_truncated
    
      polygon_simplified
    
      invalid_input
    
      no_leader
    
      reached
    """
    __members__: typing.ClassVar[dict[str, ControlFlag]]
    invalid_input: typing.ClassVar[ControlFlag]
    neighbours_truncated: typing.ClassVar[ControlFlag]
    no_leader: typing.ClassVar[ControlFlag]
    polygon_simplified: typing.ClassVar[ControlFlag]
    reached: typing.ClassVar[ControlFlag]
    statics_truncated: typing.ClassVar[ControlFlag]
    @typing.overload
    def __eq__(self, other: ControlFlag) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    @typing.overload
    def __ge__(self, other: ControlFlag) -> bool:
        ...
    @typing.overload
    def __ge__(self, other: typing.Any) -> None:
        ...
    def __getstate__(self) -> int:
        ...
    @typing.overload
    def __gt__(self, other: ControlFlag) -> bool:
        ...
    @typing.overload
    def __gt__(self, other: typing.Any) -> None:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __le__(self, other: ControlFlag) -> bool:
        ...
    @typing.overload
    def __le__(self, other: typing.Any) -> None:
        ...
    @typing.overload
    def __lt__(self, other: ControlFlag) -> bool:
        ...
    @typing.overload
    def __lt__(self, other: typing.Any) -> None:
        ...
    @typing.overload
    def __ne__(self, other: ControlFlag) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ControlOutput:
    """
    The result of one control cycle.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def has(self, flag: ControlFlag) -> bool:
        ...
    @property
    def command(self) -> Twist:
        """
        Send this to the drive (within its limits)
        """
    @command.setter
    def command(self, arg0: Twist) -> None:
        ...
    @property
    def flags(self) -> int:
        """
        ControlFlag bits
        """
    @flags.setter
    def flags(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def formation_error_m(self) -> float:
        """
        Followers: distance to the slot (m), else NaN
        """
    @formation_error_m.setter
    def formation_error_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def plan(self) -> PlanStatus:
        """
        The planner's status
        """
    @plan.setter
    def plan(self, arg0: PlanStatus) -> None:
        ...
    @property
    def preferred(self) -> Twist:
        """
        Pure Pursuit or slot tracker output
        """
    @preferred.setter
    def preferred(self, arg0: Twist) -> None:
        ...
    @property
    def samples_evaluated(self) -> int:
        ...
    @samples_evaluated.setter
    def samples_evaluated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_scale(self) -> float:
        """
        Path followers: the leader slowdown's scale of the preferred command (1: none)
        """
    @speed_scale.setter
    def speed_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def steer_target(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The target, or the detour point (m)
        """
    @steer_target.setter
    def steer_target(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def target(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Look-ahead point or slot (m)
        """
    @target.setter
    def target(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class Controller:
    """
    One robot's controller: the preferred command, the detour, the VO planner and the drive's limits, as the simulation runs them for each robot.
    """
    @staticmethod
    def follower(config: ControllerConfig, slot: SlotOffset) -> Controller:
        """
        A robot that holds `slot` in its leader's frame.
        """
    @staticmethod
    def path_follower(config: ControllerConfig, path: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]]) -> Controller:
        """
        A robot that follows `path` ((N, 2) waypoints, m) with Pure Pursuit.
        """
    def reconfigure(self, config: ControllerConfig) -> None:
        """
        New parameters for the same robot (live tuning): checked first (ConfigError, nothing changes); the path, the progress along it, the slot and the detour side are kept.
        """
    def reset(self) -> None:
        ...
    def set_slot(self, slot: SlotOffset) -> bool:
        """
        A follower's new slot (from a ReshapingFormation); False (and unchanged) when not finite.
        """
    def update(self, pose: Pose2, velocity: Twist, dt_s: typing.SupportsFloat | typing.SupportsIndex, leader_pose: Pose2 | None = None, neighbours: collections.abc.Sequence[MovingDisc] = [], statics: collections.abc.Sequence[StaticObstacle] = [], leader_velocity: Twist = ..., followers_error_m: typing.SupportsFloat | typing.SupportsIndex = ...) -> ControlOutput:
        """
        One control cycle: own pose and (v, w), the period dt_s (s), the leader's pose for a follower (None: brake), other robots and humans, static obstacles, the leader's (v, w) for a follower (to predict its slot), and for a leader the largest formation error of its followers (m; NaN: unknown; a finite value marks a leader, which does not keep right of oncoming robots). Never raises; invalid input gives a stop with ControlFlag.invalid_input.
        """
    @property
    def config(self) -> ControllerConfig:
        ...
    @property
    def is_follower(self) -> bool:
        ...
    @property
    def reached(self) -> bool:
        ...
    @property
    def slot(self) -> SlotOffset:
        """
        The follower's slot now
        """
class HumanModel:
    """
    How a human moves.
    
    Members:
    
      constant : at `velocity` for ever, through everything
    
      waypoints : through `waypoints` at `speed_mps`, through everything
    
      social_force : Helbing & Molnar's social force: heads for its waypoints, avoids others
    """
    __members__: typing.ClassVar[dict[str, HumanModel]]
    constant: typing.ClassVar[HumanModel]
    social_force: typing.ClassVar[HumanModel]
    waypoints: typing.ClassVar[HumanModel]
    @typing.overload
    def __eq__(self, other: HumanModel) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: HumanModel) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SocialForceParams:
    """
    The social-force model of Helbing & Molnar (1995) with the circular repulsion of Helbing, Farkas & Vicsek (2000), per unit mass: dv/dt = (v0 e - v) / tau + sum A exp((r - d) / B) n w(phi) over humans and (when noticed) robots + sum A_o exp((r - d) / B_o) n over static obstacles, w(phi) = lambda + (1 - lambda)(1 + cos phi) / 2; semi-implicit Euler, |v| clamped to max_speed_mps.
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, relaxation_time_s: typing.SupportsFloat | typing.SupportsIndex = 0.5, max_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 1.74, human_strength_mps2: typing.SupportsFloat | typing.SupportsIndex = 5.0, human_range_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, robot_strength_mps2: typing.SupportsFloat | typing.SupportsIndex = 5.0, robot_range_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, obstacle_strength_mps2: typing.SupportsFloat | typing.SupportsIndex = 10.0, obstacle_range_m: typing.SupportsFloat | typing.SupportsIndex = 0.2, anisotropy: typing.SupportsFloat | typing.SupportsIndex = 0.5, interaction_range_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, waypoint_tolerance_m: typing.SupportsFloat | typing.SupportsIndex = 0.3) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'social') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def anisotropy(self) -> float:
        """
        lambda: weight of a push from behind (1 = no field of view); in [0, 1]
        """
    @anisotropy.setter
    def anisotropy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def human_range_m(self) -> float:
        """
        B: the distance over which it falls by a factor e (m); > 0
        """
    @human_range_m.setter
    def human_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def human_strength_mps2(self) -> float:
        """
        A: another human's push at contact (m/s^2); >= 0
        """
    @human_strength_mps2.setter
    def human_strength_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def interaction_range_m(self) -> float:
        """
        farther than this, surface to surface, nothing pushes (m); > 0
        """
    @interaction_range_m.setter
    def interaction_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed_mps(self) -> float:
        """
        largest speed however hard it is pushed; >= speed_mps (m/s); > 0
        """
    @max_speed_mps.setter
    def max_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def obstacle_range_m(self) -> float:
        """
        B_o: the distance over which it falls by a factor e (m); > 0
        """
    @obstacle_range_m.setter
    def obstacle_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def obstacle_strength_mps2(self) -> float:
        """
        A_o: a static obstacle's push at contact (m/s^2); >= 0
        """
    @obstacle_strength_mps2.setter
    def obstacle_strength_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relaxation_time_s(self) -> float:
        """
        tau of the driving force; must be >= dt_s (s); > 0
        """
    @relaxation_time_s.setter
    def relaxation_time_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_range_m(self) -> float:
        """
        B_r: the distance over which it falls by a factor e (m); > 0
        """
    @robot_range_m.setter
    def robot_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_strength_mps2(self) -> float:
        """
        A_r: a robot's push at contact (when noticed) (m/s^2); >= 0
        """
    @robot_strength_mps2.setter
    def robot_strength_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def waypoint_tolerance_m(self) -> float:
        """
        an intermediate waypoint is passed within this distance (m); > 0
        """
    @waypoint_tolerance_m.setter
    def waypoint_tolerance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HumanConfig:
    """
    A walking human, a disc, moving by its `model`: constant (at `velocity` for ever), waypoints (from `start` through `waypoints` at speed_mps, stopping at the last one or starting over when `loop`), or social_force (towards its waypoints at the desired speed speed_mps, or with the desired velocity `velocity` without waypoints, pushed away from other humans, static obstacles and, when notices_robots, robots; see SocialForceParams).
    """
    model: HumanModel
    name: str
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, name: str = '', start: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., waypoints: typing.Any = (), model: HumanModel = HumanModel.constant, social: SocialForceParams = ..., radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, loop: bool = False, notices_robots: bool = True) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'human') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def loop(self) -> bool:
        """
        start over at the first waypoint after the last
        """
    @loop.setter
    def loop(self, arg0: bool) -> None:
        ...
    @property
    def notices_robots(self) -> bool:
        """
        social_force only: robots push this human away too (false: it walks as if they were not there)
        """
    @notices_robots.setter
    def notices_robots(self, arg0: bool) -> None:
        ...
    @property
    def radius_m(self) -> float:
        """
        disc radius (m); > 0
        """
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def social(self) -> SocialForceParams:
        """
        SocialForceParams, used by social_force
        """
    @social.setter
    def social(self, arg0: SocialForceParams) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        walking speed (with heading_deg or waypoints); social_force: the desired speed (m/s); >= 0
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m
        """
    @start.setter
    def start(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m/s: constant, or social_force without waypoints
        """
    @velocity.setter
    def velocity(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def waypoints(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 2) waypoints (m), a read-only copy; assign to change
        """
    @waypoints.setter
    def waypoints(self, arg1: typing.Any) -> None:
        ...
class Human:
    """
    The state of a human as it walks.
    """
    def __init__(self, config: HumanConfig) -> None:
        """
        Raises ConfigError on a bad config.
        """
    def __repr__(self) -> str:
        ...
    def step(self, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Advances by dt_s (s) with nothing around.
        """
    @property
    def config(self) -> HumanConfig:
        ...
    @property
    def desired_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m/s: what it would walk at with nothing around
        """
    @property
    def next_waypoint(self) -> int:
        """
        index of the waypoint it walks to next
        """
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m
        """
    @property
    def radius_m(self) -> float:
        """
        m
        """
    @property
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        m/s
        """
class ContactClass:
    """
    What a contact is between.
    
    Members:
    
      robot_robot
    
      robot_human
    
      robot_static
    """
    __members__: typing.ClassVar[dict[str, ContactClass]]
    robot_human: typing.ClassVar[ContactClass]
    robot_robot: typing.ClassVar[ContactClass]
    robot_static: typing.ClassVar[ContactClass]
    @typing.overload
    def __eq__(self, other: ContactClass) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ContactClass) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class CollisionCounts:
    """
    Contact episodes by class: an episode is counted once, when a contact between a pair begins.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, robot_robot: typing.SupportsInt | typing.SupportsIndex = 0, robot_human: typing.SupportsInt | typing.SupportsIndex = 0, robot_static: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        {robot_robot, robot_human, robot_static, total} as plain ints.
        """
    def total(self) -> int:
        """
        The sum over the classes.
        """
    @property
    def robot_human(self) -> int:
        ...
    @robot_human.setter
    def robot_human(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_robot(self) -> int:
        ...
    @robot_robot.setter
    def robot_robot(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_static(self) -> int:
        ...
    @robot_static.setter
    def robot_static(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Contact:
    """
    A pair in contact at this step; `other` indexes robots, humans or statics by class.
    """
    kind: ContactClass
    def __getstate__(self) -> dict:
        ...
    def __init__(self, kind: ContactClass = ContactClass.robot_robot, robot: typing.SupportsInt | typing.SupportsIndex = 0, other: typing.SupportsInt | typing.SupportsIndex = 0, penetration_m: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def new_episode(self) -> bool:
        """
        The pair was not in contact at the previous update
        """
    @new_episode.setter
    def new_episode(self, arg0: bool) -> None:
        ...
    @property
    def other(self) -> int:
        ...
    @other.setter
    def other(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def penetration_m(self) -> float:
        """
        Overlap depth (m), >= 0
        """
    @penetration_m.setter
    def penetration_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot(self) -> int:
        ...
    @robot.setter
    def robot(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class CollisionStep:
    """
    Result of one CollisionWorld.update.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, contacts: collections.abc.Sequence[Contact] = [], new_episodes: typing.SupportsInt | typing.SupportsIndex = 0, robot_clearance_m: typing.Any = ()) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def contacts(self) -> list[Contact]:
        """
        Pairs overlapping now (a list of copies)
        """
    @contacts.setter
    def contacts(self, arg1: collections.abc.Sequence[Contact]) -> None:
        ...
    @property
    def new_episodes(self) -> int:
        """
        Contacts that began at this step
        """
    @new_episodes.setter
    def new_episodes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_clearance_m(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Per robot: least clearance (m) to any other body, negative when overlapping; inf when nothing is within range
        """
    @robot_clearance_m.setter
    def robot_clearance_m(self, arg1: typing.Any) -> None:
        ...
class CollisionWorld:
    """
    Ground-truth contacts and clearances on FCL: robots and humans are discs, static obstacles fixed.
    """
    def __init__(self, robot_radii_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], human_radii_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], statics: collections.abc.Sequence[StaticObstacle] = [], clearance_range_m: typing.SupportsFloat | typing.SupportsIndex = 5.0) -> None:
        """
        Raises ConfigError on non-positive radii or invalid static obstacles.
        """
    def __repr__(self) -> str:
        ...
    def update(self, robot_positions: typing.Any, human_positions: typing.Any) -> CollisionStep:
        """
        Moves the discs to the (N, 2) positions (m) and checks; the counts of points must match the radii given at construction.
        """
    @property
    def episodes(self) -> CollisionCounts:
        """
        Episodes so far, in total
        """
    @property
    def human_count(self) -> int:
        ...
    @property
    def last_step(self) -> CollisionStep:
        """
        Contacts and clearances of the last update (a copy)
        """
    @property
    def min_clearance_m(self) -> float:
        """
        The least clearance of any robot over all updates (m)
        """
    @property
    def robot_count(self) -> int:
        ...
    @property
    def robot_episodes(self) -> list[CollisionCounts]:
        """
        Episodes so far per robot
        """
    @property
    def robot_steps_in_contact(self) -> list[int]:
        """
        Per robot: steps in which it was in contact
        """
    @property
    def steps_in_contact(self) -> int:
        """
        Steps in which at least one contact held
        """
class FormationConfig:
    """
    A formation that reshapes: a leader, its followers (names, in slot order) and its shapes (preferred first).
    """
    reshape: ReshapeParams
    def __getstate__(self) -> dict:
        ...
    def __init__(self, leader: str = '', followers: collections.abc.Sequence[str] = [], shapes: collections.abc.Sequence[FormationShape] = [], reshape: ReshapeParams = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self, prefix: str = 'formation') -> None:
        ...
    @property
    def followers(self) -> list[str]:
        """
        Names of the followers (a list of copies)
        """
    @followers.setter
    def followers(self, arg1: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def leader(self) -> str:
        """
        Name of the leader
        """
    @leader.setter
    def leader(self, arg0: str) -> None:
        ...
    @property
    def shapes(self) -> list[FormationShape]:
        """
        The shapes, preferred first (a list of copies)
        """
    @shapes.setter
    def shapes(self, arg1: collections.abc.Sequence[FormationShape]) -> None:
        ...
class RobotConfig:
    """
    A robot that follows its own path (Pure Pursuit) or holds a slot of a named leader.
    """
    name: str
    start: Pose2
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, name: str = '', start: Pose2 = ..., path: typing.Any = (), leader: str = '', slot: SlotOffset = ..., drive: DiffDriveParams = ..., pursuit: PurePursuitParams = ..., tracker: SlotTrackerParams = ..., vo: VoParams = ..., detour: DetourParams = ..., leader_slowdown: LeaderSlowdownParams = ..., radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, avoidance: bool = True, speed_spread: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def is_follower(self) -> bool:
        ...
    def validate(self, prefix: str = 'robot') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def avoidance(self) -> bool:
        """
        false: preferred commands go straight to the wheels (no VO, no detour)
        """
    @avoidance.setter
    def avoidance(self, arg0: bool) -> None:
        ...
    @property
    def detour(self) -> DetourParams:
        """
        DetourParams: steering round a blocking obstacle
        """
    @detour.setter
    def detour(self, arg0: DetourParams) -> None:
        ...
    @property
    def drive(self) -> DiffDriveParams:
        """
        DiffDriveParams: geometry and limits of the drive
        """
    @drive.setter
    def drive(self, arg0: DiffDriveParams) -> None:
        ...
    @property
    def leader(self) -> str:
        """
        Name of the leader: non-empty for a follower
        """
    @leader.setter
    def leader(self, arg0: str) -> None:
        ...
    @property
    def leader_slowdown(self) -> LeaderSlowdownParams:
        """
        A path follower that leads: slow down while its followers lag (off by default)
        """
    @leader_slowdown.setter
    def leader_slowdown(self, arg0: LeaderSlowdownParams) -> None:
        ...
    @property
    def path(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 2) waypoints (m), non-empty for a path follower; a read-only copy, assign to change
        """
    @path.setter
    def path(self, arg1: typing.Any) -> None:
        ...
    @property
    def pursuit(self) -> PurePursuitParams:
        """
        PurePursuitParams of a path follower
        """
    @pursuit.setter
    def pursuit(self, arg0: PurePursuitParams) -> None:
        ...
    @property
    def radius_m(self) -> float:
        """
        footprint radius (m); > 0
        """
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slot(self) -> SlotOffset:
        """
        The follower's slot in the leader's frame
        """
    @slot.setter
    def slot(self, arg0: SlotOffset) -> None:
        ...
    @property
    def speed_spread(self) -> float:
        """
        seeded symmetry breaking: the preferred command (v and w) is scaled by a factor drawn once from [1 - speed_spread, 1] (seed: the world's symmetry_seed and the robot's name), so that robots started in perfect symmetry (a Circle swap) do not all meet at once and freeze; 0 = off; >= 0, <= 0.5
        """
    @speed_spread.setter
    def speed_spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tracker(self) -> SlotTrackerParams:
        """
        SlotTrackerParams of a follower
        """
    @tracker.setter
    def tracker(self, arg0: SlotTrackerParams) -> None:
        ...
    @property
    def vo(self) -> VoParams:
        """
        VoParams of the planner
        """
    @vo.setter
    def vo(self, arg0: VoParams) -> None:
        ...
class RobotRole:
    """
    Members:
    
      leader
    
      follower
    
      independent
    """
    __members__: typing.ClassVar[dict[str, RobotRole]]
    follower: typing.ClassVar[RobotRole]
    independent: typing.ClassVar[RobotRole]
    leader: typing.ClassVar[RobotRole]
    @typing.overload
    def __eq__(self, other: RobotRole) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: RobotRole) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SensingParams:
    """
    How every robot perceives the other robots and the humans: seeded Gaussian noise, a range and a latency (static obstacles and the leader pose stay exact). The defaults perceive everything exactly.
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, position_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, velocity_sigma_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, range_m: typing.SupportsFloat | typing.SupportsIndex = ..., latency_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def latency_steps(self, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> int:
        """
        Whole control periods of latency: round(latency_s / dt_s).
        """
    def validate(self, dt_s: typing.SupportsFloat | typing.SupportsIndex, prefix: str = 'sensing') -> None:
        """
        Raises ConfigError naming `prefix.field` when a value is out of range.
        """
    @property
    def latency_s(self) -> float:
        """
        the others are seen as they were this long ago, rounded to whole dt_s (at most 1000); before that, as at t = 0 (s); >= 0
        """
    @latency_s.setter
    def latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_sigma_m(self) -> float:
        """
        sigma of the Gaussian noise on each coordinate (x, y independent) of a perceived disc's position, drawn every step (m); >= 0
        """
    @position_sigma_m.setter
    def position_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_m(self) -> float:
        """
        discs whose edge is farther than this from the robot are not perceived (m); > 0, inf = no limit
        """
    @range_m.setter
    def range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seed of the noise: robot i draws from mt19937_64 seeded with stream_seed(seed, i), SplitMix64(seed + (i + 1) * 0x9E3779B97F4A7C15); >= 0
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_sigma_mps(self) -> float:
        """
        the same for a perceived velocity (m/s); >= 0
        """
    @velocity_sigma_mps.setter
    def velocity_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class WorldConfig:
    """
    A world of robots, humans and static obstacles. The lists are copies: assign a whole list to change one.
    """
    @staticmethod
    def fields() -> list:
        """
        The field table: one dict per field (name, kind, unit, check, max, file_limit, doc, choices), in declaration order.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, robots: collections.abc.Sequence[RobotConfig] = [], humans: collections.abc.Sequence[HumanConfig] = [], statics: collections.abc.Sequence[StaticObstacle] = [], formations: collections.abc.Sequence[FormationConfig] = [], sensing: SensingParams = ..., dt_s: typing.SupportsFloat | typing.SupportsIndex = 0.1, time_limit_s: typing.SupportsFloat | typing.SupportsIndex = 120.0, linger_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, max_neighbours: typing.SupportsInt | typing.SupportsIndex = 10, check_collisions: bool = True, record: bool = True, clearance_range_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, moving_threshold_mps: typing.SupportsFloat | typing.SupportsIndex = 0.05, stall_window_s: typing.SupportsFloat | typing.SupportsIndex = 5.0, stall_distance_m: typing.SupportsFloat | typing.SupportsIndex = 0.1, threads: typing.SupportsInt | typing.SupportsIndex = 1, symmetry_seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def validate(self) -> None:
        """
        Checks every field (names like robots[2].drive.v_max_mps), unique names, that each leader exists and is not the robot itself, and that leaders form no cycle; raises ConfigError.
        """
    @property
    def check_collisions(self) -> bool:
        """
        count contacts with the FCL world every step
        """
    @check_collisions.setter
    def check_collisions(self, arg0: bool) -> None:
        ...
    @property
    def clearance_range_m(self) -> float:
        """
        clearance is measured up to this distance (m); > 0
        """
    @clearance_range_m.setter
    def clearance_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dt_s(self) -> float:
        """
        control and integration period (s); > 0
        """
    @dt_s.setter
    def dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def formations(self) -> list[FormationConfig]:
        """
        FormationConfig of each formation that reshapes (a list of copies)
        """
    @formations.setter
    def formations(self, arg1: collections.abc.Sequence[FormationConfig]) -> None:
        ...
    @property
    def humans(self) -> list[HumanConfig]:
        """
        A list of copies
        """
    @humans.setter
    def humans(self, arg1: collections.abc.Sequence[HumanConfig]) -> None:
        ...
    @property
    def linger_s(self) -> float:
        """
        the run goes on this long after every path follower arrived (s); >= 0
        """
    @linger_s.setter
    def linger_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_neighbours(self) -> int:
        """
        moving discs given to each planner, nearest first; >= 1
        """
    @max_neighbours.setter
    def max_neighbours(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def moving_threshold_mps(self) -> float:
        """
        a robot faster than this when a contact begins is at fault, slower it is passive (m/s); >= 0
        """
    @moving_threshold_mps.setter
    def moving_threshold_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def record(self) -> bool:
        """
        keep the time series (off for large benchmarks)
        """
    @record.setter
    def record(self, arg0: bool) -> None:
        ...
    @property
    def robots(self) -> list[RobotConfig]:
        """
        A list of copies
        """
    @robots.setter
    def robots(self, arg1: collections.abc.Sequence[RobotConfig]) -> None:
        ...
    @property
    def sensing(self) -> SensingParams:
        """
        SensingParams: what the robots perceive of each other and the humans
        """
    @sensing.setter
    def sensing(self, arg0: SensingParams) -> None:
        ...
    @property
    def stall_distance_m(self) -> float:
        """
        see stall_window_s (m); > 0
        """
    @stall_distance_m.setter
    def stall_distance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stall_window_s(self) -> float:
        """
        a robot not at its goal that moves less than stall_distance_m in this time is stalled (s); > 0
        """
    @stall_window_s.setter
    def stall_window_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def statics(self) -> list[StaticObstacle]:
        """
        A list of copies
        """
    @statics.setter
    def statics(self, arg1: collections.abc.Sequence[StaticObstacle]) -> None:
        ...
    @property
    def symmetry_seed(self) -> int:
        """
        seed of the robots' symmetry breaking (`speed_spread`): robot `name` draws from SplitMix64 of the seed and the FNV-1a hash of its name; >= 0
        """
    @symmetry_seed.setter
    def symmetry_seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        threads for the robots' controllers (0: one per core, at most one per 64 robots); the results do not depend on it; >= 0
        """
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def time_limit_s(self) -> float:
        """
        the run stops here at the latest (s); > 0
        """
    @time_limit_s.setter
    def time_limit_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RobotState:
    """
    The state of one robot during a run.
    """
    pose: Pose2
    status: PlanStatus
    def __getstate__(self) -> dict:
        ...
    def __init__(self, pose: Pose2 = ..., command: Twist = ..., preferred: Twist = ..., target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., steer_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ..., status: PlanStatus = PlanStatus.free, samples_evaluated: typing.SupportsInt | typing.SupportsIndex = 0, formation_error_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, reached: bool = False, time_to_target_s: typing.SupportsFloat | typing.SupportsIndex | None = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def command(self) -> Twist:
        """
        Executed during the last step
        """
    @command.setter
    def command(self, arg0: Twist) -> None:
        ...
    @property
    def formation_error_m(self) -> float:
        """
        Distance to the slot (m) for followers, else NaN
        """
    @formation_error_m.setter
    def formation_error_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def preferred(self) -> Twist:
        """
        Pure Pursuit or slot tracker output of the last step
        """
    @preferred.setter
    def preferred(self, arg0: Twist) -> None:
        ...
    @property
    def reached(self) -> bool:
        """
        Path followers: goal reached (latched)
        """
    @reached.setter
    def reached(self, arg0: bool) -> None:
        ...
    @property
    def samples_evaluated(self) -> int:
        ...
    @samples_evaluated.setter
    def samples_evaluated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def steer_target(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The target, or the detour point round a static obstacle (m)
        """
    @steer_target.setter
    def steer_target(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def target(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Look-ahead point or slot (m)
        """
    @target.setter
    def target(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def time_to_target_s(self) -> float | None:
        """
        First time the goal was reached (s), None before
        """
    @time_to_target_s.setter
    def time_to_target_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
class RobotSeries:
    """
    Time series of one robot, one entry per recorded instant (t = 0 and after each step); each field is a 1-D numpy array (a copy).
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, x: typing.Any = (), y: typing.Any = (), theta: typing.Any = (), v: typing.Any = (), w: typing.Any = (), v_preferred: typing.Any = (), w_preferred: typing.Any = (), target_x: typing.Any = (), target_y: typing.Any = (), formation_error: typing.Any = (), status: typing.Any = (), samples_evaluated: typing.Any = ()) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def formation_error(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Distance to the slot (m), NaN for robots without a slot
        """
    @formation_error.setter
    def formation_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def samples_evaluated(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        int32
        """
    @samples_evaluated.setter
    def samples_evaluated(self, arg1: typing.Any) -> None:
        ...
    @property
    def status(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        PlanStatus as int (int32)
        """
    @status.setter
    def status(self, arg1: typing.Any) -> None:
        ...
    @property
    def target_x(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Look-ahead point or slot x (m); NaN at t = 0
        """
    @target_x.setter
    def target_x(self, arg1: typing.Any) -> None:
        ...
    @property
    def target_y(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Look-ahead point or slot y (m); NaN at t = 0
        """
    @target_y.setter
    def target_y(self, arg1: typing.Any) -> None:
        ...
    @property
    def theta(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        rad
        """
    @theta.setter
    def theta(self, arg1: typing.Any) -> None:
        ...
    @property
    def v(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Executed linear velocity (m/s); 0 at t = 0
        """
    @v.setter
    def v(self, arg1: typing.Any) -> None:
        ...
    @property
    def v_preferred(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Preferred v (m/s)
        """
    @v_preferred.setter
    def v_preferred(self, arg1: typing.Any) -> None:
        ...
    @property
    def w(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Executed angular velocity (rad/s); 0 at t = 0
        """
    @w.setter
    def w(self, arg1: typing.Any) -> None:
        ...
    @property
    def w_preferred(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Preferred w (rad/s)
        """
    @w_preferred.setter
    def w_preferred(self, arg1: typing.Any) -> None:
        ...
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m
        """
    @x.setter
    def x(self, arg1: typing.Any) -> None:
        ...
    @property
    def y(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m
        """
    @y.setter
    def y(self, arg1: typing.Any) -> None:
        ...
class HumanSeries:
    """
    Positions of one human (m), one per recorded instant.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, x: typing.Any = (), y: typing.Any = ()) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m
        """
    @x.setter
    def x(self, arg1: typing.Any) -> None:
        ...
    @property
    def y(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m
        """
    @y.setter
    def y(self, arg1: typing.Any) -> None:
        ...
class FormationSeries:
    """
    Time series of one formation: the shape chosen at the start of each step and the corridor width that decided it (NaN at t = 0).
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, shape: typing.Any = (), corridor_width_m: typing.Any = ()) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def corridor_width_m(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m
        """
    @corridor_width_m.setter
    def corridor_width_m(self, arg1: typing.Any) -> None:
        ...
    @property
    def shape(self) -> numpy.typing.NDArray[numpy.int32]:
        """
        Index into FormationConfig.shapes (int32)
        """
    @shape.setter
    def shape(self, arg1: typing.Any) -> None:
        ...
class ReshapeEvent:
    """
    A formation changed its shape at the start of a step.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def corridor_width_m(self) -> float:
        """
        The corridor that decided it (m)
        """
    @corridor_width_m.setter
    def corridor_width_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def formation(self) -> int:
        """
        Index into WorldConfig.formations
        """
    @formation.setter
    def formation(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def from_positions(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 2) where each follower was (m)
        """
    @from_positions.setter
    def from_positions(self, arg1: typing.Any) -> None:
        ...
    @property
    def from_shape(self) -> int:
        ...
    @from_shape.setter
    def from_shape(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def slots(self) -> list[int]:
        """
        Each follower's slot index in the new shape
        """
    @slots.setter
    def slots(self, arg1: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> None:
        ...
    @property
    def time_s(self) -> float:
        """
        s
        """
    @time_s.setter
    def time_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def to_positions(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (N, 2) the world position of each follower's new slot then (m)
        """
    @to_positions.setter
    def to_positions(self, arg1: typing.Any) -> None:
        ...
    @property
    def to_shape(self) -> int:
        ...
    @to_shape.setter
    def to_shape(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Recording:
    """
    The time series of a run (copies).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, t: typing.Any = (), robots: collections.abc.Sequence[RobotSeries] = [], humans: collections.abc.Sequence[HumanSeries] = []) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def formations(self) -> list[FormationSeries]:
        """
        One FormationSeries per formation, in the order of WorldConfig.formations
        """
    @formations.setter
    def formations(self, arg1: collections.abc.Sequence[FormationSeries]) -> None:
        ...
    @property
    def humans(self) -> list[HumanSeries]:
        """
        One HumanSeries per human
        """
    @humans.setter
    def humans(self, arg1: collections.abc.Sequence[HumanSeries]) -> None:
        ...
    @property
    def robots(self) -> list[RobotSeries]:
        """
        One RobotSeries per robot, in the order of WorldConfig.robots
        """
    @robots.setter
    def robots(self, arg1: collections.abc.Sequence[RobotSeries]) -> None:
        ...
    @property
    def t(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Time of each recorded instant (s)
        """
    @t.setter
    def t(self, arg1: typing.Any) -> None:
        ...
class FormationErrorStats:
    """
    Formation error (distance to the slot, m) over a run.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, mean: typing.SupportsFloat | typing.SupportsIndex = 0.0, rms: typing.SupportsFloat | typing.SupportsIndex = 0.0, max: typing.SupportsFloat | typing.SupportsIndex = 0.0, final: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        {mean, rms, max, final} as plain floats.
        """
    @property
    def final(self) -> float:
        """
        m, at the end of the run
        """
    @final.setter
    def final(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max(self) -> float:
        """
        m
        """
    @max.setter
    def max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean(self) -> float:
        """
        m
        """
    @mean.setter
    def mean(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rms(self) -> float:
        """
        m
        """
    @rms.setter
    def rms(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RobotMetrics:
    """
    What one robot did over a run.
    """
    name: str
    role: RobotRole
    def __getstate__(self) -> dict:
        ...
    def __init__(self, name: str = '', role: RobotRole = RobotRole.independent, mean_v: typing.SupportsFloat | typing.SupportsIndex = 0.0, mean_w: typing.SupportsFloat | typing.SupportsIndex = 0.0, mean_abs_w: typing.SupportsFloat | typing.SupportsIndex = 0.0, distance_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, time_to_target_s: typing.SupportsFloat | typing.SupportsIndex | None = None, formation_error: FormationErrorStats | None = None, collisions: CollisionCounts = ..., steps_in_contact: typing.SupportsInt | typing.SupportsIndex = 0, min_clearance_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, avoiding_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, mean_samples_evaluated: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Plain Python types for JSON: role as 'leader' / 'follower' / 'independent', None for absent values, nested dicts for formation_error and collisions.
        """
    @property
    def accel_limit_violations(self) -> int:
        """
        Steps whose executed change exceeded the drive's acceleration limits (0 when the limits are applied)
        """
    @accel_limit_violations.setter
    def accel_limit_violations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def at_fault(self) -> CollisionCounts:
        """
        Episodes that began while this robot moved (faster than moving_threshold_mps)
        """
    @at_fault.setter
    def at_fault(self, arg0: CollisionCounts) -> None:
        ...
    @property
    def avoiding_s(self) -> float:
        """
        Time the executed command differed from the preferred one (s)
        """
    @avoiding_s.setter
    def avoiding_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def collisions(self) -> CollisionCounts:
        """
        Contact episodes by class
        """
    @collisions.setter
    def collisions(self, arg0: CollisionCounts) -> None:
        ...
    @property
    def distance_m(self) -> float:
        """
        Path length driven (m)
        """
    @distance_m.setter
    def distance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def formation_error(self) -> FormationErrorStats | None:
        """
        Followers: FormationErrorStats (a copy); else None
        """
    @formation_error.setter
    def formation_error(self, arg1: FormationErrorStats | None) -> None:
        ...
    @property
    def max_angular_accel_radps2(self) -> float:
        """
        Largest |dw/dt| executed (rad/s^2), from rest at t = 0
        """
    @max_angular_accel_radps2.setter
    def max_angular_accel_radps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_linear_accel_mps2(self) -> float:
        """
        Largest |dv/dt| executed (m/s^2), from rest at t = 0
        """
    @max_linear_accel_mps2.setter
    def max_linear_accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_abs_w(self) -> float:
        """
        rad/s
        """
    @mean_abs_w.setter
    def mean_abs_w(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_samples_evaluated(self) -> float:
        ...
    @mean_samples_evaluated.setter
    def mean_samples_evaluated(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_v(self) -> float:
        """
        m/s, over every step of the run (standing still counts)
        """
    @mean_v.setter
    def mean_v(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_w(self) -> float:
        """
        rad/s
        """
    @mean_w.setter
    def mean_w(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_clearance_m(self) -> float:
        """
        Least clearance over the run (m), negative = overlap, inf = nothing in range
        """
    @min_clearance_m.setter
    def min_clearance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def passive(self) -> CollisionCounts:
        """
        Episodes that began while it stood still
        """
    @passive.setter
    def passive(self, arg0: CollisionCounts) -> None:
        ...
    @property
    def stalled_s(self) -> float:
        """
        Time spent stalled (s)
        """
    @stalled_s.setter
    def stalled_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stalls(self) -> int:
        """
        Stall episodes
        """
    @stalls.setter
    def stalls(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def steps_in_contact(self) -> int:
        ...
    @steps_in_contact.setter
    def steps_in_contact(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def time_to_target_s(self) -> float | None:
        """
        Path followers that arrived: when (s); else None
        """
    @time_to_target_s.setter
    def time_to_target_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def w_sign_changes_per_min(self) -> float:
        """
        Oscillation: sign changes of w per minute
        """
    @w_sign_changes_per_min.setter
    def w_sign_changes_per_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RunMetrics:
    """
    What a run did, per robot and in total.
    """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, dt_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, duration_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, steps: typing.SupportsInt | typing.SupportsIndex = 0, completed: bool = False, robots: collections.abc.Sequence[RobotMetrics] = [], collisions: CollisionCounts = ..., steps_in_contact: typing.SupportsInt | typing.SupportsIndex = 0, min_clearance_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, mean_samples_evaluated: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Plain Python types for JSON, robots as a list of RobotMetrics.to_dict().
        """
    @property
    def accel_limit_violations(self) -> int:
        """
        Steps over the acceleration limits, summed over robots
        """
    @accel_limit_violations.setter
    def accel_limit_violations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def at_fault(self) -> CollisionCounts:
        """
        At-fault episodes summed over robots (a robot-robot one counts for each mover)
        """
    @at_fault.setter
    def at_fault(self, arg0: CollisionCounts) -> None:
        ...
    @property
    def collisions(self) -> CollisionCounts:
        """
        Episodes over all robots
        """
    @collisions.setter
    def collisions(self, arg0: CollisionCounts) -> None:
        ...
    @property
    def completed(self) -> bool:
        """
        Every path follower reached its goal before the time limit
        """
    @completed.setter
    def completed(self, arg0: bool) -> None:
        ...
    @property
    def dt_s(self) -> float:
        """
        s
        """
    @dt_s.setter
    def dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def duration_s(self) -> float:
        """
        s
        """
    @duration_s.setter
    def duration_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_samples_evaluated(self) -> float:
        """
        Per robot per step
        """
    @mean_samples_evaluated.setter
    def mean_samples_evaluated(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_clearance_m(self) -> float:
        """
        m; inf when nothing was ever in range
        """
    @min_clearance_m.setter
    def min_clearance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def passive(self) -> CollisionCounts:
        """
        Passive episodes summed over robots
        """
    @passive.setter
    def passive(self, arg0: CollisionCounts) -> None:
        ...
    @property
    def reshapes(self) -> int:
        """
        Shape changes of all formations
        """
    @reshapes.setter
    def reshapes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def robots(self) -> list[RobotMetrics]:
        """
        One RobotMetrics per robot (a list of copies)
        """
    @robots.setter
    def robots(self, arg1: collections.abc.Sequence[RobotMetrics]) -> None:
        ...
    @property
    def stalls(self) -> int:
        """
        Stall episodes over all robots
        """
    @stalls.setter
    def stalls(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def steps(self) -> int:
        ...
    @steps.setter
    def steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def steps_in_contact(self) -> int:
        ...
    @steps_in_contact.setter
    def steps_in_contact(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class ExternalCommand:
    """
    What a robot's own controller did in a step (for Simulation.step_external).
    """
    status: PlanStatus
    def __getstate__(self) -> dict:
        ...
    def __init__(self, command: Twist = ..., preferred: Twist = ..., status: PlanStatus = PlanStatus.free, samples_evaluated: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    @property
    def command(self) -> Twist:
        """
        The command sent (limits applied by the simulation)
        """
    @command.setter
    def command(self, arg0: Twist) -> None:
        ...
    @property
    def preferred(self) -> Twist:
        """
        Its preferred command (for avoiding_s)
        """
    @preferred.setter
    def preferred(self, arg0: Twist) -> None:
        ...
    @property
    def samples_evaluated(self) -> int:
        ...
    @samples_evaluated.setter
    def samples_evaluated(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class RunState:
    """
    Members:
    
      running
    
      completed
    
      time_limit
    """
    __members__: typing.ClassVar[dict[str, RunState]]
    completed: typing.ClassVar[RunState]
    running: typing.ClassVar[RunState]
    time_limit: typing.ClassVar[RunState]
    @typing.overload
    def __eq__(self, other: RunState) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: RunState) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Simulation:
    """
    Steps every robot synchronously: preferred commands and plans from the state at time t, then all robots and humans move by dt_s. step() and run() release the GIL; a Simulation must not be used from two threads at once.
    """
    def __init__(self, config: WorldConfig) -> None:
        """
        Copies and validates the configuration (raises ConfigError).
        """
    def __repr__(self) -> str:
        ...
    def metrics(self) -> RunMetrics:
        """
        The metrics so far.
        """
    def perceived(self, robot: typing.SupportsInt | typing.SupportsIndex) -> list[MovingDisc]:
        """
        The MovingDisc copies robot `robot`'s controller was given at the last step, as it perceived them (range, latency, noise); raises IndexError for a robot out of range.
        """
    def robot_index(self, name: str) -> int:
        """
        Index of the robot called `name`, or -1.
        """
    def run(self) -> RunMetrics:
        """
        Steps until the run is finished and returns the metrics.
        """
    def step(self, steps: typing.SupportsInt | typing.SupportsIndex = 1) -> RunState:
        """
        Advances `steps` steps of dt_s (fewer if the run finishes) and returns the state.
        """
    def step_external(self, commands: collections.abc.Sequence[ExternalCommand]) -> RunState:
        """
        One step of dt_s with commands from controllers outside the simulation (ROS nodes), one ExternalCommand per robot in order: the drive's limits, the motion, collisions and metrics are the simulation's; its own controllers are not run. A missing or non-finite command is a stop.
        """
    @property
    def collisions(self) -> CollisionWorld:
        """
        The simulation's collision world (a live view), None when collisions are not checked
        """
    @property
    def config(self) -> WorldConfig:
        """
        A copy of the configuration
        """
    @property
    def formations(self) -> list[ReshapingFormation]:
        """
        The ReshapingFormation of each formation now (copies)
        """
    @property
    def humans(self) -> list[Human]:
        """
        Human of each human now (copies)
        """
    @property
    def recording(self) -> Recording:
        """
        The time series so far (a copy); empty when config.record is False
        """
    @property
    def reshape_events(self) -> list[ReshapeEvent]:
        """
        Every shape change so far, in time order (ReshapeEvent copies)
        """
    @property
    def robots(self) -> list[RobotState]:
        """
        RobotState of each robot now (copies)
        """
    @property
    def roles(self) -> list[RobotRole]:
        """
        RobotRole of each robot
        """
    @property
    def state(self) -> RunState:
        ...
    @property
    def step_count(self) -> int:
        ...
    @property
    def time_s(self) -> float:
        """
        s
        """
def acceleration_stats(v: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], w: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], dt_s: typing.SupportsFloat | typing.SupportsIndex, params: DiffDriveParams, initial: Twist = ...) -> AccelerationStats:
    """
    AccelerationStats of a recorded command series (v[k], w[k] executed during step k, each dt_s long), from `initial` (the command before the first).
    """
def apply_limits(command: Twist, current: Twist, dt_s: typing.SupportsFloat | typing.SupportsIndex, params: DiffDriveParams) -> Twist:
    """
    clamp_to_limits, then the acceleration window around `current`: what the robot can execute over the next dt_s (s).
    """
def arc_displacement(twist: Twist, t_s: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    Displacement (m) in the robot's frame after driving `twist` for t_s (s) from the origin: (v/w sin(w t), v/w (1 - cos(w t))), or (v t, 0) when w = 0.
    """
def assign_slots(from_: typing.Any, to: typing.Any) -> list[int]:
    """
    result[i]: the index into `to` of robot i's slot; the minimum total Euclidean distance assignment, whose straight moves do not cross.
    """
def box_polygon(center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], length_m: typing.SupportsFloat | typing.SupportsIndex, width_m: typing.SupportsFloat | typing.SupportsIndex, yaw_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> numpy.typing.NDArray[numpy.float64]:
    """
    The (4, 2) corners, counter-clockwise, of the rectangle of length_m along yaw_rad and width_m across (m), centred at center.
    """
def clamp_to_limits(command: Twist, params: DiffDriveParams) -> Twist:
    """
    Scales (v, w) by one common factor until v, w and both wheel speeds are within their limits (curvature kept). A reverse command on a robot that cannot reverse turns in place; non-finite input gives a stop.
    """
def column_formation(followers: typing.SupportsInt | typing.SupportsIndex, spacing_m: typing.SupportsFloat | typing.SupportsIndex) -> list[SlotOffset]:
    """
    Column: follower k (k + 1) spacings straight behind the leader.
    """
def controller_config(robot: RobotConfig, world: WorldConfig) -> ControllerConfig:
    """
    The ControllerConfig of `robot` in `world`, as the Simulation builds it (capacities that never truncate what the world holds).
    """
def detour_target(position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], statics: collections.abc.Sequence[StaticObstacle], discs: collections.abc.Sequence[DetourDisc], clearance_m: typing.SupportsFloat | typing.SupportsIndex, params: DetourParams, state: DetourState) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    `target` when the segment from `position` to near it keeps clearance_m (m) from every standing disc ahead and every static obstacle (from one the robot is already closer to: gets no closer to it); else a point on the tangent round the nearest blocking one. Updates `state` in place. Never raises.
    """
def diamond_formation(followers: typing.SupportsInt | typing.SupportsIndex, spacing_m: typing.SupportsFloat | typing.SupportsIndex) -> list[SlotOffset]:
    """
    Diamond: squares of side spacing_m turned 45 deg chained behind the leader (right, left, tail per diamond).
    """
def dynamic_window(current: Twist, dt_s: typing.SupportsFloat | typing.SupportsIndex, params: DiffDriveParams) -> VelocityWindow:
    """
    The window of commands reachable from `current` within dt_s (s) under the acceleration limits, intersected with the speed limits.
    """
def followers_error(errors_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> float:
    """
    A leader's followers_error_m: the largest of its followers' formation errors (m) that are known (not NaN), NaN when none is; what the Simulation gives each leader every step.
    """
def forward_kinematics(wheels: WheelSpeeds, params: DiffDriveParams) -> Twist:
    """
    eq (1): v = R/2 (wR + wL), w = R/L (wR - wL).
    """
def in_truncated_cone(rel_position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], rel_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius_m: typing.SupportsFloat | typing.SupportsIndex, horizon_s: typing.SupportsFloat | typing.SupportsIndex) -> bool:
    """
    eq (12): true when p(t) = rel_position - rel_velocity * t, t in [0, horizon_s], comes within radius_m (m) of the origin. When already overlapping, true when closing in.
    """
def integrate(pose: Pose2, twist: Twist, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> Pose2:
    """
    Exact unicycle integration over dt_s (s) with a constant command: a circular arc of radius v / w (a straight line when w is about zero).
    """
def inverse_kinematics(twist: Twist, params: DiffDriveParams) -> WheelSpeeds:
    """
    eq (2), corrected: wL = (v - w L/2) / R, wR = (v + w L/2) / R.
    """
def leader_speed_scale(error_m: typing.SupportsFloat | typing.SupportsIndex, params: LeaderSlowdownParams) -> float:
    """
    The leader's speed scale for the largest follower error `error_m` (m): 1 when NaN or the gain is 0, always in [min_speed_fraction, 1].
    """
def line_formation(followers: typing.SupportsInt | typing.SupportsIndex, spacing_m: typing.SupportsFloat | typing.SupportsIndex) -> list[SlotOffset]:
    """
    Line abreast: follower k beside the leader, right for even k, left for odd k, (k // 2 + 1) spacings out.
    """
def make_convex_polygon(vertices: typing.Any, field: str = 'polygon') -> numpy.typing.NDArray[numpy.float64]:
    """
    Checks that (N, 2) vertices (at least 3, finite, no repeated point) form a simple, strictly convex polygon in either orientation and returns them counter-clockwise as an (N, 2) array; raises ConfigError naming `field` otherwise.
    """
def measure_corridor(leader: Pose2, behind_m: typing.SupportsFloat | typing.SupportsIndex, ahead_m: typing.SupportsFloat | typing.SupportsIndex, range_m: typing.SupportsFloat | typing.SupportsIndex, statics: collections.abc.Sequence[StaticObstacle]) -> Corridor:
    """
    The corridor round the leader's x axis over [-behind_m, ahead_m] of its frame, each side at most range_m (m); closed (0, 0) when an obstacle crosses the line of travel.
    """
def neighbour_position(id: typing.SupportsInt | typing.SupportsIndex, robot_count: typing.SupportsInt | typing.SupportsIndex, human_count: typing.SupportsInt | typing.SupportsIndex) -> int:
    """
    Where the moving disc `id` (robot j is j, human h is robot_count + h) stands in the Simulation's neighbour index, whose order breaks ties at equal distance: the humans first, the last one first, then the robots by index. Raises IndexError for an id out of range.
    """
def point_obstacle_distance(obstacle: StaticObstacle, p: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    """
    Distance (m) from p to the obstacle (0 inside).
    """
def point_polygon_distance(polygon: typing.Any, p: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    """
    Distance (m) from p to the convex polygon (0 inside).
    """
def point_segment_distance(p: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    """
    Distance (m) from point p to the segment [a, b].
    """
def polygon_contains(polygon: typing.Any, p: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> bool:
    """
    True when p lies inside or on the boundary of the convex polygon ((N, 2) vertices).
    """
def reciprocal_apex(reciprocity: Reciprocity, rel_position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], own_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], other_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius_m: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    The apex (m/s) of a reciprocating disc's cone: other_velocity for vo, the mean of both velocities for rvo, the hybrid apex of Snape et al. (2011) for hrvo.
    """
def robot_roles(world: WorldConfig) -> list[RobotRole]:
    """
    The RobotRole of each robot of `world`, in order, as Simulation.roles gives them: a robot with a leader is a follower, a path follower that another robot names as its leader is a leader, any other is independent.
    """
def robot_symmetry_seed(seed: typing.SupportsInt | typing.SupportsIndex, name: str) -> int:
    """
    The seed of a robot's symmetry breaking: SplitMix64 of `seed` and the FNV-1a hash of its name.
    """
def segment_polygon_distance(polygon: typing.Any, a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    """
    Distance (m) from the segment [a, b] to the convex polygon (0 when it touches or enters it).
    """
def segment_segment_distance(a0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], a1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], b0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], b1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    """
    Distance (m) between segments [a0, a1] and [b0, b1] (0 when they cross).
    """
def shape_slots(shape: FormationShape, followers: typing.SupportsInt | typing.SupportsIndex, prefix: str = 'shape') -> list[SlotOffset]:
    """
    The slots of `shape` for `followers` followers; raises ConfigError naming `prefix`.
    """
def shape_width_m(slots: collections.abc.Sequence[SlotOffset]) -> float:
    """
    Lateral extent (m) of the slots with the leader at left 0.
    """
def slot_position(leader: Pose2, offset: SlotOffset) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    The slot's world position (m): leader position + R(theta_L) * offset.
    """
def steer_towards(pose: Pose2, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], time_constant_s: typing.SupportsFloat | typing.SupportsIndex, drive: DiffDriveParams, speed_distance_m: typing.SupportsFloat | typing.SupportsIndex = -1.0) -> Twist:
    """
    The Pure Pursuit law towards a point: v = min(d / t, v_max), w = 2 v sin(alpha) / d, clamped; a target behind (|alpha| > pi/2) gives a turn on the spot towards it. When speed_distance_m >= 0 (m) it replaces d in v = min(d / t, v_max).
    """
def stream_seed(seed: typing.SupportsInt | typing.SupportsIndex, stream: typing.SupportsInt | typing.SupportsIndex) -> int:
    """
    SplitMix64 of seed + (stream + 1) * golden gamma: the seed of stream `stream` of `seed` (robot i's sensing noise is stream i).
    """
def track_slot(follower: Pose2, slot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], params: SlotTrackerParams, drive: DiffDriveParams) -> SlotCommand:
    """
    eq (7)-(11): the preferred command of a follower at pose `follower` towards the slot position `slot` (m); a stop within arrival_tolerance_m.
    """
def truncated_cone(rel_position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], obstacle_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius_m: typing.SupportsFloat | typing.SupportsIndex, horizon_s: typing.SupportsFloat | typing.SupportsIndex) -> VoCone:
    """
    The truncated VO of a disc at rel_position (m) moving at obstacle_velocity (m/s), combined radius radius_m (m), horizon horizon_s (s), for drawing.
    """
def v_formation(followers: typing.SupportsInt | typing.SupportsIndex, distance_m: typing.SupportsFloat | typing.SupportsIndex, angle_rad: typing.SupportsFloat | typing.SupportsIndex) -> list[SlotOffset]:
    """
    A V of `followers` slots: pairs alternate right, left, the k-th pair at k times distance_m.
    """
def v_slot(distance_m: typing.SupportsFloat | typing.SupportsIndex, angle_rad: typing.SupportsFloat | typing.SupportsIndex, side: FormationSide) -> SlotOffset:
    """
    eq (5), (6): the slot at distance_m (m) behind the leader, angle_rad (rad) off its heading, on `side`, as an offset in the leader's frame.
    """
def velocity_vector(pose: Pose2, twist: Twist) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    The velocity vector (m/s) of a unicycle at `pose` driving with `twist`.
    """
def wedge_formation(followers: typing.SupportsInt | typing.SupportsIndex, spacing_m: typing.SupportsFloat | typing.SupportsIndex) -> list[SlotOffset]:
    """
    Wedge: a triangular lattice of side spacing_m behind the leader, rows front to back, each row from the outside in.
    """
def wrap_angle(angle_rad: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Wraps an angle to (-pi, pi].
    """
__version__: str = '0.1.0'
radius_file_limit_m: float = 100.0
