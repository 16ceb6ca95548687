"""The one exception type of the Euler Fillet core."""


class EulerFilletError(ValueError):
    """Input that no Euler fillet, blend or curve can be built from.

    The message names the corner (vertex index) or the datum at fault and the cause.
    """
