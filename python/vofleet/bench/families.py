"""Scene families of `vofleet bench`: dense scenes generated from a size and a seed.

Every family places robots of radius 0.3 m (1 m/s, 2 rad/s, dt 0.1 s, like the Circle) in
groups at 1.0 m between centres (0.4 m gaps) and gives each a straight path to its goal; the
families with walls (``corridor``, ``doorway``) put them where those paths run inside the
passage. `n` is a request: each family rounds it to whole groups (:attr:`Scene.n` is what was
built). The families:

- ``swap2``: two square blocks face each other and swap places through each other, every row
  head on with a row of the other block;
- ``swap4``: four square blocks on the axes, each to the opposite block's place, all meeting in
  the middle;
- ``cross90``, ``cross45``: two square blocks whose paths cross at 90 or 45 degrees, both
  reaching the crossing at the same time;
- ``corridor``: two groups, three abreast, drive through each other in a corridor 4 m wide
  between walls, each to beyond where the other started;
- ``doorway``: two groups, two abreast, pass each other through a door 2.2 m wide in a wall,
  each to beyond where the other started;
- ``shuffle``: robots on a square grid each drive to another cell of it (a seeded permutation
  in which no robot keeps its cell): every robot crosses a packed crowd that moves too.

``crowd`` (random crossings with walking humans) and the Circle are in :mod:`.scenes`.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from .scenes import Scene

__all__ = ["FAMILIES", "SPACING_M", "family_scene"]

#: Centre distance of neighbours in a group (m): radius 0.3 m, gaps of 0.4 m.
SPACING_M = 1.0
_RADIUS_M = 0.3
#: The gap between the groups' facing edges at the start (m).
_GAP_M = 4.0
#: Wall thickness (m).
_WALL_M = 0.3


def _block(k: int, centre: tuple, spacing: float = SPACING_M) -> np.ndarray:
    """k x k points at `spacing` round `centre`, row by row."""
    offsets = (np.arange(k) - 0.5 * (k - 1)) * spacing
    xs, ys = np.meshgrid(offsets, offsets, indexing="ij")
    return np.column_stack([xs.ravel() + centre[0], ys.ravel() + centre[1]])


def _side(n: int, groups: int) -> int:
    """The side of a square block when n robots are split into `groups` blocks (at least 1)."""
    return max(1, int(round(math.sqrt(n / groups))))


def _scene(name: str, starts_xy: np.ndarray, goals: np.ndarray, obstacles: np.ndarray | None = None) -> Scene:
    d = goals - starts_xy
    heading = np.arctan2(d[:, 1], d[:, 0])
    return Scene(name, int(starts_xy.shape[0]), 0.1, np.column_stack([starts_xy, heading]), goals, _RADIUS_M, 1.0,
                 2.0, obstacles=np.zeros((0, 5)) if obstacles is None else obstacles)


def _clear_of_neighbour(k: int, angle: float) -> float:
    """How far out two k x k blocks `angle` apart round the middle keep their corners _GAP_M / 2
    apart (their circumscribed circles do)."""
    return (math.sqrt(2.0) * k * SPACING_M + 0.5 * _GAP_M) / (2.0 * math.sin(0.5 * angle))


def _swap(name: str, n: int, directions: int) -> Scene:
    k = _side(n, directions)
    # Each block starts _GAP_M / 2 beyond the middle on its side (and its corners as far from
    # the next block's) and goes to the opposite side.
    reach = 0.5 * _GAP_M + 0.5 * k * SPACING_M
    if directions > 2:
        reach = max(reach, _clear_of_neighbour(k, 2.0 * math.pi / directions))
    starts, goals = [], []
    for g in range(directions):
        a = 2.0 * math.pi * g / directions
        u = np.array([math.cos(a), math.sin(a)])
        block = _block(k, tuple(reach * u))
        starts.append(block)
        goals.append(block - 2.0 * reach * u)  # translated: the same places in the other block
    return _scene(name, np.concatenate(starts), np.concatenate(goals))


def swap2_scene(n: int, seed: int = 0) -> Scene:
    return _swap("swap2", n, 2)


def swap4_scene(n: int, seed: int = 0) -> Scene:
    return _swap("swap4", n, 4)


def _cross(name: str, n: int, angle_deg: float) -> Scene:
    k = _side(n, 2)
    reach = max(0.5 * _GAP_M + k * SPACING_M, _clear_of_neighbour(k, math.radians(angle_deg)))
    starts, goals = [], []
    for a in (0.0, math.radians(angle_deg)):
        u = np.array([math.cos(a), math.sin(a)])
        block = _block(k, tuple(-reach * u))
        starts.append(block)
        goals.append(block + 2.0 * reach * u)
    return _scene(name, np.concatenate(starts), np.concatenate(goals))


def cross90_scene(n: int, seed: int = 0) -> Scene:
    return _cross("cross90", n, 90.0)


def cross45_scene(n: int, seed: int = 0) -> Scene:
    return _cross("cross45", n, 45.0)


def _box(x0: float, x1: float, y0: float, y1: float) -> list:
    """An axis-aligned wall from its extent: (centre x, centre y, length along x, width, yaw)."""
    return [0.5 * (x0 + x1), 0.5 * (y0 + y1), x1 - x0, y1 - y0, 0.0]


def _facing_groups(n: int, lane_y: np.ndarray, front_x: float) -> tuple:
    """Two groups of len(lane_y) robots a row (rows SPACING_M apart, in lanes at lane_y), fronts
    at -front_x and front_x, each bound for beyond the other (its front row to the far end, its
    last row _GAP_M / 2 past the other group's last row): the starts, the goals and how far out
    the goals reach."""
    rows = max(1, int(math.ceil(n / (2 * len(lane_y)))))
    depth = np.arange(rows) * SPACING_M
    back = front_x + (rows - 1) * SPACING_M  # the last row's distance from the middle
    shift = front_x + back + 0.5 * _GAP_M + (rows - 1) * SPACING_M
    starts, goals = [], []
    for sign in (-1.0, 1.0):  # the left group drives +x, the right one -x
        xs = sign * (front_x + depth)
        block = np.array([(x, y) for x in xs for y in lane_y])
        starts.append(block)
        goals.append(block + np.array([-sign * shift, 0.0]))
    return np.concatenate(starts), np.concatenate(goals), shift + front_x


def corridor_scene(n: int, seed: int = 0) -> Scene:
    """Counter-flow: the groups, three abreast, start inside a corridor 4 m wide, 2 m apart, and
    drive through each other to beyond where the other started."""
    width = 4.0
    starts, goals, reach = _facing_groups(n, np.array([-1.0, 0.0, 1.0]), 1.0)
    half = reach + 0.5 * _GAP_M  # walls 2 m beyond the farthest goal
    walls = [_box(-half, half, 0.5 * width, 0.5 * width + _WALL_M),
             _box(-half, half, -0.5 * width - _WALL_M, -0.5 * width)]
    return _scene("corridor", starts, goals, np.asarray(walls))


def doorway_scene(n: int, seed: int = 0) -> Scene:
    """Both ways through one door: a wall across x = 0 with a door 2.2 m wide, each group two
    abreast (0.55 m either side of the door's middle) starting 2 m before it."""
    door = 2.2
    starts, goals, _ = _facing_groups(n, np.array([-0.55, 0.55]), 2.0)
    extent = 0.5 * door + 10.0  # going round the wall is never shorter than through the door
    walls = [_box(-0.5 * _WALL_M, 0.5 * _WALL_M, 0.5 * door, extent),
             _box(-0.5 * _WALL_M, 0.5 * _WALL_M, -extent, -0.5 * door)]
    return _scene("doorway", starts, goals, np.asarray(walls))


def shuffle_scene(n: int, seed: int = 0) -> Scene:
    """A k x k grid at SPACING_M, every robot bound for another cell (a derangement, seeded)."""
    k = max(2, _side(n, 1))
    cells = _block(k, (0.0, 0.0))
    rng = np.random.default_rng(seed)
    while True:
        order = rng.permutation(len(cells))
        if not np.any(order == np.arange(len(cells))):
            break
    return _scene("shuffle", cells, cells[order])


#: The families by name, each a function (n, seed) -> Scene.
FAMILIES: dict[str, Callable[[int, int], Scene]] = {
    "swap2": swap2_scene, "swap4": swap4_scene, "cross90": cross90_scene, "cross45": cross45_scene,
    "corridor": corridor_scene, "doorway": doorway_scene, "shuffle": shuffle_scene,
}


def family_scene(name: str, n: int, seed: int = 0) -> Scene:
    """The family's scene of about n robots (rounded to whole groups) from `seed`."""
    try:
        make = FAMILIES[name]
    except KeyError:
        raise ValueError(f"unknown scene family {name!r} (families: {', '.join(FAMILIES)})") from None
    if n < 2:
        raise ValueError(f"{name}: n must be at least 2, got {n}")
    return make(n, seed)
