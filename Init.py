# Euler Fillet workbench -- application-side initialisation.
#
# FreeCAD executes this file at startup (GUI and console mode) for every
# folder in its Mod directories.  The workbench needs nothing registered on
# the App side: the document objects live in freecad_euler.app and are
# imported on demand.  This file only makes sure the package next to it is
# importable even when the Mod folder itself is not on sys.path.
import os
import sys

import FreeCAD


def _euler_fillet_root():
    here = globals().get("__file__")
    if here:
        return os.path.dirname(os.path.abspath(here))
    return os.path.join(FreeCAD.getUserAppDataDir(), "Mod", "EulerFillet")


_root = _euler_fillet_root()
if os.path.isdir(os.path.join(_root, "freecad_euler")) and _root not in sys.path:
    sys.path.append(_root)
del _root, _euler_fillet_root
