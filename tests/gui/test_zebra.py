"""Zebra stripes and the continuity check on an EulerPad and on a PartDesign fillet, with
screenshots in ``out/gui-screenshots/`` (on the PartDesign fillet the stripes kink at the fillet's
boundaries, on the EulerPad they bend smoothly; the continuity check colours the first's fillet
boundaries G1 and every edge of the second G2)."""
import os

import pytest

import FreeCAD
import FreeCADGui
from PySide import QtGui

import freecad_euler
from freecad_euler.gui.continuity_view import COLORS
from gui_helpers import (document_state, main_window, no_task_form, process_events, run_command, scene_nodes, select,
                         task_form, widget)
from pad_helpers import partdesign_filleted_box, rounded_rectangle
from test_screenshots import color_mask

OUT = os.path.join(os.getcwd(), "out", "gui-screenshots")
SIZE = (900, 700)


@pytest.fixture
def two_solids(doc):
    """An EulerPad (top round 3, bottom round 1) and a PartDesign box with its top edges filleted
    (r = 3) beside it."""
    outline = rounded_rectangle(doc, "Bezier", 30.0, 20.0, 6.0)
    pad = freecad_euler.make_rounded_pad(outline, length=12.0, top=3.0, bottom=1.0)
    body, fillet = partdesign_filleted_box(doc, radius=3.0, size=20.0)
    body.Placement = FreeCAD.Placement(FreeCAD.Vector(40, 0, 0), FreeCAD.Rotation())
    doc.recompute()
    FreeCADGui.Selection.clearSelection()
    return pad, fillet


def shoot(name, objects, rotation):
    """A picture of only ``objects`` (the others hidden, nothing selected: the selection's colour
    would cover the stripes) from the camera ``rotation``; the selection is given back."""
    doc = objects[0].Document
    selected = FreeCADGui.Selection.getSelection()
    FreeCADGui.Selection.clearSelection()
    shown = {o.Name: o.ViewObject.Visibility for o in doc.Objects if getattr(o, "ViewObject", None)}
    for obj in doc.Objects:
        if getattr(obj, "ViewObject", None) is not None and obj.Name in shown:
            obj.ViewObject.Visibility = obj in objects or obj.isDerivedFrom("PartDesign::Body") and \
                any(o in obj.Group for o in objects)
    view = FreeCADGui.ActiveDocument.ActiveView
    view.setCameraOrientation(rotation)
    view.fitAll()
    process_events(0.2)
    os.makedirs(OUT, exist_ok=True)
    path = os.path.join(OUT, name)
    view.saveImage(path, SIZE[0], SIZE[1], "White")
    for obj_name, visible in shown.items():
        doc.getObject(obj_name).ViewObject.Visibility = visible
    for obj in selected:
        FreeCADGui.Selection.addSelection(obj)
    return QtGui.QImage(path)


#: Looking at the front face from a little above: the stripes run up the wall and over the round.
FRONT_ABOVE = FreeCAD.Rotation(FreeCAD.Vector(1, 0, 0), 65)


def app_state(doc):
    """``document_state`` with each shape as its figures (the fine tessellation of the zebra view is
    cached in the shapes' B-rep, which is no change of the document)."""
    objects, *rest = document_state(doc)
    for name, props in objects.items():
        shape = getattr(doc.getObject(name), "Shape", None)
        if "Shape" in props and shape is not None and not shape.isNull():
            props["Shape"] = (len(shape.Faces), len(shape.Edges), round(shape.Area, 9), str(shape.Placement))
    return objects, *rest


def close_panel():
    """Click the continuity check's own Close button."""
    for box in main_window().findChildren(QtGui.QDialogButtonBox):
        button = box.button(QtGui.QDialogButtonBox.Close)
        if box.isVisible() and button is not None and button.isVisible():
            button.click()
            process_events(0.05)
            return
    raise AssertionError("no visible Close button")


def dark_and_light(image):
    """Pixels (every second one) of the stripes: dark (all channels below 50) and light (grey to
    white shaded faces, 110 to 235: not the white background), whatever the faces' colour."""
    image = image.convertToFormat(QtGui.QImage.Format_RGB32)
    dark = light = 0
    for y in range(0, image.height(), 2):
        for x in range(0, image.width(), 2):
            c = QtGui.QColor(image.pixel(x, y))
            top = max(c.red(), c.green(), c.blue())
            dark += top < 50
            light += 110 <= top <= 235
    return dark, light


def test_zebra_on_and_off(two_solids, doc):
    pad, fillet = two_solids
    before = app_state(doc)
    deviation = pad.ViewObject.Deviation
    plain = shoot("plain_pad.png", [pad], FRONT_ABOVE)
    select(pad)
    FreeCADGui.Selection.addSelection(fillet)
    process_events()
    assert run_command("EulerFillet_Zebra")
    assert len(scene_nodes("EulerFillet_Zebra")) >= 2 and pad.ViewObject.Deviation < deviation
    striped_pad = shoot("zebra_euler_pad.png", [pad], FRONT_ABOVE)
    striped_box = shoot("zebra_partdesign_fillet.png", [fillet], FRONT_ABOVE)
    for image in (striped_pad, striped_box):
        dark, light = dark_and_light(image)
        assert dark > 5000 and light > 5000
    assert dark_and_light(plain)[0] < dark_and_light(striped_pad)[0] / 3
    assert run_command("EulerFillet_Zebra")              # the same selection: off again
    assert not scene_nodes("EulerFillet_Zebra") and pad.ViewObject.Deviation == deviation
    assert app_state(doc) == before
    select(pad)
    run_command("EulerFillet_Zebra")
    FreeCADGui.Selection.clearSelection()
    run_command("EulerFillet_Zebra")                     # nothing selected: all off
    assert not scene_nodes("EulerFillet_Zebra")


def test_continuity_check_colours_the_edges(two_solids, doc):
    pad, fillet = two_solids
    before = app_state(doc)
    select(fillet)
    assert run_command("EulerFillet_Continuity")
    table = widget("continuityTable", QtGui.QTableWidget)
    classes = [table.item(row, 1).text() for row in range(table.rowCount())]
    assert classes.count("G1") == 8 and "G1: tangent" in widget("legendG1", QtGui.QLabel).text()
    assert scene_nodes("EulerFilletContinuity_G1") and scene_nodes("EulerFilletContinuity_G0")
    table.selectRow(classes.index("G1"))
    process_events()
    picked = FreeCADGui.Selection.getSelectionEx()
    assert picked and picked[0].SubElementNames[0].startswith("Edge")
    image = shoot("continuity_partdesign_fillet.png", [fillet], FRONT_ABOVE)
    assert len(color_mask(image, COLORS["G1"], tol=60)) > 200
    close_panel()
    assert no_task_form() and not scene_nodes("EulerFilletContinuity_G1")
    select(pad)
    assert run_command("EulerFillet_Continuity")
    table = widget("continuityTable", QtGui.QTableWidget)
    assert table.rowCount() == len(pad.Shape.Edges)
    assert {table.item(row, 1).text() for row in range(table.rowCount())} == {"G2"}
    image = shoot("continuity_euler_pad.png", [pad], FRONT_ABOVE)
    assert len(color_mask(image, COLORS["G2"], tol=60)) > 200
    assert not color_mask(image, COLORS["G1"], tol=30) and not color_mask(image, COLORS["G0"], tol=30)
    close_panel()
    assert no_task_form() and task_form() is None
    assert app_state(doc) == before
