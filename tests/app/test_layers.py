"""The App layer stands without the Gui layer, and each make_* computes its result once."""
import ast
import json
import os
import pkgutil
import subprocess
import sys

import pytest

import freecad_euler
import freecad_euler.app
from freecad_euler.app import blend_feature, comb_feature
from helpers import Counter, V, hexagon_sketch, is_line  # noqa: F401

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
APP_DIR = os.path.join(ROOT, "freecad_euler", "app")
APP_MODULES = sorted(f"freecad_euler.app.{m.name}" for m in pkgutil.iter_modules([APP_DIR]))

IMPORT_EVERY_APP_MODULE = """
import importlib, json, sys
sys.path.insert(0, {root!r})
from freecad_euler.app.freecad_path import add_freecad
add_freecad()
import FreeCAD
for name in {modules!r}:
    importlib.import_module(name)
print(json.dumps({{"gui_up": bool(FreeCAD.GuiUp),
                  "loaded": sorted(m for m in sys.modules if m.startswith("freecad_euler.")),
                  "gui": sorted(m for m in sys.modules if m.startswith("freecad_euler.gui")
                                or m in ("FreeCADGui", "PySide", "PySide2", "PySide6"))}}))
"""


def test_every_app_module_imports_without_the_gui_layer():
    assert len(APP_MODULES) >= 10
    script = IMPORT_EVERY_APP_MODULE.format(root=ROOT, modules=APP_MODULES)
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                         cwd=ROOT)
    assert run.returncode == 0, run.stderr
    report = json.loads(run.stdout.strip().splitlines()[-1])
    assert report["gui_up"] is False
    assert set(APP_MODULES) <= set(report["loaded"])
    assert report["gui"] == []


def imported_names(path):
    """Every module named by an import statement of a file, at any depth (functions included)."""
    tree = ast.parse(open(path, encoding="utf-8").read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            yield node.module
            yield from (f"{node.module}.{alias.name}" for alias in node.names)


@pytest.mark.parametrize("module", APP_MODULES)
def test_no_app_module_imports_the_gui_layer_even_inside_a_function(module):
    path = os.path.join(APP_DIR, module.rsplit(".", 1)[1] + ".py")
    assert gui_imports(path) == []


def gui_imports(path):
    return [n for n in imported_names(path) if n.startswith("freecad_euler.gui") or n in ("FreeCADGui", "PySide")]


def test_the_import_scan_sees_imports_inside_functions():
    path = os.path.join(ROOT, "freecad_euler", "gui", "view_fillet.py")
    assert "freecad_euler.gui.task_fillet" in gui_imports(path)    # imported inside task_panel()


@pytest.fixture
def solver_calls(monkeypatch):
    """Counting wrappers of the fillet solver, the blend solver and the comb's edge sampling."""
    from freecad_euler.app import profile_fillet

    counters = {"fillet": Counter(profile_fillet.fillet_path),
                "blend": Counter(blend_feature.blend_3d),
                "comb": Counter(comb_feature.sample_edge)}
    monkeypatch.setattr(profile_fillet, "fillet_path", counters["fillet"])
    monkeypatch.setattr(blend_feature, "blend_3d", counters["blend"])
    monkeypatch.setattr(comb_feature, "sample_edge", counters["comb"])
    return counters


def curved_edges(shape):
    return [e for e in shape.Edges if not is_line(e)]


def test_make_fillet_solves_once_and_the_document_recompute_adds_nothing(doc, hexagon_sketch, solver_calls):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size=1.0, comb=False)
    assert solver_calls["fillet"].calls == 1
    assert fillet.isValid() and len(fillet.Shape.Edges) == 18 and list(fillet.Degrees) == [4] * 6
    doc.recompute()
    assert solver_calls["fillet"].calls == 1
    hexagon_sketch.touch()          # an edit of the base recomputes the fillet, once
    doc.recompute()
    assert solver_calls["fillet"].calls == 2


def test_make_fillet_with_comb_samples_each_curved_edge_once(doc, hexagon_sketch, solver_calls):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size=1.0)
    comb, = [o for o in fillet.InList if o.Proxy.Type == "CurvatureComb"]
    assert solver_calls["fillet"].calls == 1
    assert solver_calls["comb"].calls == len(curved_edges(fillet.Shape)) == 12
    assert comb_feature.CombDrawing.from_shape(comb.Shape).tooth_count > 100
    doc.recompute()
    assert solver_calls["comb"].calls == 12


def test_make_comb_samples_each_curved_edge_once(doc, hexagon_sketch, monkeypatch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size=1.0, comb=False)
    curved = [f"Edge{i + 1}" for i, e in enumerate(fillet.Shape.Edges) if not is_line(e)][:2]
    assert len(curved) == 2
    counter = Counter(comb_feature.sample_edge)
    monkeypatch.setattr(comb_feature, "sample_edge", counter)
    comb = freecad_euler.make_comb((fillet, curved), samples=10)
    doc.recompute()
    assert counter.calls == 2
    assert len(comb.Shape.Wires) == 2       # one envelope per curved edge


def test_make_blend_solves_once(doc, solver_calls):
    import Part

    a = doc.addObject("Part::Feature", "A")
    a.Shape = Part.makeLine(V(-10, 0, 0), V(0, 0, 0))
    b = doc.addObject("Part::Feature", "B")
    b.Shape = Part.makeLine(V(10, 5, 0), V(10, 15, 0))
    blend = freecad_euler.make_blend(a, b)
    assert solver_calls["blend"].calls == 1
    assert blend.isValid() and blend.Degree >= 4
    doc.recompute()
    assert solver_calls["blend"].calls == 1


def test_a_refused_make_fillet_solves_once_and_adds_nothing(doc, hexagon_sketch, solver_calls):
    from freecad_euler.core.errors import EulerFilletError

    names = [o.Name for o in doc.Objects]
    with pytest.raises(EulerFilletError):
        freecad_euler.make_fillet(hexagon_sketch, size_mode="Setback", size=9.0)
    assert solver_calls["fillet"].calls == 1
    assert [o.Name for o in doc.Objects] == names
