"""View provider of the ``EulerBlend`` feature: icon, look, edit panel."""

import FreeCAD
import FreeCADGui

from freecad_euler.gui.icons import icon_path
from freecad_euler.gui.view_fillet import style_new  # noqa: F401  (same look as a fillet)


class ViewProviderEulerBlend:
    """View proxy of an EulerBlend; keeps only plain data."""

    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        self.Object = vobj.Object

    def getIcon(self):
        return icon_path("EulerFillet_BlendFeature")

    def updateData(self, obj, prop):
        return None

    def onChanged(self, vobj, prop):
        return None

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        from freecad_euler.gui import messages
        from freecad_euler.gui.task_blend import BlendTaskPanel

        try:
            panel = BlendTaskPanel(blend=vobj.Object)
        except Exception as exc:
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

    def dumps(self):
        return {"Type": "ViewProviderEulerBlend"}

    def loads(self, state):
        return None

    def __getstate__(self):
        return self.dumps()

    def __setstate__(self, state):
        self.loads(state)
