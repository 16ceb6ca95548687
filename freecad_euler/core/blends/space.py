"""G1 space blends through the middle plane (eqs. 17-18, method §3.2): SpaceBlend and blend_3d.

1. The middle plane through P_S and P_E with n . T_S + n . T_E = 0 and n . (P_E - P_S) = 0,
   so n is along (T_S + T_E) x (P_E - P_S) (eq. 17); sin(gamma) = n . T_S = -n . T_E.
   Elevations below COPLANAR (the rounding of the chord's direction for data far from the
   origin) count as 0: the data are coplanar.
2. The planar Hermite Euler polygon (reduced.py) for the tangents projected on the plane.
3. The lift z_i along n, the same in both tangents' elevations (EulerMethod.lift):
   Bézier:   z_i = l tan(gamma) i (n - i) / (n - 1), the degree-elevated parabola
             z(t) = n l tan(gamma) t (1 - t), so P_1 - P_0 and P_n - P_(n-1) rise by +-l tan(gamma);
   B-spline: z_i = q(i) for the cubic q with (q(0) + 4q(1) + q(2))/6 = 0,
             (q(n-2) + 4q(n-1) + q(n))/6 = 0 (ends in the plane, eqs. 7, 14),
             (q(2) - q(0))/2 = l cos(theta_1/2) tan(gamma) and
             (q(n) - q(n-2))/2 = -l cos(theta_(n-1)/2) tan(gamma) (eqs. 7, 10).
   Either way the 3D end tangents are exactly T_S and T_E and the projection on the plane
   is the planar Euler polygon.
4. The plan, by stage (Euler pieces): one lifted curve of each polygon size (both roots
   nearest dtheta = 0) whose unsigned curvature has at most one interior extremum, proved
   from the Bernstein coefficients of the numerator of d(kappa^2)/dt
   (fairness.extrema.squared_curvature_numerator); then the space joint split
   (space_splits.py) with halves of one Euler piece, then with chain halves of CHAIN_HALVES
   (2 k pieces each: stage 2 k), uniform chain halves also turning the long way round.
   Coplanar data take the planar plan (hermite.py) in their plane, judged on the unsigned
   curvature too.  The fairness order picks
   among the valid candidates of the first stage that has one (hermite.py, fairness.order).

Everything is decided in the frame of the unit chord (e_1 along the chord, e_3 = n), so
the blend is the same for the data moved or rotated.
"""
from __future__ import annotations

from typing import Iterator, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import PARALLEL_TOLERANCE, check_reversal
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..fairness.extrema import count_extrema
from ..methods import BEZIER, MethodLike
from ..numerics.vectors import norm, perpendicular, unit_vector
from .candidates import Candidate, from_split, in_space, placer
from .hermite import G1Settings, G1Solver, blend_of, planar_stages, single_curves, solve_plan, span
from .records import Blend
from .space_splits import space_joint_splits

FloatArray = NDArray[np.float64]

#: Elevations (rad) below this count as coplanar data.
COPLANAR = 2.5e-10
#: (pieces, rate) of the chain halves the space joint split tries after single halves:
#: uniform chains, and chains whose later pieces step slower or faster (other shapes).
CHAIN_HALVES = ((2, 1.0), (2, 0.25), (2, 4.0), (3, 1.0), (3, 0.5), (3, 2.0), (4, 1.0), (4, 0.7), (4, 1.4),
                (6, 1.0), (8, 1.0))
#: Which halves turn the long way round (beyond pi), tried with the uniform chain halves.
LONG_WAYS = ((True, True), (True, False), (False, True))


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


def single_extremum(bezier_spans: FloatArray) -> bool:
    """True only if the unsigned curvature of the chain of 3D Bézier pieces (k, m + 1, 3),
    joined with continuous curvature, is monotone or has one extremum (M changes sign at
    most once, coefficients below the margin of fairness.extrema counted as 0)."""
    (changes,) = count_extrema([list(np.asarray(bezier_spans, dtype=float))])
    return changes is not None and changes <= 1


def lifted_curves(a_s: float, a_e: float, sizes: range, method, elevation: float) -> list[Candidate]:
    """Stage 1 in space: the planar single curves (hermite.single_curves) lifted along n."""
    out = []
    for candidate in single_curves(a_s, a_e, sizes, method, most=1):
        (polygon,) = candidate.polygons
        lift = method.lift(candidate.n, candidate.edge, candidate.theta1, candidate.dtheta, elevation)
        candidate.polygons = (np.column_stack([polygon, lift]),)
        out.append(candidate)
    return out


def space_stages(a_s: float, a_e: float, t_s: FloatArray, t_e: FloatArray, sizes: range, method,
                 elevation: float, settings: G1Settings) -> Iterator[list[Candidate]]:
    """The plan of a space blend with elevation > 0 (module docstring), a stage at a time;
    t_s, t_e in the frame of the unit chord."""
    yield lifted_curves(a_s, a_e, sizes, method, elevation)
    d = np.array([1.0, 0.0, 0.0])
    turning = float(np.arccos(np.clip(t_s @ t_e, -1.0, 1.0)))
    tries = [(1, 1.0, (False, False))] + [(k, rate, (False, False)) for k, rate in CHAIN_HALVES]
    tries += [(k, 1.0, long) for k, rate in CHAIN_HALVES if rate == 1.0 for long in LONG_WAYS]
    for stage in sorted({2 * k for k, _, _ in tries}):
        stage_sizes = sizes if stage == 2 else sizes[::settings.chain_size_step]
        candidates = []
        for pieces, rate, long in (t for t in tries if 2 * t[0] == stage):
            way = " the long way round" if any(long) else ""
            halves = "halves" if pieces == 1 else f"chain halves of {pieces} pieces (rate {rate:g})"
            for n in stage_sizes:
                for split in space_joint_splits(t_s, t_e, d, n, method, pieces, rate, long):
                    candidates.append(from_split(split, 1, f"space joint split, {halves}{way}, n = {n}", turning))
        yield candidates


class SpaceBlend(G1Solver):
    """The G1 space blend through the middle plane of one method (module docstring):
    settings hold the margin and the plan (hermite.G1Settings); solve() returns the Blend
    with its attempts, or raises NoSolutionError (what was tried) or InputError.

    >>> blend = SpaceBlend("bezier").solve([0, 0, 0], [1, 0, 0.2], [1, 0, 0], [0.8, 0.6, -0.2])
    >>> blend.elevation > 0.0, blend.extrema <= 1
    (True, True)
    """

    def solve(self, ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, *,
              polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE) -> Blend:
        method = self.method
        sizes, p_s, t_s, p_e, t_e = self.checked(ps, ts, pe, te, 3, polygon_size, max_polygon_size)
        chord = p_e - p_s
        length = norm(chord)
        e1 = unit_vector(chord)
        normal, elevation = middle_plane(t_s, t_e, e1)
        if elevation <= COPLANAR:
            elevation = 0.0
        frame = np.stack([e1, np.cross(normal, e1), normal])
        local_s, local_e = frame @ t_s, frame @ t_e
        a_s, a_e = float(np.arctan2(local_s[1], local_s[0])), float(np.arctan2(local_e[1], local_e[0]))

        def world(points: FloatArray) -> FloatArray:
            points = points if points.shape[-1] == 3 else np.column_stack([points, np.zeros(len(points))])
            return p_s + length * (points @ frame)

        if elevation == 0.0:        # the planar plan in the plane, judged on |kappa| as in space
            stages = ([in_space(c, 1) for c in stage] for stage in planar_stages(a_s, a_e, sizes, method, self.settings))
        else:
            stages = space_stages(a_s, a_e, local_s, local_e, sizes, method, elevation, self.settings)
        refusal = (f"no {method.label} space blend {span(sizes)} meets the data (elevation "
                   f"{np.degrees(elevation):.6g} deg): no single curve whose |kappa| has one extremum and no "
                   f"split into Euler pieces joined G2 passes")
        candidate, attempt, (segments, polygons), attempts = solve_plan(
            stages, method, self.settings, placer(world, p_s, t_s, p_e, t_e), refusal)
        return blend_of(candidate, attempt, segments, polygons, method, length, attempts, elevation, normal)


def blend_3d(
    ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, *, method: MethodLike = BEZIER,
    polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> Blend:
    """The G1 space blend from P_S along T_S to P_E along T_E (SpaceBlend(method).solve).

    End points exact, end tangents within MAX_TANGENT_ERROR of T_S and T_E (checked before
    returning), the unsigned curvature with a single extremum; coplanar data give the planar
    blend in their plane.  Raises InputError for a zero-length chord or T_S = -T_E along the
    chord, NoSolutionError when nothing passes (a fixed polygon_size too small for the data).

    >>> blend = blend_3d([0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0])     # coplanar data
    >>> blend.elevation, blend.kind
    (0.0, <Kind.SINGLE: 'single'>)
    """
    return SpaceBlend(method).solve(ps, ts, pe, te, polygon_size=polygon_size, max_polygon_size=max_polygon_size)
