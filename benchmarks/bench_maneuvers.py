"""Time the maneuvers: in-process compute and the CLI end to end.

Targets (issue 3): <= 50 ms compute per maneuver for the Mariner 20/20 zigzag (600 s
simulated) and 35 deg turning circle (700 s); <= 1.5 s CLI wall time including the PNG.

Run from the repository root:  python benchmarks/bench_maneuvers.py [--repeat N]
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fossen_cli.factory import load_model  # noqa: E402
from fossen_cli.maneuvers.turning import turning_circle  # noqa: E402
from fossen_cli.maneuvers.zigzag import zigzag  # noqa: E402

DEG = math.pi / 180


def best_of(fn, repeat: int) -> tuple[float, float]:
    """(min, median) wall time in seconds over ``repeat`` calls (after one warm-up)."""
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    times.sort()
    return times[0], times[len(times) // 2]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    args = parser.parse_args()

    print("in-process compute (model built once; approach solve + simulation + figures + samples)")
    cases = [
        ("mariner 20/20 zigzag, 600 s", "mariner", lambda m: zigzag(m, 20 * DEG, 20 * DEG, 600.0)),
        ("mariner 35 deg turning circle, 700 s", "mariner", lambda m: turning_circle(m, 35 * DEG, 700.0)),
        ("container 20/20 zigzag, 600 s", "container", lambda m: zigzag(m, 20 * DEG, 20 * DEG, 600.0)),
        ("container 35 deg turning circle, 700 s", "container",
         lambda m: turning_circle(m, 35 * DEG, 700.0)),
    ]
    for label, vehicle, run in cases:
        model = load_model(vehicle)
        result = run(model)
        lo, med = best_of(lambda run=run, model=model: run(model), args.repeat)
        print(f"  {label:40s} min {1e3 * lo:6.1f} ms  median {1e3 * med:6.1f} ms  "
              f"({result.nfev} rhs calls, {result.solver_pieces} solver pieces)")

    print("CLI end to end (new process each time; --out writes CSV and PNG)")
    with tempfile.TemporaryDirectory() as tmp:
        for cmd in (["zigzag", "mariner", "--out", tmp], ["turn", "mariner", "--out", tmp],
                    ["zigzag", "mariner", "--json"], ["turn", "container", "--out", tmp]):
            argv = [sys.executable, "-m", "fossen_cli", *cmd]

            def once(argv=argv):
                subprocess.run(argv, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)

            lo, med = best_of(once, max(3, args.repeat // 2))
            shown = " ".join(c if c != tmp else "DIR" for c in cmd)
            print(f"  fossen {shown:32s} min {lo:5.2f} s  median {med:5.2f} s")


if __name__ == "__main__":
    main()
