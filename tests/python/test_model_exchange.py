"""CiscreaAuv as FMI 2.0 Model Exchange (docs/model-exchange.md), seen from fmpy: the
description, the 60 s validation manoeuvre of test_plant.py integrated by fmpy's CVode and
by its forward Euler against the Co-Simulation run (the plant's own RK4), the state machine of
spec 3.2.3 with calls in the wrong state, and FMU states. Run with `pytest -s` for the
figures.

The FMU is dist/CiscreaAuv.fmu ($FMU_DIST overrides), as in the other tests.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from ctypes import POINTER, byref, c_double, c_int, c_size_t, c_void_p

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import (
    fmi2CoSimulation,
    fmi2Error,
    fmi2EventInfo,
    fmi2Fatal,
    fmi2ModelExchange,
    fmi2OK,
)

from conftest import fmu_path
from test_fmi_layer import Instance
from test_plant import (
    CURRENT_NED,
    MANOEUVRE_SECONDS,
    PlantFmu,
    command_names,
    current_names,
    manoeuvre_commands,
    manoeuvre_parameters,
    pose_names,
)

NAME = "CiscreaAuv"
# position 3, attitude quaternion 4, nu 6, the thrusters' lag 6 (docs/model-exchange.md).
STATE_COUNT = 19
# The manoeuvre's outputs are compared every OUTPUT_INTERVAL, the Co-Simulation step of
# test_plant.py's manoeuvre.
OUTPUT_INTERVAL = 0.1


@pytest.fixture(scope="module")
def unpacked(unpacked_fmu):
    return unpacked_fmu(NAME)


@pytest.fixture(scope="module")
def description():
    import zipfile

    with zipfile.ZipFile(fmu_path(NAME)) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


def test_the_description_declares_model_exchange_with_19_states(description):
    model_exchange = description.find("ModelExchange")
    assert model_exchange is not None and model_exchange.get("modelIdentifier") == NAME
    assert description.find("CoSimulation").get("modelIdentifier") == NAME
    assert description.get("numberOfEventIndicators") == "0"
    variables = description.find("ModelVariables").findall("ScalarVariable")
    derivatives = [
        (i + 1, v) for i, v in enumerate(variables) if v.find("Real") is not None
        and v.find("Real").get("derivative") is not None
    ]
    assert len(derivatives) == STATE_COUNT
    listed = [int(u.get("index")) for u in description.find("ModelStructure/Derivatives")]
    assert listed == [i for i, _ in derivatives]
    states = [variables[int(v.find("Real").get("derivative")) - 1] for _, v in derivatives]
    names = [s.get("name") for s in states]
    assert names[:7] == ["state.x", "state.y", "state.z", "state.q_w", "state.q_x",
                         "state.q_y", "state.q_z"]
    for (_, derivative), state in zip(derivatives, states):
        assert derivative.get("name") == f"der({state.get('name')})"
    # Nominals: 1 m, 1, 1 m/s, 1 rad/s, then the maximum thrust (docs/plant.md: 14.71 N).
    nominals = [float(s.find("Real").get("nominal")) for s in states]
    assert nominals == [1.0] * 13 + [14.71] * 6
    # Every state and derivative is an InitialUnknown (initial="calculated").
    initial = {int(u.get("index")) for u in description.find("ModelStructure/InitialUnknowns")}
    state_indices = {variables.index(s) + 1 for s in states}
    assert state_indices | {i for i, _ in derivatives} <= initial


def input_signal():
    """The manoeuvre's commands (held over each second, a time event at each change, as fmpy
    reads a repeated time) and the constant current, as fmpy's input."""
    names = command_names() + current_names()
    rows = []
    for k in range(MANOEUVRE_SECONDS):
        values = list(manoeuvre_commands(k)) + list(CURRENT_NED)
        rows.append((float(k), *values))
        rows.append((float(k + 1), *values))
    return np.array(rows, dtype=[("time", np.float64)] + [(n, np.float64) for n in names])


def co_simulation_run(unpacked):
    """The manoeuvre through Co-Simulation (the plant's RK4 at its 0.01 s internal step),
    sampled every OUTPUT_INTERVAL: (times, positions, Euler angles)."""
    plant = PlantFmu(
        (read_description(unpacked), str(unpacked.unzip_dir)),
        manoeuvre_parameters(),
        name="me-reference",
    )
    plant.set(current_names(), CURRENT_NED)
    per_second = round(1 / OUTPUT_INTERVAL)
    times, outputs = [0.0], [plant.get(pose_names())]
    for k in range(MANOEUVRE_SECONDS):
        plant.set(command_names(), manoeuvre_commands(k))
        for j in range(per_second):
            plant.step(OUTPUT_INTERVAL)
            times.append(k + (j + 1) * OUTPUT_INTERVAL)
            outputs.append(plant.get(pose_names()))
    plant.close()
    outputs = np.array(outputs)
    return np.array(times), outputs[:, :3], outputs[:, 3:6]


def read_description(unpacked):
    from fmpy import read_model_description

    return read_model_description(str(unpacked.fmu_path))


def model_exchange_run(solver, step_size=None):
    """The manoeuvre through Model Exchange with fmpy's `solver`: (times, positions, angles).
    fmpy's Euler takes one step per output interval, so for Euler the interval is the step
    (the comparison picks the reference's instants, multiples of it)."""
    result = simulate_fmu(
        str(fmu_path(NAME)),
        fmi_type="ModelExchange",
        solver=solver,
        step_size=step_size,
        relative_tolerance=1e-8,
        start_time=0.0,
        stop_time=float(MANOEUVRE_SECONDS),
        output_interval=OUTPUT_INTERVAL if step_size is None else step_size,
        record_events=False,
        start_values=manoeuvre_parameters(),
        input=input_signal(),
        output=pose_names(),
    )
    names = pose_names()
    positions = np.column_stack([result[n] for n in names[:3]])
    angles = np.column_stack([result[n] for n in names[3:6]])
    return result["time"], positions, angles


def differences(reference, run):
    """Max position difference (m) and max angle difference (rad) at the reference's times."""
    times, positions, angles = reference
    run_times, run_positions, run_angles = run
    at = [int(np.argmin(np.abs(run_times - t))) for t in times]
    assert np.max(np.abs(run_times[at] - times)) < 1e-9, "the runs sample the same instants"
    position = np.max(np.linalg.norm(run_positions[at] - positions, axis=1))
    angle = run_angles[at] - angles
    angle = np.max(np.abs((angle + np.pi) % (2 * np.pi) - np.pi))
    return position, angle


@pytest.fixture(scope="module")
def reference(unpacked):
    return co_simulation_run(unpacked)


def test_cvode_agrees_with_co_simulation(reference):
    position, angle = differences(reference, model_exchange_run("CVode"))
    travel = np.max(np.linalg.norm(reference[1], axis=1))
    print(
        f"\n60 s manoeuvre, Model Exchange (fmpy CVode, rtol 1e-8) vs Co-Simulation (RK4, "
        f"0.01 s): max position difference {position:.2e} m, max angle difference "
        f"{angle:.2e} rad (travel up to {travel:.2f} m)"
    )
    assert travel > 1.0, "the manoeuvre must move"
    # Both integrate the same equations: CVode to rtol 1e-8 with the absolute tolerance
    # 1e-8 x nominal (1 m), the RK4 at 0.01 s within 1e-7 m of the exact solution
    # (docs/plant.md, convergence study). 1e-5 m leaves two orders for the accumulation over
    # 60 s and is still a hundredth of the millimetre asked for.
    assert position < 1e-5
    assert angle < 1e-5


# fmpy's forward Euler, at a step and at half of it.
EULER_STEP = 2e-3


def test_euler_converges_at_first_order_to_co_simulation(reference):
    coarse, coarse_angle = differences(reference, model_exchange_run("Euler", EULER_STEP))
    fine, fine_angle = differences(reference, model_exchange_run("Euler", EULER_STEP / 2))
    ratio = coarse / fine
    print(
        f"\n60 s manoeuvre, Model Exchange (fmpy Euler) vs Co-Simulation: max position "
        f"difference {coarse:.2e} m at h = {EULER_STEP} s, {fine:.2e} m at h = "
        f"{EULER_STEP / 2} s (ratio {ratio:.2f}; first order: 2); max angle difference "
        f"{coarse_angle:.2e} / {fine_angle:.2e} rad"
    )
    # Forward Euler's global error is C h + O(h^2) (first order): halving h halves it. The
    # RK4 reference's own error (< 1e-7 m) is far below either, so the ratio measures Euler's.
    assert 1.8 < ratio < 2.2
    # And its size: C h with C the error constant measured at the coarse step; at 1 ms the
    # error stays under a centimetre over the 60 s, the sense in which Euler "agrees".
    assert fine < 1e-2


# --- the state machine (spec 3.2.3) and FMU states, through raw calls


class ModelExchange(Instance):
    """An Instance with the Model Exchange functions, each returning its status."""

    def __init__(self, fmu, **options):
        options.setdefault("fmu_type", fmi2ModelExchange)
        super().__init__(fmu, **options)
        dll = self.slave.dll
        signatures = {
            "fmi2SetTime": [c_double],
            "fmi2SetContinuousStates": [POINTER(c_double), c_size_t],
            "fmi2GetContinuousStates": [POINTER(c_double), c_size_t],
            "fmi2GetDerivatives": [POINTER(c_double), c_size_t],
            "fmi2GetEventIndicators": [POINTER(c_double), c_size_t],
            "fmi2GetNominalsOfContinuousStates": [POINTER(c_double), c_size_t],
            "fmi2EnterEventMode": [],
            "fmi2NewDiscreteStates": [POINTER(fmi2EventInfo)],
            "fmi2EnterContinuousTimeMode": [],
            "fmi2CompletedIntegratorStep": [c_int, POINTER(c_int), POINTER(c_int)],
        }
        self.me = {}
        for name, arguments in signatures.items():
            function = getattr(dll, name)
            function.argtypes = [c_void_p, *arguments]
            function.restype = c_int
            self.me[name] = function

    def me_call(self, name, *args):
        return self.me[name](self.c, *args)

    def vector(self, name, n=STATE_COUNT):
        out = (c_double * max(n, 1))()
        return self.me_call(name, out, n), list(out)[:n]

    def set_states(self, x):
        return self.me_call("fmi2SetContinuousStates", (c_double * len(x))(*x), len(x))

    def new_discrete_states(self):
        info = fmi2EventInfo()
        return self.me_call("fmi2NewDiscreteStates", byref(info)), info

    def to_continuous_time(self):
        self.initialize()
        status, info = self.new_discrete_states()
        assert status == fmi2OK and not info.newDiscreteStatesNeeded
        assert not info.nextEventTimeDefined and not info.terminateSimulation
        assert self.me_call("fmi2EnterContinuousTimeMode") == fmi2OK


@pytest.fixture
def me_instances(unpacked):
    made = []

    def new(**options):
        inst = ModelExchange(unpacked, **options)
        assert inst.c, inst.log.records
        made.append(inst)
        return inst

    yield new
    for inst in made:
        inst.free()


def refused(inst, status, *words):
    """fmi2Error with a logged message naming every word; the log is cleared."""
    ok = status == fmi2Error and inst.log.has(fmi2Error, *words)
    records = list(inst.log.records)
    inst.log.clear()
    return ok or records


def test_calls_in_the_wrong_state_are_refused_and_the_instance_stays_usable(me_instances):
    inst = me_instances()
    x = (c_double * STATE_COUNT)()
    # Before initialization: no derivatives yet (allowed from initializationMode on).
    assert refused(inst, inst.me_call("fmi2GetDerivatives", x, STATE_COUNT),
                   "fmi2GetDerivatives", "instantiated", "3.2.3")
    status, nominals = inst.vector("fmi2GetNominalsOfContinuousStates")
    assert status == fmi2OK and nominals == [1.0] * 13 + [14.71] * 6
    inst.initialize()
    # Event mode: the integrator's calls are not allowed yet.
    assert refused(inst, inst.set_states([0.0] * STATE_COUNT), "fmi2SetContinuousStates",
                   "eventMode", "continuousTimeMode")
    flags = (c_int(), c_int())
    assert refused(inst, inst.me_call("fmi2CompletedIntegratorStep", 1, byref(flags[0]),
                                      byref(flags[1])), "fmi2CompletedIntegratorStep")
    # Co-Simulation's step in a Model Exchange instance.
    assert refused(inst, inst.step(0.0, 0.1), "fmi2DoStep", "Co-Simulation")
    status, info = inst.new_discrete_states()
    assert status == fmi2OK
    assert inst.me_call("fmi2EnterContinuousTimeMode") == fmi2OK
    assert refused(inst, inst.new_discrete_states()[0], "fmi2NewDiscreteStates",
                   "continuousTimeMode")
    # Bad arguments: the wrong length, a NaN, no event indicators to read, a NaN time.
    assert refused(inst, inst.set_states([0.0] * 18), "18", "19")
    state = inst.vector("fmi2GetContinuousStates")[1]
    assert refused(inst, inst.set_states(state[:4] + [math.nan] + state[5:]),
                   "x[4]", "state.q_x", "not finite")
    assert refused(inst, inst.vector("fmi2GetEventIndicators", 1)[0], "eventIndicators", "0")
    assert inst.vector("fmi2GetEventIndicators", 0)[0] == fmi2OK
    assert refused(inst, inst.me_call("fmi2SetTime", math.nan), "fmi2SetTime", "not finite")
    # A parameter may not change in continuous-time mode (event mode only), an input may.
    mass = inst.fmu.variables["mass"].vr
    assert refused(inst, inst.set_real([mass], [20.0]), "mass", "continuousTimeMode")
    u1 = inst.fmu.variables[command_names()[0]].vr
    assert inst.set_real([u1], [0.5]) == fmi2OK
    # Still usable: every refusal left the state as it was.
    assert inst.vector("fmi2GetContinuousStates")[1] == state
    assert inst.set_states(state) == fmi2OK
    status, derivative = inst.vector("fmi2GetDerivatives")
    assert status == fmi2OK and all(math.isfinite(d) for d in derivative)
    # The thrust lag's target is the command: der(thrust_1) = (T_target - T_1) / tau > 0.
    assert derivative[13] > 0
    assert inst.me_call("fmi2CompletedIntegratorStep", 1, byref(flags[0]),
                        byref(flags[1])) == fmi2OK
    assert flags[0].value == 0 and flags[1].value == 0
    assert inst.me_call("fmi2EnterEventMode") == fmi2OK
    assert inst.call("fmi2Terminate") == fmi2OK


def test_model_exchange_functions_are_refused_in_a_co_simulation_instance(me_instances):
    inst = me_instances(fmu_type=fmi2CoSimulation)
    inst.initialize()
    x = (c_double * STATE_COUNT)()
    assert refused(inst, inst.me_call("fmi2GetDerivatives", x, STATE_COUNT),
                   "fmi2GetDerivatives", "Model Exchange", "fmi2CoSimulation")
    assert refused(inst, inst.me_call("fmi2SetTime", 1.0), "fmi2SetTime", "Model Exchange")
    assert inst.step(0.0, 0.1) == fmi2OK


def test_fmu_states_round_trip_in_model_exchange(me_instances):
    inst = me_instances()
    inst.to_continuous_time()
    u1 = inst.fmu.variables[command_names()[0]].vr
    assert inst.set_real([u1], [0.7]) == fmi2OK
    state = inst.vector("fmi2GetContinuousStates")[1]
    moved = list(state)
    moved[0], moved[7], moved[12] = 1.5, 0.3, -0.2  # x, u, r
    assert inst.set_states(moved) == fmi2OK
    assert inst.me_call("fmi2SetTime", 2.5) == fmi2OK
    derivative = inst.vector("fmi2GetDerivatives")[1]
    status, saved = inst.get_state()
    assert status == fmi2OK
    data = inst.serialize(saved)
    # Somewhere else, then back.
    assert inst.set_states(state) == fmi2OK
    assert inst.vector("fmi2GetDerivatives")[1] != derivative
    assert inst.set_state(saved) == fmi2OK
    assert inst.vector("fmi2GetContinuousStates")[1] == moved
    assert inst.vector("fmi2GetDerivatives")[1] == derivative
    # Serialized into a fresh instance: the same state, the same derivatives, bit for bit.
    other = me_instances()
    status, copy = other.deserialize(data)
    assert status == fmi2OK and other.set_state(copy) == fmi2OK
    assert other.vector("fmi2GetContinuousStates")[1] == moved
    assert other.vector("fmi2GetDerivatives")[1] == derivative
    assert other.set_states(moved) == fmi2OK  # it is in continuous-time mode
    assert inst.free_state(saved) == fmi2OK and other.free_state(copy) == fmi2OK
    # A Co-Simulation state (stepComplete) is no state of a Model Exchange instance.
    co_simulation = me_instances(fmu_type=fmi2CoSimulation)
    co_simulation.initialize()
    status, cs_state = co_simulation.get_state()
    status, foreign = inst.deserialize(co_simulation.serialize(cs_state))
    assert status == fmi2OK
    assert refused(inst, inst.set_state(foreign), "stepComplete", "fmi2ModelExchange")
    assert inst.vector("fmi2GetContinuousStates")[1] == moved
    assert inst.free_state(foreign) == fmi2OK and co_simulation.free_state(cs_state) == fmi2OK


# --- FirstOrder, the layer's test model, as Model Exchange: its lag and its panic hook

FIRST_ORDER = "FirstOrder"


def test_first_order_model_exchange_follows_the_exact_lag():
    # u = 1 from rest with k = 2, tau = 0.5 s: y(t) = k u (1 - exp(-t / tau)), the lag's own
    # solution, against fmpy's CVode on the FMU's derivative.
    k, tau, u = 2.0, 0.5, 1.0
    result = simulate_fmu(fmu_path(FIRST_ORDER), fmi_type="ModelExchange", solver="CVode",
                          relative_tolerance=1e-9, stop_time=3.0, output_interval=0.05,
                          start_values={"k": k, "tau": tau, "u": u}, output=["y", "x", "der(x)"])
    t = result["time"]
    exact = k * u * (1.0 - np.exp(-t / tau))
    assert np.max(np.abs(result["y"] - exact)) < 1e-6
    assert np.array_equal(result["x"], result["y"])  # the state is the output
    np.testing.assert_allclose(result["der(x)"], (k * u - result["y"]) / tau, atol=1e-12)


def test_a_panic_in_a_model_exchange_call_is_fatal_for_that_instance_only(unpacked_fmu):
    fo = unpacked_fmu(FIRST_ORDER)
    victim, bystander = ModelExchange(fo), ModelExchange(fo, name="bystander")
    try:
        for inst in (victim, bystander):
            assert inst.c, inst.log.records
            inst.initialize()
        # In event mode (a Boolean input is discrete): arm the hook, then integrate.
        trigger = fo.variables["trigger_panic"].vr
        assert victim.set_boolean([trigger], [1]) == fmi2OK
        for inst in (victim, bystander):
            assert inst.new_discrete_states()[0] == fmi2OK
            assert inst.me_call("fmi2EnterContinuousTimeMode") == fmi2OK
        assert victim.set_states([0.25]) == fmi2Fatal
        assert victim.log.has(fmi2Fatal, "fmi2SetContinuousStates", "panicked", "trigger_panic")
        # The fatal instance refuses everything but fmi2FreeInstance.
        victim.log.clear()
        assert victim.vector("fmi2GetDerivatives", 1)[0] == fmi2Error
        assert victim.log.has(fmi2Error, "fatal")
        assert victim.call("fmi2Reset") == fmi2Error
        # The other instance integrates on: der(x) = (k (u + u_sat) - x) / tau = -x at the
        # start values (k = tau = 1, u = u_sat = 0).
        assert bystander.set_states([0.25]) == fmi2OK
        assert bystander.vector("fmi2GetDerivatives", 1) == (fmi2OK, [-0.25])
        victim.free()
        assert bystander.vector("fmi2GetContinuousStates", 1) == (fmi2OK, [0.25])
    finally:
        bystander.free()
