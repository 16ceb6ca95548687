"""Built-in examples and the joint-continuity measure used by the demo."""
import numpy as np
import pytest

from freecad_euler.core import Segment, fillet_polyline
from freecad_euler.core.curves.continuity import joints
from freecad_euler.examples import cam_profile, pentagram_outline, regular_polygon, slot, space_polyline


def test_examples_are_what_their_names_say():
    hexagon = regular_polygon(6, 2.0)
    assert np.allclose(np.linalg.norm(hexagon, axis=1), 2.0)
    assert np.allclose(np.linalg.norm(np.diff(hexagon, axis=0), axis=1), 2.0)
    star = pentagram_outline(1.0)
    edges = np.roll(star, -1, axis=0) - star
    assert np.allclose(np.linalg.norm(edges, axis=1), np.linalg.norm(edges[0]))
    assert star[0] == pytest.approx([0.0, 1.0])
    assert slot().shape == (4, 2) and cam_profile().shape[1] == 2
    assert np.linalg.matrix_rank(space_polyline()[1:] - space_polyline()[0]) == 3


def test_joints_measure_gaps_kinks_and_curvature_jumps():
    a = Segment("line", 1, np.array([[0.0, 0.0], [1.0, 0.0]]))
    b = Segment("line", 1, np.array([[1.0, 0.0], [1.0, 1.0]]))
    (joint,) = joints([a, b], closed=False)
    assert joint.gap == 0.0 and joint.tangent == pytest.approx(np.pi / 2) and joint.curvature == 0.0
    arc = Segment("bezier", 2, np.array([[1.0, 0.0], [2.0, 0.0], [2.0, 1.0]]))
    (joint,) = joints([a, arc], closed=False)
    assert joint.tangent == pytest.approx(0.0, abs=1e-15)
    assert joint.curvature == pytest.approx(0.5)  # kappa(0) = (n-1)/n |d0 x d1| / |d0|^3 = 1/2


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_rounded_examples_are_g2_at_every_joint(method):
    for points, closed in ((cam_profile(), True), (slot(), True), (space_polyline(), False)):
        result = fillet_polyline(points, closed=closed, method=method, fraction=0.4)
        size = min(result.column("setback").values())
        for joint in joints(result.segments, closed):
            assert joint.gap == 0.0 and joint.tangent <= 1e-12 and joint.curvature * size <= 1e-9
