"""View provider of the ``EulerPad`` feature: icon, edit panel, the profile's visibility.

The solid is drawn by Part's (or PartDesign's) own view provider; this proxy adds the tree icon,
puts the profile under the pad in the tree (as PartDesign puts a pad's sketch), opens the task
panel on double click or "Edit", and shows the profile again when the pad is deleted.
"""

from freecad_euler.gui.icons import icon_path
from freecad_euler.gui.view_base import PlainViewProvider, TaskPanelEditing


def profile_of(pad):
    """The profile an EulerPad pads (its ``Profile`` link), or None."""
    return getattr(pad, "Profile", None)


def hide_profile(pad):
    """Hide the padded profile, as PartDesign hides a padded sketch."""
    profile = profile_of(pad)
    if profile is not None and getattr(profile, "ViewObject", None) is not None:
        profile.ViewObject.Visibility = False


class ViewProviderEulerPad(TaskPanelEditing, PlainViewProvider):
    """View proxy of an EulerPad; keeps only plain data."""

    def getIcon(self):
        return icon_path("EulerFillet_PadFeature")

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

    def setupContextMenu(self, vobj, menu):
        from PySide import QtGui

        from freecad_euler.gui.messages import CONTEXT, translate

        action = QtGui.QAction(QtGui.QIcon(icon_path("EulerFillet_PadFeature")),
                               translate(CONTEXT, "Edit rounded pad"), menu)
        action.triggered.connect(lambda: self.doubleClicked(vobj))
        menu.addAction(action)

    def onDelete(self, vobj, subelements):
        profile = profile_of(vobj.Object)
        if profile is not None and getattr(profile, "ViewObject", None) is not None:
            profile.ViewObject.Visibility = True
        return True
