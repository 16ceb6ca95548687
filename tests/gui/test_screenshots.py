"""Screenshots of the 3D view and of the whole window show the fillets and their combs.

The pictures are kept in ``out/gui-screenshots/`` for a look.
"""
import os

import pytest

import FreeCAD
import FreeCADGui
from PySide import QtCore, QtGui

from freecad_euler.gui.view_comb import TEETH_COLOR
from freecad_euler.gui.view_fillet import LINE_COLOR
from gui_helpers import (euler_objects, main_window, pentagram_outline, polyline_sketch, press,
                         process_events, regular_polygon, run_command, select, set_combo,
                         set_fraction)

OUT = os.path.join(os.getcwd(), "out", "gui-screenshots")
FIGURES = (("hexagon", regular_polygon(6), 1 / 3, [4] * 6),
           ("pentagram", pentagram_outline(), 0.5, [7, 4] * 5))


def color_mask(image, rgb, tol=40):
    """[(x, y)] of the pixels within ``tol`` of ``rgb`` (sampled every second pixel)."""
    target = [round(255 * c) for c in rgb]
    image = image.convertToFormat(QtGui.QImage.Format_RGB32)
    hits = []
    for y in range(0, image.height(), 2):
        for x in range(0, image.width(), 2):
            c = QtGui.QColor(image.pixel(x, y))
            if abs(c.red() - target[0]) + abs(c.green() - target[1]) + abs(c.blue() - target[2]) <= tol:
                hits.append((x, y))
    return hits


@pytest.fixture
def four_fillets(doc):
    """Hexagon and pentagram, each with both methods, made through the commands' panels."""
    made = []
    for row, (name, points, fraction, degrees) in enumerate(FIGURES):
        for column, method in enumerate(("Bezier", "BSpline")):
            placement = FreeCAD.Placement(FreeCAD.Vector(25 * column, -25 * row, 0),
                                          FreeCAD.Rotation())
            sketch = polyline_sketch(doc, points, name=f"{name}_{method}", placement=placement)
            select(sketch)
            assert run_command("EulerFillet_" + method)
            set_combo("sizeModeCombo", "EdgeFraction")
            set_fraction(fraction)
            press("OK")
            fillet = euler_objects(doc, "EulerFillet")[-1]
            expected = degrees if method == "Bezier" else [3] * len(degrees)
            assert list(fillet.Degrees) == expected
            made.append(fillet)
    FreeCADGui.Selection.clearSelection()
    view = FreeCADGui.ActiveDocument.ActiveView
    view.viewTop()
    view.fitAll()
    process_events(0.2)
    return made


def test_3d_view_screenshot_shows_fillets_and_combs(four_fillets):
    os.makedirs(OUT, exist_ok=True)
    path = os.path.join(OUT, "view_four_fillets.png")
    FreeCADGui.ActiveDocument.ActiveView.saveImage(path, 1000, 1000, "White")
    image = QtGui.QImage(path)
    assert image.width() == 1000 and image.height() == 1000
    comb = color_mask(image, TEETH_COLOR)
    curve = color_mask(image, LINE_COLOR, tol=60)
    assert len(comb) > 2000 and len(curve) > 200
    for left in (True, False):            # a comb in each quadrant: all four figures are there
        for top in (True, False):
            assert any((x < 500) == left and (y < 500) == top for x, y in comb)
            assert any((x < 500) == left and (y < 500) == top for x, y in curve)


def test_window_screenshot_shows_the_comb(four_fillets):
    os.makedirs(OUT, exist_ok=True)
    mw = main_window()
    process_events(0.2)
    screen = QtGui.QGuiApplication.primaryScreen()
    area = screen.geometry()
    shot = screen.grabWindow(mw.winId(), 0, 0, min(mw.width(), area.width()),
                             min(mw.height(), area.height()))
    path = os.path.join(OUT, "window_four_fillets.png")
    assert shot.save(path)
    image = QtGui.QImage(path)
    assert image.width() > 800 and image.height() > 600
    assert len(color_mask(image, TEETH_COLOR)) > 500
    tree = mw.findChildren(QtGui.QTreeWidget)
    labels = [item.text(0) for t in tree for item in t.findItems("", QtCore.Qt.MatchContains
                                                                  | QtCore.Qt.MatchRecursive)]
    assert any(label.startswith("EulerFillet") for label in labels), "the fillets are in the tree"
