"""The EulerPad feature: the bar of the rounded pad on the solids themselves (validity, the
volume measured from the faces against the exact integral, the continuity of every edge, STEP),
PartDesign Bodies, refusals that leave the document as it was, save and reopen."""
import math
import os
import shutil

import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.core.errors import InputError, NoSolutionError
from pad_helpers import (check_solid, classes, document_state, plate_with_holes, polygon_feature,
                         relative_volume_error, rounded_rectangle, slot_sketch)

V = FreeCAD.Vector
ANGLE, CURVATURE = 1e-7, 1e-5        # the bar: normal angle (rad), |jump| x size


def assert_all_g2(shape, edges=None):
    counts, records = classes(shape)
    size = shape.BoundBox.DiagonalLength
    chosen = [r for r in records if edges is None or r.edge in edges]
    assert chosen and all(r.continuity == "G2" for r in chosen), [r for r in chosen if r.continuity != "G2"][:3]
    assert max(r.angle for r in chosen) <= ANGLE
    assert max(max(r.jump_across, r.jump_along) for r in chosen) * size <= CURVATURE
    return records


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_rounded_rectangle(doc, tmp_path, method):
    """40 x 30 with Euler-filleted corners (setback 6), pad 10, top 2, bottom 1."""
    outline = rounded_rectangle(doc, method)
    pad = freecad_euler.make_rounded_pad(outline, length=10.0, top=2.0, bottom=1.0, method=method)
    shape = pad.Shape
    check_solid(shape)
    assert relative_volume_error(shape, pad.ExactVolume) < 1e-6
    assert abs(shape.Volume - pad.ExactVolume) < 1e-3 * pad.ExactVolume      # OpenCASCADE's own, coarser
    assert 0.0 < pad.FitError <= 1e-7 * shape.BoundBox.DiagonalLength
    records = assert_all_g2(shape)
    assert len(records) == len(shape.Edges)             # every edge is between two faces
    path = os.path.join(str(tmp_path), "pad.step")
    shape.exportStep(path)
    back = Part.read(path)
    check_solid(back)
    assert relative_volume_error(back, pad.ExactVolume) < 1e-6


def test_plate_with_holes_top_round_only(doc):
    plate = plate_with_holes(doc)
    pad = freecad_euler.make_rounded_pad(plate, length=6.0, top=2.0)
    shape = pad.Shape
    check_solid(shape)
    assert relative_volume_error(shape, pad.ExactVolume) < 1e-6
    upper = [f"Edge{k + 1}" for k, e in enumerate(shape.Edges) if e.BoundBox.ZMax > 1e-9]   # not in the bottom face
    records = assert_all_g2(shape, upper)
    bottom = [r for r in classes(shape)[1] if r.edge not in upper]
    assert bottom and all(r.continuity == "G0" and abs(r.angle - math.pi / 2) < 1e-9 for r in bottom)
    assert len(records) > 20


def test_line_arc_slot_keeps_its_g1_seams(doc):
    """A sketch of two lines and two half circles: nothing sharper than G1, and G1 only where the
    outline is G1 (its four line-arc joints: a wall seam and two round seams each)."""
    slot = slot_sketch(doc)
    pad = freecad_euler.make_rounded_pad(slot, length=8.0, top=2.0, bottom=1.5, method="BSpline")
    shape = pad.Shape
    check_solid(shape)
    assert relative_volume_error(shape, pad.ExactVolume) < 1e-6
    counts, records = classes(shape)
    assert set(counts) == {"G1", "G2"} and counts["G1"] == 12
    g1 = [shape.getElement(r.edge) for r in records if r.continuity == "G1"]
    assert all(abs(e.BoundBox.XMax - e.BoundBox.XMin) < 1e-9 and round(e.BoundBox.XMin, 9) in (0.0, 30.0) for e in g1)
    walls = [r for r in records if r.continuity == "G1" and shape.getElement(r.edge).BoundBox.ZLength > 4.0]
    assert len(walls) == 4 and all(abs(r.jump_across - 1.0 / 8.0) < 1e-9 for r in walls)


def test_pad_in_a_body_is_its_tip_and_takes_a_pocket(doc, tmp_path):
    body = doc.addObject("PartDesign::Body", "Body")
    sketch = body.newObject("Sketcher::SketchObject", "Sketch")
    points = [V(0, 0, 0), V(40, 0, 0), V(40, 30, 0), V(0, 30, 0)]
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % 4]) for i in range(4)])
    doc.recompute()
    outline = freecad_euler.make_fillet(sketch, size=6.0, comb=False, container=body)
    pad = freecad_euler.make_rounded_pad(outline, length=10.0, top=2.0, container=body)
    assert pad.TypeId == "PartDesign::FeatureAdditivePython" and body.Tip == pad
    assert relative_volume_error(body.Shape, pad.ExactVolume) < 1e-6
    circle = body.newObject("Sketcher::SketchObject", "Hole")
    circle.Placement = FreeCAD.Placement(V(0, 0, 10), FreeCAD.Rotation())
    circle.addGeometry(Part.Circle(V(20, 15, 0), V(0, 0, 1), 4.0))
    pocket = body.newObject("PartDesign::Pocket", "Pocket")
    pocket.Profile = circle
    pocket.Length = 5.0
    doc.recompute()
    assert body.Tip == pocket and pocket.BaseFeature == pad and pocket.Shape.isValid()
    assert pocket.Shape.Volume == pytest.approx(pad.Shape.Volume - math.pi * 16 * 5, rel=1e-6)
    path, copy = (os.path.join(str(tmp_path), name) for name in ("pad.FCStd", "copy.FCStd"))
    doc.saveAs(path)
    shutil.copy(path, copy)
    pocket_volume = pocket.Shape.Volume
    again = FreeCAD.openDocument(copy)
    try:
        again.getObject("EulerPad").touch()
        again.recompute()
        reopened = again.getObject("EulerPad")
        assert reopened.Proxy.Type == "EulerPad" and "Invalid" not in reopened.State
        assert relative_volume_error(reopened.Shape, reopened.ExactVolume) < 1e-6
        assert again.getObject("Pocket").Shape.Volume == pytest.approx(pocket_volume, rel=1e-9)
    finally:
        FreeCAD.closeDocument(again.Name)


def test_properties_drive_the_recompute(doc):
    outline = rounded_rectangle(doc)
    pad = freecad_euler.make_rounded_pad(outline, length=10.0, top=(2.0, 2.4))
    assert (pad.Top.Value, pad.TopDown.Value, pad.Bottom.Value) == (2.0, 2.4, 0.0)
    volume = pad.ExactVolume
    pad.Bottom = 1.0
    doc.recompute()
    assert pad.ExactVolume < volume and relative_volume_error(pad.Shape, pad.ExactVolume) < 1e-6
    pad.Top = 0.0
    doc.recompute()
    assert pad.PolygonSizes[0] == 0 and pad.PolygonSizes[1] > 0


@pytest.mark.parametrize("kind", ["sharp", "length", "too_large"])
@pytest.mark.parametrize("in_body", [False, True])
def test_refusals_leave_the_document_as_it_was(doc, kind, in_body):
    body = doc.addObject("PartDesign::Body", "Body") if in_body else None
    if kind == "sharp":
        profile = polygon_feature(doc, [(0, 0), (10, 0), (10, 10), (0, 10)])
        arguments = dict(length=5.0, top=1.0)
    else:
        profile = rounded_rectangle(doc)
        arguments = dict(length=5.0, top=3.0, bottom=2.5) if kind == "length" else dict(length=10.0, top=5.0)
    doc.recompute()
    before = document_state(doc)
    expected = NoSolutionError if kind == "too_large" else InputError
    with pytest.raises(expected) as info:
        freecad_euler.make_rounded_pad(profile, container=body, **arguments)
    assert isinstance(info.value, ValueError)
    message = str(info.value)
    if kind == "sharp":
        assert "Vertex" in message and "round it first" in message
    elif kind == "length":
        assert "length 5" in message
    else:
        assert message.startswith(f"{profile.Label}: Edge") and "does not fit" in message
    assert document_state(doc) == before


def test_bad_arguments(doc):
    outline = rounded_rectangle(doc)
    for arguments in (dict(length=0.0), dict(length=10.0, top=-1.0), dict(length=10.0, method="Circle"),
                      dict(length=10.0, top=(1.0, 0.0))):
        with pytest.raises(ValueError):
            freecad_euler.make_rounded_pad(outline, **arguments)
    with pytest.raises(InputError):
        freecad_euler.make_rounded_pad(Part.makeBox(1, 1, 1), length=1.0)


def test_property_descriptions_are_marked_for_translation():
    from pathlib import Path

    from freecad_euler.app import pad_feature
    from test_translations import is_marked, property_docs

    docs = list(property_docs(Path(pad_feature.__file__)))
    assert len(docs) == 11 and all(is_marked(node) for _, node in docs)


def test_docstring_examples_run():
    import doctest

    from freecad_euler.app import api

    finder = doctest.DocTestFinder()
    runner = doctest.DocTestRunner()
    for function in (api.make_rounded_pad, api.edge_continuity):
        for test in finder.find(function, globs={}):
            runner.run(test)
    assert runner.failures == 0 and runner.tries >= 8


def test_sketch_with_a_hole_rounds_the_hole_too(doc):
    """A sketch's every wire is padded: the slot's outline and a circle inside it, both rounded."""
    slot = slot_sketch(doc)
    slot.addGeometry(Part.Circle(V(15, 0, 0), V(0, 0, 1), 3.0))
    doc.recompute()
    pad = freecad_euler.make_rounded_pad(slot, length=6.0, top=1.5, method="Bezier")
    shape = pad.Shape
    check_solid(shape)
    assert relative_volume_error(shape, pad.ExactVolume) < 1e-6
    hole = [f"Edge{k + 1}" for k, e in enumerate(shape.Edges)
            if e.BoundBox.XMin > 10.0 and e.BoundBox.XMax < 20.0 and e.BoundBox.ZMax > 1e-9]
    assert len(hole) >= 6
    assert_all_g2(shape, hole)
    inner_caps = [w for f in shape.Faces if len(f.Wires) == 2 for w in f.Wires]
    assert inner_caps          # the top face has the hole's offset as its inner wire


def test_a_thorough_check_runs_the_argument_analyser_at_recompute(doc, monkeypatch):
    """ThoroughCheck: every recompute also runs check(True) (off by default: seconds on large profiles)."""
    from freecad_euler.app import solid_faces

    calls = []
    real = solid_faces.check_solid
    monkeypatch.setattr(solid_faces, "check_solid", lambda solid, thorough=False, **kw: (
        calls.append(thorough), real(solid, thorough, **kw))[1])
    pad = freecad_euler.make_rounded_pad(rounded_rectangle(doc), length=10.0, top=2.0)
    assert calls == [False] and not pad.ThoroughCheck
    pad.ThoroughCheck = True
    doc.recompute()
    assert calls == [False, True] and "Invalid" not in pad.State and pad.Shape.isValid()
