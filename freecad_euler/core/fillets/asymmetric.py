"""Asymmetric line-line corners: two Euler halves of their own sizes meeting G2 (§2.5).

A corner A-B-C turning alpha is left at P_S = B - L_in T_in and entered at
P_E' = B + L_out T_out.  Half a (polygon size n_a, edge l_a) runs from P_S and turns
gamma_a; half b (n_b, l_b) runs backwards from P_E' and turns gamma_b = alpha - gamma_a
(eq. 19).  Both are the canonical halves of half.py for the turning 2 gamma (eqs. 3, 12
with alpha -> 2 gamma), so each starts with zero curvature and has monotone curvature up
to its end.  They meet at the joint J, the one curvature extremum, with the same point
(eq. 20), the same tangent (by eq. 19) and the same curvature (eq. 21).  With the
curvature match solved for the edges, the joint condition leaves the ratio
rho = L_out / L_in as a function of gamma_a alone (eq. 22); it is solved by bisection.
Pairs (n_a, n_b) are tried in the order of eq. 23.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..curves.bspline import clamp_uniform
from ..checks import check_resolved, first_true, resolution_floor
from ..errors import NoSolutionError
from ..curves.halves import euler_half, join_lengths
from ..methods import EulerMethod
from ..fairness.monotone import critical_turning
from .placement import FilletPoles, to_world
from ..curves.polygon import FIRST_POLYGON_SIZE, as_xy

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Bisection steps for the split gamma_a (the interval halves below 1e-16 of alpha).
SPLIT_STEPS = 60


def pair_ratio(alpha: FloatArray, gamma_a: FloatArray, n_a: int, n_b: int, method: EulerMethod) -> FloatArray:
    """Eq. 22: rho = L_out / L_in = Im V / Im(conj(V) e^(i alpha)),
    V = K_a c_a + K_b e^(i alpha) conj(c_b)."""
    _, c_a, k_a = euler_half(gamma_a, n_a, method)
    _, c_b, k_b = euler_half(alpha - gamma_a, n_b, method)
    turn = np.exp(1j * alpha)
    v = k_a * c_a + k_b * turn * np.conj(c_b)
    return v.imag / (np.conj(v) * turn).imag


def split_interval(alpha: FloatArray, n_a: int, n_b: int, method: EulerMethod) -> tuple[FloatArray, FloatArray]:
    """Eq. 23: the gamma_a for which both halves pass the exact test,
    [max(0, alpha - c(n_b) / 2), min(alpha, c(n_a) / 2)] with c = monotone.critical_turning
    (empty where lo >= hi)."""
    lo = np.maximum(0.0, alpha - 0.5 * critical_turning(n_b, method))
    hi = np.minimum(alpha, 0.5 * critical_turning(n_a, method))
    return lo, hi


def pair_order(limit: int, polygon_size: Optional[int]) -> list[tuple[int, int]]:
    """Eq. 23's order of the pairs (n_a, n_b): by max(n_a, n_b), then |n_a - n_b|, the smaller
    n_a first; only (n, n) for a fixed polygon size n."""
    if polygon_size is not None:
        return [(polygon_size, polygon_size)]
    return _pair_order(limit)


@lru_cache(maxsize=None)
def _pair_order(limit: int) -> list[tuple[int, int]]:
    pairs = []
    for top in range(FIRST_POLYGON_SIZE, limit + 1):
        pairs.append((top, top))
        for other in range(top - 1, FIRST_POLYGON_SIZE - 1, -1):
            pairs += [(other, top), (top, other)]
    return pairs


def pair_range(alpha: FloatArray, n_a: int, n_b: int, method: EulerMethod) -> tuple[FloatArray, FloatArray]:
    """The ratios rho reachable with the pair: rho(hi) .. rho(lo) (rho falls with gamma_a);
    NaN where the pair's interval is empty.  A limit at gamma_a = 0 or alpha (a half of
    zero size) is not reached itself."""
    lo, hi = split_interval(alpha, n_a, n_b, method)
    empty = lo >= hi
    low = np.where(empty, np.nan, pair_ratio(alpha, hi, n_a, n_b, method))
    high = np.where(empty, np.nan, pair_ratio(alpha, lo, n_a, n_b, method))
    return low, high


def reachable_range(alpha: FloatArray, method: EulerMethod, limit: int,
                    polygon_size: Optional[int] = None) -> tuple[FloatArray, FloatArray]:
    """The smallest and largest L_out / L_in over all pairs of eq. 23 (per corner)."""
    alpha = np.asarray(alpha, dtype=float)
    low = np.full(alpha.shape, np.inf)
    high = np.full(alpha.shape, -np.inf)
    for n_a, n_b in pair_order(limit, polygon_size):
        a, b = pair_range(alpha, n_a, n_b, method)
        low = np.fmin(low, a)
        high = np.fmax(high, b)
    return low, high


def choose_pairs(alpha: FloatArray, ratio: FloatArray, labels: Sequence[int], method: EulerMethod,
                 polygon_size: Optional[int], limit: int) -> tuple[NDArray[np.int_], NDArray[np.int_]]:
    """(n_a, n_b) per corner: the first pair of eq. 23 whose range holds L_out / L_in.
    A ratio no pair reaches is refused with the corner's reachable range."""
    n_a = np.zeros(alpha.shape, dtype=int)
    n_b = np.zeros(alpha.shape, dtype=int)
    for p, q in pair_order(limit, polygon_size):
        open_ = np.flatnonzero(n_a == 0)
        if open_.size == 0:
            break
        low, high = pair_range(alpha[open_], p, q, method)
        inside = open_[(low <= ratio[open_]) & (ratio[open_] <= high)]
        n_a[inside] = p
        n_b[inside] = q
    missing = np.flatnonzero(n_a == 0)
    if missing.size:
        k = int(missing[0])
        low, high = reachable_range(alpha[k : k + 1], method, limit, polygon_size)
        sizes = f"polygon size {polygon_size}" if polygon_size is not None else f"polygon sizes up to {limit}"
        reach = (f"reachable: {low[0]:.4g} to {high[0]:.4g}" if np.isfinite(low[0])
                 else "no pair of halves reaches this turning")
        raise NoSolutionError(
            f"setback ratio L_out/L_in = {ratio[k]:.6g} cannot be met by an asymmetric G2 fillet at a turning of "
            f"{np.degrees(alpha[k]):.6g} deg ({method.label}, {sizes}; {reach})", corner=labels[k])
    return n_a, n_b


def solve_split(alpha: FloatArray, ratio: FloatArray, n_a: int, n_b: int, method: EulerMethod) -> FloatArray:
    """gamma_a with rho(gamma_a) = ratio (eq. 22) by bisection on the pair's interval (eq. 23),
    where rho falls monotonically."""
    lo, hi = split_interval(alpha, n_a, n_b, method)
    for _ in range(SPLIT_STEPS):
        mid = 0.5 * (lo + hi)
        above = pair_ratio(alpha, mid, n_a, n_b, method) > ratio
        lo = np.where(above, mid, lo)
        hi = np.where(above, hi, mid)
    return 0.5 * (lo + hi)


def check_both_halves(first_edge: FloatArray, magnitude: FloatArray, alpha: FloatArray, ratio: FloatArray, n_a: int,
                      n_b: int, method: EulerMethod, limit: int, polygon_size: Optional[int],
                      labels: Sequence[int]) -> None:
    """Refuse a ratio so near an end of the reachable range (where one half shrinks to nothing,
    gamma -> 0) that the smaller half's first pole edge is below checks.resolution_floor."""
    k = first_true(~(first_edge >= resolution_floor(magnitude)))
    if k is None:
        return
    low, high = reachable_range(alpha[k : k + 1], method, limit, polygon_size)
    raise NoSolutionError(
        f"setback ratio L_out/L_in = {ratio[k]:.9g} is too near the end of the reachable range ({low[0]:.6g} to "
        f"{high[0]:.6g}, {method.label}, polygon sizes ({n_a}, {n_b})): one half would be too small for floating "
        f"point to resolve (first pole edge {first_edge[k]:.3g})", corner=labels[k])


@dataclass(slots=True)
class AsymmetricGroup:
    """Fillets of the corners `rows` sharing the pair (n_a, n_b): their poles (FilletPoles:
    apex = the joint J, edge = l_a, kappa = the curvature at J) and l_b."""

    rows: NDArray[np.int_]
    n_a: int
    n_b: int
    poles: FilletPoles
    edge_out: FloatArray


def asymmetric_local(alpha: FloatArray, gamma_a: FloatArray, setback_in: FloatArray, setback_out: FloatArray,
                     n_a: int, n_b: int, method: EulerMethod
                     ) -> tuple[ComplexArray, ComplexArray, FloatArray, FloatArray, FloatArray, ComplexArray]:
    """Both halves' polygons in the corner's local coordinate (origin P_S, real axis T_in,
    world lengths, B = L_in): eq. 20 solved for (l_a, l_b) (halves.join_lengths),
    l_a c_a + l_b e^(i alpha) conj(c_b) = L_in + L_out e^(i alpha); half b in path order.
    Returns the polygons, l_a, l_b, the curvature at J (K_a / l_a) and J."""
    poly_a, c_a, k_a = euler_half(gamma_a, n_a, method)
    poly_b, c_b, _ = euler_half(alpha - gamma_a, n_b, method)
    turn = np.exp(1j * alpha)
    w = setback_in + setback_out * turn
    edge_a, edge_b = join_lengths(c_a, turn * np.conj(c_b), w)
    half_a = edge_a[:, None] * poly_a
    half_b = (w[:, None] - edge_b[:, None] * turn[:, None] * np.conj(poly_b))[:, ::-1]
    joint = edge_a * c_a
    return half_a, half_b, edge_a, edge_b, k_a / edge_a, joint


def join_poles(half_a: ComplexArray, half_b: ComplexArray,
               method: EulerMethod) -> tuple[ComplexArray, Optional[FloatArray]]:
    """The fillet's local poles: Bézier: both halves (n_a + 1, then n_b + 1 poles);
    B-spline: both clamped halves as one cubic with a triple knot at J (n_a + n_b + 1 poles)."""
    if method.fillet_curves == 2:
        return np.concatenate([half_a, half_b], axis=1), None
    first, knots_a = clamp_uniform(as_xy(half_a), 3)
    second, knots_b = clamp_uniform(as_xy(half_b), 3)
    poles = np.concatenate([first, second[:, 1:]], axis=1)
    knots = np.concatenate([knots_a[:-1], knots_a[-1] + knots_b[4:]])
    return poles[..., 0] + 1j * poles[..., 1], knots


def asymmetric_fillets(corner: FloatArray, t_in: FloatArray, t_out: FloatArray, e2: FloatArray, alpha: FloatArray,
                       setback_in: FloatArray, setback_out: FloatArray, method: EulerMethod,
                       polygon_size: Optional[int], limit: int, labels: Sequence[int]) -> list[AsymmetricGroup]:
    """Place the asymmetric fillets of K corners (eqs. 19-23), grouped by their pair."""
    labels = list(labels)
    ratio = setback_out / setback_in
    n_a, n_b = choose_pairs(alpha, ratio, labels, method, polygon_size, limit)
    groups = []
    for p, q in sorted(set(zip(n_a.tolist(), n_b.tolist()))):
        rows = np.flatnonzero((n_a == p) & (n_b == q))
        a, l_in, l_out = alpha[rows], setback_in[rows], setback_out[rows]
        gamma_a = solve_split(a, ratio[rows], p, q, method)
        half_a, half_b, edge_a, edge_b, kappa, joint = asymmetric_local(a, gamma_a, l_in, l_out, p, q, method)
        magnitude = np.abs(corner[rows]).max(axis=-1) + np.maximum(l_in, l_out)
        check_resolved(method.first_edge * np.maximum(edge_a, edge_b), magnitude, np.minimum(l_in, l_out),
                       [labels[k] for k in rows])
        check_both_halves(method.first_edge * np.minimum(edge_a, edge_b), magnitude, a, ratio[rows], p, q, method,
                          limit, polygon_size, [labels[k] for k in rows])
        local, knots = join_poles(half_a, half_b, method)
        p_start = corner[rows] - l_in[:, None] * t_in[rows]
        ones = np.ones(len(rows))
        world = to_world(local, p_start, t_in[rows], e2[rows], ones)
        world[:, 0] = p_start
        world[:, -1] = corner[rows] + l_out[:, None] * t_out[rows]
        apex = to_world(joint[:, None], p_start, t_in[rows], e2[rows], ones)[:, 0]
        if method.fillet_curves == 2:
            world[:, p + 1] = world[:, p]
            curves = (world[:, : p + 1], world[:, p + 1 :])
        else:
            curves = (world,)
        groups.append(AsymmetricGroup(rows, p, q, FilletPoles(method, curves, knots, edge_a, apex, kappa), edge_b))
    return groups
