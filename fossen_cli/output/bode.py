"""`fossen bode`: summary table, JSON document, bode.csv and bode.png."""

from __future__ import annotations

import math

import numpy as np

from fossen_cli.analysis.frequency import BodeResult, FrequencyResponse
from fossen_cli.output.files import csv_bytes, figure_png_bytes
from fossen_cli.output.table import format_table

__all__ = ["bode_text", "bode_json", "bode_csv", "bode_png", "CSV_COLUMNS"]

CSV_COLUMNS = ("model", "input", "output", "w_rad_s", "magnitude_db", "phase_deg")
_PER_ROW = 4


def _pairs(result: BodeResult) -> list[tuple[str, str]]:
    return list(dict.fromkeys((r.input, r.output) for r in result.responses))


def _crossover(r: FrequencyResponse) -> float | None:
    """First frequency where the gain falls through 0 dB (log-interpolated)."""
    db = r.magnitude_db
    idx = np.nonzero((db[:-1] >= 0) & (db[1:] < 0))[0]
    if not idx.size:
        return None
    k = idx[0]
    f = db[k] / (db[k] - db[k + 1])
    return float(10 ** (math.log10(r.w[k]) + f * math.log10(r.w[k + 1] / r.w[k])))


def _ratio_unit(r: FrequencyResponse) -> str:
    return f"({r.output_unit})/({r.input_unit})" if r.input_unit and r.output_unit else ""


def bode_text(result: BodeResult) -> str:
    """One row per response: gains at the band edges, phase range, 0-dB crossover."""
    if not result.responses:
        return f"{result.vehicle}: no responses"
    w = result.responses[0].w
    head = [f"{result.vehicle} ({result.kind}): {result.origin}",
            f"frequency band {w[0]:.3g} … {w[-1]:.3g} rad/s, gain in dB of the ratio in SI units", ""]
    rows = []
    for r in result.responses:
        cross = _crossover(r)
        rows.append([r.model, f"{r.input} → {r.output}", _ratio_unit(r), f"{r.magnitude_db[0]:.2f}",
                     f"{r.magnitude_db[-1]:.2f}", f"{r.phase_deg.min():.1f} … {r.phase_deg.max():.1f}",
                     "–" if cross is None else f"{cross:.4g}"])
    table = format_table(["model", "pair", "unit", f"gain @ {w[0]:.3g} (dB)", f"gain @ {w[-1]:.3g} (dB)",
                          "phase range (deg)", "0 dB at (rad/s)"], rows,
                         right=[False, False, False, True, True, True, True])
    return "\n".join(head) + table


def bode_json(result: BodeResult) -> dict:
    """The ``fossen bode --json`` document (keys documented in the README)."""
    return {
        "vehicle": result.vehicle,
        "kind": result.kind,
        "origin": result.origin,
        "responses": [
            {"input": r.input, "output": r.output, "model": r.model,
             "input_unit": r.input_unit, "output_unit": r.output_unit,
             "w": [float(v) for v in r.w],
             "magnitude_db": [float(v) if math.isfinite(v) else None for v in r.magnitude_db],
             "phase_deg": [float(v) for v in r.phase_deg]}
            for r in result.responses
        ],
    }


def bode_csv(result: BodeResult) -> bytes:
    """``bode.csv``: one row per model, pair and frequency."""
    rows = []
    for r in result.responses:
        for w, m, p in zip(r.w, r.magnitude_db, r.phase_deg):
            rows.append([r.model, r.input, r.output, float(w),
                         float(m) if math.isfinite(m) else None, float(p)])
    return csv_bytes(CSV_COLUMNS, rows)


def bode_png(result: BodeResult) -> bytes:
    """Gain (dB) over phase (deg) against log frequency, one column per input → output pair,
    every model of the pair on the same axes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pairs = _pairs(result)
    cols = min(len(pairs), _PER_ROW) or 1
    blocks = math.ceil(len(pairs) / cols) or 1
    fig, axes = plt.subplots(2 * blocks, cols, figsize=(4.6 * cols, 6.4 * blocks), squeeze=False)
    styles = ("-", "--", ":", "-.")
    labels = list(dict.fromkeys(r.model for r in result.responses))
    for k, (i_name, o_name) in enumerate(pairs):
        gain = axes[2 * (k // cols), k % cols]
        phase = axes[2 * (k // cols) + 1, k % cols]
        for r in result.responses:
            if (r.input, r.output) != (i_name, o_name):
                continue
            j = labels.index(r.model)
            gain.semilogx(r.w, r.magnitude_db, color=f"C{j}", ls=styles[j % len(styles)], label=r.model)
            phase.semilogx(r.w, r.phase_deg, color=f"C{j}", ls=styles[j % len(styles)], label=r.model)
            unit = _ratio_unit(r)
        gain.set_title(f"{result.vehicle}: {o_name}/{i_name}")
        gain.set_ylabel(f"gain (dB, {unit})" if unit else "gain (dB)")
        phase.set_ylabel("phase (deg)")
        phase.set_xlabel("frequency ω (rad/s)")
        for ax in (gain, phase):
            ax.grid(True, which="both", alpha=0.3)
        gain.legend(fontsize=8, loc="best")
    for k in range(len(pairs), blocks * cols):
        axes[2 * (k // cols), k % cols].axis("off")
        axes[2 * (k // cols) + 1, k % cols].axis("off")
    fig.suptitle(f"{result.vehicle}: Bode plot ({result.origin})", fontsize=10)
    fig.tight_layout()
    return figure_png_bytes(fig)
