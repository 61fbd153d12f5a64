"""Warnings throttled per subject (a topic, a robot), on ROS time.

rospy's logwarn_throttle throttles per line of code, so a bad message on one robot's topic
would hide the warning about another's.
"""

from __future__ import annotations

import threading

import rospy

__all__ = ["warn_throttled"]

_last: dict[str, rospy.Time] = {}
_lock = threading.Lock()


def warn_throttled(subject: str, period_s: float, text: str) -> None:
    """rospy.logwarn(text), at most once every period_s (s of ROS time) for each subject."""
    now = rospy.get_rostime()
    with _lock:
        last = _last.get(subject)
        if last is not None and last <= now and (now - last).to_sec() < period_s:
            return
        _last[subject] = now
    rospy.logwarn(text)
