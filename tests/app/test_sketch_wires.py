"""fillet_sketch rounds every wire of a sketch (issue 21 item 4): a plate with two round holes and a
rectangular hole rounds every corner of every wire, G2 on the sketch's edges, and pads to a valid
solid with its holes; corners are addressed as the user sees them (numbers across the wires,
VertexN of the sketch's shape, vertices picked in the Sketcher)."""
import math

import pytest

import Part
import Sketcher

import freecad_euler
from freecad_euler.app.profile import EdgeIndex, corners_at
from freecad_euler.app.sketch_fillet import sketch_profile
from helpers import V, pad_in_body
from sketch_checks import dimension, fillet_extrema, fresh_fillet_gap, joint_bar, set_dimension

METHODS = ("Bezier", "BSpline")


def rectangle_lines(x0, y0, x1, y1):
    points = [V(x0, y0, 0), V(x1, y0, 0), V(x1, y1, 0), V(x0, y1, 0)]
    return [Part.LineSegment(points[i], points[(i + 1) % 4]) for i in range(4)]


def plate(doc):
    """A 60 x 40 plate from the origin, two holes of radius 4 and a 20 x 10 rectangular hole,
    its lines joined, the plate's width and the hole's height dimensioned."""
    sketch = doc.addObject("Sketcher::SketchObject", "Plate")
    sketch.addGeometry(rectangle_lines(0, 0, 60, 40) + [Part.Circle(V(12, 30, 0), V(0, 0, 1), 4.0),
                                                        Part.Circle(V(48, 30, 0), V(0, 0, 1), 4.0)]
                       + rectangle_lines(20, 8, 40, 18), False)
    joints = [Sketcher.Constraint("Coincident", first + i, 2, first + (i + 1) % 4, 1) for first in (0, 6) for i in range(4)]
    sketch.addConstraint(joints + [Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Vertical", 1),
                                   Sketcher.Constraint("Horizontal", 2), Sketcher.Constraint("Vertical", 3),
                                   Sketcher.Constraint("Horizontal", 6), Sketcher.Constraint("Vertical", 7),
                                   Sketcher.Constraint("Horizontal", 8), Sketcher.Constraint("Vertical", 9),
                                   Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 60.0),
                                   Sketcher.Constraint("DistanceY", 7, 1, 7, 2, 10.0)])
    doc.recompute()
    return sketch


@pytest.mark.parametrize("method", METHODS)
def test_a_plate_with_holes_rounds_every_wire_and_pads(doc, method):
    sketch = plate(doc)
    done = freecad_euler.fillet_sketch(sketch, method=method, size=2.0)
    assert done.result.rounded == list(range(4)) + list(range(6, 10))     # the circles (4, 5) have no corner
    assert len(done.fillet_geometry) == 8
    doc.recompute()
    wires = sketch.Shape.Wires
    assert len(wires) == 4 and all(w.isClosed() for w in wires)
    assert sorted(len(w.Edges) for w in wires) == [1, 1, 8, 8]
    tangent, jump = joint_bar(sketch)
    assert tangent <= 1e-9 and jump <= 1e-7
    assert fresh_fillet_gap(sketch, method=method, size=2.0) == (0.0, 8)
    set_dimension(sketch, dimension(sketch, "DistanceY", 10.0), 12.0)         # the hole's height
    doc.recompute()
    assert fresh_fillet_gap(sketch, method=method, size=2.0)[0] <= 1e-9
    assert fillet_extrema(sketch) == [1] * 8
    pytest.importorskip("PartDesign")
    pad = pad_in_body(doc, sketch, length=5.0)
    assert "Invalid" not in pad.State
    assert pad.Shape.isValid() and len(pad.Shape.Solids) == 1
    for height in (12.0, 14.0):            # the pad follows an edit of the padded sketch
        face = Part.makeFace(sketch.Shape.Wires, "Part::FaceMakerBullseye")
        assert face.Area < 60 * 40 - 2 * math.pi * 16 - 20 * height + 4 * 2.0 * 2.0         # the holes are holes
        # GProp integrates faces bounded by multi-span B-splines only to ~1e-4 (the curves are exact)
        assert pad.Shape.Volume == pytest.approx(face.Area * 5.0, rel=1e-4)
        if height == 12.0:
            set_dimension(sketch, dimension(sketch, "DistanceY", 12.0), 14.0)
            doc.recompute()
            assert "Invalid" not in pad.State and pad.Shape.isValid()
    assert fresh_fillet_gap(sketch, method=method, size=2.0)[0] <= 1e-9


def test_corners_by_number_name_and_pick(doc):
    """The hole's corners by number across the wires (6..9), a plate corner by the shape's
    vertex name, another picked in the Sketcher (its point: what the panel passes on)."""
    sketch = plate(doc)
    profile = sketch_profile(sketch)
    assert [len(w.points) for w in profile.wires] == [4, 1, 1, 4]
    corner = V(60, 40, 0)
    name = next(f"Vertex{k}" for k, v in enumerate(sketch.Shape.Vertexes, 1) if (v.Point - corner).Length < 1e-9)
    picked = corners_at([sketch.getPoint(0, 1)], profile)        # Sketcher vertex: line 0's start, the origin
    done = freecad_euler.fillet_sketch(sketch, size=1.5, corners=[6, 7, 8, 9, name] + picked)
    assert done.result.rounded == [0, 2, 6, 7, 8, 9]
    doc.recompute()
    points = [v.Point for v in sketch.Shape.Vertexes]
    assert not any((p - corner).Length < 1e-6 or p.Length < 1e-6 for p in points)
    assert any((p - V(60, 0, 0)).Length < 1e-12 for p in points)       # a corner not asked for: sharp


def test_an_edge_copy_whose_ends_sort_the_other_way_is_found():
    """profile.EdgeIndex (it misread a vertical arc of a sketch as its neighbouring line): a copy
    of a nearly vertical edge whose end points' x differ in the last bits the other way round is
    still that edge -- its ends were sorted by x, which put them in the other order."""
    edges = [Part.LineSegment(V(1e-15, 0, 0), V(0, 10, 0)).toShape(), Part.LineSegment(V(0, 0, 0), V(1, 8, 0)).toShape()]
    copy = Part.LineSegment(V(0, 0, 0), V(1e-15, 10, 0)).toShape()
    assert EdgeIndex(edges)(copy) == 0
