"""Where a new feature goes: into the App::Part or PartDesign Body the user works in.

A PartDesign Body holds PartDesign features, sketches, datums and shape
binders only (``PartDesign::Body.isAllowed``), and every solid feature in it
is one step of the body's single solid; a wire is no such step.  So a feature
made "in" a Body goes next to it (into the body's own App::Part, if any) and
a ``PartDesign::SubShapeBinder`` of it goes into the Body: the binder is what
a PartDesign user pads, pockets or sweeps along, and it follows the feature.
An App::Part (or any other group) takes the feature itself.

The feature's shape is in the frame of what it was made from.  Made from
objects in the Body, it is in the body's frame: the binder takes it as it is
(``Relative`` off) and the GUI hides the feature itself, as PartDesign hides a
padded sketch.  Made from objects outside, the binder maps it into the body
(``Relative`` on).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Optional

if TYPE_CHECKING:
    import FreeCAD

BODY = "PartDesign::Body"
BINDER = "PartDesign::SubShapeBinder"


def is_body(container: Optional[FreeCAD.DocumentObject]) -> bool:
    """Whether ``container`` is a PartDesign Body (None is not)."""
    return container is not None and container.isDerivedFrom(BODY)


def place(obj: FreeCAD.DocumentObject, container: Optional[FreeCAD.DocumentObject], *,
          bind: bool = True) -> Optional[FreeCAD.DocumentObject]:
    """Put the new ``obj`` into ``container`` (None: leave it where it is).

    In a Body, ``obj`` goes beside it and, with ``bind``, a recomputed
    SubShapeBinder of ``obj`` (named after it) into it.

    Parameters
    ----------
    obj : FreeCAD.DocumentObject
        The new feature.
    container : App::Part, PartDesign::Body or other group, optional
        Where ``obj`` goes; None leaves it where it is.
    bind : bool
        In a Body, also bind ``obj`` with a SubShapeBinder (off for display aids such as combs).

    Returns
    -------
    FreeCAD.DocumentObject or None
        The new SubShapeBinder, if one was made.
    """
    if container is None:
        return None
    if not is_body(container):
        container.addObject(obj)
        return None
    parent = container.getParentGeoFeatureGroup()
    if parent is not None:
        parent.addObject(obj)
    if not bind:
        return None
    binder = obj.Document.addObject(BINDER, obj.Name + "Binder")
    container.addObject(binder)
    binder.Support = [(obj, ("",))]
    binder.Relative = not all(source.getParentGeoFeatureGroup() == container for source in obj.OutList)
    binder.recompute()
    return binder


def binders_of(obj: FreeCAD.DocumentObject) -> list[FreeCAD.DocumentObject]:
    """The SubShapeBinders that bind ``obj``."""
    return [parent for parent in obj.InList if parent.isDerivedFrom(BINDER)]
