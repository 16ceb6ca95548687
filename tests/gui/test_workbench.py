"""The workbench as a user meets it: toolbar, menu, icons, tips."""
import os

import FreeCADGui
from PySide import QtGui

from freecad_euler.gui.commands import COMMANDS
from gui_helpers import main_window

EXPECTED = ["EulerFillet_Bezier", "EulerFillet_BSpline", "EulerFillet_InSketch", "EulerFillet_Comb",
            "EulerFillet_Blend", "EulerFillet_CurvatureGraph", "EulerFillet_Pad", "EulerFillet_EdgeFillet",
            "EulerFillet_Continuity", "EulerFillet_Zebra"]


def actions_named(name):
    return [a for a in main_window().findChildren(QtGui.QAction) if a.objectName() == name]


def test_commands_are_registered_with_icons_and_tips():
    assert COMMANDS == EXPECTED
    for name in COMMANDS:
        command = FreeCADGui.Command.get(name)
        assert command is not None, name
        info = command.getInfo()
        assert info["menuText"] and info["toolTip"] and info["statusTip"], name
        assert os.path.isfile(info["pixmap"]), name
        action, *_ = actions_named(name)
        assert not action.icon().isNull()


def test_toolbar_and_menu():
    workbench = FreeCADGui.activeWorkbench()
    assert workbench.MenuText == "Euler Fillet"
    toolbars = {t.windowTitle(): t for t in main_window().findChildren(QtGui.QToolBar)}
    assert "Euler Fillet" in toolbars and toolbars["Euler Fillet"].isVisible()
    names = [a.objectName() for a in toolbars["Euler Fillet"].actions()]
    assert names == EXPECTED
    menus = [a for a in main_window().menuBar().actions() if a.text().replace("&", "") == "Euler Fillet"]
    assert len(menus) == 1
    assert [a.objectName() for a in menus[0].menu().actions()] == EXPECTED


def test_check_marks_draw_where_qt_reads_svg(monkeypatch):
    """FreeCAD's style sheets draw check marks from SVG images: the suite's FreeCADs have Qt's
    SVG plugin (a checked box is then drawn checked), and without it the workbench says so."""
    import FreeCAD

    from freecad_euler.gui import icons

    assert icons.qt_reads_svg()
    box = QtGui.QCheckBox("x")
    box.setChecked(True)
    checked = box.grab().toImage()
    box.setChecked(False)
    assert box.grab().toImage() != checked
    warnings = []
    monkeypatch.setattr(FreeCAD.Console, "PrintWarning", warnings.append)
    icons.warn_without_svg()
    assert warnings == []
    monkeypatch.setattr(icons, "qt_reads_svg", lambda: False)
    icons.warn_without_svg()
    assert len(warnings) == 1 and "SVG" in warnings[0]
