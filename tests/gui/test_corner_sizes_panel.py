"""Per-corner sizes in the fillet task panel: edited in the corner list, previewed, OK, saved and
reopened in a fresh FreeCAD GUI."""
import pytest

import FreeCAD
import FreeCADGui
from PySide import QtGui

from gui_helpers import (double_click_tree, euler_objects, polyline_sketch, press, process_events, reopen_in_fresh_gui,
                         run_command, scene_nodes, select, set_combo, set_corners, set_length, task_form, widget)

SQUARE = [FreeCAD.Vector(x, y, 0) for x, y in [(0, 0), (40, 0), (40, 30), (0, 30)]]
SIZE, OUT = 1, 2   # the corner list's size columns


def set_cell(row, column, text):
    """Type into a cell of the corner list, as editing it does."""
    table = widget("cornerList", QtGui.QTableWidget)
    table.item(row, column).setText(text)
    process_events()


def line_ends(shape):
    return sorted(tuple(sorted((round(v.Point.x, 9) + 0.0, round(v.Point.y, 9) + 0.0) for v in e.Vertexes))
                  for e in shape.Edges if type(e.Curve).__name__ == "Line")


def vertices(shape):
    return [tuple(v.Point) for v in shape.Vertexes]


REOPEN_BODY = """
fillet = doc.getObject(os.environ["EULER_FILLET"])
result["sizes"] = list(fillet.CornerSizes)
result["sizes_out"] = list(fillet.CornerSizesOut)
result["corners"] = list(fillet.Corners)
fillet.touch()
doc.recompute()
result["state"] = list(fillet.State)
result["vertices"] = [tuple(v.Point) for v in fillet.Shape.Vertexes]
result["view"] = type(getattr(fillet.ViewObject, "Proxy", None)).__name__
"""


def open_panel(doc, command):
    """The fillet panel of ``command`` on a new 40 x 30 rectangle sketch, Setback 4 mm; the sketch."""
    sketch = polyline_sketch(doc, SQUARE)
    doc.recompute()
    select(sketch)
    assert run_command(command)
    set_combo("sizeModeCombo", "Setback")
    set_length("4 mm")
    return sketch


def test_corner_sizes_edited_in_the_panel_ok_saved_reopened(doc, tmp_path, monkeypatch):
    lines = []
    do_command = FreeCADGui.doCommand
    monkeypatch.setattr(FreeCADGui, "doCommand", lambda line: (lines.append(line), do_command(line))[1])
    open_panel(doc, "EulerFillet_Bezier")
    assert FreeCADGui.Control.activeDialog() and task_form() is not None
    table = widget("cornerList", QtGui.QTableWidget)
    assert table.rowCount() == 4 and table.columnCount() == 3
    assert not table.isColumnHidden(OUT)
    set_cell(0, SIZE, "3 mm")
    set_cell(0, OUT, "5 mm")
    set_cell(2, SIZE, "0.25 in")     # 6.35 mm
    set_cell(3, OUT, "2.5")          # a plain number is mm
    assert error_text() == ""
    press("OK")
    assert task_form() is None
    made = [line for line in lines if ".make_fillet(" in line]
    assert len(made) == 1 and "corners=[0, 1, 2, 3]" in made[0], lines
    recorded = made[0].split("corner_sizes=")[1]
    assert recorded.startswith("[(3.0, 5.0), 0.0, 6.35") and ", (0.0, 2.5)]" in recorded, made[0]
    fillet, = euler_objects(doc, "EulerFillet")
    assert list(fillet.Corners) == [0, 1, 2, 3]
    assert list(fillet.CornerSizes) == pytest.approx([3.0, 0.0, 6.35, 0.0])
    assert list(fillet.CornerSizesOut) == pytest.approx([5.0, 0.0, 6.35, 2.5])    # 0: the common size
    assert line_ends(fillet.Shape) == sorted([((5.0, 0.0), (36.0, 0.0)), ((40.0, 4.0), (40.0, 23.65)),
                                              ((4.0, 30.0), (33.65, 30.0)), ((0.0, 3.0), (0.0, 27.5))])
    expected = vertices(fillet.Shape)

    # the edit panel shows the stored sizes; an edit there is recorded too
    double_click_tree(fillet.Label)
    assert task_form() is not None
    table = widget("cornerList", QtGui.QTableWidget)
    assert table.item(0, SIZE).text() == "3.0 mm" and table.item(0, OUT).text() == "5.0 mm"
    assert table.item(1, SIZE).text() == "" and table.item(2, SIZE).text() == "6.35 mm"
    press("OK")
    assert any(line.endswith(".CornerSizesOut = [5.0, 0.0, 6.35, 2.5]") for line in lines), lines
    assert list(fillet.CornerSizes) == pytest.approx([3.0, 0.0, 6.35, 0.0])
    assert vertices(fillet.Shape) == pytest.approx(expected, abs=1e-12)

    path = tmp_path / "corner_sizes.FCStd"
    doc.saveAs(str(path))
    result = reopen_in_fresh_gui(path, REOPEN_BODY, tmp_path, EULER_FILLET=fillet.Name)
    assert "error" not in result, result
    assert result["corners"] == [0, 1, 2, 3]
    assert result["sizes"] == pytest.approx([3.0, 0.0, 6.35, 0.0])
    assert result["sizes_out"] == pytest.approx([5.0, 0.0, 6.35, 2.5])
    assert "Invalid" not in result["state"]
    assert result["view"] == "ViewProviderEulerFillet"
    assert [tuple(p) for p in result["vertices"]] == pytest.approx(expected, abs=1e-9)


def test_empty_size_columns_are_wide_enough_for_a_size(doc):
    """At the combo view's width, the Size and Out columns of the corner list, all empty (the
    common size), are still wide enough to show a size such as "12.345 mm" whole."""
    open_panel(doc, "EulerFillet_Bezier")
    table = widget("cornerList", QtGui.QTableWidget)
    assert all(table.item(row, column).text() == "" for row in range(4) for column in (SIZE, OUT))
    metrics = table.fontMetrics()
    advance = metrics.horizontalAdvance if hasattr(metrics, "horizontalAdvance") else metrics.width
    needed = advance("12.345 mm")
    assert table.columnWidth(SIZE) > needed and table.columnWidth(OUT) > needed, (
        table.columnWidth(SIZE), table.columnWidth(OUT), needed)
    assert table.columnWidth(0) > needed
    press("Cancel")


def preview_points():
    """The points of the live preview's wire drawing (Coin coordinates)."""
    from pivy import coin

    points = []
    for node in scene_nodes("EulerFilletPreview"):
        search = coin.SoSearchAction()
        search.setType(coin.SoCoordinate3.getClassTypeId())
        search.setInterest(coin.SoSearchAction.ALL)
        search.apply(node)
        paths = search.getPaths()
        for i in range(paths.getLength()):
            points += [tuple(p.getValue()) for p in paths[i].getTail().point.getValues()]
    return points


def drawn(point):
    return any(abs(p[0] - point[0]) < 1e-4 and abs(p[1] - point[1]) < 1e-4 for p in preview_points())


def error_text():
    label = widget("errorLabel", QtGui.QLabel)
    return label.text() if label.isVisible() else ""


def test_preview_follows_the_sizes_and_bad_cells_are_shown(doc):
    open_panel(doc, "EulerFillet_BSpline")
    assert drawn((4.0, 0.0)) and not drawn((6.0, 0.0))
    set_cell(0, OUT, "6 mm")
    assert error_text() == ""
    assert drawn((6.0, 0.0)) and not drawn((4.0, 0.0)) and drawn((0.0, 4.0))
    set_cell(0, OUT, "60 mm")     # a ratio of 15: no asymmetric fillet; the corner is left sharp, the others round
    corner = widget("cornerList", QtGui.QTableWidget).item(0, 0).text()
    assert error_text() == "" and "left sharp" in corner and "setback ratio" in corner, corner
    assert drawn((0.0, 0.0)) and not drawn((4.0, 0.0)) and drawn((36.0, 0.0)) and scene_nodes("EulerFilletPreview")
    set_cell(0, OUT, "6 deg")
    assert "corner 0" in error_text() and "not a length" in error_text()
    set_cell(0, OUT, "")
    assert error_text() == "" and drawn((4.0, 0.0))
    set_combo("sizeModeCombo", "EdgeFraction")
    table = widget("cornerList", QtGui.QTableWidget)
    assert table.isColumnHidden(OUT)
    set_cell(1, SIZE, "0.4")     # corner 1 takes 0.4 of its shorter edge (30): 12 from the corner
    assert error_text() == "" and drawn((28.0, 0.0)) and drawn((40.0, 12.0))
    press("Cancel")
    assert not euler_objects(doc, "EulerFillet")


def test_sizes_for_in_sketch_fillet(doc):
    sketch = open_panel(doc, "EulerFillet_InSketch")
    set_corners([0, 2])
    set_cell(2, SIZE, "5 mm")
    set_cell(2, OUT, "6 mm")
    assert error_text() == ""
    press("OK")
    assert task_form() is None
    doc.recompute()
    assert sketch.solve() == 0
    ends = line_ends(sketch.Shape)
    assert ((0.0, 30.0), (34.0, 30.0)) in ends and ((40.0, 0.0), (40.0, 25.0)) in ends
