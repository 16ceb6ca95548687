"""Per-corner sizes of corners picked as sub-elements: the corner list of the fillet panel
shows and edits them, for a fillet whose Base names its vertices (OK, saved, reopened in a
fresh FreeCAD GUI) and for a new fillet of vertices picked in the 3D view."""
import pytest

import FreeCAD
import FreeCADGui
from PySide import QtGui

import freecad_euler
from gui_helpers import (checked_corners, double_click_tree, euler_objects, polyline_sketch, press, process_events,
                         reopen_in_fresh_gui, run_command, select, set_combo, set_length, task_form, widget)
from test_corner_sizes_panel import REOPEN_BODY

SQUARE = [FreeCAD.Vector(x, y, 0) for x, y in [(0, 0), (40, 0), (40, 30), (0, 30)]]
SIZE, OUT = 1, 2   # the corner list's size columns


def vertex_name(shape, x, y):
    for i, vertex in enumerate(shape.Vertexes, start=1):
        if (vertex.Point - FreeCAD.Vector(x, y, 0)).Length < 1e-9:
            return f"Vertex{i}"
    raise AssertionError(f"no vertex at {(x, y)}")


def line_ends(shape):
    return sorted(tuple(sorted((round(v.Point.x, 9) + 0.0, round(v.Point.y, 9) + 0.0) for v in e.Vertexes))
                  for e in shape.Edges if type(e.Curve).__name__ == "Line")


def cell(row, column):
    return widget("cornerList", QtGui.QTableWidget).item(row, column).text()


def set_cell(row, column, text):
    widget("cornerList", QtGui.QTableWidget).item(row, column).setText(text)
    process_events()


def picks(sketch):
    """Vertex names of the corners (40, 0) and (0, 30): polyline vertices 1 and 3."""
    return [vertex_name(sketch.Shape, 0, 30), vertex_name(sketch.Shape, 40, 0)]


def test_edit_panel_shows_and_edits_the_sizes_of_base_picks(doc, tmp_path):
    sketch = polyline_sketch(doc, SQUARE)
    doc.recompute()
    fillet = freecad_euler.make_fillet((sketch, picks(sketch)), size=4.0, corner_sizes=[2.0, (3.0, 5.0)])
    doc.recompute()
    assert list(fillet.Corners) == [] and list(fillet.CornerSizes) == [2.0, 3.0]
    double_click_tree(fillet.Label)
    assert task_form() is not None
    assert checked_corners() == [1, 3]
    assert (cell(1, SIZE), cell(1, OUT)) == ("2.0 mm", "")
    assert (cell(3, SIZE), cell(3, OUT)) == ("3.0 mm", "5.0 mm")
    assert cell(0, SIZE) == "" and cell(2, SIZE) == ""
    set_cell(1, SIZE, "2.5 mm")
    press("OK")
    assert task_form() is None
    assert list(fillet.Corners) == [1, 3] and list(fillet.Base[1]) in ([], [""])
    assert list(fillet.CornerSizes) == pytest.approx([2.5, 3.0])
    assert list(fillet.CornerSizesOut) == pytest.approx([2.5, 5.0])
    assert "Invalid" not in fillet.State
    assert line_ends(fillet.Shape) == sorted([((0.0, 0.0), (37.5, 0.0)), ((40.0, 2.5), (40.0, 30.0)),
                                              ((3.0, 30.0), (40.0, 30.0)), ((0.0, 0.0), (0.0, 25.0))])
    path = tmp_path / "picked_sizes.FCStd"
    doc.saveAs(str(path))
    result = reopen_in_fresh_gui(path, REOPEN_BODY, tmp_path, EULER_FILLET=fillet.Name)
    assert "error" not in result, result
    assert result["corners"] == [1, 3] and "Invalid" not in result["state"]
    assert result["sizes"] == pytest.approx([2.5, 3.0]) and result["sizes_out"] == pytest.approx([2.5, 5.0])
    assert [tuple(p) for p in result["vertices"]] == pytest.approx([tuple(v.Point) for v in fillet.Shape.Vertexes],
                                                                   abs=1e-9)


def test_new_fillet_of_picked_vertices_takes_their_sizes(doc, monkeypatch):
    lines = []
    do_command = FreeCADGui.doCommand
    monkeypatch.setattr(FreeCADGui, "doCommand", lambda line: (lines.append(line), do_command(line))[1])
    sketch = polyline_sketch(doc, SQUARE)
    doc.recompute()
    select(sketch, picks(sketch))
    assert run_command("EulerFillet_Bezier")
    set_combo("sizeModeCombo", "Setback")
    set_length("4 mm")
    assert checked_corners() == [1, 3]
    set_cell(1, SIZE, "2 mm")
    set_cell(3, SIZE, "3 mm")
    set_cell(3, OUT, "5 mm")
    press("OK")
    assert task_form() is None
    made = [line for line in lines if ".make_fillet(" in line]
    assert len(made) == 1 and "corners=[1, 3]" in made[0] and "corner_sizes=[2.0, (3.0, 5.0)]" in made[0], lines
    fillet, = euler_objects(doc, "EulerFillet")
    assert list(fillet.RoundedCorners) == [1, 3]
    assert list(fillet.CornerSizes) == pytest.approx([2.0, 3.0])
    assert list(fillet.CornerSizesOut) == pytest.approx([2.0, 5.0])
    assert line_ends(fillet.Shape) == sorted([((0.0, 0.0), (38.0, 0.0)), ((40.0, 2.0), (40.0, 30.0)),
                                              ((3.0, 30.0), (40.0, 30.0)), ((0.0, 0.0), (0.0, 25.0))])
