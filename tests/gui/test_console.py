"""Every GUI action is a console line (FreeCADGui.doCommand) that replays on a copy of the document.

The lines each command sends are recorded (FreeCADGui.doCommand / addModule wrapped,
the real ones still run), the document as it was before the action is reopened
from a saved copy, the lines are run there with exec, and every object's shape
must come out the same, vertex for vertex (1e-9).
"""
import os

import pytest

import FreeCAD
import FreeCADGui
import Part

from freecad_euler.app import profile_fillet
from freecad_euler.app import blend_feature
from gui_helpers import (V, euler_objects, polyline_sketch, press, process_events, regular_polygon,
                         run_command, select, set_combo, set_fraction, set_length, widget)
from helpers import Counter, skew_lines  # noqa: F401  (skew_lines: a fixture)
from PySide import QtGui

VERTEX_TOL = 1e-9


@pytest.fixture
def console_lines(monkeypatch):
    """The lines sent to the Python console by FreeCADGui.doCommand (and addModule's imports)."""
    lines = []
    do_command, add_module = FreeCADGui.doCommand, FreeCADGui.addModule

    def record(line):
        lines.append(line)
        return do_command(line)

    def record_module(name):
        lines.append(f"import {name}")
        return add_module(name)

    monkeypatch.setattr(FreeCADGui, "doCommand", record)
    monkeypatch.setattr(FreeCADGui, "addModule", record_module)
    return lines


def saved_copy(doc, tmp_path, name="before.FCStd"):
    path = os.path.join(str(tmp_path), name)
    doc.saveCopy(path)
    return path


def replay(path, lines):
    """Open the copy at ``path`` and run ``lines`` on it; returns the copy (closed by ``copies``)."""
    copy = FreeCAD.openDocument(path)
    FreeCAD.setActiveDocument(copy.Name)
    FreeCADGui.ActiveDocument = FreeCADGui.getDocument(copy.Name)
    namespace = {"App": FreeCAD, "Gui": FreeCADGui}
    for line in lines:
        exec(line, namespace)
    process_events()
    return copy


def vertices(obj):
    return [v.Point for v in obj.Shape.Vertexes]


def assert_same_document(doc, copy):
    assert sorted(o.Name for o in copy.Objects) == sorted(o.Name for o in doc.Objects)
    compared = 0
    for obj in doc.Objects:
        if not hasattr(obj, "Shape"):
            continue
        twin = copy.getObject(obj.Name)
        assert twin.TypeId == obj.TypeId
        assert twin.isValid(), twin.Name
        mine, theirs = vertices(obj), vertices(twin)
        assert len(mine) == len(theirs), obj.Name
        assert all((p - q).Length <= VERTEX_TOL for p, q in zip(mine, theirs)), obj.Name
        compared += bool(mine)
    assert compared >= 2
    groups = {o.Name: sorted(c.Name for c in o.Group) for o in doc.Objects if hasattr(o, "Group")}
    assert {n: sorted(c.Name for c in copy.getObject(n).Group) for n in groups} == groups


@pytest.fixture
def copies():
    opened = []
    yield opened
    for copy in opened:
        if copy.Name in FreeCAD.listDocuments():
            FreeCAD.closeDocument(copy.Name)


def check_replay(doc, path, lines, copies):
    copies.append(replay(path, lines))
    assert_same_document(doc, copies[-1])
    FreeCAD.setActiveDocument(doc.Name)
    FreeCADGui.ActiveDocument = FreeCADGui.getDocument(doc.Name)


def test_fillet_command_prints_make_fillet_and_replays(doc, hexagon, tmp_path, console_lines, copies):
    path = saved_copy(doc, tmp_path)
    select(hexagon)
    assert run_command("EulerFillet_Bezier")
    set_combo("sizeModeCombo", "EdgeFraction")
    set_fraction(0.3)
    press("OK")
    print("\n".join(["", "console, Euler Bezier fillet:"] + console_lines))
    assert console_lines[0] == "import freecad_euler"
    assert console_lines[1] == (
        'fillet = freecad_euler.make_fillet(App.ActiveDocument.getObject("Hexagon"), method="Bezier", '
        'size_mode="EdgeFraction", size=0.3, corners=[], polygon_size=0, max_polygon_size=20, comb=False)')
    assert console_lines[2] == "freecad_euler.make_comb(fillet, scale=0.0)"
    assert console_lines[-1] == "App.ActiveDocument.recompute()"
    assert len(euler_objects(doc, "EulerFillet")) == 1 and len(euler_objects(doc, "CurvatureComb")) == 1
    check_replay(doc, path, console_lines, copies)


def test_editing_a_fillet_prints_property_lines_and_replays(doc, hexagon, tmp_path, console_lines, copies):
    select(hexagon)
    assert run_command("EulerFillet_BSpline")
    press("OK")
    fillet, = euler_objects(doc, "EulerFillet")
    path = saved_copy(doc, tmp_path)
    console_lines.clear()
    FreeCADGui.ActiveDocument.setEdit(fillet.Name, 0)
    process_events()
    set_combo("sizeModeCombo", "Setback")
    set_length("1.5 mm")
    widget("combCheck", QtGui.QCheckBox).setChecked(False)
    press("OK")
    print("\n".join(["", "console, edit of a fillet:"] + console_lines))
    assert 'App.ActiveDocument.getObject("EulerFillet").SizeMode = "Setback"' in console_lines
    assert 'App.ActiveDocument.getObject("EulerFillet").Size = 1.5' in console_lines
    assert 'App.ActiveDocument.removeObject("CurvatureComb")' in console_lines
    assert fillet.Size == 1.5 and not euler_objects(doc, "CurvatureComb")
    check_replay(doc, path, console_lines, copies)


def test_in_sketch_command_prints_fillet_sketch_and_replays(doc, tmp_path, console_lines, copies):
    sketch = polyline_sketch(doc, regular_polygon(5), name="Pentagon")
    other = polyline_sketch(doc, regular_polygon(3), name="Triangle")   # a second shape to compare
    doc.recompute()
    path = saved_copy(doc, tmp_path)
    select(sketch)
    assert run_command("EulerFillet_InSketch")
    set_combo("sizeModeCombo", "Setback")
    set_length("1 mm")
    press("OK")
    print("\n".join(["", "console, Euler fillet in sketch:"] + console_lines))
    assert console_lines[-2].startswith(
        'freecad_euler.fillet_sketch(App.ActiveDocument.getObject("Pentagon"), method="Bezier", '
        'size_mode="Setback", size=1.0, corners=[]')
    assert any("BSpline" in type(g).__name__ for g in sketch.Geometry)
    assert other.Shape.Vertexes
    check_replay(doc, path, console_lines, copies)


def test_comb_command_prints_make_comb_and_replays(doc, hexagon, tmp_path, console_lines, copies):
    select(hexagon)
    assert run_command("EulerFillet_Bezier")
    widget("combCheck", QtGui.QCheckBox).setChecked(False)
    press("OK")
    fillet, = euler_objects(doc, "EulerFillet")
    path = saved_copy(doc, tmp_path)
    console_lines.clear()
    select(fillet, ["Edge2", "Edge3"])
    assert run_command("EulerFillet_Comb")
    print("\n".join(["", "console, curvature comb:"] + console_lines))
    assert 'freecad_euler.make_comb((App.ActiveDocument.getObject("EulerFillet"), ["Edge2", "Edge3"]))' \
        in console_lines
    assert len(euler_objects(doc, "CurvatureComb")) == 1
    check_replay(doc, path, console_lines, copies)


def test_blend_command_prints_make_blend_and_replays(doc, skew_lines, tmp_path, console_lines, copies):
    a, b = skew_lines
    doc.recompute()
    path = saved_copy(doc, tmp_path)
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(doc.Name, a.Name, "Edge1")
    FreeCADGui.Selection.addSelection(doc.Name, b.Name, "Edge1")
    process_events()
    assert run_command("EulerFillet_Blend")
    set_combo("methodCombo", "BSpline")
    press("OK")
    print("\n".join(["", "console, Euler blend:"] + console_lines))
    assert console_lines[-2] == (
        f'freecad_euler.make_blend((App.ActiveDocument.getObject("{a.Name}"), ["Edge1"]), '
        f'(App.ActiveDocument.getObject("{b.Name}"), ["Edge1"]), method="BSpline", reverse_a=False, '
        'reverse_b=False, max_polygon_size=20, continuity="G1", comb=True)')
    assert len(euler_objects(doc, "EulerBlend")) == 1
    check_replay(doc, path, console_lines, copies)


def test_active_body_gets_a_binder_that_pads(doc, hexagon, tmp_path, console_lines, copies):
    body = doc.addObject("PartDesign::Body", "Body")
    body.addObject(hexagon)
    doc.recompute()
    view = FreeCADGui.ActiveDocument.ActiveView
    view.setActiveObject("pdbody", body)
    path = saved_copy(doc, tmp_path)
    try:
        select(hexagon)
        assert run_command("EulerFillet_Bezier")
        set_combo("sizeModeCombo", "EdgeFraction")
        set_fraction(0.25)
        press("OK")
    finally:
        view.setActiveObject("pdbody", None)
    print("\n".join(["", "console, Euler Bezier fillet with an active Body:"] + console_lines))
    assert 'container=App.ActiveDocument.getObject("Body")' in console_lines[1]
    fillet, = euler_objects(doc, "EulerFillet")
    binder, = [o for o in body.Group if o.isDerivedFrom("PartDesign::SubShapeBinder")]
    assert binder.Support[0][0] is fillet and fillet not in body.Group
    assert fillet.ViewObject.Visibility is False and binder.ViewObject.Visibility is True
    check_replay(doc, path, console_lines, copies)
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = binder
    pad.Length = 4.0
    doc.recompute()
    assert pad.isValid() and pad.Shape.isValid() and len(pad.Shape.Solids) == 1
    assert pad.Shape.Volume == pytest.approx(Part.Face(fillet.Shape).Area * 4.0, rel=1e-9)


def test_active_part_takes_the_fillet_and_its_comb(doc, hexagon, console_lines):
    part = doc.addObject("App::Part", "Part")
    part.addObject(hexagon)
    doc.recompute()
    view = FreeCADGui.ActiveDocument.ActiveView
    view.setActiveObject("part", part)
    try:
        select(hexagon)
        assert run_command("EulerFillet_BSpline")
        press("OK")
    finally:
        view.setActiveObject("part", None)
    fillet, = euler_objects(doc, "EulerFillet")
    comb, = euler_objects(doc, "CurvatureComb")
    assert fillet in part.Group and comb in part.Group
    assert console_lines[2] == 'freecad_euler.make_comb(fillet, scale=0.0, container=App.ActiveDocument.getObject("Part"))'


def test_fillet_panel_ok_solves_once(doc, hexagon, monkeypatch):
    select(hexagon)
    assert run_command("EulerFillet_Bezier")
    set_fraction(0.3)
    counter = Counter(profile_fillet.fillet_path)      # the solver the App layer calls
    monkeypatch.setattr(profile_fillet, "fillet_path", counter)
    press("OK")
    assert len(euler_objects(doc, "EulerFillet")) == 1
    assert counter.calls == 1
    FreeCADGui.ActiveDocument.setEdit(euler_objects(doc, "EulerFillet")[0].Name, 0)
    process_events()
    counter.calls = 0
    press("OK")                 # the edit: one recompute of the fillet
    assert counter.calls == 1


def test_blend_panel_ok_solves_once(doc, skew_lines, monkeypatch):
    a, b = skew_lines
    FreeCADGui.Selection.clearSelection()
    FreeCADGui.Selection.addSelection(doc.Name, a.Name, "Edge1")
    FreeCADGui.Selection.addSelection(doc.Name, b.Name, "Edge1")
    process_events()
    assert run_command("EulerFillet_Blend")
    counter = Counter(blend_feature.blend_3d)
    monkeypatch.setattr(blend_feature, "blend_3d", counter)
    press("OK")
    assert len(euler_objects(doc, "EulerBlend")) == 1
    assert counter.calls == 1
