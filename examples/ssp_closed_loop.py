#!/usr/bin/env python3
"""The closed loop from its SSP archive in fmpy (fmpy.ssp.simulation.simulate_ssp).

    python scripts/make_ssp.py                       # dist/CiscreaAuvClosedLoop.ssp
    python examples/ssp_closed_loop.py dist/CiscreaAuvClosedLoop.ssp --stop 60 --out ssp.csv

fmpy's SSP master steps every component from the connector values of the previous step, then
copies outputs to inputs (a Jacobi scheme, like libcosim's), from connector values 0.0 at
the start. Two limits of fmpy 0.3.32 (read in its fmpy/ssp/simulation.py): it does not apply
the SSD's ParameterBindings (the FMUs' start values are the benchmark mission, so the
default run is the mission; other values need fmpy's `parameter_set` argument, Real and
Boolean only), and it labels each row with the time at the start of the step whose outputs
it holds. This script relabels rows with the time at the end of the step (as `cosim run`
writes them) and stops after exactly round(stop / step) steps.
"""

from __future__ import annotations

import argparse
import csv

from fmpy.ssp.simulation import simulate_ssp


def run(ssp: str, stop_s: float, step_s: float) -> list[list]:
    """[header, rows...]: one row after each step, every connector as `instance.name`."""
    steps = round(stop_s / step_s)
    # fmpy loops `while time < stop_time` with time accumulated by additions: half a step
    # below the last communication point gives exactly `steps` steps.
    result = simulate_ssp(ssp, stop_time=(steps - 0.5) * step_s, step_size=step_s)
    names = [n for n in result.dtype.names if n != "time"]
    header = ["time"] + names
    rows = [[(k + 1) * step_s] + [float(r[n]) for n in names] for k, r in enumerate(result)]
    return [header] + rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("ssp")
    parser.add_argument("--stop", type=float, default=60.0, help="stop time, s")
    parser.add_argument("--step", type=float, default=0.01, help="communication step, s")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    table = run(args.ssp, args.stop, args.step)
    with open(args.out, "w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(table[0])
        writer.writerows([repr(v) for v in r] for r in table[1:])
    print(f"{len(table) - 1} steps of {args.step} s; wrote {args.out}")


if __name__ == "__main__":
    main()
