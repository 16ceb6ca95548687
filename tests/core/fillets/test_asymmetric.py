"""Asymmetric line-line corners (method §2.5, eqs. 19-23): setback pairs (L_in, L_out).

Every solved corner is checked on the curve itself: ends at the asked distances along the
edges with the edges' tangents and zero curvature, G2 at every joint (the Bézier halves'
joint, the B-spline's triple knot), one curvature extremum, each half proved monotone by
the exact test on its Bézier pieces.
"""
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from freecad_euler.core import EulerFilletError, corner_fillet, fillet_polyline
from freecad_euler.core.errors import NoSolutionError
from freecad_euler.core.fairness.order import Outcome
from freecad_euler.core.fillets.asymmetric import (
    AsymmetricCorner,
    pair_order,
    pair_ranges,
    pair_ratio,
    reachable_range,
    split_interval,
)
from freecad_euler.core.curves.bspline import insert_knot
from freecad_euler.core.methods import METHODS, method_of
from freecad_euler.core.fairness.monotone import curvature_is_monotone
from fillet_checks import angle_between, corner_pieces, unit

pytestmark = pytest.mark.filterwarnings("error")

#: Share of the reachable range left out at each end in the random cases: where a limit is
#: a half shrinking to nothing, ratios closer to it need halves floating point cannot resolve.
MARGIN = 1e-3
#: Step of the one-sided extrapolation measuring the B-spline's joint from either side.
STEP = 1e-5


def corner_points(alpha, length=3.0, dim=2):
    b = np.zeros(dim)
    a = b.copy()
    a[0] = -length
    c = b.copy()
    c[0], c[1] = length * np.cos(alpha), length * np.sin(alpha)
    return a, b, c


def bezier_spans(segment):
    """The segment's polynomial pieces as Bézier control polygons (knot insertion)."""
    if segment.knots is None:
        return [segment.poles]
    poles, knots = segment.poles, np.asarray(segment.knots, dtype=float)
    p = segment.degree
    for u in np.unique(knots[p + 1: -p - 1]):
        while np.count_nonzero(knots == u) < p:
            poles, knots = insert_knot(poles, knots, p, u)
    return [poles[i: i + p + 1] for i in range(0, len(poles) - 1, p)]


def side_limit(segment, t, side):
    """Tangent direction and curvature at t seen from one side of a break (linear extrapolation)."""
    near, far = t + side * STEP, t + 2 * side * STEP
    _, d_near, _ = segment.derivatives([near], 2)
    _, d_far, _ = segment.derivatives([far], 2)
    k = 2.0 * segment.curvature([near])[0] - segment.curvature([far])[0]
    return unit(2.0 * unit(d_near[0]) - unit(d_far[0])), k


def check_asymmetric(pieces, a, b, c, setback_in, setback_out, n_a):
    """Assert the asymmetric fillet's properties; return the curvature jump at the joint per 1/size."""
    a, b, c = (np.asarray(x, dtype=float) for x in (a, b, c))
    t_in, t_out = unit(b - a), unit(c - b)
    size = max(setback_in, setback_out)
    tol = 1e-12 * size
    first, last = pieces[0], pieces[-1]
    assert np.linalg.norm(first.start - (b - setback_in * t_in)) <= tol
    assert np.linalg.norm(last.end - (b + setback_out * t_out)) <= tol
    _, d0 = first.derivatives([first.domain[0]], 1)
    _, d1 = last.derivatives([last.domain[1]], 1)
    assert angle_between(d0[0], t_in) <= 1e-10 and angle_between(d1[0], t_out) <= 1e-10
    # zero curvature at the line joints, to the rounding of poles over the end pole edge e:
    # a pole off by eps |B| bends the end by about eps |B| / e^2
    eps_abs = 4.0 * np.finfo(float).eps * max(np.abs(b).max(), size)
    for piece, t, end in ((first, first.domain[0], 0), (last, last.domain[1], -1)):
        edge = np.linalg.norm(piece.poles[end] - piece.poles[1 if end == 0 else -2])
        assert abs(piece.curvature([t])[0]) * size <= 1e-9 + 4.0 * eps_abs * size / edge**2

    if len(pieces) == 2:
        left, right = pieces
        assert np.array_equal(left.end, right.start)
        dl = left.derivatives([1.0], 1)[1][0]
        dr = right.derivatives([0.0], 1)[1][0]
        turn = angle_between(dl, dr)
        k_left, k_right = left.curvature([1.0])[0], right.curvature([0.0])[0]
        halves = [[left.poles], [right.poles[::-1]]]
    else:
        (segment,) = pieces
        t_joint = segment.breaks[n_a - 2]
        tl, k_left = side_limit(segment, t_joint, -1)
        tr, k_right = side_limit(segment, t_joint, +1)
        turn = angle_between(tl, tr)
        spans = bezier_spans(segment)
        halves = [spans[: n_a - 2], [s[::-1] for s in spans[n_a - 2:]]]
    kappa = max(abs(k_left), abs(k_right))
    assert turn <= 1e-7, f"tangent turns by {turn:.3g} rad at the joint"
    jump = abs(k_left - k_right) / kappa
    assert jump <= 1e-7, f"curvature jumps by {jump:.3g} (relative) at the joint"

    # each half's |curvature| rises monotonically to the joint: proved by the exact test on the
    # signed curvature, half b run backwards from its line (which reverses its sign)
    if len(b) == 2:
        clockwise = t_in[0] * t_out[1] - t_in[1] * t_out[0] < 0
        for half, mirrored in zip(halves, (clockwise, not clockwise)):
            flip = np.array([1.0, -1.0]) if mirrored else np.ones(2)
            assert curvature_is_monotone(np.array(half) * flip).all(), "a half fails the exact monotone test"

    # one extremum, at the joint
    k = np.concatenate([np.abs(p.curvature(p.parameters(801))) for p in pieces])
    top = int(np.argmax(k))
    assert np.diff(k[: top + 1]).min(initial=0.0) >= -1e-9 * k.max()
    assert np.diff(k[top:]).max(initial=0.0) <= 1e-9 * k.max()
    assert k.max() <= kappa * (1 + 1e-9)
    return jump


ANGLES = st.floats(np.radians(2.0), np.radians(178.0))


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(alpha=ANGLES, sign=st.sampled_from([-1.0, 1.0]), share=st.floats(MARGIN, 1.0 - MARGIN),
       method=st.sampled_from(["bezier", "bspline"]), scale=st.floats(-3, 3))
def test_random_ratios_inside_the_range_are_all_solved(alpha, sign, share, method, scale):
    """Every ratio inside the reachable range (less MARGIN at each end) is solved: 100 %."""
    low, high = reachable_range(np.array([alpha]), method_of(method), 20)
    ratio = low[0] + share * (high[0] - low[0])
    a, b, c = corner_points(sign * alpha)
    setback_in = 10.0 ** scale
    fillet = corner_fillet(a, b, c, setback=(setback_in, ratio * setback_in), method=method)
    check_asymmetric(fillet.segments, a, b, c, setback_in, ratio * setback_in, fillet.polygon_size)
    assert fillet.setback == setback_in and fillet.setback_out == ratio * setback_in


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_grid_of_ratios_share_solved(method):
    """A grid of turnings and ratios across each reachable range: all solved."""
    solved = total = 0
    for degrees in (10, 45, 90, 135, 170):
        alpha = np.radians(degrees)
        low, high = reachable_range(np.array([alpha]), method_of(method), 20)
        for share in np.linspace(MARGIN, 1 - MARGIN, 7):
            ratio = low[0] + share * (high[0] - low[0])
            a, b, c = corner_points(alpha)
            total += 1
            fillet = corner_fillet(a, b, c, setback=(1.0, ratio), method=method)
            check_asymmetric(fillet.segments, a, b, c, 1.0, ratio, fillet.polygon_size)
            solved += 1
    assert solved == total == 35


@pytest.mark.parametrize("method", ["bezier", "bspline"])
@pytest.mark.parametrize("degrees", [30, 90, 150, 170])
def test_ratios_beyond_the_range_are_refused(method, degrees):
    alpha = np.radians(degrees)
    low, high = reachable_range(np.array([alpha]), method_of(method), 20)
    a, b, c = corner_points(alpha)
    for ratio in (high[0] * 1.001, low[0] / 1.001):
        with pytest.raises(EulerFilletError, match=r"corner 1: setback ratio .* reachable: ") as info:
            corner_fillet(a, b, c, setback=(1.0, ratio), method=method)
        assert f"{low[0]:.4g} to {high[0]:.4g}" in str(info.value)
    with pytest.raises(EulerFilletError, match="corner 2: setback ratio"):
        fillet_polyline([[-3, -1], [-3, 0], [0, 0], [3 * np.cos(alpha), 3 * np.sin(alpha)]], closed=False, corners=[2],
                        setback=[[0.5, 0.5 * high[0] * 1.01]], method=method)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_ratio_is_monotone_on_every_pair(method):
    """Eq. 22 falls with beta_a on every pair's interval (eq. 23): what the regula falsi relies on."""
    m = method_of(method)
    checked = 0
    for degrees in (20, 60, 100, 140, 175):
        alpha = np.radians(degrees)
        for p, q in pair_order(20, None):
            lo, hi = split_interval(np.array([alpha]), p, q, m)
            if lo[0] >= hi[0]:
                continue
            gamma = np.linspace(lo[0], hi[0], 200)
            rho = pair_ratio(np.full(200, alpha), gamma, p, q, m)
            assert (np.diff(rho) < 0).all(), (degrees, p, q)
            checked += 1
    assert checked > 100


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_symmetric_pair_is_the_symmetric_fillet(method):
    """L_in = L_out gives today's fillet exactly; a ratio near 1 tends to it."""
    a, b, c = [0.0, 0.0], [2.0, 0.0], [2.7, 1.4]
    plain = corner_fillet(a, b, c, setback=0.6, method=method)
    pair = corner_fillet(a, b, c, setback=(0.6, 0.6), method=method)
    for s, t in zip(plain.segments, pair.segments, strict=True):
        assert np.array_equal(s.poles, t.poles)
    assert pair.polygon_size == pair.polygon_size_out == plain.polygon_size
    near = corner_fillet(a, b, c, setback=(0.6, 0.6 * (1 + 1e-9)), method=method)
    assert near.polygon_size == near.polygon_size_out == plain.polygon_size
    assert np.linalg.norm(near.apex - plain.apex) <= 1e-7
    assert near.max_curvature == pytest.approx(plain.max_curvature, rel=1e-7)
    pts = [[0, 0], [3, 0], [3, 2], [0, 2.5]]
    one = fillet_polyline(pts, closed=True, setback=0.4, method=method)
    both = fillet_polyline(pts, closed=True, setback=[[0.4, 0.4]] * 4, method=method)
    assert len(one.segments) == len(both.segments)
    for s, t in zip(one.segments, both.segments):
        assert np.array_equal(s.poles, t.poles)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_polyline_with_a_pair_per_corner(method):
    pts = np.array([[0.0, 0.0], [4.0, 0.0], [5.0, 3.0], [1.0, 4.0]])
    pairs = np.array([[0.5, 0.7], [0.8, 0.6], [0.5, 0.5], [0.9, 0.7]])
    result = fillet_polyline(pts, closed=True, setback=pairs, method=method)
    for v in range(4):
        pieces = corner_pieces(result, v)
        check_asymmetric(pieces, pts[v - 1], pts[v], pts[(v + 1) % 4], *pairs[v], result.corners[v].polygon_size)
        assert result.corners[v].setback == pairs[v, 0] and result.corners[v].setback_out == pairs[v, 1]
    assert result.corners[2].polygon_size == result.corners[2].polygon_size_out
    # the straight pieces join the fillets: L_out of a corner and L_in of the next on each edge
    lines = [s for s in result.segments if s.kind == "line"]
    assert len(lines) == 4
    for v, line in enumerate(lines):
        w = (v + 1) % 4
        assert np.allclose(line.poles[0], pts[v] + pairs[v, 1] * unit(pts[w] - pts[v]), atol=1e-14)
        assert np.allclose(line.poles[1], pts[w] - pairs[w, 0] * unit(pts[w] - pts[v]), atol=1e-14)


def test_pairs_per_listed_corner_and_per_vertex():
    pts = [[0, 0], [4, 0], [5, 3], [1, 4]]
    listed = fillet_polyline(pts, closed=True, corners=[3, 1], setback=[[0.9, 0.7], [0.8, 0.6]])
    assert listed.column("setback") == {1: 0.8, 3: 0.9} and listed.column("setback_out") == {1: 0.6, 3: 0.7}
    every = fillet_polyline(pts, closed=False, setback=[[1, 1], [0.8, 0.6], [0.5, 0.7], [1, 1]])
    assert every.column("setback") == {1: 0.8, 2: 0.5} and every.column("setback_out") == {1: 0.6, 2: 0.7}


def test_overlap_uses_out_and_in_setbacks():
    pts = [[0, 0], [2, 0], [2, 2], [0, 2]]
    result = fillet_polyline(pts, closed=True, setback=[[0.9, 1.2], [0.8, 1.0], [0.9, 0.7], [0.8, 1.1]])
    assert [s.kind for s in result.segments].count("line") == 2  # edges 0-1 and 3-0 are used up exactly
    with pytest.raises(EulerFilletError, match=r"corner 0: setbacks 1.3 \+ 0.8 overlap on the edge after this corner"):
        fillet_polyline(pts, closed=True, setback=[[0.9, 1.3], [0.8, 1.0], [0.9, 0.7], [0.8, 1.1]])


def test_fixed_polygon_size_keeps_both_halves():
    a, b, c = corner_points(np.radians(70))
    fillet = corner_fillet(a, b, c, setback=(1.0, 1.3), polygon_size=8)
    assert fillet.polygon_size == fillet.polygon_size_out == 8
    check_asymmetric(fillet.segments, a, b, c, 1.0, 1.3, 8)


def test_space_corner():
    a, b, c = np.array([0.0, 0, 0]), np.array([2.0, 0, 0]), np.array([3.0, 1.0, 1.0])
    for method in METHODS:
        fillet = corner_fillet(a, b, c, setback=(0.5, 0.65), method=method)
        pieces = fillet.segments
        assert np.linalg.norm(pieces[0].start - (b - 0.5 * unit(b - a))) <= 1e-14
        assert np.linalg.norm(pieces[-1].end - (b + 0.65 * unit(c - b))) <= 1e-14
        plane = unit(np.cross(b - a, c - b))
        assert max(abs((s.poles - b) @ plane).max() for s in pieces) <= 1e-14
        k = np.concatenate([s.curvature(s.parameters(401)) for s in pieces])
        assert k[0] <= 1e-9 and k[-1] <= 1e-9
        assert k.max() == pytest.approx(abs(fillet.max_curvature), rel=1e-6)


@pytest.mark.parametrize("mode", ["deviation", "fraction", "min_radius"])
def test_pairs_only_for_setback(mode):
    value = 0.2
    with pytest.raises(EulerFilletError, match=rf"{mode}: .*only setback takes \(L_in, L_out\) pairs"):
        fillet_polyline([[0, 0], [2, 0], [2, 2]], closed=False, **{mode: [[value, value]]})
    if mode != "fraction":
        with pytest.raises(EulerFilletError, match=rf"{mode}: one value .*only setback takes"):
            corner_fillet([0, 0], [2, 0], [2, 2], **{mode: (value, value)})


def test_bad_pairs_are_refused():
    with pytest.raises(EulerFilletError, match="corner 1: setback must be a finite number > 0"):
        fillet_polyline([[0, 0], [2, 0], [2, 2]], closed=False, setback=[[0.3, -0.2]])
    with pytest.raises(EulerFilletError, match="setback: expected one value"):
        fillet_polyline([[0, 0], [2, 0], [2, 2]], closed=False, setback=[[0.3, 0.2], [0.1, 0.1]])
    with pytest.raises(EulerFilletError, match=r"corner 1: setback: expected a number or an \(L_in, L_out\) pair"):
        fillet_polyline([[0, 0], [2, 0], [2, 2]], closed=False, setback=[[0.3, 0.2, 0.1]])


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_ratio_at_the_very_end_of_the_range_is_refused_by_name(method):
    """Near an end where a half vanishes, the half gets too small for floating point: refused
    with the range, not with a wrong size."""
    alpha = np.radians(90)
    low, high = reachable_range(np.array([alpha]), method_of(method), 20)
    a, b, c = corner_points(alpha)
    a, b, c = a + 100.0, b + 100.0, c + 100.0     # coordinates of magnitude 100
    with pytest.raises(EulerFilletError, match=r"corner 1: setback ratio .* too near the end of the reachable"):
        corner_fillet(a, b, c, setback=(1.0, high[0] - 1e-9 * (high[0] - low[0])), method=method)
    fillet = corner_fillet(a, b, c, setback=(1.0, high[0] - 1e-2 * (high[0] - low[0])), method=method)
    assert fillet.setback_out == pytest.approx(high[0] - 1e-2 * (high[0] - low[0]), rel=1e-15)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_the_pair_is_the_first_whose_range_holds_the_ratio_and_rounding_cannot_move_it(method):
    """AsymmetricCorner.choose takes the first pair of eq. 23 whose range holds the ratio,
    PAIR_MARGIN away from its ends: ratios within rounding of a pair's end (and either side
    of it) take the same pair; the attempts list the pairs before it, refused with their
    ranges; a ratio out of every range is a NoSolutionError naming the corner."""
    solver = AsymmetricCorner(method)
    alpha = np.radians(np.array([40.0, 100.0, 160.0]))
    for k, a in enumerate(alpha):
        low, high = pair_ranges(alpha[k:k + 1], pair_order(20, None), method_of(method))
        inner = int(np.nanargmin(high[0]))            # a pair whose range ends inside the reachable one
        edge = high[0, inner]
        choices = {tuple(int(v[0]) for v in solver.choose(alpha[k:k + 1], np.array([edge * (1 + s)]), [1], 20))
                   for s in (-1e-14, 0.0, 1e-14)}
        assert len(choices) == 1 and choices != {pair_order(20, None)[inner]}
        ratio = 0.5 * (1.0 + edge)
        attempts = solver.attempts(float(a), ratio, 20)
        chosen = tuple(int(v[0]) for v in solver.choose(alpha[k:k + 1], np.array([ratio]), [1], 20))
        assert attempts[-1].outcome is Outcome.SOLVED and attempts[-1].what.endswith(str(chosen))
        assert all(x.outcome is not Outcome.SOLVED for x in attempts[:-1])
    with pytest.raises(NoSolutionError, match="corner 3: setback ratio") as info:
        solver.choose(np.array([np.radians(90.0)]), np.array([40.0]), [3], 60)
    assert info.value.attempts
