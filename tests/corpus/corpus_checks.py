"""Round a corpus profile with ``make_fillet`` as a user would, and measure what it wrote.

Each profile is rounded at every corner with a setback of SETBACK_FRACTION of the shorter
edge next to that corner (per corner: ``corner_sizes``), by each method.  The outcome
(``Outcome``) is measured on the FreeCAD edges of the EulerFillet's shape, not on the
core's numbers:

* every joint the fillet made (a joint of consecutive edges that is not a vertex of the
  base left as it was): the point gap, the angle between the tangents and the jump of
  curvature times the corner's setback;
* every fillet (the curves between two kept pieces of the base's edges; two single-span
  halves, or one cubic B-spline): the interior extrema of its signed curvature, sampled
  (at most one), and whether it is flipped (it turns against the corner, or by more
  than pi, or bulges out of the corner);
* what FreeCAD printed meanwhile (warnings and errors) beside the workbench's own report
  of the corners left sharp;
* a refusal: its class (an ``EulerFilletError`` subclass, or a raw exception) and whether
  its message names the corner and says what would fit.

``round_profile_feature`` runs make_fillet on a base, ``measure_fillet`` measures an
EulerFillet (again after its base was edited: ``edit_outcomes``).
"""
from __future__ import annotations

import contextlib
import ctypes
import os
import re
import sys
import tempfile
import time
from dataclasses import dataclass, field
from typing import Iterator, Optional

import numpy as np

import FreeCAD

import freecad_euler
from freecad_euler.app.profile import Profile, corner_edges, read_profile
from freecad_euler.core.errors import EulerFilletError

from corpus_measures import Corner, Measures, base_poles, measure_wire

METHODS = ("Bezier", "BSpline")
#: The setback of a corner: this fraction of the shorter edge next to it (issue 21's measure).
SETBACK_FRACTION = 0.2
#: The dimension edit of the edit pass: each Distance/Radius/Angle constraint times this.
EDIT_FACTOR = 1.05
#: Dimension edits per sketch in the corpus suite, spread over its dimensions (the table
#: script edits every dimension).
EDITS_PER_SKETCH = 2
#: The sketch constraints a dimension edit changes.
DIMENSIONS = ("Distance", "DistanceX", "DistanceY", "Radius", "Diameter", "Angle")
#: Joint measures the fillets must meet: point gap and curvature jump relative to the
#: corner's setback, tangent angle in rad.
GAP_LIMIT = 1e-9
TANGENT_LIMIT = 1e-8
CURVATURE_LIMIT = 1e-6
#: A refusal says what would fit: one of these words.
FIT_WORDS = ("fits", "leave the corner", "leave one of the corners", "larger max_polygon_size")
CORNER_NAME = re.compile(r"corner \d+ \(Vertex\d+\)")


@dataclass
class Outcome:
    """How one profile fared with one method (module docstring).

    status: ``rounded`` (every corner rounded or left as it is: straight, tangent),
    ``partial`` (some corners left sharp, refused), ``refused`` (the whole call refused by an
    EulerFilletError), ``raw`` (any other exception: a defect)."""

    id: str
    method: str
    status: str = "rounded"
    corners: int = 0
    rounded: int = 0
    refusals: list = field(default_factory=list)       # the messages of the corners left sharp
    error: str = ""                                     # the refusal of the whole call
    error_type: str = ""
    seconds: float = 0.0                                # make_fillet (or the recompute), wall clock
    cpu: float = 0.0                                    # the same in this process's CPU time
    measures: Measures = field(default_factory=Measures)
    printed: list = field(default_factory=list)        # console lines that are not the workbench's report

    @property
    def messages(self) -> list[str]:
        return self.refusals + ([self.error] if self.error else [])

    def problems(self) -> list[str]:
        """What is wrong with this outcome (empty when the profile met the bar)."""
        found = []
        if self.status == "raw":
            found.append(f"raw {self.error_type}: {self.error}")
        for message in self.messages:
            if not actionable(message):
                found.append(f"refusal without a corner or what fits: {message}")
        m = self.measures
        if m.worst_gap > GAP_LIMIT:
            found.append(f"point gap {m.worst_gap:.3g} x setback")
        if m.worst_tangent > TANGENT_LIMIT:
            found.append(f"tangent gap {m.worst_tangent:.3g} rad")
        if m.worst_curvature > CURVATURE_LIMIT:
            found.append(f"curvature jump {m.worst_curvature:.3g} x setback")
        if m.many_extrema:
            found.append(f"fillets with several curvature extrema (corner, count): {m.many_extrema[:5]}")
        if m.flipped:
            found.append(f"flipped fillets at corners {m.flipped[:5]}")
        if self.printed:
            found.append(f"FreeCAD printed: {self.printed[:3]}")
        return found


def actionable(message: str) -> bool:
    """A refusal names its corner (``corner 5 (Vertex7)``) and says what would fit; a refusal
    of the profile itself (no corner, branched or non-planar edges, a sketch that does not solve
    on its own) says what it needs."""
    if any(words in message for words in ("no corner to round", "every wire must", "must be planar",
                                           "does not solve without the fillets")):
        return True
    return bool(CORNER_NAME.search(message)) and any(word in message for word in FIT_WORDS)


def reason_kind(message: str) -> str:
    """A refusal's message without its object, corner and numbers: the table's reason."""
    parts = CORNER_NAME.split(message)
    text = parts[-1].lstrip(": ") if len(parts) > 1 else message.split(": ", 1)[-1]
    text = re.sub(r"[-+]?\d+(\.\d+)?(e[-+]?\d+)?", "#", text)
    text = re.sub(r"\(Vertex#\)|Vertex#", "V", text)
    return text.split(";")[0].strip()


@contextlib.contextmanager
def console_output() -> Iterator[list]:
    """The lines FreeCAD's console (warnings and errors on) prints in the block: file
    descriptors 1 and 2 redirected to a file, whoever writes to them."""
    kinds = ("Wrn", "Err")
    saved_status = {kind: bool(FreeCAD.Console.GetStatus("Console", kind)) for kind in kinds}
    for kind in kinds:
        FreeCAD.Console.SetStatus("Console", kind, True)
    libc = ctypes.CDLL(None)
    lines: list = []
    with tempfile.TemporaryFile() as sink:
        libc.fflush(None)
        sys.stdout.flush()
        sys.stderr.flush()
        saved = [os.dup(1), os.dup(2)]
        os.dup2(sink.fileno(), 1)
        os.dup2(sink.fileno(), 2)
        try:
            yield lines
        finally:
            libc.fflush(None)
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            for kind, on in saved_status.items():
                FreeCAD.Console.SetStatus("Console", kind, on)
            sink.seek(0)
            lines.extend(line for line in sink.read().decode(errors="replace").splitlines() if line.strip())


def is_own_report(line: str, fillet) -> bool:
    """A line of the workbench's own report: a corner left sharp or tangent, or the
    feature's refusal on recompute (and FreeCAD's echo of it)."""
    if line.endswith(" -- left sharp") or line.endswith("there is no corner to round, it is left as it is"):
        return True
    return fillet is not None and fillet.Label in line and "Invalid" not in line


def is_recompute_report(line: str) -> bool:
    """A line of FreeCAD's report of a feature whose recompute raised: the traceback, the
    exception (for a refusal: an EulerFilletError subclass) and "Recompute failed!"."""
    return (line.startswith(("Traceback (most recent call last)", "  ", "Recompute failed!"))
            or bool(re.match(r"<class 'freecad_euler\.core\.errors\.\w+'>: ", line)))


def profile_corners(profile: Profile) -> list[Corner]:
    """Every corner of the profile with its setback (SETBACK_FRACTION of the shorter edge
    next to it)."""
    found = []
    for c in corner_edges(profile):
        shorter = min(float(c.edges.lengths[c.k_in]), float(c.edges.lengths[c.k_out]))
        t_in, t_out = c.edges.tangents(c.vertex)
        pad = (0, 3 - len(t_in))
        found.append(Corner(c.number, np.pad(c.wire.points[c.vertex], pad), np.pad(t_in, pad), np.pad(t_out, pad),
                            SETBACK_FRACTION * shorter, not c.next_to_curve))
    return found


def warm_up() -> float:
    """Compute once what a process caches on its first fillets (the critical angles of the
    monotone-curvature test per polygon size and method, up to the default limit), so that
    the times of the profiles are each their own; returns the CPU seconds it took."""
    from freecad_euler.core.curves.polygon import DEFAULT_MAX_POLYGON_SIZE, FIRST_POLYGON_SIZE
    from freecad_euler.core.fairness.monotone import critical_angle
    from freecad_euler.core.methods import BEZIER, BSPLINE

    started = time.process_time()
    for method in (BEZIER, BSPLINE):
        for n in range(FIRST_POLYGON_SIZE, DEFAULT_MAX_POLYGON_SIZE + 1):
            critical_angle(n, method)
    return time.process_time() - started


def base_outcome(profile, method: str) -> Outcome:
    """make_fillet of a corpus profile as stored (a Part::Feature of its shape, labelled as
    its object), in a document of its own."""
    doc = FreeCAD.newDocument("CorpusProfile")
    try:
        base = doc.addObject("Part::Feature", "Profile")
        base.Label = profile.id.rsplit("/", 1)[-1]
        base.Shape = profile.shape
        outcome = Outcome(profile.id, method)
        round_profile_feature(base, method, outcome)
    finally:
        FreeCAD.closeDocument(doc.Name)
    return outcome


def round_profile_feature(base, method: str, outcome: Outcome,
                          measure: bool = True) -> tuple[Optional[object], list[Corner]]:
    """make_fillet of every corner of ``base`` at its setback; the EulerFillet (None where
    refused) and the corners.  ``outcome`` records the status, time, console and (with
    ``measure``) the measures of what the fillet wrote."""
    fillet = None
    corners: list[Corner] = []
    with console_output() as printed:
        try:
            profile = read_profile(base)
            corners = profile_corners(profile)
            outcome.corners = len(corners)
            started, cpu = time.perf_counter(), time.process_time()
            try:
                fillet = freecad_euler.make_fillet(base, method=method, size_mode="Setback", size=1.0,
                                                   corners=[c.number for c in corners],
                                                   corner_sizes=[c.setback for c in corners], comb=False)
            finally:
                outcome.seconds = time.perf_counter() - started
                outcome.cpu = time.process_time() - cpu
        except EulerFilletError as error:
            outcome.status, outcome.error, outcome.error_type = "refused", str(error), type(error).__name__
        except Exception as error:     # noqa: BLE001  (a raw exception is what this records)
            outcome.status, outcome.error, outcome.error_type = "raw", str(error), type(error).__name__
    outcome.printed = [line for line in printed if not is_own_report(line, fillet)]
    if fillet is not None and measure:
        measure_fillet(fillet, corners, outcome)
    return fillet, corners


def measure_fillet(fillet, corners: list[Corner], outcome: Outcome) -> None:
    """Record the fillet's corners and measure its edges (corpus_measures)."""
    outcome.rounded = len(fillet.RoundedCorners)
    outcome.refusals = list(fillet.RefusedReasons)
    if outcome.refusals and outcome.status == "rounded":
        outcome.status = "partial"
    base = fillet.Base[0]
    plane = base.Shape.findPlane()
    rotation = fillet.Shape.Placement.Rotation
    normal = np.array(tuple(plane.Axis if plane is not None else rotation.multVec(FreeCAD.Vector(0, 0, 1))))
    rounded = set(fillet.RoundedCorners)
    measure_shape(fillet.Shape, normal, base_poles(base.Shape), [c for c in corners if c.number in rounded],
                  outcome.measures)


def measure_shape(shape, normal: np.ndarray, poles: dict, at: list[Corner], measures: Measures) -> None:
    """Measure every wire of a rounded shape into ``measures`` (corpus_measures.measure_wire):
    ``normal`` its plane's (global), ``poles`` those of the base's own curves (base_poles),
    ``at`` the rounded corners in the frame of the shape's placement."""
    rows = np.array(shape.Placement.inverse().toMatrix().A, dtype=float).reshape(4, 4)
    points = np.array([c.point for c in at]).reshape(-1, 3)
    scale = max(float(np.ptp(points, axis=0).max()) if len(points) else 0.0, 1.0)

    def to_local(v: np.ndarray, vector: bool = False) -> np.ndarray:
        return rows[:3, :3] @ v + (0.0 if vector else rows[:3, 3])

    def nearest(p: np.ndarray) -> Optional[Corner]:
        return at[int(np.argmin(np.linalg.norm(points - p, axis=1)))] if at else None

    for wire in shape.Wires:
        measure_wire(wire, normal, poles, scale, to_local, nearest, measures)


def sketch_copy(doc, profile) -> Optional[object]:
    """A sketch in ``doc`` with the profile's geometry and constraints (its own geometry
    only), placed as the original; None where it does not solve back to the stored shape
    (a sketch that needed its external geometry, or that was saved unsolved)."""
    from corpus_reader import geometry_key

    data = profile.sketch
    sketch = doc.addObject("Sketcher::SketchObject", "Sketch")
    sketch.Placement = profile.shape.Placement
    for geometry, construction in zip(data.geometry, data.construction):
        sketch.addGeometry(geometry.copy(), construction)
    if data.constraints:
        sketch.addConstraint(list(data.constraints))
    doc.recompute()
    if sketch.solve() != 0 or "Invalid" in sketch.State or geometry_key(sketch.Shape) != geometry_key(profile.shape):
        return None
    return sketch


def dimension_edits(sketch, limit: Optional[int]) -> list[int]:
    """The driving Distance/Radius/Angle constraints of a sketch (nonzero), at most ``limit``
    of them spread evenly over the list (None: all)."""
    found = [i for i, c in enumerate(sketch.Constraints)
             if c.Type in DIMENSIONS and c.Driving and c.Value != 0.0]
    if limit is None or len(found) <= limit:
        return found
    return [found[int(k)] for k in np.linspace(0, len(found) - 1, limit).round().astype(int)]


def edit_outcomes(profile, method: str, limit: Optional[int]) -> tuple[list[Outcome], int]:
    """The profile's sketch copied, rounded as a user would, then each dimension of
    ``dimension_edits`` times EDIT_FACTOR one at a time (undone before the next), the
    EulerFillet recomputed and measured; the outcomes of the edits the sketch solves, and
    how many it does not solve or solves with joints come apart that no constraint held
    (the sketch's own refusal or looseness, not the fillet's: the same corners cannot be
    asked for)."""
    outcomes: list[Outcome] = []
    unsolved = 0
    if not any(c.Type in DIMENSIONS and c.Driving for c in profile.sketch.constraints):
        return outcomes, unsolved
    doc = FreeCAD.newDocument("CorpusEdit")
    try:
        sketch = sketch_copy(doc, profile)
        if sketch is None:
            return outcomes, unsolved
        fillet, _ = round_profile_feature(sketch, method, Outcome(profile.id, method), measure=False)
        if fillet is None:
            return outcomes, unsolved
        topology = _topology(sketch.Shape)
        for index in dimension_edits(sketch, limit):
            value = sketch.Constraints[index].Value
            outcome = Outcome(f"{profile.id}#{index}", method)
            try:
                sketch.setDatum(index, value * EDIT_FACTOR)
            except (ValueError, RuntimeError):
                unsolved += 1
                continue
            doc.recompute([sketch])     # the sketch's own messages (its redundancies) are not the fillet's
            with console_output() as printed:
                started, cpu = time.perf_counter(), time.process_time()
                doc.recompute()
                outcome.seconds = time.perf_counter() - started
                outcome.cpu = time.process_time() - cpu
            if sketch.solve() != 0 or "Invalid" in sketch.State or _topology(sketch.Shape) != topology:
                unsolved += 1           # the Sketcher's refusal, or joints no constraint holds came apart
            else:
                _edited(fillet, sketch, outcome)
                outcome.printed = [line for line in printed if not is_own_report(line, fillet)
                                   and not (outcome.status == "refused" and is_recompute_report(line))]
                outcomes.append(outcome)
            sketch.setDatum(index, value)
        return outcomes, unsolved
    finally:
        FreeCAD.closeDocument(doc.Name)


def _topology(shape) -> tuple:
    """What an edit must keep for the same corners to be asked for: the counts of edges and
    vertices, and which wires are closed."""
    return len(shape.Edges), len(shape.Vertexes), sorted((len(w.Edges), w.isClosed()) for w in shape.Wires)


def _edited(fillet, sketch, outcome: Outcome) -> None:
    """Record what the recomputed EulerFillet of an edited sketch is: refused (its build's
    error, an EulerFilletError or raw) or rounded and measured."""
    if "Invalid" in fillet.State:
        try:
            fillet.Proxy.build(fillet)
            outcome.status, outcome.error = "raw", "invalid after recompute, but its build succeeds"
        except EulerFilletError as error:
            outcome.status, outcome.error, outcome.error_type = "refused", str(error), type(error).__name__
        except Exception as error:     # noqa: BLE001  (a raw exception is what this records)
            outcome.status, outcome.error, outcome.error_type = "raw", str(error), type(error).__name__
        return
    corners = profile_corners(read_profile(sketch))
    outcome.corners = len(fillet.Corners)
    measure_fillet(fillet, corners, outcome)
