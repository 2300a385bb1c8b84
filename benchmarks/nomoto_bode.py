"""Timing of the Nomoto analysis (linearization, step fits) and of Bode responses.

Run: python benchmarks/nomoto_bode.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fossen_cli.analysis.frequency import bode  # noqa: E402
from fossen_cli.analysis.nomoto import nomoto  # noqa: E402
from fossen_cli.analysis.steering import steering_model  # noqa: E402
from fossen_cli.factory import load_model  # noqa: E402


def _best(fn, repeat: int = 5) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    mariner = load_model("mariner")
    tanker = load_model("oil_tanker_nomoto")
    cases = [
        ("steering model (Jacobian) mariner", lambda: steering_model(mariner)),
        ("nomoto mariner (2 step fits, 200 s + settle)", lambda: nomoto(mariner)),
        ("nomoto oil_tanker_nomoto", lambda: nomoto(tanker)),
        ("bode mariner (4 responses x 400 points)", lambda: bode(mariner)),
        ("bode oil_tanker_nomoto", lambda: bode(tanker)),
    ]
    for name, fn in cases:
        print(f"{name:48s} {1000 * _best(fn):8.1f} ms")


if __name__ == "__main__":
    main()
