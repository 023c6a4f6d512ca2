"""Memory and long-run checks of the FMUs through the C driver (tests/memcheck/driver.c,
run by tests/memcheck/run.sh): valgrind memcheck over 100 instantiate-initialize-simulate-free
cycles, with the library kept loaded and with it dlclosed before exit; no heap or RSS growth
between 1e5 and 1e6 steps; 10^7 steps of FirstOrder without drift of the FMU's time. See
docs/robustness.md.

Needs gcc and python3, and valgrind for the memcheck tests: all three are on every machine of
the project (README), so a missing one fails the test that needs it, saying so; nothing is
skipped.
"""

from __future__ import annotations

import math
import os
import pathlib
import re
import shutil
import subprocess

import pytest

from conftest import REPO_ROOT, fmu_path

RUN_SH = REPO_ROOT / "tests" / "memcheck" / "run.sh"
FMUS = ["FirstOrder", "CiscreaAuv", "SmrcController"]
# Bounds of the checks, as in run.sh (docs/robustness.md).
LONGRUN_STEPS = 10_000_000
LONGRUN_STEP_S = 1e-3


def require_valgrind() -> None:
    if shutil.which("valgrind") is None:
        pytest.fail("valgrind is not installed, so the memcheck test cannot run; it is on every "
                    "machine of the project (README); Debian: apt-get install valgrind")


def run(mode: str, fmu: pathlib.Path, tmp_path: pathlib.Path, **env) -> str:
    environment = dict(os.environ, WORK_DIR=str(tmp_path), **env)
    done = subprocess.run(
        ["bash", str(RUN_SH), mode, str(fmu)],
        capture_output=True,
        text=True,
        env=environment,
        timeout=600,
    )
    output = done.stdout + done.stderr
    assert done.returncode == 0, f"run.sh {mode} {fmu.name} failed:\n{output[-4000:]}"
    return output


def assert_nothing_lost(out: str) -> None:
    """valgrind found no error and no block definitely, indirectly or possibly lost; blocks
    still reachable at exit (libstd's thread info and panic count) are allowed."""
    assert re.search(r"ERROR SUMMARY: 0 errors", out), out
    if "All heap blocks were freed -- no leaks are possible" in out:
        # valgrind's summary when nothing at all is left: then allocs == frees.
        m = re.search(r"total heap usage: ([\d,]+) allocs, ([\d,]+) frees", out)
        assert m and m.group(1) == m.group(2), out
        return
    for kind in ("definitely", "indirectly", "possibly"):
        assert re.search(rf"{kind} lost: 0 bytes in 0 blocks", out), out


@pytest.mark.parametrize("name", FMUS)
def test_memcheck_100_cycles(name, tmp_path):
    require_valgrind()
    out = run("memcheck", fmu_path(name), tmp_path)
    assert f"memcheck {name}: PASS" in out
    assert "library kept loaded" in out
    assert "cycles: 100 cycles of 100 steps" in out
    assert_nothing_lost(out)


@pytest.mark.parametrize("name", FMUS)
def test_memcheck_after_dlclose(name, tmp_path):
    """The same cycles with the library dlclosed before exit, as fmpy does: every block the
    FMU allocated must have been freed by then (each instance owns its variable table; the
    one process-wide datum, the GUID's text, is in a fixed-size static, not on the heap), so
    nothing is lost in any of valgrind's kinds."""
    require_valgrind()
    out = run("memcheck-unload", fmu_path(name), tmp_path)
    assert f"memcheck {name}: PASS" in out
    assert "library dlclosed before exit" in out
    assert "cycles: 100 cycles of 100 steps" in out
    assert_nothing_lost(out)


@pytest.mark.parametrize("name", FMUS)
def test_no_memory_growth_over_1e6_steps(name, tmp_path):
    out = run("growth", fmu_path(name), tmp_path)
    m = re.search(r"growth: heap in use (\d+) B after 100000 steps, (\d+) B after 1000000 "
                  r"steps \(([+-]\d+) B\); RSS (\d+) KiB, (\d+) KiB \(([+-]\d+) KiB\)", out)
    assert m, out
    heap_growth_b, rss_growth_kib = int(m.group(3)), int(m.group(6))
    # The success path of fmi2DoStep/fmi2GetReal/fmi2SetReal allocates nothing
    # (docs/fmi-layer.md); a leak of even one small block per step would be > 9e5 * 16 B.
    assert heap_growth_b <= 4096
    assert rss_growth_kib <= 1024


def test_long_run_no_time_drift(tmp_path):
    """10^7 steps of 1 ms (a few seconds for FirstOrder): every step with
    currentCommunicationPoint = k * h accepted, and fmi2LastSuccessfulTime = 10^4 s within
    4 ulps. The exact sum of 10^7 doubles 0.001 is 10^4 + 2.1e-13 s, which rounds to 10^4."""
    path = fmu_path("FirstOrder")
    out = run("longrun", path, tmp_path, LONGRUN_STEPS=str(LONGRUN_STEPS))
    m = re.search(r"longrun: (\d+) steps of \S+ s, (\d+) refused; fmi2LastSuccessfulTime = "
                  r"(\S+) s, expected (\S+) s: (\S+) ulps", out)
    assert m, out
    assert int(m.group(1)) == LONGRUN_STEPS
    assert int(m.group(2)) == 0
    final = float(m.group(3))
    expected = LONGRUN_STEPS * LONGRUN_STEP_S
    assert expected == 1e4
    assert abs(final - expected) <= 4 * math.ulp(expected)



# The interfaces besides FMI 2.0 Co-Simulation, per FMU of dist/, that tests/memcheck/
# interfaces.c drives (run.sh interfaces): FMI 2.0 Model Exchange, FMI 3.0 Co-Simulation and
# FMI 3.0 Model Exchange.
INTERFACES = [
    ("CiscreaAuv", ["me2"]),
    ("fmi3/CiscreaAuv", ["cs3", "me3"]),
    ("fmi3/SmrcController", ["cs3"]),
    ("FirstOrder", ["me2"]),
    ("fmi3/FirstOrder", ["cs3", "me3"]),
]
# Cycles under valgrind per interface: fewer than the Co-Simulation check's 100, as each FMU
# runs up to two interfaces twice (library kept, dlclosed); a leak per cycle shows in any.
INTERFACE_CYCLES = 20
THREADS = 8


@pytest.mark.parametrize("name,kinds", INTERFACES)
def test_other_interfaces_memcheck_and_threads(name, kinds, tmp_path):
    """Each interface under valgrind memcheck (instantiate, initialize, 100 steps with the
    inputs set and the outputs read -- Model Exchange: the importer's own Euler steps on the
    FMU's states and derivatives, an event iteration half-way -- an FMU state round trip,
    refused calls, terminate, free), with the library kept and dlclosed, and 8 instances in 8
    threads bit-identical to each run alone."""
    require_valgrind()
    out = run("interfaces", fmu_path(name), tmp_path,
              MEMCHECK_CYCLES=str(INTERFACE_CYCLES), THREADS=str(THREADS))
    ident = name.split("/")[-1]
    for kind in kinds:
        for library in ("kept", "unload"):
            assert f"interfaces memcheck {kind} {ident}: PASS (library {library})" in out, out
        assert f"interfaces threads {kind} {ident}: PASS" in out, out
    assert out.count("interfaces memcheck ") == 2 * 2 * len(kinds), "one header, one verdict"
    assert out.count(f"cycles: {INTERFACE_CYCLES} cycles of 100 steps") == 2 * len(kinds), out
    assert out.count("ERROR SUMMARY: 0 errors") == 2 * len(kinds), out
    assert not re.search(r"(definitely|indirectly|possibly) lost: [1-9]", out), out
    threads = re.findall(r"threads: (\d+) instances x \d+ steps x (\d+) outputs: (\d+) differ "
                         r"from the run alone; (\d+) of (\d+) traces differ", out)
    assert len(threads) == len(kinds), out
    for instances, outputs, differ, traces, others in threads:
        assert int(instances) == THREADS and int(outputs) > 0
        assert int(differ) == 0, out
        # The instances really ran different inputs: otherwise the comparison proves less.
        assert int(traces) == int(others) == THREADS - 1, out
