"""A rounded pad: the surfaces of a profile padded by a length, its top and bottom outlines
rounded by the Euler section, and its exact volume (method §5, eqs. 40-42).

The pad stands on the profile's plane z = 0 and reaches z = length.  A top round of size
(across, down) leaves every wall ``down`` below the top and joins the top cap ``across`` inside
the outline; a bottom round likewise at z = 0 (``section``).  The faces per outline edge are the
wall (from the bottom round's upper boundary to the top round's lower one), the rounds
(``sweep``); per side a planar cap bounded by the last rows of the rounds (the outline offset by
across), the holes' offsets its inner boundaries.

**Exact volume (Pappus-Guldin along the outline).**  Let sigma be the arc length along a loop,
T its unit tangent, N = J T into the material and kappa the signed curvature (T' = kappa N,
eq. 29).  The map (sigma, d, z) -> P(sigma) + d N(sigma) + z z has the Jacobian
|(T + d N') x N . z| = 1 - kappa d (N' = -kappa T; eq. 40), positive where the round fits
(across kappa < 1).  A round removes, at every sigma, the region R of its section between the
corner and the curve, so its removed volume is (eq. 41)

  int_loop int_R (1 - kappa d) dA dsigma = A_sec Per - M int_loop kappa dsigma,

A_sec = |R|, M = int_R d dA (``section.section_integrals``, eq. 43), Per the loop's length; and
int kappa dsigma = 2 pi for the outer loop and -2 pi for a hole (``outline.Loop.turning``).  So

  V = A L - sum_rounds sum_loops (A_sec Per - M turning),                       (eq. 42)

A the profile's area (holes subtracted).  The rounds of one side do not overlap each other (the
map is one-to-one where 1 - kappa d > 0 and the offsets do not meet) and the two sides do not
overlap when down_top + down_bottom <= L.  Eq. 42 holds for the exact round; the fitted rows of a
curved edge move the surface by at most ``fit_error`` (eq. 36), which changes V by at most
fit_error x (the round's area).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from ..checks import is_real
from ..curves.polygon import DEFAULT_MAX_POLYGON_SIZE
from ..errors import EulerFilletError, InputError, NoSolutionError
from ..methods import MethodLike, method_of
from .normal_fit import CongruenceFrame
from .outline import EdgeKind, Loop
from .section import RoundSection, check_round_size, round_section
from .splines import Patch, Spline
from .sweep import EdgeSweep, edge_sweep, round_patch, wall_patch

#: The fitted rows of curved edges are within this times the outline's size of the exact round (eq. 36).
FIT_TOLERANCE = 1e-7
#: A round must keep 1 - kappa across (eq. 40) above this everywhere (at 0 the cap's outline has a cusp).
CONVEX_MARGIN = 1e-3


@dataclass(slots=True, eq=False)
class PadSide:
    """One side's faces: per loop, per edge, the round (None without a round) and the cap's
    boundary curve; the section (None: a sharp edge) and the cap's height."""

    section: Optional[RoundSection]
    height: float
    rounds: list[list[Optional[Patch]]] = field(default_factory=list)
    caps: list[list[Spline]] = field(default_factory=list)


@dataclass(slots=True, eq=False)
class PadSurfaces:
    """All surfaces of a rounded pad (see the module docstring) and its exact volume (eq. 42)."""

    loops: list[Loop]
    sweeps: list[list[EdgeSweep]]
    length: float
    top: PadSide
    bottom: PadSide
    walls: list[list[Optional[Patch]]]
    fit_error: float
    low: float
    high: float
    volume: float


def check_length(length: object) -> float:
    if not is_real(length) or not np.isfinite(length) or float(length) <= 0.0:
        raise InputError(f"length must be a length > 0, got {length!r}", argument="length")
    return float(length)


def rounded_pad(loops: Sequence[Loop], length: float, *, top: object = 0.0, bottom: object = 0.0,
                method: MethodLike = "bezier", max_polygon_size: int = DEFAULT_MAX_POLYGON_SIZE) -> PadSurfaces:
    """The surfaces and exact volume of the pad of ``loops`` (checked, oriented: the outer loop
    first, counter-clockwise, holes clockwise) by ``length`` with rounds ``top`` and ``bottom``
    (0: a sharp edge; a setback s; a pair (across, down)).

    Refused: ``down_top + down_bottom > length`` (InputError), a round whose across does not fit
    the tightest convex curvature of an edge, 1 - kappa across < CONVEX_MARGIN (NoSolutionError
    naming the edge), and sizes the 2D corner refuses (its errors, within "top" / "bottom").

    >>> from freecad_euler.core.surfaces.outline import arc_edges, outline_loop
    >>> import math
    >>> disc = outline_loop(arc_edges((0.0, 0.0), 10.0, 0.0, 2 * math.pi))
    >>> pad = rounded_pad([disc], 5.0, top=2.0, method="bezier")
    >>> bool(abs(pad.volume - (math.pi * 100 * 5 - pad.top.section.area * 20 * math.pi
    ...                         + pad.top.section.moment * 2 * math.pi)) < 1e-9)
    True
    """
    method = method_of(method)
    length = check_length(length)
    sizes = {name: check_round_size(value, name) for name, value in (("top", top), ("bottom", bottom))}
    downs = {name: size[1] if size else 0.0 for name, size in sizes.items()}
    if downs["top"] + downs["bottom"] > length:
        raise InputError(f"the rounds do not fit the length: top {downs['top']:g} + bottom {downs['bottom']:g} "
                         f"down the walls > length {length:g}", argument="top")
    sections = {}
    for name, size in sizes.items():
        if size is None:
            sections[name] = None
            continue
        try:
            sections[name] = round_section(method, *size, max_polygon_size=max_polygon_size)
        except EulerFilletError as exc:     # the corner's own refusal, said of this round
            raise exc.within(f"{name} round") from None
    across = max([s[0] for s in sizes.values() if s] or [0.0])
    size = max(loop.size for loop in loops)
    _check_convex(loops, sizes)
    tolerance = FIT_TOLERANCE * size / across if across else FIT_TOLERANCE
    cache: dict = {}
    sweeps = [[edge_sweep(edge, tolerance, cache) for edge in loop.edges] for loop in loops]
    fit_error = across * max(s.error for row in sweeps for s in row)
    low, high = downs["bottom"], length - downs["top"]
    has_wall = high - low > 1e-12 * length
    walls = [[wall_patch(s, low, high) if has_wall else None for s in row] for row in sweeps]
    top_side = _side(sweeps, sections["top"], length, 1.0)
    bottom_side = _side(sweeps, sections["bottom"], 0.0, -1.0)
    return PadSurfaces(list(loops), sweeps, length, top_side, bottom_side, walls, fit_error, low, high,
                       pad_volume(loops, length, sections["top"], sections["bottom"]))


def _check_convex(loops: Sequence[Loop], sizes: dict) -> None:
    """Refuse a round whose across does not fit an edge's largest convex curvature (eq. 40; the largest
    curvature of congruent curves is found once: it does not change under rigid motions)."""
    found: dict = {}

    def largest(edge):
        if edge.kind != EdgeKind.CURVE:
            return edge.max_convex_curvature()
        key = CongruenceFrame(edge.curve).key(edge.curve)
        if key not in found:
            found[key] = edge.max_convex_curvature()
        return found[key]

    for name, size in sizes.items():
        if size is None:
            continue
        for k, loop in enumerate(loops):
            for index, edge in enumerate(loop.edges):
                kappa = largest(edge)
                if 1.0 - kappa * size[0] < CONVEX_MARGIN:
                    label = edge.label or f"edge {index} of loop {k}"
                    raise NoSolutionError(
                        f"{label}: the {name} round does not fit: across {size[0]:g} is not below the edge's "
                        f"smallest convex radius of curvature {1.0 / kappa:.6g} (a smaller {name} round, or a "
                        "larger rounding of the outline there)")


def _side(sweeps: list[list[EdgeSweep]], section: Optional[RoundSection], height: float, sense: float) -> PadSide:
    side = PadSide(section, height)
    across = section.across if section is not None else 0.0
    for row in sweeps:
        side.rounds.append([round_patch(s, section, height, sense) if section is not None else None for s in row])
        side.caps.append([s.row(across, height) for s in row])
    return side


def pad_volume(loops: Sequence[Loop], length: float, top: Optional[RoundSection],
               bottom: Optional[RoundSection]) -> float:
    """The exact volume of the module docstring (eq. 42)."""
    area = sum(loop.area for loop in loops)
    removed = 0.0
    for section in (top, bottom):
        if section is None:
            continue
        for loop in loops:
            removed += section.area * loop.length() - section.moment * loop.turning
    return area * length - removed
