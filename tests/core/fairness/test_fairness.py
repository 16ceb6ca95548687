"""The fairness package: the batched Bernstein sign test, the one extremum count and its
margin, the energy and kappa_max metrics, the fairness order, the committed table of
critical angles."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from freecad_euler.core.curves.bezier import bernstein_basis, split_bezier
from freecad_euler.core.curves.segments import Segment
from freecad_euler.core.fairness import monotone
from freecad_euler.core.fairness.bernstein import bernstein_signs, sign_changes, sign_sequences
from freecad_euler.core.fairness.energy import curve_metrics
from freecad_euler.core.fairness.extrema import MARGIN, count_extrema, numerator
from freecad_euler.core.fairness.order import Attempt, Outcome, fairest
from freecad_euler.core.methods import METHODS
from freecad_euler.report.measures import bending_energy, max_curvature
from drawn import noise

pytestmark = pytest.mark.filterwarnings("error")


def recursive_signs(coefs, tol, depth=0):
    """The sign sequence by recursive de Casteljau halving (the reference)."""
    signs = np.sign(coefs[np.abs(coefs) > tol]).astype(int)
    if signs.size == 0:
        return []
    if np.count_nonzero(signs[1:] != signs[:-1]) <= 1:
        return [int(signs[0]), int(signs[-1])]
    if depth >= 30:
        return None
    left, right = split_bezier(coefs)
    a, b = recursive_signs(left, tol, depth + 1), recursive_signs(right, tol, depth + 1)
    return None if a is None or b is None else a + b


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=40), st.sampled_from([0.0, 1e-12, 0.3]))
def test_batched_signs_are_the_recursive_ones(steps, tol):
    coefs = np.cumsum(steps)
    assert bernstein_signs(coefs, tol) == recursive_signs(coefs, tol)


def test_sign_sequences_of_known_polynomials():
    t = np.linspace(0.0, 1.0, 2001)
    for roots in ([0.3], [0.2, 0.7], [0.1, 0.5, 0.9], []):
        # prod (t - r) in Bernstein form: sample and solve for the coefficients (exact degree)
        degree = len(roots) + 2
        values = np.prod([t - r for r in roots], axis=0) * (1.5 + t * t) if roots else 1.5 + t * t
        coefs = np.linalg.lstsq(bernstein_basis(degree, t), values, rcond=None)[0]
        (signs,) = sign_sequences(coefs[None], 1e-12)
        assert sum(a != b for a, b in zip(signs, signs[1:])) == len(roots)
    assert sign_changes([np.array([-1.0, 2.0]), np.array([2.0, 1.0, -1.0])]) == 2


def test_the_margin_ignores_rounding_but_not_real_extrema():
    """A monotone curve whose numerator dips to -1e-14 of its scale at an end counts as
    monotone, one that dips to -1e-6 does not."""
    base = np.linspace(1.0, 2.0, 9)
    for dip, expected in ((1e-14, 0), (1e-6, 1)):
        coefs = base.copy()
        coefs[0] = -dip * 2.0
        (signs,) = sign_sequences(coefs[None], MARGIN * 2.0)
        assert sum(a != b for a, b in zip(signs, signs[1:])) == expected


@pytest.mark.parametrize("method", METHODS)
def test_counts_of_corner_halves_and_waves(method):
    half = method.bezier_spans(np.column_stack([method.half_polygon(1.2, 7).real, method.half_polygon(1.2, 7).imag]))
    wave = np.array([[0, 0], [1, 1], [2, -1], [3, 1], [4, 0]], dtype=float)
    space = np.column_stack([wave, np.linspace(0, 1, 5)])
    assert count_extrema([list(half), [wave], [np.column_stack([half[0], np.zeros(len(half[0]))])]]) == [0, 3, 0]
    assert count_extrema([[space]])[0] >= 1
    assert numerator(space).shape == (6 * 4 - 8,)


def segment_metrics(poles):
    segment = Segment("bezier", len(poles) - 1, poles)
    return bending_energy([segment]), max_curvature([segment], 4001)


@settings(max_examples=30, deadline=None)
@given(st.sampled_from([2, 3]), st.integers(3, 12), st.data())
def test_energy_and_peak_agree_with_the_report_measures(dim, degree, drawn):
    steps = drawn.draw(noise((degree + 1, dim), 2.0))
    steps[:, 0] += 4.0            # a drift forwards: no cusp
    poles = np.cumsum(steps, axis=0)
    energy, peak, length, _ = curve_metrics([[poles]])
    reference, sampled = segment_metrics(poles)
    assert energy[0] == pytest.approx(reference, rel=1e-12)
    assert 0.99 * sampled <= peak[0] <= sampled * (1 + 1e-4)
    halves = split_bezier(poles)
    both, top, total, _ = curve_metrics([list(halves)])
    assert length[0] == pytest.approx(Segment("bezier", degree, poles).length(), rel=1e-6)
    assert total[0] == pytest.approx(length[0], rel=1e-9)
    assert both[0] == pytest.approx(reference, rel=1e-4) and top[0] <= sampled * (1 + 1e-4)


def test_the_fairness_order():
    solved = [Attempt("a", Outcome.SOLVED, 2, 0, 1.0), Attempt("b", Outcome.SOLVED, 1, 1, 9.0),
              Attempt("c", Outcome.SOLVED, 1, 0, 9.0), Attempt("d", Outcome.SOLVED, 1, 0, 8.0),
              Attempt("e", Outcome.SOLVED, 1, 0, 7.995), Attempt("f", Outcome.UNSOLVED, 0)]
    assert fairest(solved) == 3                 # stage, extrema; d and e agree to 0.1 %: d, the earlier
    assert fairest(solved, tolerance=1e-6) == 4
    assert fairest(solved[4:]) == 0 and fairest(solved[5:]) is None
    assert fairest(solved[1:3], with_energy=False) == 1
    assert str(Attempt("n = 4", Outcome.REFUSED, detail="misses the end tangent")) == \
        "n = 4: refused-by-test (misses the end tangent)"


@pytest.mark.parametrize("method", METHODS)
def test_the_committed_critical_angles_are_the_tests_own(method):
    """Sizes of the table recomputed from the test (the whole table: tests/report)."""
    for n in (4, 9, 10, 17):
        stored = monotone.table()[(method.name, n)]
        computed = (monotone._critical_angle(n, method, 0.0, np.pi), monotone.computed_turning(n, method))
        assert stored == pytest.approx(computed, abs=1e-9)
        assert monotone.critical_angle(n, method) == stored[0]
    assert sorted(n for name, n in monotone.table() if name == method.name) == list(range(3, 61))
