"""The cross-section of a round on a straight edge between two planes: the 2D Euler fillet of
the dihedral corner (§2.1 / §2.2, asymmetric §2.5), in the plane normal to the edge.

In that plane the edge is the point B = (0, 0) and the two faces leave it along the legs
a = (1, 0) (the first face) and b = (cos theta, sin theta) (the second face), theta in (0, pi)
the angle of the wedge between them: the material's angle at a convex edge, the air's at a
concave one.  The section is ``corner_fillet(A, B, C)`` of the corner A = a, B, C = b: it leaves
the first leg at P_S = L_1 a with zero curvature and joins the second at P_E = L_2 b with zero
curvature, turning by pi - theta.  ``setback`` is the corner's own size argument: a number is
the symmetric fillet (L_1 = L_2), a pair (L_1, L_2) the asymmetric one within the reachable
range of eq. 23.

Its pieces (two Bézier halves, or one cubic B-spline) are one clamped B-spline
(``splines.joined``, C1 at the halves' joint by ``splines.smooth_joints``); the first three poles
are put exactly on the first leg and the last three on the second (they are collinear with the
legs: the zero end curvature of §2.1, eq. 9), which makes the extruded round G2 to both planes
(``edge_round``).

The round removes (convex edge) or adds (concave edge) the region R between B, the legs and the
curve.  Its area and first moments about B are integrals along the curve alone, by Green's
theorem with fields that vanish on lines through B (x dy - y dx = 0 along the legs):

  A = 1/2 int (x y' - y x') dt,   M = int_R (x, y) dA = 1/3 int (x, y) (x y' - y x') dt,   (D1)

(curl of (-x y, x^2) / 3 is x, of (-y^2, x y) / 3 is y), polynomials integrated exactly by
Gauss-Legendre on each piece.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Union

import numpy as np
from numpy.typing import NDArray

from ..checks import is_real
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..errors import InputError
from ..fillets.corner import corner_fillet
from ..methods import MethodLike, method_of
from .splines import Spline, fillet_spline, gauss_legendre, smooth_joints

FloatArray = NDArray[np.float64]
SetbackLike = Union[float, tuple[float, float]]


@dataclass(slots=True, eq=False)
class DihedralSection:
    """One round's section in the corner's plane (module docstring): ``curve`` (2D poles),
    the wedge ``angle`` theta, the setbacks (L_1 on the first leg, L_2 on the second), the Euler
    polygon sizes of its halves, the parameter ``joint`` of its curvature extremum (the halves'
    joint), the ``area`` of R and its first ``moment`` (M_x, M_y) about B (D1), and the smallest
    radius of curvature."""

    curve: Spline
    angle: float
    setbacks: tuple[float, float]
    polygon_sizes: tuple[int, int]
    joint: float
    area: float
    moment: FloatArray
    min_radius: float

    @property
    def legs(self) -> tuple[FloatArray, FloatArray]:
        """The unit leg directions a = (1, 0) and b = (cos theta, sin theta)."""
        return np.array([1.0, 0.0]), np.array([math.cos(self.angle), math.sin(self.angle)])

    def leg_coordinates(self) -> tuple[FloatArray, FloatArray]:
        """The distances from B of the first three poles along a and of the last three along b:
        the poles that lie on the legs (exactly, by construction)."""
        a, b = self.legs
        poles = self.curve.poles
        return poles[:3] @ a, poles[-3:] @ b


def check_wedge_angle(angle: float) -> float:
    """The wedge angle theta, in (0, pi); InputError otherwise."""
    if not (is_real(angle) and 0.0 < float(angle) < math.pi):
        raise InputError(f"the wedge angle must be in (0, pi) rad, got {angle!r}", argument="angle")
    return float(angle)


def dihedral_section(method: MethodLike, angle: float, setback: SetbackLike, *,
                     max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE) -> DihedralSection:
    """The section of the round of a wedge of ``angle`` theta with ``setback`` L (or a pair
    (L_1, L_2): on the first and on the second leg); the 2D corner's refusals are its own
    (a turning pi - theta within 1e-3 rad of a reversal, a ratio outside the reachable range).

    >>> import math
    >>> from freecad_euler.core import BEZIER
    >>> section = dihedral_section(BEZIER, math.pi / 2, 3.0)
    >>> section.curve.poles[0].tolist(), section.curve.poles[-1].round(12).tolist()
    ([3.0, 0.0], [0.0, 3.0])
    >>> bool(0.0 < section.area < 9.0 - 9.0 * math.pi / 4)    # less than the quarter circle removes
    True
    """
    method = method_of(method)
    angle = check_wedge_angle(angle)
    a = (1.0, 0.0)
    b = (math.cos(angle), math.sin(angle))
    fillet = corner_fillet(a, (0.0, 0.0), b, method=method, setback=setback, max_polygon_size=max_polygon_size)
    curve = fillet_spline(fillet.segments)
    setbacks = (float(fillet.setback), float(fillet.setback_out))
    _snap_to_legs(curve.poles, np.array(b), setbacks)
    curve = smooth_joints(curve)
    joint = _joint_parameter(curve, fillet.apex)
    area, moment = wedge_integrals(curve)
    return DihedralSection(curve, angle, setbacks, (fillet.polygon_size, fillet.polygon_size_out), joint, area,
                           moment, 1.0 / abs(fillet.max_curvature))


def _snap_to_legs(poles: FloatArray, b: FloatArray, setbacks: tuple[float, float]) -> None:
    """The three end poles exactly on the legs (collinear with them up to the placement's
    rounding): on the first leg y = 0, on the second the projection on b."""
    poles[:3, 1] = 0.0
    poles[0, 0] = setbacks[0]
    along = poles[-3:] @ b
    along[-1] = setbacks[1]
    poles[-3:] = along[:, None] * b[None, :]


def _joint_parameter(curve: Spline, apex: FloatArray) -> float:
    """The parameter of the halves' joint: the inner knot whose point is nearest the apex (the
    joint is a knot: of the joined Bézier halves, the middle knot of the symmetric B-spline, the
    triple knot of the asymmetric one)."""
    lo, hi = curve.domain
    inner = np.array([u for u in np.unique(curve.knots) if lo < u < hi])
    distances = np.linalg.norm(curve.points(inner) - np.asarray(apex, dtype=float)[:2], axis=1)
    return float(inner[int(np.argmin(distances))])


def wedge_integrals(curve: Spline) -> tuple[float, FloatArray]:
    """(A, M) of the region between B = (0, 0), the legs and the curve (D1): exact
    Gauss-Legendre per piece (integrands of degree 3p - 1 at most)."""
    nodes, weights = gauss_legendre(2 * curve.degree + 2)
    breaks = curve.breaks
    lo, hi = breaks[:-1, None], breaks[1:, None]
    t = (0.5 * (lo + hi) + 0.5 * (hi - lo) * nodes).ravel()
    w = (0.5 * (hi - lo) * weights).ravel()
    (x, y), (dx, dy) = (curve.derivatives(t, 1)[k].T for k in (0, 1))
    cross = x * dy - y * dx
    area = 0.5 * float(np.sum(w * cross))
    moment = np.array([float(np.sum(w * x * cross)), float(np.sum(w * y * cross))]) / 3.0
    return area, moment
