"""Read a base object (sketch, Draft Wire, Part feature, selection) as a chain of edges.

The chain is its vertices and, per edge between consecutive vertices, a straight line or
a curved edge (arc, circle's arc, ellipse arc, B-spline: a ``PathCurve``).  The vertices
and curves are returned in the base's own (local) coordinates together with its
placement, so that the fillet can be built in the sketch plane and placed where the base
is.  A chain with curved edges must lie in that plane.
"""

from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

import FreeCAD
import Part

from freecad_euler.app.edge_geometry import JOIN_TOLERANCE, is_line
from freecad_euler.core.errors import EulerFilletError
from freecad_euler.core.fillets.path import tangent_vertices

#: A point picks the polyline vertex nearest to it within this fraction of the polyline's size.
MATCH_TOLERANCE = 1e-6
#: Sub-element kind -> (the shape's list of them, their plural in messages).
ELEMENT_KINDS = {"Vertex": ("Vertexes", "vertices"), "Edge": ("Edges", "edges")}


@dataclass
class Polyline:
    """Ordered chain vertices of a base object; edge k runs from vertex k to vertex k + 1."""

    points: np.ndarray          # (m, 2) if planar in the local XY plane, else (m, 3)
    closed: bool
    placement: FreeCAD.Placement
    corners: list               # vertex indices picked by sub-element names ([] = none)
    curves: dict = field(default_factory=dict)    # edge index -> PathCurve of each curved edge


class PathCurve:
    """A curved edge of a chain in path direction, in the base's local frame: the
    ``core.chain.CurvedEdge`` of a ``Part.Edge`` (arc length s from the path start ->
    point, unit tangent and signed curvature kappa = (x' y'' - y' x'') / |P'|^3, its sign
    flipped where the path runs against the edge's parameter)."""

    def __init__(self, edge, forward):
        self.edge = edge
        self.forward = bool(forward)
        self.length = float(edge.Length)
        self.sign = 1.0 if forward else -1.0

    def parameter(self, s):
        """The edge parameter at arc length s from the path start."""
        edge = self.edge
        distance = s if self.forward else self.length - s
        if distance <= 0.0:
            return edge.FirstParameter
        if distance >= self.length:
            return edge.LastParameter
        return edge.Curve.parameterAtDistance(distance, edge.FirstParameter)

    def frame(self, s):
        u = self.parameter(s)
        d1 = np.array(tuple(self.edge.derivative1At(u)))[:2]
        d2 = np.array(tuple(self.edge.derivative2At(u)))[:2]
        speed = float(np.hypot(*d1))
        kappa = float(d1[0] * d2[1] - d1[1] * d2[0]) / speed ** 3
        return (np.array(tuple(self.edge.valueAt(u)))[:2], self.sign * d1 / speed, self.sign * kappa)

    def piece(self, start, end):
        """The stretch [start, end] (arc lengths from the path start) as a ``Part.Edge`` of
        the same curve (an arc stays an arc of its circle)."""
        low, high = sorted((self.parameter(start), self.parameter(end)))
        return Part.Edge(self.edge.Curve, low, high)


def split_base(base):
    """``obj`` or ``(obj, ["Vertex3", ...])`` -> (obj, list of sub-element names)."""
    if isinstance(base, (tuple, list)):
        if len(base) != 2:
            raise EulerFilletError(f"base must be an object or (object, sub-names), got {base!r}")
        obj, subs = base
        subs = [subs] if isinstance(subs, str) else subs
        if not isinstance(subs, (list, tuple, type(None))):
            raise EulerFilletError(f"{object_label(obj)}: sub-elements must be a list of names such as "
                                   f"'Vertex3' or 'Edge5', got {subs!r}")
        for name in subs or []:
            if not isinstance(name, str):
                raise EulerFilletError(f"{object_label(obj)}: sub-element names are strings such as "
                                       f"'Vertex3' or 'Edge5', got {name!r}")
        return obj, [s for s in subs or [] if s]
    return base, []


def object_label(obj):
    return getattr(obj, "Label", None) or getattr(obj, "Name", None) or repr(obj)


@contextmanager
def named_errors(label):
    """An ``EulerFilletError`` of the block (the core's name only the corner) prefixed with the
    object's label, unless it names it already."""
    try:
        yield
    except EulerFilletError as exc:
        if str(exc).startswith(f"{label}:"):
            raise
        raise EulerFilletError(f"{label}: {exc}") from exc


def shape_of(obj, label, what="a shape"):
    """The ``Shape`` of a document object; ``EulerFilletError`` for anything without one."""
    shape = getattr(obj, "Shape", None)
    if shape is None:
        raise EulerFilletError(f"{label}: has no shape; {what} is needed")
    return shape


def sub_element(shape, name, label, kinds=tuple(ELEMENT_KINDS)):
    """The element ``name`` (``VertexN`` or ``EdgeN``, of ``kinds``) of ``shape``, or an
    ``EulerFilletError`` naming it if the shape has no such element."""
    kind = next((k for k in kinds if name.startswith(k)), None)
    if kind is None:
        wanted = " or ".join(k.lower() for k in kinds)
        raise EulerFilletError(f"{label}: {name} is not a{'n' if wanted[0] in 'aeiou' else ''} {wanted}")
    elements, plural = ELEMENT_KINDS[kind]
    count = len(getattr(shape, elements))
    number = name[len(kind):]
    if not (number.isdigit() and 1 <= int(number) <= count):
        known = f"{kind}1 to {kind}{count}" if count else f"no {plural}"
        raise EulerFilletError(f"{label}: there is no {name} (the shape has {known})")
    return shape.getElement(name)


def corners_at(targets, points, closed):
    """The corner of the polyline ``points`` at each of the local ``targets``: the index of the
    nearest vertex within MATCH_TOLERANCE of the polyline's size, None if there is none or it
    is an end point of an open polyline."""
    pts = np.asarray(points, dtype=float)
    if len(pts) == 0:
        return [None for _ in targets]
    reach = MATCH_TOLERANCE * (float(np.ptp(pts, axis=0).max()) or 1.0)
    found = []
    for target in targets:
        gaps = np.linalg.norm(pts - np.array(tuple(target), dtype=float)[: pts.shape[1]], axis=1)
        index = int(np.argmin(gaps))
        end = not closed and index in (0, len(pts) - 1)
        found.append(None if end or gaps[index] > reach else index)
    return found


def _single_wire(shape, label):
    """The one wire made of all the shape's edges, or a clear error."""
    edges = shape.Edges
    wires = shape.Wires
    if len(wires) == 1 and len(wires[0].Edges) == len(edges):
        return wires[0]
    pieces = Part.Compound(edges).connectEdgesToWires(False, JOIN_TOLERANCE).Wires
    if len(pieces) != 1:
        raise EulerFilletError(
            f"{label}: the edges form {len(pieces)} disconnected or branched pieces; "
            "one unbranched polyline is needed")
    return pieces[0]


def _check_simple_chain(wire, edge_count, label):
    """One unbranched chain: a single walk covers every edge and no vertex repeats."""
    vertices = edge_count if wire.isClosed() else edge_count + 1
    if len(wire.OrderedEdges) != edge_count or len(wire.Vertexes) != vertices:
        raise EulerFilletError(
            f"{label}: a vertex joins more than two edges; one unbranched polyline is needed")


def _to_local(points, placement):
    """Global (k, 3) points -> the shape's local frame."""
    if placement.isIdentity():
        return points
    matrix = placement.inverse().toMatrix()
    rows = np.array(matrix.A, dtype=float).reshape(4, 4)
    return points @ rows[:3, :3].T + rows[:3, 3]


def _start_at_first_edge(points, closed, first_edge, placement):
    """Order the vertices so that the walk starts along the shape's first edge.

    The vertex numbering then follows the base (for a sketch: its first
    line, from its start point) and does not depend on how the wire was
    assembled.
    """
    ends = _to_local(np.array([tuple(v.Point) for v in first_edge.Vertexes[:1] + first_edge.Vertexes[-1:]]),
                     placement)[:, : points.shape[1]]
    start, end = (int(np.argmin(np.linalg.norm(points - e, axis=1))) for e in ends)
    m = len(points)
    forward = end == (start + 1) % m if closed else end == start + 1
    if not forward:
        points = points[::-1]
        start = m - 1 - start
    return np.roll(points, -start, axis=0) if closed else points


def empty_shape_message(obj, label):
    """Why ``obj`` (a sketch, or any object) gives no edges to fillet."""
    geometry = getattr(obj, "Geometry", None)
    if geometry:
        return f"{label}: the sketch has only construction geometry, no edges to fillet"
    if geometry is not None:
        return f"{label}: the sketch is empty"
    return f"{label}: the base shape has no edges"


def _sub_corners(shape, subs, points, closed, label):
    """Sub-element names -> sorted polyline corner indices: a VertexN must be a corner, an
    EdgeN picks the corners at its ends."""
    picked = set()
    for name in subs:
        element = sub_element(shape, name, label)
        targets = [v.Point for v in element.Vertexes]
        local = _to_local(np.array([tuple(t) for t in targets]), shape.Placement)
        found = corners_at(local, points, closed)
        if name.startswith("Vertex") and found[0] is None:
            raise EulerFilletError(f"{label}: {name} is not a corner of the polyline (an end point "
                                   "of an open polyline cannot be rounded)")
        picked.update(index for index in found if index is not None)
    return sorted(picked)


def _path_curves(shape, points, closed, label):
    """{edge index: PathCurve} of the shape's curved edges, in the local frame: edge k runs
    from vertex k to vertex k + 1 (the base's first edge is edge 0)."""
    local = shape.copy()
    local.Placement = FreeCAD.Placement()
    count = len(points) if closed else len(points) - 1
    curves = {}
    for index, edge in enumerate(local.Edges):
        if is_line(edge):
            continue
        samples = np.array([tuple(p) for p in edge.discretize(5)])
        span = max(float(np.ptp(points, axis=0).max()), 1.0)
        if points.shape[1] != 2 or np.abs(samples[:, 2]).max() > 1e-9 * span:
            raise EulerFilletError(f"{label}: Edge{index + 1} ({type(edge.Curve).__name__}) is curved and the "
                                   "edges do not lie in one plane; a chain with curves must be planar")
        a, b = (int(np.argmin(np.linalg.norm(points - end[:2], axis=1))) for end in samples[[0, -1]])
        candidates = [(k, forward) for k, forward in ((a, True), (b, False))
                      if k < count and (k + 1) % len(points) == (b if forward else a) and k not in curves]
        if index == 0:
            candidates = [c for c in candidates if c[0] == 0] or candidates
        if not candidates:
            raise EulerFilletError(f"{label}: Edge{index + 1} ({type(edge.Curve).__name__}) does not join "
                                   "the chain's vertices end to end")
        k, forward = candidates[0]
        curves[k] = PathCurve(edge, forward)
    return curves


def polyline_from_shape(shape, label, subs=(), empty_message=None):
    """Shape -> ``Polyline`` (a chain) in its local frame; ``EulerFilletError`` if its edges
    do not form one unbranched chain."""
    edges = [] if shape.isNull() else shape.Edges
    if not edges:
        raise EulerFilletError(empty_message or f"{label}: the base shape has no edges")
    wire = _single_wire(shape, label)
    _check_simple_chain(wire, len(edges), label)
    closed = wire.isClosed()
    points = np.array([tuple(v.Point) for v in wire.OrderedVertexes], dtype=float)
    points = _to_local(points, shape.Placement)
    if closed and len(points) > 1 and np.allclose(points[0], points[-1]):
        points = points[:-1]
    straight = all(is_line(edge) for edge in edges)
    if len(points) < (3 if straight else 2) or len(edges) < 2:
        raise EulerFilletError(f"{label}: a {'polyline' if straight else 'chain'} with at least two edges "
                               "is needed")
    span = float(np.ptp(points, axis=0).max())
    if np.all(np.abs(points[:, 2]) <= 1e-12 * max(span, 1.0)):
        points = points[:, :2]
    points = _start_at_first_edge(points, closed, edges[0], shape.Placement)
    curves = {} if straight else _path_curves(shape, points, closed, label)
    return Polyline(points, closed, shape.Placement, _sub_corners(shape, subs, points, closed, label), curves)


def tangent_joints(polyline: Polyline) -> list[int]:
    """The vertices of ``polyline`` where a curved edge meets its neighbour tangentially:
    joints with no corner to round (``core.fillets.path.tangent_vertices``).

    Returns
    -------
    list of int
        The vertex indices, in order; none for a chain of lines.
    """
    return tangent_vertices(polyline.points, polyline.curves, polyline.closed)


def read_polyline(base):
    """Base (object or selection) -> ``Polyline``; ``EulerFilletError`` if not a polyline."""
    obj, subs = split_base(base)
    label = object_label(obj)
    shape = shape_of(obj, label, "a polyline to fillet")
    return polyline_from_shape(shape, label, subs, empty_shape_message(obj, label))
