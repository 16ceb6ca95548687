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
same turning (§2.1: L_S / L_E and L_S kappa_max of the symmetric corner), safeguarded
(``_next_setback``): the steps stay inside the bracket of the largest setback found to give
too small a size and the smallest found to give too large a one or no fillet, bisected in
log L where the secant leaves it (the size grows with the setback along the setbacks that
fit from 0 on).

Where no setback gives the size asked for, ``setbacks_at`` returns a ``SizeMiss`` (what was
found on the way) instead of the setbacks; fits.py turns it, and any other corner no fillet
fits, into a refusal that says what fits.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Union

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


@dataclass(frozen=True)
class SizeMiss:
    """No setback gives the size asked for: why (``reason``, ``attempts``), the largest
    setback found to give too small a size with that size (``low``, or None), and the
    smallest found to give too large a one or no fillet (``high``)."""

    reason: str
    low: Optional[tuple[float, float]]
    high: float
    attempts: tuple = ()


def setbacks_at(edges: PathEdges, vertex: int, kind: SizeKind, size: tuple[float, float], method: EulerMethod,
                polygon_size: Optional[int],
                limit: int) -> Union[tuple[tuple[float, float], Optional[CurvedCorner]], SizeMiss]:
    """The setbacks (L_in, L_out) of the corner at ``vertex`` for its size in the kind's
    measure (module docstring) and, where finding them needed one, its fillet; a SizeMiss
    where no setback gives the size."""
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
    high = SETBACK_REACH * min(lengths)    # the setback may not reach this, nor a setback too large
    low: Optional[tuple[float, float]] = None  # (setback, measure) of the largest one found too small
    guess: Optional[float] = min(target * per_size, high)
    fitted: list[tuple[float, float]] = []    # (log setback, log(measure / target)) of the fillets found
    failure: Optional[NoSolutionError] = None
    for _ in range(SIZE_STEPS):
        try:
            corner: Optional[CurvedCorner] = fillet_at(edges, vertex, (guess, guess), method, polygon_size, limit)
        except NoSolutionError as exc:
            failure = exc
            high = min(high, guess)
            corner = None
        if corner is not None:
            size_found = size_of(kind, corner, edges.points[vertex])
            value = float(np.log(size_found / target))
            if abs(value) <= SIZE_TOLERANCE:
                return (guess, guess), corner
            fitted.append((float(np.log(guess)), value))
            if value < 0.0:
                low = (guess, size_found) if low is None or guess > low[0] else low
            else:
                high = min(high, guess)
        guess = _next_setback(fitted, low, high, guess)
        if guess is None:
            break
    reason = f"no setback along the neighbours gives the {kind} {target:.6g}"
    if failure is not None:
        return SizeMiss(f"{reason}: at setback {high:.6g}, {failure.reason}", low, high, failure.attempts)
    return SizeMiss(f"{reason} (the neighbours are {lengths[0]:.6g} and {lengths[1]:.6g} long)", low, high)


def _next_setback(fitted: list[tuple[float, float]], low: Optional[tuple[float, float]], high: float,
                  guess: float) -> Optional[float]:
    """The next setback of the safeguarded secant steps of setbacks_at: the secant of the last
    two fillets (the first: a step of the measure's log ratio) where it falls inside the
    bracket (low, high), else the bracket's middle in log L (no low yet: half the setback
    below high); None once the bracket is closed."""
    floor = low[0] if low is not None else 0.0
    if high <= floor * (1.0 + SIZE_TOLERANCE):
        return None
    step = None
    if fitted and fitted[-1][0] == float(np.log(guess)):
        if len(fitted) == 1 or fitted[-1][1] == fitted[-2][1]:
            step = -fitted[-1][1]
        else:
            step = -fitted[-1][1] * (fitted[-1][0] - fitted[-2][0]) / (fitted[-1][1] - fitted[-2][1])
    following = float(np.exp(np.log(guess) + step)) if step is not None else None
    if following is None or not floor < following < high:
        following = float(np.sqrt(floor * high)) if low is not None else 0.5 * min(guess, high)
    return following


def size_of(kind: SizeKind, corner: CurvedCorner, point: np.ndarray) -> float:
    """A fillet's size in the measure of a deviation (the distance from the corner ``point``
    to its curvature extremum) or a smallest radius (1 / its largest curvature)."""
    if kind is SizeKind.DEVIATION:
        return float(np.linalg.norm(corner.extremum - point))
    return 1.0 / corner.max_curvature
