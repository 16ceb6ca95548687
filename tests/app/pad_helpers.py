"""Profiles and checks of the rounded-pad tests (App and GUI): an Euler-filleted rectangle, a
plate with holes, a line-arc slot sketch, a PartDesign-filleted box; the solid's checks."""
import math

import FreeCAD
import Part
import Sketcher

import freecad_euler
from freecad_euler.app.continuity import edge_continuity
from freecad_euler.app.solid_measures import measured_volume

V = FreeCAD.Vector


def polygon_feature(doc, points, name="Polygon"):
    """A Part::Feature holding the closed polygon through ``points`` (x, y)."""
    feature = doc.addObject("Part::Feature", name)
    feature.Shape = Part.makePolygon([V(x, y, 0) for x, y in list(points) + list(points[:1])])
    return feature


def rounded_rectangle(doc, method="Bezier", width=40.0, height=30.0, setback=6.0):
    """The bar's profile: a width x height rectangle with Euler-filleted corners (an EulerFillet)."""
    square = polygon_feature(doc, [(0, 0), (width, 0), (width, height), (0, height)], "Rectangle")
    return freecad_euler.make_fillet(square, size=setback, method=method, comb=False)


def plate_with_holes(doc, method="Bezier"):
    """A rounded 60 x 40 outline (Euler fillets, setback 8) with two circular holes, as one face."""
    outline = rounded_rectangle(doc, method, 60.0, 40.0, 8.0)
    doc.recompute()
    holes = [Part.Wire(Part.makeCircle(radius, V(x, 20.0, 0))) for x, radius in ((15.0, 5.0), (42.0, 7.0))]
    plate = doc.addObject("Part::Feature", "Plate")
    plate.Shape = Part.Face([Part.Wire(outline.Shape.Edges)] + holes)
    return plate


def slot_sketch(doc, length=30.0, radius=8.0, name="Slot"):
    """A line-arc slot in a sketch: two lines and two half circles, tangent (G1) at the seams."""
    sketch = doc.addObject("Sketcher::SketchObject", name)
    sketch.addGeometry([Part.LineSegment(V(0, -radius, 0), V(length, -radius, 0)),
                        Part.ArcOfCircle(Part.Circle(V(length, 0, 0), V(0, 0, 1), radius), -math.pi / 2, math.pi / 2),
                        Part.LineSegment(V(length, radius, 0), V(0, radius, 0)),
                        Part.ArcOfCircle(Part.Circle(V(0, 0, 0), V(0, 0, 1), radius), math.pi / 2, 3 * math.pi / 2)],
                       False)
    sketch.addConstraint([Sketcher.Constraint("Tangent", 0, 2, 1, 1), Sketcher.Constraint("Tangent", 1, 2, 2, 1),
                          Sketcher.Constraint("Tangent", 2, 2, 3, 1), Sketcher.Constraint("Tangent", 3, 2, 0, 1)])
    doc.recompute()
    return sketch


def partdesign_filleted_box(doc, radius=2.0, size=10.0):
    """A PartDesign Body: an additive box with PartDesign::Fillet on its four top edges."""
    body = doc.addObject("PartDesign::Body", "Body")
    box = doc.addObject("PartDesign::AdditiveBox", "Box")
    body.addObject(box)
    box.Length = box.Width = box.Height = size
    doc.recompute()
    top = [f"Edge{k + 1}" for k, e in enumerate(box.Shape.Edges)
           if e.BoundBox.ZMin > size - 1e-9 and e.BoundBox.ZMax > size - 1e-9]
    fillet = doc.addObject("PartDesign::Fillet", "Fillet")
    body.addObject(fillet)
    fillet.Base = (box, top)
    fillet.Radius = radius
    doc.recompute()
    return body, fillet


def check_solid(shape):
    """One valid solid: ``isValid`` and ``check(True)`` clean (raises with OCCT's findings)."""
    assert len(shape.Solids) == 1 and shape.isValid()
    shape.check(True)


def relative_volume_error(shape, exact):
    return abs(measured_volume(shape) - exact) / exact


def classes(shape):
    """{class: count} and the records of edge_continuity."""
    records = edge_continuity(shape)
    counts = {}
    for record in records:
        counts[record.continuity] = counts.get(record.continuity, 0) + 1
    return counts, records


def document_state(doc):
    """What a refused call must leave unchanged: the objects, and each Body's group and tip."""
    return ([o.Name for o in doc.Objects],
            {o.Name: ([g.Name for g in o.Group], o.Tip.Name if o.Tip else None)
             for o in doc.Objects if o.isDerivedFrom("PartDesign::Body")})
