"""Property tests of the in-sketch fillet's contract through later dimension edits (issue 14):
dimensioned rectangles rounded by fillet_sketch, then their width and height edited, each
edit moving the corners by at most MOVE times the setback.  Every such edit must give a
solved sketch, every piece of line at its new length (the joints held at their setbacks)
and, with held joints, G2 at every joint; an edit the Sketcher refuses (ValueError) must
leave the sketch as it was.  Not drawn (README, "What a later edit of the sketch keeps"):
edits that leave no room (the Sketcher may solve with a piece of line reversed) and edits
moving a corner far beyond its fillet's size (the fillet's free control points stay behind;
a first control leg can flip into a cusp)."""
from collections import Counter

import FreeCAD
from hypothesis import HealthCheck, given, settings, strategies as st

import freecad_euler
from test_sketch_fillet import (assert_edits_solved, constrained_rectangle, curvature_gap, edit_dimension, edit_moves,
                                line_lengths, tangent_gap)

EDIT_SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
#: Smallest piece of line an edit leaves, relative to the setback.
ROOM = 0.05
#: Largest move of a corner per edit, relative to the setback.
MOVE = 0.5


def test_dimension_edits_after_fillet_sketch_keep_the_contract():
    counts = Counter()

    @EDIT_SETTINGS
    @given(st.floats(4.0, 40.0), st.floats(0.5, 2.0), st.floats(0.1, 0.49), st.sampled_from(["Bezier", "BSpline"]),
           st.booleans(), st.lists(st.tuples(st.booleans(), edit_moves()),
                    min_size=1, max_size=3))
    def run(width, aspect, fraction, method, hold_joints, edits):
        height = width * aspect
        setback = fraction * min(width, height)
        doc = FreeCAD.newDocument("SketchEditProperties")
        try:
            sketch = constrained_rectangle(doc, width, height)
            freecad_euler.fillet_sketch(sketch, method=method, size_mode="Setback", size=setback,
                                        hold_joints=hold_joints)
            size = {"DistanceX": width, "DistanceY": height}
            for along_x, move in edits:
                kind = "DistanceX" if along_x else "DistanceY"
                value = size[kind] + move * MOVE * setback
                if value < 2 * setback * (1 + ROOM):
                    counts["no room, not drawn"] += 1
                    continue
                if not edit_dimension(sketch, kind, size[kind], value, counts):
                    continue
                size[kind] = value
                assert sketch.solve() == 0
                doc.recompute()
                assert "Invalid" not in sketch.State
                lengths = line_lengths(sketch)
                expected = [size["DistanceX"] - 2 * setback, size["DistanceY"] - 2 * setback,
                            size["DistanceX"] - 2 * setback]
                assert max(abs(a - b) for a, b in zip(lengths, expected)) <= 1e-7 * width
                assert min(lengths) > 0.0
                assert len(sketch.Shape.Wires) == 1 and sketch.Shape.Wires[0].isClosed()
                if hold_joints:
                    assert tangent_gap(sketch) <= 1e-9
                    assert curvature_gap(sketch) <= 1e-7
                counts["solved"] += 1
        finally:
            FreeCAD.closeDocument(doc.Name)

    run()
    assert_edits_solved(counts)
