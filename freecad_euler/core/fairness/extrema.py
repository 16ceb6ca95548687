"""The one count of curvature extrema: sign changes of the numerator of the curvature's
derivative along a curve of Bézier pieces joined with continuous curvature (docs/method.md
§2.4, §3.2, §6).

* In the plane the signed curvature kappa = (P' x P'') / |P'|^3 has
  dkappa/dt = N(t) / |P'|^5 with N = (P' x P''')(P' . P') - 3 (P' x P'')(P' . P'')
  (monotone.curvature_derivative_numerator, degree 4m - 6 for a degree-m piece).
* In space kappa^2 = |P' x P''|^2 / |P'|^6 has d(kappa^2)/dt = M(t) / |P'|^8 with
  M = 2 (P' x P'') . (P' x P''') |P'|^2 - 6 |P' x P''|^2 (P' . P'')
  (squared_curvature_numerator, degree 6m - 9): the unsigned curvature's extrema.

Both are built exactly in Bernstein form; their sign changes along the curve
(bernstein.sign_sequences) are the curvature's interior extrema.  Coefficients below MARGIN
times the magnitudes they are computed from, plus ROUNDING times the error the poles'
rounding leaves in them (numerator_bound, to first order), count as zero: a stretch where the curvature changes by less than that margin has no slope,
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

#: Coefficients of the numerator below this times the magnitudes they are computed from
#: (plus ROUNDING times their rounding error) count as zero: the margin of every extremum
#: count and monotonicity test of the solvers.
MARGIN = 1e-10
#: Safety factor on the first-order rounding error of a coefficient (numerator_bound).
ROUNDING = 64.0
EPS = float(np.finfo(float).eps)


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


def derivative_bound(poles: FloatArray, order: int) -> FloatArray:
    """Bounds of the rounding of the order-th derivative's control points: the differences
    m (P_(i+1) - P_i) taken as sums m (|P_(i+1)| + |P_i|), repeated, times eps (the poles'
    own rounding is about eps |P|)."""
    bound = np.abs(np.asarray(poles, dtype=float))
    for _ in range(order):
        bound = (bound.shape[-2] - 1) * (bound[..., 1:, :] + bound[..., :-1, :])
    return EPS * bound


def _product(a: tuple[FloatArray, FloatArray], b: tuple[FloatArray, FloatArray]) -> tuple[FloatArray, FloatArray]:
    """(magnitude, error) of a product of Bernstein polynomials given as (|value|, error):
    |a||b| and |a| err(b) + err(a) |b| (first order)."""
    (ma, ea), (mb, eb) = a, b
    return bernstein_product(ma, mb), bernstein_product(ma, eb) + bernstein_product(ea, mb)


def numerator_bound(poles: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Bernstein coefficients of two bounds of numerator()'s terms for Bézier poles
    (..., m + 1, 2 | 3): the magnitudes it adds up (|P^(j) x P^(k)| <= |P^(j)| |P^(k)|,
    |P^(j) . P^(k)| alike, of the derivatives' control points) and, to first order, the
    error the poles' rounding leaves in each coefficient (from derivative_bound through
    every product)."""
    poles = np.asarray(poles, dtype=float)
    d1, d2, d3 = ((np.linalg.norm(bezier_derivative(poles, k), axis=-1),
                   np.linalg.norm(derivative_bound(poles, k), axis=-1)) for k in (1, 2, 3))
    d11, d12 = _product(d1, d1), _product(d1, d2)
    if poles.shape[-1] == 2:
        first, second = _product(_product(d1, d3), d11), _product(d12, d12)
        return first[0] + 3.0 * second[0], first[1] + 3.0 * second[1]
    c12 = d12
    first = _product(_product(c12, _product(d1, d3)), d11)
    second = _product(_product(c12, c12), d12)
    return 2.0 * first[0] + 6.0 * second[0], 2.0 * first[1] + 6.0 * second[1]


def piece_signs(curves: Sequence[Curve], margin: float = MARGIN) -> list[list[Optional[list[int]]]]:
    """Per curve, the sign sequence of the numerator on each of its pieces (None where a
    piece is undecided), a coefficient below margin times its terms' magnitude plus
    ROUNDING times its rounding error (numerator_bound) counted as 0."""
    def rows_of(poles: FloatArray) -> FloatArray:
        magnitude, error = numerator_bound(poles)
        return np.stack([numerator(poles), margin * magnitude + ROUNDING * error], axis=1)

    rows = batched(curves, rows_of)
    flat = [(i, j) for i, curve_rows in enumerate(rows) for j in range(len(curve_rows))]
    by_length: dict[int, list[tuple[int, int]]] = {}
    for i, j in flat:
        by_length.setdefault(rows[i][j].shape[-1], []).append((i, j))
    signs: dict[tuple[int, int], Optional[list[int]]] = {}
    for members in by_length.values():
        block = np.stack([rows[i][j] for i, j in members])
        signs.update(zip(members, sign_sequences(block[:, 0], block[:, 1])))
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


#: A sampled reversal of the curvature counts only where it moves back by more than this
#: times max(kappa_max, 1) (in the frame of the unit chord).
REVERSAL = 1e-6


def reversals(values: FloatArray, tolerance: float) -> int:
    """The reversals of a sequence of values by more than tolerance (hysteresis): each is a
    rise followed by a fall of that much, or the other way, so the sampled function has an
    extremum between them; reversals smaller than tolerance (rounding) count as none.  Only
    the samples where the steps change sign can reverse, so the walk is over those alone."""
    values = np.asarray(values, dtype=float)
    if len(values) < 3:
        return 0
    step = np.sign(np.diff(values))
    moving = np.flatnonzero(step)
    turns = moving[1:][step[moving[1:]] != step[moving[:-1]]]
    points = values[np.concatenate([[0], turns, [len(values) - 1]])].tolist()
    count, direction, low, high, extreme = 0, 0, points[0], points[0], points[0]
    for x in points[1:]:
        if direction == 0:
            low, high = min(low, x), max(high, x)
            if x - low > tolerance:
                direction, extreme = 1, x
            elif high - x > tolerance:
                direction, extreme = -1, x
        elif direction * (x - extreme) > 0.0:
            extreme = x
        elif direction * (extreme - x) > tolerance:
            count, direction, extreme = count + 1, -direction, x
    return count


def sampled_reversals(samples: Sequence[FloatArray], scale: Sequence[float]) -> NDArray[np.int_]:
    """A lower bound of each curve's interior curvature extrema from its curvature samples
    in path order (fairness.energy.curve_metrics): its reversals by more than REVERSAL times
    max(scale, 1) (reversals: rounding, far below it, adds none)."""
    return np.array([reversals(values, REVERSAL * max(float(size), 1.0)) for values, size in zip(samples, scale)],
                    dtype=int)
