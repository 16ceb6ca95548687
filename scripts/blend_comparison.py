"""Planar blends side by side: this project, exact clothoids (pyclothoids), FreeCAD's BlendCurve.

On the same random planar G1 and G2 Hermite data sets (fixed seed, stored in the data file),
every solver's curve is sampled densely -- arc length s and signed curvature
kappa = (x'y'' - y'x'') / |P'|^3 -- and measured by the same functions:

- solved: the solver returned a curve that meets the data: end points within
  END_TOLERANCE * chord, end tangents within TANGENT_TOLERANCE rad and (G2 data) end
  curvatures within CURVATURE_TOLERANCE / chord;
- interior curvature extrema: the sign changes of dkappa/ds along the curve, counted with a
  hysteresis -- a reversal counts once kappa has moved back by more than
  EXTREMUM_TOLERANCE * max(max |kappa|, 1 / chord) -- so rounding wiggles and flat stretches
  count as nothing, and the ends are never extrema;
- max |kappa| * chord and chord * integral kappa^2 ds (trapezoid rule on the samples):
  both free of the data's scale.

Solvers: this project's hermite_2d (G1) and, where freecad_euler.core has it, hermite_g2
(G2), both methods; pyclothoids' G1Hermite (one clothoid) and SolveG2 (three clothoids,
G2solve3arc); FreeCAD's Surface::FeatureBlendCurve (FreeCAD >= 0.21) at G1 / G2 continuity
between two edges that end at the data: lines for G1, circular arcs of the data's
curvature for G2 (a line where it is 0), each end derivative scaled to the chord's length
(and, for a table of its own, to 0.5 and 2 chords: DERIVATIVE_LENGTHS).

Steps (`make report-blend` runs all three):

  /usr/bin/python3 scripts/blend_comparison.py host      data sets, this project's and
                                                         pyclothoids' rows (on the host)
  /usr/bin/python3 scripts/blend_comparison.py freecad   BlendCurve rows (in the FreeCAD 1.0
                                                         root: scripts/freecad_root.sh run trixie)
  make report                                            docs/comparison.md's section and
                                                         docs/comparison_blend.png, from the file

pyclothoids is a reference for this comparison and the benchmark only, never a dependency:
found as bench/blend_bench.py finds it (installed, or in $EULER_PYCLOTHOIDS).
"""
from __future__ import annotations

import json
import sys
from importlib import metadata
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Callable, Optional, Sequence

import numpy as np
from numpy.typing import NDArray

ROOT = Path(__file__).resolve().parent.parent
for folder in (ROOT, ROOT / "bench"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

from blend_bench import pyclothoids_module  # noqa: E402
from freecad_euler.core import EulerFilletError, curvature, hermite_2d  # noqa: E402
from freecad_euler.core.fairness.extrema import reversals  # noqa: E402
from freecad_euler.report.measures import sampled  # noqa: E402

FloatArray = NDArray[np.float64]

DOCS = ROOT / "docs"
DATA_FILE = DOCS / "comparison_blend.json"
PICTURE = "comparison_blend.png"
SEED = 2611
CASES = 200
#: |k| * chord of the G2 data's end curvatures: uniform in [-CURVATURE_RANGE, CURVATURE_RANGE].
CURVATURE_RANGE = 4.0
#: Samples per polynomial piece / clothoid / FreeCAD edge.
SAMPLES = 1201
END_TOLERANCE = 1e-7
TANGENT_TOLERANCE = 1e-6
CURVATURE_TOLERANCE = 1e-5
EXTREMUM_TOLERANCE = 1e-6
#: BlendCurve's end derivatives |B'(0)| = |B'(1)| over the chord (StartSize, EndSize set to
#: match): the first gives the rows of the tables, the others the sensitivity table.
DERIVATIVE_LENGTHS = (1.0, 0.5, 2.0)
#: Cases per data set whose curvature is plotted, and the points kept of each profile.
PLOTTED_CASES = 2
PROFILE_POINTS = 121
DATA_SETS = ("G1", "G2")


# ---------------------------------------------------------------- data sets

def data_sets(seed: int = SEED, count: int = CASES) -> dict[str, list[dict]]:
    """Random planar Hermite data: P_S, P_E standard normal, tangents uniform on the circle;
    G2 adds end curvatures k = u / chord, u uniform in [-CURVATURE_RANGE, CURVATURE_RANGE]."""
    out = {}
    for offset, name in enumerate(DATA_SETS):
        rng = np.random.default_rng(seed + offset)
        cases = []
        for _ in range(count):
            ps, pe = rng.normal(size=(2, 2))
            a_s, a_e = rng.uniform(-np.pi, np.pi, 2)
            case = dict(ps=ps.tolist(), ts=[np.cos(a_s), np.sin(a_s)], pe=pe.tolist(), te=[np.cos(a_e), np.sin(a_e)])
            if name == "G2":
                chord = float(np.linalg.norm(pe - ps))
                case.update(ks=rng.uniform(-CURVATURE_RANGE, CURVATURE_RANGE) / chord,
                            ke=rng.uniform(-CURVATURE_RANGE, CURVATURE_RANGE) / chord)
            cases.append({k: (np.asarray(v, dtype=float).tolist() if isinstance(v, list) else float(v))
                          for k, v in case.items()})
        out[name] = cases
    return out


def chord(case: dict) -> float:
    return float(np.linalg.norm(np.subtract(case["pe"], case["ps"])))


# ---------------------------------------------------------------- profiles and measures

@dataclass(frozen=True)
class Profile:
    """A planar curve sampled densely: arc length s, signed curvature kappa, end points and
    unit end tangents."""

    s: FloatArray
    kappa: FloatArray
    start: FloatArray
    end: FloatArray
    start_tangent: FloatArray
    end_tangent: FloatArray


def unit(v) -> FloatArray:
    v = np.asarray(v, dtype=float)[:2]
    return v / np.linalg.norm(v)


def derivative_profile(pieces: Sequence[tuple[FloatArray, FloatArray, FloatArray, FloatArray]]) -> Profile:
    """Profile of consecutive pieces given as (t, P, P', P'') at increasing parameters t
    (rows of 2 or 3 columns, z ignored): kappa from the derivatives, s by the trapezoid
    rule on |P'|."""
    s, kappa, offset = [], [], 0.0
    for t, _, d1, d2 in pieces:
        speed = np.linalg.norm(d1[:, :2], axis=1)
        arc = offset + np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(t))])
        s.append(arc)
        kappa.append(curvature(d1[:, :2], d2[:, :2]))
        offset = arc[-1]
    first, last = pieces[0], pieces[-1]
    return Profile(np.concatenate(s), np.concatenate(kappa), first[1][0, :2], last[1][-1, :2],
                   unit(first[2][0]), unit(last[2][-1]))


def segment_profile(segments) -> Profile:
    """Profile of core Segment records, each sampled at its breaks and SAMPLES - 1 steps
    between them (measures.sampled)."""
    return derivative_profile([(t, *seg.derivatives(t, 2)) for seg, t in zip(segments, sampled(segments, SAMPLES))])


def clothoid_profile(clothoids: Sequence) -> Profile:
    """Profile of consecutive pyclothoids Clothoid objects: kappa = k_0 + k' s exactly."""
    s, kappa, offset = [], [], 0.0
    for c in clothoids:
        _, _, _, k0, dk, length = c.Parameters
        t = np.linspace(0.0, length, SAMPLES)
        s.append(offset + t)
        kappa.append(k0 + dk * t)
        offset += length
    first, last = clothoids[0], clothoids[-1]
    return Profile(np.concatenate(s), np.concatenate(kappa), np.array([first.XStart, first.YStart]),
                   np.array([last.XEnd, last.YEnd]), unit([np.cos(first.ThetaStart), np.sin(first.ThetaStart)]),
                   unit([np.cos(last.ThetaEnd), np.sin(last.ThetaEnd)]))


def interior_extrema(kappa: FloatArray, tolerance: float) -> int:
    """Sign changes of dkappa/ds with hysteresis: a reversal of kappa counts once kappa has
    moved back from its running extreme by more than tolerance (fairness.extrema.reversals)."""
    return reversals(kappa, tolerance)


def angle(u: FloatArray, v: FloatArray) -> float:
    return abs(float(np.arctan2(u[0] * v[1] - u[1] * v[0], u @ v)))


def meets(profile: Profile, case: dict) -> bool:
    """The curve meets the Hermite data (points, tangents, and curvatures where given)."""
    c = chord(case)
    ok = (np.linalg.norm(profile.start - case["ps"]) <= END_TOLERANCE * c
          and np.linalg.norm(profile.end - case["pe"]) <= END_TOLERANCE * c
          and angle(profile.start_tangent, unit(case["ts"])) <= TANGENT_TOLERANCE
          and angle(profile.end_tangent, unit(case["te"])) <= TANGENT_TOLERANCE)
    if "ks" in case:
        ok = ok and (abs(profile.kappa[0] - case["ks"]) * c <= CURVATURE_TOLERANCE
                     and abs(profile.kappa[-1] - case["ke"]) * c <= CURVATURE_TOLERANCE)
    return bool(ok)


def measure(profile: Optional[Profile], case: dict) -> dict:
    """The record of one solver on one case: solved, and for a solved case its interior
    extrema, max |kappa| * chord and chord * integral kappa^2 ds."""
    if profile is None or not meets(profile, case):
        return {"solved": False}
    c = chord(case)
    peak = float(np.abs(profile.kappa).max())
    energy = float(np.sum(0.5 * (profile.kappa[1:] ** 2 + profile.kappa[:-1] ** 2) * np.diff(profile.s)))
    return {"solved": True, "extrema": interior_extrema(profile.kappa, EXTREMUM_TOLERANCE * max(peak, 1.0 / c)),
            "kappa_max": peak * c, "energy": energy * c}


def plotted_profile(profile: Profile, case: dict) -> list[list[float]]:
    """[s / chord, kappa * chord] at PROFILE_POINTS even steps of s, 5 significant digits."""
    c = chord(case)
    s = np.linspace(0.0, profile.s[-1], PROFILE_POINTS)
    kappa = np.interp(s, profile.s, profile.kappa)
    return [[float(f"{x:.5g}") for x in s / c], [float(f"{x:.5g}") for x in kappa * c]]


# ---------------------------------------------------------------- solvers

@dataclass(frozen=True)
class Solver:
    """One row: key, label, data set, where it is measured ("host" or "freecad"), and
    solve(case) -> Profile or None (refused)."""

    key: str
    label: str
    data: str
    where: str
    solve: Callable[[dict], Optional[Profile]]


def core_hermite_g2() -> Optional[Callable]:
    """freecad_euler.core's hermite_g2(ps, ts, ks, pe, te, ke, *, method) (branch g2), or
    None where the core has none."""
    try:
        from freecad_euler.core import hermite_g2
    except ImportError:
        return None
    return getattr(hermite_g2, "hermite_g2", hermite_g2) if isinstance(hermite_g2, ModuleType) else hermite_g2


def project_solvers() -> tuple[list[Solver], dict[str, str]]:
    """hermite_2d on the G1 data and hermite_g2 (if the core has it) on the G2 data, both
    methods; and the rows that are absent, with the reason."""
    solvers, absent = [], {}
    hermite_g2 = core_hermite_g2()

    def g1(method):
        def solve(case):
            try:
                return segment_profile(hermite_2d(case["ps"], case["ts"], case["pe"], case["te"],
                                                  method=method).segments)
            except EulerFilletError:
                return None
        return solve

    def g2(method):
        def solve(case):
            try:
                return segment_profile(hermite_g2(case["ps"], case["ts"], case["ks"], case["pe"], case["te"],
                                                  case["ke"], method=method).segments)
            except EulerFilletError:
                return None
        return solve

    for method, label in (("bezier", "Bézier"), ("bspline", "B-spline")):
        solvers.append(Solver(f"hermite_2d_{method}", f"this project: hermite_2d, Euler {label}", "G1", "host",
                              g1(method)))
        key = f"hermite_g2_{method}"
        if hermite_g2 is not None:
            solvers.append(Solver(key, f"this project: hermite_g2, Euler {label}", "G2", "host", g2(method)))
        else:
            absent[key] = f"this project: hermite_g2, Euler {label} -- freecad_euler.core has no hermite_g2 here"
    return solvers, absent


def clothoid_solvers() -> tuple[list[Solver], dict[str, str]]:
    """pyclothoids' G1Hermite (one clothoid) and SolveG2 (three clothoids), if installed."""
    module = pyclothoids_module()
    labels = {"clothoid_g1": "exact clothoid: pyclothoids G1Hermite",
              "clothoid_g2": "exact clothoids: pyclothoids SolveG2"}
    if module is None:
        return [], {k: f"{v} -- pyclothoids not installed" for k, v in labels.items()}

    def heading(v) -> float:
        return float(np.arctan2(v[1], v[0]))

    def g1(case):
        (x0, y0), (x1, y1) = case["ps"], case["pe"]
        try:
            return clothoid_profile([module.Clothoid.G1Hermite(x0, y0, heading(case["ts"]), x1, y1,
                                                               heading(case["te"]))])
        except (RuntimeError, ValueError):
            return None

    def g2(case):
        (x0, y0), (x1, y1) = case["ps"], case["pe"]
        try:
            pieces = module.SolveG2(x0, y0, heading(case["ts"]), case["ks"], x1, y1, heading(case["te"]), case["ke"])
        except (RuntimeError, ValueError):
            return None
        return clothoid_profile(pieces) if pieces else None

    return [Solver("clothoid_g1", labels["clothoid_g1"], "G1", "host", g1),
            Solver("clothoid_g2", labels["clothoid_g2"], "G2", "host", g2)], {}


FREECAD_ROWS = {"blendcurve_g1": "G1", "blendcurve_g2": "G2"}


def freecad_key(data: str, length: float) -> str:
    """Row key of BlendCurve on a data set with end derivatives length * chord."""
    return f"blendcurve_{data.lower()}" + ("" if length == DERIVATIVE_LENGTHS[0] else f"@{length:g}")


def freecad_label(data: str, length: float) -> str:
    label = f"FreeCAD Surface BlendCurve, {data}"
    return label if length == DERIVATIVE_LENGTHS[0] else f"{label}, end derivatives {length:g} · chord"


def freecad_solvers() -> tuple[list[Solver], dict[str, str], str]:
    """Surface::FeatureBlendCurve at G1 and G2 continuity, if this FreeCAD has it; and
    FreeCAD's version."""
    from freecad_euler.app.freecad_path import add_freecad

    add_freecad()
    import FreeCAD
    import Part
    from freecad_euler.app.edge_geometry import EdgeCurve

    version = ".".join(FreeCAD.Version()[:3])
    try:
        import Surface  # noqa: F401  (registers the Surface features)
    except ImportError:
        pass
    doc = FreeCAD.newDocument("BlendComparison")
    if "Surface::FeatureBlendCurve" not in doc.supportedTypes():
        FreeCAD.closeDocument(doc.Name)
        reason = f"FreeCAD {version} has no Surface::FeatureBlendCurve (FreeCAD >= 0.21)"
        return [], {k: f"{freecad_label(data, DERIVATIVE_LENGTHS[0])} -- {reason}"
                    for k, data in FREECAD_ROWS.items()}, version
    blend = doc.addObject("Surface::FeatureBlendCurve", "Blend")
    ends = doc.addObject("Part::Feature", "StartEdge"), doc.addObject("Part::Feature", "EndEdge")
    vector = FreeCAD.Vector
    for edge in ends:  # a shape to link to; each case replaces it
        edge.Shape = Part.LineSegment(vector(0, 0, 0), vector(1, 0, 0)).toShape()
    blend.StartEdge, blend.EndEdge = (ends[0], "Edge1"), (ends[1], "Edge1")
    blend.StartParameter, blend.EndParameter = 1.0, 0.0

    def end_edge(point, tangent, k, length, arriving):
        """A line (k = 0) or an arc of curvature k through point along tangent, ending there
        (arriving) or starting there; and the length of its first derivative."""
        p, t = vector(*point, 0.0), vector(*tangent, 0.0)
        if abs(k) * length < 1e-12:
            return (Part.LineSegment(p - t * length, p) if arriving else Part.LineSegment(p, p + t * length)), 1.0
        radius = 1.0 / abs(k)
        left = vector(-tangent[1], tangent[0], 0.0)
        circle = Part.Circle(p + left * (1.0 / k), vector(0, 0, 1 if k > 0 else -1), radius)
        u = circle.parameter(p)
        span = min(abs(k) * length, 1.0)
        return Part.ArcOfCircle(circle, u - span, u) if arriving else Part.ArcOfCircle(circle, u, u + span), radius

    def solver(continuity, length):
        def solve(case):
            c = chord(case)
            ks, ke = (case["ks"], case["ke"]) if continuity == 2 else (0.0, 0.0)
            start, start_rate = end_edge(case["ps"], case["ts"], ks, c, True)
            end, end_rate = end_edge(case["pe"], case["te"], ke, c, False)
            ends[0].Shape, ends[1].Shape = start.toShape(), end.toShape()
            blend.StartContinuity = blend.EndContinuity = continuity
            blend.StartSize, blend.EndSize = length * c / start_rate, length * c / end_rate
            doc.recompute()
            if not blend.isValid() or not blend.Shape.Edges:
                return None
            curve = EdgeCurve(blend.Shape.Edges[0])
            u = curve.parameters(SAMPLES)
            return derivative_profile([(u, *curve.derivatives(u))])
        return solve

    return [Solver(freecad_key(data, length), freecad_label(data, length), data, "freecad",
                   solver(1 if data == "G1" else 2, length))
            for length in DERIVATIVE_LENGTHS for data in FREECAD_ROWS.values()], {}, version


# ---------------------------------------------------------------- measuring

def run(solvers: Sequence[Solver], sets: dict[str, list[dict]], plotted: dict[str, list[int]]) -> dict[str, dict]:
    """Each solver's records on its data set, and its plotted profiles."""
    rows = {}
    for solver in solvers:
        records, profiles = [], {}
        for i, case in enumerate(sets[solver.data]):
            profile = solver.solve(case)
            records.append(measure(profile, case))
            if i in plotted[solver.data] and records[-1]["solved"]:
                profiles[str(i)] = plotted_profile(profile, case)
        rows[solver.key] = {"label": solver.label, "data": solver.data, "where": solver.where,
                            "cases": records, "profiles": profiles}
        print(f"blend comparison: {solver.label}: {sum(r['solved'] for r in records)} of {len(records)} solved")
    return rows


def plotted_cases(rows: dict[str, dict], sets: dict[str, list[dict]]) -> dict[str, list[int]]:
    """Per data set, the first PLOTTED_CASES cases that every measured row solves (the
    first cases, if no case is solved by all)."""
    out = {}
    for name, cases in sets.items():
        mine = [r for r in rows.values() if r["data"] == name]
        common = [i for i in range(len(cases)) if all(r["cases"][i]["solved"] for r in mine)]
        out[name] = (common or list(range(len(cases))))[:PLOTTED_CASES]
    return out


def host() -> None:
    """Data sets, this project's and pyclothoids' rows; FreeCAD's rows are kept if the data
    sets did not change."""
    sets = data_sets()
    previous = load() if DATA_FILE.is_file() else None
    project, absent = project_solvers()
    clothoids, missing = clothoid_solvers()
    absent.update(missing)
    everything = {s.data: list(range(len(sets[s.data]))) for s in project + clothoids}
    first = run(project + clothoids, sets, everything)
    plotted = plotted_cases(first, sets)
    for row in first.values():
        row["profiles"] = {k: v for k, v in row["profiles"].items() if int(k) in plotted[row["data"]]}
    versions = {"numpy (host)": np.__version__}
    if pyclothoids_module() is not None:
        versions["pyclothoids"] = metadata.version("pyclothoids")
    data = {"seed": SEED, "cases": sets, "plotted": plotted, "rows": first, "absent": absent, "versions": versions}
    kept = previous is not None and previous["cases"] == sets and previous["plotted"] == plotted
    if kept:
        data["rows"].update({k: v for k, v in previous["rows"].items() if v["where"] == "freecad"})
        data["absent"].update({k: v for k, v in previous["absent"].items() if k in FREECAD_ROWS})
        if "FreeCAD" in previous["versions"]:
            versions["FreeCAD"] = previous["versions"]["FreeCAD"]
    else:
        data["absent"].update({k: f"{freecad_label(d, DERIVATIVE_LENGTHS[0])} -- not measured: run "
                                  "`make report-blend` (FreeCAD 1.0 root)" for k, d in FREECAD_ROWS.items()})
    save(data)


def freecad() -> None:
    """FreeCAD's BlendCurve rows on the stored data sets."""
    data = load()
    solvers, absent, version = freecad_solvers()
    data["rows"] = {k: v for k, v in data["rows"].items() if v["where"] != "freecad"}
    rows = run(solvers, data["cases"], data["plotted"])
    for key, row in rows.items():
        if key not in ORDER:  # the sensitivity rows are not plotted
            row["profiles"] = {}
    data["rows"].update(rows)
    for key in FREECAD_ROWS:
        data["absent"].pop(key, None)
    data["absent"].update(absent)
    data["versions"]["FreeCAD"] = version
    save(data)


def load(path: Path = DATA_FILE) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def save(data: dict, path: Path = DATA_FILE) -> None:
    path.write_text(json.dumps(data, indent=None, separators=(",", ":"), ensure_ascii=False) + "\n", encoding="utf-8")
    print(f"blend comparison: wrote {path.relative_to(ROOT)}")


# ---------------------------------------------------------------- the report section

#: Row order in the tables: this project first, then the clothoids, then FreeCAD.
ORDER = ("hermite_2d_bezier", "hermite_2d_bspline", "hermite_g2_bezier", "hermite_g2_bspline", "clothoid_g1",
         "clothoid_g2", "blendcurve_g1", "blendcurve_g2")


def ordered(data: dict, name: str) -> list[tuple[str, dict]]:
    return [(k, data["rows"][k]) for k in ORDER if k in data["rows"] and data["rows"][k]["data"] == name]


def common_cases(data: dict, name: str) -> list[int]:
    """The cases of a data set that every present row solves."""
    rows = ordered(data, name)
    count = len(data["cases"][name])
    return [i for i in range(count) if rows and all(r["cases"][i]["solved"] for _, r in rows)]


def spread(values: Sequence[float]) -> str:
    """median (10th - 90th percentile)."""
    if not len(values):
        return "—"
    p10, p50, p90 = np.percentile(values, [10, 50, 90])
    return f"{p50:.3g} ({p10:.3g} – {p90:.3g})"


HEADER = ("| solver | solved | interior κ extrema: 0 / 1 / 2 / ≥ 3 | max \\|κ\\| · chord | ∫κ² ds · chord "
          "| on the {} cases all solve: max \\|κ\\| · chord, ∫κ² ds · chord |")


def table_row(row: dict, common: Sequence[int]) -> str:
    """A row's line: share solved, extrema shares, and the measures' spreads over its solved
    cases and over the common cases."""
    solved = [r for r in row["cases"] if r["solved"]]
    extrema = np.array([r["extrema"] for r in solved], dtype=int)
    shares = [np.mean(extrema == k) if len(extrema) else 0.0 for k in (0, 1, 2)]
    shares.append(np.mean(extrema >= 3) if len(extrema) else 0.0)
    both = [row["cases"][i] for i in common]
    return (f"| {row['label']} | {len(solved) / len(row['cases']):.1%} | "
            + " / ".join(f"{x:.0%}" for x in shares) + f" (max {extrema.max() if len(extrema) else '—'}) | "
            f"{spread([r['kappa_max'] for r in solved])} | {spread([r['energy'] for r in solved])} | "
            f"{spread([r['kappa_max'] for r in both])}; {spread([r['energy'] for r in both])} |")


def table(data: dict, name: str) -> list[str]:
    """One row per solver of a data set."""
    common = common_cases(data, name)
    return [HEADER.format(len(common)), "|---|---:|---|---:|---:|---:|"] + [
        table_row(row, common) for _, row in ordered(data, name)]


def sensitivity(data: dict) -> list[str]:
    """BlendCurve at each of DERIVATIVE_LENGTHS, per data set (the common cases: those of
    the main table)."""
    out = []
    for name in DATA_SETS:
        rows = [row for row in data["rows"].values() if row["where"] == "freecad" and row["data"] == name]
        if len(rows) > 1:
            common = common_cases(data, name)
            out += [f"*{name} data*", "", HEADER.format(len(common)), "|---|---:|---|---:|---:|---:|"] + [
                table_row(r, common) for r in rows] + [""]
    if not out:
        return []
    return ["**FreeCAD's BlendCurve against the length of its end derivatives** (StartSize / EndSize set so "
            f"that |B'(0)| = |B'(1)| = {', '.join(f'{x:g}' for x in DERIVATIVE_LENGTHS)} · chord; the first is the "
            "tables' above)", ""] + out


REFERENCE = {"G1": "clothoid_g1", "G2": "clothoid_g2"}


def reading(data: dict, name: str) -> list[str]:
    """Per row of a data set, in words: share solved, share with no more interior extrema than
    the exact clothoid solution ever has, and the median bending energy on the common cases
    against the exact clothoid's."""
    rows = ordered(data, name)
    common = common_cases(data, name)
    reference = data["rows"].get(REFERENCE[name])
    if reference is None or not common:
        return []
    base = np.median([reference["cases"][i]["energy"] for i in common])
    bound = max(r["extrema"] for r in reference["cases"] if r["solved"])
    out = []
    for key, row in rows:
        solved = [r for r in row["cases"] if r["solved"]]
        if key == REFERENCE[name] or not solved:
            continue
        energy = np.median([row["cases"][i]["energy"] for i in common])
        out.append(f"- {row['label']}: solves {len(solved) / len(row['cases']):.1%} of the cases; "
                   f"{np.mean([r['extrema'] <= bound for r in solved]):.0%} of those have at most {bound} interior "
                   f"curvature extrema (the exact clothoid solution's most); on the {len(common)} cases all solve, "
                   f"its median ∫κ² ds · chord is {energy / base:.3g}× the exact clothoid's.")
    return out + [""] if out else []


def section(data: dict) -> list[str]:
    """The section of docs/comparison.md, from the data file's contents."""
    present = [row["label"] for key in ORDER for row in [data["rows"].get(key)] if row]
    sets = data["cases"]
    versions = ", ".join(f"{k} {v}" for k, v in data["versions"].items())
    out = [
        "## Planar blends side by side: this project, exact clothoids, FreeCAD's BlendCurve",
        "",
        f"Generated by `make report` from `docs/{DATA_FILE.name}`, which `make report-blend` writes "
        "(`scripts/blend_comparison.py`: this project and pyclothoids on the host, FreeCAD's "
        "BlendCurve in the FreeCAD 1.0 root); do not edit by hand.",
        "",
        f"Data (seed {data['seed']}): {len(sets['G1'])} random planar G1 Hermite cases (P_S, P_E standard "
        "normal, T_S, T_E uniform on the circle) and "
        f"{len(sets['G2'])} G2 cases (the same, with end curvatures k = u / chord, u uniform in "
        f"[-{CURVATURE_RANGE:g}, {CURVATURE_RANGE:g}]). Every curve is sampled densely ({SAMPLES} samples "
        "per polynomial piece, clothoid or edge) and measured by the same functions: *solved* — "
        f"a curve was returned and meets the data (end points within {END_TOLERANCE:g} · chord, "
        f"tangents within {TANGENT_TOLERANCE:g} rad, G2: end curvatures within "
        f"{CURVATURE_TOLERANCE:g} / chord); *interior κ extrema* — sign changes of dκ/ds of the signed "
        f"curvature, counted once κ has moved back by more than {EXTREMUM_TOLERANCE:g} · max(max |κ|, 1 / chord) "
        "(the ends are never extrema), as the share of the solved cases with 0, 1, 2, ≥ 3; "
        "max |κ| · chord and ∫κ² ds · chord (trapezoid rule) as median (10th – 90th percentile) "
        "over the solved cases, and over the cases that every row of the table solves.",
        "",
        "FreeCAD's `Surface::FeatureBlendCurve` (FreeCAD ≥ 0.21) blends between two edges ending at the "
        "data — lines for G1, circular arcs of the data's curvature (a line where it is 0) for G2 — at "
        "StartContinuity = EndContinuity = 1 or 2: one Bézier curve (degree 3 / 5) whose end derivatives "
        "are the edges', scaled by StartSize / EndSize; both are set so that each end derivative is "
        f"{DERIVATIVE_LENGTHS[0]:g} · chord long. The exact clothoids are pyclothoids' `G1Hermite` "
        "(one clothoid) and `SolveG2` (three clothoids, G2solve3arc).",
        "",
        "Rows present: " + "; ".join(present) + ".",
    ]
    if data["absent"]:
        out.append("Rows absent: " + "; ".join(data["absent"][k] for k in ORDER if k in data["absent"]) + ".")
    out += ["", f"Measured with {versions}.", ""]
    for name in DATA_SETS:
        out += [f"**{name} data**", ""] + table(data, name) + [""] + reading(data, name)
    out += sensitivity(data)
    out += [f"![curvature of the blends]({PICTURE})", "",
            "Top: share solved, interior curvature extrema per solved case, and the median ∫κ² ds · chord "
            "on the cases that every row of its data set solves. Bottom: signed curvature κ · chord "
            "against s / chord of each row on the first cases every row solves."]
    return out


# ---------------------------------------------------------------- the picture

STYLE = {
    "hermite_2d_bezier": dict(color="#d0009a", linestyle="-"),
    "hermite_2d_bspline": dict(color="#1f77b4", linestyle="-."),
    "hermite_g2_bezier": dict(color="#d0009a", linestyle="-"),
    "hermite_g2_bspline": dict(color="#1f77b4", linestyle="-."),
    "clothoid_g1": dict(color="0.35", linestyle="--"),
    "clothoid_g2": dict(color="0.35", linestyle="--"),
    "blendcurve_g1": dict(color="#ff7f0e", linestyle=":"),
    "blendcurve_g2": dict(color="#ff7f0e", linestyle=":"),
}


def plot(data: dict, path: Path) -> None:
    """Bars of the measures (top) and curvature profiles of the plotted cases (bottom)."""
    import matplotlib.pyplot as plt

    profile_panels = [(name, i) for name in DATA_SETS for i in data["plotted"][name]]
    columns = max(3, len(profile_panels))
    fig, axes = plt.subplots(2, columns, figsize=(4.6 * columns, 9.0))
    rows = [(key, row) for name in DATA_SETS for key, row in ordered(data, name)]
    labels = [f"{row['data']}: {row['label'].replace('this project: ', '')}" for _, row in rows]
    y = np.arange(len(rows))[::-1]
    colors = [STYLE[key]["color"] for key, _ in rows]
    share = [np.mean([r["solved"] for r in row["cases"]]) for _, row in rows]
    ax = axes[0, 0]
    ax.barh(y, share, color=colors)
    ax.set_yticks(y, labels, fontsize=8)
    ax.set_xlim(0, 1)
    ax.set_title("share solved", fontsize=10)
    ax = axes[0, 1]
    left = np.zeros(len(rows))
    for k, shade in zip(range(4), ("#2ca02c", "#bcbd22", "#ff7f0e", "#d62728")):
        part = []
        for _, row in rows:
            ext = np.array([r["extrema"] for r in row["cases"] if r["solved"]], dtype=int)
            part.append(np.mean(ext == k if k < 3 else ext >= 3) if len(ext) else 0.0)
        ax.barh(y, part, left=left, color=shade, label=f"{k} extrema" if k < 3 else "≥ 3 extrema")
        left += part
    ax.set_yticks(y, [""] * len(rows))
    ax.set_xlim(0, 1)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.06), ncol=4, frameon=False)
    ax.set_title("interior curvature extrema (share of solved)", fontsize=10)
    ax = axes[0, 2]
    medians = []
    for key, row in rows:
        common = common_cases(data, row["data"])
        medians.append(np.median([row["cases"][i]["energy"] for i in common]) if common else 0.0)
    ax.barh(y, medians, color=colors)
    ax.set_yticks(y, [""] * len(rows))
    ax.set_xscale("log")
    ax.set_title("median ∫κ² ds · chord, cases all solve", fontsize=10)
    for ax in axes[0, 3:]:
        ax.axis("off")
    for ax, (name, i) in zip(axes[1], profile_panels):
        for key, row in ordered(data, name):
            if str(i) in row["profiles"]:
                s, kappa = row["profiles"][str(i)]
                ax.plot(s, kappa, label=row["label"].replace("this project: ", ""), linewidth=1.5, **STYLE[key])
        ax.set_title(f"{name} case {i}", fontsize=10)
        ax.set_xlabel("s / chord")
        ax.set_ylabel("κ · chord")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    for ax in axes[1, len(profile_panels):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: Sequence[str]) -> int:
    steps = {"host": host, "freecad": freecad}
    if len(argv) != 1 or argv[0] not in steps:
        print(f"usage: {Path(__file__).name} host|freecad", file=sys.stderr)
        return 2
    steps[argv[0]]()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
