"""Run every benchmark and print one table: value, target and whether the target is met.

Suites: bench/core_bench.py (numpy only), bench/app_bench.py (needs FreeCAD),
bench/blend_bench.py (space curves), bench/chain_bench.py (corners next to arcs),
bench/solid_bench.py (the rounded pad against PartDesign's Pad + Fillet), bench/sketch_bench.py
(fillet_sketch against the Sketcher's arc fillet: creating, editing, large profiles),
bench/edge_fillet_bench.py (the edge fillet against makeFillet / PartDesign Fillet, and a
Surface::Filling corner), bench/corpus_bench.py (make_fillet of the real profiles of
tests/corpus), bench/solver_bench.py (the searching solvers on families of random data:
median and slowest call, answers under perturbation, this tree beside the fork point).  A
suite that cannot run prints why.
"""
from __future__ import annotations

import importlib
import os
import sys
import traceback

import numpy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "bench"))

SUITES = ("core_bench", "blend_bench", "chain_bench", "solver_bench", "app_bench", "solid_bench", "sketch_bench",
          "edge_fillet_bench", "corpus_bench")


def fmt_target(row: dict) -> str:
    target = row.get("target")
    if target is None:
        return "-"
    return f"<= {target:g}" if isinstance(target, (int, float)) else str(target)


def freecad_version() -> str:
    """FreeCAD's version (asked after the App benchmark imported it), or 'not loaded'."""
    freecad = sys.modules.get("FreeCAD")
    return ".".join(freecad.Version()[:3]) if freecad is not None else "not loaded"


def main() -> int:
    rows = []
    for name in SUITES:
        if not os.path.exists(os.path.join(ROOT, "bench", name + ".py")):
            continue
        try:
            rows.extend(importlib.import_module(name).rows())
        except Exception:  # a suite that fails is reported, the others still run
            traceback.print_exc()
            rows.append({"benchmark": f"{name}: FAILED (see above)", "value": float("nan"), "unit": "", "target": None, "ok": False})
    width = max(len(r["benchmark"]) for r in rows)
    print(f"\nFreeCAD {freecad_version()}, Python {sys.version.split()[0]}, numpy {numpy.__version__}")
    print(f"{'benchmark':<{width}}  {'value':>12}  {'unit':<5} {'target':>10}  met")
    print("-" * (width + 40))
    for r in rows:
        met = {True: "yes", False: "NO", None: ""}[r.get("ok")]
        print(f"{r['benchmark']:<{width}}  {r['value']:>12.4g}  {r['unit']:<5} {fmt_target(r):>10}  {met}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
