"""Zebra view: reflection stripes on the faces of shapes, switched on and off per object.

A striped texture is mapped on the faces as an environment (sphere) map: Coin's
``SoTextureCoordinateEnvironment`` computes each vertex's texture coordinates from the direction
in which the eye's ray is reflected there, so the stripes are the reflections of a striped sky.
They are continuous where the surface's normal is, bend smoothly where its curvature is
continuous (G2), and kink where the curvature jumps (a G1 edge: PartDesign's circular fillets);
they break where the normal jumps (G0).

The texture nodes are put into the object's view provider, just before each face set
(``SoBrepFaceSet``, in the separator that draws the faces), so edges and other objects are not
striped.  While they are on, the object is tessellated finely (``FINE_TESSELLATION``).  Nothing
in the document changes; the stripes last until they are switched off or the document is closed.
"""

from pivy import coin

import FreeCADGui

NODE_NAME = "EulerFillet_Zebra"
#: Texels of the stripe texture, and the number of black-white pairs across it.
TEXTURE_SIZE = 512
STRIPES = 18
#: The tessellation while the stripes are on (Part's view properties Deviation, in % of the
#: shape's size, and AngularDeflection, in degrees): fine enough for the stripes to follow the
#: surface, not its facets; the object's own values come back when the stripes go off.
FINE_TESSELLATION = {"Deviation": 0.02, "AngularDeflection": 2.0}
_ACTIVE = {}        # (document name, object name) -> ([(parent node, zebra node)], {view property: value})


def stripe_bytes(size=TEXTURE_SIZE, stripes=STRIPES):
    """One row of ``size`` grey texels: ``stripes`` black and white pairs of equal width."""
    width = size / (2.0 * stripes)
    return bytes(255 if int(i / width) % 2 == 0 else 0 for i in range(size))


def zebra_node():
    """An SoGroup of the environment texture coordinates and the striped texture (named
    NODE_NAME): put before a face set in its separator, it stripes what follows there."""
    group = coin.SoGroup()
    group.setName(NODE_NAME)
    coordinates = coin.SoTextureCoordinateEnvironment()
    texture = coin.SoTexture2()
    texture.image.setValue(coin.SbVec2s(TEXTURE_SIZE, 1), 1, stripe_bytes())
    texture.model = coin.SoTexture2.MODULATE
    texture.wrapS = coin.SoTexture2.REPEAT
    texture.wrapT = coin.SoTexture2.REPEAT
    group.addChild(coordinates)
    group.addChild(texture)
    return group


def _face_sets(root):
    """(parent, child index) of every face set under the view provider's root (each parent once)."""
    search = coin.SoSearchAction()
    search.setType(coin.SoType.fromName("SoBrepFaceSet"))
    search.setInterest(coin.SoSearchAction.ALL)
    search.setSearchingAll(True)
    search.apply(root)
    paths = search.getPaths()
    found, seen = [], set()
    for k in range(paths.getLength()):
        path = paths[k]
        if path.getLength() < 2:
            continue
        parent = path.getNodeFromTail(1)
        key = parent.this if hasattr(parent, "this") else id(parent)
        if str(key) in seen:
            continue
        seen.add(str(key))
        found.append((parent, parent.findChild(path.getTail())))
    return found


def _key(obj):
    return obj.Document.Name, obj.Name


def is_on(obj):
    return _key(obj) in _ACTIVE


def has_faces(obj):
    shape = getattr(obj, "Shape", None)
    try:
        return shape is not None and not shape.isNull() and len(shape.Faces) > 0
    except Exception:           # a shape that cannot be read has no faces to stripe
        return False


def switch_on(obj):
    """Stripe the object's faces (nothing happens if they are striped already)."""
    vobj = getattr(obj, "ViewObject", None)
    if vobj is None or is_on(obj) or not has_faces(obj):
        return False
    saved = {}
    for name, fine in FINE_TESSELLATION.items():
        if name in vobj.PropertiesList and float(getattr(vobj, name)) > fine:
            saved[name] = float(getattr(vobj, name))
            setattr(vobj, name, fine)
    inserted = []
    places = _face_sets(vobj.RootNode) or [(vobj.RootNode, 0)]
    for parent, index in places:
        node = zebra_node()
        parent.insertChild(node, max(index, 0))
        inserted.append((parent, node))
    _ACTIVE[_key(obj)] = (inserted, saved)
    return True


def switch_off(obj):
    """Take the stripes off the object's faces (and give it its tessellation back)."""
    inserted, saved = _ACTIVE.pop(_key(obj), ([], {}))
    for parent, node in inserted:
        index = parent.findChild(node)
        if index >= 0:
            parent.removeChild(index)
    vobj = getattr(obj, "ViewObject", None)
    for name, value in saved.items():
        if vobj is not None:
            setattr(vobj, name, value)


def switch_all_off():
    """Take every stripe off (of objects still there)."""
    import FreeCAD

    for doc_name, name in list(_ACTIVE):
        doc = FreeCAD.listDocuments().get(doc_name)
        obj = doc.getObject(name) if doc is not None else None
        if obj is None:
            _ACTIVE.pop((doc_name, name), None)
        else:
            switch_off(obj)


def toggle(objects):
    """Stripes on for all ``objects`` if one of them has none, else off for all; returns the new
    state (True: on)."""
    objects = [o for o in objects if has_faces(o)]
    if any(not is_on(o) for o in objects):
        for obj in objects:
            switch_on(obj)
        state = True
    else:
        for obj in objects:
            switch_off(obj)
        state = False
    view = FreeCADGui.ActiveDocument.ActiveView if FreeCADGui.ActiveDocument is not None else None
    if view is not None and hasattr(view, "redraw"):
        view.redraw()
    return state
