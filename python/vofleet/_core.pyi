"""vofleet core: leader-follower formation control of differential-drive robots with a
sampling Velocity Obstacle planner in (v, w). SI units throughout (m, s, rad).

Points and vectors are accepted as any array-like of 2 floats (tuple, list, numpy array)
and returned as float64 numpy arrays of shape (2,). Lists of points are (N, 2) arrays.
Struct fields that are plain structs (e.g. ``RobotConfig.drive``) are live references into
their parent; list and array fields (``WorldConfig.robots``, ``RobotConfig.path``) are
copies: assign the whole value to change one.
"""

from collections.abc import Sequence
from typing import Any, ClassVar, SupportsFloat, SupportsIndex, SupportsInt

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str

_Float = SupportsFloat | SupportsIndex
_Int = SupportsInt | SupportsIndex
_FloatArray = NDArray[np.float64]
_IntArray = NDArray[np.int32]

class ConfigError(ValueError):
    """A configuration value is out of range; the message names the field and the value."""

    field: str

class _Enum:
    __members__: ClassVar[dict[str, Any]]
    def __init__(self, value: _Int) -> None: ...
    def __eq__(self, other: object) -> bool: ...
    def __ne__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    def __getstate__(self, /) -> int: ...
    def __setstate__(self, state: _Int, /) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

# ---- kinematics (types.hpp, diff_drive.hpp) ----------------------------------------------

class Pose2:
    """Pose in the world frame: x, y (m), theta (rad, counter-clockwise from +x)."""

    x: float
    y: float
    theta: float
    def __init__(self, x: _Float = 0.0, y: _Float = 0.0, theta: _Float = 0.0) -> None: ...
    def position(self) -> _FloatArray:
        """(x, y) in m."""
    def heading(self) -> _FloatArray:
        """Unit vector (cos theta, sin theta)."""
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class Twist:
    """A unicycle command: v (m/s, forwards) and w (rad/s, counter-clockwise)."""

    v: float
    w: float
    def __init__(self, v: _Float = 0.0, w: _Float = 0.0) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class WheelSpeeds:
    """Angular speeds of the two wheels (rad/s), positive driving forwards."""

    left: float
    right: float
    def __init__(self, left: _Float = 0.0, right: _Float = 0.0) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class DiffDriveParams:
    """Geometry and limits of a differential-drive robot (defaults: the paper's Table I)."""

    wheel_radius_m: float
    """R in eq (1), (2) (m); > 0."""
    track_width_m: float
    """L in eq (1), (2) (m); > 0."""
    v_max_mps: float
    """Largest forward speed (m/s); > 0."""
    v_min_mps: float
    """Most negative speed (m/s); <= 0, 0 = never reverse."""
    w_max_radps: float
    """Largest |w| (rad/s); > 0."""
    wheel_speed_max_radps: float
    """Largest |wheel speed| (rad/s); inf = no limit."""
    accel_max_mps2: float
    """Largest |dv/dt| (m/s^2); inf = none."""
    angular_accel_max_radps2: float
    """Largest |dw/dt| (rad/s^2); inf = none."""
    def __init__(
        self,
        wheel_radius_m: _Float = 0.1,
        track_width_m: _Float = 0.5,
        v_max_mps: _Float = 0.5,
        v_min_mps: _Float = 0.0,
        w_max_radps: _Float = 1.0,
        wheel_speed_max_radps: _Float = ...,
        accel_max_mps2: _Float = ...,
        angular_accel_max_radps2: _Float = ...,
    ) -> None:
        """The three last default to inf (no limit)."""
    def validate(self, prefix: str = "drive") -> None:
        """Raises ConfigError naming ``prefix.field`` when a value is out of range."""
    def has_acceleration_limits(self) -> bool: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class VelocityWindow:
    """Commands reachable within one step: v in [v_lo, v_hi] (m/s), w in [w_lo, w_hi] (rad/s)."""

    v_lo: float
    v_hi: float
    w_lo: float
    w_hi: float
    def __init__(
        self, v_lo: _Float = 0.0, v_hi: _Float = 0.0, w_lo: _Float = 0.0, w_hi: _Float = 0.0
    ) -> None: ...
    def contains(self, twist: Twist, eps: _Float = 1e-09) -> bool: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class AccelerationStats:
    """Executed accelerations against the drive's limits (tolerance 1e-9)."""

    max_linear_mps2: float
    """Largest |dv/dt| (m/s^2)."""
    max_angular_radps2: float
    """Largest |dw/dt| (rad/s^2)."""
    steps_over_limit: int
    steps: int
    def __init__(self) -> None: ...
    def add(self, previous: Twist, next: Twist, dt_s: _Float, params: DiffDriveParams) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

def acceleration_stats(
    v: Sequence[_Float], w: Sequence[_Float], dt_s: _Float, params: DiffDriveParams,
    initial: Twist = ...,
) -> AccelerationStats:
    """AccelerationStats of a recorded command series, from ``initial`` (default: at rest)."""

def wrap_angle(angle_rad: _Float) -> float:
    """Wraps an angle to (-pi, pi]."""

def velocity_vector(pose: Pose2, twist: Twist) -> _FloatArray:
    """The velocity vector (m/s) of a unicycle at ``pose`` driving with ``twist``."""

def forward_kinematics(wheels: WheelSpeeds, params: DiffDriveParams) -> Twist:
    """eq (1): v = R/2 (wR + wL), w = R/L (wR - wL)."""

def inverse_kinematics(twist: Twist, params: DiffDriveParams) -> WheelSpeeds:
    """eq (2), corrected: wL = (v - w L/2) / R, wR = (v + w L/2) / R."""

def clamp_to_limits(command: Twist, params: DiffDriveParams) -> Twist:
    """Scales (v, w) by one factor into the speed and wheel limits (curvature kept)."""

def dynamic_window(current: Twist, dt_s: _Float, params: DiffDriveParams) -> VelocityWindow:
    """Commands reachable from ``current`` within dt_s (s) under the acceleration limits."""

def apply_limits(
    command: Twist, current: Twist, dt_s: _Float, params: DiffDriveParams
) -> Twist:
    """clamp_to_limits, then the acceleration window around ``current``."""

def integrate(pose: Pose2, twist: Twist, dt_s: _Float) -> Pose2:
    """Exact unicycle integration over dt_s (s): a circular arc of radius v / w."""

def arc_displacement(twist: Twist, t_s: _Float) -> _FloatArray:
    """Displacement (m) in the robot's frame after driving ``twist`` for t_s (s)."""

# ---- geometry (geometry.hpp) ---------------------------------------------------------------

class Circle:
    """A disc: center (m), radius_m (m, > 0)."""

    radius_m: float
    def __init__(self, center: ArrayLike = ..., radius_m: _Float = 0.5) -> None: ...
    @property
    def center(self) -> _FloatArray: ...
    @center.setter
    def center(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class StaticObstacleKind(_Enum):
    circle: ClassVar[StaticObstacleKind]
    box: ClassVar[StaticObstacleKind]
    polygon: ClassVar[StaticObstacleKind]

class StaticObstacle:
    """A static obstacle: a circle, an oriented box or a convex polygon."""

    name: str
    circle_radius_m: float
    """Radius of a circle (m); > 0."""
    box_length_m: float
    """Size of a box along box_yaw_rad (m); > 0."""
    box_width_m: float
    """Size of a box across (m); > 0."""
    box_yaw_rad: float
    """Heading of a box's length (rad)."""
    def __init__(
        self,
        kind: StaticObstacleKind = ...,
        name: str = "",
        circle_center: ArrayLike = ...,
        circle_radius_m: _Float = 0.5,
        box_center: ArrayLike = ...,
        box_length_m: _Float = 0.0,
        box_width_m: _Float = 0.0,
        box_yaw_rad: _Float = 0.0,
        vertices: ArrayLike = (),
    ) -> None:
        """All fields as keywords (kind defaults to circle); prefer the factories."""
    @staticmethod
    def circle(center: ArrayLike, radius_m: _Float, name: str = "") -> StaticObstacle:
        """A circle of radius_m (m) at center (m)."""
    @staticmethod
    def box(
        center: ArrayLike,
        length_m: _Float,
        width_m: _Float,
        yaw_rad: _Float = 0.0,
        name: str = "",
    ) -> StaticObstacle:
        """A rectangle of length_m along yaw_rad and width_m across (m)."""
    @staticmethod
    def polygon(vertices: ArrayLike, name: str = "") -> StaticObstacle:
        """A convex polygon from (N, 2) vertices (m); raises ConfigError if not convex."""
    @staticmethod
    def make_circle(center: ArrayLike, radius_m: _Float, name: str = "") -> StaticObstacle: ...
    @staticmethod
    def make_box(
        center: ArrayLike,
        length_m: _Float,
        width_m: _Float,
        yaw_rad: _Float = 0.0,
        name: str = "",
    ) -> StaticObstacle: ...
    @staticmethod
    def make_polygon(vertices: ArrayLike, name: str = "") -> StaticObstacle: ...
    @property
    def kind(self) -> StaticObstacleKind: ...
    @kind.setter
    def kind(self, value: StaticObstacleKind) -> None: ...
    @property
    def circle_center(self) -> _FloatArray:
        """Centre of a circle (m)."""
    @circle_center.setter
    def circle_center(self, value: ArrayLike) -> None: ...
    @property
    def box_center(self) -> _FloatArray:
        """Centre of a box (m)."""
    @box_center.setter
    def box_center(self, value: ArrayLike) -> None: ...
    @property
    def vertices(self) -> _FloatArray:
        """(N, 2) vertices (m): the polygon, or a box's corners (read-only copy)."""
    @vertices.setter
    def vertices(self, value: ArrayLike) -> None: ...
    def validate(self, prefix: str = "obstacle") -> None:
        """Raises ConfigError naming ``prefix.field`` when a value is out of range."""
    def __getstate__(self, /) -> tuple[Any, ...]: ...
    def __setstate__(self, state: tuple[Any, ...], /) -> None: ...

def make_convex_polygon(vertices: ArrayLike, field: str = "polygon") -> _FloatArray:
    """Checks a simple strictly convex polygon; returns its (N, 2) vertices counter-clockwise."""

def box_polygon(
    center: ArrayLike, length_m: _Float, width_m: _Float, yaw_rad: _Float = 0.0
) -> _FloatArray:
    """The (4, 2) corners, counter-clockwise, of a rectangle (m)."""

def point_segment_distance(p: ArrayLike, a: ArrayLike, b: ArrayLike) -> float:
    """Distance (m) from point p to the segment [a, b]."""

def segment_segment_distance(
    a0: ArrayLike, a1: ArrayLike, b0: ArrayLike, b1: ArrayLike
) -> float:
    """Distance (m) between segments [a0, a1] and [b0, b1] (0 when they cross)."""

def polygon_contains(polygon: ArrayLike, p: ArrayLike) -> bool:
    """True when p is inside or on the convex polygon ((N, 2) vertices, checked)."""

def point_polygon_distance(polygon: ArrayLike, p: ArrayLike) -> float:
    """Distance (m) from p to the convex polygon (0 inside)."""

def segment_polygon_distance(polygon: ArrayLike, a: ArrayLike, b: ArrayLike) -> float:
    """Distance (m) from the segment [a, b] to the convex polygon (0 when touching)."""

def point_obstacle_distance(obstacle: StaticObstacle, p: ArrayLike) -> float:
    """Distance (m) from p to the obstacle (0 inside)."""

# ---- control (pure_pursuit.hpp, formation.hpp, detour.hpp) --------------------------------

class PurePursuitParams:
    """Pure Pursuit (eq 3, 4)."""

    lookahead_m: float
    """Ld in eq (4) (m); > 0."""
    time_constant_s: float
    """t in eq (4): v = min(d / t, v_max) (s); > 0."""
    goal_tolerance_m: float
    """The goal counts as reached within this distance (m); > 0."""
    def __init__(
        self,
        lookahead_m: _Float = 1.0,
        time_constant_s: _Float = 1.0,
        goal_tolerance_m: _Float = 0.1,
    ) -> None: ...
    def validate(self, prefix: str = "pursuit") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class PursuitCommand:
    """The output of one Pure Pursuit update."""

    command: Twist
    distance_to_goal_m: float
    reached: bool
    def __init__(
        self,
        command: Twist = ...,
        target: ArrayLike = ...,
        distance_to_goal_m: _Float = 0.0,
        reached: bool = False,
    ) -> None: ...
    @property
    def target(self) -> _FloatArray:
        """The look-ahead point (m)."""
    @target.setter
    def target(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class PurePursuit:
    """Follows a polyline of waypoints (m)."""

    def __init__(self, path: ArrayLike, params: PurePursuitParams = ...) -> None: ...
    def update(self, pose: Pose2, drive: DiffDriveParams) -> PursuitCommand:
        """eq (3), (4): the preferred command towards the look-ahead point."""
    @property
    def path(self) -> _FloatArray:
        """(N, 2) waypoints (m), a read-only copy."""
    @property
    def params(self) -> PurePursuitParams: ...
    @property
    def reached(self) -> bool: ...
    @property
    def segment(self) -> int: ...
    def reset(self) -> None: ...

def steer_towards(
    pose: Pose2,
    target: ArrayLike,
    time_constant_s: _Float,
    drive: DiffDriveParams,
    speed_distance_m: _Float = -1.0,
) -> Twist:
    """The Pure Pursuit law towards a point; speed_distance_m >= 0 (m) replaces d in v."""

class SlotOffset:
    """A slot's offset in the leader's frame (m): forward_m ahead, left_m to its left."""

    forward_m: float
    left_m: float
    def __init__(self, forward_m: _Float = 0.0, left_m: _Float = 0.0) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class FormationSide(_Enum):
    left: ClassVar[FormationSide]
    right: ClassVar[FormationSide]

def v_slot(distance_m: _Float, angle_rad: _Float, side: FormationSide) -> SlotOffset:
    """eq (5), (6): the slot distance_m (m) behind the leader, angle_rad (rad) off its heading."""

def v_formation(followers: _Int, distance_m: _Float, angle_rad: _Float) -> list[SlotOffset]:
    """A V of slots: pairs alternate right, left; the k-th pair at k * distance_m."""

def slot_position(leader: Pose2, offset: SlotOffset) -> _FloatArray:
    """The slot's world position (m)."""

class SlotTrackerParams:
    """The follower's slot tracker."""

    time_constant_s: float
    """t in v = min(l / t, v_max) (s); > 0."""
    arrival_tolerance_m: float
    """Within this distance of the slot the follower stops (m); >= 0."""
    def __init__(
        self, time_constant_s: _Float = 1.0, arrival_tolerance_m: _Float = 0.05
    ) -> None: ...
    def validate(self, prefix: str = "tracker") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class SlotCommand:
    """The output of one slot-tracker update."""

    command: Twist
    distance_m: float
    """eq (9): distance to the slot = formation error (m)."""
    heading_error_rad: float
    """eq (11), corrected (rad)."""
    def __init__(
        self,
        command: Twist = ...,
        distance_m: _Float = 0.0,
        heading_error_rad: _Float = 0.0,
    ) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

def track_slot(
    follower: Pose2, slot: ArrayLike, params: SlotTrackerParams, drive: DiffDriveParams
) -> SlotCommand:
    """eq (7)-(11): a follower's preferred command towards the slot position (m)."""

class LeaderSlowdownParams:
    """A leader slows down while its followers lag: its preferred (v, w) is scaled by
    s = max(min_speed_fraction, 1 / (1 + gain_per_m * max(0, e - dead_band_m)))."""

    gain_per_m: float
    """k (1/m); >= 0; 0 = off."""
    dead_band_m: float
    """e0 (m): errors up to this cost no speed; >= 0."""
    min_speed_fraction: float
    """The floor of the scale; in (0, 1]."""
    def __init__(
        self, gain_per_m: _Float = 0.0, dead_band_m: _Float = 0.5, min_speed_fraction: _Float = 0.2
    ) -> None: ...
    def validate(self, prefix: str = "leader_slowdown") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

def leader_speed_scale(error_m: _Float, params: LeaderSlowdownParams) -> float:
    """The leader's speed scale for the largest follower error (m): 1 when NaN or off."""

def followers_error(errors_m: Sequence[_Float]) -> float:
    """A leader's followers_error_m: its followers' largest known (not NaN) error (m), else NaN."""

class DetourParams:
    """Steering round a static obstacle that blocks the line to the target."""

    enabled: bool
    extra_clearance_m: float
    """Extra clearance (m) beyond radius + safety margin; >= 0."""
    min_distance_m: float
    """The detour point is never closer than this (m); > 0."""
    standing_speed_mps: float
    """Robots and humans slower than this (m/s) are gone round; >= 0."""
    keep_right_round_groups: bool
    """A group of two or more standing discs (a jam) is gone round keeping right."""
    def __init__(
        self,
        enabled: bool = True,
        extra_clearance_m: _Float = 0.2,
        min_distance_m: _Float = 0.5,
        standing_speed_mps: _Float = 0.05,
        keep_right_round_groups: bool = True,
    ) -> None: ...
    def validate(self, prefix: str = "detour") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class DetourState:
    """Which side a robot passes the obstacle it goes round (kept between calls)."""

    obstacle: int
    """The static's index or the disc's id, -1 when not detouring."""
    disc: bool
    """``obstacle`` names a disc."""
    side: int
    """+1 goes left of the obstacle, -1 right."""
    def __init__(self, obstacle: _Int = -1, disc: bool = False, side: _Int = 0) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class DetourDisc:
    """A standing robot or human to go round."""

    center: _FloatArray
    radius_m: float
    id: int
    def __init__(self, center: ArrayLike = ..., radius_m: _Float = 0.3, id: _Int = 0) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

def detour_target(
    position: ArrayLike,
    target: ArrayLike,
    statics: Sequence[StaticObstacle],
    discs: Sequence[DetourDisc],
    clearance_m: _Float,
    params: DetourParams,
    state: DetourState,
) -> _FloatArray:
    """``target``, or a tangent point round the blocking obstacle; updates ``state``."""

# ---- planner (vo_planner.hpp) --------------------------------------------------------------

class Reciprocity(_Enum):
    """How the planner treats other robots (discs flagged reciprocating); humans stay VO."""

    vo: ClassVar[Reciprocity]
    rvo: ClassVar[Reciprocity]
    hrvo: ClassVar[Reciprocity]

class VoParams:
    """Every knob of the VO planner."""

    horizon_s: float
    """tau: cones of moving discs are truncated here (s); > 0."""
    static_horizon_s: float
    """Truncation time for static obstacles (s); > 0."""
    safety_margin_m: float
    """Added to the sum of radii (m); >= 0."""
    linear_samples: int
    """>= 2."""
    angular_samples: int
    """>= 2."""
    weight_command: float
    """>= 0."""
    weight_heading: float
    """>= 0."""
    arc_segments: int
    """Chords per sample's arc; >= 1, <= 16."""
    arc_inflation: bool
    neighbour_range_m: float
    """Obstacles farther than this are ignored (m); > 0."""
    weight_keep_right: float
    """Penalty weight of max(0, sin e) for driving left of the target; >= 0."""
    weight_slowdown: float
    """Penalty weight of the speed lost against the preferred command; >= 0."""
    passive_safety: bool
    """Stop when the fallback's sample touches sooner than stopping takes (status braking)."""
    neighbours_may_stop: bool
    """Keep out of contact for one control period with every moving disc as if it stopped now."""
    reciprocity: Reciprocity
    """How other robots (discs flagged reciprocating) are avoided: vo, rvo or hrvo."""
    weight_slot: float
    """Penalty weight of |x(slot_lookahead_s) - slot| / (v_max * slot_lookahead_s); >= 0, 0 = off."""
    slot_lookahead_s: float
    """Look-ahead time of the slot term (s); > 0, <= horizon_s."""
    position_sigma_m: float
    """Told sigma of each coordinate of a moving disc's perceived position (m); >= 0."""
    velocity_sigma_mps: float
    """Told sigma of each coordinate of its perceived velocity (m/s); >= 0."""
    uncertainty_k: float
    """Moving discs' margins grow by k (position_sigma_m + velocity_sigma_mps horizon_s / 2); >= 0."""
    def __init__(
        self,
        horizon_s: _Float = 3.0,
        static_horizon_s: _Float = 2.0,
        safety_margin_m: _Float = 0.1,
        linear_samples: _Int = 11,
        angular_samples: _Int = 21,
        weight_command: _Float = 1.0,
        weight_heading: _Float = 0.5,
        arc_segments: _Int = 3,
        arc_inflation: bool = True,
        neighbour_range_m: _Float = 10.0,
        weight_keep_right: _Float = 0.3,
        weight_slowdown: _Float = 1.0,
        passive_safety: bool = True,
        reciprocity: Reciprocity = ...,
        weight_slot: _Float = 0.0,
        slot_lookahead_s: _Float = 1.0,
        position_sigma_m: _Float = 0.0,
        velocity_sigma_mps: _Float = 0.0,
        uncertainty_k: _Float = 2.0,
        neighbours_may_stop: bool = True,
    ) -> None: ...
    def validate(self, prefix: str = "vo") -> None: ...
    def grid_samples(self) -> int: ...
    def uncertainty_inflation_m(self) -> float:
        """k * (position_sigma_m + velocity_sigma_mps * horizon_s / 2) (m)."""
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class MovingDisc:
    """A disc moving at constant velocity: position (m), velocity (m/s), radius_m (m)."""

    radius_m: float
    id: int
    """The caller's identity for it, stable across calls (-1: unknown)."""
    reciprocating: bool
    """Another robot running this planner (takes its share under rvo, hrvo); false for humans."""
    def __init__(
        self,
        position: ArrayLike = ...,
        velocity: ArrayLike = ...,
        radius_m: _Float = 0.3,
        id: _Int = -1,
        reciprocating: bool = False,
    ) -> None: ...
    @property
    def position(self) -> _FloatArray: ...
    @position.setter
    def position(self, value: ArrayLike) -> None: ...
    @property
    def velocity(self) -> _FloatArray: ...
    @velocity.setter
    def velocity(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class PlannerRobot:
    """What the planner knows of the robot it plans for."""

    pose: Pose2
    current: Twist
    """The command being executed (for the dynamic window)."""
    radius_m: float
    def __init__(
        self, pose: Pose2 = ..., current: Twist = ..., radius_m: _Float = 0.3
    ) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class PlanStatus(_Enum):
    free: ClassVar[PlanStatus]
    avoiding: ClassVar[PlanStatus]
    no_admissible: ClassVar[PlanStatus]
    invalid_input: ClassVar[PlanStatus]
    braking: ClassVar[PlanStatus]

class PlanResult:
    """The output of VoPlanner.plan."""

    command: Twist
    status: PlanStatus
    samples_evaluated: int
    obstacles_considered: int
    time_to_collision_s: float
    def __init__(
        self,
        command: Twist = ...,
        status: PlanStatus = ...,
        samples_evaluated: _Int = 0,
        obstacles_considered: _Int = 0,
        time_to_collision_s: _Float = 0.0,
    ) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

def in_truncated_cone(
    rel_position: ArrayLike, rel_velocity: ArrayLike, radius_m: _Float, horizon_s: _Float
) -> bool:
    """eq (12): the relative motion comes within radius_m (m) within horizon_s (s)."""

def reciprocal_apex(
    reciprocity: Reciprocity,
    rel_position: ArrayLike,
    own_velocity: ArrayLike,
    other_velocity: ArrayLike,
    radius_m: _Float,
) -> NDArray[np.float64]:
    """The apex (m/s) of a reciprocating disc's cone: v_B (vo), (v_A + v_B) / 2 (rvo), hybrid (hrvo)."""

class VoCone:
    """A truncated velocity obstacle in velocity space (m/s), for drawing."""

    apex: NDArray[np.float64]
    left: NDArray[np.float64]
    right: NDArray[np.float64]
    cap_center: NDArray[np.float64]
    cap_radius: float
    overlapping: bool
    def __init__(self) -> None: ...

def truncated_cone(
    rel_position: ArrayLike, obstacle_velocity: ArrayLike, radius_m: _Float, horizon_s: _Float
) -> VoCone:
    """The truncated VO of a disc (apex at its velocity, cap of radius r / tau at v_B + p / tau)."""

class VoPlanner:
    """Sampling Velocity Obstacle planner in (v, w)."""

    def __init__(self, params: VoParams = ..., drive: DiffDriveParams = ...) -> None: ...
    def plan(
        self,
        robot: PlannerRobot,
        preferred: Twist,
        target: ArrayLike,
        moving: Sequence[MovingDisc] = [],
        statics: Sequence[StaticObstacle] = [],
        dt_s: _Float = 0.1,
        slot_ahead: ArrayLike | None = None,
    ) -> PlanResult:
        """The safe command; ``target`` (m) is where the preferred command heads; ``slot_ahead``
        (m) where the robot's slot will be slot_lookahead_s from now (the slot term; None: off)."""
    @property
    def params(self) -> VoParams: ...
    @property
    def drive(self) -> DiffDriveParams: ...

# ---- formation shapes and reshaping (formation_shapes.hpp, reshaping.hpp) ------------------

class ShapeKind(_Enum):
    v: ClassVar[ShapeKind]
    line: ClassVar[ShapeKind]
    column: ClassVar[ShapeKind]
    wedge: ClassVar[ShapeKind]
    diamond: ClassVar[ShapeKind]
    offsets: ClassVar[ShapeKind]

class FormationShape:
    """One shape of a formation (leader's frame, m)."""

    kind: ShapeKind
    spacing_m: float
    """Distance between neighbouring robots (m); the V: d of eq (5), (6); > 0."""
    angle_rad: float
    """The V only: phi of eq (5), (6) (rad)."""
    offsets: list[SlotOffset]
    def __init__(
        self,
        kind: ShapeKind = ...,
        spacing_m: _Float = 1.5,
        angle_rad: _Float = 0.5235987755982988,
        offsets: Sequence[SlotOffset] = [],
    ) -> None: ...
    def validate(self, prefix: str = "shape") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

def line_formation(followers: _Int, spacing_m: _Float) -> list[SlotOffset]:
    """Line abreast: right for even k, left for odd k, (k // 2 + 1) spacings out."""

def column_formation(followers: _Int, spacing_m: _Float) -> list[SlotOffset]:
    """Column: follower k (k + 1) spacings straight behind the leader."""

def wedge_formation(followers: _Int, spacing_m: _Float) -> list[SlotOffset]:
    """Wedge: a triangular lattice behind the leader, rows front to back, outside in."""

def diamond_formation(followers: _Int, spacing_m: _Float) -> list[SlotOffset]:
    """Diamond: squares turned 45 deg chained behind the leader (right, left, tail)."""

def shape_slots(shape: FormationShape, followers: _Int, prefix: str = "shape") -> list[SlotOffset]:
    """The slots of ``shape``; raises ConfigError naming ``prefix``."""

def shape_width_m(slots: Sequence[SlotOffset]) -> float:
    """Lateral extent (m) of the slots with the leader at left 0."""

class Corridor:
    """The free corridor round the leader's line of travel (m)."""

    left_m: float
    right_m: float
    def __init__(self, left_m: _Float = 0.0, right_m: _Float = 0.0) -> None: ...
    @property
    def width_m(self) -> float: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

def measure_corridor(
    leader: Pose2, behind_m: _Float, ahead_m: _Float, range_m: _Float, statics: Sequence[StaticObstacle]
) -> Corridor:
    """The corridor round the leader's x axis over [-behind_m, ahead_m] of its frame."""

def assign_slots(from_: ArrayLike, to: ArrayLike) -> list[int]:
    """Index into ``to`` of each robot's slot: minimum total distance, no crossing moves."""

class ReshapeParams:
    """When and how a formation reshapes."""

    lookahead_m: float
    """m; > 0."""
    margin_m: float
    """m; >= 0."""
    hysteresis_m: float
    """m; >= 0."""
    hold_s: float
    """s; >= 0."""
    range_m: float
    """m; > 0."""
    def __init__(
        self,
        lookahead_m: _Float = 4.0,
        margin_m: _Float = 0.3,
        hysteresis_m: _Float = 0.4,
        hold_s: _Float = 2.0,
        range_m: _Float = 5.0,
    ) -> None: ...
    def validate(self, prefix: str = "reshape") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class ReshapingFormation:
    """The shapes of one formation and the choice between them."""

    def __init__(
        self,
        shapes: Sequence[FormationShape],
        followers: _Int,
        footprint_radius_m: _Float,
        params: ReshapeParams = ...,
    ) -> None: ...
    def update(
        self, leader: Pose2, follower_positions: ArrayLike, statics: Sequence[StaticObstacle], time_s: _Float
    ) -> bool:
        """One cycle; True when the shape changed."""
    @property
    def followers(self) -> int: ...
    @property
    def shape_count(self) -> int: ...
    @property
    def shape(self) -> int: ...
    def shape_slots(self, shape: _Int) -> list[SlotOffset]: ...
    def required_width_m(self, shape: _Int) -> float: ...
    def slot(self, follower: _Int) -> SlotOffset: ...
    def assigned_slot(self, follower: _Int) -> int: ...
    @property
    def corridor(self) -> Corridor: ...
    @property
    def behind_m(self) -> float: ...
    def reset(self) -> None: ...

# ---- per-robot controller (controller.hpp) -------------------------------------------------

class ControllerConfig:
    """Everything one robot's controller needs, with its capacities."""

    radius_m: float
    drive: DiffDriveParams
    pursuit: PurePursuitParams
    tracker: SlotTrackerParams
    vo: VoParams
    detour: DetourParams
    avoidance: bool
    max_neighbours: int
    max_statics: int
    max_polygon_vertices: int
    leader_slowdown: LeaderSlowdownParams
    speed_spread: float
    """Symmetry breaking: the preferred command is scaled by 1 - speed_spread * u; in [0, 0.5]."""
    symmetry_seed: int
    """Seed of that draw (u in [0, 1)): give every robot its own."""
    def __init__(
        self,
        radius_m: _Float = 0.3,
        drive: DiffDriveParams = ...,
        pursuit: PurePursuitParams = ...,
        tracker: SlotTrackerParams = ...,
        vo: VoParams = ...,
        detour: DetourParams = ...,
        avoidance: bool = True,
        max_neighbours: _Int = 10,
        max_statics: _Int = 16,
        max_polygon_vertices: _Int = 16,
        leader_slowdown: LeaderSlowdownParams = ...,
        speed_spread: _Float = 0.0,
        symmetry_seed: _Int = 0,
    ) -> None: ...
    def symmetry_scale(self) -> float:
        """1 - speed_spread * u: the factor of the preferred command."""
    def validate(self, prefix: str = "controller") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class ControlFlag(_Enum):
    neighbours_truncated: ClassVar[ControlFlag]
    statics_truncated: ClassVar[ControlFlag]
    polygon_simplified: ClassVar[ControlFlag]
    invalid_input: ClassVar[ControlFlag]
    no_leader: ClassVar[ControlFlag]
    reached: ClassVar[ControlFlag]

class ControlOutput:
    """The result of one control cycle."""

    command: Twist
    preferred: Twist
    target: _FloatArray
    steer_target: _FloatArray
    plan: PlanStatus
    flags: int
    samples_evaluated: int
    formation_error_m: float
    speed_scale: float
    """Path followers: the leader slowdown's scale of the preferred command (1: none)."""
    def __init__(self) -> None: ...
    def has(self, flag: ControlFlag) -> bool: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class Controller:
    """One robot's controller: preferred command, detour, VO planner and the drive's limits."""

    @staticmethod
    def path_follower(config: ControllerConfig, path: ArrayLike) -> Controller: ...
    @staticmethod
    def follower(config: ControllerConfig, slot: SlotOffset) -> Controller: ...
    def update(
        self,
        pose: Pose2,
        velocity: Twist,
        dt_s: _Float,
        leader_pose: Pose2 | None = None,
        neighbours: Sequence[MovingDisc] = [],
        statics: Sequence[StaticObstacle] = [],
        leader_velocity: Twist = ...,
        followers_error_m: _Float = ...,
    ) -> ControlOutput:
        """One control cycle; never raises (invalid input gives a stop). ``leader_velocity``:
        the leader's (v, w) for a follower; ``followers_error_m``: for a leader, the largest
        formation error of its followers (m; NaN: unknown)."""
    def reset(self) -> None: ...
    def set_slot(self, slot: SlotOffset) -> bool:
        """A follower's new slot; False (and unchanged) when not finite."""
    @property
    def slot(self) -> SlotOffset: ...
    @property
    def is_follower(self) -> bool: ...
    @property
    def reached(self) -> bool: ...
    @property
    def config(self) -> ControllerConfig: ...

# ---- simulation (human.hpp, collision_world.hpp, world_config.hpp, recording.hpp, metrics.hpp,
#      simulation.hpp, neighbours.hpp) ------------------------------------------------------

class HumanModel(_Enum):
    """How a human moves."""

    constant: ClassVar[HumanModel]
    waypoints: ClassVar[HumanModel]
    social_force: ClassVar[HumanModel]

class SocialForceParams:
    """Helbing & Molnar's social force, circular repulsion, per unit mass (see human.hpp)."""

    relaxation_time_s: float
    """tau of the driving force (s); > 0 and >= the world's dt_s."""
    max_speed_mps: float
    """Largest walking speed (m/s); > 0 and >= the desired speed."""
    human_strength_mps2: float
    """A: another human's repulsion at contact (m/s^2); >= 0."""
    human_range_m: float
    """B: its decay length (m); > 0."""
    robot_strength_mps2: float
    """A_r: a robot's repulsion at contact (m/s^2), when noticed; >= 0."""
    robot_range_m: float
    """B_r: its decay length (m); > 0."""
    obstacle_strength_mps2: float
    """A_o: a static obstacle's repulsion at contact (m/s^2); >= 0."""
    obstacle_range_m: float
    """B_o: its decay length (m); > 0."""
    anisotropy: float
    """lambda: weight of a repulsion from behind, in [0, 1]."""
    interaction_range_m: float
    """Farther than this, surface to surface, nothing pushes (m); > 0."""
    waypoint_tolerance_m: float
    """An intermediate waypoint is passed within this distance (m); > 0."""
    def __init__(
        self,
        relaxation_time_s: _Float = 0.5,
        max_speed_mps: _Float = 1.74,
        human_strength_mps2: _Float = 5.0,
        human_range_m: _Float = 0.5,
        robot_strength_mps2: _Float = 5.0,
        robot_range_m: _Float = 0.5,
        obstacle_strength_mps2: _Float = 10.0,
        obstacle_range_m: _Float = 0.2,
        anisotropy: _Float = 0.5,
        interaction_range_m: _Float = 5.0,
        waypoint_tolerance_m: _Float = 0.3,
    ) -> None: ...
    def validate(self, prefix: str = "social") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class HumanConfig:
    """A walking human, a disc: constant, waypoints or social_force (see HumanModel)."""

    name: str
    radius_m: float
    """m; > 0."""
    speed_mps: float
    """m/s; >= 0: waypoints, or the social-force desired speed."""
    loop: bool
    model: HumanModel
    notices_robots: bool
    """social_force: robots push this human away too."""
    social: SocialForceParams
    """Used by social_force."""
    def __init__(
        self,
        name: str = "",
        radius_m: _Float = 0.3,
        start: ArrayLike = ...,
        velocity: ArrayLike = ...,
        waypoints: ArrayLike = (),
        speed_mps: _Float = 0.0,
        loop: bool = False,
        model: HumanModel = ...,
        notices_robots: bool = True,
        social: SocialForceParams = ...,
    ) -> None: ...
    @property
    def start(self) -> _FloatArray:
        """m."""
    @start.setter
    def start(self, value: ArrayLike) -> None: ...
    @property
    def velocity(self) -> _FloatArray:
        """m/s: constant, or social_force without waypoints."""
    @velocity.setter
    def velocity(self, value: ArrayLike) -> None: ...
    @property
    def waypoints(self) -> _FloatArray:
        """(N, 2) waypoints (m), a read-only copy."""
    @waypoints.setter
    def waypoints(self, value: ArrayLike) -> None: ...
    def validate(self, prefix: str = "human") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class Human:
    """The state of a human as it walks."""

    def __init__(self, config: HumanConfig) -> None: ...
    def step(self, dt_s: _Float) -> None: ...
    @property
    def position(self) -> _FloatArray: ...
    @property
    def velocity(self) -> _FloatArray: ...
    @property
    def desired_velocity(self) -> _FloatArray: ...
    @property
    def next_waypoint(self) -> int: ...
    @property
    def config(self) -> HumanConfig: ...
    @property
    def radius_m(self) -> float: ...

class ContactClass(_Enum):
    robot_robot: ClassVar[ContactClass]
    robot_human: ClassVar[ContactClass]
    robot_static: ClassVar[ContactClass]

class CollisionCounts:
    """Contact episodes by class."""

    robot_robot: int
    robot_human: int
    robot_static: int
    def __init__(
        self, robot_robot: _Int = 0, robot_human: _Int = 0, robot_static: _Int = 0
    ) -> None: ...
    def total(self) -> int: ...
    def to_dict(self) -> dict[str, int]: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class Contact:
    """A pair in contact; ``other`` indexes robots, humans or statics by ``kind``."""

    kind: ContactClass
    robot: int
    other: int
    penetration_m: float
    new_episode: bool
    def __init__(
        self,
        kind: ContactClass = ...,
        robot: _Int = 0,
        other: _Int = 0,
        penetration_m: _Float = 0.0,
    ) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class CollisionStep:
    """Result of one CollisionWorld.update."""

    contacts: list[Contact]
    new_episodes: int
    def __init__(
        self,
        contacts: Sequence[Contact] = [],
        new_episodes: _Int = 0,
        robot_clearance_m: ArrayLike = (),
    ) -> None: ...
    @property
    def robot_clearance_m(self) -> _FloatArray:
        """Per robot: least clearance (m), negative when overlapping, inf out of range."""
    @robot_clearance_m.setter
    def robot_clearance_m(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class CollisionWorld:
    """Ground-truth contacts and clearances on FCL."""

    def __init__(
        self,
        robot_radii_m: Sequence[_Float],
        human_radii_m: Sequence[_Float],
        statics: Sequence[StaticObstacle] = [],
        clearance_range_m: _Float = 5.0,
    ) -> None: ...
    def update(self, robot_positions: ArrayLike, human_positions: ArrayLike) -> CollisionStep:
        """Moves the discs to (N, 2) positions (m) and checks (not on Simulation.collisions)."""
    @property
    def last_step(self) -> CollisionStep: ...
    @property
    def episodes(self) -> CollisionCounts: ...
    @property
    def robot_episodes(self) -> list[CollisionCounts]: ...
    @property
    def steps_in_contact(self) -> int: ...
    @property
    def robot_steps_in_contact(self) -> list[int]: ...
    @property
    def min_clearance_m(self) -> float: ...
    @property
    def robot_count(self) -> int: ...
    @property
    def human_count(self) -> int: ...

class RobotConfig:
    """A robot that follows its own path or holds a slot of a named leader."""

    name: str
    radius_m: float
    """Footprint radius (m); > 0."""
    start: Pose2
    drive: DiffDriveParams
    leader: str
    """Name of the leader: non-empty for a follower."""
    slot: SlotOffset
    pursuit: PurePursuitParams
    tracker: SlotTrackerParams
    vo: VoParams
    detour: DetourParams
    avoidance: bool
    """False: the preferred command goes to the wheels unfiltered."""
    leader_slowdown: LeaderSlowdownParams
    """A path follower that leads: slow down while its followers lag (off by default)."""
    speed_spread: float
    """Symmetry breaking: the preferred command is scaled by a factor drawn from [1 - speed_spread, 1]."""
    def __init__(
        self,
        name: str = "",
        radius_m: _Float = 0.3,
        start: Pose2 = ...,
        drive: DiffDriveParams = ...,
        path: ArrayLike = (),
        leader: str = "",
        slot: SlotOffset = ...,
        pursuit: PurePursuitParams = ...,
        tracker: SlotTrackerParams = ...,
        vo: VoParams = ...,
        detour: DetourParams = ...,
        avoidance: bool = True,
        leader_slowdown: LeaderSlowdownParams = ...,
        speed_spread: _Float = 0.0,
    ) -> None: ...
    @property
    def path(self) -> _FloatArray:
        """(N, 2) waypoints (m), a read-only copy; assign to change."""
    @path.setter
    def path(self, value: ArrayLike) -> None: ...
    def is_follower(self) -> bool: ...
    def validate(self, prefix: str = "robot") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class RobotRole(_Enum):
    leader: ClassVar[RobotRole]
    follower: ClassVar[RobotRole]
    independent: ClassVar[RobotRole]

class FormationConfig:
    """A formation that reshapes: leader, followers (in slot order), shapes (preferred first)."""

    leader: str
    followers: list[str]
    shapes: list[FormationShape]
    reshape: ReshapeParams
    def __init__(
        self,
        leader: str = "",
        followers: Sequence[str] = [],
        shapes: Sequence[FormationShape] = [],
        reshape: ReshapeParams = ...,
    ) -> None: ...
    def validate(self, prefix: str = "formation") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class SensingParams:
    """How every robot perceives the other robots and the humans; the defaults are exact."""

    position_sigma_m: float
    """Sigma of each coordinate of the noise on a perceived position (m); >= 0."""
    velocity_sigma_mps: float
    """The same for the perceived velocity (m/s); >= 0."""
    range_m: float
    """Discs whose edge is farther than this are not perceived (m); > 0, inf = no limit."""
    latency_s: float
    """The others are seen as they were this long ago (s), in whole control periods; >= 0."""
    seed: int
    """Seed of the noise; robot i draws from mt19937_64(stream_seed(seed, i))."""
    def __init__(self) -> None: ...
    def latency_steps(self, dt_s: _Float) -> int: ...
    def validate(self, dt_s: _Float, prefix: str = "sensing") -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

def stream_seed(seed: _Int, stream: _Int) -> int:
    """SplitMix64 of seed + (stream + 1) * golden gamma: the seed of stream ``stream`` of ``seed``."""

class WorldConfig:
    """A world of robots, humans and static obstacles; its lists are copies."""

    dt_s: float
    """Control and integration period (s); > 0."""
    time_limit_s: float
    """The run stops here at the latest (s); > 0."""
    linger_s: float
    """Run on this long after every path follower arrived (s); >= 0."""
    max_neighbours: int
    """Moving discs given to each planner, nearest first; >= 1."""
    check_collisions: bool
    record: bool
    clearance_range_m: float
    """Clearance is measured up to this distance (m); > 0."""
    moving_threshold_mps: float
    """A robot faster than this (m/s) when a contact begins is at fault; >= 0."""
    stall_window_s: float
    stall_distance_m: float
    threads: int
    """Threads for the controllers (1: the caller only, 0: one per core); results do not depend on it."""
    robots: list[RobotConfig]
    humans: list[HumanConfig]
    statics: list[StaticObstacle]
    formations: list[FormationConfig]
    sensing: SensingParams
    """What the robots perceive of each other and the humans."""
    symmetry_seed: int
    """Seed of the robots' symmetry breaking (RobotConfig.speed_spread)."""
    def __init__(
        self,
        dt_s: _Float = 0.1,
        time_limit_s: _Float = 120.0,
        linger_s: _Float = 0.0,
        max_neighbours: _Int = 10,
        check_collisions: bool = True,
        record: bool = True,
        clearance_range_m: _Float = 5.0,
        robots: Sequence[RobotConfig] = [],
        humans: Sequence[HumanConfig] = [],
        statics: Sequence[StaticObstacle] = [],
    ) -> None: ...
    def validate(self) -> None:
        """Raises ConfigError naming the field, e.g. ``robots[1].leader``."""
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class RobotState:
    """The state of one robot during a run."""

    pose: Pose2
    command: Twist
    """Executed during the last step."""
    preferred: Twist
    status: PlanStatus
    samples_evaluated: int
    formation_error_m: float
    """Distance to the slot (m) for followers, else NaN."""
    reached: bool
    time_to_target_s: float | None
    """First time the goal was reached (s), -1 before."""
    def __init__(
        self,
        pose: Pose2 = ...,
        command: Twist = ...,
        preferred: Twist = ...,
        target: ArrayLike = ...,
        steer_target: ArrayLike = ...,
        status: PlanStatus = ...,
        samples_evaluated: _Int = 0,
        formation_error_m: _Float = 0.0,
        reached: bool = False,
        time_to_target_s: _Float | None = None,
    ) -> None: ...
    @property
    def target(self) -> _FloatArray:
        """Look-ahead point or slot (m)."""
    @target.setter
    def target(self, value: ArrayLike) -> None: ...
    @property
    def steer_target(self) -> _FloatArray:
        """The target, or the detour point round a static obstacle (m)."""
    @steer_target.setter
    def steer_target(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class RobotSeries:
    """Time series of one robot, one entry per recorded instant (copies)."""

    def __init__(
        self,
        x: ArrayLike = (),
        y: ArrayLike = (),
        theta: ArrayLike = (),
        v: ArrayLike = (),
        w: ArrayLike = (),
        v_preferred: ArrayLike = (),
        w_preferred: ArrayLike = (),
        target_x: ArrayLike = (),
        target_y: ArrayLike = (),
        formation_error: ArrayLike = (),
        status: ArrayLike = (),
        samples_evaluated: ArrayLike = (),
    ) -> None: ...
    @property
    def x(self) -> _FloatArray:
        """m."""
    @x.setter
    def x(self, value: ArrayLike) -> None: ...
    @property
    def y(self) -> _FloatArray:
        """m."""
    @y.setter
    def y(self, value: ArrayLike) -> None: ...
    @property
    def theta(self) -> _FloatArray:
        """rad."""
    @theta.setter
    def theta(self, value: ArrayLike) -> None: ...
    @property
    def v(self) -> _FloatArray:
        """Executed v (m/s)."""
    @v.setter
    def v(self, value: ArrayLike) -> None: ...
    @property
    def w(self) -> _FloatArray:
        """Executed w (rad/s)."""
    @w.setter
    def w(self, value: ArrayLike) -> None: ...
    @property
    def v_preferred(self) -> _FloatArray: ...
    @v_preferred.setter
    def v_preferred(self, value: ArrayLike) -> None: ...
    @property
    def w_preferred(self) -> _FloatArray: ...
    @w_preferred.setter
    def w_preferred(self, value: ArrayLike) -> None: ...
    @property
    def target_x(self) -> _FloatArray:
        """m; NaN at t = 0."""
    @target_x.setter
    def target_x(self, value: ArrayLike) -> None: ...
    @property
    def target_y(self) -> _FloatArray:
        """m; NaN at t = 0."""
    @target_y.setter
    def target_y(self, value: ArrayLike) -> None: ...
    @property
    def formation_error(self) -> _FloatArray:
        """m, NaN for robots without a slot."""
    @formation_error.setter
    def formation_error(self, value: ArrayLike) -> None: ...
    @property
    def status(self) -> _IntArray:
        """PlanStatus as int32."""
    @status.setter
    def status(self, value: ArrayLike) -> None: ...
    @property
    def samples_evaluated(self) -> _IntArray: ...
    @samples_evaluated.setter
    def samples_evaluated(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class HumanSeries:
    """Positions of one human (m), one per recorded instant."""

    def __init__(self, x: ArrayLike = (), y: ArrayLike = ()) -> None: ...
    @property
    def x(self) -> _FloatArray: ...
    @x.setter
    def x(self, value: ArrayLike) -> None: ...
    @property
    def y(self) -> _FloatArray: ...
    @y.setter
    def y(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class FormationSeries:
    """The shape chosen at the start of each step and the corridor width (m) that decided it."""

    def __init__(self, shape: ArrayLike = (), corridor_width_m: ArrayLike = ()) -> None: ...
    @property
    def shape(self) -> _IntArray: ...
    @shape.setter
    def shape(self, value: ArrayLike) -> None: ...
    @property
    def corridor_width_m(self) -> _FloatArray: ...
    @corridor_width_m.setter
    def corridor_width_m(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class ReshapeEvent:
    """A formation changed its shape at the start of a step."""

    time_s: float
    formation: int
    from_shape: int
    to_shape: int
    corridor_width_m: float
    slots: list[int]
    def __init__(self) -> None: ...
    @property
    def from_positions(self) -> _FloatArray:
        """(N, 2) where each follower was (m)."""
    @from_positions.setter
    def from_positions(self, value: ArrayLike) -> None: ...
    @property
    def to_positions(self) -> _FloatArray:
        """(N, 2) the world position of each follower's new slot then (m)."""
    @to_positions.setter
    def to_positions(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class Recording:
    """The time series of a run (copies)."""

    robots: list[RobotSeries]
    humans: list[HumanSeries]
    formations: list[FormationSeries]
    def __init__(
        self,
        t: ArrayLike = (),
        robots: Sequence[RobotSeries] = [],
        humans: Sequence[HumanSeries] = [],
    ) -> None: ...
    @property
    def t(self) -> _FloatArray:
        """Time of each recorded instant (s)."""
    @t.setter
    def t(self, value: ArrayLike) -> None: ...
    def __getstate__(self, /) -> tuple[Any, ...]: ...
    def __setstate__(self, state: tuple[Any, ...], /) -> None: ...

class FormationErrorStats:
    """Formation error (m) over a run."""

    mean: float
    rms: float
    max: float
    final: float
    def __init__(
        self, mean: _Float = 0.0, rms: _Float = 0.0, max: _Float = 0.0, final: _Float = 0.0
    ) -> None: ...
    def to_dict(self) -> dict[str, float]: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class RobotMetrics:
    """What one robot did over a run."""

    name: str
    role: RobotRole
    mean_v: float
    """m/s."""
    mean_w: float
    """rad/s."""
    mean_abs_w: float
    """rad/s."""
    distance_m: float
    time_to_target_s: float | None
    formation_error: FormationErrorStats | None
    collisions: CollisionCounts
    steps_in_contact: int
    min_clearance_m: float
    """m; negative = overlap, inf = nothing in range."""
    avoiding_s: float
    mean_samples_evaluated: float
    at_fault: CollisionCounts
    passive: CollisionCounts
    stalls: int
    stalled_s: float
    w_sign_changes_per_min: float
    max_linear_accel_mps2: float
    """Largest |dv/dt| executed (m/s^2)."""
    max_angular_accel_radps2: float
    """Largest |dw/dt| executed (rad/s^2)."""
    accel_limit_violations: int
    """Steps over the drive's acceleration limits (0 when they are applied)."""
    def __init__(
        self,
        name: str = "",
        role: RobotRole = ...,
        mean_v: _Float = 0.0,
        mean_w: _Float = 0.0,
        mean_abs_w: _Float = 0.0,
        distance_m: _Float = 0.0,
        time_to_target_s: _Float | None = None,
        formation_error: FormationErrorStats | None = None,
        collisions: CollisionCounts = ...,
        steps_in_contact: _Int = 0,
        min_clearance_m: _Float = 0.0,
        avoiding_s: _Float = 0.0,
        mean_samples_evaluated: _Float = 0.0,
    ) -> None: ...
    def to_dict(self) -> dict[str, Any]:
        """Plain types for JSON; role as 'leader' / 'follower' / 'independent'."""
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class RunMetrics:
    """What a run did, per robot and in total."""

    dt_s: float
    duration_s: float
    steps: int
    completed: bool
    robots: list[RobotMetrics]
    collisions: CollisionCounts
    steps_in_contact: int
    min_clearance_m: float
    mean_samples_evaluated: float
    at_fault: CollisionCounts
    passive: CollisionCounts
    stalls: int
    reshapes: int
    accel_limit_violations: int
    def __init__(
        self,
        dt_s: _Float = 0.0,
        duration_s: _Float = 0.0,
        steps: _Int = 0,
        completed: bool = False,
        robots: Sequence[RobotMetrics] = [],
        collisions: CollisionCounts = ...,
        steps_in_contact: _Int = 0,
        min_clearance_m: _Float = 0.0,
        mean_samples_evaluated: _Float = 0.0,
    ) -> None: ...
    def to_dict(self) -> dict[str, Any]:
        """Plain types for JSON; robots as a list of RobotMetrics.to_dict()."""
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class RunState(_Enum):
    running: ClassVar[RunState]
    completed: ClassVar[RunState]
    time_limit: ClassVar[RunState]

def robot_symmetry_seed(seed: _Int, name: str) -> int:
    """SplitMix64 of seed and the FNV-1a hash of the name: a robot's symmetry-breaking seed."""

def controller_config(robot: RobotConfig, world: WorldConfig) -> ControllerConfig:
    """The ControllerConfig of ``robot`` in ``world``, as the Simulation builds it."""

def robot_roles(world: WorldConfig) -> list[RobotRole]:
    """The RobotRole of each robot of ``world``, in order, as Simulation.roles gives them."""

class ExternalCommand:
    """What a robot's own controller did in a step (for Simulation.step_external)."""

    command: Twist
    preferred: Twist
    status: PlanStatus
    samples_evaluated: int
    def __init__(
        self,
        command: Twist = ...,
        preferred: Twist = ...,
        status: PlanStatus = ...,
        samples_evaluated: _Int = 0,
    ) -> None: ...
    def __getstate__(self, /) -> dict[str, Any]: ...
    def __setstate__(self, state: dict[str, Any], /) -> None: ...

class Simulation:
    """Steps every robot synchronously; step() and run() release the GIL."""

    def __init__(self, config: WorldConfig) -> None:
        """Copies and validates the configuration (raises ConfigError)."""
    def step(self, steps: _Int = 1) -> RunState:
        """Advances ``steps`` steps (fewer if the run finishes)."""
    def step_external(self, commands: Sequence[ExternalCommand]) -> RunState:
        """One step with commands from controllers outside the simulation (ROS nodes)."""
    def run(self) -> RunMetrics:
        """Steps until the run is finished and returns the metrics."""
    @property
    def state(self) -> RunState: ...
    @property
    def time_s(self) -> float: ...
    @property
    def step_count(self) -> int: ...
    @property
    def config(self) -> WorldConfig: ...
    @property
    def robots(self) -> list[RobotState]: ...
    @property
    def humans(self) -> list[Human]: ...
    @property
    def roles(self) -> list[RobotRole]: ...
    @property
    def recording(self) -> Recording: ...
    @property
    def collisions(self) -> CollisionWorld | None:
        """A live view of the simulation's collision world; None when not checked."""
    def metrics(self) -> RunMetrics: ...
    @property
    def reshape_events(self) -> list[ReshapeEvent]: ...
    @property
    def formations(self) -> list[ReshapingFormation]: ...
    def perceived(self, robot: _Int) -> list[MovingDisc]:
        """The discs robot ``robot``'s controller was given at the last step, as it perceived them."""
    def robot_index(self, name: str) -> int:
        """Index of the robot called ``name``, or -1."""

def neighbour_position(id: _Int, robot_count: _Int, human_count: _Int) -> int:
    """Disc ``id``'s place (robots by index, humans after them) in the Simulation's neighbour order."""
