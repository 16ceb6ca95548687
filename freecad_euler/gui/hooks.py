"""What the GUI adds to the App layer (registered by ``freecad_euler.gui``): every new object's view
provider, and whether a sketch is in Sketcher edit mode (``app.sketch_relay`` then keeps the
Sketcher's solver copy of its geometry up to date with the laid fillets)."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import FreeCAD


def on_new_object(obj: FreeCAD.DocumentObject) -> None:
    """Give a new EulerFillet / EulerBlend / CurvatureComb / EulerPad / EulerEdgeFillet its view provider and
    default look.

    A fillet, pad or edge fillet hides what it was made from (its view's
    ``source``, shown again when it is deleted: ``view_base.SourceView``).  A feature bound into a PartDesign Body from objects
    in the Body is hidden: its binder shows it (see ``app.containers``).
    """
    vobj = getattr(obj, "ViewObject", None)
    if vobj is None:
        return
    from freecad_euler.gui.view_base import set_visible

    kind = obj.Proxy.Type
    if kind == "EulerFillet":
        from freecad_euler.gui.view_fillet import ViewProviderEulerFillet, base_object, style_new

        ViewProviderEulerFillet(vobj)
        style_new(vobj)
        set_visible(base_object(obj), False)
    elif kind == "EulerBlend":
        from freecad_euler.gui.view_blend import ViewProviderEulerBlend
        from freecad_euler.gui.view_fillet import style_new

        ViewProviderEulerBlend(vobj)
        style_new(vobj)
    elif kind == "CurvatureComb":
        from freecad_euler.gui.view_comb import ViewProviderCurvatureComb

        ViewProviderCurvatureComb(vobj)
    elif kind == "EulerPad":
        from freecad_euler.gui.view_pad import ViewProviderEulerPad

        set_visible(ViewProviderEulerPad(vobj).source(obj), False)
    elif kind == "EulerEdgeFillet":
        from freecad_euler.gui.view_edge_fillet import ViewProviderEulerEdgeFillet

        set_visible(ViewProviderEulerEdgeFillet(vobj).source(obj), False)
    from freecad_euler.app.containers import binders_of

    if any(not binder.Relative for binder in binders_of(obj)):
        vobj.Visibility = False


def sketch_in_edit(sketch):
    """Whether ``sketch`` is the object in edit mode in its GUI document."""
    import FreeCADGui

    gui_document = FreeCADGui.getDocument(sketch.Document.Name)
    edited = gui_document.getInEdit() if gui_document is not None else None
    return edited is not None and edited.Object is sketch
