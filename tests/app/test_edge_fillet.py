"""EulerEdgeFillet on straight edges between planes: the prisms of the bar (valid, exact volume,
G2 at both new boundaries, no G1 edge), the concave edge of an L, oblique ends and asymmetric
sizes, a miter, PartDesign Bodies, refusals that leave the document as it was."""
import math
import os
import shutil

import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.core.errors import InputError, NoSolutionError
from edge_helpers import (continuity_classes, feature, l_section_shape, prism_shape, prism_volume,
                          vertical_edge_at)
from pad_helpers import check_solid, document_state, relative_volume_error

V = FreeCAD.Vector


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
@pytest.mark.parametrize("degrees", [60, 90, 120, 150])
def test_prism_edge(doc, method, degrees):
    base = feature(doc, prism_shape(degrees))
    rounded = freecad_euler.make_edge_fillet(base, [vertical_edge_at(base.Shape, 0, 0)], size=3.0, method=method)
    shape = rounded.Shape
    check_solid(shape)
    from freecad_euler.core.surfaces.dihedral import dihedral_section

    section = dihedral_section(method, math.radians(degrees), 3.0)
    exact = prism_volume(degrees) - section.area * 15.0
    assert rounded.ExactVolume == pytest.approx(exact, rel=1e-12)
    assert relative_volume_error(shape, exact) < 1e-9
    assert continuity_classes(shape) == {"G0": 10, "G2": 2}
    assert list(rounded.PolygonSizes) == list(section.polygon_sizes)


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_inner_edge_of_an_l_adds_material(doc, method):
    base = feature(doc, l_section_shape())
    rounded = freecad_euler.make_edge_fillet(base, [vertical_edge_at(base.Shape, 8, 8)], size=3.0, method=method)
    shape = rounded.Shape
    check_solid(shape)
    from freecad_euler.core.surfaces.dihedral import dihedral_section

    section = dihedral_section(method, math.pi / 2, 3.0)
    exact = (30 * 8 + 8 * 17) * 12.0 + section.area * 12.0
    assert exact > base.Shape.Volume and relative_volume_error(shape, exact) < 1e-9
    assert continuity_classes(shape) == {"G0": 19, "G2": 2}


def test_oblique_ends_and_an_asymmetric_size(doc):
    """The prism's ends cut by tilted planes: each end face gets the plane's section of the round
    (an affine image of the section); the volume is E2 (the original minus the round's)."""
    shape = Part.Face(Part.makePolygon([V(0, 0, 0), V(20, 0, 0), V(0, 20, 0), V(0, 0, 0)])).extrude(V(0, 0, 40))
    shape.translate(V(0, 0, -10))
    top = Part.makeBox(100, 100, 100, V(-50, -50, 0))
    top.rotate(V(0, 0, 0), V(1, -1, 0), 25)
    top.translate(V(0, 0, 15))
    bottom = Part.makeBox(100, 100, 100, V(-50, -50, -100))
    bottom.rotate(V(0, 0, 0), V(1, 0.3, 0), 15)
    base = feature(doc, shape.cut(top).cut(bottom).Solids[0])
    before = base.Shape.Volume            # a polyhedron: exact
    rounded = freecad_euler.make_edge_fillet(base, [vertical_edge_at(base.Shape, 0, 0)], size=(2.0, 3.0),
                                             method="BSpline")
    check_solid(rounded.Shape)
    assert (rounded.Size.Value, rounded.Size2.Value) == (2.0, 3.0)
    assert before - 40.0 * 3.0 < rounded.ExactVolume < before
    assert relative_volume_error(rounded.Shape, rounded.ExactVolume) < 1e-9
    assert continuity_classes(rounded.Shape) == {"G0": 10, "G2": 2}


def test_box_top_edges_are_mitered_at_the_corners(doc):
    base = feature(doc, Part.makeBox(30, 20, 10))
    top = [f"Edge{k + 1}" for k, e in enumerate(base.Shape.Edges) if e.BoundBox.ZMin > 10 - 1e-9]
    rounded = freecad_euler.make_edge_fillet(base, top, size=2.0)
    shape = rounded.Shape
    check_solid(shape)
    assert relative_volume_error(shape, rounded.ExactVolume) < 1e-9
    counts = continuity_classes(shape)
    assert counts["G2"] == 8 and "G1" not in counts       # the miter curves are G0 creases


def test_in_a_body_it_is_the_tip_and_follows_the_base(doc, tmp_path):
    body = doc.addObject("PartDesign::Body", "Body")
    box = doc.addObject("PartDesign::AdditiveBox", "Box")
    body.addObject(box)
    box.Length, box.Width, box.Height = 20, 10, 5
    doc.recompute()
    edge = [f"Edge{k + 1}" for k, e in enumerate(box.Shape.Edges) if e.BoundBox.ZLength > 4][0]
    rounded = freecad_euler.make_edge_fillet(box, [edge], size=2.0)
    assert rounded.TypeId == "PartDesign::FeaturePython" and body.Tip == rounded and rounded.BaseFeature == box
    volume = rounded.ExactVolume
    box.Length = 25
    doc.recompute()
    assert "Invalid" not in rounded.State and rounded.ExactVolume == pytest.approx(volume + 5 * 10 * 5, rel=1e-12)
    assert relative_volume_error(body.Shape, rounded.ExactVolume) < 1e-9
    path, copy = (os.path.join(str(tmp_path), name) for name in ("edge.FCStd", "copy.FCStd"))
    doc.saveAs(path)
    shutil.copy(path, copy)
    again = FreeCAD.openDocument(copy)
    try:
        reopened = again.getObject(rounded.Name)
        reopened.touch()
        again.recompute()
        assert reopened.Proxy.Type == "EulerEdgeFillet" and "Invalid" not in reopened.State
        assert reopened.ExactVolume == pytest.approx(rounded.ExactVolume, rel=1e-12)
    finally:
        FreeCAD.closeDocument(again.Name)


@pytest.mark.parametrize("in_body", [False, True])
def test_a_round_too_large_is_refused_and_the_document_unchanged(doc, in_body):
    if in_body:
        body = doc.addObject("PartDesign::Body", "Body")
        base = doc.addObject("PartDesign::AdditiveBox", "Box")
        body.addObject(base)
        base.Length, base.Width, base.Height = 20, 4, 5
        doc.recompute()
    else:
        base = feature(doc, Part.makeBox(20, 4, 5))
    edge = [f"Edge{k + 1}" for k, e in enumerate(base.Shape.Edges) if e.BoundBox.XLength > 19][0]
    before = document_state(doc)
    with pytest.raises(NoSolutionError) as info:
        freecad_euler.make_edge_fillet(base, [edge], size=4.5)
    assert isinstance(info.value, ValueError)
    assert f"{edge}: the round does not fit" in str(info.value) and "Edge" in str(info.value).split("past the end of")[1]
    assert document_state(doc) == before


def test_what_is_not_rounded_is_refused_by_name(doc):
    cone = feature(doc, Part.makeCone(5, 3, 10), "Cone")
    before = document_state(doc)
    with pytest.raises(InputError) as info:
        freecad_euler.make_edge_fillet(cone, ["Edge1"], size=1.0)
    assert str(info.value).startswith("Cone: Face1 beside the tangent chain on Face")
    assert "is not a wall normal to it" in str(info.value)
    box = feature(doc, Part.makeBox(10, 10, 10), "Box")
    for edges, size, text in ((["Edge13"], 1.0, "no Edge13"), (["Face1"], 1.0, "not an edge name"),
                              ("Edge1", 1.0, "list of edge names"), (["Edge1"], 0.0, "size"),
                              (["Edge1"], (1.0, -1.0), "size"), (["Edge1", "Edge2", "Edge10"], (1.0, 2.0), "corner Vertex1: three rounded edges")):
        with pytest.raises(InputError) as info:
            freecad_euler.make_edge_fillet(box, edges, size=size)
        assert text in str(info.value)
    with pytest.raises(ValueError):
        freecad_euler.make_edge_fillet(box, ["Edge1"], size=1.0, method="Circle")
    assert document_state(doc)[0] == before[0] + ["Box"]


def test_docstring_example_runs():
    import doctest

    from freecad_euler.app import api

    runner = doctest.DocTestRunner()
    for test in doctest.DocTestFinder().find(api.make_edge_fillet, globs={}):
        runner.run(test)
    assert runner.failures == 0 and runner.tries >= 5


def test_edge_names_follow_the_base_as_partdesign_fillets_do(doc):
    """Two Bodies padding the same rectangle, one rounded by PartDesign's Fillet, the other by the
    EulerEdgeFillet, on the same corner; the sketches then get one more edge, which renumbers the
    pads' edges.  Both fillets keep rounding the same corner as each other: on FreeCAD 0.20 the
    index ("Edge5"), now another corner; from 1.0 the element map brings the name up to date."""
    import Sketcher  # noqa: F401

    def padded(name):
        body = doc.addObject("PartDesign::Body", name)
        sketch = body.newObject("Sketcher::SketchObject", name + "Sketch")
        corners = [V(0, 0, 0), V(20, 0, 0), V(20, 10, 0), V(0, 10, 0)]
        sketch.addGeometry([Part.LineSegment(corners[i], corners[(i + 1) % 4]) for i in range(4)])
        pad = body.newObject("PartDesign::Pad", name + "Pad")
        pad.Profile = sketch
        pad.Length = 5
        doc.recompute()
        return body, sketch, pad

    def corner(shape):
        """The vertical corner (x, y) of the rectangle that has no sharp edge left."""
        sharp = {(round(e.BoundBox.XMin, 6), round(e.BoundBox.YMin, 6)) for e in shape.Edges
                 if e.BoundBox.ZLength > 4 and e.BoundBox.XLength < 1e-9 and e.BoundBox.YLength < 1e-9}
        return sorted({(0.0, 0.0), (20.0, 0.0), (20.0, 10.0), (0.0, 10.0)} - sharp)

    body, sketch, pad = padded("A")
    name = vertical_edge_at(pad.Shape, 20, 10)
    partdesign = body.newObject("PartDesign::Fillet", "Fillet")
    partdesign.Base = (pad, [name])
    partdesign.Radius = 2.0
    _, euler_sketch, euler_pad = padded("B")
    euler = freecad_euler.make_edge_fillet(euler_pad, [vertical_edge_at(euler_pad.Shape, 20, 10)], size=2.0)
    doc.recompute()
    assert corner(partdesign.Shape) == corner(euler.Shape) == [(20.0, 10.0)]
    for s in (sketch, euler_sketch):
        s.delGeometry(0)
        s.addGeometry([Part.LineSegment(V(0, 0, 0), V(10, 0, 0)), Part.LineSegment(V(10, 0, 0), V(20, 0, 0))])
    doc.recompute()
    assert "Invalid" not in euler.State and "Invalid" not in partdesign.State
    assert corner(euler.Shape) == corner(partdesign.Shape)
    assert list(euler.Base[1]) == list(partdesign.Base[1])
    follows = int(FreeCAD.Version()[0]) >= 1
    assert (corner(euler.Shape) == [(20.0, 10.0)]) == follows


def test_a_thorough_check_runs_the_argument_analyser_at_recompute(doc, monkeypatch):
    """ThoroughCheck: every recompute also runs check(True) (off by default, as on the rounded pad)."""
    from freecad_euler.app import solid_faces

    calls = []
    real = solid_faces.check_solid
    monkeypatch.setattr(solid_faces, "check_solid", lambda solid, thorough=False, **kw: (
        calls.append((thorough, kw.get("what"))), real(solid, thorough, **kw))[1])
    base = feature(doc, prism_shape(90))
    rounded = freecad_euler.make_edge_fillet(base, [vertical_edge_at(base.Shape, 0, 0)], size=3.0)
    assert calls == [(False, "rounded solid")] and not rounded.ThoroughCheck
    rounded.ThoroughCheck = True
    doc.recompute()
    assert calls[1:] == [(True, "rounded solid")] and "Invalid" not in rounded.State and rounded.Shape.isValid()
