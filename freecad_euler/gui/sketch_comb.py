"""Live combs in Sketcher edit mode: the combs of a sketch follow its edits at once.

What the Sketcher gives Python: while a point or an edge is dragged,
``ViewProviderSketch`` moves the geometry of its solver's own copy and draws
that; no property of the sketch changes until the mouse is released.  On the
release the Sketcher commits the drag (``movePoint``), which sets the sketch's
``Geometry``, as each dimension edit (``setDatum``), each new constraint and
each undo in the sketch do.  The sketch's ``Shape`` only follows at its next
recompute (when the sketch is left, or with the Sketcher's auto-recompute).

So the combs follow at each release and each dimension edit, not during the
drag: while a sketch is in edit, an App document observer watches its
``Geometry`` and, on each change, has every ``CurvatureComb`` whose source is
that sketch (the whole sketch or some of its edges) drawn from the sketch's
current geometry -- the App layer computes the drawing (``comb_drawing`` with
the comb's own options), the comb's view provider redraws its Coin nodes.
Nothing is recomputed, no transaction is opened, the document is not touched.
When the sketch leaves edit mode the combs draw their (recomputed) Shapes again.
"""

from __future__ import annotations

import FreeCAD
import FreeCADGui

from freecad_euler.app.comb_feature import comb_drawing, comb_options, sketch_comb_geometry, sketch_edges
from freecad_euler.core.errors import EulerFilletError

SKETCH_TYPE = "Sketcher::SketchObject"
WATCHED = ("Geometry", "Placement")


def combs_of(sketch: FreeCAD.DocumentObject) -> list[FreeCAD.DocumentObject]:
    """The CurvatureComb objects of the sketch's document whose source is the sketch."""
    from freecad_euler.gui.selection import is_euler_feature

    return [o for o in sketch.Document.Objects
            if is_euler_feature(o, "CurvatureComb") and o.Source is not None and o.Source[0] is sketch]


class LiveSketchCombs:
    """App document observer of one sketch in edit: redraws its combs on each change of
    its geometry.  The geometry each comb shows is found once, when the edit starts."""

    def __init__(self, sketch: FreeCAD.DocumentObject) -> None:
        self.sketch = sketch
        self.geometry = {}
        for comb in combs_of(sketch):
            try:
                self.geometry[comb.Name] = sketch_comb_geometry(comb)
            except EulerFilletError:        # a broken source: the comb reports it itself
                continue

    def slotChangedObject(self, obj: FreeCAD.DocumentObject, prop: str) -> None:
        """A change of the sketch's geometry or placement redraws its combs."""
        if obj is self.sketch and prop in WATCHED:
            self.redraw()

    def combs(self) -> list[tuple[FreeCAD.DocumentObject, list[int]]]:
        """(comb, indices of the sketch geometry it shows) of the combs still in the document."""
        doc = self.sketch.Document
        return [(doc.getObject(name), indices) for name, indices in self.geometry.items()
                if doc.getObject(name) is not None]

    def redraw(self) -> None:
        """Draw each comb from the sketch's current geometry (nothing is recomputed)."""
        for comb, indices in self.combs():
            edges = sketch_edges(self.sketch, indices)
            try:
                drawing = comb_drawing(edges, **comb_options(comb))
            except EulerFilletError:        # e.g. teeth too long for this geometry: keep the last
                continue
            comb.ViewObject.Proxy.show_live(drawing, edges)

    def end(self) -> None:
        """The combs draw their own Shapes again."""
        for comb, _ in self.combs():
            comb.ViewObject.Proxy.end_live()


def _key(obj: FreeCAD.DocumentObject) -> tuple[str, str]:
    """(document name, object name): an object's key that outlives its Python wrapper."""
    return obj.Document.Name, obj.Name


class SketchEditWatcher:
    """Gui document observer: starts a ``LiveSketchCombs`` when a sketch enters edit mode
    and ends it when the sketch leaves."""

    def __init__(self) -> None:
        self.live = {}      # (document name, sketch name) -> LiveSketchCombs

    def slotInEdit(self, vobj: FreeCAD.ViewObject) -> None:
        """A sketch with combs entering edit mode: watch its geometry."""
        sketch = vobj.Object
        if sketch.TypeId != SKETCH_TYPE or _key(sketch) in self.live:
            return
        observer = LiveSketchCombs(sketch)
        if observer.geometry:
            FreeCAD.addDocumentObserver(observer)
            self.live[_key(sketch)] = observer

    def slotResetEdit(self, vobj: FreeCAD.ViewObject) -> None:
        """The sketch leaving edit mode: stop watching, its combs draw their Shapes again."""
        observer = self.live.pop(_key(vobj.Object), None)
        if observer is not None:
            FreeCAD.removeDocumentObserver(observer)
            observer.end()

    def slotDeletedDocument(self, gui_document: object) -> None:
        """Stop watching the sketches of a closed document."""
        name = gui_document.Document.Name
        for key in [k for k in self.live if k[0] == name]:
            FreeCAD.removeDocumentObserver(self.live.pop(key))


WATCHER = SketchEditWatcher()


def install() -> None:
    """Register the watcher with the GUI (once)."""
    if not getattr(WATCHER, "installed", False):
        FreeCADGui.addDocumentObserver(WATCHER)
        WATCHER.installed = True
