"""The parametric ``EulerBlend`` feature: a G1 Euler blend from the end of one edge to the
start of another (core.blend_3d, middle-plane method): one ``Part.BSplineCurve`` edge, or
one wire of an edge per Euler piece where the core joins two pieces G2."""

import math

import FreeCAD

from freecad_euler.app.feature_proxy import PlainDataProxy, linked
from freecad_euler.app.fillet_options import (DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE,
                                              MAX_POLYGON_SIZE, METHOD_VALUES, check_polygon_sizes, method_of)
from freecad_euler.app.part_curves import edges_to_wire, segment_curve
from freecad_euler.app.polyline_source import object_label, shape_of, split_base, sub_element
from freecad_euler.core import EulerFilletError, blend_3d


def pick_edge(link, what):
    """``obj``, ``(obj, "EdgeN")`` or ``(obj, ["EdgeN"])`` -> the one ``Part.Edge`` meant."""
    obj, subs = split_base(link)
    label = f"{what}: {object_label(obj)}"
    if len(subs) > 1:
        raise EulerFilletError(f"{label}: pick one edge, got {subs}")
    shape = shape_of(obj, label, "an edge")
    if subs:
        return sub_element(shape, subs[0], label, kinds=("Edge",))
    edges = shape.Edges
    if len(edges) != 1:
        raise EulerFilletError(f"{label} has {len(edges)} edges; name the one to use")
    return edges[0]


def edge_end(edge, at_end):
    """(point, unit tangent along the edge's direction) at its end or start, as tuples."""
    first, last = edge.ParameterRange
    forward = edge.Orientation != "Reversed"
    u = last if at_end == forward else first
    tangent = edge.derivative1At(u) * (1.0 if forward else -1.0)
    if tangent.Length == 0.0:
        raise EulerFilletError("the edge has a zero tangent at the blend's end")
    tangent.normalize()
    return tuple(edge.valueAt(u)), tuple(tangent)


def blend_data(edge_a, edge_b, reverse_a=False, reverse_b=False):
    """The G1 data (P_S, T_S, P_E, T_E): end of A (start with reverse_a, going backwards)
    and start of B (end with reverse_b, arriving backwards)."""
    ps, ts = edge_end(edge_a, not reverse_a)
    pe, te = edge_end(edge_b, reverse_b)
    if reverse_a:
        ts = tuple(-x for x in ts)
    if reverse_b:
        te = tuple(-x for x in te)
    return ps, ts, pe, te


def build_blend(edge_a, edge_b, *, method="Bezier", reverse_a=False, reverse_b=False,
                max_polygon_size=DEFAULT_MAX_POLYGON_SIZE):
    """The blend shape (an edge, or a wire of one edge per piece) and the core's result, from
    two links (see ``pick_edge``)."""
    key = method_of(method).key
    _, limit = check_polygon_sizes(max_polygon_size=max_polygon_size)
    data = blend_data(pick_edge(edge_a, "EdgeA"), pick_edge(edge_b, "EdgeB"), reverse_a, reverse_b)
    result = blend_3d(*data, method=key, max_polygon_size=limit)
    edges = [segment_curve(segment).toShape() for segment in result.segments]
    return (edges[0] if len(edges) == 1 else edges_to_wire(edges)), result


PROPERTIES = {"method": "Method", "reverse_a": "ReverseA", "reverse_b": "ReverseB",
              "max_polygon_size": "MaxPolygonSize"}    # build_blend keyword -> property


def feature_options(obj):
    """The options stored on a feature, as ``build_blend`` keywords."""
    return {key: getattr(obj, prop) for key, prop in PROPERTIES.items()}


class EulerBlend(PlainDataProxy):
    """Proxy of a G1 Euler blend between two edges."""

    Type = "EulerBlend"
    GROUP = "Blend"
    INPUTS = (
        ("App::PropertyLinkSubGlobal", "EdgeA", "Edge the blend leaves (from its end)", None),
        ("App::PropertyLinkSubGlobal", "EdgeB", "Edge the blend joins (at its start)", None),
        ("App::PropertyEnumeration", "Method", "Bezier: one Euler Bezier curve of degree n; "
                                               "BSpline: one cubic Euler B-spline", METHOD_VALUES),
        ("App::PropertyBool", "ReverseA", "Leave EdgeA from its start instead (flip its direction)", False),
        ("App::PropertyBool", "ReverseB", "Join EdgeB at its end instead (flip its direction)", False),
        ("App::PropertyIntegerConstraint", "MaxPolygonSize", "Largest Euler polygon size n tried",
         (DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE, 1)),
    )
    OUTPUTS = (
        ("App::PropertyInteger", "Degree", "Degree of the blend curve"),
        ("App::PropertyInteger", "PolygonSize", "Euler polygon size n"),
        ("App::PropertyAngle", "Elevation", "Angle of the end tangents with the middle plane"),
    )
    RENAMED = (("MaxDegree", "MaxPolygonSize"),)

    def build(self, obj):
        return build_blend(linked(obj, "EdgeA"), linked(obj, "EdgeB"), **feature_options(obj))

    def store(self, obj, built):
        edge, result = built
        obj.Placement = FreeCAD.Placement()
        obj.Shape = edge
        obj.Degree = int(result.degree)
        obj.PolygonSize = int(result.polygon_size)
        obj.Elevation = math.degrees(result.elevation)
