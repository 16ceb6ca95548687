"""The fillet commands and their task panel, driven through the GUI's widgets."""
import pytest

import FreeCAD
import FreeCADGui
from PySide import QtGui

from freecad_euler.app.comb_feature import CombDrawing

from gui_helpers import (checked_corners, corner_items, document_state, euler_objects, no_task_form,
                         polyline_sketch, press, process_events, regular_polygon, run_command,
                         scene_nodes, select, set_combo, set_corners, set_fraction, set_length,
                         task_form, widget)


def test_bezier_command_ok_creates_fillet_and_comb_in_one_undo_step(doc, hexagon):
    select(hexagon)
    undo_before = doc.UndoCount
    assert run_command("EulerFillet_Bezier")
    assert FreeCADGui.Control.activeDialog()
    assert task_form() is not None
    set_combo("sizeModeCombo", "EdgeFraction")
    set_fraction(1 / 3)
    assert scene_nodes("EulerFilletPreview"), "the live preview is drawn"
    assert scene_nodes("EulerFilletPreviewTeeth")
    assert "degree 4" in corner_items()[0].text()
    assert doc.UndoCount == undo_before and not euler_objects(doc, "EulerFillet")
    press("OK")
    assert not FreeCADGui.Control.activeDialog()
    assert not scene_nodes("EulerFilletPreview"), "the preview is removed"
    fillet, = euler_objects(doc, "EulerFillet")
    comb, = euler_objects(doc, "CurvatureComb")
    assert fillet.Method == "Bezier" and fillet.SizeMode == "EdgeFraction"
    assert fillet.Size == pytest.approx(1 / 3, abs=1e-4)
    assert list(fillet.Degrees) == [4] * 6
    assert fillet.Shape.isClosed() and len(fillet.Shape.Edges) == 18
    assert comb.Source[0] is fillet
    assert CombDrawing.from_shape(comb.Shape).tooth_count > 100
    assert hexagon.ViewObject.Visibility is False
    assert type(fillet.ViewObject.Proxy).__name__ == "ViewProviderEulerFillet"
    assert type(comb.ViewObject.Proxy).__name__ == "ViewProviderCurvatureComb"
    assert doc.UndoCount == undo_before + 1
    doc.undo()
    process_events()
    assert not euler_objects(doc, "EulerFillet") and not euler_objects(doc, "CurvatureComb")
    assert hexagon.ViewObject.Visibility is True
    doc.redo()
    process_events()
    fillet, = euler_objects(doc, "EulerFillet")
    assert list(fillet.Degrees) == [4] * 6
    assert hexagon.ViewObject.Visibility is False


def test_cancel_leaves_document_unchanged(doc, hexagon):
    select(hexagon)
    before = document_state(doc)
    assert run_command("EulerFillet_BSpline")
    set_combo("sizeModeCombo", "Setback")
    set_length("2.5 mm")
    set_combo("methodCombo", "Bezier")
    assert scene_nodes("EulerFilletPreview")
    press("Cancel")
    assert not FreeCADGui.Control.activeDialog()
    assert not scene_nodes("EulerFilletPreview")
    assert document_state(doc) == before


def test_bspline_pentagram_and_units(doc, pentagram):
    select(pentagram)
    assert run_command("EulerFillet_BSpline")
    assert widget("methodCombo", QtGui.QComboBox).currentData() == "BSpline"
    set_combo("sizeModeCombo", "Setback")
    set_length("0.1 cm")
    assert widget("sizeLength").property("rawValue") == pytest.approx(1.0)
    assert "cubic" in widget("resultLabel", QtGui.QLabel).text()
    widget("combCheck", QtGui.QCheckBox).setChecked(False)
    press("OK")
    fillet, = euler_objects(doc, "EulerFillet")
    assert not euler_objects(doc, "CurvatureComb")
    assert fillet.Method == "BSpline" and fillet.Size == pytest.approx(1.0)
    assert list(fillet.Degrees) == [3] * 10


def test_selected_vertices_preselect_corners(doc, hexagon):
    select(hexagon, ["Vertex1", "Vertex4"])
    assert run_command("EulerFillet_Bezier")
    picked = checked_corners()
    assert len(picked) == 2
    press("OK")
    fillet, = euler_objects(doc, "EulerFillet")
    assert sorted(fillet.RoundedCorners) == picked
    points = [tuple(hexagon.Shape.getElement(n).Point) for n in ("Vertex1", "Vertex4")]
    import numpy as np
    from freecad_euler.app.profile import read_profile
    poly = read_profile(hexagon).wires[0]
    for vertex, point in zip(sorted(picked), sorted(points, key=lambda p: 0)):
        pass
    assert all(np.min(np.linalg.norm(poly.points - np.array(p)[:2], axis=1)) < 1e-9 for p in points)
    assert {int(np.argmin(np.linalg.norm(poly.points - np.array(p)[:2], axis=1))) for p in points} \
        == set(picked)


def test_corner_list_and_error_in_panel(doc, hexagon):
    select(hexagon)
    assert run_command("EulerFillet_Bezier")
    set_combo("sizeModeCombo", "Setback")
    set_length("9 mm")           # more than half of a 10 mm edge
    error = widget("errorLabel", QtGui.QLabel)
    assert error.isVisible() and error.text()
    assert "Traceback" not in error.text()
    assert not scene_nodes("EulerFilletPreview")
    press("OK")                   # refused: the panel stays open, nothing is made
    assert FreeCADGui.Control.activeDialog()
    assert not euler_objects(doc, "EulerFillet")
    set_length("2 mm")
    assert not widget("errorLabel", QtGui.QLabel).isVisible()
    set_corners([0, 2])
    press("OK")
    fillet, = euler_objects(doc, "EulerFillet")
    assert list(fillet.RoundedCorners) == [0, 2] and list(fillet.Corners) == [0, 2]


def test_open_polyline_lists_only_its_corners(doc):
    sketch = polyline_sketch(doc, regular_polygon(6)[:4], closed=False, name="Open")
    select(sketch)
    assert run_command("EulerFillet_Bezier")
    assert checked_corners() == [1, 2], "the two end points are no corners"
    press("OK")
    fillet, = euler_objects(doc, "EulerFillet")
    assert list(fillet.RoundedCorners) == [1, 2]
    assert not fillet.Shape.isClosed()


def test_draft_wire_base(doc):
    import Draft

    wire = Draft.make_wire(regular_polygon(5, radius=20.0), closed=True)
    doc.recompute()
    select(wire)
    assert run_command("EulerFillet_BSpline")
    set_combo("sizeModeCombo", "MinRadius")
    set_length("3 mm")
    press("OK")
    fillet, = euler_objects(doc, "EulerFillet")
    assert fillet.Base[0] is wire and fillet.SizeMode == "MinRadius"
    assert all(k == pytest.approx(1 / 3.0, rel=1e-6) for k in fillet.MaxCurvature)
    assert wire.ViewObject.Visibility is False


def test_in_sketch_edit_mode_blocks_a_second_floating_panel(doc):
    sketch = polyline_sketch(doc, regular_polygon(6), name="Hexagon")
    FreeCADGui.ActiveDocument.setEdit(sketch.Name)
    process_events(0.1)
    assert run_command("EulerFillet_InSketch")
    assert task_form() is not None
    assert not FreeCADGui.Command.get("EulerFillet_InSketch").isActive()
    press("Cancel")
    assert no_task_form()
    assert FreeCADGui.Command.get("EulerFillet_InSketch").isActive()
    FreeCADGui.ActiveDocument.resetEdit()
    process_events()


def test_corner_list_shows_coordinates_at_the_display_precision(doc, pentagram):
    import re

    decimals = FreeCAD.ParamGet("User parameter:BaseApp/Preferences/Units").GetInt("Decimals", 2)
    select(pentagram)
    assert run_command("EulerFillet_Bezier")
    number = rf"-?\d+\.\d{{{decimals}}}" if decimals else r"-?\d+"
    texts = [item.text() for item in corner_items()]
    assert len(texts) == 10
    for text in texts:
        assert re.match(rf"Vertex \d+  \({number}, {number}\)", text), text
        assert not re.search(r"[(\s]-0(\.0*)?[,)]", text), f"negative zero in {text!r}"
    tip = f"({0:.{decimals}f}, {10:.{decimals}f})"
    assert any(tip in text for text in texts), "the tip on the y axis, without float noise"
    press("Cancel")


def test_tangent_joints_are_listed_but_not_selectable(doc):
    """A slot with a V notch: its four line-arc joints are tangent (listed, disabled,
    unchecked), its three notch corners are rounded; all selectable checked = all corners."""
    import math

    import Part
    import Sketcher
    from PySide import QtCore

    V = FreeCAD.Vector

    def arc(cx, start, end):
        return Part.ArcOfCircle(Part.Circle(V(cx, 0, 0), V(0, 0, 1), 5.0), start, end)

    geometry = [Part.LineSegment(V(20, 5, 0), V(0, 5, 0)), arc(0, math.pi / 2, 3 * math.pi / 2),
                Part.LineSegment(V(0, -5, 0), V(8, -5, 0)), Part.LineSegment(V(8, -5, 0), V(10, -2, 0)),
                Part.LineSegment(V(10, -2, 0), V(12, -5, 0)), Part.LineSegment(V(12, -5, 0), V(20, -5, 0)),
                arc(20, -math.pi / 2, math.pi / 2)]
    sketch = doc.addObject("Sketcher::SketchObject", "Slot")
    sketch.addGeometry(geometry, False)
    sketch.addConstraint([Sketcher.Constraint("Tangent" if {i, (i + 1) % 7} & {1, 6} else "Coincident",
                                              i, 2, (i + 1) % 7, 1) for i in range(7)])
    doc.recompute()
    select(sketch)
    assert run_command("EulerFillet_Bezier")
    items = corner_items()
    assert len(items) == 7
    tangent = [item for item in items if not item.flags() & QtCore.Qt.ItemIsEnabled]
    assert len(tangent) == 4 and all("tangent joint" in item.text() for item in tangent)
    assert len(checked_corners()) == 3
    press("OK")
    fillet, = euler_objects(doc, "EulerFillet")
    assert len(fillet.RoundedCorners) == 3 and len(fillet.SkippedCorners) == 4
    assert list(fillet.Corners) == []


def test_in_sketch_fillet_of_a_half_disc(doc):
    """The in-sketch command on a line and a half circle: the preview and OK round both
    line-arc corners, the arc stays an arc of its circle, the sketch solves."""
    import math

    import Part
    import Sketcher

    V = FreeCAD.Vector
    sketch = doc.addObject("Sketcher::SketchObject", "HalfDisc")
    sketch.addGeometry([Part.LineSegment(V(-5, 0, 0), V(5, 0, 0)),
                        Part.ArcOfCircle(Part.Circle(V(0, 0, 0), V(0, 0, 1), 5.0), 0.0, math.pi)], False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", 0, 2, 1, 1), Sketcher.Constraint("Coincident", 1, 2, 0, 1)])
    doc.recompute()
    select(sketch)
    assert run_command("EulerFillet_InSketch")
    assert checked_corners() == [0, 1]
    set_combo("sizeModeCombo", "Setback")
    set_length("1 mm")
    assert scene_nodes("EulerFilletPreview")
    press("OK")
    assert not FreeCADGui.Control.activeDialog()
    normal = [g for i, g in enumerate(sketch.Geometry) if not sketch.getConstruction(i)]
    assert sum(isinstance(g, Part.BSplineCurve) for g in normal) == 2
    arcs = [g for g in normal if isinstance(g, Part.ArcOfCircle)]
    assert len(arcs) == 1 and arcs[0].Radius == pytest.approx(5.0) and arcs[0].Center.Length < 1e-9
    assert sketch.solve() == 0 and sketch.Shape.isClosed()
