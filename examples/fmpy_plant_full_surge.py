#!/usr/bin/env python3
"""The plant FMU alone in fmpy: the four horizontal thrusters at full forward command.

    python examples/fmpy_plant_full_surge.py [--fmu dist/CiscreaAuv.fmu] [--stop 30]

With thrusters 1-4 at +1 their +-45 deg axes add up to a pure surge force (the sway
components and the yaw moments cancel, docs/plant.md), so the vehicle accelerates straight
ahead to the top speed its damping was derived from: Table 1's 2 kn = 1.029 m/s. Prints the
final state; the test tests/python/test_user_examples.py runs it.
"""

from __future__ import annotations

import argparse

from fmpy import simulate_fmu

# Thrusters 1-4 are the horizontal ones (shared/design/fmu-interface.md).
HORIZONTAL = [f"thruster_cmd[{i}]" for i in range(1, 5)]
FULL_FORWARD = 1.0


def run(fmu: str, stop_s: float):
    """The result of fmpy.simulate_fmu over [0, stop_s] (structured NumPy array)."""
    return simulate_fmu(
        fmu,
        stop_time=stop_s,
        # Inputs keep the start value fmpy sets before initialization (no input signal).
        start_values={name: FULL_FORWARD for name in HORIZONTAL},
        output=["x", "y", "z", "psi", "u", "v", "r"],
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--fmu", default="dist/CiscreaAuv.fmu")
    parser.add_argument("--stop", type=float, default=30.0, help="stop time, s")
    args = parser.parse_args()
    result = run(args.fmu, args.stop)
    last = result[-1]
    print(" ".join(f"{name}={last[name]:.6g}" for name in result.dtype.names))


if __name__ == "__main__":
    main()
