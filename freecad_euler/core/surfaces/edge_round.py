"""The round of a straight edge between two planes: the dihedral section (``dihedral``) extruded
along the edge between two end planes, its boundary lines on the faces, its end curves, and the
exact change of volume.

The edge runs from V_0 along the unit direction t for a length L; the first face leaves it along
the unit leg a_1, the second along a_2 (both normal to t, pointing into the faces), at the wedge
angle theta = angle(a_1, a_2).  In the plane normal to the edge through V_0 the section
C(s) = sum_j B_j(s) c_j has the 3D poles c_j = V_0 + x_j e_1 + y_j e_2 with e_1 = a_1 and e_2 the
unit vector of a_2 - cos(theta) a_1 (its poles on the legs placed on them exactly: V_0 + x a_1,
V_0 + lambda a_2).

**The end planes cut an affine image of the section.**  The round is the extrusion
X(s, w) = C(s) + w t.  The plane through p with normal n meets the line c + w t at

  w(c) = n . (p - c) / (n . t),                                                  (E1)

affine in c; since sum_j B_j = 1, the plane's section is C(s) + w(C(s)) t = sum_j B_j(s) (c_j +
w(c_j) t): the same B-spline with every pole moved along t onto the plane (exact).  So the round
between the planes (n_0, p_0) and (n_1, p_1) is the ruled B-spline patch of degrees (p, 1) whose
two pole rows are those moved poles: every line s = const of it is the segment of the extrusion's
ruling between the planes.  Its boundaries s = s_0, s_1 are the lines where it leaves the faces
(the first and last poles moved), its boundaries w = 0, 1 the end sections.

**G2 to both faces, exactly.**  The first three poles c_0, c_1, c_2 lie on the first leg, so their
moved images lie in the first face's plane (the plane contains t): the patch's two pole rows start
with three poles in that plane.  At s = s_0 the derivatives X_s, X_ss, X_sw and X_w then lie in the
plane, X_ww = 0: the tangent plane is the face's and the second fundamental form is 0, the
plane's.  Likewise at s = s_1 with the second face.

**Exact volume.**  The region R of the section (``dihedral``: the area A and the first moment
M = int_R (c - V_0) dA, a vector in the normal plane) swept between the planes has the volume

  V = int_R (w_1(c) - w_0(c)) dA = A (w_1(V_0) - w_0(V_0)) - M . (n_1 / (n_1 . t) - n_0 / (n_0 . t))   (E2)

(w affine, so its mean over R is its value at the centroid).  A convex edge's round removes it,
a concave edge's adds it; for end planes normal to the edge at V_0 and V_0 + L t it is A L.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..errors import NoSolutionError
from .dihedral import DihedralSection
from .splines import Patch, Spline

FloatArray = NDArray[np.float64]

#: The round must run forward between its end planes by at least this times its setback at
#: every pole of its section (the end planes must not cross inside the round).
MIN_RUN = 1e-6


@dataclass(slots=True, eq=False)
class EndPlane:
    """A plane through ``point`` with the (unit) ``normal``: where a round ends."""

    point: FloatArray
    normal: FloatArray

    @staticmethod
    def of(point: ArrayLike, normal: ArrayLike) -> "EndPlane":
        normal = np.asarray(normal, dtype=float)
        return EndPlane(np.asarray(point, dtype=float), normal / np.linalg.norm(normal))


def wedge_angle(leg_1: FloatArray, leg_2: FloatArray) -> float:
    """The angle between two unit legs, in [0, pi]."""
    return math.atan2(float(np.linalg.norm(np.cross(leg_1, leg_2))), float(leg_1 @ leg_2))


@dataclass(slots=True, eq=False)
class StraightRound:
    """The round of one straight edge (module docstring); ``convex``: the round removes material
    (the wedge is the material's), else it adds it; ``ends`` the end planes at V_0 and at V_0 + L t;
    ``label`` names the edge in messages."""

    start: FloatArray
    direction: FloatArray
    length: float
    legs: tuple[FloatArray, FloatArray]
    section: DihedralSection
    convex: bool
    ends: tuple[EndPlane, EndPlane]
    label: str = ""

    def frame(self) -> tuple[FloatArray, FloatArray]:
        """(e_1, e_2): the section plane's axes in 3D."""
        a_1, a_2 = self.legs
        e_2 = a_2 - (a_2 @ a_1) * a_1
        return a_1, e_2 / np.linalg.norm(e_2)

    def plane_poles(self) -> FloatArray:
        """The section's poles c_j in 3D, in the plane normal to the edge through V_0 (the leg
        poles exactly on the legs)."""
        e_1, e_2 = self.frame()
        poles = self.section.curve.poles
        out = self.start + poles[:, :1] * e_1 + poles[:, 1:] * e_2
        first, last = self.section.leg_coordinates()
        out[:3] = self.start + first[:, None] * self.legs[0]
        out[-3:] = self.start + last[:, None] * self.legs[1]
        return out

    def runs(self, points: FloatArray, end: int) -> FloatArray:
        """w(c) of (E1) for points c and the end plane ``end`` (0: at V_0, 1: at V_0 + L t)."""
        plane = self.ends[end]
        return ((plane.point - points) @ plane.normal) / float(plane.normal @ self.direction)

    def end_poles(self, end: int) -> FloatArray:
        """The poles of the end section on the plane ``end``: c_j + w(c_j) t."""
        poles = self.plane_poles()
        return poles + self.runs(poles, end)[:, None] * self.direction

    def end_curve(self, end: int) -> Spline:
        """The end section on the plane ``end`` (a 3D B-spline, from the first face to the second)."""
        curve = self.section.curve
        return Spline(curve.degree, curve.knots, self.end_poles(end))

    def corners(self) -> FloatArray:
        """[[first face at end 0, first face at end 1], [second face at end 0, second at end 1]]:
        the ends of the boundary lines on the two faces."""
        poles = [self.end_poles(0), self.end_poles(1)]
        return np.array([[poles[0][0], poles[1][0]], [poles[0][-1], poles[1][-1]]])

    def patch(self) -> Patch:
        """The ruled patch between the end sections: u along the section (from the first face to
        the second), s in [0, 1] from end 0 to end 1 (degree 1)."""
        curve = self.section.curve
        poles = np.stack([self.end_poles(0), self.end_poles(1)], axis=1)
        return Patch(curve.degree, curve.knots, 1, np.array([0.0, 0.0, 1.0, 1.0]), poles)

    def half_patches(self) -> tuple[Patch, Patch]:
        """The patch cut at the section's joint (the curvature extremum): the halves on the first
        and on the second face's side, for ends where each half meets a face of its own."""
        halves = [Spline(c.degree, c.knots, c.poles) for c in self._split_rows()]
        return tuple(Patch(h[0].degree, h[0].knots, 1, np.array([0.0, 0.0, 1.0, 1.0]),
                           np.stack([h[0].poles, h[1].poles], axis=1)) for h in halves)

    def end_halves(self, end: int) -> tuple[Spline, Spline]:
        """The end section on the plane ``end`` cut at the joint (first face's half first)."""
        return self.end_curve(end).split(self.section.joint)

    def _split_rows(self) -> list[tuple[Spline, Spline]]:
        rows = [self.end_curve(0).split(self.section.joint), self.end_curve(1).split(self.section.joint)]
        return [(rows[0][k], rows[1][k]) for k in range(2)]

    def check_run(self) -> None:
        """Refuse end planes that cross inside the round: w_1 - w_0 must stay positive over the
        section's poles and V_0 (hence over the region and the curve, their convex hull)."""
        points = np.vstack([self.plane_poles(), self.start])
        run = self.runs(points, 1) - self.runs(points, 0)
        floor = MIN_RUN * max(self.section.setbacks)
        if float(run.min()) <= floor:
            raise NoSolutionError(f"{self.label or 'the edge'}: the round does not fit along the edge: its end "
                                  f"planes meet inside it (the edge is {self.length:.6g} long; a smaller size, or "
                                  "round the neighbouring edges less)")

    def volume(self) -> float:
        """(E2): the volume between the edge's wedge, the section and the end planes (> 0)."""
        e_1, e_2 = self.frame()
        moment = self.section.moment[0] * e_1 + self.section.moment[1] * e_2
        n_0, n_1 = (plane.normal / float(plane.normal @ self.direction) for plane in self.ends)
        centre_run = self.runs(self.start[None], 1)[0] - self.runs(self.start[None], 0)[0]
        return float(self.section.area * centre_run - moment @ (n_1 - n_0))

    def signed_volume(self) -> float:
        """The change of the solid's volume: - (E2) for a convex edge, + (E2) for a concave one."""
        return -self.volume() if self.convex else self.volume()


def straight_round(start: ArrayLike, end: ArrayLike, legs: tuple[ArrayLike, ArrayLike], section: DihedralSection,
                   convex: bool, ends: tuple[EndPlane, EndPlane], label: str = "",
                   check: Optional[bool] = True) -> StraightRound:
    """The ``StraightRound`` of the edge from ``start`` to ``end`` with unit ``legs`` (a_1, a_2)
    and the end planes at ``start`` and ``end``; refused when they cross inside it."""
    start = np.asarray(start, dtype=float)
    chord = np.asarray(end, dtype=float) - start
    length = float(np.linalg.norm(chord))
    legs = tuple(np.asarray(leg, dtype=float) / np.linalg.norm(leg) for leg in legs)
    rounded = StraightRound(start, chord / length, length, legs, section, bool(convex), ends, label)
    if check:
        rounded.check_run()
    return rounded
