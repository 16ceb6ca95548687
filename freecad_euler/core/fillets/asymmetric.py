"""Asymmetric line-line corners: two Euler halves of their own sizes meeting G2 (§2.5):
AsymmetricCorner.

A corner A-B-C turning alpha is left at P_S = B - L_in T_in and entered at
P_E' = B + L_out T_out.  Half a (polygon size n_a, edge l_a) runs from P_S and turns
beta_a; half b (n_b, l_b) runs backwards from P_E' and turns beta_b = alpha - beta_a
(eq. 19).  Both are the canonical halves of half.py for the turning 2 beta (eqs. 3, 12
with alpha -> 2 beta), so each starts with zero curvature and has monotone curvature up to
its end.  They meet at the joint J, the one curvature extremum, with the same point
(eq. 20), the same tangent (by eq. 19) and the same curvature (eq. 21).  With the
curvature match solved for the edges, the joint condition leaves the setback ratio
rho = L_out / L_in as a function of beta_a alone (eq. 22), falling on each pair's interval
of eq. 23; it is solved by regula falsi (numerics.roots.illinois).

The reachable ratios are in closed form: rho falls with beta_a, so a pair reaches
(rho(hi), rho(lo)) over its interval [lo, hi] of eq. 23, whose ends come from the committed
critical turnings (fairness.monotone); every pair's range is two evaluations of eq. 22,
all pairs at once (pair_ranges), so a ratio no pair reaches is refused without a search.
Pairs are taken in the order of eq. 23 (Algorithm 1's: the smallest sizes first; every
candidate has two halves and one extremum, so no energy enters the order, fairness.order);
a ratio within PAIR_MARGIN (relative) of a pair's range end counts as outside it, so that
the rounding of eq. 22 at the ends never decides the pair.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import check_resolved, first_true, resolution_floor
from ..curves.halves import by_size, euler_half, join_lengths
from ..curves.polygon import FIRST_POLYGON_SIZE, as_xy
from ..errors import NoSolutionError
from ..fairness.monotone import critical_turning
from ..fairness.order import Attempt, Outcome
from ..methods import EulerMethod, MethodLike, method_of
from ..numerics.roots import illinois
from .placement import FilletPoles, to_world

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Ratios within this (relative) of a pair's range end count as outside its range.
PAIR_MARGIN = 1e-12


def pair_ratio(alpha: FloatArray, beta_a: FloatArray, n_a: int, n_b: int, method: EulerMethod) -> FloatArray:
    """Eq. 22: rho = L_out / L_in = Im V / Im(conj(V) e^(i alpha)),
    V = K_a c_a + K_b e^(i alpha) conj(c_b)."""
    _, c_a, k_a = euler_half(beta_a, n_a, method)
    _, c_b, k_b = euler_half(alpha - beta_a, n_b, method)
    return _ratio(alpha, c_a, k_a, c_b, k_b)


def _ratio(alpha: FloatArray, c_a: ComplexArray, k_a: FloatArray, c_b: ComplexArray, k_b: FloatArray) -> FloatArray:
    turn = np.exp(1j * alpha)
    v = k_a * c_a + k_b * turn * np.conj(c_b)
    return v.imag / (np.conj(v) * turn).imag


def split_interval(alpha: FloatArray, n_a: ArrayLike, n_b: ArrayLike, method: EulerMethod) -> tuple[FloatArray, FloatArray]:
    """Eq. 23: the beta_a for which both halves pass the exact test,
    [max(0, alpha - c(n_b) / 2), min(alpha, c(n_a) / 2)] with c = monotone.critical_turning
    (empty where lo >= hi); n_a, n_b: sizes (one, or one per element)."""
    c_a = np.vectorize(lambda n: critical_turning(int(n), method), otypes=[float])(n_a)
    c_b = np.vectorize(lambda n: critical_turning(int(n), method), otypes=[float])(n_b)
    return np.maximum(0.0, alpha - 0.5 * c_b), np.minimum(alpha, 0.5 * c_a)


def pair_order(limit: int, polygon_size: Optional[int]) -> list[tuple[int, int]]:
    """Eq. 23's order of the pairs (n_a, n_b): by max(n_a, n_b), then |n_a - n_b|, the smaller
    n_a first; only (n, n) for a fixed polygon size n."""
    if polygon_size is not None:
        return [(polygon_size, polygon_size)]
    return list(_pair_order(limit))


@lru_cache(maxsize=None)
def _pair_order(limit: int) -> tuple[tuple[int, int], ...]:
    pairs = []
    for top in range(FIRST_POLYGON_SIZE, limit + 1):
        pairs.append((top, top))
        for other in range(top - 1, FIRST_POLYGON_SIZE - 1, -1):
            pairs += [(other, top), (top, other)]
    return tuple(pairs)


def pair_ranges(alpha: FloatArray, pairs: Sequence[tuple[int, int]],
                method: EulerMethod) -> tuple[FloatArray, FloatArray]:
    """The ratios each pair reaches at each turning (closed form, module docstring): low,
    high (K, P) = rho(hi), rho(lo) over the pair's interval of eq. 23; NaN where the
    interval is empty.  A limit at beta_a = 0 or alpha (a half of zero size) is not reached
    itself."""
    alpha = np.atleast_1d(np.asarray(alpha, dtype=float))
    n_a, n_b = (np.array([p[k] for p in pairs]) for k in (0, 1))
    lo, hi = split_interval(alpha[:, None], n_a[None, :], n_b[None, :], method)
    ends = np.stack([hi, lo], axis=-1)                           # (K, P, 2): low from hi, high from lo
    turning = np.broadcast_to(alpha[:, None, None], ends.shape)

    def halves(sizes: NDArray[np.int_], beta: FloatArray) -> tuple[ComplexArray, FloatArray]:
        """Chord and end curvature of the halves (P, ...) of the sizes, per pair."""
        moved = np.moveaxis(beta, 1, 0)
        chord = by_size(sizes, lambda rows, n: euler_half(moved[rows], n, method)[1])
        kappa = by_size(sizes, lambda rows, n: euler_half(moved[rows], n, method)[2])
        return np.moveaxis(chord, 0, 1), np.moveaxis(kappa, 0, 1)

    c_a, k_a = halves(n_a, ends)
    c_b, k_b = halves(n_b, turning - ends)
    rho = _ratio(turning, c_a, k_a, c_b, k_b)
    empty = (lo >= hi)[..., None]
    rho = np.where(empty, np.nan, rho)
    return rho[..., 0], rho[..., 1]


def pair_range(alpha: FloatArray, n_a: int, n_b: int, method: EulerMethod) -> tuple[FloatArray, FloatArray]:
    """The ratios rho reachable with one pair: rho(hi) .. rho(lo) (pair_ranges)."""
    alpha = np.asarray(alpha, dtype=float)
    low, high = pair_ranges(alpha.reshape(-1), [(n_a, n_b)], method)
    return low[:, 0].reshape(alpha.shape), high[:, 0].reshape(alpha.shape)



def union(low: FloatArray, high: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The smallest low and largest high over the pairs (K, P) of pair_ranges, per corner
    (inf, -inf where no pair reaches the turning)."""
    reach_low = np.where(np.isnan(low), np.inf, low).min(axis=1)
    reach_high = np.where(np.isnan(high), -np.inf, high).max(axis=1)
    return reach_low, reach_high


@dataclass(frozen=True)
class AsymmetricSettings:
    """The asymmetric corners' settings: the relative margin of a pair's range ends."""

    pair_margin: float = PAIR_MARGIN


@dataclass(slots=True)
class AsymmetricGroup:
    """Fillets of the corners `rows` sharing the pair (n_a, n_b): their poles (FilletPoles:
    apex = the joint J, edge = l_a, kappa = the curvature at J), l_b and the halves'
    turnings beta_a."""

    rows: NDArray[np.int_]
    n_a: int
    n_b: int
    poles: FilletPoles
    edge_out: FloatArray
    beta_a: FloatArray


class AsymmetricCorner:
    """Asymmetric line-line corners of one method (module docstring): settings hold the
    margin of the pairs' ranges; reachable_range, choose and fillets solve the corners of a
    polyline at once; attempts tells what one corner's choice tried.

    >>> import numpy as np
    >>> solver = AsymmetricCorner("bezier")
    >>> low, high = solver.reachable_range(np.radians([90.0]), 20)
    >>> bool(low[0] < 1.0 < high[0]), solver.choose(np.radians([90.0]), np.array([1.2]), [1], 20)
    (True, (array([6]), array([6])))
    """

    def __init__(self, method: MethodLike, settings: AsymmetricSettings = AsymmetricSettings()) -> None:
        self.method = method_of(method)
        self.settings = settings

    def reachable_range(self, alpha: FloatArray, limit: int,
                        polygon_size: Optional[int] = None) -> tuple[FloatArray, FloatArray]:
        """The smallest and largest L_out / L_in over all pairs of eq. 23 (per corner)."""
        alpha = np.asarray(alpha, dtype=float)
        low, high = union(*pair_ranges(alpha.reshape(-1), pair_order(limit, polygon_size), self.method))
        return low.reshape(alpha.shape), high.reshape(alpha.shape)

    def inside(self, ratio: FloatArray, low: FloatArray, high: FloatArray) -> NDArray[np.bool_]:
        """The ratio lies in the range, PAIR_MARGIN away from both ends (NaN ranges: no)."""
        m = self.settings.pair_margin
        return (low * (1.0 + m) <= ratio) & (ratio <= high * (1.0 - m))

    def choose(self, alpha: FloatArray, ratio: FloatArray, labels: Sequence[object], limit: int,
               polygon_size: Optional[int] = None) -> tuple[NDArray[np.int_], NDArray[np.int_]]:
        """(n_a, n_b) per corner: the first pair of eq. 23 whose range holds L_out / L_in (with
        the margin).  A ratio no pair reaches is refused with the corner's reachable range."""
        pairs = pair_order(limit, polygon_size)
        low, high = pair_ranges(np.asarray(alpha, dtype=float), pairs, self.method)
        inside = self.inside(np.asarray(ratio, dtype=float)[:, None], low, high)
        first = np.argmax(inside, axis=1)
        missing = first_true(~inside.any(axis=1))
        if missing is not None:
            k = missing
            reach_low, reach_high = union(low[k:k + 1], high[k:k + 1])
            sizes = f"polygon size {polygon_size}" if polygon_size is not None else f"polygon sizes up to {limit}"
            reach = (f"reachable: {reach_low[0]:.4g} to {reach_high[0]:.4g}" if np.isfinite(reach_low[0])
                     else "no pair of halves reaches this turning")
            raise NoSolutionError(
                f"setback ratio L_out/L_in = {ratio[k]:.6g} cannot be met by an asymmetric G2 fillet at a turning of "
                f"{np.degrees(alpha[k]):.6g} deg ({self.method.label}, {sizes}; {reach})", corner=labels[k],
                attempts=[f"{len(pairs)} pairs (n_a, n_b) of eq. 23, {sizes}: none holds the ratio ({reach})"])
        chosen = np.array(pairs)[first]
        return chosen[:, 0], chosen[:, 1]

    def attempts(self, alpha: float, ratio: float, limit: int, polygon_size: Optional[int] = None) -> list[Attempt]:
        """What the choice of one corner's pair tries, in order, up to the pair it takes."""
        pairs = pair_order(limit, polygon_size)
        low, high = pair_ranges(np.array([alpha]), pairs, self.method)
        out = []
        for (n_a, n_b), a, b in zip(pairs, low[0], high[0]):
            what = f"halves of polygon sizes ({n_a}, {n_b})"
            if np.isnan(a):
                out.append(Attempt(what, Outcome.UNSOLVED, 2, detail="no turning split passes the exact test"))
            elif self.inside(np.array(ratio), np.array(a), np.array(b)):
                out.append(Attempt(what, Outcome.SOLVED, 2, 1))
                break
            else:
                out.append(Attempt(what, Outcome.REFUSED, 2, detail=f"the ratio is outside {a:.6g} to {b:.6g}"))
        return out

    def split(self, alpha: FloatArray, ratio: FloatArray, n_a: int, n_b: int) -> FloatArray:
        """beta_a with rho(beta_a) = ratio (eq. 22) by regula falsi on the pair's interval
        (eq. 23), where rho falls monotonically (the ratio inside its range, choose)."""
        lo, hi = split_interval(alpha, n_a, n_b, self.method)
        return illinois(lambda b, k: pair_ratio(alpha[k], b, n_a, n_b, self.method) - ratio[k], lo, hi)

    def fillets(self, corner: FloatArray, t_in: FloatArray, t_out: FloatArray, e2: FloatArray, alpha: FloatArray,
                setback_in: FloatArray, setback_out: FloatArray, polygon_size: Optional[int], limit: int,
                labels: Sequence[object]) -> list[AsymmetricGroup]:
        """Place the asymmetric fillets of K corners (eqs. 19-23), grouped by their pair."""
        method = self.method
        labels = list(labels)
        ratio = setback_out / setback_in
        n_a, n_b = self.choose(alpha, ratio, labels, limit, polygon_size)
        groups = []
        for p, q in sorted(set(zip(n_a.tolist(), n_b.tolist()))):
            rows = np.flatnonzero((n_a == p) & (n_b == q))
            a, l_in, l_out = alpha[rows], setback_in[rows], setback_out[rows]
            beta_a = self.split(a, ratio[rows], p, q)
            half_a, half_b, edge_a, edge_b, kappa, joint = asymmetric_local(a, beta_a, l_in, l_out, p, q, method)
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
            curves = method.fillet_pieces(world, p)        # the two Bézier halves, or the one B-spline
            groups.append(AsymmetricGroup(rows, p, q, FilletPoles(method, curves, knots, edge_a, apex, kappa), edge_b,
                                          beta_a))
        return groups


def reachable_range(alpha: FloatArray, method: EulerMethod, limit: int,
                    polygon_size: Optional[int] = None) -> tuple[FloatArray, FloatArray]:
    """The smallest and largest L_out / L_in over all pairs of eq. 23 (per corner)."""
    return AsymmetricCorner(method).reachable_range(alpha, limit, polygon_size)


def check_both_halves(first_edge: FloatArray, magnitude: FloatArray, alpha: FloatArray, ratio: FloatArray, n_a: int,
                      n_b: int, method: EulerMethod, limit: int, polygon_size: Optional[int],
                      labels: Sequence[object]) -> None:
    """Refuse a ratio so near an end of the reachable range (where one half shrinks to nothing,
    beta -> 0) that the smaller half's first pole edge is below checks.resolution_floor."""
    k = first_true(~(first_edge >= resolution_floor(magnitude)))
    if k is None:
        return
    low, high = reachable_range(alpha[k : k + 1], method, limit, polygon_size)
    raise NoSolutionError(
        f"setback ratio L_out/L_in = {ratio[k]:.9g} is too near the end of the reachable range ({low[0]:.6g} to "
        f"{high[0]:.6g}, {method.label}, polygon sizes ({n_a}, {n_b})): one half would be too small for floating "
        f"point to resolve (first pole edge {first_edge[k]:.3g})", corner=labels[k])


def asymmetric_local(alpha: FloatArray, beta_a: FloatArray, setback_in: FloatArray, setback_out: FloatArray,
                     n_a: int, n_b: int, method: EulerMethod
                     ) -> tuple[ComplexArray, ComplexArray, FloatArray, FloatArray, FloatArray, ComplexArray]:
    """Both halves' polygons in the corner's local coordinate (origin P_S, real axis T_in,
    world lengths, B = L_in): eq. 20 solved for (l_a, l_b) (halves.join_lengths),
    l_a c_a + l_b e^(i alpha) conj(c_b) = L_in + L_out e^(i alpha); half b in path order.
    Returns the polygons, l_a, l_b, the curvature at J (K_a / l_a) and J."""
    poly_a, c_a, k_a = euler_half(beta_a, n_a, method)
    poly_b, c_b, _ = euler_half(alpha - beta_a, n_b, method)
    turn = np.exp(1j * alpha)
    w = setback_in + setback_out * turn
    edge_a, edge_b = join_lengths(c_a, turn * np.conj(c_b), w)
    half_a = edge_a[:, None] * poly_a
    half_b = (w[:, None] - edge_b[:, None] * turn[:, None] * np.conj(poly_b))[:, ::-1]
    joint = edge_a * c_a
    return half_a, half_b, edge_a, edge_b, k_a / edge_a, joint


def join_poles(half_a: ComplexArray, half_b: ComplexArray,
               method: EulerMethod) -> tuple[ComplexArray, Optional[FloatArray]]:
    """The fillet's local poles from both halves' curves as the method clamps them
    (method.clamped): curves without knots (Euler Bézier) are kept as two pieces, n_a + 1
    then n_b + 1 poles; clamped B-splines are joined into one cubic with a triple knot at J
    (n_a + n_b + 1 poles)."""
    first, knots_a = method.clamped(as_xy(half_a))
    second, knots_b = method.clamped(as_xy(half_b))
    if knots_a is None:
        poles = np.concatenate([first, second], axis=1)
        return poles[..., 0] + 1j * poles[..., 1], None
    poles = np.concatenate([first, second[:, 1:]], axis=1)
    knots = np.concatenate([knots_a[:-1], knots_a[-1] + knots_b[4:]])
    return poles[..., 0] + 1j * poles[..., 1], knots


def asymmetric_fillets(corner: FloatArray, t_in: FloatArray, t_out: FloatArray, e2: FloatArray, alpha: FloatArray,
                       setback_in: FloatArray, setback_out: FloatArray, method: EulerMethod,
                       polygon_size: Optional[int], limit: int, labels: Sequence[object]) -> list[AsymmetricGroup]:
    """Place the asymmetric fillets of K corners (AsymmetricCorner(method).fillets)."""
    return AsymmetricCorner(method).fillets(corner, t_in, t_out, e2, alpha, setback_in, setback_out, polygon_size,
                                            limit, labels)


def choose_pairs(alpha: FloatArray, ratio: FloatArray, labels: Sequence[object], method: EulerMethod,
                 polygon_size: Optional[int], limit: int) -> tuple[NDArray[np.int_], NDArray[np.int_]]:
    """(n_a, n_b) per corner (AsymmetricCorner(method).choose)."""
    return AsymmetricCorner(method).choose(alpha, ratio, labels, limit, polygon_size)


def solve_split(alpha: FloatArray, ratio: FloatArray, n_a: int, n_b: int, method: EulerMethod) -> FloatArray:
    """beta_a with rho(beta_a) = ratio (AsymmetricCorner(method).split)."""
    return AsymmetricCorner(method).split(alpha, ratio, n_a, n_b)
