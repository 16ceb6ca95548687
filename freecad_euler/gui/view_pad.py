"""View provider of the ``EulerPad`` feature: icon, edit panel, the profile's visibility.

The solid is drawn by Part's (or PartDesign's) own view provider; this proxy adds the tree icon,
puts the profile under the pad in the tree (as PartDesign puts a pad's sketch), opens the task
panel on double click or "Edit", and shows the profile again when the pad is deleted.
"""

from freecad_euler.gui.messages import QT_TRANSLATE_NOOP
from freecad_euler.gui.view_base import PlainViewProvider, SourceView, TaskPanelEditing


def profile_of(pad):
    """The profile an EulerPad pads (its ``Profile`` link), or None."""
    return getattr(pad, "Profile", None)


class ViewProviderEulerPad(SourceView, TaskPanelEditing, PlainViewProvider):
    """View proxy of an EulerPad; keeps only plain data."""

    ICON = "EulerFillet_PadFeature"
    EDIT_TEXT = QT_TRANSLATE_NOOP("EulerFillet", "Edit rounded pad")
    source = staticmethod(profile_of)

    def claimChildren(self):
        pad = getattr(self, "Object", None)
        profile = profile_of(pad) if pad is not None else None
        if profile is None:
            return []
        same_place = profile.getParentGeoFeatureGroup() == pad.getParentGeoFeatureGroup()
        return [profile] if same_place else []

    def task_panel(self, obj):
        from freecad_euler.gui.task_pad import PadTaskPanel

        return PadTaskPanel(pad=obj)

