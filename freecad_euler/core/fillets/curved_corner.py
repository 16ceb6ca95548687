"""G2 fillets at corners next to curved edges: two Euler Bézier halves of their own sizes
(docs/method.md §3.3).

Data (2D): P_S, T_S, kappa_S where the fillet leaves the incoming neighbour and P_E, T_E,
kappa_E where it reaches the outgoing one; the fillet turns by alpha from T_S to T_E.

1. Halves (the line-line corner's two halves, no longer mirror images): half k is an Euler
   Bézier half (Definition 1.1) turning beta_k with first turning angle theta_1 and edge
   l_k (halves.euler_half, chord A); half 1 starts at P_S along T_S, half 2 is run
   backwards from P_E along -T_E (its mirror image).  In the frame P_S = 0, T_S = 1 the
   joins meet when

       l_1 A(beta_1) + l_2 T_E conj(A(beta_2)) = P_E,                       (C1)

   two linear equations for (l_1, l_2) (halves.join_lengths); the tangents then meet (both turn to
   exp(i beta_1)), and the curvatures meet when K(beta_1) l_2 - K(beta_2) l_1 = 0 (C2), a
   root in beta_1 in (0, alpha) bracketed on a grid and refined by bisection.  The join is
   the fillet's one curvature extremum, as on the bisector of a line-line corner.
2. End curvature: the halves' end curvatures (n - 1)/n sin(theta_1) / l (§2.3) give
   theta_1 = asin(kappa l n / (n - 1)) per half; theta_1 = G(theta_1), G the theta_1 of the
   edges that (C1)-(C2) give, is solved by Newton's method (solve_halves).  Each half is
   raised to degree d >= 5 (exact degree elevation) and the end curvature's residual
   removed by moving pole 2 (half 2: pole d - 2) along the end's normal: the end points and tangents (poles 0, 1) and the join (poles d - 2 ... d
   of half 1, 0 ... 2 of half 2) are untouched, so the fillet is G2 at both ends and inside.
3. Fairness: the exact test of Algorithm 1 (monotone.py, §2.4) must prove the curvature
   rising along half 1 and falling along half 2 (one extremum, at the join); otherwise
   larger n are tried, up to max_polygon_size (where no halves join at the first
   JOIN_TRIES sizes, the corner is refused).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..curves.bezier import elevate_degree
from ..checks import REVERSAL_TOLERANCE, STRAIGHT_TOLERANCE
from ..errors import EulerFilletError, NoSolutionError
from .half import choose_n
from ..curves.halves import euler_half, split_turning
from ..fairness.monotone import critical_angle, curvature_is_monotone
from ..blends.hermite_g2 import g2_one_cubic
from ..methods import BEZIER, BSPLINE, MethodLike, method_of
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..curves.segments import Segment, SegmentKind

FloatArray = NDArray[np.float64]

#: Lowest degree the halves are written at: poles 2 and d - 2 must differ (step 2).
MIN_DEGREE = 5
#: Samples locating the largest |curvature| of a B-spline fillet before it is refined.
PEAK_SAMPLES = 2001
#: Points per step narrowing the bracket of that largest |curvature|.
REFINE_POINTS = 1025
#: Polygon sizes tried, from the first, before a corner whose halves join at none of them is
#: refused: on the real profiles of tests/corpus, every corner rounded next to curves had
#: halves that join at its first size, and none without them there had them at a larger one.
JOIN_TRIES = 3
#: Newton (Broyden) steps at most on the halves' first turning angles, the residual (rad) at
#: which they stop, and the forward-difference step of their Jacobian.
NEWTON_STEPS = 12
SETTLED = 1e-13
JACOBIAN_STEP = 1e-7


@dataclass(slots=True)
class CurvedCorner:
    """A fillet next to curved edges: its curves in path order (two Bézier halves, or one
    cubic B-spline from hermite_g2), the Euler polygon size n, the curve degree d, the
    halves' turnings beta_1 and beta_2 (None for the B-spline), the largest |curvature| and
    the point where the curvature has it, the fillet's one extremum (the halves' join, or
    the cubic's point found by curvature_extremum)."""

    segments: tuple[Segment, ...]
    polygon_size: int
    degree: int
    split: Optional[tuple[float, float]]
    max_curvature: float
    extremum: FloatArray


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


def first_turning(kappa: float, edge: float, n: int) -> float:
    """theta_1 giving the end curvature kappa = (n - 1)/n sin(theta_1) / l (§2.3)."""
    return float(np.arcsin(np.clip(kappa * edge * n / (n - 1), -1.0, 1.0)))


def solve_halves(alpha: float, te: complex, pe: complex, ks: float, ke: float, n: int,
                 near: Optional[tuple[float, float]] = None) -> Optional[tuple[float, float, float, tuple[float, float]]]:
    """(beta_1, l_1, l_2, (theta_1 of half 1, of half 2)) with the halves' end curvatures
    kappa_S, kappa_E (canonical frame): theta = G(theta), where G(theta) is
    first_turning(kappa, l) of the edges l that (C1)-(C2) give for the first turning angles
    theta, solved by Newton's method on G(theta) - theta (``_newton``), from ``near`` (the
    angles of another polygon size's halves, where given and Newton reaches the root from
    them), else from G(0) (where halves of no end curvature do not join: from G of the angles
    that edges of |P_E - P_S| / 2n give); or None.  (The plain iteration theta <- G(theta)
    converges where G is a contraction, but next to curves whose curvature the fillet nearly
    continues the fixed point repels it.)"""
    def turnings(theta: np.ndarray) -> Optional[tuple[np.ndarray, tuple[float, float, float]]]:
        solved = split_turning(alpha, te, pe, n, BEZIER, (float(theta[0]), float(theta[1])))
        if solved is None:
            return None
        _, l1, l2 = solved
        return np.array([first_turning(ks, l1, n), first_turning(ke, l2, n)]), solved

    if near is not None:
        found = _newton(turnings, np.array(near, dtype=float))
        if found is not None:
            return found
    start = turnings(np.zeros(2))
    if start is None:
        guess = abs(pe) / (2 * n)
        start = turnings(np.array([first_turning(ks, guess, n), first_turning(ke, guess, n)]))
        if start is None:
            return None
    return _newton(turnings, start[0])


def _newton(turnings, theta: np.ndarray) -> Optional[tuple[float, float, float, tuple[float, float]]]:
    """The root of G(theta) - theta from ``theta``: Newton's method with a forward-difference
    Jacobian (steps JACOBIAN_STEP), updated by Broyden's rank-one formula after each step and
    taken afresh where a step does not shrink the residual; None where G is undefined on the
    way or NEWTON_STEPS do not reach SETTLED."""
    here = turnings(theta)
    jacobian = None
    for _ in range(NEWTON_STEPS):
        if here is None:
            return None
        residual = here[0] - theta
        if np.abs(residual).max() <= SETTLED:
            return (*here[1], (float(here[0][0]), float(here[0][1])))
        if jacobian is None:
            jacobian = np.empty((2, 2))
            for j in range(2):
                moved = theta.copy()
                moved[j] += JACOBIAN_STEP
                shifted = turnings(moved)
                if shifted is None:
                    return None
                jacobian[:, j] = (shifted[0] - moved - residual) / JACOBIAN_STEP
        try:
            step = np.linalg.solve(jacobian, -residual)
        except np.linalg.LinAlgError:
            return None
        following = theta + step
        if not np.all(np.isfinite(following)) or np.abs(following).max() >= 0.5 * np.pi:
            return None
        there = turnings(following)
        if there is None:
            return None
        change = (there[0] - following) - residual
        if np.abs(there[0] - following).max() >= np.abs(residual).max():
            jacobian = None                    # no progress: a fresh Jacobian at the new point
        else:
            jacobian = jacobian + np.outer(change - jacobian @ step, step) / float(step @ step)
        theta, here = following, there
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
        raise NoSolutionError(f"the fillet would turn by {np.degrees(alpha):.6g} deg between its ends on the "
                              "neighbours: too close to a reversal or no turn to round", corner=label)

    def canonical(z: complex) -> complex:
        w = z * rotation
        return w if sign > 0 else w.conjugate()

    z_e = canonical(_as_complex(p_e - p_s))
    w_te = canonical(_as_complex(t_e))
    start = int(choose_n(np.array([alpha]), [label], BEZIER, polygon_size, max_polygon_size)[0])
    sizes = [start] if polygon_size else range(start, max_polygon_size + 1)
    reached = False
    near = None
    for tried, n in enumerate(sizes, 1):
        solved = solve_halves(alpha, w_te, z_e, sign * ks, sign * ke, n, near)
        if solved is None:
            if not reached and tried >= JOIN_TRIES:
                break
            continue
        reached = True
        beta1, l1, l2, theta = solved
        near = theta
        if 2.0 * max(beta1, alpha - beta1) > critical_angle(n, BEZIER) and not polygon_size:
            continue
        first = l1 * euler_half(beta1, n, BEZIER, theta[0])[0]
        second = z_e - l2 * w_te * np.conj(euler_half(alpha - beta1, n, BEZIER, theta[1])[0])[::-1]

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
            return CurvedCorner(segments, n, degree, (sign * beta1, sign * (alpha - beta1)), peak, half1[-1].copy())
    if not reached:
        raise NoSolutionError(
            f"no two Euler halves join G2 between the fillet's ends on the neighbours (turning "
            f"{np.degrees(sign * alpha):.4g} deg between them, curvature {ks:.4g} and {ke:.4g} there)", corner=label)
    raise NoSolutionError(
        f"the neighbours' curvature (kappa {ks:.6g} and {ke:.6g}) leaves no fair fillet (one curvature extremum) "
        f"up to polygon size {sizes[-1]} (a larger max_polygon_size may round it)", corner=label)


def _rising(segment: Segment, t: FloatArray) -> NDArray[np.bool_]:
    """Whether |kappa| rises at t: sign(P' x P'') N(t) > 0, N = (P' x P^(3)) |P'|^2 -
    3 (P' x P'')(P' . P''), the numerator of d kappa / dt (the polynomial of
    monotone.curvature_derivative_numerator, §2.4)."""
    _, d1, d2, d3 = segment.derivatives(t, 3)
    c12 = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    c13 = d1[:, 0] * d3[:, 1] - d1[:, 1] * d3[:, 0]
    numerator = c13 * np.einsum("ij,ij->i", d1, d1) - 3.0 * c12 * np.einsum("ij,ij->i", d1, d2)
    return np.sign(c12) * numerator > 0.0


def curvature_extremum(segment: Segment) -> tuple[float, float]:
    """(t*, |kappa(t*)|) of the largest |curvature| of a one-extremum segment: the best of
    PEAK_SAMPLES samples, then the bracket between its neighbours narrowed on where |kappa|
    stops rising (_rising), REFINE_POINTS points of it at a time (a bisection by
    REFINE_POINTS - 1 parts per step), down to the float resolution of t (at a knot of a
    cubic B-spline, where d kappa / dt jumps, the knot itself)."""
    lo, hi = segment.domain
    t = np.linspace(lo, hi, PEAK_SAMPLES)
    k = np.abs(segment.curvature(t))
    i = int(np.argmax(k))
    a, b = t[max(i - 1, 0)], t[min(i + 1, len(t) - 1)]
    if not (_rising(segment, np.array([a]))[0] and not _rising(segment, np.array([b]))[0]):
        return float(t[i]), float(k[i])          # the largest |curvature| at an end of the domain
    while True:
        inner = np.unique(np.clip(np.linspace(a, b, REFINE_POINTS)[1:-1], a, b))
        inner = inner[(inner > a) & (inner < b)]
        if inner.size == 0:
            break
        rising = _rising(segment, inner)
        j = int(np.argmin(rising)) if not rising.all() else inner.size   # the first that stops rising
        a, b = (inner[j - 1] if j > 0 else a), (inner[j] if j < inner.size else b)
    peak = np.abs(segment.curvature(np.array([a, b])))
    best = int(np.argmax(peak))
    return float((a, b)[best]), float(peak[best])


def corner_next_to_curves(
    ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
    method: MethodLike = BEZIER, label: object = "corner", polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> CurvedCorner:
    """The fillet of a corner next to curved edges in the method's form: Euler Bézier, the two
    halves of curved_corner; Euler B-spline, the one cubic of hermite_g2.g2_one_cubic (G2
    Hermite on one equal-edge polygon) where it has exactly one curvature extremum (proved
    there), else the two Bézier halves."""
    if method_of(method) is BSPLINE:
        try:
            blend = g2_one_cubic(ps, ts, ks, pe, te, ke, polygon_size=polygon_size,
                                 max_polygon_size=max_polygon_size)
        except EulerFilletError:
            blend = None
        if blend is not None and blend.extrema == 1:
            (segment,) = blend.segments
            t, peak = curvature_extremum(segment)
            return CurvedCorner((segment,), blend.polygon_size, blend.degree, None, peak,
                                segment.points(np.array([t]))[0])
    return curved_corner(ps, ts, ks, pe, te, ke, label=label, polygon_size=polygon_size,
                         max_polygon_size=max_polygon_size)
