"""The volume of a solid measured from its B-rep faces, to the precision of the quadrature.

``Shape.Volume`` (OpenCASCADE's ``BRepGProp::VolumeProperties`` without a precision) integrates
each face with a fixed number of Gauss points over its whole parameter range, whatever the knots
of a B-spline face or of its boundary: on faces of many knot spans (fitted rounds, caps bounded
by fitted offsets) it is off by 1e-5 to 1e-4 of the volume.  This measure is the divergence
theorem with the field (0, 0, z):

  V = sum over faces of int int_F z n_z dA = sum_F s_F int int_D g(u, v) du dv,
  g = z(u, v) (S_u x S_v)_z,

s_F = -1 for a reversed face, D the face's domain in its own parameters.  Green's theorem turns
the area integral into one along the face's boundary: int int_D g du dv = closed int G dv with
G(u, v) = int_(u_0)^u g(w, v) dw; the boundary is the face's edges' curves on the face
(pcurves), run as the face's wires run them.  Both integrals are Gauss-Legendre, split at the
knots of the pcurves and the surface; a boundary piece along which v is constant adds nothing.
On a plane g is linear in (u, v) and G is written out.
"""

import numpy as np

import Part

from freecad_euler.core.surfaces.splines import Spline

NODES = 10
PIECES = 4          # pieces of a curve or a span without knots


def _gauss(lo, hi, breaks):
    """Gauss-Legendre nodes and weights on [lo, hi], split at the breaks inside it (None: PIECES
    equal pieces)."""
    if breaks is None:
        edges = np.linspace(lo, hi, PIECES + 1)
    else:
        inner = [b for b in breaks if lo < b < hi]
        edges = np.unique(np.concatenate([[lo], inner, [hi]]))
    x, w = np.polynomial.legendre.leggauss(NODES)
    a, b = edges[:-1, None], edges[1:, None]
    return (0.5 * (a + b) + 0.5 * (b - a) * x).ravel(), (0.5 * (b - a) * w).ravel()


def _knots(geometry):
    """The knots of a B-spline or Bézier curve, else None."""
    getter = getattr(geometry, "getKnots", None)
    try:
        return list(getter()) if getter is not None else None
    except Exception:       # Bézier curves: one span
        return None


def surface_knots(surface):
    """The surface's knot lines (u knots, v knots) where its derivatives may jump: a B-spline's
    own knots, an extrusion's or a revolution's basis curve's knots in its curve parameter."""
    if isinstance(surface, Part.BSplineSurface):
        return list(surface.getUKnots()), list(surface.getVKnots())
    basis = getattr(surface, "BasisCurve", None)
    knots = _knots(basis) if basis is not None else None
    if isinstance(surface, Part.SurfaceOfExtrusion):
        return knots, None
    if isinstance(surface, Part.SurfaceOfRevolution):
        return None, knots
    return None, None


def _line_crossings(curve, knots):
    """The parameters where a straight pcurve (degree 1) crosses the surface's knot lines."""
    if curve.degree != 1 or curve.weights is not None:
        return []
    (lo, hi), (start, end) = curve.domain, curve.poles[[0, -1]]
    crossings = []
    for axis, values in enumerate(knots):
        if values is None or end[axis] == start[axis]:
            continue
        for value in values:
            t = lo + (hi - lo) * (value - start[axis]) / (end[axis] - start[axis])
            if lo < t < hi:
                crossings.append(t)
    return crossings


def _integrand(surface, u, v):
    point = surface.value(u, v)
    su, sv = surface.getDN(u, v, 1, 0), surface.getDN(u, v, 0, 1)
    return point.z * (su.x * sv.y - su.y * sv.x)


def _antiderivative(surface, u0, u, v, uknots):
    """G(u, v) = int_(u0)^u g(w, v) dw (numerically)."""
    if u == u0:
        return 0.0
    lo, hi = min(u0, u), max(u0, u)
    nodes, weights = _gauss(lo, hi, uknots)
    total = sum(w * _integrand(surface, x, v) for x, w in zip(nodes, weights))
    return total if u > u0 else -total


def _plane_antiderivative(surface, u0, u, v):
    """G for a plane: z = z0 + u X_z + v Y_z and (S_u x S_v)_z = (X x Y)_z, constant."""
    origin, x, y = surface.value(0.0, 0.0), surface.getDN(0.0, 0.0, 1, 0), surface.getDN(0.0, 0.0, 0, 1)
    factor = x.x * y.y - x.y * y.x

    def primitive(w):
        return origin.z * w + 0.5 * x.z * w * w + y.z * v * w

    return factor * (primitive(u) - primitive(u0))


def _pcurve_spline(pcurve, first, last):
    """A face's pcurve on [first, last] as a core ``Spline`` (its B-spline form: exact derivatives)."""
    bspline = pcurve.toBSpline(first, last)
    knots = np.repeat(bspline.getKnots(), bspline.getMultiplicities())
    poles = np.array([(p.x, p.y) for p in bspline.getPoles()])
    weights = np.array(bspline.getWeights()) if bspline.isRational() else None
    return Spline(bspline.Degree, knots, poles, weights)


def _vertical(surface):
    """Whether (S_u x S_v)_z = 0 everywhere: an extrusion along z, a cylinder about z (walls)."""
    if isinstance(surface, Part.SurfaceOfExtrusion):
        direction = surface.Direction
        return direction.x == 0.0 and direction.y == 0.0
    if isinstance(surface, Part.Cylinder):
        return surface.Axis.x == 0.0 and surface.Axis.y == 0.0
    return False


def face_flux(face):
    """s_F int int_D g du dv of one face (see the module docstring).  The boundary is run as the
    face's wires give their edges (orientations composed with the face's); the sign of the same
    run's integral of u dv (the domain's area, > 0 when run counter-clockwise) fixes the sense."""
    surface = face.Surface
    if _vertical(surface):
        return 0.0
    plane = isinstance(surface, Part.Plane)
    u0 = face.ParameterRange[0]
    knots = (None, None) if plane else surface_knots(surface)
    uknots = knots[0]
    total = area = 0.0
    for wire in face.Wires:
        for edge in wire.Edges:
            pcurve, first, last = face.curveOnSurface(edge)
            curve = _pcurve_spline(pcurve, first, last)
            breaks = list(curve.breaks) + _line_crossings(curve, knots)
            nodes, weights = _gauss(*curve.domain, breaks if curve.degree > 1 or len(breaks) > 2 else None)
            points, speeds = curve.derivatives(nodes, 1)
            sign = -1.0 if edge.Orientation == "Reversed" else 1.0
            for (u, v), dv, w in zip(points, speeds[:, 1], weights):
                if dv == 0.0:
                    continue
                area += sign * w * (u - u0) * dv
                g = _plane_antiderivative(surface, u0, u, v) if plane else _antiderivative(surface, u0, u, v, uknots)
                total += sign * w * g * dv
    total = total if area >= 0.0 else -total
    return -total if face.Orientation == "Reversed" else total


def measured_volume(shape):
    """The volume of a closed solid (or shell) from its faces (module docstring)."""
    return float(sum(face_flux(face) for face in shape.Faces))
