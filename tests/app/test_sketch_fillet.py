"""fillet_sketch: Euler fillets written into the sketch itself, its sharp profile kept for the solver."""
import pytest

import FreeCAD
import Part
import Sketcher

import freecad_euler
from freecad_euler.app.sketch_fillet import sketch_profile, sketch_state
from freecad_euler.app.sketch_records import NAMES, read_records
from helpers import (V, console, curvature_samples, extremum_count, fillets_of,  # noqa: F401
                     hexagon_sketch, is_line, joint_gaps, pad_in_body, pentagram_sketch, polyline_sketch,
                     regular_polygon, star_polygon)
from sketch_checks import assert_solver_clean, fresh_fillet_gap, joint_bar, shown_fillets


def assert_sound_sketch(doc, sketch, closed=True, kinks=0):
    """Solved, recompute-stable, one wire, one edge per fillet, fillets G2 to their
    neighbours (but ``kinks`` joints: fillets that end at a vertex left unrounded), one
    curvature extremum each."""
    assert sketch.solve() == 0
    poles = [tuple(p) for _, curve in shown_fillets(sketch) for p in curve.getPoles()]
    sketch.touch()
    doc.recompute()
    assert "Invalid" not in sketch.State
    assert [tuple(p) for _, curve in shown_fillets(sketch) for p in curve.getPoles()] == poles
    shape = sketch.Shape
    assert len(shape.Wires) == 1 and shape.Wires[0].isClosed() == closed
    assert len(shape.Wires[0].Edges) == len(shape.Edges)
    wire = shape.Wires[0]
    size = max(e.Length for e in wire.Edges if not is_line(e))
    gaps = joint_gaps(wire, curved_only=True)
    assert max(g[0] for g in gaps) <= 1e-9 * size
    assert sum(g[1] > 1e-9 for g in gaps) == kinks
    assert sorted(g[2] for g in gaps)[len(gaps) - 1 - kinks] * size <= 1e-7
    for fillet in fillets_of(wire, 1):
        assert extremum_count(curvature_samples(fillet)) == 1


def test_hexagon_in_place(doc, hexagon_sketch, console):
    constraints = [c.Content for c in hexagon_sketch.Constraints]
    done = freecad_euler.fillet_sketch(hexagon_sketch, method="Bezier", size_mode="EdgeFraction", size=1 / 3)
    assert done.degrees == [4] * 6
    assert done.construction_geometry == list(range(6))       # the sharp lines, construction
    # added in path order: line 5's piece, corner 0's fillet, line 0's piece, corner 1's fillet, ...
    assert done.piece_geometry == [6, 8, 10, 12, 14, 16] and done.fillet_geometry == [7, 9, 11, 13, 15, 17]
    geometry = hexagon_sketch.Geometry
    pieces = read_records(hexagon_sketch).pieces
    assert pieces == {5: 6, 0: 8, 1: 10, 2: 12, 3: 14, 4: 16}
    assert all(hexagon_sketch.getConstruction(i) for i in range(6))
    assert not any(hexagon_sketch.getConstruction(i) for i in range(6, 18))
    for line, piece in ((geometry[edge], geometry[pieces[edge]]) for edge in range(6)):   # the middle thirds
        assert isinstance(piece, Part.LineSegment) and piece.length() == pytest.approx(10.0 / 3)
        assert (piece.StartPoint - line.StartPoint).Length == pytest.approx(10.0 / 3)
    for index in done.fillet_geometry:
        curve = geometry[index]      # the two degree-4 halves joined at knot 1
        assert isinstance(curve, Part.BSplineCurve) and curve.Degree == 4
        assert curve.NbPoles == 9 and curve.getKnots() == [0.0, 1.0, 2.0]
        assert curve.getMultiplicities() == [5, 4, 5]
    after = hexagon_sketch.Constraints
    assert [c.Content for c in after[:len(constraints)]] == constraints     # the user's, untouched
    blocks = after[len(constraints):]
    assert sorted(c.First for c in blocks) == list(range(6, 18)) and {c.Type for c in blocks} == {"Block"}
    assert all(hexagon_sketch.getVirtualSpace(i) for i in range(len(constraints), len(after)))
    records = read_records(hexagon_sketch)
    assert [f.geometry for f in records.fillets] == done.fillet_geometry
    assert {(f.method, f.size_mode, f.size, f.size_out) for f in records.fillets} == {("Bezier", "EdgeFraction",
                                                                                       1 / 3, 1 / 3)}
    assert_sound_sketch(doc, hexagon_sketch)
    assert_solver_clean(hexagon_sketch, console)


def test_pentagram_consumed_lines_leave_hidden_pieces(doc, pentagram_sketch):
    done = freecad_euler.fillet_sketch(pentagram_sketch, size_mode="EdgeFraction", size=0.5)
    assert done.degrees == [7, 4] * 5
    assert all(pentagram_sketch.getConstruction(i) for i in list(range(10)) + done.piece_geometry)
    assert len(pentagram_sketch.Shape.Edges) == 10              # the fillets only, meeting at the midpoints
    assert_sound_sketch(doc, pentagram_sketch)


def test_bspline_method(doc, hexagon_sketch):
    done = freecad_euler.fillet_sketch(hexagon_sketch, method="BSpline", size_mode="Setback", size=2.0)
    assert done.degrees == [3] * 6
    assert all(hexagon_sketch.Geometry[i].Degree == 3 for i in done.fillet_geometry)
    assert_sound_sketch(doc, hexagon_sketch)
    assert fresh_fillet_gap(hexagon_sketch, method="BSpline", size=2.0) == (0.0, 6)


def test_other_constraints_stay_valid(doc, console):
    extra = [Sketcher.Constraint("Distance", 0, 10.0),
             Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 10.0),
             Sketcher.Constraint("Equal", 1, 2),
             Sketcher.Constraint("Horizontal", 1)]
    sketch = polyline_sketch(doc, regular_polygon(6), extra_constraints=extra)
    assert sketch.solve() == 0
    before = [c.Content for c in sketch.Constraints]
    freecad_euler.fillet_sketch(sketch, size_mode="Setback", size=2.0)
    assert [c.Content for c in sketch.Constraints][:len(before)] == before
    assert_sound_sketch(doc, sketch)
    distance = [c.Type for c in sketch.Constraints].index("Distance")
    sketch.setDatum(distance, FreeCAD.Units.Quantity("11 mm"))   # the dimension still drives
    assert_solver_clean(sketch, console)
    doc.recompute()
    assert sketch.Geometry[0].length() == pytest.approx(11.0)
    assert len(sketch.Shape.Wires) == 1 and sketch.Shape.Wires[0].isClosed()
    assert fresh_fillet_gap(sketch, size=2.0)[0] <= 1e-9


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


def test_undo_and_redo_the_fillets(doc, hexagon_sketch):
    doc.UndoMode = 1
    before = sketch_state(hexagon_sketch)
    freecad_euler.fillet_sketch(hexagon_sketch, size_mode="EdgeFraction", size=1 / 3)
    after = sketch_state(hexagon_sketch)
    assert after != before and list(doc.UndoNames) == ["Euler fillet"]
    doc.undo()
    assert sketch_state(hexagon_sketch) == before
    assert not [name for name in NAMES if hasattr(hexagon_sketch, name)]      # the records too
    doc.redo()
    assert sketch_state(hexagon_sketch) == after
    assert len(read_records(hexagon_sketch).fillets) == 6


def test_selected_corners_only(doc):
    sketch = polyline_sketch(doc, star_polygon(5))
    done = freecad_euler.fillet_sketch(sketch, size_mode="Setback", size=1.0, corners=[0, 3, 7])
    assert done.result.rounded == [0, 3, 7]
    assert len(done.fillet_geometry) == 3
    assert done.construction_geometry == [0, 2, 3, 6, 7, 9]    # the lines at those corners only
    assert_sound_sketch(doc, sketch, kinks=0)


def test_corners_by_the_vertex_names_of_the_sketch_shape(doc):
    """Shuffled geometry: the shape's vertex numbering is not the geometry's; ``VertexN`` names
    the shape's vertex, and a second call rounds more corners of the sharp profile."""
    points = [V(0, 0, 0), V(20, 0, 0), V(20, 12, 0), V(0, 12, 0)]
    sketch = doc.addObject("Sketcher::SketchObject", "Shuffled")
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % 4]) for i in (2, 0, 3, 1)], False)
    doc.recompute()
    corner = V(20, 12, 0)
    name = next(f"Vertex{k}" for k, v in enumerate(sketch.Shape.Vertexes, 1) if (v.Point - corner).Length < 1e-9)
    done = freecad_euler.fillet_sketch(sketch, size=2.0, corners=[name])
    assert len(done.fillet_geometry) == 1
    assert not any((v.Point - corner).Length < 1e-6 for v in sketch.Shape.Vertexes)
    profile = sketch_profile(sketch)
    rounded = done.result.rounded[0]
    assert (V(*profile.point(rounded), 0) - corner).Length < 1e-12      # numbered on the sharp profile
    assert profile.names[rounded] == f"Corner{rounded}"             # no vertex of the shape there now
    other = next(f"Vertex{k}" for k, v in enumerate(sketch.Shape.Vertexes, 1) if v.Point.Length < 1e-9)
    again = freecad_euler.fillet_sketch(sketch, size=3.0, corners=[other, rounded])
    assert len(again.fillet_geometry) == 2 and again.construction_geometry == [1, 2]    # two more lines
    assert [(f.size, sketch.getConstruction(f.geometry)) for f in read_records(sketch).fillets] == [(3.0, False)] * 2
    assert fresh_fillet_gap(sketch, size=3.0, corners=sorted(again.result.rounded))[0] <= 1e-9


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
    assert done.construction_geometry == [0, 1]
    assert [sketch.getConstruction(i) for i in done.piece_geometry] == [True, True]   # both lines used up
    assert_sound_sketch(doc, sketch, closed=False, kinks=1)   # the fillet ends at vertex 2
    assert len(sketch.Shape.Edges) == 2


def test_a_failed_call_leaves_the_sketch_as_it_was(doc, hexagon_sketch):
    """Sizes that do not fit: refused before anything is written (no record property either)."""
    before = sketch_state(hexagon_sketch)
    with pytest.raises(ValueError, match="overlap"):
        freecad_euler.fillet_sketch(hexagon_sketch, size=6.0)
    assert sketch_state(hexagon_sketch) == before
    assert not [name for name in NAMES if hasattr(hexagon_sketch, name)]


def test_hold_joints_has_no_effect(doc):
    first, second = (polyline_sketch(doc, regular_polygon(6), name=n) for n in ("Held", "Plain"))
    freecad_euler.fillet_sketch(first, size=2.0, hold_joints=True)
    freecad_euler.fillet_sketch(second, size=2.0, hold_joints=False)
    assert sketch_state(first) == sketch_state(second)
    assert joint_bar(second)[0] <= 1e-9
