"""Chains of Euler pieces joined G2: K Euler polygons of one size n and one edge l whose
turning angles continue one arithmetic sequence across the joints.

Piece k (k = 0 ... K - 1) has the turning angles

    theta_(k, j) = theta_1 + (k (n - 2) + j) dtheta,   j = 0 ... n - 2,

so its first angle repeats the last angle of piece k - 1.  The curve on a unit-edge Euler
polygon has, at an end whose turning angle is theta, the curvature
method.end_curvature_unit(theta, n) / l and the tangent sigma theta from the end edge
(sigma = 0 Bézier, 1/2 B-spline, eqs. 7, 10); with equal n, l and end angles, the
curvatures at a joint agree, and the tangents agree when piece k + 1 starts along

    phi_(k+1, 0) = phi_(k, n-1) - 2 sigma theta_(k, n-2),

each piece's curve starting where the previous one's ends.  The chain is then G2 and its
signed curvature is monotone where every piece's is (dtheta of one sign): a longer Euler
spiral, made of K curves of degree n (Bézier) or K cubic B-splines, whose per-vertex
turning is K times smaller than one curve's.  Everything is linear in (theta_1, dtheta),
so the Hermite reduction of hermite.py holds with the chain's edges, chord weights
omega (per piece, eqs. 9, 14) and turning weights nu (summed over repeated angles).
theta_1 = 0 gives a chain half: curvature 0 at its start, turning beta = k2 dtheta.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..methods import EulerMethod
from ..curves.polygon import polygon_from_directions

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


@lru_cache(maxsize=None)
def angle_index(n: int, pieces: int) -> NDArray[np.int_]:
    """(K, n - 1) index of each piece's turning angles in the chain's sequence."""
    return np.arange(pieces)[:, None] * (n - 2) + np.arange(n - 1)


@lru_cache(maxsize=None)
def angle_coefficients(n: int, pieces: int, rate: float) -> FloatArray:
    """(K, n - 1) coefficients c_(k, j) of theta_(k, j) = theta_1 + c_(k, j) dtheta when
    piece k steps by rate^k dtheta (rate = 1: the index k (n - 2) + j)."""
    if rate == 1.0:
        return angle_index(n, pieces).astype(float)
    steps = rate ** np.arange(pieces)
    starts = (n - 2) * np.concatenate([[0.0], np.cumsum(steps[:-1])])
    return starts[:, None] + steps[:, None] * np.arange(n - 1)


def chain_directions(n: int, pieces: int, theta1: ArrayLike, dtheta: ArrayLike, sigma: float,
                     rate: float = 1.0) -> FloatArray:
    """Edge directions phi_(k, i) (..., K, n) of the chain, the first edge along 0; piece k
    steps its turning angles by rate^k dtheta (still G2: the end angles repeat)."""
    theta1, dtheta = np.broadcast_arrays(np.asarray(theta1, dtype=float), np.asarray(dtheta, dtype=float))
    theta = theta1[..., None, None] + dtheta[..., None, None] * angle_coefficients(n, pieces, rate)
    local = np.concatenate([np.zeros(theta.shape[:-1] + (1,)), np.cumsum(theta, axis=-1)], axis=-1)
    step = local[..., -1] - 2.0 * sigma * theta[..., -1]
    starts = np.concatenate([np.zeros(step.shape[:-1] + (1,)), np.cumsum(step[..., :-1], axis=-1)], axis=-1)
    return local + starts[..., None]


@lru_cache(maxsize=None)
def chain_forms(n: int, pieces: int, method: EulerMethod) -> tuple[FloatArray, FloatArray, FloatArray, float, FloatArray]:
    """The chain's linear forms: phi = A theta_1 + B dtheta over all K n edges (A, B), the
    turning weights nu of the distinct angles theta_1 + m dtheta (m = 0 ... K (n - 2)),
    sigma and the chord weights omega of all edges."""
    nu1, sigma, omega1 = method.hermite_weights(n)
    nu = np.zeros(pieces * (n - 2) + 1)
    np.add.at(nu, angle_index(n, pieces).ravel(), np.tile(nu1, pieces))
    a = chain_directions(n, pieces, 1.0, 0.0, sigma).ravel()
    b = chain_directions(n, pieces, 0.0, 1.0, sigma).ravel()
    return a, b, nu, sigma, np.tile(omega1, pieces)


def chain_polygons(n: int, pieces: int, theta1: ArrayLike, dtheta: ArrayLike, method: EulerMethod,
                   rate: float = 1.0) -> ComplexArray:
    """Unit-edge polygons (..., K, n + 1) of the chain, complex: the first piece's curve
    starts at 0 along the direction sigma theta_1, each next curve starts where the last ends."""
    sigma = method.hermite_weights(n)[1]
    units = polygon_from_directions(chain_directions(n, pieces, theta1, dtheta, sigma, rate))
    start, end = method.curve_ends(units)
    offset = np.cumsum(end - start, axis=-1) - (end - start) - start
    return units + offset[..., None]


def chain_turnings(n: int, pieces: int, theta1: ArrayLike, dtheta: ArrayLike, method: EulerMethod,
                   rate: float = 1.0) -> FloatArray:
    """Each piece's turning sum_j nu_j theta_(k, j) (tangent end minus start), (..., K)."""
    nu1 = method.hermite_weights(n)[0]
    theta = np.asarray(theta1, dtype=float)[..., None, None] + np.asarray(dtheta, dtype=float)[..., None, None] \
        * angle_coefficients(n, pieces, rate)
    return theta @ nu1


def chain_end_angles(n: int, pieces: int, theta1: ArrayLike, dtheta: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Each piece's first and last turning angle, (..., K) each."""
    index = angle_index(n, pieces)
    theta1 = np.asarray(theta1, dtype=float)[..., None]
    dtheta = np.asarray(dtheta, dtype=float)[..., None]
    return theta1 + dtheta * index[:, 0], theta1 + dtheta * index[:, -1]


@lru_cache(maxsize=None)
def half_step(n: int, pieces: int, method: EulerMethod, rate: float = 1.0) -> float:
    """dtheta per radian of turning of a chain half (theta_1 = 0): 1 / sum_(k, j) nu_j c_(k, j)."""
    return 1.0 / float((angle_coefficients(n, pieces, rate) @ method.hermite_weights(n)[0]).sum())


def half_last_angle(n: int, pieces: int, method: EulerMethod, rate: float = 1.0) -> float:
    """The chain half's last turning angle per radian of turning."""
    return float(angle_coefficients(n, pieces, rate)[-1, -1]) * half_step(n, pieces, method, rate)


def chain_half(beta: ArrayLike, n: int, pieces: int, method: EulerMethod, rate: float = 1.0) -> ComplexArray:
    """Unit-edge polygons (..., K, n + 1) of the chain half of signed turning beta
    (theta_1 = 0, curvature 0 at its start, the curve starting at 0 along +x), piece k
    stepping by rate^k dtheta."""
    step = half_step(n, pieces, method, rate)
    return chain_polygons(n, pieces, 0.0, np.asarray(beta, dtype=float) * step, method, rate)


@lru_cache(maxsize=None)
def half_forms(n: int, pieces: int, method: EulerMethod, rate: float = 1.0) -> tuple[FloatArray, FloatArray]:
    """The chain half's edge directions per radian of turning (all K n edges) and the chord
    weights omega of its edges."""
    sigma = method.hermite_weights(n)[1]
    directions = chain_directions(n, pieces, 0.0, half_step(n, pieces, method, rate), sigma, rate).ravel()
    return directions, np.tile(method.hermite_weights(n)[2], pieces)


def chain_half_end(beta: ArrayLike, n: int, pieces: int, method: EulerMethod, rate: float = 1.0) -> ComplexArray:
    """h(beta) of the chain half: its curve's end minus start, sum_i omega_i exp(i phi_i)
    over its edges (vectorised over beta, no polygon built)."""
    directions, omega = half_forms(n, pieces, method, rate)
    phi = np.asarray(beta, dtype=float)[..., None] * directions
    return (np.cos(phi) @ omega) + 1j * (np.sin(phi) @ omega)
