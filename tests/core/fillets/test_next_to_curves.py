"""Corners as real profiles have them (tests/corpus found them): near-tangent joints, arcs that
nearly continue each other, arcs that turn against the corner over the setback, corners far
from the origin.  Each is rounded G2 with one curvature extremum, left as a tangent joint, or
refused saying what fits -- and what it says fits does."""
import re

import numpy as np
import pytest

from freecad_euler.core import CircularArc, CornerStatus, EulerFilletError, NoSolutionError, fillet_path
from freecad_euler.core.fillets.curved_corner import curved_corner
from freecad_euler.core.fillets.next_to_curves import TANGENT_TOLERANCE
from test_curved_corner import assert_g2_corner


def arc_state(kappa, s):
    """Point and unit tangent at arc length s along the curve of constant curvature kappa
    through the origin along +x."""
    if kappa == 0.0:
        return np.array([s, 0.0]), np.array([1.0, 0.0])
    phi = kappa * s
    return np.array([np.sin(phi) / kappa, (1.0 - np.cos(phi)) / kappa]), np.array([np.cos(phi), np.sin(phi)])


def two_arcs(kappa_in, kappa_out, kink, setback):
    """The fillet's data at a joint of two arcs (curvatures kappa_in, kappa_out) that turns by
    ``kink``: the ends ``setback`` before and after it along the arcs."""
    ps, ts = arc_state(kappa_in, -setback)
    pe, te = arc_state(kappa_out, setback)
    c, s = np.cos(kink), np.sin(kink)
    turn = np.array([[c, -s], [s, c]])
    return ps, ts, kappa_in, turn @ pe, turn @ te, kappa_out


@pytest.mark.parametrize("kappa_in, kappa_out, kink, setback", [
    (0.5, 2.0, 0.1, 0.1), (2.0, 0.5, 0.3, 0.3), (-2.0, -0.5, 0.6, 0.1), (-0.5, -2.0, 0.6, 0.1)])
def test_arcs_the_fillet_nearly_continues_are_rounded(kappa_in, kappa_out, kink, setback):
    """The halves' first turning angles are the fixed point of (C1)-(C2) and the end
    curvatures; iterated plainly it drifted away here (the corner was refused), Newton's
    method finds it."""
    data = two_arcs(kappa_in, kappa_out, kink, setback)
    assert_g2_corner(curved_corner(*data), *data)


def line_arc(kink):
    """A line along +x into the vertex at the origin, then an arc of radius 5 turning left,
    whose tangent there is turned by ``kink`` (> 0: to the left, as the arc turns)."""
    arc = CircularArc((-5.0 * np.sin(kink), 5.0 * np.cos(kink)), 5.0, kink - np.pi / 2, 1.0)
    assert np.allclose(arc.frame(0.0)[0], 0.0, atol=1e-15)
    return [[-10.0, 0.0], [0.0, 0.0], arc.frame(arc.length)[0]], {1: arc}


@pytest.mark.parametrize("method", ["bezier", "bspline"])
@pytest.mark.parametrize("kink", [0.5 * TANGENT_TOLERANCE, -0.5 * TANGENT_TOLERANCE])
def test_a_joint_kinked_below_the_tangent_tolerance_is_left_as_a_tangent_joint(method, kink):
    points, curves = line_arc(kink)
    path = fillet_path(points, curves, closed=False, method=method, setback=1.0)
    assert path.corners[1].status is CornerStatus.TANGENT and path.rounded == []


@pytest.mark.parametrize("method, kink", [("bezier", 0.3), ("bspline", 0.3), ("bspline", -0.3), ("bspline", 0.1)])
def test_a_kinked_joint_is_a_corner_and_rounded(method, kink):
    """(The Bézier halves' own limit: at setback 1 the arc turns 0.2 rad, and below a kink of
    about that, or against the arc's turn, their fixed point does not exist: refused, saying
    a smaller setback, as the next test shows.)"""
    points, curves = line_arc(kink)
    path = fillet_path(points, curves, closed=False, method=method, setback=1.0)
    assert path.rounded == [1] and path.corners[1].status is CornerStatus.ROUNDED


@pytest.mark.parametrize("kink", [2.0 * TANGENT_TOLERANCE, -2.0 * TANGENT_TOLERANCE])
def test_a_joint_kinked_just_above_the_tolerance_is_a_corner_rounded_where_a_fillet_fits(kink):
    """Just above the tolerance the joint is a corner; at setback 1 the fillet would mostly
    follow the arc (it turns 0.2 rad along it, the joint 0.004): no two Euler Bézier halves
    with one curvature extremum join there, and the refusal names a smaller setback, which
    rounds."""
    points, curves = line_arc(kink)
    path = fillet_path(points, curves, closed=False, method="bezier", setback=1.0, skip_refused=True)
    assert path.corners[1].status is CornerStatus.REFUSED
    assert_says_what_fits(str(path.refused[1]), points, curves, "bezier", 1.0)


@pytest.mark.parametrize("kink", [2.0 * TANGENT_TOLERANCE, -2.0 * TANGENT_TOLERANCE])
def test_the_bspline_rounds_that_joint_with_its_one_cubic(kink):
    """Where the halves do not join, the Euler B-spline's one cubic of G2 runs on the whole
    polygon does: G2 to the line and to the arc, at most one curvature extremum."""
    from freecad_euler.core.fillets.curved_corner import CurvedCornerSolver
    from test_curved_corner import end_state, extrema

    points, curves = line_arc(kink)
    path = fillet_path(points, curves, closed=False, method="bspline", setback=1.0)
    assert path.rounded == [1] and path.corners[1].degree == 3
    pe, te, ke = curves[1].frame(1.0)
    data = (np.array([-1.0, 0.0]), np.array([1.0, 0.0]), 0.0, pe, te, ke)
    (segment,) = CurvedCornerSolver("bspline").solve(*data).segments
    lo, hi = segment.domain
    for t, (p, tangent, kappa) in ((lo, data[:3]), (hi, data[3:])):
        q, u, k = end_state(segment, t)
        assert np.linalg.norm(q - p) <= 1e-12 and np.linalg.norm(u - tangent) <= 1e-9 and abs(k - kappa) <= 1e-8
    assert extrema([segment]) <= 1


def assert_says_what_fits(message, points, curves, method, setback):
    """The smaller setback the refusal names rounds the corner; or, where it says to leave
    the corner out, none fits down to 2**-6 of the setback."""
    if "leave the corner out" in message:
        tiny = fillet_path(points, curves, closed=False, method=method, setback=setback / 64, skip_refused=True)
        assert tiny.rounded == [], message
        return
    smaller = fitting(message, "setback")
    assert smaller < setback
    assert fillet_path(points, curves, closed=False, method=method, setback=smaller).rounded == [1]


def arc_against_the_corner():
    """An arc of radius 15 (turning left) into a vertex where the path turns right by 33.6
    deg, then a line: along a setback of 12.94 the arc turns 49 deg the other way, more than
    the corner turns (two Euler halves cannot join there; smaller setbacks fit)."""
    turn = np.radians(33.6)
    vertex = np.array([15.0, 0.0])
    arc = CircularArc((0.0, 0.0), 15.0, -np.pi / 2, np.pi / 2)
    return [[0.0, -15.0], vertex, vertex + 70.0 * np.array([np.sin(turn), np.cos(turn)])], {0: arc}


def fitting(message, word):
    """The size a refusal says fits."""
    found = re.search(rf"a smaller {word} fits: ([0-9.e+-]+)", message)
    assert found, message
    return float(found.group(1))


@pytest.mark.parametrize("kind, size, word", [("setback", 12.94, "setback"), ("deviation", 4.0, "deviation")])
def test_a_corner_no_fillet_fits_is_refused_saying_a_size_that_fits(kind, size, word):
    points, curves = arc_against_the_corner()
    with pytest.raises(NoSolutionError, match=r"corner 1: no .*a smaller") as caught:
        fillet_path(points, curves, closed=False, method="bezier", **{kind: size})
    smaller = fitting(str(caught.value), word)
    assert smaller < size
    path = fillet_path(points, curves, closed=False, method="bezier", **{kind: smaller})
    assert path.rounded == [1]
    if kind == "setback":         # the one cubic of the B-spline method is not limited so
        assert fillet_path(points, curves, closed=False, method="bspline", **{kind: size}).rounded == [1]


def test_left_sharp_among_others_the_refusal_says_what_fits():
    points, curves = arc_against_the_corner()
    points = points + [[40.0, -40.0]]
    path = fillet_path(points, curves, closed=False, method="bezier", setback=12.94, skip_refused=True)
    assert path.rounded == [2] and list(path.refused) == [1]
    assert fitting(str(path.refused[1]), "setback") < 12.94


def test_a_setback_the_coordinates_cannot_resolve_says_the_smallest_that_fits():
    """Far from the origin a small setback cannot be resolved: refused as the corner's (not
    the arguments'), saying the smallest setback that is, which is rounded."""
    points = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]) + 3e4
    with pytest.raises(NoSolutionError, match="too small for coordinates") as caught:
        fillet_path(points, closed=False, setback=0.02)
    least = float(re.search(r"a setback of at least ([0-9.e+-]+) fits", str(caught.value)).group(1))
    assert 0.02 < least < 1.0
    assert fillet_path(points, closed=False, setback=least).rounded == [1]
    with pytest.raises(EulerFilletError):
        fillet_path(points, closed=False, setback=0.99 * least)
