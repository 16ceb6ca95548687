"""Swept solids in pure numpy: the round's cross-section, the poles of the swept surfaces of a
rounded pad and its exact volume (docs/method.md §5, eqs. 29-44).  No FreeCAD import; the App
layer (``freecad_euler.app.solid_faces``) turns the records into OpenCASCADE faces."""
