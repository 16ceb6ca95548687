"""The fairness metrics of a curve made of Bézier pieces: its bending energy and its
largest curvature (docs/method.md §6).

The bending energy E = integral of kappa^2 ds is, on a piece P(t), t in [0, 1],

    E = integral |P' x P''|^2 / |P'|^5 dt,

computed by composite Gauss-Legendre quadrature (Golub & Welsch 1969), QUADRATURE nodes on
each of SUBINTERVALS equal parts of every piece (the rule of curves.curvature.integrate), on
the pieces' exact derivatives; the largest curvature kappa_max = max |P' x P''| / |P'|^3 is
taken at the quadrature nodes and both ends of every piece.  A solver measures its
candidates in the frame of the unit chord, where E times the chord and kappa_max times the
chord are free of the data's scale, position and orientation.  The nodes are fixed, so the
figures are a function of the curve alone.

>>> import numpy as np
>>> quarter = np.array([[1.0, 0.0], [1.0, 0.5522847498], [0.5522847498, 1.0], [0.0, 1.0]])
>>> measured = curve_metrics([[quarter]])       # nearly a quarter of the unit circle
>>> round(float(measured.energy[0]), 4), round(float(measured.kappa_max[0]), 4), round(float(measured.length[0]), 4)
(1.5706, 1.008, 1.571)
"""
from __future__ import annotations

from functools import lru_cache
from typing import NamedTuple, Optional, Sequence

import numpy as np
from numpy.typing import NDArray

from ..curves.bezier import bernstein_basis, bezier_derivative
from .batch import Curve, batched

FloatArray = NDArray[np.float64]

#: Gauss-Legendre nodes per sub-interval, and sub-intervals per piece.
QUADRATURE = 24
SUBINTERVALS = 4


@lru_cache(maxsize=None)
def _rule(degree: int) -> tuple[FloatArray, FloatArray, FloatArray, NDArray[np.bool_]]:
    """Weights of the quadrature nodes on [0, 1]; the Bernstein bases of degrees degree - 1,
    degree - 2 at 0, the nodes and 1 (in order); which of those are nodes."""
    x, w = np.polynomial.legendre.leggauss(QUADRATURE)
    starts = np.arange(SUBINTERVALS) / SUBINTERVALS
    nodes = (starts[:, None] + 0.5 * (x + 1.0) / SUBINTERVALS).ravel()
    t = np.concatenate([[0.0], nodes, [1.0]])
    first = bernstein_basis(degree - 1, t)
    second = bernstein_basis(degree - 2, t) if degree >= 2 else np.zeros((len(t), 1))
    weights = np.tile(0.5 * w / SUBINTERVALS, SUBINTERVALS)
    inner = np.ones(len(t), dtype=bool)
    inner[[0, -1]] = False
    for array in (weights, first, second, inner):
        array.setflags(write=False)
    return weights, first, second, inner


def piece_curvature(poles: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Curvature (signed in the plane, unsigned in space) of each Bézier piece of a stack
    (K, m + 1, d) at 0, the quadrature nodes and 1, in order; the integrand kappa^2 |P'| and
    the speed |P'| there."""
    degree = poles.shape[-2] - 1
    _, first, second, _ = _rule(degree)
    d1 = first @ bezier_derivative(poles, 1)
    d2 = second @ bezier_derivative(poles, 2) if degree >= 2 else np.zeros_like(d1)
    if poles.shape[-1] == 2:
        cross = d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]
    else:
        cross = np.linalg.norm(np.cross(d1, d2), axis=-1)
    speed = np.linalg.norm(d1, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        kappa = np.where(speed > 0.0, cross / speed ** 3, 0.0)
        density = np.where(speed > 0.0, kappa * kappa * speed, 0.0)
    return kappa, density, speed


class CurveMetrics(NamedTuple):
    """Per curve: the bending energy integral kappa^2 ds, kappa_max, the length and (where
    asked) the curvature samples in path order."""

    energy: FloatArray
    kappa_max: FloatArray
    length: FloatArray
    samples: Optional[list[FloatArray]] = None


def curve_metrics(curves: Sequence[Curve], samples: bool = False) -> CurveMetrics:
    """Per curve (a sequence of Bézier pieces in path order): the bending energy and the
    length (summed over its pieces), kappa_max (the largest of its pieces'); pieces of one
    shape are measured in one batch.  samples: also each curve's curvature at the ends and
    nodes of its pieces, in path order (a list of arrays)."""
    def measured(poles: FloatArray) -> FloatArray:
        weights, _, _, inner = _rule(poles.shape[-2] - 1)
        kappa, density, speed = piece_curvature(poles)
        return np.concatenate([(density[:, inner] @ weights)[:, None], np.abs(kappa).max(axis=1)[:, None],
                               (speed[:, inner] @ weights)[:, None], kappa], axis=1)

    metrics = batched(curves, measured)
    energy = np.array([sum(float(m[0]) for m in curve) for curve in metrics])
    peak = np.array([max((float(m[1]) for m in curve), default=0.0) for curve in metrics])
    length = np.array([sum(float(m[2]) for m in curve) for curve in metrics])
    if not samples:
        return CurveMetrics(energy, peak, length)
    return CurveMetrics(energy, peak, length,
                        [np.concatenate([m[3:] for m in curve]) if len(curve) else np.zeros(0) for curve in metrics])
