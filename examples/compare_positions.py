#!/usr/bin/env python3
"""The largest distance between the vehicle positions of two closed-loop runs.

    python examples/compare_positions.py A.csv B.csv

Each CSV has a `time` column and `plant.x`, `plant.y`, `plant.z` (as `cosim run --out`
writes them, and examples/libcosim_closed_loop.py and examples/ssp_closed_loop.py too). Rows
are matched on time (to a nanosecond); only the times both files have are compared.
"""

from __future__ import annotations

import argparse
import csv
import math

POSITION = ("plant.x", "plant.y", "plant.z")
# Rows whose times agree to this many decimals (1 ns) are the same communication point.
TIME_DECIMALS = 9


def read_positions(path: str) -> dict[float, tuple[float, float, float]]:
    """{time: (x, y, z)} of a results CSV."""
    with open(path, newline="") as handle:
        reader = csv.DictReader(handle)
        return {
            round(float(row["time"]), TIME_DECIMALS): tuple(float(row[c]) for c in POSITION)
            for row in reader
        }


def max_position_difference(a_csv: str, b_csv: str) -> tuple[float, float, int]:
    """(largest |p_a - p_b| in m, the time it occurs in s, the number of common times)."""
    a, b = read_positions(a_csv), read_positions(b_csv)
    common = sorted(set(a) & set(b))
    if not common:
        raise ValueError(f"{a_csv} and {b_csv} have no time in common")
    worst, when = -1.0, common[0]
    for t in common:
        d = math.dist(a[t], b[t])
        if d > worst:
            worst, when = d, t
    return worst, when, len(common)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("a")
    parser.add_argument("b")
    args = parser.parse_args()
    worst, when, count = max_position_difference(args.a, args.b)
    print(f"max position difference {worst:.3e} m at t = {when} s over {count} common times")


if __name__ == "__main__":
    main()
