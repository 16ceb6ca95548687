"""The two Euler methods as objects: everything that differs between Euler Bézier (§2.1)
and Euler B-spline (§2.2) lives here, chosen once at the API boundary by method_of().

Both build a curve on an Euler polygon P_0 ... P_n (Definition 1.1) with equal edges l and
turning angles theta_i = theta_1 + (i - 1) dtheta.  Euler Bézier takes the degree-n Bézier
curve on the polygon (a fillet is two mirrored halves); Euler B-spline takes the uniform
cubic B-spline (a fillet is one cubic through both mirrored half polygons).  What differs:
the half's step angle (eq. 3 / eq. 12), the curve's end points on its polygon (eqs. 9, 14),
kappa_max in closed form (method §2.3), the Bézier spans the exact curvature tests work on, the
lift of a space blend (§3.2), the Hermite chord weights (eqs. 7, 10-11), how a fillet's
poles are assembled, the segment kind and the curve degree.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Optional, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .curves.bspline import clamp_uniform, clamping_map, uniform_bezier_spans
from .errors import InputError
from .curves.polygon import bisector_mirror, edge_directions, polygon_from_directions
from .curves.segments import Segment, SegmentKind

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


class EulerMethod:
    """One Euler method.  name: "bezier" | "bspline" (the core's key); value: the FreeCAD
    features' Method enumeration value ("Bezier" | "BSpline"); label: the name in text
    ("Euler Bézier"); description: what the method builds, in a sentence;
    segment_kind; fillet_curves: curves per corner fillet; first_edge: |P_1 - P_0| of the curve's
    (clamped) poles per Euler polygon edge l; g2_layouts: the G2 blend layouts the method
    offers, in the order tried (hermite_g2): True, one curve on the whole polygon, G2 by its
    own continuity; False, one curve per run, each on its run's polygon, joined G2."""

    name: str
    value: str
    label: str
    description: str
    segment_kind: SegmentKind
    fillet_curves: int
    first_edge: float
    g2_layouts: tuple[bool, ...]

    def __repr__(self) -> str:
        return f"<Euler method {self.name}>"

    def __str__(self) -> str:
        return self.name

    def curve_degree(self, n: int) -> int:
        """The degree of the curve on an n-polygon."""
        raise NotImplementedError

    def dtheta(self, alpha: ArrayLike, n: int) -> FloatArray:
        """Turning-angle step of a half fillet turning by alpha / 2 (theta_1 = 0)."""
        raise NotImplementedError

    def kappa_max_unit(self, alpha: ArrayLike, n: int) -> FloatArray:
        """kappa_max of the unit-edge half turning |alpha| / 2, at P_E (closed form)."""
        return self.end_curvature_unit((n - 2) * self.dtheta(np.abs(np.asarray(alpha, dtype=float)), n), n)

    def end_curvature_unit(self, theta: ArrayLike, n: int) -> FloatArray:
        """Signed curvature times l at an end of the curve on a unit-edge Euler polygon whose
        end turning angle (theta_1 or theta_(n-1)) is theta (§2.3)."""
        raise NotImplementedError

    def end_turning(self, u: ArrayLike, n: int) -> tuple[FloatArray, FloatArray]:
        """The inverse of end_curvature_unit: theta with kappa l = u, and d theta / d u
        (NaN where no turning angle gives u)."""
        raise NotImplementedError

    def curve_ends(self, polygon: ComplexArray) -> tuple[ComplexArray, ComplexArray]:
        """The curve's start and end points on its polygon (complex, along the last axis)."""
        raise NotImplementedError

    def bezier_spans(self, polygon: ArrayLike) -> FloatArray:
        """The curve on the polygons (..., n + 1, d) as Bézier spans (..., k, m + 1, d),
        exactly, joined with continuous curvature: what the exact tests work on."""
        raise NotImplementedError

    def lift(self, n: int, edge: float, theta1: float, dtheta: float, elevation: float) -> FloatArray:
        """Heights z_0 ... z_n of a space blend's poles over its middle plane (§3.2)."""
        raise NotImplementedError

    def hermite_weights(self, n: int) -> tuple[FloatArray, float, FloatArray]:
        """nu (turning weights of theta_1 ... theta_(n-1), eq. 11), sigma (tau_S = sigma
        theta_1, eq. 7) and omega (the curve's end-point difference sum_i omega_i edge_i)."""
        raise NotImplementedError

    def ends_forward(self, theta1: ArrayLike, last: ArrayLike) -> NDArray[np.bool_]:
        """Whether the curve's end derivatives point forwards along the polygon (vectorised)."""
        return np.full(np.shape(theta1), True)

    def fillet_local(self, unit: ComplexArray, corner: FloatArray, alpha: FloatArray,
                     n: int) -> tuple[ComplexArray, Optional[FloatArray]]:
        """The fillet's poles in the corner's unit-edge frame from the half polygons unit
        (K, n + 1; P_S at the origin), with the corner B = (corner, 0) and the turning alpha:
        the half and its mirror image in the bisector (polygon.bisector_mirror); knots."""
        raise NotImplementedError

    def fillet_pieces(self, world: FloatArray, n: int) -> tuple[FloatArray, ...]:
        """The fillet poles (K, m, d) of fillet_local, placed, split into the poles of its curves."""
        raise NotImplementedError

    def clamped(self, polygon: FloatArray) -> tuple[FloatArray, Optional[FloatArray]]:
        """The poles (a copy) and knots of the curve on a polygon, as a Segment holds them."""
        raise NotImplementedError

    def segment(self, poles: FloatArray, knots: Optional[FloatArray], corner: Optional[int] = None) -> Segment:
        """The Segment record of one piece."""
        return Segment(self.segment_kind, self.curve_degree(len(poles) - 1), poles, knots, corner)

    def half_polygon(self, alpha: ArrayLike, n: int) -> ComplexArray:
        """Unit-edge half-fillet polygon P_0 ... P_n (theta_1 = 0) from the origin along +x,
        as complex points (..., n + 1)."""
        return polygon_from_directions(edge_directions(n, 0.0, self.dtheta(alpha, n)))


class EulerBezier(EulerMethod):
    """Euler Bézier (§2.1): the degree-n Bézier curve on the polygon; a fillet is two halves."""

    name = "bezier"
    value = "Bezier"
    label = "Euler Bézier"
    description = "two Euler Bézier halves per corner, of the degree each corner needs"
    segment_kind = SegmentKind.BEZIER
    fillet_curves = 2
    g2_layouts = (False,)  # one Bézier of degree N is not G2 at the joints
    first_edge = 1.0

    def curve_degree(self, n: int) -> int:
        return n

    def dtheta(self, alpha: ArrayLike, n: int) -> FloatArray:
        """Eq. 3: dtheta = alpha / ((n - 1)(n - 2))."""
        return np.asarray(alpha, dtype=float) / ((n - 1) * (n - 2))

    def end_curvature_unit(self, theta: ArrayLike, n: int) -> FloatArray:
        """kappa_0 l = (n - 1)/n |d_1 x d_2| / |d_1|^3 l = (n - 1)/n sin(theta_1) (edges d_1, d_2 of
        length l turning by theta_1), the same at the last end with theta_(n-1)."""
        return (n - 1) / n * np.sin(np.asarray(theta, dtype=float))

    def end_turning(self, u: ArrayLike, n: int) -> tuple[FloatArray, FloatArray]:
        """theta = asin(u n / (n - 1)), d theta / d u = n / ((n - 1) cos theta); NaN for
        |u| >= (n - 1)/n (no polygon of that edge reaches that curvature)."""
        s = np.asarray(u, dtype=float) * n / (n - 1)
        inside = np.abs(s) < 1.0
        theta = np.arcsin(np.where(inside, s, np.nan))
        return theta, n / ((n - 1) * np.cos(theta))

    def curve_ends(self, polygon: ComplexArray) -> tuple[ComplexArray, ComplexArray]:
        """P_S = P_0, P_E = P_n."""
        return polygon[..., 0], polygon[..., -1]

    def bezier_spans(self, polygon: ArrayLike) -> FloatArray:
        return np.asarray(polygon, dtype=float)[..., None, :, :]

    def lift(self, n: int, edge: float, theta1: float, dtheta: float, elevation: float) -> FloatArray:
        """z_i = l tan(gamma) i (n - i) / (n - 1): the degree-elevated parabola."""
        i = np.arange(n + 1, dtype=float)
        return edge * np.tan(elevation) * i * (n - i) / (n - 1)

    def hermite_weights(self, n: int) -> tuple[FloatArray, float, FloatArray]:
        """nu_i = 1, sigma = 0, omega_i = 1 (the end points are P_0 and P_n)."""
        return np.ones(n - 1), 0.0, np.ones(n)

    def fillet_local(self, unit, corner, alpha, n):
        """P_0 ... P_n, then the mirrored half P_n ... P_0 (2n + 2 poles, P_n twice)."""
        return np.concatenate([unit, bisector_mirror(unit[:, ::-1], corner, alpha)], axis=1), None

    def fillet_pieces(self, world, n):
        """The two halves; the second starts exactly where the first ends."""
        world[:, n + 1] = world[:, n]
        return world[:, : n + 1], world[:, n + 1 :]

    def clamped(self, polygon):
        return polygon.copy(), None


class EulerBSpline(EulerMethod):
    """Euler B-spline (§2.2): the uniform cubic B-spline on the polygon, clamped; a fillet is
    one cubic on the half polygon P_0 ... P_(n-1) and its mirror image (2n - 1 poles)."""

    name = "bspline"
    value = "BSpline"
    label = "Euler B-spline"
    description = "one cubic Euler B-spline per corner"
    segment_kind = SegmentKind.BSPLINE
    fillet_curves = 1
    g2_layouts = (True, False)  # the C2 cubic on the whole polygon first, then one per run
    first_edge = 1.0 / 3.0  # clamped P_1 - P_0 = (P_2 - P_0) / 6 of the uniform poles

    def curve_degree(self, n: int) -> int:
        return 3

    def dtheta(self, alpha: ArrayLike, n: int) -> FloatArray:
        """Eq. 12: dtheta = alpha / (n - 2)^2."""
        return np.asarray(alpha, dtype=float) / (n - 2) ** 2

    def end_curvature_unit(self, theta: ArrayLike, n: int) -> FloatArray:
        """kappa l = sin(theta) / cos^3(theta / 2) = 2 t sqrt(1 + t^2), t = tan(theta / 2), from
        P' = (P_2 - P_0)/2, P'' = P_0 - 2 P_1 + P_2 at the start (eq. 9), alike at the end."""
        theta = np.asarray(theta, dtype=float)
        return np.sin(theta) / np.cos(0.5 * theta) ** 3

    def end_turning(self, u: ArrayLike, n: int) -> tuple[FloatArray, FloatArray]:
        """t = u / sqrt(2 (1 + sqrt(1 + u^2))) solves 2 t sqrt(1 + t^2) = u, theta = 2 atan t;
        d theta / d u = 1 / (sqrt(1 + t^2) (1 + 2 t^2)).  Every u has one."""
        u = np.asarray(u, dtype=float)
        t = u / np.sqrt(2.0 * (1.0 + np.hypot(1.0, u)))
        return 2.0 * np.arctan(t), 1.0 / (np.hypot(1.0, t) * (1.0 + 2.0 * t * t))

    def curve_ends(self, polygon: ComplexArray) -> tuple[ComplexArray, ComplexArray]:
        """Eqs. 9, 14: (P_0 + 4 P_1 + P_2) / 6 and (P_(n-2) + 4 P_(n-1) + P_n) / 6."""
        start = (polygon[..., 0] + 4.0 * polygon[..., 1] + polygon[..., 2]) / 6.0
        end = (polygon[..., -3] + 4.0 * polygon[..., -2] + polygon[..., -1]) / 6.0
        return start, end

    def bezier_spans(self, polygon: ArrayLike) -> FloatArray:
        """Every cubic span of the uniform B-spline, converted exactly to Bézier form."""
        return uniform_bezier_spans(polygon, 3)

    def lift(self, n: int, edge: float, theta1: float, dtheta: float, elevation: float) -> FloatArray:
        """z_i = q(i) for the cubic q with both curve ends in the plane and end slopes
        l cos(theta_1 / 2) tan(gamma) and -l cos(theta_(n-1) / 2) tan(gamma)."""
        rise = edge * np.tan(elevation)
        last = theta1 + (n - 2) * dtheta
        return bspline_lift_basis(n) @ np.array([rise * np.cos(0.5 * theta1), -rise * np.cos(0.5 * last)])

    def hermite_weights(self, n: int) -> tuple[FloatArray, float, FloatArray]:
        """nu = 1/2, 1, ..., 1, 1/2 (eq. 11), sigma = 1/2 (eq. 7), omega from eqs. 9, 14."""
        nu = np.ones(n - 1)
        nu[[0, -1]] = 0.5
        # end minus start of (D_(k-1) + 4 D_k + D_(k+1)) / 6 with D_k = sum_(i<k) edge_i
        weights = np.zeros((2, n))
        for row, k in enumerate((1, n - 1)):
            for offset, w in ((-1, 1.0), (0, 4.0), (1, 1.0)):
                weights[row, : k + offset] += w / 6.0
        return nu, 0.5, weights[1] - weights[0]

    def ends_forward(self, theta1: ArrayLike, last: ArrayLike) -> NDArray[np.bool_]:
        """(P_2 - P_0)/2 and (P_n - P_(n-2))/2 point forwards: |theta_1|, |theta_(n-1)| < pi."""
        return np.minimum(np.cos(0.5 * theta1), np.cos(0.5 * last)) > 0.0

    def fillet_local(self, unit, corner, alpha, n):
        """P_0 ... P_(n-1) and its mirror P_(n-2)' ... P_0' (P_(n-1) on the bisector), clamped."""
        half = unit[:, :n]
        uniform = np.concatenate([half, bisector_mirror(half[:, -2::-1], corner, alpha)], axis=1)
        matrix, knots = clamping_map(2 * n - 1, 3)
        return uniform @ matrix.T, knots

    def fillet_pieces(self, world, n):
        return (world,)

    def clamped(self, polygon):
        return clamp_uniform(polygon, 3)


@lru_cache(maxsize=None)
def bspline_lift_basis(n: int) -> FloatArray:
    """(n + 1, 2) matrix Z: z = Z @ [slope_S, slope_E] is the cubic lift q(i) with both
    curve ends in the plane and end derivatives slope_S, slope_E."""
    u = np.arange(n + 1, dtype=float) / n
    v = np.vander(u, 4, increasing=True)
    k = np.array([1.0, 4.0, 1.0]) / 6.0
    rows = np.stack([k @ v[:3], k @ v[-3:], 0.5 * (v[2] - v[0]), 0.5 * (v[-1] - v[-3])])
    z = v @ np.linalg.solve(rows, np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]))
    z.setflags(write=False)
    return z


BEZIER = EulerBezier()
BSPLINE = EulerBSpline()
METHODS = (BEZIER, BSPLINE)
#: The FreeCAD features' Method enumeration values.
METHOD_VALUES = [m.value for m in METHODS]
MethodLike = Union[str, EulerMethod]


def method_of(method: MethodLike) -> EulerMethod:
    """The method object for its key or enumeration value in any case ("bezier", "Bezier",
    "bspline", "BSpline") or for a method object itself; InputError for anything else."""
    if isinstance(method, EulerMethod):
        return method
    if isinstance(method, str):
        for candidate in METHODS:
            if method.lower() in (candidate.name, candidate.value.lower()):
                return candidate
    raise InputError(f"unknown method {method!r}; use one of {METHOD_VALUES}", argument="method")


def max_curvature_unit(alpha: ArrayLike, n: int, method: MethodLike) -> FloatArray:
    """kappa_max of the unit-edge half of turning |alpha| > 0, at P_E (closed form, §2.3)."""
    return method_of(method).kappa_max_unit(alpha, n)


def half_polygon(alpha: ArrayLike, n: int, method: MethodLike) -> ComplexArray:
    """Unit-edge half-fillet polygon of turning |alpha| for the method (complex, (..., n + 1))."""
    return method_of(method).half_polygon(alpha, n)
