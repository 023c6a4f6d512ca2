"""The Rust co-simulation master (``cosim run``) against an independent one written with
fmpy's low-level FMU2Slave (examples/fmpy_closed_loop.py): same FMUs, same step, same
Gauss-Seidel order, so the trajectories must agree to 1e-9 (they are in fact identical: both
masters make the same FMI calls with the same values)."""

from __future__ import annotations

import csv
import json
import math
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import REPO_ROOT, dist_dir

TOLERANCE = 1e-9
SCRIPT = REPO_ROOT / "examples" / "fmpy_closed_loop.py"

CASES = {
    "smrc_until_complete": [
        "--step", "0.01", "--stop", "60", "--until", "controller.path_complete",
    ],
    "fixed_speed_with_params": [
        "--step", "0.02", "--stop", "20",
        "--param", "controller.speed_nominal=0.5",
        "--param", "controller.smrc_enabled=false",
        "--param", "controller.path=square",
    ],
}


@pytest.fixture(scope="session")
def cosim_binary() -> pathlib.Path:
    """The release `cosim` binary, built by cargo (COSIM_BIN names a prebuilt one)."""
    if "COSIM_BIN" in os.environ:
        return pathlib.Path(os.environ["COSIM_BIN"])
    built = subprocess.run(
        ["cargo", "build", "--release", "-p", "cosim-master", "--bin", "cosim",
         "--message-format=json-render-diagnostics"],
        cwd=REPO_ROOT, check=True, stdout=subprocess.PIPE, text=True,
    )
    for line in built.stdout.splitlines():
        message = json.loads(line)
        if message.get("reason") == "compiler-artifact" and message.get("executable"):
            if message["target"]["name"] == "cosim":
                return pathlib.Path(message["executable"])
    pytest.fail("cargo built no cosim executable")


def fmus() -> list[str]:
    dist = dist_dir()
    plant, controller = dist / "CiscreaAuv.fmu", dist / "SmrcController.fmu"
    for path in (plant, controller):
        if not path.is_file():
            pytest.fail(f"{path} is missing: build the FMUs first (scripts/dist)")
    return ["--plant", str(plant), "--controller", str(controller)]


def read(path: pathlib.Path) -> tuple[list[str], list[list[float]]]:
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    return rows[0], [[float(v) for v in row] for row in rows[1:]]


@pytest.mark.parametrize("case", sorted(CASES))
def test_rust_and_fmpy_masters_agree(case, cosim_binary, tmp_path):
    args = fmus() + CASES[case]
    rust_csv, fmpy_csv = tmp_path / "rust.csv", tmp_path / "fmpy.csv"
    subprocess.run([str(cosim_binary), "run", *args, "--out", str(rust_csv)], check=True)
    subprocess.run([sys.executable, str(SCRIPT), *args, "--out", str(fmpy_csv)], check=True)
    rust_header, rust_rows = read(rust_csv)
    fmpy_header, fmpy_rows = read(fmpy_csv)
    assert rust_header == fmpy_header
    assert len(rust_rows) == len(fmpy_rows) > 100
    moved = rust_header.index("plant.x")
    assert max(abs(r[moved]) for r in rust_rows) > 0.1, "the vehicle moves"
    worst = 0.0
    for k, (r, f) in enumerate(zip(rust_rows, fmpy_rows)):
        for name, a, b in zip(rust_header, r, f):
            assert math.isfinite(a), f"{name} at row {k}"
            worst = max(worst, abs(a - b))
            assert abs(a - b) <= TOLERANCE, f"{name} at t = {r[0]}: {a} vs {b}"
    print(f"{case}: {len(rust_rows)} rows, largest difference {worst}")
