"""The core's root finders and Newton homotopy (core/numerics/roots.py, homotopy.py), on
functions whose roots are known."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from freecad_euler.core.numerics.homotopy import continuation, newton
from freecad_euler.core.numerics.roots import bisect, halley, illinois, multisection, sign_brackets

pytestmark = pytest.mark.filterwarnings("error")


def test_sign_brackets_count_every_root_once():
    x = np.linspace(0.05, 3.0 * np.pi + 0.05, 300)       # no sample at a root
    change = sign_brackets(np.sin(x))
    roots = 0.5 * (x[:-1] + x[1:])[change]
    assert np.allclose(roots, [np.pi, 2 * np.pi, 3 * np.pi], atol=x[1] - x[0])
    assert sign_brackets(np.cos(x)).sum() == 3
    valid = np.ones(300, dtype=bool)
    valid[np.flatnonzero(sign_brackets(np.cos(x)))[1]] = False
    assert sign_brackets(np.cos(x), valid).sum() == 2
    assert sign_brackets(np.stack([np.cos(x), -np.cos(x)]), axis=1).sum(axis=1).tolist() == [3, 3]
    assert not sign_brackets([1.0, np.nan, -1.0]).any()
    # an exact zero is bracketed once, by the interval that ends at it
    assert sign_brackets([1.0, 0.0, -1.0]).tolist() == [True, False]
    assert sign_brackets([0.0, -1.0]).tolist() == [False]


@settings(max_examples=50, deadline=None)
@given(st.floats(-10.0, 10.0), st.floats(0.1, 10.0))
def test_bracketing_finders_reach_the_root_to_rounding(root, scale):
    """A cubic with one real root in the bracket: bisection, regula falsi (Illinois) and
    safeguarded Halley all end within a few ulp of it."""
    def fun(x, _=None):
        return scale * (x - root) * (1.0 + (x - root) ** 2)

    def derivatives(x, _):
        d = x - root
        return scale * d * (1.0 + d * d), scale * (1.0 + 3.0 * d * d), scale * 6.0 * d

    lo, hi = np.array([root - 3.0]), np.array([root + 1.5])
    tol = 8 * np.finfo(float).eps * max(abs(root), 1.0)
    assert abs(bisect(fun, lo, hi, fun(lo) > 0)[0] - root) <= tol
    assert abs(illinois(fun, lo, hi)[0] - root) <= tol
    x, done = halley(derivatives, lo, hi, lo, 1e-15 * scale)
    assert done[0] and abs(x[0] - root) <= tol


def test_vectorised_finders_solve_each_problem_on_its_own():
    targets = np.array([2.0, 3.0, 10.0, 0.5])

    def fun(x, k=slice(None)):
        return x ** 3 - targets[k]

    lo, hi = np.zeros(4), np.full(4, 3.0)
    expected = np.cbrt(targets)
    assert np.allclose(illinois(fun, lo, hi), expected, rtol=1e-15)
    assert np.allclose(bisect(fun, lo, hi, fun(lo) > 0), expected, rtol=1e-15)
    lo, width = multisection(lambda p, k: p ** 3 - targets[k, None], lo, hi - lo, fun(lo) > 0, 8, 16)
    assert (lo <= expected).all() and (expected <= lo + width).all() and (width <= 3.0 / 8 ** 16).all()


def test_bisection_of_a_jump_ends_at_the_jump_and_of_nan_is_nan():
    step = bisect(lambda x, _: np.where(x < 0.3, 1.0, -1.0), np.array([0.0]), np.array([1.0]), np.array([True]))
    assert abs(step[0] - 0.3) <= 1e-15
    nan = bisect(lambda x, _: np.where(x < 0.6, 1.0, np.nan), np.array([0.0]), np.array([1.0]), np.array([True]))
    assert np.isnan(nan[0])


def test_newton_and_continuation_on_a_batch():
    """x^2 + y^2 = r^2, x = y per row: Newton from near the root converges; the homotopy from
    r = 1 reaches every r; a singular Jacobian (at the origin) stops its row unsolved."""
    def residual(x, data, rows):
        r = np.stack([x[:, 0] ** 2 + x[:, 1] ** 2 - data[:, 0] ** 2, x[:, 0] - x[:, 1]], axis=-1)
        jac = np.stack([np.stack([2 * x[:, 0], 2 * x[:, 1]], -1), np.tile([1.0, -1.0], (len(x), 1))], axis=1)
        return r, jac

    radius = np.array([[1.0], [4.0], [9.0]])
    start = np.full((3, 2), np.sqrt(0.5))
    x, ok = continuation(residual, start, np.ones((3, 1)), radius, 8, 1e-13)
    assert ok.all() and np.allclose(x, radius / np.sqrt(2.0), rtol=1e-13)
    x, done = newton(residual, np.zeros((1, 2)), np.ones((1, 1)), np.arange(1), 8, 1e-13)
    assert not done[0]
