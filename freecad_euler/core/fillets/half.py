"""The canonical half fillet of a corner, and the choice of its Euler polygon size n.

A half fillet depends only on |alpha| and n: it is solved once per group of corners in the
canonical frame (P_S-side polygon from the origin along +x, unit edge l = 1) and only
scaled and placed per corner (placement.py).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import first_true
from ..errors import NoSolutionError
from ..methods import EulerMethod
from ..sizes import SizeKind
from ..fairness.monotone import critical_angle
from ..curves.polygon import FIRST_POLYGON_SIZE

FloatArray = NDArray[np.float64]


@dataclass(slots=True)
class HalfShape:
    """Canonical unit-edge half fillets for turning angles |alpha| (arrays over corners).

    polygon: complex (K, n + 1) from the origin along +x; start, apex: P_S and P_E;
    setback, deviation: L_S and L_E per unit edge (eq. 6); curvature: kappa_max per unit
    edge, at P_E.
    """

    polygon: NDArray[np.complex128]
    start: NDArray[np.complex128]
    apex: NDArray[np.complex128]
    setback: FloatArray
    deviation: FloatArray
    curvature: FloatArray


def half_shape(alpha: ArrayLike, n: int, method: EulerMethod) -> HalfShape:
    """Solve the half-fillet triangle B, P_S, P_E (eqs. 5-6, 15) in the canonical frame.

    With P_S at the origin and B at (L_S, 0), P_E lies on the bisector, the line through B
    normal to u = exp(i alpha/2): Re((P_E - P_S) conj(u)) = L_S cos(alpha/2), which gives
    L_S per unit edge; L_E = |P_E - B|.
    """
    alpha = np.abs(np.atleast_1d(np.asarray(alpha, dtype=float)))
    polygon = method.half_polygon(alpha, n)
    start, apex = method.curve_ends(polygon)
    u = np.exp(-0.5j * alpha)
    setback = ((apex - start) * u).real / u.real
    deviation = np.abs(apex - start - setback)
    return HalfShape(polygon, start, apex, setback, deviation, method.kappa_max_unit(alpha, n))


def smallest_passing_n(alpha: ArrayLike, method: EulerMethod, max_polygon_size: int) -> NDArray[np.int_]:
    """Algorithm 1's n: the smallest n >= FIRST_POLYGON_SIZE whose half passes the exact test.

    Uses critical_angle(n), the test's own accepted boundary, computed for the n that the
    largest |alpha| needs; the first n whose running maximum of critical angles reaches
    |alpha| is the first n that passes.  0 where no n <= max_polygon_size passes.
    """
    alpha = np.abs(np.asarray(alpha, dtype=float))
    needed = alpha.max(initial=0.0)
    reach = []
    best = -1.0
    for n in range(FIRST_POLYGON_SIZE, max_polygon_size + 1):
        best = max(best, critical_angle(n, method))
        reach.append(best)
        if best >= needed:
            break
    chosen = np.searchsorted(reach, alpha, side="left") + FIRST_POLYGON_SIZE
    if best < needed:
        chosen[alpha > best] = 0
    return chosen


def choose_n(alpha: ArrayLike, labels: Sequence[int], method: EulerMethod, polygon_size: Optional[int],
             max_polygon_size: int) -> NDArray[np.int_]:
    """n per corner: the fixed polygon_size (checked against the test) or the smallest
    passing one up to max_polygon_size."""
    alpha = np.abs(np.asarray(alpha, dtype=float))
    if polygon_size is None:
        n = smallest_passing_n(alpha, method, max_polygon_size)
        k = first_true(n == 0)
        if k is not None:
            raise NoSolutionError(
                f"turning angle {np.degrees(alpha[k]):.6g} deg needs a polygon size above the limit "
                f"{max_polygon_size} for monotone curvature ({method.label}; a larger max_polygon_size rounds it)",
                corner=labels[k])
        return n
    limit = critical_angle(polygon_size, method)
    k = first_true(alpha > limit)
    if k is not None:
        raise NoSolutionError(
            f"polygon size {polygon_size} fails the monotone-curvature test at turning angle "
            f"{np.degrees(alpha[k]):.6g} deg ({method.label}; it passes up to {np.degrees(limit):.6g} deg)",
            corner=labels[k])
    return np.full(alpha.shape, polygon_size)


ShapeGroups = list[tuple[int, NDArray[np.int_], HalfShape]]


def shape_groups(alpha: FloatArray, n: NDArray[np.int_], method: EulerMethod) -> ShapeGroups:
    """The corners grouped by n (increasing): n, the corners' indices, their half shape."""
    groups = []
    for value in np.unique(n).tolist():
        sel = np.flatnonzero(n == value)
        groups.append((value, sel, half_shape(alpha[sel], value, method)))
    return groups


def unit_edge(shape: HalfShape, size_kind: SizeKind, size: FloatArray) -> FloatArray:
    """Euler polygon edge l from the size: L_S, L_E, or the smallest radius of curvature."""
    if size_kind is SizeKind.SETBACK:
        return size / shape.setback
    if size_kind is SizeKind.DEVIATION:
        return size / shape.deviation
    return size * shape.curvature


def setback_from(groups: ShapeGroups, size_kind: SizeKind, size: FloatArray) -> FloatArray:
    """L_S per corner for a size given as L_S, L_E or the smallest radius."""
    if size_kind is SizeKind.SETBACK:
        return np.asarray(size, dtype=float)
    setback = np.empty(len(size))
    for _, sel, shape in groups:
        setback[sel] = unit_edge(shape, size_kind, size[sel]) * shape.setback
    return setback
