"""The corpus suite: the real profiles of ``corpus_reader`` rounded with ``make_fillet`` on this
FreeCAD, each by both methods (``corpus_checks``).

FreeCAD is made importable as for tests/app (``freecad_path.add_freecad``).  The corpus is
read once, when the tests are collected; where it is absent every test is skipped with the
reason (``corpus_reader.absent_reason``).  The outcomes are computed once per profile and
method (``outcome``, ``edits``) and shared by the per-profile tests and the corpus-wide ones.
"""
import pytest

from freecad_euler.app.freecad_path import add_freecad

add_freecad()

import corpus_checks  # noqa: E402
import corpus_reader  # noqa: E402

ABSENT = corpus_reader.absent_reason()
PROFILES = corpus_reader.corpus(sampled=True)
SKETCHES = [p for p in PROFILES if p.sketch is not None]


def pytest_generate_tests(metafunc):
    """``profile`` over the corpus (``sketch``: its sketches), ``method`` over both methods."""
    for name, profiles in (("profile", PROFILES), ("sketch", SKETCHES)):
        if name in metafunc.fixturenames:
            marks = [pytest.param(None, marks=pytest.mark.skip(reason=ABSENT or "no such profile in the corpus"))]
            params = [pytest.param(p, id=p.id) for p in profiles] or marks
            metafunc.parametrize(name, params)
    if "method" in metafunc.fixturenames:
        metafunc.parametrize("method", corpus_checks.METHODS)


class Outcomes:
    """Each (profile, method) rounded once: ``base`` (make_fillet of the stored shape on a
    Part::Feature) and ``edits`` (the sketch copied, rounded and its dimensions edited)."""

    def __init__(self):
        self._base = {}
        self._edits = {}

    def base(self, profile, method):
        key = (profile.id, method)
        if key not in self._base:
            self._base[key] = corpus_checks.base_outcome(profile, method)
        return self._base[key]

    def edits(self, profile, method):
        key = (profile.id, method)
        if key not in self._edits:
            self._edits[key] = corpus_checks.edit_outcomes(profile, method, corpus_checks.EDITS_PER_SKETCH)
        return self._edits[key]


@pytest.fixture(scope="session")
def outcomes():
    return Outcomes()
