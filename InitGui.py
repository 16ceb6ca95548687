# Euler Fillet workbench -- GUI-side initialisation.
#
# FreeCAD 0.20 runs this file with exec() inside a function of its own start
# script: ``__file__`` is not defined, and names bound at the top level here
# are NOT visible from the class body or its methods.  Everything the class
# needs is therefore imported inside the class body or inside the methods.
import FreeCADGui


class EulerFilletWorkbench(FreeCADGui.Workbench):
    """Curvature-continuous (G2) fillets and curvature combs."""

    MenuText = "Euler Fillet"
    ToolTip = ("Round polyline and sketch corners with curvature-continuous "
               "(G2) Euler fillets and inspect them with curvature combs")

    import os as _os
    try:
        import freecad_euler as _pkg
        _root = _os.path.dirname(_os.path.dirname(_os.path.abspath(_pkg.__file__)))
        del _pkg
    except ImportError:  # broken install: fall back to the usual Mod location
        import FreeCAD as _app
        _root = _os.path.join(_app.getUserAppDataDir(), "Mod", "EulerFillet")
        del _app
    IconsDir = _os.path.join(_os.path.normpath(_root), "icons")
    Icon = _os.path.join(IconsDir, "EulerFillet.svg")
    del _os, _root

    def Initialize(self):
        import traceback

        import FreeCAD
        import FreeCADGui

        FreeCADGui.addIconPath(self.IconsDir)
        commands = None
        try:
            import freecad_euler.gui.commands as commands
        except ModuleNotFoundError as exc:
            # Only a missing GUI command module is acceptable (the workbench
            # then has no tools yet); any other missing import is a bug.
            if exc.name not in ("freecad_euler.gui", "freecad_euler.gui.commands"):
                FreeCAD.Console.PrintError(
                    "Euler Fillet: cannot load GUI commands:\n" + traceback.format_exc())
        except Exception:
            FreeCAD.Console.PrintError(
                "Euler Fillet: cannot load GUI commands:\n" + traceback.format_exc())
        names = list(getattr(commands, "COMMANDS", None) or ())
        if names:
            self.appendToolbar("Euler Fillet", names)
            self.appendMenu("Euler Fillet", names)

    def Activated(self):
        pass

    def Deactivated(self):
        pass

    def GetClassName(self):
        return "Gui::PythonWorkbench"


FreeCADGui.addWorkbench(EulerFilletWorkbench())
