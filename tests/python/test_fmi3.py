"""The FMI 3.0 Co-Simulation FMUs (``dist/fmi3/``, the same binaries as the FMI 2.0 ones,
which export both APIs; docs/fmi-layer.md, "FMI 3.0").

- fmpy's validator and ``fmutool -check`` on every FMI 3.0 FMU: nothing reported;
- the plant at full surge through fmpy's FMI 3.0 ``simulate_fmu`` is the FMI 2.0 run to the bit,
  and reaches Table 1's top surge speed;
- the closed loop of ``examples/fmpy_closed_loop_fmi3.py`` (fmpy's FMU3Slave, arrays
  exchanged whole) writes the same CSV bytes as the FMI 2.0 loop of
  ``examples/fmpy_closed_loop.py``;
- raw calls through ctypes (every status seen, none turned into an exception): arrays by one
  value reference with nValues checked, ``time``, refused calls per state, the FMU state
  round trip and its serialized form, a panic as fmi3Fatal with the instance still freeable;
- four plant instances in four threads at once, bit-identical to each run alone;
- seeded random call sequences (valid and invalid arguments, any state) on every FMU: every
  status one of the five, every fmi3Error and fmi3Fatal explained by a message.
"""

from __future__ import annotations

import ctypes
import pathlib
import subprocess
import sys
import zipfile
from ctypes import POINTER, byref, c_bool, c_char_p, c_double, c_int32, c_size_t, c_uint32, c_void_p

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import REPO_ROOT, dist_dir

FMUS = ["FirstOrder", "CiscreaAuv", "SmrcController"]
OK, WARNING, DISCARD, ERROR, FATAL = range(5)
# Table 1 of the paper: the top surge speed, m/s (docs/plant.md).
TOP_SURGE_SPEED = 1.029


def fmi3_path(name: str) -> pathlib.Path:
    path = dist_dir() / "fmi3" / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build the FMUs first (scripts/dist)")
    return path


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_validates_every_fmi3_fmu(name):
    assert validate_fmu(str(fmi3_path(name))) == []


@pytest.mark.parametrize("name", FMUS)
def test_fmutool_check_reports_nothing(name):
    """fmu-manipulation-toolbox's ``-check`` (FMI 3.0 XSD and semantic rules): no ERROR line."""
    fmutool = pathlib.Path(sys.executable).parent / "fmutool"
    run = subprocess.run([str(fmutool), "-input", str(fmi3_path(name)), "-check"],
                         capture_output=True, text=True, timeout=120)
    lines = (run.stdout + run.stderr).splitlines()
    assert run.returncode == 0, lines
    assert not [line for line in lines if "ERROR" in line], lines
    assert any("compliant with FMI-3.0" in line for line in lines), lines


@pytest.mark.parametrize("name", FMUS)
def test_the_archive_carries_the_fmi2_binary_under_the_fmi3_platform_tuple(name):
    with zipfile.ZipFile(fmi3_path(name)) as three, zipfile.ZipFile(dist_dir() / f"{name}.fmu") as two:
        assert three.read(f"binaries/x86_64-linux/{name}.so") == two.read(f"binaries/linux64/{name}.so")


def test_full_surge_is_the_fmi2_run_to_the_bit():
    full_ahead = [1.0, 1.0, 1.0, 1.0, 0.0, 0.0]
    three = simulate_fmu(str(fmi3_path("CiscreaAuv")), stop_time=30.0, step_size=0.01,
                         start_values={"thruster_cmd": full_ahead}, output=["x", "u"])
    two = simulate_fmu(str(dist_dir() / "CiscreaAuv.fmu"), stop_time=30.0, step_size=0.01,
                       start_values={f"thruster_cmd[{i}]": v for i, v in enumerate(full_ahead, 1)},
                       output=["x", "u"])
    assert len(three) == len(two) > 100
    assert np.array_equal(three["x"], two["x"]) and np.array_equal(three["u"], two["u"])
    assert abs(three["u"][-1] - TOP_SURGE_SPEED) < 1e-3


def test_closed_loop_in_fmpy_writes_the_fmi2_bytes(tmp_path):
    common = ["--step", "0.01", "--stop", "60", "--until", "controller.path_complete"]
    three, two = tmp_path / "fmi3.csv", tmp_path / "fmi2.csv"
    subprocess.run([sys.executable, str(REPO_ROOT / "examples" / "fmpy_closed_loop_fmi3.py"),
                    "--plant", str(fmi3_path("CiscreaAuv")),
                    "--controller", str(fmi3_path("SmrcController")),
                    *common, "--out", str(three)], check=True)
    subprocess.run([sys.executable, str(REPO_ROOT / "examples" / "fmpy_closed_loop.py"),
                    "--plant", str(dist_dir() / "CiscreaAuv.fmu"),
                    "--controller", str(dist_dir() / "SmrcController.fmu"),
                    *common, "--out", str(two)], check=True)
    text = three.read_text()
    assert text == two.read_text()
    assert len(text.splitlines()) > 1000


LOG_MESSAGE = ctypes.CFUNCTYPE(None, c_void_p, c_int32, c_char_p, c_char_p)


class Raw:
    """An FMU's FMI 3.0 functions through ctypes, with the messages it logs."""

    def __init__(self, name: str, tmp_path):
        self.description = read_model_description(str(fmi3_path(name)))
        folder = extract(str(fmi3_path(name)), unzipdir=str(tmp_path / name))
        self.dll = ctypes.CDLL(str(pathlib.Path(folder) / "binaries" / "x86_64-linux" / f"{name}.so"))
        self.resources = str(pathlib.Path(folder) / "resources") + "/"
        self.messages: list[tuple[int, str]] = []
        self.callback = LOG_MESSAGE(
            lambda _env, status, _cat, message: self.messages.append((status, message.decode())))
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        d = self.dll
        d.fmi3InstantiateCoSimulation.restype = c_void_p
        d.fmi3InstantiateCoSimulation.argtypes = [
            c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool, POINTER(c_uint32),
            c_size_t, c_void_p, LOG_MESSAGE, c_void_p]
        for f in ("fmi3ExitInitializationMode", "fmi3Terminate", "fmi3Reset", "fmi3EnterEventMode"):
            getattr(d, f).argtypes = [c_void_p]
        d.fmi3FreeInstance.argtypes = [c_void_p]
        d.fmi3FreeInstance.restype = None
        d.fmi3EnterInitializationMode.argtypes = [c_void_p, c_bool, c_double, c_double, c_bool, c_double]
        d.fmi3DoStep.argtypes = [c_void_p, c_double, c_double, c_bool, POINTER(c_bool),
                                 POINTER(c_bool), POINTER(c_bool), POINTER(c_double)]
        for f, t in (("Float64", c_double), ("Boolean", c_bool), ("Int32", c_int32)):
            getattr(d, f"fmi3Get{f}").argtypes = [c_void_p, POINTER(c_uint32), c_size_t, POINTER(t), c_size_t]
            getattr(d, f"fmi3Set{f}").argtypes = [c_void_p, POINTER(c_uint32), c_size_t, POINTER(t), c_size_t]
        d.fmi3GetFMUState.argtypes = [c_void_p, POINTER(c_void_p)]
        d.fmi3SetFMUState.argtypes = [c_void_p, c_void_p]
        d.fmi3FreeFMUState.argtypes = [c_void_p, POINTER(c_void_p)]
        d.fmi3SerializedFMUStateSize.argtypes = [c_void_p, c_void_p, POINTER(c_size_t)]
        d.fmi3SerializeFMUState.argtypes = [c_void_p, c_void_p, POINTER(ctypes.c_uint8), c_size_t]
        d.fmi3DeserializeFMUState.argtypes = [c_void_p, POINTER(ctypes.c_uint8), c_size_t, POINTER(c_void_p)]
        d.fmi3GetVersion.restype = c_char_p

    def instantiate(self, token=None, event_mode=False, intermediate=(), logging=False):
        token = token or self.description.instantiationToken
        required = (c_uint32 * len(intermediate))(*[self.vr[x] for x in intermediate])
        return self.dll.fmi3InstantiateCoSimulation(
            b"raw", token.encode(), self.resources.encode(), False, logging, event_mode, False,
            required if intermediate else None, len(intermediate), None, self.callback, None)

    def initialize(self, i, stop=10.0):
        assert self.dll.fmi3EnterInitializationMode(i, False, 0.0, 0.0, True, stop) == OK
        assert self.dll.fmi3ExitInitializationMode(i) == OK

    def step(self, i, t, h):
        flags = [c_bool(), c_bool(), c_bool()]
        last = c_double()
        status = self.dll.fmi3DoStep(i, t, h, True, *(byref(f) for f in flags), byref(last))
        return status, [f.value for f in flags], last.value

    def get(self, i, names, n, kind="Float64", ctype=c_double):
        vrs = (c_uint32 * len(names))(*[self.vr[x] for x in names])
        out = (ctype * n)()
        status = getattr(self.dll, f"fmi3Get{kind}")(i, vrs, len(names), out, n)
        return status, list(out)

    def set(self, i, names, values, kind="Float64", ctype=c_double, n=None):
        vrs = (c_uint32 * len(names))(*[self.vr[x] for x in names])
        vals = (ctype * len(values))(*values)
        return getattr(self.dll, f"fmi3Set{kind}")(i, vrs, len(names), vals,
                                                   len(values) if n is None else n)

    def errors(self, *words):
        return any(s == ERROR and all(w in m for w in words) for s, m in self.messages)

    def restore_serialized(self, i, state, j):
        """FMU state `state` of instance `i`, serialized, deserialized by instance `j` and
        set there: `j` continues from it. Returns `j`'s FMU state (for fmi3FreeFMUState)."""
        size = c_size_t()
        assert self.dll.fmi3SerializedFMUStateSize(i, state, byref(size)) == OK
        buffer = (ctypes.c_uint8 * size.value)()
        assert self.dll.fmi3SerializeFMUState(i, state, buffer, size.value) == OK
        copy = c_void_p()
        assert self.dll.fmi3DeserializeFMUState(j, buffer, size.value, byref(copy)) == OK
        assert self.dll.fmi3SetFMUState(j, copy) == OK
        return copy


def test_version_and_refused_instantiations(tmp_path):
    raw = Raw("CiscreaAuv", tmp_path)
    assert raw.dll.fmi3GetVersion() == b"3.0"
    assert raw.instantiate(token="{not-this-one}") is None
    assert raw.errors("fmi3InstantiateCoSimulation", "not this FMU")
    assert raw.instantiate(event_mode=True) is None
    assert raw.errors("eventModeUsed")


def test_required_intermediate_variables_are_ignored_with_a_warning(tmp_path):
    # fmusim's --intermediate-update names variables to every FMU; this one never enters
    # intermediate update mode, so it instantiates, says so, and steps as usual.
    raw = Raw("CiscreaAuv", tmp_path)
    i = raw.instantiate(intermediate=["x", "y"], logging=True)
    assert i
    assert any(s == WARNING and "2 requiredIntermediateVariables ignored" in m
               for s, m in raw.messages)
    raw.initialize(i)
    assert raw.step(i, 0.0, 0.01)[0] == OK
    raw.dll.fmi3FreeInstance(i)


def test_arrays_time_and_states(tmp_path):
    raw = Raw("CiscreaAuv", tmp_path)
    i = raw.instantiate()
    assert i
    # Before initialization: no getter (the instantiated state), a settable array input.
    assert raw.get(i, ["x"], 1)[0] == ERROR
    assert raw.errors("fmi3GetFloat64", "not allowed in state instantiated")
    assert raw.set(i, ["thruster_cmd"], [1.0, 1.0, 1.0, 1.0, 0.0, 0.0]) == OK
    # nValues must be the array's six elements.
    assert raw.set(i, ["thruster_cmd"], [1.0] * 6, n=5) == ERROR
    assert raw.errors("nValues is 5", "6 elements")
    # A step before initialization is refused by the state machine.
    assert raw.step(i, 0.0, 0.01)[0] == ERROR
    raw.initialize(i)
    status, commands = raw.get(i, ["thruster_cmd"], 6)
    assert status == OK and commands == [1.0, 1.0, 1.0, 1.0, 0.0, 0.0]
    # A saturating array input: clamped with fmi3Warning, as in FMI 2.0.
    assert raw.set(i, ["thruster_cmd"], [2.0, 1.0, 1.0, 1.0, 0.0, 0.0]) == WARNING
    assert raw.get(i, ["thruster_cmd"], 6)[1][0] == 1.0
    # A fixed parameter after initialization is refused, the batch unchanged.
    assert raw.set(i, ["mass"], [1.0]) == ERROR
    h = 0.01
    for k in range(100):
        status, (event, terminate, early), last = raw.step(i, k * h, h)
        assert status == OK and not event and not terminate and not early
    # time is the FMU's time after 100 steps (Neumaier sum of 0.01: 1.0 within an ulp).
    status, (time, u) = raw.get(i, ["time", "u"], 2)
    assert status == OK and abs(time - 1.0) <= 2.3e-16 and abs(last - time) == 0.0
    assert u > 0.0
    assert raw.set(i, ["time"], [2.0]) == ERROR
    # A communication point that is not the FMU's time is refused, the state unchanged.
    assert raw.step(i, 5.0, h)[0] == ERROR
    # FMU state: save, run on, restore, run on again: the same numbers.
    state = c_void_p()
    assert raw.dll.fmi3GetFMUState(i, byref(state)) == OK
    for k in range(100, 150):
        assert raw.step(i, k * h, h)[0] == OK
    after = raw.get(i, ["x", "y", "u"], 3)[1]
    assert raw.dll.fmi3SetFMUState(i, state) == OK
    for k in range(100, 150):
        assert raw.step(i, k * h, h)[0] == OK
    assert raw.get(i, ["x", "y", "u"], 3)[1] == after
    # The serialized state into a second instance continues identically.
    j = raw.instantiate()
    raw.restore_serialized(i, state, j)
    for k in range(100, 150):
        assert raw.step(j, k * h, h)[0] == OK
    assert raw.get(j, ["x", "y", "u"], 3)[1] == after
    # What this FMU does not offer is refused with the reason.
    assert raw.dll.fmi3EnterEventMode(i) == ERROR
    assert raw.errors("fmi3EnterEventMode", "no event mode")
    assert raw.dll.fmi3Terminate(i) == OK
    assert raw.step(i, 1.5, h)[0] == ERROR
    assert raw.errors("fmi3DoStep is not allowed in state terminated")
    assert raw.dll.fmi3FreeFMUState(i, byref(state)) == OK and state.value is None
    raw.dll.fmi3FreeInstance(i)
    raw.dll.fmi3FreeInstance(j)


def test_a_panic_is_fatal_and_the_instance_still_freeable(tmp_path):
    raw = Raw("FirstOrder", tmp_path)
    i = raw.instantiate()
    raw.initialize(i)
    assert raw.set(i, ["trigger_panic"], [True], kind="Boolean", ctype=c_bool) == OK
    assert raw.step(i, 0.0, 0.1)[0] == FATAL
    assert any(s == FATAL and "panicked" in m for s, m in raw.messages)
    assert raw.get(i, ["y"], 1)[0] == ERROR
    raw.dll.fmi3FreeInstance(i)


def alone_and_in_threads(raw, commands_per_instance, steps, h=0.01):
    """Each instance's (x, u) after every step: run one at a time, then all at once, one
    thread each (ctypes lets go of the GIL during the calls, so they do run together)."""
    import threading

    def run(commands, out):
        i = raw.instantiate()
        assert raw.set(i, ["thruster_cmd"], commands) == OK
        raw.initialize(i, stop=steps * h)
        for k in range(steps):
            assert raw.step(i, k * h, h)[0] == OK
            out.append(tuple(raw.get(i, ["x", "u"], 2)[1]))
        raw.dll.fmi3FreeInstance(i)

    alone = []
    for commands in commands_per_instance:
        trace = []
        run(commands, trace)
        alone.append(trace)
    together = [[] for _ in commands_per_instance]
    threads = [threading.Thread(target=run, args=(c, t))
               for c, t in zip(commands_per_instance, together)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return alone, together


def test_four_threads_bit_identical_to_alone(tmp_path):
    raw = Raw("CiscreaAuv", tmp_path)
    commands = [[0.25 * (n + 1)] * 4 + [0.0, 0.0] for n in range(4)]
    alone, together = alone_and_in_threads(raw, commands, steps=300)
    assert together == alone
    # Different inputs gave different traces, so cross-talk would have shown.
    assert len({trace[-1] for trace in alone}) == 4


FUZZ_SEQUENCES = 40
FUZZ_CALLS = 60


def fuzz_sequence(raw, rng):
    """Random FMI 3.0 calls on one instance (valid and invalid arguments, any state). The
    oracle: no crash; every status one of the five; every fmi3Error and fmi3Fatal comes with a
    message of that status; after fmi3Fatal every call but fmi3FreeInstance is refused."""
    i = raw.instantiate()
    assert i
    floats = [v for v in raw.description.modelVariables if v.type == "Float64"]
    fatal = False
    t = 0.0
    for _ in range(FUZZ_CALLS):
        before = len(raw.messages)
        choice = rng.integers(9)
        if choice == 0:
            v = floats[rng.integers(len(floats))]
            n = int(np.prod(v.shape)) if v.shape else 1
            values = rng.choice([0.0, 0.5, -3.0, 1e300, float("nan")], size=n).tolist()
            status = raw.set(i, [v.name], values, n=n + int(rng.integers(-1, 2)))
        elif choice == 1:
            v = floats[rng.integers(len(floats))]
            n = int(np.prod(v.shape)) if v.shape else 1
            status = raw.get(i, [v.name], n)[0]
        elif choice == 2:
            h = float(rng.choice([0.01, 0.1, -1.0, 0.0, 1e9]))
            status, _, last = raw.step(i, t if rng.random() < 0.8 else t + 1.0, h)
            if status == OK:
                t = last
        elif choice == 3:
            status = raw.dll.fmi3EnterInitializationMode(i, False, 0.0, 0.0, True, 1e4)
        elif choice == 4:
            status = raw.dll.fmi3ExitInitializationMode(i)
        elif choice == 5:
            status = raw.dll.fmi3Terminate(i)
        elif choice == 6:
            status = raw.dll.fmi3Reset(i)
            t = 0.0
        elif choice == 7:
            state = c_void_p()
            status = raw.dll.fmi3GetFMUState(i, byref(state))
            if status == OK:
                assert raw.dll.fmi3FreeFMUState(i, byref(state)) == OK
        else:
            status = raw.dll.fmi3EnterEventMode(i)
        assert status in (OK, WARNING, DISCARD, ERROR, FATAL)
        if fatal:
            assert status == ERROR
        if status in (ERROR, FATAL):
            assert any(s == status for s, _ in raw.messages[before:]), (choice, status)
        fatal = fatal or status == FATAL
    raw.dll.fmi3FreeInstance(i)


@pytest.mark.parametrize("name", FMUS)
def test_random_call_sequences(name, tmp_path):
    raw = Raw(name, tmp_path)
    rng = np.random.default_rng(1)
    for _ in range(FUZZ_SEQUENCES):
        fuzz_sequence(raw, rng)
