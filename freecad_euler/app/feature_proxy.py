"""What the FeaturePython proxies of the workbench share (and the undo-step helper of all
document changes).

A proxy keeps only plain data (its ``Type``), so a saved document holds no
pickled Python objects; its properties are declared as tables and added on
creation and again on restore (for documents saved by older versions).

The App layer never imports the Gui layer: what a new object needs from the
GUI (its view provider) is done by the hooks in ``NEW_OBJECT_HOOKS``, which
the Gui layer registers when it is loaded (``freecad_euler.gui``).
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Any, Callable, Iterator, Optional, Sequence

import FreeCAD

from freecad_euler.app.containers import place
from freecad_euler.core.errors import EulerFilletError, InputError

#: Marks property descriptions for translation (FreeCAD's property view translates them
#: in the "App::Property" context, as for its own properties).
QT_TRANSLATE_NOOP = FreeCAD.Qt.QT_TRANSLATE_NOOP

READ_ONLY_OUTPUT = 1 | 8   # Prop_ReadOnly | Prop_Output: shown read-only, never touches

#: An input property: (type, name, description, default); an output: (type, name, description).
PropertyInput = tuple[str, str, str, Any]
PropertyOutput = tuple[str, str, str]
#: ``adding``'s ``add(name, proxy_class, built, container=None, bind=True, **properties)``.
AddFeature = Callable[..., FreeCAD.DocumentObject]

#: Callables run with every new feature; filled by the Gui layer.
NEW_OBJECT_HOOKS: list[Callable[[FreeCAD.DocumentObject], None]] = []


def add_properties(obj: FreeCAD.DocumentObject, group: str, inputs: Sequence[PropertyInput],
                   outputs: Sequence[PropertyOutput] = ()) -> None:
    """Add the missing properties of ``inputs`` ``(type, name, doc, default)``
    and of read-only ``outputs`` ``(type, name, doc)``.

    A constrained integer's default is ``(value, minimum, maximum, step)``; its bounds are
    set again on an existing property (a saved document keeps only the value).

    Parameters
    ----------
    obj : FreeCAD.DocumentObject
    group : str
        The property group of the inputs (outputs go into "Result").
    inputs : sequence of (str, str, str, object)
        Property type ("App::PropertyFloat"), name, description and default (None: the
        type's own).
    outputs : sequence of (str, str, str)
        Property type, name and description of each read-only output.
    """
    for type_name, name, doc, default in inputs:
        if name not in obj.PropertiesList:
            obj.addProperty(type_name, name, group, doc)
            if default is not None:
                setattr(obj, name, default)
        elif isinstance(default, tuple):
            setattr(obj, name, (getattr(obj, name),) + default[1:])
    for type_name, name, doc in outputs:
        if name not in obj.PropertiesList:
            obj.addProperty(type_name, name, "Result", doc, READ_ONLY_OUTPUT)


def rename_properties(obj: FreeCAD.DocumentObject, renamed: Sequence[tuple[str, str]]) -> dict[str, Any]:
    """Properties saved under an old name ``(old, new)``: removed, their values -> {new: value}."""
    values = {}
    for old, new in renamed:
        if old in obj.PropertiesList and new not in obj.PropertiesList:
            values[new] = getattr(obj, old)
            obj.removeProperty(old)
    return values


@contextmanager
def transaction(doc: FreeCAD.Document, name: str) -> Iterator[None]:
    """The block's document changes as one undo step; an exception aborts them and is raised.

    With the document's undo off there is no step to make: opening one would leave FreeCAD's
    application-wide active transaction open, and the next change of any document with undo
    on would become an undo step of that name.
    """
    if not doc.UndoMode:
        yield
        return
    doc.openTransaction(name)
    try:
        yield
    except Exception:
        doc.abortTransaction()
        raise
    doc.commitTransaction()


@contextmanager
def reported_errors(obj: FreeCAD.DocumentObject) -> Iterator[None]:
    """Print a ``ValueError`` to the report view, prefixed with the object's label, and re-raise
    it: the recompute then marks the feature invalid."""
    try:
        yield
    except ValueError as exc:
        FreeCAD.Console.PrintError(f"{obj.Label}: {exc}\n")
        raise


@contextmanager
def adding(doc: FreeCAD.Document, name: str) -> Iterator[AddFeature]:
    """``add(name, proxy_class, built, container=None, bind=True, **properties)`` for the
    block: a new ``Part::FeaturePython`` with its proxy and properties, recomputed once
    (``built``, the proxy's ``build(obj)`` result already computed for these properties,
    is stored instead of built again); an invalid one is raised as ``EulerFilletError``.
    On any failure every object the block added is removed; on success each goes into its
    ``container`` (see ``containers.place``; ``bind``: bound in a PartDesign Body) and
    gets what the GUI adds (``NEW_OBJECT_HOOKS``).

    Parameters
    ----------
    doc : FreeCAD.Document
        Where the block adds its features.
    name : str
        The name of the feature the block is for, checked here (``InputError`` if it is not
        a non-empty string).

    Yields
    ------
    add : callable
        ``add(...) -> FreeCAD.DocumentObject``, the new recomputed feature.
    """
    if not isinstance(name, str) or not name:
        raise InputError(f"name must be a non-empty string, got {name!r}", argument="name")
    before = {obj.Name for obj in doc.Objects}
    placed = []

    def add(name: str, proxy_class: type[PlainDataProxy], built: Any,
            container: Optional[FreeCAD.DocumentObject] = None, bind: bool = True,
            **properties: Any) -> FreeCAD.DocumentObject:
        obj = doc.addObject("Part::FeaturePython", name)
        proxy = proxy_class(obj)
        for prop, value in properties.items():
            setattr(obj, prop, value)
        proxy.prebuilt = built
        doc.recompute([obj])        # unlike obj.recompute(), this leaves obj no longer touched
        if "Invalid" in obj.State:
            raise EulerFilletError(f"{obj.Label}: {obj.getStatusString()}")
        placed.append((obj, container, bind))
        return obj

    try:
        yield add
    except Exception:
        for obj in reversed([o for o in doc.Objects if o.Name not in before]):
            doc.removeObject(obj.Name)
        raise
    for obj, container, bind in placed:
        place(obj, container, bind=bind)
        for hook in NEW_OBJECT_HOOKS:
            hook(obj)


def linked(obj: FreeCAD.DocumentObject, name: str) -> Any:
    """The value of link property ``name``; ``EulerFilletError`` if it is not set."""
    value = getattr(obj, name)
    if value is None:
        raise InputError(f"no {name} is set", argument=name)
    return value


class PlainDataProxy:
    """Base of the proxies: property tables, restore, recompute and plain-data state.

    Subclasses set ``Type``, ``GROUP``, ``INPUTS`` and ``OUTPUTS`` and define
    ``build(obj)`` (the result of the object's properties; raises ``ValueError``)
    and ``store(obj, built)`` (that result written into the object); ``RENAMED`` lists
    ``(old, new)`` input names of documents saved by older versions.  ``VERSION`` is saved
    with the proxy; a document saved by an older version (no version: 1) is given to
    ``migrate(obj, version)`` when it is opened.
    """

    Type = ""
    GROUP = ""
    INPUTS = ()
    OUTPUTS = ()
    RENAMED = ()
    VERSION = 1

    def __init__(self, obj: FreeCAD.DocumentObject) -> None:
        """Give ``obj`` the properties of the tables and this proxy."""
        add_properties(obj, self.GROUP, self.INPUTS, self.OUTPUTS)
        obj.Proxy = self
        self.saved_version = self.VERSION

    def execute(self, obj: FreeCAD.DocumentObject) -> None:
        """FreeCAD's recompute: store the result built beforehand (``adding``), else build it
        (a ``ValueError`` is reported and marks the feature invalid)."""
        built = self.__dict__.pop("prebuilt", None)
        if built is None:
            with reported_errors(obj):
                built = self.build(obj)
        self.store(obj, built)

    def onDocumentRestored(self, obj: FreeCAD.DocumentObject) -> None:
        """After a document is opened: renamed and missing properties, then ``migrate``."""
        migrated = rename_properties(obj, self.RENAMED)
        add_properties(obj, self.GROUP, self.INPUTS, self.OUTPUTS)
        for name, value in migrated.items():
            setattr(obj, name, value)
        version = getattr(self, "saved_version", 1)
        if version < self.VERSION:
            self.migrate(obj, version)
        self.saved_version = self.VERSION

    def migrate(self, obj: FreeCAD.DocumentObject, version: int) -> None:
        """Bring the properties of a document saved at ``version`` up to date (nothing to do here)."""

    def dumps(self) -> dict[str, Any]:
        """The proxy's saved state: its ``Type`` and version (plain data, no pickled objects)."""
        return {"Type": self.Type, "Version": getattr(self, "saved_version", self.VERSION)}

    def loads(self, state: Optional[dict[str, Any]]) -> None:
        """Restore the state ``dumps`` saved (None or a missing version: version 1)."""
        state = state or {}
        self.Type = state.get("Type", type(self).Type)
        self.saved_version = int(state.get("Version", 1))

    def __getstate__(self) -> dict[str, Any]:
        return self.dumps()

    def __setstate__(self, state: Optional[dict[str, Any]]) -> None:
        self.loads(state)
