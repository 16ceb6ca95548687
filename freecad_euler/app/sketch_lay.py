"""Laying the in-sketch Euler fillets from their corners: what the sketch shows, from its sharp profile.

The records (``sketch_records``) link the defining edges through their rounded corners into
*chains*: a fillet joins the end of its incoming edge to the end of its outgoing one, each
end of an edge has at most one fillet, so the links form open paths and cycles.  Each chain
is a path for the core's one rounding pipeline (``core.fillets.path.fillet_path``): its
vertices are the defining edges' end points (the corners as the solver left them), its
curved edges the defining arcs, ellipse arcs and B-splines (``PathCurve``), its corners the
recorded ones, rounded with their recorded options (one call per chain and set of options).
So each fillet is, after every solve, the fillet ``make_fillet`` gives the same corner of
the sharp profile: the same function of the same numbers.

What is laid (``Laid``): per fillet, its curve (the B-spline method's cubic, or the Bezier
method's two halves joined exactly into one B-spline, knots 0, 1, 2, by
``part_curves.joined_curve``); per defining edge, its piece between the fillets at its ends
(a line from the one fillet's end point to the other's, so that they meet exactly; an arc,
ellipse arc or B-spline cut at the setbacks, the same curve).  A piece the fillets consume
entirely, and a fillet whose corner no longer has one (nearly straight, tangent, or no
fillet of its size fits after an edit: ``unrounded`` says why), are shown as construction
geometry; the corner is then sharp, its pieces reaching it.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.edge_geometry import JOIN_TOLERANCE
from freecad_euler.app.part_curves import joined_curve
from freecad_euler.app.path_curve import PathCurve
from freecad_euler.app.sketch_records import END, START, FilletRecord, SketchRecords
from freecad_euler.core import CornerStatus, fillet_path
from freecad_euler.core.errors import EulerFilletError, NoSolutionError
from freecad_euler.core.fillets.path import MEET_TOLERANCE
from freecad_euler.core.methods import method_of
from freecad_euler.core.sizes import size_kind_of

#: Geometry that can be a defining edge: open curves with two end points.
EDGE_TYPES = (Part.LineSegment, Part.ArcOfConic, Part.BSplineCurve)


@dataclass
class Chain:
    """Defining edges linked by fillets: ``edges`` (geometry indices) in path order, ``forward``
    (the path runs from the edge's start to its end), ``closed``, and per rounded corner
    ``links``: (fillet index, reversed: the path meets the fillet's outgoing edge first)."""

    edges: list[int]
    forward: list[bool]
    closed: bool
    links: list[tuple[int, bool]]

    def vertex(self, j: int) -> int:
        """The path vertex of link j: between edge j and edge j + 1."""
        return (j + 1) % len(self.edges) if self.closed else j + 1


def _far_end(pos: int) -> int:
    return END if pos == START else START


def _walk(fillets: list[FilletRecord], at: dict, geo: int, enter: int) -> Chain:
    """The chain from edge ``geo`` entered at its end ``enter``, along the links."""
    edges, forward, links = [], [], []
    g, p = geo, enter
    while True:
        edges.append(g)
        forward.append(p == START)
        link = at.get((g, _far_end(p)))
        if link is None:
            return Chain(edges, forward, False, links)
        k, side = link
        fillet = fillets[k]
        links.append((k, side == "out"))
        g, p = fillet.ends[1] if side == "in" else fillet.ends[0]
        if (g, p) == (geo, enter):
            return Chain(edges, forward, True, links)
        if g in edges:        # an edge met twice (the records cross themselves): stop here
            links.pop()
            return Chain(edges, forward, False, links)


def chains_of(fillets: list[FilletRecord]) -> list[Chain]:
    """The chains of the fillets' defining edges, each walked the way most of its fillets run."""
    at = {}
    for k, fillet in enumerate(fillets):
        at[fillet.ends[0]] = (k, "in")
        at[fillet.ends[1]] = (k, "out")
    order = list(dict.fromkeys(g for f in fillets for g in (f.edge_in, f.edge_out)))
    chains, seen = [], set()

    def add(geo, enter):
        chain = _walk(fillets, at, geo, enter)
        if 2 * sum(rev for _, rev in chain.links) > len(chain.links):     # walk it the other way
            last, pos = chain.edges[-1], (START if chain.forward[-1] else END)
            chain = _walk(fillets, at, last, _far_end(pos)) if not chain.closed else \
                _walk(fillets, at, geo, _far_end(enter))
        seen.update(chain.edges)
        chains.append(chain)

    for geo in order:                               # open chains, from a free end
        for pos in (START, END):
            if geo not in seen and (geo, pos) not in at:
                add(geo, pos)
    for geo in order:                               # the rest are cycles
        if geo not in seen:
            add(geo, START)
    return chains


@dataclass
class LaidFillet:
    """A corner's fillet along a path: its curve, its ends on the incoming and on the outgoing
    edge, and its setbacks (L_in, L_out)."""

    curve: object
    start: np.ndarray
    end: np.ndarray
    setbacks: tuple[float, float]

    @classmethod
    def of(cls, segments: list, setbacks: tuple[float, float]) -> "LaidFillet":
        """From the core's segments of the fillet (in path order)."""
        return cls(joined_curve(segments), segments[0].poles[0][:2], segments[-1].poles[-1][:2], tuple(setbacks))

    def reversed(self) -> "LaidFillet":
        """The same fillet along the path run the other way."""
        return LaidFillet(self.curve, self.end, self.start, self.setbacks[::-1])


@dataclass
class Laid:
    """What to lay: {geometry index: curve} (None: keep the curve as it is), the geometry to
    show as construction (``hidden``: the defining edges too), per fillet laid its
    ``LaidFillet`` (along its record: from its incoming edge), and per fillet not laid, why
    (``unrounded``: the refusal, or None where its corner has nothing to round)."""

    curves: dict[int, Optional[object]] = field(default_factory=dict)
    hidden: set[int] = field(default_factory=set)
    fillets: dict[int, LaidFillet] = field(default_factory=dict)
    unrounded: dict[int, Optional[EulerFilletError]] = field(default_factory=dict)


def trimmed_curve(geo, cuts: dict) -> object:
    """A copy of sketch curve ``geo`` cut at {end (START / END): parameter}: the same circle,
    ellipse or B-spline, on the shorter parameter range."""
    first = cuts.get(START, geo.FirstParameter)
    last = cuts.get(END, geo.LastParameter)
    curve = geo.copy()
    if isinstance(curve, Part.BSplineCurve):
        curve.segment(first, last)
    else:
        curve.setParameterRange(first, last)
    return curve


def _ends(geo, forward: bool) -> tuple[np.ndarray, np.ndarray]:
    a, b = np.array(tuple(geo.StartPoint))[:2], np.array(tuple(geo.EndPoint))[:2]
    return (a, b) if forward else (b, a)


class _ChainLaying:
    """One chain: its path, its corners rounded per set of options (or as ``known``), its pieces."""

    def __init__(self, chain: Chain, geometry: list, fillets: list[FilletRecord], laid: Laid) -> None:
        self.chain, self.geometry, self.fillets, self.laid = chain, geometry, fillets, laid
        self.at: dict[int, LaidFillet] = {}       # path vertex -> its fillet, along the path
        self.points, self.curves, self.meets = self.path()

    def path(self) -> tuple[np.ndarray, dict, list[bool]]:
        """(vertices, {edge: PathCurve}, per link whether its edges meet)."""
        chain, geometry = self.chain, self.geometry
        ends = [_ends(geometry[g], f) for g, f in zip(chain.edges, chain.forward)]
        points = [a for a, _ in ends] + ([] if chain.closed else [ends[-1][1]])
        points = np.array(points)
        span = max(float(np.ptp(points, axis=0).max()), 1.0)
        meets = [np.linalg.norm(ends[j][1] - ends[(j + 1) % len(ends)][0]) <= JOIN_TOLERANCE * span
                 for j in range(len(chain.links))]
        curves = {k: PathCurve(geometry[g].toShape(), f) for k, (g, f) in enumerate(zip(chain.edges, chain.forward))
                  if not isinstance(geometry[g], Part.LineSegment)}
        return points, curves, meets

    def round(self, known: dict[int, LaidFillet]) -> None:
        """Each corner's fillet: ``known`` (along its record), or rounded by the core."""
        groups: dict[tuple, list[tuple[int, int, bool]]] = {}
        for j, ((k, reverse), joined) in enumerate(zip(self.chain.links, self.meets)):
            vertex = self.chain.vertex(j)
            if not joined:
                self.laid.unrounded[k] = NoSolutionError("its edges no longer meet at the corner")
            elif k in known:
                self.at[vertex] = known[k].reversed() if reverse else known[k]
            else:
                groups.setdefault(self.fillets[k].group(), []).append((vertex, k, reverse))
        for (method, mode, polygon_size, max_polygon_size), members in groups.items():
            members.sort()        # in vertex order: sizes per corner then also read as sizes per vertex
            sizes = [self.fillets[k].size_entry(reverse) for _, k, reverse in members]
            try:
                path = fillet_path(self.points, self.curves, closed=self.chain.closed, method=method_of(method),
                                   corners=[v for v, _, _ in members], polygon_size=polygon_size or None,
                                   max_polygon_size=max_polygon_size, skip_refused=True,
                                   **{size_kind_of(mode).value: sizes})
            except EulerFilletError as error:
                self.laid.unrounded.update({k: error for _, k, _ in members})
                continue
            self._take(path, members)
        self._check_overlaps()
        for j, (k, reverse) in enumerate(self.chain.links):
            fillet = self.at.get(self.chain.vertex(j))
            if fillet is not None:
                self.laid.fillets[k] = fillet.reversed() if reverse else fillet

    def _take(self, path, members) -> None:
        by_vertex: dict[int, list] = {}
        for segment in path.segments:
            if getattr(segment, "kind", None) is not None and segment.corner is not None:
                by_vertex.setdefault(segment.corner, []).append(segment)
        for vertex, k, _ in members:
            record = path.corners[vertex]
            if record.status is CornerStatus.ROUNDED:
                self.at[vertex] = LaidFillet.of(by_vertex[vertex], (record.setback, record.setback_out))
            else:
                self.laid.unrounded[k] = record.reason

    def _edge_length(self, k: int) -> float:
        if k in self.curves:
            return self.curves[k].length
        return float(np.linalg.norm(self.points[(k + 1) % len(self.points)] - self.points[k]))

    def _end_vertex(self, k: int) -> int:
        return (k + 1) % len(self.chain.edges) if self.chain.closed else k + 1

    def _trims(self, k: int) -> tuple[float, float]:
        """The lengths the fillets at both ends of path edge k take from it."""
        start, end = self.at.get(k), self.at.get(self._end_vertex(k))
        return (start.setbacks[1] if start else 0.0), (end.setbacks[0] if end else 0.0)

    def _check_overlaps(self) -> None:
        """Fillets of different options on one edge that overlap: both refused."""
        fillet_at = {self.chain.vertex(j): k for j, (k, _) in enumerate(self.chain.links)}
        for k in range(len(self.chain.edges)):
            start, end = self._trims(k)
            length = self._edge_length(k)
            if start + end > length * (1.0 + MEET_TOLERANCE):
                for vertex in (k, self._end_vertex(k)):
                    if self.at.pop(vertex, None) is not None:
                        self.laid.unrounded[fillet_at[vertex]] = NoSolutionError(
                            f"its setbacks and the neighbouring fillet's ({start:.6g} + {end:.6g}) overlap on an "
                            f"edge of length {length:.6g}")

    def lay(self, pieces: dict[int, int]) -> None:
        for j, (k, _) in enumerate(self.chain.links):
            fillet = self.at.get(self.chain.vertex(j))
            if fillet is not None:
                self.laid.curves[self.fillets[k].geometry] = fillet.curve
            else:
                self.laid.hidden.add(self.fillets[k].geometry)
        for k, (geo, forward) in enumerate(zip(self.chain.edges, self.chain.forward)):
            if geo in pieces:
                self._lay_piece(k, geo, forward, pieces[geo])

    def _lay_piece(self, k: int, geo: int, forward: bool, piece: int) -> None:
        start, end = self._trims(k)
        source = self.geometry[geo]
        if start + end >= self._edge_length(k) * (1.0 - MEET_TOLERANCE):        # consumed by its fillets
            self.laid.curves[piece] = source.copy()
            self.laid.hidden.add(piece)
            return
        if k not in self.curves:
            first, last = self.at.get(k), self.at.get(self._end_vertex(k))
            a = first.end if first else self.points[k]
            b = last.start if last else self.points[self._end_vertex(k) % len(self.points)]
            a, b = (a, b) if forward else (b, a)
            self.laid.curves[piece] = Part.LineSegment(_vector(a), _vector(b))
            return
        curve = self.curves[k]
        cuts = {}
        if start:
            cuts[START if forward else END] = curve.parameter(start)
        if end:
            cuts[END if forward else START] = curve.parameter(curve.length - end)
        self.laid.curves[piece] = trimmed_curve(source, cuts)


def _vector(point):
    return FreeCAD.Vector(float(point[0]), float(point[1]), 0.0)


def _valid(geometry: list, fillet: FilletRecord) -> bool:
    count = len(geometry)
    indices = (fillet.edge_in, fillet.edge_out, fillet.geometry)
    if not all(0 <= i < count for i in indices) or fillet.edge_in == fillet.edge_out:
        return False
    return (all(isinstance(geometry[g], EDGE_TYPES) for g in (fillet.edge_in, fillet.edge_out))
            and isinstance(geometry[fillet.geometry], Part.BSplineCurve)
            and {fillet.pos_in, fillet.pos_out} <= {START, END})


def lay(geometry: list, records: SketchRecords, known: Optional[dict[int, LaidFillet]] = None) -> Laid:
    """What the records lay on ``geometry`` (the sketch's geometry list, as the solver left it);
    ``known``: {fillet index: LaidFillet} of fillets already rounded for these corners (by
    ``fillet_sketch``, which rounded the profile to choose them), not rounded again.

    A fillet whose record no longer fits the geometry (an index out of range, or not an edge
    or a B-spline where one is recorded) is reported in ``unrounded`` and not laid."""
    laid = Laid()
    usable = []
    for k, fillet in enumerate(records.fillets):
        if _valid(geometry, fillet):
            usable.append(k)
        else:
            laid.unrounded[k] = NoSolutionError("its record does not match the sketch's geometry any more")
    fillets = [records.fillets[k] for k in usable]
    chained = set()
    pieces = {g: p for g, p in records.pieces.items() if 0 <= g < len(geometry) and 0 <= p < len(geometry)}
    laid.hidden.update(pieces)                  # the defining edges are construction geometry
    for chain in chains_of(fillets):
        chain.links = [(usable[k], reverse) for k, reverse in chain.links]
        laying = _ChainLaying(chain, geometry, records.fillets, laid)
        laying.round(known or {})
        laying.lay(pieces)
        chained.update(chain.edges)
    for geo, piece in pieces.items():            # a defining edge no fillet reaches: shown whole
        if geo not in chained and isinstance(geometry[geo], EDGE_TYPES):
            laid.curves[piece] = geometry[geo].copy()
    return laid
