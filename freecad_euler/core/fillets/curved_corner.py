"""G2 fillets at corners next to curved edges (docs/method.md §3.3): CurvedCornerSolver.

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
   root in beta_1 in (0, alpha) bracketed on a grid and refined by regula falsi
   (halves.split_turnings).  The join is the fillet's one curvature extremum, as on the
   bisector of a line-line corner.
2. End curvature: the halves' end curvatures (n - 1)/n sin(theta_1) / l (§2.3) give
   theta_1 = asin(kappa l n / (n - 1)) per half; theta_1 = G(theta_1), G the theta_1 of the
   edges that (C1)-(C2) give, is solved by Newton's method (solve_halves).  Each half is raised to degree d >= 5 (exact degree elevation)
   and the end curvature's residual removed by moving pole 2 (half 2: pole d - 2) along the
   end's normal: the end points and tangents (poles 0, 1) and the join (poles d - 2 ... d
   of half 1, 0 ... 2 of half 2) are untouched, so the fillet is G2 at both ends and inside.
3. Fairness: the exact Bernstein test with the solvers' margin (fairness.extrema) must
   prove the curvature rising along half 1 and falling along half 2 (one extremum, at the
   join); the polygon sizes are tried in Algorithm 1's order (the smallest first, up to
   max_polygon_size), the first fair one is the fillet (fairness.order without the energy:
   every candidate has two halves and one extremum).  Where no halves join at the first
   ``join_tries`` sizes, the corner is refused.

A method with a layout of one curve on the whole Euler polygon (EulerMethod.g2_layouts,
the Euler B-spline's uniform cubic) first takes the one cubic of G2 runs
(curves/g2_homotopy.py) from (P_S, T_S, kappa_S) to (P_E, T_E, kappa_E) with exactly one
curvature extremum, the fairest of its plan (fairness.order); where none has one, the two
Bézier halves.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import REVERSAL_TOLERANCE, STRAIGHT_TOLERANCE, check_max_polygon_size, check_polygon_size
from ..curves.bezier import bernstein_basis, elevate_degree
from ..curves.bspline import insert_knot
from ..curves.g2_homotopy import RunCurves, choose_runs, g2_datum, meets_g2_ends, world_segments
from ..curves.g2_runs import g2_terms, run_sizes, search_sizes
from ..curves.halves import euler_half, split_turning
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..curves.segments import Segment, SegmentKind
from ..errors import NoSolutionError
from ..fairness.energy import curve_metrics
from ..fairness.extrema import MARGIN, count_extrema, numerator, piece_signs
from ..fairness.monotone import critical_angle
from ..fairness.order import Attempt, Outcome, summary
from ..methods import BEZIER, MethodLike, method_of
from ..numerics.roots import illinois
from .half import choose_n

FloatArray = NDArray[np.float64]

#: The one cubic's run shares (first, middle, last, edge ratio 1): the G2 blend's shares
#: that a curve on the whole polygon takes (blends/hermite_g2.RUN_SHARES with ratio 1).
ONE_CUBIC_SHARES = ((0.25, 1.0, 0.25, 1.0), (0.5, 1.0, 0.5, 1.0), (1.0, 1.0, 1.0, 1.0), (1.0, 0.25, 1.0, 1.0),
                    (0.0, 1.0, 0.0, 1.0))


@dataclass(frozen=True)
class CurvedCornerSettings:
    """The solver's settings: the margin of its extremum tests, the lowest degree of the
    halves (poles 2 and d - 2 must differ); Newton's (Broyden's) steps at most on the halves'
    first turning angles, the residual (rad) at which they stop and the forward-difference
    step of their Jacobian; the polygon sizes tried, from the first, before a corner whose
    halves join at none of them is refused (on the real profiles of tests/corpus every corner
    rounded next to curves had halves that join at its first size, and none without them
    there had them at a larger one); the one cubic's run shares and polygon-size step."""

    margin: float = MARGIN
    min_degree: int = 5
    newton_steps: int = 12
    settled: float = 1e-13
    jacobian_step: float = 1e-7
    join_tries: int = 3
    one_cubic_shares: tuple[tuple[float, ...], ...] = ONE_CUBIC_SHARES
    size_step: int = 4


@dataclass(slots=True)
class CurvedCorner:
    """A fillet next to curved edges: its pieces in path order (two Bézier halves, or one
    cubic B-spline), the Euler polygon size n, the curve degree d, the halves' turnings
    beta_1 and beta_2 (None for the B-spline), the largest |curvature| and the point where
    the curvature has it, the fillet's one extremum (the halves' join, or the cubic's point
    found by curvature_extremum); attempts: what the solver tried (fairness.order.Attempt)."""

    segments: tuple[Segment, ...]
    polygon_size: int
    degree: int
    split: Optional[tuple[float, float]]
    max_curvature: float
    extremum: FloatArray
    attempts: tuple[Attempt, ...] = field(default=())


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


def _as_xy(z: NDArray[np.complex128]) -> FloatArray:
    return np.column_stack([z.real, z.imag])


def bezier_spans(segment: Segment) -> FloatArray:
    """The Bézier spans (k, p + 1, d) of a clamped B-spline segment, by knot insertion (exact)."""
    poles, knots, p = segment.poles, np.asarray(segment.knots, dtype=float), segment.degree
    for u in np.unique(knots[p + 1:-p - 1]):
        while np.count_nonzero(knots == u) < p:
            poles, knots = insert_knot(poles, knots, p, u)
    return np.stack([poles[i:i + p + 1] for i in range(0, len(poles) - 1, p)])


def curvature_extremum(segment: Segment, spans: Optional[FloatArray] = None) -> tuple[float, float]:
    """(t*, |kappa(t*)|) of the largest |curvature| of a one-extremum cubic B-spline segment
    on its Bézier spans (k, 4, 2) (default: bezier_spans; span j on [j, j + 1] of the clamped
    parameter, the knots of a clamped uniform B-spline): the first point where
    sign(kappa) N(t) (N: fairness.extrema.numerator, the dkappa/dt numerator, exact in
    Bernstein form) turns from rising to falling -- inside a span, refined by regula falsi on
    its Bernstein polynomial (numerics.roots.illinois), or at a knot -- else the end of the
    domain with the larger |kappa|."""
    spans = bezier_spans(segment) if spans is None else spans
    lo, hi = segment.domain
    sign = 1.0 if float(np.mean(segment.curvature(segment.parameters(9)))) >= 0.0 else -1.0
    rows = sign * numerator(spans)
    degree = rows.shape[1] - 1
    for j, row in enumerate(rows):
        if row[0] > 0.0 > row[-1]:
            root = illinois(lambda x, _: bernstein_basis(degree, x) @ row, np.zeros(1), np.ones(1), row[:1], row[-1:])
            t = float(lo + j + root[0])
            return t, float(abs(segment.curvature(np.array([t]))[0]))
        if j + 1 < len(rows) and row[-1] > 0.0 >= rows[j + 1][0]:
            t = float(lo + j + 1)
            return t, float(abs(segment.curvature(np.array([t]))[0]))
    ends = np.abs(segment.curvature(np.array([lo, hi])))
    best = int(np.argmax(ends))
    return float((lo, hi)[best]), float(ends[best])


class CurvedCornerSolver:
    """The fillet of a corner next to curved edges in one method's form (module docstring):
    settings hold the margin, the fixed point's limits and the one cubic's plan; solve()
    returns the CurvedCorner with its attempts or raises NoSolutionError (what was tried,
    naming the corner).

    >>> from freecad_euler.core import CircularArc
    >>> pe, te, ke = CircularArc((-5.0, 0.0), 5.0, 0.0, np.pi / 2).frame(1.0)
    >>> corner = CurvedCornerSolver("bezier").solve([-1, 0], [1, 0], 0.0, pe, te, ke)
    >>> len(corner.segments), corner.degree >= 5, corner.attempts[-1].outcome
    (2, True, <Outcome.SOLVED: 'solved'>)
    """

    def __init__(self, method: MethodLike = BEZIER, settings: CurvedCornerSettings = CurvedCornerSettings()) -> None:
        self.method = method_of(method)
        self.settings = settings

    def solve(self, ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
              label: object = "corner", polygon_size: Optional[int] = None,
              max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE) -> CurvedCorner:
        attempts: list[Attempt] = []
        if True in self.method.g2_layouts:         # a layout of one curve on the whole polygon
            corner = self.one_curve(ps, ts, ks, pe, te, ke, polygon_size, max_polygon_size, attempts)
            if corner is not None:
                return corner
        return self.halves(ps, ts, ks, pe, te, ke, label, polygon_size, max_polygon_size, attempts)

    def one_curve(self, ps, ts, ks, pe, te, ke, polygon_size, max_polygon_size,
                  attempts: list[Attempt]) -> Optional[CurvedCorner]:
        """The one curve of G2 runs on the whole polygon with exactly one curvature extremum,
        the fairest of the plan; None where none has one (its attempts appended)."""
        method, settings = self.method, self.settings
        search = search_sizes(polygon_size, max_polygon_size)
        data = g2_datum(np.asarray(ps, dtype=float)[:2], np.asarray(ts, dtype=float)[:2], ks,
                        np.asarray(pe, dtype=float)[:2], np.asarray(te, dtype=float)[:2], ke)
        entries = [e for e in run_sizes(search, method, settings.one_cubic_shares, step=settings.size_step) if e[3]]
        entries.sort(key=lambda e: max(e[0]))
        configurations = [(data.datum, g2_terms(sizes, method, ratio, joined, pieces))
                           for sizes, pieces, ratio, joined in entries]
        labels = [f"one curve on runs {e[0]}" for e in entries]
        placed: dict[int, tuple] = {}

        def accept(k: int, run: RunCurves) -> Optional[str]:
            segments, world = world_segments(run, data, method)
            if not meets_g2_ends(segments, data, run=run, method=method):
                return "misses the end conditions"
            if count_extrema([list(method.bezier_spans(run.polygons[0]))], settings.margin)[0] != 1:
                return "not one curvature extremum"
            placed[k] = (segments, world)
            return None

        best, runs, tried = choose_runs(data.datum, configurations, labels, 1, method, 1, settings.margin, accept)
        attempts += tried
        if best is None:
            return None
        chosen = runs[best]
        (segment,), world = placed[best]
        t, peak = curvature_extremum(segment, method.bezier_spans(world[0]))
        return CurvedCorner((segment,), max(chosen.terms.sizes), method.curve_degree(max(chosen.terms.sizes)), None,
                            peak, segment.points(np.array([t]))[0], tuple(attempts))

    def halves(self, ps, ts, ks, pe, te, ke, label, polygon_size, max_polygon_size,
               attempts: list[Attempt]) -> CurvedCorner:
        """The two Euler Bézier halves (module docstring, steps 1-3)."""
        settings = self.settings
        limit = check_max_polygon_size(max_polygon_size)
        fixed = check_polygon_size(polygon_size)
        p_s, p_e = np.asarray(ps, dtype=float)[:2], np.asarray(pe, dtype=float)[:2]
        t_s = np.asarray(ts, dtype=float)[:2] / np.hypot(*np.asarray(ts, dtype=float)[:2])
        t_e = np.asarray(te, dtype=float)[:2] / np.hypot(*np.asarray(te, dtype=float)[:2])
        zts = complex(*t_s)
        rotation = np.conj(zts)
        alpha = float(np.angle(complex(*t_e) * rotation))
        sign = 1.0 if alpha >= 0.0 else -1.0
        alpha = abs(alpha)
        if not STRAIGHT_TOLERANCE <= alpha <= np.pi - REVERSAL_TOLERANCE:
            raise NoSolutionError(f"the fillet would turn by {np.degrees(alpha):.6g} deg between its ends on the "
                                  "neighbours: too close to a reversal or no turn to round", corner=label)

        def canonical(z: complex) -> complex:
            w = z * rotation
            return w if sign > 0 else w.conjugate()

        z_e, w_te = canonical(complex(*(p_e - p_s))), canonical(complex(*t_e))
        start = int(choose_n(np.array([alpha]), [label], BEZIER, fixed, limit)[0])
        sizes = [start] if fixed else range(start, limit + 1)
        chord = float(np.hypot(*(p_e - p_s)))
        near, reached = None, False
        for tried, n in enumerate(sizes, 1):
            what = f"two Euler Bézier halves, n = {n}"
            solved = self.solve_halves(alpha, w_te, z_e, sign * ks, sign * ke, n, near)
            if solved is None:
                attempts.append(Attempt(what, Outcome.UNSOLVED, 2, detail="no G2 join of two halves"))
                if not reached and tried >= settings.join_tries:
                    break
                continue
            reached = True
            beta1, l1, l2, theta = solved
            near = theta
            if 2.0 * max(beta1, alpha - beta1) > critical_angle(n, BEZIER) and not fixed:
                attempts.append(Attempt(what, Outcome.REFUSED, 2, detail="a half beyond the critical angle"))
                continue
            first = l1 * euler_half(beta1, n, BEZIER, theta[0])[0]
            second = z_e - l2 * w_te * np.conj(euler_half(alpha - beta1, n, BEZIER, theta[1])[0])[::-1]

            def world(z: NDArray[np.complex128]) -> FloatArray:
                z = z if sign > 0 else np.conj(z)
                return p_s + _as_xy(z * zts)

            degree = max(n, settings.min_degree)
            half1 = set_start_curvature(elevate_degree(world(first), degree), ks)
            half2 = set_end_curvature(elevate_degree(world(second), degree), ke)
            half1[0], half2[-1] = p_s, p_e
            half2[0] = half1[-1]
            segments = (Segment(SegmentKind.BEZIER, degree, half1), Segment(SegmentKind.BEZIER, degree, half2))
            energy, peak, _, _ = curve_metrics([[half1 / chord, half2 / chord]])
            if not self.is_fair(segments, sign):
                attempts.append(Attempt(what, Outcome.TOO_MANY_EXTREMA, 2, energy=float(energy[0]),
                                        kappa_max=float(peak[0]), detail="not rising to the join and falling after"))
                continue
            attempts.append(Attempt(what, Outcome.SOLVED, 2, 1, float(energy[0]), float(peak[0])))
            top = float(np.abs(segments[0].curvature(np.array([1.0])))[0])
            return CurvedCorner(segments, n, degree, (sign * beta1, sign * (alpha - beta1)), top, half1[-1].copy(),
                                tuple(attempts))
        if not reached:
            reason = (f"no two Euler halves join G2 between the fillet's ends on the neighbours (turning "
                      f"{np.degrees(sign * alpha):.4g} deg between them, curvature {ks:.4g} and {ke:.4g} there)")
        else:
            reason = (f"the neighbours' curvature (kappa {ks:.6g} and {ke:.6g}) leaves no fair fillet (one curvature "
                      f"extremum) up to polygon size {sizes[-1]} (a larger max_polygon_size may round it)")
        raise NoSolutionError(f"{reason}; {summary(attempts)}", corner=label, attempts=[str(a) for a in attempts])

    def solve_halves(self, alpha: float, te: complex, pe: complex, ks: float, ke: float, n: int,
                     near: Optional[tuple[float, float]] = None
                     ) -> Optional[tuple[float, float, float, tuple[float, float]]]:
        """(beta_1, l_1, l_2, (theta_1 of half 1, of half 2)) with the halves' end curvatures
        kappa_S, kappa_E (canonical frame): theta = G(theta), where G(theta) is
        first_turning(kappa, l) of the edges l that (C1)-(C2) give for the first turning
        angles theta, solved by Newton's method on G(theta) - theta (``newton``), from
        ``near`` (the angles of another polygon size's halves, where given and Newton reaches
        the root from them), else from G(0) (where halves of no end curvature do not join:
        from G of the angles that edges of |P_E - P_S| / 2n give); or None.  (The plain
        iteration theta <- G(theta) converges where G is a contraction, but next to curves
        whose curvature the fillet nearly continues the fixed point repels it.)"""
        def turnings(theta: FloatArray) -> Optional[tuple[FloatArray, tuple[float, float, float]]]:
            solved = split_turning(alpha, te, pe, n, BEZIER, (float(theta[0]), float(theta[1])))
            if solved is None:
                return None
            _, l1, l2 = solved
            return np.array([first_turning(ks, l1, n), first_turning(ke, l2, n)]), solved

        if near is not None:
            found = self.newton(turnings, np.array(near, dtype=float))
            if found is not None:
                return found
        start = turnings(np.zeros(2))
        if start is None:
            guess = abs(pe) / (2 * n)
            start = turnings(np.array([first_turning(ks, guess, n), first_turning(ke, guess, n)]))
            if start is None:
                return None
        return self.newton(turnings, start[0])

    def newton(self, turnings, theta: FloatArray) -> Optional[tuple[float, float, float, tuple[float, float]]]:
        """The root of G(theta) - theta from ``theta``: Newton's method with a
        forward-difference Jacobian (steps ``jacobian_step``), updated by Broyden's rank-one
        formula after each step and taken afresh where a step does not shrink the residual;
        None where G is undefined on the way or ``newton_steps`` do not reach ``settled``."""
        settings = self.settings
        here = turnings(theta)
        jacobian = None
        for _ in range(settings.newton_steps):
            if here is None:
                return None
            residual = here[0] - theta
            if np.abs(residual).max() <= settings.settled:
                return (*here[1], (float(here[0][0]), float(here[0][1])))
            if jacobian is None:
                jacobian = np.empty((2, 2))
                for j in range(2):
                    moved = theta.copy()
                    moved[j] += settings.jacobian_step
                    shifted = turnings(moved)
                    if shifted is None:
                        return None
                    jacobian[:, j] = (shifted[0] - moved - residual) / settings.jacobian_step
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

    def is_fair(self, segments: tuple[Segment, ...], sign: float) -> bool:
        """The exact test with the margin (fairness.extrema.piece_signs) that the curvature
        rises along half 1 and falls along half 2, in the frame where the fillet turns left
        (y mirrored when sign < 0).  Then the join is the one curvature extremum."""
        flip = np.array([1.0, sign])
        (first, second), = piece_signs([[segments[0].poles * flip, segments[1].poles * flip]], self.settings.margin)
        return first is not None and second is not None and set(first) <= {1} and set(second) <= {-1}


def curved_corner(
    ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
    label: object = "corner", polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> CurvedCorner:
    """The two Euler Bézier halves from (P_S, T_S, kappa_S) to (P_E, T_E, kappa_E) with one
    curvature extremum (module docstring); ``label`` names the corner in errors.  Raises
    NoSolutionError where no n up to max_polygon_size gives a fair fillet."""
    return CurvedCornerSolver(BEZIER).solve(ps, ts, ks, pe, te, ke, label=label, polygon_size=polygon_size,
                                            max_polygon_size=max_polygon_size)


def corner_next_to_curves(
    ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
    method: MethodLike = BEZIER, label: object = "corner", polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> CurvedCorner:
    """The fillet of a corner next to curved edges in the method's form
    (CurvedCornerSolver(method).solve): Euler Bézier, two halves; Euler B-spline, the one
    cubic of G2 runs where it has exactly one curvature extremum, else the two Bézier
    halves."""
    return CurvedCornerSolver(method).solve(ps, ts, ks, pe, te, ke, label=label, polygon_size=polygon_size,
                                            max_polygon_size=max_polygon_size)


