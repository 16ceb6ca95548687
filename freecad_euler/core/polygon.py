"""Euler polygons (Definition 1.1) and the two half-fillet polygons of §2.

An Euler polygon P_0 ... P_n has equal edges l and signed turning angles
theta_i = theta_1 + (i - 1) dtheta, i = 1 ... n - 1.  Edge i points along R(phi_i) T with
phi_0 = 0 and phi_i = theta_1 + ... + theta_i = i theta_1 + i (i - 1) / 2 dtheta.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

BEZIER = "bezier"
BSPLINE = "bspline"
METHODS = (BEZIER, BSPLINE)


@lru_cache(maxsize=None)
def _direction_coefficients(n: int) -> tuple[FloatArray, FloatArray]:
    """i and i (i - 1) / 2 for i = 0 ... n - 1."""
    i = np.arange(n, dtype=float)
    tri = 0.5 * i * (i - 1.0)
    i.setflags(write=False)
    tri.setflags(write=False)
    return i, tri


def edge_directions(n: int, theta1: ArrayLike, dtheta: ArrayLike) -> FloatArray:
    """phi_i = i theta_1 + i (i - 1) / 2 dtheta for i = 0 ... n - 1, broadcast over inputs."""
    i, tri = _direction_coefficients(n)
    phi = tri * np.asarray(dtheta, dtype=float)[..., None]
    if np.any(theta1):
        phi = phi + i * np.asarray(theta1, dtype=float)[..., None]
    return phi


def polygon_from_directions(phi: ArrayLike) -> NDArray[np.complex128]:
    """Unit-edge polygon from the origin along +x with edge directions phi, as complex
    points x + iy: (..., n + 1)."""
    phi = np.asarray(phi, dtype=float)
    steps = np.empty(phi.shape, dtype=complex)
    steps.real = np.cos(phi)
    steps.imag = np.sin(phi)
    points = np.zeros(phi.shape[:-1] + (phi.shape[-1] + 1,), dtype=complex)
    np.cumsum(steps, axis=-1, out=points[..., 1:])
    return points


def as_xy(points: ArrayLike) -> FloatArray:
    """Complex points as a (..., 2) real array."""
    points = np.asarray(points)
    return np.stack([points.real, points.imag], axis=-1)


def euler_polygon(
    n: int,
    dtheta: float,
    *,
    theta1: float = 0.0,
    edge: float = 1.0,
    start: ArrayLike = (0.0, 0.0),
    direction: ArrayLike = (1.0, 0.0),
) -> FloatArray:
    """The planar Euler polygon P_0 ... P_n of Definition 1.1 (eq. 4), as (n + 1, 2).

    P_0 = start, P_(k+1) = P_k + edge R(phi_k) T with T = direction / |direction|.
    """
    if n < 1:
        raise ValueError("an Euler polygon needs n >= 1 edges")
    t = np.asarray(direction, dtype=float)
    local = edge * polygon_from_directions(edge_directions(n, theta1, dtheta)) * complex(*t) / np.hypot(*t)
    return np.asarray(start, dtype=float) + as_xy(local)


def half_dtheta(alpha: ArrayLike, n: int, method: str) -> FloatArray:
    """Turning-angle step of a half fillet turning by alpha / 2.

    Bézier (eq. 3): dtheta = alpha / ((n - 1)(n - 2)).  B-spline (eq. 12): alpha / (n - 2)^2.
    """
    alpha = np.asarray(alpha, dtype=float)
    if method == BEZIER:
        return alpha / ((n - 1) * (n - 2))
    return alpha / (n - 2) ** 2


def half_polygon(alpha: ArrayLike, n: int, method: str) -> NDArray[np.complex128]:
    """Unit-edge half-fillet polygon P_0 ... P_n (theta_1 = 0) from the origin along +x,
    as complex points (..., n + 1)."""
    return polygon_from_directions(edge_directions(n, 0.0, half_dtheta(alpha, n, method)))


def half_end_points(polygon: NDArray[np.complex128], method: str) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """The curve's end points P_S, P_E on a half-fillet polygon.

    Bézier: P_S = P_0, P_E = P_n.  B-spline (eqs. 9, 14): P_S = P_1,
    P_E = (P_(n-2) + 4 P_(n-1) + P_n) / 6.
    """
    if method == BEZIER:
        return polygon[..., 0], polygon[..., -1]
    end = (polygon[..., -3] + 4.0 * polygon[..., -2] + polygon[..., -1]) / 6.0
    return polygon[..., 1], end


def bisector_mirror(z: ArrayLike, corner: ArrayLike, alpha: ArrayLike) -> NDArray[np.complex128]:
    """Mirror image of canonical points z in the bisector of a corner turning alpha.

    Canonical frame: P_S at the origin, T_S along +x, the corner B = (L_S, 0).  The bisector
    is the line through B with direction w = i exp(i alpha / 2), so
    z' = B + w^2 conj(z - B) with w^2 = -exp(i alpha).
    """
    return corner + -np.exp(1j * np.asarray(alpha)) * np.conj(np.asarray(z) - corner)
