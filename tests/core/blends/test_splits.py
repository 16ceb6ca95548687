"""G1 blends of one Euler curve or two Euler pieces joined G2 (core/blends/splits.py): the
contract of every accepted blend, and how many of the valid data are solved."""
import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from freecad_euler.core import EulerFilletError, blend_3d, hermite_2d
from freecad_euler.core.blends.records import Kind, joint_errors
from freecad_euler.core.blends.splits import corner_splits, half_ends, joint_splits
from freecad_euler.core.methods import METHODS, method_of
from blend_checks import check_blend, euler_polygon_errors
from drawn import points, reals, unit_vectors, vectors

pytestmark = pytest.mark.filterwarnings("error")

SETTINGS = settings(max_examples=60, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
NAMES = [m.name for m in METHODS]
KINDS = ["random", "collinear", "opposite", "s-curve", "mirrored", "nearly reversed", "convex", "backwards",
         "reversed on the chord"]


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


@st.composite
def g1_data(draw, dim, kind, scale):
    """G1 data of a kind (KINDS), chord of length ~scale anywhere, tangents uniform on the
    circle / sphere before the kind shapes them."""
    ps = draw(points(dim)) * scale
    chord = draw(vectors(dim)) * scale
    c = unit(chord)
    ts, te = draw(unit_vectors(dim)), draw(unit_vectors(dim))
    if kind == "collinear":
        ts = te = c
    elif kind == "opposite":  # T_S = -T_E across the chord: a U-turn
        assume(np.linalg.norm(ts - (ts @ c) * c) > 1e-6)  # a side of the chord
        side = unit(ts - (ts @ c) * c)
        ts = unit(c + 2.0 * side)
        te = -ts
    elif kind == "s-curve":  # point-symmetric about the chord's midpoint
        te = ts
    elif kind == "mirrored":  # mirror images in the chord: arc-like, symmetric about its bisector
        te = 2.0 * (ts @ c) * c - ts
    elif kind == "nearly reversed":
        te = unit(-ts + 1e-3 * draw(vectors(dim)))
    elif kind == "convex":  # the tangent lines meet ahead of P_S and behind P_E
        if dim == 3:
            w = draw(unit_vectors(3))
            assume(np.linalg.norm(w - (w @ c) * c) > 1e-6)
            side = unit(w - (w @ c) * c)
        else:
            side = np.array([-c[1], c[0]])
        a, b = draw(reals(0.05, 1.5)), draw(reals(0.05, 1.5))
        ts, te = np.cos(a) * c + np.sin(a) * side, np.cos(b) * c - np.sin(b) * side
    elif kind == "backwards":  # both tangents against the chord
        ts, te = unit(ts - 2.0 * max(ts @ c, 0.0) * c), unit(te - 2.0 * max(te @ c, 0.0) * c)
        ts, te = unit(ts - 0.5 * c), unit(te - 0.5 * c)
    elif kind == "reversed on the chord":  # the invalid datum: T_S = -T_E along the chord
        ts, te = (c, -c) if draw(st.booleans()) else (-c, c)
    return ps, ts, ps + chord, te


def is_valid(data):
    """Valid G1 data: finite, a non-zero chord, and not T_S = -T_E along the chord (the one
    datum with no blend: left and right turns are mirror images)."""
    ps, ts, pe, te = data
    chord = pe - ps
    if not (np.isfinite(np.concatenate(data)).all() and np.linalg.norm(chord) > 0.0):
        return False
    c = unit(chord)
    return not (np.allclose(ts, -te, rtol=0, atol=1e-12) and abs(abs(ts @ c) - 1.0) <= 1e-12)


def check_pieces(blend, data):
    """The contract of an accepted blend (check_blend: exact ends, tangents, G2 joints, one
    extremum of |kappa|), the pieces' polygons Euler polygons, the joints G2 by the core's
    own measure too, and in the plane at most one extremum of the signed curvature."""
    figures = check_blend(blend, *data)
    assert blend.kind in tuple(Kind)
    assert (len(blend.pieces) == 1) == (blend.kind == Kind.SINGLE)
    assert blend.polygon_size == max(piece.polygon_size for piece in blend.pieces)
    for piece in blend.pieces:
        if len(data[0]) == 2:
            spread, second = euler_polygon_errors(piece.polygon)
            assert spread <= 1e-10 and second <= 1e-10
    chord = np.linalg.norm(data[2] - data[0])
    gap, angle, jump = joint_errors(blend.segments)
    assert gap == 0.0 and angle <= 1e-9 and jump * chord <= 1e-7
    if len(data[0]) == 2:
        assert figures["signed_extrema"] <= 1
    return figures


@SETTINGS
@given(st.sampled_from(KINDS), st.sampled_from([-6.0, 0.0, 6.0]), st.sampled_from(NAMES), st.sampled_from([2, 3]),
       st.data())
def test_blends_meet_the_contract(kind, exponent, method, dim, drawn):
    """Planar (hermite_2d) and space (blend_3d) data of every kind, chords 1e-6 ... 1e6:
    every valid datum is solved and the blend meets the contract; the invalid ones
    (T_S = -T_E along the chord) are refused with the reason."""
    data = drawn.draw(g1_data(dim, kind, 10.0**exponent))
    solver = hermite_2d if dim == 2 else blend_3d
    if not is_valid(data):
        with pytest.raises(EulerFilletError, match="T_S = -T_E along the chord"):
            solver(*data, method=method)
        return
    check_pieces(solver(*data, method=method), data)


#: Random data (tangents uniform on the circle / sphere) per dimension and method.
SHARE_CASES = 16


@pytest.mark.parametrize("method", NAMES)
@pytest.mark.parametrize("dim", [2, 3])
def test_share_of_random_data_solved(dim, method):
    """Every valid random datum is solved (the bar of issue 11: all of them)."""
    solver = hermite_2d if dim == 2 else blend_3d

    @settings(max_examples=SHARE_CASES, deadline=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(g1_data(dim, "random", 1.0))
    def run(data):
        assume(is_valid(data))  # T_S = -T_E along the chord has no blend by definition
        check_pieces(solver(*data, method=method), data)

    run()


@pytest.mark.parametrize("method", NAMES)
@pytest.mark.parametrize("kind", ["collinear", "convex", "mirrored", "opposite", "backwards"])
def test_every_planar_case_of_each_kind_is_solved(kind, method):
    """Straight, convex (the corner split), arc-like, U-turn and backwards data: every one
    drawn is valid and solved."""

    @settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(g1_data(2, kind, 1.0))
    def run(data):
        assert is_valid(data)
        check_pieces(hermite_2d(*data, method=method), data)

    run()


@pytest.mark.parametrize("method", NAMES)
def test_arc_data_give_the_corner_fillet_of_the_virtual_corner(method):
    """Symmetric data: two halves of equal size meeting at the curvature maximum on the
    chord's bisector, as the corner fillet at the tangents' intersection."""
    ps, pe = np.array([0.0, 0.0]), np.array([2.0, 0.0])
    ts, te = unit([1, 1]), unit([1, -1])
    blend = hermite_2d(ps, ts, pe, te, method=method)
    assert blend.kind == Kind.CORNER and len(blend.segments) == 2
    joint = blend.segments[0].end
    assert abs(joint[0] - 1.0) <= 1e-12
    assert np.isclose(blend.pieces[0].edge, blend.pieces[1].edge, rtol=1e-9)
    kappa = check_pieces(blend, (ps, ts, pe, te))["kappa"]
    assert np.argmax(np.abs(kappa)) in (len(kappa) // 2 - 1, len(kappa) // 2)


@pytest.mark.parametrize("method", METHODS)
def test_corner_split_matches_curvature_at_the_joint(method):
    """f(beta_1) = kappa_u(beta_1)/l_1 - kappa_u(beta_2)/l_2 = 0 at the split found, and
    both halves reach J (the two linear equations)."""
    a_s, a_e = 0.7, -0.8
    (split,) = corner_splits(a_s, a_e, a_e - a_s, [8], method)
    (b1, b2), (l1, l2) = split.beta, split.edge
    h1, k1 = half_ends(np.array([b1]), 8, method)
    h2, k2 = half_ends(np.array([-b2]), 8, method)
    assert abs(k1[0] / l1 - k2[0] / l2) <= 1e-9 * k1[0] / l1
    assert abs(l1 * np.exp(1j * a_s) * h1[0] - split.joint) <= 1e-14
    assert abs(1.0 - l2 * np.exp(1j * a_e) * h2[0] - split.joint) <= 1e-12
    assert b1 + b2 == pytest.approx(a_e - a_s, abs=1e-15)


@pytest.mark.parametrize("method", METHODS)
def test_joint_split_is_an_inflection_for_s_data(method):
    """S data (both tangents on one side of the chord): the halves meet at J with curvature
    0 and turn opposite ways, so the signed curvature is monotone."""
    (split,) = joint_splits(0.5, 0.5, [8], method)
    assert split.beta[0] * split.beta[1] < 0.0
    assert split.edge[0] == pytest.approx(split.edge[1], rel=1e-9)
    data = (np.zeros(2), unit([np.cos(0.5), np.sin(0.5)]), np.array([1.0, 0.0]), unit([np.cos(0.5), np.sin(0.5)]))
    blend = hermite_2d(*data, method=method)
    check_pieces(blend, data)


@pytest.mark.parametrize("dim", [2, 3])
def test_reversal_on_the_chord_is_refused_with_the_reason(dim):
    c = np.eye(dim)[0]
    solver = hermite_2d if dim == 2 else blend_3d
    for ts, te in ((c, -c), (-c, c)):
        with pytest.raises(EulerFilletError, match="T_S = -T_E along the chord"):
            solver(np.zeros(dim), ts, c, te)


def test_methods_are_objects_or_names():
    data = (np.zeros(2), unit([np.cos(0.6), np.sin(0.6)]), np.array([1.0, 0.0]), unit([np.cos(0.9), -np.sin(0.9)]))
    assert hermite_2d(*data, method="BSpline").method is method_of("bspline")
