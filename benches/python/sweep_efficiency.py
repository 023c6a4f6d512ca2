"""Parallel efficiency of the sweep (docs/sweeps.md, figure `sweep_efficiency`): the wall
time of `sweep --jobs 1` and `sweep --jobs 2` on the same missions, alternated (1, 2, 1, 2,
...) so that both see the same machine, efficiency = T1 / (2 T2) from the medians. Also
checks that both write the same missions.csv (the output does not depend on the jobs).

Usage: sweep_efficiency.py SWEEP_BINARY [MISSIONS] [REPEATS]
"""

from __future__ import annotations

import filecmp
import statistics
import subprocess
import sys
import tempfile
import time

import bench_common

TARGET_AT_LEAST = 0.9


def run(binary: str, missions: int, jobs: int, out: str) -> float:
    command = [
        binary,
        "--config", str(bench_common.REPO_ROOT / "sweeps" / "default.toml"),
        "--missions", str(missions),
        "--out", out,
        "--jobs", str(jobs),
        "--no-progress",
    ]
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> int:
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary = sys.argv[1]
    missions = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    with tempfile.TemporaryDirectory() as one, tempfile.TemporaryDirectory() as two:
        t1, t2 = [], []
        for _ in range(repeats):
            t1.append(run(binary, missions, 1, one))
            t2.append(run(binary, missions, 2, two))
        same = filecmp.cmp(f"{one}/missions.csv", f"{two}/missions.csv", shallow=False)
    if not same:
        print("--jobs 1 and --jobs 2 wrote different rows", file=sys.stderr)
        return 1
    t1_s, t2_s = statistics.median(t1), statistics.median(t2)
    bench_common.report(
        {
            "key": "sweep_efficiency",
            "subject": f"sweep of {missions} missions, --jobs 2 (wall, median of {repeats})",
            "subject_value": t2_s,
            "subject_unit": "s",
            "baseline": f"--jobs 1 (wall, median of {repeats})",
            "baseline_value": t1_s,
            "baseline_unit": "s",
            "figure": t1_s / (2.0 * t2_s),
            "figure_unit": "efficiency T1/(2 T2)",
            "target": {"at_least": TARGET_AT_LEAST},
        }
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
