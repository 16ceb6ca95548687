"""The round's cross-section: the 2D Euler fillet of the wall-cap right angle, its end poles on
the wall and the cap, and the exact area and first moment of what it removes."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from freecad_euler.core import BEZIER, BSPLINE, EulerFilletError, corner_fillet
from freecad_euler.core.errors import InputError
from freecad_euler.core.surfaces.section import check_round_size, round_section

SOLVED = {"count": 0}


def polygon_area_moment(points):
    """Area and first moment about x = 0 of the closed polygon (the region of the section
    sampled finely: corner, then the curve)."""
    x, y = points[:, 0], points[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    return 0.5 * cross.sum(), (cross * (x + xn)).sum() / 6.0


def check_section(section, method, across, down):
    poles = section.curve.poles
    assert poles[0].tolist() == [0.0, -down] and poles[-1].tolist() == [across, 0.0]
    assert np.all(poles[:3, 0] == 0.0) and np.all(poles[-3:, 1] == 0.0)
    lo, hi = section.curve.domain
    _, d1, d2 = section.curve.derivatives(np.array([lo, hi]), 2)
    kappa = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    assert np.abs(kappa).max() == 0.0            # exactly straight at both ends
    np.testing.assert_allclose(d1[0] / np.linalg.norm(d1[0]), [0.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(d1[1] / np.linalg.norm(d1[1]), [1.0, 0.0], atol=1e-15)
    t = np.linspace(lo, hi, 8001)
    region = np.vstack([[0.0, 0.0], section.curve.points(t)])
    area, moment = polygon_area_moment(region)
    assert section.area == pytest.approx(area, rel=1e-6)
    assert section.moment == pytest.approx(moment, rel=1e-6)
    setback = across if across == down else (down, across)
    corner = corner_fillet((0, -1), (0, 0), (1, 0), method=method, setback=setback)
    assert (section.polygon_size, section.polygon_size_out) == (corner.polygon_size, corner.polygon_size_out)


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
def test_symmetric_section_is_the_corner_fillet(method):
    section = round_section(method, 2.0, 2.0)
    check_section(section, method, 2.0, 2.0)
    # with the same setback the Euler fillet keeps closer to the corner than the quarter circle
    # (its smallest radius is below the circle's 2): it removes less than the circle's 4 - pi
    assert 0.0 < section.area < 4.0 - np.pi and section.min_radius < 2.0


@given(st.sampled_from([BEZIER, BSPLINE]), st.floats(0.05, 20.0), st.floats(0.7, 1.4))
@settings(max_examples=40)
def test_asymmetric_sections(method, across, ratio):
    down = across * ratio
    try:
        section = round_section(method, across, down)
    except EulerFilletError as exc:         # a ratio outside the method's reachable range
        assert "reachable" in str(exc)
        return
    SOLVED["count"] += 1
    check_section(section, method, across, down)


def test_most_asymmetric_sections_were_solved():
    assert SOLVED["count"] >= 20


@pytest.mark.parametrize("value,expected", [(0, None), (0.0, None), (2.5, (2.5, 2.5)), ((1.0, 2.0), (1.0, 2.0))])
def test_round_sizes(value, expected):
    assert check_round_size(value, "top") == expected


@pytest.mark.parametrize("value", [-1.0, float("nan"), True, "2", (1.0, 0.0), (1.0,), (1.0, 2.0, 3.0), None])
def test_bad_round_sizes(value):
    with pytest.raises(InputError) as info:
        check_round_size(value, "top")
    assert info.value.argument == "top"
