"""Fixtures of the GUI tests: they run inside FreeCAD's GUI (see run_gui_tests.py)."""
import re

import pytest

import FreeCAD

if not FreeCAD.GuiUp:
    pytest.exit("the GUI tests run inside the FreeCAD GUI: "
                "xvfb-run freecad tests/gui/run_gui_tests.py", returncode=4)

import FreeCADGui  # noqa: E402

from gui_helpers import close_dialogs, process_events  # noqa: E402
from helpers import hexagon_sketch, pentagram_sketch  # noqa: E402,F401  (fixtures)

WORKBENCH = "EulerFilletWorkbench"


@pytest.fixture(scope="session", autouse=True)
def workbench():
    """The Euler Fillet workbench, activated as a person would (once)."""
    FreeCADGui.activateWorkbench(WORKBENCH)
    process_events()
    assert FreeCADGui.activeWorkbench().name() == WORKBENCH
    return FreeCADGui.activeWorkbench()


@pytest.fixture
def doc(request):
    """A fresh document shown in the GUI; closed (with any open dialog) after the test."""
    name = re.sub(r"\W", "_", "G_" + request.node.name)[:60]
    document = FreeCAD.newDocument(name)
    name = document.Name
    document.UndoMode = 1
    FreeCAD.setActiveDocument(document.Name)
    FreeCADGui.ActiveDocument = FreeCADGui.getDocument(document.Name)
    process_events()
    try:
        yield document
    finally:
        close_dialogs()
        FreeCADGui.Selection.clearSelection()
        if name in FreeCAD.listDocuments():
            gui_doc = FreeCADGui.getDocument(name)
            if gui_doc is not None and gui_doc.getInEdit() is not None:
                gui_doc.resetEdit()
            FreeCAD.closeDocument(name)
        process_events()


@pytest.fixture
def hexagon(hexagon_sketch):
    """A sketch of a regular hexagon with 10 mm edges, in the test's document."""
    return hexagon_sketch


@pytest.fixture
def pentagram(pentagram_sketch):
    """A sketch of a regular pentagram outline (tips 10 mm from the centre)."""
    return pentagram_sketch
