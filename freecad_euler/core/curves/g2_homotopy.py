"""Solving the G2 run equations (g2_runs.py) of many configurations at once: a homotopy from
the straight polygon, and the candidate curves of the solutions.

Every row is one datum (a_S, a_E, k_S chord, k_E chord) with one configuration's terms
(a G2Stack row).  solve() continues the solution of the straight polygon (the data 0: l =
1 / |sum omega|, u_a = u_b = 0) along lambda data, lambda 0 -> 1, by Newton's method in
adaptive steps (numerics.homotopy.continuation), and where that path folds, first to the
circular arc of the same turning (g2_runs.arc_data), then to the data; then Newton to the
final residual.  Overflow is detected (non-finite values stop a row), never reported.
choose_runs() chooses among the solved curves as every searching solver does (fairness.judge);
g2_datum, world_segments and meets_g2_ends are the data, the placement and the end contract
of every G2 curve of runs (the blend of blends/hermite_g2.py, the one cubic of
fillets/curved_corner.py).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..checks import MAX_TANGENT_ERROR, as_vector, check_chord, check_tangent

from ..fairness.order import Attempt, Outcome
from ..fairness.judge import select
from ..methods import EulerMethod
from ..numerics.homotopy import continuation, newton
from ..numerics.vectors import angle_between
from .segments import Segment
from .g2_runs import G2Stack, G2Terms, arc_data, canonical_polygons, residual, stack_terms

FloatArray = NDArray[np.float64]

#: Newton residual accepted on the homotopy's way, and at its end.
PATH_RESIDUAL = 1e-9
FINAL_RESIDUAL = 1e-14
#: Newton iterations per homotopy step.
STEP_ITERATIONS = 8
#: Smallest homotopy step before a row gives up (four halvings without progress: a fold of
#: the path; smaller steps rescued no configuration that changed an answer, measured on the
#: G2 data of docs/comparison.md and |k| chord <= 20).
MIN_STEP = 1.0 / 16.0


def _positive_edge(x: FloatArray) -> FloatArray:
    """Iterates with l <= 0 are invalid (NaN: the row fails)."""
    x[:, 0] = np.where(x[:, 0] > 0.0, x[:, 0], np.nan)
    return x


def solve(data: FloatArray, stack: G2Stack, method: EulerMethod) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Solve the G2 equations of every row (datum (K, 4), the stack's row of terms) by the
    homotopy of the module docstring; returns x = (l, u_a, u_b) (K, 3) and where solved."""
    taken: dict[bytes, G2Stack] = {}

    def equations(x: FloatArray, datum: FloatArray, rows: NDArray[np.int_]):
        key = rows.tobytes()
        if key not in taken:            # Newton asks for the same rows at every step
            taken.clear()
            taken[key] = stack.take(rows)
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            return residual(x, datum, taken[key], method)

    straight = np.zeros((len(data), 3))
    straight[:, 0] = 1.0 / np.abs(stack.omega.sum(axis=1))
    zero = np.zeros_like(data)
    x, solved = continuation(equations, straight, zero, data, STEP_ITERATIONS, PATH_RESIDUAL, min_step=MIN_STEP,
                             project=_positive_edge)
    retry = np.flatnonzero(~solved)
    if retry.size:
        arc = arc_data(data[retry])
        on_arc, ok = continuation(equations, straight[retry], zero[retry], arc, STEP_ITERATIONS, PATH_RESIDUAL,
                                  rows=retry, min_step=MIN_STEP, project=_positive_edge)
        again, reached = continuation(equations, on_arc[ok], arc[ok], data[retry[ok]], STEP_ITERATIONS,
                                      PATH_RESIDUAL, rows=retry[ok], min_step=MIN_STEP, project=_positive_edge)
        x[retry[ok]] = again
        solved[retry[ok]] = reached
    if solved.any():
        keep = np.flatnonzero(solved)
        x[keep], ok = newton(equations, x[keep], data[keep], keep, STEP_ITERATIONS, FINAL_RESIDUAL, _positive_edge)
        size = np.abs(equations(x[keep], data[keep], keep)[0]).max(axis=-1)
        solved[keep] = ok | (size <= 1e2 * FINAL_RESIDUAL)
    return x, solved


@dataclass(slots=True)
class RunCurves:
    """A solved configuration: its terms, x = (l, u_a, u_b), the turning angles g, its curves'
    Euler polygons in the unit-chord frame (real (k, 2), the first curve from 0) and the
    scale of that placement (unit chord over the solved polygon's)."""

    terms: G2Terms
    x: FloatArray
    g: FloatArray
    polygons: list[FloatArray]
    scale: float


def solve_configurations(datum: FloatArray, configurations: list[tuple[FloatArray, G2Terms]],
                         method: EulerMethod) -> list[RunCurves | None]:
    """Solve the configurations (turned datum, terms) in one homotopy; each one's curves in
    the unit-chord frame (placed by the similarity taking its curves' ends to 0 and 1), or
    None where unsolved."""
    if not configurations:
        return []
    data = np.array([turned for turned, _ in configurations])
    x, solved = solve(data, stack_terms([terms for _, terms in configurations]), method)
    out: list[RunCurves | None] = []
    for (turned, terms), row, ok in zip(configurations, x, solved):
        if not ok:
            out.append(None)
            continue
        with np.errstate(over="ignore", invalid="ignore"):
            unit, g = canonical_polygons(row, turned, terms, method)
        start, end = method.curve_ends(unit[0])[0], method.curve_ends(unit[-1])[1]
        span = end - start
        if not (np.isfinite(span) and span != 0.0 and all(np.isfinite(p).all() for p in unit)):
            out.append(None)
            continue
        polygons = [(polygon - start) / span for polygon in unit]
        out.append(RunCurves(terms, row, g, [np.column_stack([p.real, p.imag]) for p in polygons], float(1.0 / abs(span))))
    return out


def choose_runs(datum: FloatArray, configurations: list[tuple[FloatArray, G2Terms]], labels: list[str], stage: int,
                method: EulerMethod, most: int, margin: float,
                accept: Callable[[int, RunCurves], Optional[str]]) -> tuple[Optional[int], list[RunCurves | None],
                                                                          list[Attempt]]:
    """Solve the configurations (in plan order) in one homotopy and choose the fairest
    valid one as every solver chooses (fairness.judge.select: metrics, sampled and exact
    extremum counts with the margin, at most `most` extrema, the fairness order, then
    accept(k, run), None where configuration k's curve passes its own tests); returns its
    index (or None), the solutions and the attempts (unsolved configurations included)."""
    runs = solve_configurations(datum, configurations, method)
    built = [k for k, run in enumerate(runs) if run is not None]
    curves = [[piece for polygon in runs[k].polygons for piece in method.bezier_spans(polygon)] for k in built]
    best, judged = select(curves, [labels[k] for k in built], stage, most, lambda j: accept(built[j], runs[built[j]]),
                          margin)
    attempts = dict(zip(built, judged))
    return (None if best is None else built[best], runs,
            [attempts.get(k) or Attempt(label, Outcome.UNSOLVED, stage, detail="the G2 equations unsolved")
             for k, label in enumerate(labels)])


#: Largest end-curvature error of a returned G2 curve, relative to |k| + 1 / chord.
CURVATURE_TOLERANCE = 1e-9


def check_curvature(value: object, what: str) -> float:
    """A finite signed curvature."""
    return float(as_vector(np.atleast_1d(value), what, 1, "a number")[0])


@dataclass(frozen=True)
class G2Datum:
    """Checked planar G2 data (P_S, T_S, k_S, P_E, T_E, k_E), the chord P_E - P_S as a
    complex number and the datum in the unit-chord frame (a_S, a_E, k_S chord, k_E chord)."""

    ps: FloatArray
    ts: FloatArray
    ks: float
    pe: FloatArray
    te: FloatArray
    ke: float
    chord: complex
    datum: FloatArray


def g2_datum(ps: ArrayLike, ts: ArrayLike, ks: float, pe: ArrayLike, te: ArrayLike, ke: float) -> G2Datum:
    """The checked data and their datum in the unit-chord frame (a_S, a_E principal)."""
    p_s, p_e = check_chord(ps, pe, 2)
    t_s, t_e = check_tangent(ts, "T_S", 2), check_tangent(te, "T_E", 2)
    k_s, k_e = check_curvature(ks, "k_S"), check_curvature(ke, "k_E")
    chord = complex(*(p_e - p_s))
    length = abs(chord)
    a_s, a_e = np.angle(complex(*t_s) / chord), np.angle(complex(*t_e) / chord)
    with np.errstate(over="ignore"):
        datum = np.array([a_s, a_e, k_s * length, k_e * length])
    return G2Datum(p_s, t_s, k_s, p_e, t_e, k_e, chord, datum)


def world_segments(run: RunCurves, data: G2Datum, method: EulerMethod) -> tuple[tuple[Segment, ...], list[FloatArray]]:
    """The solved curves placed by the similarity of the chord (unit-chord frame to P_S,
    P_E), the joints shared exactly, the ends set to P_S and P_E; and the world polygons."""
    world = []
    for polygon in run.polygons:
        z = complex(*data.ps) + data.chord * (polygon[:, 0] + 1j * polygon[:, 1])
        world.append(np.column_stack([z.real, z.imag]))
    segments = tuple(method.segment(*method.clamped(polygon)) for polygon in world)
    for before, after in zip(segments[:-1], segments[1:]):
        after.poles[0] = before.poles[-1]
    segments[0].poles[0], segments[-1].poles[-1] = data.ps, data.pe
    return segments, world


def meets_g2_ends(segments: Sequence[Segment], data: G2Datum, tolerance: float = CURVATURE_TOLERANCE,
                  run: Optional[RunCurves] = None, method: Optional[EulerMethod] = None) -> bool:
    """The contract at the ends: exact end points, end tangents within MAX_TANGENT_ERROR,
    end curvatures within tolerance (|k| + 1 / chord).  With the configuration's solution
    (run, method) the curvatures are measured in the frame of the unit chord, as
    |k chord - kappa chord| <= tolerance (|k chord| + 1), where they are free of the data's
    scale (a chord of 1e-300 has world curvatures whose powers underflow)."""
    first, last = segments[0], segments[-1]
    if not (np.array_equal(first.poles[0], data.ps) and np.array_equal(last.poles[-1], data.pe)):
        return False
    if max(angle_between(first.poles[1] - first.poles[0], data.ts),
           angle_between(last.poles[-1] - last.poles[-2], data.te)) > MAX_TANGENT_ERROR:
        return False
    if run is not None and method is not None:
        ends = [method.segment(*method.clamped(run.polygons[k])) for k in (0, -1)]
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            k0 = float(ends[0].curvature([ends[0].domain[0]])[0])
            k1 = float(ends[1].curvature([ends[1].domain[1]])[0])
        return bool(abs(k0 - data.datum[2]) <= tolerance * (abs(data.datum[2]) + 1.0)
                    and abs(k1 - data.datum[3]) <= tolerance * (abs(data.datum[3]) + 1.0))
    chord = abs(data.chord)
    k0, k1 = float(first.curvature([first.domain[0]])[0]), float(last.curvature([last.domain[1]])[0])
    return (abs(k0 - data.ks) <= tolerance * (abs(data.ks) + 1.0 / chord)
            and abs(k1 - data.ke) <= tolerance * (abs(data.ke) + 1.0 / chord))
