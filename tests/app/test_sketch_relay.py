"""In-sketch fillets after edits: laid again from their corners after every solve (app/sketch_relay.py),
each the exact Euler fillet of its edited corner -- the fillet a fresh make_fillet gives."""
import math

import pytest

import FreeCAD
import Part
import Sketcher

import freecad_euler
from freecad_euler.app import sketch_relay
from freecad_euler.app.sketch_records import read_records
from helpers import V, console, move_point, polyline_sketch, reopened  # noqa: F401
from sketch_checks import (assert_solver_clean, constrained_rectangle, dimension, fillet_extrema, fresh_fillet_gap,
                           joint_bar, piece_lengths, set_dimension)

METHODS = ("Bezier", "BSpline")


def quadrilateral(doc):
    """A dimensioned quadrilateral (issue 21: the top edge edited): bottom horizontal from the
    origin, 30 long; the left side vertical, 20 high; the top 28 long; the right corner free."""
    points = [V(0, 0, 0), V(30, 0, 0), V(28, 20, 0), V(0, 20, 0)]
    sketch = polyline_sketch(doc, points, name="Quad", extra_constraints=[
        Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Horizontal", 2), Sketcher.Constraint("Vertical", 3),
        Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0), Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
        Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 30.0), Sketcher.Constraint("DistanceY", 3, 2, 3, 1, 20.0),
        Sketcher.Constraint("DistanceX", 2, 2, 2, 1, 28.0)])
    assert sketch.solve() == 0
    return sketch


@pytest.mark.parametrize("method", METHODS)
def test_edits_that_change_the_corner_angles_give_the_fresh_fillets(doc, console, method):
    """Issue 21: the top edge of the quadrilateral edited from 28 to 27.5 and to 18 mm (the
    right corners' angles change): each fillet is make_fillet's of the edited corner."""
    sketch = quadrilateral(doc)
    freecad_euler.fillet_sketch(sketch, method=method, size=4.0)
    top = dimension(sketch, "DistanceX", 28.0)
    for value in (27.5, 18.0, 29.0):
        set_dimension(sketch, top, value)
        assert_solver_clean(sketch, console)
        doc.recompute()
        assert "Invalid" not in sketch.State
        gap, compared = fresh_fillet_gap(sketch, method=method, size=4.0)
        assert compared == 4 and gap <= 1e-9
        assert fillet_extrema(sketch) == [1] * 4
        tangent, jump = joint_bar(sketch)
        assert tangent <= 1e-9 and jump <= 1e-7


@pytest.mark.parametrize("method", METHODS)
def test_a_small_edit_of_a_rectangle_keeps_one_extremum(doc, method):
    """Issue 21: 20 x 12, setback 2.4, the width edited by 0.3 mm (the moved fillets had 5 and 3
    extrema when only their joints were held)."""
    sketch = constrained_rectangle(doc, 20.0, 12.0)
    freecad_euler.fillet_sketch(sketch, method=method, size=2.4)
    set_dimension(sketch, dimension(sketch, "DistanceX", 20.0), 20.3)
    doc.recompute()
    assert fillet_extrema(sketch) == [1] * 4
    assert fresh_fillet_gap(sketch, method=method, size=2.4) == (0.0, 4)
    assert piece_lengths(sketch) == pytest.approx([20.3 - 4.8, 12 - 4.8] * 2, abs=1e-12)


def test_a_drag_released_lays_the_fillets_again(doc):
    """movePoint (moveGeometry on 1.1), as the Sketcher commits a drag at the mouse release."""
    sketch = polyline_sketch(doc, [V(0, 0, 0), V(20, 0, 0), V(20, 12, 0), V(0, 12, 0)])
    freecad_euler.fillet_sketch(sketch, size=2.4)
    move_point(sketch, 1, 1, V(23.0, -1.0, 0), steps=3)        # the corner between lines 0 and 1
    doc.recompute()
    assert (sketch.getPoint(1, 1) - V(23.0, -1.0, 0)).Length < 1e-9
    assert fresh_fillet_gap(sketch, size=2.4)[0] <= 1e-9
    assert fillet_extrema(sketch) == [1] * 4


def test_undo_and_redo_of_an_edit(doc):
    doc.UndoMode = 1
    sketch = constrained_rectangle(doc, 20.0, 12.0)
    freecad_euler.fillet_sketch(sketch, size=2.4)
    width = dimension(sketch, "DistanceX", 20.0)
    laid = [g.Content for g in sketch.Geometry]
    doc.openTransaction("Edit width")
    set_dimension(sketch, width, 21.0)
    doc.commitTransaction()
    doc.recompute()
    edited = [g.Content for g in sketch.Geometry]
    assert piece_lengths(sketch)[0] == pytest.approx(21.0 - 4.8)
    doc.undo()
    doc.recompute()
    assert [g.Content for g in sketch.Geometry] == laid and list(doc.RedoNames) == ["Edit width"]
    doc.redo()
    doc.recompute()
    assert [g.Content for g in sketch.Geometry] == edited
    assert fresh_fillet_gap(sketch, size=2.4) == (0.0, 4)


def test_saved_and_reopened_documents_keep_following(tmp_path):
    """FreeCAD 0.20 gives the geometry new ids when it opens a document: the records are indices."""
    doc = FreeCAD.newDocument("Reopened")
    sketch = constrained_rectangle(doc, 20.0, 12.0)
    freecad_euler.fillet_sketch(sketch, method="BSpline", size=2.4)
    with reopened(doc, tmp_path, "rounded.FCStd") as again:
        sketch = again.getObject("Rectangle")
        assert len(read_records(sketch).fillets) == 4
        set_dimension(sketch, dimension(sketch, "DistanceY", 12.0), 13.0)
        again.recompute()
        assert piece_lengths(sketch)[1] == pytest.approx(13.0 - 4.8)
        assert fresh_fillet_gap(sketch, method="BSpline", size=2.4)[0] <= 1e-9


def test_a_deleted_fillet_leaves_its_corner_sharp(doc):
    sketch = constrained_rectangle(doc, 20.0, 12.0)
    done = freecad_euler.fillet_sketch(sketch, size=2.4)
    sketch.delGeometry(done.fillet_geometry[0])        # corner 0, the origin
    doc.recompute()
    records = read_records(sketch)
    assert len(records.fillets) == 3 and all(sketch.Geometry[f.geometry].NbPoles for f in records.fillets)
    wire, = sketch.Shape.Wires
    assert wire.isClosed() and any(v.Point.Length < 1e-12 for v in wire.Vertexes)
    set_dimension(sketch, dimension(sketch, "DistanceY", 12.0), 12.5)    # the others still follow
    doc.recompute()
    assert fresh_fillet_gap(sketch, size=2.4, corners=[1, 2, 3])[0] <= 1e-9
    assert sketch.Shape.Wires[0].isClosed()


def test_a_fillet_with_no_room_is_hidden_until_it_fits_again(doc, console):
    """Height 4 leaves no room for two setbacks of 2.4 on the sides: those corners are shown
    sharp (the fillets as construction) with a message; height 12 again: laid again."""
    sketch = constrained_rectangle(doc, 20.0, 12.0)
    freecad_euler.fillet_sketch(sketch, size=2.4)
    console()
    set_dimension(sketch, dimension(sketch, "DistanceY", 12.0), 4.0)
    doc.recompute()
    fillets = read_records(sketch).fillets
    assert [sketch.getConstruction(f.geometry) for f in fillets] == [True] * 4
    assert sketch.Shape.Wires[0].isClosed() and len(sketch.Shape.Edges) == 4        # a sharp rectangle
    printed = console()
    assert printed.count("overlap") == 4 and "shown sharp until the fillet fits again" in printed
    set_dimension(sketch, dimension(sketch, "DistanceY", 4.0), 12.0)
    doc.recompute()
    assert [sketch.getConstruction(f.geometry) for f in fillets] == [False] * 4
    assert fresh_fillet_gap(sketch, size=2.4) == (0.0, 4)


def test_editing_the_recorded_sizes_lays_the_fillets_again(doc):
    sketch = constrained_rectangle(doc, 20.0, 12.0)
    freecad_euler.fillet_sketch(sketch, size=2.4)
    sketch.EulerFilletSizes = [3.0] * 4
    sketch.EulerFilletSizesOut = [3.0] * 4
    sketch.EulerFilletMethods = ["BSpline"] * 4
    doc.recompute()
    assert fresh_fillet_gap(sketch, method="BSpline", size=3.0) == (0.0, 4)


def test_corners_of_two_calls_with_other_options(doc):
    """Corners rounded by two calls (Bezier 2, B-spline 3): each laid with its own options."""
    sketch = constrained_rectangle(doc, 20.0, 12.0)
    freecad_euler.fillet_sketch(sketch, size=2.0, corners=[0, 1])
    freecad_euler.fillet_sketch(sketch, method="BSpline", size=3.0, corners=[2, 3])
    set_dimension(sketch, dimension(sketch, "DistanceX", 20.0), 22.0)
    doc.recompute()
    assert fresh_fillet_gap(sketch, only=[0, 1], size=2.0, corners=[0, 1]) == (0.0, 2)
    assert fresh_fillet_gap(sketch, only=[2, 3], method="BSpline", size=3.0, corners=[2, 3]) == (0.0, 2)
    assert [f.method for f in read_records(sketch).fillets] == ["Bezier", "Bezier", "BSpline", "BSpline"]
    assert piece_lengths(sketch) == pytest.approx([22 - 4, 12 - 5, 22 - 6, 12 - 5], abs=1e-12)
    assert fillet_extrema(sketch) == [1] * 4 and joint_bar(sketch)[0] <= 1e-9


def test_the_relay_is_installed_and_skips_unchanged_corners(doc, monkeypatch):
    """One observer per process; a solve that leaves the corners as they were lays nothing."""
    assert sketch_relay.install() is sketch_relay.RELAY
    sketch = constrained_rectangle(doc, 20.0, 12.0)
    freecad_euler.fillet_sketch(sketch, size=2.4)
    calls = []
    real = sketch_relay.write_laid
    monkeypatch.setattr(sketch_relay, "write_laid", lambda *a: (calls.append(a), real(*a))[1])
    sketch.solve()
    sketch.touch()
    doc.recompute()
    assert calls == []
    set_dimension(sketch, dimension(sketch, "DistanceX", 20.0), 20.5)
    assert len(calls) == 1


def test_an_arc_corner_through_radius_edits(doc, console):
    """A line-arc corner (the arched window's): the arc's radius edited, the fillet follows it
    exactly, its joint on the arc G2."""
    radius = math.hypot(5, 5)
    sketch = doc.addObject("Sketcher::SketchObject", "Window")
    arc = Part.ArcOfCircle(Part.Circle(V(5, 0, 0), V(0, 0, 1), radius), math.pi / 4, 3 * math.pi / 4)
    sketch.addGeometry([Part.LineSegment(V(0, 0, 0), V(10, 0, 0)), Part.LineSegment(V(10, 0, 0), V(10, 5, 0)), arc,
                        Part.LineSegment(V(0, 5, 0), V(0, 0, 0))], False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", 0, 2, 1, 1), Sketcher.Constraint("Coincident", 1, 2, 2, 1),
                          Sketcher.Constraint("Coincident", 2, 2, 3, 1), Sketcher.Constraint("Coincident", 3, 2, 0, 1),
                          Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Vertical", 1),
                          Sketcher.Constraint("Vertical", 3), Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0),
                          Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
                          Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 10.0), Sketcher.Constraint("Radius", 2, radius)])
    doc.recompute()
    current = radius
    for method in METHODS:            # the second call rounds the same corners again, by the other method
        freecad_euler.fillet_sketch(sketch, method=method, size=1.0)
        for value in (7.4, 8.0, radius):
            set_dimension(sketch, dimension(sketch, "Radius", current), value)
            current = value
            assert_solver_clean(sketch, console)
            doc.recompute()
            assert fresh_fillet_gap(sketch, method=method, size=1.0)[0] <= 1e-9
            tangent, jump = joint_bar(sketch)
            assert tangent <= 1e-9 and jump <= 1e-7
