"""Box corners: all twelve edges of a box rounded, the eight corner patches G2 to the rounds and
to each other (every edge of the solid G2), the exact volume; a corner whose rounds end on faces."""
import math

import pytest

import Part

import freecad_euler
from freecad_euler.core.surfaces.corner_patch import box_corner
from freecad_euler.core.surfaces.dihedral import dihedral_section
from edge_helpers import continuity_classes, feature
from pad_helpers import check_solid, classes, relative_volume_error

ANGLE, CURVATURE = 1e-7, 1e-5        # edge_continuity's G2 bar: normal angle (rad), |jump| x size


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_box_with_all_twelve_edges_rounded(doc, method):
    base = feature(doc, Part.makeBox(30, 20, 10))
    rounded = freecad_euler.make_edge_fillet(base, [f"Edge{k}" for k in range(1, 13)], size=3.0, method=method)
    shape = rounded.Shape
    check_solid(shape)
    assert rounded.CornerPatches == 8 and len(shape.Faces) == 6 + 24 + 24
    counts, records = classes(shape)
    assert counts == {"G2": len(shape.Edges)}
    size = shape.BoundBox.DiagonalLength
    assert max(r.angle for r in records) <= ANGLE
    assert max(max(r.jump_across, r.jump_along) for r in records) * size <= CURVATURE
    # the box less the rounds' prisms between the corner planes and what each corner removes
    section = dihedral_section(method, math.pi / 2, 3.0)
    exact = 6000.0 - section.area * 4 * (24 + 14 + 4) - 8 * box_corner(section).removed
    assert rounded.ExactVolume == pytest.approx(exact, rel=1e-12)
    assert relative_volume_error(shape, exact) < 1e-9


def test_a_corner_whose_rounds_end_on_faces(doc):
    base = feature(doc, Part.makeBox(30, 20, 10))
    at_origin = [f"Edge{k + 1}" for k, e in enumerate(base.Shape.Edges) if any(v.Point.Length < 1e-9 for v in e.Vertexes)]
    rounded = freecad_euler.make_edge_fillet(base, at_origin, size=3.0, method="BSpline")
    check_solid(rounded.Shape)
    assert rounded.CornerPatches == 1
    assert continuity_classes(rounded.Shape) == {"G2": 18, "G0": 15}
    assert relative_volume_error(rounded.Shape, rounded.ExactVolume) < 1e-9
