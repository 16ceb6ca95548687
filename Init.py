# Euler Fillet workbench -- application-side initialisation.
#
# FreeCAD runs this file at startup, in GUI and console mode (and when a
# plain Python interpreter does ``import FreeCAD``), after putting this folder
# on sys.path.  The document objects live in freecad_euler.app and are
# imported on demand, and the scripting API is available as
# ``import freecad_euler``.
#
# One App document observer is installed here: it lays the in-sketch Euler
# fillets (freecad_euler.fillet_sketch) again after each solve of their
# sketch, so that documents opened later keep them exact.  Its module imports
# only FreeCAD.
from freecad_euler.app import sketch_relay as _euler_sketch_relay

_euler_sketch_relay.install()
