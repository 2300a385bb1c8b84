"""Exceptions that the CLI maps to exit codes.

Every error a user can cause by what they wrote (a vehicle file, a command-line
option) is a :class:`InputError` and becomes one line on stderr with exit status 2.
Every failure of the numerics (a trim that does not converge, a simulation that
diverges) is a :class:`NumericalError` with exit status 3.
"""

from __future__ import annotations

__all__ = ["FossenError", "InputError", "VehicleFileError", "NumericalError"]


class FossenError(Exception):
    """Base class of the errors the CLI reports as one line."""

    exit_code = 1


class InputError(FossenError):
    """Bad input that is not tied to a line of a vehicle file (e.g. an option)."""

    exit_code = 2


class VehicleFileError(InputError):
    """A problem at a known place of a vehicle (or batch) file.

    Parameters
    ----------
    file : str
        Path of the file as the user gave it.
    line : int or None
        1-based line number, or None when the whole file is at fault.
    field : str
        Dotted path of the offending field (``longitudinal.X_u``, ``states[2].name``).
    message : str
        What is wrong, in words.
    """

    def __init__(self, file: str, line: int | None, field: str, message: str):
        self.file = file
        self.line = line
        self.field = field
        self.message = message
        super().__init__(str(self))

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line is not None else f"{self.file}"
        return f"{where}: {self.field or '(file)'}: {self.message}"


class NumericalError(FossenError):
    """A numerical procedure failed; the message says which and how close it got."""

    exit_code = 3
