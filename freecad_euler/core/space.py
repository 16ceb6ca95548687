"""G1 space blends through the middle plane (eqs. 17-18, method §3.2).

1. The middle plane through P_S and P_E with n . T_S + n . T_E = 0 and n . (P_E - P_S) = 0,
   so n is along (T_S + T_E) x (P_E - P_S) (eq. 17); sin(gamma) = n . T_S = -n . T_E.
2. The planar Hermite Euler polygon (hermite.py) for the tangents projected on the plane.
3. The lift z_i along n, the same in both tangents' elevations:
   Bézier:   z_i = l tan(gamma) i (n - i) / (n - 1), the degree-elevated parabola
             z(t) = n l tan(gamma) t (1 - t), so P_1 - P_0 and P_n - P_(n-1) rise by +-l tan(gamma);
   B-spline: z_i = q(i) for the cubic q with (q(0) + 4q(1) + q(2))/6 = 0,
             (q(n-2) + 4q(n-1) + q(n))/6 = 0 (ends in the plane, eqs. 7, 14),
             (q(2) - q(0))/2 = l cos(theta_1/2) tan(gamma) and
             (q(n) - q(n-2))/2 = -l cos(theta_(n-1)/2) tan(gamma) (eqs. 7, 10: the end
             derivatives' planar parts have lengths l cos(theta/2)).  Uniform cubic
             B-splines reproduce cubics, so z(t) is the cubic Hermite interpolant of these ends.
   Either way the 3D end tangents are exactly T_S and T_E and the projection on the plane
   is the planar Euler polygon.
4. n rises from 4 until the space curve's unsigned curvature has a single extremum (or is
   monotone), proved from the Bernstein coefficients of the numerator of d(kappa^2)/dt:
       kappa^2 = |P' x P''|^2 / |P'|^6,
       M = 2 (P' x P'') . (P' x P''') |P'|^2 - 6 |P' x P''|^2 (P' . P''),
   degree 6n - 9: M changes sign at most once on the curve.
"""
from __future__ import annotations

from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .bezier import bernstein_cross, bernstein_dot, bernstein_product, bernstein_signs, bezier_derivative
from .checks import PARALLEL_TOLERANCE, check_chord, check_reversal, check_tangent
from .errors import EulerFilletError
from .hermite import (
    Blend,
    HalfSplit,
    PlanarPolygon,
    blend_record,
    meets_ends,
    planar_polygon,
    polygon_size_search,
    search_sizes,
    split_record,
    split_search,
)
from .method import BEZIER, MethodLike, method_of
from .polygon import DEFAULT_MAX_POLYGON_SIZE, as_xy
from .vectors import norm, perpendicular, unit_vector

FloatArray = NDArray[np.float64]

#: Bernstein coefficients of M below this times the largest count as zero (rounding).
SIGN_TOLERANCE = 1e-12


def middle_plane(ts: FloatArray, te: FloatArray, chord: FloatArray) -> tuple[FloatArray, float]:
    """Unit normal n of the middle plane (eq. 17), oriented so that the elevation
    gamma = asin(n . T_S) is >= 0.

    T_S = -T_E: every plane through the chord qualifies; the one holding T_S (gamma = 0).
    T_S + T_E parallel to the chord: the data are coplanar; their plane (gamma = 0).
    Tangents both along the chord: any plane through it.
    """
    check_reversal(ts, te, chord)
    c = unit_vector(chord)
    s = ts + te
    along = np.cross(ts, c)
    in_plane = np.sqrt(along @ along) > PARALLEL_TOLERANCE
    if np.sqrt(s @ s) <= PARALLEL_TOLERANCE:
        return unit_vector(along), 0.0
    m = np.cross(s, c)
    if np.sqrt(m @ m) <= PARALLEL_TOLERANCE * np.sqrt(s @ s):
        return (unit_vector(along) if in_plane else perpendicular(c)), 0.0
    normal = unit_vector(m - (m @ c) * c)
    sine = float(np.clip(normal @ ts, -1.0, 1.0))
    if abs(sine) <= PARALLEL_TOLERANCE:
        return normal, 0.0
    return (normal, float(np.arcsin(sine))) if sine > 0.0 else (-normal, float(np.arcsin(-sine)))


def squared_curvature_numerator(poles: FloatArray) -> FloatArray:
    """Bernstein coefficients of M (module docstring) for Bézier poles (..., n + 1, 3)."""
    d1, d2, d3 = (bezier_derivative(poles, k) for k in (1, 2, 3))
    c12 = bernstein_cross(d1, d2)
    first = bernstein_product(bernstein_dot(c12, bernstein_cross(d1, d3)), bernstein_dot(d1, d1))
    return 2.0 * first - 6.0 * bernstein_product(bernstein_dot(c12, c12), bernstein_dot(d1, d2))


def single_extremum(bezier_pieces: FloatArray) -> bool:
    """True only if the unsigned curvature of the chain of 3D Bézier pieces (k, m + 1, 3),
    joined with continuous curvature, is monotone or has one extremum (M changes sign at
    most once)."""
    coefs = squared_curvature_numerator(bezier_pieces)
    tol = SIGN_TOLERANCE * float(np.abs(coefs).max(initial=0.0))
    sequence: list[int] = []
    for piece in coefs:
        signs = bernstein_signs(piece, tol)
        if signs is None:
            return False
        sequence += signs
    changes = sum(1 for a, b in zip(sequence, sequence[1:]) if a != b)
    return changes <= 1


def blend_3d(
    ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, *, method: MethodLike = BEZIER,
    polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> Blend:
    """The G1 space blend from P_S along T_S to P_E along T_E (module docstring).

    End points exact, end tangents within MAX_TANGENT_ERROR of T_S and T_E (checked before
    returning), the unsigned curvature with a single extremum; coplanar data give a planar
    curve in their plane.  Raises EulerFilletError for a zero-length chord, T_S = -T_E
    along the chord, or when no n <= max_polygon_size (or the fixed polygon_size) passes.
    """
    method = method_of(method)
    sizes = search_sizes(polygon_size, max_polygon_size)
    p_s, p_e = check_chord(ps, pe, 3)
    t_s, t_e = check_tangent(ts, "T_S", 3), check_tangent(te, "T_E", 3)
    chord = p_e - p_s
    length = norm(chord)
    e1 = unit_vector(chord)
    normal, elevation = middle_plane(t_s, t_e, e1)
    frame = np.stack([e1, np.cross(normal, e1), normal])
    (xs, ys, _), (xe, ye, _) = frame @ t_s, frame @ t_e
    planar_s, planar_e = complex(xs, ys), complex(xe, ye)

    def accept(n: int, solved: PlanarPolygon) -> Optional[Blend]:
        edge = abs(solved.scale)  # in chord lengths: the test is scale-free
        local = np.column_stack([as_xy(solved.world), method.lift(n, edge, solved.theta1, solved.dtheta, elevation)])
        if not single_extremum(method.bezier_pieces(local)):
            return None
        return blend_record(p_s + length * (local @ frame), method, p_s, p_e, length * edge, solved, elevation, normal)

    def meets(blend: Blend) -> bool:
        return meets_ends(blend, p_s, t_s, p_e, t_e)

    def split() -> Optional[Blend]:
        """Coplanar data (gamma = 0): the planar two-half split in their plane."""
        if elevation != 0.0:
            return None
        a_s, a_e = float(np.angle(planar_s)), float(np.angle(planar_e))

        def place(z: NDArray[np.complex128]) -> FloatArray:
            return p_s + length * (as_xy(z) @ frame[:2])

        def build(candidate: HalfSplit) -> Optional[Blend]:
            return split_record(candidate, method, place, squared_curvature_numerator, length,
                                a_e - a_s, elevation, normal)

        return split_search(a_s, a_e, sizes, method, build, meets)

    return polygon_size_search(lambda n: planar_polygon(0j, planar_s, 1 + 0j, planar_e, n, method), accept,
                               meets, method, sizes,
                               f"the single-extremum test of |kappa| (elevation {np.degrees(elevation):.6g} deg)", split)
