"""Space-curve benchmarks: the planar Hermite Euler solve against pyclothoids' G1 Hermite
clothoid fit (a C++ core), single calls and batches of 10 000.

pyclothoids is a reference for this benchmark only, never a dependency: it is imported if
installed, else from the folder named by $EULER_PYCLOTHOIDS (default PYCLOTHOIDS_FOLDER,
filled by ``make pyclothoids``); without it the
comparison rows say so.  Timings are the best of REPEATS runs, the two sides interleaved.
``rows()`` returns one dict per figure: benchmark, value, unit, target, ok.
"""
from __future__ import annotations

import os
import sys
import time

import numpy as np

from freecad_euler.core import EulerFilletError, blend_3d, hermite_2d, solve_hermite

BATCH = 10_000
SINGLE_CALLS = 300
REPEATS = 5
N = 8                     # Euler polygon size of the fixed-n solves
SINGLE_FACTOR = 10.0      # single calls: within 10x of the clothoid fit
ANGLE_RANGE = 0.9 * np.pi  # angles from the chord to T_S, T_E drawn in +-ANGLE_RANGE
#: Hermite data of the single-call timings: angles from the chord to T_S and T_E.
SINGLE = (-0.3, 0.6)
#: Where ``make pyclothoids`` installs the reference (pip --target, Debian's Python).
PYCLOTHOIDS_FOLDER = "/var/cache/euler-fillet/pyclothoids"


def pyclothoids_module():
    """The pyclothoids package, or None."""
    folder = os.environ.get("EULER_PYCLOTHOIDS", PYCLOTHOIDS_FOLDER)
    if os.path.isdir(folder) and folder not in sys.path:
        sys.path.append(folder)
    try:
        import pyclothoids
    except ImportError:
        return None
    return pyclothoids


def load_pyclothoids():
    """The pyclothoids ``Clothoid`` class, or None."""
    module = pyclothoids_module()
    return None if module is None else module.Clothoid


def best_of(action, repeats=REPEATS) -> float:
    """Smallest wall time of ``action()`` over the repeats (s)."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        action()
        best = min(best, time.perf_counter() - start)
    return best


def timings(clothoid) -> dict[str, float]:
    """Seconds per call or per solve of each contender (clothoid entries if available)."""
    rng = np.random.default_rng(0)
    a_s, a_e = rng.uniform(-ANGLE_RANGE, ANGLE_RANGE, (2, BATCH))
    s0, s1 = SINGLE
    direction = [np.cos(s0), np.sin(s0)], [np.cos(s1), np.sin(s1)]
    contenders = {
        "solve_single": lambda: [solve_hermite(s0, s1, N, "bezier") for _ in range(SINGLE_CALLS)],
        "hermite_single": lambda: [hermite_2d([0, 0], direction[0], [1, 0], direction[1]) for _ in range(SINGLE_CALLS)],
        "blend_single": lambda: [blend_3d([0, 0, 0], [np.cos(s0), np.sin(s0), 0.2], [1, 0, 0],
                                          [np.cos(s1), np.sin(s1), -0.1]) for _ in range(SINGLE_CALLS // 10)],
        "solve_batch": lambda: solve_hermite(a_s, a_e, N, "bezier"),
    }
    per = {"solve_single": SINGLE_CALLS, "hermite_single": SINGLE_CALLS, "blend_single": SINGLE_CALLS // 10,
           "solve_batch": BATCH}
    if clothoid is not None:
        pairs = list(zip(a_s.tolist(), a_e.tolist()))
        contenders["clothoid_single"] = lambda: [clothoid.G1Hermite(0, 0, s0, 1, 0, s1) for _ in range(SINGLE_CALLS)]
        contenders["clothoid_batch"] = lambda: [clothoid.G1Hermite(0, 0, p, 1, 0, q) for p, q in pairs]
        per.update(clothoid_single=SINGLE_CALLS, clothoid_batch=BATCH)
    best = {name: float("inf") for name in contenders}
    for _ in range(REPEATS):  # interleaved, so that load from other processes hits all alike
        for name, action in contenders.items():
            best[name] = min(best[name], best_of(action, 1))
    return {name: best[name] / per[name] for name in contenders}


def rows() -> list[dict]:
    clothoid = load_pyclothoids()
    t = timings(clothoid)
    us = {k: v * 1e6 for k, v in t.items()}
    solved = float(solve_hermite(*np.random.default_rng(0).uniform(-ANGLE_RANGE, ANGLE_RANGE, (2, BATCH)),
                                 N, "bezier")[2].mean())
    out = []
    if clothoid is None:
        missing = "pyclothoids not installed: make pyclothoids"
        out.append({"benchmark": f"blend: clothoid reference ({missing})", "value": float("nan"), "unit": "us",
                    "target": None, "ok": None})
        single_target = batch_target = None
    else:
        single_target = SINGLE_FACTOR * us["clothoid_single"]
        batch_target = us["clothoid_batch"]
        out += [
            {"benchmark": "blend: pyclothoids G1Hermite, single call", "value": us["clothoid_single"], "unit": "us",
             "target": None, "ok": None},
            {"benchmark": f"blend: pyclothoids G1Hermite, per solve in a loop of {BATCH}", "value": batch_target,
             "unit": "us", "target": None, "ok": None},
        ]

    def row(name, key, target):
        return {"benchmark": name, "value": us[key], "unit": "us", "target": target,
                "ok": None if target is None else bool(us[key] <= target)}

    out += [
        row(f"blend: solve_hermite n={N}, single call (10x clothoid)", "solve_single", single_target),
        row("blend: hermite_2d with degree search + exact test, single call (10x clothoid)", "hermite_single",
            single_target),
        row(f"blend: solve_hermite n={N}, per solve in a batch of {BATCH} (< clothoid)", "solve_batch", batch_target),
        row("blend: blend_3d, single call", "blend_single", None),
        {"benchmark": f"blend: share of the batch solved at n={N}", "value": solved, "unit": "", "target": None,
         "ok": None},
    ]
    return out + g1_rows() + g2_rows() + clothoid_g2_rows(pyclothoids_module())


#: G2 Hermite data of the SolveG2 timings: angles from the chord to T_S, T_E and k * chord at both ends.
SINGLE_G2 = (-0.3, 0.6, 1.5, -2.0)
#: Range of k * chord of the SolveG2 loop's random data.
CURVATURE_RANGE = 4.0


def clothoid_g2_rows(module) -> list[dict]:
    """pyclothoids' SolveG2 (three clothoids, G2 Hermite), single calls and per solve in a
    loop of BATCH random data (chord (0, 0) - (1, 0)); a note row if it is not installed."""
    if module is None:
        return [{"benchmark": "blend: pyclothoids SolveG2 (pyclothoids not installed: make pyclothoids)",
                 "value": float("nan"), "unit": "us", "target": None, "ok": None}]
    solve = module.SolveG2
    rng = np.random.default_rng(1)
    data = np.column_stack([rng.uniform(-ANGLE_RANGE, ANGLE_RANGE, (BATCH, 2)),
                            rng.uniform(-CURVATURE_RANGE, CURVATURE_RANGE, (BATCH, 2))]).tolist()
    a_s, a_e, k_s, k_e = SINGLE_G2
    single = best_of(lambda: [solve(0, 0, a_s, k_s, 1, 0, a_e, k_e) for _ in range(SINGLE_CALLS)]) / SINGLE_CALLS
    loop = best_of(lambda: [solve(0, 0, p, k, 1, 0, q, m) for p, q, k, m in data]) / BATCH
    return [{"benchmark": "blend: pyclothoids SolveG2, single call", "value": single * 1e6, "unit": "us",
             "target": None, "ok": None},
            {"benchmark": f"blend: pyclothoids SolveG2, per solve in a loop of {BATCH}", "value": loop * 1e6,
             "unit": "us", "target": None, "ok": None}]


#: G2 data of the single-call timing: angles from the chord to T_S, T_E; k_S, k_E chord.
G2_SINGLE = (-0.3, 0.6, 0.5, 2.0)
#: Run sizes and batch of the batched G2 solve (one homotopy for the whole batch).
G2_SIZES = (4, 16, 4)
G2_BATCH = 1_000
G2_SINGLE_CALLS = 20
G2_CURVATURE = 2.0     # |k| chord of the batch, drawn uniformly in +-G2_CURVATURE
#: Hard G2 data (angles from the chord to T_S, T_E in degrees; k_S, k_E chord) and the method:
#: end curvatures against the principal turning (the other winding), a datum whose
#: single-polygon B-spline runs ripple (chained runs).
G2_HARD = (("other winding", (-111.0, 108.9, -12.35, -16.74), "bezier"),
           ("chained runs", (-122.9, 162.7, -13.83, 0.41), "bspline"))


def g2_rows() -> list[dict]:
    """Time per G2 solve: hermite_g2 single calls (run-size search, exact extremum proof) and
    the batched Newton homotopy of the G2 equations at fixed run sizes, with its share solved."""
    from freecad_euler.core import BSPLINE, hermite_g2
    from freecad_euler.core.curves.g2_homotopy import solve
    from freecad_euler.core.curves.g2_runs import g2_terms, stack_terms

    a, b, ks, ke = G2_SINGLE
    args = ([0, 0], [np.cos(a), np.sin(a)], ks, [1, 0], [np.cos(b), np.sin(b)], ke)
    rng = np.random.default_rng(0)
    data = np.column_stack([rng.uniform(-ANGLE_RANGE, ANGLE_RANGE, (G2_BATCH, 2)),
                            rng.uniform(-G2_CURVATURE, G2_CURVATURE, (G2_BATCH, 2))])
    stack = stack_terms([g2_terms(G2_SIZES, BSPLINE, 1.0, True)] * G2_BATCH)   # the one cubic on the whole polygon
    out = []
    for method in ("bezier", "bspline"):
        single = best_of(lambda: [hermite_g2(*args, method=method) for _ in range(G2_SINGLE_CALLS)], 3)
        out.append({"benchmark": f"blend G2: hermite_g2 {method}, run-size search + exact test, single call",
                    "value": single / G2_SINGLE_CALLS * 1e6, "unit": "us", "target": None, "ok": None})
    for what, (a_deg, b_deg, k_s, k_e), method in G2_HARD:
        a_s, a_e = np.radians(a_deg), np.radians(b_deg)
        hard = ([0, 0], [np.cos(a_s), np.sin(a_s)], k_s, [1, 0], [np.cos(a_e), np.sin(a_e)], k_e)
        blend = hermite_g2(*hard, method=method)
        once = best_of(lambda: hermite_g2(*hard, method=method), 1)
        out.append({"benchmark": f"blend G2: hermite_g2 {method}, {what} (runs {blend.sizes} x {blend.pieces} "
                                 f"pieces), single call", "value": once * 1e3, "unit": "ms", "target": None, "ok": None})
    solved = []
    batch = best_of(lambda: solved.append(solve(data, stack, BSPLINE)[1]), 3)
    out += [
        {"benchmark": f"blend G2: Newton homotopy, B-spline runs {G2_SIZES} (one cubic), per solve in a batch of {G2_BATCH}",
         "value": batch / G2_BATCH * 1e6, "unit": "us", "target": None, "ok": None},
        {"benchmark": f"blend G2: share of that batch solved (|k| chord <= {G2_CURVATURE:g}, before the "
                      f"extremum test)", "value": float(solved[-1].mean()), "unit": "", "target": None, "ok": None},
    ]
    return out


#: Random G1 data per loop of the any-data G1 rows (tangents uniform on the circle / sphere).
G1_CASES = 40
#: Arc-like planar data (no single Euler curve: two halves, the corner split).
ARC = ([0.0, 0.0], [np.cos(0.8), np.sin(0.8)], [1.0, 0.0], [np.cos(0.8), -np.sin(0.8)])
#: Both tangents against the chord (no one- or two-piece blend): a chain of Euler pieces,
#: in the plane and in space (chain halves of the space joint split).
BACKWARDS = ([0.0, 0.0], [np.cos(2.7), np.sin(2.7)], [1.0, 0.0], [np.cos(3.07), np.sin(3.07)])
BACKWARDS_3D = ([0.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [-0.99, 0.1, 0.1])


def g1_rows() -> list[dict]:
    """Time per G1 solve on any data (one curve or several pieces): single calls on
    arc-like data (the corner split) and on backwards data (chains, the slow path), and the
    mean over a loop of G1_CASES random planar / space data, with the share solved and the
    shares that took two and three or more pieces."""
    rng = np.random.default_rng(5)
    data = {dim: [tuple(v / (np.linalg.norm(v) if k in (1, 3) else 1.0) for k, v in enumerate(rng.normal(size=(4, dim))))
                  for _ in range(G1_CASES)] for dim in (2, 3)}
    out = [{"benchmark": "blend G1: hermite_2d on arc-like data (two halves), single call", "unit": "us",
            "value": best_of(lambda: hermite_2d(*ARC), 3) * 1e6, "target": None, "ok": None}]
    for solver, case, label in ((hermite_2d, BACKWARDS, "planar"), (blend_3d, BACKWARDS_3D, "space")):
        for method in ("bezier", "bspline"):
            pieces = []
            seconds = best_of(lambda: pieces.append(len(solver(*case, method=method).segments)), 1)
            out.append({"benchmark": f"blend G1: {solver.__name__} {method} on backwards {label} data "
                                     f"({pieces[-1]} pieces), single call", "unit": "ms",
                        "value": seconds * 1e3, "target": None, "ok": None})
    for dim, solver in ((2, hermite_2d), (3, blend_3d)):
        for method in ("bezier", "bspline"):
            results = []

            def loop():
                results.clear()
                for case in data[dim]:
                    try:
                        results.append(len(solver(*case, method=method).segments))
                    except EulerFilletError:
                        results.append(0)

            seconds = best_of(loop, 1) / G1_CASES
            solved = sum(1 for r in results if r) / G1_CASES
            split = sum(1 for r in results if r == 2) / G1_CASES
            chains = sum(1 for r in results if r > 2) / G1_CASES
            name = f"blend G1: {solver.__name__} {method}, per solve in a loop of {G1_CASES} random data"
            out += [{"benchmark": name, "value": seconds * 1e3, "unit": "ms", "target": None, "ok": None},
                    {"benchmark": f"blend G1: {solver.__name__} {method}, share solved / in two / in three or "
                                  f"more pieces", "value": solved, "unit": f"/{split:.2f}/{chains:.2f}",
                     "target": "all (1.0)", "ok": solved >= 1.0}]
    return out


if __name__ == "__main__":
    for r in rows():
        print(f"{r['benchmark']:<85} {r['value']:>10.4g} {r['unit']:<3} target {r['target']} ok {r['ok']}")
