"""The run as an animation (GIF, or MP4 with ffmpeg), optionally with one robot's VO cones.

The animation is written to a temporary file beside its destination and renamed over it, so
an interrupted one leaves the old file or none.
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Optional

import numpy as np

from ..figures import PathLike, figure_legend, legend_lines, new_figure
from ..files import new_file_mode
from .cones import ConeOverlay
from .scene import Scene
from .world_view import WorldView

if TYPE_CHECKING:
    from ..results import RunResult

__all__ = ["ANIMATION_DPI", "frame_indices", "animation_writer", "animate"]

#: Resolution of animation frames (dots per inch); lower than DPI to keep GIFs small.
ANIMATION_DPI = 100


def frame_indices(instants: int, max_frames: int, stride: Optional[int] = None) -> list[int]:
    """Recorded instants to draw: every `stride`-th (made coarser to stay within `max_frames`),
    always the first and the last."""
    if max_frames < 1:
        raise ValueError(f"max_frames must be >= 1, got {max_frames}")
    if stride is not None and stride < 1:
        raise ValueError(f"stride must be >= 1, got {stride}")
    if instants <= 0:
        return []
    step = max(stride or 1, math.ceil(instants / max_frames))
    frames = list(range(0, instants, step))
    if frames[-1] != instants - 1:
        if len(frames) < max_frames:
            frames.append(instants - 1)
        else:
            frames[-1] = instants - 1
    return frames


def animation_writer(path: Path, fps: int) -> Any:
    from matplotlib.animation import FFMpegWriter, PillowWriter

    suffix = path.suffix.lower()
    if suffix == ".gif":
        return PillowWriter(fps=fps)
    if suffix == ".mp4":
        if shutil.which("ffmpeg") is None:
            raise RuntimeError(f"{path}: writing MP4 needs ffmpeg on the PATH; write a .gif instead")
        return FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    raise ValueError(f"{path}: an animation is written as .gif or .mp4, not {path.suffix or 'no extension'!r}")


def animate(result: "RunResult", path: PathLike, cones: Optional[str] = None, fps: int = 10,
            stride: Optional[int] = None, max_frames: int = 300,
            progress: Optional[Callable[[int, int], None]] = None) -> Path:
    """Writes the run as an animation: a GIF, or an MP4 when `path` ends in .mp4 (needs ffmpeg).

    Each frame shows the scene as in :func:`plot_snapshots`. With `cones`, it also shows that
    robot's truncated velocity obstacles (eq 12) of the other robots and humans its planner
    considers (within ``vo.neighbour_range_m``, at most ``max_neighbours``, nearest first;
    static obstacles are not drawn) and its command as an arrow, both in the plane: a velocity
    ``u`` is drawn at ``robot + vo.horizon_s * u``, where the robot would be after the horizon.
    Each cone is built with radius ``robot.radius_m + obstacle radius + vo.safety_margin_m``
    from the recorded state (a robot's velocity is its executed command along its heading, a
    human's its recorded displacement over the next step / dt); the arrow is the command chosen
    from that state. The planner tests arcs piece by piece, so a command may be admissible
    although its straight-line arrow touches a cone. A neighbour that already overlaps the
    robot (its cone is then every closing velocity) is drawn as its cap disc only.

    Parameters
    ----------
    result
        A recorded run.
    path
        The .gif or .mp4 to write.
    cones
        Name of the robot whose VO cones to draw; None draws none.
    fps
        Frames per second of the animation.
    stride
        Draw every stride-th recorded instant; None (or one too fine for `max_frames`) picks
        the finest stride that keeps the frame count at most `max_frames`.
    max_frames
        Largest number of frames; the first and last instants are always drawn.
    progress
        Called as ``progress(frames_done, frames_total)`` after each frame.

    Returns
    -------
    pathlib.Path
        `path`.

    Raises
    ------
    ValueError
        `cones` names no robot, the extension is neither .gif nor .mp4, or an argument is out
        of range.
    RuntimeError
        An MP4 is asked for and ffmpeg is not installed.
    """
    path = Path(path)
    if fps < 1:
        raise ValueError(f"fps must be >= 1, got {fps}")
    scene = Scene(result)
    robot_index = scene.robot_index(cones) if cones is not None else -1
    frames = frame_indices(scene.instants, max_frames, stride)
    writer = animation_writer(path, int(fps))

    x0, x1, y0, y1 = scene.limits()
    width_in = 9.0
    axes_height = width_in * (y1 - y0) / (x1 - x0)
    legend_height = legend_lines(WorldView.legend_shape(scene) + ([3] if cones is not None else []), 3)
    height_in = float(np.clip(axes_height, 2.5, 9.0)) + 1.0 + 0.22 * legend_height
    fig = new_figure((width_in + 0.8, height_in), dpi=ANIMATION_DPI)
    ax = fig.subplots()
    view = WorldView(ax, scene)
    overlay = ConeOverlay(ax, scene, robot_index) if robot_index >= 0 else None
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    rows = view.legend_rows()
    if overlay is not None:
        rows += overlay.legend_rows()
    figure_legend(fig, rows)
    title = ax.set_title(f"{scene.name}: t = {scene.t[frames[0]]:.1f} s")

    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        # Lay the figure out once: constrained layout would redo it (a second draw) every frame.
        view.update(frames[0])
        if overlay is not None:
            overlay.update(frames[0])
        fig.canvas.draw()
        fig.set_layout_engine("none")
        with writer.saving(fig, str(tmp), ANIMATION_DPI):
            for done, k in enumerate(frames, start=1):
                view.update(k)
                if overlay is not None:
                    overlay.update(k)
                title.set_text(f"{scene.name}: t = {scene.t[k]:.1f} s")
                writer.grab_frame()
                if progress is not None:
                    progress(done, len(frames))
        with open(tmp, "rb") as handle:
            os.fsync(handle.fileno())
        os.chmod(tmp, new_file_mode())
        os.replace(tmp, path)
    except BaseException:
        try:
            tmp.unlink()
        except OSError:
            pass
        raise
    finally:
        fig.clear()
    return path
