"""Live combs in Sketcher edit mode: the comb of a filleted sketch follows its edits.

A picture of the sketch in edit with its comb is kept in ``out/gui-screenshots/``.
"""
import os

import numpy as np
import pytest

import FreeCADGui
import Part
import Sketcher

import freecad_euler
from freecad_euler.app.comb_feature import comb_drawing, comb_options, sketch_edges
from gui_helpers import V, process_events

OUT = os.path.join(os.getcwd(), "out", "gui-screenshots")


def drawn_teeth(comb):
    """The points of the comb's teeth node, as an (k, 3) array."""
    from pivy import coin

    search = coin.SoSearchAction()
    search.setName(coin.SbName("EulerCombTeeth"))
    search.apply(comb.ViewObject.Proxy.root)
    node = search.getPath().getTail()
    for i in range(node.getNumChildren()):
        child = node.getChild(i)
        if isinstance(child, coin.SoCoordinate3):
            return np.array([tuple(child.point[j].getValue()) for j in range(child.point.getNum())])
    raise AssertionError(f"{comb.Label}: the teeth node has no coordinates")


def expected_teeth(sketch, comb, indices):
    """The teeth of a comb computed from the sketch's current geometry, as drawn (float32)."""
    teeth, _ = comb_drawing(sketch_edges(sketch, indices), **comb_options(comb)).runs()
    return np.concatenate([t.reshape(-1, 3) for t in teeth])


def gap(drawn, expected):
    """Largest distance from a point of either set to the nearest of the other (the drawing
    may list the curved edges in another order); the sets must be the same size."""
    assert drawn.shape == expected.shape
    distances = np.linalg.norm(drawn[:, None, :] - expected[None, :, :], axis=2)
    return max(distances.min(axis=0).max(), distances.min(axis=1).max())


def rectangle(doc, width=10.0, height=12.6):
    """A rectangle on the origin, its height dimensioned, its width free."""
    points = [V(0, 0, 0), V(width, 0, 0), V(width, height, 0), V(0, height, 0)]
    sketch = doc.addObject("Sketcher::SketchObject", "Rectangle")
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % 4]) for i in range(4)], False)
    sketch.addConstraint([Sketcher.Constraint("Coincident", i, 2, (i + 1) % 4, 1) for i in range(4)]
                         + [Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Horizontal", 2),
                            Sketcher.Constraint("Vertical", 1), Sketcher.Constraint("Vertical", 3),
                            Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0),
                            Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
                            Sketcher.Constraint("DistanceY", 1, 1, 1, 2, height)])
    doc.recompute()
    return sketch


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_comb_follows_dimension_edits_and_moves_in_sketch_edit(doc, method):
    sketch = rectangle(doc)
    done = freecad_euler.fillet_sketch(sketch, method=method, size_mode="Setback", size=3.0)
    whole = freecad_euler.make_comb(sketch, samples=40)
    name = f"Edge{len(sketch.Shape.Edges)}"            # one edge of the sketch's Shape
    one = freecad_euler.make_comb((sketch, [name]), samples=25, scale=2.0)
    doc.recompute()
    process_events()
    normal = [i for i in range(len(sketch.Geometry)) if not sketch.getConstruction(i)]
    shown, = [i for i in done.fillet_geometry
              if (sketch_edges(sketch, [i])[0].CenterOfMass - sketch.Shape.getElement(name).CenterOfMass).Length
              < 1e-9]
    shapes = (whole.Shape.hashCode(), one.Shape.hashCode())

    FreeCADGui.ActiveDocument.setEdit(sketch.Name)
    process_events(0.5)
    assert FreeCADGui.ActiveDocument.getInEdit() is not None
    before = drawn_teeth(whole)
    assert gap(before, expected_teeth(sketch, whole, normal)) < 1e-5

    height = [i for i, c in enumerate(sketch.Constraints) if c.Type == "DistanceY" and c.Value == 12.6][0]
    # as the Sketcher's datum dialog does on OK
    FreeCADGui.doCommand(f"App.getDocument('{doc.Name}').getObject('{sketch.Name}')"
                         f".setDatum({height}, App.Units.Quantity('15.0 mm'))")
    process_events(0.2)
    after = drawn_teeth(whole)
    assert gap(after, expected_teeth(sketch, whole, normal)) < 1e-5
    assert gap(after, before) > 1.0, "the top fillets' teeth moved up with the edge"
    assert (whole.Shape.hashCode(), one.Shape.hashCode()) == shapes, "no recompute of the combs"
    assert gap(drawn_teeth(one), expected_teeth(sketch, one, [shown])) < 1e-5

    # a drag, as the Sketcher commits it at the mouse release (moveGeometry on FreeCAD 1.1)
    start = sketch.getPoint(1, 1)
    move = "moveGeometry" if hasattr(sketch, "moveGeometry") else "movePoint"
    FreeCADGui.doCommand(f"App.getDocument('{doc.Name}').getObject('{sketch.Name}')"
                         f".{move}(1, 1, App.Vector({start.x + 2.0}, {start.y}, 0), 0)")
    process_events(0.2)
    assert sketch.getPoint(1, 1).x == pytest.approx(start.x + 2.0, abs=1e-6), "the edge moved"
    moved = drawn_teeth(whole)
    assert gap(moved, expected_teeth(sketch, whole, normal)) < 1e-5
    assert gap(moved, after) > 1.0
    os.makedirs(OUT, exist_ok=True)
    view = FreeCADGui.ActiveDocument.ActiveView
    view.viewTop()
    view.fitAll()
    process_events(0.2)
    picture = os.path.join(OUT, f"sketch_comb_live_{method.lower()}.png")
    view.saveImage(picture, 800, 600, "White")
    assert os.path.getsize(picture) > 0

    FreeCADGui.ActiveDocument.resetEdit()
    process_events(0.2)
    doc.recompute()
    process_events()
    assert whole.ViewObject.Proxy.live is None
    assert gap(drawn_teeth(whole), expected_teeth(sketch, whole, normal)) < 1e-5
