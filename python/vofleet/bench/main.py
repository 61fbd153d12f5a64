"""The whole benchmark: every implementation on every scene (:func:`run_benchmark`) and the body
of `vofleet bench` (:func:`main_bench`)."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any, Iterable, Optional, Sequence

from .. import _core
from .cpp import build_cpp_bench, checkout_root, find_cpp_bench, newer_sources, run_vofleet_cpp
from .report import machine_description, markdown, write_outputs
from .runners import run_navground, run_numpy, run_pyrvo, run_vofleet_python
from .scenes import SCENES, Scene, scenes_for

__all__ = ["IMPLS", "available_peers", "run_benchmark", "parse_list", "main_bench"]

IMPLS = ("vofleet-planner", "vofleet-step", "pyrvo-orca", "navground-orca", "navground-hrvo", "numpy")


def available_peers() -> dict:
    found = {}
    for name, module in (("pyrvo", "pyrvo"), ("navground", "navground.sim")):
        try:
            __import__(module)
            found[name] = True
        except Exception:  # ImportError, or a broken wheel
            found[name] = False
    return found


def run_benchmark(scenes: Sequence[Scene], impls: Sequence[str], repeats: int = 3, budget_s: float = 120.0,
                  cpp_bench: Optional[Path] = None, peer_max_n: int = 1000) -> list:
    """Every implementation on every scene; one row a measurement. Implementations that are not
    installed, or peers on scenes larger than peer_max_n, give a row with a `skipped` reason."""
    peers = available_peers()
    rows: list = []
    # Reciprocity is a mode of vofleet's planner: the peers run once a scene, on its first mode's copy.
    first_mode = scenes[0].reciprocity if scenes else "vo"
    jobs = [(scene, impl) for scene in scenes for impl in impls
            if impl != "vofleet-planner" and (scene.reciprocity == first_mode or impl == "vofleet-step")]
    for k, (scene, impl) in enumerate(jobs, 1):
        print(f"[{k}/{len(jobs)}] {scene.label}: {impl} (free flight {int(scene.free_flight().max())} steps, "
              f"limit {scene.step_limit()} steps)", file=sys.stderr, flush=True)
        name = scene.name if scene.reciprocity == "vo" else f"{scene.name} ({scene.reciprocity})"
        base = {"scene": name, "reciprocity": scene.reciprocity, "n": scene.n, "humans": scene.humans, "dt": scene.dt, "samples": scene.samples,
                "max_neighbours": scene.max_neighbours, "free_flight_steps": int(scene.free_flight().max())}
        started = time.perf_counter()
        try:
            if impl == "vofleet-step":
                new = []
                if cpp_bench is not None:
                    new += run_vofleet_cpp(scene, cpp_bench, budget_s, repeats)
                elif "vofleet-planner" in impls:
                    new.append({"impl": "vofleet-planner",
                                "skipped": "needs benchmarks/vofleet_bench (--build-cpp or --cpp-bench)"})
                if scene.n <= 2000 or cpp_bench is None:
                    cpp_steps = next((r["steps"] for r in new if r.get("driver") == "cpp" and "steps" in r), None)
                    new += run_vofleet_python(scene, budget_s, repeats, steps=cpp_steps)
            elif impl == "pyrvo-orca":
                new = ([{"impl": impl, "skipped": "pyrvo not installed (pip install vofleet[bench])"}]
                       if not peers["pyrvo"] else run_pyrvo(scene, budget_s, repeats))
            elif impl in ("navground-orca", "navground-hrvo"):
                if not peers["navground"]:
                    new = [{"impl": impl, "skipped": "navground not installed (pip install vofleet[bench])"}]
                elif scene.n > peer_max_n:
                    new = [{"impl": impl, "skipped": f"n > {peer_max_n}"}]
                else:
                    new = run_navground(scene, "ORCA" if impl.endswith("orca") else "HRVO", budget_s, repeats)
            elif impl == "numpy":
                new = run_numpy(scene, budget_s, repeats)
            else:
                raise ValueError(f"unknown implementation {impl!r} (implementations: {', '.join(IMPLS)})")
        except Exception as error:  # a peer that fails must not lose the other rows
            new = [{"impl": impl, "skipped": f"failed: {type(error).__name__}: {error}"}]
        elapsed = time.perf_counter() - started
        for row in new:
            row = {**base, **row}
            if "skipped" not in row:
                row["truncated"] = (not row["completed"]) and row["steps"] < scene.step_limit()
            rows.append(row)
            cost = row.get("us_per_agent_step")
            print(f"  -> {row['impl']}{' (' + row['driver'] + ')' if row.get('driver') else ''}: "
                  + (f"{cost:.3f} us/agent-step, arrived {row['arrived']}/{scene.n} in {row['steps']} steps, "
                     f"overlaps {row['overlaps']}" if cost is not None else row.get("skipped", "")),
                  file=sys.stderr, flush=True)
        print(f"  ({elapsed:.1f} s)", file=sys.stderr, flush=True)
    _add_ratios(rows)
    return rows


def _add_ratios(rows: list) -> None:
    """ratio_to_pyrvo: cost / pyrvo-orca's cost on the same scene and size."""
    ref = {(r["scene"], r["n"]): r["us_per_agent_step"] for r in rows
           if r.get("impl") == "pyrvo-orca" and r.get("us_per_agent_step")}
    for r in rows:
        base = ref.get((r["scene"], r["n"]))
        cost = r.get("us_per_agent_step")
        r["ratio_to_pyrvo"] = (cost / base) if (base and cost is not None) else None


def parse_list(text: str, allowed: Optional[Iterable[str]] = None) -> list:
    items = [t.strip() for t in text.split(",") if t.strip()]
    if allowed is not None:
        allowed = list(allowed)
        bad = [t for t in items if t not in allowed]
        if bad:
            raise ValueError(f"unknown {', '.join(bad)} (choose from {', '.join(allowed)})")
    return items


def main_bench(args: Any, argv: Sequence[str]) -> int:
    """The body of `vofleet bench` (python/vofleet/cli.py parses the arguments)."""
    if args.render:
        # The report and the plot again from the JSON of an earlier run (nothing is measured).
        data = json.loads(Path(args.render).read_text())
        md = Path(args.out_md) if args.out_md else None
        for path in write_outputs(data["rows"], data["command"], float(data.get("seconds", float("nan"))), md, None,
                                  Path(args.plot) if args.plot else None, machine=data["machine"]):
            print(f"wrote {path}")
        return 0
    impls = parse_list(args.impls, IMPLS)
    scenes = scenes_for(parse_list(args.scenes, SCENES), [int(s) for s in parse_list(args.sizes)],
                        args.crowd_n, args.seed, parse_list(args.reciprocity, _core.Reciprocity.__members__))
    exe = None
    if "vofleet-planner" in impls or "vofleet-step" in impls:
        if args.build_cpp and not args.cpp_bench:
            # Always (incrementally): an executable left from earlier sources would time old code.
            print("building benchmarks/vofleet_bench ...", file=sys.stderr, flush=True)
            exe = build_cpp_bench()
        else:
            exe = find_cpp_bench(args.cpp_bench)
            root = checkout_root()
            stale = newer_sources(exe, root) if exe is not None and root is not None else []
            if stale:
                print(f"warning: {exe} is older than {len(stale)} source file(s) of this checkout "
                      f"({stale[0]}, ...): its rows time older code; --build-cpp rebuilds it", file=sys.stderr)
        if exe is None:
            print("note: benchmarks/vofleet_bench not found (use --build-cpp or --cpp-bench): no "
                  "vofleet-planner rows and no C++ loop", file=sys.stderr)
    if "vofleet-step" not in impls and "vofleet-planner" in impls:
        impls.append("vofleet-step")  # the planner rows come from the same C++ run
    started = time.perf_counter()
    rows = run_benchmark(scenes, impls, repeats=args.repeats, budget_s=args.budget_s, cpp_bench=exe)
    if "vofleet-planner" not in impls:
        rows = [r for r in rows if r.get("impl") != "vofleet-planner"]
    seconds = time.perf_counter() - started
    command = "vofleet bench " + " ".join(argv)
    md = Path(args.out_md) if args.out_md else None
    plot = Path(args.plot) if args.plot else None
    for path in write_outputs(rows, command.strip(), seconds, md, Path(args.json) if args.json else None, plot):
        print(f"wrote {path}")
    print(markdown(rows, machine_description(), command.strip(), seconds))
    return 0
