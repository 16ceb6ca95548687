"""Property tests of the core's contract (issue 14): random and degenerate polylines and
sizes at scales 1e-6 ... 1e6, odd argument types, blends with tangents along and against
the chord.  Every call returns a result that meets its stated guarantees (checked here) or
raises EulerFilletError; never another exception, never a warning.  Each family asserts
how many of its cases were solved."""
from collections import Counter

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from blend_checks import check_blend
from fillet_checks import angle_between, check_fillet, corner_pieces, unit
from freecad_euler.core import (
    MAX_TANGENT_ERROR,
    EulerFilletError,
    blend_3d,
    corner_fillet,
    fillet_polyline,
    hermite_2d,
)

pytestmark = pytest.mark.filterwarnings("error")

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
METHODS = st.sampled_from(["bezier", "bspline", "BSpline", "Bezier"])


def walk(rng, m, dim, scale, max_turn):
    """A random walk of m vertices, edges 0.2 ... 1 times the scale, turning at most max_turn."""
    lengths = rng.uniform(0.2, 1.0, m) * scale
    if dim == 2:
        turns = rng.uniform(np.radians(1.0), max_turn, m) * rng.choice([-1, 1], m)
        heading = np.cumsum(turns)
        steps = np.c_[np.cos(heading), np.sin(heading)]
    else:
        steps = [rng.normal(size=3)]
        for _ in range(m - 1):  # each step turns by 1 deg ... max_turn from the last
            turn = rng.uniform(np.radians(1.0), max_turn)
            side = unit(np.cross(steps[-1], rng.normal(size=3)))
            steps.append(np.cos(turn) * unit(steps[-1]) + np.sin(turn) * side)
        steps = np.array([unit(s) for s in steps])
    return np.cumsum(steps * lengths[:, None], axis=0)


def tangent_error(result, points, closed):
    """Largest angle between a fillet's end tangents and its edges."""
    m = len(points)
    worst = 0.0
    for v in result.column("polygon_size"):
        pieces = corner_pieces(result, v)
        d0 = pieces[0].derivatives([pieces[0].domain[0]], 1)[1][0]
        d1 = pieces[-1].derivatives([pieces[-1].domain[1]], 1)[1][0]
        worst = max(worst, angle_between(d0, points[v] - points[(v - 1) % m]),
                    angle_between(d1, points[(v + 1) % m] - points[v]))
    return worst


def check_polyline(result, points, closed):
    """The fillet contract: connected path, each fillet check_fillet's bar, tangents within
    MAX_TANGENT_ERROR of the edges."""
    m = len(points)
    segments = list(result.segments)
    for left, right in zip(segments, segments[1:] + (segments[:1] if closed else [])):
        assert np.array_equal(left.end, right.start)
    for v in result.column("polygon_size"):
        check_fillet(corner_pieces(result, v), points[(v - 1) % m], points[v], points[(v + 1) % m],
                     result.corners[v].setback)
    assert tangent_error(result, points, closed) <= MAX_TANGENT_ERROR


def test_solvable_polylines_at_every_scale_and_offset_are_all_solved():
    """Turns of 1 ... 150 deg, fractions 0.05 ... 0.5, offsets up to 10^2.5 edges: 100 % solved.
    (At 10^3 edges a 1 deg turn at fraction 0.05 of a short edge reaches the resolution
    floor of checks.check_resolved and is refused, as it should be.)"""
    counts = Counter()

    @SETTINGS
    @given(st.integers(0, 2**32 - 1), st.sampled_from([2, 3]), st.integers(3, 8), st.floats(-6, 6),
           st.floats(0, 2.5), st.booleans(), METHODS, st.floats(0.05, 0.5))
    def run(seed, dim, m, exponent, offset, closed, method, fraction):
        rng = np.random.default_rng(seed)
        scale = 10.0**exponent
        points = walk(rng, m, dim, scale, np.radians(150)) + rng.uniform(-1, 1, dim) * scale * 10.0**offset
        if closed and (angle_between(points[0] - points[-1], points[1] - points[0]) > np.radians(150)
                       or angle_between(points[-1] - points[-2], points[0] - points[-1]) > np.radians(150)):
            closed = False  # the closing corners are not drawn from the same range
        result = fillet_polyline(points, closed=closed, method=method, fraction=fraction)
        check_polyline(result, points, closed)
        counts["solved"] += 1

    run()
    assert counts["solved"] >= 100


def test_random_sizes_and_degenerate_polylines_meet_the_contract_or_refuse():
    """Sizes 1e-13 ... 1 times the scale in every size mode, repeated and collinear points,
    near reversals, huge offsets: a checked result or EulerFilletError."""
    counts = Counter()

    @SETTINGS
    @given(st.integers(0, 2**32 - 1), st.sampled_from([2, 3]), st.floats(-6, 6), st.floats(0, 12),
           st.sampled_from(["setback", "deviation", "min_radius", "fraction"]), st.floats(-13, 0),
           st.sampled_from(["none", "repeat", "collinear", "reversal"]), METHODS)
    def run(seed, dim, exponent, offset, mode, size_exponent, damage, method):
        rng = np.random.default_rng(seed)
        scale = 10.0**exponent
        points = walk(rng, 6, dim, scale, np.radians(178)) + rng.uniform(-1, 1, dim) * scale * 10.0**offset
        if damage == "repeat":
            points[3] = points[2]
        elif damage == "collinear":
            points[3] = 2 * points[2] - points[1]
        elif damage == "reversal":
            points[3] = points[1]
        value = 0.5 * 10.0**size_exponent * (1.0 if mode == "fraction" else scale)
        counts[damage, "total"] += 1
        try:
            result = fillet_polyline(points, closed=False, method=method, **{mode: value})
        except EulerFilletError as exc:
            assert str(exc)
            return
        check_polyline(result, points, False)
        counts[damage, "solved"] += 1

    run()
    # a zero-length edge and a reversal are always refused; the others are solved where the
    # sizes fit the edges and the coordinates' precision
    assert counts["repeat", "solved"] == counts["reversal", "solved"] == 0
    for damage in ("none", "collinear"):
        assert 0 < counts[damage, "solved"] < counts[damage, "total"]


BAD_NUMBERS = [None, "1", b"1", True, 1j, [1.0, "x"], float("nan"), float("inf"), -1.0, 1e308, {}, object()]


#: Bad only as polygon sizes (whole numbers), points (pairs of numbers) or corner indices.
BAD_SIZES_N = [4.5, [5], np.array([1.0 + 2j])]
BAD_POINTS = [[[0, 0], [1, 0], [1, "1"]], [[0, 0], [1, 0], [1 + 1j, 1]], [[0, 0], [1, 0]], [[True, False]] * 3]
GOOD = {("closed", True), ("polygon_size", None), ("corners", None)}


@SETTINGS
@given(st.sampled_from(["points", "setback", "polygon_size", "max_polygon_size", "closed", "method", "corners"]),
       st.integers(0, len(BAD_NUMBERS) + len(BAD_SIZES_N) + len(BAD_POINTS) - 1))
def test_odd_argument_types_are_refused_by_every_entry_point(name, pick):
    arguments = dict(points=[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], closed=False, setback=0.2, method="bezier")
    extra = {"polygon_size": BAD_SIZES_N, "max_polygon_size": BAD_SIZES_N, "corners": BAD_SIZES_N[:1],
             "points": BAD_POINTS}.get(name, [])
    choices = BAD_NUMBERS + extra
    bad = choices[pick % len(choices)]
    if (name, bad if isinstance(bad, (bool, type(None))) else 0) in GOOD:
        return  # a good value there
    arguments[name] = [bad] if name == "corners" and not isinstance(bad, (list, type(None))) else bad
    with pytest.raises(EulerFilletError):
        fillet_polyline(arguments.pop("points"), **arguments)
    if name in ("polygon_size", "max_polygon_size", "method", "setback"):
        with pytest.raises(EulerFilletError):
            corner_fillet((0, 0), (1, 0), (1, 1), **{**dict(setback=0.2), name: bad})
    if name in ("polygon_size", "max_polygon_size", "method"):
        with pytest.raises(EulerFilletError):
            hermite_2d([0, 0], [1, 0], [1, 1], [0, 1], **{name: bad})
        with pytest.raises(EulerFilletError):
            blend_3d([0, 0, 0], [1, 0, 0], [1, 1, 1], [0, 1, 0], **{name: bad})


@SETTINGS
@given(st.sampled_from(["ps", "ts", "pe", "te"]), st.sampled_from(BAD_NUMBERS), st.sampled_from([2, 3]))
def test_odd_blend_data_are_refused(which, bad, dim):
    data = dict(ps=np.zeros(dim), ts=np.eye(dim)[0], pe=np.ones(dim), te=np.eye(dim)[1])
    data[which] = bad if not isinstance(bad, float) else np.full(dim, bad)
    solver = hermite_2d if dim == 2 else blend_3d
    if isinstance(bad, float) and np.isfinite(bad) and (bad != 0 if which in ("ts", "te") else abs(bad) <= 1e100):
        # a finite non-zero tangent of any length, a point within the coordinate range: good data, solved
        assert solver(data["ps"], data["ts"], data["pe"], data["te"]).segments
        return
    with pytest.raises(EulerFilletError):
        solver(data["ps"], data["ts"], data["pe"], data["te"])


def blend_data(rng, dim, kind, exponent):
    """G1 data: tangents random, along the chord, against it, or mirrored about it."""
    scale = 10.0**exponent
    ps = rng.uniform(-1, 1, dim) * scale
    chord = rng.normal(size=dim) * scale
    c = unit(chord)
    ts, te = unit(rng.normal(size=dim)), unit(rng.normal(size=dim))
    if kind == "start along":
        ts = c
    elif kind == "start against":
        ts = -c
    elif kind == "end against":
        te = -c
    elif kind == "both along":
        ts, te = c, c
    elif kind == "mirrored":
        te = 2.0 * (ts @ c) * c - ts
    return ps, ts, ps + chord, te


def test_blends_meet_their_contract_or_refuse():
    """Random, along and against the chord, planar and in space: a blend within 1e-12 of
    its end points and MAX_TANGENT_ERROR of its tangents (check_blend: 1e-10), one extremum
    of |kappa|; or EulerFilletError.  Tangents both along the chord are always solved."""
    counts = Counter()

    @settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(st.integers(0, 2**32 - 1), st.sampled_from([2, 3]), METHODS, st.floats(-6, 6),
           st.sampled_from(["random", "start along", "start against", "end against", "both along", "mirrored"]))
    def run(seed, dim, method, exponent, kind):
        data = blend_data(np.random.default_rng(seed), dim, kind, exponent)
        solver = hermite_2d if dim == 2 else blend_3d
        counts[kind, "total"] += 1
        try:
            blend = solver(*data, method=method)
        except EulerFilletError as exc:
            assert str(exc) and kind != "both along"
            return
        if kind == "both along":  # the straight line: |kappa| is rounding, its extrema are noise
            segment = blend.segments[0]
            assert np.array_equal(segment.start, data[0]) and np.array_equal(segment.end, data[2])
            chord = np.linalg.norm(data[2] - data[0])
            assert np.abs(segment.curvature(segment.parameters(101))).max() * chord <= 1e-9
        else:
            check_blend(blend, *data)
        counts[kind, "solved"] += 1

    run()
    total = sum(v for (kind, what), v in counts.items() if what == "total")
    solved = sum(v for (kind, what), v in counts.items() if what == "solved")
    assert counts["both along", "solved"] == counts["both along", "total"] > 0
    assert 0.6 * total <= solved <= total
