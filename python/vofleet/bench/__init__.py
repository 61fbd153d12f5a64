"""`vofleet bench`: vofleet beside ORCA, HRVO and a NumPy sampling VO on the same scenes.

Scenes (defined once, in :mod:`vofleet.bench.scenes`; the C++ timing executable reads them from
a scene file):

- ``circle``: the dense differential-drive Circle. N robots of radius r = 0.3 m on a circle of
  radius R = max(4, 1.2 N 2r / pi) swap to their antipodes at 1 m/s, dt = 0.1 s.
- ``circle-rvo``: RVO2's classic Circle (250 agents of radius 1.5 m on a circle of 200 m, 2 m/s,
  neighbour distance 15 m), at dt = 0.1 s.
- ``crowd``: N robots cross a square between random starts and goals (seeded) while humans walk
  straight across it at constant velocity, not avoiding anyone.
- the dense families (:mod:`vofleet.bench.families`, sized like the Circle, up to 1000 robots):
  ``swap2`` and ``swap4`` (square blocks swapping places through each other from 2 and 4
  directions), ``cross90`` and ``cross45`` (two blocks whose paths cross), ``corridor``
  (counter-flow between walls 4 m apart), ``doorway`` (both ways through a door 2.2 m wide) and
  ``shuffle`` (a packed grid in which every robot drives to another cell).

Every scene runs with vofleet's defaults but for what a scene sets (radius, speeds, 400 samples,
10 neighbours, the Pure Pursuit look-ahead) and its seeded symmetry breaking (speed_spread 0.05).

Implementations (rows of the table, column ``impl``):

- ``vofleet-planner``: the VO planner alone, per robot-step, timed in C++ by the executable
  ``benchmarks/vofleet_bench`` (it replays every planner call of every step; see its source);
- ``vofleet-step``: the whole world step (neighbour search, Pure Pursuit, detours, planner,
  integration, FCL collision check) driven three ways (column ``driver``): ``cpp`` a plain C++
  loop (the executable), ``python-step`` one Python call per step, ``python-run`` one Python
  call for the whole run; the binding's own cost of a call is measured apart (``step(0)``);
- ``pyrvo-orca``: RVO2's ORCA (PyPI pyrvo), holonomic agents, do_step timed alone;
- ``navground-orca``, ``navground-hrvo``: navground's behaviours with two-wheeled
  differential-drive agents, world.update timed alone;
- ``numpy``: a vectorised NumPy sampling VO with the same samples S and neighbours K, written
  here (:mod:`vofleet.bench.numpy_vo`; its VO part is timed; its neighbour search and
  integration are not).

Every implementation's overlaps and minimum distance come from the same ground truth, vofleet's
FCL collision world. pyrvo and navground are optional (``pip install vofleet[bench]``); a
missing one is reported and skipped. Nothing here is a test: the numbers are measured, printed,
written, never asserted.

The modules: :mod:`~vofleet.bench.scenes`, :mod:`~vofleet.bench.runners` (the Python-driven
implementations, timed by one loop, and the ground truth), :mod:`~vofleet.bench.numpy_vo`,
:mod:`~vofleet.bench.cpp` (finding, building and running the C++ executable),
:mod:`~vofleet.bench.report` (Markdown, JSON, plot) and :mod:`~vofleet.bench.main` (every
implementation on every scene, and the body of `vofleet bench`). Their public names are
re-exported here.
"""

from __future__ import annotations

from .cpp import build_cpp_bench, checkout_root, find_cpp_bench, newer_sources, run_vofleet_cpp
from .main import IMPLS, available_peers, main_bench, parse_list, run_benchmark
from .numpy_vo import NumpyVo
from .report import machine_description, markdown, overlaps_cell, plot_cost, write_outputs
from .runners import Outcome, binding_cost_us, run_navground, run_numpy, run_pyrvo, run_vofleet_python
from .families import FAMILIES, family_scene
from .scenes import (ARRIVAL_FACTOR, FAMILY_MAX_N, GOAL_TOLERANCE_M, SCENES, SPEED_SPREAD, STANDING_SPEED_MPS, Scene,
                     circle_scene, crowd_scene, dataclass_row, rvo_circle_scene, scenes_for, static_obstacles,
                     world_config, write_scene_file)

__all__ = ["Scene", "circle_scene", "rvo_circle_scene", "crowd_scene", "family_scene", "FAMILIES", "run_benchmark",
           "IMPLS", "FAMILY_MAX_N", "static_obstacles",
           # and the other public names of its modules, vofleet.bench.NAME as when bench was one module
           "SCENES", "GOAL_TOLERANCE_M", "ARRIVAL_FACTOR", "SPEED_SPREAD", "STANDING_SPEED_MPS", "world_config",
           "write_scene_file", "scenes_for", "dataclass_row", "Outcome", "run_vofleet_python", "binding_cost_us",
           "run_pyrvo", "run_navground", "run_numpy", "NumpyVo", "find_cpp_bench", "checkout_root", "newer_sources",
           "build_cpp_bench", "run_vofleet_cpp", "available_peers", "parse_list", "main_bench",
           "machine_description", "markdown", "overlaps_cell", "plot_cost", "write_outputs"]
