"""The dihedral section (the 2D corner fillet of the wedge between two planes) and the straight
round extruded from it: poles on the legs, the exact area and moments (D1), the affine end
sections (E1), the volume between oblique end planes (E2), G2 to both planes."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from freecad_euler.core import BEZIER, BSPLINE, EulerFilletError, corner_fillet
from freecad_euler.core.errors import InputError, NoSolutionError
from freecad_euler.core.surfaces.dihedral import dihedral_section
from freecad_euler.core.surfaces.edge_round import EndPlane, straight_round

SOLVED = {"sections": 0, "rounds": 0}


def sampled_region(section, count=6001):
    """The region R as a fine polygon: B, then the curve."""
    lo, hi = section.curve.domain
    return np.vstack([[0.0, 0.0], section.curve.points(np.linspace(lo, hi, count))])


def polygon_integrals(points):
    """Area and first moments of a closed polygon (shoelace and its centroid form)."""
    x, y = points[:, 0], points[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    return 0.5 * cross.sum(), np.array([(cross * (x + xn)).sum(), (cross * (y + yn)).sum()]) / 6.0


def check_section(section, angle, setbacks):
    a, b = section.legs
    poles = section.curve.poles
    assert np.all(poles[:3, 1] == 0.0) and poles[0, 0] == setbacks[0]
    on_second = poles[-3:] - (poles[-3:] @ b)[:, None] * b
    assert np.abs(on_second).max() <= 1e-15 * max(setbacks)
    np.testing.assert_allclose(poles[-1], setbacks[1] * b, rtol=0, atol=1e-15 * max(setbacks))
    lo, hi = section.curve.domain
    _, d1, d2 = section.curve.derivatives(np.array([lo, hi]), 2)
    kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    assert np.abs(kappa).max() * max(setbacks) <= 1e-11          # straight at both ends: G2 to the planes
    area, moment = polygon_integrals(sampled_region(section))
    assert section.area == pytest.approx(area, rel=1e-6)
    np.testing.assert_allclose(section.moment, moment, rtol=1e-6, atol=1e-9 * max(setbacks) ** 3)


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
@pytest.mark.parametrize("degrees", [60, 90, 120, 150])
def test_sections_of_the_bar(method, degrees):
    angle = math.radians(degrees)
    section = dihedral_section(method, angle, 3.0)
    check_section(section, angle, (3.0, 3.0))
    corner = corner_fillet((1, 0), (0, 0), (math.cos(angle), math.sin(angle)), method=method, setback=3.0)
    assert section.polygon_sizes == (corner.polygon_size, corner.polygon_size_out)
    # the joint is the curvature extremum, on the bisector of the wedge
    joint = section.curve.points([section.joint])[0]
    assert abs(math.atan2(joint[1], joint[0]) - angle / 2) < 1e-12


@given(st.sampled_from([BEZIER, BSPLINE]), st.floats(0.02, math.pi - 0.01), st.floats(0.01, 50.0),
       st.floats(0.6, 1.6))
@settings(max_examples=60, deadline=None)
def test_sections_of_any_wedge(method, angle, setback, ratio):
    pair = (setback, setback * ratio)
    try:
        section = dihedral_section(method, angle, pair)
    except NoSolutionError as exc:          # a ratio outside the reachable range of eq. 23
        assert "reachable" in str(exc)
        return
    SOLVED["sections"] += 1
    check_section(section, angle, pair)


def test_most_asymmetric_sections_are_solved():
    assert SOLVED["sections"] >= 20


def test_bad_wedges():
    for angle in (0.0, math.pi, -1.0, True, "1"):
        with pytest.raises(InputError):
            dihedral_section(BEZIER, angle, 1.0)
    with pytest.raises(EulerFilletError):
        dihedral_section(BEZIER, 1e-4, 1.0)       # a turning within 1e-3 rad of a reversal


def prism_round(method, angle, setback, low=None, high=None, length=15.0):
    """The round of the edge along z at the origin between the legs (1, 0, 0) and
    (cos a, sin a, 0); end planes through (0, 0, 0) and (0, 0, length) with the given normals."""
    section = dihedral_section(method, angle, setback)
    legs = (np.array([1.0, 0.0, 0.0]), np.array([math.cos(angle), math.sin(angle), 0.0]))
    ends = (EndPlane.of([0, 0, 0], low if low is not None else [0, 0, 1]),
            EndPlane.of([0, 0, length], high if high is not None else [0, 0, 1]))
    return straight_round([0, 0, 0], [0, 0, length], legs, section, True, ends, "Edge1")


def ruled_volume(rnd, count=2001):
    """int_R (w_1 - w_0) dA over the sampled region: w affine, so per triangle (B, c_i, c_i+1) the
    area times w at the centroid (independent of E2's moments)."""
    e_1, e_2 = rnd.frame()
    region = sampled_region(rnd.section, count)
    points = rnd.start + region[:, :1] * e_1 + region[:, 1:] * e_2
    total = 0.0
    for p, q in zip(points[1:-1], points[2:]):
        area = 0.5 * float(np.linalg.norm(np.cross(p - points[0], q - points[0])))
        centroid = (points[0] + p + q) / 3.0
        total += area * float(rnd.runs(centroid[None], 1)[0] - rnd.runs(centroid[None], 0)[0])
    return total


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
def test_oblique_ends_are_affine_images_and_the_volume_is_e2(method):
    rnd = prism_round(method, math.radians(75), (2.0, 2.5), low=[0.2, -0.3, 1.0], high=[-0.4, 0.1, 1.0])
    for end in (0, 1):
        plane = rnd.ends[end]
        curve = rnd.end_curve(end)
        assert np.abs((curve.poles - plane.point) @ plane.normal).max() < 1e-13
        lo, hi = curve.domain
        t = np.linspace(lo, hi, 41)
        # every point of the end curve is the extrusion's point on the plane (E1)
        e_1, e_2 = rnd.frame()
        flat = rnd.section.curve.points(t)
        base = rnd.start + flat[:, :1] * e_1 + flat[:, 1:] * e_2
        expected = base + rnd.runs(base, end)[:, None] * rnd.direction
        assert np.abs(curve.points(t) - expected).max() < 1e-12
    assert rnd.volume() == pytest.approx(ruled_volume(rnd), rel=2e-6)
    straight = prism_round(method, math.radians(75), (2.0, 2.5))
    assert straight.volume() == pytest.approx(straight.section.area * 15.0, rel=1e-14)


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
def test_the_patch_is_g2_to_both_planes(method):
    rnd = prism_round(method, math.radians(120), 3.0, low=[0.3, 0.0, 1.0])
    patch = rnd.patch()
    (u0, u1), _ = patch.domain
    normals = (np.array([0.0, -1.0, 0.0]),
               np.array([math.cos(math.radians(120)), math.sin(math.radians(120)), 0.0]))
    normals = (normals[0], np.array([-normals[1][1], normals[1][0], 0.0]))
    for u, plane_normal in ((u0, normals[0]), (u1, normals[1])):
        s = np.linspace(0.0, 1.0, 7)
        d = patch.derivatives(np.full(7, u), s)
        normal = np.cross(d["Su"], d["Ss"])
        normal /= np.linalg.norm(normal, axis=1)[:, None]
        assert np.abs(np.abs(normal @ plane_normal) - 1.0).max() < 1e-14
        for key in ("Suu", "Sus", "Sss"):          # the second fundamental form vanishes, as the plane's
            assert np.abs(d[key] @ plane_normal).max() < 1e-12


def test_end_planes_crossing_inside_the_round_are_refused():
    with pytest.raises(NoSolutionError) as info:
        prism_round(BEZIER, math.radians(90), 3.0, low=[-1.0, 0.0, 0.1], length=1.0)
    assert str(info.value).startswith("Edge1: the round does not fit along the edge")
