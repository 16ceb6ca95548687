"""The round swept along lines, arcs and fitted curves: exact where the docstring of ``sweep``
says so (eqs. 33-34), within the fit's stated error elsewhere, and G2 to the wall and to the cap."""
import math

import numpy as np
import pytest

from freecad_euler.core import BEZIER, BSPLINE
from freecad_euler.core.surfaces.normal_fit import fit_normal, unit_normal_derivatives
from freecad_euler.core.surfaces.outline import EdgeKind
from freecad_euler.core.surfaces.pad import FIT_TOLERANCE, rounded_pad
from freecad_euler.core.surfaces.section import round_section
from freecad_euler.core.surfaces.splines import basis_derivatives
from freecad_euler.core.surfaces.sweep import edge_sweep, round_patch, wall_patch
from surface_checks import exact_round_points, normal_and_form, normal_curvature, rounded_rectangle, stadium

GRID = np.linspace(0.0, 1.0, 13)


def grid(patch):
    (ulo, uhi), (slo, shi) = patch.domain
    u, s = np.meshgrid(ulo + (uhi - ulo) * GRID, slo + (shi - slo) * GRID, indexing="ij")
    return u.ravel(), s.ravel()


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
@pytest.mark.parametrize("outer", [True, False])
def test_line_and_arc_rounds_are_exact(method, outer):
    """Along lines (extrusions) and arcs (surfaces of revolution), convex and concave, the
    patch is the exact round S = P + d N + z z to rounding."""
    loop = stadium(outer=outer)
    section = round_section(method, 2.0, 1.5)
    for edge in loop.edges:
        patch = round_patch(edge_sweep(edge, 1e-9), section, 10.0, 1.0)
        u, s = grid(patch)
        exact = exact_round_points(edge, section, 10.0, 1.0, u, s)
        assert np.abs(patch.points(u, s) - exact).max() < 1e-12 * 40
        assert (patch.weights is not None) == (edge.kind == EdgeKind.ARC)


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
def test_curved_rounds_are_within_the_fit(method):
    loop = rounded_rectangle(method)
    section = round_section(method, 2.0, 2.0)
    tolerance = FIT_TOLERANCE * loop.size / section.across
    curved = [e for e in loop.edges if e.kind == EdgeKind.CURVE]
    assert len(curved) == (8 if method is BEZIER else 4)
    for edge in curved:
        sweep = edge_sweep(edge, tolerance)
        assert 0.0 < sweep.error <= tolerance
        patch = round_patch(sweep, section, 10.0, 1.0)
        u, s = grid(patch)
        gap = np.abs(patch.points(u, s) - exact_round_points(edge, section, 10.0, 1.0, u, s)).max()
        assert gap <= section.across * sweep.error * (1 + 1e-6) + 1e-12
        assert gap <= FIT_TOLERANCE * loop.size


def test_fitted_normal_matches_at_the_ends_to_second_order():
    edge = next(e for e in rounded_rectangle(BSPLINE).edges if e.kind == EdgeKind.CURVE)
    fit = fit_normal(edge.curve, 1e-8)
    lo, hi = edge.curve.domain
    ends = np.array([lo, hi])
    exact = unit_normal_derivatives(edge.curve, ends)
    fitted = fit.normal.derivatives(ends, 2)
    for k in range(3):
        np.testing.assert_allclose(fitted[k], exact[k], atol=1e-10 * max(1.0, np.abs(exact[k]).max()))
    probe = np.linspace(lo, hi, 1001)          # not the fit's own check points
    assert np.linalg.norm(fit.normal.points(probe) - unit_normal_derivatives(edge.curve, probe)[0], axis=1).max() <= 1e-8
    assert np.abs(fit.curve.points(probe) - edge.curve.points(probe)).max() < 1e-12  # P exact on the new knots


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_round_is_g2_to_wall_and_cap(method, sense):
    """At the wall end the round's normal and second fundamental form are the wall's; at the
    cap end the normal is +-z and every normal curvature is 0, on every edge kind."""
    corner = 10.0 if sense > 0 else 0.0
    section = round_section(method, 2.0, 1.4)
    edges = list(rounded_rectangle(method).edges) + list(stadium(center=(5.0, 15.0)).edges)
    for edge in edges:
        sweep = edge_sweep(edge, 1e-6)
        patch = round_patch(sweep, section, corner, sense)
        wall = wall_patch(sweep, 3.0, 7.0)
        (ulo, uhi), (slo, shi) = patch.domain
        u = np.linspace(ulo, uhi, 9)
        n, d, first, second = normal_and_form(patch, u, np.full_like(u, slo))
        wn, wd, wfirst, wsecond = normal_and_form(wall, u, np.full_like(u, 5.0))
        assert np.abs(np.cross(n, wn)).max() < 1e-12
        second = [x * np.sign(np.sum(n * wn, axis=1)) for x in second]     # the wall's side of the normal
        for a, b in ((1.0, 0.0), (0.0, 1.0), (1.0, 1.0), (0.3, -2.0)):
            along_round = normal_curvature(first, second, a, b * np.sqrt(first[0] / first[2]))
            along_wall = normal_curvature(wfirst, wsecond, a, b * np.sqrt(wfirst[0] / wfirst[2]))
            assert np.abs(along_round - along_wall).max() < 1e-10 * (1 + np.abs(along_wall).max())
        n, d, first, second = normal_and_form(patch, u, np.full_like(u, shi))
        assert np.abs(n[:, :2]).max() < 1e-13 and np.all(np.abs(d["S"][:, 2] - corner) < 1e-13)
        assert max(np.abs(x).max() for x in second) < 1e-10


def test_rows_of_one_edge_share_the_knots_and_the_rounds_meet_at_seams():
    pad = rounded_pad([rounded_rectangle(BEZIER)], 10.0, top=2.0, bottom=(1.0, 1.2), method=BEZIER)
    rounds = pad.top.rounds[0]
    for left, right in zip(rounds, rounds[1:] + rounds[:1]):
        (_, uhi), _ = left.domain
        (ulo, _), _ = right.domain
        s = np.linspace(*left.domain[1], 7)
        assert np.abs(left.points(np.full(7, uhi), s) - right.points(np.full(7, ulo), s)).max() < 1e-12


def test_basis_sums_to_one():
    section = round_section(BEZIER, 1.0, 1.5)
    t = np.linspace(*section.curve.domain, 17)
    basis = basis_derivatives(section.curve.knots, section.curve.degree, t, 1)
    assert np.abs(basis[0].sum(axis=1) - 1.0).max() < 1e-14 and np.abs(basis[1].sum(axis=1)).max() < 1e-12
    assert basis[0].min() >= 0.0
    assert section.curve.domain[0] == 0.0 and section.curve.domain[1] > 1.0   # two halves, the second rescaled (C1)


def test_congruent_edges_share_one_fit():
    """A rotated and moved copy of a curve takes the cached fit, moved: the same error bound,
    its own exact end derivatives, its own points on the refined knots."""
    from freecad_euler.core.surfaces.splines import Spline

    edge = next(e for e in rounded_rectangle(BEZIER).edges if e.kind == EdgeKind.CURVE)
    angle = 0.7
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    moved = Spline(edge.curve.degree, edge.curve.knots + 3.0, edge.curve.poles @ rotation.T + [5.0, -2.0])
    cache = {}
    first = fit_normal(edge.curve, 1e-7, cache)
    second = fit_normal(moved, 1e-7, cache)
    assert len(cache) == 1
    lo, hi = moved.domain
    probe = np.linspace(lo, hi, 501)
    exact = unit_normal_derivatives(moved, probe)[0]
    own = np.linalg.norm(first.normal.points(probe - 3.0) - unit_normal_derivatives(edge.curve, probe - 3.0)[0], axis=1)
    assert np.linalg.norm(second.normal.points(probe) - exact, axis=1).max() <= own.max() * (1 + 1e-6) + 1e-14
    assert own.max() <= 1e-7
    assert np.abs(second.curve.points(probe) - moved.points(probe)).max() < 1e-12
    ends = np.array([lo, hi])
    for k, (fitted, wanted) in enumerate(zip(second.normal.derivatives(ends, 2), unit_normal_derivatives(moved, ends))):
        np.testing.assert_allclose(fitted, wanted, atol=1e-11 * max(1.0, np.abs(wanted).max()))
