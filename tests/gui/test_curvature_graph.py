"""The curvature graph panel in the real GUI: tents and steps, hover, recompute, exports.

Pictures of the panel are kept in ``out/gui-screenshots/`` for a look.
"""
import csv
import math
import os

import numpy as np
import pytest

import FreeCADGui
import Part
from PySide import QtCore, QtGui

import freecad_euler
from freecad_euler.gui.curvature_graph import CURVE_COLOR, MARKER_NAME, open_panel
from gui_helpers import V, process_events, regular_polygon, run_command, scene_nodes, select
from helpers import arc_fillet_polygon, runs_above

OUT = os.path.join(os.getcwd(), "out", "gui-screenshots")


def graph_of(obj, subs=()):
    select(obj, subs)
    assert run_command("EulerFillet_CurvatureGraph")
    panel = open_panel()
    assert panel is not None, "the curvature graph is docked"
    process_events(0.1)
    return panel


def screenshot(panel, name):
    """The panel grabbed to a PNG (kept for a look), and the plot as the graph draws it."""
    os.makedirs(OUT, exist_ok=True)
    process_events(0.1)
    assert panel.grab().save(os.path.join(OUT, name), "PNG")
    return panel.graph.image().convertToFormat(QtGui.QImage.Format_RGB32)


def is_curve(color):
    return abs(color.red() - CURVE_COLOR[0]) + abs(color.green() - CURVE_COLOR[1]) \
        + abs(color.blue() - CURVE_COLOR[2]) < 60


def curve_tops(image, graph):
    """Per pixel column of the plot, the height above the zero line of the highest pixel in
    the curve's colour (-1 where the column has none above the zero line)."""
    size = image.size()
    _, zero = graph.to_pixels([0.0], [0.0], size)
    frame = graph.frame(size)
    tops = []
    for x in range(int(frame.left()) + 2, int(frame.right()) - 1):
        top = -1
        for y in range(int(frame.top()), int(frame.bottom())):
            if is_curve(QtGui.QColor(image.pixel(x, y))):
                top = zero[0] - y
                break
        tops.append(top)
    return np.array(tops)


def test_euler_fillet_of_a_hexagon_shows_six_tents(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=1 / 3)
    doc.recompute()
    panel = graph_of(fillet)
    profile = panel.graph.profile
    kmax = max(fillet.MaxCurvature)
    tents = runs_above(panel.graph.values(), 1e-9 * kmax)
    assert len(tents) == 6
    assert all(abs(panel.graph.values()[a - 1]) < 1e-9 * kmax for a, _ in tents), "from 0"
    assert "smallest radius" in panel.readout.text() and "mm" in panel.readout.text()
    tops = curve_tops(screenshot(panel, "curvature_graph_hexagon.png"), panel.graph)
    height = tops.max()
    assert height > 100
    raised = runs_above(tops, 0.1 * height)
    assert len(raised) == 6, "six tents on the picture"
    middle = np.count_nonzero((tops > 0.2 * height) & (tops < 0.8 * height))
    assert middle > 0.15 * len(tops), "tents: the curve rises and falls gradually"
    assert profile.length == pytest.approx(fillet.Shape.Length, rel=1e-9)


def test_sketcher_arc_fillet_shows_steps(doc):
    sketch = arc_fillet_polygon(doc, regular_polygon(6), 2.0)
    panel = graph_of(sketch)
    values = panel.graph.values()
    assert sorted(set(np.round(values * 2.0, 9).tolist())) == [0.0, 1.0]
    assert len(runs_above(values, 0.25)) == 6
    tops = curve_tops(screenshot(panel, "curvature_graph_arc_fillet.png"), panel.graph)
    height = tops.max()
    assert len(runs_above(tops, 0.1 * height)) == 6, "six plateaus on the picture"
    middle = np.count_nonzero((tops > 0.2 * height) & (tops < 0.8 * height))
    assert middle <= 2 * 12, "steps: at most the joints' columns lie between the levels"
    plateau = np.count_nonzero(tops > 0.9 * height)
    assert plateau > 0.15 * len(tops)


def test_hover_marks_the_point_in_the_3d_view(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=1 / 3, comb=False)
    doc.recompute()
    panel = graph_of(fillet)
    graph = panel.graph
    peak = int(np.argmax(graph.values()))
    s = graph.profile.arc_length[peak]
    x, y = graph.to_pixels([s], [0.0])
    event = QtGui.QMouseEvent(QtCore.QEvent.MouseMove, QtCore.QPointF(float(x[0]), float(y[0]) - 20),
                              QtCore.Qt.NoButton, QtCore.Qt.NoButton, QtCore.Qt.NoModifier)
    QtGui.QApplication.sendEvent(graph, event)
    process_events()
    marker, = scene_nodes(MARKER_NAME)
    from pivy import coin

    coords = [marker.getChild(i) for i in range(marker.getNumChildren())
              if isinstance(marker.getChild(i), coin.SoCoordinate3)][0]
    point = V(*coords.point[0].getValue())
    expected = V(*graph.profile.point_at(graph.cursor))
    assert (point - expected).Length < 1e-5, "at the hovered arc length (Coin stores floats)"
    assert abs(graph.cursor - s) <= graph.profile.length / graph.frame().width()
    assert fillet.Shape.distToShape(Part.Vertex(point))[0] < 1e-3
    corner_point = V(*graph.profile.points[peak])
    assert (point - corner_point).Length < 2 * graph.profile.length / graph.frame().width()
    QtGui.QApplication.sendEvent(graph, QtCore.QEvent(QtCore.QEvent.Leave))
    process_events()
    assert not scene_nodes(MARKER_NAME)


def test_graph_follows_the_fillet_and_switches_to_radius(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="MinRadius", size=2.0, comb=False)
    doc.recompute()
    panel = graph_of(fillet)
    assert panel.graph.profile.smallest_radius == pytest.approx(2.0, rel=1e-6)
    fillet.Size = 1.25
    doc.recompute()
    process_events()
    assert panel.graph.profile.smallest_radius == pytest.approx(1.25, rel=1e-6)
    assert panel.graph.profile.max_curvature == pytest.approx(max(fillet.MaxCurvature), rel=1e-6)
    assert "1.25 mm" in panel.readout.text()
    combo = panel.mode_combo
    combo.setCurrentIndex(combo.findData("radius"))
    process_events()
    assert panel.graph.mode == "radius"
    assert panel.graph.values().min() == pytest.approx(1.25, rel=1e-6)


def test_exports_hold_the_plotted_data(doc, hexagon, tmp_path):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.3, comb=False)
    doc.recompute()
    panel = graph_of(fillet, ["Edge2", "Edge3", "Edge4"])
    profile = panel.graph.profile
    assert len(profile.joints) == 2 and not profile.closed
    csv_path, png_path = str(tmp_path / "graph.csv"), str(tmp_path / "graph.png")
    panel.export_csv(csv_path)
    with open(csv_path, newline="") as handle:
        rows = list(csv.reader(handle))
    assert rows[0][:3] == ["arc_length_mm", "curvature_per_mm", "radius_mm"]
    data = np.array([[float(v) for v in row[:6]] for row in rows[1:]])
    assert np.array_equal(data[:, 0], profile.arc_length)
    assert np.array_equal(data[:, 1], profile.curvature)
    assert np.array_equal(data[:, 3:6], profile.points)
    assert sum(int(row[6]) for row in rows[1:]) == 2 * len(profile.joints), "both sides of each joint"
    panel.export_png(png_path)
    saved = QtGui.QImage(png_path).convertToFormat(QtGui.QImage.Format_RGB32)
    assert saved.size() == panel.graph.size()
    px, py = panel.graph.to_pixels(profile.arc_length, profile.curvature, saved.size())
    inside = (px > px.min() + 3) & (px < px.max() - 3)
    for x, y in zip(px[inside][::25], py[inside][::25]):
        near = [(i, j) for i in range(int(round(x)) - 1, int(round(x)) + 2)
                for j in range(int(y) - 4, int(y) + 5) if is_curve(QtGui.QColor(saved.pixel(i, j)))]
        assert near and min(math.hypot(i - x, j - y) for i, j in near) <= 2.5, \
            "the PNG plots the CSV's points"


def test_command_needs_a_curve_selection(doc, hexagon):
    FreeCADGui.Selection.clearSelection()
    process_events()
    assert not FreeCADGui.Command.get("EulerFillet_CurvatureGraph").isActive()
    select(hexagon)
    assert FreeCADGui.Command.get("EulerFillet_CurvatureGraph").isActive()
