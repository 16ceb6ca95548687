"""What the FeaturePython proxies of the workbench share (and the undo-step helper of all
document changes).

A proxy keeps only plain data (its ``Type``), so a saved document holds no
pickled Python objects; its properties are declared as tables and added on
creation and again on restore (for documents saved by older versions).
"""

from contextlib import contextmanager

import FreeCAD

from freecad_euler.core.errors import EulerFilletError

READ_ONLY_OUTPUT = 1 | 8   # Prop_ReadOnly | Prop_Output: shown read-only, never touches


def add_properties(obj, group, inputs, outputs=()):
    """Add the missing properties of ``inputs`` ``(type, name, doc, default)``
    and of read-only ``outputs`` ``(type, name, doc)``.

    A constrained integer's default is ``(value, minimum, maximum, step)``; its bounds are
    set again on an existing property (a saved document keeps only the value).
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


def rename_properties(obj, renamed):
    """Properties saved under an old name ``(old, new)``: removed, their values -> {new: value}."""
    values = {}
    for old, new in renamed:
        if old in obj.PropertiesList and new not in obj.PropertiesList:
            values[new] = getattr(obj, old)
            obj.removeProperty(old)
    return values


@contextmanager
def transaction(doc, name):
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
def reported_errors(obj):
    """Print a ``ValueError`` to the report view, prefixed with the object's label, and re-raise
    it: the recompute then marks the feature invalid."""
    try:
        yield
    except ValueError as exc:
        FreeCAD.Console.PrintError(f"{obj.Label}: {exc}\n")
        raise


def linked(obj, name):
    """The value of link property ``name``; ``EulerFilletError`` if it is not set."""
    value = getattr(obj, name)
    if value is None:
        raise EulerFilletError(f"no {name} is set")
    return value


class PlainDataProxy:
    """Base of the proxies: property tables, restore, and plain-data state.

    Subclasses set ``Type``, ``GROUP``, ``INPUTS`` and ``OUTPUTS`` and define ``execute``;
    ``RENAMED`` lists ``(old, new)`` input names of documents saved by older versions.
    """

    Type = ""
    GROUP = ""
    INPUTS = ()
    OUTPUTS = ()
    RENAMED = ()

    def __init__(self, obj):
        add_properties(obj, self.GROUP, self.INPUTS, self.OUTPUTS)
        obj.Proxy = self

    def onDocumentRestored(self, obj):
        migrated = rename_properties(obj, self.RENAMED)
        add_properties(obj, self.GROUP, self.INPUTS, self.OUTPUTS)
        for name, value in migrated.items():
            setattr(obj, name, value)

    def dumps(self):
        return {"Type": self.Type}

    def loads(self, state):
        self.Type = (state or {}).get("Type", type(self).Type)

    def __getstate__(self):
        return self.dumps()

    def __setstate__(self, state):
        self.loads(state)
