"""What each in-sketch Euler fillet is, recorded on the sketch itself (property group "Euler fillets").

``fillet_sketch`` keeps the sketch's sharp profile as the solver's geometry: every edge next
to a rounded corner becomes construction geometry (its *defining edge*, which keeps every
constraint the user put on it), and what the sketch shows -- the trimmed *piece* of each
defining edge and each corner's fillet curve -- is derived geometry, blocked, laid again
from the corners after each solve (``sketch_lay``, ``sketch_relay``).  The records say
which geometry is which and how each corner is rounded; they are dynamic properties of the
sketch, so they are saved with the document, undone and redone with the sketch's geometry:

* ``EulerFilletCorners``: per fillet, its corner as four numbers -- the incoming defining
  edge (geometry index) and its point at the corner (1 start, 2 end), the outgoing edge and
  its point;
* ``EulerFilletGeometry``: per fillet, the geometry index of its curve;
* ``EulerFilletMethods``, ``EulerFilletSizeModes``, ``EulerFilletSizes``,
  ``EulerFilletSizesOut`` (the setback along the outgoing edge; the same as the size where
  the corner is symmetric), ``EulerFilletPolygonSizes`` (0 = automatic),
  ``EulerFilletMaxPolygonSizes``: per fillet, its options as ``make_fillet`` takes them
  (editable: the fillets are laid again when they change);
* ``EulerFilletPieces``: per defining edge, two numbers -- its geometry index and the index
  of its piece.

Geometry indices are what the file keeps (FreeCAD 0.20 gives the geometry new ids when a
document is opened); ``sketch_relay`` follows them when geometry is deleted.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Optional

import FreeCAD

#: Marks property descriptions for translation (as ``feature_proxy`` does; this module stays
#: light: the document observer that imports it is installed when FreeCAD starts).
QT_TRANSLATE_NOOP = FreeCAD.Qt.QT_TRANSLATE_NOOP

GROUP = "Euler fillets"
START, END = 1, 2                 # Sketcher point positions

#: (type, name, description) of the record properties, in the order they are written.
PROPERTIES = (
    ("App::PropertyIntegerList", "EulerFilletCorners",
     QT_TRANSLATE_NOOP("App::Property", "Corner of each in-sketch Euler fillet: incoming edge, its point at the "
                                        "corner (1 start, 2 end), outgoing edge, its point (four numbers per fillet)")),
    ("App::PropertyIntegerList", "EulerFilletGeometry",
     QT_TRANSLATE_NOOP("App::Property", "Geometry index of each fillet's curve")),
    ("App::PropertyStringList", "EulerFilletMethods",
     QT_TRANSLATE_NOOP("App::Property", "Method of each fillet: Bezier or BSpline")),
    ("App::PropertyStringList", "EulerFilletSizeModes",
     QT_TRANSLATE_NOOP("App::Property", "How each fillet's size is measured: Setback, Deviation, EdgeFraction, "
                                        "MinRadius")),
    ("App::PropertyFloatList", "EulerFilletSizes",
     QT_TRANSLATE_NOOP("App::Property", "Size of each fillet (the setback along the incoming edge in Setback mode)")),
    ("App::PropertyFloatList", "EulerFilletSizesOut",
     QT_TRANSLATE_NOOP("App::Property", "Setback along the outgoing edge of each fillet (the same as its size where "
                                        "the corner is symmetric)")),
    ("App::PropertyIntegerList", "EulerFilletPolygonSizes",
     QT_TRANSLATE_NOOP("App::Property", "Euler polygon size n of each fillet: 0 = the smallest with monotone "
                                        "curvature")),
    ("App::PropertyIntegerList", "EulerFilletMaxPolygonSizes",
     QT_TRANSLATE_NOOP("App::Property", "Largest Euler polygon size tried for each fillet")),
    ("App::PropertyIntegerList", "EulerFilletPieces",
     QT_TRANSLATE_NOOP("App::Property", "Each defining (construction) edge and the geometry index of the piece of "
                                        "it that the sketch shows (two numbers per edge)")),
)
NAMES = tuple(name for _, name, _ in PROPERTIES)
#: The record properties that say which geometry is which: read-only in the property view.
STRUCTURE = ("EulerFilletCorners", "EulerFilletGeometry", "EulerFilletPieces")
READ_ONLY = 1


@dataclass(frozen=True)
class FilletRecord:
    """One in-sketch fillet: its corner (the defining edges and their points at it), the
    geometry index of its curve and its options (as ``make_fillet`` takes them)."""

    edge_in: int
    pos_in: int
    edge_out: int
    pos_out: int
    geometry: int
    method: str = "Bezier"
    size_mode: str = "Setback"
    size: float = 1.0
    size_out: float = 1.0
    polygon_size: int = 0
    max_polygon_size: int = 20

    @property
    def ends(self) -> tuple[tuple[int, int], tuple[int, int]]:
        """((edge_in, pos_in), (edge_out, pos_out))."""
        return (self.edge_in, self.pos_in), (self.edge_out, self.pos_out)

    def reversed(self) -> "FilletRecord":
        """The same fillet with its edges swapped (its setbacks follow them)."""
        return replace(self, edge_in=self.edge_out, pos_in=self.pos_out, edge_out=self.edge_in, pos_out=self.pos_in,
                       size=self.size_out, size_out=self.size)

    def size_entry(self, reverse: bool = False) -> object:
        """The size for the core: a number, or an (in, out) pair of setbacks (swapped when the
        path runs from the outgoing edge)."""
        if self.size == self.size_out:
            return self.size
        return (self.size_out, self.size) if reverse else (self.size, self.size_out)

    def group(self) -> tuple:
        """What one ``fillet_path`` call has in common: method, size mode, polygon sizes."""
        return self.method, self.size_mode, self.polygon_size, self.max_polygon_size


@dataclass
class SketchRecords:
    """Every in-sketch fillet of a sketch and the piece of each defining edge."""

    fillets: list[FilletRecord] = field(default_factory=list)
    pieces: dict[int, int] = field(default_factory=dict)      # defining edge -> piece geometry

    @property
    def derived(self) -> set[int]:
        """The geometry the records lay: pieces and fillet curves."""
        return set(self.pieces.values()) | {f.geometry for f in self.fillets}

    @property
    def defining(self) -> set[int]:
        return set(self.pieces)

    def at_corner(self, ends) -> Optional[int]:
        """The index of the fillet at the corner of these two edge ends (either order), or None."""
        wanted = set(ends)
        return next((k for k, f in enumerate(self.fillets) if set(f.ends) == wanted), None)

    def key(self) -> tuple:
        return tuple(self.fillets), tuple(sorted(self.pieces.items()))

    def remapped(self, index: dict[int, int]) -> "SketchRecords":
        """The records with geometry indices renumbered by ``index`` (old -> new); a fillet whose
        curve or corner edge is gone (not in ``index``) is dropped, and so is a piece that is gone."""
        fillets = [replace(f, edge_in=index[f.edge_in], edge_out=index[f.edge_out], geometry=index[f.geometry])
                   for f in self.fillets if {f.edge_in, f.edge_out, f.geometry} <= set(index)]
        pieces = {index[edge]: index[piece] for edge, piece in self.pieces.items() if edge in index and piece in index}
        return SketchRecords(fillets, pieces)


def has_records(sketch) -> bool:
    """Whether the sketch has in-sketch Euler fillets recorded."""
    return bool(getattr(sketch, "EulerFilletGeometry", None))


def read_records(sketch) -> SketchRecords:
    """The sketch's records (empty where it has none, or where they do not hold together:
    a message says so)."""
    if not hasattr(sketch, "EulerFilletCorners"):
        return SketchRecords()
    values = {name: list(getattr(sketch, name)) for name in NAMES}
    corners, geometry = values["EulerFilletCorners"], values["EulerFilletGeometry"]
    count = len(geometry)
    lengths = [len(values[name]) for name in NAMES[2:-1]]
    if len(corners) != 4 * count or any(n != count for n in lengths) or len(values["EulerFilletPieces"]) % 2:
        FreeCAD.Console.PrintWarning(f"{sketch.Label}: the Euler fillet records ({GROUP}) do not hold together "
                                     "(lists of different lengths); the fillets are not laid again\n")
        return SketchRecords()
    fillets = [FilletRecord(*corners[4 * k: 4 * k + 4], geometry[k], values["EulerFilletMethods"][k],
                            values["EulerFilletSizeModes"][k], values["EulerFilletSizes"][k],
                            values["EulerFilletSizesOut"][k], values["EulerFilletPolygonSizes"][k],
                            values["EulerFilletMaxPolygonSizes"][k]) for k in range(count)]
    pieces = values["EulerFilletPieces"]
    return SketchRecords(fillets, dict(zip(pieces[0::2], pieces[1::2])))


def record_values(records: SketchRecords) -> dict:
    """{property name: value} of records."""
    fillets = records.fillets
    return {"EulerFilletCorners": [v for f in fillets for v in (f.edge_in, f.pos_in, f.edge_out, f.pos_out)],
            "EulerFilletGeometry": [f.geometry for f in fillets],
            "EulerFilletMethods": [f.method for f in fillets],
            "EulerFilletSizeModes": [f.size_mode for f in fillets],
            "EulerFilletSizes": [float(f.size) for f in fillets],
            "EulerFilletSizesOut": [float(f.size_out) for f in fillets],
            "EulerFilletPolygonSizes": [int(f.polygon_size) for f in fillets],
            "EulerFilletMaxPolygonSizes": [int(f.max_polygon_size) for f in fillets],
            "EulerFilletPieces": [v for item in sorted(records.pieces.items()) for v in item]}


def write_records(sketch, records: SketchRecords) -> list[str]:
    """Write the records on the sketch (adding the properties it lacks) -> the names added."""
    added = []
    for type_name, name, doc in PROPERTIES:
        if not hasattr(sketch, name):
            sketch.addProperty(type_name, name, GROUP, doc)
            if name in STRUCTURE:
                sketch.setEditorMode(name, READ_ONLY)
            added.append(name)
    for name, value in record_values(records).items():
        if list(getattr(sketch, name)) != value:
            setattr(sketch, name, value)
    return added


def remove_properties(sketch, names) -> None:
    """Remove record properties (those a failed ``fillet_sketch`` added)."""
    for name in names:
        if hasattr(sketch, name):
            sketch.removeProperty(name)
