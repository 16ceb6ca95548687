"""FreeCAD GUI layer of Euler Fillet: commands, task panels and view providers.

The App layer never imports this package.  Loading it (InitGui does, when
FreeCAD's GUI starts) registers ``hooks.on_new_object`` in the App layer's
``feature_proxy.NEW_OBJECT_HOOKS``, which gives every new object its view
provider, from the GUI commands and from scripts alike, and, with the GUI up,
installs ``sketch_comb``'s watcher of Sketcher edit mode (live combs).
"""

import FreeCAD

from freecad_euler.app.feature_proxy import NEW_OBJECT_HOOKS
from freecad_euler.gui.hooks import on_new_object

if on_new_object not in NEW_OBJECT_HOOKS:
    NEW_OBJECT_HOOKS.append(on_new_object)

if FreeCAD.GuiUp:
    from freecad_euler.gui import sketch_comb

    sketch_comb.install()
