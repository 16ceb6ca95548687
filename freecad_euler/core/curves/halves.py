"""Euler halves, and two of them joined at one point (docs/method.md §2.5, §3.3).

A half is the curve of an Euler polygon (Definition 1.1) of n unit edges, theta_i =
theta_1 + (i - 1) dtheta, placed with its curve's start at the origin and its start
tangent along +x, whose tangent turns by beta from start to end.  Over the polygon the
curve turns by sum_i nu_i theta_i (eq. 11, nu of EulerMethod.hermite_weights; its start
tangent is sigma theta_1 off the first edge, eq. 7), so

    dtheta = (beta - theta_1 sum_i nu_i) / sum_i (i - 1) nu_i,

which for theta_1 = 0 is eq. 3 (Bézier) / eq. 12 (B-spline) with alpha = 2 beta: the
canonical half of a corner fillet (curvature 0 at its start).  Its end curvature times the
edge l is K = EulerMethod.end_curvature_unit(theta_(n-1), n) (§2.3).

Two halves meet at a joint J: half 1 from P_S along T_S (chord c_1 per unit edge), half 2
run backwards from P_E along -T_E (its mirror image, chord v per unit edge, in the frame of
half 1), and the joint conditions

    l_1 c_1 + l_2 v = P_E - P_S      (the same point, eq. 20 / (C1))

are two linear equations for the edges (l_1, l_2) (join_lengths, Cramer's rule); the same
curvature at J (eq. 21 / (C2)) is K_1 / l_1 = K_2 / l_2.  asymmetric.py (canonical halves
between two lines), curved_corner.py (halves with end curvature next to curved edges) and
blends/splits.py (its corner split, where the target chord is 1) solve the same system
(split_turnings, vectorised over problems and polygon sizes).
"""
from __future__ import annotations

from functools import lru_cache
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..methods import EulerMethod
from ..numerics.roots import illinois, sign_brackets
from .polygon import edge_directions, polygon_from_directions

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Grid of beta_1 / alpha on which the same-curvature condition is bracketed.
SPLIT_GRID = np.linspace(0.0, 1.0, 241)[1:-1]


@lru_cache(maxsize=None)
def _turning_sums(n: int, method: EulerMethod) -> tuple[float, float, float]:
    """(sum_i nu_i, sum_i (i - 1) nu_i, sigma) of eq. 11 / eq. 7 for the polygon size n."""
    nu, sigma, _ = method.hermite_weights(n)
    return float(nu.sum()), float(np.arange(n - 1) @ nu), float(sigma)


def euler_half(beta: ArrayLike, n: int, method: EulerMethod,
               theta1: ArrayLike = 0.0) -> tuple[ComplexArray, ComplexArray, FloatArray]:
    """The unit-edge half turning beta with first turning angle theta_1 (vectorised; see the
    module): (its polygon, complex (..., n + 1), placed so that its curve starts at 0 along
    +x; its chord c = curve end - curve start; its end curvature K per unit edge)."""
    total, moment, sigma = _turning_sums(int(n), method)
    beta = np.asarray(beta, dtype=float)
    theta1 = np.asarray(theta1, dtype=float)
    dtheta = (beta - theta1 * total) / moment
    polygon = polygon_from_directions(edge_directions(n, theta1, dtheta))
    if sigma and np.any(theta1):
        polygon = polygon * np.exp(-1j * sigma * theta1)[..., None]
    start, end = method.curve_ends(polygon)
    return polygon - start[..., None], end - start, method.end_curvature_unit(theta1 + (n - 2) * dtheta, n)


def join_lengths(u: ArrayLike, v: ArrayLike, w: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """(l_1, l_2) with l_1 u + l_2 v = w (complex, vectorised), by Cramer's rule on the real
    and imaginary parts; NaN where u and v are parallel."""
    u, v, w = (np.asarray(x, dtype=complex) for x in (u, v, w))
    det = (np.conj(u) * v).imag
    safe = np.where(det != 0.0, det, np.nan)
    return (np.conj(w) * v).imag / safe, (np.conj(u) * w).imag / safe


def _lengths(beta1: FloatArray, alpha: FloatArray, te: ComplexArray, pe: ComplexArray, n: int,
             method: EulerMethod, theta: FloatArray):
    """(l_1, l_2, K_1, K_2) of the joint condition for each beta_1 (..., G) of the problems
    (alpha, te, pe (...,), theta (..., 2)), in the frame of P_S = 0, T_S = 1."""
    _, a1, k1 = euler_half(beta1, n, method, theta[..., 0, None])
    _, a2, k2 = euler_half(alpha[..., None] - beta1, n, method, theta[..., 1, None])
    l1, l2 = join_lengths(a1, te[..., None] * np.conj(a2), pe[..., None])
    return l1, l2, k1, k2


def by_size(sizes: NDArray[np.int_], fun) -> NDArray:
    """fun(rows, n) evaluated per distinct n of sizes (rows: the indices with that n),
    gathered in the order of sizes (along the first axis)."""
    out = None
    for n in np.unique(sizes):
        rows = np.flatnonzero(sizes == n)
        value = np.asarray(fun(rows, int(n)))
        if out is None:
            out = np.empty((len(sizes),) + value.shape[1:], dtype=value.dtype)
        out[rows] = value
    return out


def split_turnings(alpha: ArrayLike, te: ArrayLike, pe: ArrayLike, sizes: ArrayLike, method: EulerMethod,
                   theta: ArrayLike = (0.0, 0.0)) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Two halves joined G2 for each of several problems (vectorised over problems, each of
    its own polygon size): in the frame P_S = 0, T_S = 1, from P_S to ``pe`` (complex)
    arriving along ``te``, turning alpha in all: half 1 turns beta_1, half 2 alpha - beta_1,
    with the first turning angles ``theta`` (..., 2).  The root (beta_1, l_1, l_2) of the
    same-point condition (join_lengths) and the same-curvature condition
    g(beta_1) = K_1 l_2 - K_2 l_1 = 0 with l_1, l_2 > 0, bracketed on SPLIT_GRID (the
    bracket nearest the bisector beta_1 = alpha / 2, by grid index) and refined by regula
    falsi (numerics.roots.illinois); NaN where there is none."""
    alpha, te, pe, sizes = (np.atleast_1d(np.asarray(v)) for v in np.broadcast_arrays(
        np.asarray(alpha, dtype=float), np.asarray(te, dtype=complex), np.asarray(pe, dtype=complex),
        np.asarray(sizes, dtype=int)))
    theta = np.broadcast_to(np.asarray(theta, dtype=float), alpha.shape + (2,))
    grid = alpha[:, None] * SPLIT_GRID

    def gap(rows: NDArray[np.int_], n: int, beta: FloatArray) -> FloatArray:
        l1, l2, k1, k2 = _lengths(beta, alpha[rows], te[rows], pe[rows], n, method, theta[rows])
        return np.where((l1 > 0.0) & (l2 > 0.0), k1 * l2 - k2 * l1, np.nan)

    with np.errstate(invalid="ignore"):
        g = by_size(sizes, lambda rows, n: gap(rows, n, grid[rows]))
    change = sign_brackets(g, axis=1)
    distance = np.where(change, np.abs(np.arange(change.shape[1]) - 0.5 * (change.shape[1] - 1)), np.inf)
    best = np.argmin(distance, axis=1)
    found = np.isfinite(distance[np.arange(len(best)), best])
    beta1 = np.full(alpha.shape, np.nan)
    rows = np.flatnonzero(found)
    if rows.size:
        k = best[rows]
        a, b, f_a, f_b = grid[rows, k], grid[rows, k + 1], g[rows, k], g[rows, k + 1]
        up = a <= b                                   # the grid runs downwards for alpha < 0
        beta1[rows] = illinois(lambda x, i: by_size(sizes[rows[i]], lambda r, n: gap(rows[i[r]], n, x[r, None])[:, 0]),
                               np.where(up, a, b), np.where(up, b, a), np.where(up, f_a, f_b), np.where(up, f_b, f_a))
    with np.errstate(invalid="ignore"):
        l1, l2 = by_size(sizes, lambda r, n: np.stack(_lengths(beta1[r, None], alpha[r], te[r], pe[r], n, method,
                                                              theta[r])[:2], axis=-1)[:, 0]).T
    ok = found & (l1 > 0.0) & (l2 > 0.0)
    return np.where(ok, beta1, np.nan), np.where(ok, l1, np.nan), np.where(ok, l2, np.nan)


def split_turning(alpha: float, te: complex, pe: complex, n: int, method: EulerMethod,
                  theta: tuple[float, float] = (0.0, 0.0)) -> Optional[tuple[float, float, float]]:
    """split_turnings for one problem: (beta_1, l_1, l_2), or None if there is no root."""
    beta1, l1, l2 = split_turnings(alpha, te, pe, n, method, theta)
    return None if np.isnan(beta1[0]) else (float(beta1[0]), float(l1[0]), float(l2[0]))
