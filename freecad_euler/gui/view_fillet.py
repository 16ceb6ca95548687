"""View provider of the ``EulerFillet`` feature: icon, edit panel, base visibility.

The fillet is drawn by Part's own view provider (so it can be selected and
used like any Part edge); this proxy adds the tree icon, puts the base
polyline under the fillet in the tree, opens the task panel on double
click or "Edit", and shows the base again when the fillet is deleted.
"""

import FreeCAD
import FreeCADGui

from freecad_euler.gui.icons import icon_path

LINE_COLOR = (0.12, 0.12, 0.12)
LINE_WIDTH = 3.0


def style_new(vobj):
    """The look of a newly made fillet: dark, thick lines."""
    try:
        vobj.LineColor = LINE_COLOR
        vobj.LineWidth = LINE_WIDTH
        vobj.PointSize = 1.0
        vobj.PointColor = LINE_COLOR
    except AttributeError:   # not a Part view provider
        pass


def base_object(obj):
    base = getattr(obj, "Base", None)
    if isinstance(base, (tuple, list)):
        base = base[0] if base else None
    return base


def other_users(base, fillet):
    """Other EulerFillet objects that use ``base``."""
    users = []
    for parent in getattr(base, "InList", []):
        proxy = getattr(parent, "Proxy", None)
        if parent is not fillet and getattr(proxy, "Type", None) == "EulerFillet":
            users.append(parent)
    return users


class ViewProviderEulerFillet:
    """View proxy of an EulerFillet; keeps only plain data."""

    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        self.Object = vobj.Object
        self.ViewObject = vobj

    def getIcon(self):
        return icon_path("EulerFillet_Feature")

    def claimChildren(self):
        base = base_object(self.Object) if hasattr(self, "Object") else None
        return [base] if base is not None else []

    def updateData(self, obj, prop):
        return None

    def onChanged(self, vobj, prop):
        return None

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None     # let FreeCAD handle transform and the other edit modes
        from freecad_euler.gui import messages
        from freecad_euler.gui.task_fillet import FilletTaskPanel

        try:
            panel = FilletTaskPanel(fillet=vobj.Object)
        except Exception as exc:      # e.g. the base is no longer a polyline
            messages.show_error(f"{vobj.Object.Label}: {messages.error_text(exc)}")
            return False
        FreeCADGui.Control.showDialog(panel)
        return True

    def unsetEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()
        return True

    def doubleClicked(self, vobj):
        if FreeCADGui.Control.activeDialog():
            FreeCAD.Console.PrintWarning("Euler Fillet: close the open task dialog first\n")
            return True
        FreeCADGui.ActiveDocument.setEdit(vobj.Object.Name, 0)
        return True

    def setupContextMenu(self, vobj, menu):
        from PySide import QtGui

        action = QtGui.QAction(QtGui.QIcon(icon_path("EulerFillet_Feature")),
                               "Edit Euler fillet", menu)
        action.triggered.connect(lambda: self.doubleClicked(vobj))
        menu.addAction(action)

    def onDelete(self, vobj, subelements):
        base = base_object(vobj.Object)
        if base is not None and getattr(base, "ViewObject", None) is not None \
                and not other_users(base, vobj.Object):
            base.ViewObject.Visibility = True
        return True

    def dumps(self):
        return {"Type": "ViewProviderEulerFillet"}

    def loads(self, state):
        return None

    def __getstate__(self):
        return self.dumps()

    def __setstate__(self, state):
        self.loads(state)
