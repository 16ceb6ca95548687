"""View provider of the ``EulerFillet`` feature: icon, edit panel, base visibility.

The fillet is drawn by Part's own view provider (so it can be selected and
used like any Part edge); this proxy adds the tree icon, puts the base
polyline under the fillet in the tree, opens the task panel on double
click or "Edit", and shows the base again when the fillet is deleted.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Optional

from freecad_euler.gui.messages import QT_TRANSLATE_NOOP
from freecad_euler.gui.selection import is_euler_feature
from freecad_euler.gui.view_base import PlainViewProvider, SourceView, TaskPanelEditing

if TYPE_CHECKING:
    import FreeCAD

    from freecad_euler.gui.task_fillet import FilletTaskPanel

LINE_COLOR = (0.12, 0.12, 0.12)
LINE_WIDTH = 3.0


def style_new(vobj: FreeCAD.ViewObject) -> None:
    """The look of a newly made fillet: dark, thick lines."""
    try:
        vobj.LineColor = LINE_COLOR
        vobj.LineWidth = LINE_WIDTH
        vobj.PointSize = 1.0
        vobj.PointColor = LINE_COLOR
    except AttributeError:   # not a Part view provider
        pass


def base_object(fillet: FreeCAD.DocumentObject) -> Optional[FreeCAD.DocumentObject]:
    """The polyline object an EulerFillet rounds (its ``Base`` link), or None."""
    return fillet.Base[0] if fillet.Base else None


def other_users(base: FreeCAD.DocumentObject, fillet: FreeCAD.DocumentObject) -> list[FreeCAD.DocumentObject]:
    """Other EulerFillet objects that use ``base``."""
    return [parent for parent in base.InList
            if parent is not fillet and is_euler_feature(parent, "EulerFillet")]


class ViewProviderEulerFillet(SourceView, TaskPanelEditing, PlainViewProvider):
    """View proxy of an EulerFillet; keeps only plain data."""

    ICON = "EulerFillet_Feature"
    EDIT_TEXT = QT_TRANSLATE_NOOP("EulerFillet", "Edit Euler fillet")
    source = staticmethod(base_object)

    def claimChildren(self) -> list[FreeCAD.DocumentObject]:
        """The base polyline, shown under the fillet in the tree."""
        base = base_object(self.Object) if hasattr(self, "Object") else None
        return [base] if base is not None else []

    def task_panel(self, obj: FreeCAD.DocumentObject) -> FilletTaskPanel:
        """The fillet panel editing ``obj``."""
        from freecad_euler.gui.task_fillet import FilletTaskPanel

        return FilletTaskPanel(fillet=obj)


    def shows_source_again(self, obj: FreeCAD.DocumentObject, source: FreeCAD.DocumentObject) -> bool:
        """The base is shown again when the last fillet made from it is deleted."""
        return not other_users(source, obj)
