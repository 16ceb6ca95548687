"""G1 blends of two Euler halves joined G2, for the data no single Euler curve solves.

Why a single Euler curve fails (measured on random data, scripts/blend_table.py): the chord
equation of reduced.py has a principal root for almost every datum and some n <= 20; what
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
  the two-halves join of curves/halves.py (split_turnings) in the frame of T_S; l_1, l_2 > 0.
  This is the (asymmetric) corner fillet at the virtual corner C where the tangent lines
  meet; with halves of one shape family it exists only for setback ratios near 1.
* joint (Kind.JOINT): both halves start at J with curvature 0 and tangent angle x:
      1 = exp(i x) (l_2 h(a_E - x) + l_1 h(a_S - x)),
  x is chosen where l_1 = l_2 = l (the sum points along the chord: a root in x), which
  also covers point-symmetric data, where the two terms are parallel.  The curvature is
  monotone (an inflection at J, beta_1 beta_2 < 0) or has its one extremum, 0, at J.  In
  space (space_splits.space_joint_splits) each half lies in the plane of T_J and its end
  tangent.
* spirals (Kind.SPIRALS, spirals.spiral_splits): the principal Euler curves of the
  sub-problems P_S T_S -> J T_J and J T_J -> P_E T_E, with T_J solved for equal
  curvatures at J.
* chain (Kind.CHAIN, spirals.chain_splits, euler_chain.py): K Euler polygons with one
  arithmetic sequence of turning angles across the joints; for data with both tangents
  against the chord (|a_S|, |a_E| > 100 deg), where the joint split's halves would have to
  turn 160 ... 200 deg, more than half_limit(20), and the corner split has no virtual
  corner.

Every split is solved for all polygon sizes of a search at once; a candidate is judged as
a whole (candidates.py: its curvature's extrema by the exact Bernstein test, joints G2,
end contract).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import NDArray

from ..curves.halves import by_size, split_turnings
from ..fairness.monotone import critical_turning
from ..methods import EulerMethod
from ..numerics.roots import illinois, sign_brackets
from .euler_chain import chain_half, chain_half_end, half_last_angle
from .records import HalfSplit, Kind

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Grid of the free parameter x of the joint split per solve.
JOINT_GRID = 721


def half_ends(beta: FloatArray, n: int, method: EulerMethod, pieces: int = 1,
              rate: float = 1.0) -> tuple[ComplexArray, FloatArray]:
    """h(beta) (end minus start of the unit-edge half) and kappa_u(beta) (its end curvature
    times l, unsigned), vectorised over beta: sum_i omega_i exp(i phi_i) of its edges, whose
    directions are linear in beta (euler_chain.chain_half_end; one piece is the corner half
    of eqs. 3, 12 with alpha = 2 beta); pieces > 1: of the chain half (piece k stepping by
    rate^k dtheta)."""
    beta = np.asarray(beta, dtype=float)
    return (chain_half_end(beta, n, pieces, method, rate),
            method.end_curvature_unit(half_last_angle(n, pieces, method, rate) * np.abs(beta), n))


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


def half_limit(n: int, method: EulerMethod) -> float:
    """The largest |beta| up to which every half of size n passes the exact monotone test:
    half the critical turning of the corner half (fairness.monotone, the committed table)."""
    return 0.5 * critical_turning(n, method)


def corner_splits(a_s: float, a_e: float, turning: float, sizes: Sequence[int],
                  method: EulerMethod) -> list[HalfSplit]:
    """The CORNER splits of turning Theta (module docstring), one per polygon size that has
    one: the two-halves join (halves.split_turnings) in the frame of T_S."""
    if turning == 0.0:
        return []
    sizes = np.asarray(sizes, dtype=int)
    beta1, l1, l2 = split_turnings(np.full(len(sizes), turning), np.exp(1j * (a_e - a_s)), np.exp(-1j * a_s), sizes,
                                   method)
    out = []
    for k in np.flatnonzero(np.isfinite(beta1)):
        n = int(sizes[k])
        h1, _ = half_ends(np.array([beta1[k]]), n, method)
        joint = complex(l1[k] * np.exp(1j * a_s) * h1[0])
        split = HalfSplit(Kind.CORNER, n, (float(beta1[k]), float(turning - beta1[k])), (float(l1[k]), float(l2[k])),
                          joint)
        out.append(with_polygons(split, a_s, a_e, method))
    return out


def _joint_sum(x: FloatArray, a_s: float, a_e: float, n: int, method: EulerMethod) -> tuple[ComplexArray, ComplexArray]:
    """exp(i x) (h(a_S - x) + h(a_E - x)) (equal edges: l times it is the chord), and h(a_S - x)."""
    h1, _ = half_ends(a_s - x, n, method)
    h2, _ = half_ends(a_e - x, n, method)
    return np.exp(1j * x) * (h1 + h2), h1


def joint_splits(a_s: float, a_e: float, sizes: Sequence[int], method: EulerMethod) -> list[HalfSplit]:
    """The JOINT splits (module docstring) with equal edges l_1 = l_2 = l, one per polygon
    size that has one: the tangent angle x at J where exp(i x) (h(a_S - x) + h(a_E - x))
    points along the chord (g(x) = its angle = 0, bracketed on JOINT_GRID, the bracket
    nearest the middle by grid index, refined by regula falsi), both halves turning at most
    half_limit(n); l = 1 / |that sum|."""
    sizes = np.asarray(sizes, dtype=int)
    limits = np.array([half_limit(int(n), method) for n in sizes])
    lo, hi = max(a_s, a_e) - limits, min(a_s, a_e) + limits
    keep = lo < hi
    sizes, lo, hi = sizes[keep], lo[keep], hi[keep]
    if not sizes.size:
        return []
    grid = lo[:, None] + (hi - lo)[:, None] * np.linspace(0.0, 1.0, JOINT_GRID)
    total = by_size(sizes, lambda rows, n: _joint_sum(grid[rows], a_s, a_e, n, method)[0])
    g = np.angle(total)
    change = sign_brackets(g, axis=1) & (np.abs(g[:, :-1] - g[:, 1:]) < np.pi) & (total.real[:, :-1] > 0.0)
    distance = np.where(change, np.abs(np.arange(JOINT_GRID - 1) - 0.5 * (JOINT_GRID - 2)), np.inf)
    best = np.argmin(distance, axis=1)
    rows = np.flatnonzero(np.isfinite(distance[np.arange(len(best)), best]))
    if not rows.size:
        return []
    k = best[rows]
    x = illinois(lambda v, i: by_size(sizes[rows[i]], lambda r, n: np.angle(_joint_sum(v[r], a_s, a_e, n, method)[0])),
                 grid[rows, k], grid[rows, k + 1], g[rows, k], g[rows, k + 1])
    out = []
    for j, row in enumerate(rows):
        n = int(sizes[row])
        total, h1 = _joint_sum(np.array([x[j]]), a_s, a_e, n, method)
        if not (total.real[0] > 0.0 and abs(np.angle(total[0])) < 1e-9):
            continue
        edge = 1.0 / abs(total[0])
        joint = complex(edge * np.exp(1j * x[j]) * h1[0])
        out.append(with_polygons(HalfSplit(Kind.JOINT, n, (float(x[j] - a_s), float(a_e - x[j])), (edge, edge), joint),
                                 a_s, a_e, method))
    return out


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


def half_splits(a_s: float, a_e: float, sizes: Sequence[int], method: EulerMethod) -> list[HalfSplit]:
    """The two-half splits of the polygon sizes, in plan order: the CORNER splits of the
    principal turning Theta = a_E - a_S, the JOINT splits, then both the other way round
    (Theta -+ 2 pi); only those whose halves turn at most half_limit(n)."""
    turning = a_e - a_s
    other = turning - np.copysign(2.0 * np.pi, turning)
    splits = (corner_splits(a_s, a_e, turning, sizes, method) + joint_splits(a_s, a_e, sizes, method)
              + corner_splits(a_s, a_e, other, sizes, method) + joint_splits(a_s, a_s + other, sizes, method))
    return [s for s in splits if max(abs(s.beta[0]), abs(s.beta[1])) <= half_limit(s.n, method)]
