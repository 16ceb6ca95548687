"""Bézier curves in Bernstein form: points, derivatives, degree arithmetic.

A Bézier curve of degree n is P(t) = sum_i P_i B_{i,n}(t), t in [0, 1], with
B_{i,n}(t) = C(n, i) t^i (1 - t)^(n - i).  Control points are the rows of a
(n + 1) x d array; batched helpers accept leading axes.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


@lru_cache(maxsize=None)
def binomials(n: int) -> FloatArray:
    """Row n of Pascal's triangle as floats: C(n, 0) ... C(n, n)."""
    row = np.ones(n + 1)
    for i in range(1, n + 1):
        row[i] = row[i - 1] * (n - i + 1) / i
    row.setflags(write=False)
    return row


def bernstein_basis(n: int, t: ArrayLike) -> FloatArray:
    """Matrix of B_{i,n}(t_j): shape (len(t), n + 1)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))[:, None]
    i = np.arange(n + 1)
    return binomials(n) * t**i * (1.0 - t) ** (n - i)


def bezier_points(poles: ArrayLike, t: ArrayLike) -> FloatArray:
    """Points P(t) of the Bézier curve with the given control points."""
    poles = np.asarray(poles, dtype=float)
    return bernstein_basis(len(poles) - 1, t) @ poles


def bezier_derivative(poles: ArrayLike, order: int = 1) -> FloatArray:
    """Control points of the order-th derivative: n (P_{i+1} - P_i), repeated."""
    poles = np.asarray(poles, dtype=float)
    for _ in range(order):
        n = poles.shape[-2] - 1
        poles = n * np.diff(poles, axis=-2)
    return poles


def elevate_degree(poles: ArrayLike, degree: int) -> FloatArray:
    """The same curve's control points at a higher degree (exact degree elevation, repeated):
    Q_i = i / (n + 1) P_(i-1) + (1 - i / (n + 1)) P_i, i = 0 ... n + 1."""
    poles = np.asarray(poles, dtype=float)
    while poles.shape[-2] - 1 < degree:
        n = poles.shape[-2] - 1
        w = (np.arange(n + 2, dtype=float) / (n + 1))[:, None]
        padded = np.zeros(poles.shape[:-2] + (n + 3, poles.shape[-1]))
        padded[..., 1:-1, :] = poles
        poles = w * padded[..., :-1, :] + (1.0 - w) * padded[..., 1:, :]
    return poles


def bezier_derivatives(poles: ArrayLike, t: ArrayLike, order: int = 2) -> list[FloatArray]:
    """[P(t), P'(t), ..., P^(order)(t)] at the parameters t."""
    poles = np.asarray(poles, dtype=float)
    out = []
    for k in range(order + 1):
        d = bezier_derivative(poles, k)
        out.append(bezier_points(d, t) if len(d) else np.zeros((np.size(t), poles.shape[1])))
    return out


def split_bezier(coefs: FloatArray, s: float = 0.5) -> tuple[FloatArray, FloatArray]:
    """de Casteljau subdivision at s along the last-but-one axis (or last for 1-D)."""
    work = np.array(coefs, dtype=float)
    axis = 0
    n = work.shape[axis] - 1
    left = np.empty_like(work)
    right = np.empty_like(work)
    left[0] = work[0]
    right[n] = work[n]
    for k in range(1, n + 1):
        work = (1.0 - s) * work[:-1] + s * work[1:]
        left[k] = work[0]
        right[n - k] = work[-1]
    return left, right


def bernstein_product(a: FloatArray, b: FloatArray) -> FloatArray:
    """Bernstein coefficients of the product of two scalar polynomials.

    (sum a_i B_{i,p})(sum b_j B_{j,q}) = sum_k c_k B_{k,p+q} with
    c_k = sum_{i+j=k} C(p,i) C(q,j) / C(p+q,k) a_i b_j.
    Leading axes of a and b broadcast.
    """
    p = a.shape[-1] - 1
    q = b.shape[-1] - 1
    sa = a * binomials(p)
    sb = b * binomials(q)
    shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1]) + (p + q + 1,)
    c = np.zeros(shape)
    for i in range(p + 1):
        c[..., i : i + q + 1] += sa[..., i : i + 1] * sb
    return c / binomials(p + q)


def bernstein_dot(a: FloatArray, b: FloatArray) -> FloatArray:
    """Bernstein coefficients of a . b for vector polynomials (..., k, d) of any dimension d."""
    return sum(bernstein_product(a[..., k], b[..., k]) for k in range(a.shape[-1]))


def bernstein_cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """Bernstein coefficients of a x b: the scalar a_x b_y - a_y b_x for planar vector
    polynomials (..., k, 2), the vector (..., k, 3) for space ones."""
    def component(j: int, k: int) -> FloatArray:
        return bernstein_product(a[..., j], b[..., k]) - bernstein_product(a[..., k], b[..., j])

    if a.shape[-1] == 2:
        return component(0, 1)
    return np.stack([component(1, 2), component(2, 0), component(0, 1)], axis=-1)
