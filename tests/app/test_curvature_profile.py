"""curvature_profile: curvature against arc length along a chain, headless."""
import math

import numpy as np
import pytest

import FreeCAD
import Part

import freecad_euler
from freecad_euler.core.errors import EulerFilletError, InputError
from helpers import (V, arc_fillet_polygon, hexagon_sketch, polyline_sketch,  # noqa: F401
                     regular_polygon, runs_above)


def test_euler_fillet_of_a_hexagon_gives_six_tents_from_zero(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="EdgeFraction", size=1 / 3,
                                       comb=False)
    profile = freecad_euler.curvature_profile(fillet)
    kmax = max(fillet.MaxCurvature)
    assert profile.planar and profile.closed
    assert np.allclose(profile.normal, [0, 0, 1])
    assert profile.length == pytest.approx(fillet.Shape.Length, rel=1e-9)
    assert np.all(np.diff(profile.arc_length) >= 0)
    assert profile.min_curvature >= -1e-9 * kmax, "a convex polygon turns one way"
    assert profile.max_curvature == pytest.approx(kmax, rel=1e-6)
    assert profile.smallest_radius == pytest.approx(1 / kmax, rel=1e-6)
    assert list(fillet.MinRadii) == pytest.approx([profile.smallest_radius] * 6, rel=1e-6)
    tents = runs_above(profile.curvature, 1e-9 * kmax)
    assert len(tents) == 6
    for first, last in tents:
        assert abs(profile.curvature[first - 1]) < 1e-9 * kmax, "the tent rises from 0"
        assert abs(profile.curvature[last + 1]) < 1e-9 * kmax, "and falls back to 0"
        tent = profile.curvature[first:last + 1]
        peak = int(np.argmax(tent))
        assert tent[peak] == pytest.approx(kmax, rel=1e-6)
        assert np.all(np.diff(tent[:peak + 1]) >= -1e-9 * kmax), "rising to the peak"
        assert np.all(np.diff(tent[peak:]) <= 1e-9 * kmax), "falling after it"
    assert len(profile.joints) == len(fillet.Shape.Edges)
    for s in profile.joints:
        at = np.flatnonzero(np.isclose(profile.arc_length, s, atol=1e-9))
        assert len(at) >= 1
        # a line meets a fillet at zero curvature; the fillet's two halves meet at its peak
        values = profile.curvature[at]
        assert np.ptp(values) < 1e-6 * kmax, "no jump at an Euler fillet's joint"


def test_sketcher_arc_fillet_gives_steps(doc):
    radius = 2.0
    sketch = arc_fillet_polygon(doc, regular_polygon(6), radius)
    profile = freecad_euler.curvature_profile(sketch)
    assert profile.planar and len(profile.joints) == 12
    levels = np.unique(np.round(profile.curvature * radius, 9))
    assert list(levels) == [0.0, 1.0], "zero on the lines, 1 / r on the arcs, nothing between"
    jumps = 0
    for s in profile.joints:
        at = np.flatnonzero(np.isclose(profile.arc_length, s, atol=1e-9))
        values = profile.curvature[at] if s > 0 else profile.curvature[[0, -1]]
        assert np.ptp(values) == pytest.approx(1 / radius, rel=1e-9), "a step at every joint"
        jumps += 1
    assert jumps == 12
    assert profile.smallest_radius == pytest.approx(radius, rel=1e-9)


def test_turning_clockwise_is_negative_and_point_at_follows_the_chain(doc):
    points = list(reversed(regular_polygon(6)))
    sketch = polyline_sketch(doc, points, name="Clockwise")
    fillet = freecad_euler.make_fillet(sketch, size_mode="EdgeFraction", size=0.25, comb=False)
    profile = freecad_euler.curvature_profile(fillet)
    assert profile.max_curvature <= 1e-9 and profile.min_curvature == pytest.approx(
        -max(fillet.MaxCurvature), rel=1e-6)
    for s in (0.0, 0.3 * profile.length, profile.length):
        point = V(*profile.point_at(s))
        assert fillet.Shape.distToShape(Part.Vertex(point))[0] < 1e-3


def test_sources_sub_edges_lists_and_placement(doc, hexagon_sketch):
    hexagon_sketch.Placement = FreeCAD.Placement(V(3, 4, 5), FreeCAD.Rotation(V(1, 0, 0), 90))
    doc.recompute()
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="EdgeFraction", size=1 / 3,
                                       comb=False)
    whole = freecad_euler.curvature_profile(fillet)
    axis = fillet.Placement.Rotation.multVec(V(0, 0, 1))
    assert np.allclose(whole.normal, tuple(axis)), "signed about the sketch's own normal"
    assert whole.min_curvature >= -1e-9
    names = ["Edge2", "Edge3"]
    part = freecad_euler.curvature_profile((fillet, names))
    edges = [fillet.Shape.getElement(n) for n in names]
    assert part.length == pytest.approx(sum(e.Length for e in edges), rel=1e-9)
    assert not part.closed and len(part.joints) == 1
    listed = freecad_euler.curvature_profile(list(reversed(edges)))
    assert listed.length == pytest.approx(part.length, rel=1e-12)
    assert np.abs(listed.curvature).max() == pytest.approx(np.abs(part.curvature).max(), rel=1e-12)


def test_space_chain_is_unsigned():
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots([V(0, 0, 0), V(2, 2, 1), V(4, -2, 2), V(6, 0, 4)],
                                   [4, 4], [0, 1], False, 3)
    profile = freecad_euler.curvature_profile(curve.toShape())
    assert not profile.planar and profile.normal is None
    assert profile.min_curvature > 0
    edge = curve.toShape()
    u = np.linspace(edge.FirstParameter, edge.LastParameter, 7)
    expected = [edge.curvatureAt(x) for x in u]
    assert np.interp([edge.Curve.length(edge.FirstParameter, x) for x in u],
                     profile.arc_length, profile.curvature) == pytest.approx(expected, rel=1e-3)


def test_refusals(doc, hexagon_sketch):
    a = Part.LineSegment(V(0, 0, 0), V(1, 0, 0)).toShape()
    b = Part.makeCircle(1.0, V(5, 0, 0))
    with pytest.raises(EulerFilletError, match="2 separate chains"):
        freecad_euler.curvature_profile([a, b])
    with pytest.raises(EulerFilletError, match="no edges"):
        freecad_euler.curvature_profile(Part.Compound([]))
    with pytest.raises(EulerFilletError, match="Vertex1 is not an edge"):
        freecad_euler.curvature_profile((hexagon_sketch, ["Vertex1"]))
    assert math.isinf(freecad_euler.curvature_profile(hexagon_sketch).smallest_radius)


def test_min_radii_read_out_the_size_in_min_radius_mode(doc, hexagon_sketch):
    fillet = freecad_euler.make_fillet(hexagon_sketch, size_mode="MinRadius", size=1.5, comb=False)
    assert list(fillet.MinRadii) == pytest.approx([1.5] * 6, rel=1e-9)
    assert fillet.getEditorMode("MinRadii") == ["ReadOnly"]


@pytest.mark.parametrize("source", [5, None, "Sketch", b"Sketch", 2.5, [[]], {"a": 1}], ids=repr)
def test_a_source_that_is_not_one_is_an_input_error_naming_it(source):
    with pytest.raises(InputError, match="curvature profile: the source must be an object with a shape") as caught:
        freecad_euler.curvature_profile(source)
    assert caught.value.argument == "source"


def test_bad_sub_element_names_samples_and_a_deleted_object_are_input_errors(doc):
    import Part

    obj = doc.addObject("Part::Feature", "Line")
    obj.Shape = Part.makeLine(FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(1, 0, 0))
    with pytest.raises(InputError, match="sub-element names are strings"):
        freecad_euler.curvature_profile((obj, [1]))
    for samples in ("x", 1, 10.5, True):
        with pytest.raises(InputError, match="samples must be a whole number from 2 to"):
            freecad_euler.curvature_profile(obj, samples=samples)
    doc.removeObject(obj.Name)
    with pytest.raises(InputError, match="the source must be"):
        freecad_euler.curvature_profile(obj)
