"""A sketch with holes: make_fillet rounds every corner of every wire, and the rounded profile
pads to the solid with its holes.

The sketch is a rounded rectangle (lines and arcs meeting tangentially: its eight joints are
no corners), two circles (no corner) and a rectangular hole (four corners).  Both methods
round the hole's four corners, leave the tangent joints and the circles as they are, are G2
at every joint a fillet made (measured on the FreeCAD edges), and the EulerFillet pads: Part
Extrude (Solid) of it, and a PartDesign Pad of its SubShapeBinder in a Body, to one valid
solid whose volume is the profile's area with the holes cut out, times the length.
"""
import math

import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.app.containers import binders_of
from helpers import V, edge_ends, is_line

LENGTH = 5.0
SETBACK = 2.0


def holed_sketch(doc, name="Holed"):
    """The rounded rectangle 60 x 40 (corner radius 5), circles of radius 4 at (+-18, 0) and
    the rectangular hole 16 x 12 around the origin."""
    sketch = doc.addObject("Sketcher::SketchObject", name)
    w, h, r = 30.0, 20.0, 5.0
    outline = [Part.LineSegment(V(-w + r, -h, 0), V(w - r, -h, 0)),
               Part.LineSegment(V(w, -h + r, 0), V(w, h - r, 0)),
               Part.LineSegment(V(w - r, h, 0), V(-w + r, h, 0)),
               Part.LineSegment(V(-w, h - r, 0), V(-w, -h + r, 0))]
    centres = [V(w - r, -h + r, 0), V(w - r, h - r, 0), V(-w + r, h - r, 0), V(-w + r, -h + r, 0)]
    arcs = [Part.ArcOfCircle(Part.Circle(c, V(0, 0, 1), r), (k - 1) * math.pi / 2, k * math.pi / 2)
            for k, c in enumerate(centres)]
    hole = [V(-8, -6, 0), V(8, -6, 0), V(8, 6, 0), V(-8, 6, 0)]
    sketch.addGeometry(outline + arcs + [Part.Circle(V(x, 0, 0), V(0, 0, 1), 4.0) for x in (-18.0, 18.0)]
                       + [Part.LineSegment(hole[i], hole[(i + 1) % 4]) for i in range(4)], False)
    doc.recompute()
    return sketch


def fillet_joints(shape, base):
    """(point gap, tangent angle, curvature jump) at every joint of consecutive edges of the
    shape's wires that is not a vertex of the base (the joints the fillets made)."""
    vertices = [v.Point for v in base.Shape.Vertexes]
    found = []
    for wire in shape.Wires:
        edges = wire.OrderedEdges
        for left, right in zip(edges, edges[1:] + edges[:1]):
            (_, _, _), (p1, t1, k1) = edge_ends(left)
            (p2, t2, k2), _ = edge_ends(right)
            if min((p1 - v).Length for v in vertices) < 1e-9:
                continue
            found.append(((p1 - p2).Length, t1.getAngle(t2), abs(k1 - k2)))
    return found


def face_area(shape):
    """The area inside the outer wire minus the areas inside the others (each wire's own face)."""
    areas = sorted((Part.Face(w).Area for w in shape.Wires), reverse=True)
    return areas[0] - sum(areas[1:])


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_every_corner_of_every_wire_is_rounded_and_the_result_pads(doc, method):
    sketch = holed_sketch(doc)
    fillet = freecad_euler.make_fillet(sketch, method=method, size_mode="Setback", size=SETBACK, comb=False)
    assert len(fillet.RoundedCorners) == 4 and len(fillet.SkippedCorners) == 8 and not fillet.RefusedCorners
    shape = fillet.Shape
    assert len(shape.Wires) == 4 and all(w.isClosed() for w in shape.Wires)
    curved = [e for e in shape.Edges if not is_line(e)]
    per_fillet = 2 if method == "Bezier" else 1
    assert len(curved) == 4 + 2 + 4 * per_fillet            # the outline's arcs, the circles, the fillets
    joints = fillet_joints(shape, sketch)
    assert len(joints) == 4 * (per_fillet + 1)
    assert max(j[0] for j in joints) < 1e-9 * SETBACK and max(j[1] for j in joints) < 1e-9
    assert max(j[2] for j in joints) * SETBACK < 1e-6
    area = face_area(shape)
    assert area > face_area(sketch.Shape)                    # the hole's rounded corners are material
    extrude = doc.addObject("Part::Extrusion", "Extrude")
    extrude.Base = fillet
    extrude.Dir = V(0, 0, LENGTH)
    extrude.Solid = True
    doc.recompute()
    assert extrude.isValid() and extrude.Shape.isValid() and len(extrude.Shape.Solids) == 1
    assert extrude.Shape.Volume == pytest.approx(area * LENGTH, rel=1e-6)    # OpenCASCADE's integration


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_the_fillet_of_a_sketch_with_holes_pads_in_a_body(doc, method):
    body = doc.addObject("PartDesign::Body", "Body")
    body.Placement = FreeCAD.Placement(V(50, -10, 3), FreeCAD.Rotation(V(1, 1, 0), 20))
    sketch = holed_sketch(doc)
    body.addObject(sketch)
    doc.recompute()
    fillet = freecad_euler.make_fillet(sketch, method=method, size_mode="Setback", size=SETBACK, comb=False,
                                       container=body)
    binder, = binders_of(fillet)
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = binder
    pad.Length = LENGTH
    doc.recompute()
    assert pad.isValid() and pad.Shape.isValid() and len(pad.Shape.Solids) == 1
    assert pad.Shape.Volume == pytest.approx(face_area(fillet.Shape) * LENGTH, rel=1e-6)
    # in the body's frame (the pad's shape is): the holes go through, the hole's corners are
    # rounded (material where the sharp corner was), the outline is as it was
    solid = pad.Shape.Solids[0]
    for (x, y), material in (((-18, 0), False), ((18, 0), False), ((0, 0), False), ((6, 4), False),
                             ((7.9, 5.9), True), ((25, 0), True), ((29.9, 0), True), ((29.9, 19.9), False)):
        assert solid.isInside(pad.Shape.Placement.multVec(V(x, y, LENGTH / 2)), 1e-9, True) is material, (x, y)
