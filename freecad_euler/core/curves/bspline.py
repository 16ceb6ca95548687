"""B-spline curves with arbitrary knot vectors: basis, points, derivatives, knot insertion.

A B-spline of degree p with control points P_0 ... P_(m-1) and knots u_0 ... u_(m+p) is
P(t) = sum_i P_i N_(i,p)(t) on [u_p, u_m].  Uniform B-splines have u_j = j; the clamped
form has its end knots repeated p + 1 times and interpolates its end control points.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def uniform_knots(n_poles: int, degree: int = 3) -> FloatArray:
    """Knots u_j = j, j = 0 ... n_poles + degree (Definition 1.2)."""
    return np.arange(n_poles + degree + 1, dtype=float)


def bspline_basis(knots: ArrayLike, degree: int, t: ArrayLike) -> FloatArray:
    """Matrix of N_(i,p)(t_j) (Cox-de Boor), shape (len(t), n_poles).

    t is clipped to the domain [u_p, u_m]; the last span is closed on the right.
    """
    knots = np.asarray(knots, dtype=float)
    t = np.atleast_1d(np.asarray(t, dtype=float))
    n_poles = len(knots) - degree - 1
    t = np.clip(t, knots[degree], knots[n_poles])
    span = np.searchsorted(knots, t, side="right") - 1
    span = np.clip(span, degree, n_poles - 1)
    while True:  # skip zero-length spans at the right end of the domain
        empty = knots[span + 1] <= knots[span]
        if not empty.any():
            break
        span = np.where(empty, span - 1, span)
    values = np.zeros((len(t), degree + 1))
    values[:, 0] = 1.0
    left = np.zeros((len(t), degree + 1))
    right = np.zeros((len(t), degree + 1))
    for j in range(1, degree + 1):
        left[:, j] = t - knots[span + 1 - j]
        right[:, j] = knots[span + j] - t
        saved = np.zeros(len(t))
        for r in range(j):
            temp = values[:, r] / (right[:, r + 1] + left[:, j - r])
            values[:, r] = saved + right[:, r + 1] * temp
            saved = left[:, j - r] * temp
        values[:, j] = saved
    basis = np.zeros((len(t), n_poles))
    rows = np.arange(len(t))[:, None]
    basis[rows, span[:, None] - degree + np.arange(degree + 1)] = values
    return basis


def bspline_points(poles: ArrayLike, knots: ArrayLike, degree: int, t: ArrayLike) -> FloatArray:
    """Points P(t) of the B-spline."""
    return bspline_basis(knots, degree, t) @ np.asarray(poles, dtype=float)


def bspline_derivative(
    poles: ArrayLike, knots: ArrayLike, degree: int
) -> tuple[FloatArray, FloatArray, int]:
    """The derivative curve: poles p (P_(i+1) - P_i) / (u_(i+p+1) - u_(i+1)), inner knots."""
    poles = np.asarray(poles, dtype=float)
    knots = np.asarray(knots, dtype=float)
    span = knots[degree + 1 : len(poles) + degree] - knots[1 : len(poles)]
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(span > 0, degree / np.where(span > 0, span, 1.0), 0.0)
    return np.diff(poles, axis=0) * scale[:, None], knots[1:-1], degree - 1


def bspline_derivatives(
    poles: ArrayLike, knots: ArrayLike, degree: int, t: ArrayLike, order: int = 2
) -> list[FloatArray]:
    """[P(t), P'(t), ..., P^(order)(t)] at the parameters t."""
    poles = np.asarray(poles, dtype=float)
    knots = np.asarray(knots, dtype=float)
    out = [bspline_points(poles, knots, degree, t)]
    for _ in range(order):
        if degree == 0:
            out.append(np.zeros_like(out[0]))
            continue
        poles, knots, degree = bspline_derivative(poles, knots, degree)
        out.append(bspline_points(poles, knots, degree, t))
    return out


def insert_knot(poles: FloatArray, knots: FloatArray, degree: int, u: float) -> tuple[FloatArray, FloatArray]:
    """Boehm's insertion of the knot u (present s times already) once; poles may carry trailing axes."""
    k = int(np.searchsorted(knots, u, side="right") - 1)
    s = int(np.count_nonzero(knots == u))
    new = np.empty((len(poles) + 1,) + poles.shape[1:])
    new[: k - degree + 1] = poles[: k - degree + 1]
    new[k - s + 1 :] = poles[k - s :]
    for i in range(k - degree + 1, k - s + 1):
        a = (u - knots[i]) / (knots[i + degree] - knots[i])
        new[i] = (1.0 - a) * poles[i - 1] + a * poles[i]
    return new, np.insert(knots, k + 1, u)


@lru_cache(maxsize=None)
def clamping_map(n_poles: int, degree: int) -> tuple[FloatArray, FloatArray]:
    """Linear map from uniform to clamped poles, and the clamped knots (domain from 0)."""
    matrix = np.eye(n_poles)
    knots = uniform_knots(n_poles, degree)
    start, end = float(degree), float(n_poles)
    for u in (start, end):
        for _ in range(degree - 1):
            matrix, knots = insert_knot(matrix, knots, degree, u)
    matrix = matrix[degree - 1 : len(matrix) - (degree - 1)]
    inner = knots[(knots > start) & (knots < end)]
    clamped = np.concatenate([np.full(degree + 1, start), inner, np.full(degree + 1, end)]) - start
    matrix.setflags(write=False)
    clamped.setflags(write=False)
    return matrix, clamped


def clamp_uniform(poles: ArrayLike, degree: int = 3) -> tuple[FloatArray, FloatArray]:
    """Exact clamped form (knot insertion) of a uniform B-spline on its domain [p, m].

    poles: (..., m, d).  Returns the clamped poles (same shape) and knots
    [0]*(p+1), 1, ..., m-p-1, [m-p]*(p+1): the same curve, reparametrised by t - p.
    """
    poles = np.asarray(poles, dtype=float)
    matrix, knots = clamping_map(poles.shape[-2], degree)
    return np.einsum("ij,...jd->...id", matrix, poles), knots


def uniform_bezier_spans(poles: ArrayLike, degree: int = 3) -> FloatArray:
    """Bézier control points of each span of a uniform B-spline.

    Each span's p + 1 poles map to its Bézier points by the clamping map of a one-span
    uniform B-spline.  poles: (..., m, d) -> (..., m - p, p + 1, d)."""
    poles = np.asarray(poles, dtype=float)
    m = poles.shape[-2]
    windows = np.stack([poles[..., j : j + degree + 1, :] for j in range(m - degree)], axis=-3)
    return np.einsum("ij,...sjd->...sid", clamping_map(degree + 1, degree)[0], windows)
