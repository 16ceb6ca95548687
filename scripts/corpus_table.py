"""The real-profile corpus table: profiles, rounded, refused by reason, time, per method and version.

Every profile of tests/corpus (the whole corpus, or ``--sampled``: the corpus suite's sample)
is rounded with make_fillet at every corner, a setback of 20 % of the shorter edge next to
each, by both methods, and measured as the corpus suite measures it (tests/corpus/
corpus_checks.py); then the dimensions of each constrained sketch are edited by +5 %, one
at a time (``--edits N``: at most N per sketch; default all); and each sketch is rounded in
place with fillet_sketch (tests/corpus/corpus_sketch.py).

    /usr/bin/python3 scripts/corpus_table.py [--sampled] [--edits N] [--json FILE]
        this machine's FreeCAD
    /usr/bin/python3 scripts/corpus_table.py --versions [--sampled] [--edits N]
        here, then inside the FreeCAD 1.0 and 1.1 roots (scripts/freecad_root.sh), one
        table per version

Times are make_fillet's (per profile, without the measuring), in CPU seconds of the
process (the machine is shared: CPU time is what load changes least) and wall seconds,
after corpus_checks.warm_up (what a process caches on its first fillets, timed apart).
"""
from __future__ import annotations

import argparse
import collections
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROOTS = ("trixie", "sid")


def measure(sampled: bool, edits: int | None) -> dict:
    """The outcomes of this FreeCAD, as plain data."""
    sys.path.insert(0, ROOT)
    sys.path.insert(0, os.path.join(ROOT, "tests", "corpus"))
    from freecad_euler.app.freecad_path import add_freecad

    add_freecad()
    import FreeCAD
    import corpus_checks
    import corpus_reader
    import corpus_sketch

    profiles = corpus_reader.corpus(sampled=sampled)
    warm = corpus_checks.warm_up()
    result = {"version": ".".join(FreeCAD.Version()[:3]), "profiles": len(profiles), "warm_up": warm,
              "absent": corpus_reader.absent_reason(),
              "kinds": dict(collections.Counter(p.kind for p in profiles)), "methods": {}}
    for method in corpus_checks.METHODS:
        base = [corpus_checks.base_outcome(p, method) for p in profiles]
        edited, unsolved = [], 0
        for p in profiles:
            if p.sketch is not None:
                found, missed = corpus_checks.edit_outcomes(p, method, edits)
                edited += found
                unsolved += missed
        in_sketch = [corpus_sketch.sketch_outcome(p, method) for p in profiles if p.sketch is not None]
        result["methods"][method] = {"base": [_plain(o) for o in base], "edits": [_plain(o) for o in edited],
                                     "unsolved": unsolved,
                                     "sketch": [dict(_plain(o), arc_rounds=len(o.arc_rounds)) for o in in_sketch]}
    return result


def _plain(outcome) -> dict:
    import corpus_checks

    m = outcome.measures
    return {"id": outcome.id, "status": outcome.status, "corners": outcome.corners, "rounded": outcome.rounded,
            "refusals": [corpus_checks.reason_kind(x) for x in outcome.refusals],
            "error": corpus_checks.reason_kind(outcome.error) if outcome.error else "",
            "error_type": outcome.error_type, "seconds": outcome.seconds, "cpu": outcome.cpu,
            "fillets": m.fillets, "gap": m.worst_gap, "tangent": m.worst_tangent, "curvature": m.worst_curvature,
            "problems": outcome.problems()}


def table(result: dict) -> str:
    """The table of one version's outcomes (markdown)."""
    lines = [f"### FreeCAD {result['version']}: {result['profiles']} profiles "
             f"({', '.join(f'{n} {k}' for k, n in sorted(result['kinds'].items()))})", "",
             f"(times after {result.get('warm_up', 0.0):.2f} CPU s once for the critical angles a process caches)", ""]
    if result["absent"]:
        return "\n".join(lines + [result["absent"]])
    lines += ["| method | with corners | rounded whole | corners left sharp | profile refused | raw | problems | "
              "fillets | worst gap / tangent / curvature jump | CPU s total | slowest (CPU s) |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    reasons = {}
    for method, data in result["methods"].items():
        base = data["base"]
        corners = [o for o in base if o["corners"]]
        count = collections.Counter(o["status"] for o in corners)
        refused = collections.Counter(o["error"] for o in base if o["status"] == "refused")
        sharp = collections.Counter(r for o in base for r in o["refusals"])
        slowest = max(base, key=lambda o: o["cpu"]) if base else None
        worst = [max((o[k] for o in base), default=0.0) for k in ("gap", "tangent", "curvature")]
        lines.append(
            f"| {method} | {len(corners)} | {count['rounded']} | {count['partial']} profiles, "
            f"{sum(sharp.values())} corners | {sum(refused.values())} | {count['raw']} | "
            f"{sum(1 for o in base if o['problems'])} | {sum(o['fillets'] for o in base)} | "
            f"{worst[0]:.1e} / {worst[1]:.1e} / {worst[2]:.1e} | {sum(o['cpu'] for o in base):.1f} | "
            f"{slowest['cpu']:.2f} ({slowest['seconds']:.2f} wall) {slowest['id']} |" if slowest else "")
        reasons[method] = (refused, sharp, data)
    lines += ["", "| method | refused by reason (whole profile) | corners left sharp, by reason |", "|---|---|---|"]
    for method, (refused, sharp, _) in reasons.items():
        lines.append(f"| {method} | " + "<br>".join(f"{n} × {r}" for r, n in refused.most_common()) + " | "
                     + "<br>".join(f"{n} × {r}" for r, n in sharp.most_common()) + " |")
    lines += ["", "| method | +5 % edits | rounded | corners left sharp | refused | raw | problems | "
              "not solved by the Sketcher / joints came apart | slowest recompute (CPU s) |", "|---|---|---|---|---|---|---|---|---|"]
    for method, (_, _, data) in reasons.items():
        edits = data["edits"]
        count = collections.Counter(o["status"] for o in edits)
        slowest = max(edits, key=lambda o: o["cpu"]) if edits else None
        lines.append(f"| {method} | {len(edits)} | {count['rounded']} | {count['partial']} | {count['refused']} | "
                     f"{count['raw']} | {sum(1 for o in edits if o['problems'])} | {data['unsolved']} | "
                     + (f"{slowest['cpu']:.2f} {slowest['id']} |" if slowest else "- |"))
    lines += ["", "| method | fillet_sketch: sketches | rounded whole | corners left sharp | refused, by reason | "
              "raw | problems | refused where the arc fillet rounds | slowest (CPU s) |", "|---|---|---|---|---|---|---|---|---|"]
    for method, (_, _, data) in reasons.items():
        done = data.get("sketch", [])
        count = collections.Counter(o["status"] for o in done)
        refused = collections.Counter(o["error"] for o in done if o["status"] == "refused")
        slowest = max(done, key=lambda o: o["cpu"]) if done else None
        lines.append(f"| {method} | {len(done)} | {count['rounded']} | {count['partial']} profiles, "
                     f"{sum(len(o['refusals']) for o in done)} corners | "
                     + "<br>".join(f"{n} × {r}" for r, n in refused.most_common())
                     + f" | {count['raw']} | {sum(1 for o in done if o['problems'])} | "
                     f"{sum(1 for o in done if o['arc_rounds'])} | "
                     + (f"{slowest['cpu']:.2f} ({slowest['seconds']:.2f} wall) {slowest['id']} |" if slowest else "- |"))
    problems = [(m, o["id"], o["problems"]) for m, (_, _, d) in reasons.items()
                for o in d["base"] + d["edits"] + d.get("sketch", []) if o["problems"]]
    if problems:
        lines += ["", "Problems:"] + [f"- {m} {i}: {p}" for m, i, p in problems]
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sampled", action="store_true", help="the corpus suite's sample, not the whole corpus")
    parser.add_argument("--edits", type=int, default=None, help="at most this many dimension edits per sketch")
    parser.add_argument("--json", help="also write the outcomes to this file")
    parser.add_argument("--versions", action="store_true", help="here and in the FreeCAD 1.0 and 1.1 roots")
    args = parser.parse_args()
    options = (["--sampled"] if args.sampled else []) + ([f"--edits={args.edits}"] if args.edits is not None else [])
    if args.versions:
        results = []
        os.makedirs(os.path.join(ROOT, "out"), exist_ok=True)       # inside the checkout: the roots see it
        with tempfile.TemporaryDirectory(dir=os.path.join(ROOT, "out")) as folder:
            for where in ("host",) + ROOTS:
                out = os.path.join(folder, f"{where}.json")
                command = [sys.executable, os.path.abspath(__file__), *options, f"--json={out}"]
                if where != "host":
                    command = [os.path.join(ROOT, "scripts", "freecad_root.sh"), "run", where, "/usr/bin/python3",
                               *command[1:]]
                subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
                with open(out) as handle:
                    results.append(json.load(handle))
        print("\n\n".join(table(r) for r in results))
        return 0
    result = measure(args.sampled, args.edits)
    if args.json:
        with open(args.json, "w") as handle:
            json.dump(result, handle)
    print(table(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
