"""Curvature and arc length from derivatives.

Planar curves: signed curvature k = (x'y'' - y'x'') / |P'|^3.  Space curves: unsigned
curvature k = |P' x P''| / |P'|^3.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def curvature(d1: ArrayLike, d2: ArrayLike) -> FloatArray:
    """Curvature from first and second derivatives (rows): signed in 2D, unsigned in 3D."""
    d1 = np.asarray(d1, dtype=float)
    d2 = np.asarray(d2, dtype=float)
    speed = np.linalg.norm(d1, axis=-1)
    if d1.shape[-1] == 2:
        num = d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]
    else:
        num = np.linalg.norm(np.cross(d1, d2), axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(speed > 0.0, num / speed**3, 0.0)


_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(24)


def integrate(function, breaks: ArrayLike, pieces: int = 4) -> float:
    """Composite 24-point Gauss-Legendre integral of a vectorised function over breaks."""
    breaks = np.asarray(breaks, dtype=float)
    edges = np.concatenate(
        [np.linspace(a, b, pieces + 1)[:-1] for a, b in zip(breaks[:-1], breaks[1:])] + [breaks[-1:]]
    )
    a, b = edges[:-1, None], edges[1:, None]
    t = 0.5 * (a + b) + 0.5 * (b - a) * _GAUSS_NODES
    values = np.asarray(function(t.ravel())).reshape(t.shape)
    return float((0.5 * (b - a) * values * _GAUSS_WEIGHTS).sum())
