"""Space blends through the middle plane: exact ends and tangents, the lift, one extremum of
|kappa|, the projected Euler polygon, degenerate data."""
import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from freecad_euler.core import EulerFilletError, blend_3d, hermite_2d, middle_plane
from freecad_euler.core.blends.space import single_extremum
from freecad_euler.core.curves.bspline import uniform_bezier_spans
from blend_checks import check_blend, euler_polygon_errors
from fillet_checks import unit
from drawn import assume_one_answer, assume_no_reversal, points, reals, unit_vectors, vectors

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

SETTINGS = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
METHODS = ["bezier", "bspline"]


KINDS = ["sphere", "forward", "coplanar", "opposite", "mirrored", "near-coplanar", "along"]


@st.composite
def space_data(draw):
    """G1 data in space, chord 1e-6 ... 1e6, never T_S = -T_E along the chord.  Tangents: uniform on the sphere,
    within ~60 deg of the chord (the useful range), or degenerate: coplanar with the chord,
    T_S = -T_E, T_S + T_E along the chord, 1e-13 off coplanar, T_S along the chord."""
    scale = 10.0 ** draw(reals(-6, 6))
    kind = draw(st.sampled_from(KINDS))
    ps = draw(points(3)) * scale
    chord = draw(vectors(3)) * scale
    c = unit(chord)
    ts, te = draw(unit_vectors(3)), draw(unit_vectors(3))
    if kind == "forward":
        ts, te = unit(c + 0.6 * ts), unit(c + 0.6 * te)
    elif kind in ("coplanar", "near-coplanar"):
        assume(np.linalg.norm(np.cross(c, ts)) > 1e-6)  # the plane of T_S and the chord is defined
        normal = unit(np.cross(c, ts))
        te = unit(te - (te @ normal) * normal + (1e-13 if kind == "near-coplanar" else 0.0) * normal)
    elif kind == "opposite":
        te = -ts
    elif kind == "mirrored":
        te = 2.0 * (ts @ c) * c - ts
    elif kind == "along":
        ts = c
    assume_no_reversal(ts, te, chord)
    return ps, ts, ps + chord, te


def plane_coordinates(blend, ps, pe):
    """Poles in the middle plane's frame: (x, y) along the chord and across, z along n."""
    e1 = unit(pe - ps)
    e2 = np.cross(blend.normal, e1)
    local = (blend.polygon - ps) @ np.stack([e1, e2, blend.normal]).T
    return local[:, :2], local[:, 2]


@SETTINGS
@given(space_data(), st.sampled_from(METHODS))
def test_random_data_give_exact_blends(data, method):
    """Every datum is solved (none is T_S = -T_E along the chord) and meets the contract."""
    ps, ts, pe, te = data
    blend = blend_3d(*data, method=method)
    check_blend(blend, ps, ts, pe, te)
    if blend.kind == "single":
        xy, _ = plane_coordinates(blend, ps, pe)
        spread, second = euler_polygon_errors(xy)
        assert spread <= 1e-12 and second <= 1e-12
        return
    for piece in blend.pieces:  # several pieces: each a planar Euler polygon in its own plane
        local = piece.polygon - piece.polygon.mean(axis=0)
        _, sigma, axes = np.linalg.svd(local)
        assert sigma[2] <= 1e-12 * max(sigma[0], np.linalg.norm(pe - ps))  # rounding at the chord's scale
        spread, second = euler_polygon_errors(local @ axes[:2].T)
        assert spread <= 1e-10 and second <= 1e-10


def test_middle_plane_makes_equal_angles():
    rng = np.random.default_rng(5)
    for _ in range(20):
        ts, te, chord = unit(rng.normal(size=3)), unit(rng.normal(size=3)), rng.normal(size=3)
        normal, gamma = middle_plane(ts, te, chord)
        assert abs(normal @ chord) <= 1e-14 * np.linalg.norm(chord)
        assert normal @ ts == pytest.approx(-(normal @ te), abs=1e-15)
        assert np.sin(gamma) == pytest.approx(normal @ ts, abs=1e-15)


def test_bezier_lift_is_the_parabola():
    ps, pe = np.zeros(3), np.array([10.0, 0, 0])
    ts, te = unit([1, 0.3, 0.4]), unit([1, 0.2, -0.4])
    blend = blend_3d(ps, ts, pe, te)
    _, z = plane_coordinates(blend, ps, pe)
    n = blend.polygon_size
    i = np.arange(n + 1)
    expected = blend.edge * np.tan(blend.elevation) * i * (n - i) / (n - 1)
    assert np.allclose(z, expected, rtol=0, atol=1e-12 * 10)
    assert blend.elevation > 0


def test_bspline_lift_keeps_the_ends_in_the_plane():
    ps, pe = np.array([1.0, 2, 3]), np.array([4.0, -2, 5])
    ts, te = unit([1, -1, 0.7]), unit([0.8, -1.2, 0.1])
    blend = blend_3d(ps, ts, pe, te, method="bspline")
    _, z = plane_coordinates(blend, ps, pe)
    assert abs(z[:3] @ [1, 4, 1]) <= 1e-12 * 6 and abs(z[-3:] @ [1, 4, 1]) <= 1e-12 * 6
    assert np.abs(np.diff(z, 4)).max() <= 1e-12   # a cubic sequence
    check_blend(blend, ps, ts, pe, te)


@pytest.mark.parametrize("method", METHODS)
def test_coplanar_data_give_the_planar_blend_in_their_plane(method):
    ps, pe = np.array([0.0, 0, 2]), np.array([3.0, 4, 2])
    ts, te = np.array([1.0, 0, 0]), unit([0.2, 1, 0])
    blend = blend_3d(ps, ts, pe, te, method=method)
    assert blend.elevation == 0.0
    assert np.abs(blend.polygon[:, 2] - 2).max() <= 1e-15 * 5
    check_blend(blend, ps, ts, pe, te)
    flat = hermite_2d(ps[:2], ts[:2], pe[:2], te[:2], method=method)
    if flat.polygon_size == blend.polygon_size:
        assert np.allclose(flat.polygon, blend.polygon[:, :2], atol=1e-12)


def test_symmetric_arc_is_accepted_in_space_with_one_extremum():
    """Arc-like data: no planar spiral (curvature bump); in the plane two halves meeting at
    the one maximum (the corner fillet at the tangents' intersection), in space one curve
    whose |kappa| has one maximum."""
    ps, pe = np.zeros(3), np.array([2.0, 0, 0])
    ts, te = unit([1, 1, 0]), unit([1, -1, 0])
    flat = hermite_2d(ps[:2], ts[:2], pe[:2], te[:2])
    assert flat.kind == "corner" and len(flat.segments) == 2
    assert check_blend(flat, ps[:2], ts[:2], pe[:2], te[:2])["extrema"] == 1
    blend = blend_3d(ps, ts, pe, te)
    assert check_blend(blend, ps, ts, pe, te)["extrema"] == 1


def test_tangents_opposite_across_the_chord_give_a_u_turn():
    ps, pe = np.zeros(3), np.array([0.0, 0, 1])
    ts, te = np.array([1.0, 0, 0]), np.array([-1.0, 0, 0])
    blend = blend_3d(ps, ts, pe, te)
    assert blend.elevation == 0.0
    assert np.abs(blend.polygon[:, 1]).max() == 0.0  # in the plane of the chord and T_S
    check_blend(blend, ps, ts, pe, te)


def test_sum_of_tangents_along_the_chord_is_coplanar():
    ps, pe = np.zeros(3), np.array([4.0, 0, 0])
    ts, te = unit([1, 0.3, 0.3]), unit([1, -0.3, -0.3])
    normal, gamma = middle_plane(ts, te, pe - ps)
    assert gamma == 0.0 and abs(normal @ ts) <= 1e-15
    blend = blend_3d(ps, ts, pe, te)
    check_blend(blend, ps, ts, pe, te)


def test_straight_data_give_a_straight_blend():
    blend = blend_3d([0, 0, 0], [1, 1, 1], [2, 2, 2], [1, 1, 1], method="bspline")
    segment = blend.segments[0]
    assert np.abs(segment.curvature(segment.parameters(11))).max() <= 1e-12


@pytest.mark.parametrize(
    "args, message",
    [
        (([0, 0, 0], [1, 0, 0], [0, 0, 0], [0, 1, 0]), "coincide"),
        (([0, 0, 0], [1, 0, 0], [1, 0, 0], [-1, 0, 0]), "reverse on its own chord"),
        (([0, 0, 0], [0, 0, 0], [1, 0, 0], [1, 0, 0]), "non-zero"),
        (([0, 0], [1, 0, 0], [1, 0, 0], [1, 0, 0]), "3 coordinates"),
        (([0, 0, 0], [1, 0, np.inf], [1, 0, 0], [1, 0, 0]), "not finite"),
    ],
)
def test_degenerate_data_raise_eulerfillet_error(args, message):
    with pytest.raises(EulerFilletError, match=message):
        blend_3d(*args)


def test_both_tangents_backwards_need_a_chain_and_a_fixed_small_size_is_refused():
    """Both tangents against the chord: no curve of polygon size 4 passes (refused with the
    reason); the default search solves it with a chain of Euler pieces joined G2."""
    args = ([0, 0, 0], [-1, 0, 0], [1, 0, 0], [-1, 0.01, 0])
    with pytest.raises(EulerFilletError, match="with n = 4"):
        blend_3d(*args, polygon_size=4)
    blend = blend_3d(*args)
    assert len(blend.pieces) >= 3
    check_blend(blend, *(np.asarray(v, dtype=float) for v in args))


@pytest.mark.parametrize("method", METHODS)
def test_any_magnitude_gives_the_same_shape(method):
    """Tangents of any length and chords from 1e-300 to 1e99: the blend only scales."""
    ts, te = np.array([1.0, 0.2, 0.3]), np.array([0.3, 1.0, -0.2])
    reference = blend_3d([0, 0, 0], ts, [1, 1, 0], te, method=method)
    for scale, size in ((1e-300, 1e-300), (1e99, 1e308), (1e-5, 1.0)):
        blend = blend_3d([0, 0, 0], ts * size, [scale, scale, 0], te * size, method=method)
        assert blend.polygon_size == reference.polygon_size
        assert np.allclose(blend.polygon / scale, reference.polygon, rtol=0, atol=1e-12)


def test_tangents_pointing_away_give_a_blend():
    for ts, te in (([-1, 0.2, 0.1], [-1, 0.1, -0.2]), ([-1, 0, 0.3], [1, 0, 0.3]), ([0, 1, 0], [0, 0, 1])):
        blend = blend_3d([0, 0, 0], unit(ts), [1, 0, 0], unit(te))
        check_blend(blend, [0, 0, 0], unit(ts), [1, 0, 0], unit(te))


def test_single_extremum_test_is_exact_on_known_curves():
    helix_like = np.array([[0, 0, 0], [1, 0, 0], [2, 0.2, 0.1], [3, 0.6, 0.3], [4, 1.2, 0.6]], dtype=float)
    assert single_extremum(helix_like[None])
    wiggle = np.array([[0, 0, 0], [1, 1, 0], [2, -1, 0], [3, 1, 0], [4, -1, 0], [5, 0, 0]], dtype=float)
    assert not single_extremum(wiggle[None])
    spans = uniform_bezier_spans(wiggle, 3)
    assert not single_extremum(spans)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("skew", [1e-3, 0.1])
def test_nearly_parallel_backwards_tangents_off_the_plane(method, skew):
    """T_S and T_E both nearly against the chord and slightly out of one plane: each half of
    the joint split turns more than pi (the long way round, chain halves)."""
    ts, te = unit([-1.0, skew, 0.0]), unit([-1.0, 0.0, skew])
    blend = blend_3d([0, 0, 0], ts, [1, 0, 0], te, method=method)
    assert blend.elevation > 0.0 and len(blend.pieces) >= 4
    check_blend(blend, [0, 0, 0], ts, [1, 0, 0], te)


def _rotation(axis_angle) -> np.ndarray:
    """The rotation by ``angle`` about the unit ``axis`` (Rodrigues)."""
    axis, angle = axis_angle
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(unit_vectors(3), unit_vectors(3), st.sampled_from(METHODS), reals(-3, 3), st.sampled_from([0.0, 1e3]),
       st.tuples(unit_vectors(3), reals(-np.pi, np.pi)).map(_rotation), vectors(3), st.tuples(*[reals(-3, 3)] * 12))
def test_the_same_space_data_moved_rotated_or_rounded_give_the_same_blend(ts, te, method, exponent, shift,
                                                                           rotation, offset, wiggle):
    """A space blend is a function of the data's shape: the data rotated, scaled, moved
    (1e3 chords away too) or perturbed by 1e-13 give the same configuration and energy
    (except where a tangent points back along the chord: two mirror-image blends, drawn.
    along_the_chord_backwards)."""
    data = (np.zeros(3), ts, np.array([1.0, 0.0, 0.0]), te)
    assume_no_reversal(ts, te, data[2])
    assume_one_answer(ts, te, data[2])
    reference = blend_3d(*data, method=method)
    scale = 10.0 ** exponent
    offset = offset * scale * (1.0 + shift)
    moved = (offset, rotation @ data[1], offset + scale * (rotation @ data[2]), rotation @ data[3])
    factors = np.reshape(np.array(wiggle), (4, 3))
    noisy = tuple(v * (1.0 + 1e-13 * w) for v, w in zip(data, factors))
    for other in (moved, noisy):
        blend = blend_3d(*other, method=method)
        assert (blend.kind, blend.polygon_size, len(blend.pieces), blend.extrema) == (
            reference.kind, reference.polygon_size, len(reference.pieces), reference.extrema)
        assert blend.energy == pytest.approx(reference.energy, rel=1e-9 if shift == 0.0 else 1e-6, abs=1e-18)


@pytest.mark.parametrize("method", METHODS)
def test_space_data_that_hardly_turn_give_one_blend_however_placed(method):
    """Tangents 8.5e-22 rad apart: their candidates tie (fairness.order.ENERGY_FLOOR), so the
    data rotated about the chord give the same blend."""
    c, s = np.cos(1.0), np.sin(1.0)
    rotation = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    end = np.array([1.0, 8.47e-22, 0.0])
    here = blend_3d((0, 0, 0), (1, 0, 0), (1, 0, 0), end, method=method)
    turned = blend_3d((0, 0, 0), rotation @ [1, 0, 0], rotation @ [1, 0, 0], rotation @ end, method=method)
    assert (here.kind, here.polygon_size, len(here.pieces)) == (turned.kind, turned.polygon_size, len(turned.pieces))
