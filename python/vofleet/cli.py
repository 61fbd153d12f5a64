"""The `vofleet` command line: run a scenario, reproduce the paper, validate files."""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import time
from pathlib import Path
from typing import Any, Callable, Optional, Sequence

from . import _core

EXIT_BAD_INPUT = 2


def _scenarios_dir() -> Path:
    """The scenarios/ folder of a source checkout, or the current directory's."""
    here = Path(__file__).resolve()
    for parent in [Path.cwd(), *here.parents]:
        candidate = parent / "scenarios"
        if (candidate / "paper_0deg.yaml").is_file():
            return candidate
    return Path.cwd() / "scenarios"


def _eprint(*args: object) -> None:
    print(*args, file=sys.stderr, flush=True)


def _frame_progress(label: str) -> Optional[Callable[[int, int], None]]:
    """A one-line progress counter for animation frames, on a terminal only."""
    if not sys.stderr.isatty():
        return None

    def report(done: int, total: int) -> None:
        end = "\n" if done == total else ""
        print(f"\r{label}: frame {done}/{total}", end=end, file=sys.stderr, flush=True)

    return report


class _RunProgress:
    """A one-line counter of simulated time on stderr, shown once a run has taken a second."""

    def __init__(self, label: str) -> None:
        self.label = label
        self.started = time.perf_counter()
        self.shown = False

    def __call__(self, time_s: float, limit_s: float) -> None:
        if time.perf_counter() - self.started > 1.0:
            self.shown = True
            print(f"\r{self.label}: {time_s:.1f} of at most {limit_s:.1f} s simulated", end="", file=sys.stderr,
                  flush=True)

    def close(self) -> None:
        if self.shown:
            print(file=sys.stderr, flush=True)


def _check_animation_format(args: argparse.Namespace) -> None:
    if args.animation_format == "mp4" and not (args.no_figures or args.no_animation) and not shutil.which("ffmpeg"):
        raise _BadInput("--animation-format mp4 needs ffmpeg on the PATH (apt-get install ffmpeg); "
                        "gif needs nothing more")


def _cmd_run(args: argparse.Namespace) -> int:
    from .scenario import load_scenario

    _check_animation_format(args)
    if args.sweep_run is not None:
        from .sweep import variant_scenario

        if args.sweep_run < 0:
            raise _BadInput(f"--sweep-run: must be >= 0, got {args.sweep_run}")
        scenario, drawn = variant_scenario(args.scenario, args.seed, args.sweep_run)
        print(f"sweep run {args.sweep_run} of seed {args.seed}: {json.dumps(drawn)}")
    else:
        scenario = load_scenario(args.scenario)
    if args.no_avoidance:
        scenario = scenario.without_avoidance()
    if args.cones is not None and args.cones not in scenario.robot_names:
        raise _BadInput(f"--cones: no robot called {args.cones!r} in {args.scenario} "
                        f"(robots: {', '.join(scenario.robot_names)})")
    if args.max_steps is not None and args.max_steps < 0:
        raise _BadInput(f"--max-steps: must be >= 0, got {args.max_steps}")
    started = time.perf_counter()
    progress = _RunProgress(scenario.name) if sys.stderr.isatty() else None
    try:
        result = scenario.run(progress=progress, max_steps=args.max_steps)
    finally:
        if progress is not None:
            progress.close()
    elapsed = time.perf_counter() - started
    print(result.table())
    print(f"(simulated {result.metrics.duration_s:.1f} s in {elapsed:.3f} s of computing)")
    if args.json:
        result.write_json(args.json)
        print(f"wrote {args.json}")
    out = Path(args.out) if args.out else None
    if out is not None:
        suffix = "_no_avoidance" if args.no_avoidance else ""
        path = result.write_json(out / f"{scenario.name}{suffix}.json")
        print(f"wrote {path}")
        if not args.no_figures:
            from .plots import write_figures

            _eprint(f"{scenario.name}: drawing figures{'' if args.no_animation else ' and the animation'} ...")
            for p in write_figures(result, out, animation=not args.no_animation, cones=args.cones,
                                   animation_format=args.animation_format,
                                   progress=_frame_progress(f"{scenario.name} animation")):
                print(f"wrote {p}")
    return 0


def _cmd_paper(args: argparse.Namespace) -> int:
    from .plots import plot_formation_error_comparison, write_figures
    from .report import formation_aware_scenarios, paper_scenarios, render_report
    from .scenario import load_scenario

    _check_animation_format(args)
    directory = Path(args.scenarios) if args.scenarios else _scenarios_dir()
    files = paper_scenarios(directory)
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        raise _BadInput(f"paper scenario files not found: {', '.join(missing)} (use --scenarios DIR)")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results, controls, figures = [], [], {}
    for k, path in enumerate(files, 1):
        scenario = load_scenario(path)
        _eprint(f"[{k}/{len(files)}] {scenario.name}: running ...")
        result = scenario.run()
        result.write_json(out / f"{scenario.name}.json")
        control = scenario.without_avoidance().run(record=False)
        control.write_json(out / f"{scenario.name}_no_avoidance.json")
        results.append(result)
        controls.append(control)
        if not args.no_figures:
            _eprint(f"[{k}/{len(files)}] {scenario.name}: drawing figures"
                    f"{'' if args.no_animation else ' and the animation'} ...")
            figures[scenario.name] = write_figures(result, out, animation=not args.no_animation,
                                                   cones=args.cones, animation_format=args.animation_format,
                                                   progress=_frame_progress(f"{scenario.name} animation"))
    pairs = []
    for k, (result, path) in enumerate(zip(results, formation_aware_scenarios(directory)), 1):
        if not path.is_file():
            continue  # a folder of the paper files alone: no formation-aware section
        scenario = load_scenario(path)
        _eprint(f"[{k}/{len(files)}] {scenario.name}: running ...")
        aware = scenario.run()
        aware.write_json(out / f"{scenario.name}.json")
        pairs.append((result, aware))
        if not args.no_figures:
            figures[scenario.name] = [plot_formation_error_comparison(
                result, aware, out / f"{scenario.name}_formation_error.png")]
    command = "vofleet paper " + " ".join(sys.argv[2:]) if len(sys.argv) > 1 else "vofleet paper"
    report = render_report(results, controls, figures, out, command.strip(), _core.__version__, pairs)
    from .files import write_atomic

    report_path = write_atomic(out / "REPORT.md", report)
    print(report)
    _eprint(f"wrote {report_path} and the figures in {out}/")
    return 0


def _sweep_progress(total: int, name: str) -> tuple[Any, Callable[[int, int, int], None]]:
    """A progress bar on stderr (off when not a terminal) and the sweep's progress callback."""
    bar = None
    try:
        from tqdm import tqdm

        bar = tqdm(total=total, unit="run", desc=name, file=sys.stderr, disable=None)
    except ImportError:  # pragma: no cover - tqdm is a dependency
        pass

    def progress(done: int, failed: int, total: int) -> None:
        if bar is not None:
            bar.n = done
            bar.total = total
            bar.set_postfix(failed=failed, refresh=False)
            bar.refresh()

    return bar, progress


def _cmd_sweep(args: argparse.Namespace) -> int:
    from .sweep import format_summary, plot_summary, run_sweep, summarise, timed

    if args.runs < 1:
        raise _BadInput(f"--runs: must be >= 1, got {args.runs}")
    if args.workers is not None and args.workers < 1:
        raise _BadInput(f"--workers: must be >= 1, got {args.workers}")
    name = Path(args.scenario).stem
    out = Path(args.out) if args.out else Path("out") / "sweeps" / f"{name}_seed{args.seed}_n{args.runs}.jsonl"
    bar, progress = _sweep_progress(args.runs, name)
    try:
        rows, seconds = timed(lambda: run_sweep(args.scenario, args.runs, args.seed, out, workers=args.workers,
                                                scheduler=args.scheduler, progress=progress))
    finally:
        if bar is not None:
            bar.close()
    summary = summarise(rows)
    workers = f"scheduler {args.scheduler}" if args.scheduler else f"{args.workers or os.cpu_count()} workers"
    print(format_summary(summary, f"{name} (seed {args.seed})"))
    print(f"  took {seconds:.1f} s with {workers}; rows in {out}")
    figure = plot_summary(rows, out.with_suffix(".png"), name)
    print(f"  figure: {figure}")
    return 0


def _cmd_noise_sweep(args: argparse.Namespace) -> int:
    from .noise_sweep import SETTINGS, noise_table, plot_noise_sweep, run_noise_sweep, write_summary
    from .sweep import timed

    if args.runs < 1:
        raise _BadInput(f"--runs: must be >= 1, got {args.runs}")
    if args.workers is not None and args.workers < 1:
        raise _BadInput(f"--workers: must be >= 1, got {args.workers}")
    try:
        levels = [float(x) for x in args.levels.split(",") if x.strip()]
    except ValueError:
        raise _BadInput(f"--levels: must be comma-separated numbers (m), got {args.levels!r}") from None
    if not levels or any(not (x >= 0 and x < float("inf")) for x in levels):
        raise _BadInput(f"--levels: must be finite numbers >= 0 (m), got {args.levels!r}")
    if not (args.velocity_ratio >= 0 and args.velocity_ratio < float("inf")):
        raise _BadInput(f"--velocity-ratio: must be a finite number >= 0 (1/s), got {args.velocity_ratio}")
    name = Path(args.scenario).stem
    out = Path(args.out) if args.out else Path("out") / "noise" / f"{name}_seed{args.seed}_n{args.runs}"
    bar, progress = _sweep_progress(args.runs * len(levels) * len(SETTINGS), name)
    offsets: dict[str, int] = {}

    def report(setting: str, done: int, failed: int, total: int) -> None:
        offsets.setdefault(setting, len(offsets) * total)
        progress(offsets[setting] + done, failed, total * len(levels) * len(SETTINGS))

    try:
        results, seconds = timed(lambda: run_noise_sweep(args.scenario, levels, args.runs, args.seed, out,
                                                         velocity_ratio=args.velocity_ratio, workers=args.workers,
                                                         progress=report))
    finally:
        if bar is not None:
            bar.close()
    header = {"scenario": str(Path(args.scenario).resolve()), "levels": levels, "runs": args.runs,
              "seed": args.seed, "velocity_ratio": args.velocity_ratio}
    table = write_summary(results, out, header)
    print(f"{name}: noise sweep, {args.runs} runs per level and setting (seed {args.seed}), "
          f"sigma_v = {args.velocity_ratio:g} * sigma_p per s")
    print(noise_table(results))
    print(f"  took {seconds:.1f} s with {args.workers or os.cpu_count()} workers; table in {table}")
    print(f"  figure: {plot_noise_sweep(results, out / 'noise_sweep.png', name)}")
    return 0


def _cmd_validate(args: argparse.Namespace) -> int:
    from .scenario import ScenarioError, load_scenario

    failed = 0
    for path in args.scenarios:
        try:
            scenario = load_scenario(path)
        except ScenarioError as error:
            failed += 1
            for line in error.lines():
                _eprint(line)
            continue
        w = scenario.world
        print(f"{path}: ok ({len(w.robots)} robots, {len(w.humans)} humans, {len(w.statics)} obstacles)")
    return EXIT_BAD_INPUT if failed else 0


def _cmd_schema(args: argparse.Namespace) -> int:
    from .schema import markdown

    text = markdown()
    if args.out:
        from .files import write_atomic

        write_atomic(args.out, text + "\n")
        print(f"wrote {args.out}")
    else:
        print(text)
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from .bench import main_bench

    try:
        return main_bench(args, sys.argv[2:] if len(sys.argv) > 1 and sys.argv[1] == "bench" else [])
    except ValueError as error:
        raise _BadInput(str(error)) from error


class _BadInput(Exception):
    """A wrong command-line value: one line, exit code 2."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="vofleet",
        description="Leader-follower formations of differential-drive robots with Velocity Obstacle "
                    "avoidance. Units are SI (m, s, rad) unless a name says otherwise (_deg).",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    parser.add_argument("--version", action="version", version=f"vofleet {_core.__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    run = sub.add_parser("run", help="run one scenario file and print its Table II",
                         formatter_class=argparse.ArgumentDefaultsHelpFormatter,
                         description="Runs one scenario to its end (every path follower at its goal plus "
                                     "linger_s, or time_limit_s) and prints the paper's Table II for it: mean "
                                     "v (m/s), mean w (rad/s), distance (m), time to target (s), formation "
                                     "error (m), collisions (FCL contact episodes).")
    run.add_argument("scenario", help="scenario YAML file (see docs/scenarios.md)")
    run.add_argument("--out", metavar="DIR", help="write <name>.json and the figures into DIR")
    run.add_argument("--json", metavar="FILE", help="write the metrics JSON to FILE")
    run.add_argument("--no-figures", action="store_true", help="with --out: write the JSON only")
    run.add_argument("--no-animation", action="store_true", help="with --out: skip the GIF")
    run.add_argument("--no-avoidance", action="store_true",
                     help="send the preferred commands to the wheels unfiltered (no VO, no detours)")
    run.add_argument("--cones", metavar="ROBOT", help="draw this robot's VO cones in the animation")
    run.add_argument("--animation-format", choices=("gif", "mp4"), default="gif",
                     help="mp4 needs ffmpeg on the PATH")
    run.add_argument("--sweep-run", metavar="K", type=int, default=None,
                     help="replay run K of `vofleet sweep SCENARIO --seed S` (the scenario's sweep: section)")
    run.add_argument("--seed", metavar="S", type=int, default=0, help="with --sweep-run: the sweep's seed")
    run.add_argument("--max-steps", metavar="N", type=int, default=None,
                     help="stop after N control periods (dt_s each) at the latest, for a quick look; the "
                          "state is then 'running' if the run had not ended (default: run to the end)")
    run.set_defaults(func=_cmd_run)

    paper = sub.add_parser("paper", help="reproduce the paper's three scenarios and write REPORT.md",
                           formatter_class=argparse.ArgumentDefaultsHelpFormatter,
                           description="Runs scenarios/paper_0deg.yaml, paper_m45deg.yaml and paper_m90deg.yaml, "
                                       "each also without avoidance (to show the obstacles matter), writes "
                                       "their JSON, figures and animations, and REPORT.md with Tables II-IV "
                                       "beside ours; with the paper_*_formation_aware.yaml files beside them, "
                                       "also those, compared with the originals (formation error, leader time, "
                                       "collisions) and a formation-error figure of each pair.")
    paper.add_argument("--out", metavar="DIR", default="out/paper", help="output directory")
    paper.add_argument("--scenarios", metavar="DIR", help="folder with the paper_*.yaml files "
                       "(default: the checkout's scenarios/)")
    paper.add_argument("--no-figures", action="store_true", help="write the report and JSON only")
    paper.add_argument("--no-animation", action="store_true", help="skip the GIFs")
    paper.add_argument("--cones", metavar="ROBOT", default=None, help="draw this robot's VO cones in the animations")
    paper.add_argument("--animation-format", choices=("gif", "mp4"), default="gif",
                       help="mp4 needs ffmpeg on the PATH")
    paper.set_defaults(func=_cmd_paper)

    sweep = sub.add_parser("sweep", help="many seeded variants of a scenario, on a process pool or Dask",
                           formatter_class=argparse.ArgumentDefaultsHelpFormatter,
                           description="Runs N randomised variants of SCENARIO (its sweep: section says what "
                                       "varies: human speeds m/s and directions deg, starts m, obstacle "
                                       "positions m, the V's distance m and angle deg). Run k's generator is "
                                       "SeedSequence(S).spawn(N)[k]: replay it with `vofleet run SCENARIO "
                                       "--sweep-run k --seed S`. Each finished run is appended to --out at once "
                                       "(JSON Lines); the same command again skips the runs already there.")
    sweep.add_argument("scenario", help="scenario YAML file with a sweep: section")
    sweep.add_argument("--runs", metavar="N", type=int, required=True, help="number of runs")
    sweep.add_argument("--seed", metavar="S", type=int, default=0, help="the sweep's seed")
    sweep.add_argument("--workers", metavar="W", type=int, default=None,
                       help="local processes (default: one per core)")
    sweep.add_argument("--scheduler", metavar="ADDRESS", default=None,
                       help="a Dask scheduler, tcp://HOST:PORT, instead of the local pool")
    sweep.add_argument("--out", metavar="FILE", default=None,
                       help="JSON Lines output (default: out/sweeps/<scenario>_seed<S>_n<N>.jsonl); "
                            "the summary figure goes beside it")
    sweep.set_defaults(func=_cmd_sweep)

    noise = sub.add_parser("noise-sweep", help="the seeded sweep at several sensing noise levels, with and "
                           "without inflated cones: a table and a figure",
                           description="Runs N variants of SCENARIO (its sweep: section) at each noise level, "
                                       "once with plain cones and once with the planner told the noise (its "
                                       "cones inflated by k (sigma_p + sigma_v horizon / 2)); the same scenes "
                                       "and noise seeds at every level. Writes OUT/level<s>_<plain|inflated>"
                                       ".jsonl (resumed when started again), summary.md, summary.json and "
                                       "noise_sweep.png.")
    noise.add_argument("scenario", help="scenario YAML file with a sweep: section")
    noise.add_argument("--levels", default="0,0.05,0.1,0.2",
                       help="position noise sigma_p of each level (m), comma-separated (default: %(default)s)")
    noise.add_argument("--velocity-ratio", type=float, default=0.5,
                       help="velocity noise sigma_v = RATIO * sigma_p (1/s; default: %(default)s)")
    noise.add_argument("--runs", metavar="N", type=int, required=True, help="runs per level and setting")
    noise.add_argument("--seed", metavar="S", type=int, default=0, help="the sweep's seed")
    noise.add_argument("--workers", metavar="W", type=int, default=None,
                       help="worker processes (default: the number of CPUs)")
    noise.add_argument("--out", metavar="DIR", default=None,
                       help="output folder (default: out/noise/<scenario>_seed<S>_n<N>)")
    noise.set_defaults(func=_cmd_noise_sweep)

    validate = sub.add_parser("validate", help="check scenario files without running them",
                              formatter_class=argparse.ArgumentDefaultsHelpFormatter,
                              description="Checks each file; prints one line per problem (file: field: what is "
                                          "wrong) and exits with 2 if any file is wrong.")
    validate.add_argument("scenarios", nargs="+", metavar="SCENARIO", help="scenario YAML files")
    validate.set_defaults(func=_cmd_validate)

    schema = sub.add_parser("schema", help="print the scenario format (Markdown) with units and defaults",
                            formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    schema.add_argument("--out", metavar="FILE", help="write it to FILE instead")
    schema.set_defaults(func=_cmd_schema)

    from .bench import scenes as bench_scenes

    bench = sub.add_parser("bench", help="time vofleet beside ORCA, HRVO and a NumPy VO; write BENCHMARKS.md",
                           formatter_class=argparse.ArgumentDefaultsHelpFormatter,
                           description="Runs the Circle swap, RVO2's sparse Circle, a random crossing crowd "
                                       "with humans and the dense scene families (groups swapping in 2 and 4 "
                                       "directions, flows crossing at 90 and 45 degrees, counter-flow in a "
                                       "corridor, both ways through a doorway, a shuffled grid) for vofleet (planner alone and whole step), pyrvo's ORCA, "
                                       "navground's ORCA and HRVO (pip install vofleet[bench]) and a NumPy "
                                       "sampling VO; prints and writes the cost per agent-step (us), steps to "
                                       "completion, minimum distance and overlaps (FCL). Timings are measured, "
                                       "never asserted.")
    bench.add_argument("--scenes", default=",".join(bench_scenes.SCENES),
                       help="comma-separated: " + ", ".join(bench_scenes.SCENES))
    bench.add_argument("--sizes", default="10,100,1000,10000",
                       help="robots N of the Circle and the families (rounded to whole groups; families up to "
                            f"{bench_scenes.FAMILY_MAX_N}), comma-separated")
    bench.add_argument("--reciprocity", default="vo",
                       help="vofleet's vo.reciprocity modes to run each scene with, comma-separated: vo, rvo, "
                            "hrvo (peers run once, on the first)")
    bench.add_argument("--crowd-n", type=int, default=100, help="robots of the crowd scene (humans: n/5)")
    bench.add_argument("--impls", default="vofleet-planner,vofleet-step,pyrvo-orca,navground-orca,navground-hrvo,numpy",
                       help="comma-separated implementations")
    bench.add_argument("--repeats", type=int, default=3, help="timed repeats of each run (median)")
    bench.add_argument("--budget-s", type=float, default=120.0,
                       help="wall-time budget of one run (s): a run still going then is cut short (trunc)")
    bench.add_argument("--seed", type=int, default=1, help="seed of the crowd and shuffle scenes")
    bench.add_argument("--cpp-bench", metavar="EXE", help="benchmarks/vofleet_bench (default: build/bench/...)")
    bench.add_argument("--build-cpp", action="store_true",
                       help="build benchmarks/vofleet_bench from this checkout into build/bench (cmake, Release; "
                       "incremental, every run) and use it")
    bench.add_argument("--json", metavar="FILE", help="write one JSON row per measurement to FILE")
    bench.add_argument("--render", metavar="JSON", help="measure nothing: write the report and the plot again "
                       "from the --json FILE of an earlier run")
    bench.add_argument("--out-md", metavar="FILE", default="BENCHMARKS.md", help="the Markdown report")
    bench.add_argument("--plot", metavar="PNG", default="docs/benchmarks.png",
                       help="log-log plot of cost per agent-step against N")
    bench.set_defaults(func=_cmd_bench)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    from .scenario import ScenarioError

    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except ScenarioError as error:
        for line in error.lines():
            _eprint(line)
        return EXIT_BAD_INPUT
    except (_BadInput, _core.ConfigError) as error:
        _eprint(f"vofleet {args.command}: {error}")
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        _eprint("interrupted")
        return 130


if __name__ == "__main__":
    sys.exit(main())
