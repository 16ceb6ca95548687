"""Regression tests of issue 14's core items: every result meets its contract, every refusal
is an EulerFilletError with a readable message, never another exception, never a warning."""
import numpy as np
import pytest

from blend_checks import check_blend
from fillet_checks import check_fillet, corner_pieces
from freecad_euler.core import InputError, EulerFilletError, blend_3d, corner_fillet, fillet_polyline, hermite_2d

pytestmark = pytest.mark.filterwarnings("error")

L_SHAPE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])


@pytest.mark.parametrize("method", ["bezier", "bspline"])
@pytest.mark.parametrize("data", [([0, 0, 0], [-1, 0, 0], [1, 0, 0], [0, 1, 0]),
                                  ([0, 0, 0], [0, 1, 0], [1, 0, 0], [-1, 0, 0])])
def test_item1_a_tangent_against_the_chord_is_met_or_refused(data, method):
    try:
        blend = blend_3d(*data, method=method)
    except EulerFilletError as exc:
        assert "meets the data" in str(exc)
        return
    check_blend(blend, *data)


@pytest.mark.parametrize("method", ["bezier", "bspline"])
def test_item1_planar_blends_against_the_chord_are_met_or_refused(method):
    data = ([0, 0], [-1, 0], [1, 0], [0, 1])
    try:
        blend = hermite_2d(*data, method=method)
    except EulerFilletError:
        return
    check_blend(blend, *data)


def test_item4_a_setback_the_coordinates_cannot_resolve_is_refused():
    with pytest.raises(EulerFilletError, match="too small for coordinates of magnitude 1e\\+06"):
        fillet_polyline([[0, 0], [1e6, 0], [1e6, 1e6]], closed=False, setback=1e-11)
    with pytest.raises(EulerFilletError, match="too small for coordinates"):
        corner_fillet((1e3, 0), (2e3, 0), (2e3, 1e3), setback=1e-9)
    # the same corner far enough from its coordinates' precision is rounded and meets the bar
    result = fillet_polyline([[0, 0], [1e6, 0], [1e6, 1e6]], closed=False, setback=10.0, method="bspline")
    check_fillet(corner_pieces(result, 1), [0, 0], [1e6, 0], [1e6, 1e6], 10.0)


@pytest.mark.parametrize("keyword, value", [("max_polygon_size", None), ("max_polygon_size", np.inf),
                                            ("max_polygon_size", 4.5), ("max_polygon_size", "20"),
                                            ("max_polygon_size", True), ("polygon_size", np.inf),
                                            ("polygon_size", [5]), ("polygon_size", 4.5), ("polygon_size", False),
                                            ("polygon_size", 10**400), ("polygon_size", np.nan)])
def test_item5_bad_polygon_sizes_are_refused_everywhere(keyword, value):
    calls = [lambda **k: fillet_polyline(L_SHAPE, closed=False, setback=0.1, **k),
             lambda **k: corner_fillet(*L_SHAPE, setback=0.1, **k),
             lambda **k: hermite_2d([0, 0], [1, 0], [1, 1], [0, 1], **k),
             lambda **k: blend_3d([0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0], **k)]
    for call in calls:
        with pytest.raises(EulerFilletError, match=keyword):
            call(**{keyword: value})


def test_polygon_sizes_are_integers_floats_refused_as_the_features_refuse_them():
    with pytest.raises(InputError, match=r"polygon_size must be 0 \(automatic\) or a whole number from 3 to 60, got 9.0") as caught:
        fillet_polyline(L_SHAPE, closed=False, setback=0.1, polygon_size=9.0)
    assert caught.value.argument == "polygon_size"
    assert fillet_polyline(L_SHAPE, closed=False, setback=0.1, polygon_size=np.int64(9)).column("polygon_size") == {1: 9}
    assert corner_fillet(*L_SHAPE, setback=0.1, polygon_size=np.int64(0)).polygon_size == 5


def test_item6_complex_input_is_refused():
    with pytest.raises(EulerFilletError, match="complex"):
        fillet_polyline(L_SHAPE * (1 + 1j), closed=False, setback=0.1)
    with pytest.raises(EulerFilletError, match="complex"):
        hermite_2d([0, 0], [1 + 1j, 0], [1, 0], [0, 1])
    with pytest.raises(EulerFilletError, match="complex"):
        blend_3d([0, 0, 0], [1, 0, 0], [1, 0, 1j], [0, 1, 0])
    with pytest.raises(EulerFilletError, match="setback"):
        fillet_polyline(L_SHAPE, closed=False, setback=0.1 + 0j)


@pytest.mark.parametrize("size", ["1.0", True, [0.1, "0.1"], 1e308, -1e308, 1e101])
def test_item6_strings_booleans_and_huge_sizes_are_refused_without_warnings(size):
    for mode in ("setback", "deviation", "min_radius"):
        with pytest.raises(EulerFilletError, match=mode):
            fillet_polyline(np.array([[0, 0], [1, 0], [1, 1], [0, 1]]), closed=True, **{mode: size})


def test_item6_closed_must_be_a_boolean():
    with pytest.raises(EulerFilletError, match="closed must be True or False"):
        fillet_polyline(L_SHAPE, closed="yes", setback=0.1)


@pytest.mark.parametrize("scale", [1e-120, 1e-160, 1e-200, 1e-310])
def test_item7_subnormal_scale_coordinates_are_refused(scale):
    with pytest.raises(EulerFilletError, match="lose precision"):
        fillet_polyline(L_SHAPE * scale, closed=False, fraction=0.3)
    with pytest.raises(EulerFilletError, match="lose precision|zero length"):
        corner_fillet(*(L_SHAPE * scale), setback=0.3 * scale)


def test_item7_small_but_normal_scales_still_work():
    result = fillet_polyline(L_SHAPE * 1e-90, closed=False, fraction=0.3)
    check_fillet(corner_pieces(result, 1), *(L_SHAPE * 1e-90), result.corners[1].setback)


@pytest.mark.parametrize("out", [float("nan"), 0.0, -1.0, 1e300, "1", None], ids=repr)
def test_a_bad_value_in_either_slot_of_a_setback_pair_is_an_input_error(out):
    for pair in ((2.0, out), (out, 2.0)):
        with pytest.raises(InputError, match="corner 1: setback") as caught:
            corner_fillet((0, 0), (10, 0), (10, 10), setback=pair)
        assert caught.value.argument == "setback" and caught.value.corner == 1


def test_ragged_setback_rows_name_the_corner():
    square = [(0, 0), (10, 0), (10, 10), (0, 10)]
    with pytest.raises(InputError, match=r"corner 1: setback: expected a number or an \(L_in, L_out\) pair, got "
                                         r"\[1\.0\]"):
        fillet_polyline(square, closed=True, setback=[[1, 1.2], [1.0], [1, 1], [1, 1.1]])
    mixed = fillet_polyline(square, closed=True, setback=[[1, 1.2], 1.0, (1, 1), [1, 1.1]])
    assert [mixed.corners[v].setback_out for v in range(4)] == [1.2, 1.0, 1.0, 1.1]
