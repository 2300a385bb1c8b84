"""Acceptance criteria of published standards, judged on the analyses' JSON documents.

The criteria are pure functions: they read the ``--json`` document an analysis produced
(``fossen modes --json``, ``fossen turn --json``, ...) and return :class:`Criterion` rows.
They never run an analysis themselves, so a report judges exactly the numbers the
commands print.

Modules
-------
imo
    IMO Resolution MSC.137(76), standards for ship manoeuvrability.
mil
    MIL-F-8785C flying-qualities levels (modal requirements).
standards
    The registry the batch uses: which analyses and vehicle kinds each standard judges,
    and its parameters.
"""

from __future__ import annotations

from dataclasses import dataclass

from fossen_cli.errors import FossenError

__all__ = ["Criterion", "CriterionError", "worst_level"]


class CriterionError(FossenError):
    """A document lacks what a criterion needs (a key, a mode): the case is in error."""

    exit_code = 3


@dataclass(frozen=True)
class Criterion:
    """One judged requirement.

    Attributes
    ----------
    standard : str
        ``"IMO MSC.137(76)"`` or ``"MIL-F-8785C"``.
    name : str
        What is judged, e.g. ``"tactical diameter"``, ``"Dutch roll damping ratio"``.
    value : float or None
        The judged figure in the standard's unit (IMO lengths in multiples of L);
        None where the quantity does not exist (a stable spiral has no time to double).
    limit : str
        The requirement in words and numbers.
    margin : float or None
        Distance to the requirement in the unit of ``value``: positive inside, negative
        outside; None where ``value`` is None.
    verdict : str
        ``"pass"`` or ``"fail"``.
    level : int or None
        MIL-F-8785C: the level the value achieves (1, 2, 3, or 4 = worse than Level 3);
        None for standards without levels.
    mode : str or None
        MIL-F-8785C: the mode the row belongs to (``dutch-roll``, ...).
    note : str or None
        Anything the reader needs to interpret the row.
    """

    standard: str
    name: str
    value: float | None
    limit: str
    margin: float | None
    verdict: str
    level: int | None = None
    mode: str | None = None
    note: str | None = None

    def as_json(self) -> dict:
        return {"standard": self.standard, "name": self.name, "value": self.value,
                "limit": self.limit, "margin": self.margin, "verdict": self.verdict,
                "level": self.level, "mode": self.mode, "note": self.note}


def worst_level(rows: list[Criterion]) -> int | None:
    """The worst (highest) level over the rows that have one."""
    levels = [r.level for r in rows if r.level is not None]
    return max(levels) if levels else None
