"""The real-profile corpus: every profile of the documents and DXF outlines it is made of.

Sources, read where they are (never copied into the project):

* the shared corpus folder (``$EULER_CORPUS``, else ``shared/realworld-corpus`` in the
  checkout's parent or one of its ancestors; see its SOURCES.md): FreeCAD documents and DXF
  outlines of public projects;
* the example documents FreeCAD installs: FreeCAD 1.0 (Debian trixie)
  ``/usr/share/freecad/examples/examples/*.FCStd``, FreeCAD 1.1 (sid)
  ``/usr/share/doc/freecad-common/examples/*.FCStd``; Debian 12's FreeCAD 0.20 installs
  none (``dpkg -L freecad-common`` lists no example document).

A profile is one base as ``make_fillet`` takes it:

* every sketch of every document: its stored Shape (all its wires: outer profile, holes,
  open wires), with its geometry and constraints kept for edits (``SketchData``);
* every other Part feature whose shape is planar wires or faces (no solid, no shell of
  several faces): Draft objects, 2D shapes, binders of sketches;
* every DXF outline, imported headless with FreeCAD's own DXF importer (``Import.readDXF``,
  which works without the GUI on 0.20, 1.0 and 1.1; see ``_dxf_profile``): all the edges of
  the drawing as one profile of several wires.

Profiles are deduplicated by their geometry up to a rigid motion (the sorted edge lengths
and the sorted distances of the vertices from their centroid, to 1e-7 of the profile's
size): copies of a part in several documents, a binder of a sketch, count once, under the
id of their first occurrence.  The id of a profile is stable: ``source/file stem/object
name`` (``dxf`` for the drawing's edges), sources and files in sorted order.

Large profiles are not sampled away: the largest (the 1418-corner frame sheet of a Mendel90)
rounds in well under a second.  What the corpus suite samples, to stay within its time, is
the many objects of one kind in one drawing (FreeCAD 1.1's ArchDetail example alone has 80
Draft Wires and 33 Rectangles): ``corpus(sampled=True)`` keeps at most SAMPLE_PER_KIND
profiles per document and object name without its number (``Wire012`` is a ``Wire``),
evenly spread over their ids; and the edit pass makes a few edits per sketch
(``corpus_checks.EDITS_PER_SKETCH``).  ``scripts/corpus_table.py`` reads the whole corpus.

FreeCAD must be importable (``freecad_euler.app.freecad_path.add_freecad``) before this
module is imported.
"""
from __future__ import annotations

import contextlib
import functools
import hashlib
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, Optional

import numpy as np

import FreeCAD
import Part

#: The environment variable naming the shared corpus folder.
CORPUS_ENV = "EULER_CORPUS"
#: Where the shared corpus is looked for in the checkout's ancestors.
CORPUS_RELATIVE = Path("shared") / "realworld-corpus"
#: Where FreeCAD installs its example documents: 1.0 (trixie), 1.1 (sid); 0.20 has none.
EXAMPLE_FOLDERS = (Path("/usr/share/freecad/examples/examples"), Path("/usr/share/doc/freecad-common/examples"))
#: Profiles of one kind per document in the corpus suite's sample (``corpus(sampled=True)``).
SAMPLE_PER_KIND = 4
#: The relative precision of the geometry key that deduplicates profiles.
KEY_PRECISION = 1e-7
#: Out-of-plane extent (relative to the shape's size) below which a Part shape is planar.
PLANAR = 1e-9
CHECKOUT = Path(__file__).resolve().parents[2]


def corpus_folder() -> Optional[Path]:
    """The shared corpus folder, or None where it is absent."""
    named = os.environ.get(CORPUS_ENV)
    if named:
        return Path(named) if Path(named).is_dir() else None
    for parent in CHECKOUT.parents:
        if (parent / CORPUS_RELATIVE).is_dir():
            return parent / CORPUS_RELATIVE
    return None


def example_folder() -> Optional[Path]:
    """The folder of FreeCAD's installed example documents, or None (FreeCAD 0.20 on Debian 12)."""
    return next((folder for folder in EXAMPLE_FOLDERS if any(folder.glob("*.FCStd"))), None)


def absent_reason() -> Optional[str]:
    """Why there is no corpus to read (for a clean skip), or None."""
    if corpus_folder() is None and example_folder() is None:
        return (f"no corpus: the shared folder {CORPUS_RELATIVE} is not in the checkout's ancestors (set "
                f"${CORPUS_ENV}) and this FreeCAD installs no example documents")
    return None


def source_files() -> list[tuple[str, Path]]:
    """(source name, file) of every document and DXF drawing, sorted."""
    found = []
    shared = corpus_folder()
    if shared is not None:
        for path in sorted(p for p in shared.rglob("*") if p.is_file()):
            if path.suffix.lower() in (".fcstd", ".dxf"):
                found.append((path.parent.name, path))
    examples = example_folder()
    if examples is not None:
        found += [("freecad-examples", p) for p in sorted(examples.glob("*.FCStd"))]
    return found


@dataclass
class SketchData:
    """What a sketch profile is made of, for editing a copy: its geometry (construction
    flags kept) and the constraints that refer to its own geometry only (external geometry
    is not copied)."""

    geometry: list
    construction: list
    constraints: list


@dataclass
class CorpusProfile:
    """One profile of the corpus: ``id`` (stable), ``source`` (folder or ``freecad-examples``),
    ``file``, ``kind`` (``sketch``, ``part`` or ``dxf``), ``shape`` (placed as in its
    document), ``sketch`` (the sketch's data, sketches only) and ``copies`` (the ids of the
    same geometry elsewhere)."""

    id: str
    source: str
    file: str
    kind: str
    shape: Part.Shape
    sketch: Optional[SketchData] = None
    copies: list = field(default_factory=list)

    @property
    def wires(self) -> int:
        return len(self.shape.Wires)

    @property
    def edges(self) -> int:
        return len(self.shape.Edges)


def geometry_key(shape: Part.Shape) -> str:
    """A digest of the shape's geometry up to a rigid motion (module docstring)."""
    points = np.array([tuple(v.Point) for v in shape.Vertexes], dtype=float).reshape(-1, 3)
    lengths = np.sort([e.Length for e in shape.Edges])
    span = max(float(np.ptp(points, axis=0).max()) if len(points) else 0.0, float(lengths[-1]), 1e-300)
    radii = np.sort(np.linalg.norm(points - points.mean(axis=0), axis=1)) if len(points) else np.zeros(0)
    values = np.round(np.concatenate([lengths, radii]) / (KEY_PRECISION * span)).astype(np.int64)
    return hashlib.sha1(values.tobytes() + str(len(lengths)).encode()).hexdigest()


def is_planar_profile(shape: Part.Shape) -> bool:
    """A Part shape that is a profile: edges, no solid, at most one face per shell, in one plane."""
    if shape.isNull() or not shape.Edges or shape.Solids or any(len(s.Faces) > 1 for s in shape.Shells):
        return False
    points = np.array([tuple(p) for e in shape.Edges for p in e.discretize(5)], dtype=float)
    centred = points - points.mean(axis=0)
    span = float(np.ptp(points, axis=0).max())
    if span <= 0.0:
        return False
    normal = np.linalg.svd(centred, full_matrices=False)[2][-1]
    return bool(np.abs(centred @ normal).max() <= PLANAR * span)


def _sketch_data(sketch) -> SketchData:
    geometry = [g.copy() for g in sketch.Geometry]
    construction = [bool(sketch.getConstruction(i)) for i in range(len(geometry))]
    constraints = [c for c in sketch.Constraints
                   if all(g >= -2 or g == -2000 for g in (c.First, c.Second, c.Third))]
    return SketchData(geometry, construction, constraints)


@contextlib.contextmanager
def quiet_console() -> Iterator[None]:
    """FreeCAD's console warnings, errors and messages off (opening documents of workbenches
    that are not installed prints about their missing modules)."""
    kinds = ("Wrn", "Err", "Msg", "Log")
    saved = {kind: bool(FreeCAD.Console.GetStatus("Console", kind)) for kind in kinds}
    for kind in kinds:
        FreeCAD.Console.SetStatus("Console", kind, False)
    try:
        yield
    finally:
        for kind, on in saved.items():
            FreeCAD.Console.SetStatus("Console", kind, on)


def plain_copy(shape: Part.Shape) -> Part.Shape:
    """The shape through its BRep text: the same geometry and placement without the
    element map of the document it came from (on FreeCAD 1.x a map of a closed document
    makes OpenCASCADE-level operations print "hasher mismatch" in another document)."""
    copy = Part.Shape()
    copy.importBrepFromString(shape.exportBrepToString())
    return copy


def _document_profiles(source: str, path: Path) -> Iterator[CorpusProfile]:
    doc = FreeCAD.openDocument(str(path), True)
    try:
        for obj in sorted(doc.Objects, key=lambda o: o.Name):
            shape = getattr(obj, "Shape", None)
            if shape is None or not isinstance(shape, Part.Shape) or shape.isNull() or not shape.Edges:
                continue
            ident = f"{source}/{path.stem}/{obj.Name}"
            if obj.TypeId == "Sketcher::SketchObject":
                yield CorpusProfile(ident, source, path.name, "sketch", plain_copy(shape), _sketch_data(obj))
            elif obj.isDerivedFrom("Part::Feature") and is_planar_profile(shape):
                yield CorpusProfile(ident, source, path.name, "part", plain_copy(shape))
    finally:
        FreeCAD.closeDocument(doc.Name)


def _dxf_profile(source: str, path: Path) -> Iterator[CorpusProfile]:
    """The drawing's edges, imported headless by FreeCAD's own DXF importer (``Import.readDXF``,
    which Draft's ``importDXF.insert`` calls; on 1.0 that first tries ``import ImportGui``, which
    a console refuses).  On FreeCAD 1.0 the importer fails ("returned a result with an
    exception set") until ``Part.getShape`` has run once in the process: ``_warm_up``."""
    import Import

    _warm_up()
    doc = FreeCAD.newDocument("CorpusDxf")
    try:
        Import.readDXF(str(path), doc.Name, True)
        edges = [e for o in doc.Objects if isinstance(getattr(o, "Shape", None), Part.Shape)
                 for e in o.Shape.Edges]
    finally:
        FreeCAD.closeDocument(doc.Name)
    if edges:
        yield CorpusProfile(f"{source}/{path.stem}/dxf", source, path.name, "dxf", plain_copy(Part.Compound(edges)))


@functools.lru_cache(maxsize=None)
def _warm_up() -> None:
    """Run ``Part.getShape`` once (what FreeCAD 1.0's DXF importer needs run before it, headless)."""
    doc = FreeCAD.newDocument("CorpusWarmUp")
    try:
        box = doc.addObject("Part::Feature", "Box")
        box.Shape = Part.makeBox(1, 1, 1)
        Part.getShape(box)
    finally:
        FreeCAD.closeDocument(doc.Name)


def read_corpus() -> list[CorpusProfile]:
    """Every profile of the corpus, deduplicated, in a stable order (module docstring)."""
    profiles: dict[str, CorpusProfile] = {}
    with quiet_console():
        for source, path in source_files():
            read = _dxf_profile if path.suffix.lower() == ".dxf" else _document_profiles
            for profile in read(source, path):
                key = geometry_key(profile.shape)
                if key in profiles:
                    profiles[key].copies.append(profile.id)
                else:
                    profiles[key] = profile
    return list(profiles.values())


@functools.lru_cache(maxsize=None)
def corpus(sampled: bool = False) -> tuple[CorpusProfile, ...]:
    """``read_corpus()``, read once per process (empty where the corpus is absent);
    ``sampled``: at most SAMPLE_PER_KIND profiles of one kind per document (module docstring)."""
    if absent_reason():
        return ()
    if not sampled:
        return tuple(read_corpus())
    groups: dict[tuple[str, str], list[CorpusProfile]] = {}
    for profile in corpus():
        name = profile.id.rsplit("/", 1)[-1].rstrip("0123456789")
        groups.setdefault((profile.source + "/" + profile.file, name), []).append(profile)
    kept = set()
    for members in groups.values():
        picks = np.linspace(0, len(members) - 1, min(len(members), SAMPLE_PER_KIND)).round().astype(int)
        kept.update(members[int(k)].id for k in picks)
    return tuple(p for p in corpus() if p.id in kept)
