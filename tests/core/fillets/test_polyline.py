"""fillet_polyline: open / closed, corner subsets, sizes, meeting fillets, errors, 3D."""
import numpy as np
import pytest

from freecad_euler.core import EulerFilletError, STRAIGHT_TOLERANCE, fillet_polyline
from fillet_checks import check_fillet, corner_pieces

SQUARE = np.array([[0, 0], [4, 0], [4, 3], [0, 3]], dtype=float)
ZIGZAG = np.array([[0, 0], [3, 0], [4, 2], [7, 1], [8, 4]], dtype=float)


def assert_connected(segments, closed):
    segments = list(segments)
    pairs = zip(segments, segments[1:] + (segments[:1] if closed else []))
    for left, right in pairs:
        assert np.array_equal(left.end, right.start)
    assert all(np.isfinite(s.poles).all() for s in segments)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_open_polyline_rounds_interior_corners(method):
    result = fillet_polyline(ZIGZAG, closed=False, method=method, setback=0.4)
    assert sorted(result.column("degree")) == [1, 2, 3]
    segs = list(result.segments)
    assert segs[0].kind == "line" and np.array_equal(segs[0].start, ZIGZAG[0])
    assert segs[-1].kind == "line" and np.array_equal(segs[-1].end, ZIGZAG[-1])
    assert_connected(segs, closed=False)
    for v in result.column("degree"):
        check_fillet(corner_pieces(result, v), ZIGZAG[v - 1], ZIGZAG[v], ZIGZAG[v + 1], 0.4)


def test_closed_path_starts_with_corner_0_and_ends_with_the_line_into_it():
    result = fillet_polyline(SQUARE, closed=True, setback=0.5)
    segs = list(result.segments)
    assert segs[0].corner == 0 and segs[-1].kind == "line"
    assert np.array_equal(segs[-1].end, segs[0].start)
    assert_connected(segs, closed=True)
    # repeating the first point at the end is the same closed polyline
    again = fillet_polyline(np.vstack([SQUARE, SQUARE[:1]]), closed=True, setback=0.5)
    assert all(np.array_equal(s.poles, t.poles) for s, t in zip(segs, again.segments))


def test_corner_subset_and_sizes_per_vertex_or_per_corner():
    result = fillet_polyline(SQUARE, closed=True, setback=0.5, corners=[2, 0])
    assert sorted(result.column("degree")) == [0, 2]
    assert_connected(result.segments, closed=True)
    per_vertex = fillet_polyline(SQUARE, closed=True, setback=[0.1, 0.2, 0.3, 0.4])
    assert per_vertex.column("setback") == pytest.approx({0: 0.1, 1: 0.2, 2: 0.3, 3: 0.4})
    per_corner = fillet_polyline(SQUARE, closed=True, setback=[0.3, 0.1], corners=[2, 0])
    assert per_corner.column("setback") == pytest.approx({0: 0.1, 2: 0.3})


def test_fraction_half_leaves_no_zero_length_line():
    result = fillet_polyline(SQUARE, closed=True, fraction=0.5)
    lengths = [np.linalg.norm(s.end - s.start) for s in result.segments if s.kind == "line"]
    assert lengths and min(lengths) > 0.0
    # the 4-edges meet at their midpoints (3 = shorter edge, fraction 0.5 -> 1.5 each side)
    assert len(lengths) == 2 and lengths == pytest.approx([1.0, 1.0])
    assert_connected(result.segments, closed=True)


def test_nearly_straight_corners_are_left_and_reported():
    tiny = STRAIGHT_TOLERANCE / 10
    pts = np.array([[0, 0], [1, 0], [2, np.tan(tiny)], [2, 2]], dtype=float)
    result = fillet_polyline(pts, closed=False, setback=0.2)
    assert result.skipped == [1] and sorted(result.column("degree")) == [2]
    assert_connected(result.segments, closed=False)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_3d_polyline_is_g2_across_corners_in_different_planes(method):
    pts = np.array([[0, 0, 0], [2, 0, 0], [2, 2, 0], [2, 2, 2], [0, 3, 3], [-1, 0, 4]], dtype=float)
    result = fillet_polyline(pts, closed=False, method=method, fraction=0.5)
    assert sorted(result.column("degree")) == [1, 2, 3, 4]
    assert_connected(result.segments, closed=False)
    for v in result.column("degree"):
        check_fillet(corner_pieces(result, v), pts[v - 1], pts[v], pts[v + 1], result.corners[v].setback)
    # consecutive fillets in different planes meet with zero curvature on both sides
    segs = list(result.segments)
    for left, right in zip(segs, segs[1:]):
        kl = left.curvature([left.domain[1]])[0]
        kr = right.curvature([right.domain[0]])[0]
        assert abs(kl - kr) * result.corners[left.corner or right.corner].setback <= 1e-9


@pytest.mark.parametrize(
    "points, kwargs, message",
    [
        (SQUARE, {"setback": 2.0}, "overlap on the edge"),
        (SQUARE, {"fraction": 0.6}, r"fraction must be in \(0, 0.5\]"),
        (SQUARE, {"setback": 0.0}, "must be a finite number > 0"),
        (SQUARE, {"setback": [0.1, 0.2]}, "expected one value"),
        (SQUARE, {}, "exactly one size argument"),
        (SQUARE, {"setback": 0.1, "fraction": 0.1}, "exactly one size argument"),
        (SQUARE[:2], {"setback": 0.1}, "at least 3 points"),
        (np.array([[0, 0], [1, 0], [1, 0], [1, 1]]), {"setback": 0.1}, "zero length"),
        (np.array([[0, 0], [1, 0], [np.inf, 1]]), {"setback": 0.1}, "not finite"),
        (np.array([[0, 0], [1, 0], [0, 1e-7]]), {"setback": 0.1}, "too close to a reversal"),
        (SQUARE, {"setback": 0.1, "corners": [7]}, "out of range"),
        (SQUARE, {"setback": 0.1, "corners": [1.5]}, "must be integers"),
        (np.zeros((3, 4)), {"setback": 0.1}, "2 or 3 coordinates"),
    ],
)
def test_bad_input_raises_eulerfillet_error(points, kwargs, message):
    with pytest.raises(EulerFilletError, match=message):
        fillet_polyline(points, closed=True, **kwargs)


def test_open_end_points_cannot_be_corners():
    with pytest.raises(EulerFilletError, match="end point of the open polyline"):
        fillet_polyline(ZIGZAG, closed=False, setback=0.1, corners=[0])


def test_degree_limit_is_reported_with_the_corner():
    pts = np.array([[0, 0], [4, 0], [0, 0.4]], dtype=float)  # tip turning ~174 deg
    with pytest.raises(EulerFilletError, match="corner 1: .* above the limit 5"):
        fillet_polyline(pts, closed=False, setback=0.1, max_polygon_size=5)


def test_setbacks_that_meet_exactly_drop_the_line_between():
    pts = np.array([[0, 0], [2, 0], [2, 2], [4, 2]], dtype=float)
    result = fillet_polyline(pts, closed=False, setback=1.0)
    kinds = [s.kind for s in result.segments]
    assert kinds == ["line", "bezier", "bezier", "bezier", "bezier", "line"]
    assert_connected(result.segments, closed=False)
