"""Task panel of the Euler blend between two edges: method, flips, live preview."""

import FreeCADGui
from PySide import QtGui

from freecad_euler.gui import messages, preview
from freecad_euler.gui.icons import icon_path
from freecad_euler.gui.task_fillet import ERROR_STYLE, METHODS


def _link_text(link):
    obj, sub = link[0], (link[1][0] if isinstance(link[1], (list, tuple)) and link[1] else link[1])
    return f"{obj.Label}.{sub}" if sub else obj.Label


class BlendTaskPanel:
    """New blend from two edges, or the edit of an existing ``EulerBlend``."""

    def __init__(self, *, edges=None, blend=None, method="Bezier"):
        self.blend = blend
        if blend is not None:
            edges = [blend.EdgeA, blend.EdgeB]
        if not edges or len(edges) != 2:
            raise ValueError("pick two edges: the blend leaves the first and joins the second")
        self.edges = [(link[0], list(link[1]) if isinstance(link[1], (list, tuple)) else [link[1]])
                      for link in edges]
        self.doc = self.edges[0][0].Document
        self.preview = preview.Preview(self.doc)
        self.error = ""
        self.result = None
        self.dialog = None
        self.closed_with = None
        self._reported = ""
        self.form = self._build_form(blend, method)
        self._hidden = preview.hide_drawings([blend]) if blend is not None else []
        self.update_preview()

    def _build_form(self, blend, method):
        form = QtGui.QWidget()
        form.setObjectName("EulerFilletTaskPanel")
        form.setWindowTitle("Euler blend")
        form.setWindowIcon(QtGui.QIcon(icon_path("EulerFillet_BlendFeature")))
        layout = QtGui.QFormLayout(form)
        label = QtGui.QLabel(f"From the end of <b>{_link_text(self.edges[0])}</b> to the start "
                             f"of <b>{_link_text(self.edges[1])}</b>")
        label.setObjectName("edgesLabel")
        label.setWordWrap(True)
        layout.addRow(label)
        self.method = QtGui.QComboBox()
        self.method.setObjectName("methodCombo")
        for value, text in METHODS:
            self.method.addItem(text, value)
        self.method.setCurrentIndex(max(self.method.findData(blend.Method if blend else method), 0))
        layout.addRow("Method", self.method)
        self.reverse_a = QtGui.QCheckBox("Leave the first edge from its start")
        self.reverse_a.setObjectName("reverseACheck")
        self.reverse_b = QtGui.QCheckBox("Join the second edge at its end")
        self.reverse_b.setObjectName("reverseBCheck")
        self.max_degree = QtGui.QSpinBox()
        self.max_degree.setObjectName("maxDegreeSpin")
        self.max_degree.setRange(4, 40)
        self.max_degree.setValue(20)
        self.comb = QtGui.QCheckBox("Show a curvature comb")
        self.comb.setObjectName("combCheck")
        self.comb.setChecked(blend is None)
        if blend is not None:
            self.reverse_a.setChecked(bool(blend.ReverseA))
            self.reverse_b.setChecked(bool(blend.ReverseB))
            self.max_degree.setValue(int(blend.MaxDegree))
            self.comb.setVisible(False)
        layout.addRow(self.reverse_a)
        layout.addRow(self.reverse_b)
        layout.addRow("Max degree", self.max_degree)
        layout.addRow(self.comb)
        self.result_label = QtGui.QLabel()
        self.result_label.setObjectName("resultLabel")
        self.result_label.setWordWrap(True)
        layout.addRow(self.result_label)
        self.error_label = QtGui.QLabel()
        self.error_label.setObjectName("errorLabel")
        self.error_label.setWordWrap(True)
        self.error_label.setStyleSheet(ERROR_STYLE)
        self.error_label.setVisible(False)
        layout.addRow(self.error_label)
        for signal in (self.method.currentIndexChanged, self.reverse_a.toggled,
                       self.reverse_b.toggled, self.max_degree.valueChanged, self.comb.toggled):
            signal.connect(self._changed)
        return form

    def options(self):
        return dict(method=self.method.itemData(self.method.currentIndex()),
                    reverse_a=self.reverse_a.isChecked(), reverse_b=self.reverse_b.isChecked(),
                    max_degree=int(self.max_degree.value()))

    def _changed(self, *_):
        self.update_preview()

    def update_preview(self):
        from freecad_euler.app.blend_feature import build_blend

        self.preview.clear()
        try:
            edge, result = build_blend(*self.edges, **self.options())
        except Exception as exc:       # shown as text, never raised
            self.result = None
            self._set_error(messages.error_text(exc))
            self.result_label.setText("")
            return False
        self.result = result
        self._set_error("")
        self.result_label.setText(f"Degree {result.degree} (Euler polygon n = {result.n}); "
                                  f"tangents {abs(result.elevation) * 57.29577951308232:.3g}° "
                                  "off the middle plane")
        self.preview.show(edge, comb=self.comb.isChecked() and self.comb.isVisible())
        return True

    def _set_error(self, text):
        self.error = text
        self.error_label.setText(text)
        self.error_label.setVisible(bool(text))
        if text and text != self._reported:
            messages.report_error(text)
        self._reported = text

    def getStandardButtons(self):
        return int(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)

    def accept(self):
        if not self.update_preview():
            messages.report_error(f"nothing was changed: {self.error}")
            return False
        doc = self.doc
        doc.openTransaction("Edit Euler blend" if self.blend is not None else "Euler blend")
        try:
            if self.blend is None:
                from freecad_euler.app.api import make_blend

                self.blend = make_blend(*self.edges, comb=self.comb.isChecked(), **self.options())
            else:
                for key, prop in (("method", "Method"), ("reverse_a", "ReverseA"),
                                  ("reverse_b", "ReverseB"), ("max_degree", "MaxDegree")):
                    setattr(self.blend, prop, self.options()[key])
            doc.recompute()
        except Exception as exc:
            doc.abortTransaction()
            self._set_error(messages.error_text(exc))
            return False
        doc.commitTransaction()
        self._finish("accepted")
        return True

    def reject(self):
        self._finish("rejected")
        return True

    def _finish(self, how):
        self.preview.clear()
        preview.restore_drawings(self._hidden)
        self._hidden = []
        self.closed_with = how
        gui_doc = FreeCADGui.getDocument(self.doc.Name)
        if gui_doc is not None and gui_doc.getInEdit() is not None:
            gui_doc.resetEdit()       # unsetEdit closes the dialog
        else:
            FreeCADGui.Control.closeDialog()
