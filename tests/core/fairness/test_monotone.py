"""The exact monotonicity test and the critical angles it gives."""
import numpy as np
import pytest

from freecad_euler.core import critical_angle, curvature_is_monotone, half_is_monotone, half_polygon
from freecad_euler.core.fairness.monotone import curvature_derivative_numerator, proves_nonnegative
from freecad_euler.core.curves.bezier import bezier_points
from freecad_euler.core.curves.bspline import uniform_bezier_spans
from freecad_euler.core.curves.polygon import as_xy
from freecad_euler.core.curves.segments import Segment


def sampled_curvature(poles, count=20001):
    return Segment("bezier", len(poles) - 1, np.asarray(poles)).curvature(np.linspace(0, 1, count))


def half_curvature(alpha, n, method, count=4001):
    poly = as_xy(half_polygon(alpha, n, method))
    pieces = [poly] if method == "bezier" else list(uniform_bezier_spans(poly))
    return np.concatenate([sampled_curvature(p, count)[:-1] for p in pieces])


def test_proves_nonnegative_needs_a_proof():
    # (2t - 1)^2 + c in Bernstein form of degree 2: [1 + c, -1 + c, 1 + c]
    assert proves_nonnegative(np.array([1.0, -1.0, 1.0]) + 1e-9)
    assert not proves_nonnegative(np.array([1.0, -1.0, 1.0]) - 1e-9)
    assert not proves_nonnegative(np.array([-1e-12, 1.0, 1.0]))


def test_numerator_sign_matches_sampled_curvature_slope():
    rng = np.random.default_rng(3)
    poles = rng.normal(size=(6, 2))
    coefs = curvature_derivative_numerator(poles)
    t = np.linspace(0.01, 0.99, 99)
    from freecad_euler.core import bernstein_basis

    num = bernstein_basis(len(coefs) - 1, t) @ coefs
    h = 1e-6
    seg = Segment("bezier", 5, poles)
    slope = (seg.curvature(t + h) - seg.curvature(t - h)) / (2 * h)
    speed = np.linalg.norm(seg.derivatives(t, 1)[1], axis=1)
    assert np.allclose(num / speed**5, slope, rtol=1e-5, atol=1e-6)


def test_s_curve_is_rejected_and_euler_half_accepted():
    s_curve = np.array([[0, 0], [1, 1], [2, -1], [3, 0]], dtype=float)
    assert not curvature_is_monotone(s_curve)
    assert curvature_is_monotone(as_xy(half_polygon(np.radians(40), 4, "bezier")))


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_accepted_set_is_the_interval_up_to_the_critical_angle(method):
    grid = np.radians(np.arange(0.05, 180.0, 0.05))
    for n in range(4, 21):
        crit = critical_angle(n, method)
        passed = half_is_monotone(grid, n, method)
        assert np.array_equal(passed, grid <= crit), (method, n)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_test_is_sound_and_tight_against_dense_sampling(method):
    for n in range(4, 12):
        crit = critical_angle(n, method)
        if crit >= np.pi - 1e-3:
            k = half_curvature(crit, n, method)
            assert np.diff(k).min() >= -1e-12 * k.max()
            continue
        below = half_curvature(crit - 1e-9, n, method)
        assert np.diff(below).min() >= -1e-10 * below.max(), (method, n)
        above = half_curvature(crit + np.radians(2.0), n, method)
        assert np.diff(above).min() < 0.0, (method, n)


def test_paper_degrees_follow_from_the_critical_angles():
    crit = {n: np.degrees(critical_angle(n, "bezier")) for n in range(4, 8)}
    assert crit[4] >= 72.0  # hexagon (60) and pentagram inner corners (72): degree 4
    assert crit[6] < 144.0 <= crit[7]  # pentagram tips: degree 7
