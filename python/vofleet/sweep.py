"""Seeded sweeps: many randomised variants of one scenario, on a process pool or a Dask cluster.

Each run's generator comes from ``numpy.random.SeedSequence(seed).spawn(runs)[k]``, so run k
of a sweep can be replayed alone (``vofleet run SCENARIO --sweep-run K --seed S``). What varies
and by how much is the scenario file's ``sweep:`` section (see docs/scenarios.md):

    sweep:
      human_speed_mps: [0.3, 1.0]      # each human's speed, uniform in the range
      human_heading_deg: [-45, 45]     # added to each human's walking direction
      human_start_m: 1.0               # each human's start moves by up to this in x and y
      obstacle_position_m: 0.5         # each static obstacle moves by up to this in x and y
      formation_distance_m: [1.2, 1.8] # the V's distance d (followers with a V slot)
      formation_angle_deg: [20, 40]    # the V's angle phi

Nothing is lost: each finished run is appended at once, as one JSON line, to the output file;
a sweep started again with the same arguments skips the runs already there. A run that raises
is recorded as a failure with its message and the sweep goes on.
"""

from __future__ import annotations

import copy
import json
import math
import os
import time
from pathlib import Path
from typing import Any, Callable, Iterable, Optional, Sequence

import numpy as np

from .figures import new_figure, save_png
from .reader import ScenarioError, read_yaml
from .scenario import Scenario, load_scenario
from .schema import SWEEP_KEYS
from .sweep_spec import SweepSpec

__all__ = ["SweepSpec", "variant", "run_variant", "run_sweep", "summarise", "read_rows", "SWEEP_KEYS"]


def _uniform(rng: np.random.Generator, bounds: tuple[float, float]) -> float:
    return float(rng.uniform(bounds[0], bounds[1]))


def variant(data: dict, spec: SweepSpec, rng: np.random.Generator) -> tuple[dict, dict]:
    """Run k's scenario (a plain dict, loaded like a file) and the values drawn for it.

    The draws are made in a fixed order (humans, obstacles, followers), each from `rng`, so a
    variant depends on the scenario, the spec and the generator only.
    """
    out = copy.deepcopy(data)
    out.pop("sweep", None)
    drawn: dict[str, Any] = {"humans": [], "obstacles": [], "followers": []}
    for human in out.get("humans", []) or []:
        record: dict[str, float] = {}
        if "waypoints" not in human:
            if "velocity" in human:
                vx, vy = human.pop("velocity")
                speed, heading = math.hypot(vx, vy), math.degrees(math.atan2(vy, vx))
            else:
                speed, heading = float(human.get("speed_mps", 0.0)), float(human.get("heading_deg", 0.0))
            if "human_speed_mps" in spec.ranges:
                speed = _uniform(rng, spec.ranges["human_speed_mps"])
            if "human_heading_deg" in spec.ranges:
                heading += _uniform(rng, spec.ranges["human_heading_deg"])
            human["speed_mps"], human["heading_deg"] = speed, heading
            record.update(speed_mps=speed, heading_deg=heading)
        if "human_start_m" in spec.jitters:
            j = spec.jitters["human_start_m"]
            dx, dy = (float(v) for v in rng.uniform(-j, j, size=2))
            human["start"] = [human["start"][0] + dx, human["start"][1] + dy]
            record.update(start_x=human["start"][0], start_y=human["start"][1])
        drawn["humans"].append(record)
    for obstacle in out.get("obstacles", []) or []:
        if "obstacle_position_m" not in spec.jitters:
            break
        j = spec.jitters["obstacle_position_m"]
        dx, dy = (float(v) for v in rng.uniform(-j, j, size=2))
        for kind in ("circle", "box"):
            if kind in obstacle:
                c = obstacle[kind]["center"]
                obstacle[kind]["center"] = [c[0] + dx, c[1] + dy]
        if "polygon" in obstacle:
            obstacle["polygon"]["vertices"] = [[x + dx, y + dy] for x, y in obstacle["polygon"]["vertices"]]
        drawn["obstacles"].append({"dx": dx, "dy": dy})
    if "formation_distance_m" in spec.ranges or "formation_angle_deg" in spec.ranges:
        d = _uniform(rng, spec.ranges["formation_distance_m"]) if "formation_distance_m" in spec.ranges else None
        a = _uniform(rng, spec.ranges["formation_angle_deg"]) if "formation_angle_deg" in spec.ranges else None
        for robot in out.get("robots", []) or []:
            slot = robot.get("slot")
            if isinstance(slot, dict) and "side" in slot:
                if d is not None:
                    slot["distance_m"] = d
                if a is not None:
                    slot["angle_deg"] = a
                drawn["followers"].append({"distance_m": slot["distance_m"], "angle_deg": slot["angle_deg"]})
    return out, drawn


def run_seed(seed: int, k: int) -> np.random.Generator:
    """The generator of run k of a sweep with `seed`: SeedSequence(seed).spawn(n)[k], which
    does not depend on the number of runs n."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(k,)))


def load_sweep(path: str) -> tuple[dict, SweepSpec]:
    data = read_yaml(path)
    load_scenario(path)  # the scenario itself must be valid
    return data, SweepSpec.parse(data.get("sweep"), str(path))


def variant_scenario(path: str, seed: int, k: int) -> tuple[Scenario, dict]:
    """Run k of the sweep, as a Scenario (for `vofleet run --sweep-run K --seed S`)."""
    data, spec = load_sweep(path)
    out, drawn = variant(data, spec, run_seed(seed, k))
    name = f"{Path(path).stem}#{k}"
    return load_scenario(out, name=name), drawn


def sensing_seed(seed: int, k: int) -> int:
    """The sensing noise seed of run k of a sweep with `seed` (`sensing.seed` of its scenario):
    from SeedSequence(seed, spawn_key=(k, 1)), a stream apart from the run's draws, below 10^9."""
    return int(np.random.SeedSequence(seed, spawn_key=(k, 1)).generate_state(1)[0]) % 1_000_000_000


def apply_overrides(data: dict, overrides: Optional[dict], seed: int, k: int) -> dict:
    """The scenario `data` with a sweep's overrides: ``sensing`` keys merged into its `sensing:`
    section (its `seed` set to ``sensing_seed(seed, k)`` unless given), ``vo`` keys merged into
    `defaults.vo` (robots with vo keys of their own keep those)."""
    if not overrides:
        return data
    out = copy.deepcopy(data)
    if "sensing" in overrides:
        sensing = dict(out.get("sensing") or {})
        sensing.update(overrides["sensing"])
        sensing.setdefault("seed", sensing_seed(seed, k))
        out["sensing"] = sensing
    if "vo" in overrides:
        defaults = dict(out.get("defaults") or {})
        defaults["vo"] = {**(defaults.get("vo") or {}), **overrides["vo"]}
        out["defaults"] = defaults
    return out


def run_variant(data: dict, spec_ranges: dict, spec_jitters: dict, seed: int, k: int, name: str,
                overrides: Optional[dict] = None) -> dict:
    """One run of a sweep: the row written to the output file. Never raises."""
    row: dict[str, Any] = {"run": k, "seed": seed}
    try:
        spec = SweepSpec(dict(spec_ranges), dict(spec_jitters))
        scenario_data, drawn = variant(data, spec, run_seed(seed, k))
        scenario_data = apply_overrides(scenario_data, overrides, seed, k)
        row["drawn"] = drawn
        result = load_scenario(scenario_data, name=f"{name}#{k}").run(record=False)
        row["ok"] = True
        row["metrics"] = result.to_dict()
    except Exception as error:  # noqa: BLE001 - a failed run is recorded, the sweep goes on
        row["ok"] = False
        row["error"] = f"{type(error).__name__}: {error}"
    return row


def read_rows(path: Path) -> tuple[Optional[dict], list[dict]]:
    """The header and the complete rows of an output file; a torn last line is dropped."""
    if not path.exists():
        return None, []
    header, rows = None, []
    with open(path, encoding="utf-8") as handle:
        for line in handle:
            if not line.endswith("\n"):
                break  # the writer was killed mid-line
            try:
                item = json.loads(line)
            except json.JSONDecodeError:
                continue
            if "sweep" in item:
                header = item["sweep"]
            else:
                rows.append(item)
    return header, rows


def _truncate_torn_line(path: Path) -> None:
    if not path.exists():
        return
    with open(path, "rb+") as handle:
        data = handle.read()
        if data and not data.endswith(b"\n"):
            handle.truncate(data.rfind(b"\n") + 1)


def run_sweep(path: str, runs: int, seed: int, out: Path, workers: Optional[int] = None,
              scheduler: Optional[str] = None, progress: Optional[Callable[[int, int, int], None]] = None,
              client: Any = None, overrides: Optional[dict] = None) -> list[dict]:
    """Runs (or finishes) a sweep and returns every row of `out`, in run order.

    `scheduler` is a Dask scheduler address (tcp://HOST:PORT); `client` an existing
    dask.distributed Client (tests use a LocalCluster); otherwise a local process pool of
    `workers` processes. `progress(done, failed, total)` is called after each run.
    `overrides` change every run's scenario (see apply_overrides); they are part of the header.
    """
    data, spec = load_sweep(path)
    name = Path(path).stem
    header: dict[str, Any] = {"scenario": str(Path(path).resolve()), "runs": runs, "seed": seed}
    if overrides:
        header["overrides"] = overrides
    out = Path(out)
    old_header, rows = read_rows(out)
    identity = (runs, seed, Path(path).name, header.get("overrides"))
    if old_header is not None and (old_header["runs"], old_header["seed"], Path(old_header["scenario"]).name,
                                   old_header.get("overrides")) != identity:
        raise ScenarioError(str(out), [("", f"holds another sweep ({old_header}); use another --out")])
    done = {row["run"] for row in rows}
    todo = [k for k in range(runs) if k not in done]
    out.parent.mkdir(parents=True, exist_ok=True)
    _truncate_torn_line(out)
    failed = sum(1 for row in rows if not row.get("ok"))
    with open(out, "a", encoding="utf-8") as handle:
        if old_header is None:
            handle.write(json.dumps({"sweep": header}) + "\n")
            handle.flush()

        def record(row: dict) -> None:
            nonlocal failed
            handle.write(json.dumps(row, allow_nan=False) + "\n")
            handle.flush()
            os.fsync(handle.fileno())
            rows.append(row)
            failed += 0 if row.get("ok") else 1
            if progress is not None:
                progress(len(rows), failed, runs)

        args = (data, spec.ranges, spec.jitters, seed)
        if progress is not None:
            progress(len(rows), failed, runs)
        if client is not None or scheduler is not None:
            _run_dask(todo, args, name, record, client, scheduler, overrides)
        else:
            _run_pool(todo, args, name, record, workers, overrides)
    return sorted(rows, key=lambda r: r["run"])


def _run_pool(todo: Sequence[int], args: tuple, name: str, record: Callable[[dict], None],
              workers: Optional[int], overrides: Optional[dict] = None) -> None:
    if not todo:
        return
    if workers == 1:
        for k in todo:
            record(run_variant(*args, k, name, overrides))
        return
    import concurrent.futures as futures
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    with futures.ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        pending = {pool.submit(run_variant, *args, k, name, overrides) for k in todo}
        try:
            for future in futures.as_completed(pending):
                record(future.result())
        except BaseException:
            for future in pending:
                future.cancel()
            raise


def _run_dask(todo: Sequence[int], args: tuple, name: str, record: Callable[[dict], None], client: Any,
              scheduler: Optional[str], overrides: Optional[dict] = None) -> None:
    try:
        from dask.distributed import Client, as_completed
    except ImportError as error:  # pragma: no cover - depends on the environment
        raise RuntimeError("--scheduler needs dask.distributed: pip install 'vofleet[sweep]'") from error
    own = client is None
    if own:
        client = Client(scheduler)
    try:
        futures_ = [client.submit(run_variant, *args, k, name, overrides, pure=False) for k in todo]
        for future in as_completed(futures_):
            record(future.result())
    finally:
        if own:
            client.close()


def _percentiles(values: Iterable[float]) -> dict[str, Optional[float]]:
    v = np.asarray(list(values), dtype=float)
    if v.size == 0:
        return {"mean": None, "p50": None, "p90": None, "p99": None, "max": None}
    return {"mean": float(v.mean()), "p50": float(np.percentile(v, 50)), "p90": float(np.percentile(v, 90)),
            "p99": float(np.percentile(v, 99)), "max": float(v.max())}


def summarise(rows: Sequence[dict]) -> dict:
    """Success rate, collisions by class, timeouts, failures and formation-error percentiles."""
    ok = [r for r in rows if r.get("ok")]
    metrics = [r["metrics"] for r in ok]
    classes = ("robot_robot", "robot_human", "robot_static", "total")
    collisions = {k: sum(m["collisions"][k] for m in metrics) for k in classes}
    at_fault = {k: sum(m["at_fault"][k] for m in metrics) for k in classes}
    passive = {k: sum(m["passive"][k] for m in metrics) for k in classes}
    stalls = sum(m["stalls"] for m in metrics)
    runs_with_stall = sum(1 for m in metrics if m["stalls"] > 0)
    oscillation = [r["w_sign_changes_per_min"] for m in metrics for r in m["robots"]]
    runs_with_collision = sum(1 for m in metrics if m["collisions"]["total"] > 0)
    timeouts = sum(1 for m in metrics if not m["completed"])
    success = sum(1 for m in metrics if m["completed"] and m["collisions"]["total"] == 0)
    fe = [r["formation_error"]["mean"] for m in metrics for r in m["robots"] if r["formation_error"]]
    fe_max = [r["formation_error"]["max"] for m in metrics for r in m["robots"] if r["formation_error"]]
    return {
        "runs": len(rows),
        "failures": len(rows) - len(ok),
        "success": success,
        "success_rate": success / len(rows) if rows else None,
        "timeouts": timeouts,
        "runs_with_collision": runs_with_collision,
        "collisions": collisions,
        "at_fault": at_fault,
        "passive": passive,
        "stalls": stalls,
        "runs_with_stall": runs_with_stall,
        "w_sign_changes_per_min": _percentiles(oscillation),
        "formation_error_mean": _percentiles(fe),
        "formation_error_max": _percentiles(fe_max),
        "errors": sorted({r["error"] for r in rows if not r.get("ok")})[:5],
    }


def format_summary(s: dict, title: str) -> str:
    def num(x: Optional[float]) -> str:
        return "-" if x is None else f"{x:.3f}"

    c = s["collisions"]
    fe, fm = s["formation_error_mean"], s["formation_error_max"]
    rate = "-" if s["success_rate"] is None else f"{100 * s['success_rate']:.1f}%"
    lines = [
        f"{title}: {s['runs']} runs, {s['failures']} failed to run",
        f"  success (completed, no collision): {s['success']} ({rate})",
        f"  timeouts: {s['timeouts']}; runs with a collision: {s['runs_with_collision']}",
        f"  collisions: robot-robot {c['robot_robot']}, robot-human {c['robot_human']}, "
        f"robot-static {c['robot_static']}, total {c['total']}",
        f"    at fault (robot moving): robot-robot {s['at_fault']['robot_robot']}, robot-human "
        f"{s['at_fault']['robot_human']}, robot-static {s['at_fault']['robot_static']}, total {s['at_fault']['total']}",
        f"    passive (robot standing): robot-robot {s['passive']['robot_robot']}, robot-human "
        f"{s['passive']['robot_human']}, robot-static {s['passive']['robot_static']}, total {s['passive']['total']}",
        f"  stalls: {s['stalls']} in {s['runs_with_stall']} runs; oscillation (w sign changes/min): "
        f"mean {num(s['w_sign_changes_per_min']['mean'])}, p90 {num(s['w_sign_changes_per_min']['p90'])}",
        "  formation error per follower (m)   mean    p50    p90    p99    max",
        f"    mean over the run              {num(fe['mean'])}  {num(fe['p50'])}  {num(fe['p90'])}  "
        f"{num(fe['p99'])}  {num(fe['max'])}",
        f"    max over the run               {num(fm['mean'])}  {num(fm['p50'])}  {num(fm['p90'])}  "
        f"{num(fm['p99'])}  {num(fm['max'])}",
    ]
    for error in s["errors"]:
        lines.append(f"  failure: {error}")
    return "\n".join(lines)


def plot_summary(rows: Sequence[dict], path: Path, title: str) -> Path:
    """Histograms of the followers' mean and maximum formation error over the sweep's runs."""
    fe = [r["formation_error"]["mean"] for row in rows if row.get("ok") for r in row["metrics"]["robots"]
          if r["formation_error"]]
    fm = [r["formation_error"]["max"] for row in rows if row.get("ok") for r in row["metrics"]["robots"]
          if r["formation_error"]]
    fig = new_figure((9.0, 4.0))
    axes = fig.subplots(1, 2)
    for ax, values, label in ((axes[0], fe, "mean over the run"), (axes[1], fm, "maximum over the run")):
        ax.hist(values, bins=30, color="tab:blue", alpha=0.8)
        ax.set_xlabel(f"formation error, {label} (m)")
        ax.set_ylabel("followers x runs")
        ax.grid(alpha=0.3)
    fig.suptitle(f"{title}: formation error over {len(rows)} runs")
    return save_png(fig, path)


def timed(fn: Callable[[], Any]) -> tuple[Any, float]:
    start = time.perf_counter()
    value = fn()
    return value, time.perf_counter() - start
