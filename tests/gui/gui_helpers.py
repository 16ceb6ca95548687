"""Helpers of the GUI tests: find and drive the task panel's widgets.

The shapes and sketches are built by the App tests' ``helpers`` module
(``tests/app/helpers.py``), put on ``sys.path`` here.
"""
import os
import re
import sys
import time

import FreeCADGui
from PySide import QtCore, QtGui

APP_TESTS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "app")
if APP_TESTS not in sys.path:
    sys.path.append(APP_TESTS)

from helpers import V, pentagram_outline, polyline_sketch, regular_polygon  # noqa: E402,F401


def process_events(seconds=0.0):
    app = QtGui.QApplication.instance()
    end = time.monotonic() + seconds
    while True:
        app.processEvents()
        if time.monotonic() >= end:
            break
        time.sleep(0.01)


def main_window():
    return FreeCADGui.getMainWindow()


def select(obj, subs=()):
    FreeCADGui.Selection.clearSelection()
    if subs:
        for sub in subs:
            FreeCADGui.Selection.addSelection(obj.Document.Name, obj.Name, sub)
    else:
        FreeCADGui.Selection.addSelection(obj)
    process_events()


def run_command(name):
    """Run a command as the toolbar does; returns whether it was active."""
    active = FreeCADGui.Command.get(name).isActive()
    FreeCADGui.runCommand(name)
    process_events()
    return active


PANEL_WAIT = 5.0  # seconds: FreeCAD 1.1 shows a task panel from queued events, after runCommand returns


def _visible_form():
    for form in main_window().findChildren(QtGui.QWidget, "EulerFilletTaskPanel"):
        if _valid(form) and form.isVisible():
            return form
    return None


def task_form():
    """The open Euler fillet panel's form (in the task view or floating), waiting up to
    PANEL_WAIT for it to show; None if none shows."""
    end = time.monotonic() + PANEL_WAIT
    while (form := _visible_form()) is None and time.monotonic() < end:
        process_events(0.05)
    return form


def no_task_form():
    """Whether no Euler fillet panel is shown, waiting up to PANEL_WAIT for one to close."""
    end = time.monotonic() + PANEL_WAIT
    while _visible_form() is not None and time.monotonic() < end:
        process_events(0.05)
    return _visible_form() is None


def widget(name, cls=QtGui.QWidget):
    form = task_form()
    assert form is not None, "no Euler fillet task panel is open"
    found = form.findChild(cls, name)
    assert found is not None, f"no widget {name!r} in the task panel"
    return found


def _valid(widget):
    """Whether the Qt object behind ``widget`` still exists (PySide2 and PySide6 raise
    RuntimeError on any call to a deleted one)."""
    if widget is None:
        return False
    try:
        widget.objectName()
    except RuntimeError:
        return False
    return True


def dialog_button(which):
    """The visible OK or Cancel button of the open task dialog (task view or floating)."""
    role = QtGui.QDialogButtonBox.Ok if which == "OK" else QtGui.QDialogButtonBox.Cancel
    form = task_form()
    assert form is not None, "no Euler fillet task panel is open"
    for box in main_window().findChildren(QtGui.QDialogButtonBox):
        if not _valid(box) or not box.isVisible():
            continue
        button = box.button(role)
        if _valid(button) and button.isVisible():
            return button
    for dialog in QtGui.QApplication.topLevelWidgets():
        if _valid(dialog) and dialog.isVisible() and dialog.objectName() == "EulerFilletFloatingDialog":
            button = dialog.buttons.button(role)
            if _valid(button):
                return button
    raise AssertionError(f"no visible {which} button")


def press(which):
    """Click the dialog's own OK or Cancel button."""
    button = dialog_button(which)
    assert button.isEnabled()
    button.click()
    process_events(0.05)


def set_combo(name, data):
    combo = widget(name, QtGui.QComboBox)
    index = combo.findData(data)
    assert index >= 0, f"{name} has no item {data!r}"
    combo.setCurrentIndex(index)
    process_events()


def set_length(text):
    """Type a quantity (e.g. '2 mm', '0.1 in') into the size field."""
    box = widget("sizeLength")
    edit = box.findChild(QtGui.QLineEdit)
    edit.selectAll()
    edit.setText(text)
    process_events()


def set_fraction(value):
    widget("sizeFraction", QtGui.QDoubleSpinBox).setValue(value)
    process_events()


def corner_items():
    """The corner list's checkable corner cells (column 0), one per interior vertex."""
    table = widget("cornerList", QtGui.QTableWidget)
    return [table.item(row, 0) for row in range(table.rowCount())]


def checked_corners():
    return [item.data(QtCore.Qt.UserRole) for item in corner_items()
            if item.checkState() == QtCore.Qt.Checked]


def set_corners(vertices):
    for item in corner_items():
        item.setCheckState(QtCore.Qt.Checked if item.data(QtCore.Qt.UserRole) in vertices
                           else QtCore.Qt.Unchecked)
    process_events()


def close_dialogs():
    """Close whatever task dialog, floating panel or message box a test left open."""
    from freecad_euler.gui import messages

    messages.close_last_dialog()
    for dialog in main_window().findChildren(QtGui.QDialog, "EulerFilletFloatingDialog"):
        if dialog.isVisible():
            dialog.reject()
    if FreeCADGui.Control.activeDialog():
        if _visible_form() is not None:
            try:
                press("Cancel")
            except (AssertionError, RuntimeError):
                pass
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()
    end = time.monotonic() + PANEL_WAIT       # 1.1 closes a task dialog from queued events
    while FreeCADGui.Control.activeDialog() and time.monotonic() < end:
        process_events(0.05)
    process_events()


def _content(value):
    """Comparable text of a property value: its repr without object addresses (FreeCAD
    1.x's ShapeMaterial, for one, prints as ``<Material at 0x...>``)."""
    return re.sub(r" at 0x[0-9a-fA-F]+", "", repr(value))


def document_state(doc):
    """Comparable text of every object's properties and shape, and the undo stack."""
    state = {}
    for obj in doc.Objects:
        props = {}
        for name in obj.PropertiesList:
            if name in ("Shape", "ExpressionEngine", "Label2"):
                continue
            try:
                value = getattr(obj, name)
            except Exception:
                continue
            props[name] = _content(value)
        shape = getattr(obj, "Shape", None)
        if shape is not None:
            props["Shape"] = shape.exportBrepToString() if not shape.isNull() else "null"
        props["Visibility"] = obj.Visibility
        state[obj.Name] = props
    return state, doc.UndoCount, doc.RedoCount, list(doc.UndoNames)


def euler_objects(doc, kind):
    from freecad_euler.gui.selection import is_euler_feature

    return [o for o in doc.Objects if is_euler_feature(o, kind)]


def scene_nodes(name):
    """Nodes named ``name`` in the active view's scene graph."""
    from pivy import coin

    view = FreeCADGui.ActiveDocument.ActiveView
    search = coin.SoSearchAction()
    search.setName(coin.SbName(name))
    search.setInterest(coin.SoSearchAction.ALL)
    search.setSearchingAll(True)
    search.apply(view.getSceneGraph())
    paths = search.getPaths()
    return [paths[i].getTail() for i in range(paths.getLength())]


def tree_item(label, wait=2.0):
    """(tree widget, item) of the Model tree row showing ``label`` (the tree adds the rows of
    new objects from a timer: waits up to ``wait`` seconds for it)."""
    end = time.monotonic() + wait
    while True:
        for tree in main_window().findChildren(QtGui.QTreeWidget):
            if not tree.isVisible():
                continue
            items = tree.findItems(label, QtCore.Qt.MatchExactly | QtCore.Qt.MatchRecursive)
            if items:
                return tree, items[0]
        if time.monotonic() >= end:
            raise AssertionError(f"no visible tree row {label!r}")
        process_events(0.05)


def show_model_tab():
    for tabs in main_window().findChildren(QtGui.QTabWidget):
        for i in range(tabs.count()):
            if tabs.tabText(i).replace("&", "") == "Model":
                tabs.setCurrentIndex(i)
    process_events()


def double_click_tree(label):
    """Double-click the tree row of ``label`` with the mouse, as a person would."""
    show_model_tab()
    tree, item = tree_item(label)
    tree.scrollToItem(item)
    process_events()
    pos = tree.visualItemRect(item).center()
    viewport = tree.viewport()
    for kind in (QtCore.QEvent.MouseButtonPress, QtCore.QEvent.MouseButtonRelease,
                 QtCore.QEvent.MouseButtonDblClick, QtCore.QEvent.MouseButtonRelease):
        event = QtGui.QMouseEvent(kind, QtCore.QPointF(pos), QtCore.Qt.LeftButton,
                                  QtCore.Qt.LeftButton, QtCore.Qt.NoModifier)
        QtGui.QApplication.sendEvent(viewport, event)
    process_events(0.05)


FRESH_GUI_SCRIPT = r'''
import json, os, sys
from PySide import QtCore

def run():
    result = {}
    try:
        import FreeCAD, FreeCADGui
        doc = FreeCAD.openDocument(os.environ["EULER_REOPEN_PATH"])
        QtCore.QCoreApplication.processEvents()
%(body)s
    except Exception as exc:
        result["error"] = repr(exc)
    with open(os.environ["EULER_REOPEN_OUT"], "w") as f:
        json.dump(result, f)
    sys.stdout.flush()
    os._exit(0)

QtCore.QTimer.singleShot(100, run)
'''


def reopen_in_fresh_gui(path, body, tmp_path, timeout=180, **env):
    """Open the saved document ``path`` in a new FreeCAD GUI (xvfb) and run ``body`` there:
    Python lines that see ``doc`` and fill the dict ``result`` (extra ``env`` variables are
    passed); returns ``result`` as JSON read back ({"error": ...} if the body raised)."""
    import json
    import subprocess
    import textwrap

    script = tmp_path / "reopen.py"
    script.write_text(FRESH_GUI_SCRIPT % {"body": textwrap.indent(textwrap.dedent(body).strip("\n"), " " * 8)})
    out = tmp_path / "reopen.json"
    env = dict(os.environ, EULER_REOPEN_PATH=str(path), EULER_REOPEN_OUT=str(out),
               QTWEBENGINE_DISABLE_SANDBOX="1", **env)
    subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x800x24", "freecad", str(script)],
                   env=env, cwd=str(tmp_path), timeout=timeout, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, check=False)
    return json.loads(out.read_text())
