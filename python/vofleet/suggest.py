""""Did you mean ...?": the known name that an unknown one is most likely a typo of.

Used for the unknown keys of a scenario file (:mod:`vofleet.reader`) and the unknown private
parameters of the ROS nodes (``vofleet_ros.params``).
"""

from __future__ import annotations

from typing import Iterable, Optional

__all__ = ["similar", "closest"]


def similar(a: str, b: str) -> bool:
    """Typos worth a hint: one edit apart, or the same once case and separators are ignored."""
    norm = lambda s: s.lower().replace("_", "").replace("-", "")  # noqa: E731
    if norm(a) == norm(b):
        return True
    if abs(len(a) - len(b)) > 1:
        return False
    # One substitution, insertion or deletion.
    i = 0
    while i < min(len(a), len(b)) and a[i] == b[i]:
        i += 1
    return a[i + 1:] == b[i + 1:] or a[i:] == b[i + 1:] or a[i + 1:] == b[i:]


def closest(name: str, known: Iterable[str]) -> Optional[str]:
    """The first of `known`, in sorted order, that `name` is `similar` to; None if there is none."""
    return next((k for k in sorted(known) if similar(name, k)), None)
