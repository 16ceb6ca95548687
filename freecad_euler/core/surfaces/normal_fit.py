"""The unit normal of a polynomial B-spline edge, fitted as a B-spline on one common knot
vector, so that every row of the round swept along the edge is a B-spline on those knots
(method §5.3, eqs. 35-36).

Along a curved outline edge P(u) the rows of the round are the offset curves
Q_j(u) = P(u) + d_j N(u) + z_j z (``sweep``, eq. 33); N = J P' / |P'| is not polynomial, so the
rows are not B-splines.  Fitting N once, as Ñ on a knot vector K on which P is exact (P raised to
degree >= MIN_FIT_DEGREE, its knots refined by Boehm insertion), makes every row
Q~_j = P + d_j Ñ + z_j z a B-spline on K at that degree (eq. 35); the row's distance to the exact
offset is |d_j| |Ñ - N| <= across |Ñ - N|, and the swept surface (its section basis sums to 1 and
is >= 0) is within across max |Ñ - N| of the exact round everywhere (eq. 36).

The fit interpolates N, N' and N'' at both ends exactly (the first and last three poles solve
the two 3 x 3 triangular systems of a clamped B-spline's end derivatives) and takes the inner
poles by least squares at p + 2 Gauss-Legendre points per span.  So two rounds meeting at an
outline vertex have the same rows there, with the same first and second u-derivatives as the
exact offsets: the seam between them is as continuous as the exact surfaces are (G2 where the
outline is G2, ``outline``; eq. 39).  Each span whose largest error, sampled at 3p + 3 points, is
above the tolerance is split into as many equal spans as the fit's order of convergence asks for,
until every span passes (eq. 36: the bound is that sampled maximum).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Optional

import numpy as np
from numpy.typing import NDArray

from ..curves.bspline import bspline_basis
from ..errors import InputError, NoSolutionError
from .splines import Spline, gauss_legendre, basis_derivatives, elevated

FloatArray = NDArray[np.float64]

#: The most spans a fitted normal may have before the fit is given up.
MAX_SPANS = 4096
#: The least degree of the fit: a cubic edge is raised (exactly) to it, since the fit's error
#: falls with the (p + 1)-th power of the span, so that far fewer spans reach the tolerance.
MIN_FIT_DEGREE = 5


@dataclass(slots=True, eq=False)
class NormalFit:
    """The edge's curve on the fitted knots (exact), the fitted normal Ñ on the same knots and
    degree, and the largest |Ñ - N| sampled."""

    curve: Spline
    normal: Spline
    error: float


def unit_normal_derivatives(curve: Spline, t: NDArray) -> list[FloatArray]:
    """[N, N', N''] of N = J v / |v| along a polynomial curve, v = P'(t), J (x, y) -> (-y, x):
    T' = v'/s - v (v.v')/s^3,  T'' = v''/s - 2 v' (v.v')/s^3 - v (v'.v' + v.v'')/s^3 + 3 v (v.v')^2/s^5."""
    _, v, dv, ddv = curve.derivatives(t, 3)
    s = np.linalg.norm(v, axis=1)[:, None]
    vdv = np.sum(v * dv, axis=1)[:, None]
    tangent = v / s
    d1 = dv / s - v * vdv / s ** 3
    d2 = (ddv / s - 2.0 * dv * vdv / s ** 3 - v * (np.sum(dv * dv, axis=1)[:, None]
                                                  + np.sum(v * ddv, axis=1)[:, None]) / s ** 3
          + 3.0 * v * vdv ** 2 / s ** 5)
    return [np.column_stack([-d[:, 1], d[:, 0]]) for d in (tangent, d1, d2)]


@lru_cache(maxsize=4096)
def _end_block(local_knots: tuple, degree: int, last: bool) -> FloatArray:
    """The 3 x 3 lower-triangular map from the three end poles to the value and the first two
    derivatives at the end, from the knots near that end (measured from it: the same for every
    curve whose knots there are alike)."""
    knots = np.asarray(local_knots, dtype=float)
    at = 0.0
    rows = np.vstack([d[0] for d in basis_derivatives(knots, degree, np.array([at]), 2)])
    block = rows[:, -3:][:, ::-1] if last else rows[:, :3]
    block.setflags(write=False)
    return block


def _end_poles(knots: FloatArray, degree: int, at: float, values: list[FloatArray], last: bool) -> FloatArray:
    """The three end poles whose value, first and second derivative at the end ``at`` are
    ``values`` (a lower-triangular 3 x 3 system in the poles of a clamped B-spline: the end's
    value and derivatives depend on its first three poles and the knots next to it only)."""
    # N_0 .. N_2 at the start depend on the knots t_0 .. t_(p+3) only: those, closed by p more copies of
    # t_(p+3) into a clamped vector of their own (likewise at the end, mirrored)
    near = (np.concatenate([np.full(degree, knots[-(degree + 4)]), knots[-(degree + 4):]]) if last
            else np.concatenate([knots[:degree + 4], np.full(degree, knots[degree + 3])]))
    block = _end_block(tuple(np.round(near - at, 15)), degree, last)
    rhs = np.vstack(values)
    poles = np.zeros_like(rhs)
    for k in range(3):          # forward substitution: derivative k involves the first k + 1 poles
        poles[k] = (rhs[k] - block[k, :k] @ poles[:k]) / block[k, k]
    return poles[::-1] if last else poles


def fit_normal(curve: Spline, tolerance: float, cache: Optional[dict] = None) -> NormalFit:
    """Fit the unit normal of a polynomial clamped B-spline ``curve`` (degree >= 2) to within
    ``tolerance`` (|Ñ - N|, dimensionless; eq. 36); see the module docstring.

    >>> import numpy as np
    >>> from freecad_euler.core.surfaces.splines import Spline
    >>> quarter = Spline(3, np.array([0.0] * 4 + [1.0] * 4), np.array([[1, 0], [1, 0.55], [0.55, 1], [0, 1.0]]))
    >>> fit = fit_normal(quarter, 1e-9)
    >>> bool(fit.error <= 1e-9), fit.normal.degree, len(fit.normal.knots) == len(fit.curve.knots)
    (True, 5, True)
    """
    if curve.weights is not None or curve.degree < 2:
        raise InputError(f"a fitted normal needs a polynomial curve of degree >= 2, got degree {curve.degree}"
                         f"{' (rational)' if curve.weights is not None else ''}", argument="profile")
    lo, hi = curve.domain
    ends = [unit_normal_derivatives(curve, np.array([x])) for x in (lo, hi)]
    frame = CongruenceFrame(curve)
    key = None if cache is None else frame.key(curve, tolerance)
    if key is not None and key in cache:
        return frame.placed(cache[key], curve, ends)
    fit = _fit(curve, tolerance, ends)
    if key is not None:
        cache[key] = frame.canonical(fit)
    return fit


def _fit(curve: Spline, tolerance: float, ends: list) -> NormalFit:
    lo, hi = curve.domain
    fitted = elevated(curve, max(curve.degree, MIN_FIT_DEGREE), added=1)
    degree = fitted.degree
    gauss = gauss_legendre(degree + 2)[0]
    check = (np.arange(3 * degree + 3) + 0.5) / (3 * degree + 3)
    while True:
        if len(fitted.poles) < 6:
            fitted = fitted.refined(_midpoints(fitted.breaks))
            continue
        knots = fitted.knots
        start = _end_poles(knots, degree, lo, [e[0] for e in ends[0]], False)
        end = _end_poles(knots, degree, hi, [e[0] for e in ends[1]], True)
        breaks = fitted.breaks
        a, b = breaks[:-1, None], breaks[1:, None]
        t = (0.5 * (a + b) + 0.5 * (b - a) * gauss).ravel()
        basis = bspline_basis(knots, degree, t)
        target = unit_normal_derivatives(fitted, t)[0] - basis[:, :3] @ start - basis[:, -3:] @ end
        inner = np.linalg.lstsq(basis[:, 3:-3], target, rcond=None)[0] if basis.shape[1] > 6 else np.zeros((0, 2))
        normal = Spline(degree, knots, np.vstack([start, inner, end]))
        probe = (a + (b - a) * check).ravel()
        gaps = np.linalg.norm(normal.points(probe) - unit_normal_derivatives(fitted, probe)[0], axis=1)
        per_span = gaps.reshape(len(breaks) - 1, -1).max(axis=1)
        bad = per_span > tolerance
        if not bad.any():
            return NormalFit(fitted, normal, float(per_span.max()))
        if len(breaks) - 1 + len(_split_points(breaks, per_span, tolerance, degree)) > MAX_SPANS:
            raise NoSolutionError(f"the normal of a curved edge could not be fitted within {tolerance:.3g} "
                                  f"on {MAX_SPANS} spans (largest error {per_span.max():.3g})")
        fitted = fitted.refined(_split_points(breaks, per_span, tolerance, degree))


class CongruenceFrame:
    """The rigid motion putting a curve's first pole at the origin and its chord along +x: fits of
    congruent curves (the equal corners of an outline, rounded alike) are computed once, in this
    canonical frame, and moved back; the end poles of every moved fit are solved again from the
    curve's own end derivatives, so that the ends are exact for each curve."""

    def __init__(self, curve: Spline) -> None:
        self.origin = curve.poles[0].copy()
        chord = curve.poles[-1] - curve.poles[0]
        if not np.any(chord):
            chord = curve.poles[1] - curve.poles[0]
        c, s = chord / np.linalg.norm(chord)
        self.rotation = np.array([[c, -s], [s, c]])       # canonical -> world: R @ x

    def key(self, curve: Spline, tolerance: float = 0.0) -> tuple:
        canon = (curve.poles - self.origin) @ self.rotation
        scale = float(np.abs(canon).max())
        knots = (curve.knots - curve.knots[0]) / (curve.knots[-1] - curve.knots[0])
        return (curve.degree, float(tolerance), float(np.round(scale, 12)), float(np.round(curve.knots[-1] - curve.knots[0], 12)),
                tuple(np.round(knots, 12)), tuple(np.round(canon / scale, 10).ravel()))

    def canonical(self, fit: NormalFit) -> NormalFit:
        shift = fit.curve.knots[0]
        curve = Spline(fit.curve.degree, fit.curve.knots - shift, (fit.curve.poles - self.origin) @ self.rotation)
        normal = Spline(fit.normal.degree, fit.normal.knots - shift, fit.normal.poles @ self.rotation)
        return NormalFit(curve, normal, fit.error)

    def placed(self, canon: NormalFit, curve: Spline, ends: list) -> NormalFit:
        knots = canon.curve.knots + curve.knots[0]
        poles = self.origin + canon.curve.poles @ self.rotation.T
        poles[0], poles[-1] = curve.poles[0], curve.poles[-1]
        normal = canon.normal.poles @ self.rotation.T
        lo, hi = curve.domain
        degree = canon.normal.degree
        normal[:3] = _end_poles(knots, degree, lo, [e[0] for e in ends[0]], False)
        normal[-3:] = _end_poles(knots, degree, hi, [e[0] for e in ends[1]], True)
        return NormalFit(Spline(degree, knots, poles), Spline(degree, knots, normal), canon.error)


def _split_points(breaks: FloatArray, errors: FloatArray, tolerance: float, degree: int) -> FloatArray:
    """New knots splitting each span over the tolerance into k equal spans, k from the fit's
    order of convergence: the error falls like h^(p+1), so k = ceil((error / tolerance)^(1/(p+1)))
    (at least 2), with 20% to spare."""
    points = []
    for a, b, error in zip(breaks[:-1], breaks[1:], errors):
        if error > tolerance:
            k = max(2, int(np.ceil(1.2 * (error / tolerance) ** (1.0 / (degree + 1)))))
            points.append(a + (b - a) * np.arange(1, k) / k)
    return np.concatenate(points) if points else np.zeros(0)


def _midpoints(breaks: FloatArray) -> FloatArray:
    return 0.5 * (breaks[:-1] + breaks[1:])
