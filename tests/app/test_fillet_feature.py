"""The EulerFillet feature on real sketches, measured on its FreeCAD edges."""
import math

import pytest

import FreeCAD
import Part

import freecad_euler
from helpers import (V, curvature_samples, extremum_count, fillets_of, hexagon_sketch,  # noqa: F401
                     is_line, joint_gaps, move_point, pentagram_outline, pentagram_sketch, polyline_sketch,
                     regular_polygon)

G2_TOL = 1e-7


def fillet_scale(wire):
    """A length of the fillets' size (for the scale-free |delta kappa| * size)."""
    return max(edge.Length for edge in wire.Edges if not is_line(edge))


def assert_g2(wire, edges_per_fillet):
    assert wire.isClosed()
    size = fillet_scale(wire)
    gaps = joint_gaps(wire)
    assert max(g[0] for g in gaps) <= 1e-9 * size
    assert max(g[1] for g in gaps) <= 1e-9
    assert max(g[2] for g in gaps) * size <= G2_TOL
    for fillet in fillets_of(wire, edges_per_fillet):
        assert extremum_count(curvature_samples(fillet)) == 1
    return max(g[2] for g in gaps) * size


def test_hexagon_degrees_and_g2(hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="EdgeFraction", size=1 / 3)
    assert fillet.TypeId == "Part::FeaturePython"
    assert fillet.Proxy.Type == "EulerFillet"
    assert list(fillet.Degrees) == [4] * 6
    assert list(fillet.RoundedCorners) == list(range(6))
    wire = fillet.Shape
    assert wire.ShapeType == "Wire"
    kinds = [type(e.Curve).__name__ for e in wire.OrderedEdges]
    assert kinds.count("BSplineCurve") == 12 and kinds.count("Line") == 6
    for edge in wire.Edges:
        if not is_line(edge):
            assert edge.Curve.Degree == 4 and edge.Curve.NbKnots == 2
    assert_g2(wire, 2)
    assert len(fillet.MaxCurvature) == 6 and all(k > 0 for k in fillet.MaxCurvature)


def test_pentagram_degrees_and_g2(pentagram_sketch):
    fillet = freecad_euler.make_fillet(pentagram_sketch, size_mode="EdgeFraction", size=0.5)
    assert list(fillet.Degrees) == [7, 4] * 5
    wire = fillet.Shape
    assert all(not is_line(e) for e in wire.Edges)   # midpoint to midpoint: no straight piece
    assert_g2(wire, 2)


def test_bspline_method_degrees(hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, method="BSpline",
                                       size_mode="EdgeFraction", size=1 / 3)
    assert list(fillet.Degrees) == [3] * 6
    assert all(n >= 4 for n in fillet.PolygonSizes)
    for edge in fillet.Shape.Edges:
        if not is_line(edge):
            assert edge.Curve.Degree == 3
    assert_g2(fillet.Shape, 1)


def test_pentagram_bspline_g2(pentagram_sketch):
    fillet = freecad_euler.make_fillet(pentagram_sketch, method="BSpline",
                                       size_mode="EdgeFraction", size=0.5)
    assert list(fillet.Degrees) == [3] * 10
    assert_g2(fillet.Shape, 1)


@pytest.mark.parametrize("size_mode, size", [("Setback", 2.0), ("Deviation", 0.5),
                                             ("MinRadius", 3.0)])
def test_size_modes(hexagon_sketch, size_mode, size):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode=size_mode, size=size)
    assert_g2(fillet.Shape, 2)
    if size_mode == "MinRadius":
        assert max(fillet.MaxCurvature) == pytest.approx(1 / size, rel=1e-9)
        measured = max(curvature_samples([e for e in fillet.Shape.Edges if not is_line(e)], 101))
        assert measured == pytest.approx(1 / size, rel=1e-9)


def test_placement_of_the_sketch_is_respected(doc):
    sketch = polyline_sketch(doc, regular_polygon(6))
    sketch.Placement = FreeCAD.Placement(V(5, -3, 7), FreeCAD.Rotation(V(1, 1, 0), 40))
    doc.recompute()
    fillet = freecad_euler.make_fillet(sketch, size_mode="EdgeFraction", size=1 / 3, comb=False)
    assert fillet.Placement.toMatrix() == sketch.Placement.toMatrix()
    normal = sketch.Placement.Rotation.multVec(V(0, 0, 1))
    for vertex in fillet.Shape.Vertexes:
        assert abs((vertex.Point - sketch.Placement.Base).dot(normal)) < 1e-9
    for line in (e for e in fillet.Shape.Edges if is_line(e)):
        for end in line.Vertexes:
            assert sketch.Shape.distToShape(end)[0] < 1e-9


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
@pytest.mark.parametrize("outline", ["hexagon", "pentagram"])
def test_extrude_gives_valid_solid(doc, method, outline):
    points = regular_polygon(6) if outline == "hexagon" else pentagram_outline()
    sketch = polyline_sketch(doc, points)
    sketch.Placement = FreeCAD.Placement(V(1, 2, 3), FreeCAD.Rotation(V(1, 0, 0), 25))
    doc.recompute()
    fillet = freecad_euler.make_fillet(sketch, method=method, size_mode="EdgeFraction", size=1 / 3)
    extrude = doc.addObject("Part::Extrusion", "Extrude")
    extrude.Base = fillet
    extrude.DirMode = "Normal"
    extrude.LengthFwd = 4.0
    extrude.Solid = True
    doc.recompute()
    solid = extrude.Shape
    assert "Invalid" not in extrude.State
    assert solid.isValid() and len(solid.Solids) == 1
    area = Part.Face(fillet.Shape).Area
    caps = [face.Area for face in solid.Faces if isinstance(face.Surface, Part.Plane) and face.Area > 0.5 * area]
    assert caps == pytest.approx([area, area], rel=1e-12)
    assert solid.Volume == pytest.approx(area * 4, rel=1e-5)    # GProp integrates B-spline faces to ~1e-6


def test_selection_rounds_only_named_corners(doc, hexagon_sketch):
    shape = hexagon_sketch.Shape
    names = []
    for index, vertex in enumerate(shape.Vertexes, start=1):
        if (vertex.Point - V(10, 0, 0)).Length < 1e-9:
            names.append(f"Vertex{index}")
    fillet = freecad_euler.make_fillet((hexagon_sketch, names), size_mode="Setback", size=2.0)
    assert list(fillet.RoundedCorners) == [0]
    assert len([e for e in fillet.Shape.Edges if not is_line(e)]) == 2


def test_edge_selection_rounds_its_two_corners(hexagon_sketch):
    fillet = freecad_euler.make_fillet((hexagon_sketch, ["Edge1"]), size_mode="Setback", size=2.0)
    assert list(fillet.RoundedCorners) == [0, 1]


def test_corners_property_and_fixed_degree(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=2.0,
                                       corners=[1, 3], polygon_size=6)
    assert list(fillet.RoundedCorners) == [1, 3]
    assert list(fillet.Degrees) == [6, 6]
    fillet.Corners = []
    doc.recompute()
    assert list(fillet.RoundedCorners) == list(range(6))


def test_open_polyline_part_feature(doc):
    points = [V(0, 0, 0), V(10, 0, 0), V(10, 10, 0), V(20, 12, 0)]
    base = doc.addObject("Part::Feature", "Polyline")
    base.Shape = Part.makePolygon(points)
    fillet = freecad_euler.make_fillet(base, size_mode="Setback", size=2.0)
    wire = fillet.Shape
    assert not wire.isClosed()
    assert list(fillet.RoundedCorners) == [1, 2]
    assert (wire.OrderedVertexes[0].Point - points[0]).Length < 1e-12
    assert (wire.OrderedVertexes[-1].Point - points[-1]).Length < 1e-12
    assert max(g[2] for g in joint_gaps(wire)) * 2.0 <= G2_TOL


def test_space_polyline(doc):
    points = [V(0, 0, 0), V(10, 0, 0), V(10, 10, 3), V(0, 12, 8)]
    base = doc.addObject("Part::Feature", "Polyline3D")
    base.Shape = Part.makePolygon(points)
    fillet = freecad_euler.make_fillet(base, size_mode="Setback", size=2.0, comb=False)
    assert max(g[2] for g in joint_gaps(fillet.Shape)) * 2.0 <= G2_TOL


def test_draft_wire(doc):
    Draft = pytest.importorskip("Draft")
    placement = FreeCAD.Placement(V(3, 4, 5), FreeCAD.Rotation(V(0, 1, 1), 30))
    wire = Draft.make_wire(regular_polygon(5), closed=True, placement=placement, face=False)
    doc.recompute()
    fillet = freecad_euler.make_fillet(wire, size_mode="EdgeFraction", size=0.25)
    assert len(fillet.Degrees) == 5
    shape = fillet.Shape
    assert shape.ShapeType == "Wire" and shape.isClosed()
    assert [type(e.Curve).__name__ for e in shape.OrderedEdges].count("BSplineCurve") == 10
    assert fillet.Placement.toMatrix() == wire.Placement.toMatrix()
    for line in (e for e in shape.Edges if is_line(e)):       # the lines lie on the wire's edges
        for end in line.Vertexes:
            assert wire.Shape.distToShape(end)[0] < 1e-9


def test_part_feature_with_a_selection_of_vertices_and_edges(doc):
    points = regular_polygon(6)
    base = doc.addObject("Part::Feature", "Hexagon")
    base.Shape = Part.makePolygon(points + [points[0]])
    names = {}
    for index, vertex in enumerate(base.Shape.Vertexes, start=1):
        names[min(range(6), key=lambda k: (vertex.Point - points[k]).Length)] = f"Vertex{index}"
    edge5 = base.Shape.Edge5
    ends = sorted(min(range(6), key=lambda k: (v.Point - points[k]).Length) for v in edge5.Vertexes)
    fillet = freecad_euler.make_fillet((base, [names[3], "Edge5"]), size_mode="Setback", size=2.0)
    assert list(fillet.RoundedCorners) == sorted({3, *ends})
    assert list(fillet.Base[1]) == [names[3], "Edge5"]
    curved = [e for e in fillet.Shape.Edges if not is_line(e)]
    assert len(curved) == 2 * len(fillet.RoundedCorners)
    for vertex in fillet.RoundedCorners:   # each rounded corner has a fillet right next to it
        assert min(e.distToShape(Part.Vertex(points[vertex]))[0] for e in curved) < 2.0


def test_moving_a_sketch_vertex_recomputes_fillet_and_comb(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0)
    comb = [o for o in fillet.InList if getattr(o.Proxy, "Type", "") == "CurvatureComb"][0]
    before, comb_before = fillet.Shape.copy(), comb.Shape.copy()
    move_point(hexagon_sketch, 0, 1, V(12, 1, 0))
    doc.recompute()
    assert "Invalid" not in fillet.State
    assert not fillet.Shape.isSame(before)
    assert fillet.Shape.BoundBox.XMax > before.BoundBox.XMax + 0.5
    assert comb.Shape.BoundBox.XMax != pytest.approx(comb_before.BoundBox.XMax)
    assert max(g[2] for g in joint_gaps(fillet.Shape)) <= G2_TOL


def test_changing_size_and_method_recomputes(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0)
    short = sum(e.Length for e in fillet.Shape.Edges if is_line(e))
    fillet.Size = 2.0
    doc.recompute()
    assert sum(e.Length for e in fillet.Shape.Edges if is_line(e)) == pytest.approx(short - 6 * 2.0)
    fillet.Method = "BSpline"
    doc.recompute()
    assert list(fillet.Degrees) == [3] * 6
    assert len(fillet.Shape.Edges) == 12


def shuffled_pentagram(doc, first_from_tip):
    """Pentagram lines in shuffled order and directions; line 0 starts at a tip or not."""
    points = pentagram_outline()
    lines = [(points[i], points[(i + 1) % 10]) for i in range(10)]
    order = [0, 7, 3, 9, 1, 5, 8, 2, 6, 4]
    geometry = []
    for k, i in enumerate(order):
        start, end = lines[i]
        if (k % 2 == 1) or (k == 0 and not first_from_tip):
            start, end = end, start
        geometry.append(Part.LineSegment(start, end))
    sketch = doc.addObject("Sketcher::SketchObject", "Shuffled")
    sketch.addGeometry(geometry, False)
    doc.recompute()
    return sketch


@pytest.mark.parametrize("first_from_tip, degrees", [(True, [7, 4] * 5), (False, [4, 7] * 5)])
def test_vertex_numbering_follows_the_first_line(doc, first_from_tip, degrees):
    sketch = shuffled_pentagram(doc, first_from_tip)
    fillet = freecad_euler.make_fillet(sketch, size_mode="EdgeFraction", size=0.5, comb=False)
    assert list(fillet.Degrees) == degrees
    start = sketch.Geometry[0].StartPoint
    assert list(fillet.RoundedCorners) == list(range(10))
    in_sketch = freecad_euler.fillet_sketch(sketch, size_mode="EdgeFraction", size=0.5)
    assert in_sketch.degrees == degrees
    apex = sketch.Geometry[in_sketch.fillet_geometry[0]].value(1.0)   # corner 0's bisector point:
                                                                      # the halves' join, knot 1
    nearest = min(pentagram_outline(), key=lambda p: (p - apex).Length)
    assert (nearest - start).Length < 1e-9


SPEC_INPUTS = ("Base", "Method", "SizeMode", "Size", "Corners", "PolygonSize", "MaxPolygonSize")
SPEC_OUTPUTS = ("Degrees", "MaxCurvature")
PROP_READ_ONLY, PROP_OUTPUT = 24, 27     # App::Property::Status bits, as getPropertyStatus lists them


def test_property_names_and_read_only_outputs(hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0)
    for name in SPEC_INPUTS + SPEC_OUTPUTS:
        assert name in fillet.PropertiesList
    for name in SPEC_INPUTS:
        assert "ReadOnly" not in fillet.getEditorMode(name)
    for name in SPEC_OUTPUTS:
        assert fillet.getEditorMode(name) == ["ReadOnly"]
        assert {PROP_READ_ONLY, PROP_OUTPUT} <= set(fillet.getPropertyStatus(name))
    assert fillet.getEnumerationsOfProperty("Method") == ["Bezier", "BSpline"]
    assert fillet.getEnumerationsOfProperty("SizeMode") == ["Setback", "Deviation", "EdgeFraction",
                                                            "MinRadius"]
    comb = [o for o in fillet.InList if o.Proxy.Type == "CurvatureComb"][0]
    for name in ("Source", "Samples", "Scale", "Reverse"):
        assert name in comb.PropertiesList


def test_size_documentation_follows_the_size_mode(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0, comb=False)
    assert "Distance from the corner" in fillet.getDocumentationOfProperty("Size")
    fillet.SizeMode = "EdgeFraction"
    fillet.Size = 0.25
    doc.recompute()
    assert "Fraction of each adjacent edge" in fillet.getDocumentationOfProperty("Size")
    lines = [e.Length for e in fillet.Shape.Edges if is_line(e)]
    assert lines == pytest.approx([5.0] * 6)          # a quarter of each 10 mm edge at each end


def test_comb_follows_method_and_corners(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=2.0)
    comb = [o for o in fillet.InList if o.Proxy.Type == "CurvatureComb"][0]
    assert len(comb.Shape.Wires) == 12                 # one envelope per Bezier half
    fillet.Method = "BSpline"
    doc.recompute()
    assert len(comb.Shape.Wires) == 6
    fillet.Corners = [2, 4]
    doc.recompute()
    assert list(fillet.RoundedCorners) == [2, 4]
    assert len(comb.Shape.Wires) == 2
    assert "Invalid" not in comb.State
