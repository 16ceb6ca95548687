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
times the largest |coefficient| along the whole curve count as zero: a stretch where the
curvature is constant to that margin has no slope, so rounding never adds or removes an
extremum there, and an extremum count is the same on every machine.  A curve is monotone
when the count is 0.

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

from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..curves.bezier import bernstein_cross, bernstein_dot, bernstein_product, bezier_derivative
from .bernstein import count_changes, sign_sequences
from .monotone import curvature_derivative_numerator

FloatArray = NDArray[np.float64]
Curve = Sequence[FloatArray]

#: Coefficients of the numerator below this times its largest |coefficient| along the curve
#: count as zero (the margin of every extremum count and monotonicity test of the solvers).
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


def batched(curves: Sequence[Curve], fun: Callable[[FloatArray], FloatArray]) -> list[list[FloatArray]]:
    """fun applied to every piece of every curve, the pieces of one shape stacked into one
    call: [[fun(piece) for piece in curve] for curve in curves]."""
    groups: dict[tuple[int, ...], list[tuple[int, int]]] = {}
    pieces = [[np.asarray(p, dtype=float) for p in curve] for curve in curves]
    for i, curve in enumerate(pieces):
        for j, piece in enumerate(curve):
            groups.setdefault(piece.shape, []).append((i, j))
    out: list[list] = [[None] * len(curve) for curve in pieces]
    for members in groups.values():
        values = fun(np.stack([pieces[i][j] for i, j in members]))
        for (i, j), value in zip(members, values):
            out[i][j] = value
    return out


def piece_signs(curves: Sequence[Curve], margin: float = MARGIN) -> list[Optional[list[Optional[list[int]]]]]:
    """Per curve, the sign sequence of the numerator on each of its pieces (None where a
    piece is undecided), coefficients below margin times the curve's largest counted as 0."""
    rows = batched(curves, numerator)
    out = []
    flat, owners = [], []
    for i, curve_rows in enumerate(rows):
        scale = max((float(np.abs(r).max(initial=0.0)) for r in curve_rows), default=0.0)
        for r in curve_rows:
            flat.append(r)
            owners.append(margin * scale)
    by_length: dict[int, list[int]] = {}
    for k, r in enumerate(flat):
        by_length.setdefault(len(r), []).append(k)
    signs: list[Optional[list[int]]] = [None] * len(flat)
    for members in by_length.values():
        for k, s in zip(members, sign_sequences(np.stack([flat[k] for k in members]),
                                                np.array([owners[k] for k in members]))):
            signs[k] = s
    position = 0
    for curve_rows in rows:
        out.append(signs[position:position + len(curve_rows)])
        position += len(curve_rows)
    return out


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
