"""View provider of the ``EulerBlend`` feature: icon, look, edit panel."""

from freecad_euler.gui.icons import icon_path
from freecad_euler.gui.view_base import PlainViewProvider, TaskPanelEditing


class ViewProviderEulerBlend(TaskPanelEditing, PlainViewProvider):
    """View proxy of an EulerBlend; keeps only plain data."""

    def getIcon(self):
        return icon_path("EulerFillet_BlendFeature")

    def task_panel(self, obj):
        from freecad_euler.gui.task_blend import BlendTaskPanel

        return BlendTaskPanel(blend=obj)
