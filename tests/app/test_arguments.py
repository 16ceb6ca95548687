"""The arguments of every entry point (make_fillet, fillet_sketch, make_comb, make_blend) and
the features' properties: one method table, one name and one range for the Euler polygon
size, and a bad argument refused with ``EulerFilletError`` before anything changes."""
import re
import warnings

import numpy as np
import pytest

import FreeCAD

import freecad_euler
from freecad_euler.app.comb_feature import MAX_SAMPLES, MIN_SAMPLES, CurvatureComb
from freecad_euler.app.fillet_feature import EulerFillet
from freecad_euler.app.profile import MATCH_TOLERANCE, Profile, ProfileWire, corners_at
from freecad_euler.core import BEZIER, BSPLINE, EulerFilletError, InputError, NoSolutionError
from freecad_euler.core.curves.polygon import FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE, MIN_POLYGON_SIZE
from freecad_euler.core.methods import METHOD_VALUES, METHODS
from helpers import (V, document_state, hexagon_sketch, line, polyline_sketch,  # noqa: F401
                     regular_polygon, reopened, skew_lines)

INF = float("inf")
CONSTRAINED = "App::PropertyIntegerConstraint"


def assert_refused(doc, call, message):
    """``call()`` raises ``EulerFilletError`` whose text contains ``message``, warns nothing and
    leaves the document (objects, their content, undo steps) as it was."""
    doc.UndoMode = 1
    before, undo = document_state(doc), list(doc.UndoNames)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(EulerFilletError, match=re.escape(message)) as caught:
            call()
    assert isinstance(caught.value, EulerFilletError)
    assert document_state(doc) == before
    assert list(doc.UndoNames) == undo


@pytest.fixture
def fillet(doc, hexagon_sketch):
    return freecad_euler.make_fillet(hexagon_sketch, size=1.0, comb=False)


# -- issue 14 item 5: each reproducer ---------------------------------------

MAX_MESSAGE = f"max_polygon_size must be a whole number from {FIRST_POLYGON_SIZE} to {MAX_POLYGON_SIZE}, got "
SIZE_MESSAGE = (f"polygon_size must be 0 (automatic) or a whole number from {MIN_POLYGON_SIZE} to "
                f"{MAX_POLYGON_SIZE}, got ")


@pytest.mark.parametrize("value", [None, INF, 4.5, "20", True, 3, 61], ids=repr)
def test_bad_max_polygon_size(doc, hexagon_sketch, skew_lines, value):
    a, b = skew_lines
    message = MAX_MESSAGE + repr(value)
    assert_refused(doc, lambda: freecad_euler.make_fillet(hexagon_sketch, size=1.0, max_polygon_size=value),
                   message)
    assert_refused(doc, lambda: freecad_euler.fillet_sketch(hexagon_sketch, size=1.0, max_polygon_size=value),
                   message)
    assert_refused(doc, lambda: freecad_euler.make_blend(a, b, max_polygon_size=value), message)


@pytest.mark.parametrize("value", [INF, [5], 4.5, "5", 1, 2, -1, 61], ids=repr)
def test_bad_polygon_size(doc, hexagon_sketch, value):
    message = SIZE_MESSAGE + repr(value)
    assert_refused(doc, lambda: freecad_euler.make_fillet(hexagon_sketch, size=1.0, polygon_size=value),
                   message)
    assert_refused(doc, lambda: freecad_euler.fillet_sketch(hexagon_sketch, size=1.0, polygon_size=value),
                   message)


@pytest.mark.parametrize("value", [None, 0])
def test_polygon_size_none_and_zero_are_automatic(doc, hexagon_sketch, value):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size=1.0, polygon_size=value, comb=False)
    assert fillet.PolygonSize == 0 and list(fillet.PolygonSizes) == [4] * 6


def test_corners_not_a_list(doc, hexagon_sketch):
    message = "corners must be a list of vertex indices, got 3"
    assert_refused(doc, lambda: freecad_euler.make_fillet(hexagon_sketch, size=1.0, corners=3), message)
    assert_refused(doc, lambda: freecad_euler.fillet_sketch(hexagon_sketch, size=1.0, corners=3), message)
    assert_refused(doc, lambda: freecad_euler.make_fillet(hexagon_sketch, size=1.0, corners=[1, "2"]),
                   "corner indices must be integers or vertex names such as 'Vertex3', got '2'")


def test_vertex_that_does_not_exist(doc, hexagon_sketch):
    assert_refused(doc, lambda: freecad_euler.make_fillet((hexagon_sketch, ["Vertex99"]), size=1.0),
                   "Hexagon: there is no Vertex99 (the shape has Vertex1 to Vertex6)")


def test_sub_element_that_is_not_a_name(doc, hexagon_sketch):
    assert_refused(doc, lambda: freecad_euler.make_fillet((hexagon_sketch, [3]), size=1.0),
                   "Hexagon: sub-element names are strings such as 'Vertex3' or 'Edge5', got 3")
    assert_refused(doc, lambda: freecad_euler.make_fillet((hexagon_sketch, ["Face1"]), size=1.0),
                   "Hexagon: Face1 is not a vertex or edge")


def test_comb_samples_none(doc, fillet):
    assert_refused(doc, lambda: freecad_euler.make_comb(fillet, samples=None),
                   f"samples must be a whole number from {MIN_SAMPLES} to {MAX_SAMPLES}, got None")
    assert_refused(doc, lambda: freecad_euler.make_comb(fillet, samples=10 ** 6),
                   f"samples must be a whole number from {MIN_SAMPLES} to {MAX_SAMPLES}, got 1000000")


@pytest.mark.parametrize("scale", ["x", INF, float("nan"), None], ids=repr)
def test_comb_scale_not_a_number(doc, fillet, scale):
    assert_refused(doc, lambda: freecad_euler.make_comb(fillet, scale=scale),
                   f"scale must be a finite number (0 = automatic), got {scale!r}")


def test_comb_scale_too_large(doc, fillet):
    assert_refused(doc, lambda: freecad_euler.make_comb(fillet, scale=1e308),
                   "scale 1e+308 makes teeth 1.09e+308 long; the longest tooth must stay below 1e+100")


def test_comb_edge_that_does_not_exist(doc, fillet):
    assert_refused(doc, lambda: freecad_euler.make_comb((fillet, ["Edge999"])),
                   f"{fillet.Label}: there is no Edge999 (the shape has Edge1 to Edge18)")
    assert_refused(doc, lambda: freecad_euler.make_comb((fillet, ["Vertex1"])),
                   f"{fillet.Label}: Vertex1 is not an edge")


def test_blend_edge_that_does_not_exist(doc, skew_lines):
    a, b = skew_lines
    assert_refused(doc, lambda: freecad_euler.make_blend((a, "Edge9"), b),
                   "EdgeA: LineA: there is no Edge9 (the shape has Edge1 to Edge1)")


def test_objects_without_a_shape(doc, skew_lines):
    group = doc.addObject("App::DocumentObjectGroup", "Group")
    assert_refused(doc, lambda: freecad_euler.make_comb(group), "Group: has no shape; a shape with edges is needed")
    assert_refused(doc, lambda: freecad_euler.make_blend(group, skew_lines[1]),
                   "EdgeA: Group: has no shape; an edge is needed")
    assert_refused(doc, lambda: freecad_euler.fillet_sketch(skew_lines[0], size=1.0),
                   "LineA: not a sketch; fillet_sketch rounds a Sketcher sketch")


# -- issue 14 item 3: one method table, the same at every entry point ----------

def test_method_table_is_shared_by_the_features():
    assert METHOD_VALUES == ["Bezier", "BSpline"]
    assert [(m.value, m.name) for m in METHODS] == [("Bezier", BEZIER.name), ("BSpline", BSPLINE.name)]
    assert [m.label for m in METHODS] == ["Euler Bézier", "Euler B-spline"]
    for proxy in (EulerFillet, freecad_euler.app.blend_feature.EulerBlend):
        method = [row for row in proxy.INPUTS if row[1] == "Method"][0]
        assert method[3] == METHOD_VALUES


@pytest.mark.parametrize("spelling, value", [("bezier", "Bezier"), ("BEZIER", "Bezier"), ("Bezier", "Bezier"),
                                             ("bspline", "BSpline"), ("BSPLINE", "BSpline"),
                                             ("BSpline", "BSpline")])
def test_every_entry_point_takes_the_method_the_same_way(doc, hexagon_sketch, skew_lines, spelling, value):
    a, b = skew_lines
    blend = freecad_euler.make_blend(a, b, method=spelling)
    assert blend.Method == value and "Invalid" not in blend.State
    assert blend.Degree == (3 if value == "BSpline" else blend.PolygonSize)
    fillet = freecad_euler.make_fillet(hexagon_sketch, size=1.0, method=spelling, comb=False)
    assert fillet.Method == value
    assert list(fillet.Degrees) == ([3] * 6 if value == "BSpline" else [4] * 6)
    done = freecad_euler.fillet_sketch(hexagon_sketch, size=1.0, method=spelling)
    assert done.degrees == ([3] * 6 if value == "BSpline" else [4] * 6)


@pytest.mark.parametrize("method", ["arc", "", None, 3, "B-spline", "Euler Bézier"], ids=repr)
def test_unknown_method_names_the_choices(doc, hexagon_sketch, skew_lines, method):
    a, b = skew_lines
    message = f"unknown method {method!r}; use one of ['Bezier', 'BSpline']"
    assert_refused(doc, lambda: freecad_euler.make_blend(a, b, method=method), message)
    assert_refused(doc, lambda: freecad_euler.make_fillet(hexagon_sketch, size=1.0, method=method), message)
    assert_refused(doc, lambda: freecad_euler.fillet_sketch(hexagon_sketch, size=1.0, method=method), message)


# -- issue 14 item 3: nothing is added unless everything succeeds -------------

def failing_execute(self, obj):
    raise EulerFilletError("simulated failure in the recompute")


@pytest.mark.parametrize("failing", [EulerFillet, CurvatureComb], ids=lambda c: c.__name__)
def test_a_failed_recompute_removes_what_make_fillet_added(doc, hexagon_sketch, monkeypatch, failing):
    monkeypatch.setattr(failing, "execute", failing_execute)
    assert_refused(doc, lambda: freecad_euler.make_fillet(hexagon_sketch, size=1.0, comb=True),
                   "simulated failure in the recompute")
    assert [o.Name for o in doc.Objects] == ["Hexagon"]


def test_a_failed_recompute_removes_what_make_blend_and_make_comb_added(doc, skew_lines, monkeypatch):
    monkeypatch.setattr(CurvatureComb, "execute", failing_execute)
    a, b = skew_lines
    names = [o.Name for o in doc.Objects]
    assert_refused(doc, lambda: freecad_euler.make_blend(a, b, comb=True), "simulated failure in the recompute")
    assert_refused(doc, lambda: freecad_euler.make_comb(a), "simulated failure in the recompute")
    assert [o.Name for o in doc.Objects] == names


def test_a_failure_of_another_type_also_removes_the_object(doc, skew_lines, monkeypatch):
    def raise_runtime_error(self, obj):
        raise RuntimeError("simulated")

    monkeypatch.setattr(CurvatureComb, "execute", raise_runtime_error)
    assert_refused(doc, lambda: freecad_euler.make_comb(skew_lines[0]), "CurvatureComb: ")
    assert len(doc.Objects) == 2


# -- constrained integer properties, with the core's bounds ------------------

def test_integer_properties_are_constrained(doc, hexagon_sketch, skew_lines):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size=1.0)
    comb = [o for o in fillet.InList if o.Proxy.Type == "CurvatureComb"][0]
    blend = freecad_euler.make_blend(*skew_lines)
    for obj, name, low, high in ((fillet, "PolygonSize", 0, MAX_POLYGON_SIZE),
                                 (fillet, "MaxPolygonSize", FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE),
                                 (blend, "MaxPolygonSize", FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE),
                                 (comb, "Samples", MIN_SAMPLES, MAX_SAMPLES)):
        assert obj.getTypeIdOfProperty(name) == CONSTRAINED
        setattr(obj, name, high + 1000)
        assert getattr(obj, name) == high
        setattr(obj, name, low - 1000)
        assert getattr(obj, name) == low


def test_polygon_sizes_below_the_smallest_are_refused_by_the_feature(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size=1.0, comb=False)
    for n in range(1, MIN_POLYGON_SIZE):
        fillet.PolygonSize = n
        doc.recompute()
        assert "Invalid" in fillet.State
        assert SIZE_MESSAGE + str(n) in fillet.getStatusString()
    fillet.PolygonSize = 6
    doc.recompute()
    assert "Invalid" not in fillet.State and list(fillet.Degrees) == [6] * 6


def old_names(obj, values, group):
    """Turn ``obj`` into what an older version saved: ``values`` {old name: (new name, value)}."""
    for old, (new, value) in values.items():
        obj.removeProperty(new)
        obj.addProperty("App::PropertyInteger", old, group, "old property")
        setattr(obj, old, value)


def test_document_saved_with_the_old_property_names_opens(tmp_path):
    doc = FreeCAD.newDocument("OldNames")
    sketch = polyline_sketch(doc, regular_polygon(6), name="Hexagon")
    fillet = freecad_euler.make_fillet(sketch, size=1.0, comb=False)
    blend = freecad_euler.make_blend(line(doc, V(-10, 0, 0), V(0, 0, 0), "LineA"),
                                     line(doc, V(8, 6, 3), V(8, 16, 5), "LineB"))
    fillet_name, blend_name = fillet.Name, blend.Name
    old_names(fillet, {"Degree": ("PolygonSize", 5), "MaxDegree": ("MaxPolygonSize", 12)}, "Fillet")
    old_names(blend, {"MaxDegree": ("MaxPolygonSize", 9)}, "Blend")
    assert "MaxPolygonSize" not in fillet.PropertiesList and blend.MaxDegree == 9
    with reopened(doc, tmp_path, "old_names.FCStd") as again:
        fillet, blend = again.getObject(fillet_name), again.getObject(blend_name)
        assert "Degree" not in fillet.PropertiesList and "MaxDegree" not in fillet.PropertiesList
        assert "MaxDegree" not in blend.PropertiesList and "Degree" in blend.PropertiesList  # an output
        assert (fillet.PolygonSize, fillet.MaxPolygonSize, blend.MaxPolygonSize) == (5, 12, 9)
        for obj, name in ((fillet, "PolygonSize"), (fillet, "MaxPolygonSize"), (blend, "MaxPolygonSize")):
            assert obj.getTypeIdOfProperty(name) == CONSTRAINED
        fillet.touch()
        blend.touch()
        again.recompute()
        assert "Invalid" not in fillet.State and list(fillet.Degrees) == [5] * 6
        assert "Invalid" not in blend.State
        fillet.MaxPolygonSize = 1000
        assert fillet.MaxPolygonSize == MAX_POLYGON_SIZE       # the bounds hold again after reopening


def test_bounds_hold_after_reopening(tmp_path):
    doc = FreeCAD.newDocument("Bounds")
    name = freecad_euler.make_fillet(polyline_sketch(doc, regular_polygon(6)), size=1.0).Name
    doc.recompute()
    with reopened(doc, tmp_path, "bounds.FCStd") as again:
        fillet = again.getObject(name)
        comb = [o for o in fillet.InList if o.Proxy.Type == "CurvatureComb"][0]
        assert all("Touched" not in o.State for o in again.Objects)
        comb.Samples = 10 ** 6
        fillet.PolygonSize = -1
        assert (comb.Samples, fillet.PolygonSize) == (MAX_SAMPLES, 0)


# -- one vertex-matching rule (App and GUI) ----------------------------------

SQUARE = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)]


def test_corners_at_matches_within_the_tolerance():
    near, far = 0.5 * MATCH_TOLERANCE * 10.0, 2.0 * MATCH_TOLERANCE * 10.0
    targets = [(10.0 + near, 0.0, 0.0), (10.0 + far, 0.0, 0.0), (0.0, 10.0, 0.0), (0.0, 0.0, 0.0)]
    names = [f"Vertex{i}" for i in range(1, 5)]
    assert corners_at(targets, Profile([ProfileWire(np.array(SQUARE), True, {}, names)], None)) == [1, None, 3, 0]
    assert corners_at(targets, Profile([ProfileWire(np.array(SQUARE), False, {}, names)], None)) == \
        [1, None, None, None]   # ends of an open one
    assert corners_at(targets, Profile([], None)) == [None] * 4


def test_open_polyline_edge_picks_its_corner_and_an_end_vertex_is_refused(doc):
    points = [V(0, 0, 0), V(10, 0, 0), V(10, 10, 0), V(20, 10, 0)]
    sketch = polyline_sketch(doc, points, closed=False, name="Open")
    fillet = freecad_euler.make_fillet((sketch, ["Edge1"]), size=1.0, comb=False)
    assert list(fillet.RoundedCorners) == [1]
    end = [f"Vertex{i}" for i, v in enumerate(sketch.Shape.Vertexes, 1) if (v.Point - points[0]).Length == 0][0]
    assert_refused(doc, lambda: freecad_euler.make_fillet((sketch, [end]), size=1.0),
                   f"Open: {end} is not a corner")


def test_fillet_sketch_without_undo_leaves_no_transaction_open(doc, hexagon_sketch):
    freecad_euler.fillet_sketch(hexagon_sketch, size=1.0)
    assert FreeCAD.getActiveTransaction() is None
    other = FreeCAD.newDocument("UndoOn")
    try:
        other.UndoMode = 1
        freecad_euler.make_fillet(polyline_sketch(other, regular_polygon(6)), size=1.0)
        assert list(other.UndoNames) == []
    finally:
        FreeCAD.closeDocument(other.Name)
