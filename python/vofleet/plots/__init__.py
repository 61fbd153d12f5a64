"""Figures of a run: the paper's snapshots, formation error and velocities (Fig. 8-16), and an
animation that can show one robot's velocity obstacles.

Every figure is a :class:`matplotlib.figure.Figure` drawn on its own Agg canvas: nothing here
touches :mod:`matplotlib.pyplot`, so the plots neither change the backend of an interactive
session nor register figures with it (a figure is freed with its last reference, so long sweeps
do not accumulate open figures). matplotlib (>= 3.7) is imported only when a plot is made.

Every file is written whole or not at all: PNGs are rendered to memory and written with
:func:`vofleet.files.write_atomic`; an animation is written to a temporary file beside its
destination and renamed over it.

The modules, each a kind of figure: :mod:`~vofleet.plots.snapshots`,
:mod:`~vofleet.plots.time_series` (formation error, velocities), :mod:`~vofleet.plots.animation`
(with :mod:`~vofleet.plots.cones`, the VO cones), :mod:`~vofleet.plots.write` (all of them);
they draw from :mod:`~vofleet.plots.scene` (the run as arrays) and
:mod:`~vofleet.plots.world_view`, on the figures of :mod:`vofleet.figures`.
"""

from __future__ import annotations

from ..figures import DPI
from .animation import ANIMATION_DPI, animate
from .snapshots import plot_snapshots
from .time_series import plot_formation_error, plot_formation_error_comparison, plot_velocities
from .write import write_figures

__all__ = ["plot_snapshots", "plot_formation_error", "plot_formation_error_comparison", "plot_velocities", "animate",
           "write_figures", "DPI", "ANIMATION_DPI"]
