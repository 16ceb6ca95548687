"""The planar G1 Hermite Euler blend (method §3.1, §6): G1Hermite and hermite_2d.

Data P_S, T_S, P_E, T_E in the plane, solved in the frame of the unit chord (P_S = 0,
P_E = 1; a_S, a_E the tangents' angles from the chord, principal), so that the blend is a
function of the data's shape alone.  The plan, by stage (the number of Euler pieces):

1. one Euler curve of each polygon size n of the search: both roots of the reduced chord
   equation nearest dtheta = 0 (reduced.py), accepted where the exact test proves its
   signed curvature monotone (an Euler spiral: no interior extremum);
2. two Euler pieces joined G2, at most one interior curvature extremum: the corner and
   joint splits of two halves (splits.py) and the chains of two Euler polygons of every n;
3. the two-spiral splits (spirals.py) of every G1Settings.spiral_size_step-th n;
4. ... : chains of K = 3 ... 8 Euler polygons of every n (spirals.chain_splits), at most
   one interior extremum.

Of the valid candidates of the first stage that has one, the fairness order
(fairness.order: fewest interior curvature extrema, then the least integral kappa^2 ds
times the length, within 0.1 % a tie broken by the position in the plan) picks the
blend; every candidate tried is an Attempt of the returned record.  The acceptance tests
decide with the margin of fairness.extrema, so that candidates at rounding level of a test
are judged alike on every machine.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import check_chord, check_reversal, check_tangent
from ..curves.segments import Segment
from ..curves.g2_runs import search_sizes
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE, edge_directions, polygon_from_directions
from ..errors import NoSolutionError
from ..fairness.extrema import MARGIN
from ..fairness.order import Attempt, summary
from ..methods import BEZIER, EulerMethod, MethodLike, method_of
from .candidates import Candidate, as_real, choose, from_split, placer
from .records import Blend, Kind, Piece, euler_angles
from .reduced import solve_hermite, solve_roots
from .spirals import chain_splits, size_stack, spiral_splits
from .splits import half_splits

__all__ = ["Blend", "G1Hermite", "G1Settings", "hermite_2d", "search_sizes", "solve_hermite"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class G1Settings:
    """The G1 solvers' settings: the acceptance margin of the extremum tests (relative to
    the numerator's scale, fairness.extrema), every spiral_size_step-th polygon size tried
    by the two-spiral splits, the chains' numbers of pieces (in stage order), and for space
    blends the chain halves' sizes step (space.py)."""

    margin: float = MARGIN
    spiral_size_step: int = 4
    chain_pieces: tuple[int, ...] = (2, 3, 4, 5, 6, 7, 8)
    chain_size_step: int = 4


def span(sizes: range) -> str:
    """The search in words."""
    return f"with n = {sizes[0]}" if len(sizes) == 1 else f"up to n = {sizes[-1]}"


def single_curves(a_s: float, a_e: float, sizes: range, method: EulerMethod,
                  most: int = 0) -> list[Candidate]:
    """Stage 1: one Euler curve per root (both nearest dtheta = 0) of every size's reduced
    equation, placed by the similarity taking its curve's ends to 0 and 1."""
    sizes = tuple(sizes)
    theta1, dtheta, solved = solve_roots(np.full(len(sizes), a_s), np.full(len(sizes), a_e), size_stack(sizes, method))
    out = []
    for row, column in zip(*np.nonzero(solved)):
        n, t1, dt = sizes[row], float(theta1[row, column]), float(dtheta[row, column])
        if not method.ends_forward(t1, t1 + (n - 2) * dt):
            continue
        unit = polygon_from_directions(edge_directions(n, t1, dt))
        start, end = method.curve_ends(unit)
        polygon = as_real((unit - start) / (end - start))
        side = "below" if column == 0 else "above"
        out.append(Candidate(f"one Euler curve, n = {n}, the root {side} dtheta = 0", 1, Kind.SINGLE, n, most,
                             (polygon,), (), float(a_e - a_s), t1, dt, float(1.0 / abs(end - start))))
    return out


def planar_stages(a_s: float, a_e: float, sizes: range, method: EulerMethod,
                  settings: G1Settings) -> Iterator[list[Candidate]]:
    """The plan of the planar G1 blend (module docstring), a stage at a time."""
    yield single_curves(a_s, a_e, sizes, method)
    pieces = settings.chain_pieces
    yield ([from_split(s, 1, f"{s.kind} split, n = {s.n}", float(sum(s.beta))) for s in half_splits(a_s, a_e, sizes, method)]
           + ([from_split(s, 1, f"chain of 2 Euler polygons, n = {s.n}", float(sum(s.beta)))
               for s in chain_splits(a_s, a_e, sizes, 2, method)] if 2 in pieces else []))
    yield [from_split(s, 1, f"two spirals, n = {s.n}, joint {s.joint:.3g}", float(sum(s.beta)))
           for s in spiral_splits(a_s, a_e, sizes[::settings.spiral_size_step], method)]
    for k in pieces:
        if k > 2:
            yield [from_split(s, 1, f"chain of {k} Euler polygons, n = {s.n}", float(sum(s.beta)))
                   for s in chain_splits(a_s, a_e, sizes, k, method)]


def blend_of(candidate: Candidate, attempt: Attempt, segments: list[Segment], polygons: list[FloatArray],
             method: EulerMethod, chord: float, attempts: list[Attempt], elevation: float = 0.0,
             normal: Optional[FloatArray] = None) -> Blend:
    """The Blend record of a placed candidate (world segments and Euler polygons)."""
    if candidate.kind is Kind.SINGLE:
        pieces = (Piece(candidate.n, polygons[0], chord * candidate.edge, candidate.theta1, candidate.dtheta),)
    else:
        pieces = tuple(Piece(candidate.n, polygon, *euler_angles(polygon)) for polygon in polygons)
    first = pieces[0]
    return Blend(method, candidate.n, method.curve_degree(candidate.n), tuple(segments), first.polygon, first.edge,
                 first.theta1, first.dtheta, candidate.turning, elevation, normal, candidate.kind, pieces,
                 tuple(attempts), int(attempt.extrema), float(attempt.energy), float(attempt.kappa_max))


def solve_plan(stages: Iterator[list[Candidate]], method: EulerMethod, settings: G1Settings, place,
               refusal: str) -> tuple[Candidate, Attempt, object, list[Attempt]]:
    """Judge the plan's stages in order; the fairest valid candidate of the first stage that
    has one: (candidate, its attempt, place()'s result, all attempts).  NoSolutionError with
    the attempts where no stage has one."""
    attempts: list[Attempt] = []
    for candidates in stages:
        candidates = sorted(candidates, key=lambda c: c.n)      # the plan's positions: smaller n first
        best, placed, stage_attempts = choose(candidates, method, place, settings.margin)
        attempts += stage_attempts
        if best is not None:
            return candidates[best], stage_attempts[best], placed, attempts
    raise NoSolutionError(f"{refusal}; {summary(attempts)}", attempts=[str(a) for a in attempts])


class G1Solver:
    """The G1 solvers' common part: the method and the settings (G1Settings)."""

    def __init__(self, method: MethodLike = BEZIER, settings: G1Settings = G1Settings()) -> None:
        self.method = method_of(method)
        self.settings = settings

    @staticmethod
    def checked(ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, dim: int, polygon_size: object,
                max_polygon_size: object) -> tuple[range, FloatArray, FloatArray, FloatArray, FloatArray]:
        """The search's polygon sizes and the checked data P_S, T_S (unit), P_E, T_E (unit)."""
        sizes = search_sizes(polygon_size, max_polygon_size)
        p_s, p_e = check_chord(ps, pe, dim)
        return sizes, p_s, check_tangent(ts, "T_S", dim), p_e, check_tangent(te, "T_E", dim)


class G1Hermite(G1Solver):
    """The planar G1 Hermite Euler blend of one method (module docstring): settings hold the
    margin and the plan; solve() returns the Blend with its attempts, or raises
    NoSolutionError (what was tried) or an input error (invalid data).

    >>> blend = G1Hermite("bezier").solve([0, 0], [1, 0], [2, 1], [0, 1])
    >>> blend.kind, blend.extrema, blend.polygon_size >= 4
    (<Kind.SINGLE: 'single'>, 0, True)
    """

    def solve(self, ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, *,
              polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE) -> Blend:
        method = self.method
        sizes, p_s, t_s, p_e, t_e = self.checked(ps, ts, pe, te, 2, polygon_size, max_polygon_size)
        check_reversal(t_s, t_e, p_e - p_s)
        zs, chord = complex(*p_s), complex(*(p_e - p_s))
        a_s, a_e = float(np.angle(complex(*t_s) / chord)), float(np.angle(complex(*t_e) / chord))

        def world(points: FloatArray) -> FloatArray:
            z = zs + chord * (points[:, 0] + 1j * points[:, 1])
            return np.stack([z.real, z.imag], axis=-1)

        refusal = (f"no {method.label} curve {span(sizes)} meets the data (a_S = {np.degrees(a_s):.6g} deg, "
                   f"a_E = {np.degrees(a_e):.6g} deg from the chord): no single Euler curve with monotone "
                   f"curvature and no split into Euler pieces joined G2 passes")
        candidate, attempt, (segments, polygons), attempts = solve_plan(
            planar_stages(a_s, a_e, sizes, method, self.settings), method, self.settings,
            placer(world, p_s, t_s, p_e, t_e), refusal)
        return blend_of(candidate, attempt, segments, polygons, method, abs(chord), attempts)


def hermite_2d(
    ps: ArrayLike, ts: ArrayLike, pe: ArrayLike, te: ArrayLike, *, method: MethodLike = BEZIER,
    polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> Blend:
    """The planar G1 Hermite Euler blend from P_S along T_S to P_E along T_E
    (G1Hermite(method).solve).

    The end points are exact, the end tangents within MAX_TANGENT_ERROR (checked before
    returning).  One Euler curve with monotone signed curvature (proved by the exact test)
    where one exists, the fairest of the polygon sizes from 4 up to max_polygon_size (or
    the fixed polygon_size); otherwise two Euler pieces joined G2, else a chain of up to 8
    Euler pieces, whose signed curvature has at most one interior extremum (proved
    exactly).  Raises InputError for invalid data (T_S = -T_E along the chord: left and
    right turns are mirror images, none is the blend) and NoSolutionError if nothing
    passes (only a fixed polygon_size too small for the data is refused so).

    >>> blend = hermite_2d([0, 0], [1, 0], [2, 1], [0, 1], method="bspline")
    >>> blend.degree, len(blend.segments)
    (3, 1)
    """
    return G1Hermite(method).solve(ps, ts, pe, te, polygon_size=polygon_size, max_polygon_size=max_polygon_size)
