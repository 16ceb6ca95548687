"""The exact volume (method eq. 42) of a rounded pad (Pappus-Guldin along the outline), checked against the
divergence theorem over the pad's own faces, and the pad's refusals."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from freecad_euler.core import BEZIER, BSPLINE
from freecad_euler.core.errors import InputError, NoSolutionError
from freecad_euler.core.surfaces.outline import line_edge, outline_loop
from freecad_euler.core.surfaces.pad import rounded_pad
from surface_checks import circle, divergence_volume, rounded_rectangle, stadium

SOLVED = {"count": 0}


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
def test_rounded_rectangle_volume(method):
    """The bar's rounded rectangle: eq. 42 and the faces' divergence integral agree within the
    fit's own bound (curved edges), far below the 1e-6 asked."""
    loop = rounded_rectangle(method)
    pad = rounded_pad([loop], 10.0, top=2.0, bottom=1.0, method=method)
    assert pad.fit_error <= 1e-7 * loop.size
    flux = divergence_volume(pad)
    assert abs(flux - pad.volume) / pad.volume < 1e-9
    # the rounds remove what the sections say: never more than the prism
    assert 40 * 30 * 10 - 4 * 36 + 36 * math.pi * 10 / 4 > pad.volume > 0.95 * loop.area * 10


def test_slot_and_plate_with_holes_are_exact():
    """Lines and arcs only: every face exact, eq. 42 equal to the divergence integral to rounding;
    the holes' loops turn by -2 pi and add their moment."""
    outer = stadium(length=40.0, radius=15.0)
    holes = [circle((0.0, 0.0), 4.0, False), circle((40.0, 0.0), 5.0, False)]
    pad = rounded_pad([outer] + holes, 8.0, top=(2.0, 2.4), method=BSPLINE)
    assert pad.fit_error == 0.0
    assert [loop.turning for loop in pad.loops] == [2 * math.pi, -2 * math.pi, -2 * math.pi]
    assert abs(divergence_volume(pad) - pad.volume) < 1e-10 * pad.volume
    section = pad.top.section
    by_hand = (outer.area + sum(h.area for h in holes)) * 8.0
    by_hand -= section.area * (2 * 40 + 2 * math.pi * 15) - section.moment * 2 * math.pi
    for hole, radius in zip(holes, (4.0, 5.0)):
        by_hand -= section.area * 2 * math.pi * radius + section.moment * 2 * math.pi
    assert pad.volume == pytest.approx(by_hand, rel=1e-14)


@given(st.sampled_from([BEZIER, BSPLINE]), st.floats(0.2, 3.0), st.floats(0.7, 1.4), st.one_of(st.just(0.0), st.floats(0.2, 3.0)),
       st.floats(8.0, 20.0))
@settings(max_examples=30)
def test_volume_formula_against_the_faces(method, across, ratio, bottom, length):
    """Pappus-Guldin eq. 42 == the divergence integral of the faces for asymmetric top rounds and
    any bottom round on a line-arc slot (exact faces)."""
    try:
        pad = rounded_pad([stadium(radius=6.0)], length, top=(across, across * ratio), bottom=bottom, method=method)
    except ValueError as exc:        # a ratio outside the reachable range of the 2D corner
        assert "reachable" in str(exc)
        return
    SOLVED["count"] += 1
    assert abs(divergence_volume(pad) - pad.volume) < 1e-10 * pad.volume


def test_most_random_pads_were_solved():
    assert SOLVED["count"] >= 15


def test_rounds_that_do_not_fit_the_length():
    with pytest.raises(InputError) as info:
        rounded_pad([stadium()], 5.0, top=3.0, bottom=2.5)
    assert info.value.argument == "top" and "length 5" in str(info.value)
    pad = rounded_pad([stadium()], 5.0, top=3.0, bottom=2.0)       # exactly the length: no wall
    assert all(w is None for w in pad.walls[0])


def test_round_larger_than_the_outline_allows():
    loop = rounded_rectangle(BEZIER)
    tightest = 1.0 / max(e.max_convex_curvature() for e in loop.edges)
    with pytest.raises(NoSolutionError) as info:
        rounded_pad([loop], 10.0, top=(tightest * 1.001, 2.0), method=BEZIER)
    assert info.value.reason.startswith("Edge1: the top round does not fit")
    with pytest.raises(NoSolutionError, match="Edge2: the bottom round"):
        rounded_pad([stadium(radius=4.0)], 10.0, bottom=4.0)
    rounded_pad([stadium(radius=4.0, outer=False)], 10.0, bottom=4.0)     # a concave arc takes any across


def test_sharp_outline_is_refused_naming_the_vertex():
    square = [line_edge((0, 0), (10, 0), "Edge1"), line_edge((10, 0), (10, 10), "Edge2"),
              line_edge((10, 10), (0, 10), "Edge3"), line_edge((0, 10), (0, 0), "Edge4")]
    with pytest.raises(InputError) as info:
        outline_loop(square, "Sketch")
    assert info.value.corner == "vertex 1" and "between Edge1 and Edge2" in str(info.value)
    assert str(info.value).startswith("Sketch: corner vertex 1: the outline has a sharp corner")
    assert "round it first" in str(info.value)


def test_volume_grows_with_a_smaller_round():
    volumes = [rounded_pad([stadium()], 10.0, top=t, method=BEZIER).volume for t in (3.0, 2.0, 1.0, 0.0)]
    assert np.all(np.diff(volumes) > 0) and volumes[-1] == pytest.approx(stadium().area * 10.0, rel=1e-14)


def test_docstring_examples_run():
    import doctest

    from freecad_euler.core.surfaces import normal_fit, pad, section

    for module in (normal_fit, pad, section):
        failed, attempted = doctest.testmod(module)
        assert failed == 0 and attempted > 0, module.__name__
