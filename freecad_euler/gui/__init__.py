"""FreeCAD GUI layer of Euler Fillet: commands, task panels and view providers.

Nothing here is imported by the App layer unless ``FreeCAD.GuiUp`` is true;
``freecad_euler.gui.hooks.on_new_object`` is the one entry point the
scripting API calls to give new objects their view providers.
"""
