"""fillet_sketch: Euler fillets written into the sketch itself."""

import pytest

import FreeCAD
import Part
import Sketcher
from hypothesis import strategies as st

import freecad_euler
from freecad_euler.app.sketch_fillet import sketch_state
from helpers import (V, console, curvature_samples, extremum_count, fillets_of,  # noqa: F401
                     hexagon_sketch, is_line, joint_gaps, knot_gaps, move_point, pad_in_body, pentagram_sketch,
                     polyline_sketch, regular_polygon, star_polygon)

SOLVER_COMPLAINTS = ("redundant", "conflicting", "malformed", "over-constrained")


def bspline_poles(sketch):
    return [tuple(p) for g in sketch.Geometry if isinstance(g, Part.BSplineCurve)
            for p in g.getPoles()]


def fillet_curves(sketch):
    return [g for i, g in enumerate(sketch.Geometry)
            if isinstance(g, Part.BSplineCurve) and not sketch.getConstruction(i)]


def inner_knot_gaps(sketch):
    """(tangent gap, |delta kappa|) at the interior knots of the sketch's fillets (for the
    Bezier method: the join of the two halves)."""
    return [gap for curve in fillet_curves(sketch) for gap in knot_gaps(curve)]


def max_gap(first, second):
    return max(max(abs(a - b) for a, b in zip(p, q)) for p, q in zip(first, second))


def assert_solver_clean(sketch, console):
    """FreeCAD 0.20 has no Conflicting/Redundant attributes: ``solve()`` returns -2 for
    redundant and -3 for conflicting constraints, and partial redundancy is only a warning."""
    assert sketch.solve() == 0
    printed = console().lower()
    assert not [word for word in SOLVER_COMPLAINTS if word in printed], printed


def assert_sound_sketch(doc, sketch, closed=True, kinks=0):
    """Solved, recompute-stable, one wire, one edge per fillet, fillets G2 to their
    neighbours (but ``kinks`` joints: fillets that end at a vertex left unrounded) and G2
    inside (at their interior knots)."""
    assert sketch.solve() == 0
    poles = bspline_poles(sketch)
    sketch.touch()
    doc.recompute()
    assert "Invalid" not in sketch.State
    assert max_gap(bspline_poles(sketch), poles) <= 1e-9
    shape = sketch.Shape
    assert len(shape.Wires) == 1 and shape.Wires[0].isClosed() == closed
    assert len(shape.Wires[0].Edges) == len(shape.Edges)
    wire = shape.Wires[0]
    size = max(e.Length for e in wire.Edges if not is_line(e))
    gaps = joint_gaps(wire, curved_only=True)
    assert max(g[0] for g in gaps) <= 1e-9 * size
    assert sum(g[1] > 1e-9 for g in gaps) == kinks
    assert sorted(g[2] for g in gaps)[len(gaps) - 1 - kinks] * size <= 1e-7
    inner = inner_knot_gaps(sketch)
    assert max((g[0] for g in inner), default=0.0) <= 1e-9
    assert max((g[1] for g in inner), default=0.0) * size <= 1e-7
    for fillet in fillets_of(wire, 1):
        assert extremum_count(curvature_samples(fillet)) == 1


def assert_every_fillet_end_is_joined(sketch):
    joined = {}
    for c in sketch.Constraints:
        if c.Type in ("Coincident", "Tangent"):
            for geo, pos in ((c.First, c.FirstPos), (c.Second, c.SecondPos)):
                joined.setdefault((geo, pos), 0)
                joined[(geo, pos)] += 1
    for index, geo in enumerate(sketch.Geometry):
        if isinstance(geo, Part.BSplineCurve):
            assert joined.get((index, 1)) and joined.get((index, 2))


def test_hexagon_in_place(doc, hexagon_sketch, console):
    done = freecad_euler.fillet_sketch(hexagon_sketch, method="Bezier",
                                       size_mode="EdgeFraction", size=1 / 3)
    assert done.degrees == [4] * 6
    geometry = hexagon_sketch.Geometry
    normal = [g for i, g in enumerate(geometry) if not hexagon_sketch.getConstruction(i)]
    assert len(normal) == 12 and len(done.fillet_geometry) == 6     # one B-spline per corner
    assert sum(isinstance(g, Part.LineSegment) for g in normal) == 6
    assert len(done.control_geometry) == 2 * 12     # circles on poles 1 and 2 at each fillet end
    assert all(hexagon_sketch.getConstruction(i) for i in done.control_geometry)
    on_line = [c for c in hexagon_sketch.Constraints if c.Type == "PointOnObject"]
    assert sorted(c.First for c in on_line) == done.control_geometry
    assert all(c.Second < 6 for c in on_line)       # each held pole on one of the lines
    for index in done.fillet_geometry:
        curve = geometry[index]      # the two degree-4 halves joined at knot 1, raised to 5
        assert isinstance(curve, Part.BSplineCurve) and curve.Degree == 5
        assert curve.NbPoles == 11 and curve.getKnots() == [0.0, 1.0, 2.0]
        assert curve.getMultiplicities() == [6, 5, 6]
    for line in geometry[:6]:
        assert line.length() == pytest.approx(10.0 / 3)   # trimmed to the middle third
    assert_every_fillet_end_is_joined(hexagon_sketch)
    assert_sound_sketch(doc, hexagon_sketch)
    assert_solver_clean(hexagon_sketch, console)


def test_pentagram_consumed_lines_become_construction(doc, pentagram_sketch):
    done = freecad_euler.fillet_sketch(pentagram_sketch, size_mode="EdgeFraction", size=0.5)
    assert done.degrees == [7, 4] * 5
    assert all(pentagram_sketch.getConstruction(i) for i in range(10))
    assert len(pentagram_sketch.Shape.Edges) == 10
    assert_sound_sketch(doc, pentagram_sketch)


def test_bspline_method(doc, hexagon_sketch):
    done = freecad_euler.fillet_sketch(hexagon_sketch, method="BSpline",
                                       size_mode="Setback", size=2.0)
    assert done.degrees == [3] * 6
    assert len(done.fillet_geometry) == 6
    assert all(hexagon_sketch.Geometry[i].Degree == 3 for i in done.fillet_geometry)
    assert_sound_sketch(doc, hexagon_sketch)


def test_other_constraints_stay_valid(doc):
    points = regular_polygon(6)
    extra = [Sketcher.Constraint("Distance", 0, 10.0),
             Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 10.0),
             Sketcher.Constraint("Equal", 1, 2),
             Sketcher.Constraint("Horizontal", 1)]
    sketch = polyline_sketch(doc, points, extra_constraints=extra)
    assert sketch.solve() == 0
    originals = [(g.StartPoint, g.EndPoint) for g in sketch.Geometry]
    done = freecad_euler.fillet_sketch(sketch, size_mode="Setback", size=2.0)
    assert_sound_sketch(doc, sketch)
    by_type = [c.Type for c in sketch.Constraints]
    for kind in ("Distance", "DistanceX", "Equal", "Horizontal"):
        assert kind in by_type
    copies = [sketch.Geometry[i] for i in done.construction_geometry]
    assert max_gap([tuple(p) for g in copies for p in (g.StartPoint, g.EndPoint)],
                   [tuple(p) for ends in originals[:3] for p in ends]) <= 1e-9
    for index, (start, end) in enumerate(originals):          # trimmed on the same lines
        line = sketch.Geometry[index]
        for point in (line.StartPoint, line.EndPoint):
            assert Part.LineSegment(start, end).toShape().distToShape(Part.Vertex(point))[0] < 1e-9
    distance = by_type.index("Distance")
    sketch.setDatum(distance, FreeCAD.Units.Quantity("11 mm"))   # the dimension still drives
    assert sketch.solve() == 0
    doc.recompute()
    assert len(sketch.Shape.Wires) == 1 and sketch.Shape.Wires[0].isClosed()


def test_extrude_and_pad_give_valid_solids(doc, hexagon_sketch):
    freecad_euler.fillet_sketch(hexagon_sketch, size_mode="EdgeFraction", size=1 / 3)
    extrude = doc.addObject("Part::Extrusion", "Extrude")
    extrude.Base = hexagon_sketch
    extrude.Dir = V(0, 0, 3)
    extrude.Solid = True
    doc.recompute()
    assert extrude.Shape.isValid() and len(extrude.Shape.Solids) == 1
    # GProp integrates faces bounded by multi-span B-splines only to ~1e-4 (the curves are exact)
    assert extrude.Shape.Volume == pytest.approx(Part.Face(hexagon_sketch.Shape.Wires[0]).Area * 3, rel=1e-4)
    pytest.importorskip("PartDesign")
    sketch = polyline_sketch(doc, regular_polygon(6), name="BodySketch")
    freecad_euler.fillet_sketch(sketch, size_mode="EdgeFraction", size=1 / 3)
    pad = pad_in_body(doc, sketch)
    assert "Invalid" not in pad.State
    assert pad.Shape.isValid() and len(pad.Shape.Solids) == 1
    assert pad.Shape.Volume == pytest.approx(extrude.Shape.Volume, rel=1e-9)


def test_undo_restores_the_sketch(doc, hexagon_sketch):
    doc.UndoMode = 1
    before = sketch_state(hexagon_sketch)
    freecad_euler.fillet_sketch(hexagon_sketch, size_mode="EdgeFraction", size=1 / 3)
    after = sketch_state(hexagon_sketch)
    assert after != before
    assert "Euler fillet" in doc.UndoNames
    doc.undo()
    assert sketch_state(hexagon_sketch) == before
    doc.redo()
    assert sketch_state(hexagon_sketch) == after


def test_selected_corners_only(doc):
    sketch = polyline_sketch(doc, star_polygon(5))
    done = freecad_euler.fillet_sketch(sketch, size_mode="Setback", size=1.0, corners=[0, 3, 7])
    assert done.result.rounded == [0, 3, 7]
    assert len(done.fillet_geometry) == 3
    assert_sound_sketch(doc, sketch)


OPEN_POINTS = [V(0, 0, 0), V(10, 0, 0), V(10, 10, 0), V(20, 12, 0)]


def test_open_polyline(doc):
    sketch = polyline_sketch(doc, OPEN_POINTS, closed=False)
    done = freecad_euler.fillet_sketch(sketch, size_mode="Setback", size=2.0)
    assert done.result.rounded == [1, 2]
    assert len(done.fillet_geometry) == 2
    assert_sound_sketch(doc, sketch, closed=False)
    ends = sketch.Shape.Wires[0].OrderedVertexes
    assert {tuple(ends[0].Point), tuple(ends[-1].Point)} == {tuple(OPEN_POINTS[0]), tuple(OPEN_POINTS[-1])}


def test_fillet_consuming_the_end_lines_of_an_open_polyline(doc):
    sketch = polyline_sketch(doc, OPEN_POINTS, closed=False)
    done = freecad_euler.fillet_sketch(sketch, size_mode="Setback", size=10.0, corners=[1])
    assert done.construction_geometry == [0, 1]       # both lines of the corner are used up
    assert_sound_sketch(doc, sketch, closed=False, kinks=1)   # the fillet ends at vertex 2
    assert len(sketch.Shape.Edges) == 2


def constrained_hexagon(doc):
    extra = [Sketcher.Constraint("Distance", 0, 10.0),
             Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 10.0),
             Sketcher.Constraint("Equal", 1, 2),
             Sketcher.Constraint("Horizontal", 1)]
    return polyline_sketch(doc, regular_polygon(6), extra_constraints=extra)


def tangent_gap(sketch):
    """Largest tangent gap at the fillets' joints and at their interior knots."""
    return max(g[1] for g in joint_gaps(sketch.Shape.Wires[0], curved_only=True)
               + [(0.0, *gap) for gap in inner_knot_gaps(sketch)])


def curvature_gap(sketch):
    """Largest |delta kappa| times the fillet size at the fillets' joints and interior knots."""
    wire = sketch.Shape.Wires[0]
    size = max(e.Length for e in wire.Edges if not is_line(e))
    gaps = [g[2] for g in joint_gaps(wire, curved_only=True)] + [g[1] for g in inner_knot_gaps(sketch)]
    return max(gaps) * size


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_dimension_edits_keep_the_joints_g2(doc, console, method):
    sketch = constrained_hexagon(doc)
    freecad_euler.fillet_sketch(sketch, method=method, size_mode="Setback", size=2.0)
    assert_solver_clean(sketch, console)
    distance = [c.Type for c in sketch.Constraints].index("Distance")
    for value in (10.5, 11.0, 12.0, 9.0):
        sketch.setDatum(distance, FreeCAD.Units.Quantity(f"{value} mm"))
        assert_solver_clean(sketch, console)
        doc.recompute()
        assert "Invalid" not in sketch.State
        assert sketch.Constraints[distance].Value == pytest.approx(value)
        assert len(sketch.Shape.Wires) == 1 and sketch.Shape.Wires[0].isClosed()
        assert tangent_gap(sketch) <= 1e-9
        assert curvature_gap(sketch) <= 1e-7


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_dragged_line_ends_keep_the_joints_g2(doc, hexagon_sketch, method):
    """Each joint dragged 1 mm across its line and 0.3 mm along it, away from its fillet,
    in ten mouse moves as in the GUI.  (A joint dragged along its line towards the fillet
    past the fillet's first pole folds the first control leg: see the README.)"""
    freecad_euler.fillet_sketch(hexagon_sketch, method=method, size_mode="Setback", size=2.0)
    for line in range(6):
        for pos, other in ((1, 2), (2, 1)):
            start = hexagon_sketch.getPoint(line, pos)
            along = start - hexagon_sketch.getPoint(line, other)
            along.normalize()
            across = V(-along.y, along.x, 0)
            move_point(hexagon_sketch, line, pos, start + across * 1.0 - along * 0.3, steps=10)
    doc.recompute()
    assert "Invalid" not in hexagon_sketch.State
    assert tangent_gap(hexagon_sketch) <= 1e-9        # no pole crossed its joint: no cusp
    assert curvature_gap(hexagon_sketch) <= 1e-7


def test_coincident_joints_only(doc, console):
    sketch = constrained_hexagon(doc)
    done = freecad_euler.fillet_sketch(sketch, size_mode="Setback", size=2.0, hold_joints=False)
    assert done.control_geometry == []
    assert not [c for c in sketch.Constraints if c.Type == "PointOnObject"
                and isinstance(sketch.Geometry[c.First], Part.Circle)]
    assert_sound_sketch(doc, sketch)
    assert_solver_clean(sketch, console)
    distance = [c.Type for c in sketch.Constraints].index("Distance")
    sketch.setDatum(distance, FreeCAD.Units.Quantity("11 mm"))
    assert_solver_clean(sketch, console)
    doc.recompute()
    assert tangent_gap(sketch) > 1e-3     # nothing holds the fillet ends along the lines


def constrained_rectangle(doc, width=10.0, height=12.6):
    """Issue 14 item 2's rectangle: Horizontal / Vertical lines, its first corner on the
    origin (DistanceX / DistanceY) and its width and height dimensioned."""
    points = [V(0, 0, 0), V(width, 0, 0), V(width, height, 0), V(0, height, 0)]
    sketch = doc.addObject("Sketcher::SketchObject", "Rectangle")
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % 4]) for i in range(4)], False)
    constraints = [Sketcher.Constraint("Coincident", i, 2, (i + 1) % 4, 1) for i in range(4)]
    constraints += [Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Horizontal", 2),
                    Sketcher.Constraint("Vertical", 1), Sketcher.Constraint("Vertical", 3),
                    Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0),
                    Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
                    Sketcher.Constraint("DistanceX", 0, 1, 0, 2, width),
                    Sketcher.Constraint("DistanceY", 1, 1, 1, 2, height)]
    sketch.addConstraint(constraints)
    doc.recompute()
    return sketch


def dimension(sketch, kind, value):
    return [i for i, c in enumerate(sketch.Constraints) if c.Type == kind and c.Value == value][0]


def edit_dimension(sketch, kind, old, new, counts):
    """Set the ``kind`` dimension of value ``old`` to ``new``: True if the Sketcher takes it;
    where it refuses (ValueError) the sketch must be as it was, and the refusal is counted."""
    before = sketch_state(sketch)
    try:
        sketch.setDatum(dimension(sketch, kind, old), FreeCAD.Units.Quantity(f"{new} mm"))
    except ValueError:
        assert sketch_state(sketch) == before
        counts["refused"] += 1
        return False
    return True


#: Smallest edit the property tests draw, as a share of their largest: an edit of about
#: 1e-5 of the setback is within the Sketcher's convergence tolerance (it may report the
#: old geometry as solved), so its result cannot be measured to 1e-7.
MIN_MOVE = 0.01


def edit_moves():
    """Signed edit sizes in [-1, -MIN_MOVE] and [MIN_MOVE, 1], times a test's largest move."""
    return st.one_of(st.floats(-1.0, -MIN_MOVE), st.floats(MIN_MOVE, 1.0))


def assert_edits_solved(counts, solved=30):
    """A property test's tally of edits: at least ``solved`` solved, at most one in ten refused."""
    assert counts["solved"] >= solved, counts
    assert counts["refused"] <= counts["solved"] // 10, counts


def line_lengths(sketch):
    return [sketch.Geometry[i].length() for i in range(4)]


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
@pytest.mark.parametrize("hold_joints, setback", [(True, 4.95), (False, 4.99)])
def test_height_edits_keep_little_line_left(doc, console, method, hold_joints, setback):
    """Issue 14 item 2: 0.1 (0.02) of the horizontal lines left; height edits keep the
    sketch solved, every line piece at its length (the joints at their setbacks) and the
    joints G2."""
    sketch = constrained_rectangle(doc)
    done = freecad_euler.fillet_sketch(sketch, method=method, size_mode="Setback", size=setback,
                                       hold_joints=hold_joints)
    assert len([c for c in sketch.Constraints if c.Type == "Distance" and c.First < 4]) == 8   # joints at their setbacks
    assert_solver_clean(sketch, console)
    height = dimension(sketch, "DistanceY", 12.6)
    for value in (12.978, 13.5, 11.0, 10.0):
        sketch.setDatum(height, FreeCAD.Units.Quantity(f"{value} mm"))
        assert_solver_clean(sketch, console)
        doc.recompute()
        assert "Invalid" not in sketch.State
        expected = [10.0 - 2 * setback, value - 2 * setback] * 2
        assert line_lengths(sketch) == pytest.approx(expected, abs=1e-7)
        assert len(sketch.Shape.Wires) == 1 and sketch.Shape.Wires[0].isClosed()
        if hold_joints:
            assert tangent_gap(sketch) <= 1e-9
            assert curvature_gap(sketch) <= 1e-7
        else:
            assert tangent_gap(sketch) > 1e-3     # the coincident joints turn into kinks
