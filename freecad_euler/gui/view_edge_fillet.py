"""View provider of the ``EulerEdgeFillet`` feature: icon, edit panel, the base's visibility.

The solid is drawn by Part's (or PartDesign's) own view provider; this proxy adds the tree icon,
puts a Part feature's base under it in the tree (as Part's fillet does; in a Body the base stays in
the Body's list, as with PartDesign's fillet), opens the task panel on double click or "Edit", and
shows the base again when the fillet is deleted.
"""

from freecad_euler.gui.messages import QT_TRANSLATE_NOOP
from freecad_euler.gui.view_base import PlainViewProvider, SourceView, TaskPanelEditing


def base_of(fillet):
    """The object an EulerEdgeFillet rounds (its ``Base`` link), or None."""
    base = getattr(fillet, "Base", None)
    return base[0] if base else None


class ViewProviderEulerEdgeFillet(SourceView, TaskPanelEditing, PlainViewProvider):
    """View proxy of an EulerEdgeFillet; keeps only plain data."""

    ICON = "EulerFillet_EdgeFillet"
    EDIT_TEXT = QT_TRANSLATE_NOOP("EulerFillet", "Edit edge fillet")
    source = staticmethod(base_of)

    def claimChildren(self):
        fillet = getattr(self, "Object", None)
        base = base_of(fillet) if fillet is not None else None
        if base is None or fillet.isDerivedFrom("PartDesign::Feature"):
            return []
        return [base] if base.getParentGeoFeatureGroup() == fillet.getParentGeoFeatureGroup() else []

    def task_panel(self, obj):
        from freecad_euler.gui.task_edge_fillet import EdgeFilletTaskPanel

        return EdgeFilletTaskPanel(fillet=obj)

