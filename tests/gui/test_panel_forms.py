"""The task panels' forms come from their Qt Designer files (``resources/ui/``): every widget
and layout a file names is in the open panel, with the class the file gives it, and a
reference to one kept after the panel closed knows it is deleted.  A picture of
each panel is kept in ``out/gui-screenshots/``; no field in it is narrower than it needs, and
the panel is as wide as the task view (or the floating window) shows it: nothing is cut at the
right, also in FreeCAD 0.20's narrow default combo view."""
import os
import xml.etree.ElementTree as ElementTree

import pytest

import FreeCADGui
from PySide import QtCore, QtGui

from freecad_euler.gui.task_panel import FORM_NAME, ui_path
from gui_helpers import (polyline_sketch, press, process_events, regular_polygon, run_command, select, set_combo,
                         set_length, task_form)
from helpers import skew_lines  # noqa: F401  (a fixture)

OUT = os.path.join(os.getcwd(), "out", "gui-screenshots")
#: Widgets whose text or value must show whole (labels wrap, lists scroll).
FIELDS = (QtGui.QComboBox, QtGui.QAbstractSpinBox, QtGui.QCheckBox, QtGui.QPushButton)


def designed(name):
    """[(class, object name)] of every widget and layout in the Qt Designer file ``name``."""
    form = ElementTree.parse(ui_path(name)).getroot().find("widget")
    return [(node.get("class"), node.get("name")) for node in form.iter() if node.tag in ("widget", "layout")]


def least_width(widget):
    """The width a layout may give ``widget`` at least: its minimum width where one is set
    (a combo box may show its text cut there), else its minimum size hint (Qt's rule)."""
    return widget.minimumWidth() or widget.minimumSizeHint().width()


def check_form(form, name, picture):
    """The open form is the one of ``<name>.ui``; its fields are not clipped; a picture of its
    window (``picture``.png); returns the form's parts."""
    assert form.objectName() == FORM_NAME
    parts = []
    for cls, part in designed(name):
        found = form.findChild(QtCore.QObject, part)
        assert found is not None, f"{name}.ui: no {part!r} in the panel"
        assert found.metaObject().className() == cls, (part, found.metaObject().className())
        parts.append(found)
    assert len(parts) >= 10
    clipped = [(w.objectName(), w.width()) for w in form.findChildren(QtGui.QWidget)
               if isinstance(w, FIELDS) and w.isVisible() and w.width() < least_width(w)]
    assert clipped == []
    visible = form.visibleRegion().boundingRect()
    assert visible.width() == form.width(), "the panel is wider than the task view shows"
    os.makedirs(OUT, exist_ok=True)
    assert form.window().grab().save(os.path.join(OUT, picture + ".png"))
    return parts


def test_fillet_panel_comes_from_fillet_ui(doc, hexagon):
    select(hexagon)
    assert run_command("EulerFillet_Bezier")
    set_combo("sizeModeCombo", "Setback")
    set_length("2 mm")
    process_events(0.2)
    kept = check_form(task_form(), "fillet", "panel_fillet")
    press("Cancel")
    process_events(0.2)
    for part in kept:
        with pytest.raises(RuntimeError):      # deleted, and known to be: never handed out again
            part.objectName()


def test_floating_fillet_panel_comes_from_fillet_ui(doc):
    sketch = polyline_sketch(doc, regular_polygon(4), name="Square")
    FreeCADGui.ActiveDocument.setEdit(sketch.Name)
    process_events(0.1)
    assert run_command("EulerFillet_InSketch")
    form = task_form()
    assert form.window().objectName() == "EulerFilletFloatingDialog"
    process_events(0.2)
    check_form(form, "fillet", "panel_fillet_floating")
    press("Cancel")
    FreeCADGui.ActiveDocument.resetEdit()
    process_events()


def test_blend_panel_comes_from_blend_ui(doc, skew_lines):
    a, b = skew_lines
    FreeCADGui.Selection.clearSelection()
    for obj in (a, b):
        FreeCADGui.Selection.addSelection(doc.Name, obj.Name, "Edge1")
    process_events()
    assert run_command("EulerFillet_Blend")
    process_events(0.2)
    check_form(task_form(), "blend", "panel_blend")
    press("Cancel")
