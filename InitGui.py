# Euler Fillet workbench -- GUI-side initialisation.
#
# FreeCAD 0.20 runs this file with exec() inside a function of its own start
# script: ``__file__`` is not defined, and names bound at the top level here
# are NOT visible from the class body or its methods.  Everything the class
# needs is therefore imported inside the class body or inside the methods.
import FreeCADGui

import freecad_euler.gui  # noqa: F401  registers the GUI's hooks in the App layer, for scripts too


class EulerFilletWorkbench(FreeCADGui.Workbench):
    """Curvature-continuous (G2) fillets and curvature combs."""

    MenuText = "Euler Fillet"
    ToolTip = ("Round polyline and sketch corners with curvature-continuous "
               "(G2) Euler fillets and inspect them with curvature combs")

    from freecad_euler.gui.icons import ICONS_DIR as IconsDir, icon_path as _icon_path
    Icon = _icon_path("EulerFillet")
    del _icon_path

    def Initialize(self):
        import traceback

        import FreeCAD
        import FreeCADGui

        FreeCADGui.addIconPath(self.IconsDir)
        try:
            from freecad_euler.gui.commands import COMMANDS
        except Exception:
            FreeCAD.Console.PrintError(
                "Euler Fillet: cannot load GUI commands:\n" + traceback.format_exc())
            return
        self.appendToolbar("Euler Fillet", COMMANDS)
        self.appendMenu("Euler Fillet", COMMANDS)
        from freecad_euler.gui.icons import warn_without_svg

        warn_without_svg()

    def Activated(self):
        pass

    def Deactivated(self):
        pass

    def GetClassName(self):
        return "Gui::PythonWorkbench"


FreeCADGui.addWorkbench(EulerFilletWorkbench())
