"""EulerBlend: a parametric G1 Euler blend between two edges, measured on the FreeCAD edge."""
import math

import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.core import EulerFilletError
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


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_two_piece_blend_is_one_wire_of_g2_joined_edges(doc, method):
    """Data no single Euler curve meets: the core joins two pieces G2; the feature's shape
    is one wire of one edge per piece, exact at the ends and G2 at the joint."""
    a = doc.addObject("Part::Feature", "A")
    a.Shape = Part.LineSegment(V(0, 0, 0) - unit(V(1, 2, 1)) * 3, V(0, 0, 0)).toShape()
    b = doc.addObject("Part::Feature", "B")
    b.Shape = Part.LineSegment(V(4, 0, 0), V(4, 0, 0) + unit(V(-1, 2, -1)) * 3).toShape()
    doc.recompute()
    blend = freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"), method=method)
    edges = blend.Shape.Edges
    assert len(blend.Shape.Wires) == 1 and len(edges) == 2
    p0, t0, _, t_joint = ends(edges[0])
    joint, t_next, p1, t1 = ends(edges[1])
    assert (p0 - V(0, 0, 0)).Length <= 1e-12 * 4 and (p1 - V(4, 0, 0)).Length <= 1e-12 * 4
    assert angle(t0, unit(V(1, 2, 1))) <= ANGLE_TOL and angle(t1, unit(V(-1, 2, -1))) <= ANGLE_TOL
    assert (edges[0].Vertexes[-1].Point - joint).Length <= 1e-12
    assert angle(t_joint, t_next) <= 1e-9
    first, last = edges[0].ParameterRange[1], edges[1].ParameterRange[0]
    assert abs(edges[0].curvatureAt(first) - edges[1].curvatureAt(last)) * 4 <= 1e-7
    assert blend.PolygonSize >= 4
