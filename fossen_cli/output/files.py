"""Writing output files all-or-nothing.

Everything an analysis writes is rendered to bytes first; only then are the files
written, each to a temporary file in the target folder and renamed into place, so an
error never leaves a half-written or partial set of outputs behind.
"""

from __future__ import annotations

import csv
import io
import os
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

from fossen_cli.errors import InputError

__all__ = ["write_outputs", "csv_bytes", "figure_png_bytes"]


def csv_bytes(header: Sequence[str], rows: Iterable[Sequence]) -> bytes:
    """CSV text (UTF-8, ``\\n`` line ends) of a header and rows; None becomes empty."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for row in rows:
        w.writerow(["" if v is None else (f"{v:.10g}" if isinstance(v, float) else v) for v in row])
    return buf.getvalue().encode("utf-8")


def figure_png_bytes(fig, dpi: int = 150, tight: bool = True) -> bytes:
    """PNG bytes of a matplotlib figure (then closes it).

    ``tight`` trims the saved area to the artists (costs one extra draw); figures that set
    their own margins pass False.
    """
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight" if tight else None)
    finally:
        plt.close(fig)
    return buf.getvalue()


def write_outputs(out_dir: str | Path, files: Mapping[str, bytes]) -> list[Path]:
    """Write ``{file name: content}`` into ``out_dir`` atomically per file.

    Returns the written paths. Creates ``out_dir`` if needed.
    """
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{out_dir}: cannot create output folder ({exc.strerror})") from None
    if not out.is_dir():
        raise InputError(f"{out_dir}: not a folder")
    written = []
    for name, content in files.items():
        target = out / name
        fd, tmp = tempfile.mkstemp(prefix=f".{name}.", dir=out)
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(content)
            os.replace(tmp, target)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
        written.append(target)
    return written
