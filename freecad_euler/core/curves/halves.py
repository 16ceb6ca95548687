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
blend_pieces.py (its corner split, where the target chord is 1) solve the same system.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..methods import EulerMethod
from .polygon import edge_directions, polygon_from_directions

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Grid of beta_1 / alpha on which the same-curvature condition is bracketed.
SPLIT_GRID = np.linspace(0.0, 1.0, 241)[1:-1]
#: Regula falsi (Illinois) steps at most refining its root.
REFINE_STEPS = 100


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


def _lengths(beta1: FloatArray, alpha: float, te: complex, pe: complex, n: int, method: EulerMethod,
             theta: tuple[float, float]):
    """(l_1, l_2, K_1, K_2) of the joint condition for each beta_1 (the frame of P_S = 0, T_S = 1)."""
    _, a1, k1 = euler_half(beta1, n, method, theta[0])
    _, a2, k2 = euler_half(alpha - beta1, n, method, theta[1])
    l1, l2 = join_lengths(a1, te * np.conj(a2), pe)
    return l1, l2, k1, k2


def split_turning(alpha: float, te: complex, pe: complex, n: int, method: EulerMethod,
                  theta: tuple[float, float] = (0.0, 0.0)) -> Optional[tuple[float, float, float]]:
    """Two halves of polygon size n joined G2 in the frame P_S = 0, T_S = 1, from P_S to
    ``pe`` (complex) arriving along ``te``, turning alpha > 0 in all: half 1 turns beta_1,
    half 2 alpha - beta_1, with the first turning angles ``theta``.  The root (beta_1, l_1,
    l_2) of the same-point condition (join_lengths) and the same-curvature condition
    g(beta_1) = K_1 l_2 - K_2 l_1 = 0 with l_1, l_2 > 0, bracketed on SPLIT_GRID (the root
    nearest the bisector beta_1 = alpha / 2) and refined by regula falsi; None if there is none.
    (blend_pieces.corner_split(a_S, a_E, Theta, n, method) is this with alpha = Theta,
    pe = exp(-i a_S), te = exp(i (a_E - a_S)), theta = (0, 0): its chord frame turned by
    -a_S; the same beta_1, l_1, l_2.)"""
    beta = alpha * SPLIT_GRID
    l1, l2, k1, k2 = _lengths(beta, alpha, te, pe, n, method, theta)
    valid = (l1 > 0) & (l2 > 0)
    g = np.where(valid, k1 * l2 - k2 * l1, np.nan)
    change = np.flatnonzero(valid[:-1] & valid[1:] & (np.sign(g[:-1]) != np.sign(g[1:])))
    if len(change) == 0:
        return None
    best = change[np.argmin(np.abs(beta[change] - 0.5 * alpha))]      # the root nearest the bisector
    beta1 = _refine(lambda b: _gap(b, alpha, te, pe, n, method, theta), beta[best], beta[best + 1], g[best],
                    g[best + 1])
    l1, l2, _, _ = _lengths(np.array([beta1]), alpha, te, pe, n, method, theta)
    return beta1, float(l1[0]), float(l2[0])


def _gap(beta1: float, alpha: float, te: complex, pe: complex, n: int, method: EulerMethod,
         theta: tuple[float, float]) -> float:
    """The same-curvature condition's K_1 l_2 - K_2 l_1 at one beta_1."""
    l1, l2, k1, k2 = _lengths(np.array([beta1]), alpha, te, pe, n, method, theta)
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
