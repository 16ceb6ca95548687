# Euler Fillet workbench -- application-side initialisation.
#
# FreeCAD runs this file at startup, in GUI and console mode (and when a
# plain Python interpreter does ``import FreeCAD``), after putting this folder
# on sys.path.  Nothing has to be registered on the App side: the document
# objects live in freecad_euler.app and are imported on demand, and the
# scripting API is available as ``import freecad_euler``.
