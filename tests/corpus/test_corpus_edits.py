"""The EulerFillet of a real constrained sketch follows +5 % edits of its dimensions.

Each sketch of the corpus is copied into a document of its own (its geometry and the
constraints on it), rounded at every corner (20 % of the shorter edge next to each), and
then EDITS_PER_SKETCH of its Distance/Radius/Angle constraints, spread over them, are
multiplied by 1.05 one at a time (each undone before the next): the sketch solves, the
EulerFillet recomputes, and what it wrote meets the same bar as the unedited profile
(corpus_checks.Outcome.problems).  An edit the Sketcher itself cannot solve is not counted.
"""
import pytest

import corpus_reader


def test_the_fillet_follows_dimension_edits(outcomes, sketch, method):
    edited, unsolved = outcomes.edits(sketch, method)
    for outcome in edited:
        assert outcome.status != "raw", (outcome.id, outcome.error)
        assert not outcome.problems(), (outcome.id, outcome.problems())


def test_most_edits_are_rounded(outcomes, method):
    """Edits were made and rounded: a run where every edited fillet was refused fails."""
    sketches = [p for p in corpus_reader.corpus(sampled=True) if p.sketch is not None]
    if not sketches:
        pytest.skip(corpus_reader.absent_reason())
    edited = [o for p in sketches for o in outcomes.edits(p, method)[0]]
    rounded = [o for o in edited if o.status in ("rounded", "partial")]
    # Measured: 90-120 edits with the shared corpus, 14 with FreeCAD's own examples alone
    # (where the shared corpus is not beside the checkout: the roots of a clone elsewhere).
    least = 50 if corpus_reader.corpus_folder() is not None else 10
    assert len(edited) >= least and len(rounded) >= 0.9 * len(edited), (len(edited), len(rounded))
