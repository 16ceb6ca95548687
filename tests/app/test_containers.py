"""New features go into the App::Part or PartDesign Body given as ``container``."""
import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.app.containers import binders_of
from helpers import V, polyline_sketch, regular_polygon


def combs_of(obj):
    return [o for o in obj.InList if getattr(getattr(o, "Proxy", None), "Type", "") == "CurvatureComb"]


def body_with_sketch(doc, offset=V(0, 0, 0), sketch_inside=True):
    body = doc.addObject("PartDesign::Body", "Body")
    body.Placement = FreeCAD.Placement(offset, FreeCAD.Rotation(V(0, 0, 1), 30))
    sketch = polyline_sketch(doc, regular_polygon(6), name="Hexagon")
    if sketch_inside:
        body.addObject(sketch)
    doc.recompute()
    return body, sketch


def pad(doc, body, profile, length=5.0):
    feature = body.newObject("PartDesign::Pad", "Pad")
    feature.Profile = profile
    feature.Length = length
    doc.recompute()
    return feature


@pytest.mark.parametrize("sketch_inside", [True, False])
def test_a_fillet_made_in_a_body_is_bound_into_it_and_pads(doc, sketch_inside):
    offset = V(100, 20, 0)
    body, sketch = body_with_sketch(doc, offset, sketch_inside)
    fillet = freecad_euler.make_fillet(sketch, size_mode="EdgeFraction", size=0.25, container=body)
    assert fillet not in body.Group and fillet.getParentGeoFeatureGroup() is None
    comb, = combs_of(fillet)
    assert comb not in body.Group and not binders_of(comb)
    binder, = binders_of(fillet)
    assert binder in body.Group and binder.isValid()
    assert binder.Relative is (not sketch_inside)
    feature = pad(doc, body, binder)
    assert feature.isValid() and feature.Shape.isValid() and len(feature.Shape.Solids) == 1
    face = Part.Face(fillet.Shape)
    assert feature.Shape.Volume == pytest.approx(face.Area * 5.0, rel=1e-9)
    # the pad stands where the sketch is: the fillet is in the frame of the sketch's container
    sketch_frame = body.Placement if sketch_inside else FreeCAD.Placement()
    centre = sketch_frame.multVec(fillet.Shape.BoundBox.Center)
    bottom = body.Placement.multVec(feature.Shape.BoundBox.Center - V(0, 0, 2.5))
    assert (bottom - centre).Length < 1e-9
    assert (centre - offset).Length < 1e-9 if sketch_inside else centre.Length < 1e-9


def test_a_fillet_made_in_a_part_goes_into_it(doc):
    part = doc.addObject("App::Part", "Part")
    sketch = polyline_sketch(doc, regular_polygon(5), name="Pentagon")
    part.addObject(sketch)
    doc.recompute()
    fillet = freecad_euler.make_fillet(sketch, size=1.0, container=part)
    comb, = combs_of(fillet)
    assert fillet in part.Group and comb in part.Group
    assert not binders_of(fillet)
    assert fillet.isValid()


def test_a_blend_made_in_a_body_is_bound(doc):
    body = doc.addObject("PartDesign::Body", "Body")
    a = doc.addObject("Part::Feature", "A")
    a.Shape = Part.makeLine(V(-10, 0, 0), V(0, 0, 0))
    b = doc.addObject("Part::Feature", "B")
    b.Shape = Part.makeLine(V(10, 5, 0), V(10, 15, 0))
    blend = freecad_euler.make_blend(a, (b, "Edge1"), container=body)
    binder, = binders_of(blend)
    assert binder in body.Group and binder.Relative
    assert binder.Shape.Edges[0].Length == pytest.approx(blend.Shape.Edges[0].Length, rel=1e-12)
