"""B-spline curve and tensor-product surface records of the swept solids, with their evaluation.

A ``Spline`` is a clamped B-spline curve of degree p, knots u_0 ... u_(m+p) (full vector, ends
repeated p + 1 times), poles P_0 ... P_(m-1) and optional weights w_i (rational, NURBS):

  C(t) = sum_i w_i P_i N_(i,p)(t) / sum_i w_i N_(i,p)(t).

A ``Patch`` is the tensor product S(u, s) = sum_i sum_j w_ij P_ij N_i(u) M_j(s) / sum w_ij N_i M_j:
poles (m_u, m_s, 3), weights (m_u, m_s) or None.  These are exactly what OpenCASCADE's
``Geom_BSplineCurve`` / ``Geom_BSplineSurface`` hold, so the App layer writes them unchanged.
Derivatives of a rational record are those of its homogeneous form, divided out by the
quotient rule (``rational_derivatives``).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..curves.bezier import bezier_derivatives
from ..curves.bspline import bspline_basis, bspline_derivatives, insert_knot
from ..errors import InputError

FloatArray = NDArray[np.float64]


@lru_cache(maxsize=None)
def gauss_legendre(count: int) -> tuple[FloatArray, FloatArray]:
    """Gauss-Legendre nodes and weights on [-1, 1] (computed once per count; read-only)."""
    nodes, weights = np.polynomial.legendre.leggauss(count)
    nodes.setflags(write=False)
    weights.setflags(write=False)
    return nodes, weights


def basis_derivatives(knots: FloatArray, degree: int, t: ArrayLike, order: int) -> list[FloatArray]:
    """[N(t), N'(t), ..., N^(order)(t)]: the basis functions and their derivatives, each
    (len(t), n_poles): the derivatives of the B-spline whose poles are the identity."""
    n_poles = len(knots) - degree - 1
    return bspline_derivatives(np.eye(n_poles), knots, degree, t, order)


def rational_derivatives(homogeneous: Sequence[FloatArray]) -> list[FloatArray]:
    """Derivatives of C = A / w from those of the homogeneous curve (A, w) (last column w),
    up to order 2: C = A / w, C' = (A' - w' C) / w, C'' = (A'' - 2 w' C' - w'' C) / w."""
    h = [np.asarray(d, dtype=float) for d in homogeneous]
    w = [d[..., -1:] for d in h]
    a = [d[..., :-1] for d in h]
    out = [a[0] / w[0]]
    if len(h) > 1:
        out.append((a[1] - w[1] * out[0]) / w[0])
    if len(h) > 2:
        out.append((a[2] - 2.0 * w[1] * out[1] - w[2] * out[0]) / w[0])
    return out


@dataclass(slots=True, eq=False)
class Spline:
    """A clamped (possibly rational) B-spline curve; see the module docstring."""

    degree: int
    knots: FloatArray
    poles: FloatArray
    weights: Optional[FloatArray] = None

    @property
    def domain(self) -> tuple[float, float]:
        return float(self.knots[self.degree]), float(self.knots[-self.degree - 1])

    @property
    def breaks(self) -> FloatArray:
        """The distinct knots: the ends of the polynomial (or rational) pieces."""
        return np.unique(self.knots)

    def homogeneous(self) -> FloatArray:
        """Poles (w P, w) of the homogeneous form (weights 1 for a polynomial curve)."""
        w = np.ones(len(self.poles)) if self.weights is None else self.weights
        return np.hstack([self.poles * w[:, None], w[:, None]])

    def derivatives(self, t: ArrayLike, order: int = 2) -> list[FloatArray]:
        """[C(t), C'(t), ..., C^(order)(t)] (order <= 2 for a rational curve).  One polynomial
        span is evaluated in Bernstein form (the same curve: the clamped knots of one span make
        the poles its Bézier points), the derivatives scaled by the span's length."""
        if self.weights is None and len(self.poles) == self.degree + 1:
            lo, hi = self.domain
            u = (np.atleast_1d(np.asarray(t, dtype=float)) - lo) / (hi - lo)
            return [d / (hi - lo) ** k for k, d in enumerate(bezier_derivatives(self.poles, u, order))]
        if self.weights is None:
            return bspline_derivatives(self.poles, self.knots, self.degree, t, order)
        return rational_derivatives(bspline_derivatives(self.homogeneous(), self.knots, self.degree, t, order))

    def points(self, t: ArrayLike) -> FloatArray:
        return self.derivatives(t, 0)[0]

    def reversed(self) -> "Spline":
        """The same curve run backwards on the same domain: t -> a + b - t."""
        lo, hi = self.domain
        weights = None if self.weights is None else self.weights[::-1].copy()
        return Spline(self.degree, (lo + hi) - self.knots[::-1], self.poles[::-1].copy(), weights)

    def refined(self, new_knots: ArrayLike) -> "Spline":
        """The same curve with the knots ``new_knots`` inserted (Boehm, exact; polynomial or rational)."""
        poles = self.homogeneous() if self.weights is not None else self.poles
        knots = self.knots
        for u in np.asarray(new_knots, dtype=float):
            poles, knots = insert_knot(poles, knots, self.degree, float(u))
        if self.weights is None:
            return Spline(self.degree, knots, poles)
        return Spline(self.degree, knots, poles[:, :-1] / poles[:, -1:], poles[:, -1].copy())

    def split(self, at: float) -> tuple["Spline", "Spline"]:
        """The curve cut at the inner parameter ``at`` into two clamped curves (``at`` inserted to
        multiplicity p + 1: the first k poles end the left piece, the rest start the right one)."""
        p = self.degree
        whole = self.refined([at] * (p + 1 - int(np.count_nonzero(self.knots == at))))
        k = int(np.searchsorted(whole.knots, at, side="left"))
        weights = (None, None) if whole.weights is None else (whole.weights[:k].copy(), whole.weights[k:].copy())
        left = Spline(p, np.concatenate([whole.knots[:k], [at] * (p + 1)]), whole.poles[:k].copy(), weights[0])
        right = Spline(p, np.concatenate([[at] * (p + 1), whole.knots[k + p + 1:]]), whole.poles[k:].copy(), weights[1])
        return left, right


def bezier_spline(poles: ArrayLike) -> Spline:
    """A Bézier curve as the one-span clamped B-spline on [0, 1]."""
    poles = np.asarray(poles, dtype=float)
    degree = len(poles) - 1
    return Spline(degree, np.array([0.0] * (degree + 1) + [1.0] * (degree + 1)), poles.copy())


def elevated(curve: Spline, degree: int, added: int = 0) -> Spline:
    """The polynomial curve at a degree p' >= p on its knots with every inner multiplicity m raised
    to min(m + p' - p + added, p' - 1): the curve is C^(p-m) at the knot, so it lies in that space
    (for added >= 0 and m <= p - 1) and the least-squares fit of its points at p' + 1
    Gauss-Legendre nodes per span gives its poles there exactly, to rounding (the system is
    consistent and of full rank).  ``added`` > 0 leaves room for curves one order less smooth
    than this one on the same knots (``normal_fit``, method §5.3)."""
    extra = degree - curve.degree
    if extra == 0 and added == 0:
        return curve
    values, counts = np.unique(curve.knots, return_counts=True)
    counts[1:-1] = np.minimum(counts[1:-1] + extra + added, degree - 1)
    counts[[0, -1]] = degree + 1
    knots = np.repeat(values, counts)
    nodes = gauss_legendre(degree + 1)[0]
    a, b = values[:-1, None], values[1:, None]
    t = (0.5 * (a + b) + 0.5 * (b - a) * nodes).ravel()
    poles = np.linalg.lstsq(bspline_basis(knots, degree, t), curve.points(t), rcond=None)[0]
    poles[0], poles[-1] = curve.poles[0], curve.poles[-1]
    return Spline(degree, knots, poles)


def joined(curves: Sequence[Spline]) -> Spline:
    """Polynomial curves joined end to end -> one clamped B-spline: each raised to the highest
    degree p (``elevated``; exact), laid one after the other in the parameter, each joint a knot of
    multiplicity p (C0 in the parameter: the curve is the same; ``smooth_joints`` makes the
    tangent-continuous joints C1)."""
    degree = max(c.degree for c in curves)
    raised = [c if c.degree == degree else elevated(c, degree) for c in curves]
    knots = [raised[0].knots[:-1]]
    poles = [raised[0].poles]
    end = float(raised[0].knots[-1])
    for curve in raised[1:]:
        shifted = curve.knots - curve.knots[0] + end
        knots.append(shifted[degree + 1:-1])
        poles.append(curve.poles[1:])
        end = float(shifted[-1])
    knots.append([end])
    return Spline(degree, np.concatenate(knots), np.vstack(poles))


def fillet_spline(pieces: Sequence) -> Spline:
    """A fillet's pieces (core ``Segment`` records: one cubic B-spline, or Bézier halves) as one
    clamped B-spline (the halves ``joined``: C0 in the parameter at their joint until
    ``smooth_joints``)."""
    if len(pieces) == 1 and pieces[0].knots is not None:
        (piece,) = pieces
        return Spline(piece.degree, np.asarray(piece.knots, dtype=float), np.array(piece.poles, dtype=float))
    return joined([bezier_spline(p.poles) for p in pieces])


def smooth_joints(spline: Spline, tolerance: float = 1e-9) -> Spline:
    """The same curve with every interior knot of full multiplicity p (a C0 joint in the
    parameter) where the tangent directions meet within ``tolerance`` rad (a G1 joint) made
    a knot of multiplicity p - 1 (C1): the knots after the joint are scaled about it so that the
    one-sided derivatives p (P_k - P_(k-1)) / (u - u_left) and p (P_(k+1) - P_k) / (u_right - u)
    are equal, which puts the joint pole P_k on the segment P_(k-1) P_(k+1) in the ratio of the
    spans, and the knot is then removed once by dropping P_k (the inverse of Boehm's insertion,
    which adds exactly that pole).  Polynomial curves only; OpenCASCADE's checks refuse
    C0-flagged curves and surfaces (the section's joint, method §5.1)."""
    knots, poles, p = spline.knots.copy(), spline.poles.copy(), spline.degree
    if spline.weights is not None or p < 2:
        return spline
    lo, hi = spline.domain
    while True:
        values, counts = np.unique(knots, return_counts=True)
        inner = [(u, c) for u, c in zip(values, counts) if lo < u < hi and c >= p]
        joint = next(((u, c) for u, c in inner if c == p), None)
        if joint is None:
            return Spline(p, knots, poles)
        u = joint[0]
        k = int(np.searchsorted(knots, u, side="left")) - 1    # pole k is the joint point
        left, right = poles[k] - poles[k - 1], poles[k + 1] - poles[k]
        lengths = float(np.linalg.norm(left) * np.linalg.norm(right))
        sine = abs(float(left[0] * right[1] - left[1] * right[0])) / lengths if len(left) == 2 else \
            float(np.linalg.norm(np.cross(left, right))) / lengths
        if float(left @ right) <= 0.0 or sine > tolerance:
            raise InputError(f"the curve has a sharp corner inside it (at its parameter {u!r}): round it first",
                             argument="profile")
        u_left, u_right = knots[k], knots[k + p + 1]
        scale = float(np.linalg.norm(right) * (u - u_left) / (np.linalg.norm(left) * (u_right - u)))
        knots = np.where(knots > u, u + (knots - u) * scale, knots)
        hi = float(knots[-1])
        poles = np.delete(poles, k, axis=0)
        knots = np.delete(knots, k + 1)


@dataclass(slots=True, eq=False)
class Patch:
    """A tensor-product (possibly rational) B-spline surface; see the module docstring."""

    degree_u: int
    knots_u: FloatArray
    degree_s: int
    knots_s: FloatArray
    poles: FloatArray
    weights: Optional[FloatArray] = None

    @property
    def domain(self) -> tuple[tuple[float, float], tuple[float, float]]:
        return ((float(self.knots_u[self.degree_u]), float(self.knots_u[-self.degree_u - 1])),
                (float(self.knots_s[self.degree_s]), float(self.knots_s[-self.degree_s - 1])))

    def derivatives(self, u: ArrayLike, s: ArrayLike, grid: bool = False) -> dict[str, FloatArray]:
        """S and its partial derivatives up to order 2 at the pairs (u_k, s_k), or with ``grid``
        on the grid u x s (rows u, flattened): {"S", "Su", "Ss", "Suu", "Sus", "Sss"}, each (k, 3)."""
        u = np.atleast_1d(np.asarray(u, dtype=float))
        s = np.atleast_1d(np.asarray(s, dtype=float))
        bu = basis_derivatives(self.knots_u, self.degree_u, u, 2)
        bs = basis_derivatives(self.knots_s, self.degree_s, s, 2)
        w = np.ones(self.poles.shape[:2]) if self.weights is None else self.weights
        h = np.concatenate([self.poles * w[..., None], w[..., None]], axis=-1)
        rule = "ki,lj,ijd->kld" if grid else "ki,kj,ijd->kd"
        terms = {(a, b): np.einsum(rule, bu[a], bs[b], h, optimize=True).reshape(-1, h.shape[-1])
                 for a in range(3) for b in range(3) if a + b <= 2}
        along_u = rational_derivatives([terms[0, 0], terms[1, 0], terms[2, 0]])
        along_s = rational_derivatives([terms[0, 0], terms[0, 1], terms[0, 2]])
        point = along_u[0]
        wgt = [terms[0, 0][:, -1:], terms[1, 0][:, -1:], terms[0, 1][:, -1:], terms[1, 1][:, -1:]]
        mixed = (terms[1, 1][:, :-1] - wgt[1] * along_s[1] - wgt[2] * along_u[1] - wgt[3] * point) / wgt[0]
        return {"S": point, "Su": along_u[1], "Ss": along_s[1], "Suu": along_u[2], "Sus": mixed,
                "Sss": along_s[2]}

    def points(self, u: ArrayLike, s: ArrayLike) -> FloatArray:
        return self.derivatives(u, s)["S"]
