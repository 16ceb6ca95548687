"""make_fillet on non-planar polylines: Draft Wires and Part polygons in space, open and
closed, placed or not; measured on the FreeCAD edges."""
import math

import pytest

import FreeCAD
import Part

import freecad_euler
from helpers import V, curvature_samples, extremum_count, fillets_of, joint_gaps

G2_TOL = 1e-7
PLANE_TOL = 1e-9

SKEW = [V(0, 0, 0), V(10, 0, 0), V(10, 10, 4), V(0, 10, 8), V(-4, 2, 12)]


def helix_points(m=9, radius=10.0, pitch=6.0):
    return [V(radius * math.cos(t), radius * math.sin(t), pitch * t / (2 * math.pi))
            for t in (2 * math.pi * 1.5 * i / (m - 1) for i in range(m))]


def corner_planes(points, closed):
    """(vertex, unit normal) of every corner of the polyline."""
    m = len(points)
    corners = range(m) if closed else range(1, m - 1)
    planes = []
    for v in corners:
        a, b, c = points[(v - 1) % m], points[v], points[(v + 1) % m]
        normal = (b - a).cross(c - b)
        planes.append((b, normal * (1.0 / normal.Length)))
    return planes


def check_space_fillet(fillet, points, closed, method):
    wire = fillet.Shape
    assert wire.isClosed() == closed
    gaps = joint_gaps(wire)
    assert max(g[0] for g in gaps) <= 1e-9 and max(g[1] for g in gaps) <= 1e-9
    assert max(g[2] for g in gaps) <= G2_TOL
    groups = fillets_of(wire, 2 if method == "Bezier" else 1)
    planes = corner_planes(points, closed)
    assert len(groups) == len(planes)
    normals = [n for _, n in planes]
    assert any(p.cross(q).Length > 0.1 for p, q in zip(normals, normals[1:]))  # really non-planar
    for edges in groups:
        poles = [p for e in edges for p in e.Curve.getPoles()]
        distance = min(max(abs((p - b).dot(n)) for p in poles) for b, n in planes)
        assert distance <= PLANE_TOL  # each fillet lies in its own corner's plane
        assert extremum_count(curvature_samples(edges)) == 1


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
@pytest.mark.parametrize("closed", [False, True])
def test_non_planar_draft_wire(doc, method, closed):
    Draft = pytest.importorskip("Draft")
    wire = Draft.make_wire(SKEW, closed=closed, face=False)
    doc.recompute()
    fillet = freecad_euler.make_fillet(wire, method=method, size_mode="EdgeFraction", size=0.3, comb=False)
    assert len(fillet.Degrees) == (5 if closed else 3)
    check_space_fillet(fillet, SKEW, closed, method)


@pytest.mark.parametrize("method", ["Bezier", "BSpline"])
def test_helix_polygon_with_a_placement(doc, method):
    points = helix_points()
    base = doc.addObject("Part::Feature", "Helix")
    base.Shape = Part.makePolygon(points)
    base.Placement = FreeCAD.Placement(V(5, -3, 2), FreeCAD.Rotation(V(1, 1, 0), 30))
    doc.recompute()
    fillet = freecad_euler.make_fillet(base, method=method, size_mode="Setback", size=1.5)
    placed = [base.Placement.multVec(p) for p in points]
    check_space_fillet(fillet, placed, False, method)
    ordered = fillet.Shape.OrderedVertexes
    assert (ordered[0].Point - placed[0]).Length <= 1e-9
    assert (ordered[-1].Point - placed[-1]).Length <= 1e-9
    combs = [o for o in fillet.InList if getattr(o.Proxy, "Type", "") == "CurvatureComb"]
    assert combs and combs[0].Shape.Edges
