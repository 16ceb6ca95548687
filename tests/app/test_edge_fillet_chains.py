"""Tangent chains: the top outline of padded profiles (a cylinder's circle, a slot of lines and
arcs, a slot padded on a plate, a PartDesign Pad) rounded as the rounded pad rounds its top: valid,
the exact volume, G2 everywhere but at the outline's own G1 seams; open chains and curved edges
outside chains refused."""
import math

import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.core.errors import InputError
from freecad_euler.core.surfaces.section import round_section
from edge_helpers import continuity_classes, feature
from pad_helpers import check_solid, document_state, relative_volume_error, slot_sketch

V = FreeCAD.Vector


def top_edges(shape, z):
    return [f"Edge{k + 1}" for k, e in enumerate(shape.Edges) if e.BoundBox.ZMin > z - 1e-9]


def test_cylinder_top_circle(doc):
    base = feature(doc, Part.makeCylinder(10, 8))
    rounded = freecad_euler.make_edge_fillet(base, top_edges(base.Shape, 8), size=2.0)
    check_solid(rounded.Shape)
    section = round_section("bezier", 2.0, 2.0)
    exact = math.pi * 100 * 8 - (section.area * 2 * math.pi * 10 - section.moment * 2 * math.pi)
    assert rounded.ExactVolume == pytest.approx(exact, rel=1e-9)
    assert relative_volume_error(rounded.Shape, exact) < 1e-9
    assert continuity_classes(rounded.Shape) == {"G0": 3, "G2": 12}


def slot_on_a_plate():
    wire = Part.Wire([Part.LineSegment(V(0, -5, 0), V(20, -5, 0)).toShape(),
                      Part.ArcOfCircle(Part.Circle(V(20, 0, 0), V(0, 0, 1), 5), -math.pi / 2, math.pi / 2).toShape(),
                      Part.LineSegment(V(20, 5, 0), V(0, 5, 0)).toShape(),
                      Part.ArcOfCircle(Part.Circle(V(0, 0, 0), V(0, 0, 1), 5), math.pi / 2, 3 * math.pi / 2).toShape()])
    boss = Part.Face(wire).extrude(V(0, 0, 6))
    return Part.makeBox(40, 30, 4, V(-10, -15, -4)).fuse(boss).removeSplitter().Solids[0]


def test_slot_padded_on_a_plate_one_edge_picks_the_chain(doc):
    base = feature(doc, slot_on_a_plate())
    picked = top_edges(base.Shape, 6)[:1]
    rounded = freecad_euler.make_edge_fillet(base, picked, size=1.5, method="BSpline")
    shape = rounded.Shape
    check_solid(shape)
    section = round_section("bspline", 1.5, 1.5)
    perimeter = 2 * 20 + 2 * math.pi * 5
    exact = 40 * 30 * 4 + (20 * 10 + math.pi * 25) * 6 - (section.area * perimeter - section.moment * 2 * math.pi)
    assert relative_volume_error(shape, exact) < 1e-9
    counts = continuity_classes(shape)
    # the slot's four line-arc joints stay G1 (a wall seam and two round seams each), all else is
    # G2 along the round or a sharp G0 edge of the plate and the boss's foot
    assert counts["G1"] == 8 and counts["G2"] == 16 and set(counts) == {"G0", "G1", "G2"}


def test_partdesign_pad_of_a_sketch(doc):
    body = doc.addObject("PartDesign::Body", "Body")
    sketch = slot_sketch(doc)
    body.addObject(sketch)
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = sketch
    pad.Length = 8.0
    doc.recompute()
    rounded = freecad_euler.make_edge_fillet(pad, top_edges(pad.Shape, 8)[:2], size=2.0)
    assert body.Tip == rounded
    check_solid(rounded.Shape)
    assert relative_volume_error(rounded.Shape, rounded.ExactVolume) < 1e-9
    assert continuity_classes(rounded.Shape)["G1"] == 8


def test_open_chains_and_lone_curves_are_refused(doc):
    # a rectangle with one corner rounded: the arc's chain runs into sharp corners
    wire = Part.Wire([Part.LineSegment(V(0, 0, 0), V(20, 0, 0)).toShape(),
                      Part.LineSegment(V(20, 0, 0), V(20, 5, 0)).toShape(),
                      Part.ArcOfCircle(Part.Circle(V(15, 5, 0), V(0, 0, 1), 5), 0, math.pi / 2).toShape(),
                      Part.LineSegment(V(15, 10, 0), V(0, 10, 0)).toShape(),
                      Part.LineSegment(V(0, 10, 0), V(0, 0, 0)).toShape()])
    base = feature(doc, Part.Face(wire).extrude(V(0, 0, 5)))
    arc = [f"Edge{k + 1}" for k, e in enumerate(base.Shape.Edges)
           if isinstance(e.Curve, Part.Circle) and e.BoundBox.ZMin > 4.9]
    before = document_state(doc)
    with pytest.raises(InputError) as info:
        freecad_euler.make_edge_fillet(base, arc, size=1.0)
    assert "open tangent chains are not rounded yet" in str(info.value)
    half = Part.Face(Part.Wire([Part.LineSegment(V(-5, 0, 0), V(5, 0, 0)).toShape(),
                                Part.ArcOfCircle(Part.Circle(V(0, 0, 0), V(0, 0, 1), 5), 0, math.pi).toShape()]))
    disc = feature(doc, half.extrude(V(0, 0, 3)), "Half")
    arc = [f"Edge{k + 1}" for k, e in enumerate(disc.Shape.Edges) if isinstance(e.Curve, Part.Circle)][:1]
    with pytest.raises(InputError) as info:
        freecad_euler.make_edge_fillet(disc, arc, size=1.0)
    assert "joins no tangent chain" in str(info.value)
    assert document_state(doc)[0] == before[0] + ["Half"]
