"""Make the README's screenshots in the real FreeCAD GUI.

Run under a virtual display (what ``make demo`` does)::

    xvfb-run -a -s "-screen 0 1920x1200x24" freecad scripts/screenshots.py

It draws the two figures of the method -- the regular hexagon rounded from
edge trisection point to trisection point, and the regular pentagram
outline rounded from edge midpoint to edge midpoint -- with both methods
(Euler Bézier, Euler B-spline) and their curvature combs, saves each 3D
view to ``docs/screenshots/`` and a picture of the whole window with the
task panel open, checks that every picture shows the curve and the comb,
and exits FreeCAD (exit code 0 on success).
"""
import math
import os
import sys
import traceback

from PySide import QtCore

SIZE = (900, 900)
COMB_SAMPLES = 28        # teeth per curve piece: sparse, as in the figures


def _root():
    here = globals().get("__file__")
    if here:
        return os.path.dirname(os.path.dirname(os.path.abspath(here)))
    return os.getcwd()


ROOT = _root()
#: Where the pictures go: $EULER_SCREENSHOTS (make demo: build/screenshots), else docs/screenshots
#: (make pictures, which regenerates the committed ones on purpose).
OUT = os.environ.get("EULER_SCREENSHOTS") or os.path.join(ROOT, "docs", "screenshots")
STARTUP_SETTLE = 3.0  # seconds of events before the first picture: FreeCAD 1.1 finishes its start-up


def _vectors(points):
    import FreeCAD

    return [FreeCAD.Vector(x, y, 0) for x, y in points.tolist()]


def _sketch(doc, name, points):
    import Part
    import Sketcher

    sketch = doc.addObject("Sketcher::SketchObject", name)
    n = len(points)
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % n]) for i in range(n)], False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", i, 2, (i + 1) % n, 1) for i in range(n)])
    doc.recompute()
    return sketch


def _paper_look(sketch):
    """The original polygon thin and grey, as in the method's figures."""
    vobj = sketch.ViewObject
    vobj.Visibility = True
    vobj.LineColor = (0.62, 0.62, 0.62)
    vobj.LineWidth = 1.0
    vobj.PointSize = 1.0
    vobj.PointColor = (0.62, 0.62, 0.62)


def _count_color(path, rgb, tol=40):
    from PySide import QtGui

    image = QtGui.QImage(path).convertToFormat(QtGui.QImage.Format_RGB32)
    target = [round(255 * c) for c in rgb]
    count = 0
    for y in range(0, image.height(), 2):
        for x in range(0, image.width(), 2):
            c = QtGui.QColor(image.pixel(x, y))
            if abs(c.red() - target[0]) + abs(c.green() - target[1]) + abs(c.blue() - target[2]) <= tol:
                count += 1
    return count


def _save_view(gui_doc, objects, path):
    from freecad_euler.gui.view_comb import TEETH_COLOR
    from freecad_euler.gui.view_fillet import LINE_COLOR

    for obj in gui_doc.Document.Objects:
        obj.ViewObject.Visibility = obj in objects
    view = gui_doc.ActiveView
    view.viewTop()
    view.fitAll()
    _settle()  # FreeCAD 1.1 updates the scene from queued events: one pass saves a blank view
    view.saveImage(path, SIZE[0], SIZE[1], "White")
    comb = _count_color(path, TEETH_COLOR)
    dark = _count_color(path, LINE_COLOR, tol=60)
    print(f"screenshots: {os.path.relpath(path, ROOT)}: {comb} comb pixels, {dark} curve pixels",
          flush=True)
    if comb < 50 or dark < 50:
        raise RuntimeError(f"{path} does not show the fillet and its comb")


def _settle(seconds=0.5):
    import time

    end = time.monotonic() + seconds
    while time.monotonic() < end:
        QtCore.QCoreApplication.processEvents()
        time.sleep(0.02)


def _grab_window(mw, name):
    """A picture of the whole main window, saved as ``docs/screenshots/<name>``."""
    from PySide import QtGui

    path = os.path.join(OUT, name)
    screen = QtGui.QGuiApplication.primaryScreen()
    area = screen.geometry()
    shot = screen.grabWindow(mw.winId(), 0, 0, min(mw.width(), area.width() - mw.x()),
                             min(mw.height(), area.height() - mw.y()))
    shot.save(path)
    return path


def make():
    import FreeCAD
    import FreeCADGui

    import freecad_euler
    from freecad_euler.examples import pentagram_outline, regular_polygon
    from freecad_euler.gui.task_fillet import combs_of

    os.makedirs(OUT, exist_ok=True)
    _settle(STARTUP_SETTLE)
    FreeCADGui.activateWorkbench("EulerFilletWorkbench")
    mw = FreeCADGui.getMainWindow()
    mw.setGeometry(0, 0, 1600, 1000)
    doc = FreeCAD.newDocument("EulerFilletFigures")
    gui_doc = FreeCADGui.getDocument(doc.Name)
    figures = (("hexagon", _vectors(regular_polygon(6)), 1 / 3),
               ("pentagram", _vectors(pentagram_outline()), 0.5))
    for name, points, fraction in figures:
        for method in ("Bezier", "BSpline"):
            sketch = _sketch(doc, f"{name}_{method}_polygon", points)
            fillet = freecad_euler.make_fillet(sketch, method=method, size_mode="EdgeFraction",
                                               size=fraction, name=f"{name}_{method}")
            comb, = combs_of(fillet)
            comb.Samples = COMB_SAMPLES
            doc.recompute()
            _paper_look(sketch)
            print(f"screenshots: {name} {method}: degrees {list(fillet.Degrees)}, "
                  f"n {list(fillet.PolygonSizes)}", flush=True)
            _save_view(gui_doc, [sketch, fillet, comb],
                       os.path.join(OUT, f"{name}_{method.lower()}.png"))

    # The whole window with the task panel and its live preview.
    for obj in doc.Objects:
        obj.ViewObject.Visibility = obj.Name == "pentagram_Bezier_polygon"
    base = doc.getObject("pentagram_Bezier_polygon")
    base.ViewObject.LineColor = (0.1, 0.1, 0.1)
    base.ViewObject.LineWidth = 2.0
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(base)
    FreeCADGui.runCommand("EulerFillet_Bezier")
    QtCore.QCoreApplication.processEvents()
    from PySide import QtGui

    form = mw.findChild(QtGui.QWidget, "EulerFilletTaskPanel")
    if form is None:
        raise RuntimeError("the task panel did not open")
    form.findChild(QtGui.QDoubleSpinBox, "sizeFraction").setValue(0.5)
    dock = mw.findChild(QtGui.QDockWidget, "Combo View")
    if dock is not None:
        mw.resizeDocks([dock], [520], QtCore.Qt.Horizontal)
    gui_doc.ActiveView.viewTop()
    gui_doc.ActiveView.fitAll()
    _settle()
    path = _grab_window(mw, "window_task_panel.png")
    from freecad_euler.gui.view_comb import TEETH_COLOR

    comb = _count_color(path, TEETH_COLOR)
    print(f"screenshots: {os.path.relpath(path, ROOT)}: {comb} comb pixels", flush=True)
    if comb < 50:
        raise RuntimeError(f"{path} does not show the preview's comb")
    print(f"screenshots: {os.path.relpath(path, ROOT)}", flush=True)
    FreeCADGui.Control.closeDialog()
    FreeCAD.closeDocument(doc.Name)
    _graph_window(mw, _vectors(regular_polygon(6)))


def _graph_window(mw, points):
    """The whole window: a hexagon's Euler Bezier fillet with its comb (radius labels on), and
    its curvature graph docked beside the 3D view, hovered at a fillet's peak."""
    import numpy as np
    import FreeCAD
    import FreeCADGui
    from PySide import QtGui

    import freecad_euler
    from freecad_euler.gui.curvature_graph import open_panel
    from freecad_euler.gui.task_fillet import combs_of
    from freecad_euler.gui.view_comb import TEETH_COLOR

    doc = FreeCAD.newDocument("EulerFilletGraph")
    gui_doc = FreeCADGui.getDocument(doc.Name)
    sketch = _sketch(doc, "hexagon", points)
    fillet = freecad_euler.make_fillet(sketch, size_mode="EdgeFraction", size=1 / 3)
    comb, = combs_of(fillet)
    comb.Samples = COMB_SAMPLES
    doc.recompute()
    sketch.ViewObject.Visibility = False
    comb.ViewObject.ShowRadius = True
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(fillet)
    FreeCADGui.runCommand("EulerFillet_CurvatureGraph")
    panel = open_panel()
    if panel is None:
        raise RuntimeError("the curvature graph did not open")
    combo_view = mw.findChild(QtGui.QDockWidget, "Combo View")
    if combo_view is not None:
        combo_view.hide()
    mw.resizeDocks([panel], [640], QtCore.Qt.Horizontal)
    FreeCADGui.Selection.clearSelection()
    gui_doc.ActiveView.viewTop()
    gui_doc.ActiveView.fitAll()
    _settle()
    graph = panel.graph
    peak = int(np.argmax(graph.values()))
    x, _ = graph.to_pixels([graph.profile.arc_length[peak]], [0.0])
    event = QtGui.QMouseEvent(QtCore.QEvent.MouseMove, QtCore.QPointF(float(x[0]), 100.0),
                              QtCore.Qt.NoButton, QtCore.Qt.NoButton, QtCore.Qt.NoModifier)
    QtGui.QApplication.sendEvent(graph, event)
    _settle()
    path = _grab_window(mw, "window_curvature_graph.png")
    comb_pixels = _count_color(path, TEETH_COLOR)
    from freecad_euler.gui.curvature_graph import CURVE_COLOR

    graph_pixels = _count_color(path, tuple(c / 255 for c in CURVE_COLOR))
    print(f"screenshots: {os.path.relpath(path, ROOT)}: {comb_pixels} comb pixels, "
          f"{graph_pixels} graph pixels", flush=True)
    if comb_pixels < 50 or graph_pixels < 50:
        raise RuntimeError(f"{path} does not show the comb and the curvature graph")
    panel.close()
    if combo_view is not None:
        combo_view.show()
    FreeCAD.closeDocument(doc.Name)


def _run():
    code = 0
    try:
        if ROOT not in sys.path:
            sys.path.insert(0, ROOT)
        make()
    except BaseException:
        traceback.print_exc()
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


QtCore.QTimer.singleShot(200, _run)
