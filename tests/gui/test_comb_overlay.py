"""The curvature-comb overlay: drawing, colours, extremum marks, updates, pixels."""
import math

import pytest

import FreeCAD
import FreeCADGui
import Part
from PySide import QtGui

import freecad_euler
from freecad_euler.gui.view_comb import TEETH_COLOR
from gui_helpers import (V, euler_objects, pentagram_outline, polyline_sketch, process_events,
                         run_command, scene_nodes, select)


def node_points(node):
    from pivy import coin

    for i in range(node.getNumChildren()):
        child = node.getChild(i)
        if isinstance(child, coin.SoCoordinate3):
            return [tuple(child.point[j].getValue()) for j in range(child.point.getNum())]
    return []


def node_color(node):
    from pivy import coin

    for i in range(node.getNumChildren()):
        child = node.getChild(i)
        if isinstance(child, coin.SoBaseColor):
            return tuple(child.rgb[0].getValue())
    return None


def color_pixels(image, rgb, tol=40):
    """Number of pixels of ``image`` (QImage) within ``tol`` of ``rgb`` (0..1 floats)."""
    target = [round(255 * c) for c in rgb]
    image = image.convertToFormat(QtGui.QImage.Format_RGB32)
    count = 0
    for y in range(0, image.height()):
        for x in range(0, image.width()):
            c = QtGui.QColor(image.pixel(x, y))
            if abs(c.red() - target[0]) + abs(c.green() - target[1]) + abs(c.blue() - target[2]) <= tol:
                count += 1
    return count


def top_view_image(tmp_path, name, size=(400, 400)):
    view = FreeCADGui.ActiveDocument.ActiveView
    view.viewTop()
    view.fitAll()
    process_events(0.1)
    path = str(tmp_path / name)
    view.saveImage(path, size[0], size[1], "White")
    image = QtGui.QImage(path)
    assert not image.isNull()
    return image


def test_comb_command_on_selected_edges(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.3, comb=False)
    doc.recompute()
    curved = [f"Edge{i}" for i, e in enumerate(fillet.Shape.Edges, start=1)
              if "BSpline" in type(e.Curve).__name__][:2]
    select(fillet, curved)
    undo_before = doc.UndoCount
    assert run_command("EulerFillet_Comb")
    comb, = euler_objects(doc, "CurvatureComb")
    assert comb.Source[0] is fillet and sorted(comb.Source[1]) == sorted(curved)
    assert doc.UndoCount == undo_before + 1
    teeth, = [n for n in scene_nodes("EulerCombTeeth")]
    assert type(teeth).__name__ == "SoAnnotation", "drawn as an overlay"
    assert node_color(teeth) == pytest.approx(TEETH_COLOR, abs=1e-3)
    assert len(scene_nodes("EulerCombEnvelope")) == 1
    marks, = scene_nodes("EulerCombExtrema")
    assert len(node_points(marks)) == 1, "two halves of one fillet: one extremum"
    doc.undo()
    assert not euler_objects(doc, "CurvatureComb")


def test_comb_of_whole_object_and_view_properties(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=1 / 3)
    comb, = euler_objects(doc, "CurvatureComb")
    doc.recompute()
    vobj = comb.ViewObject
    for prop in ("TeethColor", "EnvelopeColor", "ExtremumColor", "CombLineWidth", "ShowTeeth",
                 "ShowEnvelope", "ShowExtremum", "Overlay"):
        assert prop in vobj.PropertiesList
    marks, = scene_nodes("EulerCombExtrema")
    points = node_points(marks)
    assert len(points) == 6
    for p in points:         # on the fillet, on the bisector of its corner (a hexagon vertex)
        assert fillet.Shape.distToShape(Part.Vertex(V(*p)))[0] < 1e-6
        angle = math.degrees(math.atan2(p[1], p[0])) % 60.0
        assert min(angle, 60.0 - angle) < 1e-4
    vobj.TeethColor = (1.0, 0.0, 1.0)
    process_events()
    teeth, = scene_nodes("EulerCombTeeth")
    assert node_color(teeth) == pytest.approx((1.0, 0.0, 1.0), abs=1e-3)
    vobj.ShowEnvelope = False
    process_events()
    assert not scene_nodes("EulerCombEnvelope")
    vobj.Overlay = False
    process_events()
    teeth, = scene_nodes("EulerCombTeeth")
    assert type(teeth).__name__ == "SoSeparator"


def test_comb_follows_fillet_recompute(doc, hexagon):
    fillet = freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=0.2)
    doc.recompute()
    before = node_points(scene_nodes("EulerCombTeeth")[0])
    fillet.Size = 0.45
    doc.recompute()
    process_events()
    after = node_points(scene_nodes("EulerCombTeeth")[0])
    assert before and after and before != after


def test_overlay_stays_visible_above_a_solid(doc, hexagon, tmp_path):
    freecad_euler.make_fillet(hexagon, size_mode="EdgeFraction", size=1 / 3)
    comb, = euler_objects(doc, "CurvatureComb")
    box = doc.addObject("Part::Box", "Cover")
    box.Length = box.Width = 40
    box.Height = 2
    box.Placement.Base = V(-20, -20, 3)      # between the top-view camera and the comb
    doc.recompute()
    covered = top_view_image(tmp_path, "overlay_on.png")
    comb.ViewObject.Overlay = False
    process_events()
    hidden = top_view_image(tmp_path, "overlay_off.png")
    on, off = color_pixels(covered, TEETH_COLOR), color_pixels(hidden, TEETH_COLOR)
    assert on > 200, "the comb is drawn over the box"
    assert off < on / 10, "without the overlay the box hides the comb"


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_pentagram_one_extremum_per_fillet_on_its_bisector(doc, method):
    sketch = polyline_sketch(doc, pentagram_outline(), name="Pentagram")
    fillet = freecad_euler.make_fillet(sketch, method=method, size_mode="EdgeFraction", size=0.5)
    doc.recompute()
    marks, = scene_nodes("EulerCombExtrema")
    points = node_points(marks)
    assert len(points) == 10, "midpoint to midpoint: ten fillets, ten extrema"
    for p in points:
        assert fillet.Shape.distToShape(Part.Vertex(V(*p)))[0] < 1e-6
        angle = (math.degrees(math.atan2(p[1], p[0])) - 90.0) % 36.0
        assert min(angle, 36.0 - angle) < 1e-3, "on the bisector through the corner"
