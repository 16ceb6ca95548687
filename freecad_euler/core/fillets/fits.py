"""What fits at a corner next to curves that no fillet of its size fits: the refusal says it.

A refused corner (``refusal``) has its setbacks halved until a fillet fits (at most
FIT_HALVINGS times), then bisected FIT_STEPS times between the largest scale that fits and
the smallest that does not; the largest found is named, rounded down, in the size's own
measure (a setback, an edge fraction), or, where none fits down to 2**-FIT_HALVINGS of it,
the refusal says to leave the corner out.  A size measured on the fillet (a deviation, a
smallest radius) that no setback gives (``next_to_curves.SizeMiss``: ``size_refusal``) names
the largest size found on the way, or the one of the largest setback that fits, once the
search of next_to_curves.setbacks_at has been seen to reach it (halved up to FIT_CHECKS
times until it does): asking for what a refusal names rounds the corner.
"""
from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ..errors import NoSolutionError
from ..methods import EulerMethod
from ..sizes import SizeKind
from .curved_corner import CurvedCorner
from .edges import PathEdges
from .next_to_curves import SizeMiss, fillet_at, setbacks_at, size_of

#: Halvings of a refused corner's setbacks, then bisections, in the search for what fits;
#: halvings of a measured size until the setback search reaches it.
FIT_HALVINGS = 6
FIT_STEPS = 3
FIT_CHECKS = 3
#: Significant digits of a size a refusal names (rounded down: it fits).
DIGITS = 4
LEAVE_OUT = "leave the corner out (or give a larger max_polygon_size)"


def rounded_down(value: float) -> float:
    """``value`` > 0 rounded down to DIGITS significant digits."""
    scale = 10.0 ** (math.floor(math.log10(value)) - DIGITS + 1)
    return math.floor(value / scale) * scale


def fitting_setbacks(edges: PathEdges, vertex: int, setbacks: tuple[float, float], method: EulerMethod,
                     polygon_size: Optional[int], limit: int) -> Optional[tuple[tuple[float, float], CurvedCorner]]:
    """(setbacks, fillet) of the largest scale below 1 of ``setbacks`` (rounded down) found
    to fit at ``vertex`` (module docstring), or None if none does."""
    def attempt(scale: float) -> Optional[tuple[tuple[float, float], CurvedCorner]]:
        pair = (rounded_down(scale * setbacks[0]), rounded_down(scale * setbacks[1]))
        try:
            return pair, fillet_at(edges, vertex, pair, method, polygon_size, limit)
        except NoSolutionError:
            return None

    scale, failed, found = 1.0, 1.0, None
    for _ in range(FIT_HALVINGS):
        scale *= 0.5
        found = attempt(scale)
        if found is not None:
            break
        failed = scale
    if found is None:
        return None
    for _ in range(FIT_STEPS):
        middle = 0.5 * (scale + failed)
        better = attempt(middle)
        if better is None:
            failed = middle
        else:
            scale, found = middle, better
    return found


def refusal(error: NoSolutionError, edges: PathEdges, vertex: int, kind: SizeKind, setbacks: tuple[float, float],
            method: EulerMethod, polygon_size: Optional[int], limit: int) -> NoSolutionError:
    """The refusal of the corner at ``vertex`` (no fillet at ``setbacks``, given as a
    setback or an edge fraction), saying what fits (module docstring)."""
    found = fitting_setbacks(edges, vertex, setbacks, method, polygon_size, limit)
    if found is None:
        hint = f"no fillet fits down to {0.5 ** FIT_HALVINGS:.3g} of this size either; {LEAVE_OUT}"
    elif kind is SizeKind.FRACTION:
        shorter = min(float(edges.lengths[int(k)]) for k in edges.edges_at(np.array(vertex)))
        setback = found[0][0]
        hint = f"a smaller fraction fits: {rounded_down(setback / shorter):.{DIGITS}g} (setback {setback:.{DIGITS}g})"
    else:
        setback_in, setback_out = found[0]
        value = (f"{setback_in:.{DIGITS}g}" if setback_in == setback_out
                 else f"({setback_in:.{DIGITS}g}, {setback_out:.{DIGITS}g})")
        hint = f"a smaller setback fits: {value}"
    return NoSolutionError(f"{error.reason}; {hint}", corner=vertex, attempts=error.attempts)


def size_refusal(miss: SizeMiss, edges: PathEdges, vertex: int, kind: SizeKind, method: EulerMethod,
                 polygon_size: Optional[int], limit: int) -> NoSolutionError:
    """The refusal of a size measured on the fillet that no setback gives (``miss``), saying
    a smaller one the setback search reaches (module docstring)."""
    if miss.low is not None:
        candidate: Optional[float] = miss.low[1]
    else:
        found = fitting_setbacks(edges, vertex, (miss.high, miss.high), method, polygon_size, limit)
        candidate = size_of(kind, found[1], edges.points[vertex]) if found is not None else None
    hint = f"no smaller {kind} was found to fit; {LEAVE_OUT}"
    for _ in range(FIT_CHECKS if candidate is not None else 0):
        candidate = rounded_down(candidate)
        solved = setbacks_at(edges, vertex, kind, (candidate, candidate), method, polygon_size, limit)
        if not isinstance(solved, SizeMiss):
            hint = f"a smaller {kind} fits: {candidate:.{DIGITS}g} (setback {solved[0][0]:.{DIGITS}g})"
            break
        candidate *= 0.5
    return NoSolutionError(f"{miss.reason}; {hint}", corner=vertex, attempts=miss.attempts)
