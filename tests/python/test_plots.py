"""Tests of vofleet.plots: every figure is written whole, opens, and has what it should.

A short run of a small scene (a leader, two followers, a human walking head-on, a box) is
shared by the tests; the animations are kept to a few frames. Random cases print their seed.
The slot markers are checked on the doorway scenario, whose formation reshapes.
"""

from __future__ import annotations

import math
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib")
Image = pytest.importorskip("PIL.Image")

from vofleet import _core, plots  # noqa: E402
from vofleet.figures import new_figure  # noqa: E402
from vofleet.plots import animation, snapshots  # noqa: E402
from vofleet.plots.cones import cone_outline  # noqa: E402
from vofleet.plots.scene import Scene, format_time  # noqa: E402
from vofleet.plots.world_view import WorldView  # noqa: E402
from vofleet.scenario import load_scenario  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
DOORWAY = ROOT / "scenarios" / "doorway.yaml"


SCENE = {
    "name": "plots test",
    "time_limit_s": 6.0,
    "robots": [
        {"name": "leader", "path": [[10.0, 0.0]], "start": {"x": 0.0, "y": 0.0}},
        {"name": "left", "leader": "leader", "start": "slot",
         "slot": {"distance_m": 1.5, "angle_deg": 30.0, "side": "left"}},
        {"name": "right", "leader": "leader", "start": "slot",
         "slot": {"distance_m": 1.5, "angle_deg": 30.0, "side": "right"}},
    ],
    "humans": [{"name": "walker", "start": [5.0, 0.3], "velocity": [-0.5, 0.0]}],
    "obstacles": [{"name": "crate", "box": {"center": [3.0, -1.6], "length_m": 1.0, "width_m": 1.0}}],
}


@pytest.fixture(scope="module")
def result():
    return load_scenario(SCENE).run()


def _files(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir())


def _open_png(path: Path):
    assert path.is_file() and path.stat().st_size > 0
    image = Image.open(path)
    image.load()
    assert image.format == "PNG"
    return image


def test_snapshots_png(result, tmp_path):
    out = plots.plot_snapshots(result, tmp_path / "snap.png", times=(1.0, 3.0, None))
    assert out == tmp_path / "snap.png"
    width, height = _open_png(out).size
    # A readable figure, not a stamp and not a poster.
    assert 500 <= width <= 13 * plots.DPI and 300 <= height <= 13 * plots.DPI
    assert _files(tmp_path) == ["snap.png"]


def test_snapshots_reject_no_times_and_non_finite_times(result, tmp_path):
    with pytest.raises(ValueError):
        plots.plot_snapshots(result, tmp_path / "a.png", times=())
    with pytest.raises(ValueError):
        plots.plot_snapshots(result, tmp_path / "b.png", times=(math.nan,))
    assert _files(tmp_path) == []


def test_formation_error_png(result, tmp_path):
    width, height = _open_png(plots.plot_formation_error(result, tmp_path / "fe.png")).size
    assert 500 <= width <= 13 * plots.DPI and 300 <= height <= 13 * plots.DPI


def test_velocities_png(result, tmp_path):
    width, height = _open_png(plots.plot_velocities(result, tmp_path / "vel.png")).size
    assert 500 <= width <= 13 * plots.DPI and 400 <= height <= 13 * plots.DPI


def test_a_png_replaces_an_old_file_whole(result, tmp_path):
    target = tmp_path / "fe.png"
    target.write_bytes(b"not a png")
    _open_png(plots.plot_formation_error(result, target))
    assert _files(tmp_path) == ["fe.png"]


def test_animation_gif_has_frames_within_the_limit(result, tmp_path):
    out = plots.animate(result, tmp_path / "run.gif", max_frames=4, fps=5)
    image = Image.open(out)
    assert image.format == "GIF"
    assert image.n_frames > 1 and image.n_frames <= 4
    assert image.size[0] >= 400 and image.size[1] >= 200
    assert _files(tmp_path) == ["run.gif"]


@pytest.mark.parametrize("max_frames", [1, 2, 3, 7, 50, 300])
@pytest.mark.parametrize("stride", [None, 1, 4, 25])
def test_frame_indices_stay_within_max_frames(max_frames, stride):
    for instants in range(1, 400, 7):
        frames = animation.frame_indices(instants, max_frames, stride)
        case = f"instants={instants} max_frames={max_frames} stride={stride}: {frames}"
        assert len(frames) >= 1 and len(frames) <= max_frames, case
        assert frames[-1] == instants - 1, case
        if len(frames) > 1:
            assert frames[0] == 0, case
        assert all(b > a for a, b in zip(frames, frames[1:])), case
        if stride is not None:
            # Every gap is at least the stride, except the one to the always-drawn last instant.
            assert all(b - a >= stride for a, b in zip(frames[:-2], frames[1:-1])), case


def test_frame_indices_reject_bad_arguments():
    with pytest.raises(ValueError):
        animation.frame_indices(10, 0)
    with pytest.raises(ValueError):
        animation.frame_indices(10, 5, stride=0)


def test_write_figures_writes_the_four_files_and_nothing_else(result, tmp_path):
    out_dir = tmp_path / "figures"
    paths = plots.write_figures(result, out_dir, animation=True, max_frames=4)
    # The scenario name "plots test" becomes the stem plots_test.
    expected = ["plots_test_snapshots.png", "plots_test_formation_error.png",
                "plots_test_velocities.png", "plots_test_animation.gif"]
    assert [p.name for p in paths] == expected
    assert all(p.parent == out_dir and p.is_file() and p.stat().st_size > 0 for p in paths)
    assert _files(out_dir) == sorted(expected)  # no temporary file left behind
    assert Image.open(paths[3]).n_frames > 1


def test_write_figures_without_animation(result, tmp_path):
    paths = plots.write_figures(result, tmp_path, animation=False)
    assert len(paths) == 3 and all(p.suffix == ".png" for p in paths)
    assert _files(tmp_path) == sorted(p.name for p in paths)


def test_cones_of_an_unknown_robot_raise_naming_it(result, tmp_path):
    with pytest.raises(ValueError, match="robot7"):
        plots.animate(result, tmp_path / "run.gif", cones="robot7", max_frames=3)
    # write_figures checks before it writes anything.
    with pytest.raises(ValueError, match="robot7"):
        plots.write_figures(result, tmp_path / "figures", cones="robot7")
    assert _files(tmp_path) == []


def test_animation_rejects_other_formats(result, tmp_path):
    with pytest.raises(ValueError, match="gif or .mp4"):
        plots.animate(result, tmp_path / "run.avi", max_frames=3)
    with pytest.raises(ValueError, match="gif or mp4"):
        plots.write_figures(result, tmp_path, animation_format="webm")
    assert _files(tmp_path) == []


@pytest.mark.skipif(shutil.which("ffmpeg") is not None, reason="ffmpeg is installed")
def test_mp4_without_ffmpeg_is_a_clear_error(result, tmp_path):
    with pytest.raises(RuntimeError, match="ffmpeg"):
        plots.animate(result, tmp_path / "run.mp4", max_frames=3)
    assert _files(tmp_path) == []


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg is not installed")
def test_mp4_with_ffmpeg(result, tmp_path):
    out = plots.animate(result, tmp_path / "run.mp4", max_frames=3)
    assert out.stat().st_size > 0
    assert _files(tmp_path) == ["run.mp4"]


def test_a_failed_animation_leaves_the_old_file_and_no_temporary(result, tmp_path, monkeypatch):
    from matplotlib.animation import PillowWriter

    target = tmp_path / "run.gif"
    target.write_bytes(b"old")
    grab = PillowWriter.grab_frame
    calls = {"n": 0}

    def failing_grab(self, **kwargs):
        calls["n"] += 1
        if calls["n"] == 2:
            raise OSError("disk full")
        return grab(self, **kwargs)

    monkeypatch.setattr(PillowWriter, "grab_frame", failing_grab)
    with pytest.raises(OSError, match="disk full"):
        plots.animate(result, target, max_frames=4)
    assert target.read_bytes() == b"old"
    assert _files(tmp_path) == ["run.gif"]


def test_a_run_without_recording_is_refused(tmp_path):
    unrecorded = load_scenario(SCENE).run(record=False)
    with pytest.raises(ValueError, match="record"):
        plots.plot_velocities(unrecorded, tmp_path / "vel.png")


def test_plots_leave_pyplot_alone(result, tmp_path):
    had_pyplot = "matplotlib.pyplot" in sys.modules
    plots.plot_formation_error(result, tmp_path / "fe.png")
    plots.animate(result, tmp_path / "run.gif", max_frames=2)
    # No backend switch and no figures registered with an interactive session.
    assert had_pyplot or "matplotlib.pyplot" not in sys.modules


def test_cones_of_the_leader(result, tmp_path):
    out = plots.animate(result, tmp_path / "cones.gif", cones="leader", max_frames=4)
    assert Image.open(out).n_frames in range(2, 5)
    paths = plots.write_figures(result, tmp_path / "all", cones="left", max_frames=3)
    assert len(paths) == 4 and all(p.is_file() for p in paths)


def test_cone_outline_holds_the_colliding_velocities():
    """A velocity drawn inside the outline collides within the horizon (eq 12), one outside
    does not, up to a sliver at the outline (the cap is drawn as chords)."""
    from matplotlib.path import Path as OutlinePath

    for seed in range(40):
        rng = np.random.default_rng(seed)
        radius = rng.uniform(0.3, 1.2)
        distance = rng.uniform(radius * 1.05, 8.0)
        bearing = rng.uniform(-math.pi, math.pi)
        rel = distance * np.array([math.cos(bearing), math.sin(bearing)])
        obstacle_velocity = rng.uniform(-0.8, 0.8, size=2)
        horizon = rng.uniform(1.0, 5.0)
        reach = 1.0  # m/s: the speeds checked
        origin = rng.uniform(-5.0, 5.0, size=2)
        cone = _core.truncated_cone(rel, obstacle_velocity, radius, horizon)
        far = float(np.linalg.norm(obstacle_velocity)) + reach
        outline = OutlinePath(cone_outline(cone, origin, horizon, far))
        eps = 0.02 * radius
        samples = rng.uniform(-reach, reach, size=(400, 2))
        for velocity in samples[np.hypot(samples[:, 0], samples[:, 1]) <= reach]:
            relative = velocity - obstacle_velocity
            inside = outline.contains_point(origin + horizon * velocity)
            case = (f"seed={seed} rel={rel.tolist()} v_B={obstacle_velocity.tolist()} r={radius} "
                    f"tau={horizon} v={velocity.tolist()}")
            if _core.in_truncated_cone(rel, relative, radius - eps, horizon):
                assert inside, case
            if not _core.in_truncated_cone(rel, relative, radius + eps, horizon):
                assert not inside, case


# --------------------------------------------------------------------------------------------
# The slot markers: the slot each follower's controller tracked, as recorded


@pytest.fixture(scope="module")
def doorway():
    return load_scenario(DOORWAY).run()


def _follower_colours(result) -> dict[str, str]:
    return {r.name: r.colour for r in Scene(result).robots if r.is_follower}


def _drawn_slots(ax, colours: dict[str, str]) -> dict[str, tuple[float, float]]:
    """Where `ax` draws each follower's slot marker: the cross in the colour `colours` gives
    the follower."""
    from matplotlib.colors import same_color

    drawn: dict[str, tuple[float, float]] = {}
    for line in ax.get_lines():
        if line.get_marker() != "x":
            continue
        names = [n for n, c in colours.items() if same_color(line.get_color(), c)]
        assert len(names) == 1, f"a cross in {line.get_color()} is the marker of no one follower: {names}"
        name = names[0]
        assert name not in drawn, f"two slot markers of {name}"
        x, y = (np.asarray(a, dtype=float) for a in line.get_data())
        assert x.shape == y.shape == (1,), (name, x, y)
        drawn[name] = (float(x[0]), float(y[0]))
    assert sorted(drawn) == sorted(colours), drawn
    return drawn


def _misplaced(result, what: str, k: int, drawn: dict[str, tuple[float, float]]) -> list[str]:
    """The followers whose marker drawn at instant k is not their recorded target there."""
    out = []
    for name, (x, y) in drawn.items():
        s = result.series(name)
        tx, ty = float(np.asarray(s.target_x)[k]), float(np.asarray(s.target_y)[k])
        off = math.hypot(x - tx, y - ty)
        if not off <= 1e-12:
            out.append(f"{what} (t = {result.recording.t[k]:.1f} s): {name} drawn at ({x:.3f}, {y:.3f}), "
                       f"tracked ({tx:.3f}, {ty:.3f}), {off:.3f} m off")
    return out


def _reshape_instants(result) -> dict[str, int]:
    """Recorded instants before, at, just after and well after each reshape, between them and
    at the end, by what they are."""
    t = np.asarray(result.recording.t)
    events = list(result.reshapes)
    assert [(e.from_shape, e.to_shape) for e in events] == [(0, 1), (1, 0)], [e.time_s for e in events]
    fold, unfold = (e.time_s for e in events)

    def at(time_s: float) -> int:
        return int(np.argmin(np.abs(t - time_s)))

    return {"before the fold": at(fold - 2.0), "at the fold": at(fold), "just after the fold": at(fold) + 1,
            "after the fold": at(fold + 2.0), "in the column": at(0.5 * (fold + unfold)), "t = 20 s": at(20.0),
            "before the unfold": at(unfold - 2.0), "at the unfold": at(unfold),
            "just after the unfold": at(unfold) + 1, "after the unfold": at(unfold + 2.0),
            "end": t.size - 1}


def test_doorway_targets_are_the_column_while_it_is_a_column(doorway):
    """The premise of the marker tests: while the formation is a column, every follower's
    recorded target is behind the leader on its line, where no configured V slot is."""
    shape = np.asarray(doorway.recording.formations[0].shape)
    leader = doorway.series("leader")
    lx, ly, lth = (np.asarray(a) for a in (leader.x, leader.y, leader.theta))
    column = np.flatnonzero(shape == 1)
    assert column.size > 50
    for name in doorway.scenario.robot_names[1:]:
        s = doorway.series(name)
        # The target of the step that ended at k is placed from the leader's pose at k - 1.
        k = column[column > 0]
        dx = np.asarray(s.target_x)[k] - lx[k - 1]
        dy = np.asarray(s.target_y)[k] - ly[k - 1]
        forward = dx * np.cos(lth[k - 1]) + dy * np.sin(lth[k - 1])
        left = -dx * np.sin(lth[k - 1]) + dy * np.cos(lth[k - 1])
        assert np.all(forward < -1.0) and np.all(np.abs(left) < 1e-9), name


def test_snapshot_slot_markers_are_the_tracked_slots_through_the_reshapes(doorway, tmp_path, monkeypatch):
    instants = _reshape_instants(doorway)
    t = np.asarray(doorway.recording.t)
    colours = _follower_colours(doorway)
    panels = []
    save = snapshots.save_png

    def keep_panels(fig, path):
        # Before the figure is written (and cleared): the slot markers of every panel drawn.
        panels.extend((ax.get_title(), _drawn_slots(ax, colours)) for ax in fig.axes if ax.get_visible())
        return save(fig, path)

    monkeypatch.setattr(snapshots, "save_png", keep_panels)
    plots.plot_snapshots(doorway, tmp_path / "snap.png", times=[float(t[k]) for k in instants.values()])
    assert len(panels) == len(instants)
    misplaced = []
    for (what, k), (title, drawn) in zip(instants.items(), panels):
        assert title.startswith(f"t = {format_time(float(t[k]))}"), (what, title)
        misplaced += _misplaced(doorway, what, k, drawn)
    assert not misplaced, "\n".join(misplaced)


class _FrameRecorder:
    """Stands in for the animation writer: keeps each frame's slot markers, draws nothing."""

    def __init__(self, colours: dict[str, str]) -> None:
        self.colours = colours
        self.frames: list[dict[str, tuple[float, float]]] = []
        self.fig = None

    def saving(self, fig, outfile, dpi):
        import contextlib

        self.fig = fig
        return contextlib.nullcontext(self)

    def grab_frame(self, **kwargs) -> None:
        self.frames.append(_drawn_slots(self.fig.axes[0], self.colours))


def test_animation_slot_markers_are_the_tracked_slots_through_the_reshapes(doorway, tmp_path, monkeypatch):
    recorder = _FrameRecorder(_follower_colours(doorway))
    monkeypatch.setattr(animation, "animation_writer", lambda path, fps: recorder)
    n = len(doorway.recording.t)
    plots.animate(doorway, tmp_path / "run.gif", max_frames=n, stride=1)
    assert len(recorder.frames) == n  # every recorded instant is a frame
    names = doorway.scenario.robot_names[1:]
    misplaced = []
    for what, k in _reshape_instants(doorway).items():
        misplaced += _misplaced(doorway, what, k, recorder.frames[k])
    assert not misplaced, "\n".join(misplaced)
    for name in names:
        s = doorway.series(name)
        drawn = np.array([frame[name] for frame in recorder.frames])
        np.testing.assert_array_equal(drawn[:, 0], np.asarray(s.target_x), err_msg=name)
        np.testing.assert_array_equal(drawn[:, 1], np.asarray(s.target_y), err_msg=name)


def test_the_legend_names_the_tracked_slot(doorway):
    fig = new_figure((6.0, 4.0))
    view = WorldView(fig.subplots(), Scene(doorway))
    labels = [label for row in view.legend_rows() for _, label in row]
    assert "follower's tracked slot (eq 5, 6)" in labels, labels
