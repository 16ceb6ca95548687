"""The Euler blend command and its task panel."""
import math

import FreeCAD
import FreeCADGui
import Part
from PySide import QtGui

from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE
from freecad_euler.core.methods import METHODS

from gui_helpers import (V, document_state, euler_objects, press, process_events, run_command,
                         scene_nodes, select, set_combo, task_form, widget)
from helpers import skew_lines, unit  # noqa: F401  (skew_lines: a fixture)


def pick(a, b):
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(a.Document.Name, a.Name, "Edge1")
    FreeCADGui.Selection.addSelection(b.Document.Name, b.Name, "Edge1")
    process_events()


def test_blend_command_ok(doc, skew_lines):
    a, b = skew_lines
    select(a)
    assert not FreeCADGui.Command.get("EulerFillet_Blend").isActive(), "one edge is not enough"
    pick(a, b)
    undo_before = doc.UndoCount
    assert run_command("EulerFillet_Blend")
    assert widget("resultLabel", QtGui.QLabel).text().startswith("G1: Degree ")
    assert scene_nodes("EulerFilletPreview")
    set_combo("methodCombo", "BSpline")
    press("OK")
    blend, = euler_objects(doc, "EulerBlend")
    assert blend.Method == "BSpline" and blend.Degree == 3
    assert type(blend.ViewObject.Proxy).__name__ == "ViewProviderEulerBlend"
    assert len(euler_objects(doc, "CurvatureComb")) == 1
    edge, = blend.Shape.Edges
    first, last = edge.ParameterRange
    assert (edge.valueAt(first) - V(0, 0, 0)).Length < 1e-9
    assert (edge.valueAt(last) - V(8, 6, 3)).Length < 1e-9
    assert unit(edge.derivative1At(first)).getAngle(V(1, 0, 0)) < 1e-7
    assert unit(edge.derivative1At(last)).getAngle(unit(V(0, 10, 2))) < 1e-7
    assert doc.UndoCount == undo_before + 1
    doc.undo()
    assert not euler_objects(doc, "EulerBlend")


def test_blend_cancel_and_error(doc, skew_lines):
    a, b = skew_lines
    pick(a, b)
    before = document_state(doc)
    assert run_command("EulerFillet_Blend")
    spin = widget("maxPolygonSizeSpin", QtGui.QSpinBox)
    assert (spin.minimum(), spin.maximum(), spin.value()) == (FIRST_POLYGON_SIZE, MAX_POLYGON_SIZE,
                                                             DEFAULT_MAX_POLYGON_SIZE)
    combo = widget("methodCombo", QtGui.QComboBox)
    assert [(combo.itemData(i), combo.itemText(i)) for i in range(combo.count())] == \
        [(m.value, m.label) for m in METHODS]
    spin.setValue(4)
    widget("reverseACheck", QtGui.QCheckBox).setChecked(True)
    process_events()
    press("Cancel")
    assert document_state(doc) == before
    assert not scene_nodes("EulerFilletPreview")


def test_blend_edit_by_double_click(doc, skew_lines):
    import freecad_euler

    a, b = skew_lines
    blend = freecad_euler.make_blend((a, "Edge1"), (b, "Edge1"))
    doc.recompute()
    assert blend.ViewObject.Proxy.doubleClicked(blend.ViewObject)
    process_events()
    assert task_form() is not None
    set_combo("methodCombo", "BSpline")
    press("OK")
    assert blend.Method == "BSpline" and blend.Degree == 3
    assert FreeCADGui.ActiveDocument.getInEdit() is None
    menu = QtGui.QMenu()               # the tree's context menu edits it too
    blend.ViewObject.Proxy.setupContextMenu(blend.ViewObject, menu)
    action, = [a for a in menu.actions() if a.text() == "Edit Euler blend"]
    action.trigger()
    process_events()
    assert task_form() is not None
    press("Cancel")
    assert FreeCADGui.ActiveDocument.getInEdit() is None and blend.Method == "BSpline"


def arc(doc, centre, radius, start_deg, end_deg, name):
    feature = doc.addObject("Part::Feature", name)
    circle = Part.Circle(centre, V(0, 0, 1), radius)
    feature.Shape = Part.ArcOfCircle(circle, math.radians(start_deg), math.radians(end_deg)).toShape()
    return feature


def test_blend_panel_g2(doc, monkeypatch):
    lines = []
    original = FreeCADGui.doCommand
    monkeypatch.setattr(FreeCADGui, "doCommand", lambda line: (lines.append(line), original(line)))
    a = arc(doc, V(0, 0, 0), 10.0, -60.0, 0.0, "ArcA")
    b = arc(doc, V(6, 14, 0), 4.0, 0.0, 90.0, "ArcB")
    doc.recompute()
    pick(a, b)
    assert run_command("EulerFillet_Blend")
    combo = widget("continuityCombo", QtGui.QComboBox)
    assert [combo.itemData(i) for i in range(combo.count())] == ["G1", "G2"]
    assert combo.itemData(combo.currentIndex()) == "G1"
    set_combo("continuityCombo", "G2")
    assert widget("resultLabel", QtGui.QLabel).text().startswith("G2: Degree ")
    press("OK")
    blend, = euler_objects(doc, "EulerBlend")
    assert blend.Continuity == "G2"
    assert any(line.startswith("freecad_euler.make_blend(") and 'continuity="G2"' in line for line in lines)
    edge, = blend.Shape.Edges
    first = edge.FirstParameter
    assert abs(edge.Curve.curvature(first) - 0.1) * 14.0 < 1e-7
