"""A short run of the FMI call-sequence fuzzer (tests/fuzz/fmi_fuzz.py) on every FMU of
dist/: 300 seeded sequences each, no crash, no hang, every fmi2Error/fmi2Fatal logged, no
oracle violation; the same seed gives the same summary. The full run is
``python tests/fuzz/fmi_fuzz.py --sequences 10000 --seed 1 dist/*.fmu`` (docs/robustness.md).

Every step size is drawn, huge ones (1e9 s, 1e300 s) included; test_huge_step_returns checks
them directly: FirstOrder solves any step in closed form, CiscreaAuv and SmrcController refuse
a step beyond their step limit at once, with a message, and then step normally.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

from conftest import REPO_ROOT, fmu_path

FUZZ = REPO_ROOT / "tests" / "fuzz" / "fmi_fuzz.py"
FMUS = ["FirstOrder", "CiscreaAuv", "SmrcController"]
OK, ERROR = 0, 3  # fmi2Status (FMI 2.0 spec 2.1.3)
SEQUENCES = 300
SEED = 1
TIMEOUT_S = 5.0  # per sequence; a normal one takes milliseconds
STEP_CHILD_TIMEOUT_S = 10.0  # the whole child process: start-up, unzip, a few calls
STEP_CALL_S = 1.0  # the tested fmi2DoStep itself: a refusal or a closed form takes microseconds


def present() -> list:
    """Every FMU of FMUS in dist/ (a missing one fails the test)."""
    return [fmu_path(n) for n in FMUS]


def fuzz(tmp_path, fmus, sequences=SEQUENCES, seed=SEED, script=FUZZ) -> dict:
    """The JSON summary of `script` (this fuzzer, or test_fuzz3's FMI 3.0 one) run on `fmus`,
    with its console report under "stdout"."""
    out = tmp_path / f"{script.stem}-{seed}-{sequences}-{len(fmus)}.json"
    done = subprocess.run(
        [sys.executable, str(script), "--sequences", str(sequences), "--seed", str(seed),
         "--timeout", str(TIMEOUT_S), "--json", str(out),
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
    report = short_run["stdout"]
    assert name in by_name, f"the fuzzer did not report on {name}:\n{report}"
    s = by_name[name]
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
    first_order = fmu_path("FirstOrder")
    runs = []
    for label, seed in (("a", SEED), ("b", SEED), ("c", SEED + 1)):
        (tmp_path / label).mkdir()
        runs.append(fuzz(tmp_path / label, [first_order], sequences=100, seed=seed))
    a, b, c = runs
    strip = lambda s: {k: v for k, v in s["fmus"][0].items() if k != "elapsed_s"}  # noqa: E731
    assert strip(a) == strip(b)
    assert strip(a)["digest"] != strip(c)["digest"]


# One instance in a child process: fmi2SetReal(name = value) in initialization mode if asked,
# then fmi2DoStep(0, step) timed, then one step of the default size from the FMU's time.
# Prints a JSON record of the statuses, the statuses of the messages, times and an output.
STEP_CHILD = textwrap.dedent("""
    import ctypes, json, pathlib, sys, tempfile, time
    sys.path.insert(0, sys.argv[1])
    import fmi_ctypes as F
    info = F.unpack(pathlib.Path(sys.argv[2]), pathlib.Path(tempfile.mkdtemp()))
    config = json.loads(sys.argv[3])
    vr = {v.name: v.vr for v in info.variables}
    lib = F.Library(info.library)
    messages = []
    logger = F.LOGGER_TYPE(lambda *args: messages.append(args[2]))
    functions = F.CallbackFunctions(ctypes.cast(logger, ctypes.c_void_p).value, None, None, None, None)
    c = lib["fmi2Instantiate"](b"step", F.CO_SIMULATION, info.guid.encode(), None,
                               ctypes.addressof(functions), 0, 0)
    assert c
    assert lib["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0) == F.OK
    assert lib["fmi2EnterInitializationMode"](c) == F.OK
    if config["set"]:
        name, value = config["set"]
        assert lib["fmi2SetReal"](c, ctypes.byref(ctypes.c_uint(vr[name])), 1,
                                  ctypes.byref(ctypes.c_double(value))) == F.OK, name
    assert lib["fmi2ExitInitializationMode"](c) == F.OK

    def fmu_time():
        t = ctypes.c_double(float("nan"))
        assert lib["fmi2GetRealStatus"](c, F.LAST_SUCCESSFUL_TIME, ctypes.byref(t)) == F.OK
        return t.value

    def output():
        if not config["get"]:
            return None
        y = ctypes.c_double(float("nan"))
        assert lib["fmi2GetReal"](c, ctypes.byref(ctypes.c_uint(vr[config["get"]])), 1,
                                  ctypes.byref(y)) == F.OK
        return y.value

    t0 = time.perf_counter()
    first = lib["fmi2DoStep"](c, 0.0, config["step"], 1)
    elapsed_s = time.perf_counter() - t0
    first_messages = list(messages)
    time_after_first, y_after_first = fmu_time(), output()
    normal = lib["fmi2DoStep"](c, time_after_first, info.step_size, 1)
    result = dict(first=first, elapsed_s=elapsed_s, first_messages=first_messages,
                  time_after_first=time_after_first, y_after_first=y_after_first, normal=normal,
                  normal_messages=messages[len(first_messages):], time_after_normal=fmu_time(),
                  step_size=info.step_size)
    lib["fmi2FreeInstance"](c)
    print(json.dumps(result))
""")


def step_in_child(name: str, step_s: float, set_=None, get=None) -> dict:
    path = fmu_path(name)
    config = json.dumps({"step": step_s, "set": set_, "get": get})
    try:
        done = subprocess.run(
            [sys.executable, "-c", STEP_CHILD, str(FUZZ.parent), str(path), config],
            capture_output=True, text=True, timeout=STEP_CHILD_TIMEOUT_S,
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"{name}: fmi2DoStep(0, {step_s} s) with {set_} did not return within "
                    f"{STEP_CHILD_TIMEOUT_S} s")
    assert done.returncode == 0, done.stderr
    r = json.loads(done.stdout)
    assert r["elapsed_s"] < STEP_CALL_S, r
    return r


def assert_refused_unchanged(r: dict) -> None:
    """The first step was refused with fmi2Error and a message, and computed nothing."""
    assert r["first"] == ERROR, r
    assert any(status == ERROR for status in r["first_messages"]), r
    assert r["time_after_first"] == 0.0, r


# How each FMU must answer a huge step, from its model (not from its output):
# - FirstOrder integrates y' = (k u - y) / tau exactly over any step: a step of 1e9 s
#   (1e9 time constants of 1 s) from y = 0 with u = 1, k = 1 ends at the steady state y = k u = 1
#   exactly (1 - exp(-1e9) rounds to 1), so the step is accepted;
# - CiscreaAuv computes at most 10^6 RK4 sub-steps of internal_step = 0.01 s per fmi2DoStep
#   (10^4 s) and SmrcController at most 10^6 sample instants of 0.1 s (10^5 s): a step of 1e9 s
#   or 1e300 s is refused with fmi2Error before any work, and the instance stays in stepComplete.
ACCEPTS_HUGE = {"FirstOrder": {"set": ["u", 1.0], "get": "y"}}


@pytest.mark.parametrize("step_s", [1e9, 1e300])
@pytest.mark.parametrize("name", FMUS)
def test_huge_step_returns(name, step_s):
    """fmi2DoStep(0, 1e9 s or 1e300 s) with no stop time answers at once: FirstOrder with
    the steady state, the others with fmi2Error and a message, after which the instance
    still takes a normal step from its unchanged time."""
    if name in ACCEPTS_HUGE:
        r = step_in_child(name, step_s, ACCEPTS_HUGE[name]["set"], ACCEPTS_HUGE[name]["get"])
        assert r["first"] == OK, r
        assert r["time_after_first"] == step_s
        assert r["y_after_first"] == 1.0  # k u, the steady state
        assert r["normal"] == OK, r
        assert r["time_after_normal"] == step_s + r["step_size"]  # correctly rounded sum
    else:
        r = step_in_child(name, step_s)
        assert_refused_unchanged(r)
        # Still in stepComplete: the next step from the unchanged time is an ordinary one.
        assert r["normal"] == OK, r
        assert r["normal_messages"] == [], r
        assert r["time_after_normal"] == r["step_size"]


def test_smallest_internal_step_bounds_the_step():
    """CiscreaAuv with internal_step at its min, 1e-6 s: a step of 1e4 s (its longest at the
    default 0.01 s) would need 1e10 RK4 sub-steps and is refused at once; a step of the
    default 0.01 s (1e4 sub-steps) is then taken normally."""
    r = step_in_child("CiscreaAuv", 1e4, ["internal_step", 1e-6])
    assert_refused_unchanged(r)
    assert r["normal"] == OK, r
    assert r["time_after_normal"] == r["step_size"]
