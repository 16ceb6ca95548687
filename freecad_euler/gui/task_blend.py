"""Task panel of the Euler blend between two edges: method, flips, live preview."""

import math

from PySide import QtGui

from freecad_euler.app.feature_proxy import transaction
from freecad_euler.gui.task_panel import TaskPanel


def _link_text(link):
    obj, subs = link
    return f"{obj.Label}.{subs[0]}" if subs else obj.Label


class BlendTaskPanel(TaskPanel):
    """New blend from two edges, or the edit of an existing ``EulerBlend``."""

    def __init__(self, *, edges=None, blend=None, method="Bezier"):
        self.blend = blend
        if blend is not None:
            edges = [blend.EdgeA, blend.EdgeB]
        if not edges or len(edges) != 2:
            raise ValueError("pick two edges: the blend leaves the first and joins the second")
        from freecad_euler.app.polyline_source import split_base

        self.edges = [split_base(link) for link in edges]
        super().__init__(self.edges[0][0].Document)
        self.form = self._build_form(blend, method)
        if blend is not None:           # the edited blend is previewed instead
            self._hide([blend])
        self.update_preview()

    def _build_form(self, blend, method):
        form = self._new_form("Euler blend", "EulerFillet_BlendFeature")
        layout = QtGui.QFormLayout(form)
        label = QtGui.QLabel(f"From the end of <b>{_link_text(self.edges[0])}</b> to the start "
                             f"of <b>{_link_text(self.edges[1])}</b>")
        label.setObjectName("edgesLabel")
        label.setWordWrap(True)
        layout.addRow(label)
        self.method = self._method_combo(blend.Method if blend else method)
        layout.addRow("Method", self.method)
        self.reverse_a = QtGui.QCheckBox("Leave the first edge from its start")
        self.reverse_a.setObjectName("reverseACheck")
        self.reverse_b = QtGui.QCheckBox("Join the second edge at its end")
        self.reverse_b.setObjectName("reverseBCheck")
        self.max_degree = self._max_degree_spin(20)
        self.comb = self._comb_check(blend is None)
        if blend is not None:
            self.reverse_a.setChecked(bool(blend.ReverseA))
            self.reverse_b.setChecked(bool(blend.ReverseB))
            self.max_degree.setValue(int(blend.MaxDegree))
            self.comb.setVisible(False)
        layout.addRow(self.reverse_a)
        layout.addRow(self.reverse_b)
        layout.addRow("Max degree", self.max_degree)
        layout.addRow(self.comb)
        self._add_status_labels(layout.addRow)
        for signal in (self.method.currentIndexChanged, self.reverse_a.toggled,
                       self.reverse_b.toggled, self.max_degree.valueChanged, self.comb.toggled):
            signal.connect(self._changed)
        return form

    def options(self):
        return dict(method=self.method.itemData(self.method.currentIndex()),
                    reverse_a=self.reverse_a.isChecked(), reverse_b=self.reverse_b.isChecked(),
                    max_degree=int(self.max_degree.value()))

    # -- computing and drawing -----------------------------------------------
    def compute(self):
        """-> (Part.Edge, core result) for the current options; raises on bad input."""
        from freecad_euler.app.blend_feature import build_blend

        return build_blend(*self.edges, **self.options())

    def _show_result(self, result):
        if result is None:
            self.result_label.setText("")
            return
        self.result_label.setText(f"Degree {result.degree} (Euler polygon n = {result.polygon_size}); "
                                  f"tangents {math.degrees(abs(result.elevation)):.3g}° "
                                  "off the middle plane")

    def _draw(self, edge):
        self.preview.show(edge, comb=self.comb.isChecked() and self.comb.isVisible())

    # -- the document change -------------------------------------------------
    def apply(self):
        """Make the blend, or change the edited one, as one undo step."""
        options = self.options()
        with transaction(self.doc, "Edit Euler blend" if self.blend is not None else "Euler blend"):
            if self.blend is None:
                from freecad_euler.app.api import make_blend

                self.blend = make_blend(*self.edges, comb=self.comb.isChecked(), **options)
            else:
                for key, prop in (("method", "Method"), ("reverse_a", "ReverseA"),
                                  ("reverse_b", "ReverseB"), ("max_degree", "MaxDegree")):
                    setattr(self.blend, prop, options[key])
            self.doc.recompute()
