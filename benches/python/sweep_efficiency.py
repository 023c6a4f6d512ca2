"""Parallel efficiency of the sweep (docs/sweeps.md, figure `sweep_efficiency`): the wall
time of `sweep --jobs 1` and `sweep --jobs 2` on the same missions, alternated (1, 2, 1, 2,
...) so that both see the same machine, efficiency = T1 / (2 T2) from the medians. Also
checks that both write the same missions.csv (the output does not depend on the jobs).

Usage: sweep_efficiency.py SWEEP_BINARY [MISSIONS] [REPEATS]
"""

from __future__ import annotations

import filecmp
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import bench_common

TARGET_AT_LEAST = 0.9


def children_cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(binary: str, missions: int, jobs: int, out: str) -> tuple[float, float]:
    """(wall time, CPU time) of one sweep, s."""
    command = [
        binary,
        "--config", str(bench_common.REPO_ROOT / "sweeps" / "default.toml"),
        "--missions", str(missions),
        "--out", out,
        "--jobs", str(jobs),
        "--no-progress",
    ]
    cpu = children_cpu_s()
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start, children_cpu_s() - cpu


def main() -> int:
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary = sys.argv[1]
    missions = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    with tempfile.TemporaryDirectory() as one, tempfile.TemporaryDirectory() as two:
        t1, t2, c1, c2 = [], [], [], []
        for _ in range(repeats):
            for jobs, (walls, cpus), out in ((1, (t1, c1), one), (2, (t2, c2), two)):
                wall, cpu = run(binary, missions, jobs, out)
                walls.append(wall)
                cpus.append(cpu)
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
    # The CPU time the two runs used: equal when the parallel run does no extra work (no
    # contention between the workers); a wall-time efficiency below 1 with equal CPU times
    # means the second core was not free (other processes on the machine).
    cpu1, cpu2 = statistics.median(c1), statistics.median(c2)
    bench_common.report(
        {
            "key": "sweep_cpu_overhead",
            "subject": "CPU time of --jobs 2",
            "subject_value": cpu2,
            "subject_unit": "s",
            "baseline": "CPU time of --jobs 1",
            "baseline_value": cpu1,
            "baseline_unit": "s",
            "figure": cpu2 / cpu1,
            "figure_unit": "x",
            "target": None,
        }
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
