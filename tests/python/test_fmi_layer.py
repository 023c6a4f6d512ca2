"""The FMI 2.0 Co-Simulation export layer (crate fmi-export) seen from an importer: fmpy's
low-level FMU2Slave calls the shared library's functions directly, and every status is
checked raw (fmpy's wrappers would raise FMICallException on fmi2Error).

Generic checks run on every FMU of dist/ (each must be there: a missing one fails);
FirstOrder's own tests check the numbers against the analytic solution of its first-order
lag and exercise each kind of variable. See docs/fmi-layer.md.
"""

from __future__ import annotations

import itertools
import math
import struct
from ctypes import (
    byref,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    create_string_buffer,
)

import pytest
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2CoSimulation,
    fmi2Discard,
    fmi2DoStepStatus,
    fmi2Error,
    fmi2False,
    fmi2Fatal,
    fmi2FMUstate,
    fmi2LastSuccessfulTime,
    fmi2ModelExchange,
    fmi2OK,
    fmi2PendingStatus,
    fmi2Terminated,
    fmi2True,
    fmi2Warning,
)
from fmpy.logging import addLoggerProxy

FMUS = ["FirstOrder", "CiscreaAuv", "SmrcController"]

# Steps the generic tests take at the FMU's default step size (short runs: the checks are
# about the layer, not the physics).
STEPS_BEFORE_STATE = 20
STEPS_AFTER_STATE = 20


class Log:
    """What reached the logger: (status, category, message) tuples."""

    def __init__(self):
        self.records: list[tuple[int, str, str]] = []

    def callback(self, _env, _instance_name, status, category, message):
        self.records.append(
            (
                status,
                (category or b"").decode("utf-8", "replace"),
                (message or b"").decode("utf-8", "replace"),
            )
        )

    def clear(self):
        self.records.clear()

    def with_status(self, status: int) -> list[str]:
        return [m for s, _, m in self.records if s == status]

    def has(self, status: int, *words: str) -> bool:
        """A message of this status containing every word."""
        return any(all(w in m for w in words) for m in self.with_status(status))

    def categories(self) -> set[str]:
        return {c for _, c, _ in self.records}


# fmpy's native logger proxy (which formats the variadic message) keeps ONE Python callback
# per process, so all instances share one dispatcher that routes by instance name.
_LOGS: dict[str, Log] = {}
_NAMES = itertools.count()


def _dispatch(env, instance_name, status, category, message):
    log = _LOGS.get((instance_name or b"").decode("utf-8", "replace"))
    if log is not None:
        log.callback(env, instance_name, status, category, message)


_DISPATCHER = fmi2CallbackLoggerTYPE(_dispatch)


def array(ctype, values):
    return (ctype * len(values))(*values)


def bits(x: float) -> bytes:
    return struct.pack("<d", x)


class Instance:
    """One FMU instance driven through raw FMI calls: every method returns the status."""

    def __init__(
        self,
        fmu,
        name="instance",
        guid=None,
        fmu_type=fmi2CoSimulation,
        resource_location="default",
        logging_on=False,
        with_callbacks=True,
        with_logger=True,
    ):
        self.fmu = fmu
        name = f"{name}-{next(_NAMES)}"  # unique: the logger dispatches by it
        self.slave = FMU2Slave(
            guid=fmu.guid,
            unzipDirectory=str(fmu.unzip_dir),
            modelIdentifier=fmu.model_identifier,
            instanceName=name,
        )
        self.f = self.slave._functions
        self.log = Log()
        # The memory callbacks stay NULL: the layer must not need them.
        self.callbacks = fmi2CallbackFunctions()
        if with_logger:
            _LOGS[name] = self.log
            self.callbacks.logger = _DISPATCHER
            addLoggerProxy(byref(self.callbacks))
        if resource_location == "default":
            resource_location = (fmu.unzip_dir / "resources").as_uri()
        self.c = self.f["fmi2Instantiate"](
            name.encode(),
            fmu_type,
            (fmu.guid if guid is None else guid).encode(),
            None if resource_location is None else resource_location.encode(),
            byref(self.callbacks) if with_callbacks else None,
            fmi2False,
            fmi2True if logging_on else fmi2False,
        )

    def call(self, function: str, *args) -> int:
        return self.f[function](self.c, *args)

    def free(self):
        if self.slave is not None:
            if self.c:
                self.f["fmi2FreeInstance"](self.c)
            self.c = None
            self.slave.freeLibrary()
            self.slave = None

    # --- lifecycle

    def setup(self, start=0.0, stop=None, tolerance=None) -> int:
        return self.call(
            "fmi2SetupExperiment",
            fmi2False if tolerance is None else fmi2True,
            0.0 if tolerance is None else tolerance,
            start,
            fmi2False if stop is None else fmi2True,
            0.0 if stop is None else stop,
        )

    def initialize(self, start=0.0, stop=None, before_exit=None):
        assert self.setup(start, stop) == fmi2OK, self.log.records
        assert self.call("fmi2EnterInitializationMode") == fmi2OK, self.log.records
        if before_exit is not None:
            before_exit(self)
        assert self.call("fmi2ExitInitializationMode") == fmi2OK, self.log.records

    def step(self, t: float, h: float) -> int:
        return self.call("fmi2DoStep", t, h, fmi2True)

    # --- values

    def set_real(self, vrs, values) -> int:
        return self.call(
            "fmi2SetReal", array(c_uint, vrs), len(vrs), array(c_double, values)
        )

    def get_real(self, vrs):
        out = (c_double * len(vrs))()
        status = self.call("fmi2GetReal", array(c_uint, vrs), len(vrs), out)
        return status, list(out)

    def real(self, vr: int) -> float:
        status, values = self.get_real([vr])
        assert status == fmi2OK, self.log.records
        return values[0]

    def set_integer(self, vrs, values) -> int:
        return self.call(
            "fmi2SetInteger", array(c_uint, vrs), len(vrs), array(c_int, values)
        )

    def get_integer(self, vrs):
        out = (c_int * len(vrs))()
        status = self.call("fmi2GetInteger", array(c_uint, vrs), len(vrs), out)
        return status, list(out)

    def set_boolean(self, vrs, values) -> int:
        return self.call(
            "fmi2SetBoolean", array(c_uint, vrs), len(vrs), array(c_int, values)
        )

    def get_boolean(self, vrs):
        out = (c_int * len(vrs))()
        status = self.call("fmi2GetBoolean", array(c_uint, vrs), len(vrs), out)
        return status, list(out)

    def set_string(self, vrs, values) -> int:
        return self.call(
            "fmi2SetString", array(c_uint, vrs), len(vrs), array(c_char_p, values)
        )

    def get_string(self, vrs):
        out = (c_char_p * len(vrs))()
        status = self.call("fmi2GetString", array(c_uint, vrs), len(vrs), out)
        return status, out

    # --- FMU states

    def get_state(self):
        state = fmi2FMUstate()
        status = self.call("fmi2GetFMUstate", byref(state))
        return status, state

    def set_state(self, state) -> int:
        return self.call("fmi2SetFMUstate", state)

    def free_state(self, state) -> int:
        return self.call("fmi2FreeFMUstate", byref(state))

    def serialize(self, state) -> bytes:
        size = c_size_t()
        assert self.call("fmi2SerializedFMUstateSize", state, byref(size)) == fmi2OK
        buffer = create_string_buffer(size.value)
        assert self.call("fmi2SerializeFMUstate", state, buffer, size.value) == fmi2OK
        return buffer.raw

    def deserialize(self, data: bytes):
        buffer = create_string_buffer(data, len(data))
        state = fmi2FMUstate()
        status = self.call("fmi2DeSerializeFMUstate", buffer, len(data), byref(state))
        return status, state


@pytest.fixture
def instances():
    """``new(fmu, **options)`` makes an Instance that is freed after the test."""
    made: list[Instance] = []

    def new(fmu, **options) -> Instance:
        inst = Instance(fmu, **options)
        made.append(inst)
        return inst

    yield new
    for inst in made:
        inst.free()


@pytest.fixture(params=FMUS)
def fmu(request, unpacked_fmu):
    return unpacked_fmu(request.param)


@pytest.fixture
def first_order(unpacked_fmu):
    return unpacked_fmu("FirstOrder")


def step_size(fmu) -> float:
    return fmu.default_experiment.get("stepSize", 0.01)


def drive_inputs(inst: Instance):
    """Moves every Real input away from its start (within its range), so that the run has
    something to remember."""
    for v in inst.fmu.of("Real", "input"):
        start = float(v.start or 0.0)
        target = start + 0.5 * (v.max - start) if v.max is not None else start + 0.5
        assert inst.set_real([v.vr], [target]) == fmi2OK, inst.log.records


def run(inst: Instance, t0: float, h: float, n: int) -> float:
    for i in range(n):
        status = inst.step(t0 + i * h, h)
        assert status in (fmi2OK, fmi2Warning), (status, inst.log.records)
    return t0 + n * h


def outputs(inst: Instance) -> list[bytes]:
    """Every Real output, as bit patterns (for exact comparisons)."""
    vrs = [v.vr for v in inst.fmu.of("Real", "output")]
    status, values = inst.get_real(vrs)
    assert status == fmi2OK, inst.log.records
    return [bits(x) for x in values]


# --------------------------------------------------------------------------------------------
# Generic checks, on every FMU
# --------------------------------------------------------------------------------------------


def test_types_platform_and_version(fmu, instances):
    inst = instances(fmu)
    assert inst.f["fmi2GetTypesPlatform"]() == b"default"
    assert inst.f["fmi2GetVersion"]() == b"2.0"


def test_wrong_guid_is_refused_with_a_message(fmu, instances):
    inst = instances(fmu, guid="{00000000-0000-0000-0000-000000000000}")
    assert not inst.c
    assert inst.log.has(fmi2Error, "GUID", "{00000000-0000-0000-0000-000000000000}")


# The FMUs with continuous states, which are Model Exchange too (docs/model-exchange.md;
# tests/python/test_model_exchange.py); the others refuse fmi2ModelExchange.
MODEL_EXCHANGE_FMUS = {"CiscreaAuv", "FirstOrder"}


def test_model_exchange_only_where_declared(fmu, instances):
    inst = instances(fmu, fmu_type=fmi2ModelExchange)
    if fmu.name in MODEL_EXCHANGE_FMUS:
        assert inst.c, inst.log.records
        # Co-Simulation's fmi2DoStep is refused in a Model Exchange instance, with a message.
        inst.initialize()
        assert inst.step(0.0, 0.1) == fmi2Error
        assert inst.log.has(fmi2Error, "fmi2DoStep", "Co-Simulation", "fmi2ModelExchange")
    else:
        assert not inst.c
        assert inst.log.has(fmi2Error, "fmi2ModelExchange", "no continuous states")


def test_unknown_value_reference(fmu, instances):
    inst = instances(fmu)
    inst.initialize()
    unknown = max(v.vr for v in fmu.variables.values()) + 1000
    status, _ = inst.get_real([unknown])
    assert status == fmi2Error
    assert inst.log.has(fmi2Error, str(unknown))
    assert inst.set_real([unknown], [1.0]) == fmi2Error
    # Still usable.
    output = fmu.of("Real", "output")[0]
    assert inst.get_real([output.vr])[0] == fmi2OK
    assert inst.step(0.0, step_size(fmu)) == fmi2OK


def test_non_finite_input_is_refused_and_changes_nothing(fmu, instances):
    inst = instances(fmu)
    inst.initialize()
    real_input = fmu.of("Real", "input")[0]
    before = inst.real(real_input.vr)
    for bad, text in ((math.nan, "NaN"), (math.inf, "inf"), (-math.inf, "inf")):
        inst.log.clear()
        assert inst.set_real([real_input.vr], [bad]) == fmi2Error
        assert inst.log.has(fmi2Error, real_input.name, text)
        assert bits(inst.real(real_input.vr)) == bits(before)
    assert inst.step(0.0, step_size(fmu)) == fmi2OK


def test_setting_an_output_is_refused(fmu, instances):
    inst = instances(fmu)
    inst.initialize()
    output = fmu.of("Real", "output")[0]
    assert inst.set_real([output.vr], [1.0]) == fmi2Error
    assert inst.log.has(fmi2Error, output.name, "output")
    assert inst.step(0.0, step_size(fmu)) == fmi2OK


def test_a_batch_with_one_bad_entry_applies_nothing(fmu, instances):
    inst = instances(fmu)
    inst.initialize()
    real_input = fmu.of("Real", "input")[0]
    output = fmu.of("Real", "output")[0]
    before = inst.real(real_input.vr)
    new_value = before + 0.25 if real_input.max is None else (before + real_input.max) / 2
    assert new_value != before
    assert inst.set_real([real_input.vr, output.vr], [new_value, 1.0]) == fmi2Error
    assert bits(inst.real(real_input.vr)) == bits(before)


def test_zero_negative_and_non_finite_steps_are_refused(fmu, instances):
    inst = instances(fmu)
    inst.initialize()
    h = step_size(fmu)
    for bad in (0.0, -h, math.nan, math.inf):
        inst.log.clear()
        assert inst.step(0.0, bad) == fmi2Error
        assert inst.log.has(fmi2Error, "communicationStepSize")
    assert inst.step(math.nan, h) == fmi2Error
    # Nothing was corrupted: the right step still works, from t = 0.
    assert inst.step(0.0, h) == fmi2OK
    assert inst.step(h, h) == fmi2OK


def test_wrong_communication_point_is_refused(fmu, instances):
    inst = instances(fmu)
    inst.initialize()
    h = step_size(fmu)
    run(inst, 0.0, h, 3)
    t = 3 * h
    for bad in (t + h / 2, t - h, 0.0, t + 1e-3 * h):
        inst.log.clear()
        assert inst.step(bad, h) == fmi2Error
        assert inst.log.has(fmi2Error, "currentCommunicationPoint", "FMU's time")
    # Within the documented tolerance (1e-6 h): accepted.
    assert inst.step(t + 1e-8 * h, h) == fmi2OK
    assert inst.step(t + h, h) == fmi2OK


def test_step_past_the_stop_time_is_refused(fmu, instances):
    inst = instances(fmu)
    h = step_size(fmu)
    stop = 5 * h
    inst.initialize(stop=stop)
    run(inst, 0.0, h, 4)
    assert inst.step(4 * h, 2 * h) == fmi2Error
    assert inst.log.has(fmi2Error, "stop time")
    # The last step ends at the stop time (within rounding): accepted.
    assert inst.step(4 * h, h) == fmi2OK
    assert inst.step(5 * h, h) == fmi2Error


def test_stop_time_before_start_time_is_refused(fmu, instances):
    inst = instances(fmu)
    assert inst.setup(start=1.0, stop=0.5) == fmi2Error
    assert inst.log.has(fmi2Error, "stopTime")
    assert inst.setup(start=1.0, stop=None) == fmi2OK
    assert inst.setup(start=0.0, stop=2.0, tolerance=1e-6) == fmi2OK


def test_calls_in_the_wrong_state(fmu, instances):
    inst = instances(fmu)
    h = step_size(fmu)
    # instantiated
    for function, args in (
        ("fmi2DoStep", (0.0, h, fmi2True)),
        ("fmi2ExitInitializationMode", ()),
        ("fmi2Terminate", ()),
    ):
        inst.log.clear()
        assert inst.call(function, *args) == fmi2Error
        assert inst.log.has(fmi2Error, function, "instantiated")
    assert inst.get_real([fmu.of("Real", "output")[0].vr])[0] == fmi2Error
    inst.initialize()
    # stepComplete
    for function, args in (
        ("fmi2EnterInitializationMode", ()),
        ("fmi2ExitInitializationMode", ()),
        ("fmi2SetupExperiment", (fmi2False, 0.0, 0.0, fmi2False, 0.0)),
        ("fmi2CancelStep", ()),
    ):
        inst.log.clear()
        assert inst.call(function, *args) == fmi2Error
        assert inst.log.has(fmi2Error, function, "stepComplete")
    assert inst.step(0.0, h) == fmi2OK
    assert inst.call("fmi2Terminate") == fmi2OK
    # terminated
    inst.log.clear()
    assert inst.step(h, h) == fmi2Error
    assert inst.log.has(fmi2Error, "fmi2DoStep", "terminated")
    assert inst.call("fmi2Terminate") == fmi2Error
    real_input = fmu.of("Real", "input")[0]
    assert inst.set_real([real_input.vr], [0.0]) == fmi2Error
    # Reset brings it back to instantiated, and it runs again.
    assert inst.call("fmi2Reset") == fmi2OK
    inst.initialize()
    assert inst.step(0.0, h) == fmi2OK


def test_state_round_trip_is_bit_exact(fmu, instances):
    inst = instances(fmu)
    h = step_size(fmu)
    inst.initialize(before_exit=drive_inputs)
    t_mid = run(inst, 0.0, h, STEPS_BEFORE_STATE)
    status, state = inst.get_state()
    assert status == fmi2OK
    t_end = run(inst, t_mid, h, STEPS_AFTER_STATE)
    first = outputs(inst)
    assert inst.set_state(state) == fmi2OK
    time = c_double()
    assert inst.call("fmi2GetRealStatus", fmi2LastSuccessfulTime, byref(time)) == fmi2OK
    assert time.value == t_mid
    assert run(inst, t_mid, h, STEPS_AFTER_STATE) == t_end
    assert outputs(inst) == first
    assert inst.free_state(state) == fmi2OK
    assert not state  # set to NULL
    assert inst.free_state(state) == fmi2OK  # *state == NULL: a no-op


def test_serialized_state_continues_in_a_fresh_instance(fmu, instances):
    h = step_size(fmu)
    a = instances(fmu, name="a")
    a.initialize(before_exit=drive_inputs)
    t_mid = run(a, 0.0, h, STEPS_BEFORE_STATE)
    status, state = a.get_state()
    assert status == fmi2OK
    data = a.serialize(state)
    run(a, t_mid, h, STEPS_AFTER_STATE)
    expected = outputs(a)

    b = instances(fmu, name="b")  # fresh: instantiated, never initialized
    status, restored = b.deserialize(data)
    assert status == fmi2OK, b.log.records
    assert b.set_state(restored) == fmi2OK, b.log.records
    run(b, t_mid, h, STEPS_AFTER_STATE)
    assert outputs(b) == expected
    assert b.free_state(restored) == fmi2OK
    assert a.free_state(state) == fmi2OK


def test_truncated_and_corrupted_serialized_states_are_refused(fmu, instances):
    a = instances(fmu)
    a.initialize(before_exit=drive_inputs)
    run(a, 0.0, step_size(fmu), 3)
    _, state = a.get_state()
    data = a.serialize(state)
    b = instances(fmu, name="b")
    cases = {
        "truncated": data[: len(data) // 2],
        "header only": data[:8],
        "corrupted": data[:-1] + bytes([data[-1] ^ 0x5A]),
        "wrong magic": b"XXXXXXXX" + data[8:],
    }
    for label, bad in cases.items():
        b.log.clear()
        status, _ = b.deserialize(bad)
        assert status == fmi2Error, label
        assert b.log.with_status(fmi2Error), label
    # The instance is still usable: the good bytes restore.
    status, good = b.deserialize(data)
    assert status == fmi2OK
    assert b.set_state(good) == fmi2OK
    # A buffer smaller than the size asked for is refused.
    size = c_size_t()
    assert a.call("fmi2SerializedFMUstateSize", state, byref(size)) == fmi2OK
    small = create_string_buffer(size.value - 1)
    assert a.call("fmi2SerializeFMUstate", state, small, size.value - 1) == fmi2Error
    assert a.log.has(fmi2Error, "bytes"), a.log.records
    assert a.free_state(state) == fmi2OK
    assert b.free_state(good) == fmi2OK


def test_null_fmu_state_pointers_are_refused(fmu, instances):
    inst = instances(fmu)
    inst.initialize()
    assert inst.call("fmi2GetFMUstate", None) == fmi2Error
    assert inst.call("fmi2SetFMUstate", None) == fmi2Error
    assert inst.call("fmi2FreeFMUstate", None) == fmi2Error
    assert inst.call("fmi2SerializedFMUstateSize", None, byref(c_size_t())) == fmi2Error
    assert inst.log.has(fmi2Error, "NULL")
    assert inst.step(0.0, step_size(fmu)) == fmi2OK


def test_two_instances_are_independent(fmu, instances):
    h = step_size(fmu)
    reference = instances(fmu, name="reference")
    reference.initialize()
    run(reference, 0.0, h, STEPS_BEFORE_STATE)
    expected = outputs(reference)
    reference.free()

    a = instances(fmu, name="a")
    b = instances(fmu, name="b")
    a.initialize(before_exit=drive_inputs)
    b.initialize()
    for i in range(STEPS_BEFORE_STATE):
        if i < STEPS_BEFORE_STATE // 2:
            assert a.step(i * h, h) == fmi2OK
        elif a.c:
            a.free()  # freeing one does not disturb the other
        assert b.step(i * h, h) == fmi2OK
    assert outputs(b) == expected


def test_null_instance_is_refused_everywhere(fmu, instances):
    inst = instances(fmu)
    f = inst.f
    f["fmi2FreeInstance"](None)  # must not crash
    calls = {
        "fmi2SetDebugLogging": (fmi2True, 0, None),
        "fmi2SetupExperiment": (fmi2False, 0.0, 0.0, fmi2False, 0.0),
        "fmi2EnterInitializationMode": (),
        "fmi2ExitInitializationMode": (),
        "fmi2Terminate": (),
        "fmi2Reset": (),
        "fmi2GetReal": (None, 0, None),
        "fmi2GetInteger": (None, 0, None),
        "fmi2GetBoolean": (None, 0, None),
        "fmi2GetString": (None, 0, None),
        "fmi2SetReal": (None, 0, None),
        "fmi2SetInteger": (None, 0, None),
        "fmi2SetBoolean": (None, 0, None),
        "fmi2SetString": (None, 0, None),
        "fmi2GetFMUstate": (None,),
        "fmi2SetFMUstate": (None,),
        "fmi2FreeFMUstate": (None,),
        "fmi2SerializedFMUstateSize": (None, None),
        "fmi2SerializeFMUstate": (None, None, 0),
        "fmi2DeSerializeFMUstate": (None, 0, None),
        "fmi2GetDirectionalDerivative": (None, 0, None, 0, None, None),
        "fmi2SetRealInputDerivatives": (None, 0, None, None),
        "fmi2GetRealOutputDerivatives": (None, 0, None, None),
        "fmi2DoStep": (0.0, 0.1, fmi2True),
        "fmi2CancelStep": (),
        "fmi2GetStatus": (fmi2DoStepStatus, None),
        "fmi2GetRealStatus": (fmi2LastSuccessfulTime, None),
        "fmi2GetIntegerStatus": (fmi2DoStepStatus, None),
        "fmi2GetBooleanStatus": (fmi2Terminated, None),
        "fmi2GetStringStatus": (fmi2PendingStatus, None),
    }
    for function, args in calls.items():
        assert f[function](None, *args) == fmi2Error, function


# --------------------------------------------------------------------------------------------
# FirstOrder: numbers and every kind of variable
# --------------------------------------------------------------------------------------------


def vr_of(fmu, name: str) -> int:
    return fmu.variables[name].vr


def test_first_order_step_response_is_analytic(first_order, instances):
    fo = first_order
    inst = instances(fo)
    h = fo.default_experiment["stepSize"]
    stop = fo.default_experiment["stopTime"]
    n = round(stop / h)
    inst.initialize(stop=stop, before_exit=lambda i: i.set_real([vr_of(fo, "u")], [1.0]))
    y = vr_of(fo, "y")
    assert inst.real(y) == 0.0
    worst = 0.0
    for i in range(n):
        assert inst.step(i * h, h) == fmi2OK
        t = (i + 1) * h
        exact = 1.0 - math.exp(-t)  # k = 1, tau = 1 s, y(0) = 0
        worst = max(worst, abs(inst.real(y) - exact))
    assert worst < 1e-12
    status, steps = inst.get_integer([vr_of(fo, "steps")])
    assert status == fmi2OK and steps == [n]


def test_first_order_parameters_and_input_change(first_order, instances):
    fo = first_order
    inst = instances(fo)
    k, tau, u, u_sat = 2.0, 0.5, 0.25, 0.5
    h = 0.01

    def parameters(i):
        assert (
            i.set_real(
                [vr_of(fo, n) for n in ("k", "tau", "u", "u_sat")], [k, tau, u, u_sat]
            )
            == fmi2OK
        )

    inst.initialize(before_exit=parameters)
    y = vr_of(fo, "y")
    run(inst, 0.0, h, 100)
    target = k * (u + u_sat)
    y1 = target * (1 - math.exp(-1.0 / tau))
    assert inst.real(y) == pytest.approx(y1, rel=1e-12, abs=1e-14)
    # A new input between steps: the lag starts from y1 towards the new target.
    assert inst.set_real([vr_of(fo, "u")], [-1.0]) == fmi2OK
    run(inst, 1.0, h, 50)
    target2 = k * (-1.0 + u_sat)
    expected = target2 + (y1 - target2) * math.exp(-0.5 / tau)
    assert inst.real(y) == pytest.approx(expected, rel=1e-12, abs=1e-14)


def test_first_order_saturating_input_is_clamped_with_a_warning(first_order, instances):
    fo = first_order
    inst = instances(fo)
    inst.initialize()
    u_sat = vr_of(fo, "u_sat")
    assert inst.set_real([u_sat], [5.0]) == fmi2Warning
    assert inst.log.has(fmi2Warning, "u_sat", "5", "clamped")
    assert inst.real(u_sat) == 1.0
    assert inst.set_real([u_sat], [-7.5]) == fmi2Warning
    assert inst.real(u_sat) == -1.0
    # The clamped value drives the lag: y -> k * (u + u_sat) = -1.
    run(inst, 0.0, 0.01, 100)
    assert inst.real(vr_of(fo, "y")) == pytest.approx(-(1 - math.exp(-1.0)), rel=1e-12)


def test_first_order_out_of_range_parameter_is_refused(first_order, instances):
    fo = first_order
    inst = instances(fo)
    tau = vr_of(fo, "tau")
    for bad in (0.0, -1.0):
        inst.log.clear()
        assert inst.set_real([tau], [bad]) == fmi2Error
        assert inst.log.has(fmi2Error, "tau", f"= {bad:g} ", "range")
    assert inst.set_real([tau], [2.0]) == fmi2OK


def test_first_order_fixed_and_tunable_parameters_after_initialization(
    first_order, instances
):
    fo = first_order
    inst = instances(fo)
    inst.initialize(before_exit=lambda i: i.set_real([vr_of(fo, "u")], [1.0]))
    run(inst, 0.0, 0.01, 10)
    inst.log.clear()
    assert inst.set_real([vr_of(fo, "k")], [3.0]) == fmi2Error
    assert inst.log.has(fmi2Error, '"k"', "fixed parameter")
    assert inst.set_string([vr_of(fo, "label")], [b"late"]) == fmi2Error
    assert inst.real(vr_of(fo, "k")) == 1.0
    # A tunable parameter may be set between steps, and acts at once.
    assert inst.set_real([vr_of(fo, "gain_out")], [3.0]) == fmi2OK
    y = inst.real(vr_of(fo, "y"))
    assert inst.real(vr_of(fo, "y_out")) == 3.0 * y
    assert inst.set_integer([vr_of(fo, "log_every")], [5]) == fmi2OK


def test_first_order_integer_boolean_and_string_values(first_order, instances):
    fo = first_order
    inst = instances(fo)
    log_every = vr_of(fo, "log_every")
    assert inst.set_integer([log_every], [0]) == fmi2Error
    assert inst.log.has(fmi2Error, "log_every", "0", "range")
    assert inst.set_integer([log_every], [1_000_001]) == fmi2Error
    assert inst.set_integer([log_every], [7]) == fmi2OK
    # Any non-zero Boolean is true; reads give fmi2True.
    trigger = vr_of(fo, "trigger_panic")
    assert inst.set_boolean([trigger], [2]) == fmi2OK
    inst.initialize()
    assert inst.get_boolean([trigger]) == (fmi2OK, [fmi2True])
    assert inst.set_boolean([trigger], [0]) == fmi2OK
    assert inst.get_boolean([trigger]) == (fmi2OK, [fmi2False])
    assert inst.get_integer([log_every]) == (fmi2OK, [7])
    # Wrong type: the Integer steps read as a Real.
    assert inst.get_real([vr_of(fo, "steps")])[0] == fmi2Error
    assert inst.log.has(fmi2Error, "steps", "Integer", "not a Real")
    assert inst.set_integer([vr_of(fo, "steps")], [3]) == fmi2Error


def test_first_order_strings(first_order, instances):
    fo = first_order
    inst = instances(fo)
    label = vr_of(fo, "label")
    assert inst.set_string([label], [None]) == fmi2Error
    assert inst.log.has(fmi2Error, "label", "NULL")
    assert inst.set_string([label], [b"\xff\xfe"]) == fmi2Error
    assert inst.log.has(fmi2Error, "label", "UTF-8")
    text = "100% %s %n, ünïcode".encode()
    assert inst.set_string([label], [text]) == fmi2OK
    inst.initialize()
    status, values = inst.get_string([label])
    assert status == fmi2OK and values[0] == text
    # The pointer stays valid across other calls on the instance.
    assert inst.step(0.0, 0.01) == fmi2OK
    assert inst.get_real([vr_of(fo, "y")])[0] == fmi2OK
    assert values[0] == text
    # A message with '%' in it arrives verbatim (the logger's format is always "%s").
    inst.log.clear()
    assert inst.set_string([label], [text]) == fmi2Error
    assert inst.log.has(fmi2Error, "100% %s %n")


def test_first_order_panic_becomes_fatal_and_the_process_survives(
    first_order, instances
):
    fo = first_order
    victim = instances(fo, name="victim")
    bystander = instances(fo, name="bystander")
    victim.initialize()
    bystander.initialize()
    assert victim.set_boolean([vr_of(fo, "trigger_panic")], [fmi2True]) == fmi2OK
    assert victim.step(0.0, 0.01) == fmi2Fatal
    assert victim.log.has(fmi2Fatal, "panicked", "trigger_panic")
    # The fatal instance refuses everything but fmi2FreeInstance.
    victim.log.clear()
    assert victim.step(0.0, 0.01) == fmi2Error
    assert victim.log.has(fmi2Error, "fatal")
    assert victim.call("fmi2Reset") == fmi2Error
    # The other instance is not affected.
    assert bystander.step(0.0, 0.01) == fmi2OK
    victim.free()
    assert bystander.step(0.01, 0.01) == fmi2OK


def test_first_order_model_error_moves_to_the_error_state(first_order, instances):
    fo = first_order
    inst = instances(fo)
    # k (u + u_sat) overflows to infinity: the model refuses the step.
    inst.initialize(
        before_exit=lambda i: i.set_real([vr_of(fo, "k"), vr_of(fo, "u")], [1e308, 1e308])
    )
    _, good_state = inst.get_state()
    assert inst.step(0.0, 0.01) == fmi2Error
    assert inst.log.has(fmi2Error, "fmi2DoStep", "y would become")
    # Error state (spec 2.1.3): no step, no terminate; values readable for debugging.
    inst.log.clear()
    assert inst.step(0.0, 0.01) == fmi2Error
    assert inst.log.has(fmi2Error, "fmi2DoStep", "state error")
    assert inst.call("fmi2Terminate") == fmi2Error
    assert inst.get_real([vr_of(fo, "y")]) == (fmi2OK, [0.0])
    # fmi2SetFMUstate leaves the error state.
    assert inst.set_state(good_state) == fmi2OK
    assert inst.set_real([vr_of(fo, "u")], [1.0]) == fmi2OK  # k (u + u_sat) = 1e308
    assert inst.step(0.0, 0.01) == fmi2OK
    assert inst.call("fmi2Reset") == fmi2OK
    inst.initialize()
    assert inst.step(0.0, 0.01) == fmi2OK
    assert inst.free_state(good_state) == fmi2OK


def test_first_order_logging_policy(first_order, instances):
    fo = first_order
    inst = instances(fo, logging_on=False)
    inst.initialize()
    run(inst, 0.0, 0.01, 3)
    # Logging off: no fmi2OK message at all...
    assert inst.log.with_status(fmi2OK) == []
    # ...but errors and warnings always arrive.
    assert inst.set_real([vr_of(fo, "y")], [1.0]) == fmi2Error
    assert inst.set_real([vr_of(fo, "u_sat")], [2.0]) == fmi2Warning
    assert inst.log.with_status(fmi2Error) and inst.log.with_status(fmi2Warning)
    # Only the categories asked for.
    categories = (c_char_p * 1)(b"logStep")
    assert inst.call("fmi2SetDebugLogging", fmi2True, 1, categories) == fmi2OK
    inst.log.clear()
    run(inst, 0.03, 0.01, 2)
    assert inst.log.categories() == {"logStep"}
    assert inst.log.has(fmi2OK, "step 3", "u_sat = 1")
    # All categories.
    assert inst.call("fmi2SetDebugLogging", fmi2True, 0, None) == fmi2OK
    inst.log.clear()
    run(inst, 0.05, 0.01, 1)
    assert {"logStep", "logCalls"} <= inst.log.categories()
    # Off again.
    assert inst.call("fmi2SetDebugLogging", fmi2False, 0, None) == fmi2OK
    inst.log.clear()
    run(inst, 0.06, 0.01, 1)
    assert inst.log.records == []
    # An unknown category is an error, with the name.
    bad = (c_char_p * 2)(b"logStep", b"logNoSuchThing")
    assert inst.call("fmi2SetDebugLogging", fmi2True, 2, bad) == fmi2Error
    assert inst.log.has(fmi2Error, "logNoSuchThing")
    assert inst.call("fmi2SetDebugLogging", fmi2True, 1, None) == fmi2Error


def test_first_order_instantiation_variants(first_order, instances):
    fo = first_order
    # No callbacks at all, no logger, no or odd resource locations: all instantiate.
    for options in (
        {"with_callbacks": False},
        {"with_logger": False},
        {"resource_location": None},
        {"resource_location": "http://example.org/resources"},
        {"resource_location": "file:/nonexistent%20folder/resources"},
        {"resource_location": "file:///tmp"},
    ):
        inst = instances(fo, **options)
        assert inst.c, options
        inst.initialize()
        assert inst.step(0.0, 0.01) == fmi2OK, options
        # A refused call with no logger to tell must not crash either.
        assert inst.step(0.0, 0.01) == fmi2Error, options


def test_first_order_status_functions(first_order, instances):
    fo = first_order
    inst = instances(fo)
    value = c_double()
    assert inst.call("fmi2GetRealStatus", fmi2LastSuccessfulTime, byref(value)) == fmi2Error
    assert inst.log.has(fmi2Error, "fmi2GetRealStatus", "instantiated")
    inst.initialize()
    run(inst, 0.0, 0.25, 3)
    assert inst.call("fmi2GetRealStatus", fmi2LastSuccessfulTime, byref(value)) == fmi2OK
    assert value.value == 0.75
    flag = c_int(7)
    assert inst.call("fmi2GetBooleanStatus", fmi2Terminated, byref(flag)) == fmi2OK
    assert flag.value == fmi2False
    status = c_int()
    for function, kind, out in (
        ("fmi2GetStatus", fmi2DoStepStatus, byref(status)),
        ("fmi2GetStatus", fmi2PendingStatus, byref(status)),
        ("fmi2GetRealStatus", fmi2Terminated, byref(value)),
        ("fmi2GetIntegerStatus", fmi2DoStepStatus, byref(status)),
        ("fmi2GetBooleanStatus", fmi2LastSuccessfulTime, byref(flag)),
        ("fmi2GetStringStatus", fmi2PendingStatus, byref(c_char_p())),
    ):
        inst.log.clear()
        assert inst.call(function, kind, out) == fmi2Discard, function
        assert inst.log.has(fmi2Discard, function), function
    assert inst.call("fmi2GetStatus", 99, byref(status)) == fmi2Error
    assert inst.call("fmi2GetRealStatus", fmi2LastSuccessfulTime, None) == fmi2Error


def test_first_order_unsupported_functions_are_refused(first_order, instances):
    fo = first_order
    inst = instances(fo)
    inst.initialize()
    vr = array(c_uint, [vr_of(fo, "y")])
    known = array(c_uint, [vr_of(fo, "u")])
    dv = array(c_double, [1.0])
    out = (c_double * 1)()
    order = array(c_int, [1])
    for function, args, word in (
        ("fmi2GetDirectionalDerivative", (vr, 1, known, 1, dv, out), "providesDirectionalDerivative"),
        ("fmi2SetRealInputDerivatives", (known, 1, order, dv), "canInterpolateInputs"),
        ("fmi2GetRealOutputDerivatives", (vr, 1, order, out), "maxOutputDerivativeOrder"),
    ):
        inst.log.clear()
        assert inst.call(function, *args) == fmi2Error, function
        assert inst.log.has(fmi2Error, function, word), function
    assert inst.step(0.0, 0.01) == fmi2OK


def test_first_order_time_does_not_drift(first_order, instances):
    fo = first_order
    inst = instances(fo)
    inst.initialize()
    h = 1e-3
    n = 100_000
    # An importer that computes t = n h (like fmpy)...
    for i in range(n):
        assert inst.step(i * h, h) == fmi2OK
    value = c_double()
    assert inst.call("fmi2GetRealStatus", fmi2LastSuccessfulTime, byref(value)) == fmi2OK
    assert abs(value.value - n * h) <= 2 * math.ulp(n * h)
    # ...and one that adds its steps naively, whose time drifts from n h: both accepted.
    other = instances(fo, name="naive")
    other.initialize()
    t = 0.0
    for _ in range(n):
        assert other.step(t, h) == fmi2OK
        t += h
    assert t != n * h  # the naive sum did drift: the check above was not trivial


@pytest.mark.parametrize("other_name", [n for n in FMUS if n != "FirstOrder"])
def test_a_state_of_another_fmu_is_refused(first_order, unpacked_fmu, instances, other_name):
    other_fmu = unpacked_fmu(other_name)
    other = instances(other_fmu, name="other")
    other.initialize()
    status, foreign = other.get_state()
    assert status == fmi2OK
    data = other.serialize(foreign)
    inst = instances(first_order)
    inst.initialize()
    for call, args in (
        ("fmi2SetFMUstate", (foreign,)),
        ("fmi2SerializedFMUstateSize", (foreign, byref(c_size_t()))),
        ("fmi2FreeFMUstate", (byref(foreign),)),
    ):
        inst.log.clear()
        assert inst.call(call, *args) == fmi2Error, call
        assert inst.log.has(fmi2Error, "not made by this instance"), call
    status, _ = inst.deserialize(data)
    assert status == fmi2Error
    assert inst.log.has(fmi2Error, "GUID", other_fmu.guid)
    assert inst.step(0.0, 0.01) == fmi2OK
    assert other.free_state(foreign) == fmi2OK


def test_a_state_belongs_to_its_instance(fmu, instances):
    """A state of another instance of the same FMU is refused by every state function
    (docs/fmi-layer.md: a state belongs to one instance, which frees what is left in
    fmi2FreeInstance); its serialized form continues in the other instance."""
    h = step_size(fmu)
    a = instances(fmu)
    a.initialize()
    drive_inputs(a)
    run(a, 0.0, h, STEPS_BEFORE_STATE)
    status, state = a.get_state()
    assert status == fmi2OK
    data = a.serialize(state)
    b = instances(fmu)
    b.initialize()
    for call, args in (
        ("fmi2SetFMUstate", (state,)),
        ("fmi2SerializedFMUstateSize", (state, byref(c_size_t()))),
        ("fmi2FreeFMUstate", (byref(state),)),
    ):
        b.log.clear()
        assert b.call(call, *args) == fmi2Error, call
        assert b.log.has(fmi2Error, "not made by this instance"), call
    status, copy = b.deserialize(data)
    assert status == fmi2OK, b.log.records
    assert b.set_state(copy) == fmi2OK
    assert outputs(b) == outputs(a)
    # a is freed with its state still alive: fmi2FreeInstance frees it (valgrind's
    # memcheck cycles check that nothing is lost).
