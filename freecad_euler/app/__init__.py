"""FreeCAD document objects and the scripting API (needs FreeCAD; ``freecad_path``, which
makes FreeCAD importable from a plain interpreter, does not)."""
