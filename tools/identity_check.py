#!/usr/bin/env python3
"""Prints a fingerprint of every result vofleet computes, to show a change leaves them equal.

Run it before and after a change that must not change behaviour (a refactoring), with the
same arguments, and compare the two outputs (`diff`): every line must be equal.

- every scenario file (default: scenarios/*.yaml) through `vofleet run FILE --json`: the
  printed table (the timing line left out), the metrics JSON and every recorded time series
  (hashed as the bytes of the float64 / int arrays, so equal means equal bit for bit);
- `vofleet bench` on the Circle, RVO2's Circle and the crowd at small sizes: each row's
  outcomes (arrivals, steps, least distance as a hexadecimal float, overlaps, replay checks),
  timings left out.

The metrics JSON is compared by content, not by layout: keys are sorted and the names of
RunMetrics' C++ fields (`distance_m`, `time_to_target_s`, ...) and those of the older Python
shape (`distance`, `time_to_target`, ...; `reshapes` as the list of events) are read as one, so a
change of the JSON's names alone does not change the fingerprint. Floats are written with float.hex().

Usage: tools/identity_check.py [--vofleet EXE] [--bench-sizes 10,100] [--no-bench] [FILE ...]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import re
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent

#: One name for each metric that one of the JSON shapes spells with its unit (C++ names).
_ALIASES = {
    "distance": "distance_m", "time_to_target": "time_to_target_s", "min_clearance": "min_clearance_m",
    "max_linear_accel": "max_linear_accel_mps2", "max_angular_accel": "max_angular_accel_radps2",
    "dt": "dt_s", "duration": "duration_s", "stalled": "stalled_s", "time": "time_s",
    "corridor_width": "corridor_width_m",
}
#: Keys that say where or when a result was made, not what it is.
_NOT_RESULTS = {"source", "version", "schema", "schema_version"}
#: Bench row keys that are measurements of time, not outcomes.
_TIMING = re.compile(r"(^us_|_us$|_us_|^ms_|_ms$|_ms_|seconds|ratio|repeats|^share|per_call|truncated)")


def canonical(value: Any) -> Any:
    """The JSON value with sorted, unit-suffixed keys, None for non-finite floats, hex floats."""
    if isinstance(value, dict):
        out = {}
        for key, item in value.items():
            if key in _NOT_RESULTS:
                continue
            if key == "reshapes" and isinstance(item, list):  # the older shape: the events, no count
                out["reshape_events"] = canonical(item)
                out["reshapes"] = len(item)
                continue
            out[_ALIASES.get(key, key)] = canonical(item)
        return dict(sorted(out.items()))
    if isinstance(value, list):
        return [canonical(v) for v in value]
    if isinstance(value, float):
        return float(value).hex() if math.isfinite(value) else None
    return value


def without_timings(value: Any) -> Any:
    """A bench row without its measurements of time, at every depth."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if not _TIMING.search(k)}
    return value


def digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()[:16]


def series_digest(scenario_file: Path) -> str:
    """Hash of every array the run records (the recording's robots and humans, in order)."""
    import numpy as np

    import vofleet

    result = vofleet.load_scenario(scenario_file).run()
    h = hashlib.sha256()
    rec = result.recording

    def add(obj: Any, prefix: str) -> None:
        for name in sorted(n for n in dir(obj) if not n.startswith("_")):
            value = getattr(obj, name)
            if callable(value):
                continue
            if isinstance(value, (list, tuple)) and value and not isinstance(value[0], (int, float)):
                for i, item in enumerate(value):
                    add(item, f"{prefix}{name}[{i}].")
                continue
            try:
                array = np.asarray(value)
            except Exception:  # noqa: BLE001 - not an array: left out
                continue
            if array.dtype == object:
                continue
            h.update(f"{prefix}{name}:{array.dtype.str}:{array.shape}".encode())
            h.update(np.ascontiguousarray(array).tobytes())

    add(rec, "")
    return h.hexdigest()[:16]


def run_scenarios(vofleet_exe: str, files: list[Path], tmp: Path) -> list[str]:
    lines = []
    for f in files:
        out_json = tmp / f"{f.stem}.json"
        proc = subprocess.run([vofleet_exe, "run", str(f), "--json", str(out_json)], capture_output=True,
                              text=True, check=False)
        table = "\n".join(line for line in proc.stdout.splitlines()
                          if not line.startswith("(simulated") and not line.startswith("wrote "))
        metrics = canonical(json.loads(out_json.read_text())) if out_json.exists() else None
        m = metrics or {}
        lines.append(f"run {f.name}: exit {proc.returncode} table {digest(table.encode())} "
                     f"metrics {digest(json.dumps(metrics, sort_keys=True).encode())} "
                     f"series {series_digest(f)} steps {m.get('steps')} state {m.get('state')} "
                     f"min_clearance {m.get('min_clearance_m')}")
    return lines


def run_bench(vofleet_exe: str, sizes: str, tmp: Path) -> list[str]:
    out = tmp / "bench.json"
    cmd = [vofleet_exe, "bench", "--scenes", "circle,circle-rvo,crowd", "--sizes", sizes, "--crowd-n", "50",
           "--impls", "vofleet-planner,vofleet-step", "--repeats", "1", "--build-cpp", "--json", str(out),
           # A budget of 8 hours: a run cut short on a busy machine would change the outcomes.
           "--budget-s", "3e4",
           "--out-md", str(tmp / "bench.md"), "--plot", str(tmp / "bench.png")]
    subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
    lines = []
    for row in json.loads(out.read_text())["rows"]:
        kept = without_timings(row)
        head = f"bench {row['scene']} n={row['n']} {row['impl']} {row.get('driver', '-')}"
        lines.append(head + ": " + json.dumps(canonical(kept), sort_keys=True))
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="*", type=Path, help="scenario files (default: scenarios/*.yaml)")
    parser.add_argument("--vofleet", default=str(Path(sys.executable).with_name("vofleet")),
                        help="the vofleet command (default: beside this Python)")
    parser.add_argument("--bench-sizes", default="10,100", help="Circle sizes of the bench (default: 10,100)")
    parser.add_argument("--no-bench", action="store_true", help="scenario files only")
    args = parser.parse_args()
    files = args.files or sorted((ROOT / "scenarios").glob("*.yaml"))
    with tempfile.TemporaryDirectory() as tmp:
        lines = run_scenarios(args.vofleet, files, Path(tmp))
        if not args.no_bench:
            lines += run_bench(args.vofleet, args.bench_sizes, Path(tmp))
    for line in lines:
        print(line)
    print(f"all: {digest(chr(10).join(lines).encode())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
