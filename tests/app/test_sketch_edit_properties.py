"""Property test of the in-sketch fillet's contract through later dimension edits (issue 21 items
2 and 5): dimensioned quadrilaterals (bottom and top horizontal, the left side vertical, the
right side slanted) rounded by fillet_sketch, then their bottom, top and height edited by up to
MOVE times the setback (the right corners' angles change).  After every edit the Sketcher takes,
each fillet is the fresh make_fillet's of its edited corner (to 1e-9 of its size), has one
curvature extremum and G2 joints (no fillet flips: a tangent gap of pi); an edit the Sketcher
refuses leaves the sketch as it was."""
from collections import Counter

import FreeCAD
import Sketcher
from hypothesis import HealthCheck, given, settings, strategies as st

import freecad_euler
from helpers import V, polyline_sketch
from sketch_checks import (assert_edits_solved, edit_dimension, edit_moves, fillet_extrema, fresh_fillet_gap,
                           joint_bar)

EDIT_SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
#: Smallest piece of line an edit leaves, relative to the setback.
ROOM = 0.05
#: Largest move of a corner per edit, relative to the setback.
MOVE = 0.5


def quadrilateral(doc, bottom, top, height):
    points = [V(0, 0, 0), V(bottom, 0, 0), V(top, height, 0), V(0, height, 0)]
    return polyline_sketch(doc, points, name="Quad", extra_constraints=[
        Sketcher.Constraint("Horizontal", 0), Sketcher.Constraint("Horizontal", 2), Sketcher.Constraint("Vertical", 3),
        Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0), Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0),
        Sketcher.Constraint("DistanceX", 0, 1, 0, 2, bottom), Sketcher.Constraint("DistanceX", 2, 2, 2, 1, top),
        Sketcher.Constraint("DistanceY", 3, 2, 3, 1, height)])


def slant(size):
    return ((size["bottom"] - size["top"]) ** 2 + size["height"] ** 2) ** 0.5


def test_edits_of_quadrilaterals_give_the_fresh_fillets():
    counts = Counter()

    @EDIT_SETTINGS
    @given(st.floats(10.0, 40.0), st.floats(0.6, 1.4), st.floats(0.4, 1.5), st.floats(0.05, 0.3),
           st.sampled_from(["Bezier", "BSpline"]),
           st.lists(st.tuples(st.sampled_from(["bottom", "top", "height"]), edit_moves()), min_size=1, max_size=3))
    def run(bottom, ratio, aspect, fraction, method, edits):
        size = {"bottom": bottom, "top": bottom * ratio, "height": bottom * aspect}
        setback = fraction * min(size["top"], size["height"], bottom)
        doc = FreeCAD.newDocument("SketchEditProperties")
        try:
            sketch = quadrilateral(doc, size["bottom"], size["top"], size["height"])
            freecad_euler.fillet_sketch(sketch, method=method, size_mode="Setback", size=setback)
            for what, move in edits:
                value = size[what] + move * MOVE * setback
                new = dict(size, **{what: value})
                if min(new["bottom"], new["top"], new["height"], slant(new)) < 2 * setback * (1 + ROOM):
                    counts["no room, not drawn"] += 1
                    continue
                kind = "DistanceY" if what == "height" else "DistanceX"
                if not edit_dimension(sketch, kind, size[what], value, counts):
                    continue
                size = new
                assert sketch.solve() == 0
                doc.recompute()
                assert "Invalid" not in sketch.State
                gap, compared = fresh_fillet_gap(sketch, method=method, size=setback)
                assert compared == 4 and gap <= 1e-9
                assert fillet_extrema(sketch) == [1] * 4
                tangent, jump = joint_bar(sketch)
                assert tangent <= 1e-9 and jump <= 1e-7
                counts["solved"] += 1
        finally:
            FreeCAD.closeDocument(doc.Name)

    run()
    assert_edits_solved(counts)
