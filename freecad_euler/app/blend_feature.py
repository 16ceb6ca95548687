"""The parametric ``EulerBlend`` feature: an Euler blend from the end of one edge to the
start of another, as one ``Part.BSplineCurve`` edge.

Continuity "G1": core.blend_3d (middle-plane method; one Euler curve, or Euler pieces joined
G2 where no single one passes; the fairest, docs/method.md §6).  Continuity "G2":
core.hermite_g2 in the plane of the data (planar data only: the tangents, the curvature
planes and the end point in the start's plane, else refused),
with each edge's signed curvature at its end: in the plane of unit normal n,
k = (P' x P'') . n / |P'|^3 along the edge's parameter (edge_geometry's numpy evaluation of
lines, arcs, ellipses, B-splines), negated where the blend travels the edge against its
parameter (a reversed edge, ReverseA / ReverseB: P' changes sign, P'' not).  Several pieces
become one B-spline (part_curves.joined_curve: the same curves, G2 at the joints)."""

import math

import numpy as np

import FreeCAD

from freecad_euler.app.feature_proxy import QT_TRANSLATE_NOOP, PlainDataProxy, linked
from freecad_euler.core.checks import check_max_polygon_size
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE
from freecad_euler.core.methods import METHOD_VALUES, method_of
from freecad_euler.app.edge_geometry import EdgeCurve
from freecad_euler.app.part_curves import joined_curve
from freecad_euler.app.polyline_source import object_label, shape_of, split_base, sub_element
from freecad_euler.core import EulerFilletError, blend_3d, hermite_g2
from freecad_euler.core.checks import check_chord

CONTINUITY_VALUES = ["G1", "G2"]
#: Largest out-of-plane component (relative) of a G2 blend's data: beyond it, space data.
PLANAR_TOLERANCE = 1e-9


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
    u, sign = end_parameter(edge, at_end)
    tangent = edge.derivative1At(u) * sign
    if tangent.Length == 0.0:
        raise EulerFilletError("the edge has a zero tangent at the blend's end")
    tangent.normalize()
    return tuple(edge.valueAt(u)), tuple(tangent)


def end_parameter(edge, at_end):
    """(u, sign): the parameter of the edge's end (or start) along its direction, and +1 or
    -1 as that direction runs with or against the parameter."""
    first, last = edge.ParameterRange
    forward = edge.Orientation != "Reversed"
    return (last if at_end == forward else first), (1.0 if forward else -1.0)


def edge_curvature_vector(edge, at_end):
    """(P' x P'') / |P'|^3 at the edge's end (or start), along the edge's parameter: its
    length is the curvature, its direction the osculating plane's normal."""
    u, _ = end_parameter(edge, at_end)
    _, d1, d2 = (v[0] for v in EdgeCurve(edge).derivatives([u]))
    return np.cross(d1, d2) / np.linalg.norm(d1) ** 3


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


def check_continuity(continuity):
    """"G1" or "G2" (any case) -> the enumeration value."""
    if isinstance(continuity, str) and continuity.upper() in CONTINUITY_VALUES:
        return continuity.upper()
    raise EulerFilletError(f"continuity must be one of {CONTINUITY_VALUES}, got {continuity!r}")


def blend_plane(ps, ts, pe, te, curvatures):
    """(origin P_S, unit chord e_1, e_2, unit normal n) of the plane of planar G2 data;
    EulerFilletError for space data: the tangents, the curvature planes or the chord off the
    plane (an end point out of the start's plane, such as arcs in parallel planes)."""
    ps, ts, pe, te = (np.asarray(v, dtype=float) for v in (ps, ts, pe, te))
    chord = pe - ps
    length = np.linalg.norm(chord)
    e1 = chord / length
    # the plane's normal from the tangent or the curvature vector (a normal itself) that
    # fixes it best: |e_1 x T| and |c| |chord| measure how well
    candidates = [np.cross(e1, ts), np.cross(e1, te)] + [c * length for c in curvatures]
    normal = max(candidates, key=np.linalg.norm)
    if np.linalg.norm(normal) <= PLANAR_TOLERANCE:
        normal = np.cross(e1, np.eye(3)[int(np.argmin(np.abs(e1)))])
    normal = normal / np.linalg.norm(normal)
    off = max([abs(normal @ ts), abs(normal @ te), abs(normal @ e1)]
              + [np.linalg.norm(np.cross(c, normal)) * length for c in curvatures])
    if off > PLANAR_TOLERANCE:
        raise EulerFilletError(
            f"continuity G2: the edges' ends are not in one plane (a tangent, a curvature plane or the end "
            f"point {off:.3g} off it); G2 blends are planar only, use continuity G1 for space data")
    return ps, e1, np.cross(normal, e1), normal


def planar_g2(edge_a, edge_b, reverse_a, reverse_b, key, limit):
    """hermite_g2 on the edges' ends in their plane; the result placed back in space."""
    ps, ts, pe, te = blend_data(edge_a, edge_b, reverse_a, reverse_b)
    check_chord(ps, pe, 3)
    vectors = [edge_curvature_vector(edge_a, not reverse_a), edge_curvature_vector(edge_b, reverse_b)]
    origin, e1, e2, normal = blend_plane(ps, ts, pe, te, vectors)
    signs = [end_parameter(edge_a, not reverse_a)[1] * (-1.0 if reverse_a else 1.0),
             end_parameter(edge_b, reverse_b)[1] * (-1.0 if reverse_b else 1.0)]
    ks, ke = (sign * float(v @ normal) for sign, v in zip(signs, vectors))
    frame = np.stack([e1, e2])

    def local(v, point=False):
        return frame @ (np.asarray(v, dtype=float) - (origin if point else 0.0))

    result = hermite_g2(local(ps, True), local(ts), ks, local(pe, True), local(te), ke, method=key,
                        max_polygon_size=limit)
    for segment in result.segments:
        segment.poles = origin + segment.poles @ frame
    result.polygon = origin + result.polygon @ frame
    result.segments[0].poles[0], result.segments[-1].poles[-1] = ps, pe
    return result


def build_blend(edge_a, edge_b, *, method="Bezier", reverse_a=False, reverse_b=False,
                max_polygon_size=DEFAULT_MAX_POLYGON_SIZE, continuity="G1"):
    """The blend edge and the core's result, from two links (see ``pick_edge``)."""
    key = method_of(method).name
    limit = check_max_polygon_size(max_polygon_size)
    continuity = check_continuity(continuity)
    edges = pick_edge(edge_a, "EdgeA"), pick_edge(edge_b, "EdgeB")
    if continuity == "G2":
        result = planar_g2(*edges, reverse_a, reverse_b, key, limit)
    else:
        result = blend_3d(*blend_data(*edges, reverse_a, reverse_b), method=key, max_polygon_size=limit)
    return joined_curve(result.segments).toShape(), result


PROPERTIES = {"method": "Method", "reverse_a": "ReverseA", "reverse_b": "ReverseB",
              "max_polygon_size": "MaxPolygonSize", "continuity": "Continuity"}  # build_blend keyword -> property


def feature_options(obj):
    """The options stored on a feature, as ``build_blend`` keywords."""
    return {key: getattr(obj, prop) for key, prop in PROPERTIES.items()}


class EulerBlend(PlainDataProxy):
    """Proxy of a G1 or G2 Euler blend between two edges."""

    Type = "EulerBlend"
    GROUP = "Blend"
    INPUTS = (
        ("App::PropertyLinkSubGlobal", "EdgeA", QT_TRANSLATE_NOOP("App::Property", "Edge the blend leaves (from its end)"), None),
        ("App::PropertyLinkSubGlobal", "EdgeB", QT_TRANSLATE_NOOP("App::Property", "Edge the blend joins (at its start)"), None),
        ("App::PropertyEnumeration", "Method", QT_TRANSLATE_NOOP("App::Property", "Bezier: one Euler Bezier curve of degree n; "
                                               "BSpline: one cubic Euler B-spline"), METHOD_VALUES),
        ("App::PropertyBool", "ReverseA", QT_TRANSLATE_NOOP("App::Property", "Leave EdgeA from its start instead (flip its direction)"), False),
        ("App::PropertyBool", "ReverseB", QT_TRANSLATE_NOOP("App::Property", "Join EdgeB at its end instead (flip its direction)"), False),
        ("App::PropertyIntegerConstraint", "MaxPolygonSize", QT_TRANSLATE_NOOP("App::Property", "Largest Euler polygon size n tried"),
         (DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE, 1)),
        ("App::PropertyEnumeration", "Continuity", QT_TRANSLATE_NOOP("App::Property", "G1: tangent continuous (space edges too); G2: "
                                                   "curvature continuous too (edges in one plane)"),
         CONTINUITY_VALUES),
    )
    OUTPUTS = (
        ("App::PropertyInteger", "Degree", QT_TRANSLATE_NOOP("App::Property", "Degree of the blend curve")),
        ("App::PropertyInteger", "PolygonSize", QT_TRANSLATE_NOOP("App::Property", "Euler polygon size n")),
        ("App::PropertyAngle", "Elevation", QT_TRANSLATE_NOOP("App::Property", "Angle of the end tangents with the middle plane")),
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
