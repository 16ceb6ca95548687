"""The rounded pad command and its task panel: live preview, units, OK in one undo step with the
command echoed to the console, Cancel, errors in the panel, edit by double click, a PartDesign
Body, save and reopen."""
import os

import FreeCAD
import FreeCADGui
from PySide import QtGui

from gui_helpers import (document_state, euler_objects, press, process_events, run_command, scene_nodes,
                         select, set_combo, task_form, widget)
from pad_helpers import rounded_rectangle, slot_sketch

PREVIEW_WAIT = 2.0      # s: the preview is computed a moment after the last change


def set_quantity(name, text):
    """Type a quantity (units allowed) into one of the panel's length fields."""
    edit = widget(name).findChild(QtGui.QLineEdit)
    edit.selectAll()
    edit.setText(text)
    process_events(PREVIEW_WAIT)


def echoed(monkeypatch):
    lines = []
    original = FreeCADGui.doCommand
    monkeypatch.setattr(FreeCADGui, "doCommand", lambda line: (lines.append(line), original(line)))
    return lines


def test_pad_command_ok_is_one_undo_step(doc, monkeypatch):
    outline = rounded_rectangle(doc)
    doc.recompute()
    select(outline)
    undo_before = doc.UndoCount
    lines = echoed(monkeypatch)
    assert run_command("EulerFillet_Pad")
    form = task_form()
    assert form is not None and form.windowTitle() == "Rounded pad"
    process_events(PREVIEW_WAIT)
    assert "valid G2 solid" in widget("resultLabel", QtGui.QLabel).text()
    assert scene_nodes("EulerFilletPreview")
    set_quantity("lengthSpin", "1 cm")
    set_quantity("topSpin", "2 mm")
    set_quantity("bottomSpin", "0.04 in")
    set_combo("methodCombo", "BSpline")
    process_events(PREVIEW_WAIT)
    assert "valid G2 solid" in widget("resultLabel", QtGui.QLabel).text()
    press("OK")
    pad, = euler_objects(doc, "EulerPad")
    assert (pad.Length.Value, pad.Top.Value, pad.Method) == (10.0, 2.0, "BSpline")
    assert abs(pad.Bottom.Value - 1.016) < 1e-12
    assert type(pad.ViewObject.Proxy).__name__ == "ViewProviderEulerPad"
    assert not outline.ViewObject.Visibility            # the profile is hidden, as PartDesign does
    assert any(line.startswith("freecad_euler.make_rounded_pad(") and "length=10.0" in line for line in lines)
    assert doc.UndoCount == undo_before + 1 and doc.UndoNames[0] == "Rounded pad"
    assert not scene_nodes("EulerFilletPreview")
    doc.undo()
    assert not euler_objects(doc, "EulerPad")


def test_cancel_and_errors_leave_the_document(doc):
    slot = slot_sketch(doc)
    select(slot)
    before = document_state(doc)
    assert run_command("EulerFillet_Pad")
    set_quantity("lengthSpin", "20 mm")
    set_quantity("topSpin", "9 mm")             # wider than the slot's arcs (radius 8) allow
    error = widget("errorLabel", QtGui.QLabel)
    assert error.isVisible() and "does not fit" in error.text()
    press("OK")                                  # refused: the panel stays open, nothing changes
    assert task_form() is not None and document_state(doc) == before
    set_quantity("topSpin", "2 mm")
    assert not error.isVisible()
    press("Cancel")
    assert document_state(doc) == before and not scene_nodes("EulerFilletPreview")


def test_edit_by_double_click_and_reopen(doc, tmp_path):
    import freecad_euler

    outline = rounded_rectangle(doc)
    pad = freecad_euler.make_rounded_pad(outline, length=10.0, top=2.0)
    doc.recompute()
    assert pad.ViewObject.Proxy.doubleClicked(pad.ViewObject)
    process_events(PREVIEW_WAIT)
    assert task_form() is not None
    set_quantity("topDownSpin", "2.5 mm")
    press("OK")
    assert (pad.Top.Value, pad.TopDown.Value) == (2.0, 2.5) and FreeCADGui.ActiveDocument.getInEdit() is None
    path = os.path.join(str(tmp_path), "pad.FCStd")
    doc.saveAs(path)
    copy = os.path.join(str(tmp_path), "copy.FCStd")
    import shutil

    shutil.copy(path, copy)
    again = FreeCAD.openDocument(copy)
    try:
        reopened = again.getObject(pad.Name)
        assert type(reopened.ViewObject.Proxy).__name__ == "ViewProviderEulerPad"
        assert reopened.ViewObject.Proxy.getIcon().endswith("EulerFillet_PadFeature.svg")
    finally:
        FreeCAD.closeDocument(again.Name)


def test_pad_in_the_active_body(doc, monkeypatch):
    body = doc.addObject("PartDesign::Body", "Body")
    FreeCADGui.ActiveDocument.ActiveView.setActiveObject("pdbody", body)
    outline = rounded_rectangle(doc)
    doc.recompute()
    select(outline)
    lines = echoed(monkeypatch)
    assert run_command("EulerFillet_Pad")
    set_quantity("lengthSpin", "6 mm")
    set_quantity("topSpin", "1.5 mm")
    press("OK")
    pad, = euler_objects(doc, "EulerPad")
    assert pad.TypeId == "PartDesign::FeatureAdditivePython" and body.Tip == pad
    assert any("container=App.ActiveDocument.getObject(\"Body\")" in line for line in lines)


def test_deleting_the_pad_shows_its_profile_again(doc):
    """The profile is hidden by the rounded pad (as PartDesign hides a padded sketch) and
    shown again when the pad is deleted (Std_Delete)."""
    import freecad_euler

    outline = rounded_rectangle(doc)
    pad = freecad_euler.make_rounded_pad(outline, length=10.0, top=2.0)
    doc.recompute()
    assert not outline.ViewObject.Visibility
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(pad)
    FreeCADGui.runCommand("Std_Delete")
    process_events()
    assert not euler_objects(doc, "EulerPad") and outline.ViewObject.Visibility
