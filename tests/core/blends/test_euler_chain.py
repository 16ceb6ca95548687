"""Chains of Euler pieces joined G2 (core/euler_chain.py): the linear forms behind the
chain's Hermite equation, G2 joints of the curves, and chain halves."""
import numpy as np
import pytest

from freecad_euler.core.blends.records import joint_errors
from freecad_euler.core.blends.splits import half_ends
from freecad_euler.core.fairness.extrema import count_extrema
from freecad_euler.core.blends.euler_chain import (
    angle_coefficients,
    chain_directions,
    chain_forms,
    chain_half,
    chain_polygons,
    chain_turnings,
)
from freecad_euler.core.blends.reduced import hermite_terms, solve_terms
from freecad_euler.core.methods import METHODS
from freecad_euler.core.curves.polygon import as_xy, edge_directions

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")


def segments(polygons, method):
    out = []
    for polygon in polygons:
        poles, knots = method.clamped(as_xy(polygon))
        out.append(method.segment(poles, knots))
    return out


@pytest.mark.parametrize("method", METHODS)
def test_one_piece_is_the_euler_polygon(method):
    n = 9
    a, b, nu, sigma, omega = chain_forms(n, 1, method)
    assert np.allclose(a, edge_directions(n, 1.0, 0.0)) and np.allclose(b, edge_directions(n, 0.0, 1.0))
    reference_nu, reference_sigma, reference_omega = method.hermite_weights(n)
    assert np.array_equal(nu, reference_nu) and sigma == reference_sigma and np.array_equal(omega, reference_omega)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("pieces", [2, 3, 5])
def test_chain_is_g2_and_its_turning_is_linear(method, pieces):
    """Equal end angles at the joints: curvature and tangent continuous on the curves; the
    total turning is k1 theta_1 + k2 dtheta, the sum of the pieces' turnings."""
    n, theta1, dtheta = 7, -0.3, 0.05
    polygons = chain_polygons(n, pieces, theta1, dtheta, method)
    gap, angle, jump = joint_errors(segments(polygons, method))
    assert gap <= 1e-14 and angle <= 1e-12 and jump <= 1e-11
    terms = hermite_terms(n, method, pieces)
    turnings = chain_turnings(n, pieces, theta1, dtheta, method)
    assert turnings.sum() == pytest.approx(terms.k1 * theta1 + terms.k2 * dtheta, abs=1e-13)
    first = segments(polygons[:1], method)[0]
    last = segments(polygons[-1:], method)[0]
    _, d0 = first.derivatives([first.domain[0]], 1)
    _, d1 = last.derivatives([last.domain[1]], 1)
    swept = np.angle(complex(*d1[0]) / complex(*d0[0]))
    assert swept == pytest.approx(np.angle(np.exp(1j * turnings.sum())), abs=1e-12)


@pytest.mark.parametrize("method", METHODS)
def test_chain_root_meets_the_tangents(method):
    """A root of the chain's reduced equation: the chain's curve from 0 to 1 leaves along
    a_S and arrives along a_E (both tangents against the chord, which no single curve of
    n <= 20 passes), its curvature with at most one interior extremum (exact test)."""
    a_s, a_e = np.radians(153.8), np.radians(175.6)
    n, pieces = {"bezier": 19, "bspline": 18}[method.name], 4   # the sizes hermite_2d's chain search ends at
    theta1, dtheta, ok = solve_terms(np.array([a_s]), np.array([a_e]), hermite_terms(n, method, pieces))
    assert ok[0]
    units = chain_polygons(n, pieces, theta1[0], dtheta[0], method)
    starts, ends = method.curve_ends(units)
    chord = ends[-1] - starts[0]
    polygons = (units - starts[0]) / chord
    first, last = segments(polygons[:1], method)[0], segments(polygons[-1:], method)[0]
    _, d0 = first.derivatives([first.domain[0]], 1)
    _, d1 = last.derivatives([last.domain[1]], 1)
    assert np.angle(complex(*d0[0])) == pytest.approx(a_s, abs=1e-10)
    assert np.angle(complex(*d1[0])) == pytest.approx(a_e, abs=1e-10)
    bezier = [piece for polygon in as_xy(polygons) for piece in method.bezier_spans(polygon)]
    assert count_extrema([bezier])[0] <= 1


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("rate", [1.0, 0.5, 2.0])
def test_chain_half_starts_straight_and_turns_beta(method, rate):
    n, pieces, beta = 8, 3, 2.5
    polygons = chain_half(beta, n, pieces, method, rate)
    parts = segments(polygons, method)
    gap, angle, jump = joint_errors(parts)
    assert gap <= 1e-14 and angle <= 1e-12 and jump <= 1e-11
    assert abs(parts[0].curvature(np.array([parts[0].domain[0]]))[0]) <= 1e-12
    tangents = [part.derivatives([part.domain[0], part.domain[1]], 1)[1] for part in (parts[0], parts[-1])]
    swept = np.angle(complex(*tangents[1][1]) / complex(*tangents[0][0]))
    assert swept == pytest.approx(np.angle(np.exp(1j * beta)), abs=1e-12)
    h, kappa = half_ends(np.array([beta, -beta]), n, method, pieces, rate)
    end = method.curve_ends(polygons[-1])[1]
    assert h[0] == pytest.approx(end, abs=1e-14) and h[1] == pytest.approx(np.conj(end), abs=1e-14)
    assert kappa[0] == pytest.approx(abs(parts[-1].curvature(np.array([parts[-1].domain[1]]))[0]), rel=1e-10)
    steps = np.diff(angle_coefficients(n, pieces, rate), axis=-1)
    assert np.allclose(steps, rate ** np.arange(pieces)[:, None])
    directions = chain_directions(n, pieces, 0.0, 1.0, 0.0, rate)
    assert directions.shape == (pieces, n)
