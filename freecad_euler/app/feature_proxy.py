"""What the FeaturePython proxies of the workbench share (and the undo-step helper of all
document changes).

A proxy keeps only plain data (its ``Type``), so a saved document holds no
pickled Python objects; its properties are declared as tables and added on
creation and again on restore (for documents saved by older versions).

The App layer never imports the Gui layer: what a new object needs from the
GUI (its view provider) is done by the hooks in ``NEW_OBJECT_HOOKS``, which
the Gui layer registers when it is loaded (``freecad_euler.gui``).
"""

from contextlib import contextmanager

import FreeCAD

from freecad_euler.app.containers import place
from freecad_euler.core.errors import EulerFilletError

READ_ONLY_OUTPUT = 1 | 8   # Prop_ReadOnly | Prop_Output: shown read-only, never touches

NEW_OBJECT_HOOKS = []      # callables(obj) run for every new feature; filled by the Gui layer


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


def add_feature(doc, name, proxy_class, built, container=None, bind=True, **properties):
    """A new ``Part::FeaturePython`` with its proxy and properties, recomputed once and put
    into ``container`` (see ``containers.place``; ``bind``: bound in a PartDesign Body).

    ``built`` is the proxy's ``build(obj)`` result, already computed for these
    properties: the recompute stores it instead of building it again.
    """
    obj = doc.addObject("Part::FeaturePython", name)
    proxy = proxy_class(obj)
    for prop, value in properties.items():
        setattr(obj, prop, value)
    proxy.prebuilt = built
    doc.recompute([obj])        # unlike obj.recompute(), this leaves obj no longer touched
    place(obj, container, bind=bind)
    for hook in NEW_OBJECT_HOOKS:
        hook(obj)
    return obj


def linked(obj, name):
    """The value of link property ``name``; ``EulerFilletError`` if it is not set."""
    value = getattr(obj, name)
    if value is None:
        raise EulerFilletError(f"no {name} is set")
    return value


class PlainDataProxy:
    """Base of the proxies: property tables, restore, recompute and plain-data state.

    Subclasses set ``Type``, ``GROUP``, ``INPUTS`` and ``OUTPUTS`` and define
    ``build(obj)`` (the result of the object's properties; raises ``ValueError``)
    and ``store(obj, built)`` (that result written into the object).
    """

    Type = ""
    GROUP = ""
    INPUTS = ()
    OUTPUTS = ()

    def __init__(self, obj):
        add_properties(obj, self.GROUP, self.INPUTS, self.OUTPUTS)
        obj.Proxy = self

    def execute(self, obj):
        built = self.__dict__.pop("prebuilt", None)
        if built is None:
            with reported_errors(obj):
                built = self.build(obj)
        self.store(obj, built)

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
