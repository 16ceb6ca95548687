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

from typing import Iterator, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..fairness.bernstein import sign_changes
from ..fairness.extrema import squared_curvature_numerator
from .splits import HalfSplit, Kind, half_ends, half_polygons_signed
from ..checks import PARALLEL_TOLERANCE, check_chord, check_reversal, check_tangent
from .euler_chain import chain_turnings, half_step
from .hermite import (
    Blend,
    PlanarPolygon,
    blend_record,
    meets_ends,
    planar_polygon,
    polygon_size_search,
    search_sizes,
    split_record,
    split_search,
)
from ..methods import BEZIER, MethodLike, method_of
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE, as_xy
from ..numerics.vectors import norm, perpendicular, unit_vector

FloatArray = NDArray[np.float64]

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


def single_extremum(bezier_pieces: FloatArray) -> bool:
    """True only if the unsigned curvature of the chain of 3D Bézier pieces (k, m + 1, 3),
    joined with continuous curvature, is monotone or has one extremum (M changes sign at
    most once)."""
    coefs = squared_curvature_numerator(bezier_pieces)
    changes = sign_changes(coefs, scale=float(np.abs(coefs).max(initial=0.0)))
    return changes is not None and changes <= 1


#: Grid of the joint tangent T_J of the space joint split: polar angles from the chord
#: and azimuths about it.
JOINT_POLAR = 36
JOINT_AZIMUTH = 72
#: Multisection steps and subintervals per step on the azimuth (to rounding).
JOINT_STEPS = 12
JOINT_SECTIONS = 24
#: Relative residual of the chord equation accepted after multisection.
JOINT_RESIDUAL = 1e-12
#: (pieces, rate) of the chain halves the space joint split tries after single halves, in
#: order: uniform chains, then chains whose later pieces step slower or faster (other shapes).
CHAIN_HALVES = ((2, 1.0), (3, 1.0), (4, 1.0), (3, 0.5), (3, 2.0), (4, 0.7), (4, 1.4), (2, 0.25), (2, 4.0),
                (6, 1.0), (8, 1.0))
#: Every CHAIN_SIZE_STEP-th polygon size of the search is tried with chain halves.
CHAIN_SIZE_STEP = 2
#: Which halves turn the long way round (beyond pi), tried last with the uniform chain halves.
LONG_WAYS = ((True, True), (True, False), (False, True))


def _space_halves(u: FloatArray, t_s: FloatArray, t_e: FloatArray, n: int, method, pieces: int, rate: float,
                  long: tuple[bool, bool] = (False, False)) -> tuple:
    """For joint tangents u (..., 3): the halves' unit-edge chords H_1 (reversed half from J
    along -u ending along -T_S) and H_2 (half from J along u ending along T_E), their
    signed turnings beta_1, beta_2 (towards the in-plane axes f_1, f_2: the angle
    acos(u . t) in [0, pi], or, the long way round, that angle - 2 pi, which ends along the
    same tangent) and the axes; each half a chain half of `pieces` pieces (euler_chain.py,
    piece k stepping by rate^k dtheta) for pieces > 1."""
    out = []
    for t, sign, way in ((t_s, -1.0, long[0]), (t_e, 1.0, long[1])):
        cos = np.clip(u @ t, -1.0, 1.0)
        beta = np.arccos(cos) - (2.0 * np.pi if way else 0.0)
        side = t - cos[..., None] * u
        length = np.linalg.norm(side, axis=-1, keepdims=True)
        axis = sign * side / np.where(length > 0.0, length, 1.0)
        h, _ = half_ends(beta, n, method, pieces, rate)
        out.append((h.real[..., None] * (sign * u) + h.imag[..., None] * axis, beta, axis))
    return out


def space_joint_splits(t_s: FloatArray, t_e: FloatArray, d: FloatArray, n: int, method,
                       pieces: int = 1, rate: float = 1.0,
                       long: tuple[bool, bool] = (False, False)) -> Iterator[HalfSplit]:
    """The space JOINT split (blend_pieces.py, in space): two planar halves, each in the
    plane of T_J and its end tangent, meeting at J with curvature 0 (so G2 in space for any
    two planes) and |kappa| falling to 0 at J and rising after it.  With unit chord d:
        d = l_2 H_2(T_J) - l_1 H_1(T_J),   l_1, l_2 > 0,
    so d . (H_1 x H_2) = 0: sign changes on a grid of T_J (polar angle from d, azimuth),
    narrowed in the azimuth by multisection; the most balanced l_1 / l_2 first.  pieces > 1:
    each half a chain half of that many Euler pieces joined G2 (euler_chain.py), which turns
    up to about `pieces` times as far with the same per-vertex turning, piece k stepping its
    turning angles by rate^k dtheta (rate != 1 changes the half's shape: a free parameter
    of the joint equation); long: which halves turn the long way round (more than pi, for
    tangents both against the chord; chain halves only)."""
    e2 = perpendicular(d)
    e3 = np.cross(d, e2)
    polar = (np.arange(JOINT_POLAR) + 0.5) * np.pi / JOINT_POLAR
    step = 2.0 * np.pi / JOINT_AZIMUTH
    azimuth = np.arange(JOINT_AZIMUTH) * step

    def tangents(p: FloatArray, a: FloatArray) -> FloatArray:
        p, a = np.broadcast_arrays(p, a)
        return (np.cos(p)[..., None] * d + (np.sin(p) * np.cos(a))[..., None] * e2
                + (np.sin(p) * np.sin(a))[..., None] * e3)

    def residual(u: FloatArray) -> FloatArray:
        (h1, _, _), (h2, _, _) = _space_halves(u, t_s, t_e, n, method, pieces, rate, long)
        cross = np.cross(h1, h2)
        return (cross @ d) / np.maximum(np.linalg.norm(cross, axis=-1), np.finfo(float).tiny)

    value = residual(tangents(polar[:, None], azimuth[None, :]))
    following = np.roll(value, -1, axis=1)
    rows, cols = np.nonzero((np.sign(value) != np.sign(following)) & (np.abs(value - following) < 1.0))
    if rows.size == 0:
        return
    p, lo, width = polar[rows], azimuth[cols], np.full(rows.size, step)
    positive = value[rows, cols] > 0.0
    sections = np.arange(JOINT_SECTIONS + 1) / JOINT_SECTIONS
    for _ in range(JOINT_STEPS):
        points = lo[:, None] + width[:, None] * sections
        same = (residual(tangents(p[:, None], points)) > 0.0) == positive[:, None]
        first = np.clip(np.argmin(same, axis=1) - 1, 0, JOINT_SECTIONS - 1)
        lo, width = points[np.arange(lo.size), first], width / JOINT_SECTIONS
    u = tangents(p, lo + 0.5 * width)
    (h1, b1, f1), (h2, b2, f2) = _space_halves(u, t_s, t_e, n, method, pieces, rate, long)
    matrix = np.stack([-h1, h2], axis=-1)
    gram = np.einsum("kij,kil->kjl", matrix, matrix)
    rhs = np.einsum("kij,i->kj", matrix, d)
    det = gram[:, 0, 0] * gram[:, 1, 1] - gram[:, 0, 1] ** 2
    safe = np.where(det > 0.0, det, np.nan)
    l1 = (gram[:, 1, 1] * rhs[:, 0] - gram[:, 0, 1] * rhs[:, 1]) / safe
    l2 = (gram[:, 0, 0] * rhs[:, 1] - gram[:, 0, 1] * rhs[:, 0]) / safe
    error = np.linalg.norm(l2[:, None] * h2 - l1[:, None] * h1 - d, axis=-1)
    good = (l1 > 0.0) & (l2 > 0.0) & (error <= JOINT_RESIDUAL)
    order = [k for k in np.argsort(np.abs(np.log(np.where(good, l1 / np.where(good, l2, 1.0), 1.0))))
             if good[k]]
    for k in order:
        joint = -l1[k] * h1[k]
        sides = []
        for beta, edge, axis, direction in ((b1[k], l1[k], f1[k], -u[k]), (b2[k], l2[k], f2[k], u[k])):
            half = half_polygons_signed(beta, n, method, pieces, rate)
            inner = method.curve_ends(half)[1][:-1]
            sides.append(([joint + edge * (z.real[:, None] * direction + z.imag[:, None] * axis) for z in half],
                          [joint + edge * (z.real * direction + z.imag * axis) for z in inner]))
        (first, first_joints), (second, second_joints) = sides
        turnings = [chain_turnings(n, pieces, 0.0, beta * half_step(n, pieces, method, rate), method, rate)
                    for beta in (b1[k], b2[k])]
        yield HalfSplit(Kind.JOINT, n, tuple(-turnings[0][::-1]) + tuple(turnings[1]),
                        (float(l1[k]),) * pieces + (float(l2[k]),) * pieces, joint,
                        tuple(polygon[::-1] for polygon in first[::-1]) + tuple(second),
                        tuple(first_joints[::-1]) + (joint,) + tuple(second_joints))


def blend_3d(
    ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, *, method: MethodLike = BEZIER,
    polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> Blend:
    """The G1 space blend from P_S along T_S to P_E along T_E (module docstring).

    End points exact, end tangents within MAX_TANGENT_ERROR of T_S and T_E (checked before
    returning), the unsigned curvature with a single extremum; coplanar data give a planar
    curve in their plane.  Where no single curve passes: the planar splits and chains
    (coplanar data), else the space joint split with single halves, then with the chain
    halves of CHAIN_HALVES.  Raises EulerFilletError for a zero-length chord, T_S = -T_E
    along the chord, or when nothing passes (a fixed polygon_size too small for the data).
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
        """Coplanar data (gamma = 0): the planar splits in their plane; else the space
        joint split (space_joint_splits), n rising through sizes, its halves one Euler
        piece each, then the chain halves of CHAIN_HALVES with every CHAIN_SIZE_STEP-th n,
        then uniform chain halves turning the long way round (LONG_WAYS)."""
        if elevation != 0.0:
            tries = [(1, 1.0, (False, False))] + [(k, rate, (False, False)) for k, rate in CHAIN_HALVES]
            tries += [(k, 1.0, long) for long in LONG_WAYS for k, rate in CHAIN_HALVES if rate == 1.0]
            for pieces, rate, long in tries:
                for n in (sizes if pieces == 1 else sizes[::CHAIN_SIZE_STEP]):
                    for candidate in space_joint_splits(t_s, t_e, e1, n, method, pieces, rate, long):
                        blend = split_record(candidate, method, lambda z: p_s + length * z,
                                             squared_curvature_numerator, (p_s, p_e),
                                             float(np.arccos(np.clip(t_s @ t_e, -1.0, 1.0))), elevation, normal)
                        if blend is not None and meets(blend):
                            return blend
            return None
        a_s, a_e = float(np.angle(planar_s)), float(np.angle(planar_e))

        def place(z: NDArray[np.complex128]) -> FloatArray:
            return p_s + length * (as_xy(z) @ frame[:2])

        def build(candidate: HalfSplit) -> Optional[Blend]:
            return split_record(candidate, method, place, squared_curvature_numerator, (p_s, p_e),
                                a_e - a_s, elevation, normal)

        return split_search(a_s, a_e, sizes, method, build, meets)

    return polygon_size_search(lambda n: planar_polygon(0j, planar_s, 1 + 0j, planar_e, n, method), accept,
                               meets, method, sizes,
                               f"the single-extremum test of |kappa| (elevation {np.degrees(elevation):.6g} deg)", split)
