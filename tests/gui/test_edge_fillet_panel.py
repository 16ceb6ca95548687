"""The edge fillet command and its task panel, as a person uses them: edges picked in the 3D view,
live preview, units, OK in one undo step with the command echoed, Cancel, a refusal shown in the
panel, edit by double click (edges removed and added), a PartDesign Body; the continuity check and
the zebra view on the result, side by side with PartDesign's fillet, with screenshots."""
import FreeCAD
import FreeCADGui
import Part
from PySide import QtGui

import freecad_euler
from gui_helpers import (document_state, euler_objects, no_task_form, press, process_events, run_command, scene_nodes,
                         select, set_combo, task_form, widget)
from pad_helpers import partdesign_filleted_box
from test_pad_panel import PREVIEW_WAIT, echoed, set_quantity
from test_panel_forms import check_form
from test_zebra import FRONT_ABOVE, close_panel, dark_and_light, shoot

V = FreeCAD.Vector


def box(doc, name="Box", size=(30.0, 20.0, 10.0)):
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = Part.makeBox(*size)
    doc.recompute()
    return obj


def edges_where(obj, test):
    return [f"Edge{k + 1}" for k, e in enumerate(obj.Shape.Edges) if test(e.BoundBox)]


def test_command_preview_and_ok_in_one_undo_step(doc, monkeypatch):
    base = box(doc)
    picked = edges_where(base, lambda b: b.ZMin > 9.9 or b.ZLength > 9.9)        # top and vertical: 4 corners
    select(base, picked)
    undo_before = doc.UndoCount
    lines = echoed(monkeypatch)
    assert run_command("EulerFillet_EdgeFillet")
    form = task_form()
    assert form is not None and form.windowTitle() == "Edge fillet"
    assert widget("edgeList", QtGui.QListWidget).count() == 8
    set_quantity("sizeSpin", "0.3 cm")
    set_combo("methodCombo", "BSpline")
    process_events(PREVIEW_WAIT)
    result = widget("resultLabel", QtGui.QLabel).text()
    assert "valid G2 solid" in result and "4 corner patches" in result
    assert scene_nodes("EulerFilletPreview")
    check_form(form, "edge_fillet", "edge_fillet_panel")
    press("OK")
    fillet, = euler_objects(doc, "EulerEdgeFillet")
    assert (fillet.Size.Value, fillet.Method, fillet.CornerPatches) == (3.0, "BSpline", 4)
    assert type(fillet.ViewObject.Proxy).__name__ == "ViewProviderEulerEdgeFillet"
    assert not base.ViewObject.Visibility
    assert any(line.startswith("freecad_euler.make_edge_fillet(") and "size=3.0" in line for line in lines)
    assert doc.UndoCount == undo_before + 1 and doc.UndoNames[0] == "Edge fillet"
    assert not scene_nodes("EulerFilletPreview")
    doc.undo()
    assert not euler_objects(doc, "EulerEdgeFillet")


def test_refusal_in_the_panel_and_cancel(doc):
    base = box(doc, size=(30.0, 4.0, 10.0))
    select(base, edges_where(base, lambda b: b.XLength > 29.0)[:1])
    before = document_state(doc)
    assert run_command("EulerFillet_EdgeFillet")
    set_quantity("sizeSpin", "5 mm")                 # wider than the 4 mm face
    error = widget("errorLabel", QtGui.QLabel)
    assert error.isVisible() and "does not fit" in error.text()
    press("OK")                                      # refused: the panel stays open, nothing changes
    assert task_form() is not None and document_state(doc) == before
    set_quantity("sizeSpin", "1 mm")
    assert not error.isVisible()
    press("Cancel")
    assert document_state(doc) == before and not scene_nodes("EulerFilletPreview")


def test_edit_removes_and_adds_edges(doc):
    base = box(doc)
    vertical = edges_where(base, lambda b: b.ZLength > 9.9)
    fillet = freecad_euler.make_edge_fillet(base, vertical[:2], size=2.0)
    doc.recompute()
    assert fillet.ViewObject.Proxy.doubleClicked(fillet.ViewObject)
    process_events(PREVIEW_WAIT)
    listed = widget("edgeList", QtGui.QListWidget)
    listed.item(0).setSelected(True)
    widget("removeButton", QtGui.QPushButton).click()
    select(base, vertical[2:])
    widget("addButton", QtGui.QPushButton).click()
    process_events(PREVIEW_WAIT)
    assert [listed.item(k).text() for k in range(listed.count())] == vertical[1:]
    press("OK")
    assert list(fillet.Base[1]) == vertical[1:] and FreeCADGui.ActiveDocument.getInEdit() is None
    assert "Invalid" not in fillet.State and fillet.Shape.isValid()


def test_in_a_body_the_fillet_is_the_tip(doc):
    body = doc.addObject("PartDesign::Body", "Body")
    tip = doc.addObject("PartDesign::AdditiveBox", "Box")
    body.addObject(tip)
    tip.Length, tip.Width, tip.Height = 20, 10, 5
    doc.recompute()
    select(tip, edges_where(tip, lambda b: b.ZLength > 4.9)[:1])
    assert run_command("EulerFillet_EdgeFillet")
    set_quantity("sizeSpin", "2 mm")
    press("OK")
    fillet, = euler_objects(doc, "EulerEdgeFillet")
    assert fillet.TypeId == "PartDesign::FeaturePython" and body.Tip == fillet


def test_continuity_and_zebra_on_the_result(doc):
    """Every edge of the box rounded by the edge fillet is G2 (the corner patches too); on
    PartDesign's fillet of the same box the stripes kink at the fillet boundaries (G1)."""
    base = box(doc, size=(20.0, 20.0, 20.0))
    euler = freecad_euler.make_edge_fillet(base, [f"Edge{k}" for k in range(1, 13)], size=3.0)
    body, partdesign = partdesign_filleted_box(doc, radius=3.0, size=20.0)
    body.Placement = FreeCAD.Placement(V(40, 0, 0), FreeCAD.Rotation())
    doc.recompute()
    select(euler)
    assert run_command("EulerFillet_Continuity")
    table = widget("continuityTable", QtGui.QTableWidget)
    assert table.rowCount() == len(euler.Shape.Edges) == 108
    assert {table.item(row, 1).text() for row in range(table.rowCount())} == {"G2"}
    shoot("continuity_euler_edge_fillet.png", [euler], FRONT_ABOVE)
    close_panel()
    assert no_task_form()
    select(euler)
    FreeCADGui.Selection.addSelection(partdesign)
    assert run_command("EulerFillet_Zebra")
    corner = FreeCAD.Rotation(V(1, 1, 0), 55) * FreeCAD.Rotation(V(0, 0, 1), 45)
    for name, obj in (("zebra_euler_edge_fillet.png", euler), ("zebra_partdesign_box_fillet.png", partdesign)):
        dark, light = dark_and_light(shoot(name, [obj], corner))
        assert dark > 3000 and light > 3000
    select(euler)
    FreeCADGui.Selection.addSelection(partdesign)
    run_command("EulerFillet_Zebra")
    assert not scene_nodes("EulerFillet_Zebra")


def test_deleting_the_fillet_shows_its_base_again(doc):
    """Like Part's fillet: the base is hidden by the edge fillet and shown again when the
    fillet is deleted (Std_Delete, as a user deletes it)."""
    base = box(doc)
    fillet = freecad_euler.make_edge_fillet(base, ["Edge1"], size=2.0)
    doc.recompute()
    assert not base.ViewObject.Visibility
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(fillet)
    FreeCADGui.runCommand("Std_Delete")
    process_events()
    assert not euler_objects(doc, "EulerEdgeFillet") and base.ViewObject.Visibility
