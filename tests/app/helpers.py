"""Shared builders and measurements for the App-layer tests (the GUI tests use the builders too).

Everything is measured on the FreeCAD edges themselves (``Curve.value``,
``Curve.tangent``, ``Curve.curvature``), never on the core's numbers.
Nothing here needs the GUI.
"""
import contextlib
import ctypes
import math
import os
import signal
import subprocess

import pytest

import FreeCAD
import Part
import Sketcher

V = FreeCAD.Vector


def regular_polygon(n, radius=10.0, phase=0.0):
    return [V(radius * math.cos(phase + 2 * math.pi * i / n),
              radius * math.sin(phase + 2 * math.pi * i / n), 0) for i in range(n)]


def pentagram_outline(radius=10.0):
    """The 10 vertices of a regular pentagram outline, vertex 0 a tip."""
    inner = radius * math.sin(math.radians(18)) / math.sin(math.radians(54))
    return [V((radius if i % 2 == 0 else inner) * math.cos(math.pi / 2 + i * math.pi / 5),
              (radius if i % 2 == 0 else inner) * math.sin(math.pi / 2 + i * math.pi / 5), 0)
            for i in range(10)]


def star_polygon(n, outer=50.0, inner=35.0):
    """A closed 2n-corner star (alternating radii): convex and reflex corners."""
    return [V((outer if i % 2 == 0 else inner) * math.cos(math.pi * i / n),
              (outer if i % 2 == 0 else inner) * math.sin(math.pi * i / n), 0)
            for i in range(2 * n)]


def polyline_sketch(doc, points, closed=True, extra_constraints=(), name="Sketch", placement=None):
    """A sketch of line segments joined by coincident constraints."""
    sketch = doc.addObject("Sketcher::SketchObject", name)
    if placement is not None:
        sketch.Placement = placement
    count = len(points) if closed else len(points) - 1
    sketch.addGeometry([Part.LineSegment(points[i], points[(i + 1) % len(points)])
                        for i in range(count)], False)
    joints = [Sketcher.Constraint("Coincident", i, 2, (i + 1) % count, 1)
              for i in range(count if closed else count - 1)]
    sketch.addConstraint(joints + list(extra_constraints))
    doc.recompute()
    return sketch


def move_point(sketch, geo, pos, target, steps=1):
    """Drag a sketch point to ``target`` in ``steps`` equal moves, solving after each, as
    the Sketcher does while the mouse moves (``movePoint`` on FreeCAD 0.20 / 1.0, its
    successor ``moveGeometry`` on 1.1).  The sketch must solve (0) after each move."""
    move = getattr(sketch, "moveGeometry", None) or sketch.movePoint
    start = sketch.getPoint(geo, pos)
    for k in range(1, steps + 1):
        move(geo, pos, start + (target - start) * (k / steps))
        assert sketch.solve() == 0


def pad_in_body(doc, sketch, length=3.0):
    """A PartDesign Pad of ``sketch`` (moved into a new Body), recomputed."""
    body = doc.addObject("PartDesign::Body", "Body")
    body.addObject(sketch)
    pad = body.newObject("PartDesign::Pad", "Pad")
    pad.Profile = sketch
    pad.Length = length
    doc.recompute()
    return pad


def run_gui_process(command, *, cwd, env, timeout):
    """Run a GUI command (xvfb-run freecad ...) in a session of its own; on timeout kill the
    whole process group -- FreeCAD included, not only xvfb-run -- and fail.
    Returns (return code, stdout + stderr)."""
    proc = subprocess.Popen(command, cwd=cwd, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        pytest.fail(f"{command[0]} ... did not end within {timeout} s; killed it:\n{out}")
    return proc.returncode, out


def line(doc, a, b, name):
    """A Part::Feature holding the line segment from ``a`` to ``b``."""
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = Part.LineSegment(a, b).toShape()
    return obj


def unit(v):
    return v * (1.0 / v.Length)


def is_line(edge):
    return isinstance(edge.Curve, (Part.Line, Part.LineSegment))


def edge_ends(edge):
    """(start point, unit tangent, curvature) and the same at the end, along the edge."""
    curve = edge.Curve
    u0, u1 = edge.FirstParameter, edge.LastParameter
    if edge.Orientation == "Reversed":
        u0, u1 = u1, u0
    sign = -1.0 if edge.Orientation == "Reversed" else 1.0
    def at(u):
        tangent = curve.tangent(u)[0] * sign
        return curve.value(u), tangent, curve.curvature(u)
    return at(u0), at(u1)


def joint_gaps(wire, curved_only=False):
    """Per joint of consecutive edges: (position gap, tangent gap, |delta kappa|);
    ``curved_only``: only the joints with a curved edge (the fillets' joints)."""
    edges = wire.OrderedEdges
    pairs = list(zip(edges, edges[1:]))
    if wire.isClosed():
        pairs.append((edges[-1], edges[0]))
    if curved_only:
        pairs = [(left, right) for left, right in pairs if not (is_line(left) and is_line(right))]
    gaps = []
    for left, right in pairs:
        (_, _, _), (p1, t1, k1) = edge_ends(left)
        (p2, t2, k2), _ = edge_ends(right)
        gaps.append(((p1 - p2).Length, (t1 - t2).Length, abs(k1 - k2)))
    return gaps


def knot_gaps(curve):
    """Per interior knot of a B-spline: (tangent gap, |delta kappa|) between the pieces
    on either side of it (each side cut out and evaluated at its own end)."""
    knots = curve.getKnots()
    gaps = []
    for before, knot, after in zip(knots, knots[1:], knots[2:]):
        left, right = curve.copy(), curve.copy()
        left.segment(before, knot)
        right.segment(knot, after)
        gaps.append(((left.tangent(knot)[0] - right.tangent(knot)[0]).Length,
                     abs(left.curvature(knot) - right.curvature(knot))))
    return gaps


def fillets_of(wire, edges_per_fillet):
    """The wire's fillets: runs of curved edges cut into groups of ``edges_per_fillet``."""
    fillets, run = [], []
    for edge in wire.OrderedEdges + [None]:
        if edge is not None and not is_line(edge):
            run.append(edge)
            continue
        fillets += [run[i:i + edges_per_fillet] for i in range(0, len(run), edges_per_fillet)]
        run = []
    return fillets


def curvature_samples(edges, count=201):
    """Curvature along consecutive edges, in path order."""
    values = []
    for edge in edges:
        u0, u1 = edge.FirstParameter, edge.LastParameter
        if edge.Orientation == "Reversed":
            u0, u1 = u1, u0
        values += [edge.Curve.curvature(u0 + (u1 - u0) * i / (count - 1)) for i in range(count)]
    return values


def extremum_count(values, rel_tol=1e-9):
    """Number of interior strict local maxima/minima of a sampled function."""
    tol = rel_tol * max(abs(v) for v in values)
    steps = [b - a for a, b in zip(values, values[1:]) if abs(b - a) > tol]
    return sum(1 for a, b in zip(steps, steps[1:]) if (a > 0) != (b > 0))


def vertex_points(shape):
    return [tuple(v.Point) for v in shape.Vertexes]


def max_vertex_gap(first, second):
    assert len(first) == len(second)
    return max((max(abs(a - b) for a, b in zip(p, q)) for p, q in zip(first, second)), default=0.0)


@contextlib.contextmanager
def reopened(doc, folder, filename):
    """Save ``doc`` as ``folder/filename``, close it and yield it opened again (closed after)."""
    path = str(folder / filename)
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    again = FreeCAD.openDocument(path)
    try:
        yield again
    finally:
        FreeCAD.closeDocument(again.Name)


def document_state(doc):
    """Comparable text of a document: each object's name, type and saved content."""
    return [(o.Name, o.TypeId, getattr(o, "Content", None)) for o in doc.Objects]


@pytest.fixture
def hexagon_sketch(doc):
    return polyline_sketch(doc, regular_polygon(6), name="Hexagon")


@pytest.fixture
def pentagram_sketch(doc):
    return polyline_sketch(doc, pentagram_outline(), name="Pentagram")


@pytest.fixture
def skew_lines(doc):
    """Two non-coplanar lines: a blend leaves A's end (+x) and joins B's start (+y, rising)."""
    a = line(doc, V(-10, 0, 0), V(0, 0, 0), "LineA")
    b = line(doc, V(8, 6, 3), V(8, 16, 5), "LineB")
    doc.recompute()
    return a, b


@pytest.fixture
def console(capfd):
    """FreeCAD's console (the report view's feed) with warnings and errors on; call it to
    read what was printed since the last call."""
    kinds = ("Wrn", "Err")
    saved = {kind: bool(FreeCAD.Console.GetStatus("Console", kind)) for kind in kinds}
    for kind in kinds:
        FreeCAD.Console.SetStatus("Console", kind, True)
    libc = ctypes.CDLL(None)

    def read():
        libc.fflush(None)
        captured = capfd.readouterr()
        return captured.out + captured.err

    read()
    yield read
    for kind, on in saved.items():
        FreeCAD.Console.SetStatus("Console", kind, on)


class Counter:
    """Wraps a function and counts its calls (for "computed once" tests)."""

    def __init__(self, function):
        self.function, self.calls = function, 0

    def __call__(self, *args, **kwargs):
        self.calls += 1
        return self.function(*args, **kwargs)


def runs_above(values, level):
    """[(first, last)] index ranges (inclusive) where ``values`` (an array) exceed ``level``."""
    import numpy as np

    above = np.asarray(values) > level
    change = np.flatnonzero(np.diff(above.astype(int)))
    starts = sorted(list(change[~above[change]] + 1) + ([0] if above[0] else []))
    ends = sorted(list(change[above[change]]) + ([len(above) - 1] if above[-1] else []))
    return list(zip(starts, ends))


def arc_fillet_polygon(doc, points, radius, name="ArcFillet"):
    """A polygon sketch rounded by the Sketcher's own (trimming) arc fillet at every corner."""
    sketch = polyline_sketch(doc, points, name=name)
    for line in range(len(points)):
        sketch.fillet(line, 2, radius, True)
    doc.recompute()
    assert sketch.solve() == 0 and len(sketch.Shape.Wires) == 1
    return sketch
