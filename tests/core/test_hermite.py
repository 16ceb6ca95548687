"""Planar G1 Hermite Euler spirals: exact ends, monotone curvature, the principal root."""
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from freecad_euler.core import EulerFilletError, hermite_2d, solve_hermite
from freecad_euler.core.fillets.half import half_shape
from freecad_euler.core.blends.hermite import hermite_terms, total_turning
from freecad_euler.core.methods import method_of
from blend_checks import check_blend, euler_polygon_errors, is_monotone

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

SETTINGS = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
METHODS = ["bezier", "bspline"]


def direction(angle):
    return np.array([np.cos(angle), np.sin(angle)])


@st.composite
def hermite_data(draw):
    """Random G1 data: chord of length 1e-6 ... 1e6 anywhere, tangents at any angle or in
    special positions (symmetric about the chord's bisector, parallel, along the chord,
    pointing backwards)."""
    scale = 10.0 ** draw(st.floats(-6, 6))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    ps = rng.uniform(-1, 1, 2) * scale
    chord = rng.normal(size=2) * scale
    a, b = rng.uniform(-np.pi, np.pi, 2)
    c = np.arctan2(chord[1], chord[0])
    special = draw(st.sampled_from(["random", "symmetric", "s-curve", "along", "backwards"]))
    if special == "symmetric":  # arc-like: root dtheta = 0 on the bracketing grid
        b = 2 * c - a
    elif special == "s-curve":
        b = a
    elif special == "along":
        a = c
    elif special == "backwards":
        a = c + np.pi
    return ps, direction(a), ps + chord, direction(b)


@SETTINGS
@given(hermite_data(), st.sampled_from(METHODS))
def test_random_data_give_exact_spirals(data, method):
    """Every datum is solved (none is T_S = -T_E along the chord) and meets the contract."""
    ps, ts, pe, te = data
    blend = hermite_2d(*data, method=method)
    figures = check_blend(blend, ps, ts, pe, te)
    if blend.kind == "single":
        assert is_monotone(figures["kappa"])
    else:
        assert figures["signed_extrema"] <= 1
    for piece in blend.pieces:
        spread, second = euler_polygon_errors(piece.polygon)
        assert spread <= 1e-12 and second <= 1e-12
    assert blend.degree == (blend.polygon_size if method == "bezier" else 3)


@pytest.mark.parametrize("method", METHODS)
def test_principal_root_has_the_least_turning(method):
    """Every root of the chord equation on a fine scan turns at least as much."""
    n = 8
    terms = hermite_terms(n, method_of(method))
    rng = np.random.default_rng(7)
    for a_s, a_e in rng.uniform(-2.5, 2.5, (40, 2)):
        theta1, dtheta, ok = solve_hermite(a_s, a_e, n, method)
        if not ok:
            continue
        turning = np.float64(a_e - a_s)
        grid = np.linspace(-60, 60, 240001) * terms.step
        psi = a_s + turning * terms.alpha + grid[:, None] * terms.rho
        g = np.sin(psi) @ terms.omega
        along = np.cos(psi) @ terms.omega
        roots = np.flatnonzero((g[:-1] * g[1:] <= 0) & (along[:-1] > 0))
        best = total_turning(turning, dtheta, terms)
        assert best <= total_turning(turning[None], grid[roots], terms).min() + 1e-3  # grid resolution


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("n", [4, 6, 11])
def test_corner_half_is_its_own_hermite_solution(method, n):
    """A half fillet (theta_1 = 0, eqs. 3, 12) solves its own Hermite data."""
    alpha = np.radians(70.0)
    shape = half_shape(alpha, n, method_of(method))
    chord = shape.apex[0] - shape.start[0]
    a_s = np.angle(1.0 / chord)
    a_e = np.angle(np.exp(0.5j * alpha) / chord)
    theta1, dtheta, ok = solve_hermite(a_s, a_e, n, method)
    assert ok
    assert abs(theta1) <= 1e-13
    assert dtheta == pytest.approx(method_of(method).dtheta(alpha, n), rel=1e-12)


@pytest.mark.parametrize("method", METHODS)
def test_roots_are_exact_for_every_n(method):
    """The chord equation's residual is at rounding level, also for data whose root lies on
    the bracketing grid (symmetric data: dtheta = 0)."""
    rng = np.random.default_rng(11)
    a = np.concatenate([rng.uniform(-np.pi, np.pi, (2, 400)), [[0.7, -0.7, 0.0], [-0.7, 0.7, 0.0]]], axis=1)
    for n in range(4, 21):
        terms = hermite_terms(n, method_of(method))
        theta1, dtheta, ok = solve_hermite(a[0], a[1], n, method)
        assert ok[-3:].all() and np.abs(dtheta[-3:]).max() <= 1e-15
        psi = a[0, ok, None] + (a[1, ok] - a[0, ok])[:, None] * terms.alpha + dtheta[ok, None] * terms.rho
        assert np.abs(np.sin(psi) @ terms.omega).max() <= 1e-13
        assert (np.cos(psi) @ terms.omega).min() > 0.0
        assert np.isnan(dtheta[~ok]).all() and np.isnan(theta1[~ok]).all()


@pytest.mark.parametrize("method", METHODS)
def test_solver_is_vectorised(method):
    rng = np.random.default_rng(3)
    a = rng.uniform(-np.pi, np.pi, (2, 50))
    theta1, dtheta, ok = solve_hermite(a[0], a[1], 7, method)
    for k in range(0, 50, 7):
        t1, dt, o = solve_hermite(a[0, k], a[1, k], 7, method)
        assert o == ok[k]
        if o:
            assert t1 == pytest.approx(theta1[k], abs=1e-14) and dt == pytest.approx(dtheta[k], abs=1e-14)
    assert ok.mean() > 0.8


@pytest.mark.parametrize("method", METHODS)
def test_s_curve_and_straight_line(method):
    blend = hermite_2d([0, 0], direction(0.4), [10, 0], direction(0.4), method=method)
    figures = check_blend(blend, [0, 0], direction(0.4), [10, 0], direction(0.4))
    kappa = figures["kappa"]
    assert kappa.min() < 0 < kappa.max()
    assert is_monotone(kappa)
    assert blend.turning == pytest.approx(0.0, abs=1e-15)
    line = hermite_2d([1, 1], [1, 1], [3, 3], [2, 2], method=method)
    assert np.abs(line.segments[0].curvature(np.linspace(*line.segments[0].domain, 11))).max() <= 1e-12
    assert line.polygon_size == 4


def test_degree_rises_with_the_turning():
    ns = [hermite_2d([0, 0], direction(-0.2 * k), [1, 0], direction(0.45 * k)).polygon_size for k in (1, 2, 3)]
    assert ns == sorted(ns) and ns[0] < ns[-1]


@pytest.mark.parametrize(
    "args, message",
    [
        (([0, 0], [1, 0], [0, 0], [1, 0]), "coincide"),
        (([0, 0], [0, 0], [1, 0], [1, 0]), "non-zero"),
        (([0, np.nan], [1, 0], [1, 0], [1, 0]), "not finite"),
        (([0, 0, 0], [1, 0], [1, 0], [1, 0]), "2 coordinates"),
        (("x", [1, 0], [1, 0], [1, 0]), "not an array of numbers"),
        (([0, 0], "x", [1, 0], [1, 0]), "not a vector"),
        (([0, 0], [1, 0], [1, 0], [-1, 0]), "T_S = -T_E along the chord"),
        (([0, 0], [-1, 0], [1, 0], [1, 0]), "T_S = -T_E along the chord"),
    ],
)
def test_bad_data_raise_eulerfillet_error(args, message):
    with pytest.raises(EulerFilletError, match=message):
        hermite_2d(*args)


def test_bad_options_raise_eulerfillet_error():
    with pytest.raises(EulerFilletError, match="unknown method"):
        hermite_2d([0, 0], [1, 0], [1, 1], [0, 1], method="nurbs")
    with pytest.raises(EulerFilletError, match="max_polygon_size"):
        hermite_2d([0, 0], [1, 0], [1, 1], [0, 1], max_polygon_size=2)
