"""G2 corner fillets from two mirrored Euler halves (§2.1 Bézier, §2.2 B-spline).

A corner A-B-C turns by alpha from AB to BC.  The first half starts at P_S on AB, at the
setback L_S before B, with tangent T_S = AB / |AB|, and ends at P_E on the bisector of the
interior angle with its tangent turned by alpha / 2; the second half is its mirror image
in the bisector.  Every size is solved in the canonical frame (half.py: P_S-side polygon
from the origin along +x, unit edge, turning |alpha| > 0) and placed in the corner's plane
(placement.py); fillet_polyline runs the same pipeline over all corners of a polyline.
An asymmetric corner (setbacks L_in != L_out, §2.5) is two halves of their own sizes
meeting off the bisector (asymmetric.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .asymmetric import asymmetric_fillets
from ..checks import (
    as_points,
    check_lengths,
    check_max_polygon_size,
    check_polygon_size,
    check_turning,
    one_size,
    positive_sizes,
)
from ..errors import EulerFilletError
from .half import choose_n, setback_from, shape_groups
from ..methods import BEZIER, EulerMethod, MethodLike, method_of
from .placement import FilletPoles, build_fillets, corner_frames
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..curves.segments import Segment

FloatArray = NDArray[np.float64]


@dataclass(slots=True)
class CornerFillet:
    """One rounded corner.

    degree: of the curves (n for Bézier halves, the larger n of an asymmetric pair; 3 for the
    B-spline); polygon_size, polygon_size_out: the Euler polygon sizes n_a, n_b of the halves
    from a-b and from b-c (equal when symmetric); segments: in path order from edge a-b to
    edge b-c; alpha: turning angle (signed in 2D); setback L_S = L_in, setback_out L_out,
    deviation L_E = |B P_E|, edge l (l_a), edge_out (l_b), max_curvature (signed in 2D,
    1/min radius); start P_S, apex P_E (the joint of the halves, where the curvature is
    largest: on the bisector when symmetric), end.
    """

    degree: int
    polygon_size: int
    polygon_size_out: int
    segments: tuple[Segment, ...]
    alpha: float
    setback: float
    setback_out: float
    deviation: float
    edge: float
    edge_out: float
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

    setback = L_S = |B P_S|, or a pair (L_in, L_out): the fillet leaves a-b L_in before B
    and joins b-c L_out after B (asymmetric, §2.5, eqs. 19-23: two halves of their own sizes
    meeting G2 at the curvature extremum; refused outside the reachable L_out / L_in);
    deviation = L_E = |B P_E|; min_radius = the fillet's smallest radius of curvature.
    polygon_size=None (or 0) takes the smallest n >= 4 passing the monotone curvature test
    (up to max_polygon_size; for a pair, the first pair (n_a, n_b) of eq. 23); an int fixes
    n (both halves).  The setback is not checked against the edge lengths: a, b, c only give
    the directions (see fillet_polyline).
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
    if size.size == 2 and size_kind == "setback" and size[0] != size[1]:
        return _asymmetric_corner(pts, size, method, fixed, limit)
    if size.size == 2 and size_kind == "setback":
        size = size[:1]
    if size.size != 1:
        pair = " or an (L_in, L_out) pair" if size_kind == "setback" else " (only setback takes (L_in, L_out) pairs)"
        raise EulerFilletError(f"{size_kind}: one value{pair} expected for a single corner, got {size.size}")
    t_in, t_out, alpha, sign, e2 = corner_frames(pts[None, 0], pts[None, 1], pts[None, 2])
    check_turning(alpha, [1])
    groups = shape_groups(alpha, choose_n(alpha, [1], method, fixed, limit), method)
    setbacks = setback_from(groups, size_kind, size)
    ((n, _, shape),) = groups
    poles = build_fillets(pts[None, 1], t_in, t_out, e2, alpha, shape, setbacks, n, method, [1])
    return _corner_result(pts, poles, n, n, float(sign[0] * alpha[0]), float(setbacks[0]), float(setbacks[0]),
                          float(poles.edge[0]), method)


def _asymmetric_corner(pts: FloatArray, setback: FloatArray, method: EulerMethod, fixed: Optional[int],
                       limit: int) -> CornerFillet:
    """corner_fillet for a setback pair L_in != L_out (§2.5, eqs. 19-23)."""
    t_in, t_out, alpha, sign, e2 = corner_frames(pts[None, 0], pts[None, 1], pts[None, 2])
    check_turning(alpha, [1])
    (group,) = asymmetric_fillets(pts[None, 1], t_in, t_out, e2, alpha, setback[:1], setback[1:], method, fixed,
                                  limit, [1])
    return _corner_result(pts, group.poles, group.n_a, group.n_b, float(sign[0] * alpha[0]), float(setback[0]),
                          float(setback[1]), float(group.edge_out[0]), method)


def _corner_result(pts: FloatArray, poles: FilletPoles, n: int, n_out: int, alpha: float, setback: float,
                   setback_out: float, edge_out: float, method: EulerMethod) -> CornerFillet:
    """The CornerFillet record of the one fillet in poles."""
    segments = tuple(poles.segments(0, 1))
    return CornerFillet(
        degree=method.curve_degree(max(n, n_out)),
        polygon_size=n,
        polygon_size_out=n_out,
        segments=segments,
        alpha=alpha,
        setback=setback,
        setback_out=setback_out,
        deviation=math.dist(poles.apex[0], pts[1]),
        edge=float(poles.edge[0]),
        edge_out=edge_out,
        max_curvature=math.copysign(float(poles.kappa[0]), alpha),
        start=segments[0].start,
        apex=poles.apex[0],
        end=segments[-1].end,
    )
