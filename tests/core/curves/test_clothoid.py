"""Fresnel integrals and the exact clothoid corner pair, against independent quadrature."""
import numpy as np
import pytest

from fillet_checks import quadrature
from freecad_euler.core import EulerFilletError, clothoid_corner, fresnel
from freecad_euler.core.curves.clothoid import SERIES_LIMIT


def fresnel_by_quadrature(x):
    panels = max(8, int(40 * abs(x) ** 2) + 8)
    c = quadrature(lambda t: np.cos(0.5 * np.pi * t * t), 0.0, x, panels)
    s = quadrature(lambda t: np.sin(0.5 * np.pi * t * t), 0.0, x, panels)
    return c, s


ARGUMENTS = [0.0, 1e-9, 0.01, 0.2, 0.5, 0.9, 1.0, 1.3, SERIES_LIMIT - 1e-9, SERIES_LIMIT,
             SERIES_LIMIT + 1e-9, 1.7, 2.0, 2.5, 3.0, 4.2, 5.0, 6.5, 8.0, -0.7, -3.1]


@pytest.mark.parametrize("x", ARGUMENTS)
def test_fresnel_matches_quadrature(x):
    c, s = fresnel(x)
    qc, qs = fresnel_by_quadrature(x)
    assert abs(c - qc) < 1e-12 and abs(s - qs) < 1e-12


def test_fresnel_matches_mpmath_far_out():
    mpmath = pytest.importorskip("mpmath")
    mpmath.mp.dps = 30
    x = np.array([0.3, 1.2, 1.6, 3.7, 12.0, 47.5, 333.3, 2500.0])
    c, s = fresnel(x)
    assert np.abs(c - np.array([float(mpmath.fresnelc(v)) for v in x])).max() < 1e-12
    assert np.abs(s - np.array([float(mpmath.fresnels(v)) for v in x])).max() < 1e-12


def test_fresnel_shape_symmetry_and_limits():
    x = np.linspace(-4.0, 4.0, 24).reshape(4, 6)
    c, s = fresnel(x)
    assert c.shape == s.shape == (4, 6)
    cn, sn = fresnel(-x)
    assert np.array_equal(cn, -c) and np.array_equal(sn, -s)
    far = np.array([1e3, 1e4])
    c, s = fresnel(far)
    # C(x) = 1/2 + sin(pi x^2 / 2) / (pi x) + O(x^-3), likewise S with -cos.
    assert np.abs(c - 0.5 - np.sin(0.5 * np.pi * far**2) / (np.pi * far)).max() < 1e-8
    assert np.abs(s - 0.5 + np.cos(0.5 * np.pi * far**2) / (np.pi * far)).max() < 1e-8
    assert np.ndim(fresnel(0.5)[0]) == 0


def test_fresnel_is_continuous_where_the_method_changes():
    h = 1e-9
    c, s = fresnel(SERIES_LIMIT + np.array([-h, 0.0, h]))
    phase = 0.5 * np.pi * SERIES_LIMIT**2
    # Both one-sided differences agree with the derivatives cos, sin(pi x^2 / 2).
    assert np.abs(np.diff(c) - h * np.cos(phase)).max() < 1e-15
    assert np.abs(np.diff(s) - h * np.sin(phase)).max() < 1e-15


ANGLES = np.radians([5.0, 30.0, 60.0, 90.0, 144.0, 170.0])


def clothoid_point(pair, s):
    """Point of the first half at arc length s by quadrature of cos, sin of c u^2 / 2."""
    x = quadrature(lambda u: np.cos(0.5 * pair.sharpness * u * u), 0.0, s, 64)
    y = quadrature(lambda u: np.sin(0.5 * pair.sharpness * u * u), 0.0, s, 64)
    return np.array([x, y])


@pytest.mark.parametrize("alpha", ANGLES)
def test_apex_is_on_the_bisector_with_the_half_turning(alpha):
    pair = clothoid_corner(alpha, 1.0)
    apex = clothoid_point(pair, pair.half_length)
    assert np.allclose(apex, pair.apex, atol=1e-13)
    u = np.array([np.cos(alpha / 2), np.sin(alpha / 2)])
    assert abs((apex - [1.0, 0.0]) @ u) < 1e-13
    assert np.isclose(0.5 * pair.sharpness * pair.half_length**2, alpha / 2, rtol=1e-14)


@pytest.mark.parametrize("alpha", ANGLES)
def test_closed_forms_match_quadrature(alpha):
    pair = clothoid_corner(alpha, 1.0)
    length = pair.length
    bending = quadrature(lambda s: pair.curvature(s) ** 2, 0.0, length, 2)
    assert np.isclose(pair.bending_energy, bending, rtol=1e-13)
    assert np.isclose(pair.curvature_variation, 2 * pair.sharpness**2 * pair.half_length, rtol=1e-14)
    assert np.isclose(pair.kappa_max, pair.curvature(pair.half_length), rtol=1e-14)
    s = np.linspace(0.0, length, 4001)
    gaps = np.linalg.norm(pair.points(s) - [1.0, 0.0], axis=1)
    assert np.isclose(gaps.min(), pair.deviation, rtol=1e-6)
    assert np.argmin(gaps) == 2000


@pytest.mark.parametrize("alpha", ANGLES)
def test_points_start_and_end_on_the_edges(alpha):
    pair = clothoid_corner(alpha, 2.5)
    start, mid, end = pair.points([0.0, pair.half_length, pair.length])
    assert np.allclose(start, 0.0, atol=1e-15)
    assert np.allclose(mid, pair.apex, atol=1e-14)
    assert np.allclose(end, [2.5 + 2.5 * np.cos(alpha), 2.5 * np.sin(alpha)], atol=1e-13)
    s = np.array([0.1, 0.3]) * pair.half_length
    assert np.allclose(pair.points(s), [clothoid_point(pair, v) for v in s], atol=1e-13)


def test_scaling_and_small_angle_limit():
    one, three = clothoid_corner(1.0, 1.0), clothoid_corner(-1.0, 3.0)
    assert np.isclose(three.length, 3 * one.length) and np.isclose(three.kappa_max, one.kappa_max / 3)
    assert np.isclose(three.bending_energy, one.bending_energy / 3)
    assert np.isclose(three.curvature_variation, one.curvature_variation / 27)
    tiny = 1e-4
    pair = clothoid_corner(tiny, 1.0)
    # Curvature rises linearly to twice the arc's 1/R = tan(alpha/2) over the setback.
    assert np.isclose(pair.kappa_max / np.tan(tiny / 2), 2.0, rtol=1e-6)
    assert np.isclose(pair.length, 2.0, rtol=1e-6)


@pytest.mark.parametrize("alpha, setback", [(0.0, 1.0), (np.pi, 1.0), (1.0, 0.0), (1.0, np.nan), (4.0, 1.0)])
def test_bad_input_is_refused(alpha, setback):
    with pytest.raises(EulerFilletError):
        clothoid_corner(alpha, setback)
