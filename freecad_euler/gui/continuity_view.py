"""The continuity check: a panel with the class and figures of every edge of a solid
(``app.continuity.edge_continuity``) and the edges drawn over the 3D view in their class's colour.

Nothing in the document changes: the coloured edges are temporary Coin nodes (overlays drawn on
top of the solid), removed when the panel closes.  Picking a row selects that edge in the 3D view.
"""

import FreeCADGui
from PySide import QtGui

from freecad_euler.app.continuity import ANGLE_TOLERANCE, CLASSES, CURVATURE_TOLERANCE, continuity_counts, edge_continuity
from freecad_euler.gui import coin_draw
from freecad_euler.gui.icons import icon_path
from freecad_euler.gui.messages import CONTEXT, QT_TRANSLATE_NOOP, translate

COLORS = {"G2": (0.10, 0.65, 0.20), "G1": (1.0, 0.55, 0.0), "G0": (0.85, 0.10, 0.10), "gap": (0.75, 0.0, 0.75)}
LABELS = {
    "G2": QT_TRANSLATE_NOOP("EulerFillet", "G2: curvature continuous"),
    "G1": QT_TRANSLATE_NOOP("EulerFillet", "G1: tangent, the curvature jumps"),
    "G0": QT_TRANSLATE_NOOP("EulerFillet", "G0: the faces meet at an angle"),
    "gap": QT_TRANSLATE_NOOP("EulerFillet", "gap: the faces do not meet"),
}
LINE_WIDTH = 5.0
NODE_NAME = "EulerFilletContinuity"
COLUMNS = (QT_TRANSLATE_NOOP("EulerFillet", "Edge"), QT_TRANSLATE_NOOP("EulerFillet", "Class"),
           QT_TRANSLATE_NOOP("EulerFillet", "Gap (mm)"), QT_TRANSLATE_NOOP("EulerFillet", "Angle (rad)"),
           QT_TRANSLATE_NOOP("EulerFillet", "Jump across (1/mm)"), QT_TRANSLATE_NOOP("EulerFillet", "Jump along (1/mm)"))


def container_placement(obj):
    """Where the object's shape coordinates are in the 3D view (a Body's or App::Part's placement)."""
    return obj.getGlobalPlacement().multiply(obj.Placement.inverse())


class ContinuityPanel:
    """The continuity check of one object (a task dialog with a Close button)."""

    def __init__(self, obj):
        self.obj = obj
        self.doc = obj.Document
        self.records = edge_continuity(obj.Shape)
        self.form = self._build_form()
        self.nodes = []
        self._draw()

    def _build_form(self):
        form = QtGui.QWidget()
        form.setObjectName("EulerFilletTaskPanel")
        form.setWindowTitle(translate(CONTEXT, "Continuity check"))
        form.setWindowIcon(QtGui.QIcon(icon_path("EulerFillet_Continuity")))
        layout = QtGui.QVBoxLayout(form)
        title = QtGui.QLabel(translate(CONTEXT, "<b>{}</b>: {} edges between two faces").format(
            self.obj.Label, len(self.records)))
        title.setObjectName("objectLabel")
        layout.addWidget(title)
        counts = continuity_counts(self.records)
        self.legend = {}
        for name in reversed(CLASSES):
            label = QtGui.QLabel(f"<span style='color:{self._html(name)}'>&#9632;&#9632;</span> "
                                 + translate(CONTEXT, LABELS[name]) + f": {counts[name]}")
            label.setObjectName(f"legend{name}")
            layout.addWidget(label)
            self.legend[name] = label
        note = QtGui.QLabel(translate(CONTEXT, "G1 and G2 need normals within {} rad; G2 curvature jumps "
                                      "within {} / size").format(f"{ANGLE_TOLERANCE:g}", f"{CURVATURE_TOLERANCE:g}"))
        note.setWordWrap(True)
        layout.addWidget(note)
        self.table = QtGui.QTableWidget(len(self.records), len(COLUMNS))
        self.table.setObjectName("continuityTable")
        self.table.setHorizontalHeaderLabels([translate(CONTEXT, c) for c in COLUMNS])
        self.table.verticalHeader().setVisible(False)
        self.table.setEditTriggers(QtGui.QAbstractItemView.NoEditTriggers)
        self.table.setSelectionBehavior(QtGui.QAbstractItemView.SelectRows)
        for row, record in enumerate(self.records):
            values = (record.edge, record.continuity, f"{record.gap:.2e}", f"{record.angle:.2e}",
                      f"{record.jump_across:.3g}", f"{record.jump_along:.3g}")
            for column, text in enumerate(values):
                item = QtGui.QTableWidgetItem(text)
                if column == 1:
                    item.setForeground(QtGui.QBrush(QtGui.QColor(self._html(record.continuity))))
                self.table.setItem(row, column, item)
        self.table.resizeColumnsToContents()
        self.table.itemSelectionChanged.connect(self._select_edge)
        layout.addWidget(self.table)
        return form

    @staticmethod
    def _html(name):
        return "#" + "".join(f"{round(255 * c):02x}" for c in COLORS[name])

    def _draw(self):
        view = FreeCADGui.getDocument(self.doc.Name).ActiveView
        if view is None or not hasattr(view, "getSceneGraph"):
            return
        self.scene = view.getSceneGraph()
        placement = container_placement(self.obj)
        edges = self.obj.Shape.Edges
        for name in CLASSES:
            runs = [coin_draw.edge_polyline(edges[int(r.edge[4:]) - 1]) for r in self.records if r.continuity == name]
            if not runs:
                continue
            node = coin_draw.polylines_node(coin_draw.transformed(runs, placement), COLORS[name], LINE_WIDTH,
                                            overlay=True, name=f"{NODE_NAME}_{name}")
            self.scene.addChild(node)
            self.nodes.append(node)

    def _select_edge(self):
        rows = sorted({index.row() for index in self.table.selectedIndexes()})
        FreeCADGui.Selection.clearSelection()
        for row in rows:
            FreeCADGui.Selection.addSelection(self.doc.Name, self.obj.Name, self.records[row].edge)

    def clear(self):
        for node in self.nodes:
            if self.scene.findChild(node) >= 0:
                self.scene.removeChild(node)
        self.nodes = []

    # -- FreeCAD task dialog interface ---------------------------------------
    def getStandardButtons(self):
        return QtGui.QDialogButtonBox.Close

    def reject(self):
        self.clear()
        FreeCADGui.Control.closeDialog()
        return True

    def accept(self):
        return self.reject()
