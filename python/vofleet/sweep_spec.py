"""The ``sweep:`` section of a scenario file, checked: what a seeded sweep varies and by how much.

Its keys are :data:`vofleet.schema.SWEEP_KEYS`. :func:`vofleet.scenario.load_scenario` checks
the section of every file; :mod:`vofleet.sweep` draws the runs' variants from it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .reader import Reader, ScenarioError, describe
from .schema import SWEEP_KEYS, sweep_bound

__all__ = ["SweepSpec"]


@dataclass(frozen=True)
class SweepSpec:
    """A validated ``sweep:`` section; an empty one varies nothing."""

    ranges: dict[str, tuple[float, float]]
    jitters: dict[str, float]

    @staticmethod
    def parse(section: Any, source: str) -> "SweepSpec":
        reader = Reader()
        ranges: dict[str, tuple[float, float]] = {}
        jitters: dict[str, float] = {}
        if section is not None:
            m = reader.mapping(section, "sweep")
            if m is not None:
                reader.known_keys(m, "sweep", SWEEP_KEYS)
                for key, (kind, _unit, _doc) in SWEEP_KEYS.items():
                    if key not in m:
                        continue
                    path = f"sweep.{key}"
                    if kind == "jitter":
                        value = reader.number(m[key], path, "non_negative", bound=sweep_bound(_unit))
                        if value is not None:
                            jitters[key] = value
                        continue
                    pair = m[key]
                    if not isinstance(pair, list) or len(pair) != 2:
                        reader.error(path, f"must be a range [low, high], got {describe(pair)}")
                        continue
                    check = "positive" if key == "formation_distance_m" else (
                        "non_negative" if key == "human_speed_mps" else "")
                    bound = sweep_bound(_unit)
                    lo = reader.number(pair[0], f"{path}[0]", check, bound=bound)
                    hi = reader.number(pair[1], f"{path}[1]", check, bound=bound)
                    if lo is not None and hi is not None:
                        if lo > hi:
                            reader.error(path, f"low must not exceed high, got [{pair[0]}, {pair[1]}]")
                        else:
                            ranges[key] = (lo, hi)
        if reader.problems:
            raise ScenarioError(source, reader.problems)
        return SweepSpec(ranges, jitters)
