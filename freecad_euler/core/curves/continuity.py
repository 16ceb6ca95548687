"""Measured continuity at the joints of a path of Segment records."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .curvature import curvature
from .segments import Segment


@dataclass(slots=True)
class Joint:
    """The joint between two consecutive segments.

    gap: distance between the end of one and the start of the next; tangent: angle (rad)
    between their tangents; curvature: |kappa_left - kappa_right|.
    """

    left: Segment
    right: Segment
    gap: float
    tangent: float
    curvature: float


def _end_state(segment: Segment, at_end: bool) -> tuple[np.ndarray, np.ndarray, float]:
    t = [segment.domain[1] if at_end else segment.domain[0]]
    point, d1, d2 = segment.derivatives(t, 2)
    return point[0], d1[0], float(curvature(d1, d2)[0])


def joints(segments: Sequence[Segment], closed: bool) -> list[Joint]:
    """Every joint of the path (with the closing joint when closed)."""
    segments = list(segments)
    pairs = list(zip(segments, segments[1:]))
    if closed and segments:
        pairs.append((segments[-1], segments[0]))
    out = []
    for left, right in pairs:
        p, d, k = _end_state(left, True)
        q, e, m = _end_state(right, False)
        speeds = float(np.linalg.norm(d) * np.linalg.norm(e))
        cos = float(np.dot(d, e)) / speeds
        sin = float(np.linalg.norm(np.cross(d, e)) if len(d) == 3 else abs(d[0] * e[1] - d[1] * e[0])) / speeds
        out.append(Joint(left, right, float(np.linalg.norm(p - q)), float(np.arctan2(sin, cos)), abs(k - m)))
    return out
