"""G2 corner fillets from two mirrored Euler halves (§2.1 Bézier, §2.2 B-spline).

A corner A-B-C turns by alpha from AB to BC.  The first half starts at P_S on AB, at the
setback L_S before B, with tangent T_S = AB / |AB|, and ends at P_E on the bisector of the
interior angle with its tangent turned by alpha / 2; the second half is its mirror image
in the bisector.  Every size is solved in the canonical frame (half.py: P_S-side polygon
from the origin along +x, unit edge, turning |alpha| > 0) and placed in the corner's plane
(placement.py); fillet_polyline runs the same pipeline over all corners of a polyline.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .checks import (
    as_points,
    check_lengths,
    check_max_polygon_size,
    check_polygon_size,
    check_turning,
    one_size,
    positive_sizes,
)
from .errors import EulerFilletError
from .half import choose_n, setback_from, shape_groups
from .method import BEZIER, MethodLike, method_of
from .placement import build_fillets, corner_frames
from .polygon import DEFAULT_MAX_POLYGON_SIZE
from .segments import Segment

FloatArray = NDArray[np.float64]


@dataclass(slots=True)
class CornerFillet:
    """One rounded corner.

    degree: of the curves (n for Bézier halves, 3 for the B-spline); polygon_size: the Euler
    polygon's n; segments: in path order from edge a-b to edge b-c; alpha: turning angle
    (signed in 2D); setback L_S, deviation L_E, edge l, max_curvature (signed in 2D,
    1/min radius); start P_S, apex P_E (on the bisector), end.
    """

    degree: int
    polygon_size: int
    segments: tuple[Segment, ...]
    alpha: float
    setback: float
    deviation: float
    edge: float
    max_curvature: float
    start: FloatArray
    apex: FloatArray
    end: FloatArray


def corner_fillet(
    a: ArrayLike,
    b: ArrayLike,
    c: ArrayLike,
    *,
    method: MethodLike = BEZIER,
    setback: Optional[float] = None,
    deviation: Optional[float] = None,
    min_radius: Optional[float] = None,
    polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> CornerFillet:
    """Round the corner A-B-C with a G2 Euler fillet; exactly one size argument.

    setback = L_S = |B P_S|; deviation = L_E = |B P_E|; min_radius = the fillet's smallest
    radius of curvature.  polygon_size=None (or 0) takes the smallest n >= 4 passing the
    monotone curvature test (up to max_polygon_size); an int fixes n.  The setback is not
    checked against the edge lengths: a, b, c only give the directions (see fillet_polyline).
    """
    method = method_of(method)
    limit = check_max_polygon_size(max_polygon_size)
    fixed = check_polygon_size(polygon_size)
    size_kind, value = one_size({"setback": setback, "deviation": deviation, "min_radius": min_radius})
    pts = as_points([a, b, c], "corner")
    if (pts[1:] == pts[:-1]).all(axis=1).any():
        raise EulerFilletError("corner: repeated points, the corner has a zero-length edge")
    check_lengths(np.diff(pts, axis=0), lambda k: f"corner: the edge {'ab'[k]}-{'bc'[k]}")
    size = positive_sizes(value, [1], size_kind)
    if size.size != 1:
        raise EulerFilletError(f"{size_kind}: one value expected for a single corner")
    t_in, t_out, alpha, sign, e2 = corner_frames(pts[None, 0], pts[None, 1], pts[None, 2])
    check_turning(alpha, [1])
    groups = shape_groups(alpha, choose_n(alpha, [1], method, fixed, limit), method)
    setbacks = setback_from(groups, size_kind, size)
    ((n, _, shape),) = groups
    poles = build_fillets(pts[None, 1], t_in, t_out, e2, alpha, shape, setbacks, n, method, [1])
    segments = tuple(poles.segments(0, 1))
    return CornerFillet(
        degree=method.curve_degree(n),
        polygon_size=n,
        segments=segments,
        alpha=float(sign[0] * alpha[0]),
        setback=float(setbacks[0]),
        deviation=math.dist(poles.apex[0], pts[1]),
        edge=float(poles.edge[0]),
        max_curvature=float(sign[0] * poles.kappa[0]),
        start=segments[0].start,
        apex=poles.apex[0],
        end=segments[-1].end,
    )
