"""corner_fillet: sizes, degree choice, closed forms, orientation and 3D."""
import numpy as np
import pytest

from freecad_euler.core import EulerFilletError, corner_fillet, critical_angle, max_curvature_unit
from fillet_checks import check_fillet

A, B, C = (0.0, 0.0), (1.0, 0.0), (1.0, 1.0)


def corner_at(turn_deg, length=2.0):
    t = np.radians(turn_deg)
    return (-length, 0.0), (0.0, 0.0), (length * np.cos(t), length * np.sin(t))


@pytest.mark.parametrize("method", ["bezier", "bspline"])
@pytest.mark.parametrize("turn", [5, 30, 60, 89, 90, 120, 144, 170, -45, -150])
def test_every_fillet_meets_the_bar(method, turn):
    a, b, c = corner_at(turn)
    f = corner_fillet(a, b, c, method=method, setback=0.7)
    check_fillet(list(f.segments), a, b, c, 0.7)
    assert np.sign(f.alpha) == np.sign(turn) and np.degrees(abs(f.alpha)) == pytest.approx(abs(turn))
    assert f.degree == (3 if method == "bspline" else f.polygon_size)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_the_three_sizes_describe_the_same_fillet(method):
    f = corner_fillet(A, B, C, method=method, setback=0.8)
    g = corner_fillet(A, B, C, method=method, deviation=f.deviation)
    h = corner_fillet(A, B, C, method=method, min_radius=1.0 / f.max_curvature)
    for other in (g, h):
        assert other.setback == pytest.approx(0.8, rel=1e-13)
        for s, t in zip(f.segments, other.segments):
            assert np.allclose(s.poles, t.poles, rtol=0, atol=1e-13)
    assert np.linalg.norm(f.apex - np.array(B)) == pytest.approx(f.deviation, rel=1e-14)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_max_curvature_closed_form_matches_sampling(method):
    for turn in (20, 75, 130):
        a, b, c = corner_at(turn)
        f = corner_fillet(a, b, c, method=method, setback=1.0)
        k = np.concatenate([np.abs(s.curvature(s.parameters(4001))) for s in f.segments])
        assert k.max() == pytest.approx(abs(f.max_curvature), rel=1e-12)
        assert abs(f.max_curvature) == pytest.approx(max_curvature_unit(np.radians(turn), f.polygon_size, method) / f.edge)


def test_bspline_right_angle_curvature_approaches_the_clothoid():
    kappa = {n: corner_fillet(A, B, C, method="bspline", setback=1.0, polygon_size=n).max_curvature for n in (4, 8, 12, 20)}
    assert kappa[4] == pytest.approx(2.0683, abs=5e-5)
    assert kappa[20] == pytest.approx(1.8724, abs=5e-5)
    assert kappa[4] > kappa[8] > kappa[12] > kappa[20] > 1.870


def test_degree_none_is_the_smallest_passing_and_fixed_degree_is_checked():
    a, b, c = corner_at(100)
    f = corner_fillet(a, b, c, setback=1.0)
    assert f.polygon_size == 5 and critical_angle(4, "bezier") < np.radians(100) <= critical_angle(5, "bezier")
    assert corner_fillet(a, b, c, setback=1.0, polygon_size=9).polygon_size == 9
    with pytest.raises(EulerFilletError, match="polygon size 4 fails the monotone-curvature test"):
        corner_fillet(a, b, c, setback=1.0, polygon_size=4)
    with pytest.raises(EulerFilletError, match="above the limit 6"):
        corner_fillet(*corner_at(150), setback=1.0, max_polygon_size=6)


def test_reflex_corner_is_the_mirror_image():
    f = corner_fillet((-2, 0), (0, 0), (1, 1), setback=0.5)
    g = corner_fillet((-2, 0), (0, 0), (1, -1), setback=0.5)
    for s, t in zip(f.segments, g.segments):
        assert np.allclose(s.poles * [1, -1], t.poles, atol=1e-15)
    assert f.max_curvature == pytest.approx(-g.max_curvature)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_3d_corner_is_the_planar_fillet_in_its_plane(method):
    rng = np.random.default_rng(11)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    a2, b2, c2 = corner_at(70)
    lift = lambda p: np.array([p[0], p[1], 0.0]) @ q.T + [1.0, -2.0, 3.0]
    f2 = corner_fillet(a2, b2, c2, method=method, setback=0.9)
    f3 = corner_fillet(lift(a2), lift(b2), lift(c2), method=method, setback=0.9)
    assert f3.polygon_size == f2.polygon_size
    for s2, s3 in zip(f2.segments, f3.segments):
        assert np.allclose(np.array([lift(p) for p in s2.poles]), s3.poles, atol=1e-14)
    check_fillet(list(f3.segments), lift(a2), lift(b2), lift(c2), 0.9)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({}, "exactly one size argument"),
        ({"setback": 1.0, "deviation": 0.2}, "exactly one size argument"),
        ({"setback": 0.0}, "must be a finite number > 0"),
        ({"setback": -1.0}, "must be a finite number > 0"),
        ({"setback": float("nan")}, "must be a finite number > 0"),
        ({"min_radius": float("inf")}, "must be a finite number > 0"),
        ({"setback": 1.0, "method": "arc"}, "unknown method"),
        ({"setback": 1.0, "polygon_size": 2}, r"polygon_size must be 0 \(automatic\) or a whole number from 3 to 60"),
    ],
)
def test_bad_arguments(kwargs, message):
    with pytest.raises(EulerFilletError, match=message):
        corner_fillet(A, B, C, **kwargs)


def test_bad_corners():
    with pytest.raises(EulerFilletError, match="zero-length edge"):
        corner_fillet(A, A, C, setback=1.0)
    with pytest.raises(EulerFilletError, match="collinear"):
        corner_fillet((0, 0), (1, 0), (2, 0), setback=1.0)
    with pytest.raises(EulerFilletError, match="too close to a reversal"):
        corner_fillet((0, 0), (1, 0), (0, 1e-6), setback=1.0)
    with pytest.raises(EulerFilletError, match="not finite"):
        corner_fillet((0, np.nan), (1, 0), (1, 1), setback=1.0)
    assert issubclass(EulerFilletError, ValueError)
