"""Keeping the in-sketch Euler fillets exact: they are laid again from their corners after every solve.

The Sketcher's solver only ever sees the sketch's sharp profile: the defining edges (the
construction geometry that carries the user's constraints) and, blocked (``Block``
constraints, so they count no degree of freedom and cannot be dragged), the derived pieces
and fillet curves that the sketch shows.  Every solve the Sketcher commits -- a dimension
edit (``setDatum``), the release of a drag (``movePoint`` / ``moveGeometry``), a new or
deleted constraint, the sketch's recompute -- writes the solved geometry into the sketch's
``Geometry``; this module's document observer (``SketchRelay``, installed once per FreeCAD
process by ``Init.py`` and by ``fillet_sketch``) then lays the derived geometry again from
the corners (``sketch_lay.lay``) and writes it, in the same operation and so in the same
undo step.  Where that happens inside the sketch's recompute (the Sketcher builds the
sketch's ``Shape`` from its solver's copy of the geometry) or while the sketch is in
Sketcher edit mode (``IN_EDIT_HOOKS``, registered by the Gui layer), the sketch is solved
once more so that the solver's copy holds the laid geometry too.

What the observer leaves alone: changes made while the document undoes or redoes (the
geometry and the records come back together, consistent) and while it is being read from a
file; its own writes.  A laying is only computed when the corners (the defining edges) or
the records changed since the last one, and only written where it differs.  When geometry
is deleted (the Sketcher renumbers what follows), the records follow their geometry by its
Sketcher ids (taken just before the change): a fillet whose curve was deleted is gone (its
corner is sharp again at the next solve), one whose corner edge was deleted no longer
follows anything (a message says so).

During a drag the Sketcher moves only its solver's own copy of the geometry and tells
Python nothing until the mouse is released: the defining edges follow the mouse, the
rounded profile stays where it was and is laid again at the release.

This module imports only FreeCAD at its top: it is loaded when FreeCAD starts.
"""
from __future__ import annotations

import FreeCAD

from freecad_euler.app.sketch_records import NAMES, has_records, read_records, write_records

EXTENSION = "Sketcher::SketchGeometryExtension"
WATCHED = frozenset(("Geometry",) + NAMES)
#: Callables(sketch) -> bool: whether the sketch is in Sketcher edit mode (the Gui layer adds one).
IN_EDIT_HOOKS: list = []
#: Relative tolerance under which a laid curve counts as the one the sketch has.
SAME_TOLERANCE = 1e-12


def _key(sketch) -> tuple:
    return sketch.Document.Name, sketch.Name


#: Decimals (mm, and the curves' own parameters) to which the corners are compared: a solve
#: that leaves the geometry in place may still change its last bits (1e-15 relative), which
#: must not make every solve lay the fillets again.
KEY_DECIMALS = 10


def _vector_key(vector) -> tuple:
    return round(vector.x, KEY_DECIMALS), round(vector.y, KEY_DECIMALS), round(vector.z, KEY_DECIMALS)


def geometry_key(geo) -> tuple:
    """What a defining edge is, comparably (to KEY_DECIMALS): its type, parameter range, end
    points, and its poles (a B-spline) or points along it (a conic arc: five points fix a conic)."""
    first, last = geo.FirstParameter, geo.LastParameter
    if hasattr(geo, "getPoles"):
        inside = (tuple(_vector_key(p) for p in geo.getPoles())
                  + tuple(round(v, KEY_DECIMALS) for v in geo.getKnots() + geo.getWeights()))
    else:
        inside = tuple(_vector_key(geo.value(first + (last - first) * t)) for t in (0.25, 0.5, 0.75))
    return ((type(geo).__name__, round(first, KEY_DECIMALS), round(last, KEY_DECIMALS), _vector_key(geo.StartPoint),
             _vector_key(geo.EndPoint)) + inside)


def _points_of(curve) -> list:
    if hasattr(curve, "getPoles"):
        return curve.getPoles()
    return [curve.StartPoint, curve.EndPoint, curve.value(0.5 * (curve.FirstParameter + curve.LastParameter))]


def same_curve(a, b) -> bool:
    """Whether two curves are the same to SAME_TOLERANCE (type, knots, poles or end points)."""
    if type(a) is not type(b):
        return False
    if hasattr(a, "getPoles"):
        if (a.Degree, a.NbPoles, a.getMultiplicities()) != (b.Degree, b.NbPoles, b.getMultiplicities()):
            return False
        if max(abs(x - y) for x, y in zip(a.getKnots(), b.getKnots())) > SAME_TOLERANCE * max(1.0, abs(b.LastParameter)):
            return False
    points_a, points_b = _points_of(a), _points_of(b)
    scale = max(1.0, max(p.Length for p in points_b))
    return all((p - q).Length <= SAME_TOLERANCE * scale for p, q in zip(points_a, points_b))


def write_laid(sketch, laid) -> bool:
    """Write a laying into the sketch's geometry (one write, keeping each geometry's Sketcher
    id, its Block and every other geometry's construction state) -> whether anything changed."""
    facades = sketch.GeometryFacadeList
    changed = False
    for index in sorted(set(laid.curves) | laid.hidden):
        facade = facades[index]
        hidden = index in laid.hidden
        curve = laid.curves.get(index)
        if curve is None or same_curve(facade.Geometry, curve):
            if facade.Construction != hidden:
                facade.Construction = hidden
                changed = True
            continue
        extension = facade.getExtensionOfType(EXTENSION)
        extension.Construction = hidden
        curve.setExtension(extension)
        facade.Geometry = curve
        changed = True
    if changed:
        sketch.GeometryFacadeList = facades
    return changed


def in_edit(sketch) -> bool:
    return any(hook(sketch) for hook in IN_EDIT_HOOKS)


class SketchRelay:
    """The App document observer that lays the in-sketch fillets again after each solve."""

    def __init__(self) -> None:
        self.busy: set = set()          # sketches being written by the workbench itself
        self.laid: dict = {}            # sketch -> what the last laying was computed from
        self.before: dict = {}          # sketch -> (geometry count, {index: Sketcher id}) before a change
        self.refused: dict = {}         # sketch -> fillets reported as not laid
        self.corners: dict = {}         # sketch -> {a corner's edges and options: its LaidFillet}, last laid
        self.pending: dict = {}         # sketch -> fillets to lay at its next geometry change (fillet_sketch)

    @staticmethod
    def quiet(sketch) -> bool:
        """Undo / redo, or the document being read: the geometry comes back as it was."""
        return bool(sketch.Document.Transacting) or "Restore" in sketch.State

    def slotBeforeChangeObject(self, obj, prop) -> None:
        if prop != "Geometry" or not has_records(obj):
            return
        key = _key(obj)
        if key in self.busy or self.quiet(obj):
            return
        records = read_records(obj)
        count = obj.GeometryCount
        indices = {i for f in records.fillets for i in (f.edge_in, f.edge_out, f.geometry)}
        indices |= set(records.pieces) | set(records.pieces.values())
        self.before[key] = (count, {i: obj.getGeometryId(i) for i in indices if 0 <= i < count})

    def slotChangedObject(self, obj, prop) -> None:
        if prop not in WATCHED or not hasattr(obj, "EulerFilletGeometry"):
            return
        key = _key(obj)
        if key in self.busy:
            return
        before = self.before.pop(key, None)
        if self.quiet(obj):
            self.laid.pop(key, None)        # laid again (or found unchanged) after the undo
            return
        try:
            if prop == "Geometry" and before is not None and obj.GeometryCount < before[0]:
                self.follow_deletion(obj, before[1])
                return                      # laid at the next solve, once the constraints follow
            self.relay(obj)
        except Exception as error:          # an observer must not raise into FreeCAD's notification
            FreeCAD.Console.PrintError(f"{obj.Label}: the in-sketch Euler fillets were not laid again: "
                                       f"{type(error).__name__}: {error}\n")

    def slotDeletedDocument(self, doc) -> None:
        for store in (self.laid, self.before, self.refused, self.corners, self.pending):
            for key in [k for k in store if k[0] == doc.Name]:
                del store[key]

    def follow_deletion(self, sketch, ids: dict) -> None:
        """Renumber the records after geometry was deleted (by the Sketcher ids taken before)."""
        now = {sketch.getGeometryId(i): i for i in range(sketch.GeometryCount)}
        records = read_records(sketch)
        index = {old: now[i] for old, i in ids.items() if i in now}
        followed = records.remapped(index)
        lost = [f for f in records.fillets if f.geometry in index and not {f.edge_in, f.edge_out} <= set(index)]
        for fillet in lost:
            FreeCAD.Console.PrintWarning(f"{sketch.Label}: an edge of an in-sketch Euler fillet's corner was deleted; "
                                         f"its curve (geometry {index[fillet.geometry]}) no longer follows a corner\n")
        with self.writing(sketch):
            write_records(sketch, followed)
        self.laid.pop(_key(sketch), None)

    def writing(self, sketch):
        return _Busy(self, _key(sketch))

    def relay(self, sketch, force: bool = False, known=None):
        """Lay the sketch's fillets again if their corners or records changed (``force``: in any
        case; ``known``: fillets already rounded for these corners, see ``sketch_lay.lay``)
        -> the ``Laid``, or None where nothing was to be done.

        A fillet whose two edges and options are those of a fillet of the last laying (to
        KEY_DECIMALS) is taken from it, not rounded again: an edit that moves some edges only
        rounds the corners it moved."""
        key = _key(sketch)
        if key in self.pending:         # the first laying of fillet_sketch (see its _apply)
            known, force = self.pending.pop(key), True
        records = read_records(sketch)
        if not records.fillets:
            return None
        geometry = sketch.Geometry
        edges = sorted({g for f in records.fillets for g in (f.edge_in, f.edge_out)} | set(records.pieces))
        try:
            keys = {g: geometry_key(geometry[g]) for g in edges}
        except (IndexError, AttributeError):        # records that no longer fit: lay() says why
            keys = None
        inputs = None if keys is None else (records.key(), len(geometry), tuple(keys.values()))
        if not force and inputs is not None and self.laid.get(key) == inputs:
            return None
        corners = {} if keys is None else {k: (f.group(), f.ends, f.size, f.size_out, keys[f.edge_in], keys[f.edge_out])
                                           for k, f in enumerate(records.fillets)}
        cached = self.corners.get(key, {})
        known = {**{k: cached[c] for k, c in corners.items() if c in cached}, **(known or {})}
        from freecad_euler.app.sketch_lay import lay

        laid = lay(geometry, records, known)
        with self.writing(sketch):
            if write_laid(sketch, laid) and ("Recompute" in sketch.State or in_edit(sketch)):
                sketch.solve()
        self.laid[key] = inputs
        self.corners[key] = {corners[k]: fillet for k, fillet in laid.fillets.items() if k in corners}
        self.report(sketch, laid)
        return laid

    def report(self, sketch, laid) -> None:
        """A message for each fillet that stops being laid (and why)."""
        key = _key(sketch)
        refused = {k for k, reason in laid.unrounded.items() if reason is not None}
        for k in sorted(refused - self.refused.get(key, set())):
            FreeCAD.Console.PrintWarning(f"{sketch.Label}: in-sketch Euler fillet {k}: {laid.unrounded[k]} -- its "
                                         "corner is shown sharp until the fillet fits again\n")
        self.refused[key] = refused


class _Busy:
    def __init__(self, relay: SketchRelay, key: tuple) -> None:
        self.relay, self.key, self.nested = relay, key, False

    def __enter__(self):
        self.nested = self.key in self.relay.busy
        self.relay.busy.add(self.key)
        return self

    def __exit__(self, *exc):
        if not self.nested:
            self.relay.busy.discard(self.key)
        return False


RELAY = SketchRelay()
_installed = []


def install() -> SketchRelay:
    """Register the observer with FreeCAD (once per process) -> it."""
    if not _installed:
        FreeCAD.addDocumentObserver(RELAY)
        _installed.append(RELAY)
    return RELAY
