"""Planar G1 Hermite Euler spirals (method §3.2, step 1).

Data P_S, T_S, P_E, T_E in the plane.  The curve is a Bézier curve (degree n) or a uniform
cubic B-spline on an Euler polygon P_0 ... P_n whose first turning angle theta_1 is free:
theta_i = theta_1 + (i - 1) dtheta, edge directions phi_i = i theta_1 + i (i - 1)/2 dtheta
(Definition 1.1, polygon.edge_directions).  In the polygon's own frame the curve's tangent
angles at its ends are

    Bézier:   tau_S = phi_0 = 0,                    tau_E = phi_(n-1)
    B-spline: tau_S = (phi_0 + phi_1)/2 = theta_1/2, tau_E = (phi_(n-2) + phi_(n-1))/2  (eqs. 7, 10)

so the turning Theta = tau_E - tau_S = sum_i nu_i theta_i is linear in (theta_1, dtheta),
with nu_i = 1 (Bézier) or 1/2 at i = 1, n - 1 and 1 else (B-spline, eq. 11).  Eliminating
theta_1 leaves the edge angles measured from the chord P_S P_E affine in dtheta,

    psi_i = a_S + alpha_i Theta + rho_i dtheta,

with a_S the angle from the chord to T_S.  The chord condition (eqs. 5, 15: the curve's
end-point difference, a weighted sum of the edges with weights omega_i, lies along the
chord) is the single equation

    g(dtheta) = sum_i omega_i sin(psi_i) = 0,   with sum_i omega_i cos(psi_i) > 0,

and then l = |P_S P_E| / |sum_i omega_i exp(i psi_i)|.  Theta = a_E - a_S with both angles
principal (in (-pi, pi]) from the chord.  Of the roots, the principal solution is the one
with the least total turning sum_i nu_i |theta_i|: a convex function of dtheta, smallest at
dtheta = 0, so only the nearest root on either side of 0 can win.  Roots are bracketed on
a grid around 0 and refined by safeguarded Halley steps; everything is vectorised over the
data.  Compare the G1 Hermite clothoid fit, whose angle psi(s) = a_S + Theta s - A s(1 - s)
is the continuous counterpart.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .bspline import clamp_uniform
from .corner import FIRST_N, as_points, check_degree, check_method
from .errors import EulerFilletError
from .monotone import polygon_is_monotone
from .polygon import BEZIER, as_xy, edge_directions, polygon_from_directions
from .segments import BEZIER_SEGMENT, BSPLINE_SEGMENT, Segment

FloatArray = NDArray[np.float64]

#: Grid step of the root bracketing: the largest change of any psi_i between grid points (rad).
SCAN_PHASE = 0.5
#: Grid half-widths (steps) of the two bracketing passes; the second only where needed.
SCAN_STEPS = (8, 40)
#: Safeguarded Halley iterations at most.
REFINE_ITERATIONS = 60


@dataclass(frozen=True)
class HermiteTerms:
    """Per (n, method) constants: psi = a_S + alpha Theta + rho dtheta (edges 0 ... n-1),
    theta_1 = (Theta - k2 dtheta) / k1, tau_S = sigma theta_1, chord weights omega,
    turning weights nu (theta_1 ... theta_(n-1)), grid step h."""

    n: int
    alpha: FloatArray
    rho: FloatArray
    k1: float
    k2: float
    sigma: float
    omega: FloatArray
    nu: FloatArray
    step: float


@lru_cache(maxsize=None)
def hermite_terms(n: int, method: str) -> HermiteTerms:
    """The constants of the reduced equation for an n-polygon (see the module docstring)."""
    if method == BEZIER:
        nu = np.ones(n - 1)
        sigma = 0.0
        omega = np.ones(n)
    else:
        nu = np.ones(n - 1)
        nu[[0, -1]] = 0.5
        sigma = 0.5
        # end minus start of (D_(k-1) + 4 D_k + D_(k+1)) / 6 with D_k = sum_(i<k) edge_i
        weights = np.zeros((2, n))
        for row, k in enumerate((1, n - 1)):
            for offset, w in ((-1, 1.0), (0, 4.0), (1, 1.0)):
                weights[row, : k + offset] += w / 6.0
        omega = weights[1] - weights[0]
    k1 = float(nu.sum())
    k2 = float(nu @ np.arange(n - 1))
    alpha = edge_directions(n, 1.0 / k1, 0.0) - sigma / k1
    rho = edge_directions(n, -k2 / k1, 1.0) + sigma * k2 / k1
    return HermiteTerms(n, alpha, rho, k1, k2, sigma, omega, nu, SCAN_PHASE / np.abs(rho).max())


def _base(a_s: FloatArray, turning: FloatArray, terms: HermiteTerms) -> FloatArray:
    """psi_i at dtheta = 0: a_S + alpha_i Theta, (K, n)."""
    return a_s[:, None] + turning[:, None] * terms.alpha


def total_turning(turning: FloatArray, dtheta: FloatArray, terms: HermiteTerms) -> FloatArray:
    """sum_i nu_i |theta_i|, the principal-solution criterion."""
    theta1 = (turning - terms.k2 * dtheta) / terms.k1
    theta = theta1[..., None] + dtheta[..., None] * np.arange(terms.n - 1)
    return np.abs(theta) @ terms.nu


def _bracket(base: FloatArray, turning: FloatArray, terms: HermiteTerms, steps: int):
    """Best sign-change bracket of g per datum on the grid j h, |j| <= steps.

    Returns lo, hi, a found mask and a proven mask (no root outside the grid can turn less:
    the total turning is convex in dtheta and least at 0).
    """
    grid = np.arange(-steps, steps + 1) * terms.step
    psi = base[:, None, :] + grid[:, None] * terms.rho
    g = np.sin(psi) @ terms.omega
    along = np.cos(psi) @ terms.omega
    change = (g[:, :-1] * g[:, 1:] <= 0.0) & (g[:, :-1] != g[:, 1:]) & (along[:, :-1] + along[:, 1:] > 0.0)
    mid = 0.5 * (grid[:-1] + grid[1:])
    cost = np.where(change, total_turning(turning[:, None], mid, terms), np.inf)
    best = np.argmin(cost, axis=-1)
    best_cost = cost[np.arange(len(best)), best]
    edges = total_turning(turning[:, None], grid[[0, -1]], terms).min(axis=-1)
    return grid[best], grid[best + 1], np.isfinite(best_cost), best_cost <= edges


def _refine(base: FloatArray, lo: FloatArray, hi: FloatArray, terms: HermiteTerms) -> tuple[FloatArray, FloatArray]:
    """Root of g in [lo, hi] (a sign change): Halley steps, bisection when they leave the
    bracket, until |g| is at rounding level.  Returns the root and sum omega_i cos(psi_i)
    there (the chord must point forwards)."""
    tol = 8.0 * np.finfo(float).eps * np.abs(terms.omega).sum()
    w1 = terms.omega * terms.rho
    w2 = w1 * terms.rho
    g_lo = np.sin(base + lo[:, None] * terms.rho) @ terms.omega
    g_hi = np.sin(base + hi[:, None] * terms.rho) @ terms.omega
    # a grid point that is a root to rounding (the signs need not agree with _bracket's sums)
    on_grid = ((g_lo > 0.0) == (g_hi > 0.0)) | (g_lo == 0.0) | (g_hi == 0.0)
    x = np.where(on_grid, np.where(np.abs(g_lo) <= np.abs(g_hi), lo, hi), 0.5 * (lo + hi))
    g_lo = g_lo > 0.0
    for _ in range(REFINE_ITERATIONS):
        psi = base + x[:, None] * terms.rho
        sin, cos = np.sin(psi), np.cos(psi)
        g = sin @ terms.omega
        along = cos @ terms.omega
        done = np.abs(g) <= tol
        if done.all():
            break
        slope = cos @ w1
        same = (g > 0.0) == g_lo
        lo = np.where(same, x, lo)
        hi = np.where(same, hi, x)
        denominator = 2.0 * slope * slope + g * (sin @ w2)
        new = x - np.divide(2.0 * g * slope, denominator, out=np.full_like(x, np.inf), where=denominator != 0.0)
        inside = (new - lo) * (new - hi) < 0.0
        x = np.where(done, x, np.where(inside, new, 0.5 * (lo + hi)))
    return x, np.where(done, along, np.nan)


def solve_hermite(a_s: ArrayLike, a_e: ArrayLike, n: int, method: str) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """Principal (theta_1, dtheta) of the planar Hermite Euler polygon, vectorised.

    a_s, a_e: angles from the chord to T_S and T_E, in (-pi, pi].  Returns theta_1,
    dtheta and a mask of the data solved (NaN elsewhere).
    """
    terms = hermite_terms(int(n), check_method(method))
    a_s, a_e = np.broadcast_arrays(np.asarray(a_s, dtype=float), np.asarray(a_e, dtype=float))
    shape = a_s.shape
    a_s = a_s.ravel()
    turning = a_e.ravel() - a_s
    base = _base(a_s, turning, terms)
    lo, hi, found, proven = _bracket(base, turning, terms, SCAN_STEPS[0])
    if not proven.all():
        retry = ~proven
        lo[retry], hi[retry], found[retry], _ = _bracket(base[retry], turning[retry], terms, SCAN_STEPS[1])
    dtheta, along = np.full(a_s.shape, np.nan), np.full(a_s.shape, np.nan)
    if found.all():
        dtheta, along = _refine(base, lo, hi, terms)
    elif found.any():
        dtheta[found], along[found] = _refine(base[found], lo[found], hi[found], terms)
    found = along > 0.0
    dtheta[~found] = np.nan
    theta1 = (turning - terms.k2 * dtheta) / terms.k1
    return theta1.reshape(shape), dtheta.reshape(shape), found.reshape(shape)


def curve_ends(polygon: NDArray[np.complex128], method: str) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """The curve's end points on its control polygon: P_0, P_n (Bézier) or
    (P_0 + 4P_1 + P_2)/6, (P_(n-2) + 4P_(n-1) + P_n)/6 (B-spline, eqs. 7, 14)."""
    if method == BEZIER:
        return polygon[..., 0], polygon[..., -1]
    kernel = np.array([1.0, 4.0, 1.0]) / 6.0
    return polygon[..., :3] @ kernel, polygon[..., -3:] @ kernel


@dataclass(slots=True)
class Blend:
    """A G1 Hermite Euler blend.

    method; n: the Euler polygon's n; degree: n (Bézier) or 3; segments: one Segment record;
    polygon: the Euler polygon P_0 ... P_n in world coordinates ((n + 1, d)); edge: l;
    theta1, dtheta: the turning angles of the planar polygon; turning: Theta (signed, from
    T_S to T_E in the plane); elevation: gamma (space blends, 0 for planar data);
    normal: the middle plane's unit normal (space blends).
    """

    method: str
    n: int
    degree: int
    segments: tuple[Segment, ...]
    polygon: FloatArray
    edge: float
    theta1: float
    dtheta: float
    turning: float
    elevation: float = 0.0
    normal: Optional[FloatArray] = None


@dataclass(slots=True)
class PlanarPolygon:
    """A solved planar Hermite polygon: unit-edge canonical polygon (complex, from the
    origin along +x) and its world placement z -> origin + scale z (complex)."""

    unit: NDArray[np.complex128]
    origin: complex
    scale: complex
    theta1: float
    dtheta: float
    turning: float

    @property
    def world(self) -> NDArray[np.complex128]:
        return self.origin + self.scale * self.unit


def planar_polygon(ps: complex, ts: complex, pe: complex, te: complex, n: int, method: str) -> Optional[PlanarPolygon]:
    """The principal Hermite polygon for complex points and tangents, or None if unsolved.

    The placement is the similarity that takes the curve's end points exactly to P_S and
    P_E, so the end points are exact and the tangents carry only the root's residual.
    """
    chord = pe - ps
    a_s = np.angle(ts / chord)
    a_e = np.angle(te / chord)
    theta1, dtheta, ok = solve_hermite(a_s, a_e, n, method)
    if not ok:
        return None
    if method != BEZIER and min(np.cos(0.5 * theta1), np.cos(0.5 * (theta1 + (n - 2) * dtheta))) <= 0.0:
        return None  # (P_2 - P_0)/2 or (P_n - P_(n-2))/2 would point backwards (|theta| >= pi)
    unit = polygon_from_directions(edge_directions(n, theta1, dtheta))
    start, end = curve_ends(unit, method)
    scale = chord / (end - start)
    return PlanarPolygon(unit, ps - scale * start, scale, float(theta1), float(dtheta), float(a_e - a_s))


def is_spiral(unit: NDArray[np.complex128], dtheta: float, method: str) -> bool:
    """Exact test (monotone.py) that the signed curvature is monotone, rising for
    dtheta >= 0 and falling else (tested on the mirror image)."""
    return bool(polygon_is_monotone(as_xy(unit if dtheta >= 0.0 else np.conj(unit)), method))


def blend_segment(poles: FloatArray, method: str, start: FloatArray, end: FloatArray) -> Segment:
    """The Segment record of a blend on its control polygon, end points set exactly."""
    if method == BEZIER:
        poles = poles.copy()
        knots, degree, kind = None, poles.shape[0] - 1, BEZIER_SEGMENT
    else:
        poles, knots = clamp_uniform(poles, 3)
        degree, kind = 3, BSPLINE_SEGMENT
    poles[0], poles[-1] = start, end
    return Segment(kind, degree, poles, knots)


def blend_record(
    poles: FloatArray,
    method: str,
    start: FloatArray,
    end: FloatArray,
    edge: float,
    solved: PlanarPolygon,
    elevation: float = 0.0,
    normal: Optional[FloatArray] = None,
) -> Blend:
    """The Blend record on an accepted control polygon (n + 1 poles)."""
    n = len(poles) - 1
    segment = blend_segment(poles, method, start, end)
    return Blend(method, n, n if method == BEZIER else 3, (segment,), poles, edge, solved.theta1, solved.dtheta,
                 solved.turning, elevation, normal)


def check_points(ps: ArrayLike, pe: ArrayLike, dim: int) -> tuple[FloatArray, FloatArray]:
    """P_S, P_E as finite dim-vectors within the core's coordinate range, distinct."""
    points = [as_points([p], what)[0] for p, what in ((ps, "P_S"), (pe, "P_E"))]
    for p, what in zip(points, ("P_S", "P_E")):
        if p.shape != (dim,):
            raise EulerFilletError(f"{what}: expected {dim} coordinates, got {p.shape[0]}")
    if np.array_equal(points[0], points[1]):
        raise EulerFilletError("P_S and P_E coincide: a blend needs a chord of non-zero length")
    return points[0], points[1]


def norm(v: FloatArray) -> float:
    """|v| without underflow or overflow in the squares."""
    top = float(np.abs(v).max())
    return top * float(np.sqrt((v / top) @ (v / top))) if top > 0.0 else 0.0


def unit_vector(v: FloatArray) -> FloatArray:
    """v / |v| for a non-zero v, scaled first like norm."""
    w = v / np.abs(v).max()
    return w / np.sqrt(w @ w)


def check_tangent(value: ArrayLike, what: str, dim: int) -> FloatArray:
    """A finite, non-zero dim-vector, normalised, or EulerFilletError."""
    try:
        v = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise EulerFilletError(f"{what}: not a vector of numbers: {value!r}") from None
    if v.shape != (dim,):
        raise EulerFilletError(f"{what}: expected {dim} coordinates, got shape {v.shape}")
    if not np.isfinite(v).all():
        raise EulerFilletError(f"{what}: not finite (NaN or infinity)")
    if not v.any():
        raise EulerFilletError(f"{what}: a tangent must be a non-zero vector")
    return unit_vector(v)


def degree_search(
    planar: Callable[[int], Optional[PlanarPolygon]],
    accept: Callable[[int, PlanarPolygon], Optional[Blend]],
    method: str,
    max_degree: int,
    test: str,
) -> Blend:
    """Algorithm 1's loop for blends: n = 4 ... max_degree, the first solved polygon that
    accept() turns into a Blend wins; otherwise EulerFilletError saying why."""
    unsolved = 0
    for n in range(FIRST_N, int(max_degree) + 1):
        solved = planar(n)
        if solved is None:
            unsolved += 1
            continue
        blend = accept(n, solved)
        if blend is not None:
            return blend
    tried = int(max_degree) - FIRST_N + 1
    raise EulerFilletError(
        f"no Euler {method} curve up to n = {max_degree} meets the data: the chord equation has no "
        f"principal root for {unsolved} of {tried} n, the others fail {test}"
    )


def hermite_2d(
    ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, *, method: str = BEZIER, max_degree: int = 20
) -> Blend:
    """The planar G1 Hermite Euler spiral from P_S along T_S to P_E along T_E.

    The end points are exact, the end tangents exact up to rounding, and the signed
    curvature is monotone (proved by the exact test); n runs from 4 up to max_degree and
    the first n that passes wins.  Raises EulerFilletError if none does.
    """
    method = check_method(method)
    check_degree(None, max_degree)
    p_s, p_e = check_points(ps, pe, 2)
    zs, ze = complex(*p_s), complex(*p_e)
    zts, zte = (complex(*check_tangent(t, what, 2)) for t, what in ((ts, "T_S"), (te, "T_E")))

    def accept(n: int, solved: PlanarPolygon) -> Optional[Blend]:
        if not is_spiral(solved.unit, solved.dtheta, method):
            return None
        return blend_record(as_xy(solved.world), method, p_s, p_e, abs(solved.scale), solved)

    return degree_search(lambda n: planar_polygon(zs, zts, ze, zte, n, method), accept, method, max_degree,
                         "the monotone-curvature test")
