"""Errors raised for bad input.

Every check on user input raises :class:`InputError`, which names the key (as the user wrote it, e.g.
``excitation.eps``), the offending value and the allowed range.  The CLI turns it into one line on stderr
and exit status 2; an :class:`InputWarning` (a value accepted but unlikely to be meant) into one line
``antiresonance: warning: …``.
"""

from __future__ import annotations


class InputError(ValueError):
    """A user-supplied value is missing, of the wrong type, or outside its physical range."""

    def __init__(self, key: str, value: object, allowed: str):
        self.key = key
        self.value = value
        self.allowed = allowed
        super().__init__(f"{key} = {value!r}: {allowed}")

    def under(self, prefix: str) -> "InputError":
        """The same error with its key placed under ``prefix`` (``"rotor"`` + ``"disc_mass"``)."""
        return InputError(f"{prefix}.{self.key}" if prefix else self.key, self.value, self.allowed)


class InputWarning(UserWarning):
    """A user-supplied value that is accepted but probably not meant; the message names the key and value."""


def require(condition: bool, key: str, value: object, allowed: str) -> None:
    """Raise :class:`InputError` unless ``condition`` holds."""
    if not condition:
        raise InputError(key, value, allowed)


class Interrupted(KeyboardInterrupt):
    """A run stopped by a signal (``signum``: SIGINT or SIGTERM) after keeping what it had finished;
    ``message`` says what was kept and how to go on, in one line.  The CLI prints it and exits 130."""

    def __init__(self, signum: int, message: str):
        self.signum = signum
        self.message = message
        super().__init__(message)
