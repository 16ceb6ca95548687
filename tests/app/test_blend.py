"""EulerBlend: a parametric G1 Euler blend between two edges, measured on the FreeCAD edge."""
import math

import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.core import EulerFilletError, hermite_g2
from helpers import (V, curvature_samples, edge_ends, extremum_count, line, reopened,  # noqa: F401
                     skew_lines, unit)

ANGLE_TOL = 1e-10


def angle(u, v):
    """Angle between two vectors, accurate near 0 (unlike acos)."""
    return math.atan2(u.cross(v).Length, u.dot(v))


def ends(edge):
    """Start point, start tangent, end point, end tangent of an edge."""
    (p0, t0, _), (p1, t1, _) = edge_ends(edge)
    return p0, t0, p1, t1


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_blend_joins_the_edges_with_g1(doc, skew_lines, method):
    a, b = skew_lines
    blend = freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"), method=method)
    assert blend.Proxy.Type == "EulerBlend"
    edges = blend.Shape.Edges
    assert len(edges) == 1 and isinstance(edges[0].Curve, Part.BSplineCurve)
    p0, t0, p1, t1 = ends(edges[0])
    chord = (V(8, 6, 3) - V(0, 0, 0)).Length
    assert (p0 - V(0, 0, 0)).Length <= 1e-12 * chord
    assert (p1 - V(8, 6, 3)).Length <= 1e-12 * chord
    assert angle(t0, V(1, 0, 0)) <= ANGLE_TOL
    assert angle(t1, unit(V(0, 10, 2))) <= ANGLE_TOL
    assert blend.Degree == (blend.PolygonSize if method == "Bezier" else 3)
    assert blend.Elevation.Value != 0.0
    assert extremum_count(curvature_samples(edges, 2001)) <= 1


def test_flipping_either_end(doc, skew_lines):
    a, b = skew_lines
    blend = freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"), reverse_a=True, reverse_b=True)
    p0, t0, p1, t1 = ends(blend.Shape.Edges[0])
    assert (p0 - V(-10, 0, 0)).Length <= 1e-9
    assert (p1 - V(8, 16, 5)).Length <= 1e-9
    assert angle(t0, V(-1, 0, 0)) <= ANGLE_TOL
    assert angle(t1, unit(V(0, -10, -2))) <= ANGLE_TOL


def test_parametric_update_and_comb(doc, skew_lines):
    a, b = skew_lines
    blend = freecad_euler.make_blend((a, "Edge1"), b, method="BSpline", comb=True)
    comb = [o for o in doc.Objects if getattr(getattr(o, "Proxy", None), "Type", "") == "CurvatureComb"]
    assert len(comb) == 1 and comb[0].Shape.Edges
    b.Shape = Part.LineSegment(V(6, 4, -2), V(6, 14, -2)).toShape()
    doc.recompute()
    p0, _, p1, t1 = ends(blend.Shape.Edges[0])
    assert (p1 - V(6, 4, -2)).Length <= 1e-9
    assert angle(t1, V(0, 1, 0)) <= ANGLE_TOL
    blend.Method = "Bezier"
    doc.recompute()
    assert blend.Degree == blend.PolygonSize >= 4


def test_coplanar_edges_give_a_planar_blend(doc):
    a = line(doc, V(0, 0, 0), V(10, 0, 0), "A")
    b = line(doc, V(20, 8, 0), V(20, 20, 0), "B")
    doc.recompute()
    blend = freecad_euler.make_blend(a, b)
    edge = blend.Shape.Edges[0]
    assert max(abs(p.z) for p in edge.Curve.getPoles()) <= 1e-12
    assert blend.Elevation.Value == 0.0


def test_bad_input_adds_nothing(doc, skew_lines):
    a, b = skew_lines
    count = len(doc.Objects)
    with pytest.raises(EulerFilletError, match="not an edge"):
        freecad_euler.make_blend((a, "Vertex1"), b)
    box = doc.addObject("Part::Box", "Box")
    doc.recompute()
    with pytest.raises(EulerFilletError, match="name the one"):
        freecad_euler.make_blend(box, b)
    same = line(doc, V(0, 0, 0), V(5, 0, 0), "Same")
    with pytest.raises(EulerFilletError, match="coincide"):
        freecad_euler.make_blend((a, "Edge1"), (same, "Edge1"))
    assert len(doc.Objects) == count + 2


def test_saved_document_round_trip(tmp_path):
    doc = FreeCAD.newDocument("BlendRoundTrip")
    a = line(doc, V(-10, 0, 0), V(0, 0, 0), "LineA")
    b = line(doc, V(8, 6, 3), V(8, 16, 5), "LineB")
    blend = freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"), reverse_a=True, reverse_b=True)
    name, length, degree = blend.Name, blend.Shape.Edges[0].Length, blend.Degree
    with reopened(doc, tmp_path, "blend.FCStd") as again:
        restored = again.getObject(name)
        assert restored.Proxy.Type == "EulerBlend"
        assert restored.ReverseA and restored.ReverseB and restored.Method == "Bezier"
        restored.touch()
        again.recompute()
        assert "Invalid" not in restored.State
        assert math.isclose(restored.Shape.Edges[0].Length, length, rel_tol=1e-12)
        assert restored.Degree == degree


# -- continuity G2 -----------------------------------------------------------------------------

def arc(doc, centre, radius, start_deg, end_deg, name):
    """A Part::Feature arc of circle in the XY plane, counter-clockwise from start to end."""
    circle = Part.Circle(centre, V(0, 0, 1), radius)
    feature = doc.addObject("Part::Feature", name)
    feature.Shape = Part.ArcOfCircle(circle, math.radians(start_deg), math.radians(end_deg)).toShape()
    return feature


def spline(doc, points, name):
    """A Part::Feature B-spline interpolating points (XY plane)."""
    curve = Part.BSplineCurve()
    curve.interpolate(points)
    feature = doc.addObject("Part::Feature", name)
    feature.Shape = curve.toShape()
    return feature


def signed_curvature(edge, count):
    """Signed curvature (d1 x d2).z / |d1|^3 along an XY-plane edge, from the Part edge."""
    u0, u1 = edge.ParameterRange
    values = []
    for i in range(count):
        u = u0 + (u1 - u0) * i / (count - 1)
        d1, d2 = edge.derivative1At(u), edge.derivative2At(u)
        values.append(d1.cross(d2).z / d1.Length ** 3)
    return values


def travel_end(edge, at_end, backwards=False):
    """(point, unit tangent, signed curvature) at an XY-plane edge's end (or start) along the
    direction it is travelled (the edge's direction, or against it with ``backwards``)."""
    (p0, t0, _), (p1, t1, _) = edge_ends(edge)
    u0, u1 = edge.ParameterRange
    forward = edge.Orientation != "Reversed"
    u = u1 if at_end == forward else u0
    d1, d2 = edge.derivative1At(u), edge.derivative2At(u)
    sign = (1.0 if forward else -1.0) * (-1.0 if backwards else 1.0)
    tangent = (t1 if at_end else t0) * (-1.0 if backwards else 1.0)
    return (p1 if at_end else p0), tangent, sign * d1.cross(d2).z / d1.Length ** 3


def g2_gaps(edge_a, blend_edge, edge_b, reverse_a=False, reverse_b=False):
    """(point, tangent, signed curvature) gaps at both joints, measured on the Part edges;
    the point gap and the curvature gap relative to the chord."""
    leave, join = travel_end(edge_a, not reverse_a, reverse_a), travel_end(edge_b, reverse_b, reverse_b)
    start, end = travel_end(blend_edge, False), travel_end(blend_edge, True)
    chord = (end[0] - start[0]).Length
    return [((p[0] - q[0]).Length / chord, angle(p[1], q[1]), abs(p[2] - q[2]) * chord)
            for p, q in ((leave, start), (join, end))]


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_g2_blend_between_two_arcs_is_g2_on_the_part_edges(doc, method):
    a = arc(doc, V(0, 0, 0), 10.0, -60.0, 0.0, "ArcA")
    b = arc(doc, V(6, 14, 0), 4.0, 0.0, 90.0, "ArcB")
    doc.recompute()
    blend = freecad_euler.make_blend(a, b, method=method, continuity="G2")
    assert blend.Continuity == "G2"
    edge, = blend.Shape.Edges
    for point, tangent, kappa in g2_gaps(a.Shape.Edges[0], edge, b.Shape.Edges[0]):
        assert point <= 1e-12 and tangent <= ANGLE_TOL and kappa <= 1e-7, (point, tangent, kappa)
    assert max(abs(p.z) for p in edge.Curve.getPoles()) <= 1e-12
    assert extremum_count(signed_curvature(edge, 2001)) <= 2


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_g2_blend_between_an_arc_and_a_bspline(doc, method):
    a = arc(doc, V(0, 0, 0), 10.0, -60.0, 0.0, "ArcA")
    b = spline(doc, [V(12, 12, 0), V(14, 16, 0), V(18, 18, 0), V(22, 17, 0)], "SplineB")
    doc.recompute()
    blend = freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"), method=method, continuity="G2")
    edge, = blend.Shape.Edges
    for point, tangent, kappa in g2_gaps(a.Shape.Edges[0], edge, b.Shape.Edges[0]):
        assert point <= 1e-12 and tangent <= ANGLE_TOL and kappa <= 1e-7, (point, tangent, kappa)


def travelled_arc(doc, point, tangent_deg, curvature, length, name, ending):
    """A Part::Feature arc through three points, travelled with signed curvature along the
    unit tangent at `point`, which is its end (ending) or its start."""
    t = V(math.cos(math.radians(tangent_deg)), math.sin(math.radians(tangent_deg)), 0)
    n = V(-t.y, t.x, 0)
    at = [-length, -length / 2, 0.0] if ending else [0.0, length / 2, length]
    points = [point + t * (math.sin(curvature * s) / curvature) + n * ((1 - math.cos(curvature * s)) / curvature)
              for s in at]
    feature = doc.addObject("Part::Feature", name)
    feature.Shape = Part.Arc(*points).toShape()
    return feature


def test_g2_blend_of_chained_runs_is_g2_on_the_part_edges(doc):
    """Arcs whose data need runs chained from several Euler polygons (core: more than two
    extrema with one polygon per run): the blend edge is G2 at both joints, measured on the
    Part edges, with at most two interior curvature extrema."""
    a = travelled_arc(doc, V(0, 0, 0), -122.9, -1.383, 1.0, "ArcA", True)
    b = travelled_arc(doc, V(10, 0, 0), 162.7, 0.041, 8.0, "ArcB", False)
    doc.recompute()
    ts, te = (a.Shape.Edges[0].tangentAt(a.Shape.Edges[0].LastParameter),
              b.Shape.Edges[0].tangentAt(b.Shape.Edges[0].FirstParameter))
    core = hermite_g2((0, 0), (ts.x, ts.y), -1.383, (10, 0), (te.x, te.y), 0.041, method="bspline")
    assert max(core.pieces) > 1
    blend = freecad_euler.make_blend(a, b, method="BSpline", continuity="G2")
    edge, = blend.Shape.Edges
    for point, tangent, kappa in g2_gaps(a.Shape.Edges[0], edge, b.Shape.Edges[0]):
        assert point <= 1e-12 and tangent <= ANGLE_TOL and kappa <= 1e-7, (point, tangent, kappa)
    assert extremum_count(signed_curvature(edge, 4001)) <= 2


def test_g2_blend_from_a_line_to_an_ellipse(doc):
    """A line (curvature 0) and an arc of ellipse (curvature from its axes) in the XY plane."""
    a = line(doc, V(-10, 0, 0), V(0, 0, 0), "LineA")
    ellipse = Part.Ellipse(V(10, 8, 0), 6.0, 3.0)
    b = doc.addObject("Part::Feature", "EllipseB")
    b.Shape = Part.ArcOfEllipse(ellipse, math.radians(270), math.radians(340)).toShape()
    doc.recompute()
    blend = freecad_euler.make_blend(a, b, method="BSpline", continuity="G2")
    edge, = blend.Shape.Edges
    for point, tangent, kappa in g2_gaps(a.Shape.Edges[0], edge, b.Shape.Edges[0]):
        assert point <= 1e-12 and tangent <= ANGLE_TOL and kappa <= 1e-7, (point, tangent, kappa)


def test_g2_curvature_sign_follows_reversed_edges(doc):
    """Leaving an arc from its start (ReverseA) runs it backwards: its curvature changes sign."""
    a = arc(doc, V(0, 0, 0), 10.0, 0.0, 60.0, "ArcA")
    b = arc(doc, V(16, -8, 0), 6.0, 90.0, 180.0, "ArcB")
    doc.recompute()
    blend = freecad_euler.make_blend(a, b, continuity="G2", reverse_a=True, reverse_b=True)
    edge, = blend.Shape.Edges
    for point, tangent, kappa in g2_gaps(a.Shape.Edges[0], edge, b.Shape.Edges[0], True, True):
        assert point <= 1e-12 and tangent <= ANGLE_TOL and kappa <= 1e-7, (point, tangent, kappa)


def test_g2_refuses_space_data_and_bad_values(doc, skew_lines):
    a, b = skew_lines
    count = len(doc.Objects)
    with pytest.raises(EulerFilletError, match="not in one plane"):
        freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"), continuity="G2")
    same = line(doc, V(0, 0, 0), V(5, 0, 0), "Same")
    with pytest.raises(EulerFilletError, match="coincide"):
        freecad_euler.make_blend((a, "Edge1"), (same, "Edge1"), continuity="G2")
    for bad in ("G3", "", None, 2):
        with pytest.raises(EulerFilletError, match="continuity"):
            freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"), continuity=bad)
    assert len(doc.Objects) == count + 1


def test_g2_refuses_arcs_in_parallel_planes(doc):
    """Arcs in two parallel planes (normal z, 3 apart): their tangents and curvature planes
    agree, but the end point is off the start's plane; refused, nothing added (a fuzz
    finding: it used to be built with its end tangents 27-33 deg off)."""
    first = arc(doc, V(0, 0, 0), 5.0, 0.0, math.degrees(1.2), "Low")
    circle = Part.Circle(V(8, 0, 3), V(0, 0, 1), 4.0)
    second = doc.addObject("Part::Feature", "High")
    second.Shape = Part.ArcOfCircle(circle, 2.0, 3.0).toShape()
    count = len(doc.Objects)
    with pytest.raises(EulerFilletError, match="end point"):
        freecad_euler.make_blend(first, second, continuity="G2")
    assert len(doc.Objects) == count
    assert freecad_euler.make_blend(first, second, continuity="G1").Shape.Edges


def test_continuity_is_saved_and_old_documents_get_g1(tmp_path):
    doc = FreeCAD.newDocument("BlendG2RoundTrip")
    a = arc(doc, V(0, 0, 0), 10.0, -60.0, 0.0, "ArcA")
    b = arc(doc, V(6, 14, 0), 4.0, 0.0, 90.0, "ArcB")
    doc.recompute()
    blend = freecad_euler.make_blend(a, b, continuity="G2")
    old = freecad_euler.make_blend(a, b)
    old.removeProperty("Continuity")   # as saved before the property existed
    name, old_name, length = blend.Name, old.Name, blend.Shape.Edges[0].Length
    with reopened(doc, tmp_path, "blend_g2.FCStd") as again:
        restored = again.getObject(name)
        assert restored.Continuity == "G2"
        assert again.getObject(old_name).Continuity == "G1"
        restored.touch()
        again.recompute()
        assert "Invalid" not in restored.State
        assert math.isclose(restored.Shape.Edges[0].Length, length, rel_tol=1e-12)


def blend_joints(doc, ts, te, method):
    """The EulerBlend from a line ending at the origin along ts to a line starting at
    (4, 0, 0) along te: assert one edge, exact ends and tangents, G2 at every joint (a knot
    of full multiplicity); return the blend and its joints."""
    a = doc.addObject("Part::Feature", "A")
    a.Shape = Part.LineSegment(V(0, 0, 0) - ts * 3, V(0, 0, 0)).toShape()
    b = doc.addObject("Part::Feature", "B")
    b.Shape = Part.LineSegment(V(4, 0, 0), V(4, 0, 0) + te * 3).toShape()
    doc.recompute()
    blend = freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"), method=method)
    edge, = blend.Shape.Edges
    curve = edge.Curve
    p0, t0, p1, t1 = ends(edge)
    assert (p0 - V(0, 0, 0)).Length <= 1e-12 * 4 and (p1 - V(4, 0, 0)).Length <= 1e-12 * 4
    assert angle(t0, ts) <= ANGLE_TOL and angle(t1, te) <= ANGLE_TOL
    joints = [k for k, m in zip(curve.getKnots()[1:-1], curve.getMultiplicities()[1:-1]) if m == curve.Degree]
    eps = 1e-9 * (curve.LastParameter - curve.FirstParameter)
    for joint in joints:
        before, after = joint - eps, joint + eps
        assert angle(curve.tangent(before)[0], curve.tangent(after)[0]) <= 1e-7
        assert abs(curve.curvature(before) - curve.curvature(after)) * 4 <= 1e-7
    return blend, joints


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_two_piece_blend_is_one_edge_g2_at_the_joint(doc, method):
    """Data no single Euler curve meets: the core joins two pieces G2; the feature's shape
    is one B-spline edge (a knot at the joint), exact at the ends and G2 at the joint."""
    blend, joints = blend_joints(doc, unit(V(1, 2, 1)), unit(V(-1, 2, -1)), method)
    assert len(joints) == 1
    assert blend.PolygonSize >= 4


def test_chain_blend_is_one_edge_g2_at_every_joint(doc):
    """Both tangents against the chord: the core chains three Euler Bézier pieces; the
    feature's shape is one B-spline edge, a knot at each joint, G2 at every joint.  (The
    B-spline method's answer for these data is two spirals or a chain depending on the
    last bits of the arithmetic, so it is not asserted here.)"""
    ts = V(math.cos(math.radians(113.0)), math.sin(math.radians(113.0)), 0)
    te = V(math.cos(math.radians(127.3)), math.sin(math.radians(127.3)), 0)
    _, joints = blend_joints(doc, ts, te, "Bezier")
    assert len(joints) >= 2
