"""Links to base objects and their sub-elements, as the features and the API take them.

A base is an object or ``(object, ["Vertex3", "Edge5", ...])``; ``split_base`` separates the
two, ``shape_of`` and ``sub_element`` reach its shape and elements with errors that name
them.  Reading a base's wires is ``profile.read_profile``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Sequence, Union

from freecad_euler.core.errors import InputError

if TYPE_CHECKING:
    import FreeCAD
    import Part

#: Sub-element kind -> (the shape's list of them, their plural in messages).
ELEMENT_KINDS = {"Vertex": ("Vertexes", "vertices"), "Edge": ("Edges", "edges")}

#: A base as the features and the API take it: an object, or ``(object, sub-element names)``
#: (one name, a list of names, or None for the whole object).
Base = Union["FreeCAD.DocumentObject",
             tuple["FreeCAD.DocumentObject", Union[str, Sequence[str], None]]]


def split_base(base: Base) -> tuple[FreeCAD.DocumentObject, list[str]]:
    """The object of a base and the names of its sub-elements.

    Parameters
    ----------
    base : object or (object, str or list of str or None)
        ``obj`` or ``(obj, ["Vertex3", "Edge5", ...])`` (a list of two works as the tuple).

    Returns
    -------
    (object, list of str)
        The object and its sub-element names, empty ones left out (none: the whole object).

    Raises
    ------
    InputError
        For a sequence that is not a pair, or names that are not strings.
    """
    if isinstance(base, (tuple, list)):
        if len(base) != 2:
            raise InputError(f"base must be an object or (object, sub-names), got {base!r}", argument="base")
        obj, subs = base
        subs = [subs] if isinstance(subs, str) else subs
        if not isinstance(subs, (list, tuple, type(None))):
            raise InputError(f"{object_label(obj)}: sub-elements must be a list of names such as "
                             f"'Vertex3' or 'Edge5', got {subs!r}", argument="base")
        for name in subs or []:
            if not isinstance(name, str):
                raise InputError(f"{object_label(obj)}: sub-element names are strings such as "
                                 f"'Vertex3' or 'Edge5', got {name!r}", argument="base")
        return obj, [s for s in subs or [] if s]
    return base, []


def object_label(obj: Any) -> str:
    """How messages name ``obj``: its ``Label``, else its ``Name``, else its ``repr``."""
    return getattr(obj, "Label", None) or getattr(obj, "Name", None) or repr(obj)


def shape_of(obj: Any, label: str, what: str = "a shape") -> Part.Shape:
    """The ``Shape`` of a document object.

    Parameters
    ----------
    obj : object
        A document object (anything with a ``Shape``).
    label : str
        How the message names ``obj`` (``object_label``).
    what : str
        What is needed, for the message ("a shape with edges").

    Returns
    -------
    Part.Shape

    Raises
    ------
    InputError
        For anything without a shape.
    """
    shape = getattr(obj, "Shape", None)
    if shape is None:
        raise InputError(f"{label}: has no shape; {what} is needed", argument="base")
    return shape


def sub_element(shape: Part.Shape, name: str, label: str,
                kinds: Sequence[str] = tuple(ELEMENT_KINDS)) -> Part.Shape:
    """The element ``name`` (``VertexN`` or ``EdgeN``, of ``kinds``) of ``shape``.

    Parameters
    ----------
    shape : Part.Shape
        The base's shape.
    name : str
        The element's name, numbered from 1 as FreeCAD names them ("Edge5").
    label : str
        How messages name the base.
    kinds : sequence of str
        The kinds of element accepted (keys of ``ELEMENT_KINDS``).

    Returns
    -------
    Part.Vertex or Part.Edge

    Raises
    ------
    InputError
        Naming the element, if it is of another kind or the shape has no such element.
    """
    kind = next((k for k in kinds if name.startswith(k)), None)
    if kind is None:
        wanted = " or ".join(k.lower() for k in kinds)
        raise InputError(f"{label}: {name} is not a{'n' if wanted[0] in 'aeiou' else ''} {wanted}", argument="base")
    elements, plural = ELEMENT_KINDS[kind]
    count = len(getattr(shape, elements))
    number = name[len(kind):]
    if not (number.isdigit() and 1 <= int(number) <= count):
        known = f"{kind}1 to {kind}{count}" if count else f"no {plural}"
        raise InputError(f"{label}: there is no {name} (the shape has {known})", argument="base")
    return shape.getElement(name)


def empty_shape_message(obj: Any, label: str) -> str:
    """Why ``obj`` (a sketch, or any object) gives no edges to fillet, for an error message."""
    geometry = getattr(obj, "Geometry", None)
    if geometry:
        return f"{label}: the sketch has only construction geometry, no edges to fillet"
    if geometry is not None:
        return f"{label}: the sketch is empty"
    return f"{label}: the base shape has no edges"
