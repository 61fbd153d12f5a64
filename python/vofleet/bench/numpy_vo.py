"""The NumPy reference of `vofleet bench`: a sampling VO with the same samples S and neighbours K
as vofleet's planner, vectorised over robots and samples."""

from __future__ import annotations

import numpy as np

from .scenes import Scene

__all__ = ["NumpyVo", "nearest"]


class NumpyVo:
    """A plain sampling VO in NumPy: S = linear x angular (v, w) samples plus the preferred
    command, each mapped to its chord velocity over the horizon, tested against the truncated
    cones of the K nearest discs (eq 12), the admissible one of least penalty (the same penalty
    as vofleet's), or the longest time to collision when none is. No arcs, no statics."""

    def __init__(self, scene: Scene, chunk_elements: int = 1 << 21) -> None:
        self.scene = scene
        v = np.linspace(0.0, scene.v_max_mps, scene.linear_samples)
        w = np.linspace(-scene.w_max_radps, scene.w_max_radps, scene.angular_samples)
        self.v, self.w = (a.ravel() for a in np.meshgrid(v, w, indexing="ij"))
        self.chunk = max(1, chunk_elements // (self.v.size * scene.max_neighbours))
        self.margin = 0.1
        self.weight_command, self.weight_heading = 1.0, 0.5

    def chord_local(self, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        """Chord over the horizon in the robot frame (..., 2), exact for arcs."""
        tau = self.scene.horizon_s
        a = w * tau
        s = v * tau
        small = np.abs(a) < 1e-6
        safe = np.where(small, 1.0, a)
        fx = np.where(small, s, s * np.sin(a) / safe)
        fy = np.where(small, s * a / 2.0, s * (1.0 - np.cos(a)) / safe)
        return np.stack([fx, fy], axis=-1)

    def plan(self, pos: np.ndarray, theta: np.ndarray, pref: np.ndarray, target: np.ndarray,
             nb_pos: np.ndarray, nb_vel: np.ndarray, nb_rad: np.ndarray, nb_mask: np.ndarray) -> np.ndarray:
        """Commands (n, 2) for every robot. nb_* are (n, K, ...) with nb_mask marking real ones."""
        scene, tau = self.scene, self.scene.horizon_s
        n = pos.shape[0]
        out = np.empty((n, 2))
        base = self.chord_local(self.v, self.w) / tau  # (S, 2) robot frame
        for lo in range(0, n, self.chunk):
            hi = min(n, lo + self.chunk)
            c, s = np.cos(theta[lo:hi]), np.sin(theta[lo:hi])
            pref_u = self.chord_local(pref[lo:hi, 0], pref[lo:hi, 1]) / tau  # (m, 2) robot frame
            # Samples: the preferred command first, then the grid; chord velocities in the world.
            local = np.concatenate([pref_u[:, None, :], np.broadcast_to(base, (hi - lo,) + base.shape)], axis=1)
            ux = c[:, None] * local[..., 0] - s[:, None] * local[..., 1]
            uy = s[:, None] * local[..., 0] + c[:, None] * local[..., 1]
            to = target[lo:hi] - pos[lo:hi]
            dist = np.hypot(to[:, 0], to[:, 1])[:, None]
            speed = np.hypot(ux, uy)
            with np.errstate(invalid="ignore", divide="ignore"):
                cos_e = np.where((speed > 1e-12) & (dist > 1e-9),
                                 (ux * to[:, 0:1] + uy * to[:, 1:2]) / (speed * dist), 1.0)
            penalty = (self.weight_command * np.hypot(ux - ux[:, :1], uy - uy[:, :1]) / scene.v_max_mps
                       + self.weight_heading * 0.5 * (1.0 - cos_e))
            # Cones: p = neighbour - robot, relative velocity u - v_B, radius r_A + r_B + margin.
            p = nb_pos[lo:hi] - pos[lo:hi, None, :]  # (m, K, 2)
            r = nb_rad[lo:hi] + scene.radius_m + self.margin  # (m, K)
            rel_x = ux[:, :, None] - nb_vel[lo:hi, None, :, 0]  # (m, S+1, K)
            rel_y = uy[:, :, None] - nb_vel[lo:hi, None, :, 1]
            px, py = p[:, None, :, 0], p[:, None, :, 1]
            pp = (px * px + py * py)
            b = px * rel_x + py * rel_y
            a = rel_x * rel_x + rel_y * rel_y
            with np.errstate(invalid="ignore", divide="ignore"):
                t = np.clip(np.where(a > 0, b / a, 0.0), 0.0, tau)
            closest = pp - 2.0 * t * b + t * t * a
            rr = (r * r)[:, None, :]
            inside = np.where(pp < rr, b > 0.0, (b > 0.0) & (closest < rr)) & nb_mask[lo:hi, None, :]
            admissible = ~inside.any(axis=2)
            masked = np.where(admissible, penalty, np.inf)
            # The preferred command when admissible, else the best admissible sample.
            choice = np.where(admissible[:, 0], 0, np.argmin(masked, axis=1))
            none = ~admissible.any(axis=1)
            if none.any():
                # Longest time to contact: the first root of |p - u t| = r within the horizon.
                cc = pp - rr
                disc = b * b - a * cc
                with np.errstate(invalid="ignore", divide="ignore"):
                    root = np.where((disc >= 0) & (b > 0) & (a > 0), (b - np.sqrt(np.maximum(disc, 0.0))) / a, np.inf)
                root = np.where(cc < 0, np.where(b > 0, 0.0, np.inf), root)
                root = np.where(nb_mask[lo:hi, None, :], root, np.inf)
                ttc = np.minimum(root.min(axis=2), tau)
                choice = np.where(none, np.argmax(ttc, axis=1), choice)
            grid = choice - 1
            v_out = np.where(choice == 0, pref[lo:hi, 0], self.v[np.maximum(grid, 0)])
            w_out = np.where(choice == 0, pref[lo:hi, 1], self.w[np.maximum(grid, 0)])
            out[lo:hi, 0], out[lo:hi, 1] = v_out, w_out
        return out


def nearest(points: np.ndarray, radii: np.ndarray, n_robots: int, k: int, rng_m: float,
             chunk: int = 1024) -> tuple:
    """The K nearest discs (edge distance <= range) of each robot, brute force in chunks."""
    total = points.shape[0]
    idx = np.zeros((n_robots, k), dtype=np.int64)
    mask = np.zeros((n_robots, k), dtype=bool)
    kk = min(k, total - 1)
    if kk <= 0:
        return idx, mask
    for lo in range(0, n_robots, chunk):
        hi = min(n_robots, lo + chunk)
        d = np.hypot(points[lo:hi, None, 0] - points[None, :, 0], points[lo:hi, None, 1] - points[None, :, 1]) - radii
        d[np.arange(hi - lo), np.arange(lo, hi)] = np.inf
        part = np.argpartition(d, kk - 1, axis=1)[:, :kk]
        idx[lo:hi, :kk] = part
        mask[lo:hi, :kk] = np.take_along_axis(d, part, axis=1) <= rng_m
    return idx, mask
