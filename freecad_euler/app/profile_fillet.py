"""Round every wire of a profile with the core's pipeline, and build the rounded shape.

Each wire of the profile (``profile.read_profile``) is one call of ``core.fillet_path`` with
the corners asked for on it.  With no corner listed or picked, every corner of every wire is
rounded; a corner no fillet fits is left sharp and reported (``skip_refused``), there and
wherever several corners are asked for, while the others are rounded.  A corner asked for
alone (the one listed or picked) that cannot be rounded refuses the fillet, naming it, and
so does a fillet where no corner asked for can be rounded.
The records of the corners are numbered as the profile numbers them (``ProfileWire.first``
onward) and errors name a corner by its number and vertex, ``corner 5 (Vertex7)``.
"""
from __future__ import annotations

import dataclasses
import numbers
from dataclasses import dataclass
from typing import Optional

import FreeCAD
import Part

from freecad_euler.app.fillet_options import FilletOptions
from freecad_euler.app.part_curves import edges_to_wire, segment_curve, segments_to_wire
from freecad_euler.app.profile import Profile, ProfileWire
from freecad_euler.core import CornerRecord, CurveStretch, RoundedPath, fillet_path
from freecad_euler.core.fillets.rounded import CornerStatuses
from freecad_euler.core.errors import EulerFilletError, InputError


@dataclass
class ProfileFillet(CornerStatuses):
    """A rounded profile: per wire its RoundedPath (None where no corner of it was asked for),
    and a CornerRecord per corner asked for, by profile number."""

    profile: Profile
    paths: list[Optional[RoundedPath]]
    corners: dict[int, CornerRecord]
    asked: list[int] = dataclasses.field(default_factory=list)   # the corners listed or picked

    def shape(self) -> Part.Shape:
        """The rounded wires (one ``Part.Wire``, or a compound of them), placed as the base."""
        wires = [wire_shape(wire, path) for wire, path in zip(self.profile.wires, self.paths)]
        shape = wires[0] if len(wires) == 1 else Part.Compound(wires)
        shape.Placement = self.profile.placement
        return shape


def wire_shape(wire: ProfileWire, path: Optional[RoundedPath]) -> Part.Wire:
    """A wire of the profile, rounded (path) or as it was; a rounded path's fillets and lines
    from their records, the kept stretches of curved edges cut from the base's own curves."""
    if wire.loop is not None:
        return Part.Wire([wire.loop])
    if path is None:
        return edges_to_wire([wire.curves[k].edge if k in wire.curves else _line(wire, k)
                              for k in range(len(wire.points) if wire.closed else len(wire.points) - 1)])
    if not wire.curves:
        return segments_to_wire(path.segments, path.closed)
    return edges_to_wire([wire.curves[piece.edge].piece(piece.start, piece.end) if isinstance(piece, CurveStretch)
                          else segment_curve(piece).toShape() for piece in path.segments])


def _line(wire: ProfileWire, k: int) -> Part.Edge:
    a, b = wire.points[k], wire.points[(k + 1) % len(wire.points)]
    return Part.LineSegment(FreeCAD.Vector(*a, *([0.0] * (3 - len(a)))),
                            FreeCAD.Vector(*b, *([0.0] * (3 - len(b))))).toShape()


def corner_numbers(corners: tuple, profile: Profile) -> list[int]:
    """Corners listed by profile number or vertex name -> profile numbers, in the order given."""
    named = any(isinstance(corner, str) for corner in corners)
    names = {name: k for k, name in enumerate(profile.names)} if named else {}
    count = sum(len(wire.points) for wire in profile.wires)
    allowed = set(profile.corners)
    found = []
    for corner in corners:
        if isinstance(corner, str) and corner.startswith("Vertex"):
            if corner not in names:
                raise InputError(f"{corner} is not a vertex of the profile", argument="corners", context=profile.label)
            corner = names[corner]
        elif isinstance(corner, bool) or not isinstance(corner, numbers.Integral):
            raise InputError(f"corner indices must be integers or vertex names such as 'Vertex3', got {corner!r}",
                             argument="corners", context=profile.label)
        corner = int(corner)
        if corner not in allowed:
            where = "an end point of an open wire, or on a closed curve" if 0 <= corner < count else \
                f"out of range 0..{count - 1}"
            raise InputError(f"cannot be rounded, it is {where}; leave the corner out of the corners (the "
                             f"profile's corners are {_ranges(profile.corners)})", argument="corners",
                             corner=profile.corner_name(corner), context=profile.label)
        found.append(corner)
    return found


def _ranges(numbers: list[int]) -> str:
    """Sorted numbers as ranges: ``0-3, 5, 8-9``."""
    runs: list[list[int]] = []
    for k in sorted(numbers):
        if runs and k == runs[-1][1] + 1:
            runs[-1][1] = k
        else:
            runs.append([k, k])
    return ", ".join(f"{a}" if a == b else f"{a}-{b}" for a, b in runs) or "none"


def corner_sizes(profile: Profile, options: FilletOptions) -> tuple[list[int], dict[int, object]]:
    """(the corners asked for, {corner: its own size entry, 0 resolved to the common size}):
    the corners listed or picked, and the per-corner sizes they follow."""
    listed = corner_numbers(options.corners, profile)
    asked = sorted(set(listed) | set(profile.picked))
    follows = listed or profile.picked          # the corners per-corner sizes are given for
    if options.corner_sizes and len(options.corner_sizes) != len(follows):
        which = "entry of corners" if listed else "corner picked on the base"
        raise InputError(f"corner_sizes: {len(options.corner_sizes)} values for {len(follows)} corners; give one "
                         f"per {which} (0 = the common size)", argument="corner_sizes", context=profile.label)
    per_corner: dict[int, object] = {}
    for corner, entry in zip(follows, options.corner_sizes):
        value = options.resolved(entry)
        if per_corner.setdefault(corner, value) != value:
            raise InputError("listed twice in corners with different sizes", argument="corner_sizes",
                             corner=profile.corner_name(corner), context=profile.label)
    return asked, per_corner


def round_profile(profile: Profile, options: FilletOptions) -> ProfileFillet:
    """Round the profile's corners asked for (module docstring) with ``options``."""
    profile.check_has_corners()
    asked, per_corner = corner_sizes(profile, options)
    paths: list[Optional[RoundedPath]] = []
    records: dict[int, CornerRecord] = {}
    for wire in profile.wires:
        own = set(wire.corners)
        wanted = [c for c in (asked or wire.corners) if c in own]
        if not wanted:
            paths.append(None)
            continue
        sizes = [per_corner.get(c, options.size) for c in wanted] if per_corner else options.size
        try:
            path = fillet_path(wire.points, wire.curves, closed=wire.closed, method=options.method,
                               corners=[c - wire.first for c in wanted], polygon_size=options.polygon_size,
                               max_polygon_size=options.max_polygon_size, skip_refused=len(asked) != 1,
                               **{options.size_kind.value: sizes})
        except EulerFilletError as exc:
            corner = exc.corner
            named = exc.at_corner(profile.corner_name(wire.first + corner)) if isinstance(corner, int) else exc
            raise named.within(profile.label) from None
        paths.append(path)
        for vertex, record in path.corners.items():
            number = wire.first + vertex
            reason = record.reason
            if reason is not None:
                reason = reason.at_corner(profile.corner_name(number)).within(profile.label)
            records[number] = dataclasses.replace(record, vertex=number, reason=reason)
    result = ProfileFillet(profile, paths, dict(sorted(records.items())), asked)
    if records and not result.rounded and result.refused:
        raise next(iter(result.refused.values()))       # nothing fits: the fillet is refused
    return result
