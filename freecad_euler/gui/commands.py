"""The workbench's commands; ``COMMANDS`` is the toolbar / menu order used by InitGui."""

from __future__ import annotations

from typing import TYPE_CHECKING, Callable

import FreeCAD
import FreeCADGui

from freecad_euler.core.methods import BEZIER, BSPLINE
from freecad_euler.gui import console, messages, selection
from freecad_euler.gui.icons import icon_path
from freecad_euler.gui.messages import CONTEXT, QT_TRANSLATE_NOOP, translate

if TYPE_CHECKING:
    from freecad_euler.core.methods import EulerMethod
    from freecad_euler.gui.task_panel import TaskPanel

MAX_ACTIVE_EDGES = 5000     # IsActive looks at no more edges than this


def _chain_edges(obj: FreeCAD.DocumentObject) -> bool:
    """Whether an object has edges that can form a chain with corners: two or more (lines,
    arcs, curves; a full circle alone has no corner), and few enough for IsActive to look at."""
    return 2 <= len(obj.Shape.Edges) <= MAX_ACTIVE_EDGES


def _task_dialog_open() -> bool:
    """Whether a task dialog (or a floating Euler Fillet panel) is open."""
    from freecad_euler.gui.task_panel import floating_panel_open

    return bool(FreeCADGui.Control.activeDialog()) or floating_panel_open()


def _open_panel(make_panel: Callable[[], TaskPanel]) -> None:
    """Show the task panel ``make_panel()`` builds; a failure to build it is shown as a message."""
    from freecad_euler.gui.task_panel import open_panel

    try:
        panel = make_panel()
    except Exception as exc:
        messages.show_error(messages.error_text(exc))
        return
    open_panel(panel)


class FilletCommand:
    """A parametric Euler fillet (Bezier or B-spline) of the selected polyline."""

    def __init__(self, method: EulerMethod) -> None:
        self.method = method

    RESOURCES = {
        BEZIER: {
            "Pixmap": "EulerFillet_Bezier",
            "MenuText": QT_TRANSLATE_NOOP("EulerFillet_Bezier", "Euler Bézier fillet"),
            "ToolTip": QT_TRANSLATE_NOOP(
                "EulerFillet_Bezier",
                "Round the corners of the selected sketch, wire or polyline with G2 Euler Bézier "
                "fillets (only the selected vertices, if any). Opens a task panel with a live "
                "preview; the result is a parametric EulerFillet object."),
            "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_Bezier",
                                           "Parametric G2 Euler Bézier fillet of the selected polyline"),
        },
        BSPLINE: {
            "Pixmap": "EulerFillet_BSpline",
            "MenuText": QT_TRANSLATE_NOOP("EulerFillet_BSpline", "Euler B-spline fillet"),
            "ToolTip": QT_TRANSLATE_NOOP(
                "EulerFillet_BSpline",
                "Round the corners of the selected sketch, wire or polyline with G2 Euler B-spline "
                "fillets (only the selected vertices, if any). Opens a task panel with a live "
                "preview; the result is a parametric EulerFillet object."),
            "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_BSpline",
                                           "Parametric G2 Euler B-spline fillet of the selected polyline"),
        },
    }

    def GetResources(self) -> dict[str, str]:
        """The command's icon, menu text and tips (FreeCAD's command interface)."""
        resources = dict(self.RESOURCES[self.method])
        resources["Pixmap"] = icon_path(resources["Pixmap"])
        return resources

    def IsActive(self) -> bool:
        """Active for one selected polyline (not in a sketch in edit) while no task dialog is open."""
        if FreeCAD.ActiveDocument is None or _task_dialog_open():
            return False
        target = selection.polyline_target()
        return target is not None and not target.in_edit and _chain_edges(target.obj)

    @messages.guarded
    def Activated(self) -> None:
        """Open the fillet panel on the selected polyline (its picked vertices preselected)."""
        target = selection.polyline_target()
        if target is None:
            messages.show_error(translate(CONTEXT, "Select one sketch, wire or polyline (or some of its vertices)."))
            return
        from freecad_euler.gui.task_fillet import FilletTaskPanel

        _open_panel(lambda: FilletTaskPanel(base=target.obj, picked=selection.sub_points(target),
                                            method=self.method))


class InSketchCommand:
    """Write Euler fillets into a sketch, like the Sketcher's own fillet."""

    def GetResources(self) -> dict[str, str]:
        """The command's icon, menu text and tips."""
        return {"Pixmap": icon_path("EulerFillet_InSketch"),
                "MenuText": QT_TRANSLATE_NOOP("EulerFillet_InSketch", "Euler fillet in sketch"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "EulerFillet_InSketch",
                    "Write G2 Euler fillets into the selected sketch, or into the sketch being "
                    "edited at the selected vertices, as B-spline geometry joined to the trimmed lines"),
                "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_InSketch",
                                               "G2 Euler fillets written into the sketch itself")}

    def IsActive(self) -> bool:
        """Active for a selected sketch, or the sketch in edit mode, with no Euler panel open."""
        if FreeCAD.ActiveDocument is None:
            return False
        from freecad_euler.gui.task_panel import floating_panel_open

        target = selection.sketch_target()
        if target is None or floating_panel_open():
            return False
        return target.in_edit or not FreeCADGui.Control.activeDialog()

    @messages.guarded
    def Activated(self) -> None:
        """Open the in-sketch fillet panel (floating beside the Sketcher's panel in edit mode)."""
        target = selection.sketch_target()
        if target is None:
            messages.show_error(translate(CONTEXT, "Select a sketch, or vertices of the sketch being edited."))
            return
        from freecad_euler.gui.task_fillet import FilletTaskPanel

        _open_panel(lambda: FilletTaskPanel(base=target.obj, picked=selection.sub_points(target),
                                            in_sketch=True))


class CurveSelectionCommand:
    """Base of the commands on the selected edges or objects: active while there are some."""

    def IsActive(self) -> bool:
        """Active while objects or edges with a curvature are selected."""
        return FreeCAD.ActiveDocument is not None and bool(selection.comb_targets())


class CombCommand(CurveSelectionCommand):
    """A curvature comb of the selected edges or objects."""

    def GetResources(self) -> dict[str, str]:
        """The command's icon, menu text and tips."""
        return {"Pixmap": icon_path("EulerFillet_Comb"),
                "MenuText": QT_TRANSLATE_NOOP("EulerFillet_Comb", "Curvature comb"),
                "ToolTip": QT_TRANSLATE_NOOP("EulerFillet_Comb",
                                             "Add a parametric curvature comb of the selected edges "
                                             "or objects; it follows them when they change"),
                "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_Comb",
                                               "Curvature comb of the selected edges or objects")}

    @messages.guarded
    def Activated(self) -> None:
        """A comb of each selected object or its selected edges, in one undo step."""
        from freecad_euler.app.feature_proxy import transaction

        targets = selection.comb_targets()
        if not targets:
            messages.show_error(translate(CONTEXT, "Select the edges or objects to show the curvature of."))
            return
        doc = targets[0][0].Document
        where = console.container_keywords()
        lines = [console.call("make_comb", (obj, edges) if edges else obj, **where)
                 for obj, edges in targets]
        try:
            with transaction(doc, translate(CONTEXT, "Curvature comb")):
                combs = console.new_objects(doc, lines + [console.recompute()])
        except Exception as exc:
            messages.show_error(messages.error_text(exc))
            return
        FreeCADGui.Selection.clearSelection()
        for comb in combs:
            FreeCADGui.Selection.addSelection(comb)


class BlendCommand:
    """A G1 Euler blend from the end of one picked edge to the start of another."""

    def GetResources(self) -> dict[str, str]:
        """The command's icon, menu text and tips."""
        return {"Pixmap": icon_path("EulerFillet_Blend"),
                "MenuText": QT_TRANSLATE_NOOP("EulerFillet_Blend", "Euler blend"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "EulerFillet_Blend",
                    "Join the end of the first selected edge to the start of the second with a G1 "
                    "Euler curve (also between edges in space, by the middle plane method). Opens a "
                    "task panel with a live preview."),
                "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_Blend",
                                               "G1 Euler blend between two selected edges")}

    def IsActive(self) -> bool:
        """Active for two picked edges while no task dialog is open."""
        return (FreeCAD.ActiveDocument is not None and not _task_dialog_open()
                and selection.blend_edges() is not None)

    @messages.guarded
    def Activated(self) -> None:
        """Open the blend panel on the two picked edges."""
        links = selection.blend_edges()
        if links is None:
            messages.show_error(translate(CONTEXT, "Select two edges: the blend leaves the first and "
                                                   "joins the second."))
            return
        from freecad_euler.gui.task_blend import BlendTaskPanel

        _open_panel(lambda: BlendTaskPanel(edges=links))


class CurvatureGraphCommand(CurveSelectionCommand):
    """A docked graph of curvature against arc length along the selected edges or object;
    it changes nothing in the document, so it calls the panel directly."""

    def GetResources(self) -> dict[str, str]:
        """The command's icon, menu text and tips."""
        return {"Pixmap": icon_path("EulerFillet_CurvatureGraph"), "MenuText": "Curvature graph",
                "ToolTip": ("Plot curvature (or radius of curvature) against arc length along the "
                            "selected edges or object in a docked panel; hovering the graph marks "
                            "the point in the 3D view"),
                "StatusTip": "Curvature graph of the selected edges or object"}

    @messages.guarded
    def Activated(self) -> None:
        """Open the curvature graph of the selection."""
        from freecad_euler.gui.curvature_graph import open_graph

        targets = selection.comb_targets()
        if not targets:
            messages.show_error("Select the edges or the object to plot the curvature of.")
            return
        open_graph(targets)


def _profile_target():
    """The one selected object a rounded pad can pad: a closed planar outline (a sketch, closed
    wires or faces, no solid), not in edit mode; else None."""
    targets = selection.selected_targets()
    if len(targets) != 1 or targets[0].in_edit:
        return None
    obj = targets[0].obj
    shape = getattr(obj, "Shape", None)
    try:
        if shape is None or shape.isNull() or shape.Solids or not 1 <= len(shape.Edges) <= MAX_ACTIVE_EDGES:
            return None
        return obj if shape.Faces or all(w.isClosed() for w in shape.Wires) and shape.Wires else None
    except Exception:      # a shape that cannot be read is no profile
        return None


def _solid_targets():
    """The selected objects with faces (what the continuity check and the zebra view work on)."""
    from freecad_euler.gui.zebra import has_faces

    return [t.obj for t in selection.selected_targets() if has_faces(t.obj)]


class RoundedPadCommand:
    """A parametric pad of the selected profile with G2 Euler rounds on its top and bottom."""

    def GetResources(self):
        return {"Pixmap": icon_path("EulerFillet_Pad"),
                "MenuText": QT_TRANSLATE_NOOP("EulerFillet_Pad", "Rounded pad"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "EulerFillet_Pad",
                    "Pad the selected sketch, closed wire, face or Euler fillet and round its top and bottom "
                    "outlines with curvature-continuous (G2) Euler rounds. In an active PartDesign Body it is "
                    "the Body's next feature. Opens a task panel with a live preview."),
                "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_Pad", "Pad with G2 rounded top and bottom outlines")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and not _task_dialog_open() and _profile_target() is not None

    @messages.guarded
    def Activated(self):
        profile = _profile_target()
        if profile is None:
            messages.show_error(translate(CONTEXT, "Select one closed planar profile: a sketch, a closed wire or "
                                                   "face, or an Euler fillet."))
            return
        from freecad_euler.gui.task_pad import PadTaskPanel

        _open_panel(lambda: PadTaskPanel(profile=profile))


def _edge_target():
    """(object, [edge names]) of the one selected solid with edges picked on it, else None."""
    targets = [t for t in selection.selected_targets() if not t.in_edit]
    if len({t.obj.Name for t in targets}) != 1:
        return None
    obj = targets[0].obj
    shape = getattr(obj, "Shape", None)
    try:
        if shape is None or shape.isNull() or len(shape.Solids) != 1:
            return None
    except Exception:      # a shape that cannot be read is no solid
        return None
    edges = [s for t in targets for s in t.subs if s.startswith("Edge")]
    return (obj, list(dict.fromkeys(edges))) if edges else None


class EdgeFilletCommand:
    """A parametric G2 fillet of the edges picked on a solid, like PartDesign's Fillet."""

    def GetResources(self):
        return {"Pixmap": icon_path("EulerFillet_EdgeFillet"),
                "MenuText": QT_TRANSLATE_NOOP("EulerFillet_EdgeFillet", "Edge fillet"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "EulerFillet_EdgeFillet",
                    "Round the edges picked on a solid with curvature-continuous (G2) Euler rounds: straight "
                    "edges between planes, box corners, tangent chains of padded profiles. On a PartDesign "
                    "Body's tip it is the Body's next feature, like PartDesign's Fillet. Opens a task panel "
                    "with a live preview."),
                "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_EdgeFillet", "G2 Euler fillet of the picked edges")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and not _task_dialog_open() and _edge_target() is not None

    @messages.guarded
    def Activated(self):
        target = _edge_target()
        if target is None:
            messages.show_error(translate(CONTEXT, "Pick the edges to round on one solid."))
            return
        from freecad_euler.gui.task_edge_fillet import EdgeFilletTaskPanel

        _open_panel(lambda: EdgeFilletTaskPanel(base=target[0], edges=target[1]))


class ContinuityCommand:
    """The continuity check of the selected solid: its edges coloured by class, with the figures."""

    def GetResources(self):
        return {"Pixmap": icon_path("EulerFillet_Continuity"),
                "MenuText": QT_TRANSLATE_NOOP("EulerFillet_Continuity", "Continuity check"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "EulerFillet_Continuity",
                    "Colour the edges of the selected solid by the continuity of its faces across them "
                    "(G2 curvature continuous, G1 tangent, G0 at an angle) and list the gap, the normals' "
                    "angle and the jumps of the normal curvature per edge"),
                "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_Continuity",
                                               "G0 / G1 / G2 continuity of the selected solid's edges")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and not _task_dialog_open() and len(_solid_targets()) == 1

    @messages.guarded
    def Activated(self):
        targets = _solid_targets()
        if len(targets) != 1:
            messages.show_error(translate(CONTEXT, "Select one solid (or shape with faces) to check."))
            return
        from freecad_euler.gui.continuity_view import ContinuityPanel

        _open_panel(lambda: ContinuityPanel(targets[0]))


class ZebraCommand:
    """Reflection stripes on the selected shapes, on and off (no selection: all off)."""

    def GetResources(self):
        return {"Pixmap": icon_path("EulerFillet_Zebra"),
                "MenuText": QT_TRANSLATE_NOOP("EulerFillet_Zebra", "Zebra stripes"),
                "ToolTip": QT_TRANSLATE_NOOP(
                    "EulerFillet_Zebra",
                    "Show reflection stripes on the selected shapes, or take them off again (with nothing "
                    "selected: off everywhere). Stripes bend smoothly across G2 edges, kink at G1 edges "
                    "and break at G0 edges. The document is not changed."),
                "StatusTip": QT_TRANSLATE_NOOP("EulerFillet_Zebra", "Reflection stripes on and off")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None

    @messages.guarded
    def Activated(self):
        from freecad_euler.gui import zebra

        targets = _solid_targets()
        if not targets:
            zebra.switch_all_off()
            return
        zebra.toggle(targets)


COMMAND_OBJECTS = {
    "EulerFillet_Bezier": FilletCommand(BEZIER),
    "EulerFillet_BSpline": FilletCommand(BSPLINE),
    "EulerFillet_InSketch": InSketchCommand(),
    "EulerFillet_Comb": CombCommand(),
    "EulerFillet_Blend": BlendCommand(),
    "EulerFillet_CurvatureGraph": CurvatureGraphCommand(),
    "EulerFillet_Pad": RoundedPadCommand(),
    "EulerFillet_EdgeFillet": EdgeFilletCommand(),
    "EulerFillet_Continuity": ContinuityCommand(),
    "EulerFillet_Zebra": ZebraCommand(),
}

COMMANDS = list(COMMAND_OBJECTS)

for _name, _command in COMMAND_OBJECTS.items():
    FreeCADGui.addCommand(_name, _command)
