"""The surfaces swept along one outline edge: the round, the wall, the cap's boundary
(method §5.2-§5.4).

**The round is exact as a tensor product.**  Let P(u) be the outline edge, N(u) its unit normal
into the material (``outline``, eq. 29), z the pad's direction, and let the section
(``section.RoundSection``, eq. 30) be C(s) = sum_j B_j(s) (d_j, e_j) with its B-spline basis B_j,
z_j = corner + sense e_j.  The round is the section standing on the edge, normal to it (eq. 32):

  S(u, s) = P(u) + d(s) N(u) + z(s) z,   d(s) = sum_j B_j(s) d_j,  z(s) = sum_j B_j(s) z_j.

Because sum_j B_j(s) = 1,  P(u) = sum_j B_j(s) P(u), and so

  S(u, s) = sum_j B_j(s) Q_j(u),   Q_j(u) = P(u) + d_j N(u) + z_j z:            (eq. 33)

the round is the tensor-product surface whose pole rows are the curves Q_j, the offsets of the
edge by d_j lifted to z_j.  Along a line N is constant and Q_j is the line moved by d_j N:
S is the extrusion of the section, a B-spline of degrees (1, p).  Along an arc of a circle of
centre c and signed curvature kappa = +-1/R, P(u) - c = R e(u) and N = -kappa R e(u), so
Q_j(u) = c + (1 - kappa d_j)(P(u) - c) + z_j z (eq. 34): every row is the arc scaled about its
centre, on the arc's own rational poles with the same weights, and S is the NURBS surface of
revolution of the section about the circle's axis (exact).  Along a polynomial B-spline edge N is
fitted once on a common knot vector (``normal_fit``), which gives rows on one knot vector within
across |Ñ - N| of (eq. 33): eqs. 35-36.

**G2 to the wall and to the cap, exactly, for every edge kind** (§5.4).  The section's first three
poles lie on the wall (d_0 = d_1 = d_2 = 0) and its last three on the cap (e = 0), from its zero
end curvature (``section``, eq. 31).  So the rows Q_0, Q_1, Q_2 are exactly the edge lifted to z_0, z_1, z_2
(whatever Ñ is): at s = s_0, S = P + z_0 z, S_s is along z, S_ss is along z and S_us = 0 (eq. 37);
the wall W(u, z) = P(u) + z z has the same point, tangent plane (normal -N, horizontal), the
same S_uu = P'' and zero second derivatives in z: both second fundamental forms are
diag(P''.n / |P'|^2, 0) = diag(-kappa, 0) in the same first fundamental form (eq. 38), so every
normal curvature matches.  At the cap end the rows Q_(m-2), Q_(m-1), Q_m all lie in the cap's
plane z = corner: S_s, S_ss and S_us are horizontal, the normal is z and the second fundamental
form is 0, as the plane's.  The seams between the rounds of neighbouring edges are as continuous
as the outline's joint (eq. 39).

The wall is the edge extruded between two heights (degree 1 in z); the cap's boundary is the
last row Q_m (the edge's offset by across, in the cap's plane).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
from numpy.typing import NDArray

from .normal_fit import fit_normal
from .outline import EdgeKind, OutlineEdge
from .section import RoundSection
from .splines import Patch, Spline

FloatArray = NDArray[np.float64]


@dataclass(slots=True, eq=False)
class EdgeSweep:
    """What the rows of an edge are made of: its curve (for a curved edge on the fitted knots),
    the fitted normal Ñ (curved edges only) and the fit's largest |Ñ - N| (0: exact)."""

    edge: OutlineEdge
    base: Spline
    normal: Optional[Spline] = None
    error: float = 0.0

    def rows(self, d: NDArray, z: NDArray) -> FloatArray:
        """The poles (m_u, len(d), 3) of the rows Q_j(u) = P(u) + d_j N(u) + z_j z on the base's
        knots (eq. 33; along an arc eq. 34, along a curve the fitted rows of eq. 35), all at once."""
        base, kind = self.base, self.edge.kind
        d = np.asarray(d, dtype=float)
        if kind == EdgeKind.LINE:
            normal = self.edge.frames(np.array(base.domain[:1]))[1][0]
            planar = base.poles[:, None, :] + d[None, :, None] * normal
        elif kind == EdgeKind.ARC:
            kappa = float(self.edge.frames(np.array(base.domain[:1]))[2][0])
            center = self.edge.center
            planar = center + (1.0 - kappa * d)[None, :, None] * (base.poles - center)[:, None, :]
        else:
            planar = base.poles[:, None, :] + d[None, :, None] * self.normal.poles[:, None, :]
        heights = np.broadcast_to(np.asarray(z, dtype=float), d.shape)
        return np.concatenate([planar, np.broadcast_to(heights[None, :, None], planar.shape[:2] + (1,))], axis=2)

    def row(self, d: float, z: float) -> Spline:
        """One row Q(u) as a 3D spline on the base's knots."""
        return Spline(self.base.degree, self.base.knots, self.rows(np.array([d]), np.array([z]))[:, 0],
                      self.base.weights)

    def section_at_start(self, section: RoundSection, corner: float, sense: float) -> Spline:
        """The round's section standing at the edge's start, as a 3D curve: the poles Q_j(u_0).
        The round along a line is its extrusion along the line, along an arc its revolution about
        the circle's axis (eqs. 33-34)."""
        poles = self.rows(section.curve.poles[:, 0], section.heights(corner, sense))[0]
        return Spline(section.curve.degree, section.curve.knots, poles)


def edge_sweep(edge: OutlineEdge, tolerance: float, cache: Optional[dict] = None) -> EdgeSweep:
    """The EdgeSweep of an edge; a curved edge's normal fitted within ``tolerance`` (|Ñ - N|),
    once for congruent edges sharing the ``cache`` (``normal_fit.fit_normal``)."""
    if edge.kind != EdgeKind.CURVE:
        return EdgeSweep(edge, edge.curve)
    fit = fit_normal(edge.curve, tolerance, cache)
    return EdgeSweep(edge, fit.curve, fit.normal, fit.error)


def round_patch(sweep: EdgeSweep, section: RoundSection, corner: float, sense: float) -> Patch:
    """The round along the edge (eq. 33): u along the edge, s along the section from the wall to the
    cap; the cap at height ``corner``, sense +1 for a top round (the material below), -1 for a
    bottom round."""
    poles = sweep.rows(section.curve.poles[:, 0], section.heights(corner, sense))
    weights = None if sweep.base.weights is None else np.repeat(sweep.base.weights[:, None], poles.shape[1], axis=1)
    return Patch(sweep.base.degree, sweep.base.knots, section.curve.degree, section.curve.knots, poles, weights)


def wall_patch(sweep: EdgeSweep, low: float, high: float) -> Patch:
    """The wall: the edge extruded from z = low to z = high (degree 1 in s, s = z)."""
    poles = sweep.rows(np.zeros(2), np.array([low, high]))
    weights = None if sweep.base.weights is None else np.repeat(sweep.base.weights[:, None], 2, axis=1)
    return Patch(sweep.base.degree, sweep.base.knots, 1, np.array([low, low, high, high]), poles, weights)
