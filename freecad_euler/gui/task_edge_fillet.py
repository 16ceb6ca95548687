"""Task panel of the edge fillet (``resources/ui/edge_fillet.ui``): the base, the list of edges
(added from the 3D view's selection, removed from the list), size with units, second size,
method, live preview, OK / Cancel.

Nothing in the document changes while the panel is open: the preview is the rounded solid's edges,
drawn with temporary Coin nodes, computed (and checked) a moment after the last change.  OK makes
the fillet, or changes the edited one, in one undo step through console lines (``Gui.doCommand``);
Cancel leaves the document as it was.
"""

from __future__ import annotations

from typing import Any, Optional

import FreeCAD
import FreeCADGui

from freecad_euler.app.feature_proxy import transaction
from freecad_euler.core.methods import BEZIER
from freecad_euler.gui import console
from freecad_euler.gui.messages import CONTEXT, translate
from freecad_euler.gui.selection import is_euler_feature
from freecad_euler.gui.task_panel import TaskPanel

#: Milliseconds after the last change of a field before the preview is computed again.


def default_size(base: FreeCAD.DocumentObject, edges: list[str]) -> float:
    """A tenth of the shortest picked edge (1 mm without one), to two decimals."""
    lengths = []
    for name in edges:
        try:
            lengths.append(base.Shape.getElement(name).Length)
        except Exception:       # a name the shape does not have: the preview will say so
            continue
    return round(min(lengths) / 10.0, 2) if lengths and min(lengths) > 0.0 else 1.0


class EdgeFilletTaskPanel(TaskPanel):
    """A new edge fillet of ``base``'s ``edges``, or the edit of ``fillet``."""

    def __init__(self, *, base: Optional[FreeCAD.DocumentObject] = None, edges=(),
                 fillet: Optional[FreeCAD.DocumentObject] = None) -> None:
        self.fillet = fillet
        if fillet is not None:
            base, edges = fillet.Base[0], list(fillet.Base[1])
        if base is None:
            raise ValueError(translate(CONTEXT, "no solid to round"))
        super().__init__(base.Document)
        self.base = base
        self._load_form("edge_fillet", translate(CONTEXT, "Edge fillet"), "EulerFillet_EdgeFillet")
        self.edge_list = self._widget("edgeList")
        self.spins = {"size": self._widget("sizeSpin"), "size2": self._widget("size2Spin")}
        self.method = self._widget("methodCombo")
        self._fill(list(edges))
        self._preview_after_edits(self.spins.values(), [self.method])
        self._widget("addButton").clicked.connect(self.add_selected)
        self._widget("removeButton").clicked.connect(self.remove_highlighted)
        self.edge_list.itemSelectionChanged.connect(self._highlight)
        if fillet is not None:
            self._hide([fillet])
        self.update_preview()

    def _fill(self, edges: list[str]) -> None:
        self._widget("baseLabel").setText(translate(CONTEXT, "Base: <b>{}</b>").format(self.base.Label))
        for name in edges:
            self.edge_list.addItem(name)
        if self.fillet is not None:
            size, size2 = float(self.fillet.Size.Value), float(self.fillet.Size2.Value)
            method = self.fillet.Method
        else:
            size, size2, method = default_size(self.base, edges), 0.0, BEZIER
        self.spins["size"].setProperty("rawValue", size)
        self.spins["size2"].setProperty("rawValue", size2)
        self._fill_method_combo(self.method, method)

    # -- the edges ---------------------------------------------------------------
    def edges(self) -> list[str]:
        return [self.edge_list.item(row).text() for row in range(self.edge_list.count())]

    def add_selected(self) -> None:
        """Add the edges of the base selected in the 3D view (not listed yet)."""
        listed = set(self.edges())
        for sel in FreeCADGui.Selection.getSelectionEx():
            if sel.Object != self.base:
                continue
            for name in sel.SubElementNames:
                if name.startswith("Edge") and name not in listed:
                    self.edge_list.addItem(name)
                    listed.add(name)
        self._changed()

    def remove_highlighted(self) -> None:
        for item in self.edge_list.selectedItems():
            self.edge_list.takeItem(self.edge_list.row(item))
        self._changed()

    def _highlight(self) -> None:
        """Show the edges highlighted in the list as the 3D view's selection."""
        FreeCADGui.Selection.clearSelection()
        for item in self.edge_list.selectedItems():
            FreeCADGui.Selection.addSelection(self.base, item.text())

    # -- options ------------------------------------------------------------------
    def value(self, key: str) -> float:
        return float(self.spins[key].property("rawValue"))

    def options(self) -> dict[str, Any]:
        """The arguments of make_edge_fillet for the current fields (size: s or (s, s2))."""
        size, size2 = self.value("size"), self.value("size2")
        return dict(size=size if size2 in (0.0, size) else (size, size2), method=self.current_method().value)

    # -- preview ------------------------------------------------------------------
    def compute(self):
        from freecad_euler.app.edge_fillet_feature import build, check_edge_fillet_options

        built = build(self.base, self.edges(), **check_edge_fillet_options(**self.options()))
        return built.solid, built

    def _show_result(self, built) -> None:
        if built is None:
            self.result_label.setText("")
            return
        sizes = ", ".join(str(n) for n in sorted(set(built.polygon_sizes))) or "-"
        self.result_label.setText(translate(
            CONTEXT, "A valid G2 solid of {} faces; exact volume {} mm³; {} rounds, {} tangent chains, {} corner "
            "patches; Euler polygon sizes: {}").format(len(built.solid.Faces), f"{built.volume:.6g}",
                                                       len(built.rounds), len(built.chains), len(built.corners),
                                                       sizes))

    def _draw(self, solid) -> None:
        self.preview.show(solid)

    # -- the document change --------------------------------------------------------
    def apply(self) -> None:
        """Make the fillet, or change the edited one, as one undo step, through console lines."""
        from freecad_euler.app.edge_fillet_feature import check_edge_fillet_options, option_properties

        options = self.options()
        if self.fillet is None:
            name = translate(CONTEXT, "Edge fillet")
            lines = [console.call("make_edge_fillet", self.base, self.edges(), **options)]
        else:
            name = translate(CONTEXT, "Edit edge fillet")
            properties = {"Base": (self.base, self.edges()), **option_properties(check_edge_fillet_options(**options))}
            lines = console.assign(self.fillet, properties)
        with transaction(self.doc, name):
            added = console.new_objects(self.doc, lines + [console.recompute()])
        if self.fillet is None:
            self.fillet = next(o for o in added if is_euler_feature(o, "EulerEdgeFillet"))
