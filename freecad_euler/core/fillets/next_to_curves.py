"""Corners next to a curved edge, in a path: their setbacks along the neighbours and their fillets.

At a corner where a curved edge meets another edge at an angle, the fillet leaves the
incoming neighbour at arc length L_in before the corner and joins the outgoing one at L_out
after it, with the neighbours' tangents and curvatures there (G2, docs/method.md §3.3,
curved_corner.corner_next_to_curves).  The size kinds measure it so:

* setback: L_in = L_out = the size, or the (L_in, L_out) pair given;
* fraction: the size times the shorter neighbour's length;
* deviation: the distance from the corner to the fillet's curvature extremum;
* min_radius: 1 / the fillet's largest curvature.

The last two have no closed form next to curves: the setback is solved for by secant steps
on log L (numerics: the secant method), starting from the line-line corner's ratio of the
same turning (§2.1: L_S / L_E and L_S kappa_max of the symmetric corner).

A corner no fillet fits at its size is refused saying what fits (``refusal``): its setbacks
are halved until a fillet fits (at most FIT_HALVINGS times), then bisected FIT_STEPS times
between the largest that fits and the smallest that does not, and the largest found is
named in the size's own measure; where none fits, the refusal says to leave the corner out.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from .. import checks
from ..curves.polygon import FIRST_POLYGON_SIZE
from ..errors import NoSolutionError
from ..methods import BEZIER, EulerMethod
from ..numerics.vectors import angle_between
from ..sizes import SizeKind
from .curved_corner import CurvedCorner, corner_next_to_curves
from .edges import PathEdges
from .half import half_shape

#: Relative accuracy (of log size) and steps at most of the setback solved for a deviation
#: or a smallest radius next to a curve; the farthest such a setback may reach along the
#: shorter neighbour.
SIZE_TOLERANCE = 1e-12
SIZE_STEPS = 40
SETBACK_REACH = 0.999
#: Turning (rad) below which a corner next to a curved edge counts as a tangent joint, left
#: as it is: a joint the Sketcher made tangent is solved to about 1e-10 rad, but imported
#: data carry kinks that no one means as a corner -- exported splines 1.5e-6 ... 3.5e-5 rad,
#: the arcs of PCB outlines (coordinates rounded to the nanometre) up to 1.04e-3 rad.  Below
#: 2e-3 rad a fillet of setback L would move the profile by about L * turning / 4 < 5e-4 L
#: (half a micrometre at L = 1 mm): nothing to round.  Between two lines every turning
#: above checks.STRAIGHT_TOLERANCE is rounded (that corner has a closed-form fillet).
TANGENT_TOLERANCE = 2e-3
#: The search for what fits at a refused corner: halvings of its setbacks, then bisections.
FIT_HALVINGS = 6
FIT_STEPS = 3


def is_tangent(edges: PathEdges, vertex: int) -> bool:
    """Whether the edges meet at ``vertex`` turning less than TANGENT_TOLERANCE."""
    return angle_between(*edges.tangents(vertex)) < TANGENT_TOLERANCE


def fillet_at(edges: PathEdges, vertex: int, setbacks: tuple[float, float], method: EulerMethod,
              polygon_size: Optional[int], limit: int) -> CurvedCorner:
    """The fillet at ``vertex`` from the neighbours' states at the setbacks (L_in, L_out); an
    unequal pair no fillet reaches is refused naming both."""
    k_in, k_out = edges.edges_at(np.array(vertex))
    k_in, k_out = int(k_in), int(k_out)
    setback_in, setback_out = setbacks
    p_s, t_s, k_s = edges.state(k_in, float(edges.lengths[k_in]) - setback_in)
    p_e, t_e, k_e = edges.state(k_out, setback_out)
    if k_in not in edges.curves:
        p_s = edges.points[vertex] - setback_in * t_s       # exactly on the line, measured from the corner
    if k_out not in edges.curves:
        p_e = edges.points[vertex] + setback_out * t_e
    try:
        return corner_next_to_curves(p_s, t_s, k_s, p_e, t_e, k_e, method=method, label=vertex,
                                     polygon_size=polygon_size, max_polygon_size=limit)
    except NoSolutionError as exc:
        if setback_in == setback_out:
            raise exc.at_corner(vertex) from None
        raise NoSolutionError(f"setbacks (L_in, L_out) = ({setback_in:.6g}, {setback_out:.6g}), ratio L_out/L_in = "
                              f"{setback_out / setback_in:.6g}, cannot be met: {exc.reason}", corner=vertex,
                              attempts=exc.attempts) from None


def setbacks_at(edges: PathEdges, vertex: int, kind: SizeKind, size: tuple[float, float], method: EulerMethod,
                polygon_size: Optional[int], limit: int) -> tuple[tuple[float, float], Optional[CurvedCorner]]:
    """The setbacks (L_in, L_out) of the corner at ``vertex`` for its size in the kind's
    measure (module docstring) and, where finding them needed one, its fillet."""
    k_in, k_out = (int(k) for k in edges.edges_at(np.array(vertex)))
    lengths = (float(edges.lengths[k_in]), float(edges.lengths[k_out]))
    if kind is SizeKind.SETBACK:
        return (size[0], size[1]), None
    if kind is SizeKind.FRACTION:
        return (size[0] * min(lengths),) * 2, None   # type: ignore[return-value]
    target = size[0]
    turning = max(angle_between(*edges.tangents(vertex)), checks.STRAIGHT_TOLERANCE)
    shape = half_shape(np.array([turning]), FIRST_POLYGON_SIZE, BEZIER)
    per_size = float(shape.setback[0] / (shape.deviation[0] if kind is SizeKind.DEVIATION else 1.0 / shape.curvature[0]))

    def measure(corner: CurvedCorner) -> float:
        return size_of(kind, corner, edges.points[vertex])

    longest = SETBACK_REACH * min(lengths)
    guesses = [min(target * per_size, longest)]
    values: list[float] = []
    unreachable = f"no setback along the neighbours gives the {kind} {target:.6g}"
    for _ in range(SIZE_STEPS):
        try:
            corner = fillet_at(edges, vertex, (guesses[-1], guesses[-1]), method, polygon_size, limit)
        except NoSolutionError as exc:
            failed = NoSolutionError(f"{unreachable}: at setback {guesses[-1]:.6g}, {exc.reason}", corner=vertex,
                                     attempts=exc.attempts)
            raise refusal(failed, edges, vertex, kind, (guesses[-1], guesses[-1]), method, polygon_size,
                          limit) from None
        values.append(float(np.log(measure(corner) / target)))
        if abs(values[-1]) <= SIZE_TOLERANCE:
            return (guesses[-1], guesses[-1]), corner
        if len(values) == 1 or values[-1] == values[-2]:
            step = -values[-1]
        else:
            step = -values[-1] * (np.log(guesses[-1]) - np.log(guesses[-2])) / (values[-1] - values[-2])
        following = float(np.exp(np.log(guesses[-1]) + step))
        if following >= longest and guesses[-1] >= longest:
            break
        guesses.append(min(following, longest))
    raise NoSolutionError(f"{unreachable} (the neighbours are {lengths[0]:.6g} and {lengths[1]:.6g} long; "
                          f"a smaller {kind} fits)", corner=vertex)


def size_of(kind: SizeKind, corner: CurvedCorner, point: np.ndarray) -> float:
    """A fillet's size in the measure of a deviation (the distance from the corner ``point``
    to its curvature extremum) or a smallest radius (1 / its largest curvature)."""
    if kind is SizeKind.DEVIATION:
        return float(np.linalg.norm(corner.extremum - point))
    return 1.0 / corner.max_curvature


def fitting_setbacks(edges: PathEdges, vertex: int, setbacks: tuple[float, float], method: EulerMethod,
                     polygon_size: Optional[int], limit: int) -> Optional[tuple[float, tuple[float, float], CurvedCorner]]:
    """(scale, setbacks, fillet) of the largest scale of ``setbacks`` below 1 found to fit at
    ``vertex`` (the search of the module docstring), or None if none does."""
    def attempt(scale: float) -> Optional[CurvedCorner]:
        try:
            return fillet_at(edges, vertex, (scale * setbacks[0], scale * setbacks[1]), method, polygon_size, limit)
        except NoSolutionError:
            return None

    scale, failed, found = 1.0, 1.0, None
    for _ in range(FIT_HALVINGS):
        scale *= 0.5
        corner = attempt(scale)
        if corner is not None:
            found = (scale, corner)
            break
        failed = scale
    if found is None:
        return None
    for _ in range(FIT_STEPS):
        middle = 0.5 * (found[0] + failed)
        corner = attempt(middle)
        if corner is None:
            failed = middle
        else:
            found = (middle, corner)
    scale, corner = found
    return scale, (scale * setbacks[0], scale * setbacks[1]), corner


def refusal(error: NoSolutionError, edges: PathEdges, vertex: int, kind: SizeKind, setbacks: tuple[float, float],
            method: EulerMethod, polygon_size: Optional[int], limit: int) -> NoSolutionError:
    """The refusal of the corner at ``vertex`` (no fillet at ``setbacks``), saying what fits:
    the largest smaller size ``fitting_setbacks`` finds, in the measure of ``kind``, or that
    none does down to 1 / 2**FIT_HALVINGS of it (then the corner is best left out)."""
    found = fitting_setbacks(edges, vertex, setbacks, method, polygon_size, limit)
    if found is None:
        smallest = 0.5 ** FIT_HALVINGS
        hint = (f"no fillet fits down to {smallest:.3g} of this size either; leave the corner out (or give a larger "
                f"max_polygon_size)")
    else:
        scale, (setback_in, setback_out), corner = found
        if kind is SizeKind.SETBACK:
            value = (f"{setback_in:.4g}" if setback_in == setback_out else f"({setback_in:.4g}, {setback_out:.4g})")
            hint = f"a smaller setback fits: {value}"
        elif kind is SizeKind.FRACTION:
            shorter = min(float(edges.lengths[int(k)]) for k in edges.edges_at(np.array(vertex)))
            hint = f"a smaller fraction fits: {setback_in / shorter:.4g} (setback {setback_in:.4g})"
        else:
            hint = (f"a smaller {kind} fits: {size_of(kind, corner, edges.points[vertex]):.4g} (setback "
                    f"{setback_in:.4g})")
    return NoSolutionError(f"{error.reason}; {hint}", corner=vertex, attempts=error.attempts)
