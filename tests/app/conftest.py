"""Make FreeCAD importable for the App-layer tests.

The tests run under Debian's ``/usr/bin/python3``; FreeCAD's Python modules
(``FreeCAD.so``, ``Part.so``, ``Sketcher.so``, ...) live in FreeCAD's lib
folder, which is not on ``sys.path`` by default.  Set ``FREECAD_LIB`` to use
another FreeCAD build.

What ``import FreeCAD`` does from a plain interpreter (FreeCAD 0.20.2,
Debian 12), checked by ``test_addon.py``:

* it scans the *user* Mod folder (``FreeCAD.getUserAppDataDir() + "Mod"``,
  i.e. ``~/.local/share/FreeCAD/Mod``), puts every addon folder on
  ``sys.path`` and runs its ``Init.py`` -- so the workbench is tested the way
  ``make install`` installed it;
* it derives its home folder from the real location of ``FreeCAD.so``
  (``/usr/lib/freecad-python3/``), where Debian has no ``Mod`` folder, so the
  bundled modules' Python folders (``/usr/share/freecad/Mod/*``) are neither
  on ``sys.path`` nor initialised.  The compiled modules (Part, Sketcher)
  import fine; the Python-only parts of the bundled modules are appended to
  ``sys.path`` below (their ``Init.py`` files are not run).
"""
import os
import re
import sys
from pathlib import Path

import pytest

FREECAD_LIB_CANDIDATES = (
    "/usr/lib/freecad-python3/lib",
    "/usr/lib/freecad/lib",
    "/usr/local/lib/freecad/lib",
    "/usr/local/lib",
)
FREECAD_RESOURCE_CANDIDATES = ("/usr/share/freecad", "/usr/lib/freecad")


def find_freecad_lib():
    env = os.environ.get("FREECAD_LIB")
    candidates = (env,) if env else FREECAD_LIB_CANDIDATES
    for d in candidates:
        if d and os.path.isfile(os.path.join(d, "FreeCAD.so")):
            return os.path.realpath(d)
    raise RuntimeError(
        "FreeCAD's lib folder (containing FreeCAD.so) was not found in %s; "
        "run `make setup` or set FREECAD_LIB" % (candidates,))


FREECAD_LIB = find_freecad_lib()
if FREECAD_LIB not in sys.path:
    sys.path.insert(0, FREECAD_LIB)

import FreeCAD  # noqa: E402
import Part  # noqa: E402,F401
import Sketcher  # noqa: E402,F401


def _add_bundled_module_paths():
    for base in FREECAD_RESOURCE_CANDIDATES:
        mod = os.path.join(base, "Mod")
        if not os.path.isdir(mod):
            continue
        for name in sorted(os.listdir(mod)):
            p = os.path.join(mod, name)
            if os.path.isdir(p) and p not in sys.path:
                sys.path.append(p)
        ext = os.path.join(base, "Ext")
        if os.path.isdir(ext) and ext not in sys.path:
            sys.path.append(ext)
        return


_add_bundled_module_paths()


@pytest.fixture(scope="session")
def freecad_lib():
    """FreeCAD's lib folder (the one holding FreeCAD.so)."""
    return FREECAD_LIB


@pytest.fixture
def doc(request):
    """A fresh FreeCAD document, closed again after the test."""
    name = re.sub(r"\W", "_", "T_" + request.node.name)[:60]
    document = FreeCAD.newDocument(name)
    FreeCAD.setActiveDocument(document.Name)
    try:
        yield document
    finally:
        if document.Name in FreeCAD.listDocuments():
            FreeCAD.closeDocument(document.Name)
