"""Time batch reports: the bundled fleet end to end, and a sweep on 1 and 2 worker processes.

Run: ``python benchmarks/bench_report.py [N]``. Prints wall times; no thresholds.

1. ``fossen report batches/fleet.yaml`` as a user runs it (a fresh process, so imports
   count), with ``--jobs 1`` and ``--jobs 2``; median of 3.
2. A sweep of N cases in-process with ``--jobs 1`` and ``--jobs 2`` (report rendering
   included), and the speed-up. When a ``turn`` analysis is registered the sweep is N
   Mariner turning circles (rudder × speed; default N = 200); until then it is N modal
   analyses of the B767 with Monte Carlo-sampled yaw damping (default N = 40), a stand-in
   whose cost is dominated by its pole-map PNG.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

# measure the source tree this script sits in (also when the package is not installed)
ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _fleet(jobs: int, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as out:
            cmd = [sys.executable, "-m", "fossen_cli", "report", "batches/fleet.yaml", "--out", out,
                   "--jobs", str(jobs)]
            t0 = time.perf_counter()
            done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
            times.append(time.perf_counter() - t0)
            if done.returncode not in (0, 1):
                raise SystemExit(f"fleet report failed ({done.returncode}): {done.stderr}")
    return statistics.median(times)


def _sweep_batch(n: int) -> tuple[str, str]:
    from fossen_cli.jobs import JOB_MODULES

    if "turn" in JOB_MODULES:
        rudders = 20
        speeds = max(1, n // rudders)
        step = 30.0 / (rudders - 1)
        text = f"""
            name: mariner-turns
            runs:
              - vehicle: mariner.yaml
                analyses:
                  turn:
                    rudder: {{from: 5, to: 35, step: {step:.12g}}}
                    speed: {[round(5.0 + 3.0 * k / max(speeds - 1, 1), 4) for k in range(speeds)]}
            """
        return textwrap.dedent(text), f"{rudders * speeds} Mariner turning circles (rudder x speed)"
    text = f"""
        name: b767-monte-carlo
        runs:
          - vehicle: b767.yaml
            analyses: [modes]
            sample: {{seed: 1, count: {n}, spread: {{N_r: 0.1, L_p: 0.1}}}}
        """
    return textwrap.dedent(text), f"{n} B767 modal analyses (Monte Carlo N_r, L_p; stand-in for turns)"


def main() -> None:
    from fossen_cli.batch import run_report
    from fossen_cli.jobs import JOB_MODULES

    for jobs in (1, 2):
        print(f"fleet report, fresh process, --jobs {jobs}: {_fleet(jobs):6.2f} s wall (median of 3)")
    default_n = 200 if "turn" in JOB_MODULES else 40
    n = int(sys.argv[1]) if len(sys.argv) > 1 else default_n
    text, what = _sweep_batch(n)
    with tempfile.TemporaryDirectory() as tmp:
        batch = Path(tmp) / "sweep.yaml"
        batch.write_text(text)
        run_report(batch, jobs=1)  # warm imports and caches before timing
        walls = {}
        for jobs in (1, 2):
            t0 = time.perf_counter()
            report = run_report(batch, jobs=jobs)
            walls[jobs] = time.perf_counter() - t0
            cases = len(report.summary["cases"])
            print(f"sweep of {what}, --jobs {jobs}: {walls[jobs]:6.2f} s wall, "
                  f"{cases / walls[jobs]:6.1f} cases/s")
    print(f"speed-up 2 vs 1 jobs: {walls[1] / walls[2]:.2f}x")


if __name__ == "__main__":
    main()
