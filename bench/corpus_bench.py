"""Corpus benchmark: make_fillet of each real profile of tests/corpus, the slowest per method.

Every profile of the corpus (tests/corpus/corpus_reader.py: the shared real-profile corpus and
FreeCAD's installed examples) is rounded once with make_fillet at every corner (20 % of the
shorter edge next to it; tests/corpus/corpus_checks.base_outcome, without its measuring
counted), by each method; the slowest CPU time of one make_fillet (target: 1 s), the
profile it was, and the total are reported, after the one-time cost of what the process
caches on its first fillets (corpus_checks.warm_up: the monotone test's critical angles),
reported beside them.  CPU time of the process: the machine may be
shared, and load changes CPU time least.  Where the corpus is absent, the suite reports why.
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
for folder in (ROOT, os.path.join(ROOT, "tests", "corpus")):
    if folder not in sys.path:
        sys.path.insert(0, folder)

from freecad_euler.app.freecad_path import add_freecad  # noqa: E402

add_freecad()

from core_bench import row  # noqa: E402

#: The slowest make_fillet of one profile, CPU seconds.
SLOWEST_TARGET = 1.0


def rows() -> list[dict]:
    import corpus_checks
    import corpus_reader

    profiles = corpus_reader.corpus()
    if not profiles:
        return [row(f"corpus: {corpus_reader.absent_reason()}", float("nan"), "", None)]
    out = [row("corpus: the critical angles a process caches on its first fillets (once)", corpus_checks.warm_up(),
               "s", None)]
    for method in corpus_checks.METHODS:
        outcomes = [corpus_checks.base_outcome(p, method) for p in profiles]
        slowest = max(outcomes, key=lambda o: o.cpu)
        out.append(row(f"corpus, slowest make_fillet of {len(profiles)} profiles ({method}): {slowest.id}",
                       slowest.cpu, "s", SLOWEST_TARGET))
        out.append(row(f"corpus, make_fillet of all {len(profiles)} profiles ({method})",
                       sum(o.cpu for o in outcomes), "s", None))
    return out
