"""The corpus suite's measures find what they look for: wires with a known fault, measured
as the corpus measures an EulerFillet (corpus_measures.measure_wire), report exactly it.

The corner is at the origin between a line from (-10, 0) and a line to (0, 10); a "fillet"
from (-2, 0) to (0, 2) is a Bézier curve given by its poles, between the two lines.
"""
import numpy as np
import pytest

import FreeCAD
import Part

import corpus_checks
from corpus_measures import Corner, Measures, measure_wire

V = FreeCAD.Vector
CORNER = Corner(0, np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), 2.0, True)
NORMAL = np.array([0.0, 0.0, 1.0])


def measured(*poles):
    """The measures of line - Bézier of ``poles`` - line (one wire)."""
    bezier = Part.BezierCurve()
    bezier.setPoles([V(x, y, 0) for x, y in poles])
    start, end = poles[0], poles[-1]
    wire = Part.Wire([Part.LineSegment(V(-10, 0, 0), V(*start, 0)).toShape(), bezier.toShape(),
                      Part.LineSegment(V(*end, 0), V(0, 10, 0)).toShape()])
    measures = Measures()
    measure_wire(wire, NORMAL, {}, 10.0, lambda p, vector=False: np.asarray(p), lambda p: CORNER, measures)
    return measures


def test_a_g2_fillet_with_one_extremum_passes():
    m = measured((-2, 0), (-1.3, 0), (-0.6, 0), (0, 0.6), (0, 1.3), (0, 2))
    assert (m.fillets, m.joints) == (1, 2)
    assert m.worst_gap == 0.0 and m.worst_tangent < 1e-12 and m.worst_curvature < 1e-12
    assert m.many_extrema == [] and m.flipped == []


def test_a_kinked_and_curvature_jumping_joint_is_found():
    m = measured((-2, 0), (-1.5, 0.2), (-1, 0), (0, 1), (0, 1.5), (0, 2))
    assert m.worst_tangent > 0.1
    m = measured((-2, 0), (-1, 0), (0, 1), (0, 2))            # G1, curvature jumps at both ends
    assert m.worst_tangent < 1e-12 and m.worst_curvature * 1.0 > corpus_checks.CURVATURE_LIMIT


def test_a_wavy_fillet_has_several_extrema():
    """G2 at both ends, but its middle is nearly straight: two curvature maxima."""
    m = measured((-2, 0), (-1.5, 0), (-1, 0), (0, 1), (0, 1.5), (0, 2))
    assert m.worst_curvature < 1e-12 and m.many_extrema == [(0, 3)]


@pytest.mark.parametrize("poles", [
    [(-2, 0), (-1, 0), (2, -2), (2, 1), (0, 1), (0, 2)],             # bulges out of the corner
    [(-2, 0), (-1, 0), (-3, 3), (3, 3), (0, -1), (0, 1), (0, 2)],    # loops once on its way
])
def test_a_flipped_fillet_is_found(poles):
    assert measured(*poles).flipped == [0]


def test_a_refusal_must_name_its_corner_and_what_fits():
    assert corpus_checks.actionable("P: corner 3 (Vertex4): setback 2 is longer than the neighbouring line 2-3 of "
                                    "length 1; a setback of at most 1 fits")
    assert not corpus_checks.actionable("P: corner 3 (Vertex4): no two Euler halves join G2")
    assert not corpus_checks.actionable("P: the setbacks differ too much; a setback of at most 1 fits")
