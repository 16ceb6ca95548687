"""Every real sketch of the corpus is rounded in place by fillet_sketch, or refused saying why.

Each sketch profile (corpus_reader, sampled) is rounded with fillet_sketch by both methods at
every corner of its sharp profile, a setback of 20 % of the shorter edge next to each, on a
copy of the sketch (or in its own document, never saved: corpus_sketch).  A refusal is an
EulerFilletError that names the corner and what fits (or says what the profile needs) and
leaves the sketch exactly as it was; a rounding leaves a sketch that solves (0), with no
redundant, conflicting or malformed constraint beyond the sketch's own, nothing printed by
FreeCAD beside the workbench's report of the corners left sharp, a valid recompute, and G2
joints, one curvature extremum and no flipped fillet, measured on the sketch's shape as the
corpus suite measures an EulerFillet.  Where a corner is left sharp or the sketch refused,
the Sketcher's own trimming arc fillet of a comparable size (the arc whose tangent points are
at the same setback) is tried at that corner: where it rounds it, the refusal is a defect.
The corpus-wide test counts the sketches rounded, so that a version which refused every
sketch could not pass.
"""
import collections

import pytest

import corpus_checks
import corpus_reader
import corpus_sketch

#: Of the sketch profiles, at least this share is rounded by each method (measured on the
#: sample: 59 of 85 sketches by each method on 0.20, 63 of 91 on 1.0, 65 of 92 on 1.1, a few
#: with a corner left sharp by the Bezier method; the others have no corner to round (circles,
#: straight or tangent joints), are branched, or do not solve on their own).
ROUNDED_SHARE = 0.65

#: (profile id, method): (what is known to fail, strict: it fails on every version that has
#: the profile), measured on 0.20, 1.0 and 1.1.
BRANCHED = ("fillet_sketch refuses a branched sketch whole (its sharp profile must be unbranched chains), "
            "while the Sketcher's arc fillet rounds one of its corners")
DRIFT = ("the fillet of corner 5 is laid sharp right after rounding: its edges no longer meet at the corner "
         "(the solve inside fillet_sketch moves line 0's end from (450, 0) to (500, 0); FreeCAD 1.1's example)")
KNOWN = {("kicadstepup/demo__FH36W-11S-0.3SHW_1x11-FlatCable/Sketch038", "Bezier"): (BRANCHED, True),
         ("kicadstepup/demo__FH36W-11S-0.3SHW_1x11-FlatCable/Sketch038", "BSpline"): (BRANCHED, True),
         # only on 1.1: the arc fillets of 0.20 and 1.0 refuse its corners too
         ("assembly4/Examples__Asm4_Example3__asm_Hypnotic/Sketch", "Bezier"): (BRANCHED, False),
         ("assembly4/Examples__Asm4_Example3__asm_Hypnotic/Sketch", "BSpline"): (BRANCHED, False),
         # Bezier on 1.1, BSpline on 1.0
         ("freecad-examples/BIMExample/Sketch", "Bezier"): (DRIFT.replace("line 0's end", "a corner"), False),
         ("freecad-examples/BIMExample/Sketch", "BSpline"): (DRIFT.replace("line 0's end", "a corner"), False),
         ("freecad-examples/BIMExample/Sketch011", "Bezier"): (DRIFT, True),
         ("freecad-examples/BIMExample/Sketch011", "BSpline"): (DRIFT, True)}


class SketchOutcomes:
    """Each (sketch, method) rounded once, shared by the tests."""

    def __init__(self):
        self._done = {}

    def get(self, profile, method):
        key = (profile.id, method)
        if key not in self._done:
            self._done[key] = corpus_sketch.sketch_outcome(profile, method)
        return self._done[key]


@pytest.fixture(scope="session")
def sketch_outcomes():
    corpus_checks.warm_up()
    return SketchOutcomes()


def test_fillet_sketch_rounds_or_refuses_saying_why(sketch_outcomes, sketch, method, request):
    if (sketch.id, method) in KNOWN:
        reason, strict = KNOWN[sketch.id, method]
        request.node.add_marker(pytest.mark.xfail(reason=reason, strict=strict))
    outcome = sketch_outcomes.get(sketch, method)
    assert outcome.status != "raw", (outcome.error_type, outcome.error)
    assert not outcome.problems(), (outcome.id, outcome.problems())
    assert not outcome.arc_rounds, ("the Sketcher's arc fillet rounds corners refused (corner, radius)",
                                    outcome.arc_rounds, outcome.messages)
    if outcome.status in ("rounded", "partial"):
        assert outcome.rounded + len(outcome.refusals) <= outcome.corners


def test_the_corpus_sketches_are_rounded(sketch_outcomes, method):
    """Most sketches are rounded in place; the fillets the sketches show are most of the
    corners asked for that are not tangent or straight."""
    sketches = [p for p in corpus_reader.corpus(sampled=True) if p.sketch is not None]
    if not sketches:
        pytest.skip(corpus_reader.absent_reason())
    results = [sketch_outcomes.get(p, method) for p in sketches]
    statuses = collections.Counter(r.status for r in results)
    rounded = [r for r in results if r.status in ("rounded", "partial")]
    assert len(rounded) >= ROUNDED_SHARE * len(results), statuses
    assert sum(r.measures.fillets for r in rounded) >= sum(len(r.refusals) for r in rounded), statuses
    assert sum(r.measures.fillets for r in rounded) >= 5 * len(rounded) // 2, statuses
