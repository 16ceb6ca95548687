"""The curvature graph: a docked panel plotting curvature (or radius of curvature) against arc
length along a chain of edges, linked to the 3D view.

The data is ``freecad_euler.curvature_profile`` (App layer).  The plot is a
plain ``QPainter`` widget: it draws the same on PySide2 (FreeCAD 0.20) and
PySide6 (1.0, 1.1) with no plotting backend to match, is quick to redraw
while hovering, and renders to PNG with ``QWidget.grab``.  Hovering the plot
marks the point at that arc length in the 3D view (a Coin overlay dot); a
document observer redraws the graph after each recompute of the source's
document.  The panel changes nothing in the document.
"""

from __future__ import annotations

import csv
import math
from typing import TYPE_CHECKING, Callable, Optional, Sequence

import numpy as np

import FreeCAD
import FreeCADGui
from PySide import QtCore, QtGui

try:
    from PySide import QtWidgets
except ImportError:         # FreeCAD 0.20's shim has the widgets in QtGui
    QtWidgets = QtGui

from freecad_euler.gui import coin_draw, messages

if TYPE_CHECKING:
    from freecad_euler.app.curvature_profile import CurvatureProfile

#: What the graph plots: (object, [edge names]) per source.
Sources = Sequence[tuple[FreeCAD.DocumentObject, Sequence[str]]]

PANEL_NAME = "EulerCurvatureGraph"
MARKER_NAME = "EulerCurvatureGraphMarker"
MARKER_COLOR = (0.95, 0.45, 0.05)
MARKER_SIZE = 11.0
CURVE_COLOR = (40, 90, 200)
JOINT_COLOR = (150, 150, 150)
CURSOR_COLOR = (240, 115, 15)
MARGIN = (86, 14, 14, 34)         # left, top, right, bottom, in pixels
RADIUS_CAP = 10.0                 # radius mode: plotted up to this many times the smallest radius
MODES = (("curvature", "Curvature"), ("radius", "Radius of curvature"))


def _color(rgb: Sequence[int]) -> QtGui.QColor:
    """A Qt colour of (r, g, b), 0 to 255."""
    return QtGui.QColor(*rgb)


def length_text(value: float) -> str:
    """A length (mm) in the user's units."""
    return FreeCAD.Units.Quantity(float(value), FreeCAD.Units.Length).UserString


def curvature_text(value: float) -> str:
    """A curvature (1/mm) in the user's units."""
    return FreeCAD.Units.Quantity(float(value), FreeCAD.Units.Unit(-1)).UserString


def plotted_values(profile: CurvatureProfile, mode: str) -> np.ndarray:
    """The y values of a mode: curvature, or radius 1/|kappa| capped at RADIUS_CAP times the
    smallest radius (infinite radii of straight pieces drawn at the cap)."""
    if mode == "curvature":
        return profile.curvature
    cap = RADIUS_CAP * profile.smallest_radius if math.isfinite(profile.smallest_radius) else 1.0
    magnitude = np.abs(profile.curvature)
    return np.where(magnitude > 1.0 / cap, 1.0 / np.maximum(magnitude, 1e-300), cap)


class GraphWidget(QtWidgets.QWidget):
    """Plots a CurvatureProfile: y against arc length, joints dashed, a hover cursor."""

    def __init__(self, on_hover: Callable[[Optional[float]], None],
                 parent: Optional[QtWidgets.QWidget] = None) -> None:
        """``on_hover(s)``: called with the arc length under the mouse (None when it leaves)."""
        super().__init__(parent)
        self.setObjectName("EulerCurvatureGraphPlot")
        self.setMinimumSize(360, 200)
        self.setMouseTracking(True)
        self.profile = None
        self.mode = "curvature"
        self.cursor = None           # arc length of the hover cursor
        self.on_hover = on_hover

    def set_profile(self, profile: Optional[CurvatureProfile]) -> None:
        """Plot ``profile`` (None: an empty plot)."""
        self.profile = profile
        if self.cursor is not None and profile is not None:
            self.cursor = min(self.cursor, profile.length)
        self.update()

    def set_mode(self, mode: str) -> None:
        """Plot "curvature" or "radius" (of curvature)."""
        self.mode = mode
        self.update()

    def values(self) -> np.ndarray:
        """The plotted y values of the profile."""
        return plotted_values(self.profile, self.mode)

    def frame(self, size: Optional[QtCore.QSize] = None) -> QtCore.QRectF:
        """The plot's frame inside a picture of ``size`` (default: the widget's)."""
        size = size or self.size()
        left, top, right, bottom = MARGIN
        return QtCore.QRectF(left, top, max(size.width() - left - right, 1),
                             max(size.height() - top - bottom, 1))

    def _ranges(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """((s0, s1), (y0, y1)): the plotted ranges, zero always in view."""
        y = self.values()
        lo, hi = min(float(y.min()), 0.0), max(float(y.max()), 0.0)
        pad = 0.06 * (hi - lo) if hi > lo else 1.0
        below = lo < -1e-9 * (hi - lo)         # room below zero only for a real negative part
        return (0.0, max(self.profile.length, 1e-300)), (lo - pad if below else 0.0, hi + pad)

    def to_pixels(self, s: Sequence[float], y: Sequence[float],
                  size: Optional[QtCore.QSize] = None) -> tuple[np.ndarray, np.ndarray]:
        """Arc lengths and values -> pixel coordinates (arrays) in a picture of ``size``."""
        frame = self.frame(size)
        (s0, s1), (y0, y1) = self._ranges()
        px = frame.left() + (np.asarray(s, dtype=float) - s0) / (s1 - s0) * frame.width()
        py = frame.bottom() - (np.asarray(y, dtype=float) - y0) / (y1 - y0) * frame.height()
        return px, py

    def arc_length_at(self, x: float) -> float:
        """The arc length under pixel column x (clipped to the chain)."""
        frame = self.frame()
        (s0, s1), _ = self._ranges()
        w = min(max((x - frame.left()) / frame.width(), 0.0), 1.0)
        return s0 + w * (s1 - s0)

    def paintEvent(self, event: QtGui.QPaintEvent) -> None:
        """Qt: draw the plot."""
        painter = QtGui.QPainter(self)
        self.paint(painter, self.size())
        painter.end()

    def image(self, size: Optional[QtCore.QSize] = None) -> QtGui.QImage:
        """The plot drawn into a QImage of ``size`` (default: the widget's)."""
        size = size or self.size()
        image = QtGui.QImage(size, QtGui.QImage.Format.Format_RGB32)
        painter = QtGui.QPainter(image)
        self.paint(painter, size)
        painter.end()
        return image

    def paint(self, painter: QtGui.QPainter, size: QtCore.QSize) -> None:
        """Draw the plot on ``painter`` over a picture of ``size``."""
        painter.fillRect(QtCore.QRect(QtCore.QPoint(0, 0), size), QtGui.QColor(255, 255, 255))
        if self.profile is None:
            return
        painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, True)
        frame = self.frame(size)
        painter.setPen(QtGui.QPen(QtGui.QColor(0, 0, 0), 1))
        painter.drawRect(frame)
        (s0, s1), (y0, y1) = self._ranges()
        dashed = QtGui.QPen(_color(JOINT_COLOR), 1, QtCore.Qt.PenStyle.DashLine)
        painter.setPen(dashed)
        for x in self.to_pixels(self.profile.joints, np.zeros(len(self.profile.joints)), size)[0]:
            painter.drawLine(QtCore.QPointF(x, frame.top()), QtCore.QPointF(x, frame.bottom()))
        _, zero = self.to_pixels([0.0], [0.0], size)
        painter.setPen(QtGui.QPen(QtGui.QColor(0, 0, 0), 1))
        painter.drawLine(QtCore.QPointF(frame.left(), zero[0]), QtCore.QPointF(frame.right(), zero[0]))
        px, py = self.to_pixels(self.profile.arc_length, self.values(), size)
        painter.setPen(QtGui.QPen(_color(CURVE_COLOR), 2))
        painter.drawPolyline(QtGui.QPolygonF([QtCore.QPointF(x, y) for x, y in zip(px.tolist(), py.tolist())]))
        painter.setPen(QtGui.QPen(QtGui.QColor(0, 0, 0), 1))
        text = curvature_text if self.mode == "curvature" else length_text
        for value, anchor in ((y1, frame.top()), (y0, frame.bottom())):
            painter.drawText(QtCore.QRectF(0, anchor - 8, MARGIN[0] - 4, 16),
                             QtCore.Qt.AlignRight | QtCore.Qt.AlignVCenter, text(value))
        for value, align in ((s0, QtCore.Qt.AlignLeft), (s1, QtCore.Qt.AlignRight)):
            painter.drawText(QtCore.QRectF(frame.left(), frame.bottom() + 2, frame.width(), 16),
                             align | QtCore.Qt.AlignTop, length_text(value))
        painter.drawText(QtCore.QRectF(frame.left(), frame.bottom() + 16, frame.width(), 16),
                         QtCore.Qt.AlignHCenter | QtCore.Qt.AlignTop, "arc length")
        if self.cursor is not None:
            x, _ = self.to_pixels([self.cursor], [0.0], size)
            painter.setPen(QtGui.QPen(_color(CURSOR_COLOR), 1))
            painter.drawLine(QtCore.QPointF(x[0], frame.top()), QtCore.QPointF(x[0], frame.bottom()))

    def mouseMoveEvent(self, event: QtGui.QMouseEvent) -> None:
        """Qt: move the hover cursor, and the mark in the 3D view."""
        if self.profile is None:
            return
        position = event.position() if hasattr(event, "position") else event.pos()
        self.cursor = self.arc_length_at(position.x())
        self.update()
        self.on_hover(self.cursor)

    def leaveEvent(self, event: QtCore.QEvent) -> None:
        """Qt: remove the hover cursor and the mark."""
        self.cursor = None
        self.update()
        self.on_hover(None)


class SourceObserver:
    """Document observer: redraws the panel after each recompute of its source's document."""

    def __init__(self, panel: CurvatureGraphPanel) -> None:
        self.panel = panel

    def slotRecomputedDocument(self, doc: FreeCAD.Document) -> None:
        """A recompute of the source's document redraws the graph."""
        if self.panel.document_name == doc.Name:
            self.panel.refresh()

    def slotDeletedDocument(self, doc: FreeCAD.Document) -> None:
        """Closing the source's document closes the panel."""
        if self.panel.document_name == doc.Name:
            self.panel.close()


class CurvatureGraphPanel(QtWidgets.QDockWidget):
    """The docked curvature graph of one source (object, sub-element names)."""

    def __init__(self, sources: Sources, parent: Optional[QtWidgets.QWidget] = None) -> None:
        super().__init__("Curvature graph", parent)
        self.setObjectName(PANEL_NAME)
        self.setAttribute(QtCore.Qt.WidgetAttribute.WA_DeleteOnClose, True)
        self.sources = list(sources)
        self.document_name = self.sources[0][0].Document.Name
        self.profile = None
        self._marker = None
        body = QtWidgets.QWidget()
        layout = QtWidgets.QVBoxLayout(body)
        row = QtWidgets.QHBoxLayout()
        self.mode_combo = QtWidgets.QComboBox()
        self.mode_combo.setObjectName("graphMode")
        for key, text in MODES:
            self.mode_combo.addItem(text, key)
        self.mode_combo.currentIndexChanged.connect(self._mode_changed)
        row.addWidget(self.mode_combo)
        self.readout = QtWidgets.QLabel()
        self.readout.setObjectName("graphReadout")
        row.addWidget(self.readout, 1)
        for name, text, slot in (("exportPng", "PNG…", self._ask_png), ("exportCsv", "CSV…", self._ask_csv)):
            button = QtWidgets.QPushButton(text)
            button.setObjectName(name)
            button.setToolTip(f"Export the graph as {text[:3]}")
            button.clicked.connect(slot)
            row.addWidget(button)
        layout.addLayout(row)
        self.graph = GraphWidget(self.mark)
        layout.addWidget(self.graph, 1)
        self.setWidget(body)
        self.observer = SourceObserver(self)
        FreeCAD.addDocumentObserver(self.observer)
        self.refresh()

    def profile_source(self) -> list:
        """The sources as ``curvature_profile`` takes them (an object alone for all its edges)."""
        return [(obj, subs) if subs else obj for obj, subs in self.sources]

    def refresh(self) -> None:
        """Recompute the profile from the source and redraw (an error is shown in the read-out)."""
        from freecad_euler.app.curvature_profile import curvature_profile

        try:
            self.profile = curvature_profile(self.profile_source())
        except Exception as exc:
            self.profile = None
            self.graph.set_profile(None)
            self.readout.setText(messages.error_text(exc))
            return
        self.graph.set_profile(self.profile)
        p = self.profile
        kind = "signed, in the chain's plane" if p.planar else "unsigned, in space"
        peak = float(np.abs(p.curvature).max())
        low, high = (v if abs(v) > 1e-12 * peak else 0.0 for v in (p.min_curvature, p.max_curvature))
        self.readout.setText(f"min κ {curvature_text(low)}, max κ "
                             f"{curvature_text(high)}, smallest radius "
                             f"{length_text(p.smallest_radius) if math.isfinite(p.smallest_radius) else '∞'}"
                             f" ({kind})")

    def _mode_changed(self, index: int) -> None:
        """The mode combo's choice plotted."""
        self.graph.set_mode(self.mode_combo.itemData(index))

    def mark(self, s: Optional[float]) -> None:
        """Mark the point at arc length s in the 3D view (None: remove the mark)."""
        self._remove_marker()
        if s is None or self.profile is None:
            return
        gui_doc = FreeCADGui.getDocument(self.document_name)
        view = gui_doc.ActiveView if gui_doc is not None else None
        if view is None or not hasattr(view, "getSceneGraph"):
            return
        self._marker = (view.getSceneGraph(),
                        coin_draw.points_node([self.profile.point_at(s)], MARKER_COLOR, MARKER_SIZE,
                                              overlay=True, name=MARKER_NAME))
        self._marker[0].addChild(self._marker[1])

    def _remove_marker(self) -> None:
        """Remove the 3D view's mark, if any."""
        if self._marker is not None:
            scene, node = self._marker
            if scene.findChild(node) >= 0:
                scene.removeChild(node)
            self._marker = None

    def export_png(self, path: str) -> None:
        """The plot as a PNG picture of the size shown."""
        if not self.graph.image().save(path, "PNG"):
            raise OSError(f"cannot write {path}")

    def export_csv(self, path: str) -> None:
        """The plotted data: arc length, curvature, radius, point and whether a joint is there."""
        p = self.profile
        joints = set(np.round(p.joints, 12).tolist())
        with open(path, "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(["arc_length_mm", "curvature_per_mm", "radius_mm", "x_mm", "y_mm", "z_mm",
                             "joint"])
            for s, k, point in zip(p.arc_length.tolist(), p.curvature.tolist(), p.points.tolist()):
                radius = 1.0 / abs(k) if k else float("inf")
                writer.writerow([repr(s), repr(k), repr(radius), *map(repr, point),
                                 int(round(s, 12) in joints)])

    def _ask(self, what: str, pattern: str, export: Callable[[str], None]) -> None:
        """Ask for a file name (a file dialog) and ``export`` to it; a failure as a message."""
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self, f"Export the curvature graph as {what}",
                                                        "", pattern)
        if path:
            try:
                export(path)
            except OSError as exc:
                messages.show_error(str(exc))

    def _ask_png(self) -> None:
        """The PNG button."""
        self._ask("PNG", "PNG pictures (*.png)", self.export_png)

    def _ask_csv(self) -> None:
        """The CSV button."""
        self._ask("CSV", "CSV files (*.csv)", self.export_csv)

    def closeEvent(self, event: QtGui.QCloseEvent) -> None:
        """Qt: remove the mark and the document observer."""
        self._remove_marker()
        FreeCAD.removeDocumentObserver(self.observer)
        super().closeEvent(event)


def open_graph(sources: Sources) -> CurvatureGraphPanel:
    """Open (or replace) the docked curvature graph of ``sources`` [(object, [edge names])]."""
    mw = FreeCADGui.getMainWindow()
    for old in mw.findChildren(QtWidgets.QDockWidget, PANEL_NAME):
        old.close()
    panel = CurvatureGraphPanel(sources, mw)
    mw.addDockWidget(QtCore.Qt.DockWidgetArea.RightDockWidgetArea, panel)
    panel.show()
    return panel


def open_panel() -> Optional[CurvatureGraphPanel]:
    """The open curvature graph panel, or None."""
    for panel in FreeCADGui.getMainWindow().findChildren(QtWidgets.QDockWidget, PANEL_NAME):
        if panel.isVisible():
            return panel
    return None
