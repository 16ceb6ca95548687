"""FreeCAD GUI layer of Euler Fillet: commands, task panels and view providers.

The App layer never imports this package.  Loading it (InitGui does, when
FreeCAD's GUI starts) registers ``hooks.on_new_object`` in the App layer's
``feature_proxy.NEW_OBJECT_HOOKS``, which gives every new object its view
provider, from the GUI commands and from scripts alike, and
``hooks.sketch_in_edit`` in ``sketch_relay.IN_EDIT_HOOKS``; with the GUI up, it
installs ``sketch_comb``'s watcher of Sketcher edit mode (live combs).
"""

import FreeCAD

from freecad_euler.app.feature_proxy import NEW_OBJECT_HOOKS
from freecad_euler.app.sketch_relay import IN_EDIT_HOOKS
from freecad_euler.gui.hooks import on_new_object, sketch_in_edit

if on_new_object not in NEW_OBJECT_HOOKS:
    NEW_OBJECT_HOOKS.append(on_new_object)
if sketch_in_edit not in IN_EDIT_HOOKS:
    IN_EDIT_HOOKS.append(sketch_in_edit)

if FreeCAD.GuiUp:
    from freecad_euler.gui import sketch_comb

    sketch_comb.install()
