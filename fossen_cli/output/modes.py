"""Mode tables, CSV, JSON and the pole map."""

from __future__ import annotations

from fossen_cli.analysis.modes import Mode, ModesResult
from fossen_cli.output.files import csv_bytes, figure_png_bytes
from fossen_cli.output.jsonout import jsonable
from fossen_cli.output.table import fmt, fmt_time, format_table

__all__ = ["modes_text", "modes_json", "modes_csv", "poles_png"]

_COLUMNS = ("subsystem", "mode", "re", "im", "wn_rad_s", "zeta", "natural_period_s", "period_s",
            "time_constant_s", "time_to_half_s", "time_to_double_s", "stable")


def _eig_text(m: Mode) -> str:
    lam = m.eigenvalues[0]
    if len(m.eigenvalues) == 2:
        return f"{lam.real:.4f} ± {abs(lam.imag):.4f}j"
    return f"{lam.real:.4f}"


def modes_text(result: ModesResult) -> str:
    """The terminal mode table, one block per subsystem."""
    blocks = [f"{result.vehicle} ({result.kind})"]
    headers = ["mode", "eigenvalue (1/s)", "wn (rad/s)", "zeta", "T=2π/wn (s)", "Td=2π/wd (s)",
               "tau=1/|Re| (s)", "t_half (s)", "t_double (s)"]
    for sub in result.subsystems:
        rows = [[m.name, _eig_text(m), fmt(m.wn), fmt(m.zeta), fmt_time(m.natural_period_s),
                 fmt_time(m.period_s), fmt_time(m.time_constant_s), fmt_time(m.time_to_half_s),
                 fmt_time(m.time_to_double_s)] for m in sub.modes]
        blocks.append(f"\n{sub.name} [{', '.join(sub.states)}]")
        blocks.append(format_table(headers, rows, right=[False] + [True] * 8))
        notes = [f"  {m.name}: {m.note}" for m in sub.modes if m.note]
        blocks += notes
    return "\n".join(blocks)


def modes_json(result: ModesResult) -> dict:
    """The ``fossen modes --json`` document (keys documented in the README)."""
    return {
        "vehicle": result.vehicle,
        "kind": result.kind,
        "subsystems": [
            {
                "name": sub.name,
                "states": list(sub.states),
                "modes": [
                    {
                        "name": m.name,
                        "eigenvalues": jsonable(list(m.eigenvalues)),
                        "wn": m.wn,
                        "zeta": m.zeta,
                        "natural_period_s": m.natural_period_s,
                        "period_s": m.period_s,
                        "time_constant_s": m.time_constant_s,
                        "time_to_half_s": m.time_to_half_s,
                        "time_to_double_s": m.time_to_double_s,
                        "stable": m.stable,
                        "participation": {k: float(v) for k, v in m.participation.items()},
                        "note": m.note or None,
                    }
                    for m in sub.modes
                ],
            }
            for sub in result.subsystems
        ],
    }


def modes_csv(result: ModesResult) -> bytes:
    """``modes.csv``: one row per mode (complex pairs with their positive imaginary part)."""
    rows = []
    for sub in result.subsystems:
        for m in sub.modes:
            lam = m.eigenvalues[0]
            rows.append([sub.name, m.name, lam.real, abs(lam.imag), m.wn, m.zeta,
                         m.natural_period_s, m.period_s, m.time_constant_s, m.time_to_half_s,
                         m.time_to_double_s, m.stable])
    return csv_bytes(_COLUMNS, rows)


def poles_png(result: ModesResult) -> bytes:
    """Pole map: one panel per subsystem, every pole labelled with its mode name.

    The real axis is symmetric-log so that a spiral at -0.01 1/s and an actuator at
    -20 1/s are both readable; the imaginary axis is linear.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(result.subsystems)
    fig, axes = plt.subplots(1, n, figsize=(6.5 * n, 5.0), squeeze=False)
    for ax, sub in zip(axes[0], result.subsystems, strict=False):
        res = [z.real for m in sub.modes for z in m.eigenvalues]
        ims = [abs(z.imag) for m in sub.modes for z in m.eigenvalues]
        nonzero = [abs(r) for r in res if r != 0] or [1.0]
        lin = min(nonzero) / 2
        labelled = set()
        k = 0
        for m in sub.modes:
            xs = [z.real for z in m.eigenvalues]
            ys = [z.imag for z in m.eigenvalues]
            vehicle_mode = m.name not in ("actuator", "filter", "integrator")
            ax.scatter(xs, ys, marker="x" if vehicle_mode else "s", s=60, zorder=3,
                       color="C3" if not m.stable else ("C0" if vehicle_mode else "0.4"))
            key = (m.name, _eig_text(m))
            if key in labelled:
                continue
            labelled.add(key)
            ax.annotate(f"{m.name}\n{_eig_text(m)}", (xs[0], max(ys)), textcoords="offset points",
                        xytext=(4, 8 + 22 * (k % 3)), fontsize=8,
                        arrowprops={"arrowstyle": "-", "color": "0.6", "lw": 0.6})
            k += 1
        ax.axvline(0.0, color="0.5", lw=0.8)
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_xscale("symlog", linthresh=lin)
        left = -2.0 * max(abs(min(res)), lin)
        right = 2.0 * max(max(res), lin)
        ax.set_xlim(left, right)
        top = 1.6 * max(ims) if max(ims) > 0 else 1.0
        ax.set_ylim(-top, top)
        ax.set_xlabel("Re λ (1/s, symmetric log scale)")
        ax.set_ylabel("Im λ (rad/s)")
        ax.set_title(f"{result.vehicle}: {sub.name} poles (x vehicle mode, ■ actuator/filter)")
        ax.grid(True, which="major", alpha=0.3)
    fig.tight_layout()
    return figure_png_bytes(fig)
