"""Undo/redo through the GUI's own commands, save and reopen, use by Part features."""
import os

import pytest

import FreeCAD
import FreeCADGui
import Part
from PySide import QtGui

import freecad_euler
from gui_helpers import (euler_objects, main_window, polyline_sketch, press, process_events,
                         regular_polygon, reopen_in_fresh_gui, run_command, scene_nodes, select, set_fraction,
                         task_form, widget)


def trigger(action):
    """Press an action's key once it is enabled, as a person waits for the menu item:
    FreeCAD updates the actions' enabled state from a timer (later on 1.1 than on 0.20)."""
    for _ in range(100):
        if action.isEnabled():
            break
        process_events(0.02)
    assert action.isEnabled(), action.objectName()
    action.trigger()


def test_ctrl_z_ctrl_y_undo_and_redo_every_command(doc, hexagon):
    undo = next(a for a in main_window().findChildren(QtGui.QAction) if a.objectName() == "Std_Undo")
    redo = next(a for a in main_window().findChildren(QtGui.QAction) if a.objectName() == "Std_Redo")
    # Ctrl+Z, and the platform's redo key (Ctrl+Y; Ctrl+Shift+Z on Linux desktops)
    assert undo.shortcut() == QtGui.QKeySequence(QtGui.QKeySequence.Undo)
    assert redo.shortcut() == QtGui.QKeySequence(QtGui.QKeySequence.Redo)
    states = []
    select(hexagon)
    run_command("EulerFillet_BSpline")
    press("OK")
    states.append(len(doc.Objects))
    fillet, = euler_objects(doc, "EulerFillet")
    select(fillet)
    run_command("EulerFillet_Comb")
    states.append(len(doc.Objects))
    sketch = polyline_sketch(doc, regular_polygon(5), name="Pentagon")
    count_with_pentagon = len(doc.Objects)
    select(sketch)
    run_command("EulerFillet_InSketch")
    press("OK")
    assert any("BSpline" in type(g).__name__ for g in sketch.Geometry)
    trigger(undo)                      # what Ctrl+Z does
    process_events()
    assert not any("BSpline" in type(g).__name__ for g in sketch.Geometry)
    trigger(redo)                      # what Ctrl+Y does
    process_events()
    assert any("BSpline" in type(g).__name__ for g in sketch.Geometry)
    trigger(undo)
    process_events()
    assert len(doc.Objects) == count_with_pentagon
    trigger(undo)                      # the comb command
    process_events()
    assert len(euler_objects(doc, "CurvatureComb")) == 1
    trigger(undo)                      # the fillet command
    process_events()
    assert not euler_objects(doc, "EulerFillet") and not euler_objects(doc, "CurvatureComb")
    assert hexagon.ViewObject.Visibility is True
    trigger(redo)
    trigger(redo)
    process_events()
    assert len(euler_objects(doc, "EulerFillet")) == 1
    assert len(euler_objects(doc, "CurvatureComb")) == 2


def test_saved_document_reopens_with_view_providers(doc, hexagon, tmp_path):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=1 / 3)
    doc.recompute()
    path = str(tmp_path / "reopen.FCStd")
    doc.saveAs(path)
    name, fillet_name = doc.Name, fillet.Name
    FreeCAD.closeDocument(name)
    process_events()
    reopened = FreeCAD.openDocument(path)
    FreeCADGui.ActiveDocument = FreeCADGui.getDocument(reopened.Name)
    process_events(0.1)
    try:
        fillet = reopened.getObject(fillet_name)
        comb, = euler_objects(reopened, "CurvatureComb")
        assert type(fillet.ViewObject.Proxy).__name__ == "ViewProviderEulerFillet"
        assert type(comb.ViewObject.Proxy).__name__ == "ViewProviderCurvatureComb"
        assert os.path.isfile(fillet.ViewObject.Proxy.getIcon())
        assert comb.ViewObject.Overlay is True
        assert scene_nodes("EulerCombTeeth") and len(scene_nodes("EulerCombExtrema")) == 1
        assert fillet.ViewObject.Proxy.claimChildren()[0].Name == "Hexagon"
        assert fillet.ViewObject.Proxy.doubleClicked(fillet.ViewObject)
        process_events()
        assert task_form() is not None
        assert widget("sizeFraction", QtGui.QDoubleSpinBox).value() == pytest.approx(1 / 3, abs=1e-4)
        press("Cancel")
        assert FreeCADGui.ActiveDocument.getInEdit() is None
    finally:
        FreeCAD.closeDocument(reopened.Name)
        FreeCAD.newDocument(name)      # the fixture closes a document of this name


def test_fillet_feeds_part_features(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=1 / 3, comb=False)
    extrusion = doc.addObject("Part::Extrusion", "Extrude")
    extrusion.Base = fillet
    extrusion.DirMode = "Custom"
    extrusion.Dir = FreeCAD.Vector(0, 0, 1)
    extrusion.LengthFwd = 5.0
    extrusion.Solid = True
    doc.recompute()
    solid = extrusion.Shape
    assert solid.isValid() and len(solid.Solids) == 1
    assert solid.Volume > 0
    face = doc.addObject("Part::Face", "Face")
    face.Sources = [fillet]
    doc.recompute()
    assert face.Shape.isValid() and face.Shape.Area == pytest.approx(solid.Volume / 5.0, rel=1e-6)


def test_fillet_feeds_a_partdesign_pad(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=1 / 3, comb=False)
    body = doc.addObject("PartDesign::Body", "Body")
    binder = body.newObject("PartDesign::SubShapeBinder", "FilletBinder")
    binder.Support = [(fillet, ("",))]
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = binder
    pad.Length = 4.0
    doc.recompute()
    assert pad.isValid() and pad.Shape.isValid() and len(pad.Shape.Solids) == 1
    face = Part.Face(fillet.Shape)
    assert pad.Shape.Volume == pytest.approx(4.0 * face.Area, rel=1e-6)


REOPEN_BODY = """
for obj in doc.Objects:
    proxy = getattr(obj.ViewObject, "Proxy", None)
    result[obj.Name] = type(proxy).__name__ if proxy is not None else None
result["workbench_loaded"] = "freecad_euler.gui.commands" in sys.modules
"""


def test_saved_document_opens_in_a_fresh_gui_session(doc, hexagon, tmp_path):
    """A new FreeCAD GUI restores the view providers without the workbench being activated."""
    freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=1 / 3)
    line_a = doc.addObject("Part::Feature", "LineA")
    line_a.Shape = Part.LineSegment(FreeCAD.Vector(-10, 0, 0), FreeCAD.Vector(0, 0, 0)).toShape()
    line_b = doc.addObject("Part::Feature", "LineB")
    line_b.Shape = Part.LineSegment(FreeCAD.Vector(8, 6, 3), FreeCAD.Vector(8, 16, 5)).toShape()
    freecad_euler.make_blend((line_a, "Edge1"), (line_b, "Edge1"))
    doc.recompute()
    path = tmp_path / "fresh.FCStd"
    doc.saveAs(str(path))
    result = reopen_in_fresh_gui(path, REOPEN_BODY, tmp_path, timeout=120)
    assert "error" not in result, result
    assert result["EulerFillet"] == "ViewProviderEulerFillet"
    assert result["CurvatureComb"] == "ViewProviderCurvatureComb"
    assert result["EulerBlend"] == "ViewProviderEulerBlend"
    assert result["workbench_loaded"] is False
