"""Non-planar 3D polylines through fillet_polyline: each corner rounded in its own plane,
G2 across corners in different planes, closed wires, random walks in space."""
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from freecad_euler.core import EulerFilletError, fillet_polyline
from fillet_checks import angle_between, check_fillet, corner_pieces

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

METHODS = ["bezier", "bspline"]


def helix(m, turns=2.0, radius=5.0, pitch=3.0):
    """m points on a helix: every corner in its own plane, no three consecutive corners coplanar."""
    t = np.linspace(0.0, 2 * np.pi * turns, m)
    return np.column_stack([radius * np.cos(t), radius * np.sin(t), pitch * t / (2 * np.pi)])


def corner_normal(a, b, c):
    n = np.cross(b - a, c - b)
    return n / np.linalg.norm(n)


def check_path(points, result, closed):
    """Every fillet: fillet_checks.check_fillet, poles in its corner's plane; every joint: G2."""
    m = len(points)
    scale = np.abs(points).max()
    for v in result.column("degree"):
        a, b, c = points[(v - 1) % m], points[v], points[(v + 1) % m]
        pieces = corner_pieces(result, v)
        check_fillet(pieces, a, b, c, result.corners[v].setback)
        normal = corner_normal(a, b, c)
        for piece in pieces:
            assert np.abs((piece.poles - b) @ normal).max() <= 1e-12 * scale
    segs = list(result.segments)
    pairs = zip(segs, segs[1:] + (segs[:1] if closed else []))
    for left, right in pairs:
        assert np.array_equal(left.end, right.start)
        dl = left.derivatives([left.domain[1]], 1)[1][0]
        dr = right.derivatives([right.domain[0]], 1)[1][0]
        assert angle_between(dl, dr) <= 1e-9
        kl = left.curvature([left.domain[1]])[0]
        kr = right.curvature([right.domain[0]])[0]
        size = result.corners[left.corner if left.corner is not None else right.corner].setback
        assert abs(kl - kr) * size <= 1e-9


@pytest.mark.parametrize("method", METHODS)
def test_open_helix_wire(method):
    pts = helix(12)
    result = fillet_polyline(pts, closed=False, method=method, fraction=0.4)
    assert sorted(result.column("degree")) == list(range(1, 11))
    normals = [corner_normal(pts[v - 1], pts[v], pts[v + 1]) for v in range(1, 11)]
    assert min(np.linalg.norm(np.cross(p, q)) for p, q in zip(normals, normals[1:])) > 0.1
    check_path(pts, result, closed=False)


@pytest.mark.parametrize("method", METHODS)
def test_closed_skew_quadrilateral(method):
    """A closed wire whose four corners lie in four different planes; fillets meet exactly."""
    pts = np.array([[0, 0, 0], [4, 0, 1], [4, 4, 0], [0, 4, 1]], dtype=float)
    result = fillet_polyline(pts, closed=True, method=method, fraction=0.5)
    assert sorted(result.column("degree")) == [0, 1, 2, 3]
    assert all(s.kind != "line" for s in result.segments)
    check_path(pts, result, closed=True)


@pytest.mark.parametrize("method", METHODS)
def test_setback_and_min_radius_on_a_space_zigzag(method):
    pts = np.array([[0, 0, 0], [3, 0, 0], [3, 3, 1], [6, 3, 3], [6, 0, 5], [9, 1, 5]], dtype=float)
    for kwargs in ({"setback": 0.7}, {"deviation": 0.3}, {"min_radius": 0.5}):
        result = fillet_polyline(pts, closed=False, method=method, **kwargs)
        check_path(pts, result, closed=False)
        if "min_radius" in kwargs:
            for v, kappa in result.column("max_curvature").items():
                assert 1.0 / abs(kappa) == pytest.approx(0.5, rel=1e-9)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1), st.sampled_from(METHODS), st.booleans())
def test_random_space_walks(seed, method, closed):
    rng = np.random.default_rng(seed)
    m = int(rng.integers(4, 9))
    steps = rng.normal(size=(m, 3))
    pts = np.cumsum(steps / np.linalg.norm(steps, axis=1, keepdims=True) * rng.uniform(0.3, 1, (m, 1)), axis=0)
    try:
        result = fillet_polyline(pts, closed=closed, method=method, fraction=0.45)
    except EulerFilletError as exc:
        assert "corner" in str(exc)
        return
    check_path(pts, result, closed=closed)
