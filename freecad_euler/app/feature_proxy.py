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
    and of read-only ``outputs`` ``(type, name, doc)``."""
    for type_name, name, doc, default in inputs:
        if name not in obj.PropertiesList:
            obj.addProperty(type_name, name, group, doc)
            if default is not None:
                setattr(obj, name, default)
    for type_name, name, doc in outputs:
        if name not in obj.PropertiesList:
            obj.addProperty(type_name, name, "Result", doc, READ_ONLY_OUTPUT)


@contextmanager
def transaction(doc, name):
    """The block's document changes as one undo step; an exception aborts them and is raised."""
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

    Subclasses set ``Type``, ``GROUP``, ``INPUTS`` and ``OUTPUTS`` and define ``execute``.
    """

    Type = ""
    GROUP = ""
    INPUTS = ()
    OUTPUTS = ()

    def __init__(self, obj):
        add_properties(obj, self.GROUP, self.INPUTS, self.OUTPUTS)
        obj.Proxy = self

    def onDocumentRestored(self, obj):
        add_properties(obj, self.GROUP, self.INPUTS, self.OUTPUTS)

    def dumps(self):
        return {"Type": self.Type}

    def loads(self, state):
        self.Type = (state or {}).get("Type", type(self).Type)

    def __getstate__(self):
        return self.dumps()

    def __setstate__(self, state):
        self.loads(state)
