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
itself.  It is data: the values for every n up to MAX_POLYGON_SIZE are generated once
(``scripts/critical_angles.py`` writes TABLE, tests/report checks it
against the code) and read from that committed table, so every machine and every process
uses the same critical angles without computing them (the bisection, a few seconds for the
large n, decides on coefficients at rounding level near the boundary, which differ between
CPUs).
"""
from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from ..curves.bezier import bernstein_cross, bernstein_dot, bernstein_product, bezier_derivative
from ..curves.polygon import MAX_POLYGON_SIZE, MIN_POLYGON_SIZE, as_xy
from ..methods import METHODS, EulerMethod, MethodLike, method_of
from ..numerics.roots import bisection
from .bernstein import bernstein_signs, sign_sequences

#: Coarse scan step (rad) before bisection for the critical angle.
SCAN_STEP = np.radians(0.25)
#: Width (rad) to which the critical angle is bisected; the table keeps the accepted end.
ANGLE_RESOLUTION = 1e-12
#: The committed table of critical angles and turnings per method and n.
TABLE = Path(__file__).with_name("critical_angles.json")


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
    doubt = np.flatnonzero(~flat_pass)
    if doubt.size:      # the others through subdivision, in one batch
        flat_pass[doubt] = [signs is not None and -1 not in signs for signs in sign_sequences(flat_coefs[doubt])]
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
    the boundary; the accepted end is returned (read from TABLE for the n it holds, else
    computed and cached).  Returns 0.0 if no angle passes.
    """
    method = method_of(method)
    stored = table().get((method.name, int(n)))
    return stored[0] if stored is not None else _critical_angle(int(n), method, 0.0, np.pi)


@lru_cache(maxsize=None)
def critical_turning(n: int, method: MethodLike) -> float:
    """critical_angle with the accepted range followed on up to 2 pi: the half, turning half
    of it, may turn up to pi.  The halves of an asymmetric corner (§2.5, eq. 23) turn more
    than pi / 2.  Where the range ends below pi this is critical_angle itself; else the scan
    goes on from pi (TABLE, else computed and cached)."""
    method = method_of(method)
    stored = table().get((method.name, int(n)))
    if stored is not None:
        return stored[1]
    return computed_turning(int(n), method)


def computed_turning(n: int, method: EulerMethod) -> float:
    """critical_turning computed from the test (what TABLE holds)."""
    below = _critical_angle(n, method, 0.0, np.pi)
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
    # bisection on the test (+1 accepted, -1 rejected) until the bracket is ANGLE_RESOLUTION wide
    steps = max(int(np.ceil(np.log2((rejected - accepted) / ANGLE_RESOLUTION))), 0)
    low, _, _ = bisection(lambda a, _: np.where(half_is_monotone(a, n, method), 1.0, -1.0), accepted, rejected, True,
                          steps)
    return float(low[0])


@lru_cache(maxsize=None)
def table() -> dict[tuple[str, int], tuple[float, float]]:
    """TABLE as {(method name, n): (critical_angle, critical_turning)}; {} if absent."""
    if not TABLE.is_file():
        return {}
    data = json.loads(TABLE.read_text(encoding="utf-8"))
    return {(name, int(n)): (float(a), float(b)) for name, rows in data["methods"].items() for n, (a, b) in rows.items()}


def computed_table(sizes: range = range(MIN_POLYGON_SIZE, MAX_POLYGON_SIZE + 1)) -> dict:
    """The contents of TABLE, computed from the test (a few seconds per method)."""
    return {"angle_resolution": ANGLE_RESOLUTION,
            "methods": {m.name: {str(n): [_critical_angle(n, m, 0.0, np.pi), computed_turning(n, m)] for n in sizes}
                        for m in METHODS}}


def write_table() -> None:
    """Write TABLE from the test (scripts/critical_angles.py)."""
    TABLE.write_text(json.dumps(computed_table(), indent=1) + "\n", encoding="utf-8")
    table.cache_clear()
