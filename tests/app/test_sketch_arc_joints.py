"""fillet_sketch on dimensioned sketches that mix lines, arcs, ellipse arcs and B-splines: after
fillet_sketch and after edits of line lengths, corner positions and arc radii, every fillet is
the fresh make_fillet's of its edited corner and every joint is G2 -- measured on the sketch's
own geometry, on arcs (convex and concave), ellipse arcs and B-splines alike; the sketch solves
with no redundant, conflicting or malformed constraints."""
import math
from collections import Counter

import pytest

import FreeCAD
import Part
import Sketcher
from hypothesis import HealthCheck, given, settings, strategies as st

import freecad_euler
from helpers import V, console, edge_ends  # noqa: F401
from sketch_checks import assert_edits_solved, dimension, edit_dimension, edit_moves, fillet_extrema, fresh_fillet_gap
from test_mixed_chain import METHODS, arc, ellipse_and_bspline, fillet_joints, lens, profile_sketch, solved_wire

SETBACK = 1.0
#: The measured G2 bar at every fillet joint: tangent gap (rad) and |delta kappa| * fillet size.
TANGENT_GAP, CURVATURE_GAP = 1e-9, 1e-7


def dimensioned(doc, geometry, constraints, name="Sketch"):
    sketch = profile_sketch(doc, geometry, name)
    sketch.addConstraint(constraints)
    doc.recompute()
    assert sketch.solve() == 0
    return sketch


def side_arc(center_x, height, radius, right):
    """The arc of ``radius`` (> height / 2) between (x, 0) and (x, height), bulging out to the
    right (``right``) or to the left, its centre on y = height / 2."""
    inset = math.sqrt(radius * radius - height * height / 4)
    half = math.atan2(height / 2, inset)
    if right:
        return arc((center_x - inset, height / 2), radius, -half, half)
    return arc((center_x + inset, height / 2), radius, math.pi - half, math.pi + half)


def cornered_d(doc, width=10.0, height=10.0, radius=6.0):
    """A width x height D whose right side is an arc bulging out, meeting the top and bottom
    lines at an angle: two line-line corners, two line-arc corners.  Dimensioned: lines
    horizontal / vertical, the corner at the origin, width (bottom; top Equal), height, radius."""
    geometry = [Part.LineSegment(V(width, height, 0), V(0, height, 0)), Part.LineSegment(V(0, height, 0), V(0, 0, 0)),
                Part.LineSegment(V(0, 0, 0), V(width, 0, 0)), side_arc(width, height, radius, True)]
    return dimensioned(doc, geometry, [
        Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Horizontal", 2), Sketcher.Constraint("Vertical", 1),
        Sketcher.Constraint("DistanceX", -1, 1, 1, 2, 0.0), Sketcher.Constraint("DistanceY", -1, 1, 1, 2, 0.0),
        Sketcher.Constraint("DistanceX", 2, 1, 2, 2, width), Sketcher.Constraint("Equal", 0, 2),
        Sketcher.Constraint("DistanceY", 1, 2, 1, 1, height), Sketcher.Constraint("Radius", 3, radius)])


def cornered_slot(doc):
    """A 20 x 10 slot whose end arcs (radius 6) meet the sides at an angle and whose bottom side
    has a V notch: four line-arc corners, three line-line corners.  Dimensioned: the bottom
    corner at the origin, the line lengths, the height, the notch, the arcs' radius."""
    geometry = [Part.LineSegment(V(20, 10, 0), V(0, 10, 0)), side_arc(0.0, 10.0, 6.0, False),
                Part.LineSegment(V(0, 0, 0), V(8, 0, 0)), Part.LineSegment(V(8, 0, 0), V(10, 3, 0)),
                Part.LineSegment(V(10, 3, 0), V(12, 0, 0)), Part.LineSegment(V(12, 0, 0), V(20, 0, 0)),
                side_arc(20.0, 10.0, 6.0, True)]
    return dimensioned(doc, geometry, [
        Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Horizontal", 2),
        Sketcher.Constraint("Horizontal", 5),
        Sketcher.Constraint("DistanceX", -1, 1, 2, 1, 0.0), Sketcher.Constraint("DistanceY", -1, 1, 2, 1, 0.0),
        Sketcher.Constraint("DistanceX", 2, 1, 0, 2, 0.0), Sketcher.Constraint("DistanceX", 0, 2, 0, 1, 20.0),
        Sketcher.Constraint("DistanceX", 2, 1, 2, 2, 8.0), Sketcher.Constraint("DistanceX", 5, 1, 5, 2, 8.0),
        Sketcher.Constraint("DistanceY", 2, 1, 0, 2, 10.0), Sketcher.Constraint("DistanceX", 3, 1, 3, 2, 2.0),
        Sketcher.Constraint("DistanceY", 3, 1, 3, 2, 3.0), Sketcher.Constraint("DistanceX", 4, 1, 4, 2, 2.0),
        Sketcher.Constraint("Radius", 1, 6.0), Sketcher.Constraint("Equal", 1, 6)])


def arched_window(doc):
    """A 10 x 5 rectangle under an arc of centre (5, 0) (two line-arc corners at 45 deg), its
    lines horizontal / vertical, the corner at the origin, width, height and radius dimensioned."""
    radius = math.hypot(5, 5)
    geometry = [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)), Part.LineSegment(V(10, 0, 0), V(10, 5, 0)),
                arc((5, 0), radius, math.pi / 4, 3 * math.pi / 4), Part.LineSegment(V(0, 5, 0), V(0, 0, 0))]
    return dimensioned(doc, geometry, [
        Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Vertical", 1), Sketcher.Constraint("Vertical", 3),
        Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0), Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
        Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 10.0), Sketcher.Constraint("DistanceY", 1, 1, 1, 2, 5.0),
        Sketcher.Constraint("Radius", 2, radius)])


def sagging_top(doc, radius=8.0):
    """A 10 x 6 rectangle whose top side is an arc sagging into it (its centre above): two
    line-arc corners at a concave arc, its lines and radius dimensioned."""
    rise = math.sqrt(radius * radius - 25)
    half = math.atan2(rise, 5)
    geometry = [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)), Part.LineSegment(V(10, 0, 0), V(10, 6, 0)),
                arc((5, 6 + rise), radius, math.pi + half, 2 * math.pi - half),
                Part.LineSegment(V(0, 6, 0), V(0, 0, 0))]
    return dimensioned(doc, geometry, [
        Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Vertical", 1), Sketcher.Constraint("Vertical", 3),
        Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0), Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
        Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 10.0), Sketcher.Constraint("DistanceY", 1, 1, 1, 2, 6.0),
        Sketcher.Constraint("Radius", 2, radius)])


def dimensioned_lens(doc):
    """Two Equal arcs of radius 10 through (-6, 0) and (6, 0) (two arc-arc corners), the corners
    on the x axis at dimensioned places."""
    return dimensioned(doc, lens(), [
        Sketcher.Constraint("Equal", 0, 1), Sketcher.Constraint("Radius", 0, 10.0),
        Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 6.0), Sketcher.Constraint("PointOnObject", 0, 1, -1),
        Sketcher.Constraint("DistanceX", 1, 1, -1, 1, 6.0)])


#: shape -> (builder, joints on arcs, edits: (constraint type, value before, value after), in turn).
#: Each edit moves a corner by 0.2 ... 0.5 of the setback.
SHAPES = {
    "d_shape": (cornered_d, 2, [("DistanceX", 10.0, 10.3), ("DistanceY", 10.0, 9.6), ("DistanceX", 10.3, 9.8),
                                ("Radius", 6.0, 6.4), ("Radius", 6.4, 5.7)]),
    "slot": (cornered_slot, 4, [("DistanceX", 20.0, 20.4), ("DistanceY", 10.0, 10.3), ("DistanceX", 8.0, 8.3),
                                ("DistanceY", 3.0, 2.6), ("Radius", 6.0, 6.5)]),
    "arched_window": (arched_window, 2, [("DistanceX", 10.0, 10.4), ("DistanceY", 5.0, 4.7),
                                         ("Radius", math.hypot(5, 5), 7.4)]),
    "sagging_top": (sagging_top, 2, [("Radius", 8.0, 8.5), ("DistanceX", 10.0, 10.4), ("Radius", 8.5, 7.0),
                                     ("DistanceY", 6.0, 5.6)]),
    "lens": (dimensioned_lens, 4, [("DistanceX", 6.0, 6.3), ("DistanceX", 6.0, 5.6), ("Radius", 10.0, 10.5)]),
}


def radii(sketch):
    return sorted(g.Radius for i, g in enumerate(sketch.Geometry)
                  if isinstance(g, Part.ArcOfCircle) and not sketch.getConstruction(i))


def assert_g2_at_every_joint(doc, sketch, console, arc_joints, method, setback=SETBACK):
    """Solved clean; every fillet joint G2, measured on the sketch's edges; ``arc_joints`` of
    them on arcs; every fillet the fresh make_fillet's of its corner, one curvature extremum."""
    joints = fillet_joints(solved_wire(doc, sketch, console))
    assert sum(not on_line for _, _, on_line in joints) == arc_joints
    assert max(gap for gap, _, _ in joints) <= TANGENT_GAP
    assert max(jump for _, jump, _ in joints) <= CURVATURE_GAP
    gap, compared = fresh_fillet_gap(sketch, method=method, size=setback)
    assert compared == len(joints) // 2 and gap <= 1e-9
    assert set(fillet_extrema(sketch)) == {1}


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_arc_joints_stay_g2_through_dimension_edits(doc, console, shape, method):
    build, arc_joints, edits = SHAPES[shape]
    sketch = build(doc)
    freecad_euler.fillet_sketch(sketch, method=method, size=SETBACK)
    assert_g2_at_every_joint(doc, sketch, console, arc_joints, method)
    for kind, before, after in edits:
        sketch.setDatum(dimension(sketch, kind, before), FreeCAD.Units.Quantity(f"{after} mm"))
        assert_g2_at_every_joint(doc, sketch, console, arc_joints, method)
        if kind == "Radius":
            assert all(r == pytest.approx(after, abs=1e-9) for r in radii(sketch)[-2:])


def dimensioned_curves(doc):
    """test_mixed_chain's line / ellipse arc / B-spline / line chain with its lines horizontal
    and vertical, the corner at the origin and both line lengths dimensioned."""
    return dimensioned(doc, ellipse_and_bspline(), [
        Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Vertical", 3),
        Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0), Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
        Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 16.0), Sketcher.Constraint("DistanceY", 3, 2, 3, 1, 8.0)])


def curved_joints(wire):
    """(tangent gap, |delta kappa| * fillet size, neighbour kind) at each joint of a fillet
    (a B-spline of more than 4 poles) with its neighbour."""
    edges = wire.OrderedEdges
    fillet = [isinstance(e.Curve, Part.BSplineCurve) and e.Curve.NbPoles > 4 for e in edges]
    size = max(e.Length for e, is_fillet in zip(edges, fillet) if is_fillet)
    joints = []
    for k, (left, right) in enumerate(zip(edges, edges[1:] + edges[:1])):
        pair = (fillet[k], fillet[(k + 1) % len(edges)])
        if pair.count(True) == 1:
            (_, _, _), (_, t1, k1) = edge_ends(left)
            (_, t2, k2), _ = edge_ends(right)
            joints.append(((t1 - t2).Length, abs(k1 - k2) * size, type((right if pair[0] else left).Curve).__name__))
    return joints


@pytest.mark.parametrize("method", METHODS)
def test_joints_on_an_ellipse_and_a_bspline_stay_g2(doc, console, method):
    """Line-line, line-ellipse, ellipse-B-spline and B-spline-line corners: G2 everywhere as
    written and through edits of both line lengths (the fillets are laid again from the edited
    ellipse and B-spline), each the fresh make_fillet's."""
    sketch = dimensioned_curves(doc)
    freecad_euler.fillet_sketch(sketch, method=method, size=0.8)
    joints = curved_joints(solved_wire(doc, sketch, console))
    assert sorted(kind for _, _, kind in joints) == ["BSplineCurve"] * 2 + ["Ellipse"] * 2 + ["Line"] * 4
    assert max(g for g, _, _ in joints) <= TANGENT_GAP and max(k for _, k, _ in joints) <= CURVATURE_GAP
    for kind, before, after in (("DistanceX", 16.0, 16.3), ("DistanceY", 8.0, 8.3), ("DistanceX", 16.3, 15.7)):
        sketch.setDatum(dimension(sketch, kind, before), FreeCAD.Units.Quantity(f"{after} mm"))
        joints = curved_joints(solved_wire(doc, sketch, console))
        assert len(joints) == 8
        assert max(g for g, _, _ in joints) <= TANGENT_GAP and max(k for _, k, _ in joints) <= CURVATURE_GAP
        gap, compared = fresh_fillet_gap(sketch, method=method, size=0.8)
        assert compared == 4 and gap <= 1e-9


EDIT_SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
#: Smallest piece of line an edit leaves, relative to the setback; smallest radius over half the height.
ROOM = 0.05
#: Largest move of a corner (or change of the radius) per edit, relative to the setback.
MOVE = 0.5


def test_dimension_edits_of_d_shapes_keep_the_arc_joints_g2(console):
    """Random D shapes (width, height, the arc's radius), both methods, setbacks up to a quarter
    of the smaller side, then up to three edits of the width, height or radius, each by up to
    MOVE times the setback: every edit the Sketcher takes solves clean with every joint G2
    (measured) and every fillet the fresh make_fillet's, the arc at its new radius; an edit the
    Sketcher refuses leaves the sketch as it was."""
    counts = Counter()

    @EDIT_SETTINGS
    @given(st.floats(6.0, 30.0), st.floats(0.4, 1.5), st.floats(0.6, 2.0), st.floats(0.05, 0.25),
           st.sampled_from(METHODS),
           st.lists(st.tuples(st.sampled_from(["width", "height", "radius"]), edit_moves()),
                    min_size=1, max_size=3))
    def run(width, aspect, bulge, fraction, method, edits):
        height = width * aspect
        size = {"DistanceX": width, "DistanceY": height, "Radius": bulge * height}
        setback = fraction * min(width, height)
        doc = FreeCAD.newDocument("SketchArcJoints")
        try:
            sketch = cornered_d(doc, width, height, size["Radius"])
            freecad_euler.fillet_sketch(sketch, method=method, size=setback)
            assert_g2_at_every_joint(doc, sketch, console, 2, method, setback)
            for what, move in edits:
                kind = {"width": "DistanceX", "height": "DistanceY", "radius": "Radius"}[what]
                value = size[kind] + move * MOVE * setback
                new = dict(size, **{kind: value})
                if (min(new["DistanceX"], new["DistanceY"]) < 2 * setback * (1 + ROOM)
                        or new["Radius"] < new["DistanceY"] / 2 * (1 + ROOM)):
                    counts["no room, not drawn"] += 1
                    continue
                if not edit_dimension(sketch, kind, size[kind], value, counts):
                    continue
                size = new
                assert_g2_at_every_joint(doc, sketch, console, 2, method, setback)
                assert radii(sketch)[-1] == pytest.approx(size["Radius"], abs=1e-9)
                counts["solved"] += 1
        finally:
            FreeCAD.closeDocument(doc.Name)

    run()
    assert_edits_solved(counts)
