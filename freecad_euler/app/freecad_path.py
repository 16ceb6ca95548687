"""Make FreeCAD importable from a plain ``/usr/bin/python3`` (tests, scripts, benchmarks).

This module imports nothing of FreeCAD (it is what makes ``import FreeCAD``
work).  FreeCAD's compiled modules (``FreeCAD.so``, ``Part.so``,
``Sketcher.so``, ...) live in its lib folder; the Python parts of its bundled
modules (Draft, PartDesign, ...) in ``<resources>/Mod``.  ``FREECAD_LIB``
names another lib folder.
"""

from __future__ import annotations

import os
import sys

LIB_CANDIDATES = (
    "/usr/lib/freecad-python3/lib",
    "/usr/lib/freecad/lib",
    "/usr/local/lib/freecad/lib",
    "/usr/local/lib",
)
RESOURCE_CANDIDATES = ("/usr/share/freecad", "/usr/lib/freecad")


def find_lib() -> str:
    """FreeCAD's lib folder: the one holding ``FreeCAD.so``.

    Returns
    -------
    str
        The real path of ``$FREECAD_LIB`` if it is set, else of the first of
        ``LIB_CANDIDATES`` that holds ``FreeCAD.so``.

    Raises
    ------
    RuntimeError
        If no such folder is found.
    """
    env = os.environ.get("FREECAD_LIB")
    candidates = (env,) if env else LIB_CANDIDATES
    for folder in candidates:
        if folder and os.path.isfile(os.path.join(folder, "FreeCAD.so")):
            return os.path.realpath(folder)
    raise RuntimeError(
        "FreeCAD's lib folder (containing FreeCAD.so) was not found in %s; "
        "run `make setup` or set FREECAD_LIB" % (candidates,))


def add_bundled_modules() -> None:
    """Append the bundled modules' Python folders to ``sys.path``: the ``Mod`` folder (for
    packages such as PartDesign), each module folder in it (for modules such as Draft) and
    ``Ext``."""
    for base in RESOURCE_CANDIDATES:
        mod = os.path.join(base, "Mod")
        if not os.path.isdir(mod):
            continue
        folders = [mod] + [os.path.join(mod, name) for name in sorted(os.listdir(mod))]
        for folder in folders + [os.path.join(base, "Ext")]:
            if os.path.isdir(folder) and folder not in sys.path:
                sys.path.append(folder)
        return


def add_freecad() -> str:
    """Put FreeCAD's lib folder first on ``sys.path`` and the bundled modules after.

    Returns
    -------
    str
        The lib folder (``find_lib``).

    Raises
    ------
    RuntimeError
        If FreeCAD is not found.
    """
    lib = find_lib()
    if lib not in sys.path:
        sys.path.insert(0, lib)
    add_bundled_modules()
    return lib
