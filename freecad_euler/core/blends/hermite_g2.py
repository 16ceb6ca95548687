"""Planar G2 Hermite Euler blends: P_S, T_S, k_S to P_E, T_E, k_E (issue 11, item 2).

The blend's N = n_A + n_B + n_C edges, end to end, have turning angles that run linearly in
three runs (an Euler polygon each, Definition 1.1, of edge l in the middle run and rho l in
the outer runs): theta_S -> theta_a-, theta_a+ -> theta_b-, theta_b+ -> theta_E, tau = M g
(g2_map).  Two layouts (EulerMethod.g2_layouts): a curve per run, each on its run's own
polygon and joined G2 to the next (Euler Bézier: Bézier curves of degrees n_A, n_B, n_C
sharing the joint vertices; Euler B-spline: three clamped uniform cubics, the joint edge
turned by -sigma (theta_- + theta_+) so the tangent is continuous), or one curve on the whole
polygon (the uniform cubic B-spline, C2; rho = 1).  In the first layout a run may also be a
chain of m_j Euler polygons of n_j edges each (euler_chain.py): the turning angles continue
one linear sequence across the chain's joints, so the curves there meet G2 as at the run
joints, and each polygon keeps at most max_polygon_size edges while the run turns m_j times
less per vertex (where one polygon's curve ripples, or its end curvature cannot be met).
The curvature next to an end of a curve of edge l_j is kappa l_j = u =
EulerMethod.end_curvature_unit(theta, n)

    Bézier:    u = (n - 1)/n sin(theta)     (kappa_0 = (n - 1)/n |d_1 x d_2| / |d_1|^3)
    B-spline:  u = sin(theta) / cos^3(theta / 2)   (from eq. 9's P', P'')

and its inverse end_turning gives every turning angle from u: theta_S from k_S rho l,
theta_E from k_E rho l (the end curvatures exact), theta_a- from rho u_a, theta_a+ from
u_a = kappa_a l, alike at the second joint (so both curves at a joint have the same
curvature: G2).  In the frame of the unit chord along +x with a_S, a_E the angles from the
chord to T_S, T_E (principal), the edges point along phi_k = a_S - sigma theta_S +
sum_(j<=k) tau_j (sigma of method.hermite_weights: a curve's start tangent is sigma theta_1
off its first edge), and the three unknowns x = (l, u_a, u_b) solve

    sum_k tau_k - sigma (theta_S + theta_E) = a_E - a_S     (the turning, eq. 11 per curve)
    l sum_k omega_k r_k exp(i phi_k) = 1         (the blend's end minus start, eqs. 5, 15:
                                                  omega of each curve on its own edges,
                                                  r_k = rho on the outer runs, 1 else)

by Newton's method with the exact Jacobian along a homotopy from the straight polygon in
adaptive steps, vectorised over data and configurations (a row each, G2Stack): lambda (a_S,
a_E, k_S, k_E), lambda 0 -> 1, and where that path folds, first to the circular arc of the
same turning, then to the data (_path).
It is the discrete counterpart of three clothoid arcs (Bertolazzi-Frego's G2solve3arc).  The
solution is placed by the similarity that takes the blend's ends exactly to P_S and P_E.
The total turning is Theta = a_E - a_S with principal angles, or where that fails, the other
winding Theta - 2 pi sign(Theta) (windings) if it turns less or an end curvature turns its
way (where the end curvatures turn against Theta, the blend that turns the other way round
is the fair one).

Curvature extrema: on every Bézier piece (method.bezier_pieces of each curve: the Bézier
curve itself, a B-spline's spans) the sign of dk/dt is that of N(t) of monotone.py, whose
Bernstein sign sequence bezier.bernstein_signs proves; the sign changes along the blend
are its interior curvature extrema, accepted up to MAX_EXTREMA (two: what three
linear-curvature pieces have).  The layouts and run sizes are searched (run_sizes) for
the fewest extrema.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Iterator, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..fairness.extrema import count_extrema
from ..checks import MAX_TANGENT_ERROR, as_vector, check_chord, check_tangent
from ..errors import EulerFilletError
from .hermite import search_sizes
from ..methods import BEZIER, BSPLINE, EulerMethod, MethodLike, method_of
from ..fairness.monotone import curvature_derivative_numerator
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE, MIN_POLYGON_SIZE, as_xy
from ..curves.segments import Segment
from ..numerics.vectors import angle_between

FloatArray = NDArray[np.float64]

#: Most interior curvature extrema a G2 blend may have (three linear-curvature pieces).
MAX_EXTREMA = 2
#: Largest end-curvature error of a returned blend, relative to |k| + 1 / chord.
CURVATURE_TOLERANCE = 1e-9
#: Newton residual accepted on the homotopy's way, and at its end.
PATH_RESIDUAL = 1e-9
FINAL_RESIDUAL = 1e-14
#: Newton iterations per homotopy step, and the smallest step before giving up.
STEP_ITERATIONS = 8
MIN_STEP = 1.0 / 64.0
#: Run configurations tried: (first, middle, last) shares of the polygon size n and the outer
#: runs' edge ratio rho = l_A / l = l_C / l.  Short outer runs take the end curvatures to
#: the middle's within a short stretch; a short middle run keeps a curvature hump
#: (0 -> kappa -> 0) from a flat stretch, where the Euler curves ripple; outer runs of
#: short edges (a curve per run only) turn little while the curvature changes a lot, so the
#: middle curve is nearly the G1 Hermite curve of the data and high end curvatures are met;
#: both at once (outer runs of MIN_POLYGON_SIZE short edges) where large turnings need a
#: long middle run.
RUN_SHARES = ((0.25, 1.0, 0.25, 1.0), (0.5, 1.0, 0.5, 1.0), (1.0, 1.0, 1.0, 1.0), (1.0, 0.25, 1.0, 1.0),
              (1.0, 1.0, 1.0, 0.25), (1.0, 1.0, 1.0, 0.1), (1.0, 1.0, 1.0, 0.04), (0.0, 1.0, 0.0, 0.25),
              (0.0, 1.0, 0.0, 0.1))
#: Runs of unequal sizes, tried after RUN_SHARES: on data symmetric about the chord's
#: bisector, equal outer runs give kappa_a = kappa_b, a middle run of equal turning angles
#: whose curve ripples; unequal ones make its curvature a ramp (a dip or hump at one joint).
UNEQUAL_SHARES = ((1.0, 1.0, 0.0, 1.0), (0.0, 1.0, 1.0, 1.0), (1.0, 0.5, 0.0, 1.0), (0.5, 1.0, 0.0, 1.0))


#: Euler polygons per run (first, middle, last) of the chained configurations, in the order
#: tried (after the single-piece ones).
CHAIN_PIECES = ((1, 2, 1), (1, 3, 1), (2, 2, 2), (2, 4, 2), (3, 3, 3), (4, 4, 4))


@dataclass(slots=True)
class G2Blend:
    """A planar G2 Hermite Euler blend.

    method; sizes: the three Euler runs' polygon sizes (n_A, n_B, n_C); pieces: the Euler
    polygons per run (m_A, m_B, m_C), chained (module docstring); ratio: rho, the outer runs'
    edge over the middle's; joined: the layout (True: one curve on the whole polygon; False: a
    curve per piece); segments: the curves (a Bézier curve of degree n_j per piece, a cubic
    B-spline per piece, or one cubic B-spline); polygon: the curves' Euler polygons end to
    end in world coordinates (N + 1 poles for one curve, N + m_A + m_B + m_C for a curve per
    piece; equal edges within each run); edge: l, the middle run's; turnings: g = (theta_S, theta_a-,
    theta_a+, theta_b-, theta_b+, theta_E); curvatures: k_S, kappa_a, kappa_b, k_E (the
    joints' kappa = u / l of the solve, exact at Bézier joints); turning: Theta (from T_S to
    T_E); extrema: the proved number of interior curvature extrema.  polygon_size, degree
    and elevation read as a Blend's: the largest run, its curve degree, 0 (planar)."""

    method: EulerMethod
    sizes: tuple[int, int, int]
    pieces: tuple[int, int, int]
    ratio: float
    joined: bool
    segments: tuple[Segment, ...]
    polygon: FloatArray
    edge: float
    turnings: tuple[float, ...]
    curvatures: tuple[float, float, float, float]
    turning: float
    extrema: int

    @property
    def polygon_size(self) -> int:
        return max(self.sizes)

    @property
    def degree(self) -> int:
        return self.method.curve_degree(self.polygon_size)

    @property
    def elevation(self) -> float:
        return 0.0


@dataclass(frozen=True)
class G2Terms:
    """Per (sizes, pieces, ratio, layout, method): turning map M ((N - 1, 6), g2_map), phi = phi_0 +
    Phi g with the column of theta_S including -sigma ((N, 6)), the turning weights nu of
    Theta = nu g ((6,)); the outer runs' edge ratio l_A / l = l_C / l = rho, each edge's
    length over l ((N,)) and the chord weights omega times them; curves: the edge ranges
    [a, b) of the curves (one, or one per piece)."""

    sizes: tuple[int, int, int]
    pieces: tuple[int, int, int]
    ratio: float
    joined: bool
    curves: tuple[tuple[int, int], ...]
    turning_map: FloatArray
    phi: FloatArray
    nu: FloatArray
    sigma: float
    lengths: FloatArray
    omega: FloatArray


@lru_cache(maxsize=None)
def g2_terms(sizes: tuple[int, int, int], method: EulerMethod, ratio: float = 1.0,
             joined: bool = False, pieces: tuple[int, int, int] = (1, 1, 1)) -> G2Terms:
    """The constants of the G2 equations for runs of these sizes, pieces and this layout
    (module docstring): the total turning Theta = sum_k tau_k - sigma (theta_S + theta_E)
    (eq. 11 per curve, the joints' tau included), the chord weights omega of each curve
    (eqs. 9, 14) on its own edges."""
    sigma = method.hermite_weights(MIN_POLYGON_SIZE)[1]
    matrix = g2_map(tuple(sizes), joined, sigma, tuple(pieces))
    curve_sizes = [sum(sizes)] if joined else [n for n, m in zip(sizes, pieces) for _ in range(m)]
    cuts = np.concatenate([[0], np.cumsum(curve_sizes)])
    curves = tuple((int(a), int(b)) for a, b in zip(cuts[:-1], cuts[1:]))
    omega = np.concatenate([method.hermite_weights(b - a)[2] for a, b in curves])
    nu = matrix.sum(axis=0)
    nu[[0, 5]] -= sigma
    phi = np.vstack([np.zeros((1, 6)), np.cumsum(matrix, axis=0)])
    phi[:, 0] -= sigma
    lengths = np.repeat([ratio, 1.0, ratio], [n * m for n, m in zip(sizes, pieces)])
    for array in (phi, lengths, nu):
        array.setflags(write=False)
    return G2Terms(sizes, pieces, ratio, joined, curves, matrix, phi, nu, sigma, lengths, omega * lengths)


@lru_cache(maxsize=None)
def g2_map(sizes: tuple[int, int, int], joined: bool, sigma: float,
           pieces: tuple[int, int, int] = (1, 1, 1)) -> FloatArray:
    """(N - 1, 6) matrix M, tau = M g: the turning angles at the vertices 1 ... N - 1 of the
    N edges end to end, linear over each run from g = (theta_S, theta_a-, theta_a+, theta_b-,
    theta_b+, theta_E).  joined (one curve on the whole polygon, one piece per run): the
    runs meet at the joint vertices, which take the earlier run's value.  Else (a curve per
    piece): run j is a chain of m_j = pieces[j] Euler polygons of n_j edges whose turning
    angles continue one sequence (euler_chain.py): piece k's inner vertices i = 0 ... n_j - 2
    take w = (k (n_j - 2) + i) / (m_j (n_j - 2)) of the way.  Between two curves the last
    edge of one turns to the first of the next by -sigma (theta_- + theta_+): the first curve
    ends along its last edge turned by -sigma theta_-, the next starts along its first edge
    turned by sigma theta_+ (eq. 7), so the tangent is continuous (0 for Bézier pieces,
    whose polygons share the joint vertex); within a run theta_- = theta_+."""
    if joined:
        cuts = np.concatenate([[0], np.cumsum(sizes)])
        edges = int(cuts[-1])
        matrix = np.zeros((edges - 1, 6))
        for j in range(3):
            first, last = max(cuts[j], 1), min(cuts[j + 1], edges - 1)
            run = np.arange(first, last + 1)
            w = (run - first) / (last - first)
            if j > 0:
                run, w = run[1:], w[1:]
            matrix[run - 1, 2 * j] = 1.0 - w
            matrix[run - 1, 2 * j + 1] = w
        matrix.setflags(write=False)
        return matrix
    matrix = np.zeros((sum(m * n for m, n in zip(pieces, sizes)) - 1, 6))
    start = 0
    for j, (n, m) in enumerate(zip(sizes, pieces)):
        for k in range(m):
            w = (k * (n - 2) + np.arange(n - 1)) / (m * (n - 2))
            rows = start + np.arange(n - 1)
            matrix[rows, 2 * j] = 1.0 - w
            matrix[rows, 2 * j + 1] = w
            start += n
            if k + 1 < m:                     # the joint vertex inside the run
                matrix[start - 1, 2 * j:2 * j + 2] = -2.0 * sigma * np.array([1.0 - w[-1], w[-1]])
            elif j < 2:                       # the joint vertex between runs j and j + 1
                matrix[start - 1, [2 * j + 1, 2 * j + 2]] = -sigma
    matrix.setflags(write=False)
    return matrix


@dataclass(frozen=True)
class G2Stack:
    """The G2 equations' terms of several configurations, a row each (so that one homotopy
    solves them all at once): sizes (K, 3), ratio (K,), phi (K, N, 6), nu (K, 6) and omega
    (K, N) of G2Terms, padded to the longest polygon with edges of chord weight 0."""

    sizes: NDArray[np.int_]
    ratio: FloatArray
    phi: FloatArray
    nu: FloatArray
    omega: FloatArray

    def take(self, rows: NDArray[np.int_]) -> "G2Stack":
        """The rows' terms."""
        return G2Stack(self.sizes[rows], self.ratio[rows], self.phi[rows], self.nu[rows], self.omega[rows])


def stack_terms(configurations: list[G2Terms]) -> G2Stack:
    """G2Stack of the configurations, in order."""
    edges = max(len(terms.omega) for terms in configurations)
    phi = np.zeros((len(configurations), edges, 6))
    omega = np.zeros((len(configurations), edges))
    for row, terms in enumerate(configurations):
        phi[row, :len(terms.omega)] = terms.phi
        omega[row, :len(terms.omega)] = terms.omega
    return G2Stack(np.array([terms.sizes for terms in configurations]),
                   np.array([terms.ratio for terms in configurations]), phi,
                   np.array([terms.nu for terms in configurations]), omega)


def turning_angles(x: FloatArray, data: FloatArray, stack: G2Stack,
                   method: EulerMethod) -> tuple[FloatArray, FloatArray]:
    """g (K, 6) at x = (l, u_a, u_b) (u = kappa l at the joints) and dg/dx (K, 6, 3): the
    end angles from k_S l and k_E l, the joint angles of each run from u_a, u_b."""
    l = x[:, 0]
    n_a, n_b, n_c = stack.sizes.T
    rho = stack.ratio
    columns = [(data[:, 2] * l * rho, n_a, 0, data[:, 2] * rho), (x[:, 1] * rho, n_a, 1, rho),
               (x[:, 1], n_b, 1, 1.0), (x[:, 2], n_b, 2, 1.0), (x[:, 2] * rho, n_c, 2, rho),
               (data[:, 3] * l * rho, n_c, 0, data[:, 3] * rho)]
    g = np.empty((len(x), 6))
    dg = np.zeros((len(x), 6, 3))
    for j, (u, n, var, factor) in enumerate(columns):
        g[:, j], slope = method.end_turning(u, n)
        dg[:, j, var] = slope * factor
    return g, dg


def _residual(x: FloatArray, data: FloatArray, stack: G2Stack, method: EulerMethod):
    """Residuals (K, 3) of (turning, Re, Im of the chord equation) and their Jacobian (K, 3, 3)
    at x = (l, u_a, u_b) for data (a_S, a_E, k_S, k_E) (K, 4), unit chord, row k solving
    the equations of the stack's row k."""
    l = x[:, 0]
    g, dg = turning_angles(x, data, stack, method)
    e = np.exp(1j * (data[:, :1] + np.einsum("knj,kj->kn", stack.phi, g)))
    weighted = e * stack.omega
    chord = weighted.sum(axis=1)
    dchord = np.einsum("kj,kjv->kv", 1j * l[:, None] * np.einsum("kn,knj->kj", weighted, stack.phi), dg)
    dchord[:, 0] += chord
    turn = np.einsum("kj,kj->k", g, stack.nu)
    residual = np.stack([turn - (data[:, 1] - data[:, 0]), (l * chord).real - 1.0, (l * chord).imag], axis=-1)
    jac = np.stack([np.einsum("kj,kjv->kv", stack.nu, dg), dchord.real, dchord.imag], axis=1)
    return residual, jac


def _newton(x: FloatArray, data: FloatArray, stack: G2Stack, method: EulerMethod,
            iterations: int, tol: float) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Newton steps on all rows at once; returns the iterates and where max |r| <= tol."""
    done = np.zeros(len(x), dtype=bool)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for _ in range(iterations):
            r, jac = _residual(x, data, stack, method)
            size = np.abs(r).max(axis=-1)
            done = size <= tol
            bad = ~np.isfinite(size) | ~np.isfinite(jac).all(axis=(1, 2))
            if (done | bad).all():
                break
            still = ~(done | bad)
            jac = np.where(still[:, None, None], jac, np.eye(3))
            singular = np.abs(np.linalg.det(jac)) < 1e-300
            jac[singular] = np.eye(3)
            step = np.linalg.solve(jac, np.where((still & ~singular)[:, None], r, 0.0)[..., None])[..., 0]
            x = x - step
            x[:, 0] = np.where(x[:, 0] > 0.0, x[:, 0], np.nan)
    return x, done


def _walk(x: FloatArray, start: FloatArray, end: FloatArray, stack: G2Stack,
          method: EulerMethod) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Continue solutions x at the data start (K, 4) along start + lambda (end - start),
    lambda: 0 -> 1, in adaptive steps per row; returns the iterates and where lambda = 1
    was reached."""
    x = x.copy()
    lam = np.zeros(len(x))
    step = np.ones(len(x))
    active = np.ones(len(x), dtype=bool)
    while active.any():
        idx = np.flatnonzero(active)
        target = np.minimum(lam[idx] + step[idx], 1.0)
        data = start[idx] + (end[idx] - start[idx]) * target[:, None]
        trial, ok = _newton(x[idx].copy(), data, stack.take(idx), method, STEP_ITERATIONS, PATH_RESIDUAL)
        x[idx[ok]] = trial[ok]
        lam[idx[ok]] = target[ok]
        step[idx] = np.where(ok, np.minimum(2.0 * step[idx], 1.0), 0.5 * step[idx])
        active = (lam < 1.0) & (step >= MIN_STEP)
    return x, lam >= 1.0


def arc_data(data: FloatArray) -> FloatArray:
    """The circular-arc data of the same turning Theta = a_E - a_S on the unit chord:
    a_S = -Theta / 2, a_E = Theta / 2, k_S = k_E = 2 sin(Theta / 2)."""
    turn = data[:, 1] - data[:, 0]
    k = 2.0 * np.sin(0.5 * turn)
    return np.column_stack([-0.5 * turn, 0.5 * turn, k, k])


def _path(data: FloatArray, stack: G2Stack, method: EulerMethod) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Solve the G2 equations of every row (datum (K, 4), the stack's row of terms) by homotopy
    from the straight polygon (the data 0): along lambda data, and where that stalls (a fold
    of the path), along the circular arc of the same turning first (0 -> arc_data -> data);
    then Newton to the final residual."""
    straight = np.zeros((len(data), 3))
    straight[:, 0] = 1.0 / np.abs(stack.omega.sum(axis=1))
    zero = np.zeros_like(data)
    x, solved = _walk(straight, zero, data, stack, method)
    retry = np.flatnonzero(~solved)
    if len(retry):
        arc = arc_data(data[retry])
        on_arc, ok = _walk(straight[retry], zero[retry], arc, stack.take(retry), method)
        again, reached = _walk(on_arc[ok], arc[ok], data[retry[ok]], stack.take(retry[ok]), method)
        x[retry[ok]] = again
        solved[retry[ok]] = reached
    if solved.any():
        keep = np.flatnonzero(solved)
        x[keep], ok = _newton(x[keep], data[keep], stack.take(keep), method, STEP_ITERATIONS, FINAL_RESIDUAL)
        residual = np.abs(_residual(x[keep], data[keep], stack.take(keep), method)[0]).max(axis=-1)
        solved[keep] = ok | (residual <= 1e2 * FINAL_RESIDUAL)
    return x, solved


def canonical_polygons(x: FloatArray, datum: FloatArray, terms: G2Terms,
                       method: EulerMethod) -> tuple[list[NDArray[np.complex128]], FloatArray]:
    """The solved curves' polygons (complex) in the unit-chord frame, the first from 0, each
    next one placed so that its curve starts where the previous curve ends (method.curve_ends;
    Bézier pieces share the joint vertex exactly), and g."""
    g = turning_angles(x[None], datum[None], stack_terms([terms]), method)[0][0]
    edges = x[0] * terms.lengths * np.exp(1j * (datum[0] + terms.phi @ g))
    polygons: list[NDArray[np.complex128]] = []
    for a, b in terms.curves:
        polygon = np.concatenate([[0.0], np.cumsum(edges[a:b])])
        if polygons:
            polygon += method.curve_ends(polygons[-1])[1] - method.curve_ends(polygon)[0]
        polygons.append(polygon)
    return polygons, g


def check_curvature(value: object, what: str) -> float:
    """A finite signed curvature."""
    return float(as_vector(np.atleast_1d(value), what, 1, "a number")[0])


def meets_g2_ends(segments: tuple[Segment, ...], ps: FloatArray, ts: FloatArray, ks: float,
                  pe: FloatArray, te: FloatArray, ke: float, chord: float) -> bool:
    """The contract at the ends: exact end points, end tangents within MAX_TANGENT_ERROR,
    end curvatures within CURVATURE_TOLERANCE (|k| + 1 / chord)."""
    first, last = segments[0], segments[-1]
    if not (np.array_equal(first.poles[0], ps) and np.array_equal(last.poles[-1], pe)):
        return False
    lo, hi = first.domain[0], last.domain[1]
    if max(angle_between(first.poles[1] - first.poles[0], ts),
           angle_between(last.poles[-1] - last.poles[-2], te)) > MAX_TANGENT_ERROR:
        return False
    k0, k1 = float(first.curvature([lo])[0]), float(last.curvature([hi])[0])
    return (abs(k0 - ks) <= CURVATURE_TOLERANCE * (abs(ks) + 1.0 / chord)
            and abs(k1 - ke) <= CURVATURE_TOLERANCE * (abs(ke) + 1.0 / chord))


def hermite_g2(
    ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
    method: MethodLike = BEZIER, polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> G2Blend:
    """The planar G2 Hermite Euler blend from P_S along T_S with signed curvature k_S to P_E
    along T_E with k_E (module docstring).

    End points exact, end tangents within MAX_TANGENT_ERROR, end curvatures within
    CURVATURE_TOLERANCE (|k| + 1/chord), G2 joints, at most MAX_EXTREMA interior curvature
    extrema (proved).  The configurations are tried in groups (the principal winding's
    single-piece runs of RUN_SHARES, of UNEQUAL_SHARES, its chained runs of both, then the
    other winding's: windings, run_sizes); the first group with a passing blend gives the
    one with the fewest extrema (the first tried on ties).  Raises EulerFilletError for invalid data or when none passes.
    """
    method = method_of(method)
    search = search_sizes(polygon_size, max_polygon_size)
    data = g2_datum(ps, ts, ks, pe, te, ke)
    groups = [[(turned, entry) for entry in run_sizes(search, method, shares, chained)]
              for turned in windings(data[-1])
              for shares, chained in ((RUN_SHARES, False), (UNEQUAL_SHARES, False),
                                      (RUN_SHARES + UNEQUAL_SHARES, True))]
    return best_g2(method, search, data, groups)


def g2_one_cubic(
    ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
    polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> G2Blend:
    """hermite_g2's Euler B-spline blend of one layout only: the one uniform cubic on the
    whole polygon (joined), principal winding; what a corner next to curves takes."""
    search = search_sizes(polygon_size, max_polygon_size)
    data = g2_datum(ps, ts, ks, pe, te, ke)
    plan = [(data[-1], entry) for entry in run_sizes(search, BSPLINE, RUN_SHARES) if entry[3]]
    return best_g2(BSPLINE, search, data, [plan])


G2Datum = tuple[FloatArray, FloatArray, float, FloatArray, FloatArray, float, complex, FloatArray]


def g2_datum(ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float) -> G2Datum:
    """The checked data (P_S, T_S, k_S, P_E, T_E, k_E), the chord as a complex number and the
    datum (a_S, a_E, k_S chord, k_E chord) in the unit-chord frame (a_S, a_E principal)."""
    p_s, p_e = check_chord(ps, pe, 2)
    t_s, t_e = check_tangent(ts, "T_S", 2), check_tangent(te, "T_E", 2)
    k_s, k_e = check_curvature(ks, "k_S"), check_curvature(ke, "k_E")
    chord_vector = complex(*(p_e - p_s))
    chord = abs(chord_vector)
    a_s, a_e = np.angle(complex(*t_s) / chord_vector), np.angle(complex(*t_e) / chord_vector)
    return p_s, t_s, k_s, p_e, t_e, k_e, chord_vector, np.array([a_s, a_e, k_s * chord, k_e * chord])


RunEntry = tuple[tuple[int, int, int], tuple[int, int, int], float, bool]


def best_g2(method: EulerMethod, search: range, data: G2Datum,
            groups: list[list[tuple[FloatArray, RunEntry]]]) -> G2Blend:
    """Solve the groups' configurations (turned datum, run_sizes entry) in order; the first
    group with a passing blend gives the one with the fewest extrema, stopping at one whose
    extrema are no more than its curvature profile's (profile_extrema)."""
    p_s, t_s, k_s, p_e, t_e, k_e, chord_vector, datum = data
    chord = abs(chord_vector)
    best: Optional[G2Blend] = None
    tried: list[str] = []
    for plan in groups:
        for turned, (sizes, pieces, ratio, joined), terms, x, ok in solved_plan(plan, method):
            blend = g2_record(x, turned, terms, method, p_s, p_e, chord_vector) if ok else None
            layout = "one curve" if joined else "a curve per piece"
            what = (f"turning {np.degrees(turned[1] - turned[0]):.4g} deg, runs {sizes} x {pieces} pieces "
                    f"({layout}, outer edges x {ratio:g})")
            if not ok:
                tried.append(f"{what}: the G2 equations unsolved")
            elif blend is None:
                tried.append(f"{what}: curvature extrema undecided")
            elif not meets_g2_ends(blend.segments, p_s, t_s, k_s, p_e, t_e, k_e, chord):
                tried.append(f"{what}: misses the end conditions")
            elif blend.extrema > MAX_EXTREMA:
                tried.append(f"{what}: {blend.extrema} curvature extrema")
            elif best is None or blend.extrema < best.extrema:
                best = blend
                if best.extrema <= profile_extrema(best.curvatures):
                    return best
        if best is not None:
            return best
    raise EulerFilletError(
        f"no G2 {method.label} blend meets the data (k_S chord = {datum[2]:.6g}, k_E chord = "
        f"{datum[3]:.6g}) {span(search)}{circle_note(datum, chord)}: " + "; ".join(tried[-3:])
    )


def solved_plan(plan: list[tuple[FloatArray, RunEntry]],
                method: EulerMethod) -> Iterator[tuple[FloatArray, RunEntry, G2Terms, FloatArray, bool]]:
    """(turned datum, entry, its G2Terms, x, solved) for the plan's configurations in order:
    the first solved alone (where most data end), the others in one homotopy (_path over a
    G2Stack)."""
    for chunk in (plan[:1], plan[1:]):
        if not chunk:
            continue
        configurations = [g2_terms(sizes, method, ratio, joined, pieces)
                          for _, (sizes, pieces, ratio, joined) in chunk]
        x, ok = _path(np.array([turned for turned, _ in chunk]), stack_terms(configurations), method)
        for (turned, entry), terms, row, solved in zip(chunk, configurations, x, ok):
            yield turned, entry, terms, row, bool(solved)


#: Data within this of one circle (circle_offset) are named so when no blend is found.
NEAR_CIRCLE = 0.05


def circle_offset(datum: FloatArray) -> float:
    """How far the datum (a_S, a_E, k_S chord, k_E chord) is from data on one circle, whose
    tangents are symmetric (a_S = -a_E) and whose curvature is k chord = 2 sin(Theta / 2):
    the largest of |a_S + a_E| and |k chord - 2 sin(Theta / 2)| / max(2 |sin(Theta / 2)|, |k chord|)."""
    arc = float(arc_data(datum[None])[0, 2])
    scale = max(abs(arc), abs(datum[2]), abs(datum[3]), 1e-300)
    return float(max(abs(datum[0] + datum[1]), abs(datum[2] - arc) / scale, abs(datum[3] - arc) / scale))


def circle_note(datum: FloatArray, chord: float) -> str:
    """A refusal's words for data near one circle (circle_offset below NEAR_CIRCLE), else ''."""
    offset = circle_offset(datum)
    if offset >= NEAR_CIRCLE:
        return ""
    arc = float(arc_data(datum[None])[0, 2])
    radius = f"radius {chord / abs(arc):.6g}" if arc != 0.0 else "infinite radius"
    return (f"; the data lie within {offset:.2g} of one circle ({radius}), whose arc of constant curvature "
            f"is the fair blend, and about a near-constant curvature the Euler runs' curvature ripples "
            f"(an extremum per piece)")


def windings(datum: FloatArray) -> tuple[FloatArray, ...]:
    """The datum (a_S, a_E, k_S chord, k_E chord) with the principal turning Theta = a_E - a_S
    (|Theta| < 2 pi), then with the other winding Theta' = Theta - 2 pi sign(Theta), which
    joins the same tangents turning the other way round, where that turns less (|Theta| >
    pi) or an end curvature turns that way (k Theta < 0 at an end: the fair blend is then
    often the other winding's; elsewhere it would be a loop)."""
    turn = datum[1] - datum[0]
    if turn == 0.0 or (abs(turn) <= np.pi and min(datum[2] * turn, datum[3] * turn) >= 0.0):
        return (datum,)
    other = datum.copy()
    other[1] -= 2.0 * np.pi * np.sign(turn)
    return datum, other


def run_sizes(search: range, method: EulerMethod, shares: tuple[tuple[float, ...], ...],
              chained: bool = False) -> list[RunEntry]:
    """The run sizes, pieces per run, outer edge ratios and layouts tried, in order: for
    each layout of the method (method.g2_layouts), each polygon size n of the search (an
    automatic search takes every n up to 6, then the even ones and its limit), (first,
    middle, last, ratio) of the shares (RUN_SHARES, UNEQUAL_SHARES: shares of n, at least
    MIN_POLYGON_SIZE each); ratios other than 1 only where the runs are curves of their own
    (joined False).  chained: instead, a curve per piece, runs of CHAIN_PIECES pieces at
    the search's largest n (more vertices, each turning less, where single pieces ripple or
    fall short)."""
    out: list[RunEntry] = []
    sizes = [n for n in search if n <= 6 or n % 2 == 0 or n == search[-1]]
    layouts = ([(False, search[-1], pieces) for pieces in CHAIN_PIECES] if chained
               else [(joined, n, (1, 1, 1)) for joined in method.g2_layouts for n in sizes])
    for joined, n, pieces in layouts:
        for *share, ratio in shares:
            if ratio != 1.0 and joined:
                continue
            run = tuple(max(MIN_POLYGON_SIZE, int(round(part * n))) for part in share)
            entry = (run, pieces, ratio, joined)
            if entry not in out:
                out.append(entry)
    return out


def span(search: range) -> str:
    """The search in words."""
    return f"with n = {search[0]}" if len(search) == 1 else f"up to n = {search[-1]}"


def profile_extrema(curvatures: tuple[float, float, float, float]) -> int:
    """Interior extrema of the piecewise-linear curvature profile through the run ends:
    the direction changes of (k_S, k_a, k_b, k_E), the count the Euler runs follow."""
    steps = np.sign(np.diff(np.asarray(curvatures)))
    steps = steps[steps != 0]
    return int(np.count_nonzero(steps[1:] != steps[:-1]))


def g2_record(x: FloatArray, datum: FloatArray, terms: G2Terms, method: EulerMethod, p_s: FloatArray,
              p_e: FloatArray, chord_vector: complex) -> Optional[G2Blend]:
    """Place the solved polygons by the similarity taking the blend's ends to P_S and P_E
    exactly, build the segments (joints shared exactly) and count the extrema (None if
    unproved)."""
    unit, g = canonical_polygons(x, datum, terms, method)
    (extrema,) = count_extrema([[piece for polygon in unit for piece in method.bezier_pieces(as_xy(polygon))]])
    if extrema is None:
        return None
    start, end = method.curve_ends(unit[0])[0], method.curve_ends(unit[-1])[1]
    scale = chord_vector / (end - start)
    world = [as_xy(complex(*p_s) + scale * (polygon - start)) for polygon in unit]
    segments = tuple(method.segment(*method.clamped(polygon)) for polygon in world)
    for before, after in zip(segments[:-1], segments[1:]):
        after.poles[0] = before.poles[-1]
    segments[0].poles[0], segments[-1].poles[-1] = p_s, p_e
    edge = float(x[0] * abs(scale))
    chord = abs(chord_vector)     # datum holds k_S chord and k_E chord; x holds kappa_a l, kappa_b l
    curvatures = (datum[2], x[1], x[2], datum[3]) / np.array([chord, edge, edge, chord])
    return G2Blend(method, terms.sizes, terms.pieces, terms.ratio, terms.joined, segments, np.concatenate(world), edge, tuple(float(v) for v in g),
                   tuple(float(v) for v in curvatures), float(datum[1] - datum[0]), extrema)
