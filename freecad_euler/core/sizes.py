"""The size kinds of a fillet: how its one size argument is measured.

A fillet's size is one of four kinds, the same in every layer: the core's keyword
argument (``setback=``), the App layer's ``SizeMode`` enumeration value (``"Setback"``),
the task panel's label and the property's description all come from the ``SizeKind``
member.

>>> SizeKind.FRACTION.value, SizeKind.FRACTION.enum_value, SizeKind.FRACTION.is_length
('fraction', 'EdgeFraction', False)
>>> size_kind_of("MinRadius") is size_kind_of("min_radius") is SizeKind.MIN_RADIUS
True
"""
from __future__ import annotations

from enum import Enum

from .errors import InputError


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 (Qt's name, found by lupdate)
    """Marks ``text`` for translation in ``context`` and returns it unchanged (FreeCAD's
    property view translates property descriptions in the "App::Property" context, its
    panels their labels in the "EulerFillet" context)."""
    return text


class SizeKind(str, Enum):
    """How a fillet's size is measured.

    The value is the core's keyword (``setback``, ``deviation``, ``fraction``,
    ``min_radius``); ``enum_value`` the App layer's ``SizeMode``; ``label`` the task panel's
    text; ``description`` the ``Size`` property's documentation; ``is_length`` whether the size
    is a length (with a unit in the panel) rather than a ratio; ``takes_pairs`` whether a
    corner may take an (in, out) pair of it.
    """

    SETBACK = "setback"
    DEVIATION = "deviation"
    FRACTION = "fraction"
    MIN_RADIUS = "min_radius"

    def __str__(self) -> str:
        return self.value

    @property
    def enum_value(self) -> str:
        return _TEXTS[self][0]

    @property
    def label(self) -> str:
        return _TEXTS[self][1]

    @property
    def description(self) -> str:
        return _TEXTS[self][2]

    @property
    def is_length(self) -> bool:
        return self is not SizeKind.FRACTION

    @property
    def takes_pairs(self) -> bool:
        """Whether a corner's size of this kind may be an (in, out) pair: only a setback may."""
        return self is SizeKind.SETBACK


_TEXTS = {
    SizeKind.SETBACK: ("Setback", QT_TRANSLATE_NOOP("EulerFillet", "Setback: corner to fillet end"),
                       QT_TRANSLATE_NOOP("App::Property",
                                         "Distance from the corner to where the fillet leaves each edge")),
    SizeKind.DEVIATION: ("Deviation", QT_TRANSLATE_NOOP("EulerFillet", "Deviation: corner to fillet middle"),
                         QT_TRANSLATE_NOOP("App::Property",
                                           "Distance from the corner to the fillet's midpoint on the bisector "
                                           "(next to a curve: to its curvature extremum)")),
    SizeKind.FRACTION: ("EdgeFraction", QT_TRANSLATE_NOOP("EulerFillet", "Fraction of each edge"),
                        QT_TRANSLATE_NOOP("App::Property",
                                          "Fraction of each adjacent edge taken by the fillet (0 < f <= 0.5 shared)")),
    SizeKind.MIN_RADIUS: ("MinRadius", QT_TRANSLATE_NOOP("EulerFillet", "Minimum radius of curvature"),
                          QT_TRANSLATE_NOOP("App::Property", "Smallest radius of curvature of each fillet")),
}

#: The size kinds in the order the App layer's enumeration and the panel list them.
SIZE_KINDS = tuple(SizeKind)
#: The App layer's SizeMode enumeration values, in that order.
SIZE_MODE_VALUES = [kind.enum_value for kind in SIZE_KINDS]


def size_kind_of(value: object) -> SizeKind:
    """The size kind named by a ``SizeKind``, its core keyword or its enumeration value
    (exactly as written: ``"setback"`` or ``"Setback"``, ``"fraction"`` or ``"EdgeFraction"``)."""
    if isinstance(value, SizeKind):
        return value
    for kind in SIZE_KINDS:
        if value == kind.value or value == kind.enum_value:
            return kind
    raise InputError(f"unknown size mode {value!r}; use one of {SIZE_MODE_VALUES}", argument="size_mode")
