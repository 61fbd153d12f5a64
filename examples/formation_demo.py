"""A leader and two followers in a V drive 12 m along +x past a box while a human walks across
their path, built with the Python API alone (no scenario file), run, and plotted.
Its C++ twin is formation_demo.cpp.

    python examples/formation_demo.py [OUT_DIR]
"""

from __future__ import annotations

import sys
from pathlib import Path

import vofleet as vf
from vofleet.plots import plot_snapshots
from vofleet.results import RunResult
from vofleet.scenario import Scenario


def build_world() -> vf.WorldConfig:
    world = vf.WorldConfig(dt_s=0.1, time_limit_s=60.0, linger_s=3.0)
    leader = vf.RobotConfig(name="leader", start=vf.Pose2(x=0.0, y=0.0, theta=0.0),
                            path=[[0.0, 0.0], [12.0, 0.0]])
    robots = [leader]
    for k, slot in enumerate(vf.v_formation(followers=2, distance_m=1.5, angle_rad=0.6)):
        start = vf.slot_position(leader=leader.start, offset=slot)
        follower = vf.RobotConfig(name=f"follower{k + 1}", leader="leader", slot=slot,
                                  start=vf.Pose2(x=float(start[0]), y=float(start[1]), theta=0.0))
        follower.drive.v_max_mps = 0.65
        robots.append(follower)
    world.robots = robots
    world.humans = [vf.HumanConfig(name="walker", start=[7.0, 5.0], velocity=[0.0, -0.4])]
    world.statics = [vf.StaticObstacle.box(center=[4.0, 0.3], length_m=0.6, width_m=0.6, name="crate")]
    return world


def main(out_dir: Path) -> int:
    scenario = Scenario(name="formation_demo", description="built in Python", source="formation_demo.py",
                        world=build_world())
    result: RunResult = scenario.run()
    print(result.table())
    figure = plot_snapshots(result, path=out_dir / "formation_demo_snapshots.png")
    print(f"wrote {figure}")
    ok = result.metrics.completed and result.metrics.collisions.total() == 0
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("out/examples")))
