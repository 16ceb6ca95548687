"""The cross-section of a rounded pad's edge: the 2D Euler fillet of the right angle between
wall and cap (§2.1 / §2.2, asymmetric §2.5; method §5.1, eqs. 30-31).

The section lives in the plane (d, e) normal to an outline edge: d is the distance into the
material from the wall, e the height measured from the cap (e <= 0 inside the material).  The
wall is the line d = 0, the cap the line e = 0 and the corner B is the origin.  The section is
``corner_fillet(A, B, C)`` of the corner A = (0, -1) (down the wall), B, C = (1, 0) (into the
cap): it leaves the wall at P_S = (0, -down) with zero curvature, turns by -pi/2 and joins the
cap at P_E = (across, 0) with zero curvature.  ``setback`` is the corner's own size argument, so
the section takes the same Euler polygon size as ``corner_fillet(..., setback=...)`` does for
the same turning: a number s is the symmetric fillet (across = down = s), a pair
(across, down) the asymmetric one within the reachable range of eq. 23 (the corner's
setbacks (L_in, L_out) are (down, across): A-B runs down the wall).

Its pieces (two Bézier halves, or one cubic B-spline) are written as one clamped B-spline
(``splines.joined``) with poles (d_j, e_j) (eq. 30), C1 in its parameter at the halves' joint
(``splines.smooth_joints``).  The first three poles lie on the wall
(d = 0) and the last three on the cap (e = 0), eq. 31: the curve's ends have zero curvature (§2.1:
theta_1 = 0; §2.2: P_0, P_1, P_2 collinear, eq. 9), which is what makes the swept round G2 to
the wall and the cap (``sweep``, eqs. 37-38).

The removed area and its first moment about the wall, the two numbers of the exact volume
(``pad.pad_volume``, eq. 42), are integrals of polynomials along the section (Green's theorem over
the region between the corner and the curve, whose legs along d = 0 and e = 0 contribute
nothing), eq. 43:

  A_sec = 1/2 int (d e' - e d') dt,    M = int_R d dA = 1/2 int d^2 e' dt,

computed exactly by Gauss-Legendre quadrature on each polynomial piece.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Union

import numpy as np
from numpy.typing import NDArray

from ..checks import is_real
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..errors import InputError
from ..fillets.corner import corner_fillet
from ..methods import MethodLike, method_of
from .splines import Spline, fillet_spline, gauss_legendre, smooth_joints

FloatArray = NDArray[np.float64]
SizeLike = Union[float, tuple[float, float]]


@dataclass(slots=True, eq=False)
class RoundSection:
    """One round's cross-section: ``curve`` (poles (d, e), see the module docstring), across,
    down, the Euler polygon sizes of its halves, the removed ``area`` and its first ``moment``
    about the wall, and the smallest radius of curvature of the section."""

    curve: Spline
    across: float
    down: float
    polygon_size: int
    polygon_size_out: int
    area: float
    moment: float
    min_radius: float

    def heights(self, corner: float, sense: float) -> FloatArray:
        """The poles' heights z_j = corner + sense * e_j (sense +1: a top round, the cap above;
        -1: a bottom round, the section mirrored)."""
        return corner + sense * self.curve.poles[:, 1]


def check_round_size(value: object, what: str) -> Optional[tuple[float, float]]:
    """A round's size -> (across, down), None for 0 (no round); InputError for anything else
    than a number >= 0 or a pair of numbers > 0."""
    if is_real(value) and not isinstance(value, (tuple, list)):
        size = float(value)
        if not np.isfinite(size) or size < 0.0:
            raise InputError(f"{what} must be a length >= 0 (0: a sharp edge) or a pair (across, down), "
                             f"got {value!r}", argument=what)
        return None if size == 0.0 else (size, size)
    if isinstance(value, (tuple, list)) and len(value) == 2 and all(is_real(v) for v in value):
        pair = (float(value[0]), float(value[1]))
        if all(np.isfinite(v) and v > 0.0 for v in pair):
            return pair
    raise InputError(f"{what} must be a length >= 0 (0: a sharp edge) or a pair (across, down) of lengths > 0, "
                     f"got {value!r}", argument=what)


def round_section(method: MethodLike, across: float, down: float, *,
                  max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE) -> RoundSection:
    """The section (eq. 30) of a round leaving the wall ``down`` below the cap and joining the cap
    ``across`` inside the wall (both > 0; equal: the symmetric Euler fillet).

    >>> from freecad_euler.core import BEZIER
    >>> section = round_section(BEZIER, 2.0, 2.0)
    >>> section.curve.poles[0].tolist(), section.curve.poles[-1].tolist()
    ([0.0, -2.0], [2.0, 0.0])
    >>> bool(abs(section.curve.poles[:3, 0]).max() == 0.0), bool(abs(section.curve.poles[-3:, 1]).max() < 1e-15)
    (True, True)
    """
    method = method_of(method)
    setback = across if across == down else (down, across)
    fillet = corner_fillet((0.0, -1.0), (0.0, 0.0), (1.0, 0.0), method=method, setback=setback,
                           max_polygon_size=max_polygon_size)
    curve = fillet_spline(fillet.segments)
    _snap_ends(curve.poles, across, down)
    curve = smooth_joints(curve)
    area, moment = section_integrals(curve)
    return RoundSection(curve, float(across), float(down), fillet.polygon_size, fillet.polygon_size_out,
                        area, moment, 1.0 / abs(fillet.max_curvature))


def _snap_ends(poles: FloatArray, across: float, down: float) -> None:
    """Put the three end poles exactly on the wall and the cap (eq. 31): they are collinear with
    the legs up to the placement's rounding (the zero end curvature of §2.1 / §2.2), and exactly on
    them the round's end rows are exactly the wall's and the cap's curves (eq. 37)."""
    poles[:3, 0] = 0.0
    poles[0, 1] = -down
    poles[-3:, 1] = 0.0
    poles[-1, 0] = across


def section_integrals(curve: Spline) -> tuple[float, float]:
    """(A_sec, M) of eq. 43: exact Gauss-Legendre quadrature per piece (the integrands are
    polynomials of degree 3p - 1 at most)."""
    nodes, weights = gauss_legendre(2 * curve.degree + 2)
    breaks = curve.breaks
    a, b = breaks[:-1, None], breaks[1:, None]
    t = (0.5 * (a + b) + 0.5 * (b - a) * nodes).ravel()
    w = (0.5 * (b - a) * weights).ravel()
    (d, e), (dd, de) = (curve.derivatives(t, 1)[k].T for k in (0, 1))
    area = 0.5 * float(np.sum(w * (d * de - e * dd)))
    moment = 0.5 * float(np.sum(w * d * d * de))
    return area, moment
