"""Planar G1 Hermite Euler spirals (method §3.1).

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

Where no n <= max_polygon_size passes the exact test, hermite_2d joins two Euler pieces G2
(blend_pieces.py: the corner and joint splits of two halves; here spiral_splits: two
principal solutions of this equation on the sub-chords P_S J and J P_E, with the tangent
at J chosen so that the curvatures agree there), and where none passes either, K = 2 ... 8
Euler polygons chained G2 (euler_chain.py, chain_splits): the same reduced equation with
the chain's edges, so a datum whose tangents point against the chord gets K curves of
small per-vertex turning instead of one that curls at its ends.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, Iterator, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .splits import (
    MAX_CURVATURE_GAP,
    HalfSplit,
    Kind,
    Piece,
    chain_extrema,
    euler_angles,
    joint_errors,
    split_candidates,
)
from ..checks import (
    MAX_TANGENT_ERROR,
    check_chord,
    check_max_polygon_size,
    check_polygon_size,
    check_reversal,
    check_tangent,
)
from ..errors import EulerFilletError
from .euler_chain import chain_end_angles, chain_forms, chain_polygons, chain_turnings
from ..methods import BEZIER, EulerMethod, MethodLike, method_of
from ..fairness.monotone import curvature_derivative_numerator, polygon_is_monotone
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, as_xy, edge_directions, polygon_from_directions
from ..curves.segments import Segment
from ..numerics.vectors import angle_between

FloatArray = NDArray[np.float64]

#: Grid step of the root bracketing: the largest change of any psi_i between grid points (rad).
SCAN_PHASE = 0.5
#: Grid half-widths (steps) of the two bracketing passes; the second only where needed.
SCAN_STEPS = (8, 40)
#: Safeguarded Halley iterations at most.
REFINE_ITERATIONS = 60
#: Joint grid of the two-spiral split, in the chord frame (P_S = 0, P_E = 1).
SPIRAL_JOINTS = (np.linspace(-0.5, 1.5, 7), np.linspace(-1.0, 1.0, 7))
#: Tangent angles at the joint tried by the two-spiral split (a full turn).
SPIRAL_TANGENTS = 36
#: Every SPIRAL_SIZE_STEP-th polygon size of the search is tried by the two-spiral split.
SPIRAL_SIZE_STEP = 2
#: Bracketed joints of the two-spiral split refined and tested per n, fairest first.
SPIRAL_TRIES = 6
#: Multisection steps on the joint's tangent angle, and subintervals per step (to rounding).
SPIRAL_STEPS = 12
SPIRAL_SECTIONS = 24
#: Largest relative curvature mismatch |k_1 - k_2| / (|k_1| + |k_2|) accepted after bisection.
SPIRAL_MATCH = 1e-9
#: Pieces per chain tried (euler_chain.py), after the one- and two-piece answers.
CHAIN_PIECES = range(2, 9)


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
def hermite_terms(n: int, method: EulerMethod, pieces: int = 1) -> HermiteTerms:
    """The constants of the reduced equation for an n-polygon (see the module docstring),
    or for a chain of `pieces` n-polygons (euler_chain.py: phi = A theta_1 + B dtheta over
    its edges, the same elimination of theta_1; HermiteTerms.n is then the chain's number
    of distinct turning angles plus one)."""
    if pieces == 1:
        nu, sigma, omega = method.hermite_weights(n)
        k1 = float(nu.sum())
        k2 = float(nu @ np.arange(n - 1))
        alpha = edge_directions(n, 1.0 / k1, 0.0) - sigma / k1
        rho = edge_directions(n, -k2 / k1, 1.0) + sigma * k2 / k1
        return HermiteTerms(n, alpha, rho, k1, k2, sigma, omega, nu, SCAN_PHASE / np.abs(rho).max())
    a, b, nu, sigma, omega = chain_forms(n, pieces, method)
    k1 = float(nu.sum())
    k2 = float(nu @ np.arange(len(nu)))
    alpha = (a - sigma) / k1
    rho = b - (a - sigma) * k2 / k1
    return HermiteTerms(len(nu) + 1, alpha, rho, k1, k2, sigma, omega, nu, SCAN_PHASE / np.abs(rho).max())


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


def solve_hermite(a_s: ArrayLike, a_e: ArrayLike, n: int,
                  method: MethodLike) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """Principal (theta_1, dtheta) of the planar Hermite Euler polygon of size n,
    vectorised.

    a_s, a_e: angles from the chord to T_S and T_E, in (-pi, pi].  Returns theta_1,
    dtheta and a mask of the data solved (NaN elsewhere).
    """
    n = check_polygon_size(n)
    if n is None:
        raise EulerFilletError("polygon_size: solve_hermite needs a fixed polygon size")
    return solve_terms(a_s, a_e, hermite_terms(n, method_of(method)))


def solve_terms(a_s: ArrayLike, a_e: ArrayLike,
                terms: HermiteTerms) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """The principal root of the reduced equation of terms (solve_hermite, or a chain's)."""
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


@dataclass(slots=True)
class Blend:
    """A G1 Hermite Euler blend: one Euler curve, or two or more Euler pieces joined G2
    (blend_pieces.py, euler_chain.py).

    method; kind: Kind.SINGLE | CORNER | JOINT | SPIRALS | CHAIN; pieces: one Piece record per Euler curve, in
    path order (n, polygon, l, theta_1, dtheta of each); segments: their Segment records,
    one per piece.  polygon_size: the largest n of the pieces; degree: the curve degree of
    that n (n for Bézier, 3 for the B-spline); polygon, edge, theta1, dtheta: those of the
    first piece (the whole blend's for a single curve); turning: Theta (signed, from T_S to
    T_E in the plane, the total over the pieces); elevation: gamma (space blends, 0 for
    planar data); normal: the middle plane's unit normal (space blends).
    """

    method: EulerMethod
    polygon_size: int
    degree: int
    segments: tuple[Segment, ...]
    polygon: FloatArray
    edge: float
    theta1: float
    dtheta: float
    turning: float
    elevation: float = 0.0
    normal: Optional[FloatArray] = None
    kind: Kind = Kind.SINGLE
    pieces: tuple[Piece, ...] = ()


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


def planar_polygon(ps: complex, ts: complex, pe: complex, te: complex, n: int,
                   method: EulerMethod) -> Optional[PlanarPolygon]:
    """The principal Hermite polygon for complex points and tangents, or None if unsolved.

    The placement is the similarity that takes the curve's end points exactly to P_S and
    P_E, so the end points are exact and the tangents carry only the root's residual.
    """
    chord = pe - ps
    a_s = np.angle(ts / chord)
    a_e = np.angle(te / chord)
    theta1, dtheta, ok = solve_hermite(a_s, a_e, n, method)
    if not ok or not method.ends_forward(theta1, theta1 + (n - 2) * dtheta):
        return None
    unit = polygon_from_directions(edge_directions(n, theta1, dtheta))
    start, end = method.curve_ends(unit)
    scale = chord / (end - start)
    return PlanarPolygon(unit, ps - scale * start, scale, float(theta1), float(dtheta), float(a_e - a_s))


def is_spiral(unit: NDArray[np.complex128], dtheta: float, method: EulerMethod) -> bool:
    """Exact test (monotone.py) that the signed curvature is monotone, rising for
    dtheta >= 0 and falling else (tested on the mirror image)."""
    return bool(polygon_is_monotone(as_xy(unit if dtheta >= 0.0 else np.conj(unit)), method))


def blend_record(
    poles: FloatArray,
    method: EulerMethod,
    start: FloatArray,
    end: FloatArray,
    edge: float,
    solved: PlanarPolygon,
    elevation: float = 0.0,
    normal: Optional[FloatArray] = None,
) -> Blend:
    """The Blend record on an accepted control polygon (n + 1 poles), end points set exactly."""
    n = len(poles) - 1
    curve, knots = method.clamped(poles)
    curve[0], curve[-1] = start, end
    return Blend(method, n, method.curve_degree(n), (method.segment(curve, knots),), poles, edge, solved.theta1,
                 solved.dtheta, solved.turning, elevation, normal, Kind.SINGLE,
                 (Piece(n, poles, edge, solved.theta1, solved.dtheta),))


def split_record(split: HalfSplit, method: EulerMethod, place: Callable[[np.ndarray], FloatArray],
                 numerator: Callable[[FloatArray], FloatArray], ends: tuple[FloatArray, FloatArray],
                 turning: float, elevation: float = 0.0, normal: Optional[FloatArray] = None) -> Optional[Blend]:
    """The Blend of a two-piece split (blend_pieces.py), its chord-frame points (complex in
    the plane, (k, 3) in space) placed by place(), the curve ends exactly ends = (P_S, P_E);
    None unless it passes the whole-blend tests: the curvature derivative's
    numerator (numerator(), on the Bézier pieces of both halves) changes sign at most once
    (exact, blend_pieces.chain_extrema), and the joint is G2 (same point, tangents within
    MAX_TANGENT_ERROR, curvature jump below MAX_CURVATURE_GAP / chord)."""
    polygons = [place(z) for z in split.polygons]
    bezier = [piece for polygon in polygons for piece in method.bezier_spans(polygon)]
    extrema = chain_extrema(bezier, numerator)
    if extrema is None or extrema > 1:
        return None
    chord = float(np.linalg.norm(ends[1] - ends[0]))
    ends = (ends[0], *place(np.array(split.joints)), ends[1])
    segments, pieces = [], []
    for k, polygon in enumerate(polygons):
        curve, knots = method.clamped(polygon)
        curve[0], curve[-1] = ends[k], ends[k + 1]
        segments.append(method.segment(curve, knots))
        pieces.append(Piece(split.n, polygon, *euler_angles(polygon)))
    gap, angle, jump = joint_errors(segments)
    if gap != 0.0 or angle > MAX_TANGENT_ERROR or jump * chord > MAX_CURVATURE_GAP:
        return None
    first = pieces[0]
    return Blend(method, split.n, method.curve_degree(split.n), tuple(segments), first.polygon, first.edge,
                 first.theta1, first.dtheta, turning, elevation, normal, split.kind, tuple(pieces))


@dataclass(slots=True)
class SpiralPieces:
    """The principal Euler curves of size n on the sub-chords P_S J and J P_E (chord frame,
    vectorised over joints J and tangent angles tau at J): each piece's unit polygon, the
    placement scale (complex), its polygon's turning sum theta_i, the total absolute
    turning sum |theta_i| of both (cost) and a solved mask; mismatch = (k_1(J) - k_2(J)) / (|k_1| + |k_2|), the G2 condition."""

    polygons: tuple[NDArray[np.complex128], NDArray[np.complex128]]
    scales: tuple[NDArray[np.complex128], NDArray[np.complex128]]
    turnings: tuple[FloatArray, FloatArray]
    mismatch: FloatArray
    cost: FloatArray
    ok: NDArray[np.bool_]


def spiral_pieces(a_s: float, a_e: float, joint: NDArray[np.complex128], tau: FloatArray, n: int,
                  method: EulerMethod) -> SpiralPieces:
    """Solve both sub-problems (solve_hermite) for every joint J and tangent angle tau."""
    joint, tau = np.broadcast_arrays(joint, tau)
    polygons, scales, turnings, curvatures, costs = [], [], [], [], []
    ok = np.ones(joint.shape, dtype=bool)
    for origin, chord, start, end in ((0.0, joint, a_s, tau), (joint, 1.0 - joint, tau, a_e)):
        direction = np.angle(chord)
        theta1, dtheta, solved = solve_hermite(np.angle(np.exp(1j * (start - direction))),
                                               np.angle(np.exp(1j * (end - direction))), n, method)
        theta1, dtheta = np.where(solved, theta1, 0.0), np.where(solved, dtheta, 0.0)
        last = theta1 + (n - 2) * dtheta
        unit = polygon_from_directions(edge_directions(n, theta1, dtheta))
        first, final = method.curve_ends(unit)
        span = final - first
        scale = chord / np.where(span != 0.0, span, 1.0)
        ok &= solved & method.ends_forward(theta1, last) & (span != 0.0)
        edge = np.abs(scale)
        polygons.append(np.asarray(origin)[..., None] + scale[..., None] * (unit - first[..., None]))
        scales.append(scale)
        turnings.append((n - 1) * theta1 + 0.5 * (n - 1) * (n - 2) * dtheta)
        curvatures.append((method.end_curvature_unit(theta1, n) / edge, method.end_curvature_unit(last, n) / edge))
        steps = theta1[..., None] + dtheta[..., None] * np.arange(n - 1)
        costs.append(np.abs(steps).sum(axis=-1))
    k1, k2 = curvatures[0][1], curvatures[1][0]
    mismatch = (k1 - k2) / np.maximum(np.abs(k1) + np.abs(k2), np.finfo(float).tiny)
    return SpiralPieces(tuple(polygons), tuple(scales), tuple(turnings), mismatch, costs[0] + costs[1], ok)


def spiral_splits(a_s: float, a_e: float, n: int, method: EulerMethod) -> Iterator[HalfSplit]:
    """Two principal Euler curves of size n joined G2 at J (Kind.SPIRALS): on the grid of
    joints SPIRAL_JOINTS and tangent angles tau at J, the sign changes of the curvature
    mismatch along tau, fairest (least sum |theta_i|) first, narrowed in tau (multisection,
    all brackets at once) to a G2 joint."""
    x, y = np.meshgrid(*SPIRAL_JOINTS)
    joints = (x + 1j * y).ravel()
    joints = joints[(np.abs(joints) > 1e-9) & (np.abs(1.0 - joints) > 1e-9)]
    step = 2.0 * np.pi / SPIRAL_TANGENTS
    tau = np.arange(SPIRAL_TANGENTS) * step - np.pi
    grid = spiral_pieces(a_s, a_e, joints[:, None], tau[None, :], n, method)
    f, f_next = grid.mismatch, np.roll(grid.mismatch, -1, axis=1)
    ok_next = np.roll(grid.ok, -1, axis=1)
    change = grid.ok & ok_next & (np.sign(f) != np.sign(f_next)) & (np.abs(f - f_next) < 1.0)
    rows, cols = np.nonzero(change)
    order = np.argsort(grid.cost[rows, cols], kind="stable")[:SPIRAL_TRIES]
    rows, cols = rows[order], cols[order]
    joint, lo, width = joints[rows], tau[cols], np.full(len(rows), step)
    positive = f[rows, cols] > 0.0
    sections = np.arange(SPIRAL_SECTIONS + 1) / SPIRAL_SECTIONS
    for _ in range(SPIRAL_STEPS):
        # multisection: the first subinterval of each bracket where the mismatch changes sign
        points = lo[:, None] + width[:, None] * sections
        value = spiral_pieces(a_s, a_e, joint[:, None], points, n, method).mismatch
        same = (value > 0.0) == positive[:, None]
        first = np.argmin(same, axis=1) - 1
        first = np.clip(first, 0, SPIRAL_SECTIONS - 1)
        lo, width = points[np.arange(len(lo)), first], width / SPIRAL_SECTIONS
    pieces = spiral_pieces(a_s, a_e, joint, lo + 0.5 * width, n, method)
    for k in np.flatnonzero(pieces.ok & (np.abs(pieces.mismatch) <= SPIRAL_MATCH)):
        yield HalfSplit(Kind.SPIRALS, n, (float(pieces.turnings[0][k]), float(pieces.turnings[1][k])),
                        (float(np.abs(pieces.scales[0][k])), float(np.abs(pieces.scales[1][k]))), complex(joint[k]),
                        (pieces.polygons[0][k], pieces.polygons[1][k]))


def chain_splits(a_s: float, a_e: float, n: int, pieces: int, method: EulerMethod) -> Iterator[HalfSplit]:
    """Chains of `pieces` Euler polygons of size n (euler_chain.py, Kind.CHAIN): the
    principal roots of the chain's reduced equation (solve_terms) for the turning
    Theta = a_E - a_S and Theta -+ 2 pi, least total turning first, the chain placed by the
    similarity taking its curve's ends to P_S = 0 and P_E = 1."""
    turning = a_e - a_s
    targets = np.array([a_e, a_s + turning - np.copysign(2.0 * np.pi, turning)])
    theta1, dtheta, ok = solve_terms(np.full(2, a_s), targets, hermite_terms(n, method, pieces))
    theta1, dtheta = np.where(ok, theta1, 0.0), np.where(ok, dtheta, 0.0)
    first, last = chain_end_angles(n, pieces, theta1, dtheta)
    ok &= method.ends_forward(first, last).all(axis=-1)
    terms = hermite_terms(n, method, pieces)
    cost = np.where(ok, total_turning(targets - a_s, dtheta, terms), np.inf)
    for k in np.argsort(cost, kind="stable"):
        if not ok[k]:
            continue
        units = chain_polygons(n, pieces, theta1[k], dtheta[k], method)
        starts, ends = method.curve_ends(units)
        span = ends[-1] - starts[0]
        if span == 0.0:
            continue
        scale = 1.0 / span
        polygons = tuple((units - starts[0]) * scale)
        joints = tuple((ends[:-1] - starts[0]) * scale)
        yield HalfSplit(Kind.CHAIN, n, tuple(float(b) for b in chain_turnings(n, pieces, theta1[k], dtheta[k], method)),
                        (float(abs(scale)),) * pieces, complex(joints[0]), polygons, joints)


def split_search(a_s: float, a_e: float, sizes: range, method: EulerMethod,
                 build: Callable[[HalfSplit], Optional[Blend]], meets: Callable[[Blend], bool]) -> Optional[Blend]:
    """The first split that build() accepts and that meets its end contract, or None: the
    two-half splits (blend_pieces.split_candidates) with n rising through sizes, then the
    two-spiral splits with every SPIRAL_SIZE_STEP-th n, then the chains of
    CHAIN_PIECES pieces, fewest pieces first, n rising through sizes."""
    searches = [(lambda n: split_candidates(a_s, a_e, n, method), sizes),
                (lambda n: spiral_splits(a_s, a_e, n, method), sizes[::SPIRAL_SIZE_STEP])]
    searches += [(lambda n, k=k: chain_splits(a_s, a_e, n, k, method), sizes) for k in CHAIN_PIECES]
    for candidates, tried in searches:
        for n in tried:
            for split in candidates(n):
                blend = build(split)
                if blend is not None and meets(blend):
                    return blend
    return None


def meets_ends(blend: Blend, ps: FloatArray, ts: FloatArray, pe: FloatArray, te: FloatArray) -> bool:
    """The blend's contract at its ends: it starts at P_S and ends at P_E exactly, and its
    end tangents (P_1 - P_0 and P_m - P_(m-1) of its poles) are within MAX_TANGENT_ERROR
    of the unit tangents T_S and T_E."""
    first, last = blend.segments[0].poles, blend.segments[-1].poles
    if not (np.array_equal(first[0], ps) and np.array_equal(last[-1], pe)):
        return False
    error = max(angle_between(first[1] - first[0], ts), angle_between(last[-1] - last[-2], te))
    return bool(error <= MAX_TANGENT_ERROR)


def polygon_size_search(
    planar: Callable[[int], Optional[PlanarPolygon]],
    accept: Callable[[int, PlanarPolygon], Optional[Blend]],
    meets: Callable[[Blend], bool],
    method: EulerMethod,
    sizes: range,
    test: str,
    split: Callable[[], Optional[Blend]],
) -> Blend:
    """Algorithm 1's loop for blends: for n in sizes, the first solved polygon that
    accept() turns into a Blend meeting its end contract wins; otherwise the two-half
    split (split(), blend_pieces.py); otherwise EulerFilletError saying why."""
    unsolved = missed = 0
    for n in sizes:
        solved = planar(n)
        if solved is None:
            unsolved += 1
            continue
        blend = accept(n, solved)
        if blend is None:
            continue
        if meets(blend):
            return blend
        missed += 1
    blend = split()
    if blend is not None:
        return blend
    which = f"with n = {sizes[0]}" if len(sizes) == 1 else f"up to n = {sizes[-1]}"
    ends = (f", {missed} miss the end tangents by more than {MAX_TANGENT_ERROR:g} rad (too short a chord "
            f"for the coordinates, or a tangent against the chord)") if missed else ""
    raise EulerFilletError(
        f"no {method.label} curve {which} meets the data: the chord equation has no principal root "
        f"for {unsolved} of {len(sizes)} n{ends}, the others fail {test}; no split into two or more Euler "
        f"pieces joined G2 passes either"
    )


def search_sizes(polygon_size: object, max_polygon_size: object) -> range:
    """The polygon sizes a blend tries: the fixed one, or FIRST_POLYGON_SIZE ... the limit."""
    limit = check_max_polygon_size(max_polygon_size)
    fixed = check_polygon_size(polygon_size)
    return range(fixed, fixed + 1) if fixed is not None else range(FIRST_POLYGON_SIZE, limit + 1)


def hermite_2d(
    ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, *, method: MethodLike = BEZIER,
    polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> Blend:
    """The planar G1 Hermite Euler spiral from P_S along T_S to P_E along T_E.

    The end points are exact, the end tangents within MAX_TANGENT_ERROR (checked before
    returning).  One Euler curve with monotone signed curvature (proved by the exact test)
    where one exists: n runs from 4 up to max_polygon_size (or is the fixed polygon_size)
    and the first n that passes wins.  Otherwise two Euler pieces of one n joined G2
    (blend_pieces.py, spiral_splits), else a chain of CHAIN_PIECES Euler pieces
    (chain_splits), whose signed curvature has at most one interior extremum (proved
    exactly).  Raises EulerFilletError for T_S = -T_E along the chord (left and right
    turns are mirror images, none is the blend) and if no n passes any way (only a fixed
    polygon_size too small for the data is refused so).
    """
    method = method_of(method)
    sizes = search_sizes(polygon_size, max_polygon_size)
    p_s, p_e = check_chord(ps, pe, 2)
    t_s, t_e = check_tangent(ts, "T_S", 2), check_tangent(te, "T_E", 2)
    zs, ze, zts, zte = (complex(*v) for v in (p_s, p_e, t_s, t_e))

    chord = ze - zs
    check_reversal(t_s, t_e, p_e - p_s)
    a_s, a_e = float(np.angle(zts / chord)), float(np.angle(zte / chord))

    def accept(n: int, solved: PlanarPolygon) -> Optional[Blend]:
        if not is_spiral(solved.unit, solved.dtheta, method):
            return None
        return blend_record(as_xy(solved.world), method, p_s, p_e, abs(solved.scale), solved)

    def build(split: HalfSplit) -> Optional[Blend]:
        return split_record(split, method, lambda z: as_xy(zs + chord * z), curvature_derivative_numerator,
                            (p_s, p_e), float(sum(split.beta)))    # the pieces' total turning (Theta or Theta -+ 2 pi)

    def meets(blend: Blend) -> bool:
        return meets_ends(blend, p_s, t_s, p_e, t_e)

    return polygon_size_search(lambda n: planar_polygon(zs, zts, ze, zte, n, method), accept, meets, method, sizes,
                               "the monotone-curvature test", lambda: split_search(a_s, a_e, sizes, method, build, meets))
