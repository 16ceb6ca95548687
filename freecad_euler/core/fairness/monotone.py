"""The exact curvature-monotonicity test (the check of Algorithm 1).

For a planar polynomial curve P(t) the signed curvature is k = (P' x P'') / |P'|^3, so

    dk/dt = N(t) / |P'|^5,   N = (P' x P''')(P' . P') - 3 (P' x P'')(P' . P''),

and N is a polynomial of degree 4n - 6 for a Bézier curve of degree n.  k is monotone
non-decreasing on [0, 1] iff N >= 0 there.  The test builds N exactly in Bernstein form
and proves N >= 0 by de Casteljau subdivision (the Bernstein coefficients bound the
polynomial on each piece).  It only ever answers True with a proof; a piece it cannot
settle within the depth limit counts as a failure.

The half-fillet shape depends only on |alpha| and n, so the critical turning angle of each
(method, n), the largest |alpha| the test accepts, is found once by bisection on the test
itself and cached.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from ..curves.bezier import bernstein_cross, bernstein_dot, bernstein_product, bernstein_signs, bezier_derivative
from ..methods import EulerMethod, MethodLike, method_of
from ..curves.polygon import as_xy

#: Coarse scan step (rad) before bisection for the critical angle.
SCAN_STEP = np.radians(0.25)
#: Width (rad) to which the critical angle is bisected; the table keeps the accepted end.
ANGLE_RESOLUTION = 1e-12


def curvature_derivative_numerator(poles: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of N(t) = (P' x P''')|P'|^2 - 3 (P' x P'')(P' . P'').

    poles: (..., n + 1, 2); the result has shape (..., 4n - 5).
    """
    d1 = bezier_derivative(poles, 1)
    d2 = bezier_derivative(poles, 2)
    d3 = bezier_derivative(poles, 3)
    first = bernstein_product(bernstein_cross(d1, d3), bernstein_dot(d1, d1))
    return first - 3.0 * bernstein_product(bernstein_cross(d1, d2), bernstein_dot(d1, d2))


def proves_nonnegative(coefs: np.ndarray) -> bool:
    """True only if the Bernstein polynomial with these coefficients is >= 0 on [0, 1]:
    its sign sequence (bezier.bernstein_signs) is decided and has no negative sign."""
    signs = bernstein_signs(coefs)
    return signs is not None and -1 not in signs


def curvature_is_monotone(poles: ArrayLike) -> np.ndarray:
    """Exact test: the planar Bézier curves' signed curvature is non-decreasing on [0, 1].

    poles: (..., n + 1, 2); returns a bool array over the leading axes.  Curves whose
    coefficients are all >= 0 pass at once; the others go through subdivision.
    """
    coefs = curvature_derivative_numerator(np.asarray(poles, dtype=float))
    scale = np.abs(coefs).max(axis=-1, keepdims=True)
    coefs = coefs / np.where(scale > 0.0, scale, 1.0)
    passed = np.array(coefs.min(axis=-1) >= 0.0)
    flat_pass = passed.reshape(-1)
    flat_coefs = coefs.reshape(-1, coefs.shape[-1])
    for k in np.flatnonzero(~flat_pass):
        flat_pass[k] = proves_nonnegative(flat_coefs[k])
    return flat_pass.reshape(passed.shape)


def polygon_is_monotone(polygon: ArrayLike, method: EulerMethod) -> np.ndarray:
    """Exact test that the curve on the control polygons (..., n + 1, 2) has non-decreasing
    signed curvature: on each of its Bézier pieces (method.bezier_spans; a B-spline's spans
    join with continuous curvature, so span-wise monotone is monotone)."""
    return curvature_is_monotone(method.bezier_spans(polygon)).all(axis=-1)


def half_is_monotone(alpha: ArrayLike, n: int, method: MethodLike) -> np.ndarray:
    """Does the half fillet of turning |alpha| with an n-polygon have monotone curvature?

    polygon_is_monotone on the half polygon (the B-spline on [3, n + 1]).  Vectorised
    over alpha.
    """
    method = method_of(method)
    return polygon_is_monotone(as_xy(method.half_polygon(np.abs(np.asarray(alpha, dtype=float)), n)), method)


def critical_angle(n: int, method: MethodLike) -> float:
    """The turning angle |alpha| < pi (to ANGLE_RESOLUTION) up to which the n-half passes
    the test: the end of the accepted range that starts at 0.

    A scan from 0 in SCAN_STEP steps finds the first rejected angle, then bisection narrows
    the boundary; the accepted end is returned (cached per n and method).  Returns 0.0 if
    no angle passes.
    """
    return _critical_angle(int(n), method_of(method), 0.0, np.pi)


@lru_cache(maxsize=None)
def critical_turning(n: int, method: MethodLike) -> float:
    """critical_angle with the accepted range followed on up to 2 pi: the half, turning half
    of it, may turn up to pi.  The halves of an asymmetric corner (§2.5, eq. 23) turn more
    than pi / 2.  Where the range ends below pi this is critical_angle itself; else the scan
    goes on from pi (cached per n and method)."""
    method = method_of(method)
    below = critical_angle(n, method)
    if below < np.pi - SCAN_STEP or not half_is_monotone(np.pi, n, method):
        return below
    return _critical_angle(int(n), method, np.pi, 2.0 * np.pi)


@lru_cache(maxsize=None)
def _critical_angle(n: int, method: EulerMethod, start: float, upper: float) -> float:
    """The end of the accepted range in [start, upper), start accepted (0, or a tested pi)."""
    if n < 3:
        return 0.0
    grid = np.arange(start + SCAN_STEP, upper, SCAN_STEP)
    failed = np.flatnonzero(~half_is_monotone(grid, n, method))
    if failed.size == 0:
        accepted, rejected = float(grid[-1]), upper
    elif failed[0] == 0:
        accepted, rejected = start, float(grid[0])
    else:
        accepted, rejected = float(grid[failed[0] - 1]), float(grid[failed[0]])
    while rejected - accepted > ANGLE_RESOLUTION:
        mid = 0.5 * (accepted + rejected)
        if half_is_monotone(mid, n, method):
            accepted = mid
        else:
            rejected = mid
    return accepted
