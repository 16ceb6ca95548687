"""Read the profile of a rounded pad: a sketch (every wire: holes too), a closed planar wire or
face, or an EulerFillet (its rounded outline) -> the core's checked loops in the profile's plane.

The loops are given in the plane's frame (``frame``: the profile's plane, z along its normal:
a sketch's own placement, else the face's or ``findPlane``'s plane), outer loops
counter-clockwise and holes clockwise (``core.surfaces.outline.oriented``), the faces found by
``Part::FaceMakerBullseye`` (islands inside holes included).  Each edge keeps its name in the
profile's shape (``Edge5``) and the vertex at its end (``Vertex6``), so that refusals name them.
Lines, arcs of circles and polynomial B-spline / Bézier curves are read exactly; a closed edge
(a full circle, a closed B-spline) is split in two.  Anything else is refused.
"""

import math
from dataclasses import dataclass

import numpy as np

import FreeCAD
import Part

from freecad_euler.core.errors import InputError
from freecad_euler.core.surfaces.outline import (arc_edges, curve_edges, line_edge, oriented,
                                                 outline_loop)
from freecad_euler.core.surfaces.splines import Spline

#: The profile must lie in its plane within this, relative to its size.
PLANE_TOLERANCE = 1e-7


@dataclass
class Profile:
    """The checked loops (outer loops first within each face), the plane's frame and the label."""

    loops: list
    frame: FreeCAD.Placement
    label: str


def profile_label(obj):
    return getattr(obj, "Label", None) or getattr(obj, "Name", "profile")


def read_profile(obj):
    """The ``Profile`` of a document object; InputError for anything that is not a closed planar
    outline of lines, arcs and polynomial curves."""
    if not isinstance(obj, FreeCAD.DocumentObject):
        raise InputError(f"profile must be a document object (a sketch, a wire or face feature, an EulerFillet), "
                         f"got {obj!r}", argument="profile")
    label = profile_label(obj)
    shape = getattr(obj, "Shape", None)
    if shape is None or shape.isNull() or not shape.Edges:
        raise InputError("the profile has no edges", argument="profile", context=label)
    frame = _plane_frame(obj, shape, label)
    local = shape.copy()
    local.Placement = frame.inverse().multiply(shape.Placement)
    size = local.BoundBox.DiagonalLength
    if max(abs(local.BoundBox.ZMin), abs(local.BoundBox.ZMax)) > PLANE_TOLERANCE * size:
        raise InputError("the profile is not planar", argument="profile", context=label)
    loops = []
    for face in _faces(local, label):
        wires = [face.OuterWire] + [w for w in face.Wires if not w.isSame(face.OuterWire)]
        for k, wire in enumerate(wires):
            edges = oriented(_wire_edges(wire, local, label), outer=(k == 0))
            loops.append(outline_loop(edges, label))
    return Profile(loops, frame, label)


def _plane_frame(obj, shape, label):
    """The plane's frame: a sketch's placement, else the plane of the face or of the wire."""
    if obj.isDerivedFrom("Sketcher::SketchObject"):
        return FreeCAD.Placement(shape.Placement)
    placement = shape.Placement
    normal = placement.Rotation.multVec(FreeCAD.Vector(0, 0, 1))
    plane = shape.Faces[0].Surface if shape.Faces else shape.findPlane()
    if plane is None or not hasattr(plane, "Axis"):
        raise InputError("the profile is not planar", argument="profile", context=label)
    axis = plane.Axis
    if abs(abs(axis.dot(normal)) - 1.0) < 1e-12:        # in its own placement's plane: keep it
        return FreeCAD.Placement(placement)
    if shape.Faces and shape.Faces[0].Orientation == "Reversed":
        axis = -axis
    return FreeCAD.Placement(plane.Position, FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), axis))


def _faces(local, label):
    if local.Faces:
        return local.Faces
    wires = local.Wires
    for wire in wires:
        if not wire.isClosed():
            raise InputError("the profile has an open wire: a pad needs closed outlines", argument="profile",
                             context=label)
    if len(wires) == 0 or sum(len(w.Edges) for w in wires) != len(local.Edges):
        raise InputError("the profile's edges do not form closed wires", argument="profile", context=label)
    return Part.makeFace(wires, "Part::FaceMakerBullseye").Faces


class _Names:
    """The names ("Edge5", "Vertex6") of a shape's sub-shapes, found by hash (isSame shapes hash
    alike: their TShape and location), in linear time."""

    def __init__(self, elements, kind):
        self.elements, self.kind = elements, kind
        self.by_hash = {}
        for k, element in enumerate(elements):
            self.by_hash.setdefault(element.hashCode(), []).append(k)

    def __call__(self, element):
        for k in self.by_hash.get(element.hashCode(), ()):
            if self.elements[k].isSame(element):
                return f"{self.kind}{k + 1}"
        return ""


def _wire_edges(wire, shape, label):
    """The wire's edges in walking order, each in walking direction, as core edges; ``shape``
    (the profile's shape in the plane frame: its sub-shapes in the profile's order) names them."""
    ordered = wire.OrderedEdges
    ends = [(e.valueAt(e.FirstParameter), e.valueAt(e.LastParameter)) for e in ordered]
    edge_name, vertex_name = _Names(shape.Edges, "Edge"), _Names(shape.Vertexes, "Vertex")
    edges = []
    previous = None
    for k, edge in enumerate(ordered):
        first, last = ends[k]
        if previous is None:
            following = ends[(k + 1) % len(ordered)]
            forward = len(ordered) == 1 or min(last.distanceToPoint(p) for p in following) <= \
                min(first.distanceToPoint(p) for p in following)
        else:
            forward = first.distanceToPoint(previous) <= last.distanceToPoint(previous)
        previous = last if forward else first
        name = edge_name(edge)
        end_vertex = edge.Vertexes[-1 if forward else 0] if edge.Vertexes else None
        vertex = vertex_name(end_vertex) if end_vertex is not None else ""
        pieces = _edge_pieces(edge, forward, name or f"edge {k + 1}", label)
        pieces[-1].end_label = vertex
        edges += pieces
    return edges


def _xy(vector):
    return np.array([vector.x, vector.y])


def _edge_pieces(edge, forward, name, label):
    """One profile edge (in the plane frame) as core edges in walking direction."""
    curve = edge.Curve
    first, last = edge.FirstParameter, edge.LastParameter
    start, end = _xy(edge.valueAt(first)), _xy(edge.valueAt(last))
    if not forward:
        start, end = end, start
    if isinstance(curve, (Part.Line, Part.LineSegment)):
        return [line_edge(start, end, name)]
    if isinstance(curve, Part.Circle):
        center = _xy(curve.Center)
        tangent = _xy(edge.tangentAt(first if forward else last)) * (1.0 if forward else -1.0)
        radial = start - center
        sign = 1.0 if radial[0] * tangent[1] - radial[1] * tangent[0] > 0.0 else -1.0
        return arc_edges(center, curve.Radius, math.atan2(radial[1], radial[0]), sign * abs(last - first), name)
    if isinstance(curve, (Part.BSplineCurve, Part.BezierCurve)):
        spline = _polynomial_spline(curve, first, last, name, label)
        if not forward:
            spline = spline.reversed()
        if edge.isClosed():             # a closed edge: two halves, no face closes on itself
            middle = 0.5 * sum(spline.domain)
            halves = spline.split(middle)
            return [e for half in halves for e in curve_edges(half.poles, half.knots, half.degree, name)]
        return curve_edges(spline.poles, spline.knots, spline.degree, name)
    kind = type(curve).__name__
    raise InputError(f"{name} is a {kind}: a rounded pad takes lines, arcs of circles and B-spline or Bézier curves "
                     "(approximate it by a B-spline first)", argument="profile", context=label)


def _polynomial_spline(curve, first, last, name, label):
    bspline = curve.toBSpline() if isinstance(curve, Part.BezierCurve) else curve.copy()
    if bspline.isPeriodic():
        bspline.setNotPeriodic()
    lo, hi = bspline.FirstParameter, bspline.LastParameter
    if first > lo + 1e-12 * (hi - lo) or last < hi - 1e-12 * (hi - lo):
        bspline.segment(first, last)
    weights = np.array(bspline.getWeights())
    if bspline.isRational() and np.ptp(weights) > 1e-12 * weights.max():
        raise InputError(f"{name} is a rational B-spline: a rounded pad takes polynomial curves (approximate it first)",
                         argument="profile", context=label)
    knots = np.repeat(bspline.getKnots(), bspline.getMultiplicities())
    poles = np.array([(p.x, p.y) for p in bspline.getPoles()])
    return Spline(bspline.Degree, knots, poles)


def wire_outline(wire, shape, label):
    """The core edges (``OutlineEdge``, in walking order and direction, not yet oriented) of one
    wire of ``shape``, both in the plane frame (z is not read): what ``read_profile`` reads from
    each wire, for callers that find the wire themselves (the tangent chains of an edge fillet)."""
    return _wire_edges(wire, shape, label)
