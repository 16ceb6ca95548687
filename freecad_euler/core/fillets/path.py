"""Rounding the corners of a chain of straight and curved edges (2D).

A chain is its vertices P_0, P_1, ... and, per edge k from P_k to P_k+1, either a straight
line (the chord) or a curved edge: anything with an arc length ``length`` and a
``frame(s)`` giving point, unit tangent and signed curvature at arc length s from P_k
(``CurvedEdge``; ``CircularArc`` is the exact one for arcs of circles).

* A corner between two lines is rounded by fillet_polyline's line-line engine: the chain
  is cut into its maximal runs of lines, each an open polyline (or the whole chain a
  closed one when it has no curved edge), with the chain's corners of that run.
* A corner at which the two edges are already tangent (|turn| < TANGENT_TOLERANCE, a
  slot's line-arc joints) is left as it is and listed in ``skipped`` and ``tangent``.
* A corner next to a curved edge, at an angle, is rounded by
  curved_corner.corner_next_to_curves (docs/method.md §3.3): its setback is an arc length
  measured from the corner along each neighbour, and the neighbour is trimmed there (its
  kept stretch is a ``CurvedPiece``).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Mapping, Optional, Protocol, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import checks
from .curved_corner import CurvedCorner, corner_next_to_curves
from ..errors import EulerFilletError
from .half import half_shape
from ..methods import BEZIER, EulerMethod, MethodLike, method_of
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE
from .polyline import MEET_TOLERANCE, FilletResult, fillet_polyline
from ..curves.segments import Segment, SegmentKind
from ..numerics.vectors import angle_between

FloatArray = NDArray[np.float64]

#: Relative accuracy (of log size) and steps at most of the setback solved for a deviation
#: or a smallest radius next to a curve; the farthest such a setback may reach along the
#: shorter neighbour.
SIZE_TOLERANCE = 1e-12
SIZE_STEPS = 40
SETBACK_REACH = 0.999
#: Turning (rad) below which a corner next to a curved edge counts as tangent (a Sketcher
#: tangency is solved to about 1e-10; a real corner turns by far more).
TANGENT_TOLERANCE = 1e-6


class CurvedEdge(Protocol):
    """A curved chain edge in path direction."""

    length: float

    def frame(self, s: float) -> tuple[FloatArray, FloatArray, float]:
        """(point, unit tangent, signed curvature) at arc length s in [0, length] from the start."""
        ...


@dataclass(frozen=True)
class CircularArc:
    """An arc of a circle in path direction: centre, radius r > 0, start angle phi_0 and
    signed sweep (> 0 counter-clockwise).  At arc length s: phi = phi_0 + s / r * sign,
    P = C + r (cos phi, sin phi), T = sign (-sin phi, cos phi), kappa = sign / r."""

    center: tuple[float, float]
    radius: float
    start_angle: float
    sweep: float

    @property
    def length(self) -> float:
        return abs(self.sweep) * self.radius

    def frame(self, s: float) -> tuple[FloatArray, FloatArray, float]:
        sign = 1.0 if self.sweep > 0 else -1.0
        phi = self.start_angle + sign * s / self.radius
        c, d = np.cos(phi), np.sin(phi)
        point = np.asarray(self.center, dtype=float) + self.radius * np.array([c, d])
        return point, sign * np.array([-d, c]), sign / self.radius


@dataclass(slots=True, eq=False)
class CurvedPiece:
    """The kept stretch [start, end] (arc lengths from the edge's start) of curved edge ``edge``."""

    edge: int
    start: float
    end: float
    corner: Optional[int] = None


Piece = Union[Segment, CurvedPiece]


@dataclass(eq=False)
class ChainResult:
    """A rounded chain: its pieces in path order (fillet and line Segments, CurvedPieces)
    and, per rounded corner (chain vertex), the same records as FilletResult; ``skipped``:
    corners left as they are (nearly straight or tangent), ``tangent``: those whose edges
    meet tangentially next to a curved edge."""

    closed: bool
    method: EulerMethod
    pieces: Sequence[Piece]
    skipped: list[int]
    tangent: list[int]
    degrees: dict[int, int] = field(default_factory=dict)
    polygon_sizes: dict[int, int] = field(default_factory=dict)
    setbacks: dict[int, float] = field(default_factory=dict)
    max_curvature: dict[int, float] = field(default_factory=dict)
    polygon_sizes_out: dict[int, int] = field(default_factory=dict)
    setbacks_out: dict[int, float] = field(default_factory=dict)

    @property
    def segments(self) -> Sequence[Piece]:
        """The pieces (what FilletResult calls its segments)."""
        return self.pieces

    def add(self, result: FilletResult, vertex: Sequence[int]) -> None:
        """Take over a line run's FilletResult, its local vertex v being chain vertex vertex[v]."""
        for name in ("degrees", "polygon_sizes", "setbacks", "max_curvature", "polygon_sizes_out", "setbacks_out"):
            getattr(self, name).update({vertex[v]: value for v, value in getattr(result, name).items()})
        self.skipped += [vertex[v] for v in result.skipped]


def _sizes_by_corner(value: object, wanted: list[int], order: list[int], vertex_count: int, what: str) -> dict:
    """A scalar, one value per vertex or one per listed corner -> {corner: value}."""
    if np.ndim(value) == 0:
        return {c: value for c in wanted}
    values = list(value)  # type: ignore[arg-type]
    if len(values) == vertex_count:
        return {c: values[c] for c in wanted}
    if len(values) == len(order):
        return dict(zip(order, values))
    raise EulerFilletError(f"{what}: expected one value, one per vertex ({vertex_count}) or one per rounded "
                           f"corner ({len(order)}), got {len(values)}")


def _curved_size(value: object, corner: int, size_kind: str) -> object:
    """A corner next to a curve takes one size, or in the setback mode an (L_in, L_out)
    pair of arc lengths along the incoming and the outgoing neighbour."""
    if np.ndim(value) == 0:
        return value
    if size_kind != "setback":
        raise EulerFilletError(f"corner {corner}: {size_kind}: expected one number; only setback takes "
                               "(L_in, L_out) pairs")
    pair = checks.as_vector(value, f"corner {corner}: setback pair", 2)
    return tuple(checks.positive_sizes(pair, [corner, corner], "setback").tolist())


def _line_runs(curved: set[int], edge_count: int, closed: bool) -> list[list[int]]:
    """Maximal runs of consecutive straight edges, in path order (a closed chain's runs
    start after a curved edge)."""
    order = list(range(edge_count))
    if closed:
        first = min(curved)
        order = order[first + 1:] + order[: first + 1]
    runs, run = [], []
    for k in order:
        if k in curved:
            if run:
                runs.append(run)
            run = []
        else:
            run.append(k)
    if run:
        runs.append(run)
    return runs


def _overlap(edge: int, trims: FloatArray, length: float, what: str, vertex_count: int) -> str:
    a, b = edge, (edge + 1) % vertex_count
    return (f"corner {a if trims[0] else b}: setbacks {trims[0]:.6g} + {trims[1]:.6g} overlap on the {what} "
            f"{a}-{b} of length {length:.6g}")


def _trim_run(pieces: list[Segment], run: list[int], trims: FloatArray, vertex_count: int) -> list[Segment]:
    """A line run's pieces with its first and last line cut back by the setbacks of the
    fillets next to curves at the run's ends; a line they consume exactly (within
    MEET_TOLERANCE) is left out, the fillets then meet."""
    for end, edge, at in ((0, run[0], 0), (-1, run[-1], 1)):
        cut = trims[edge, at]
        if not cut or not pieces:      # nothing to cut, or the start's cut consumed the run's one line
            continue
        piece = pieces[end]
        poles = piece.poles.copy()
        length = float(np.linalg.norm(poles[1] - poles[0]))
        if piece.kind == SegmentKind.LINE and abs(cut - length) <= MEET_TOLERANCE * length:
            pieces.pop(end)
            continue
        if piece.kind != SegmentKind.LINE or cut > length:
            left = length if piece.kind == SegmentKind.LINE else 0.0
            raise EulerFilletError(f"corner {(edge + at) % vertex_count}: setback {cut:.6g} is longer than what the "
                                   f"other fillet leaves of the line {edge}-{(edge + 1) % vertex_count} "
                                   f"({left:.6g})")
        unit = (poles[1] - poles[0]) / length
        poles[at] = poles[at] + (cut if at == 0 else -cut) * unit
        pieces[end] = Segment(SegmentKind.LINE, 1, poles)
    return pieces


def _edge_length(pts: FloatArray, curves: Mapping[int, CurvedEdge], k: int) -> float:
    return curves[k].length if k in curves else float(np.linalg.norm(pts[(k + 1) % len(pts)] - pts[k]))


def _curved_setback(pts: FloatArray, curves: Mapping[int, CurvedEdge], c: int, edge_count: int, size_kind: str,
                    size: object, solve) -> tuple[tuple[float, float], Optional[CurvedCorner]]:
    """The setbacks (L_in, L_out) of corner c next to a curved edge (the arc lengths from the
    corner along the incoming and the outgoing neighbour) and, where finding them needed
    one, the fillet there: setback = the size or its (L_in, L_out) pair; fraction = of the
    shorter neighbour; deviation = distance from the corner to the fillet's curvature
    extremum (CurvedCorner.extremum: the halves' join, or the cubic's extremum);
    min_radius = 1 / the fillet's largest curvature; the last three symmetric.  The last two are
    solved for by secant steps on log L from the line-line corner's ratio (§2.1: L_S / L_E
    and L_S kappa_max of the symmetric corner of the same turning); ``solve(L)`` is the
    fillet at setback L."""
    lengths = [_edge_length(pts, curves, k) for k in ((c - 1) % edge_count, c % edge_count)]
    if isinstance(size, tuple):
        return size, None
    upper = 0.5 if size_kind == "fraction" else checks.MAX_COORDINATE
    size = float(checks.positive_sizes([size], [c], size_kind, upper)[0])
    if size_kind == "fraction":
        return (size * min(lengths),) * 2, None
    if size_kind == "setback":
        return (size, size), None
    shape = half_shape(np.array([max(angle_between(*_tangents(pts, curves, c, edge_count)), checks.STRAIGHT_TOLERANCE)]),
                       FIRST_POLYGON_SIZE, BEZIER)
    per_size = float(shape.setback[0] / (shape.deviation[0] if size_kind == "deviation" else 1.0 / shape.curvature[0]))

    def measure(corner: CurvedCorner) -> float:
        if size_kind == "deviation":
            return float(np.linalg.norm(corner.extremum - pts[c]))
        return 1.0 / corner.max_curvature

    longest = SETBACK_REACH * min(lengths)
    guesses = [min(size * per_size, longest)]
    values = []
    unreachable = f"corner {c}: no setback along the neighbours gives the {size_kind} {size:.6g}"
    for _ in range(SIZE_STEPS):
        try:
            corner = solve((guesses[-1], guesses[-1]))
        except EulerFilletError as exc:
            reason = str(exc).removeprefix(f"corner {c}: ")
            raise EulerFilletError(f"{unreachable}: at setback {guesses[-1]:.6g}, {reason}") from exc
        values.append(np.log(measure(corner) / size))
        if abs(values[-1]) <= SIZE_TOLERANCE:
            return (guesses[-1], guesses[-1]), corner
        if len(values) == 1 or values[-1] == values[-2]:
            step = -values[-1]
        else:
            step = -values[-1] * (np.log(guesses[-1]) - np.log(guesses[-2])) / (values[-1] - values[-2])
        following = float(np.exp(np.log(guesses[-1]) + step))
        if following >= longest and guesses[-1] >= longest:
            break
        guesses.append(min(following, longest))
    raise EulerFilletError(f"{unreachable} (the neighbours are {lengths[0]:.6g} and {lengths[1]:.6g} long)")


def _tangents(pts: FloatArray, curves: Mapping[int, CurvedEdge], v: int, edge_count: int) -> tuple[FloatArray, FloatArray]:
    """Unit tangents of the edges into and out of vertex v."""
    k_in, k_out = (v - 1) % edge_count, v % edge_count
    t_in = curves[k_in].frame(curves[k_in].length)[1] if k_in in curves else pts[v] - pts[v - 1]
    t_out = curves[k_out].frame(0.0)[1] if k_out in curves else pts[(v + 1) % len(pts)] - pts[v]
    return t_in / np.linalg.norm(t_in), t_out / np.linalg.norm(t_out)


def _check_trims(pts: FloatArray, curves: Mapping[int, CurvedEdge], trims: FloatArray) -> None:
    """Refuse setbacks of fillets next to curves that do not fit on an edge."""
    count = len(pts)
    for k in np.flatnonzero(trims.sum(axis=1)).tolist():
        length = _edge_length(pts, curves, k)
        what = "curved edge" if k in curves else "line"
        c = k if trims[k, 0] >= trims[k, 1] else (k + 1) % count
        if trims[k].max() > length * (1.0 + MEET_TOLERANCE):
            raise EulerFilletError(f"corner {c}: setback {trims[k].max():.6g} is longer than the neighbouring "
                                   f"{what} {k}-{(k + 1) % count} of length {length:.6g}")
        if trims[k].sum() > length * (1.0 + MEET_TOLERANCE):
            raise EulerFilletError(_overlap(k, trims[k], length, what, count))


def _curved_fillet(pts: FloatArray, curves: Mapping[int, CurvedEdge], c: int, edge_count: int,
                   setbacks: tuple[float, float], method: EulerMethod, polygon_size: Optional[int],
                   max_polygon_size: int) -> CurvedCorner:
    """The fillet at corner c next to a curved edge, from the neighbours' states at the
    setbacks (L_in, L_out); an unequal pair no fillet reaches is refused naming both."""
    k_in, k_out = (c - 1) % edge_count, c % edge_count
    setback_in, setback_out = setbacks
    if k_in in curves:
        p_s, t_s, k_s = curves[k_in].frame(curves[k_in].length - setback_in)
    else:
        t_s = (pts[c] - pts[k_in]) / _edge_length(pts, curves, k_in)
        p_s, k_s = pts[c] - setback_in * t_s, 0.0
    if k_out in curves:
        p_e, t_e, k_e = curves[k_out].frame(setback_out)
    else:
        t_e = (pts[(c + 1) % len(pts)] - pts[c]) / _edge_length(pts, curves, k_out)
        p_e, k_e = pts[c] + setback_out * t_e, 0.0
    try:
        return corner_next_to_curves(p_s, t_s, k_s, p_e, t_e, k_e, method=method, label=c,
                                     polygon_size=polygon_size, max_polygon_size=max_polygon_size)
    except EulerFilletError as exc:
        if setback_in == setback_out:
            raise
        reason = str(exc).removeprefix(f"corner {c}: ")
        raise EulerFilletError(f"corner {c}: setbacks (L_in, L_out) = ({setback_in:.6g}, {setback_out:.6g}), "
                               f"ratio L_out/L_in = {setback_out / setback_in:.6g}, cannot be met: {reason}") from exc


def tangent_vertices(points: ArrayLike, curves: Mapping[int, CurvedEdge], closed: bool) -> list[int]:
    """The corners next to a curved edge at which the two edges meet tangentially (turning
    less than TANGENT_TOLERANCE): joints with no corner to round."""
    pts = np.asarray(points, dtype=float)
    edge_count = len(pts) if closed else len(pts) - 1
    found = []
    for v in range(0 if closed else 1, edge_count if closed else len(pts) - 1):
        if {(v - 1) % edge_count, v % edge_count} & set(curves) and \
                angle_between(*_tangents(pts, curves, v, edge_count)) < TANGENT_TOLERANCE:
            found.append(v)
    return found


def fillet_chain(
    points: ArrayLike,
    curves: Mapping[int, CurvedEdge],
    *,
    closed: bool,
    method: MethodLike = BEZIER,
    setback: object = None,
    deviation: object = None,
    fraction: object = None,
    min_radius: object = None,
    corners: Optional[Sequence[int]] = None,
    polygon_size: Optional[int] = None,
    max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE,
) -> ChainResult:
    """Round the corners of a chain of lines and curved edges; the options as fillet_polyline's.

    ``points``: the vertices (closed: m, edge m-1 back to P_0; open: m + 1 for m edges);
    ``curves``: {edge index: CurvedEdge} (the other edges are straight).  Without curved
    edges this is fillet_polyline itself.
    """
    closed = checks.flag(closed, "closed")
    method = method_of(method)
    options = dict(method=method, polygon_size=polygon_size, max_polygon_size=max_polygon_size)
    sizes = {"setback": setback, "deviation": deviation, "fraction": fraction, "min_radius": min_radius}
    pts = checks.as_points(points, "chain")
    if closed and len(pts) > 1 and np.array_equal(pts[0], pts[-1]):
        pts = pts[:-1]
    edge_count = len(pts) if closed else len(pts) - 1
    curved = {int(k) for k in curves}
    if not curved:
        result = fillet_polyline(pts, closed=closed, corners=corners, **options, **sizes)
        return ChainResult(closed, method, result.segments, list(result.skipped), [], dict(result.degrees),
                           dict(result.polygon_sizes), dict(result.setbacks), dict(result.max_curvature),
                           dict(result.polygon_sizes_out), dict(result.setbacks_out))
    if pts.shape[1] != 2:
        raise EulerFilletError("chain: a chain with curved edges must be planar (2D points)")
    if edge_count < 2 or not curved <= set(range(edge_count)):
        raise EulerFilletError(f"chain: {edge_count} edges, curved edges {sorted(curved)}; at least two "
                               "edges are needed and the curved ones must be among them")
    size_kind, value = checks.one_size(sizes)
    vertex_count = len(pts)
    first, stop = (0, vertex_count) if closed else (1, vertex_count - 1)
    order = list(range(first, stop)) if corners is None else [int(c) for c in corners]
    for c in order:
        if not first <= c < stop:
            raise EulerFilletError(f"corner {c}: cannot be rounded, it is an end point of the open chain "
                                   f"or out of range 0..{vertex_count - 1}")
    wanted = sorted(set(order))
    by_corner = _sizes_by_corner(value, wanted, order, vertex_count, size_kind)

    joints = set(tangent_vertices(pts, curves, closed))
    tangent = [c for c in wanted if c in joints]
    at_angle = [c for c in wanted if {(c - 1) % edge_count, c % edge_count} & curved and c not in joints]
    result = ChainResult(closed, method, [], list(tangent), list(tangent))
    trims = np.zeros((edge_count, 2))       # per edge: arc length cut at its start, at its end
    fillets = {}
    for c in at_angle:
        by_corner[c] = _curved_size(by_corner[c], c, size_kind)
    for c in at_angle:
        def solve(setbacks: tuple[float, float], c: int = c) -> CurvedCorner:
            return _curved_fillet(pts, curves, c, edge_count, setbacks, method, polygon_size, max_polygon_size)

        setbacks, fillets[c] = _curved_setback(pts, curves, c, edge_count, size_kind, by_corner[c], solve)
        trims[(c - 1) % edge_count, 1], trims[c % edge_count, 0] = setbacks
        result.setbacks[c], result.setbacks_out[c] = setbacks
    _check_trims(pts, curves, trims)
    for c in at_angle:
        if fillets[c] is None:
            fillets[c] = _curved_fillet(pts, curves, c, edge_count, (result.setbacks[c], result.setbacks_out[c]),
                                        method, polygon_size, max_polygon_size)
        corner = fillets[c]
        result.degrees[c], result.polygon_sizes[c] = corner.degree, corner.polygon_size
        result.polygon_sizes_out[c] = corner.polygon_size
        result.max_curvature[c] = corner.max_curvature
    pieces: list[Piece] = []
    runs = _line_runs(curved, edge_count, closed)
    run_of = {run[0]: run for run in runs}
    start = min(curved) if closed else 0
    k, covered = start, 0
    while covered < edge_count:
        if k in fillets:
            pieces += [dataclasses.replace(s, corner=k) for s in fillets[k].segments]
        if k in curved:
            kept = (trims[k, 0], curves[k].length - trims[k, 1])
            if kept[1] - kept[0] > MEET_TOLERANCE * curves[k].length:    # else the fillets meet on it
                pieces.append(CurvedPiece(k, *kept))
            k, covered = (k + 1) % edge_count, covered + 1
            continue
        run = run_of[k]
        vertex = [(k + j) % vertex_count for j in range(len(run) + 1)]
        local = [j for j, v in enumerate(vertex[1:-1], start=1) if v in by_corner and v not in tangent]
        run_points = np.array([pts[v] for v in vertex])
        if local:
            run_sizes = {size_kind: [by_corner[vertex[j]] for j in local]}
            rounded = fillet_polyline(run_points, closed=False, corners=local, **options, **run_sizes)
            result.add(rounded, vertex)
            run_pieces = [dataclasses.replace(s, corner=None if s.corner is None else vertex[s.corner])
                          for s in rounded.segments]
        else:
            run_pieces = [Segment(SegmentKind.LINE, 1, run_points[j:j + 2].copy()) for j in range(len(run))]
        pieces += _trim_run(run_pieces, run, trims, vertex_count)
        k, covered = (run[-1] + 1) % edge_count, covered + len(run)
    result.pieces = pieces
    result.skipped.sort()
    return result
