"""Planar G2 Hermite Euler blends (core.hermite_g2): the contract on every returned blend,
checked independently of the solver, and the share of the data solved."""
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from blend_checks import extremum_count, is_monotone
from fillet_checks import angle_between
from drawn import ANGLES, noise, reals, vectors
from freecad_euler.core import EulerFilletError, MAX_TANGENT_ERROR, hermite_g2
from freecad_euler.core.blends.euler_chain import angle_coefficients
from freecad_euler.core.blends.hermite_g2 import CURVATURE_TOLERANCE, MAX_EXTREMA, G2Hermite
from freecad_euler.core.errors import NoSolutionError
from freecad_euler.core.fairness.order import Outcome, fairest
from freecad_euler.core.curves.g2_runs import g2_map

pytestmark = pytest.mark.filterwarnings("error")

SETTINGS = settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
METHODS = ["bezier", "bspline"]
SAMPLES = 2001


def direction(angle):
    return np.array([np.cos(angle), np.sin(angle)])


@st.composite
def g2_data(draw, kmax=20.0):
    """Random G2 data: chord 1e-6 ... 1e6 anywhere, tangents at any angle or in special
    positions, curvatures |k| chord <= kmax or zero at one or both ends."""
    scale = 10.0 ** draw(st.floats(-6, 6))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    ps = rng.uniform(-1, 1, 2) * scale
    chord = rng.normal(size=2)
    chord *= scale / np.linalg.norm(chord)
    c = np.arctan2(chord[1], chord[0])
    a, b = rng.uniform(-np.pi, np.pi, 2)
    ks, ke = rng.uniform(-kmax, kmax, 2)
    special = draw(st.sampled_from(["random", "collinear", "opposite", "symmetric", "mirrored", "s-curve",
                                    "nearly-reversed", "zero-start", "zero-both"]))
    if special == "collinear":
        a = b = c
    elif special == "opposite":
        b = a + np.pi
    elif special == "symmetric":
        b, ke = 2 * c - a, -ks
    elif special == "mirrored":
        b, ke = 2 * c - a, ks
    elif special == "s-curve":
        b = a
    elif special == "nearly-reversed":
        a, b = c + 0.5 * np.pi - 1e-3, c - 0.5 * np.pi + 1e-3
    elif special == "zero-start":
        ks = 0.0
    elif special == "zero-both":
        ks = ke = 0.0
    return ps, direction(a), ks / scale, ps + chord, direction(b), ke / scale


def check_g2(blend, ps, ts, ks, pe, te, ke):
    """Assert the contract: exact end points, tangents, end curvatures, G2 joints, the
    extremum count (sampled, against the proved one); return the sampled curvature."""
    chord = np.linalg.norm(pe - ps)
    first, last = blend.segments[0], blend.segments[-1]
    assert np.array_equal(first.poles[0], ps) and np.array_equal(last.poles[-1], pe)
    assert angle_between(first.poles[1] - first.poles[0], ts) <= MAX_TANGENT_ERROR
    assert angle_between(last.poles[-1] - last.poles[-2], te) <= MAX_TANGENT_ERROR
    k0 = first.curvature([first.domain[0]])[0]
    k1 = last.curvature([last.domain[1]])[0]
    assert abs(k0 - ks) <= CURVATURE_TOLERANCE * (abs(ks) + 1 / chord), (k0, ks)
    assert abs(k1 - ke) <= CURVATURE_TOLERANCE * (abs(ke) + 1 / chord), (k1, ke)
    for a, b in zip(blend.segments[:-1], blend.segments[1:]):
        assert np.array_equal(a.poles[-1], b.poles[0])
        assert angle_between(a.poles[-1] - a.poles[-2], b.poles[1] - b.poles[0]) <= 1e-12
        ka, kb = a.curvature([a.domain[1]])[0], b.curvature([b.domain[0]])[0]
        assert abs(ka - kb) <= 1e-9 * (abs(ka) + 1 / chord)
    kappa = np.concatenate([s.curvature(s.parameters(SAMPLES)) for s in blend.segments])
    assert np.isfinite(kappa).all()
    assert blend.extrema <= MAX_EXTREMA
    signed = np.diff(kappa)
    noise = 1e-9 * np.abs(kappa).max()
    steps = np.sign(signed[np.abs(signed) > noise])
    assert np.count_nonzero(steps[1:] != steps[:-1]) <= blend.extrema
    return kappa


def solve(data, method):
    try:
        return hermite_g2(*data, method=method)
    except EulerFilletError as exc:
        assert "G2" in str(exc)
        return None


@SETTINGS
@given(g2_data(), st.sampled_from(METHODS))
def test_every_returned_g2_blend_meets_the_contract(data, method):
    blend = solve(data, method)
    if blend is not None:
        check_g2(blend, *data)


#: Lists of drawn data per example: every one must be solved (the bar: 100 %).
DRAWN = 4


@pytest.mark.parametrize("method", METHODS)
def test_share_solved_over_random_and_degenerate_data(method):
    """Random and degenerate data (g2_data: collinear, opposite, symmetric, mirrored,
    s-curve, nearly reversed, k = 0 at one or both ends, chords 1e-6 ... 1e6, |k| chord <= 20):
    every one is solved and meets the contract; the solved count is asserted."""
    counts = []

    @settings(max_examples=4, deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(st.lists(g2_data(), min_size=DRAWN, max_size=DRAWN))
    def run(drawn):
        solved = 0
        for data in drawn:
            blend = solve(data, method)
            if blend is not None:
                check_g2(blend, *data)
                solved += 1
        counts.append(solved)

    run()
    assert len(counts) >= 4
    assert sum(counts) == DRAWN * len(counts), counts


def seeded_data(count, kmax, seed):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        a, b = rng.uniform(-np.pi, np.pi, 2)
        ks, ke = rng.uniform(-kmax, kmax, 2)
        yield np.zeros(2), direction(a), ks, np.array([1.0, 0.0]), direction(b), ke


@pytest.mark.parametrize("method,kmax", [(m, k) for m in METHODS for k in (2.0, 20.0)])
def test_every_seeded_datum_is_solved(method, kmax):
    """Seeded random data (tangents uniform on the circle, |k| chord <= kmax): all solved,
    each blend meeting the contract."""
    data = list(seeded_data(8, kmax, 7)) + list(seeded_data(4, kmax, 11))
    solved = [(blend, d) for blend, d in ((solve(d, method), d) for d in data) if blend is not None]
    for blend, d in solved:
        check_g2(blend, *d)
    assert len(solved) == len(data)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("turn,off", [(20, -0.3), (80, 0.05), (160, -0.05), (240, 0.3), (240, -0.05)])
def test_arc_like_symmetric_data_are_solved(method, turn, off):
    """Data symmetric about the chord's bisector, turning `turn` degrees, both end curvatures
    the circle's times 1 + off: equal outer runs give a middle run of equal turning angles
    whose curve ripples, runs of unequal sizes solve it within the contract."""
    half = np.radians(turn) / 2
    k = 2 * np.sin(half) * (1 + off)
    data = (np.zeros(2), direction(-half), k, np.array([1.0, 0.0]), direction(half), k)
    blend = hermite_g2(*data, method=method)
    check_g2(blend, *data)
    # the principal turning, or beyond 180 deg the other winding where it is the fairer one
    assert blend.turning == pytest.approx(2 * half) or (turn > 180 and blend.turning == pytest.approx(2 * half - 2 * np.pi))


@pytest.mark.xfail(strict=True, raises=EulerFilletError,
                   reason="not reached: data on one circle; the blend would have to be the arc itself, and "
                          "the Euler runs' curvature ripples about the circle's (an extremum per piece or span)")
@pytest.mark.parametrize("method", METHODS)
def test_a_circle_arc_is_met_with_its_own_curvature(method):
    """Data on one circle (k_S = k_E = 1/R, symmetric tangents): the blend keeps its
    curvature near 1/R, ends exact."""
    r = 2.0
    a = np.radians(40)
    ps, pe = r * np.array([np.cos(-a), np.sin(-a)]), r * np.array([np.cos(a), np.sin(a)])
    ts, te = direction(-a + np.pi / 2), direction(a + np.pi / 2)
    blend = hermite_g2(ps, ts, 1 / r, pe, te, 1 / r, method=method)
    kappa = check_g2(blend, ps, ts, 1 / r, pe, te, 1 / r)
    assert np.abs(kappa * r - 1).max() < 0.05


@pytest.mark.parametrize("bad,reason", [
    (dict(pe=(0.0, 0.0)), "coincide"),
    (dict(ks=float("nan")), "k_S"),
    (dict(ke=float("inf")), "k_E"),
    (dict(ts=(0.0, 0.0)), "T_S"),
    (dict(te=(float("nan"), 1.0)), "T_E"),
    (dict(method="spline"), "method"),
    (dict(max_polygon_size=2), "max_polygon_size"),
])
def test_invalid_data_raise_with_the_reason(bad, reason):
    args = dict(ps=(0.0, 0.0), ts=(1.0, 0.0), ks=0.5, pe=(1.0, 0.0), te=(1.0, 0.0), ke=-0.5)
    args.update(bad)
    options = {k: args.pop(k) for k in ("method", "max_polygon_size") if k in args}
    with pytest.raises(EulerFilletError, match=reason):
        hermite_g2(args["ps"], args["ts"], args["ks"], args["pe"], args["te"], args["ke"], **options)


def test_monotone_data_give_a_monotone_blend():
    """Data a single clothoid meets (curvature 0 -> 2 along a spiral) are met monotonically."""
    s = np.linspace(0.0, 1.0, 20001)
    k = 2.0 * s
    psi = s * s
    z = np.concatenate([[0.0], np.cumsum(np.exp(1j * 0.5 * (psi[1:] + psi[:-1])) * np.diff(s))])
    ps, pe = np.zeros(2), np.array([z[-1].real, z[-1].imag])
    blend = hermite_g2(ps, (1.0, 0.0), 0.0, pe, direction(1.0), 2.0, method="bspline")
    kappa = check_g2(blend, ps, (1.0, 0.0), 0.0, pe, direction(1.0), 2.0)
    assert blend.extrema == 0 and is_monotone(kappa) and extremum_count(kappa) == 0


def test_chained_runs_continue_one_turning_sequence():
    """g2_map with runs of several pieces: each run's angles are the chain's of
    euler_chain (theta_1 + c dtheta, the end angles repeated at the pieces' joints), a joint
    inside a run turns by -2 sigma theta there, a joint between runs by -sigma (theta_- + theta_+)."""
    sizes, pieces, sigma = (4, 5, 3), (2, 3, 1), 0.5
    g = np.array([0.1, 0.4, -0.2, 0.3, 0.25, -0.05])
    tau = g2_map(sizes, False, sigma, pieces) @ g
    assert len(tau) == sum(n * m for n, m in zip(sizes, pieces)) - 1
    start = 0
    for j, (n, m) in enumerate(zip(sizes, pieces)):
        theta = g[2 * j] + angle_coefficients(n, m, 1.0) * (g[2 * j + 1] - g[2 * j]) / (m * (n - 2))
        for k in range(m):
            assert np.allclose(tau[start:start + n - 1], theta[k], atol=1e-15)
            start += n
            if k + 1 < m:
                assert tau[start - 1] == pytest.approx(-2 * sigma * theta[k, -1])
            elif j < 2:
                assert tau[start - 1] == pytest.approx(-sigma * (g[2 * j + 1] + g[2 * j + 2]))
    assert start == len(tau) + 1


def seeded_case(seed, index):
    """Case `index` of seeded_data(..., 20, seed)."""
    return list(seeded_data(index + 1, 20.0, seed))[index]


@pytest.mark.parametrize("method", METHODS)
def test_curvatures_against_the_turning_take_the_other_winding(method):
    """T_S, T_E 220 deg apart (principal angles) with both end curvatures turning the other
    way (k chord -12.3 and -16.7): no blend of the principal turning passes; the blend turns
    -140 deg, the way of its end curvatures, and meets the contract."""
    data = seeded_case(1, 13)
    ps, ts, ks, pe, te, ke = data
    principal = np.arctan2(te[1], te[0]) - np.arctan2(ts[1], ts[0])
    assert np.degrees(principal) == pytest.approx(219.9, abs=0.1) and ks < 0 and ke < 0
    blend = hermite_g2(*data, method=method)
    check_g2(blend, *data)
    assert blend.turning == pytest.approx(principal - 2 * np.pi)


def test_a_run_of_chained_pieces_solves_where_single_pieces_ripple():
    """A datum where every single-piece Euler B-spline blend has more than two curvature
    extrema: runs chained from several polygons of at most max_polygon_size edges solve it,
    each polygon at most 20 edges, G2 at every joint (check_g2)."""
    data = seeded_case(1, 55)
    blend = hermite_g2(*data, method="bspline")
    check_g2(blend, *data)
    assert max(blend.pieces) > 1 and blend.polygon_size <= 20
    assert len(blend.segments) == sum(blend.pieces)


def test_a_refusal_near_one_circle_names_the_circle():
    """Data on one circle (the limit the README states): the refusal says so, with its radius."""
    r, a = 2.0, np.radians(40)
    ps, pe = r * np.array([np.cos(-a), np.sin(-a)]), r * np.array([np.cos(a), np.sin(a)])
    with pytest.raises(EulerFilletError, match=r"of one circle \(radius 2\)"):
        hermite_g2(ps, direction(-a + np.pi / 2), 1 / r, pe, direction(a + np.pi / 2), 1 / r)


@pytest.mark.parametrize("method", METHODS)
def test_the_g2_blend_is_the_fairest_valid_configuration(method):
    """The returned blend is the fairness order's first among the valid configurations of
    its stage: fewest extrema, then the least integral kappa^2 ds times the length to 0.1 %,
    then the plan's position."""
    for data in list(seeded_data(3, 4.0, 3)):
        blend = hermite_g2(*data, method=method)
        stage = [a for a in blend.attempts if a.stage == blend.attempts[-1].stage]
        solved = [a for a in stage if a.outcome is Outcome.SOLVED]
        best = blend.attempts[fairest(list(blend.attempts))]
        assert best.energy == blend.energy and best.extrema == blend.extrema
        assert solved and all(a.extrema >= blend.extrema for a in solved)
        assert all(a.energy * a.length >= best.energy * best.length / (1 + 1e-3) for a in solved
                   if a.extrema == blend.extrema)
        check_g2(blend, *data)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(ANGLES, ANGLES, reals(-4.0, 4.0), reals(-4.0, 4.0), st.sampled_from(METHODS), ANGLES, reals(-4, 4),
       vectors(2), noise((6, 2)))
def test_the_same_g2_shape_moved_rotated_scaled_or_rounded_gives_the_same_blend(a, b, ks, ke, method, turn, exponent,
                                                                               offset, wiggle):
    data = (np.zeros(2), direction(a), ks, np.array([1.0, 0.0]), direction(b), ke)
    reference = hermite_g2(*data, method=method)
    ps, ts, ks, pe, te, ke = data
    scale = 10.0 ** exponent
    rotation = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
    offset = offset * scale
    moved = (offset, rotation @ ts, ks / scale, offset + scale * (rotation @ pe), rotation @ te, ke / scale)
    noisy = tuple(np.asarray(v) * (1.0 + 1e-13 * (w if np.ndim(v) else w[0])) for v, w in zip(data, wiggle))
    for other in (moved, noisy):
        blend = hermite_g2(*other, method=method)
        assert (blend.sizes, blend.pieces, blend.ratio, blend.joined, blend.extrema) == (
            reference.sizes, reference.pieces, reference.ratio, reference.joined, reference.extrema)
        assert blend.energy == pytest.approx(reference.energy, rel=1e-8, abs=1e-18)


@pytest.mark.parametrize("method", METHODS)
def test_tangents_along_the_chord_are_not_joined_by_a_loop(method):
    """Tangents along the chord, one end curvature -1: a turning of -2.8e-17 rad (rounding) has
    no other winding, so the blend is the one of the same data rotated (turning 0), never a
    360 deg loop."""
    rotation = np.array([[np.cos(1.0), -np.sin(1.0)], [np.sin(1.0), np.cos(1.0)]])
    here = hermite_g2((0, 0), direction(-2.7755575615628914e-17), 0.0, (1, 0), (1, 0), -1.0, method=method)
    moved = hermite_g2((1, 0), rotation @ [1, 0], 0.0, np.array([1, 0]) + rotation @ [1, 0], rotation @ [1, 0], -1.0,
                       method=method)
    assert (here.sizes, here.ratio, here.pieces, here.extrema) == (moved.sizes, moved.ratio, moved.pieces, moved.extrema)
    assert abs(here.turning) < 1e-6


@pytest.mark.parametrize("method", METHODS)
def test_straight_g2_data_give_one_blend_however_placed(method):
    """A straight datum (tangents along the chord, no curvature): every candidate's energy is
    rounding, they tie (fairness.order.ENERGY_FLOOR) and the plan's first is the blend, moved
    and rotated too (it was (3, 4, 3) here and (3, 6, 3) rotated)."""
    rotation = np.array([[np.cos(1.0), -np.sin(1.0)], [np.sin(1.0), np.cos(1.0)]])
    here = hermite_g2((0, 0), (1, 0), 0.0, (1, 0), (1, 0), 0.0, method=method)
    moved = hermite_g2((1, 0), rotation @ [1, 0], 0.0, np.array([1, 0]) + rotation @ [1, 0], rotation @ [1, 0], 0.0,
                       method=method)
    assert (here.sizes, here.ratio, here.pieces) == (moved.sizes, moved.ratio, moved.pieces)


def test_an_end_curvature_beyond_reach_is_refused_without_a_warning():
    """|k| chord = 1e300: refused (NoSolutionError, saying why) before anything overflows."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(NoSolutionError, match="beyond"):
            hermite_g2([0, 0], [np.cos(.5), np.sin(.5)], 0.3, [1, 0], [np.cos(.4), -np.sin(.4)], -1e300,
                       method="bspline")
        with pytest.raises(NoSolutionError) as info:
            G2Hermite("bezier").solve([0, 0], [1, 0], 1.0, [1, 0.0], [-1, 0.0], 1.0, polygon_size=3)
    assert info.value.attempts


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("scale", [1e-300, 1e100])
def test_any_chord_gives_the_same_g2_blend_without_a_warning(method, scale):
    """Chords of 1e-300 and 1e100 (the curvatures scaled alike): the same configuration and
    energy, end curvatures checked in the frame of the unit chord, no warning."""
    data = ([0, 0], [1, 0.3], 0.5, [1, 0.2], [0.2, 1], 1.0)
    reference = hermite_g2(*data, method=method)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        blend = hermite_g2([0, 0], [1, 0.3], 0.5 / scale, [scale, 0.2 * scale], [0.2, 1], 1.0 / scale, method=method)
    assert (blend.sizes, blend.pieces, blend.ratio) == (reference.sizes, reference.pieces, reference.ratio)
    assert blend.energy == pytest.approx(reference.energy, rel=1e-9)
    assert np.allclose(blend.polygon / scale, reference.polygon, rtol=0.0, atol=1e-12)
