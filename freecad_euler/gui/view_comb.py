"""View provider of the ``CurvatureComb`` feature: a light-blue overlay.

The comb's teeth and envelope are drawn with their own Coin nodes (display
mode "Comb") inside an ``SoAnnotation``, so that solids in front of the
curve do not hide them; the curvature-extremum point of each fillet is
marked with a dot.  Colours, line width and what is shown are view
properties.  The drawing is rebuilt whenever the comb's Shape changes,
i.e. whenever the comb (and with it the fillet it shows) recomputes, and
from a drawing of the source's current geometry that ``show_live`` hands
it while the comb's sketch is in Sketcher edit mode (``sketch_comb``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from freecad_euler.gui import coin_draw
from freecad_euler.gui.icons import icon_path
from freecad_euler.gui.view_base import PlainViewProvider

if TYPE_CHECKING:
    import FreeCAD
    import Part

    from freecad_euler.app.comb_feature import CombDrawing

MODE = "Comb"
TEETH_COLOR = (0.55, 0.78, 1.0)       # light blue
ENVELOPE_COLOR = (0.30, 0.60, 0.95)   # a deeper light blue
EXTREMUM_COLOR = (0.85, 0.10, 0.10)
LINE_WIDTH = 1.5                      # of the teeth; the envelope is half a pixel wider
ENVELOPE_EXTRA_WIDTH = 0.5
EXTREMUM_SIZE = 9.0

VIEW_PROPERTIES = (
    ("App::PropertyColor", "TeethColor", "Colour of the comb's teeth", TEETH_COLOR),
    ("App::PropertyColor", "EnvelopeColor", "Colour of the envelope through the tooth tips",
     ENVELOPE_COLOR),
    ("App::PropertyColor", "ExtremumColor", "Colour of the curvature-extremum marks",
     EXTREMUM_COLOR),
    ("App::PropertyFloat", "CombLineWidth", "Line width of teeth and envelope, in pixels",
     LINE_WIDTH),
    ("App::PropertyFloat", "ExtremumSize", "Size of the curvature-extremum marks, in pixels",
     EXTREMUM_SIZE),
    ("App::PropertyBool", "ShowTeeth", "Draw the teeth", True),
    ("App::PropertyBool", "ShowEnvelope", "Draw the envelope", True),
    ("App::PropertyBool", "ShowExtremum", "Mark the curvature extremum of each fillet", True),
    ("App::PropertyBool", "ShowRadius", "Label each curvature-extremum mark with the radius of "
                                        "curvature there", False),
    ("App::PropertyBool", "Overlay", "Draw the comb on top of solids", True),
)
VIEW_NAMES = {spec[1] for spec in VIEW_PROPERTIES}


def add_view_properties(vobj: FreeCAD.ViewObject) -> None:
    """Add the comb's view properties (VIEW_PROPERTIES) that ``vobj`` lacks, at their defaults."""
    for type_name, name, doc, default in VIEW_PROPERTIES:
        if name not in vobj.PropertiesList:
            vobj.addProperty(type_name, name, "Comb display", doc)
            setattr(vobj, name, default)


def extremum_points(obj: FreeCAD.DocumentObject) -> list[tuple[FreeCAD.Vector, float]]:
    """[(global point, curvature)] of largest curvature on the comb's source edges."""
    from freecad_euler.app.comb_feature import source_edges
    from freecad_euler.app.edge_geometry import curvature_maxima

    if obj.Source is None:
        return []
    try:
        edges = source_edges(obj.Source)
    except Exception:       # a broken source is reported by the feature itself
        return []
    return curvature_maxima(edges)


def radius_label(radius: float) -> str:
    """'R 2.50 mm': a radius with the user's units."""
    import FreeCAD

    return "R " + FreeCAD.Units.Quantity(float(radius), FreeCAD.Units.Length).UserString


def comb_runs(obj: FreeCAD.DocumentObject) -> tuple[list, list]:
    """(teeth, envelopes) of the comb as point runs: from the arrays of its last build, or
    read from its Shape (a comb restored from a file)."""
    from freecad_euler.app.comb_feature import CombDrawing

    drawing = obj.Proxy.last_drawing(obj)
    return (drawing or CombDrawing.from_shape(obj.Shape)).runs()


class ViewProviderCurvatureComb(PlainViewProvider):
    """Draws a CurvatureComb as an overlay; keeps only plain data."""

    def __init__(self, vobj: FreeCAD.ViewObject) -> None:
        add_view_properties(vobj)
        super().__init__(vobj)

    def attach(self, vobj: FreeCAD.ViewObject) -> None:
        """Set up the comb's Coin root as display mode "Comb" and draw it."""
        from pivy import coin

        add_view_properties(vobj)
        super().attach(vobj)
        self.root = coin.SoSeparator()
        self.root.setName("EulerCombRoot")
        vobj.addDisplayMode(self.root, MODE)
        self.rebuild()

    def getDisplayModes(self, vobj: FreeCAD.ViewObject) -> list[str]:
        """The one display mode, "Comb"."""
        return [MODE]

    def getDefaultDisplayMode(self) -> str:
        """"Comb"."""
        return MODE

    def setDisplayMode(self, mode: str) -> str:
        """Whatever is asked, "Comb"."""
        return MODE

    def getIcon(self) -> str:
        """The tree icon's path."""
        return icon_path("EulerFillet_CombFeature")

    def updateData(self, obj: FreeCAD.DocumentObject, prop: str) -> None:
        """Draw again when the comb's Shape (a recompute) or Placement changes."""
        if prop in ("Shape", "Placement"):
            if prop == "Shape":
                self.live = None        # a recompute: the Shape is current again
            self.rebuild()

    def show_live(self, drawing: CombDrawing, edges: list[Part.Edge]) -> None:
        """Draw ``drawing`` (a ``CombDrawing`` of ``edges``, the source's current edges)
        instead of the comb's Shape, until the comb recomputes or ``end_live``."""
        self.live = (drawing, edges)
        self.rebuild()

    def end_live(self) -> None:
        """Draw the comb's Shape again (the live drawing ends)."""
        self.live = None
        self.rebuild()

    def _drawn(self, obj: FreeCAD.DocumentObject) -> tuple[list, list, list]:
        """(teeth, envelopes, [(point, curvature) at the extrema]) to draw."""
        from freecad_euler.app.edge_geometry import curvature_maxima

        live = getattr(self, "live", None)
        if live is not None:
            drawing, edges = live
            return (*drawing.runs(), curvature_maxima(edges))
        return (*comb_runs(obj), extremum_points(obj))

    def onChanged(self, vobj: FreeCAD.ViewObject, prop: str) -> None:
        """Draw again when a view property of the comb changes."""
        if prop in VIEW_NAMES:
            self.rebuild()

    def rebuild(self) -> None:
        """Replace the drawing by one of the current shape and view properties."""
        root = getattr(self, "root", None)
        vobj = getattr(self, "ViewObject", None)
        if root is None or vobj is None or any(n not in vobj.PropertiesList for n in VIEW_NAMES):
            return
        root.removeAllChildren()
        obj = vobj.Object
        if obj.Shape.isNull() and getattr(self, "live", None) is None:
            return
        local = obj.Placement.inverse()
        teeth, envelopes, found = self._drawn(obj)
        to_local = lambda runs: coin_draw.transformed(runs, local)  # noqa: E731
        overlay = bool(vobj.Overlay)
        width = vobj.CombLineWidth
        if vobj.ShowTeeth and teeth:
            root.addChild(coin_draw.polylines_node(to_local(teeth), vobj.TeethColor, width,
                                                   overlay=overlay, name="EulerCombTeeth"))
        if vobj.ShowEnvelope and envelopes:
            root.addChild(coin_draw.polylines_node(to_local(envelopes), vobj.EnvelopeColor,
                                                   width + ENVELOPE_EXTRA_WIDTH, overlay=overlay,
                                                   name="EulerCombEnvelope"))
        if vobj.ShowExtremum:
            marks = [local.multVec(p) for p, _ in found]
            if marks:
                root.addChild(coin_draw.points_node(marks, vobj.ExtremumColor, vobj.ExtremumSize,
                                                    overlay=overlay, name="EulerCombExtrema"))
            if marks and vobj.ShowRadius:
                labels = [radius_label(1.0 / k) for _, k in found]
                root.addChild(coin_draw.labels_node(marks, labels, vobj.ExtremumColor,
                                                    name="EulerCombRadii"))

    def claimChildren(self) -> list:
        """No children in the tree."""
        return []
