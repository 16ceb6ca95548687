"""What the workbench's view providers share."""

import FreeCAD
import FreeCADGui


class PlainViewProvider:
    """A view proxy that keeps only plain data: what is saved of it is its type name."""

    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        self.Object = vobj.Object
        self.ViewObject = vobj

    def updateData(self, obj, prop):
        return None

    def onChanged(self, vobj, prop):
        return None

    def dumps(self):
        return {"Type": type(self).__name__}

    def loads(self, state):
        return None

    def __getstate__(self):
        return self.dumps()

    def __setstate__(self, state):
        self.loads(state)


class TaskPanelEditing:
    """Double click and "Edit" open a task panel on the object (FreeCAD's edit mode 0).

    A subclass returns the panel from ``task_panel(obj)``; a panel that
    cannot be made (e.g. the base is no longer a polyline) is reported with
    the object's label.
    """

    def task_panel(self, obj):
        raise NotImplementedError

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None     # let FreeCAD handle transform and the other edit modes
        from freecad_euler.gui import messages

        try:
            panel = self.task_panel(vobj.Object)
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
            from freecad_euler.gui.messages import CONTEXT, translate

            FreeCAD.Console.PrintWarning(translate(CONTEXT, "Euler Fillet: close the open task dialog first")
                                         + "\n")
            return True
        FreeCADGui.ActiveDocument.setEdit(vobj.Object.Name, 0)
        return True
