"""Planar G1 Hermite Euler blends (core/blends/hermite.py): exact ends, monotone curvature of a single
curve, the fairness order among the candidates, the attempts, refusals."""
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from freecad_euler.core import EulerFilletError, hermite_2d
from freecad_euler.core.blends.hermite import G1Hermite
from freecad_euler.core.errors import NoSolutionError
from freecad_euler.core.fairness.order import Outcome, fairest
from blend_checks import STRAIGHT, check_blend, euler_polygon_errors, is_monotone
from drawn import assume_one_answer, ANGLES, assume_no_reversal, direction, noise, points, reals, vectors

pytestmark = pytest.mark.filterwarnings("error")

SETTINGS = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
METHODS = ["bezier", "bspline"]


@st.composite
def hermite_data(draw):
    """G1 data: chord of length 1e-6 ... 1e6 anywhere, tangents at any angle or in
    special positions (symmetric about the chord's bisector, parallel, along the chord,
    pointing backwards); never the invalid T_S = -T_E along the chord."""
    scale = 10.0 ** draw(reals(-6, 6))
    ps = draw(points(2)) * scale
    chord = draw(vectors(2)) * scale
    a, b = draw(ANGLES), draw(ANGLES)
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
    ts, te = direction(a), direction(b)
    assume_no_reversal(ts, te, chord)
    return ps, ts, ps + chord, te


@SETTINGS
@given(hermite_data(), st.sampled_from(METHODS))
def test_random_data_give_exact_spirals(data, method):
    """Every datum is solved (none is T_S = -T_E along the chord) and meets the contract."""
    ps, ts, pe, te = data
    blend = hermite_2d(*data, method=method)
    figures = check_blend(blend, ps, ts, pe, te)
    if blend.kind == "single" and np.abs(figures["kappa"]).max() * np.linalg.norm(pe - ps) > STRAIGHT:
        assert is_monotone(figures["kappa"])  # (a straight blend's curvature is rounding: check_blend)
    else:
        assert figures["signed_extrema"] <= 1
    for piece in blend.pieces:
        spread, second = euler_polygon_errors(piece.polygon)
        assert spread <= 1e-12 and second <= 1e-12
    assert blend.degree == (blend.polygon_size if method == "bezier" else 3)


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


@pytest.mark.parametrize("method", METHODS)
def test_the_blend_is_the_fairest_of_its_attempts(method):
    """Every candidate tried is an attempt; the blend is the one the fairness order puts
    first among the solved ones of the first stage that has one (fewest pieces, then
    extrema, then integral kappa^2 ds times the length to 0.1 %, then the plan's position),
    its metrics its attempt's."""
    rng = np.random.default_rng(4)
    stages = set()
    for _ in range(6):
        data = (rng.normal(size=2), direction(rng.uniform(-np.pi, np.pi)), rng.normal(size=2),
                direction(rng.uniform(-np.pi, np.pi)))
        blend = hermite_2d(*data, method=method)
        solved = [a for a in blend.attempts if a.outcome is Outcome.SOLVED]
        stage = min(a.stage for a in solved)
        assert stage == len(blend.pieces) or blend.kind == "spirals" and stage == 2
        best = blend.attempts[fairest([a if a.stage == stage else a.__class__(a.what, Outcome.UNSOLVED)
                                       for a in blend.attempts])]
        assert (best.extrema, best.energy, best.kappa_max) == (blend.extrema, blend.energy, blend.kappa_max)
        assert all(a.extrema >= blend.extrema for a in solved if a.stage == stage)
        assert all(a.energy * a.length >= best.energy * best.length / (1 + 1e-3) for a in solved
                   if a.stage == stage and a.extrema == blend.extrema)
        earlier = [a for a in blend.attempts if a.stage < stage]
        assert all(a.outcome is not Outcome.SOLVED for a in earlier)
        stages.add(stage)
        figures = check_blend(blend, *data)
        assert figures["signed_extrema"] <= blend.extrema
    assert len(stages) >= 2


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(ANGLES, ANGLES, st.sampled_from(METHODS), ANGLES, reals(-6, 6), st.sampled_from([0.0, 1e3]), vectors(2),
       noise((4, 2)))
def test_the_same_shape_moved_rotated_scaled_or_rounded_gives_the_same_blend(a_s, a_e, method, turn, exponent, shift,
                                                                            offset, wiggle):
    """The blend is a function of the data's shape: the data rotated, scaled, moved (also
    1e3 chords away, where the coordinates' rounding is 1e-13 of them) or perturbed by
    1e-13 give the same configuration and energy (data that hardly turn too: their
    candidates' energies are rounding, and tie, fairness.order.ENERGY_FLOOR)."""
    data = (np.zeros(2), direction(a_s), np.array([1.0, 0.0]), direction(a_e))
    assume_no_reversal(data[1], data[3], data[2])
    assume_one_answer(data[1], data[3], data[2])
    reference = hermite_2d(*data, method=method)
    scale = 10.0 ** exponent
    rotation = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
    offset = offset * scale * (1.0 + shift)
    moved = (offset, rotation @ data[1], offset + scale * (rotation @ data[2]), rotation @ data[3])
    noisy = tuple(v * (1.0 + 1e-13 * w) for v, w in zip(data, wiggle))
    for other in (moved, noisy):
        blend = hermite_2d(*other, method=method)
        assert (blend.kind, blend.polygon_size, len(blend.pieces)) == (reference.kind, reference.polygon_size,
                                                                      len(reference.pieces))
        assert blend.extrema == reference.extrema
        assert blend.energy == pytest.approx(reference.energy, rel=1e-9 if shift == 0.0 else 1e-6,
                                             abs=1e-18)


@pytest.mark.parametrize("method", METHODS)
def test_data_that_hardly_turn_give_one_blend_however_placed(method):
    """Tangents 2e-22 rad apart: every candidate's normalised energy is rounding (1.8e-43 here,
    1e-31 rotated) and they tie, so the plan's first is the blend wherever the data lie."""
    tangent = direction(2.1176e-22)
    rotation = np.array([[np.cos(1.0), -np.sin(1.0)], [np.sin(1.0), np.cos(1.0)]])
    here = hermite_2d((0, 0), (1, 0), (1, 0), tangent, method=method)
    moved = hermite_2d((1, 0), rotation @ [1, 0], np.array([1, 0]) + rotation @ [1, 0], rotation @ tangent,
                       method=method)
    assert (here.kind, here.polygon_size, len(here.pieces)) == (moved.kind, moved.polygon_size, len(moved.pieces))


@pytest.mark.parametrize("method", METHODS)
def test_refusals_say_what_was_tried(method):
    """A fixed polygon size too small for the data: NoSolutionError with its attempts, each
    saying what was tried and how it ended; invalid data are refused by the input checks."""
    with pytest.raises(NoSolutionError, match="with n = 4") as info:
        G1Hermite(method).solve([0, 0], [-1, 0.0], [1, 0], [-1, 0.02], polygon_size=4)
    assert info.value.attempts and all(":" in line for line in info.value.attempts)
    assert any("too-many-extrema" in line or "refused-by-test" in line for line in info.value.attempts)
    with pytest.raises(EulerFilletError) as bad:      # the input checks' own class (core/checks.py)
        hermite_2d([0, 0], [1, 0], [0, 0], [1, 0], method=method)
    assert not isinstance(bad.value, NoSolutionError)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("scale", [1e-300, 1e-200, 1e99])
def test_tiny_and_huge_chords_print_no_warning(method, scale):
    """Chords of 1e-300 and 1e99: the same blend scaled, no floating-point warning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        blend = hermite_2d([0, 0], direction(0.7), [scale, 0.0], direction(-0.4), method=method)
        reference = hermite_2d([0, 0], direction(0.7), [1.0, 0.0], direction(-0.4), method=method)
    assert blend.polygon_size == reference.polygon_size and blend.kind == reference.kind
    assert np.allclose(blend.polygon / scale, reference.polygon, rtol=0.0, atol=1e-12)
