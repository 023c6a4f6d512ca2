"""A short run of the FMI call-sequence fuzzer (tests/fuzz/fmi_fuzz.py) on every FMU of
dist/: 300 seeded sequences each, no crash, no hang, every fmi2Error/fmi2Fatal logged, no
oracle violation; the same seed gives the same summary. The full run is
``python tests/fuzz/fmi_fuzz.py --sequences 10000 --seed 1 dist/*.fmu`` (docs/robustness.md).

The short run caps drawn communication steps at 1e4 s (--max-step-size) while huge steps
(1e9 s, 1e300 s) hang CiscreaAuv and SmrcController; test_huge_step_returns checks those
directly and is marked as an expected failure for the two until they are fixed.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

from conftest import REPO_ROOT, dist_dir

FUZZ = REPO_ROOT / "tests" / "fuzz" / "fmi_fuzz.py"
FMUS = ["FirstOrder", "CiscreaAuv", "SmrcController"]
REQUIRED = {"FirstOrder"}
SEQUENCES = 300
SEED = 1
MAX_STEP_S = 1e4  # see the module docstring
TIMEOUT_S = 5.0  # per sequence; a normal one takes milliseconds
HUGE_STEP_TIMEOUT_S = 5.0  # FirstOrder answers in microseconds


def present() -> list:
    paths = [dist_dir() / f"{n}.fmu" for n in FMUS]
    missing = [p for p, n in zip(paths, FMUS) if n in REQUIRED and not p.is_file()]
    if missing:
        pytest.fail(f"{missing[0]} does not exist (build the FMUs into {dist_dir()})")
    return [p for p in paths if p.is_file()]


def fuzz(tmp_path, fmus, sequences=SEQUENCES, seed=SEED) -> dict:
    out = tmp_path / f"fuzz-{seed}-{sequences}-{len(fmus)}.json"
    done = subprocess.run(
        [sys.executable, str(FUZZ), "--sequences", str(sequences), "--seed", str(seed),
         "--max-step-size", str(MAX_STEP_S), "--timeout", str(TIMEOUT_S), "--json", str(out),
         *map(str, fmus)],
        capture_output=True, text=True, timeout=900,
    )
    assert out.exists(), done.stdout + done.stderr
    summary = json.loads(out.read_text())
    summary["stdout"] = done.stdout
    return summary


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    return fuzz(tmp_path_factory.mktemp("fuzz"), present())


@pytest.mark.parametrize("name", FMUS)
def test_short_fuzz_run(short_run, name):
    by_name = {f["fmu"]: f for f in short_run["fmus"]}
    if name not in by_name:
        pytest.skip(f"{name}.fmu is not in {dist_dir()}")
    s = by_name[name]
    report = short_run["stdout"]
    assert s["crashes"] == [], report
    assert s["hangs"] == [], report
    assert s["sequences"] == SEQUENCES, report
    assert s["errors_unlogged"] == 0, report
    assert s["oracle_violations"] == 0, report
    assert s["bad_format"] == 0 and s["null_strings"] == 0, report
    # The run reached deep states: successful steps, caught errors, saved and restored states.
    assert s["statuses"]["fmi2DoStep"].get("OK", 0) > 100
    assert s["statuses"]["fmi2SetFMUstate"].get("OK", 0) > 10
    assert s["statuses"]["fmi2DeSerializeFMUstate"].get("OK", 0) > 10
    assert s["errors_checked"] > 1000
    # Every exported function was called.
    assert len(s["statuses"]) + 4 >= 34  # + Instantiate, FreeInstance, GetTypesPlatform, GetVersion


def test_same_seed_same_summary(tmp_path):
    first_order = dist_dir() / "FirstOrder.fmu"
    if not first_order.is_file():
        pytest.fail(f"{first_order} does not exist")
    runs = []
    for label, seed in (("a", SEED), ("b", SEED), ("c", SEED + 1)):
        (tmp_path / label).mkdir()
        runs.append(fuzz(tmp_path / label, [first_order], sequences=100, seed=seed))
    a, b, c = runs
    strip = lambda s: {k: v for k, v in s["fmus"][0].items() if k != "elapsed_s"}  # noqa: E731
    assert strip(a) == strip(b)
    assert strip(a)["digest"] != strip(c)["digest"]


HUGE_STEP_CHILD = textwrap.dedent("""
    import ctypes, pathlib, sys, tempfile
    sys.path.insert(0, sys.argv[1])
    import fmi_ctypes as F
    info = F.unpack(pathlib.Path(sys.argv[2]), pathlib.Path(tempfile.mkdtemp()))
    lib = F.Library(info.library)
    messages = []
    logger = F.LOGGER_TYPE(lambda *args: messages.append(args[4]))
    functions = F.CallbackFunctions(ctypes.cast(logger, ctypes.c_void_p).value, None, None, None, None)
    c = lib["fmi2Instantiate"](b"huge", F.CO_SIMULATION, info.guid.encode(), None,
                               ctypes.addressof(functions), 0, 0)
    assert lib["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0) == F.OK
    assert lib["fmi2EnterInitializationMode"](c) == F.OK
    assert lib["fmi2ExitInitializationMode"](c) == F.OK
    status = lib["fmi2DoStep"](c, 0.0, float(sys.argv[3]), 1)
    print(status, len(messages))
""")


@pytest.mark.parametrize("step_s", [1e9, 1e300])
@pytest.mark.parametrize("name", FMUS)
def test_huge_step_returns(name, step_s, request):
    """fmi2DoStep(0, 1e9 s or 1e300 s) with no stop time must answer in bounded time
    (a result or a refusal with a message), not run for hours."""
    path = dist_dir() / f"{name}.fmu"
    if not path.is_file():
        pytest.skip(f"{path} does not exist")
    if name in ("CiscreaAuv", "SmrcController"):
        request.applymarker(pytest.mark.xfail(
            strict=True,
            reason="known hang: the work of one step grows with its size without bound "
            "(ciscrea-physics Vehicle::step sub-steps; SmrcController::do_step sample loop); "
            "reported to the lead (docs/robustness.md)"))
    try:
        done = subprocess.run(
            [sys.executable, "-c", HUGE_STEP_CHILD, str(FUZZ.parent), str(path), repr(step_s)],
            capture_output=True, text=True, timeout=HUGE_STEP_TIMEOUT_S,
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"fmi2DoStep(0, {step_s} s) did not return within {HUGE_STEP_TIMEOUT_S} s")
    assert done.returncode == 0, done.stderr
    status, messages = map(int, done.stdout.split())
    if status in (3, 4):  # fmi2Error, fmi2Fatal: must say why
        assert messages > 0
