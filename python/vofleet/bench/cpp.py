"""The C++ timing executable benchmarks/vofleet_bench: found, built, run on a scene.

It times vofleet's planner alone (replaying every planner call of every step) and the whole
world step in a plain C++ loop; it reads the scene from the file :func:`write_scene_file`
writes, so the scenes are defined once, in :mod:`vofleet.bench.scenes`.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Optional

import numpy as np

from .runners import last_arrival
from .scenes import ARRIVAL_FACTOR, Scene, write_scene_file

__all__ = ["find_cpp_bench", "checkout_root", "newer_sources", "build_cpp_bench", "run_vofleet_cpp"]


def find_cpp_bench(explicit: Optional[str] = None) -> Optional[Path]:
    """benchmarks/vofleet_bench: the given path, $VOFLEET_BENCH_EXE, or build/bench/ of a checkout."""
    candidates = [explicit, os.environ.get("VOFLEET_BENCH_EXE")]
    root = checkout_root()
    for base in [Path.cwd()] + ([root] if root else []):
        candidates.append(str(base / "build" / "bench" / "benchmarks" / "vofleet_bench"))
    for c in candidates:
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return Path(c)
    return None


def checkout_root() -> Optional[Path]:
    for parent in [Path.cwd(), *Path(__file__).resolve().parents]:
        if (parent / "benchmarks" / "vofleet_bench.cpp").is_file() and (parent / "CMakeLists.txt").is_file():
            return parent
    return None


def newer_sources(exe: Path, root: Path) -> list:
    """The C++ sources of the checkout at `root` (cpp/, benchmarks/, CMakeLists.txt) changed
    after `exe` was built: a non-empty list means its rows would be of older code."""
    built = exe.stat().st_mtime
    sources = [root / "CMakeLists.txt"]
    for folder in ("cpp", "benchmarks"):
        sources += [f for f in (root / folder).rglob("*") if f.suffix in (".cpp", ".hpp", ".txt", ".cmake")]
    return sorted(str(f.relative_to(root)) for f in sources if f.is_file() and f.stat().st_mtime > built)


def build_cpp_bench() -> Path:
    """Configures and builds benchmarks/vofleet_bench into build/bench of the checkout."""
    root = checkout_root()
    if root is None:
        raise RuntimeError("--build-cpp needs a source checkout (benchmarks/vofleet_bench.cpp not found)")
    build = root / "build" / "bench"
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    subprocess.run(["cmake", "-S", str(root), "-B", str(build), *generator, "-DCMAKE_BUILD_TYPE=Release",
                    "-DVOFLEET_BUILD_BENCHMARKS=ON", "-DBUILD_TESTING=OFF"], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(build), "--target", "vofleet_bench", "-j", str(os.cpu_count() or 1)],
                   check=True, stdout=subprocess.DEVNULL)
    return build / "benchmarks" / "vofleet_bench"


def run_vofleet_cpp(scene: Scene, exe: Path, budget_s: float, repeats: int) -> list:
    """vofleet-planner and vofleet-step (cpp) from benchmarks/vofleet_bench."""
    with tempfile.TemporaryDirectory(prefix="vofleet-bench-") as tmp:
        path = write_scene_file(scene, Path(tmp) / "scene.txt")
        args = [str(exe), str(path), "--repeats", str(repeats), "--budget-s", repr(float(budget_s)), "--by-status"]
        if scene.max_steps is not None:
            args += ["--max-steps", str(scene.max_steps)]
        print(f"  {scene.label} vofleet (C++ loop) ...", file=sys.stderr, flush=True)
        done = subprocess.run(args, capture_output=True, text=True, timeout=max(60.0, 20.0 * budget_s))
    if done.returncode != 0:
        raise RuntimeError(f"{exe} failed: {done.stderr.strip()}")
    out = json.loads(done.stdout)
    arrival = np.asarray(out["arrival_steps"], dtype=float)
    in_time = int(((arrival >= 0) & (arrival <= ARRIVAL_FACTOR * scene.free_flight())).sum())
    ends = np.asarray(out["end_goal_distance_m"], dtype=float)
    common = {"arrived": out["arrived"], "arrived_in_time": in_time,
              "home_at_end": int((ends <= scene.radius_m).sum()), "steps": out["steps"],
              "last_arrival_steps": last_arrival(arrival),
              "completed": out["completed"], "sum_radii": scene.sum_radii_m, "min_distance": out["min_distance"],
              "overlaps": out["overlaps"], "overlaps_robot_robot": out["overlaps_robot_robot"],
              "overlaps_robot_human": out["overlaps_robot_human"], "overlaps_at_fault": out.get("overlaps_at_fault"),
              "repeats": out["repeats"],
              "replay_mismatches": out["replay_mismatches"]}
    phases = out["phase_us_per_agent_step"]
    step_row = {**common, "impl": "vofleet-step", "driver": "cpp", "us_per_agent_step": out["us_per_agent_step_step"],
                "phases_us": phases,
                "ms_per_step": out["us_per_agent_step_step"] * scene.n * 1e-3,
                "ms_per_step_without_fcl": (out["us_per_agent_step_step"] - phases["collisions"]) * scene.n * 1e-3}
    plan_row = {**common, "impl": "vofleet-planner", "driver": "cpp", "us_per_agent_step": out["us_per_agent_step_planner"],
                "planner_by_status": out.get("planner_by_status")}
    return [plan_row, step_row]
