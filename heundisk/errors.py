"""The exceptions of heundisk, under one base class.

Every error a user can provoke with bad input is a :class:`HeundiskError`; the input errors are
also :class:`ValueError`, so generic code that catches ``ValueError`` keeps working. A result that
cannot be trusted to the requested digits raises :class:`PrecisionLossError` instead of returning a
number.
"""

from __future__ import annotations

__all__ = [
    "DisagreementError",
    "HeundiskError",
    "ParameterError",
    "PrecisionLossError",
]


class HeundiskError(Exception):
    """Base class of every error raised by heundisk."""


class ParameterError(HeundiskError, ValueError):
    """An input lies outside its allowed range; the message names the parameter and the range.

    Parameters
    ----------
    name : str
        The parameter (or command-line option) at fault, e.g. ``"beta"`` or ``"--dps"``.
    value : object
        The value that was given.
    allowed : str
        A human description of what is allowed, e.g. ``"0 < beta <= 2*alpha = 1/2"``.

    Examples
    --------
    >>> err = ParameterError("e", "-1", "e >= 0")
    >>> str(err)
    'e must satisfy e >= 0, got -1'
    >>> err.name, err.value
    ('e', '-1')
    """

    def __init__(self, name: str, value: object, allowed: str):
        self.name = name
        self.value = value
        self.allowed = allowed
        super().__init__(f"{name} must satisfy {allowed}, got {value}")


class PrecisionLossError(HeundiskError, ArithmeticError):
    """A computation could not certify the requested number of digits."""


class DisagreementError(HeundiskError, ArithmeticError):
    """Two independent methods disagree beyond the requested precision."""
