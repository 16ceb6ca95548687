"""Fillet quality measures on Segment records, against closed forms and the core's own."""
import numpy as np
import pytest

from fillet_checks import quadrature
from freecad_euler.core import (
    BEZIER,
    BSPLINE,
    Segment,
    corner_fillet,
    fillet_polyline,
)
from freecad_euler.report.measures import (
    arc_measures,
    measure_fillet,
    bending_energy,
    curvature_extrema,
    curvature_profile,
    curvature_rate,
    curvature_variation,
    distance_to,
    max_curvature,
    path_length,
)
from freecad_euler.core.curves.continuity import joints
from freecad_euler.core.curves.segments import SegmentKind


def parabola(lo=0.0, hi=1.0):
    """y = x^2 for x in [lo, hi] as a quadratic Bézier segment."""
    mid = 0.5 * (lo + hi)
    return Segment(SegmentKind.BEZIER, 2, np.array([[lo, lo * lo], [mid, lo * hi], [hi, hi * hi]]))


def test_parabola_closed_forms():
    seg = [parabola()]
    assert np.isclose(path_length(seg), np.sqrt(5) / 2 + np.arcsinh(2) / 4, rtol=1e-13)
    # kappa = 2 (1 + 4x^2)^(-3/2), ds = sqrt(1 + 4x^2) dx.
    assert np.isclose(bending_energy(seg), 44 / (3 * 5**1.5), rtol=1e-13)
    # dkappa/dx = -24 x (1 + 4x^2)^(-5/2), so kappa_s^2 ds = 576 x^2 (1 + 4x^2)^(-11/2) dx.
    expected = quadrature(lambda x: 576 * x * x * (1 + 4 * x * x) ** -5.5, 0.0, 1.0)
    assert np.isclose(curvature_variation(seg), expected, rtol=1e-12)
    assert np.isclose(max_curvature(seg), 2.0, rtol=1e-15)
    assert curvature_extrema(seg) == 0
    assert curvature_extrema([parabola(-1.0, 1.0)]) == 1


def test_distance_to_the_parabola():
    # The nearest point of y = x^2 to (0, q) with q > 1/2 is at x^2 = q - 1/2.
    q = 0.9
    x = np.sqrt(q - 0.5)
    assert np.isclose(distance_to([parabola()], [0.0, q]), np.hypot(x, x * x - q), rtol=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_curvature_rate_matches_finite_differences(dim):
    rng = np.random.default_rng(7 + dim)
    seg = Segment(SegmentKind.BEZIER, 5, rng.normal(size=(6, dim)))
    t = np.linspace(0.1, 0.9, 9)
    h = 1e-6
    numeric = (seg.curvature(t + h) - seg.curvature(t - h)) / (2 * h)
    _, d1, d2, d3 = seg.derivatives(t, 3)
    assert np.allclose(curvature_rate(d1, d2, d3), numeric, rtol=1e-6, atol=1e-6)


CASES = [(alpha, method) for alpha in (20.0, 60.0, 90.0, 144.0, 165.0) for method in (BEZIER, BSPLINE)]


def corner(alpha_deg, dim=2):
    alpha = np.radians(alpha_deg)
    a, b, c = np.array([-3.0, 0.0]), np.zeros(2), 3.0 * np.array([np.cos(alpha), np.sin(alpha)])
    if dim == 3:
        rotation = np.linalg.qr(np.random.default_rng(1).normal(size=(3, 3)))[0]
        a, b, c = ((np.append(p, 0.0) @ rotation.T) + [1.0, 2.0, 3.0] for p in (a, b, c))
    return a, b, c


@pytest.mark.parametrize("alpha, method", CASES)
def test_euler_fillets_match_the_core_closed_forms(alpha, method):
    a, b, c = corner(alpha)
    fillet = corner_fillet(a, b, c, method=method, setback=1.3)
    m = measure_fillet(fillet.segments, b)
    assert np.isclose(m.kappa_max, abs(fillet.max_curvature), rtol=1e-12)
    assert np.isclose(m.deviation, fillet.deviation, rtol=1e-10)
    assert m.extrema == 1
    assert m.is_g2 and np.isfinite(m.curvature_variation)
    assert m.length > 0 and m.bending_energy > 0 and m.variation_inside > 0


@pytest.mark.parametrize("alpha, method", CASES[::3])
def test_measures_do_not_depend_on_the_embedding(alpha, method):
    flat = corner_fillet(*corner(alpha), method=method, setback=1.0)
    a, b, c = corner(alpha, 3)
    space = corner_fillet(a, b, c, method=method, setback=1.0)
    m2, m3 = measure_fillet(flat.segments, corner(alpha)[1]), measure_fillet(space.segments, b)
    for name in ("kappa_max", "length", "bending_energy", "variation_inside", "deviation"):
        assert np.isclose(getattr(m2, name), getattr(m3, name), rtol=1e-9), name
    assert m2.extrema == m3.extrema == 1


def test_polyline_joints_are_g2_and_a_kink_is_a_jump():
    square = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]])
    result = fillet_polyline(square, closed=True, setback=1.0)
    kappa = max(result.column("max_curvature").values())
    assert max(j.curvature for j in joints(result.segments, closed=True)) < 1e-9 * kappa
    line = Segment(SegmentKind.LINE, 1, np.array([[-1.0, 0.0], [0.0, 0.0]]))
    fillet = [parabola()]
    assert np.isclose(joints([line, *fillet], closed=False)[0].curvature, 2.0)
    assert measure_fillet(fillet, [0.0, 1.0]).joint_jump == pytest.approx(2.0)


@pytest.mark.parametrize("alpha", [15.0, 90.0, 150.0])
def test_arc_closed_forms(alpha):
    a = np.radians(alpha)
    m = arc_measures(a, 2.0)
    radius = 2.0 / np.tan(a / 2)
    centre = np.array([0.0, radius])  # P_S at the origin, B = (2, 0)
    assert np.isclose(np.linalg.norm(centre - [2.0, 0.0]) - radius, m.deviation, rtol=1e-13)
    assert np.isclose(m.length, radius * a) and np.isclose(m.bending_energy, a / radius)
    assert m.kappa_max == m.joint_jump == 1 / radius
    assert not m.is_g2 and m.curvature_variation == np.inf and m.variation_inside == 0.0
    assert m.extrema == 0


def test_profile_spans_the_length_and_reaches_kappa_max():
    fillet = corner_fillet(*corner(100.0), method=BEZIER, setback=1.0)
    s, kappa = curvature_profile(fillet.segments)
    assert np.isclose(s[-1], path_length(fillet.segments), rtol=1e-12)
    assert np.all(np.diff(s) >= 0.0)
    assert np.isclose(kappa.max(), fillet.max_curvature, rtol=1e-12)
    assert np.isclose(s[np.argmax(kappa)], s[-1] / 2, rtol=1e-12)
