"""Rounding every corner of an open or closed 2D / 3D polyline: ``fillet_path`` with no curved edge.

Each corner is rounded in its own plane (§2.1, §2.2, §2.5); neighbouring fillets meet
through straight pieces of zero curvature, so the rounded path is G2.  Corners sharing an
Euler polygon size n are solved together as one array computation (lines.py).
"""
from __future__ import annotations

from typing import Optional, Sequence

from numpy.typing import ArrayLike

from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..methods import BEZIER, MethodLike
from .path import fillet_path
from .rounded import RoundedPath


def fillet_polyline(
    points: ArrayLike,
    *,
    closed: bool,
    method: MethodLike = BEZIER,
    setback: object = None,
    deviation: object = None,
    fraction: object = None,
    min_radius: object = None,
    corners: Optional[Sequence[int]] = None,
    polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
    skip_refused: bool = False,
) -> RoundedPath:
    """Round the corners of a polyline with G2 Euler fillets: ``fillet_path(points, closed=...,
    ...)`` without curved edges (its parameters; exactly one size argument).

    Examples
    --------
    >>> result = fillet_polyline([(0, 0), (4, 0), (4, 3)], closed=False, fraction=0.5)
    >>> result.rounded, result.corners[1].degree
    ([1], 5)
    """
    return fillet_path(points, None, closed=closed, method=method, setback=setback, deviation=deviation,
                       fraction=fraction, min_radius=min_radius, corners=corners, polygon_size=polygon_size,
                       max_polygon_size=max_polygon_size, skip_refused=skip_refused)
