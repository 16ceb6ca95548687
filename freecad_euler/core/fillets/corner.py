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

from ..checks import as_points, check_lengths, one_size
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..curves.segments import Segment
from ..errors import InputError
from ..methods import BEZIER, MethodLike
from ..sizes import size_kind_of
from .lines import line_corners
from .request import fillet_request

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

    Parameters
    ----------
    a, b, c : array_like
        The corner B and a point before and after it (2 or 3 coordinates); they give the
        edges' directions only: the setback is not checked against the edges' lengths.
    method : {"bezier", "bspline"} or EulerMethod
    setback : float or (float, float)
        L_S = |B P_S|, or a pair (L_in, L_out): the fillet leaves a-b L_in before B and joins
        b-c L_out after B (asymmetric, §2.5, eqs. 19-23: two halves of their own sizes
        meeting G2 at the curvature extremum; refused outside the reachable L_out / L_in).
    deviation : float
        L_E = |B P_E|.
    min_radius : float
        The fillet's smallest radius of curvature.
    polygon_size : int, optional
        A fixed n (both halves); None or 0: the smallest n >= 4 passing the monotone
        curvature test (up to max_polygon_size; for a pair, the first pair (n_a, n_b) of eq. 23).

    Examples
    --------
    >>> fillet = corner_fillet((0, 0), (10, 0), (10, 10), setback=2.0)
    >>> fillet.polygon_size, len(fillet.segments), round(fillet.setback, 12)
    (5, 2, 2.0)
    """
    pts = as_points([a, b, c], "corner")
    if (pts[1:] == pts[:-1]).all(axis=1).any():
        raise InputError("repeated points, the corner has a zero-length edge", argument="points")
    check_lengths(np.diff(pts, axis=0), lambda k: f"corner: the edge {'ab'[k]}-{'bc'[k]}")
    sizes = {"setback": setback, "deviation": deviation, "min_radius": min_radius}
    name, value = one_size(sizes)
    if np.ndim(value) == 1 and not size_kind_of(name).takes_pairs:
        raise InputError(f"{name}: one value expected for a single corner (only setback takes (L_in, L_out) pairs)",
                         argument=name)
    sizes[name] = [value]
    request = fillet_request(3, False, method, sizes, polygon_size=polygon_size, max_polygon_size=max_polygon_size)
    solved = line_corners(pts[None, 0], pts[None, 1], pts[None, 2], request.size_kind, request.sizes,
                          np.full((1, 2), np.inf), request.method, request.polygon_size, request.max_polygon_size, [1])
    ((_, poles),) = solved.groups
    segments = tuple(poles.segments(0, 1))
    n, n_out = (int(v) for v in solved.polygon_sizes[0])
    alpha = float(solved.alpha[0])
    return CornerFillet(
        degree=request.method.curve_degree(max(n, n_out)),
        polygon_size=n,
        polygon_size_out=n_out,
        segments=segments,
        alpha=alpha,
        setback=float(solved.setbacks[0, 0]),
        setback_out=float(solved.setbacks[0, 1]),
        deviation=math.dist(solved.apex[0], pts[1]),
        edge=float(solved.edges[0, 0]),
        edge_out=float(solved.edges[0, 1]),
        max_curvature=math.copysign(float(solved.kappa[0]), alpha),
        start=segments[0].start,
        apex=solved.apex[0],
        end=segments[-1].end,
    )
