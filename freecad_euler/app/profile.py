"""Read a base object (sketch, Draft Wire, Part feature, face, selection) as a profile: its wires of edges.

A profile is every wire of the base: a sketch's outer profile and its holes, closed and open
wires, the outer and inner wires of a face.  Each wire is a path for the core
(``core.fillets.path``): its vertices and, per edge between consecutive vertices, a straight
line or a curved edge (arc, ellipse arc, B-spline: a ``PathCurve``).  A closed curve of one
edge (a full circle or ellipse) has no corner: it passes through unchanged.  Construction
geometry is not in a sketch's shape, so it is ignored.

The corners are numbered across the wires: wire 0's vertices first, then wire 1's, ...; the
wires in the order of their first edge in the base shape, each from the start of that edge
along it (for one wire: the numbering of ``fillet_path`` on the base's first edge).  Each
corner also has the name of the base shape's vertex it is (``Vertex3``), which the API and
the selection use.

Points and curves are in the base's own (local) coordinates, beside its placement, so that
the fillet is built in the sketch plane and placed where the base is (a polyline may leave
that plane: its points are 3D then).  A base with curved edges must be planar; where it
lies in another plane than its local XY one (a Draft object on a vertical working plane, a
face at a height), it is read in the frame of its plane (``_plane_frame``), which the
profile's placement then includes.
"""
from __future__ import annotations

from collections.abc import Sequence as SequenceABC
from dataclasses import dataclass, field
from typing import Iterator, Optional, Sequence

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.edge_geometry import JOIN_TOLERANCE, is_line
from freecad_euler.app.path_curve import PathCurve
from freecad_euler.app.polyline_source import empty_shape_message, object_label, shape_of, split_base, sub_element
from freecad_euler.core.errors import InputError, NoSolutionError
from freecad_euler.core.fillets.edges import PathEdges
from freecad_euler.core.fillets.next_to_curves import is_tangent

#: A point picks the profile vertex nearest to it within this fraction of the profile's size.
MATCH_TOLERANCE = 1e-6
#: What a branched base can be made into.
BRANCH_ADVICE = "make the extra edges construction geometry, or round a copy without them"
#: Out-of-plane extent (relative to the profile's size) below which a profile is planar.
PLANE_TOLERANCE = 1e-9


@dataclass
class ProfileWire:
    """One wire of a profile: ``points`` (m, 2) if planar in the local XY plane, else (m, 3);
    ``closed``; ``curves`` {edge index: PathCurve} (edge k runs from vertex k to k + 1);
    ``names``: the base shape's vertex name of each vertex; ``first``: the profile number of
    its vertex 0; ``loop``: a closed curve of one edge (no corner; kept as it is)."""

    points: np.ndarray
    closed: bool
    curves: dict
    names: Sequence[str]
    first: int = 0
    loop: Optional[Part.Edge] = None

    @property
    def corners(self) -> list[int]:
        """The profile numbers of the vertices that can be corners."""
        if self.loop is not None:
            return []
        local = range(len(self.points)) if self.closed else range(1, len(self.points) - 1)
        return [self.first + v for v in local]


@dataclass
class Profile:
    """Every wire of a base, its placement, the corners picked by sub-element names
    (profile numbers, sorted) and the base's label."""

    wires: list[ProfileWire]
    placement: FreeCAD.Placement
    picked: list[int] = field(default_factory=list)
    label: str = ""

    @property
    def corners(self) -> list[int]:
        return [c for wire in self.wires for c in wire.corners]

    def check_has_corners(self) -> None:
        """Refuse a profile with no corner at all (every wire one edge: lines, circles)."""
        if not self.corners:
            raise NoSolutionError("no corner to round: every wire is one edge, open or closed (a line, a circle)",
                                  context=self.label)

    @property
    def names(self) -> list[str]:
        """The vertex name of every profile number."""
        return [name for wire in self.wires for name in wire.names]

    def wire_of(self, corner: int) -> tuple[int, int]:
        """(wire index, vertex in it) of a profile number."""
        for index, wire in enumerate(self.wires):
            if wire.first <= corner < wire.first + len(wire.points):
                return index, corner - wire.first
        raise InputError(f"there is no corner {corner} (the profile has {len(self.names)} vertices)",
                         argument="corners", corner=corner)

    def point(self, corner: int) -> np.ndarray:
        """The local coordinates of a profile number's vertex."""
        wire, vertex = self.wire_of(corner)
        return self.wires[wire].points[vertex]

    def shortest_edge(self) -> float:
        """The length of the shortest edge between two vertices (chords of curved edges too)."""
        lengths = []
        for wire in self.wires:
            if wire.loop is None:
                steps = np.diff(np.vstack([wire.points, wire.points[:1]]) if wire.closed else wire.points, axis=0)
                lengths += np.linalg.norm(steps, axis=1).tolist()
        lengths = [x for x in lengths if x > 0.0]
        return min(lengths) if lengths else 1.0

    def corner_name(self, corner: int) -> str:
        """How messages name a corner: its number and its vertex, ``5 (Vertex7)``."""
        names = self.names
        return f"{corner} ({names[corner]})" if 0 <= corner < len(names) else str(corner)


def _to_local(points: np.ndarray, placement: FreeCAD.Placement) -> np.ndarray:
    """Global (k, 3) points -> the shape's local frame."""
    if placement.isIdentity():
        return points
    rows = np.array(placement.inverse().toMatrix().A, dtype=float).reshape(4, 4)
    return points @ rows[:3, :3].T + rows[:3, 3]


class EdgeIndex:
    """The index of an edge in a list of edges: the same edge (``isSame``), or else the one
    whose ends and midpoint coincide with it (wires made by connecting edges hold copies)."""

    def __init__(self, edges: Sequence[Part.Edge], ends: Optional[Sequence[tuple[tuple, tuple]]] = None) -> None:
        self.edges = list(edges)
        self._by_hash: dict[int, list[int]] = {}
        for k, edge in enumerate(self.edges):
            self._by_hash.setdefault(edge.hashCode(), []).append(k)
        ends = ends if ends is not None else [edge_ends(e) for e in self.edges]
        keys = [self._key(e, pair) for e, pair in zip(self.edges, ends)]
        self._by_key: dict[tuple, int] = {}
        for k, key in reversed(list(enumerate(keys))):   # the first edge of a key wins
            self._by_key[tuple(key)] = k
            self._by_key[tuple(_swapped(key))] = k
        self._keys = np.array(keys).reshape(len(self.edges), 9)
        self._copies: dict[int, list] = {}      # edges of other shapes found already

    @staticmethod
    def _key(edge: Part.Edge, ends: Optional[tuple[tuple, tuple]] = None) -> list[float]:
        """The edge's ends (its ``edge_ends``, given or read) and its midpoint.  Not sorted:
        ends whose coordinates differ in the last bits would sort either way round; a copy
        running the other way is matched by the swapped key."""
        mid = edge.valueAt(0.5 * (edge.FirstParameter + edge.LastParameter))
        first, last = ends if ends is not None else edge_ends(edge)
        return [*first, *last, mid.x, mid.y, mid.z]

    def __call__(self, edge: Part.Edge) -> int:
        code = edge.hashCode()
        for k in self._by_hash.get(code, ()):
            if self.edges[k].isSame(edge):
                return k
        for copy, k in self._copies.get(code, ()):
            if copy.isSame(edge):
                return k
        key = self._key(edge)
        found = self._by_key.get(tuple(key))
        if found is None:
            key = np.array(key)
            gaps = np.minimum(np.abs(self._keys - key).max(axis=1), np.abs(self._keys - _swapped(key)).max(axis=1))
            found = int(np.argmin(gaps))
        self._copies.setdefault(code, []).append((edge, found))
        return found


def _swapped(key):
    """An edge key (first end, last end, midpoint) of the edge run the other way."""
    return [*key[3:6], *key[0:3], *key[6:9]] if isinstance(key, list) else key[[3, 4, 5, 0, 1, 2, 6, 7, 8]]


class SubShapes:
    """The sub-shapes of one type of a shape by index, each read when asked for
    (``getElement``): unlike ``shape.Edges``, no list of them all, which FreeCAD 1.x builds
    slowly (40 ms for 2000 edges)."""

    def __init__(self, shape: Part.Shape, kind: str) -> None:
        self.shape, self.kind = shape, kind

    def __getitem__(self, k: int) -> Part.Shape:
        return self.shape.getElement(f"{self.kind}{int(k) + 1}")


def edge_ends(edge: Part.Edge) -> tuple[tuple, tuple]:
    """The points of an edge's first and last vertex (``firstVertex``: unlike ``Vertexes``,
    no list of sub-shapes, which FreeCAD 1.x builds slowly)."""
    return tuple(edge.firstVertex().Point), tuple(edge.lastVertex().Point)


def _check_unbranched(shape: Part.Shape, ends: np.ndarray, label: str) -> None:
    """Refuse a vertex where more than two edge ends meet (a branch: no wire goes through
    it), naming it, its edges and what to do (``ends``: the first and last points of the
    shape's edges in turn)."""
    span = max(float(np.ptp(ends, axis=0).max()), 1.0)
    keys = np.round(ends / (JOIN_TOLERANCE * span)).astype(np.int64)
    _, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    if counts.max() <= 2:
        return
    branch = np.flatnonzero(inverse == int(np.argmax(counts)))
    at = ends[int(branch[0])]
    vertices = np.array([tuple(v.Point) for v in shape.Vertexes], dtype=float)
    name = f"Vertex{int(np.argmin(np.linalg.norm(vertices - at, axis=1))) + 1}"
    where = ", ".join(f"{x:.6g}" for x in at)
    listed = ", ".join(f"Edge{k}" for k in sorted({int(k) // 2 + 1 for k in branch}))
    raise InputError(f"{label}: {name} at ({where}) joins {len(branch)} edge ends ({listed}): the edges are "
                     f"branched; every wire must be one unbranched chain ({BRANCH_ADVICE})", argument="base")


@dataclass
class WireEdges:
    """A wire of the base shape read once: its edges, their indices in the base shape's
    edges, its ordered vertices' points (global) and whether it is closed."""

    edges: list
    indices: list[int]
    points: np.ndarray
    closed: bool


def _wires(shape: Part.Shape, edges: Sequence[Part.Edge], ends: np.ndarray, label: str,
           index: EdgeIndex) -> list[WireEdges]:
    """The shape's edges as wires, each an unbranched chain, ordered by their first edge
    (``ends``: the edges' end points, as ``_check_unbranched`` takes them)."""
    _check_unbranched(shape, ends, label)
    wires = list(shape.Wires)
    members = [w.Edges for w in wires]
    if sum(len(m) for m in members) != len(edges):
        wires = Part.Compound(list(edges)).connectEdgesToWires(False, JOIN_TOLERANCE).Wires
        members = [w.Edges for w in wires]
    found = []
    for wire, wire_edges in zip(wires, members):
        closed = wire.isClosed()
        ordered = wire.OrderedVertexes
        if len(wire.OrderedEdges) != len(wire_edges) or len(ordered) != len(wire_edges) + (0 if closed else 1):
            raise InputError(f"{label}: a vertex joins more than two edges of a wire; every wire must be one "
                             f"unbranched chain ({BRANCH_ADVICE})", argument="base")
        points = np.array([tuple(v.Point) for v in ordered], dtype=float)
        found.append(WireEdges(wire_edges, [index(e) for e in wire_edges], points, closed))
    return sorted(found, key=lambda w: min(w.indices))


def _ordered(wire: WireEdges, placement: FreeCAD.Placement) -> tuple[np.ndarray, bool]:
    """The wire's vertices (local), walked from the start of its first edge (in the base
    shape's order) along that edge."""
    closed = wire.closed
    points = _to_local(wire.points, placement)
    if closed and len(points) > 1 and np.allclose(points[0], points[-1]):
        points = points[:-1]
    first = wire.edges[int(np.argmin(wire.indices))]
    ends = _to_local(np.array(edge_ends(first), dtype=float), placement)
    start, end = (int(np.argmin(np.linalg.norm(points - e, axis=1))) for e in ends)
    m = len(points)
    forward = end == (start + 1) % m if closed else end == start + 1
    if not forward:
        points = points[::-1]
        start = m - 1 - start
    return (np.roll(points, -start, axis=0) if closed else points), closed


def _curves(wire: WireEdges, local_edges: SubShapes, points: np.ndarray, closed: bool, label: str) -> dict:
    """{edge index: PathCurve} of the wire's curved edges (``local_edges``: the edges of the
    shape's copy without placement, in the shape's order)."""
    count = len(points) if closed else len(points) - 1
    span = max(float(np.ptp(points, axis=0).max()), 1.0)
    curves = {}
    for edge, number in zip(wire.edges, wire.indices):
        if is_line(edge):
            continue
        local = local_edges[number]
        samples = np.array([tuple(p) for p in local.discretize(5)])
        if points.shape[1] != 2 or np.abs(samples[:, 2]).max() > PLANE_TOLERANCE * span:
            raise InputError(f"{label}: a curved edge ({type(edge.Curve).__name__}) is not in the plane of the "
                             "profile; a wire with curves must be planar", argument="base")
        a, b = (int(np.argmin(np.linalg.norm(points - end[:2], axis=1))) for end in samples[[0, -1]])
        candidates = [(k, forward) for k, forward in ((a, True), (b, False))
                      if k < count and (k + 1) % len(points) == (b if forward else a) and k not in curves]
        if not candidates:
            raise InputError(f"{label}: a curved edge ({type(edge.Curve).__name__}) does not join the wire's "
                             "vertices end to end", argument="base")
        k, forward = candidates[0]
        curves[k] = PathCurve(local, forward)
    return curves


class VertexNames:
    """The base shape's vertex name (``VertexN``) at local points: the vertex at exactly
    that point, else the nearest one.  The shape's vertices are read when a name is first
    asked for (``shape.Vertexes`` is slow on FreeCAD 1.x, and most fillets need no name)."""

    def __init__(self, shape: Part.Shape, placement: FreeCAD.Placement) -> None:
        self._shape, self._placement = shape, placement
        self._vertices: Optional[np.ndarray] = None
        self._exact: dict = {}

    def __call__(self, points: np.ndarray) -> list[str]:
        if self._vertices is None:
            self._vertices = _to_local(np.array([tuple(v.Point) for v in self._shape.Vertexes], dtype=float),
                                       self._placement)
            self._exact = {tuple(row): k for k, row in reversed(list(enumerate(self._vertices.tolist())))}
        names = []
        for p in points.tolist():
            k = self._exact.get(tuple(p) + (0.0,) * (3 - len(p)))
            if k is None:
                gaps = self._vertices[:, : len(p)] - p
                k = int(np.argmin(np.einsum("ij,ij->i", gaps, gaps)))
            names.append(f"Vertex{k + 1}")
        return names


class LazyNames(SequenceABC):
    """The vertex names of a wire's points, found when first read (``VertexNames``)."""

    def __init__(self, names: VertexNames, points: np.ndarray) -> None:
        self._source, self._points = names, points
        self._names: Optional[list[str]] = None

    def _list(self) -> list[str]:
        if self._names is None:
            self._names = self._source(self._points)
        return self._names

    def __getitem__(self, k):
        return self._list()[k]

    def __len__(self) -> int:
        return len(self._points)


def profile_from_shape(shape: Part.Shape, label: str, subs: Sequence[str] = (),
                       empty_message: Optional[str] = None) -> Profile:
    """Shape -> ``Profile`` in its local frame (module docstring)."""
    edges = [] if shape.isNull() else shape.Edges
    if not edges:
        raise InputError(empty_message or f"{label}: the base shape has no edges", argument="base")
    placement = shape.Placement
    local_shape = shape.copy()
    local_shape.Placement = FreeCAD.Placement()
    pairs = [edge_ends(e) for e in edges]
    ends = np.array([point for pair in pairs for point in pair], dtype=float)
    all_points = _to_local(ends, placement)
    span = float(np.ptp(all_points, axis=0).max()) if len(all_points) else 0.0
    planar = bool(np.all(np.abs(all_points[:, 2]) <= PLANE_TOLERANCE * max(span, 1.0)))
    curved = not all(is_line(e) for e in edges)
    frame = _plane_frame(local_shape, span) if curved and not planar else None
    if frame is not None:             # curves, in another plane than the base's XY: in that plane's frame
        placement = placement.multiply(frame)
        local_shape.Placement = frame.inverse()
        all_points = _to_local(ends, placement)
        planar = bool(np.all(np.abs(all_points[:, 2]) <= PLANE_TOLERANCE * max(span, 1.0)))
    index = EdgeIndex(edges, pairs)
    local_edges = SubShapes(local_shape, "Edge")
    vertex_names = VertexNames(shape, placement)
    wires, first = [], 0
    for wire in _wires(shape, edges, ends, label, index):
        if len(wire.edges) == 1 and wire.closed:
            edge = local_edges[wire.indices[0]]
            start = np.array([edge_ends(edge)[0]])[:, : 2 if planar else 3]
            wires.append(ProfileWire(start, True, {}, LazyNames(vertex_names, start), first, edge))
            first += 1
            continue
        points, closed = _ordered(wire, placement)
        if planar:
            points = points[:, :2]
        straight = all(is_line(e) for e in wire.edges)
        curves = {} if straight else _curves(wire, local_edges, points, closed, label)
        wires.append(ProfileWire(points, closed, curves, LazyNames(vertex_names, points), first))
        first += len(points)
    profile = Profile(wires, placement, [], label)
    profile.picked = _sub_corners(shape, subs, profile)
    return profile


def _plane_frame(shape: Part.Shape, span: float) -> Optional[FreeCAD.Placement]:
    """The frame (a placement) whose XY plane is the plane of a shape that lies in one but not
    in its own XY plane (a Draft wire drawn on a vertical working plane, a face at a height),
    its Z axis the plane's normal; None if the shape is not planar (or is a straight chain)."""
    plane = shape.findPlane(PLANE_TOLERANCE * max(span, 1.0))
    if plane is None:
        return None
    return FreeCAD.Placement(plane.Position, FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), plane.Axis))


def corners_at(targets: Sequence, profile: Profile) -> list[Optional[int]]:
    """The corner (profile number) at each of the local ``targets``: the nearest vertex within
    MATCH_TOLERANCE of the profile's size, None if there is none or it cannot be a corner."""
    points = [np.pad(w.points, ((0, 0), (0, 3 - w.points.shape[1]))) for w in profile.wires]
    if not points:
        return [None for _ in targets]
    pts = np.vstack(points)
    reach = MATCH_TOLERANCE * (float(np.ptp(pts, axis=0).max()) or 1.0)
    corners = set(profile.corners)
    found = []
    for target in targets:
        gaps = np.linalg.norm(pts - np.array(tuple(target), dtype=float)[:3], axis=1)
        index = int(np.argmin(gaps))
        found.append(index if gaps[index] <= reach and index in corners else None)
    return found


def _sub_corners(shape: Part.Shape, subs: Sequence[str], profile: Profile) -> list[int]:
    """Sub-element names -> sorted corners: a VertexN must be a corner, an EdgeN picks the
    corners at its ends."""
    picked: set[int] = set()
    for name in subs:
        element = sub_element(shape, name, profile.label)
        local = _to_local(np.array([tuple(v.Point) for v in element.Vertexes]), profile.placement)
        found = corners_at(local, profile)
        if name.startswith("Vertex") and found[0] is None:
            raise InputError(f"{profile.label}: {name} is not a corner (an end point of an open wire, or a point "
                             "on a closed curve, cannot be rounded)", argument="base")
        picked.update(index for index in found if index is not None)
    return sorted(picked)


@dataclass(frozen=True)
class CornerEdges:
    """A corner of a profile and its edges: the wire, its ``PathEdges``, the profile number,
    the vertex in the wire and the edges into and out of it."""

    wire: ProfileWire
    edges: PathEdges
    number: int
    vertex: int
    k_in: int
    k_out: int

    @property
    def next_to_curve(self) -> bool:
        return self.k_in in self.wire.curves or self.k_out in self.wire.curves


def corner_edges(profile: Profile, curved_only: bool = False) -> Iterator[CornerEdges]:
    """Every corner of the profile with its edges (``curved_only``: of the wires with curved
    edges)."""
    for wire in profile.wires:
        if wire.loop is not None or not wire.corners or (curved_only and not wire.curves):
            continue
        edges = PathEdges(wire.points, wire.curves, wire.closed)
        for number in wire.corners:
            vertex = number - wire.first
            k_in, k_out = (int(k) for k in edges.edges_at(np.array(vertex)))
            yield CornerEdges(wire, edges, number, vertex, k_in, k_out)


def tangent_corners(profile: Profile) -> list[int]:
    """The corners next to a curved edge where the edges meet tangentially (the core's
    TANGENT_TOLERANCE): joints with no corner to round, such as a slot's."""
    return [c.number for c in corner_edges(profile, curved_only=True)
            if c.next_to_curve and is_tangent(c.edges, c.vertex)]


def read_profile(base: object) -> Profile:
    """Base (object or ``(object, ["Vertex3", ...])``) -> ``Profile``."""
    obj, subs = split_base(base)
    label = object_label(obj)
    shape = shape_of(obj, label, "a profile to fillet")
    return profile_from_shape(shape, label, subs, empty_shape_message(obj, label))
