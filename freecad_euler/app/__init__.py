"""FreeCAD document objects and the scripting API (needs FreeCAD)."""
