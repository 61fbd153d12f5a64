"""Loads a paper scenario, changes one parameter in a loop, and compares the metrics:
the VO horizon (s) against collisions, the leader's time to target and the formation error.

    python examples/parameter_loop.py [SCENARIO]
"""

from __future__ import annotations

import copy
import sys
from pathlib import Path

from vofleet.scenario import Scenario, load_scenario

HORIZONS_S = (1.5, 2.0, 3.0, 4.0)


def with_horizon(scenario: Scenario, horizon_s: float) -> Scenario:
    world = copy.deepcopy(scenario.world)
    robots = list(world.robots)
    for robot in robots:
        robot.vo.horizon_s = horizon_s
    world.robots = robots
    return Scenario(f"{scenario.name}@{horizon_s}s", scenario.description, scenario.source, world)


def main(path: Path) -> int:
    base = load_scenario(path)
    print(f"{base.name}: VO horizon against the results")
    print(f"{'horizon (s)':>12} {'collisions':>10} {'leader time (s)':>16} {'formation error, mean (m)':>26}")
    for horizon in HORIZONS_S:
        run = with_horizon(base, horizon).run(record=False).to_dict()
        leader = next(r for r in run["robots"] if r["role"] == "leader")
        errors = [r["formation_error"]["mean"] for r in run["robots"] if r["formation_error"]]
        time = f"{leader['time_to_target_s']:.1f}" if leader["time_to_target_s"] is not None else "not reached"
        print(f"{horizon:>12.1f} {run['collisions']['total']:>10d} {time:>16} "
              f"{sum(errors) / len(errors):>26.3f}")
    return 0


if __name__ == "__main__":
    default = Path(__file__).resolve().parent.parent / "scenarios" / "paper_0deg.yaml"
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else default))
