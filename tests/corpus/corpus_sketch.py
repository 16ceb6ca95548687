"""Round a corpus sketch in place with ``fillet_sketch`` as a user would, and check what it left.

Each sketch profile is rounded on a copy of its sketch in a document of its own
(``corpus_checks.sketch_copy``; a sketch that does not solve back without its external
geometry is rounded in its own document, opened and closed unsaved: the corpus is read-only)
at every corner of its sharp profile, a setback of SETBACK_FRACTION of the shorter edge next
to each (``corpus_checks.profile_corners``), by each method.  The outcome (``SketchOutcome``,
an ``Outcome`` with the sketch's own checks) records:

* a refusal: its class (an ``EulerFilletError`` subclass, or raw), whether its message names
  the corner and says what fits (``corpus_checks.actionable``), and whether the sketch was
  left exactly as it was (geometry with construction flags, constraints, records);
* a success: ``sketch.solve()``, the solver's reports (Conflicting, Redundant,
  PartiallyRedundant, MalformedConstraints where this FreeCAD has them) and what FreeCAD
  printed (beside the workbench's report of corners left sharp or tangent), each beyond what
  the sketch reported and printed on its own solve before; a recompute after it valid; the
  joints and fillets of the sketch's shape measured as an EulerFillet's are
  (``corpus_checks.measure_shape``);
* for every corner left sharp or refused (and, for a sketch refused whole as branched, the
  first corner of two edges): whether the Sketcher's own trimming arc fillet rounds it on a
  fresh copy with a comparable size (``arc_fillet_rounds``: the arc whose tangent points are
  at the same setback).
"""
from __future__ import annotations

import contextlib
import math
import time
from dataclasses import dataclass, field
from typing import Iterator, Optional

import numpy as np

import FreeCAD
import Part

import freecad_euler
from freecad_euler.app.profile import corner_edges
from freecad_euler.app.sketch_fillet import _sketch_profile, sketch_state
from freecad_euler.app.sketch_records import NAMES, read_records
from freecad_euler.core.errors import EulerFilletError

import corpus_checks
import corpus_reader
from corpus_measures import base_poles

#: The solver's reports of a sketch (FreeCAD 1.x; 0.20 has none of them but MalformedConstraints).
SOLVER_REPORTS = ("Conflicting", "Redundant", "PartiallyRedundant", "MalformedConstraints")
#: Printed words that are the solver's complaints.
COMPLAINTS = ("redundant", "conflicting", "malformed", "over-constrained")
#: Candidate corners the arc fillet is tried at in a sketch refused whole (branched).
BRANCHED_TRIES = 3


@dataclass
class SketchOutcome(corpus_checks.Outcome):
    """``Outcome`` of fillet_sketch (module docstring): ``where`` (``copy`` or ``document``),
    ``solved`` (solve() after), ``reports`` (solver reports and complaints it added),
    ``changed`` (a refusal that changed the sketch), ``shown`` (fillet curves the sketch
    shows), ``arc_rounds`` (corners refused that the arc fillet rounds: (number or vertex,
    radius))."""

    where: str = "copy"
    solved: int = 0
    reports: list = field(default_factory=list)
    changed: bool = False
    shown: int = 0
    arc_rounds: list = field(default_factory=list)

    def problems(self) -> list[str]:
        found = super().problems()
        if self.status in ("rounded", "partial"):
            if self.solved != 0:
                found.append(f"solve() returns {self.solved} after rounding")
            if self.measures.fillets != self.shown:
                found.append(f"{self.measures.fillets} fillets measured on the shape, {self.shown} shown")
        if self.reports:
            found.append(f"solver reports: {self.reports[:3]}")
        if self.changed:
            found.append("the refusal changed the sketch")
        return found


def _records(sketch) -> dict:
    return {n: list(getattr(sketch, n)) for n in NAMES if hasattr(sketch, n)}


def _reports(sketch) -> set:
    return {(name, str(v)) for name in SOLVER_REPORTS for v in getattr(sketch, name, [])}


@contextlib.contextmanager
def placed_sketch(profile) -> Iterator[tuple[object, str]]:
    """(sketch, where) to round: a copy in a new document, else the sketch in its own
    document (opened, closed unsaved)."""
    doc = FreeCAD.newDocument("CorpusSketch")
    try:
        sketch = corpus_checks.sketch_copy(doc, profile)
        if sketch is not None:
            yield sketch, "copy"
            return
    finally:
        FreeCAD.closeDocument(doc.Name)
    path = next(p for s, p in corpus_reader.source_files() if s == profile.source and p.name == profile.file)
    with corpus_reader.quiet_console():
        doc = FreeCAD.openDocument(str(path), True)
    try:
        sketch = doc.getObject(profile.id.rsplit("/", 1)[-1])
        with corpus_reader.quiet_console():
            sketch.touch()
            doc.recompute([sketch])
        yield sketch, "document"
    finally:
        FreeCAD.closeDocument(doc.Name)


def _corner_ends(sketch):
    """(profile corners with setbacks, {number: (geometry, point position, radius)}) of the
    sketch's sharp profile; the radius is the arc's whose tangent points are at the setback."""
    profile, owners, forward = _sketch_profile(sketch, read_records(sketch))
    corners = corpus_checks.profile_corners(profile)
    setbacks = {c.number: c for c in corners}
    ends = {}
    for c in corner_edges(profile):
        w = next(i for i, wire in enumerate(profile.wires) if wire is c.wire)
        corner = setbacks[c.number]
        turning = math.acos(float(np.clip(corner.t_in @ corner.t_out, -1.0, 1.0)))
        radius = corner.setback / math.tan(0.5 * turning) if turning > 1e-9 else math.inf
        ends[c.number] = (owners[w][c.k_in], 2 if forward[w][c.k_in] else 1, radius)
    return corners, ends


def sketch_outcome(profile, method: str) -> SketchOutcome:
    """fillet_sketch of the corpus sketch at every corner (module docstring)."""
    outcome = SketchOutcome(profile.id, method)
    with placed_sketch(profile) as (sketch, where):
        outcome.where = where
        doc = sketch.Document
        with corpus_checks.console_output() as own:      # what the sketch prints on its own solve
            sketch.solve()
            sketch.touch()
            doc.recompute([sketch])
        before, records, reports = sketch_state(sketch), _records(sketch), _reports(sketch)
        corners, ends = [], {}
        with corpus_checks.console_output() as printed:
            started, cpu = time.perf_counter(), time.process_time()
            try:
                try:
                    corners, ends = _corner_ends(sketch)
                except EulerFilletError:
                    pass            # fillet_sketch says why (branched, no corner)
                outcome.corners = len(corners)
                asked = {"corners": [c.number for c in corners], "corner_sizes": [c.setback for c in corners]}
                freecad_euler.fillet_sketch(sketch, method=method, size_mode="Setback", size=1.0,
                                                   **(asked if corners else {}))
            except EulerFilletError as error:
                outcome.status, outcome.error, outcome.error_type = "refused", str(error), type(error).__name__
            except Exception as error:     # noqa: BLE001  (a raw exception is what this records)
                outcome.status, outcome.error, outcome.error_type = "raw", str(error), type(error).__name__
            finally:
                outcome.seconds = time.perf_counter() - started
                outcome.cpu = time.process_time() - cpu
            if outcome.status == "rounded":
                outcome.solved = sketch.solve()
                sketch.touch()
                doc.recompute()
                if "Invalid" in sketch.State:
                    outcome.reports.append("invalid after a recompute")
        outcome.printed = [line for line in printed if line not in own and not corpus_checks.is_own_report(line, None)]
        outcome.reports += [word for line in outcome.printed for word in COMPLAINTS if word in line.lower()]
        outcome.reports += sorted(_reports(sketch) - reports)
        outcome.refusals = [line[:-len(" -- left sharp")] for line in printed if line.endswith(" -- left sharp")]
        if outcome.status != "rounded":
            outcome.changed = sketch_state(sketch) != before or _records(sketch) != records
        else:
            _measure(sketch, corners, outcome)
    refused = [int(m.group(0).split()[1]) for m in map(corpus_checks.CORNER_NAME.search, outcome.messages) if m]
    if refused or (outcome.status == "refused" and "branched" in outcome.error):
        outcome.arc_rounds = arc_fillet_rounds(profile, refused)
    return outcome


def _measure(sketch, corners, outcome: SketchOutcome) -> None:
    """The rounded sketch's shape measured in its own frame (corpus_checks.measure_shape)."""
    fillets = {r.geometry for r in read_records(sketch).fillets if not sketch.getConstruction(r.geometry)}
    outcome.rounded = outcome.shown = len(fillets)
    if outcome.refusals:
        outcome.status = "partial"
    geometry = sketch.Geometry
    kept = [geometry[i].toShape() for i in range(len(geometry)) if i not in fillets and not sketch.getConstruction(i)
            and not isinstance(geometry[i], Part.Point)]
    shape = sketch.Shape.copy()
    shape.Placement = FreeCAD.Placement()
    # each fillet is matched to the corner nearest to its apex: every corner may be passed
    corpus_checks.measure_shape(shape, np.array([0.0, 0.0, 1.0]), base_poles(Part.Compound(kept)), corners,
                                outcome.measures)


def arc_fillet_rounds(profile, numbers: list[int]) -> list[tuple]:
    """The corners of ``numbers`` (none: the first BRANCHED_TRIES corners of two edges of a
    branched sketch) where the Sketcher's trimming arc fillet, tried on a fresh copy each,
    rounds the corner and the sketch solves: [(corner, radius)]."""
    found = []
    candidates = list(numbers) if numbers else [None] * BRANCHED_TRIES
    for k, number in enumerate(candidates):
        with placed_sketch(profile) as (sketch, _), corpus_reader.quiet_console():
            where = _branched_corner(sketch, k) if number is None else _corner_ends(sketch)[1].get(number)
            if where is None or not math.isfinite(where[2]):
                continue
            geo, pos, radius = where[:3]
            count = len(sketch.Geometry)
            try:
                sketch.fillet(geo, pos, radius, True)
            except (ValueError, RuntimeError, Part.OCCError):
                continue
            if len(sketch.Geometry) > count and sketch.solve() == 0:
                found.append((number if number is not None else f"Vertex at {where[3]}", radius))
                if number is None:
                    break
    return found


def _branched_corner(sketch, k: int) -> Optional[tuple]:
    """The k-th point of the sketch's normal geometry where exactly two edge ends meet at an
    angle: (geometry, position, radius of a 20 % setback, point)."""
    geometry = sketch.Geometry
    edges = [i for i, g in enumerate(geometry) if not sketch.getConstruction(i) and not isinstance(g, Part.Point)
             and hasattr(g, "StartPoint")]
    ends = [(i, pos, geometry[i].StartPoint if pos == 1 else geometry[i].EndPoint) for i in edges for pos in (1, 2)]
    size = max((geometry[i].length() for i in edges), default=1.0)
    seen = 0
    for n, (i, pos, point) in enumerate(ends):
        meeting = [(j, q) for j, q, other in ends if (other - point).Length <= 1e-9 * size]
        if len(meeting) != 2 or meeting[0] != (i, pos):
            continue
        (a, pa), (b, pb) = meeting
        tangents = [_end_tangent(geometry[a], pa), _end_tangent(geometry[b], pb)]
        turning = math.pi - tangents[0].getAngle(tangents[1])
        if turning <= 1e-6 or turning >= math.pi - 1e-6:
            continue
        if seen == k:
            setback = corpus_checks.SETBACK_FRACTION * min(geometry[a].length(), geometry[b].length())
            return a, pa, setback / math.tan(0.5 * turning), tuple(point)
        seen += 1
    return None


def _end_tangent(curve, pos: int):
    """The unit tangent of a sketch curve at its end ``pos``, pointing away from that end."""
    u = curve.FirstParameter if pos == 1 else curve.LastParameter
    t = curve.tangent(u)[0]
    return t if pos == 1 else -t
