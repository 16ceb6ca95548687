"""G2 fillets at corners next to curved edges: two Euler Bézier halves of their own sizes
(docs/method.md §3.3).

Data (2D): P_S, T_S, kappa_S where the fillet leaves the incoming neighbour and P_E, T_E,
kappa_E where it reaches the outgoing one; the fillet turns by alpha from T_S to T_E.

1. Halves (the line-line corner's two halves, no longer mirror images): half k is an Euler
   Bézier half (Definition 1.1) turning beta_k with first turning angle theta_1 and edge
   l_k (euler_half); half 1 starts at P_S along T_S, half 2 is run backwards from P_E along
   -T_E (its mirror image).  In the frame P_S = 0, T_S = 1 the joins meet when

       l_1 A(beta_1) + l_2 T_E conj(A(beta_2)) = P_E,                       (C1)

   two linear equations for (l_1, l_2); the tangents then meet (both turn to
   exp(i beta_1)), and the curvatures meet when K(beta_1) l_2 - K(beta_2) l_1 = 0 (C2), a
   root in beta_1 in (0, alpha) bracketed on a grid and refined by bisection.  The join is
   the fillet's one curvature extremum, as on the bisector of a line-line corner.
2. End curvature: the halves' end curvatures (n - 1)/n sin(theta_1) / l (§2.3) give
   theta_1 = asin(kappa l n / (n - 1)) per half; (C1)-(C2) and theta_1 are solved in turn
   until the edges settle.  Each half is raised to degree d >= 5 (exact degree elevation)
   and the end curvature's residual removed by moving pole 2 (half 2: pole d - 2) along the
   end's normal: the end points and tangents (poles 0, 1) and the join (poles d - 2 ... d
   of half 1, 0 ... 2 of half 2) are untouched, so the fillet is G2 at both ends and inside.
3. Fairness: the exact test of Algorithm 1 (monotone.py, §2.4) must prove the curvature
   rising along half 1 and falling along half 2 (one extremum, at the join); otherwise
   larger n are tried, up to max_polygon_size.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .bezier import elevate_degree
from .checks import REVERSAL_TOLERANCE, STRAIGHT_TOLERANCE
from .errors import EulerFilletError
from .half import choose_n
from .monotone import critical_angle, curvature_is_monotone
from .hermite_g2 import hermite_g2
from .method import BEZIER, BSPLINE, MethodLike, method_of
from .polygon import DEFAULT_MAX_POLYGON_SIZE, edge_directions, polygon_from_directions
from .segments import Segment, SegmentKind

FloatArray = NDArray[np.float64]

#: Lowest degree the halves are written at: poles 2 and d - 2 must differ (step 2).
MIN_DEGREE = 5
#: Grid of beta_1 / alpha on which (C2) is bracketed.
SPLIT_GRID = np.linspace(0.0, 1.0, 241)[1:-1]
#: Regula falsi (Illinois) steps at most refining the root of (C2).
REFINE_STEPS = 100
#: Samples and golden-section steps locating the largest |curvature| of a B-spline fillet.
PEAK_SAMPLES = 2001
GOLDEN_STEPS = 80
#: Fixed-point steps at most, and the change of theta_1 (rad) at which they stop.
FIXED_POINT_STEPS = 60
SETTLED = 1e-13


@dataclass(slots=True)
class CurvedCorner:
    """A fillet next to curved edges: its pieces in path order (two Bézier halves, or one
    cubic B-spline from hermite_g2), the Euler polygon size n, the curve degree d, the
    halves' turnings beta_1 and beta_2 (None for the B-spline), and the largest |curvature|."""

    segments: tuple[Segment, ...]
    polygon_size: int
    degree: int
    split: Optional[tuple[float, float]]
    max_curvature: float


def _cross(a: FloatArray, b: FloatArray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def set_start_curvature(poles: FloatArray, kappa: float) -> FloatArray:
    """Move pole 2 along the normal of P_1 - P_0 so that the start curvature is ``kappa``."""
    d = len(poles) - 1
    first = poles[1] - poles[0]
    length = float(np.hypot(*first))
    normal = np.array([-first[1], first[0]]) / length
    h = (kappa * length ** 3 * d / (d - 1) - _cross(first, poles[2] - poles[1])) / length
    moved = poles.copy()
    moved[2] = poles[2] + h * normal
    return moved


def set_end_curvature(poles: FloatArray, kappa: float) -> FloatArray:
    """The same at the end (pole d - 2): reversing a curve flips its curvature's sign."""
    return set_start_curvature(poles[::-1], -kappa)[::-1]


def euler_half(beta: ArrayLike, theta1: float, n: int) -> tuple[NDArray[np.complex128], FloatArray]:
    """Unit-edge Euler Bézier half from the origin along +x turning beta, first turning
    angle theta_1 (Definition 1.1: theta_i = theta_1 + (i - 1) dtheta; the end tangent's
    phi_(n-1) = (n - 1) theta_1 + (n - 1)(n - 2)/2 dtheta = beta fixes dtheta) ->
    (polygon (..., n + 1), apex curvature (n - 1)/n sin(theta_(n-1)) per unit edge, §2.3)."""
    dtheta = 2.0 * (np.asarray(beta, dtype=float) - (n - 1) * theta1) / ((n - 1) * (n - 2))
    polygon = polygon_from_directions(edge_directions(n, theta1, dtheta))
    return polygon, (n - 1) / n * np.sin(theta1 + (n - 2) * dtheta)


def first_turning(kappa: float, edge: float, n: int) -> float:
    """theta_1 giving the end curvature kappa = (n - 1)/n sin(theta_1) / l (§2.3)."""
    return float(np.arcsin(np.clip(kappa * edge * n / (n - 1), -1.0, 1.0)))


def _lengths(beta1: FloatArray, alpha: float, te: complex, pe: complex, n: int, theta: tuple[float, float]):
    """(l_1, l_2, K_1, K_2) of (C1) for each beta_1 (the frame of P_S = 0, T_S = 1)."""
    first, k1 = euler_half(beta1, theta[0], n)
    second, k2 = euler_half(alpha - beta1, theta[1], n)
    a1 = first[..., -1]
    b2 = te * np.conj(second[..., -1])
    det = a1.real * b2.imag - a1.imag * b2.real
    l1 = (pe.real * b2.imag - pe.imag * b2.real) / det
    l2 = (a1.real * pe.imag - a1.imag * pe.real) / det
    return l1, l2, k1, k2


def split_turning(alpha: float, te: complex, pe: complex, n: int,
                  theta: tuple[float, float] = (0.0, 0.0)) -> Optional[tuple[float, float, float]]:
    """The root (beta_1, l_1, l_2) of (C1)-(C2) with l_1, l_2 > 0 for the halves' first
    turning angles ``theta``, or None."""
    beta = alpha * SPLIT_GRID
    l1, l2, k1, k2 = _lengths(beta, alpha, te, pe, n, theta)
    valid = (l1 > 0) & (l2 > 0)
    g = np.where(valid, k1 * l2 - k2 * l1, np.nan)
    change = np.flatnonzero(valid[:-1] & valid[1:] & (np.sign(g[:-1]) != np.sign(g[1:])))
    if len(change) == 0:
        return None
    best = change[np.argmin(np.abs(beta[change] - 0.5 * alpha))]      # the root nearest the bisector
    beta1 = _refine(lambda b: _gap(b, alpha, te, pe, n, theta), beta[best], beta[best + 1], g[best], g[best + 1])
    l1, l2, _, _ = _lengths(np.array([beta1]), alpha, te, pe, n, theta)
    return beta1, float(l1[0]), float(l2[0])


def _gap(beta1: float, alpha: float, te: complex, pe: complex, n: int, theta: tuple[float, float]) -> float:
    """(C2)'s K_1 l_2 - K_2 l_1 at one beta_1."""
    l1, l2, k1, k2 = _lengths(np.array([beta1]), alpha, te, pe, n, theta)
    return float(k1[0] * l2[0] - k2[0] * l1[0])


def _refine(g, lo: float, hi: float, g_lo: float, g_hi: float) -> float:
    """A root of g in the bracket [lo, hi] (signs of g_lo, g_hi differ): regula falsi with the
    Illinois step (the kept end's value halved when it is kept twice), until the bracket or
    the step reaches the float resolution."""
    side, mid = 0, lo
    for _ in range(REFINE_STEPS):
        previous = mid
        mid = (lo * g_hi - hi * g_lo) / (g_hi - g_lo)
        if not lo < mid < hi:
            mid = 0.5 * (lo + hi)
        g_mid = g(mid)
        if g_mid == 0.0 or hi - lo <= 4.0 * np.finfo(float).eps * hi or mid == previous:
            return mid
        if np.sign(g_mid) == np.sign(g_lo):
            lo, g_lo = mid, g_mid
            if side == -1:
                g_hi *= 0.5
            side = -1
        else:
            hi, g_hi = mid, g_mid
            if side == 1:
                g_lo *= 0.5
            side = 1
    return mid


def solve_halves(alpha: float, te: complex, pe: complex, ks: float, ke: float,
                 n: int) -> Optional[tuple[float, float, float, tuple[float, float]]]:
    """(beta_1, l_1, l_2, (theta_1 of half 1, of half 2)) with the halves' end curvatures
    kappa_S, kappa_E (canonical frame): theta_1 = first_turning(kappa, l) and (C1)-(C2)
    solved in turn until the edges l settle (fixed point), or None."""
    theta = (0.0, 0.0)
    solved = None
    for _ in range(FIXED_POINT_STEPS):
        solved = split_turning(alpha, te, pe, n, theta)
        if solved is None:
            return None
        _, l1, l2 = solved
        updated = (first_turning(ks, l1, n), first_turning(ke, l2, n))
        if max(abs(updated[0] - theta[0]), abs(updated[1] - theta[1])) <= SETTLED:
            return (*solved, updated)
        theta = updated
    return None


def _as_complex(v: FloatArray) -> complex:
    return complex(float(v[0]), float(v[1]))


def _as_xy(z: NDArray[np.complex128]) -> FloatArray:
    return np.column_stack([z.real, z.imag])


def is_fair(segments: tuple[Segment, ...], sign: float) -> bool:
    """Exact test (monotone.curvature_is_monotone) that the curvature rises along half 1 and
    falls along half 2, in the frame where the fillet turns left (y mirrored when sign < 0):
    half 2 is tested reversed and mirrored, which turns falling into rising.  Then the join
    is the one curvature extremum."""
    flip = np.array([1.0, sign])
    first = segments[0].poles * flip
    second = (segments[1].poles * flip)[::-1] * np.array([1.0, -1.0])
    return bool(curvature_is_monotone(first) and curvature_is_monotone(second))


def curved_corner(
    ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
    label: object = "corner", polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> CurvedCorner:
    """The G2 fillet from (P_S, T_S, kappa_S) to (P_E, T_E, kappa_E) with one curvature
    extremum (see the module); ``label`` names the corner in errors.  Raises
    EulerFilletError where no n up to max_polygon_size gives a fair fillet."""
    p_s, p_e = np.asarray(ps, dtype=float)[:2], np.asarray(pe, dtype=float)[:2]
    t_s = np.asarray(ts, dtype=float)[:2] / np.hypot(*np.asarray(ts, dtype=float)[:2])
    t_e = np.asarray(te, dtype=float)[:2] / np.hypot(*np.asarray(te, dtype=float)[:2])
    zts = _as_complex(t_s)
    rotation = np.conj(zts)
    alpha = float(np.angle(_as_complex(t_e) * rotation))
    sign = 1.0 if alpha >= 0.0 else -1.0
    alpha = abs(alpha)
    if not STRAIGHT_TOLERANCE <= alpha <= np.pi - REVERSAL_TOLERANCE:
        raise EulerFilletError(f"corner {label}: the fillet would turn by {np.degrees(alpha):.6g} deg between "
                               "its ends on the neighbours: too close to a reversal or no turn to round")

    def canonical(z: complex) -> complex:
        w = z * rotation
        return w if sign > 0 else w.conjugate()

    z_e = canonical(_as_complex(p_e - p_s))
    w_te = canonical(_as_complex(t_e))
    start = int(choose_n(np.array([alpha]), [label], BEZIER, polygon_size, max_polygon_size)[0])
    sizes = [start] if polygon_size else range(start, max_polygon_size + 1)
    reached = False
    for n in sizes:
        solved = solve_halves(alpha, w_te, z_e, sign * ks, sign * ke, n)
        if solved is None:
            continue
        reached = True
        beta1, l1, l2, theta = solved
        if 2.0 * max(beta1, alpha - beta1) > critical_angle(n, BEZIER) and not polygon_size:
            continue
        first = l1 * euler_half(beta1, theta[0], n)[0]
        second = z_e - l2 * w_te * np.conj(euler_half(alpha - beta1, theta[1], n)[0])[::-1]

        def world(z: NDArray[np.complex128]) -> FloatArray:
            z = z if sign > 0 else np.conj(z)
            return p_s + _as_xy(z * zts)

        degree = max(n, MIN_DEGREE)
        half1 = set_start_curvature(elevate_degree(world(first), degree), ks)
        half2 = set_end_curvature(elevate_degree(world(second), degree), ke)
        half1[0], half2[-1] = p_s, p_e
        half2[0] = half1[-1]
        segments = (Segment(SegmentKind.BEZIER, degree, half1), Segment(SegmentKind.BEZIER, degree, half2))
        if is_fair(segments, sign):
            peak = float(np.abs(segments[0].curvature(np.array([1.0])))[0])
            return CurvedCorner(segments, n, degree, (sign * beta1, sign * (alpha - beta1)), peak)
    if not reached:
        raise EulerFilletError(
            f"corner {label}: no two Euler halves join G2 between the fillet's ends on the neighbours; the "
            "setbacks along the tangents differ too much (make the sizes on the two neighbours closer)")
    raise EulerFilletError(
        f"corner {label}: the neighbours' curvature (kappa {ks:.6g} and {ke:.6g}) leaves no fair fillet (one "
        f"curvature extremum) up to polygon size {sizes[-1]}; use a smaller size or a larger max_polygon_size")


def peak_curvature(segment: Segment) -> float:
    """The largest |curvature| of a segment: the best of PEAK_SAMPLES samples, refined by
    golden-section search between its neighbours (the peak of a one-extremum fillet)."""
    lo, hi = segment.domain
    t = np.linspace(lo, hi, PEAK_SAMPLES)
    k = np.abs(segment.curvature(t))
    i = int(np.argmax(k))
    a, b = t[max(i - 1, 0)], t[min(i + 1, len(t) - 1)]
    ratio = (np.sqrt(5.0) - 1.0) / 2.0
    for _ in range(GOLDEN_STEPS):
        c, d = b - ratio * (b - a), a + ratio * (b - a)
        kc, kd = np.abs(segment.curvature(np.array([c, d])))
        if kc >= kd:
            b = d
        else:
            a = c
    return float(max(k[i], np.abs(segment.curvature(np.array([0.5 * (a + b)])))[0]))


def corner_next_to_curves(
    ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
    method: MethodLike = BEZIER, label: object = "corner", polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> CurvedCorner:
    """The fillet of a corner next to curved edges in the method's form: Euler Bézier, the two
    halves of curved_corner; Euler B-spline, the one cubic of hermite_g2 (G2 Hermite on one
    equal-edge polygon) where it has exactly one curvature extremum (proved there), else the
    two Bézier halves."""
    if method_of(method) is BSPLINE:
        try:
            blend = hermite_g2(ps, ts, ks, pe, te, ke, method=BSPLINE, polygon_size=polygon_size,
                               max_polygon_size=max_polygon_size)
        except EulerFilletError:
            blend = None
        if blend is not None and blend.extrema == 1 and len(blend.segments) == 1:
            (segment,) = blend.segments
            return CurvedCorner((segment,), blend.polygon_size, blend.degree, None, peak_curvature(segment))
    return curved_corner(ps, ts, ks, pe, te, ke, label=label, polygon_size=polygon_size,
                         max_polygon_size=max_polygon_size)
