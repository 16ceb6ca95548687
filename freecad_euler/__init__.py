"""Euler Fillet: curvature-continuous (G2) corner fillets for FreeCAD.

The package is split in layers:

* ``freecad_euler.core`` -- pure numpy maths (no FreeCAD needed);
* ``freecad_euler.app``  -- FreeCAD document objects and the scripting API;
* ``freecad_euler.gui``  -- commands, task panels and view providers.

The scripting entry points (``make_fillet``, ``make_comb``, ``fillet_sketch``,
``make_blend``, ``curvature_profile``, ``make_rounded_pad``, ``edge_continuity``, ``make_edge_fillet``) are re-exported here lazily, so that ``import freecad_euler``
and ``import freecad_euler.core`` keep working without FreeCAD.
"""

__version__ = "0.1.0"

_LAZY_API = ("make_fillet", "make_comb", "fillet_sketch", "make_blend", "curvature_profile", "make_rounded_pad",
             "edge_continuity", "make_edge_fillet")

__all__ = ["__version__", *_LAZY_API]


def __getattr__(name):
    if name in _LAZY_API:
        from freecad_euler.app import api

        value = getattr(api, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY_API))
