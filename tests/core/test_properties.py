"""Property-based tests: random polylines, sizes 1e-6 ... 1e6, both methods, 2D and 3D.

Every call either returns fillets that pass fillet_checks.check_fillet or raises
EulerFilletError; never NaN, never another exception type.
"""
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from freecad_euler.core import EulerFilletError, corner_fillet, fillet_polyline
from drawn import points, reals, unit_vectors
from fillet_checks import check_fillet, corner_pieces

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def polylines(draw):
    """A random walk around the origin: m vertices, edges 0.2 ... 1 times the scale."""
    dim = draw(st.sampled_from([2, 3]))
    m = draw(st.integers(3, 7))
    scale = 10.0 ** draw(reals(-6, 6))
    lengths = np.array(draw(st.lists(reals(0.2, 1.0), min_size=m, max_size=m))) * scale
    if dim == 2:
        turns = np.array(draw(st.lists(st.tuples(reals(np.radians(0.5), np.radians(178)), st.sampled_from([-1, 1]))
                                        .map(lambda t_s: t_s[0] * t_s[1]), min_size=m, max_size=m)))
        heading = np.cumsum(turns)
        steps = np.c_[np.cos(heading), np.sin(heading)]
    else:
        steps = np.array(draw(st.lists(unit_vectors(3), min_size=m, max_size=m)))
    start = draw(points(dim)) * scale
    pts = start + np.cumsum(steps * lengths[:, None], axis=0)
    return pts, scale


SIZE_MODES = st.sampled_from(["fraction", "setback", "deviation", "min_radius"])
METHODS = st.sampled_from(["bezier", "bspline"])


def run(points, closed, method, mode, value):
    try:
        return fillet_polyline(points, closed=closed, method=method, **{mode: value})
    except EulerFilletError as exc:
        assert str(exc)
        return None


def check_result(points, closed, result):
    m = len(points)
    segs = list(result.segments)
    for s in segs:
        assert np.isfinite(s.poles).all()
    pairs = zip(segs, segs[1:] + (segs[:1] if closed else []))
    for left, right in pairs:
        assert np.array_equal(left.end, right.start)
    for v in result.column("degree"):
        check_fillet(corner_pieces(result, v), points[(v - 1) % m], points[v], points[(v + 1) % m], result.corners[v].setback)


@SETTINGS
@given(polylines(), st.booleans(), METHODS, SIZE_MODES, st.floats(0.05, 0.5))
def test_random_polylines_meet_the_bar_or_raise(data, closed, method, mode, fraction):
    points, scale = data
    value = fraction if mode == "fraction" else fraction * 0.3 * scale
    result = run(points, closed, method, mode, value)
    if result is not None:
        check_result(points, closed, result)


@SETTINGS
@given(
    st.lists(st.one_of(st.floats(-1e6, 1e6), st.floats(allow_nan=True, allow_infinity=True)), min_size=6, max_size=18),
    st.sampled_from([2, 3]),
    st.booleans(),
    METHODS,
    SIZE_MODES,
    st.one_of(st.floats(-1.0, 1e6), st.just(float("nan"))),
)
def test_arbitrary_input_never_gives_nan_or_another_error(coords, dim, closed, method, mode, value):
    coords = coords[: len(coords) // dim * dim]
    points = np.array(coords).reshape(-1, dim)
    result = run(points, closed, method, mode, value)
    if result is not None:
        for s in result.segments:
            assert np.isfinite(s.poles).all()
        assert all(np.isfinite(k) and k > 0 for k in result.column("max_curvature").values())


@SETTINGS
@given(
    st.floats(0.1, 179.0),
    st.floats(-6, 6),
    st.sampled_from([2, 3]),
    METHODS,
    st.sampled_from(["setback", "deviation", "min_radius"]),
)
def test_single_corners_at_every_scale(turn, exponent, dim, method, mode):
    scale = 10.0**exponent
    t = np.radians(turn)
    a = np.array([-1.0, 0.0, 0.0][:dim]) * scale
    b = np.zeros(dim)
    c = np.array([np.cos(t), np.sin(t), 0.0][:dim]) * scale
    try:
        f = corner_fillet(a, b, c, method=method, **{mode: 0.5 * scale})
    except EulerFilletError:
        return
    check_fillet(list(f.segments), a, b, c, f.setback)
