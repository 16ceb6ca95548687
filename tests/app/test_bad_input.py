"""Bad input: a ValueError with a readable message, and the base and document left as they were."""
import re

import pytest

import FreeCAD
import Part
import Sketcher

import freecad_euler
import freecad_euler.app.sketch_fillet as sketch_fillet_module
from freecad_euler.app.sketch_fillet import sketch_state
from freecad_euler.core import EulerFilletError
from helpers import V, console, document_state, hexagon_sketch, polyline_sketch, regular_polygon  # noqa: F401


def sketch_with(doc, geometry, construction=False):
    sketch = doc.addObject("Sketcher::SketchObject", "Bad")
    if geometry:
        sketch.addGeometry(geometry, construction)
    doc.recompute()
    return sketch


def short_arc(doc):
    """A triangle whose corner at (10, 0) is followed by an arc shorter than the setback 1."""
    return sketch_with(doc, [
        Part.LineSegment(V(0, 0, 0), V(10, 0, 0)),
        Part.ArcOfCircle(V(10, 0, 0), V(10.2, 0.3, 0), V(10, 0.6, 0)),
        Part.LineSegment(V(10, 0.6, 0), V(0, 0, 0))])


def reversing_bspline(doc):
    """A line and a B-spline that leaves its end nearly backwards (a turn of 180 deg - 1e-4)."""
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots([V(10, 0, 0), V(5, 0.0005, 0), V(0, 0, 0)], [3, 3], [0, 1], False, 2)
    return sketch_with(doc, [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)), curve])


def two_triangles(doc):
    first = [V(0, 0, 0), V(5, 0, 0), V(0, 5, 0)]
    second = [V(20, 0, 0), V(25, 0, 0), V(20, 5, 0)]
    return sketch_with(doc, [Part.LineSegment(t[i], t[(i + 1) % 3]) for t in (first, second)
                             for i in range(3)])


def branched(doc):
    return sketch_with(doc, [Part.LineSegment(V(0, 0, 0), V(10, 0, 0)),
                             Part.LineSegment(V(10, 0, 0), V(10, 10, 0)),
                             Part.LineSegment(V(10, 0, 0), V(20, -5, 0))])


def only_construction(doc):
    points = regular_polygon(4)
    return sketch_with(doc, [Part.LineSegment(points[i], points[(i + 1) % 4]) for i in range(4)],
                       construction=True)


def empty(doc):
    return sketch_with(doc, [])


def face_with_hole(doc):
    outer = Part.makePolygon(regular_polygon(4, 10.0) + [regular_polygon(4, 10.0)[0]])
    inner = Part.makePolygon(regular_polygon(4, 3.0) + [regular_polygon(4, 3.0)[0]])
    base = doc.addObject("Part::Feature", "Holed")
    base.Shape = Part.Face([outer, inner])
    return base


BAD_BASES = [
    (reversing_bspline, r"corner [01] \(Vertex\d\): .*reversal"),
    (branched, "branched|more than two edges"),
    (only_construction, "only construction geometry"),
    (empty, "empty"),
]

BAD_SIZES = [
    (dict(size_mode="Setback", size=6.0), "overlap"),
    (dict(size_mode="EdgeFraction", size=0.75), "fraction"),
    (dict(size_mode="Setback", size=0.0), "> 0"),
    (dict(size_mode="Deviation", size=-1.0), "> 0"),
    (dict(size_mode="MinRadius", size=float("nan")), "> 0"),
    (dict(size_mode="Setback", size="2"), "a number"),
]


@pytest.mark.parametrize("make_base, message", BAD_BASES, ids=[b[0].__name__ for b in BAD_BASES])
def test_make_fillet_rejects_bad_base(doc, make_base, message):
    base = make_base(doc)
    before = document_state(doc)
    with pytest.raises(EulerFilletError, match=message) as caught:
        freecad_euler.make_fillet(base, size_mode="Setback", size=1.0)
    assert isinstance(caught.value, ValueError)
    assert base.Label in str(caught.value)
    assert document_state(doc) == before


@pytest.mark.parametrize("entry", ("make_fillet", "fillet_sketch"))
def test_a_corner_no_fillet_fits_is_left_sharp_while_the_others_are_rounded(doc, console, entry):
    """Rounding every corner: the one whose arc is shorter than the setback is reported and
    left sharp; asked for by itself, it refuses the fillet, naming it and what would fit."""
    sketch = short_arc(doc)
    console()
    done = getattr(freecad_euler, entry)(sketch, size_mode="Setback", size=1.0)
    result = done.result if entry == "fillet_sketch" else done.Proxy
    refused = list(done.RefusedCorners) if entry == "make_fillet" else sorted(done.result.refused)
    rounded = list(done.RoundedCorners) if entry == "make_fillet" else done.result.rounded
    assert refused == [1, 2] and rounded == [0], result    # the arc is too short for both its corners
    printed = console()
    assert re.search(r"Bad: corner 1 \(Vertex\d\): setback 1 is longer than the neighbouring curved edge after this corner, of "
                     r"length 0\.\d+; a setback of at most 0\.\d+ fits -- left sharp", printed), printed
    with pytest.raises(EulerFilletError, match=r"Bad: corner 1 \(Vertex\d\): setback 1 is longer than the "
                                               r"neighbouring curved edge"):
        getattr(freecad_euler, entry)(sketch, size_mode="Setback", size=1.0, corners=[1])


@pytest.mark.parametrize("make_base, corners", [(two_triangles, 6), (face_with_hole, 8)])
def test_every_wire_of_the_base_is_rounded(doc, make_base, corners):
    base = make_base(doc)
    fillet = freecad_euler.make_fillet(base, size_mode="Setback", size=1.0, comb=False)
    assert list(fillet.RoundedCorners) == list(range(corners)) and list(fillet.RefusedCorners) == []
    assert len(fillet.Shape.Wires) == 2 and all(w.isClosed() for w in fillet.Shape.Wires)
    assert len(fillet.Shape.Edges) == 3 * corners


@pytest.mark.parametrize("make_base, message", BAD_BASES, ids=[b[0].__name__ for b in BAD_BASES])
def test_fillet_sketch_rejects_bad_sketch(doc, make_base, message):
    doc.UndoMode = 1
    sketch = make_base(doc)
    before, undo_names = sketch_state(sketch), list(doc.UndoNames)
    with pytest.raises(ValueError, match=message):
        freecad_euler.fillet_sketch(sketch, size_mode="Setback", size=1.0)
    assert sketch_state(sketch) == before
    assert list(doc.UndoNames) == undo_names


@pytest.mark.parametrize("options, message", BAD_SIZES, ids=[str(o) for o, _ in BAD_SIZES])
def test_bad_sizes(doc, hexagon_sketch, options, message):
    doc.UndoMode = 1
    before, objects = sketch_state(hexagon_sketch), document_state(doc)
    with pytest.raises(EulerFilletError, match=message):
        freecad_euler.make_fillet(hexagon_sketch, **options)
    with pytest.raises(EulerFilletError, match=message):
        freecad_euler.fillet_sketch(hexagon_sketch, **options)
    assert sketch_state(hexagon_sketch) == before
    assert document_state(doc) == objects
    assert list(doc.UndoNames) == []


def test_recompute_marks_the_feature_invalid(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0)
    good = [tuple(v.Point) for v in fillet.Shape.Vertexes]
    base_state = sketch_state(hexagon_sketch)
    fillet.Size = 7.0
    doc.recompute()
    assert "Invalid" in fillet.State
    assert "overlap" in fillet.getStatusString()
    assert [tuple(v.Point) for v in fillet.Shape.Vertexes] == good
    assert sketch_state(hexagon_sketch) == base_state
    fillet.Size = 1.5
    doc.recompute()
    assert "Invalid" not in fillet.State


def test_a_circle_added_to_the_base_passes_through(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0, comb=False)
    hexagon_sketch.addGeometry(Part.Circle(V(0, 0, 0), V(0, 0, 1), 2.0), False)
    doc.recompute()
    assert "Invalid" not in fillet.State and list(fillet.RoundedCorners) == list(range(6))
    circles = [e for e in fillet.Shape.Edges if isinstance(e.Curve, Part.Circle)]
    assert len(fillet.Shape.Wires) == 2 and len(circles) == 1 and circles[0].Curve.Radius == pytest.approx(2.0)


@pytest.mark.parametrize("undo_mode", [0, 1])
def test_failure_while_writing_restores_the_sketch(doc, hexagon_sketch, monkeypatch, undo_mode):
    doc.UndoMode = undo_mode
    before = sketch_state(hexagon_sketch)
    real_apply = sketch_fillet_module._apply

    def apply_then_fail(sketch, plan):
        real_apply(sketch, plan)
        raise RuntimeError("simulated failure after writing")

    monkeypatch.setattr(sketch_fillet_module, "_apply", apply_then_fail)
    with pytest.raises(RuntimeError):
        freecad_euler.fillet_sketch(hexagon_sketch, size_mode="Setback", size=1.0)
    assert sketch_state(hexagon_sketch) == before
    assert hexagon_sketch.solve() == 0
    assert list(doc.UndoNames) == []


def replace_line(sketch, index, curve):
    geometry = sketch.Geometry
    geometry[index] = curve
    sketch.Geometry = geometry


def corner_arc(sketch):
    """Line 1 becomes a flat arc; its corners are then rounded along it, and a setback of 12
    no longer fits on it."""
    start, end = sketch.Geometry[1].StartPoint, sketch.Geometry[1].EndPoint
    replace_line(sketch, 1, Part.ArcOfCircle(start, (start + end) * 0.5 + V(0.5, 0.5, 0), end))
    fillet_of(sketch).Size = 12.0


def corner_bspline(sketch):
    """Line 1 becomes a B-spline that doubles back at its start: no corner to round there."""
    start, end = sketch.Geometry[1].StartPoint, sketch.Geometry[1].EndPoint
    back = sketch.Geometry[0].StartPoint
    curve = Part.BSplineCurve()
    poles = [start, start + (back - start) * 0.3, start + (back - start) * 0.6, start + (back - start) * 0.9, end]
    curve.buildFromPolesMultsKnots(poles, [5, 5], [0, 1], False, 4)
    replace_line(sketch, 1, curve)
    fillet_of(sketch).Size = 0.2       # its ends on the neighbours then turn by more than 180 deg - 1e-3


def extra_triangle(sketch):
    points = [V(30, 0, 0), V(35, 0, 0), V(30, 5, 0)]
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % 3]) for i in range(3)], False)


def all_construction(sketch):
    for index in range(len(sketch.Geometry)):
        sketch.toggleConstruction(index)


def emptied(sketch):
    sketch.Constraints = []
    sketch.Geometry = []


def size_too_large(sketch):
    fillet_of(sketch).Size = 7.0


def size_zero(sketch):
    fillet_of(sketch).Size = 0.0


def fillet_of(sketch):
    return [o for o in sketch.InList if o.Proxy.Type == "EulerFillet"][0]


BASE_EDITS = [
    (corner_arc, "setbacks 12 \\+ 12 overlap on the edge"),
    (all_construction, "only construction geometry"),
    (emptied, "empty"),
    (size_too_large, "overlap"),
    (size_zero, "> 0"),
]


@pytest.mark.parametrize("edit, message", BASE_EDITS, ids=[e[0].__name__ for e in BASE_EDITS])
def test_recompute_of_a_broken_base_marks_the_feature_invalid(doc, hexagon_sketch, console, edit, message):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0)
    good = [tuple(v.Point) for v in fillet.Shape.Vertexes]
    console()
    edit(hexagon_sketch)
    doc.recompute()
    assert not fillet.isValid() and "Invalid" in fillet.State
    assert re.search(message, fillet.getStatusString())
    printed = console()
    assert re.search(f"{fillet.Label}: .*{message}", printed), printed
    assert [tuple(v.Point) for v in fillet.Shape.Vertexes] == good     # the last good shape stays


@pytest.mark.parametrize("edit, rounded", [(extra_triangle, 9), (corner_bspline, 4)],
                         ids=["extra_triangle", "corner_bspline"])
def test_recompute_after_a_base_edit_rounds_what_fits(doc, hexagon_sketch, console, edit, rounded):
    """A wire added to the base is rounded too; a corner that no longer fits is left sharp and said so."""
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=1.0)
    console()
    edit(hexagon_sketch)
    doc.recompute()
    assert fillet.isValid() and len(fillet.RoundedCorners) == rounded
    if rounded < 6:
        assert re.search(r"Hexagon: corner \d \(Vertex\d\): .*reversal.* -- left sharp", console())


def test_recompute_of_a_holed_face_base_rounds_the_hole(doc):
    base = doc.addObject("Part::Feature", "Square")
    base.Shape = Part.makePolygon(regular_polygon(4) + [regular_polygon(4)[0]])
    fillet = freecad_euler.make_fillet(base, size_mode="Setback", size=1.0, comb=False)
    base.Shape = face_with_hole(doc).Shape
    doc.recompute()
    assert fillet.isValid() and list(fillet.RoundedCorners) == list(range(8))


def tight_hook(doc):
    """A line into an arc of radius 1.2 at 90 deg (corner 1), closed by a line."""
    return sketch_with(doc, [Part.LineSegment(V(-10, 0, 0), V(0, 0, 0)),
                             Part.ArcOfCircle(Part.Circle(V(-1.2, 0, 0), V(0, 0, 1), 1.2), 0.0, 1.5707963267948966),
                             Part.LineSegment(V(-1.2, 1.2, 0), V(-10, 0, 0))])


@pytest.mark.parametrize("entry", ("make_fillet", "fillet_sketch"))
def test_no_fair_fillet_next_to_a_tight_arc(doc, entry):
    """Setback 1 on an arc of radius 1.2 needs polygon size 9 for one curvature extremum:
    with max_polygon_size 8 it is refused, naming the corner, and nothing changes."""
    sketch = tight_hook(doc)
    before, sketch_before = document_state(doc), sketch_state(sketch)
    make = getattr(freecad_euler, entry)
    with pytest.raises(EulerFilletError, match=r"Bad: corner 1 \(Vertex\d\): .* leaves no fair fillet .* up to polygon "
                                               r"size 8"):
        make(sketch, size_mode="Setback", size=1.0, corners=[1], max_polygon_size=8)
    assert document_state(doc) == before and sketch_state(sketch) == sketch_before
    done = make(sketch, size_mode="Setback", size=1.0, corners=[1], max_polygon_size=9)
    polygon_sizes = done.PolygonSizes if entry == "make_fillet" else done.result.column("polygon_size").values()
    assert list(polygon_sizes) == [9]
