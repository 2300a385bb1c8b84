"""Time the foundation: vehicle loading, modal analysis, and the CLI end to end.

Run: ``python benchmarks/bench_modes.py``. Prints median wall times; no thresholds.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# measure the source tree this script sits in (also when the package is not installed)
ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _median(fn, repeat: int = 20) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    from fossen_cli.analysis.modes import modes
    from fossen_cli.factory import load_model
    from fossen_cli.output.modes import poles_png

    for name in ("b767", "f16_lateral"):
        load = _median(lambda name=name: load_model(name))
        model = load_model(name)
        analyse = _median(lambda model=model: modes(model))
        result = modes(model)
        plot = _median(lambda result=result: poles_png(result), repeat=3)
        print(f"{name:12s} load {load * 1e3:7.2f} ms   modes {analyse * 1e3:7.2f} ms   "
              f"poles.png {plot * 1e3:7.1f} ms")
    with tempfile.TemporaryDirectory() as out:
        for args in (["modes", "b767.yaml"], ["modes", "b767.yaml", "--out", out]):
            cmd = [sys.executable, "-m", "fossen_cli", *args]
            cli = _median(lambda cmd=cmd: subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True),
                          repeat=5)
            print(f"CLI fossen {' '.join(args[:2])}{' --out' if '--out' in args else '':7s} "
                  f"{cli * 1e3:7.0f} ms wall")


if __name__ == "__main__":
    main()
