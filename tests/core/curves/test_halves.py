"""Euler halves (halves.euler_half) measured on their curves, and join_lengths."""
import numpy as np
import pytest

from freecad_euler.core.curves.halves import euler_half, join_lengths
from freecad_euler.core.methods import BEZIER, BSPLINE
from freecad_euler.core.curves.polygon import as_xy

METHODS = [BEZIER, BSPLINE]


def curve_of(polygon, method):
    poles, knots = method.clamped(as_xy(polygon))
    return method.segment(poles, knots)


def tangent_angle(segment, t):
    d1 = segment.derivatives(np.array([t]), 1)[1][0]
    return float(np.arctan2(d1[1], d1[0]))


@pytest.mark.parametrize("method", METHODS, ids=lambda m: m.name)
@pytest.mark.parametrize("n", [4, 7, 15])
def test_a_canonical_half_is_the_corner_half(method, n):
    beta = np.array([0.3, 0.9, 1.4])
    polygon, chord, kappa = euler_half(beta, n, method)
    canonical = method.half_polygon(2.0 * beta, n)
    start, end = method.curve_ends(canonical)
    assert np.allclose(polygon, canonical - start[:, None], atol=1e-14)
    assert np.allclose(chord, end - start, atol=1e-14)
    assert np.allclose(kappa, method.kappa_max_unit(2.0 * beta, n), rtol=1e-13)


@pytest.mark.parametrize("method", METHODS, ids=lambda m: m.name)
@pytest.mark.parametrize("beta, theta1", [(0.8, 0.05), (1.2, -0.04), (0.5, 0.1)])
def test_a_half_with_a_first_turning_angle(method, beta, theta1):
    """The curve starts at 0 along +x, turns by beta, its chord and end curvature are the
    returned ones, and its start curvature is that of theta_1."""
    n = 9
    polygon, chord, kappa = euler_half(np.array([beta]), n, method, theta1)
    segment = curve_of(polygon[0], method)
    lo, hi = segment.domain
    start, end = segment.points(np.array([lo, hi]))
    assert np.allclose(start, 0.0, atol=1e-14)
    assert abs(tangent_angle(segment, lo)) <= 1e-13
    assert tangent_angle(segment, hi) == pytest.approx(beta, abs=1e-13)
    assert np.allclose(end, [chord[0].real, chord[0].imag], atol=1e-14)
    k0, k1 = segment.curvature(np.array([lo, hi]))
    assert k1 == pytest.approx(kappa[0], rel=1e-12)
    assert k0 == pytest.approx(method.end_curvature_unit(theta1, n), rel=1e-12)


def test_join_lengths():
    u, v = np.array([1 + 1j, 2 - 1j]), np.array([-1 + 2j, 1 + 3j])
    l1, l2 = join_lengths(u, v, np.array([0.5 + 4j, 3 + 1j]))
    assert np.allclose(l1 * u + l2 * v, [0.5 + 4j, 3 + 1j], atol=1e-14)
    parallel = join_lengths(1 + 1j, 2 + 2j, 1.0)
    assert np.isnan(parallel[0]) and np.isnan(parallel[1])
