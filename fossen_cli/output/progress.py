"""The progress bar shown on stderr while a batch's cases run (rich)."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

__all__ = ["progress_bar"]


class _Bar:
    def __init__(self, progress, task):
        self._progress = progress
        self._task = task
        self._failed = 0

    def advance(self, case_id: str, status: str) -> None:
        if status != "ok":
            self._failed += 1
        if self._progress is None:
            return
        extra = f" · {self._failed} failed" if self._failed else ""
        self._progress.update(self._task, advance=1, description=f"{case_id[:40]}{extra}")
        self._progress.refresh()


@contextlib.contextmanager
def progress_bar(total: int) -> Iterator[_Bar]:
    """A bar on stderr when it is a terminal; silent otherwise (CI logs, pipes, tests).

    It refreshes only when a case finishes (no refresh thread), so worker processes are
    never forked while a display thread holds a lock.
    """
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    console = Console(stderr=True)
    if not console.is_terminal or total == 0:
        yield _Bar(None, None)
        return
    columns = (TextColumn("cases"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
               TextColumn("{task.description}"))
    with Progress(*columns, console=console, auto_refresh=False, transient=False) as progress:
        task = progress.add_task("", total=total)
        progress.refresh()
        yield _Bar(progress, task)
