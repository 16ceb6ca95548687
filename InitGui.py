# Euler Fillet workbench -- GUI-side initialisation.
#
# FreeCAD executes this file at GUI startup for every folder in its Mod
# directories.  In FreeCAD 0.20 it is run with exec() in a namespace shared
# with the other workbenches, and ``__file__`` is not reliably defined, so
# paths are derived from the imported package instead.
import os

import FreeCAD
import FreeCADGui as Gui


def _euler_fillet_icons_dir():
    try:
        import freecad_euler

        root = os.path.dirname(os.path.dirname(os.path.abspath(freecad_euler.__file__)))
    except Exception:  # pragma: no cover - fallback for broken installs
        root = os.path.join(FreeCAD.getUserAppDataDir(), "Mod", "EulerFillet")
    return os.path.join(root, "icons")


class EulerFilletWorkbench(Gui.Workbench):
    """Curvature-continuous (G2) fillets and curvature combs."""

    MenuText = "Euler Fillet"
    ToolTip = ("Round polyline and sketch corners with curvature-continuous "
               "(G2) Euler fillets and inspect them with curvature combs")
    Icon = os.path.join(_euler_fillet_icons_dir(), "EulerFillet.svg")

    def Initialize(self):
        import traceback

        Gui.addIconPath(_euler_fillet_icons_dir())
        commands = None
        try:
            import freecad_euler.gui.commands as commands
        except ModuleNotFoundError as exc:
            # Only a missing GUI command module is acceptable (the workbench
            # then simply has no tools); any other missing import is a bug.
            if exc.name not in ("freecad_euler.gui.commands", "freecad_euler.gui"):
                FreeCAD.Console.PrintError(
                    "Euler Fillet: cannot load GUI commands:\n"
                    + traceback.format_exc())
        except Exception:
            FreeCAD.Console.PrintError(
                "Euler Fillet: cannot load GUI commands:\n" + traceback.format_exc())
        names = list(getattr(commands, "COMMANDS", ()) or ())
        if names:
            self.appendToolbar("Euler Fillet", names)
            self.appendMenu("Euler Fillet", names)

    def Activated(self):
        pass

    def Deactivated(self):
        pass

    def GetClassName(self):
        return "Gui::PythonWorkbench"


Gui.addWorkbench(EulerFilletWorkbench())
