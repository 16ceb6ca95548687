"""View provider of the ``EulerBlend`` feature: icon, look, edit panel."""

from __future__ import annotations

from typing import TYPE_CHECKING

from freecad_euler.gui.messages import QT_TRANSLATE_NOOP
from freecad_euler.gui.view_base import PlainViewProvider, TaskPanelEditing

if TYPE_CHECKING:
    import FreeCAD

    from freecad_euler.gui.task_blend import BlendTaskPanel


class ViewProviderEulerBlend(TaskPanelEditing, PlainViewProvider):
    """View proxy of an EulerBlend; keeps only plain data."""

    ICON = "EulerFillet_BlendFeature"
    EDIT_TEXT = QT_TRANSLATE_NOOP("EulerFillet", "Edit Euler blend")
    def task_panel(self, obj: FreeCAD.DocumentObject) -> BlendTaskPanel:
        """The blend panel editing ``obj``."""
        from freecad_euler.gui.task_blend import BlendTaskPanel

        return BlendTaskPanel(blend=obj)
