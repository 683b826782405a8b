"""The errors hydrobody raises for its own reasons.

Every error about an input is an :class:`InvalidInputError`, a subclass of
``ValueError`` (so ``except ValueError`` keeps working), that names the input
in ``field``; a scenario file's errors are :class:`ScenarioError`, with the
key path in ``path``. Wrong types are plain ``TypeError``. All derive from
:class:`HydrobodyError`, to catch hydrobody's errors and nothing else::

    try:
        hb.RigidBody(mass=-1.0, j_g=1.0)
    except hb.InvalidInputError as e:
        e.field, e.value, e.rule      # ('mass', -1.0, 'must be finite and > 0')
"""

from __future__ import annotations

from typing import Any

__all__ = ["HydrobodyError", "InvalidInputError", "ScenarioError"]


class HydrobodyError(Exception):
    """The base of the errors hydrobody raises."""


class InvalidInputError(HydrobodyError, ValueError):
    """An input broke a rule.

    Attributes:
        field: the input, as the caller spelled it (``"mass"``, ``"atol[3]"``,
            ``"t_eval"``, ``"forces[2]"``), or ``None``.
        value: the offending number, when one number is at fault, else ``None``.
        rule: the rule it broke, in words, when there is one, else ``None``.
    """

    def __init__(
        self,
        message: str,
        field: str | None = None,
        value: float | None = None,
        rule: str | None = None,
    ) -> None:
        super().__init__(message)
        self.field = field
        self.value = value
        self.rule = rule

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (str(self), self.field, self.value, self.rule))


class ScenarioError(InvalidInputError):
    """A scenario could not be read: a syntax error, an unknown key, a value of
    the wrong type or one that breaks its rule.

    ``path`` (the same as ``field``) is the key path in the file
    (``"forces[2]"``, ``"initial"``), empty for the file as a whole; ``cause``
    is the :class:`InvalidInputError` of the value at that path, when the value
    was read but broke its rule.
    """

    def __init__(
        self, message: str, path: str = "", cause: InvalidInputError | None = None
    ) -> None:
        super().__init__(message, path)
        self.cause = cause
        self.__cause__ = cause

    @property
    def path(self) -> str:
        """The key path in the file."""
        return self.field or ""

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (str(self), self.path, self.cause))
