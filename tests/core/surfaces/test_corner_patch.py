"""The box-corner patch: regular, G2 to the three rounds (the 2-jet of the extrusions across its
outer sides), G2 between its quads (normals and normal curvatures equal along the mirror curves),
exactly homogeneous in the setback, and refused for sections it is not made for."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from freecad_euler.core import BEZIER, BSPLINE
from freecad_euler.core.errors import InputError
from freecad_euler.core.surfaces.corner_patch import box_corner
from freecad_euler.core.surfaces.dihedral import dihedral_section


def corner(method, s=3.0):
    return box_corner(dihedral_section(method, math.pi / 2, s))


def frame(patch, u, w):
    """Points, unit normals and the second fundamental form's matrix in the basis (S_u, S_w)."""
    d = patch.derivatives(u, w)
    normal = np.cross(d["Su"], d["Ss"])
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    return d, normal


def normal_curvature(d, normal, direction):
    """kappa_n of the surface in the 3D tangent direction (one per row)."""
    su, sw = d["Su"], d["Ss"]
    out = []
    for k in range(len(su)):
        first = np.array([[su[k] @ su[k], su[k] @ sw[k]], [su[k] @ sw[k], sw[k] @ sw[k]]])
        second = np.array([[d["Suu"][k] @ normal[k], d["Sus"][k] @ normal[k]],
                           [d["Sus"][k] @ normal[k], d["Sss"][k] @ normal[k]]])
        a = np.linalg.solve(first, np.array([direction[k] @ su[k], direction[k] @ sw[k]]))
        out.append(float(a @ second @ a) / float(a @ first @ a))
    return np.array(out)


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
def test_quads_are_regular_and_g1_along_the_mirror(method):
    patch = corner(method)
    assert patch.residual < 1e-12
    for quad in patch.quads:
        (u0, u1), (w0, w1) = quad.domain
        grid = np.linspace(0.0, 1.0, 25)
        d = quad.derivatives(u0 + (u1 - u0) * grid, w0 + (w1 - w0) * grid, grid=True)
        normal = np.cross(d["Su"], d["Ss"])
        assert np.linalg.norm(normal, axis=1).min() > 1e-3 * np.linalg.norm(normal, axis=1).max()
        assert (normal @ np.ones(3)).max() < 0.0             # one orientation: towards the vertex
    assert 0.0 < patch.removed < patch.setback ** 3


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
def test_g2_to_the_rounds(method):
    """Across w = 0 (the x-round's end, in x = s) the quad has the extrusion's 2-jet: S_w and S_ww
    along x, S_uw = 0; across u = 0 likewise along y."""
    quad = corner(method).quads[0]
    (u0, u1), (w0, w1) = quad.domain
    t = np.linspace(0.0, 1.0, 11)
    along_x = quad.derivatives(u0 + (u1 - u0) * t, np.full(11, w0))
    along_y = quad.derivatives(np.full(11, u0), w0 + (w1 - w0) * t)
    assert np.abs(along_x["S"][:, 0] - 3.0).max() < 1e-14 and np.abs(along_y["S"][:, 1] - 3.0).max() < 1e-14
    for d, key, axis in ((along_x, "Ss", 0), (along_x, "Sss", 0), (along_y, "Su", 1), (along_y, "Suu", 1)):
        off = np.delete(d[key], axis, axis=1)
        assert np.abs(off).max() < 1e-12 * max(1.0, np.abs(d[key]).max())
    assert np.abs(along_x["Sus"]).max() < 1e-11 and np.abs(along_y["Sus"]).max() < 1e-11


@pytest.mark.parametrize("method", [BEZIER, BSPLINE])
def test_g2_between_the_quads(method):
    """Along gamma (u = 1 of the first quad, in y = z) the neighbouring quad has the same points,
    normals and normal curvatures, across and along the curve."""
    patch = corner(method)
    first, _, third = patch.quads
    (u0, u1), (w0, w1) = first.domain
    w = w0 + (w1 - w0) * (np.arange(9) + 0.5) / 9
    d1, n1 = frame(first, np.full(9, u1), w)
    # the third quad is the first turned twice; its side w = 1 is the same curve, run alike
    d3, n3 = frame(third, w, np.full(9, u1))
    assert np.abs(d1["S"] - d3["S"]).max() < 1e-13
    assert np.abs(np.abs(np.einsum("kd,kd->k", n1, n3)) - 1.0).max() < 1e-13
    tangent = d1["Ss"] / np.linalg.norm(d1["Ss"], axis=1)[:, None]
    across = np.cross(n1, tangent)
    for direction in (tangent, across):
        k1 = normal_curvature(d1, n1, direction) * np.sign(np.einsum("kd,kd->k", n1, n1))
        k3 = normal_curvature(d3, n3, direction) * np.sign(np.einsum("kd,kd->k", n1, n3))
        assert np.abs(k1 - k3).max() * patch.setback < 1e-10


@given(st.sampled_from([BEZIER, BSPLINE]), st.floats(0.01, 100.0))
@settings(max_examples=12, deadline=None)
def test_the_patch_scales_with_the_setback(method, s):
    unit, scaled = corner(method, 1.0), corner(method, s)
    assert scaled.removed == pytest.approx(unit.removed * s ** 3, rel=1e-10)
    np.testing.assert_allclose(scaled.quads[0].poles, unit.quads[0].poles * s, rtol=0, atol=1e-12 * s)


def test_sections_it_is_not_made_for():
    for angle, size in ((math.pi / 3, 2.0), (math.pi / 2, (2.0, 2.5))):
        with pytest.raises(InputError):
            box_corner(dihedral_section(BEZIER, angle, size))
