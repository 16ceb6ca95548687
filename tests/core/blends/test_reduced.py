"""The reduced chord equation of planar G1 Hermite Euler polygons (core/blends/reduced.py):
the principal root, exact roots for every n, the two roots nearest dtheta = 0, vectorised
over data and polygon sizes."""
import numpy as np
import pytest

from freecad_euler.core import solve_hermite
from freecad_euler.core.blends.reduced import TermStack, hermite_terms, solve_roots, solve_stack, total_turning
from freecad_euler.core.fillets.half import half_shape
from freecad_euler.core.methods import method_of

pytestmark = pytest.mark.filterwarnings("error")

METHODS = ["bezier", "bspline"]


@pytest.mark.parametrize("method", METHODS)
def test_principal_root_has_the_least_turning(method):
    """Every root of the chord equation on a fine scan turns at least as much."""
    n = 8
    terms = hermite_terms(n, method_of(method))
    stack = TermStack.of([terms])
    rng = np.random.default_rng(7)
    for a_s, a_e in rng.uniform(-2.5, 2.5, (40, 2)):
        theta1, dtheta, ok = solve_hermite(a_s, a_e, n, method)
        if not ok:
            continue
        turning = np.float64(a_e - a_s)
        grid = np.linspace(-60, 60, 240001) * terms.step
        psi = a_s + turning * terms.u + grid[:, None] * terms.v
        g = np.sin(psi) @ terms.omega
        along = np.cos(psi) @ terms.omega
        roots = np.flatnonzero((g[:-1] * g[1:] <= 0) & (along[:-1] > 0))
        best = total_turning(turning[None], np.array([dtheta]), stack)[0]
        others = total_turning(np.full((1, len(roots)), turning), grid[roots][None], stack)[0]
        assert best <= others.min() + 1e-3  # grid resolution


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
        psi = a[0, ok, None] + (a[1, ok] - a[0, ok])[:, None] * terms.u + dtheta[ok, None] * terms.v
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
def test_both_roots_and_the_stack_of_sizes(method):
    """solve_roots gives the roots nearest dtheta = 0 below and above it, each a root; a stack
    of polygon sizes solves every size's equation as solve_hermite does alone, and the
    principal root of solve_stack is one of the two."""
    m = method_of(method)
    sizes = list(range(4, 21))
    stack = TermStack.of([hermite_terms(n, m) for n in sizes])
    rng = np.random.default_rng(5)
    both = 0
    for a_s, a_e in rng.uniform(-3.0, 3.0, (12, 2)):
        theta1, dtheta, solved = solve_roots(np.full(len(sizes), a_s), np.full(len(sizes), a_e), stack)
        one_t, one_d, one_ok = solve_stack(np.full(len(sizes), a_s), np.full(len(sizes), a_e), stack)
        for row, n in enumerate(sizes):
            terms = hermite_terms(n, m)
            for column in np.flatnonzero(solved[row]):
                psi = a_s + (a_e - a_s) * terms.u + dtheta[row, column] * terms.v
                assert abs(np.sin(psi) @ terms.omega) <= 1e-13 and np.cos(psi) @ terms.omega > 0.0
                assert (dtheta[row, column] <= 0.0) == (column == 0) or dtheta[row, column] == 0.0
            both += solved[row].all()
            t, d, ok = solve_hermite(a_s, a_e, n, method)
            assert ok == one_ok[row] and (not ok or d == pytest.approx(one_d[row], abs=1e-14))
            assert not ok or np.isclose(dtheta[row][solved[row]], d, rtol=0.0, atol=1e-14).any()
    assert both > 50
