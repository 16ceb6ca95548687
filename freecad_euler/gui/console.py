"""Document changes as Python console lines, run through ``FreeCADGui.doCommand``.

Like FreeCAD's own commands, every change a GUI action makes is a line of
Python with literal arguments: the console shows it, the macro recorder
records it, and running the lines again on a copy of the document repeats
the change.  Objects are named ``App.ActiveDocument.getObject("Name")``.
"""

from __future__ import annotations

import json
import numbers
from typing import Any, Iterable, Mapping

import FreeCAD
import FreeCADGui

MODULE = "freecad_euler"


class Name(str):
    """A name bound by an earlier console line (written as it is)."""


def ref(obj: FreeCAD.DocumentObject) -> str:
    """The console expression of a document object."""
    return f"App.ActiveDocument.getObject({literal(obj.Name)})"


def literal(value: Any) -> str:
    """A Python literal of ``value`` that evaluates back to it exactly (floats by repr)."""
    if isinstance(value, Name):
        return str(value)
    if isinstance(value, bool):
        return repr(value)
    if isinstance(value, numbers.Integral):
        return repr(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(literal(v) for v in value) + "]"
    if isinstance(value, tuple):
        items = [literal(v) for v in value]
        return "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"
    if isinstance(value, FreeCAD.DocumentObject):
        return ref(value)
    raise TypeError(f"no console literal for {value!r}")


def call(function: str, *args: Any, **keywords: Any) -> str:
    """``freecad_euler.function(args..., key=value...)`` as a console line."""
    parts = [literal(a) for a in args] + [f"{k}={literal(v)}" for k, v in keywords.items()]
    return f"{MODULE}.{function}({', '.join(parts)})"


def assign(obj: FreeCAD.DocumentObject, properties: Mapping[str, Any]) -> list[str]:
    """Lines setting ``{property: value}`` on ``obj``."""
    return [f"{ref(obj)}.{name} = {literal(value)}" for name, value in properties.items()]


def recompute() -> str:
    """The line recomputing the active document."""
    return "App.ActiveDocument.recompute()"


def run(doc: FreeCAD.Document, lines: Iterable[str]) -> None:
    """Run the lines (with ``freecad_euler`` imported) on ``doc``, made the active document."""
    FreeCADGui.addModule(MODULE)
    if FreeCAD.ActiveDocument is None or FreeCAD.ActiveDocument.Name != doc.Name:
        FreeCADGui.doCommand(f"App.setActiveDocument({literal(doc.Name)})")
    for line in lines:
        FreeCADGui.doCommand(line)


def new_objects(doc: FreeCAD.Document, lines: Iterable[str]) -> list[FreeCAD.DocumentObject]:
    """Run the lines on ``doc``; returns the objects they added, in order."""
    before = {obj.Name for obj in doc.Objects}
    run(doc, lines)
    return [obj for obj in doc.Objects if obj.Name not in before]


def container_keywords() -> dict[str, FreeCAD.DocumentObject]:
    """``{"container": obj}`` for the active PartDesign Body or App::Part, else ``{}``."""
    gui_doc = FreeCADGui.ActiveDocument
    view = gui_doc.ActiveView if gui_doc is not None else None
    if view is None or not hasattr(view, "getActiveObject"):
        return {}
    for kind in ("pdbody", "part"):
        container = view.getActiveObject(kind)
        if container is not None:
            return {"container": container}
    return {}
