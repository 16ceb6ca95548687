"""Task panel of the Euler blend between two edges: method, continuity, flips, live preview."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Optional, Sequence

from freecad_euler.app.blend_feature import CONTINUITY_VALUES
from freecad_euler.app.feature_proxy import transaction
from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from freecad_euler.core.methods import BEZIER
from freecad_euler.gui import console
from freecad_euler.gui.messages import CONTEXT, translate
from freecad_euler.gui.selection import is_euler_feature
from freecad_euler.gui.task_panel import TaskPanel

if TYPE_CHECKING:
    import FreeCAD
    import Part
    from PySide import QtGui

    from freecad_euler.core.methods import MethodLike

#: An edge link: (object, [sub-element name]).
Link = tuple["FreeCAD.DocumentObject", Sequence[str]]


def _link_text(link: Link) -> str:
    """"Label.Edge1" (the label alone for a whole object)."""
    obj, subs = link
    return f"{obj.Label}.{subs[0]}" if subs else obj.Label


class BlendTaskPanel(TaskPanel):
    """New blend from two edges, or the edit of an existing ``EulerBlend``."""

    def __init__(self, *, edges: Optional[Sequence[object]] = None,
                 blend: Optional[FreeCAD.DocumentObject] = None, method: MethodLike = BEZIER) -> None:
        """A new blend of ``edges`` (two links, see ``polyline_source.split_base``), or the edit
        of ``blend``."""
        self.blend = blend
        if blend is not None:
            edges = [blend.EdgeA, blend.EdgeB]
        if not edges or len(edges) != 2:
            raise ValueError(translate(CONTEXT, "pick two edges: the blend leaves the first and joins the second"))
        from freecad_euler.app.polyline_source import split_base

        self.edges = [split_base(link) for link in edges]
        super().__init__(self.edges[0][0].Document)
        self._build_form(blend, method)
        if blend is not None:           # the edited blend is previewed instead
            self._hide([blend])
        self.update_preview()

    def _build_form(self, blend: Optional[FreeCAD.DocumentObject], method: MethodLike) -> QtGui.QWidget:
        """The form of ``blend.ui`` with the edited blend's values (or the defaults), wired."""
        form = self._load_form("blend", translate(CONTEXT, "Euler blend"), "EulerFillet_BlendFeature")
        edges = translate(CONTEXT, "From the end of <b>{}</b> to the start of <b>{}</b>")
        self._widget("edgesLabel").setText(edges.format(_link_text(self.edges[0]), _link_text(self.edges[1])))
        self.method = self._widget("methodCombo")
        self._fill_method_combo(self.method, blend.Method if blend else method)
        self.continuity = self._widget("continuityCombo")
        self._fill_continuity_combo(self.continuity, blend.Continuity if blend else "G1")
        self.reverse_a = self._widget("reverseACheck")
        self.reverse_b = self._widget("reverseBCheck")
        self.max_polygon_size = self._widget("maxPolygonSizeSpin")
        self._init_max_polygon_size(self.max_polygon_size,
                                    blend.MaxPolygonSize if blend else DEFAULT_MAX_POLYGON_SIZE)
        self.comb = self._widget("combCheck")
        self.comb.setChecked(blend is None)
        if blend is not None:
            self.reverse_a.setChecked(bool(blend.ReverseA))
            self.reverse_b.setChecked(bool(blend.ReverseB))
            self.comb.setVisible(False)
        for signal in (self.method.currentIndexChanged, self.continuity.currentIndexChanged, self.reverse_a.toggled,
                       self.reverse_b.toggled, self.max_polygon_size.valueChanged, self.comb.toggled):
            signal.connect(self._changed)
        return form

    def options(self) -> dict[str, Any]:
        """The options of make_blend / build_blend, as the panel shows them."""
        return dict(method=self.current_method().value,
                    reverse_a=self.reverse_a.isChecked(), reverse_b=self.reverse_b.isChecked(),
                    max_polygon_size=int(self.max_polygon_size.value()),
                    continuity=self.continuity.itemData(self.continuity.currentIndex()))

    @staticmethod
    def _fill_continuity_combo(combo: QtGui.QComboBox, value: str) -> None:
        """The continuities as the combo's items (text, enumeration value), ``value`` current."""
        labels = {"G1": translate(CONTEXT, "G1: tangents match (space edges too)"),
                  "G2": translate(CONTEXT, "G2: curvatures match too (edges in one plane)")}
        for entry in CONTINUITY_VALUES:
            combo.addItem(labels[entry], entry)
        combo.setCurrentIndex(max(combo.findData(value), 0))

    # -- computing and drawing -----------------------------------------------
    def compute(self) -> tuple[Part.Edge, Any]:
        """-> (Part.Edge, core result) for the current options; raises on bad input."""
        from freecad_euler.app.blend_feature import build_blend

        return build_blend(*self.edges, **self.options())

    def _show_result(self, result: Any) -> None:
        """The blend's degree and polygon size (and what its continuity tells) below the form;
        nothing after a failure (None)."""
        if result is None:
            self.result_label.setText("")
            return
        continuity = self.continuity.itemData(self.continuity.currentIndex())
        text = translate(CONTEXT, "{}: Degree {} (Euler polygon n = {}); interior curvature extrema: {}; "
                                  "tangents {}° off the middle plane").format(
            continuity, result.degree, result.polygon_size, result.extrema,
            f"{math.degrees(abs(result.elevation)):.3g}")
        self.result_label.setText(text)

    def _draw(self, edge: Part.Edge) -> None:
        """Preview the blend (with its comb unless unchecked or an edit)."""
        self.preview.show(edge, comb=self.comb.isChecked() and self.comb.isVisible())

    # -- the document change -------------------------------------------------
    def apply(self) -> None:
        """Make the blend, or change the edited one, as one undo step, through console lines."""
        from freecad_euler.app.blend_feature import PROPERTIES

        options = self.options()
        if self.blend is None:
            name = translate(CONTEXT, "Euler blend")
            lines = [console.call("make_blend", *self.edges, **options, comb=self.comb.isChecked(),
                                  **console.container_keywords())]
        else:
            name = translate(CONTEXT, "Edit Euler blend")
            lines = console.assign(self.blend, {PROPERTIES[key]: value for key, value in options.items()})
        with transaction(self.doc, name):
            added = console.new_objects(self.doc, lines + [console.recompute()])
        if self.blend is None:
            self.blend = next(o for o in added if is_euler_feature(o, "EulerBlend"))
