"""Bézier / B-spline evaluation, derivatives, curvature and arc length."""
import numpy as np
import pytest

from freecad_euler.core import (
    Segment,
    bernstein_basis,
    bezier_derivative,
    bezier_points,
    bspline_basis,
    bspline_derivatives,
    bspline_points,
    clamp_uniform,
    curvature,
    euler_polygon,
    insert_knot,
    uniform_knots,
)
from freecad_euler.core.curves.bezier import bernstein_product, split_bezier

rng = np.random.default_rng(7)


def de_casteljau(poles, t):
    pts = np.array(poles, dtype=float)
    while len(pts) > 1:
        pts = (1 - t) * pts[:-1] + t * pts[1:]
    return pts[0]


def test_bezier_points_match_de_casteljau():
    poles = rng.normal(size=(7, 3))
    t = np.linspace(0, 1, 11)
    expected = np.array([de_casteljau(poles, x) for x in t])
    assert np.allclose(bezier_points(poles, t), expected, atol=1e-14)


def test_bernstein_basis_is_a_partition_of_unity():
    assert np.allclose(bernstein_basis(9, np.linspace(0, 1, 17)).sum(axis=1), 1.0)


def test_bezier_derivative_matches_finite_differences():
    poles = rng.normal(size=(6, 2))
    h = 1e-6
    t = np.array([0.2, 0.5, 0.9])
    fd = (bezier_points(poles, t + h) - bezier_points(poles, t - h)) / (2 * h)
    assert np.allclose(bezier_points(bezier_derivative(poles), t), fd, atol=1e-7)


def test_bernstein_product_and_subdivision():
    a, b = rng.normal(size=4), rng.normal(size=6)
    t = np.linspace(0, 1, 9)
    value = lambda c: bernstein_basis(len(c) - 1, t) @ c
    assert np.allclose(value(bernstein_product(a, b)), value(a) * value(b), atol=1e-13)
    left, right = split_bezier(a, 0.5)
    assert np.allclose(value(left), bernstein_basis(3, t / 2) @ a)
    assert np.allclose(value(right), bernstein_basis(3, 0.5 + t / 2) @ a)


def test_bspline_basis_partition_of_unity_and_clamped_equals_uniform():
    poles = rng.normal(size=(9, 2))
    knots = uniform_knots(9)
    t = np.linspace(3, 9, 25)
    assert np.allclose(bspline_basis(knots, 3, t).sum(axis=1), 1.0)
    clamped, cknots = clamp_uniform(poles)
    assert cknots.tolist() == [0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 6, 6, 6]
    assert len(clamped) == 9
    assert np.abs(bspline_points(poles, knots, 3, t) - bspline_points(clamped, cknots, 3, t - 3)).max() < 1e-14
    # a clamped curve interpolates its end poles
    assert np.allclose(bspline_points(clamped, cknots, 3, [0.0, 6.0]), clamped[[0, -1]])


def test_knot_insertion_keeps_the_curve():
    poles = rng.normal(size=(7, 3))
    knots = uniform_knots(7)
    new_poles, new_knots = insert_knot(poles, knots, 3, 4.5)
    t = np.linspace(3, 7, 13)
    assert np.abs(bspline_points(poles, knots, 3, t) - bspline_points(new_poles, new_knots, 3, t)).max() < 1e-14


def test_uniform_cubic_end_formulas_eq7():
    p = rng.normal(size=(6, 2))
    pt, d1, d2 = bspline_derivatives(p, uniform_knots(6), 3, [3.0], 2)
    assert np.allclose(pt[0], (p[0] + 4 * p[1] + p[2]) / 6)
    assert np.allclose(d1[0], (p[2] - p[0]) / 2)
    assert np.allclose(d2[0], p[0] - 2 * p[1] + p[2])
    _, e1, _ = bspline_derivatives(p, uniform_knots(6), 3, [6.0], 2)
    assert np.allclose(e1[0], (p[5] - p[3]) / 2)  # eq. 10


def test_curvature_of_circle_signed_and_unsigned():
    t = np.linspace(0, 2 * np.pi, 7)
    r = 2.5
    d1 = np.c_[-r * np.sin(t), r * np.cos(t)]
    d2 = np.c_[-r * np.cos(t), -r * np.sin(t)]
    assert np.allclose(curvature(d1, d2), 1 / r)
    assert np.allclose(curvature(d1[:, ::-1], d2[:, ::-1]), -1 / r)
    assert np.allclose(curvature(np.c_[d1, 0 * t], np.c_[d2, 0 * t]), 1 / r)


def test_arc_length_of_a_line_a_parabola_and_a_bspline():
    line = Segment("line", 1, np.array([[0.0, 0.0], [3.0, 4.0]]))
    assert line.length() == pytest.approx(5.0, rel=1e-14)
    # length of the parabola y = x^2 on [0,1] as a quadratic Bézier
    par = Segment("bezier", 2, np.array([[0, 0], [0.5, 0], [1, 1]], dtype=float))
    exact = (2 * np.sqrt(5) + np.arcsinh(2)) / 4
    assert par.length() == pytest.approx(exact, rel=1e-13)
    # the same parabola as a clamped B-spline with an inserted knot
    poles, knots = insert_knot(par.poles, np.array([0, 0, 0, 1, 1, 1.0]), 2, 0.3)
    spline = Segment("bspline", 2, poles, knots)
    assert spline.length() == pytest.approx(exact, rel=1e-13)


def test_euler_polygon_definition_1_1():
    poly = euler_polygon(8, np.radians(3.0), theta1=np.radians(2.0), edge=1.5, start=(1, 2), direction=(0, 3))
    edges = np.diff(poly, axis=0)
    assert np.allclose(np.linalg.norm(edges, axis=1), 1.5, rtol=0, atol=1e-14)
    turn = np.diff(np.unwrap(np.arctan2(edges[:, 1], edges[:, 0])))
    assert np.allclose(turn, np.radians(2.0) + np.radians(3.0) * np.arange(7), atol=1e-13)
    assert np.allclose(poly[0], (1, 2)) and np.allclose(edges[0], (0, 1.5))
