"""Temporary Coin drawing of a result that is not in the document yet."""

from __future__ import annotations

from typing import TYPE_CHECKING, Iterable, Optional

import FreeCADGui

from freecad_euler.gui import coin_draw

if TYPE_CHECKING:
    import FreeCAD
    import Part
    from pivy import coin

PREVIEW_COLOR = (0.95, 0.45, 0.05)
PREVIEW_WIDTH = 3.0


class Preview:
    """Draws a shape (and optionally its curvature comb) in a document's 3D view."""

    def __init__(self, doc: FreeCAD.Document) -> None:
        self.doc = doc
        self._scene = None
        self._nodes = []

    def _view(self) -> Optional[object]:
        """The document's active 3D view (a View3DInventor), or None."""
        gui_doc = FreeCADGui.getDocument(self.doc.Name)
        view = gui_doc.ActiveView if gui_doc is not None else None
        return view if view is not None and hasattr(view, "getSceneGraph") else None

    def show(self, shape: Part.Shape, *, comb: bool = False, comb_scale: float = 0.0) -> None:
        """Draw ``shape`` (and its curvature comb: teeth, envelope and curvature maxima, with
        ``comb_scale`` the tooth length per unit curvature, 0 = automatic) instead of what the
        preview showed."""
        from freecad_euler.gui.view_comb import (ENVELOPE_COLOR, ENVELOPE_EXTRA_WIDTH, EXTREMUM_COLOR,
                                                 EXTREMUM_SIZE, LINE_WIDTH, TEETH_COLOR)

        self.clear()
        view = self._view()
        if view is None:
            return
        self._scene = view.getSceneGraph()
        nodes = [coin_draw.polylines_node(coin_draw.shape_polylines(shape), PREVIEW_COLOR,
                                          PREVIEW_WIDTH, name="EulerFilletPreview")]
        if comb:
            from freecad_euler.app.comb_feature import comb_drawing
            from freecad_euler.app.edge_geometry import curvature_maxima

            teeth, envelope = comb_drawing(shape.Edges, scale=float(comb_scale)).runs()
            nodes.append(coin_draw.polylines_node(teeth, TEETH_COLOR, LINE_WIDTH, overlay=True,
                                                  name="EulerFilletPreviewTeeth"))
            nodes.append(coin_draw.polylines_node(envelope, ENVELOPE_COLOR,
                                                  LINE_WIDTH + ENVELOPE_EXTRA_WIDTH, overlay=True,
                                                  name="EulerFilletPreviewEnvelope"))
            marks = [p for p, _ in curvature_maxima(shape.Edges)]
            nodes.append(coin_draw.points_node(marks, EXTREMUM_COLOR, EXTREMUM_SIZE, overlay=True,
                                               name="EulerFilletPreviewExtrema"))
        for node in nodes:
            self._scene.addChild(node)
        self._nodes = nodes

    def clear(self) -> None:
        """Remove the preview's drawing from the scene."""
        if self._scene is not None:
            for node in self._nodes:
                if self._scene.findChild(node) >= 0:
                    self._scene.removeChild(node)
        self._nodes = []


def hide_drawings(objects: Iterable[FreeCAD.DocumentObject]) -> list[tuple[coin.SoSwitch, int]]:
    """Hide the objects' 3D drawings (Coin only, no document change); returns a restore token."""
    hidden = []
    for obj in objects:
        switch = getattr(getattr(obj, "ViewObject", None), "SwitchNode", None)
        if switch is not None:
            hidden.append((switch, switch.whichChild.getValue()))
            switch.whichChild = -1
    return hidden


def restore_drawings(hidden: Iterable[tuple[coin.SoSwitch, int]]) -> None:
    """Show again the drawings ``hide_drawings`` hid (its token)."""
    for switch, value in hidden:
        switch.whichChild = value
