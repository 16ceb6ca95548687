"""fillet_sketch on sketches held by real constraints as they come (issue 21 item 3, issue 22's fuzz
findings): the joint of a rounded corner need not be a plain Coincident.  The user's constraints
are never changed (they stay on the sharp profile's construction edges), so the sketch solves as
it did before: no refusal, no redundant or conflicting constraint, nothing printed, and edits
keep the fillets exact."""
import math

import pytest

import Part
import Sketcher

import freecad_euler
from freecad_euler.app.errors import SketchRejectedError
from freecad_euler.app.sketch_fillet import sketch_state
from helpers import V, console, hexagon_sketch  # noqa: F401
from sketch_checks import (assert_solver_clean, constrained_rectangle, dimension, fillet_extrema, fresh_fillet_gap, joint_bar,
                           set_dimension)

METHODS = ("Bezier", "BSpline")


def arc(center, radius, a, b):
    return Part.ArcOfCircle(Part.Circle(V(*center, 0), V(0, 0, 1), radius), a, b)


def sketch_of(doc, geometry, constraints, name="Constrained"):
    sketch = doc.addObject("Sketcher::SketchObject", name)
    sketch.addGeometry(geometry, False)
    sketch.addConstraint(constraints)
    doc.recompute()
    assert sketch.solve() == 0
    return sketch


def quarter_d(doc, joint):
    """A line (0, 0)-(10, 0), a quarter arc of radius 5 about (5, 0) up to (5, 5) (its end tangent
    to the top line), the top line to (0, 5) and the left side: the line-arc corner at (10, 0)
    (90 deg) is held by ``joint``; dimensioned so that its radius and width can be edited."""
    geometry = [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)), arc((5, 0), 5.0, 0.0, math.pi / 2),
                Part.LineSegment(V(5, 5, 0), V(0, 5, 0)), Part.LineSegment(V(0, 5, 0), V(0, 0, 0))]
    return sketch_of(doc, geometry, joint + [
        Sketcher.Constraint("Tangent", 1, 2, 2, 1), Sketcher.Constraint("Coincident", 2, 2, 3, 1),
        Sketcher.Constraint("Coincident", 3, 2, 0, 1), Sketcher.Constraint("Horizontal", 0),
        Sketcher.Constraint("Vertical", 3), Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0),
        Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0), Sketcher.Constraint("Radius", 1, 5.0),
        Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 10.0)])


def perpendicular_joint(doc):
    """Issue 21: the line-arc corner held by an end point Perpendicular (no Coincident)."""
    return quarter_d(doc, [Sketcher.Constraint("Perpendicular", 0, 2, 1, 1)])


def point_on_object_joint(doc):
    """Issue 21: the line-arc joint held by PointOnObject both ways (the old code left it
    redundant)."""
    return quarter_d(doc, [Sketcher.Constraint("PointOnObject", 0, 2, 1), Sketcher.Constraint("PointOnObject", 1, 1, 0)])


def rectangle(doc, corner_constraints, extra_geometry=(), extra=()):
    """20 x 12 from the origin, its corner (20, 0) held by ``corner_constraints``, the others
    coincident; width and height dimensioned."""
    points = [V(0, 0, 0), V(20, 0, 0), V(20, 12, 0), V(0, 12, 0)]
    geometry = [Part.LineSegment(points[i], points[(i + 1) % 4]) for i in range(4)] + list(extra_geometry)
    return sketch_of(doc, geometry, corner_constraints + [
        Sketcher.Constraint("Coincident", 1, 2, 2, 1), Sketcher.Constraint("Coincident", 2, 2, 3, 1),
        Sketcher.Constraint("Coincident", 3, 2, 0, 1), Sketcher.Constraint("Horizontal", 0),
        Sketcher.Constraint("Horizontal", 2), Sketcher.Constraint("Vertical", 3),
        Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0), Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
        Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 20.0), Sketcher.Constraint("DistanceY", 3, 2, 3, 1, 12.0)]
        + list(extra))


def two_points_on_object(doc):
    """Issue 21: a corner held by two PointOnObject constraints (each end on the other line)."""
    return rectangle(doc, [Sketcher.Constraint("PointOnObject", 0, 2, 1), Sketcher.Constraint("PointOnObject", 1, 1, 0)])


def through_a_circle_centre(doc):
    """Issue 21: both ends of the corner coincident with a construction circle's centre."""
    sketch = rectangle(doc, [], extra_geometry=[Part.Circle(V(20, 0, 0), V(0, 0, 1), 3.0)],
                       extra=[Sketcher.Constraint("Coincident", 0, 2, 4, 3), Sketcher.Constraint("Coincident", 1, 1, 4, 3),
                              Sketcher.Constraint("Radius", 4, 3.0)])
    sketch.toggleConstruction(4)
    doc.recompute()
    return sketch


def flatted_circle(doc):
    """Issue 21: two arcs of one circle, concentric (their centres coincident) and Equal,
    joined by two flats: four line-arc corners."""
    a, b = math.radians(30), math.radians(150)
    geometry = [arc((0, 0), 10.0, a, b), Part.LineSegment(V(10 * math.cos(b), 10 * math.sin(b), 0),
                                                          V(10 * math.cos(b), -10 * math.sin(b), 0)),
                arc((0, 0), 10.0, math.pi + a, math.pi + b),
                Part.LineSegment(V(10 * math.cos(a), -10 * math.sin(a), 0), V(10 * math.cos(a), 10 * math.sin(a), 0))]
    return sketch_of(doc, geometry, [
        Sketcher.Constraint("Coincident", 0, 2, 1, 1), Sketcher.Constraint("Coincident", 1, 2, 2, 1),
        Sketcher.Constraint("Coincident", 2, 2, 3, 1), Sketcher.Constraint("Coincident", 3, 2, 0, 1),
        Sketcher.Constraint("Coincident", 0, 3, 2, 3), Sketcher.Constraint("Equal", 0, 2),
        Sketcher.Constraint("Coincident", 0, 3, -1, 1), Sketcher.Constraint("Vertical", 1),
        Sketcher.Constraint("Vertical", 3), Sketcher.Constraint("Radius", 0, 10.0),
        Sketcher.Constraint("DistanceX", 1, 1, 3, 1, 2 * 10 * math.cos(a))])


def bspline_side(doc):
    """Issue 22: a square whose right side is a cubic B-spline (geometry 1), its start point
    dimensioned by DistanceX(-1, 1, 1, 1, 10)."""
    spline = Part.BSplineCurve()
    spline.buildFromPolesMultsKnots([V(10, 0, 0), V(11, 3, 0), V(11, 7, 0), V(10, 10, 0)], [4, 4], [0.0, 1.0],
                                    False, 3)
    geometry = [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)), spline, Part.LineSegment(V(10, 10, 0), V(0, 10, 0)),
                Part.LineSegment(V(0, 10, 0), V(0, 0, 0))]
    return sketch_of(doc, geometry, [Sketcher.Constraint("Coincident", i, 2, (i + 1) % 4, 1) for i in range(4)]
                     + [Sketcher.Constraint("DistanceX", -1, 1, 1, 1, 10.0)])


#: builder -> (corners rounded, an edit: (constraint type, value before, after)).
SKETCHES = {
    "perpendicular_joint": (perpendicular_joint, 3, ("Radius", 5.0, 5.4)),
    "point_on_object_joint": (point_on_object_joint, 3, ("DistanceX", 10.0, 10.5)),
    "two_points_on_object": (two_points_on_object, 4, ("DistanceX", 20.0, 20.6)),
    "through_a_circle_centre": (through_a_circle_centre, 4, ("DistanceY", 12.0, 12.5)),
    "flatted_circle": (flatted_circle, 4, ("Radius", 10.0, 10.4)),
    "bspline_side": (bspline_side, 4, ("DistanceX", 10.0, 10.4)),
}


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", sorted(SKETCHES))
def test_constrained_corners_round_solve_clean_and_follow_edits(doc, console, name, method):
    build, rounded, (kind, before, after) = SKETCHES[name]
    sketch = build(doc)
    constraints = [c.Content for c in sketch.Constraints]
    console()
    done = freecad_euler.fillet_sketch(sketch, method=method, size=1.0)
    assert console().strip() == ""                    # no warning, no solver complaint printed
    assert len(done.fillet_geometry) == rounded
    assert [c.Content for c in sketch.Constraints][:len(constraints)] == constraints
    assert_solver_clean(sketch, console)
    assert fresh_fillet_gap(sketch, method=method, size=1.0) == (pytest.approx(0.0, abs=1e-9), rounded)
    set_dimension(sketch, dimension(sketch, kind, before), after)
    assert_solver_clean(sketch, console)
    doc.recompute()
    assert "Invalid" not in sketch.State
    gap, compared = fresh_fillet_gap(sketch, method=method, size=1.0)
    assert compared == rounded and gap <= 1e-9
    assert fillet_extrema(sketch) == [1] * rounded
    tangent, jump = joint_bar(sketch)
    assert tangent <= 1e-9 and jump <= 1e-7


def test_the_sketchers_own_fillet_rounds_these_corners_too(doc):
    """The comparison of issue 21: where the Sketcher's arc fillet rounds the corner of the
    two PointOnObject constraints (radius 1), fillet_sketch does too."""
    sketch = two_points_on_object(doc)
    arcs = doc.copyObject(sketch)
    arcs.fillet(0, 1, V(19, 0, 0), V(20, 1, 0), 1.0, True)
    doc.recompute()
    assert arcs.solve() == 0 and len(arcs.Shape.Edges) == 5
    assert len(freecad_euler.fillet_sketch(sketch, size=1.0, corners=[1]).fillet_geometry) == 1


def test_a_construction_point_stays_construction(doc):
    """Issue 22: a construction point is left as it is (no stray vertex in the shape)."""
    sketch = rectangle(doc, [Sketcher.Constraint("Coincident", 0, 2, 1, 1)])
    sketch.addGeometry(Part.Point(V(5, 5, 0)), True)
    doc.recompute()
    assert sketch.getConstruction(4)
    vertices = len(sketch.Shape.Vertexes)
    freecad_euler.fillet_sketch(sketch, size=2.0)
    assert sketch.getConstruction(4)
    doc.recompute()
    assert len(sketch.Shape.Vertexes) == vertices + 4          # four corners, two joints each; no point
    assert not any((v.Point - V(5, 5, 0)).Length < 1e-9 for v in sketch.Shape.Vertexes)


def test_a_refused_call_leaves_construction_points_as_they_were(doc, hexagon_sketch):
    hexagon_sketch.addGeometry(Part.Point(V(1, 1, 0)), True)
    before = sketch_state(hexagon_sketch)
    with pytest.raises(ValueError):
        freecad_euler.fillet_sketch(hexagon_sketch, size=9.0)
    assert sketch_state(hexagon_sketch) == before and hexagon_sketch.getConstruction(6)


def test_a_sketch_that_does_not_solve_on_its_own_is_refused_saying_so(doc):
    """A sketch saved unsolved (here a redundant constraint: solve() returns -2) is refused
    saying that it does not solve without the fillets either, and is left as it was (the
    corpus's kicadstepup demo__complex-Polyline-footprint sketches; the refusal said "the sketch
    solver rejected the fillets")."""
    sketch = constrained_rectangle(doc)
    sketch.addConstraint(Sketcher.Constraint("Horizontal", 0))
    assert sketch.solve() == -2
    before = sketch_state(sketch)
    with pytest.raises(SketchRejectedError, match=r"does not solve without the fillets either \(solve\(\) returns "
                                                 r"-2: redundant constraints\); fix its constraints"):
        freecad_euler.fillet_sketch(sketch, size=1.0)
    assert sketch_state(sketch) == before
