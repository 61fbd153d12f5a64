"""matplotlib without pyplot: figures on their own Agg canvas, PNGs written whole, legends.

Every figure of vofleet (:mod:`vofleet.plots`, the sweep and noise-sweep summaries, the bench
plot) is a :class:`matplotlib.figure.Figure` made by :func:`new_figure`: nothing here touches
:mod:`matplotlib.pyplot`, so the figures neither change the backend of an interactive session
nor register with it (a figure is freed with its last reference, so long sweeps do not
accumulate open figures). matplotlib (>= 3.7) is imported only when a figure is made.
:func:`save_png` renders to memory and writes with :func:`vofleet.files.write_atomic`.
"""

from __future__ import annotations

import io
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence, Union

from .files import write_atomic

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["DPI", "PathLike", "new_figure", "save_png", "line_handle", "patch_handle", "figure_legend",
           "legend_lines"]

#: Resolution of the PNG figures (dots per inch).
DPI = 120

PathLike = Union[str, "os.PathLike[str]"]


def new_figure(figsize: tuple[float, float], dpi: int = DPI) -> "Figure":
    """A figure on its own Agg canvas, laid out by constrained layout."""
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as error:  # pragma: no cover - depends on the environment
        raise ImportError("vofleet.plots needs matplotlib >= 3.7: pip install matplotlib") from error
    fig = Figure(figsize=figsize, dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def save_png(fig: "Figure", path: PathLike) -> Path:
    """Renders `fig` to PNG in memory and writes it atomically."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=fig.dpi)
    fig.clear()  # drop the artists now rather than at garbage collection
    return write_atomic(path, buffer.getvalue())


def line_handle(**kwargs: Any) -> Any:
    """A legend entry drawn as a line (a Line2D with no data)."""
    from matplotlib.lines import Line2D

    return Line2D([], [], **kwargs)


def patch_handle(**kwargs: Any) -> Any:
    """A legend entry drawn as a patch."""
    from matplotlib.patches import Patch

    return Patch(**kwargs)


def legend_lines(row_lengths: Sequence[int], max_columns: int = 4) -> int:
    """How many lines `figure_legend` takes for rows of these lengths."""
    return sum(math.ceil(n / max_columns) for n in row_lengths if n)


def figure_legend(fig: "Figure", rows: list[list[tuple[Any, str]]], max_columns: int = 4) -> None:
    """One legend below the axes, each group of entries on its own line(s).

    A legend outside the axes is not squeezed by the layout, so the number of columns is the
    largest (up to `max_columns`) whose legend, as measured, fits across the figure.
    """
    renderer = fig.canvas.get_renderer()
    for columns in range(max_columns, 0, -1):
        legend = _grid_legend(fig, rows, columns)
        if legend is None:
            return
        if columns == 1 or legend.get_window_extent(renderer).width <= 0.98 * fig.bbox.width:
            return
        legend.remove()


def _grid_legend(fig: "Figure", rows: list[list[tuple[Any, str]]], columns: int) -> Any:
    # Rows longer than `columns` wrap; short rows are padded with blank entries.
    lines: list[list[tuple[Any, str]]] = []
    for row in rows:
        for i in range(0, len(row), columns):
            lines.append(row[i:i + columns])
    if not lines:
        return None
    width = max(len(line) for line in lines)
    blank = (line_handle(linestyle="none"), "")
    padded = [line + [blank] * (width - len(line)) for line in lines]
    # matplotlib fills a legend column by column.
    entries = [padded[r][c] for c in range(width) for r in range(len(padded))]
    return fig.legend([h for h, _ in entries], [label for _, label in entries], loc="outside lower center",
                      ncols=width, frameon=False, fontsize="small", handlelength=2.2)
