"""What the workbench's view providers share."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional

import FreeCAD
import FreeCADGui

if TYPE_CHECKING:
    from freecad_euler.gui.task_panel import TaskPanel


class PlainViewProvider:
    """A view proxy that keeps only plain data: what is saved of it is its type name."""

    def __init__(self, vobj: FreeCAD.ViewObject) -> None:
        vobj.Proxy = self

    def attach(self, vobj: FreeCAD.ViewObject) -> None:
        """Keep the object and its view object (FreeCAD calls this on creation and restore)."""
        self.Object = vobj.Object
        self.ViewObject = vobj

    def updateData(self, obj: FreeCAD.DocumentObject, prop: str) -> None:
        """Nothing to do when a data property changes."""
        return None

    def onChanged(self, vobj: FreeCAD.ViewObject, prop: str) -> None:
        """Nothing to do when a view property changes."""
        return None

    def dumps(self) -> dict[str, str]:
        """What is saved of the proxy: its type name."""
        return {"Type": type(self).__name__}

    def loads(self, state: Any) -> None:
        """Nothing to restore."""
        return None

    def __getstate__(self) -> dict[str, str]:
        return self.dumps()

    def __setstate__(self, state: Any) -> None:
        self.loads(state)


def set_visible(obj: Optional[FreeCAD.DocumentObject], visible: bool) -> None:
    """Show or hide ``obj`` in the 3D view (nothing for None or an object without a view)."""
    if obj is not None and getattr(obj, "ViewObject", None) is not None:
        obj.ViewObject.Visibility = visible


class SourceView:
    """The view of a feature made from another object, its source (the base or profile it
    rounds, ``source(obj)``): hidden when the feature is made (``hooks``), shown again when
    it is deleted, as Part's and PartDesign's features do."""

    @staticmethod
    def source(obj: FreeCAD.DocumentObject) -> Optional[FreeCAD.DocumentObject]:
        """The object ``obj`` is made from, or None."""
        return None

    def shows_source_again(self, obj: FreeCAD.DocumentObject, source: FreeCAD.DocumentObject) -> bool:
        """Whether deleting ``obj`` shows ``source`` again (yes, unless a subclass says)."""
        return True

    def onDelete(self, vobj: FreeCAD.ViewObject, subelements: list[str]) -> bool:
        """Show the source again when the feature is deleted; True: delete."""
        source = self.source(vobj.Object)
        if source is not None and self.shows_source_again(vobj.Object, source):
            set_visible(source, True)
        return True


class TaskPanelEditing:
    """Double click and "Edit" open a task panel on the object (FreeCAD's edit mode 0).

    A subclass returns the panel from ``task_panel(obj)``; a panel that
    cannot be made (e.g. the base is no longer a polyline) is reported with
    the object's label.  ``ICON`` names its tree icon (``icons/<ICON>.svg``)
    and ``EDIT_TEXT`` its entry in the tree's context menu.
    """

    ICON = ""
    EDIT_TEXT = ""

    def getIcon(self) -> str:
        """The tree icon's path."""
        from freecad_euler.gui.icons import icon_path

        return icon_path(self.ICON)

    def setupContextMenu(self, vobj: FreeCAD.ViewObject, menu: Any) -> None:
        """The edit entry (``EDIT_TEXT``) in the tree's context menu: opens the task panel."""
        from PySide import QtGui

        from freecad_euler.gui.messages import CONTEXT, translate

        action = QtGui.QAction(QtGui.QIcon(self.getIcon()), translate(CONTEXT, self.EDIT_TEXT), menu)
        action.triggered.connect(lambda: self.doubleClicked(vobj))
        menu.addAction(action)

    def task_panel(self, obj: FreeCAD.DocumentObject) -> TaskPanel:
        """The task panel editing ``obj``."""
        raise NotImplementedError

    def setEdit(self, vobj: FreeCAD.ViewObject, mode: int = 0) -> Optional[bool]:
        """Edit mode 0: open the task panel (False, with a message, if it cannot be made);
        None for the other modes, which FreeCAD handles."""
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

    def unsetEdit(self, vobj: FreeCAD.ViewObject, mode: int = 0) -> Optional[bool]:
        """Leaving edit mode 0 closes the task panel."""
        if mode != 0:
            return None
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()
        return True

    def doubleClicked(self, vobj: FreeCAD.ViewObject) -> bool:
        """Enter edit mode 0 (the task panel), unless another task dialog is open."""
        if FreeCADGui.Control.activeDialog():
            from freecad_euler.gui.messages import CONTEXT, translate

            FreeCAD.Console.PrintWarning(translate(CONTEXT, "Euler Fillet: close the open task dialog first")
                                         + "\n")
            return True
        FreeCADGui.ActiveDocument.setEdit(vobj.Object.Name, 0)
        return True
