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
  ``sys.path`` by ``freecad_euler.app.freecad_path`` (their ``Init.py``
  files are not run).
"""
import re

import pytest

from freecad_euler.app.freecad_path import add_freecad

add_freecad()

import FreeCAD  # noqa: E402
import Part  # noqa: E402,F401
import Sketcher  # noqa: E402,F401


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
