"""The one count of curvature extrema: sign changes of the numerator of the curvature's
derivative along a curve of Bézier pieces joined with continuous curvature (docs/method.md
§2.4, §3.2, §5).

* In the plane the signed curvature kappa = (P' x P'') / |P'|^3 has
  dkappa/dt = N(t) / |P'|^5 with N = (P' x P''')(P' . P') - 3 (P' x P'')(P' . P'')
  (monotone.curvature_derivative_numerator, degree 4m - 6 for a degree-m piece).
* In space kappa^2 = |P' x P''|^2 / |P'|^6 has d(kappa^2)/dt = M(t) / |P'|^8 with
  M = 2 (P' x P'') . (P' x P''') |P'|^2 - 6 |P' x P''|^2 (P' . P'')
  (squared_curvature_numerator, degree 6m - 9): the unsigned curvature's extrema.

Both are built exactly in Bernstein form; their sign changes along the curve
(bernstein.sign_sequences) are the curvature's interior extrema.  Coefficients below MARGIN
times the magnitudes they are computed from (numerator_bound: their rounding is about eps
times those) count as zero: a stretch where the curvature changes by less than that margin has no slope,
so rounding never adds or removes an extremum there, and an extremum count is the same on
every machine.  A curve is monotone when the count is 0.

>>> import numpy as np
>>> from freecad_euler.core.methods import BEZIER
>>> half = np.column_stack([BEZIER.half_polygon(1.0, 6).real, BEZIER.half_polygon(1.0, 6).imag])
>>> count_extrema([[half]])                     # a corner fillet's half: monotone
[0]
>>> wave = np.array([[0, 0], [1, 1], [2, -1], [3, 1], [4, 0]], dtype=float)
>>> count_extrema([[half], [wave]])
[0, 3]
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..curves.bezier import bernstein_cross, bernstein_dot, bernstein_product, bezier_derivative
from .batch import Curve, batched
from .bernstein import count_changes, sign_sequences
from .monotone import curvature_derivative_numerator

FloatArray = NDArray[np.float64]

#: Coefficients of the numerator below this times the magnitudes they are computed from count
#: as zero (the margin of every extremum count and monotonicity test of the solvers).
MARGIN = 1e-10


def squared_curvature_numerator(poles: FloatArray) -> FloatArray:
    """Bernstein coefficients of M (module docstring) for space Bézier poles (..., m + 1, 3)."""
    d1, d2, d3 = (bezier_derivative(poles, k) for k in (1, 2, 3))
    c12 = bernstein_cross(d1, d2)
    first = bernstein_product(bernstein_dot(c12, bernstein_cross(d1, d3)), bernstein_dot(d1, d1))
    return 2.0 * first - 6.0 * bernstein_product(bernstein_dot(c12, c12), bernstein_dot(d1, d2))


def numerator(poles: FloatArray) -> FloatArray:
    """The numerator of the curvature's derivative for Bézier poles (..., m + 1, 2 | 3):
    N in the plane (signed curvature), M in space (squared curvature)."""
    poles = np.asarray(poles, dtype=float)
    return curvature_derivative_numerator(poles) if poles.shape[-1] == 2 else squared_curvature_numerator(poles)


def numerator_bound(poles: FloatArray) -> FloatArray:
    """Bernstein coefficients of a bound of the magnitudes numerator() adds up for Bézier
    poles (..., m + 1, 2 | 3): the same products taken of absolute values, so that the
    rounding of numerator()'s coefficient k is about eps times coefficient k of this."""
    d1, d2, d3 = (np.abs(bezier_derivative(np.asarray(poles, dtype=float), k)) for k in (1, 2, 3))

    def cross(a: FloatArray, b: FloatArray) -> FloatArray:
        """|a x b| componentwise bound: a_j b_k + a_k b_j of absolute values."""
        pairs = ((0, 1),) if a.shape[-1] == 2 else ((1, 2), (2, 0), (0, 1))
        parts = [bernstein_product(a[..., j], b[..., k]) + bernstein_product(a[..., k], b[..., j]) for j, k in pairs]
        return parts[0] if a.shape[-1] == 2 else np.stack(parts, axis=-1)

    if d1.shape[-1] == 2:
        return (bernstein_product(cross(d1, d3), bernstein_dot(d1, d1))
                + 3.0 * bernstein_product(cross(d1, d2), bernstein_dot(d1, d2)))
    c12, c13 = cross(d1, d2), cross(d1, d3)
    return (2.0 * bernstein_product(bernstein_dot(c12, c13), bernstein_dot(d1, d1))
            + 6.0 * bernstein_product(bernstein_dot(c12, c12), bernstein_dot(d1, d2)))


def piece_signs(curves: Sequence[Curve], margin: float = MARGIN) -> list[list[Optional[list[int]]]]:
    """Per curve, the sign sequence of the numerator on each of its pieces (None where a
    piece is undecided), a coefficient below margin times its bound (numerator_bound)
    counted as 0."""
    rows = batched(curves, lambda poles: np.stack([numerator(poles), numerator_bound(poles)], axis=1))
    flat = [(i, j) for i, curve_rows in enumerate(rows) for j in range(len(curve_rows))]
    by_length: dict[int, list[tuple[int, int]]] = {}
    for i, j in flat:
        by_length.setdefault(rows[i][j].shape[-1], []).append((i, j))
    signs: dict[tuple[int, int], Optional[list[int]]] = {}
    for members in by_length.values():
        block = np.stack([rows[i][j] for i, j in members])
        signs.update(zip(members, sign_sequences(block[:, 0], margin * block[:, 1])))
    return [[signs[(i, j)] for j in range(len(curve_rows))] for i, curve_rows in enumerate(rows)]


def count_extrema(curves: Sequence[Curve], margin: float = MARGIN) -> list[Optional[int]]:
    """Interior curvature extrema of each curve (a sequence of Bézier pieces (m + 1, d) in
    path order, joined with continuous curvature): the sign changes of the numerator along
    it (module docstring); None where a piece is undecided.  All pieces of all curves are
    decided in batches of one shape."""
    out: list[Optional[int]] = []
    for pieces in piece_signs(curves, margin):
        if any(s is None for s in pieces):
            out.append(None)
        else:
            out.append(count_changes([sign for s in pieces for sign in s]))
    return out
