"""vofleet: leader-follower formations of differential-drive robots with Velocity Obstacle
avoidance.

The algorithms live in the C++ core, bound as :mod:`vofleet._core`; everything of it is
re-exported here. Python adds what is Python's job: scenario files, the command line,
reports, plots and sweeps.
"""

from ._core import *  # noqa: F401,F403
from ._core import ConfigError, __version__  # noqa: F401 - re-exported by name

__all__ = [name for name in dir() if not name.startswith("_")] + ["__version__"]
