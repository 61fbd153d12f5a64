"""The scenario file format: every field, its unit, its default and its constraint, in one place.

The defaults are not written here: they are read from the C++ structs (``DiffDriveParams()``,
``VoParams()``, ...), and so are the keys of every section that is a parameter struct of the core
(``core_fields``: each struct declares its fields once, next to it in C++), so that the core, the
scenario files and the documentation cannot drift apart. ``vofleet schema`` prints this table as Markdown (docs/scenarios.md is generated from it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

from . import _core


#: Plausible ranges. No robot scene comes near them, and within them every computation of the
#: core keeps its meaning: a coordinate of 1e4 m still resolves 1e-12 m in double precision,
#: and FCL's solvers converge on bodies of these sizes. A number beyond its bound is refused
#: before anything runs. Each number of the format is bounded by its unit's entry (its
#: magnitude is at most this) unless its Field gives a `limit` of its own.
UNIT_LIMITS: dict[str, float] = {
    "m": 1e4,         # coordinates, lengths, distances, ranges
    "m/s": 100.0,     # speeds (a fast car)
    "rad/s": 1e3,     # turn rates; wheel speeds have their own
    "m/s^2": 1e3,     # accelerations
    "rad/s^2": 1e4,
    "s": 1e5,         # times: a little more than a day
    "deg": 360.0,     # angles: within one turn either way
    "1/m": 1e3,
    "-": 1e6,         # weights and factors
}
#: Radii (robots, humans, circular obstacles, wheels), the safety margin and clearances: at most this
#: (m), the file limit the core declares for those fields.
RADIUS_MAX_M = _core.radius_file_limit_m
#: Coordinates (starts, paths, waypoints, centres, vertices, slot offsets): within +-1e4 m.
COORDINATE_MAX_M = UNIT_LIMITS["m"]
#: Speeds given as vectors (a human's velocity): each component within +-100 m/s.
SPEED_MAX_MPS = UNIT_LIMITS["m/s"]
#: Angles in the file (headings, yaws, the V's angle): within +-360 deg.
ANGLE_MAX_DEG = UNIT_LIMITS["deg"]
#: Whole numbers without a limit of their own (the seeds).
INT_MAX = 1_000_000_000
#: The longest run: time_limit_s / dt_s steps.
MAX_STEPS = 1_000_000
#: Steps times bodies (robots and humans) of one run: its recording keeps about 90 bytes a robot
#: and 16 a human per step, so this bounds a recorded run to about 9 GB.
MAX_BODY_STEPS = 100_000_000


@dataclass(frozen=True)
class Field:
    """One key of a scenario file section."""

    key: str
    kind: str  # float, int, bool, str, angle (degrees in the file, radians in the core), choice
    unit: str
    doc: str
    check: str = ""  # positive, non_negative, positive_or_inf, non_positive, at_least_1, at_least_2, at_least_3, unit_interval
    attr: Optional[str] = None  # attribute of the C++ struct, when it differs from key
    default: Any = None  # for keys without a C++ default
    choices: Any = None  # kind choice: the core's enum; the file holds one of its names
    limit: Optional[float] = None  # largest magnitude; None: UNIT_LIMITS of the unit (INT_MAX for an int)

    def choice_names(self) -> tuple[str, ...]:
        return tuple(self.choices.__members__) if self.choices is not None else ()

    @property
    def target(self) -> str:
        return self.attr or self.key

    @property
    def bound(self) -> Optional[float]:
        """The largest magnitude the file may give (None: not a number)."""
        if self.kind not in ("float", "int", "angle"):
            return None
        if self.limit is not None:
            return self.limit
        if self.kind == "int":
            return INT_MAX
        return UNIT_LIMITS[self.unit]


@dataclass(frozen=True)
class Section:
    """A struct of the core as a mapping in the file."""

    name: str
    doc: str
    factory: Optional[Callable[[], Any]]
    fields: tuple[Field, ...] = field(default_factory=tuple)

    def default(self, f: Field) -> Any:
        if self.factory is None or f.kind == "str":  # a name: required, or empty, as its Field says
            return f.default
        value = getattr(self.factory(), f.target)
        if f.kind == "angle":
            value = math.degrees(value)
        if f.kind == "choice":
            value = value.name
        return value


def core_fields(struct: Any, omit: tuple[str, ...] = ()) -> tuple[Field, ...]:
    """The keys of a section that is a parameter struct of the core: its field table.

    Each struct declares its fields once, in C++ (``fields()`` next to the struct; see
    vofleet/fields.hpp): name, unit, check, upper bound, the file's plausible bound and doc. A
    field in radians (``..._rad``) is given in degrees in the files (``..._deg``). `omit` names
    fields that are not keys of the file (switches of the command line).
    """
    out = []
    for d in struct.fields():
        if d["name"] in omit:
            continue
        key, kind, unit, attr = d["name"], d["kind"], d["unit"], None
        if unit == "rad" and key.endswith("_rad"):
            key, kind, unit, attr = key[: -len("_rad")] + "_deg", "angle", "deg", d["name"]
        check = "" if d["check"] in ("none", "finite") else d["check"]
        in_file = math.degrees if kind == "angle" else float  # the bounds are in the core's unit
        limit = in_file(d["file_limit"]) if d["file_limit"] else None
        if math.isfinite(d["max"]):
            default_limit = INT_MAX if kind == "int" else UNIT_LIMITS[unit]
            limit = min(limit if limit is not None else default_limit, in_file(d["max"]))
        out.append(Field(key, kind, unit, d["doc"], check, attr=attr, choices=d["choices"], limit=limit))
    return tuple(out)


DRIVE = Section(
    "drive",
    "Geometry and limits of the differential drive (eq 1, 2; Table I).",
    _core.DiffDriveParams,
    core_fields(_core.DiffDriveParams),
)

PURSUIT = Section(
    "pursuit",
    "Pure Pursuit of the path followers (eq 3, 4).",
    _core.PurePursuitParams,
    core_fields(_core.PurePursuitParams),
)

TRACKER = Section(
    "tracker",
    "The followers' slot tracker (eq 7-11).",
    _core.SlotTrackerParams,
    core_fields(_core.SlotTrackerParams),
)

VO = Section(
    "vo",
    "The sampling Velocity Obstacle planner (eq 12).",
    _core.VoParams,
    core_fields(_core.VoParams),
)

DETOUR = Section(
    "detour",
    "Steering round a static obstacle that blocks the straight line to the target.",
    _core.DetourParams,
    core_fields(_core.DetourParams),
)

LEADER_SLOWDOWN = Section(
    "leader_slowdown",
    "A path follower that leads slows down while its followers fall behind: its preferred (v, w) is scaled by "
    "s = max(min_speed_fraction, 1 / (1 + gain_per_m * max(0, e - dead_band_m))), e the largest formation error "
    "of its followers at the time. Off while gain_per_m is 0.",
    _core.LeaderSlowdownParams,
    core_fields(_core.LeaderSlowdownParams),
)

ROBOT_SECTIONS = (DRIVE, PURSUIT, TRACKER, VO, DETOUR, LEADER_SLOWDOWN)

ROBOT = Section(
    "robots[]",
    "A robot: a path follower (`path`) or a follower of a leader (`leader` and `slot`).",
    _core.RobotConfig,
    (Field("name", "str", "-", "unique name (ROS namespace, legend)"),) + core_fields(_core.RobotConfig),
)

HUMAN = Section(
    "humans[]",
    "A walking human (a disc): at a constant velocity, along waypoints at a speed, or by the social force "
    "(`model`).",
    _core.HumanConfig,
    (Field("name", "str", "-", "name (legend)", default=""),) + core_fields(_core.HumanConfig),
)

SOCIAL = Section(
    "humans[].social",
    "Parameters of a social-force human (Helbing & Molnar 1995, circular repulsion of Helbing, Farkas & Vicsek "
    "2000), per unit mass: dv/dt = (v0 e - v) / tau + sum A exp((r - d) / B) n w(phi) over the other humans and "
    "the noticed robots + sum A_o exp((r - d) / B_o) n over the static obstacles, with d the distance between "
    "centres (to the nearest boundary point for obstacles), r the sum of radii (the human's own for obstacles), n "
    "the unit push and w(phi) = lambda + (1 - lambda) (1 + cos phi) / 2 for phi the angle off the walking "
    "direction. Only for `model: social_force`.",
    _core.SocialForceParams,
    core_fields(_core.SocialForceParams),
)

SHAPE = Section(
    "formations[].shapes[]",
    "One shape of a formation, in the leader's frame (x forwards, y to its left; the leader at (0, 0)). "
    "`kind`: `v` (eq 5, 6: pairs right then left, the k-th pair at k spacing_m and angle_deg), `line` "
    "(abreast: beside the leader, right then left, k spacings out), `column` (straight behind, one spacing "
    "apart), `wedge` (a triangular lattice of side spacing_m behind the leader, rows front to back, each "
    "from the outside in), `diamond` (squares of side spacing_m turned 45 deg chained behind the leader: "
    "right, left, tail) or `offsets` (`offsets: [[forward_m, left_m], ...]`, one per follower).",
    _core.FormationShape,
    core_fields(_core.FormationShape),
)

RESHAPE = Section(
    "formations[].reshape",
    "When a formation reshapes. Every step the free corridor round the leader's line of travel is measured "
    "from the static obstacles over the band from the deepest slot of any shape, or the deepest follower "
    "if one lags farther (plus the largest robot radius), behind the leader to lookahead_m ahead; a shape fits when the corridor is at least its lateral "
    "extent (leader included) plus 2 (largest robot radius + margin_m). The formation takes the first "
    "shape of its list that fits (those before the current one need hysteresis_m more), the last when none "
    "does; on a switch the followers get the new slots by the assignment of least total distance, whose "
    "straight moves do not cross.",
    _core.ReshapeParams,
    core_fields(_core.ReshapeParams),
)

WORLD = Section(
    "(top level)",
    "The scene and the run.",
    _core.WorldConfig,
    # Whether contacts are counted and the series kept is the command's to say, not the file's.
    core_fields(_core.WorldConfig, omit=("check_collisions", "record")),
)

SENSING = Section(
    "sensing",
    "What every robot perceives of the other robots and the humans (the same for every robot, each with its "
    "own noise stream). Static obstacles stay exact and known (the map), and so does a follower's leader pose "
    "(communicated, not sensed). The defaults perceive everything exactly: a run is then bit for bit the one "
    "without this section. The planner is not told of the noise unless `vo.position_sigma_m` and "
    "`vo.velocity_sigma_mps` say so.",
    _core.SensingParams,
    core_fields(_core.SensingParams),
)

# Keys whose value is structured; documented in docs/scenarios.md by hand-written prose
# generated below from these descriptions.
STRUCTURED = {
    "top": {
        "name": "scenario name (defaults to the file name)",
        "description": "free text",
        "defaults": "mapping with radius_m, avoidance and the robot sections below, applied to every robot",
        "robots": "list of robots (at least one)",
        "humans": "list of humans",
        "obstacles": "list of static obstacles",
        "sweep": "what `vofleet sweep` varies and by how much (see `sweep:` below)",
        "formations": "list of formations that reshape (see `formations[]` below)",
        "sensing": "what the robots perceive of each other and the humans: noise, range, latency (see "
                   "`sensing` below)",
    },
    "formation": {
        "leader": "name of the leader (a robot of the scenario)",
        "followers": "names of its followers in slot order (at the start follower k holds slot k of the first "
                     "shape); default: every robot whose `leader` is this leader, in file order. Their slots "
                     "come from the shapes: they give no `slot` of their own",
        "shapes": "list of shapes, preferred first; the last is used when none fits",
        "reshape": "when to reshape (see `formations[].reshape` below)",
    },
    "robot": {
        "start": "[x, y] or {x, y, theta_deg} (m, m, deg); for a follower also `slot` (start at its slot)",
        "path": "list of waypoints [[x, y], ...] (m): the robot follows them with Pure Pursuit",
        "leader": "name of the robot whose slot this one holds",
        "slot": "{distance_m, angle_deg, side: left|right} (eq 5, 6) or {forward_m, left_m} in the leader's frame; "
                "not for a follower of a formation (its shapes give the slots)",
    },
    "human": {
        "start": "[x, y] (m)",
        "velocity": "[vx, vy] (m/s), constant",
        "heading_deg": "walking direction (deg, counter-clockwise from +x), with speed_mps: a constant velocity",
        "waypoints": "[[x, y], ...] (m) walked at speed_mps from start",
        "model": "constant, waypoints or social_force; without it: waypoints when `waypoints` is given, else "
                 "constant. constant and waypoints walk through everything; social_force heads for its waypoints "
                 "(or along `velocity` / `heading_deg` as its desired velocity) and gives way to other humans, "
                 "static obstacles and, with notices_robots, robots. It does not plan: give it waypoints round an "
                 "obstacle that stands squarely across its way",
        "social": "mapping of the `humans[].social` keys below (social_force only)",
    },
    "obstacle": {
        "name": "name (legend)",
        "circle": "{center: [x, y], radius_m}",
        "box": "{center: [x, y], length_m, width_m, yaw_deg} (length along yaw)",
        "polygon": "{vertices: [[x, y], ...]}: convex, in either orientation",
    },
}


#: The keys of a ``sweep:`` section: (kind, unit, meaning). Ranges are [low, high] lists.
SWEEP_KEYS: dict[str, tuple[str, str, str]] = {
    "human_speed_mps": ("range", "m/s", "each human's speed, uniform in [low, high]; >= 0"),
    "human_heading_deg": ("range", "deg", "added to each human's walking direction, uniform"),
    "human_start_m": ("jitter", "m", "each human's start moves by up to this in x and in y; >= 0"),
    "obstacle_position_m": ("jitter", "m", "each static obstacle moves by up to this in x and y; >= 0"),
    "formation_distance_m": ("range", "m", "the V's distance d of followers with a V slot; > 0"),
    "formation_angle_deg": ("range", "deg", "the V's angle phi of followers with a V slot"),
}


def _default_text(section: Section, f: Field) -> str:
    value = section.default(f)
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isinf(value):
            return ".inf"
        return f"{value:g}"
    return str(value)


def _number_text(x: float) -> str:
    return f"{x:g}".replace("e+0", "e").replace("e+", "e")


def sweep_bound(unit: str) -> float:
    """The largest magnitude of a value of the `sweep:` section in `unit` (m, m/s or deg)."""
    return {"m/s": SPEED_MAX_MPS, "deg": ANGLE_MAX_DEG}.get(unit, COORDINATE_MAX_M)


def interval_text(check: str, bound: float) -> str:
    """The values a number of `check` and `bound` may take, as an interval: "in (0, 1e4]"."""
    hi = _number_text(bound)
    if check == "positive_or_inf":
        return f"in (0, {hi}] or .inf"
    if check == "non_positive":
        return f"in [-{hi}, 0]"
    if check == "unit_interval":
        return f"in [0, {_number_text(min(bound, 1.0))}]"
    lows = {"positive": "(0", "non_negative": "[0", "at_least_1": "[1", "at_least_2": "[2", "at_least_3": "[3"}
    low = lows.get(check, f"[-{hi}")
    return f"in {low}, {hi}]"


def range_text(f: Field) -> str:
    """The values `f` accepts, as an interval; empty when it is not a number."""
    bound = f.bound
    return "" if bound is None else interval_text(f.check, bound)


def check_number(x: float, check: str, bound: float) -> Optional[str]:
    """What is wrong with the number `x` for a key of `check` and `bound` (None: nothing).

    The one test of a number of the format, for the sections' fields and the structured keys
    (points, radii, angles) alike.
    """
    if math.isnan(x) or (math.isinf(x) and not (check == "positive_or_inf" and x > 0)):
        return "must be a finite number"
    if math.isinf(x):
        return None
    failed = {
        "positive": (not x > 0, "must be > 0"),
        "positive_or_inf": (not x > 0, "must be > 0 (.inf for no limit)"),
        "non_negative": (not x >= 0, "must be >= 0"),
        "non_positive": (not x <= 0, "must be <= 0"),
        "at_least_1": (not x >= 1, "must be >= 1"),
        "at_least_2": (not x >= 2, "must be >= 2"),
        "at_least_3": (not x >= 3, "must be >= 3"),
        "unit_interval": (not 0 <= x <= 1, "must be in [0, 1]"),
    }.get(check)
    if failed and failed[0]:
        return failed[1]
    if abs(x) > bound:
        hi = _number_text(bound)
        limit = f">= -{hi}" if check == "non_positive" else f"within [-{hi}, {hi}]" if check == "" else f"<= {hi}"
        return f"must be {limit} (ranges: docs/scenarios.md)"
    return None


def markdown() -> str:
    """The reference of the scenario format, as Markdown."""
    lines = [
        "# Scenario files",
        "",
        "Generated by `vofleet schema` from `python/vofleet/schema.py`; the defaults are read from",
        "the C++ structs. Unknown keys are errors. Angles are in degrees in the files.",
        "",
        "## Ranges",
        "",
        "Every number has a plausible range, given with each key below; a file with a number beyond it is",
        "refused (`FILE: FIELD: what is wrong`, exit code 2) before anything runs. No robot scene comes",
        "near these bounds, and within them every computation keeps its meaning: a coordinate of",
        "1e4 m still resolves 1e-12 m in double precision, and the collision checks converge on bodies",
        "of these sizes. Unless a key says otherwise:",
        "",
        "| quantity | unit | largest magnitude |",
        "| --- | --- | --- |",
        f"| coordinates (starts, paths, waypoints, centres, vertices, slot offsets), lengths, distances | m | "
        f"{_number_text(COORDINATE_MAX_M)} |",
        f"| radii (robots, humans, circular obstacles), the safety margin | m | {_number_text(RADIUS_MAX_M)} |",
        f"| speeds, a human's velocity (each component) | m/s | {_number_text(UNIT_LIMITS['m/s'])} |",
        f"| turn rates | rad/s | {_number_text(UNIT_LIMITS['rad/s'])} |",
        f"| accelerations | m/s^2, rad/s^2 | {_number_text(UNIT_LIMITS['m/s^2'])}, "
        f"{_number_text(UNIT_LIMITS['rad/s^2'])} |",
        f"| times | s | {_number_text(UNIT_LIMITS['s'])} |",
        f"| angles (headings, yaws, the V's angle) | deg | {_number_text(ANGLE_MAX_DEG)} |",
        f"| weights and factors | - | {_number_text(UNIT_LIMITS['-'])} |",
        f"| seeds | - | {INT_MAX} |",
        "",
        f"A run is also bounded as a whole: at most {MAX_STEPS:,} steps (`time_limit_s` / `dt_s`), and",
        f"at most {MAX_BODY_STEPS:,} steps times robots and humans (its recording keeps about 90 bytes a",
        "robot and 16 a human per step, so about 9 GB at most). A file that validates runs to its end.",
        "",
    ]

    def table(section: Section) -> None:
        lines.extend([f"## `{section.name}`", "", section.doc, "", "| key | unit | default | meaning |",
                      "| --- | --- | --- | --- |"])
        for f in section.fields:
            constraint = range_text(f)
            if f.kind == "choice":
                constraint = "one of " + ", ".join(f.choice_names())
            lines.append(f"| `{f.key}` | {f.unit} | {_default_text(section, f)} | {f.doc}"
                         f"{'; ' + constraint if constraint else ''} |")
        lines.append("")

    def prose(title: str, entries: dict[str, str]) -> None:
        lines.extend([f"### {title}: structured keys", ""])
        lines.extend(f"- `{k}`: {v}" for k, v in entries.items())
        lines.append("")

    table(WORLD)
    prose("Top level", STRUCTURED["top"])
    table(SENSING)
    table(ROBOT)
    prose("Robots", STRUCTURED["robot"])
    for s in ROBOT_SECTIONS:
        table(s)
    table(HUMAN)
    prose("Humans", STRUCTURED["human"])
    table(SOCIAL)
    lines.extend(["## `obstacles[]`", "", "A static obstacle: exactly one of `circle`, `box`, `polygon`.", ""])
    prose("Obstacles", STRUCTURED["obstacle"])
    lines.extend(["## `formations[]`", "", "A formation that changes its shape to fit the free corridor "
                  "(for example from a V to a column before a doorway, and back after it).", ""])
    prose("Formations", STRUCTURED["formation"])
    table(SHAPE)
    prose("Shapes", {"kind": "v, line, column, wedge, diamond or offsets (required)",
                     "offsets": "`kind: offsets` only: [[forward_m, left_m], ...] (m), one per follower"})
    table(RESHAPE)
    lines.extend(["## `sweep`", "", "For `vofleet sweep`: each run draws these from its own seeded generator. "
                  "Ranges are `[low, high]`; jitters move a position by up to the value in x and in y.", "",
                  "| key | unit | meaning |", "| --- | --- | --- |"])
    lines.extend(f"| `{k}` | {unit} | {doc}; within +-{_number_text(sweep_bound(unit))} |"
                 for k, (_kind, unit, doc) in SWEEP_KEYS.items())
    lines.append("")
    return "\n".join(lines)
