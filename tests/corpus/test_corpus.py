"""Every real profile of the corpus rounds with make_fillet, or is refused saying what fits.

Each profile (corpus_reader) is rounded at every corner, a setback of 20 % of the shorter
edge next to each (corner_sizes), by both methods; what the EulerFillet wrote is measured
on its FreeCAD edges (corpus_checks): G2 at every joint the fillets made, one curvature
extremum per fillet, no flipped fillet, nothing printed by FreeCAD beside the workbench's
report of the corners left sharp, and only EulerFilletError refusals that name the corner
and what would fit.  The corpus-wide tests count what was rounded, so that a version which
refused everything could not pass.
"""
import collections

import pytest

import corpus_checks
import corpus_reader

#: Of the profiles with a corner, at least this share rounds every corner asked for
#: (measured: 0.20, 1.0 and 1.1 round 95 %; the rest have corners left sharp, reported).
ROUNDED_SHARE = 0.85


def test_profile_rounds_or_is_refused_saying_what_fits(outcomes, profile, method):
    outcome = outcomes.base(profile, method)
    assert outcome.status != "raw", outcome.error
    assert not outcome.problems(), (outcome.id, outcome.problems())
    if outcome.status in ("rounded", "partial"):
        assert outcome.rounded + len(outcome.refusals) <= outcome.corners
        assert outcome.measures.fillets == outcome.rounded, (outcome.measures.fillets, outcome.rounded)


def test_the_corpus_is_rounded(outcomes, method):
    """Most profiles with corners are rounded whole, every corner left sharp is reported with
    its reason, and a whole profile is refused only where it has no corner or is not one
    chain per wire."""
    profiles = corpus_reader.corpus(sampled=True)
    if not profiles:
        pytest.skip(corpus_reader.absent_reason())
    results = [outcomes.base(p, method) for p in profiles]
    statuses = collections.Counter(r.status for r in results)
    with_corners = [r for r in results if r.corners]
    rounded = [r for r in with_corners if r.status == "rounded"]
    assert len(rounded) >= ROUNDED_SHARE * len(with_corners), statuses
    fillets = sum(r.measures.fillets for r in results)
    assert fillets >= 0.9 * sum(r.corners for r in rounded), fillets
    for r in results:
        if r.status == "refused":
            assert (r.corners == 0 or "branched" in r.error
                    or corpus_checks.CORNER_NAME.search(r.error)), (r.id, r.error)
        if r.status == "partial":
            assert r.refusals and all(corpus_checks.CORNER_NAME.search(m) for m in r.refusals), (r.id, r.refusals)
