"""Planar G2 Hermite Euler blends: P_S, T_S, k_S to P_E, T_E, k_E (method §3.6, §6): G2Hermite and
hermite_g2.

The blend is three Euler runs meeting G2 (curves/g2_runs.py: the run equations and the
layouts, curves/g2_homotopy.py: their homotopy solve), in the frame of the unit chord (a_S,
a_E the angles from the chord to T_S, T_E, principal; k_S chord, k_E chord), placed by the
similarity that takes its ends exactly to P_S and P_E.  The total turning is
Theta = a_E - a_S, or also the other winding Theta - 2 pi sign(Theta) where that turns less
or an end curvature turns its way (windings: where the end curvatures turn against Theta,
the blend that turns the other way round is the fair one).

The plan, by stage: (1) single-polygon runs of every layout of the method
(EulerMethod.g2_layouts), polygon size n of the search (every n up to 6, then every
G2Settings.size_step-th and the limit) and the run shares of RUN_SHARES and
UNEQUAL_SHARES, both windings; (2 ...) runs chained from several Euler polygons of the
search's largest n (CHAIN_PIECES, a curve per piece; more vertices, each turning less,
where single polygons ripple or fall short), a stage per total number of pieces, the
fewest first.  Each
stage is solved in one homotopy.  A candidate is valid with at most MAX_EXTREMA interior
curvature extrema (proved: the sign changes of dk/dt along its Bézier pieces, fairness.
extrema), end points exact, end tangents within MAX_TANGENT_ERROR and end curvatures within
CURVATURE_TOLERANCE; the fairness order (fairness.order: fewest extrema, then the least
integral kappa^2 ds times the length to 0.1 %, then the plan's position, smaller n first) picks the
blend among the valid ones of the first stage that has one.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import STRAIGHT_TOLERANCE
from ..curves.g2_homotopy import (
    CURVATURE_TOLERANCE,
    G2Datum,
    RunCurves,
    g2_datum,
    choose_runs,
    meets_g2_ends,
    world_segments,
)
from ..curves.g2_runs import RunEntry, arc_data, g2_terms, run_sizes, search_sizes
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..curves.segments import Segment
from ..errors import NoSolutionError
from ..fairness.extrema import MARGIN
from ..fairness.order import Attempt, summary
from ..methods import BEZIER, EulerMethod, MethodLike, method_of
from .hermite import span

FloatArray = NDArray[np.float64]

#: Most interior curvature extrema a G2 blend may have (three linear-curvature pieces).
MAX_EXTREMA = 2
#: Run configurations: (first, middle, last) shares of the polygon size n and the outer runs'
#: edge ratio eta = l_A / l = l_C / l.  Short outer runs take the end curvatures to the
#: middle's within a short stretch; a short middle run keeps a curvature hump (0 -> kappa ->
#: 0) from a flat stretch, where the Euler curves ripple; outer runs of short edges (a curve
#: per run only) turn little while the curvature changes a lot, so the middle curve is
#: nearly the G1 Hermite curve of the data and high end curvatures are met; both at once
#: (outer runs of MIN_POLYGON_SIZE short edges) where large turnings need a long middle run.
RUN_SHARES = ((0.25, 1.0, 0.25, 1.0), (0.5, 1.0, 0.5, 1.0), (1.0, 1.0, 1.0, 1.0), (1.0, 0.25, 1.0, 1.0),
              (1.0, 1.0, 1.0, 0.25), (1.0, 1.0, 1.0, 0.1), (1.0, 1.0, 1.0, 0.04), (0.0, 1.0, 0.0, 0.25),
              (0.0, 1.0, 0.0, 0.1))
#: Runs of unequal sizes: on data symmetric about the chord's bisector, equal outer runs give
#: kappa_a = kappa_b, a middle run of equal turning angles whose curve ripples; unequal ones
#: make its curvature a ramp (a dip or hump at one joint).
UNEQUAL_SHARES = ((1.0, 1.0, 0.0, 1.0), (0.0, 1.0, 1.0, 1.0), (1.0, 0.5, 0.0, 1.0), (0.5, 1.0, 0.0, 1.0))
#: Euler polygons per run (first, middle, last) of the chained configurations.
CHAIN_PIECES = ((1, 2, 1), (1, 3, 1), (2, 2, 2), (2, 4, 2), (3, 3, 3), (4, 4, 4))
#: |k| chord beyond this at an end: no Euler runs within the polygon sizes meet it (refused
#: before anything is computed, so nothing overflows).
MAX_CURVATURE_CHORD = 1e8
#: Data within this of one circle (circle_offset) are named so when no blend is found.
NEAR_CIRCLE = 0.05


@dataclass(frozen=True)
class G2Settings:
    """The G2 solver's settings: the margin of its extremum tests, the step of the polygon
    sizes above 6 its plan tries (run_sizes), the most interior extrema accepted, the
    end-curvature tolerance, the run shares (single-polygon and unequal runs) and the
    chained runs' pieces of its plan, the largest |k| chord."""

    margin: float = MARGIN
    size_step: int = 4
    most_extrema: int = MAX_EXTREMA
    curvature_tolerance: float = CURVATURE_TOLERANCE
    shares: tuple[tuple[float, ...], ...] = RUN_SHARES + UNEQUAL_SHARES
    chain_pieces: tuple[tuple[int, int, int], ...] = CHAIN_PIECES
    max_curvature_chord: float = MAX_CURVATURE_CHORD


@dataclass(slots=True)
class G2Blend:
    """A planar G2 Hermite Euler blend.

    method; sizes: the three Euler runs' polygon sizes (n_A, n_B, n_C); pieces: the Euler
    polygons per run (m_A, m_B, m_C), chained; ratio: eta, the outer runs' edge over the
    middle's; joined: the layout (True: one curve on the whole polygon; False: a curve per
    piece); segments: the curves; polygon: the curves' Euler polygons end to end in world
    coordinates; edge: l, the middle run's; turnings: g = (theta_S, theta_a-, theta_a+,
    theta_b-, theta_b+, theta_E); curvatures: k_S, kappa_a, kappa_b, k_E; turning: Theta
    (from T_S to T_E); extrema: the proved number of interior curvature extrema; attempts:
    every configuration tried (fairness.order.Attempt); energy, kappa_max: integral
    kappa^2 ds and kappa_max times the chord.  polygon_size, degree and elevation read as a
    Blend's: the largest run, its curve degree, 0 (planar)."""

    method: EulerMethod
    sizes: tuple[int, int, int]
    pieces: tuple[int, int, int]
    ratio: float
    joined: bool
    segments: tuple[Segment, ...]
    polygon: FloatArray
    edge: float
    turnings: tuple[float, ...]
    curvatures: tuple[float, float, float, float]
    turning: float
    extrema: int
    attempts: tuple[Attempt, ...] = field(default=())
    energy: float = float("nan")
    kappa_max: float = float("nan")

    @property
    def polygon_size(self) -> int:
        return max(self.sizes)

    @property
    def degree(self) -> int:
        return self.method.curve_degree(self.polygon_size)

    @property
    def elevation(self) -> float:
        return 0.0


def windings(datum: FloatArray) -> tuple[FloatArray, ...]:
    """The datum with the principal turning Theta = a_E - a_S (|Theta| < 2 pi), then with the
    other winding Theta' = Theta - 2 pi sign(Theta), which joins the same tangents turning
    the other way round, where that turns less (|Theta| > pi) or an end curvature turns that
    way (k Theta < 0 at an end: the fair blend is then often the other winding's).  A turning
    below STRAIGHT_TOLERANCE has no other winding: its sign is rounding (tangents along the
    chord turned by -3e-17 rad would otherwise be joined by a loop of 360 deg, and the same
    data rotated, turning 0, by a straight blend)."""
    turn = datum[1] - datum[0]
    if abs(turn) <= STRAIGHT_TOLERANCE or (abs(turn) <= np.pi and min(datum[2] * turn, datum[3] * turn) >= 0.0):
        return (datum,)
    other = datum.copy()
    other[1] -= 2.0 * np.pi * np.sign(turn)
    return datum, other


def describe(turned: FloatArray, entry: RunEntry) -> str:
    """A configuration in words."""
    sizes, pieces, ratio, joined = entry
    layout = "one curve" if joined else "a curve per piece"
    return (f"turning {np.degrees(turned[1] - turned[0]):.4g} deg, runs {sizes} x {pieces} pieces ({layout}, "
            f"outer edges x {ratio:g})")


def place(run: RunCurves, turned: FloatArray, data: G2Datum, method: EulerMethod) -> G2Blend:
    """The G2Blend of a solved configuration (g2_homotopy.world_segments; its extrema and
    metrics are its attempt's, set by the solver)."""
    segments, world = world_segments(run, data, method)
    terms = run.terms
    chord = abs(data.chord)
    edge = float(run.x[0] * run.scale * chord)
    curvatures = (turned[2] / chord, run.x[1] / edge, run.x[2] / edge, turned[3] / chord)
    return G2Blend(method, terms.sizes, terms.pieces, terms.ratio, terms.joined, segments, np.concatenate(world), edge,
                   tuple(float(v) for v in run.g), tuple(float(v) for v in curvatures), float(turned[1] - turned[0]),
                   0)


def circle_offset(datum: FloatArray) -> float:
    """How far the datum (a_S, a_E, k_S chord, k_E chord) is from data on one circle, whose
    tangents are symmetric (a_S = -a_E) and whose curvature is k chord = 2 sin(Theta / 2):
    the largest of |a_S + a_E| and |k chord - 2 sin(Theta / 2)| / max(2 |sin(Theta / 2)|, |k chord|)."""
    arc = float(arc_data(datum[None])[0, 2])
    scale = max(abs(arc), abs(datum[2]), abs(datum[3]), 1e-300)
    return float(max(abs(datum[0] + datum[1]), abs(datum[2] - arc) / scale, abs(datum[3] - arc) / scale))


def circle_note(datum: FloatArray, chord: float) -> str:
    """A refusal's words for data near one circle (circle_offset below NEAR_CIRCLE), else ''."""
    offset = circle_offset(datum)
    if offset >= NEAR_CIRCLE:
        return ""
    arc = float(arc_data(datum[None])[0, 2])
    radius = f"radius {chord / abs(arc):.6g}" if arc != 0.0 else "infinite radius"
    return (f"; the data lie within {offset:.2g} of one circle ({radius}), whose arc of constant curvature "
            f"is the fair blend, and about a near-constant curvature the Euler runs' curvature ripples "
            f"(an extremum per piece)")


class G2Hermite:
    """The planar G2 Hermite Euler blend of one method (module docstring): settings hold the
    margin, the tolerances and the plan; solve() returns the G2Blend with its attempts, or
    raises NoSolutionError (what was tried) or an input error.

    >>> blend = G2Hermite("bspline").solve([0, 0], [1, 0], 0.0, [1, 1], [0, 1], 1.0)
    >>> blend.extrema <= 2, any(a.outcome == "solved" and a.energy == blend.energy for a in blend.attempts)
    (True, True)
    """

    def __init__(self, method: MethodLike = BEZIER, settings: G2Settings = G2Settings(),
                 layouts: Optional[tuple[bool, ...]] = None) -> None:
        self.method = method_of(method)
        self.settings = settings
        self.layouts = self.method.g2_layouts if layouts is None else layouts

    def plan(self, datum: FloatArray, search: range) -> list[list[tuple[FloatArray, RunEntry]]]:
        """The stages of configurations (turned datum, run entry) in plan order."""
        method, settings = self.method, self.settings
        single = [e for e in run_sizes(search, method, settings.shares, step=settings.size_step) if e[3] in self.layouts]
        groups = [single]
        for total in sorted({sum(pieces) for pieces in settings.chain_pieces}):     # fewest Euler pieces first
            pieces = tuple(p for p in settings.chain_pieces if sum(p) == total)
            groups.append([e for e in run_sizes(search, method, settings.shares, pieces) if e[3] in self.layouts])
        stages = []
        for entries in groups:
            stage = [(turned, entry) for turned in windings(datum) for entry in entries]
            stages.append(sorted(stage, key=lambda item: max(item[1][0])))     # smaller n first
        return [s for s in stages if s]

    def solve(self, ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
              polygon_size: Optional[int] = None, max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE) -> G2Blend:
        method, settings = self.method, self.settings
        search = search_sizes(polygon_size, max_polygon_size)
        data = g2_datum(ps, ts, ks, pe, te, ke)
        datum = data.datum
        words = (f"no G2 {method.label} blend meets the data (k_S chord = {datum[2]:.6g}, k_E chord = "
                 f"{datum[3]:.6g}) {span(search)}")
        if not np.abs(datum[2:]).max() <= settings.max_curvature_chord:
            raise NoSolutionError(f"{words}: an end curvature times the chord beyond {settings.max_curvature_chord:g}, "
                                  f"which no Euler runs of these polygon sizes reach")
        attempts: list[Attempt] = []
        for stage, configurations in enumerate(self.plan(datum, search), start=1):
            terms = [g2_terms(sizes, method, ratio, joined, pieces) for _, (sizes, pieces, ratio, joined) in configurations]
            blends: dict[int, G2Blend] = {}

            def accept(k: int, run: RunCurves) -> Optional[str]:
                blend = place(run, configurations[k][0], data, method)
                if not meets_g2_ends(blend.segments, data, settings.curvature_tolerance, run, method):
                    return "misses the end conditions"
                blends[k] = blend
                return None

            best, _, stage_attempts = choose_runs(datum, [(turned, t) for (turned, _), t in zip(configurations, terms)],
                                                  [describe(turned, entry) for turned, entry in configurations], stage,
                                                  method, settings.most_extrema, settings.margin, accept)
            attempts += stage_attempts
            if best is not None:
                chosen = blends[best]
                attempt = stage_attempts[best]
                chosen.extrema, chosen.energy, chosen.kappa_max = int(attempt.extrema), attempt.energy, attempt.kappa_max
                chosen.attempts = tuple(attempts)
                return chosen
        raise NoSolutionError(f"{words}{circle_note(datum, abs(data.chord))}; {summary(attempts)}",
                              attempts=[str(a) for a in attempts])


def hermite_g2(
    ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float, *,
    method: MethodLike = BEZIER, polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> G2Blend:
    """The planar G2 Hermite Euler blend from P_S along T_S with signed curvature k_S to P_E
    along T_E with k_E (G2Hermite(method).solve).

    End points exact, end tangents within MAX_TANGENT_ERROR, end curvatures within
    CURVATURE_TOLERANCE (|k| + 1/chord), G2 joints, at most MAX_EXTREMA interior curvature
    extrema (proved), the fairest of the configurations tried.  Raises an input error for
    invalid data and NoSolutionError when none passes.

    >>> blend = hermite_g2([0, 0], [1, 0], 0.0, [1, 1], [0, 1], 1.0, method="bezier")
    >>> blend.degree == max(blend.sizes), blend.turning
    (True, 1.5707963267948966)
    """
    return G2Hermite(method).solve(ps, ts, ks, pe, te, ke, polygon_size=polygon_size,
                                   max_polygon_size=max_polygon_size)
