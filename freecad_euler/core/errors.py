"""The errors of Euler Fillet: one base class and a subclass per kind of failure.

``EulerFilletError`` is the base of every refusal.  It is a ``ValueError``, so a caller that
catches ``ValueError`` (and FreeCAD's recompute, which reports one as the feature's error)
sees every refusal.  The kinds:

* ``InputError``: the arguments are not valid data (a wrong type, NaN, a size <= 0, a
  corner that is an end point, overlapping setbacks).  It names the argument and, where
  there is one, the corner.
* ``NoSolutionError``: the data are valid but no Euler curve meets them within the solver's
  settings (a polygon size limit, a setback ratio out of the reachable range).  It says
  what was tried (``attempts``).
* ``SketchRejectedError`` (``freecad_euler.app.errors``): the Sketcher refused a change.

Every error keeps its parts apart, so that no caller parses a message: ``reason`` (the
cause, without a prefix), ``corner`` (a vertex index, or None) and ``context`` (what the
App layer puts in front: an object's label).  ``at_corner`` and ``within`` return a copy of
the same class with one of them set.

>>> error = InputError("setback must be > 0, got -1.0", argument="setback", corner=3)
>>> str(error)
'corner 3: setback must be > 0, got -1.0'
>>> str(error.within("Sketch"))
'Sketch: corner 3: setback must be > 0, got -1.0'
>>> isinstance(error, ValueError), error.argument, error.reason
(True, 'setback', 'setback must be > 0, got -1.0')
"""
from __future__ import annotations

import copy
import numbers
from typing import Optional, Sequence


class EulerFilletError(ValueError):
    """A refusal of Euler Fillet: bad input, no solution, or a rejected change.

    Parameters
    ----------
    reason : str
        The cause, in words, without the corner or context prefix.
    corner : int or str, optional
        The corner (vertex index, or a name such as ``Vertex3``) the cause is at.
    context : str, optional
        What the message starts with: the label of the object at fault.
    """

    def __init__(self, reason: str, *, corner: object = None, context: Optional[str] = None) -> None:
        self.reason = str(reason)
        self.corner = int(corner) if isinstance(corner, numbers.Integral) else corner   # numpy's too
        self.context = context
        super().__init__(self.message)

    @property
    def message(self) -> str:
        """The whole message: context, corner, reason."""
        parts = [self.context] if self.context else []
        if self.corner is not None:
            parts.append(f"corner {self.corner}")
        return ": ".join(parts + [self.reason])

    def __str__(self) -> str:
        return self.message

    def __reduce__(self):
        return _rebuild, (type(self), self.__dict__.copy())

    def at_corner(self, corner: object) -> "EulerFilletError":
        """A copy at ``corner`` (the one given wins over a corner already set)."""
        return self._with(corner=corner)

    def within(self, context: str) -> "EulerFilletError":
        """A copy with ``context`` in front (kept where the context already names it)."""
        if self.context and (self.context == context or self.context.startswith(f"{context}:")):
            return self
        return self._with(context=f"{context}: {self.context}" if self.context else context)

    def _with(self, **changes: object) -> "EulerFilletError":
        twin = copy.copy(self)
        twin.__dict__.update(changes)
        twin.args = (twin.message,)
        return twin


def _rebuild(cls: type, state: dict) -> EulerFilletError:
    error = cls.__new__(cls)
    error.__dict__.update(state)
    error.args = (error.message,)
    return error


class InputError(EulerFilletError):
    """Arguments that are not valid data; ``argument`` names the one at fault (or None)."""

    def __init__(self, reason: str, *, argument: Optional[str] = None, corner: object = None,
                 context: Optional[str] = None) -> None:
        self.argument = argument
        super().__init__(reason, corner=corner, context=context)


class NoSolutionError(EulerFilletError):
    """Valid data that no Euler curve meets within the solver's settings; ``attempts``
    lists what was tried (one line each, the last ones last)."""

    def __init__(self, reason: str, *, attempts: Sequence[str] = (), corner: object = None,
                 context: Optional[str] = None) -> None:
        self.attempts = tuple(attempts)
        super().__init__(reason, corner=corner, context=context)
