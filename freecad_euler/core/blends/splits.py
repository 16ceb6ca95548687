"""G1 blends of two Euler pieces joined G2, for the data no single Euler curve solves.

Why a single Euler curve fails (measured on random data, scripts/blend_table.py): the chord
equation of hermite.py has a principal root for almost every datum and some n <= 20; what
fails is the exact curvature test.  (1) Near-symmetric, arc-like data need an almost
constant curvature, which a polygon with dtheta != 0 cannot give monotonically; (2) with a
tangent against the chord (|a_S| or |a_E| > 90 deg) the principal polygon curls at an end
(theta_1 or theta_(n-1) of 30 ... 55 deg even at n = 20) and its Bézier / B-spline
curvature is not monotone below n = 25 ... 60, or at all; (3) in space, the middle-plane
lift of such a polygon adds extrema of |kappa|.  Two pieces, each turning less, solve most.

A half (half.py) of signed turning beta is the canonical polygon of a corner half fillet
(theta_1 = 0, method.half_polygon(2|beta|, n), conjugated for beta < 0), unit edge, from
the origin along +x: its curvature is 0 at the start and rises monotonically to
sign(beta) kappa_u(beta) / l at the end (method §2.3, kappa_max_unit), where the tangent
has turned by beta; h(beta) is its end point minus its start point.  Working in the chord
frame (P_S = 0, P_E = 1, a_S, a_E the tangents' angles from the chord):

* corner (Kind.CORNER): a half from P_S turning beta_1 and a half from P_E backwards
  turning beta_2, beta_1 + beta_2 = Theta, meeting at J with the curvature's one extremum:
      1 - l_2 exp(i a_E) h(-beta_2) = J = l_1 exp(i a_S) h(beta_1),
  two real equations linear in (l_1, l_2) for each beta_1, and the G2 condition
      f(beta_1) = kappa_u(beta_1) / l_1 - kappa_u(beta_2) / l_2 = 0,
  solved by bracketing and bisection; l_1, l_2 > 0.  This is the (asymmetric) corner
  fillet at the virtual corner C where the tangent lines meet; with halves of one shape
  family it exists only for setback ratios near 1 (as for clothoid pairs).
* joint (Kind.JOINT): both halves start at J with curvature 0 and tangent angle x:
      1 = exp(i x) (l_2 h(a_E - x) + l_1 h(a_S - x)),
  x is chosen where l_1 = l_2 = l (the sum points along the chord: a root in x), which
  also covers point-symmetric data, where the two terms are parallel.  The curvature is
  monotone (an inflection at J, beta_1 beta_2 < 0) or has its one extremum, 0, at J.  In
  space (space.space_joint_splits) each half lies in the plane of T_J and its end tangent.
* spirals (Kind.SPIRALS, hermite.spiral_splits): the principal Euler curves of the
  sub-problems P_S T_S -> J T_J and J T_J -> P_E T_E, with T_J bisected to equal
  curvatures at J.
* chain (Kind.CHAIN, hermite.chain_splits, euler_chain.py): what is left, measured on
  the random data of scripts/blend_table.py (22 / 8 of 200 planar Bézier / B-spline data,
  24 / 2 in space), has both tangents against the chord (|a_S|, |a_E| > 100 deg): the
  joint split's halves would have to turn 160 ... 200 deg, more than half_limit(20)
  (155.5 deg Bézier, 176.5 deg B-spline), and the corner split has no virtual corner.  K
  Euler polygons with one arithmetic sequence of turning angles across the joints solve
  them, monotone; in space the joint split's halves become chain halves (theta_1 = 0),
  uniform, rate-stepped (2 of 400 random space data: no joint tangent fits uniform halves)
  or turning the long way round (tangents both nearly against the chord, out of a plane).

Every result is checked as a whole: joints G2 (joint_errors), the chain's curvature with
at most one interior extremum by the exact Bernstein test (chain_extrema), end contract
(hermite.meets_ends).
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from functools import lru_cache
from typing import Iterator, Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..fairness.bernstein import sign_changes
from .euler_chain import chain_half, chain_half_end, half_last_angle
from ..curves.halves import join_lengths
from ..methods import EulerMethod
from ..fairness.monotone import half_is_monotone
from ..curves.segments import Segment
from ..numerics.vectors import angle_between

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Grid of the free parameter (beta_1 or x) per solve.
SPLIT_GRID = 721
#: Bisection steps on the free parameter (to rounding).
BISECTION_STEPS = 80
#: Step (rad) of the scan for a half's largest monotone turning.
HALF_STEP = np.radians(0.5)
#: Largest curvature jump at a joint, times the chord.
MAX_CURVATURE_GAP = 1e-7


class Kind(StrEnum):
    """How a blend is built: one Euler curve, or two halves with the extremum (or 0) at J."""

    SINGLE = "single"
    CORNER = "corner"
    JOINT = "joint"
    SPIRALS = "spirals"
    CHAIN = "chain"


@dataclass(slots=True)
class Piece:
    """One Euler piece of a blend, in path order: its polygon size n, its Euler polygon
    (world coordinates, (n + 1, d)), edge l, theta_1 and dtheta read in path order."""

    polygon_size: int
    polygon: FloatArray
    edge: float
    theta1: float
    dtheta: float


@dataclass(slots=True)
class HalfSplit:
    """A solved split in the chord frame: kind, n, the pieces' signed turnings (beta_1
    from P_S, ..., beta_K to P_E), their edges (per chord), the (first) joint J (complex in
    the plane, a 3-vector in space), the pieces' Euler polygons in path order (complex,
    chord frame; split_polygons for halves) and all K - 1 joints in path order (joints;
    (J,) for two pieces)."""

    kind: Kind
    n: int
    beta: tuple[float, ...]
    edge: tuple[float, ...]
    joint: complex
    polygons: tuple[ComplexArray, ...] = ()
    joints: tuple = ()

    def __post_init__(self) -> None:
        if not self.joints:
            self.joints = (self.joint,)


def half_ends(beta: FloatArray, n: int, method: EulerMethod, pieces: int = 1,
              rate: float = 1.0) -> tuple[ComplexArray, FloatArray]:
    """h(beta) (end minus start of the unit-edge half) and kappa_u(beta) (its end curvature
    times l, unsigned), vectorised over beta; pieces > 1: of the chain half
    (euler_chain.chain_half, piece k stepping by rate^k dtheta)."""
    beta = np.asarray(beta, dtype=float)
    if pieces > 1:
        return (chain_half_end(beta, n, pieces, method, rate),
                method.end_curvature_unit(half_last_angle(n, pieces, method, rate) * np.abs(beta), n))
    polygon = method.half_polygon(2.0 * np.abs(beta), n)
    start, end = method.curve_ends(polygon)
    h = end - start
    return np.where(beta < 0.0, np.conj(h), h), method.kappa_max_unit(2.0 * np.abs(beta), n)


def half_polygon_signed(beta: float, n: int, method: EulerMethod) -> ComplexArray:
    """The unit-edge half of signed turning beta, translated so its curve starts at 0."""
    polygon = method.half_polygon(2.0 * abs(beta), n)
    polygon = polygon - method.curve_ends(polygon)[0]
    return np.conj(polygon) if beta < 0.0 else polygon


def half_polygons_signed(beta: float, n: int, method: EulerMethod, pieces: int = 1,
                         rate: float = 1.0) -> ComplexArray:
    """The unit-edge half (pieces = 1, half_polygon_signed) or chain half of signed turning
    beta as (K, n + 1) polygons in path order, its curve starting at 0."""
    if pieces == 1:
        return half_polygon_signed(beta, n, method)[None, :]
    return chain_half(beta, n, pieces, method, rate)


def _bisect(fun, lo: float, hi: float, f_lo: float) -> float:
    """A root of fun in [lo, hi] with fun(lo) of sign f_lo (bisection to rounding)."""
    for _ in range(BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        value = fun(mid)
        if np.isnan(value):
            return np.nan
        if (value > 0.0) == (f_lo > 0.0):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _corner_lengths(beta1: FloatArray, a_s: float, a_e: float, turning: float, n: int, method: EulerMethod):
    beta2 = turning - beta1
    h1, k1 = half_ends(beta1, n, method)
    h2, k2 = half_ends(-beta2, n, method)
    l1, l2 = join_lengths(np.exp(1j * a_s) * h1, np.exp(1j * a_e) * h2, 1.0)
    return l1, l2, k1 / l1 - k2 / l2, h1


def corner_split(a_s: float, a_e: float, turning: float, n: int, method: EulerMethod) -> Optional[HalfSplit]:
    """The CORNER split of turning Theta (module docstring): beta_1 in (0, Theta) with
    l_1, l_2 > 0 and f(beta_1) = 0, the root nearest the middle; None if there is none."""
    if turning == 0.0:
        return None
    grid = turning * np.linspace(0.0, 1.0, SPLIT_GRID)[1:-1]
    l1, l2, f, _ = _corner_lengths(grid, a_s, a_e, turning, n, method)
    ok = (l1 > 0.0) & (l2 > 0.0) & np.isfinite(f)
    change = np.flatnonzero(ok[:-1] & ok[1:] & (np.sign(f[:-1]) != np.sign(f[1:])))
    if change.size == 0:
        return None
    k = int(change[np.argmin(np.abs(change - SPLIT_GRID / 2))])

    def fun(b: float) -> float:
        return float(_corner_lengths(np.array([b]), a_s, a_e, turning, n, method)[2][0])

    beta1 = _bisect(fun, float(grid[k]), float(grid[k + 1]), float(f[k]))
    l1, l2, _, h1 = _corner_lengths(np.array([beta1]), a_s, a_e, turning, n, method)
    if not (l1[0] > 0.0 and l2[0] > 0.0):
        return None
    joint = complex(l1[0] * np.exp(1j * a_s) * h1[0])
    return with_polygons(HalfSplit(Kind.CORNER, n, (beta1, turning - beta1), (float(l1[0]), float(l2[0])), joint),
                         a_s, a_e, method)


def _joint_sum(x: FloatArray, a_s: float, a_e: float, n: int, method: EulerMethod) -> tuple[ComplexArray, ComplexArray]:
    """exp(i x) (h(a_S - x) + h(a_E - x)) (equal edges: l times it is the chord), and h(a_S - x)."""
    h1, _ = half_ends(a_s - x, n, method)
    h2, _ = half_ends(a_e - x, n, method)
    return np.exp(1j * x) * (h1 + h2), h1


def joint_split(a_s: float, a_e: float, limit: float, n: int, method: EulerMethod) -> Optional[HalfSplit]:
    """The JOINT split (module docstring) with equal edges l_1 = l_2 = l: the tangent
    angle x at J where exp(i x) (h(a_S - x) + h(a_E - x)) points along the chord
    (g(x) = its angle = 0, bracketed and bisected), both halves turning at most `limit`;
    l = 1 / |that sum|.  None if there is no such x."""
    lo, hi = max(a_s, a_e) - limit, min(a_s, a_e) + limit
    if not lo < hi:
        return None
    grid = np.linspace(lo, hi, SPLIT_GRID)
    total, _ = _joint_sum(grid, a_s, a_e, n, method)
    g = np.angle(total)
    change = np.flatnonzero((np.sign(g[:-1]) != np.sign(g[1:])) & (np.abs(g[:-1] - g[1:]) < np.pi)
                            & (total.real[:-1] > 0.0))
    if change.size == 0:
        return None
    k = int(change[np.argmin(np.abs(change - SPLIT_GRID / 2))])

    def fun(x: float) -> float:
        return float(np.angle(_joint_sum(np.array([x]), a_s, a_e, n, method)[0][0]))

    x = _bisect(fun, float(grid[k]), float(grid[k + 1]), float(g[k]))
    total, h1 = _joint_sum(np.array([x]), a_s, a_e, n, method)
    edge = 1.0 / abs(total[0])
    joint = complex(edge * np.exp(1j * x) * h1[0])
    return with_polygons(HalfSplit(Kind.JOINT, n, (x - a_s, a_e - x), (edge, edge), joint), a_s, a_e, method)


def split_polygons(split: HalfSplit, a_s: float, a_e: float, method: EulerMethod) -> tuple[ComplexArray, ComplexArray]:
    """The two halves' Euler polygons in path order, chord frame (P_S = 0, P_E = 1)."""
    (b1, b2), (l1, l2), n = split.beta, split.edge, split.n
    if split.kind is Kind.CORNER:
        first = l1 * np.exp(1j * a_s) * half_polygon_signed(b1, n, method)
        second = 1.0 - l2 * np.exp(1j * a_e) * half_polygon_signed(-b2, n, method)
        return first, second[::-1]
    x = a_s + b1
    first = split.joint - l1 * np.exp(1j * x) * half_polygon_signed(-b1, n, method)
    second = split.joint + l2 * np.exp(1j * x) * half_polygon_signed(b2, n, method)
    return first[::-1], second


def with_polygons(split: HalfSplit, a_s: float, a_e: float, method: EulerMethod) -> HalfSplit:
    """The split with its halves' polygons (split_polygons) filled in."""
    split.polygons = split_polygons(split, a_s, a_e, method)
    return split


def euler_angles(polygon: FloatArray) -> tuple[float, float, float]:
    """(l, theta_1, dtheta) of an Euler polygon (k, 2|3) read in path order (planar turning
    angles; unsigned in 3D)."""
    edges = np.diff(polygon, axis=0)
    lengths = np.linalg.norm(edges, axis=-1)
    if polygon.shape[-1] == 2:
        z = edges[:, 0] + 1j * edges[:, 1]
        theta = np.angle(z[1:] / z[:-1])
    else:
        cos = np.einsum("ij,ij->i", edges[1:], edges[:-1]) / (lengths[1:] * lengths[:-1])
        theta = np.arccos(np.clip(cos, -1.0, 1.0))
    return float(lengths.mean()), float(theta[0]), float(theta[1] - theta[0]) if len(theta) > 1 else 0.0


def chain_extrema(bezier_pieces: Sequence[FloatArray], numerator) -> Optional[int]:
    """Sign changes of the curvature derivative's numerator along a chain of Bézier pieces
    joined G2 (numerator: poles -> Bernstein coefficients, monotone.py / space.py), decided
    exactly per piece (bezier.sign_changes); None if a piece is undecided."""
    pieces = [np.asarray(poles, dtype=float) for poles in bezier_pieces]
    if len({piece.shape for piece in pieces}) == 1:    # one degree: all pieces at once
        coefficients = list(numerator(np.stack(pieces)))
    else:
        coefficients = [numerator(piece) for piece in pieces]
    return sign_changes(coefficients)


def joint_errors(segments: Sequence[Segment]) -> tuple[float, float, float]:
    """At the joints of consecutive segments: the largest point gap, tangent angle (rad)
    and curvature jump (|kappa_a - kappa_b|, signed curvature in 2D, the curvature vectors
    in 3D)."""
    gap = angle = jump = 0.0
    for a, b in zip(segments, segments[1:]):
        _, da1, da2 = (v[0] for v in a.derivatives([a.domain[1]], 2))
        _, db1, db2 = (v[0] for v in b.derivatives([b.domain[0]], 2))
        gap = max(gap, float(np.linalg.norm(a.end - b.start)))
        ua, ub = da1 / np.linalg.norm(da1), db1 / np.linalg.norm(db1)
        angle = max(angle, angle_between(ua, ub))
        ka = (da2 - (da2 @ ua) * ua) / (da1 @ da1)
        kb = (db2 - (db2 @ ub) * ub) / (db1 @ db1)
        jump = max(jump, float(np.linalg.norm(ka - kb)))
    return gap, angle, jump


@lru_cache(maxsize=None)
def half_limit(n: int, method: EulerMethod) -> float:
    """The largest |beta| (to HALF_STEP) up to which every half of size n passes the exact
    monotone test (half_is_monotone on the corner turning 2 |beta|)."""
    beta = np.arange(1, int(np.pi / HALF_STEP)) * HALF_STEP
    failed = np.flatnonzero(~half_is_monotone(2.0 * beta, n, method))
    if failed.size == 0:
        return float(beta[-1])
    return float(beta[failed[0] - 1]) if failed[0] > 0 else 0.0


def split_candidates(a_s: float, a_e: float, n: int, method: EulerMethod) -> Iterator[HalfSplit]:
    """The two-half splits of size n to try, in order: the CORNER split of the principal
    turning Theta = a_E - a_S, the JOINT split, then both the other way round
    (Theta -+ 2 pi); only those whose halves turn at most half_limit(n)."""
    limit = half_limit(n, method)
    turning = a_e - a_s
    other = turning - np.copysign(2.0 * np.pi, turning)
    for make in (lambda: corner_split(a_s, a_e, turning, n, method),
                 lambda: joint_split(a_s, a_e, limit, n, method),
                 lambda: corner_split(a_s, a_e, other, n, method),
                 lambda: joint_split(a_s, a_s + other, limit, n, method)):
        split = make()
        if split is not None and max(abs(split.beta[0]), abs(split.beta[1])) <= limit:
            yield split
