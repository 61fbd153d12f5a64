"""vofleet: leader-follower formations of differential-drive robots with Velocity Obstacle
avoidance.

The algorithms live in the C++ core, bound as :mod:`vofleet._core`; everything of it is
re-exported here. Python adds what is Python's job: scenario files (:mod:`vofleet.scenario`,
their format in :mod:`vofleet.schema`), runs and their results (:mod:`vofleet.results`), and,
imported when first used (they need matplotlib or a process pool), :mod:`vofleet.plots`,
:mod:`vofleet.report`, :mod:`vofleet.sweep`, :mod:`vofleet.noise_sweep`, :mod:`vofleet.bench`
and the command line :mod:`vofleet.cli`.

Beneath them, each imported by the modules above it and none importing one above: reading and
checking a file (:mod:`vofleet.reader`), building its scene (:mod:`vofleet.world`), its
``sweep:`` section (:mod:`vofleet.sweep_spec`), "did you mean" hints (:mod:`vofleet.suggest`),
files written whole (:mod:`vofleet.files`) and figures without pyplot (:mod:`vofleet.figures`).
"""

import importlib
from types import ModuleType
from typing import Any

from ._core import *  # noqa: F401,F403
from ._core import ConfigError, __version__  # noqa: F401 - re-exported by name
from . import results, scenario, schema  # noqa: F401 - the public submodules, as attributes
from .results import RunResult, run_scenario  # noqa: F401
from .scenario import Scenario, ScenarioError, load_scenario  # noqa: F401

#: Submodules imported on first access (``vofleet.plots``), so that ``import vofleet`` stays light.
_LAZY_SUBMODULES = ("plots", "report", "sweep", "noise_sweep", "bench", "cli", "figures")
#: The submodules named in __all__; those they build on (reader, world, ...) come in with them.
_PUBLIC_SUBMODULES = ("results", "scenario", "schema")


def __getattr__(name: str) -> Any:
    if name in _LAZY_SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list:
    return sorted(set(globals()) | set(_LAZY_SUBMODULES))


__all__ = [name for name in dir() if not name.startswith("_") and name not in ("importlib", "ModuleType", "Any")
           and name not in _LAZY_SUBMODULES
           and not (isinstance(globals()[name], ModuleType) and name not in _PUBLIC_SUBMODULES)] + ["__version__"]
