"""All the figures of a run at once, named after its scenario: what ``vofleet run --out`` writes."""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Optional

from ..figures import PathLike
from .animation import animate
from .scene import Scene
from .snapshots import plot_snapshots
from .time_series import plot_formation_error, plot_velocities

if TYPE_CHECKING:
    from ..results import RunResult

__all__ = ["write_figures"]


def _file_stem(name: str) -> str:
    """The scenario name as a file name: no separators or spaces."""
    stem = re.sub(r"[^\w.-]+", "_", name).lstrip(".")
    return stem or "scenario"


def write_figures(result: "RunResult", out_dir: PathLike, animation: bool = True,
                  cones: Optional[str] = None, animation_format: str = "gif", max_frames: int = 300,
                  progress: Optional[Callable[[int, int], None]] = None) -> list[Path]:
    """Writes the snapshots, formation error, velocities and (optionally) animation of a run.

    The files are ``<name>_snapshots.png``, ``<name>_formation_error.png``,
    ``<name>_velocities.png`` and ``<name>_animation.<animation_format>`` in `out_dir`, where
    ``<name>`` is the scenario name (characters other than letters, digits, ``.``, ``-`` and
    ``_`` replaced by ``_``).

    Parameters
    ----------
    result
        A recorded run.
    out_dir
        Directory to write into (created if missing).
    animation
        Write the animation too (the slowest part).
    cones
        Name of the robot whose VO cones the animation shows; None shows none.
    animation_format
        ``"gif"`` or ``"mp4"`` (needs ffmpeg).
    max_frames
        Largest number of frames of the animation (see :func:`animate`).
    progress
        Passed to :func:`animate`.

    Returns
    -------
    list of pathlib.Path
        The files written, in the order above.

    Raises
    ------
    ValueError
        `cones` names no robot or `animation_format` is neither gif nor mp4; checked before
        anything is written.
    RuntimeError
        MP4 is asked for and ffmpeg is not installed (checked before anything is written).
    """
    out = Path(out_dir)
    stem = _file_stem(result.scenario.name)
    fmt = animation_format.lower().lstrip(".")
    if animation:
        if fmt not in ("gif", "mp4"):
            raise ValueError(f"animation_format must be gif or mp4, got {animation_format!r}")
        if fmt == "mp4" and shutil.which("ffmpeg") is None:
            raise RuntimeError("animation_format mp4 needs ffmpeg on the PATH; use gif")
        if cones is not None and cones not in result.scenario.robot_names:
            Scene(result).robot_index(cones)  # raises the ValueError naming the robot
    out.mkdir(parents=True, exist_ok=True)
    paths = [
        plot_snapshots(result, out / f"{stem}_snapshots.png"),
        plot_formation_error(result, out / f"{stem}_formation_error.png"),
        plot_velocities(result, out / f"{stem}_velocities.png"),
    ]
    if animation:
        paths.append(animate(result, out / f"{stem}_animation.{fmt}", cones=cones, max_frames=max_frames,
                             progress=progress))
    return paths
