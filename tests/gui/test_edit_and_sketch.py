"""Editing a fillet from the tree, fillets written into sketches, deleting, errors."""
import pytest

import FreeCAD
import FreeCADGui
import Part
from PySide import QtGui

import freecad_euler
from freecad_euler.gui import messages
from gui_helpers import (V, checked_corners, double_click_tree, document_state, euler_objects,
                         no_task_form, pentagram_outline, press, process_events, run_command, scene_nodes,
                         select, set_combo, set_fraction, set_length, task_form, widget)


def bspline_count(sketch):
    return sum(isinstance(g, Part.BSplineCurve) for g in sketch.Geometry)


def test_double_click_reopens_panel_and_ok_updates_in_one_step(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.25)
    comb, = euler_objects(doc, "CurvatureComb")
    doc.recompute()
    teeth_before = comb.Shape.exportBrepToString()
    undo_before = doc.UndoCount
    from gui_helpers import show_model_tab, tree_item

    show_model_tab()
    _, item = tree_item(fillet.Label)
    assert not item.icon(0).isNull(), "the fillet has its own tree icon"
    assert item.childCount() == 1 and item.child(0).text(0) == hexagon.Label, \
        "the source sketch sits under the fillet"
    double_click_tree(fillet.Label)
    assert task_form() is not None, "double-clicking the tree row opens the panel"
    assert FreeCADGui.ActiveDocument.getInEdit() is not None
    assert widget("methodCombo", QtGui.QComboBox).currentData() == "Bezier"
    assert widget("sizeFraction", QtGui.QDoubleSpinBox).value() == pytest.approx(0.25)
    assert fillet.ViewObject.SwitchNode.whichChild.getValue() == -1, "old drawing hidden"
    set_combo("methodCombo", "BSpline")
    set_fraction(0.4)
    assert doc.UndoCount == undo_before, "nothing changes before OK"
    press("OK")
    assert not FreeCADGui.Control.activeDialog()
    assert FreeCADGui.ActiveDocument.getInEdit() is None
    assert fillet.ViewObject.SwitchNode.whichChild.getValue() != -1
    assert fillet.Method == "BSpline" and fillet.Size == pytest.approx(0.4)
    assert list(fillet.Degrees) == [3] * 6
    assert comb.Shape.exportBrepToString() != teeth_before, "the comb followed the fillet"
    assert doc.UndoCount == undo_before + 1
    doc.undo()
    doc.recompute()
    assert fillet.Method == "Bezier" and fillet.Size == pytest.approx(0.25)


def test_context_menu_edit_opens_the_panel(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.25, comb=False)
    doc.recompute()
    menu = QtGui.QMenu()
    fillet.ViewObject.Proxy.setupContextMenu(fillet.ViewObject, menu)
    action, = [a for a in menu.actions() if a.text() == "Edit Euler fillet"]
    action.trigger()
    process_events()
    assert task_form() is not None
    press("Cancel")
    assert FreeCADGui.ActiveDocument.getInEdit() is None


def test_edit_cancel_leaves_document_unchanged(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.25)
    doc.recompute()
    before = document_state(doc)
    FreeCADGui.ActiveDocument.setEdit(fillet.Name, 0)
    process_events()
    set_combo("sizeModeCombo", "Deviation")
    set_length("1 mm")
    widget("combCheck", QtGui.QCheckBox).setChecked(False)
    press("Cancel")
    assert FreeCADGui.ActiveDocument.getInEdit() is None
    assert document_state(doc) == before


def test_edit_can_remove_the_comb(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.25)
    doc.recompute()
    FreeCADGui.ActiveDocument.setEdit(fillet.Name, 0)
    process_events()
    widget("combCheck", QtGui.QCheckBox).setChecked(False)
    press("OK")
    assert not euler_objects(doc, "CurvatureComb")
    doc.undo()
    assert len(euler_objects(doc, "CurvatureComb")) == 1


def test_in_sketch_command_writes_fillets_and_undoes(doc, hexagon):
    select(hexagon)
    before = [g.Content for g in hexagon.Geometry]
    undo_before = doc.UndoCount
    assert run_command("EulerFillet_InSketch")
    assert not widget("combCheck", QtGui.QCheckBox).isVisible()
    set_combo("sizeModeCombo", "EdgeFraction")
    set_fraction(1 / 3)
    assert scene_nodes("EulerFilletPreview")
    press("OK")
    assert not FreeCADGui.Control.activeDialog()
    assert bspline_count(hexagon) == 6, "one B-spline per corner: the two Euler Bezier halves joined"
    assert hexagon.Shape.isClosed() and hexagon.Shape.Wires
    assert doc.UndoCount == undo_before + 1
    doc.undo()
    doc.recompute()
    assert [g.Content for g in hexagon.Geometry] == before


def test_in_sketch_cancel(doc, hexagon):
    select(hexagon)
    before = document_state(doc)
    assert run_command("EulerFillet_InSketch")
    set_fraction(0.3)
    press("Cancel")
    assert document_state(doc) == before


def test_in_sketch_edit_mode_at_selected_vertex(doc, hexagon):
    FreeCADGui.ActiveDocument.setEdit(hexagon.Name)
    process_events(0.1)
    assert FreeCADGui.ActiveDocument.getInEdit() is not None
    assert FreeCADGui.Control.activeDialog(), "the Sketcher's own task dialog is open"
    FreeCADGui.Selection.clearSelection()
    # Sketcher numbering: Vertex3 is the end point of line 1 (= vertex 2 of the hexagon)
    FreeCADGui.Selection.addSelection(doc.Name, hexagon.Name, "Vertex3")
    process_events()
    geo, pos = hexagon.getGeoVertexIndex(2)
    corner = hexagon.getPoint(geo, pos)
    assert run_command("EulerFillet_InSketch")
    assert task_form() is not None and task_form().window().objectName() == "EulerFilletFloatingDialog"
    assert len(checked_corners()) == 1
    press("OK")
    assert no_task_form()
    assert bspline_count(hexagon) == 1, "one corner: one B-spline (its two Euler Bezier halves joined)"
    assert not any((v.Point - corner).Length < 1e-6 for v in hexagon.Shape.Vertexes), \
        "the picked corner is rounded"
    FreeCADGui.ActiveDocument.resetEdit()
    process_events()


def test_delete_shows_base_again(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.25)
    comb, = euler_objects(doc, "CurvatureComb")
    doc.recompute()
    assert hexagon.ViewObject.Visibility is False
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(fillet)
    FreeCADGui.Selection.addSelection(comb)
    FreeCADGui.runCommand("Std_Delete")
    process_events()
    assert not euler_objects(doc, "EulerFillet")
    assert hexagon.ViewObject.Visibility is True


def test_not_a_polyline_gives_a_readable_dialog(doc):
    sketch = doc.addObject("Sketcher::SketchObject", "TwoLines")
    sketch.addGeometry([Part.LineSegment(V(0, 0, 0), V(10, 0, 0)),
                        Part.LineSegment(V(0, 5, 0), V(10, 5, 0))], False)
    doc.recompute()
    select(sketch)
    assert run_command("EulerFillet_Bezier")
    box = messages.LAST_DIALOG
    assert box is not None and box.isVisible() and not box.isModal()
    assert "no corner to round" in box.text() and "Traceback" not in box.text()
    assert not FreeCADGui.Control.activeDialog()
    assert messages.close_last_dialog()
    assert not euler_objects(doc, "EulerFillet")


def test_commands_inactive_without_fitting_selection(doc, hexagon):
    FreeCADGui.Selection.clearSelection()
    process_events()
    for name in ("EulerFillet_Bezier", "EulerFillet_BSpline", "EulerFillet_InSketch",
                 "EulerFillet_Comb"):
        assert not FreeCADGui.Command.get(name).isActive(), name
    circle = doc.addObject("Part::Circle", "Circle")
    doc.recompute()
    select(circle)
    assert not FreeCADGui.Command.get("EulerFillet_Bezier").isActive()
    assert not FreeCADGui.Command.get("EulerFillet_InSketch").isActive()
    assert FreeCADGui.Command.get("EulerFillet_Comb").isActive()
    select(hexagon)
    assert FreeCADGui.Command.get("EulerFillet_Bezier").isActive()
    assert FreeCADGui.Command.get("EulerFillet_InSketch").isActive()


def test_edit_of_a_fillet_whose_base_broke_gives_a_message(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.25, comb=False)
    doc.recompute()
    corner = hexagon.Geometry[0].StartPoint
    hexagon.addGeometry(Part.LineSegment(V(0, 0, 0), corner), False)   # a branch at a corner: not a profile
    doc.recompute()
    FreeCADGui.ActiveDocument.setEdit(fillet.Name, 0)
    process_events()
    assert no_task_form() and FreeCADGui.ActiveDocument.getInEdit() is None
    box = messages.LAST_DIALOG
    assert box is not None and box.isVisible() and "edges are branched" in box.text()
    assert "Traceback" not in box.text()
    messages.close_last_dialog()


def test_in_sketch_fillets_follow_edits_in_sketcher_edit_mode(doc):
    """A rounded rectangle in Sketcher edit mode: a datum edit (as the Sketcher's datum dialog
    commits it) and a drag released (moveGeometry on 1.1, movePoint before) lay the fillets again,
    exact, in the same undo step; Ctrl+Z brings the edit back whole.  A picture of the edited
    sketch is kept in out/gui-screenshots/."""
    import os

    from freecad_euler.app import sketch_relay
    from sketch_checks import constrained_rectangle, dimension, fresh_fillet_gap, piece_lengths

    sketch = constrained_rectangle(doc, 20.0, 12.0)
    freecad_euler.fillet_sketch(sketch, size=2.4)
    doc.recompute()
    FreeCADGui.ActiveDocument.setEdit(sketch.Name)
    process_events(0.3)
    assert sketch_relay.in_edit(sketch), "the relay knows the sketch is in edit mode"
    width = dimension(sketch, "DistanceX", 20.0)
    laid = [g.Content for g in sketch.Geometry]
    doc.openTransaction("Modify sketch constraints")
    FreeCADGui.doCommand(f"App.getDocument('{doc.Name}').getObject('{sketch.Name}')"
                         f".setDatum({width}, App.Units.Quantity('23.0 mm'))")
    doc.commitTransaction()
    process_events(0.2)
    assert piece_lengths(sketch) == pytest.approx([23.0 - 4.8, 12.0 - 4.8] * 2, abs=1e-9)
    assert fresh_fillet_gap(sketch, size=2.4) == (0.0, 4)
    start = sketch.getPoint(2, 1)
    move = "moveGeometry" if hasattr(sketch, "moveGeometry") else "movePoint"
    doc.openTransaction("Delete constraint")
    sketch.delConstraint(dimension(sketch, "DistanceY", 12.0))        # the height is then free to drag
    doc.commitTransaction()
    doc.openTransaction("Drag point")
    FreeCADGui.doCommand(f"App.getDocument('{doc.Name}').getObject('{sketch.Name}')"
                         f".{move}(2, 1, App.Vector({start.x}, {start.y + 3.0}, 0), 0)")
    doc.commitTransaction()
    process_events(0.2)
    assert sketch.getPoint(2, 1).y == pytest.approx(start.y + 3.0, abs=1e-6)
    assert piece_lengths(sketch) == pytest.approx([23.0 - 4.8, 15.0 - 4.8] * 2, abs=1e-6)
    assert fresh_fillet_gap(sketch, size=2.4)[0] <= 1e-9
    out = os.path.join(os.getcwd(), "out", "gui-screenshots")
    os.makedirs(out, exist_ok=True)
    view = FreeCADGui.ActiveDocument.ActiveView
    view.viewTop()
    view.fitAll()
    process_events(0.2)
    picture = os.path.join(out, "in_sketch_fillets_edited.png")
    view.saveImage(picture, 800, 600, "White")
    assert os.path.getsize(picture) > 0
    for _ in range(3):                            # the drag, the deleted height, the datum edit
        doc.undo()
    process_events(0.2)
    doc.recompute()
    assert [g.Content for g in sketch.Geometry] == laid
    FreeCADGui.ActiveDocument.resetEdit()
    process_events(0.2)
    assert not sketch_relay.in_edit(sketch)
