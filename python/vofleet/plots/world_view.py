"""The world view: robots, humans, static obstacles and paths on one axes.

The same artists serve the snapshots (drawn once per panel) and the animation (updated every
frame).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from .. import _core
from ..figures import line_handle, patch_handle
from .scene import Scene

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["WorldView"]

_STATIC_FACE = "0.62"
_STATIC_EDGE = "0.3"


class WorldView:
    """Robots, humans, static obstacles and paths on one axes, updated to an instant."""

    def __init__(self, ax: "Axes", scene: Scene) -> None:
        from matplotlib.patches import Circle, Polygon

        self.scene = scene
        self.ax = ax
        x0, x1, y0, y1 = scene.limits()
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal", adjustable="box")
        ax.grid(True, color="0.9", linewidth=0.6)
        ax.set_axisbelow(True)
        for o in scene.statics:
            if o.kind == _core.StaticObstacleKind.circle:
                patch = Circle(tuple(np.asarray(o.circle_center, dtype=float)), float(o.circle_radius_m))
            else:
                patch = Polygon(np.asarray(o.vertices, dtype=float).reshape(-1, 2), closed=True)
            patch.set_facecolor(_STATIC_FACE)
            patch.set_edgecolor(_STATIC_EDGE)
            patch.set_linewidth(0.8)
            patch.set_zorder(1)
            ax.add_patch(patch)
        for robot, pts in scene.paths():
            ax.plot(pts[:, 0], pts[:, 1], linestyle=":", linewidth=1.0, color=robot.colour,
                    marker="+", markersize=6, zorder=1.5)
        self.trails = []
        self.bodies = []
        self.headings = []
        self.slots: list[Any] = []
        for robot in scene.robots:
            (trail,) = ax.plot([], [], color=robot.colour, linewidth=1.3, zorder=2)
            body = Circle((0.0, 0.0), robot.radius_m, facecolor=robot.colour, alpha=0.45,
                          edgecolor=robot.colour, linewidth=1.2, zorder=4)
            ax.add_patch(body)
            (heading,) = ax.plot([], [], color="black", linewidth=1.4, solid_capstyle="round", zorder=5)
            slot = None
            if robot.is_follower:
                (slot,) = ax.plot([], [], linestyle="none", marker="x", markersize=6,
                                  markeredgewidth=1.5, color=robot.colour, zorder=5)
            self.trails.append(trail)
            self.bodies.append(body)
            self.headings.append(heading)
            self.slots.append(slot)
        self.human_paths = []
        self.human_bodies = []
        for human in scene.humans:
            (path,) = ax.plot([], [], color=human.colour, linestyle="--", linewidth=1.1, zorder=2)
            body = Circle((0.0, 0.0), human.radius_m, facecolor=human.colour, alpha=0.55,
                          edgecolor=human.colour, linewidth=1.2, zorder=4)
            ax.add_patch(body)
            self.human_paths.append(path)
            self.human_bodies.append(body)

    def update(self, k: int) -> None:
        for robot, trail, body, heading, slot in zip(self.scene.robots, self.trails, self.bodies,
                                                     self.headings, self.slots):
            trail.set_data(robot.x[:k + 1], robot.y[:k + 1])
            x, y, th = robot.x[k], robot.y[k], robot.theta[k]
            body.set_center((x, y))
            # The heading tick reaches a little beyond the footprint, so it reads on small discs.
            reach = 1.4 * robot.radius_m
            heading.set_data([x, x + reach * math.cos(th)], [y, y + reach * math.sin(th)])
            if slot is not None and robot.slot_x is not None:
                slot.set_data([robot.slot_x[k]], [robot.slot_y[k]])
        for human, path, body in zip(self.scene.humans, self.human_paths, self.human_bodies):
            path.set_data(human.x[:k + 1], human.y[:k + 1])
            body.set_center((human.x[k], human.y[k]))

    @staticmethod
    def legend_shape(scene: Scene) -> list[int]:
        """Lengths of the rows of `legend_rows` (to size a figure before drawing)."""
        rest = 1 + any(r.is_follower for r in scene.robots) + len(scene.paths()) + bool(scene.statics)
        return [len(scene.robots), len(scene.humans), rest]

    def legend_rows(self) -> list[list[tuple[Any, str]]]:
        """Legend entries in rows: robots, humans, the rest."""
        from matplotlib.colors import to_rgba

        scene = self.scene
        robots = [(line_handle(color=r.colour, linewidth=1.3, marker="o", markersize=9,
                                markerfacecolor=to_rgba(r.colour, 0.45), markeredgecolor=r.colour),
                   f"{r.label} and trail") for r in scene.robots]
        humans = [(line_handle(color=h.colour, linestyle="--", linewidth=1.1, marker="o", markersize=9,
                                markerfacecolor=to_rgba(h.colour, 0.55), markeredgecolor=h.colour),
                   f"{h.name}{h.note} and path walked") for h in scene.humans]
        rest: list[tuple[Any, str]] = [(line_handle(color="black", linewidth=1.4), "heading")]
        if any(r.is_follower for r in scene.robots):
            rest.append((line_handle(color="0.2", linestyle="none", marker="x", markersize=6,
                                      markeredgewidth=1.5), "follower's tracked slot (eq 5, 6)"))
        for robot, _ in scene.paths():
            rest.append((line_handle(color=robot.colour, linestyle=":", linewidth=1.0, marker="+",
                                      markersize=6), f"path of {robot.name} (waypoints)"))
        if scene.statics:
            rest.append((patch_handle(facecolor=_STATIC_FACE, edgecolor=_STATIC_EDGE), "static obstacle"))
        return [row for row in (robots, humans, rest) if row]
