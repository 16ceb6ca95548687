"""Euler polygons (Definition 1.1) and the bounds of their size n.

An Euler polygon P_0 ... P_n has equal edges l and signed turning angles
theta_i = theta_1 + (i - 1) dtheta, i = 1 ... n - 1.  Edge i points along R(phi_i) T with
phi_0 = 0 and phi_i = theta_1 + ... + theta_i = i theta_1 + i (i - 1) / 2 dtheta.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import InputError

FloatArray = NDArray[np.float64]

#: Smallest Euler polygon size n accepted for a fixed n.
MIN_POLYGON_SIZE = 3
#: First n tried by the automatic choice (Algorithm 1).
FIRST_POLYGON_SIZE = 4
#: Largest n the solvers build (Bézier degree or B-spline half-polygon size).
MAX_POLYGON_SIZE = 60
#: The automatic choice's default search limit.
DEFAULT_MAX_POLYGON_SIZE = 20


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
        raise InputError(f"an Euler polygon needs n >= 1 edges, got {n}", argument="n")
    t = np.asarray(direction, dtype=float)
    local = edge * polygon_from_directions(edge_directions(n, theta1, dtheta)) * complex(*t) / np.hypot(*t)
    return np.asarray(start, dtype=float) + as_xy(local)


def bisector_mirror(z: ArrayLike, corner: ArrayLike, alpha: ArrayLike) -> NDArray[np.complex128]:
    """Mirror image of canonical points z in the bisector of a corner turning alpha.

    Canonical frame: P_S at the origin, T_S along +x, the corner B = (L_S, 0).  The bisector
    is the line through B with direction w = i exp(i alpha / 2), so
    z' = B + w^2 conj(z - B) with w^2 = -exp(i alpha).
    """
    return corner + -np.exp(1j * np.asarray(alpha)) * np.conj(np.asarray(z) - corner)
