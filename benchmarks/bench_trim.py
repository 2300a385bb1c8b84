"""Time trim and linearization of the bundled Aerosonde (and the satellite closed loop).

Run: ``python benchmarks/bench_trim.py [--repeat N]``. Prints the median and best wall
time of each step over N repetitions, the number of model evaluations of the trim, and
the cost of one right-hand-side evaluation. Not a test: no thresholds.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

try:
    import fossen_cli  # noqa: F401
except ImportError:  # running from a source checkout without installing
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import numpy as np

from fossen_cli.analysis.jacobian import jacobians
from fossen_cli.analysis.linearize import linearize
from fossen_cli.analysis.modes import modes
from fossen_cli.analysis.trim import TrimCondition, trim
from fossen_cli.factory import load_model
from fossen_cli.maneuvers.attitude import attitude_run


def _time(fn, repeat: int) -> tuple[float, float, object]:
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times), out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args()
    n = args.repeat

    model = load_model("aerosonde")
    level = TrimCondition(speed=25.0)
    turn = TrimCondition(speed=25.0, turn_radius=150.0)
    t = trim(model, level)

    rows = []
    med, best, _ = _time(lambda: model.f(0.0, t.x, t.u), 2000)
    rows.append(("aircraft rhs f(t, x, u), one call", med, best))
    for name, cond in (("trim, straight and level 25 m/s", level), ("trim, turn R = 150 m", turn)):
        med, best, res = _time(lambda c=cond: trim(model, c), n)
        rows.append((f"{name} ({res.solver['nfev']} residual evaluations by the solver)", med, best))
    for method in ("central", "richardson"):
        med, best, _ = _time(lambda m=method: jacobians(model.f, t.x, t.u, method=m), n)
        rows.append((f"Jacobian 12x12 + 12x4 at the trim, {method}", med, best))
    med, best, _ = _time(lambda: linearize(model, level), n)
    rows.append(("linearize = trim + Richardson Jacobian", med, best))
    med, best, _ = _time(lambda: modes(linearize(model, level).model), n)
    rows.append(("modes = trim + linearize + modal analysis", med, best))

    sat = load_model("ntnu_cubesat")
    med, best, _ = _time(lambda: linearize(sat), n)
    rows.append(("satellite closed-loop linearization", med, best))
    med, best, run = _time(lambda: attitude_run(sat, duration=60.0), max(3, n // 5))
    rows.append((f"satellite PD regulation, 60 s, DOP853 rtol {run.rtol:g} ({run.t.size} samples)",
                 med, best))

    # every right-hand-side call of one trim, Jacobian columns of least_squares included
    calls = {"n": 0}
    rhs = model.rhs

    def counting(tt, x, u):
        calls["n"] += 1
        return rhs(tt, x, u)

    model.rhs = counting
    trim(model, level)
    model.rhs = rhs
    rows.append((f"right-hand-side calls in one level trim: {calls['n']}", float("nan"), float("nan")))
    width = max(len(r[0]) for r in rows)
    print(f"fossen trim/linearize benchmark (median and best of {n}; python {sys.version.split()[0]}, "
          f"numpy {np.__version__})")
    for name, med, best in rows:
        if med != med:  # a count, not a time
            print(f"  {name}")
            continue
        unit, k = ("us", 1e6) if med < 1e-3 else ("ms", 1e3)
        print(f"  {name:<{width}}  {med * k:9.2f} {unit}   best {best * k:9.2f} {unit}")


if __name__ == "__main__":
    main()
