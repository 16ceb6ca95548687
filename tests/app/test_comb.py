"""Curvature combs: teeth along the normal with length curvature * scale, envelope through the tips."""
import numpy as np
import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.app.comb_feature import CombDrawing, comb_shape
from helpers import V, hexagon_sketch, is_line  # noqa: F401


def split_comb(shape):
    """A comb compound -> (teeth, one line edge each, read from the polyline edges that
    hold them; envelope wires)."""
    wires = shape.Wires
    envelope_edges = {e.hashCode() for w in wires for e in w.Edges}
    polylines = [e for e in shape.Edges if e.hashCode() not in envelope_edges]
    drawing = CombDrawing.from_shape(Part.Compound(polylines))
    teeth = [Part.makeLine(tuple(root), tuple(tip)) for roots, tips in zip(drawing.roots, drawing.tips)
             for root, tip in zip(roots.tolist(), tips.tolist())]
    return teeth, wires


def teeth_and_envelopes(comb):
    return split_comb(comb.Shape)


def comb_of_fillet(doc, sketch, **options):
    fillet = freecad_euler.make_fillet(sketch, size_mode="Setback", size=2.0, comb=False)
    return fillet, freecad_euler.make_comb(fillet, **options)


def test_teeth_follow_curvature(doc, hexagon_sketch):
    fillet, comb = comb_of_fillet(doc, hexagon_sketch, samples=20, scale=3.0)
    assert comb.Proxy.Type == "CurvatureComb"
    teeth, envelopes = teeth_and_envelopes(comb)
    curved = [e for e in fillet.Shape.Edges if not is_line(e)]
    assert len(envelopes) == len(curved) == 12
    assert 0 < len(teeth) <= 20 * len(curved)
    for tooth in teeth:
        root = tooth.Vertexes[0].Point
        edge = min(curved, key=lambda e: e.distToShape(tooth.Vertexes[0])[0])
        u = edge.Curve.parameter(root)
        kappa = edge.Curve.curvature(u)
        assert tooth.Length == pytest.approx(3.0 * kappa, rel=1e-9)
        direction = tooth.Vertexes[1].Point - root
        assert abs(direction.dot(edge.Curve.tangent(u)[0])) < 1e-9 * max(direction.Length, 1)
        centre = edge.Curve.centerOfCurvature(u)
        assert direction.dot(centre - root) < 0    # away from the centre of curvature


def test_reverse_points_teeth_to_the_centre(doc, hexagon_sketch):
    fillet, comb = comb_of_fillet(doc, hexagon_sketch, samples=10, scale=3.0, reverse=True)
    teeth, _ = teeth_and_envelopes(comb)
    curved = [e for e in fillet.Shape.Edges if not is_line(e)]
    for tooth in teeth:
        root = tooth.Vertexes[0].Point
        edge = min(curved, key=lambda e: e.distToShape(tooth.Vertexes[0])[0])
        centre = edge.Curve.centerOfCurvature(edge.Curve.parameter(root))
        assert (tooth.Vertexes[1].Point - root).dot(centre - root) > 0


def test_automatic_scale_is_sized_from_the_geometry(doc, hexagon_sketch):
    _, comb = comb_of_fillet(doc, hexagon_sketch, samples=30)
    teeth, _ = teeth_and_envelopes(comb)
    size = hexagon_sketch.Shape.BoundBox.DiagonalLength
    longest = max(t.Length for t in teeth)
    assert 0.05 * size < longest <= 0.25 * size


def test_straight_edges_get_no_teeth(doc):
    base = doc.addObject("Part::Feature", "Lines")
    base.Shape = Part.makePolygon([V(0, 0, 0), V(5, 0, 0), V(5, 5, 0)])
    comb = freecad_euler.make_comb(base)
    assert comb.Shape.Edges == []


def test_comb_of_a_sketch_bspline_and_sub_edges(doc):
    sketch = doc.addObject("Sketcher::SketchObject", "Curves")
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots([V(0, 0, 0), V(3, 4, 0), V(6, -2, 0), V(9, 1, 0)],
                                   [4, 4], [0, 1], False, 3)
    sketch.addGeometry(curve, False)
    sketch.addGeometry(Part.LineSegment(V(9, 1, 0), V(12, 1, 0)), False)
    doc.recompute()
    comb = freecad_euler.make_comb((sketch, ["Edge1"]), samples=16, scale=1.0)
    teeth, envelopes = teeth_and_envelopes(comb)
    assert len(envelopes) == 1 and len(teeth) == 16
    edge = sketch.Shape.Edge1
    for tooth in teeth:
        u = edge.Curve.parameter(tooth.Vertexes[0].Point)
        assert tooth.Length == pytest.approx(edge.Curve.curvature(u), rel=1e-9)


def test_comb_follows_its_source(doc, hexagon_sketch):
    fillet, comb = comb_of_fillet(doc, hexagon_sketch, samples=10, scale=2.0)
    first = max(t.Length for t in teeth_and_envelopes(comb)[0])
    fillet.Size = 1.0     # a smaller fillet curves more
    doc.recompute()
    second = max(t.Length for t in teeth_and_envelopes(comb)[0])
    assert second == pytest.approx(2.0 * max(fillet.MaxCurvature), rel=1e-3)
    assert second > first * 1.5


def test_comb_shape_of_plain_edges():
    circle = Part.makeCircle(4.0)
    compound = comb_shape([circle], samples=9, scale=8.0)
    teeth, _ = split_comb(compound)
    assert len(teeth) == 9
    for tooth in teeth:
        assert tooth.Length == pytest.approx(2.0, rel=1e-12)
        assert tooth.Vertexes[1].Point.Length == pytest.approx(6.0, rel=1e-12)


def test_comb_shape_holds_one_polyline_of_teeth_per_curved_edge(doc, hexagon_sketch):
    """The comb's Shape: per curved edge one edge through its teeth (r0 t0 t1 r1 r2 t2 ...)
    and one envelope wire; read back, it gives the drawing it was built from, and a shape
    of one edge per tooth (as saved by earlier versions) reads as the same teeth."""
    _, comb = comb_of_fillet(doc, hexagon_sketch, samples=50, scale=2.0)
    built = comb.Proxy.last_drawing(comb)
    envelope_edges = {e.hashCode() for w in comb.Shape.Wires for e in w.Edges}
    polylines = [e for e in comb.Shape.Edges if e.hashCode() not in envelope_edges]
    assert len(polylines) == len(comb.Shape.Wires) == 12
    assert built.tooth_count == sum(len(r) for r in built.roots) > 500
    read = CombDrawing.from_shape(comb.Shape)
    for field in ("roots", "tips", "envelopes"):
        for ours, theirs in zip(getattr(read, field), getattr(built, field), strict=True):
            assert np.abs(ours - theirs).max() < 1e-12
    one_edge_per_tooth = Part.Compound(
        [Part.makeLine(tuple(r), tuple(t)) for roots, tips in zip(built.roots, built.tips)
         for r, t in zip(roots.tolist(), tips.tolist())] + comb.Shape.Wires)
    old = CombDrawing.from_shape(one_edge_per_tooth)
    assert old.tooth_count == built.tooth_count
    assert np.abs(np.vstack(old.tips) - np.vstack(built.tips)).max() < 1e-12
