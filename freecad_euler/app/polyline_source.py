"""Links to base objects and their sub-elements, as the features and the API take them.

A base is an object or ``(object, ["Vertex3", "Edge5", ...])``; ``split_base`` separates the
two, ``shape_of`` and ``sub_element`` reach its shape and elements with errors that name
them.  Reading a base's wires is ``profile.read_profile``.
"""

from freecad_euler.core.errors import InputError

#: Sub-element kind -> (the shape's list of them, their plural in messages).
ELEMENT_KINDS = {"Vertex": ("Vertexes", "vertices"), "Edge": ("Edges", "edges")}


def split_base(base):
    """``obj`` or ``(obj, ["Vertex3", ...])`` -> (obj, list of sub-element names)."""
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


def object_label(obj):
    return getattr(obj, "Label", None) or getattr(obj, "Name", None) or repr(obj)


def shape_of(obj, label, what="a shape"):
    """The ``Shape`` of a document object; ``InputError`` for anything without one."""
    shape = getattr(obj, "Shape", None)
    if shape is None:
        raise InputError(f"{label}: has no shape; {what} is needed", argument="base")
    return shape


def sub_element(shape, name, label, kinds=tuple(ELEMENT_KINDS)):
    """The element ``name`` (``VertexN`` or ``EdgeN``, of ``kinds``) of ``shape``, or an
    ``InputError`` naming it if the shape has no such element."""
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


def empty_shape_message(obj, label):
    """Why ``obj`` (a sketch, or any object) gives no edges to fillet."""
    geometry = getattr(obj, "Geometry", None)
    if geometry:
        return f"{label}: the sketch has only construction geometry, no edges to fillet"
    if geometry is not None:
        return f"{label}: the sketch is empty"
    return f"{label}: the base shape has no edges"
