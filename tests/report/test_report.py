"""The comparison report's numbers against the closed forms, and docs/comparison.md against the code.

The generated text is compared with what the code writes now number by number: printed
figures may differ in their last digit where the arithmetic differs by rounding between
machines (numpy's kernels with and without AVX-512), so each number is compared to within
one unit of its last printed digit, everything else exactly -- a stale record (a changed
figure, row or word) still fails."""
import importlib.util

import numpy as np
import pytest

from freecad_euler.core import BEZIER, BSPLINE, critical_angle, fresnel, max_curvature_unit
from freecad_euler.report.measures import compare_corner
from freecad_euler.report.measures import LARGER_N, REPORT_ANGLES, comparison
from rounding import same_up_to_rounding


@pytest.fixture(scope="module")
def report(repo_root):
    spec = importlib.util.spec_from_file_location("report", repo_root / "scripts" / "report.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("angle", [15.0, 60.0, 90.0, 144.0, 165.0])
def test_rows_match_the_closed_forms(angle):
    alpha = np.radians(angle)
    arc, clothoid, bez, bez_n, bsp, bsp_n = compare_corner(alpha, 1.0)
    assert np.isclose(arc.measures.kappa_max, np.tan(alpha / 2), rtol=1e-14)
    assert np.isclose(arc.measures.length, alpha / np.tan(alpha / 2), rtol=1e-14)
    t1 = np.sqrt(alpha / np.pi)
    c, s = fresnel(t1)
    scale = 1.0 / (c + s * np.tan(alpha / 2))
    assert np.isclose(clothoid.measures.kappa_max, np.sqrt(np.pi * alpha) / scale, rtol=1e-14)
    assert np.isclose(clothoid.measures.length, 2 * scale * t1, rtol=1e-14)
    for row, method in ((bez, BEZIER), (bez_n, BEZIER), (bsp, BSPLINE), (bsp_n, BSPLINE)):
        assert np.isclose(row.measures.kappa_max, row.closed_form_kappa, rtol=1e-12)
        assert row.measures.extrema == 1 and row.measures.is_g2
        assert alpha <= critical_angle(row.polygon_size, method)
    for row, method in ((bez, BEZIER), (bsp, BSPLINE)):
        assert row.polygon_size == 4 or alpha > critical_angle(row.polygon_size - 1, method)
    assert bez_n.polygon_size == bsp_n.polygon_size == LARGER_N
    # kappa_max of the unit-edge half over the edge: the same closed form as the core's.
    edge = bez.segments[0].poles[1] - bez.segments[0].poles[0]
    assert np.isclose(bez.closed_form_kappa, max_curvature_unit(alpha, bez.polygon_size, BEZIER)[()] / np.linalg.norm(edge))


def test_the_polynomial_curves_approach_the_clothoid():
    rows = compare_corner(np.radians(120.0), 1.0)
    ref = rows[1].measures.kappa_max
    assert abs(rows[3].measures.kappa_max / ref - 1) < abs(rows[2].measures.kappa_max / ref - 1)
    assert abs(rows[5].measures.kappa_max / ref - 1) < abs(rows[4].measures.kappa_max / ref - 1)
    assert rows[0].measures.kappa_max < min(r.measures.kappa_max for r in rows[1:])


def test_the_rounding_tolerant_comparison():
    assert same_up_to_rounding("a 1.2345 b 7 c", "a 1.2346 b 7 c")
    assert not same_up_to_rounding("a 1.2345 b", "a 1.2347 b")
    assert not same_up_to_rounding("a 1.2345 b", "a 1.2345 c")
    assert same_up_to_rounding("x 1.5e-07 y", "x 1.4e-07 y") and not same_up_to_rounding("x 1.5e-07", "x 1.7e-07")


def test_the_committed_report_is_what_the_code_writes(report, repo_root):
    text = report.markdown(comparison(REPORT_ANGLES)) + "\n"
    committed = (repo_root / "docs" / "comparison.md").read_text(encoding="utf-8")
    assert same_up_to_rounding(committed, text), "docs/comparison.md is stale: run `make report`"
    assert f"| circular arc (G1) | — | {report.num(1.0)} | {report.num(np.pi / 2)} |" in text
    for name in (report.CURVATURE_PNG, report.RATIOS_PNG, report.SHAPES_PNG):
        assert f"]({name})" in text and (repo_root / "docs" / name).is_file()


# ---- the planar blends side by side (scripts/blend_comparison.py, docs/comparison_blend.json)

@pytest.fixture(scope="module")
def blends(report):
    return report.blend_comparison


@pytest.fixture(scope="module")
def blend_data(blends):
    return blends.load()


def test_the_blend_section_is_what_the_code_writes_from_the_data_file(blends, blend_data, repo_root):
    section = "\n".join(blends.section(blend_data)) + "\n"
    committed = (repo_root / "docs" / "comparison.md").read_text(encoding="utf-8")
    assert committed.endswith("\n" + section), "docs/comparison.md's blend section is stale: run `make report`"
    assert f"]({blends.PICTURE})" in section and (repo_root / "docs" / blends.PICTURE).is_file()
    present = [row["label"] for row in blend_data["rows"].values()]
    assert "Rows present: " + "; ".join(
        blend_data["rows"][k]["label"] for k in blends.ORDER if k in blend_data["rows"]) + "." in section
    for label in present:
        assert f"| {label} | " in section
    for reason in blend_data["absent"].values():
        assert reason in section


def test_the_blend_data_sets_are_the_seeded_ones(blends, blend_data):
    assert blend_data["seed"] == blends.SEED
    seeded = blends.data_sets()  # the same draws; cos / sin may differ in the last bit between libms
    assert blend_data["cases"].keys() == seeded.keys()
    for name, cases in seeded.items():
        assert len(blend_data["cases"][name]) == len(cases) == blends.CASES
        for stored, case in zip(blend_data["cases"][name], cases):
            assert stored.keys() == case.keys()
            assert all(np.allclose(stored[k], case[k], rtol=1e-14, atol=0.0) for k in case)


def test_the_blend_rows_are_sane(blends, blend_data):
    rows = blend_data["rows"]
    assert {"hermite_2d_bezier", "hermite_2d_bspline"} <= set(rows)
    for key, row in rows.items():
        cases = blend_data["cases"][row["data"]]
        assert len(row["cases"]) == len(cases)
        solved = [r for r in row["cases"] if r["solved"]]
        share = len(solved) / len(cases)
        assert 0.0 <= share <= 1.0
        for r in solved:
            assert isinstance(r["extrema"], int) and r["extrema"] >= 0
            assert r["kappa_max"] >= 0.0 and r["energy"] >= 0.0
            assert r["energy"] <= r["kappa_max"] ** 2 * 1e3  # length / chord below 1000
        assert set(row["profiles"]) <= {str(i) for i in blend_data["plotted"][row["data"]]}
        assert key not in blend_data["absent"]
    # a G1 blend has at most one interior curvature extremum (a single Euler spiral: none;
    # two pieces joined G2: one), a G2 blend at most two (both proved by the solver)
    for key, most in (("hermite_2d_bezier", 1), ("hermite_2d_bspline", 1), ("hermite_g2_bezier", 2),
                      ("hermite_g2_bspline", 2)):
        if key in rows:
            assert all(r["extrema"] <= most for r in rows[key]["cases"] if r["solved"])
            assert 0 < sum(r["solved"] for r in rows[key]["cases"])
    if "clothoid_g1" in rows:  # one clothoid solves every G1 pair, its curvature is linear
        assert all(r["solved"] and r["extrema"] == 0 for r in rows["clothoid_g1"]["cases"])
    if "clothoid_g2" in rows:  # three linear-curvature pieces: at most two interior extrema
        assert all(r["extrema"] <= 2 for r in rows["clothoid_g2"]["cases"] if r["solved"])
    for key in ("blendcurve_g1", "blendcurve_g2", "clothoid_g1", "clothoid_g2", "hermite_g2_bezier",
                "hermite_g2_bspline"):
        assert (key in rows) != (key in blend_data["absent"])


def test_the_g2_rows_are_there_when_the_core_has_hermite_g2(blends, blend_data):
    has = blends.core_hermite_g2() is not None
    for key in ("hermite_g2_bezier", "hermite_g2_bspline"):
        assert (key in blend_data["rows"]) == has, (
            "docs/comparison_blend.json is stale: run `/usr/bin/python3 scripts/blend_comparison.py host` "
            "(or `make report-blend`), then `make report`")


@pytest.mark.parametrize("method", ["bezier", "bspline"])
@pytest.mark.parametrize("solver_key, data, count", [("hermite_2d", "G1", 12), ("hermite_g2", "G2", 6)])
def test_the_project_rows_are_what_the_solvers_give_now(blends, blend_data, method, solver_key, data, count):
    """The first cases of each project row measured again: the same solved share and
    extremum counts, kappa_max and energy to 1e-6 (a solver's answer differs between
    machines by rounding only: the fairness order and the margins of its tests)."""
    solvers = {s.key: s for s in blends.project_solvers()[0]}
    solver = solvers[f"{solver_key}_{method}"]
    cases = blend_data["cases"][data][:count]
    stored = blend_data["rows"][solver.key]["cases"][:count]
    for case, record in zip(cases, stored):
        now = blends.measure(solver.solve(case), case)
        assert now["solved"] == record["solved"], "docs/comparison_blend.json is stale: run `make report-blend`"
        if now["solved"]:
            assert now["extrema"] == record["extrema"]
            assert np.isclose(now["kappa_max"], record["kappa_max"], rtol=1e-6)
            assert np.isclose(now["energy"], record["energy"], rtol=1e-6)


def test_the_extremum_counter(blends):
    s = np.linspace(0.0, 3.0 * np.pi, 3001)
    assert blends.interior_extrema(np.sin(s), 1e-6) == 3
    assert blends.interior_extrema(np.sin(s)[:1500], 1e-6) == 1
    ramp = np.linspace(-1.0, 1.0, 3001)
    wiggle = 1e-9 * np.random.default_rng(0).standard_normal(ramp.size)
    assert blends.interior_extrema(ramp + wiggle, 1e-6) == 0
    assert blends.interior_extrema(np.concatenate([np.full(50, -1.0), ramp, np.ones(50)]), 1e-6) == 0
    assert blends.interior_extrema(np.full(10, 2.0), 1e-6) == 0
    assert blends.interior_extrema(np.abs(ramp), 1e-6) == 1
    # ten periods of a wiggle: below the tolerance nothing, above it 20 extrema
    wave = np.sin(np.linspace(0.0, 20.0 * np.pi, 3001))
    assert blends.interior_extrema(4e-7 * wave, 1e-6) == 0
    assert blends.interior_extrema(1e-5 * wave, 1e-6) == 20
    assert blends.interior_extrema(np.r_[ramp, 1.0 - 1e-5, 2.0], 1e-6) == 2


def test_the_measures_of_a_sampled_curve(blends):
    from freecad_euler.core import Segment
    from freecad_euler.report.measures import bending_energy, max_curvature

    poles = np.array([[0.0, 0.0], [0.3, 0.4], [0.9, -0.2], [1.0, 0.0]])
    segment = Segment("bezier", 3, poles)
    profile = blends.segment_profile([segment])
    assert np.isclose(profile.s[-1], segment.length(), rtol=1e-6)
    ts, te = poles[1] - poles[0], poles[3] - poles[2]
    case = dict(ps=[0.0, 0.0], ts=(ts / np.linalg.norm(ts)).tolist(), pe=[1.0, 0.0],
                te=(te / np.linalg.norm(te)).tolist())
    record = blends.measure(profile, case)
    assert record["solved"]
    assert np.isclose(record["kappa_max"], max_curvature([segment]), rtol=1e-4)
    assert np.isclose(record["energy"], bending_energy([segment]), rtol=1e-5)
    assert record["extrema"] == curvature_extrema_of(segment)
    off = dict(case, pe=[1.0, 1e-3])
    assert blends.measure(profile, off) == {"solved": False}
    assert blends.measure(profile, dict(case, ks=profile.kappa[0], ke=profile.kappa[-1] + 1e-3))["solved"] is False
    assert blends.measure(None, case) == {"solved": False}


def curvature_extrema_of(segment) -> int:
    """The core's count of strict curvature extrema (unsigned curvature, sign-free samples)."""
    from freecad_euler.report.measures import curvature_extrema

    return curvature_extrema([segment])


def test_the_g2_rows_appear_with_a_core_hermite_g2(blends, blend_data, monkeypatch):
    """With a hermite_g2 in the core (branch g2) its two rows are measured on the G2 data: here a
    stand-in that ignores the curvatures (hermite_2d), so it meets no G2 case with k != 0."""
    from freecad_euler.core import hermite_2d

    calls = []

    def stand_in(ps, ts, ks, pe, te, ke, *, method):
        calls.append(method)
        return hermite_2d(ps, ts, pe, te, method=method)

    monkeypatch.setattr(blends, "core_hermite_g2", lambda: stand_in)
    solvers, absent = blends.project_solvers()
    g2 = [s for s in solvers if s.data == "G2"]
    assert [s.key for s in g2] == ["hermite_g2_bezier", "hermite_g2_bspline"] and not absent
    cases = blend_data["cases"]["G2"][:20]
    rows = blends.run(g2, {"G2": cases}, {"G2": [0]})
    assert calls == ["bezier"] * 20 + ["bspline"] * 20
    assert all(not r["solved"] for row in rows.values() for r in row["cases"])
    g1_rows = {k: v for k, v in blend_data["rows"].items() if v["data"] == "G1"}
    data = dict(blend_data, rows=dict(g1_rows, **rows), absent={}, cases=dict(blend_data["cases"], G2=cases))
    text = "\n".join(blends.section(data))
    assert "| this project: hermite_g2, Euler Bézier | 0.0% |" in text
    assert "| this project: hermite_g2, Euler B-spline | 0.0% |" in text
