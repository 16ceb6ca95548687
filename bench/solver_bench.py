"""The searching solvers on families of random data: the slowest call against the median, and
whether the answer is a function of the data (the same blend for the data perturbed at the
level of rounding), for this tree and for an earlier commit side by side in one run.

Every call runs in a worker process (``python3 bench/solver_bench.py --worker ROOT FAMILY``)
that imports ``freecad_euler`` from ROOT: this checkout, and the tree of BASE (``git
archive``) for the "before" figures.  A worker times every call of its family and returns
the curves; the measures are taken here, by the same code for both trees:

- time: wall time of each call (refusals included), as median and maximum per family, and
  the process's CPU time (what a call costs where no other work shares the cores);
- flips: the data and the data perturbed by PERTURBATION (relative, every coordinate,
  tangent component and curvature) give a different answer: one solved and the other not,
  a different number of sampled curvature extrema (report.measures.curvature_extrema), or
  integral kappa^2 ds times the chord differing by more than ENERGY_TOLERANCE (relative).

Families: planar and space G1 data (points standard normal, tangents uniform on the circle /
sphere), planar G1 data with both tangents against the chord, planar G2 data (|k| chord <= 4,
as in docs/comparison.md, and <= 20: failing data included), corners next to an arc, setback
pairs out of the reachable range at max_polygon_size 20 and 60 (first call in a process).

``rows()`` (bench/run.py) uses FEW cases per family; ``--cases 200`` measures the bar of the
solvers (at most 1 flip in 200, the slowest call at most 20x the median).
"""
from __future__ import annotations

import argparse
import json
import os
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Optional

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
#: The commit the "before" figures are measured on (the fork point of the solver rework).
BASE = "40c7e2b"
#: Cases per family in `make bench`, and the seed of the data.
FEW = 24
#: Cases of the setback-pair families in `make bench` (the earlier code scans every pair: seconds each).
SETBACK_CASES = 4
SEED = 22
PERTURBATION = 1e-13
ENERGY_TOLERANCE = 1e-6
#: Families whose answer is also computed for the perturbed data.
FLIP_FAMILIES = ("G1 planar", "G1 space", "G2 planar")
FAMILIES = ("G1 planar", "G1 space", "G1 backwards", "G2 planar", "G2 wide", "curved corner",
            "setback pair 20", "setback pair 60")
METHODS = ("bezier", "bspline")


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def family_data(name: str, cases: int, seed: int = SEED) -> list[tuple]:
    """(entry point, positional arguments, keyword arguments) of a family's cases, one method
    per case alternately."""
    rng = np.random.default_rng([seed, FAMILIES.index(name)])
    out = []
    for k in range(cases):
        method = METHODS[k % 2]
        if name in ("G1 planar", "G1 space"):
            dim = 2 if name == "G1 planar" else 3
            ps, pe = rng.normal(size=(2, dim))
            ts, te = unit(rng.normal(size=dim)), unit(rng.normal(size=dim))
            out.append(("hermite_2d" if dim == 2 else "blend_3d", (ps, ts, pe, te), {"method": method}))
        elif name == "G1 backwards":
            a_s, a_e = rng.uniform(np.radians(100), np.radians(178), 2) * rng.choice([-1, 1], 2)
            out.append(("hermite_2d", (np.zeros(2), np.array([np.cos(a_s), np.sin(a_s)]), np.array([1.0, 0.0]),
                                       np.array([np.cos(a_e), np.sin(a_e)])), {"method": method}))
        elif name in ("G2 planar", "G2 wide"):
            top = 4.0 if name == "G2 planar" else 20.0
            ps, pe = rng.normal(size=(2, 2))
            a_s, a_e = rng.uniform(-np.pi, np.pi, 2)
            chord = np.linalg.norm(pe - ps)
            ks, ke = rng.uniform(-top, top, 2) / chord
            out.append(("hermite_g2", (ps, np.array([np.cos(a_s), np.sin(a_s)]), ks, pe,
                                       np.array([np.cos(a_e), np.sin(a_e)]), ke), {"method": method}))
        elif name == "curved corner":
            radius, turn = 10.0 ** rng.uniform(0.2, 1.5), rng.uniform(np.radians(20), np.radians(160))
            side = rng.choice([-1.0, 1.0])
            # a line along +x into the corner at the origin, then an arc leaving at the turning
            start = turn + (-np.pi / 2 if side > 0 else np.pi / 2)
            centre = -radius * np.array([np.cos(start), np.sin(start)])
            phi = start + side * 1.0 / radius
            pe = centre + radius * np.array([np.cos(phi), np.sin(phi)])
            te = side * np.array([-np.sin(phi), np.cos(phi)])
            out.append(("corner_next_to_curves", (np.array([-1.0, 0.0]), np.array([1.0, 0.0]), 0.0, pe, te,
                                                  side / radius), {"method": method}))
        else:
            limit = int(name.split()[-1])
            turn = rng.uniform(np.radians(20), np.radians(160))
            ratio = 10.0 ** rng.uniform(1.3, 2.0) * rng.choice([1.0, -1.0]) if k else 40.0
            pair = (1.0, ratio) if ratio > 0 else (-ratio, 1.0)
            corner = ((0.0, 0.0), (10.0, 0.0), (10.0 + 10.0 * np.cos(turn), 10.0 * np.sin(turn))) if k else \
                ((0.0, 0.0), (10.0, 0.0), (10.0, 10.0))
            out.append(("corner_fillet", corner, {"method": method, "setback": pair, "max_polygon_size": limit}))
    return out


def perturbed(args: tuple, rng: np.random.Generator) -> tuple:
    """Every number of the arguments times 1 + PERTURBATION u, u standard normal."""
    return tuple(np.asarray(a, dtype=float) * (1.0 + PERTURBATION * rng.standard_normal(np.shape(a)))
                 for a in args)


# ---------------------------------------------------------------- the worker

def entry_point(name: str):
    import freecad_euler.core as core

    if name == "corner_next_to_curves":
        from freecad_euler.core.fillets.curved_corner import corner_next_to_curves
        return corner_next_to_curves
    return getattr(core, name)


def curves(result) -> list[tuple]:
    """(kind, degree, poles, knots) of a result's segments."""
    return [(str(s.kind), int(s.degree), np.asarray(s.poles), None if s.knots is None else np.asarray(s.knots))
            for s in result.segments]


def worker(family: str, cases: int) -> list[dict]:
    """Time every call of the family (and of its perturbed data); the curves of each."""
    from freecad_euler.core import EulerFilletError

    rng = np.random.default_rng(SEED)
    out = []
    for entry, args, kwargs in family_data(family, cases):
        record = {}
        variants = [("data", args)] + ([("perturbed", perturbed(args, rng))] if family in FLIP_FAMILIES else [])
        for key, arguments in variants:
            function = entry_point(entry)
            start, cpu = time.perf_counter(), time.process_time()
            try:
                result = function(*arguments, **kwargs)
                answer = curves(result)
            except EulerFilletError:
                answer = None
            record[key] = (time.perf_counter() - start, answer, time.process_time() - cpu)
        out.append(record)
    return out


def run_worker(root: Path, family: str, cases: int) -> list[dict]:
    """The worker's records, from a fresh process importing freecad_euler from root."""
    env = dict(os.environ, PYTHONPATH=str(root))
    output = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--worker", str(root), family,
                             str(cases)], env=env, check=True, capture_output=True).stdout
    return pickle.loads(output)


# ---------------------------------------------------------------- the measures

def measures(answer: Optional[list], chord: float) -> Optional[tuple[int, float]]:
    """(sampled interior curvature extrema, integral kappa^2 ds times the chord) of an answer."""
    from freecad_euler.core.curves.segments import Segment
    from freecad_euler.report.measures import bending_energy, curvature_extrema

    if answer is None:
        return None
    segments = [Segment(kind, degree, poles, knots) for kind, degree, poles, knots in answer]
    return curvature_extrema(segments), bending_energy(segments) * chord


def flipped(record: dict, chord: float) -> bool:
    a, b = measures(record["data"][1], chord), measures(record["perturbed"][1], chord)
    if (a is None) != (b is None):
        return True
    if a is None:
        return False
    return a[0] != b[0] or abs(a[1] - b[1]) > ENERGY_TOLERANCE * max(abs(a[1]), 1e-300)


def summary(family: str, records: list[dict], cases: int) -> dict:
    """Median and slowest call (s), their ratio, solved share and flips of a family."""
    data = family_data(family, cases)
    times = [r[key][0] for r in records for key in r]
    cpu = [r[key][2] for r in records for key in r]
    solved = sum(r["data"][1] is not None for r in records)
    flips = None
    if family in FLIP_FAMILIES:
        flips = sum(flipped(r, float(np.linalg.norm(np.subtract(args[-2 if len(args) == 4 else -3],
                                                                 args[0]))))
                    for r, (_, args, _) in zip(records, data))
    median = statistics.median(times)
    return {"median": median, "max": max(times), "ratio": max(times) / median if median > 0 else float("inf"),
            "cpu_median": statistics.median(cpu), "cpu_max": max(cpu), "solved": solved / len(records),
            "flips": flips, "cases": len(records)}


def base_tree(folder: Path) -> Optional[Path]:
    """The freecad_euler package of BASE, extracted into folder, or None without git."""
    try:
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", BASE, "freecad_euler"], check=True,
                                 capture_output=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive, check=True)
    return folder


def measure(cases: int, families=FAMILIES, sides=("before", "after")) -> dict[str, dict[str, dict]]:
    """{family: {"before": summary, "after": summary}}, the two trees run alternately."""
    out = {}
    with tempfile.TemporaryDirectory() as folder:
        before = base_tree(Path(folder)) if "before" in sides else None
        for family in families:
            out[family] = {}
            for label, root in (("before", before), ("after", ROOT if "after" in sides else None)):
                if root is not None:
                    out[family][label] = summary(family, run_worker(root, family, cases), cases)
    return out


def rows(cases: int = FEW) -> list[dict]:
    """bench/run.py's rows: per family, median and slowest call (ms) before and after (the
    setback pairs: SETBACK_CASES cases, the first of them the first call in its process)."""
    out = []
    results = measure(cases, [f for f in FAMILIES if not f.startswith("setback")])
    results.update(measure(SETBACK_CASES, [f for f in FAMILIES if f.startswith("setback")]))
    for family, sides in results.items():
        for label, s in sides.items():
            name = f"solvers ({label} = {BASE if label == 'before' else 'this tree'}): {family}, {s['cases']} cases"
            out.append({"benchmark": f"{name}: median call (CPU {s['cpu_median'] * 1e3:.3g} ms)",
                        "value": s["median"] * 1e3, "unit": "ms", "target": None, "ok": None})
            limit = 100.0 if family.startswith("setback") else 500.0
            out.append({"benchmark": f"{name}: slowest call ({s['ratio']:.3g}x the median; CPU {s['cpu_max'] * 1e3:.3g} ms)",
                        "value": s["max"] * 1e3, "unit": "ms", "target": limit if label == "after" else None,
                        "ok": (s["max"] * 1e3 <= limit and (family.startswith("setback") or s["ratio"] <= 20.0))
                        if label == "after" else None})
            if s["flips"] is not None:
                out.append({"benchmark": f"{name}: flips under {PERTURBATION:g} relative perturbation",
                            "value": s["flips"], "unit": "", "target": None, "ok": None})
    return out


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worker", nargs=3, metavar=("ROOT", "FAMILY", "CASES"))
    parser.add_argument("--cases", type=int, default=FEW)
    parser.add_argument("--families", nargs="*", default=list(FAMILIES))
    parser.add_argument("--sides", nargs="*", default=["before", "after"])
    options = parser.parse_args(argv)
    if options.worker:
        root, family, cases = options.worker
        sys.path.insert(0, root)
        sys.stdout.buffer.write(pickle.dumps(worker(family, int(cases))))
        return 0
    sys.path.insert(0, str(ROOT))
    result = measure(options.cases, options.families, options.sides)
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
