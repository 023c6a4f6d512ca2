"""CiscreaAuv as FMI 3.0 Model Exchange (``dist/fmi3/CiscreaAuv.fmu``; docs/model-exchange.md,
"FMI 3.0"), and the per-state dependencies of both descriptions:

- the description: ``<ModelExchange>``, the 19 ``derivative=`` Float64 variables, their
  ``ContinuousStateDerivative`` and ``InitialUnknown`` entries, fmpy's validator silent;
- fmpy's FMI 3.0 Model Exchange run (CVode, rtol 1e-8) of the 60 s manoeuvre of
  test_model_exchange.py against the Co-Simulation run (the plant's RK4);
- raw calls through ctypes: the state machine of FMI 3.0 section 3.2 with calls in the wrong
  state (each refused with a message), the counts, the FMU state round trip;
- the dependencies: each state and each input perturbed at a generic point (FMI 2.0 Model
  Exchange in fmpy), every derivative that changes must be in the declared list; the
  position, attitude and thrust rows must be exactly the declared ones; the FMI 3.0 lists
  are the FMI 2.0 lists by name.
"""

from __future__ import annotations

import ctypes
import zipfile
import xml.etree.ElementTree as ET
from ctypes import POINTER, byref, c_bool, c_char_p, c_double, c_size_t, c_void_p

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model
from fmpy.validation import validate_fmu

from conftest import fmu_path
from test_fmi3 import ERROR, FATAL, LOG_MESSAGE, OK, Raw, fmi3_path
from test_model_exchange import (
    CURRENT_NED,
    MANOEUVRE_SECONDS,
    OUTPUT_INTERVAL,
    STATE_COUNT,
    differences,
    input_signal,
)
from test_plant import command_names, current_names, manoeuvre_parameters, pose_names

NAME = "CiscreaAuv"


@pytest.fixture(scope="module")
def description():
    with zipfile.ZipFile(fmi3_path(NAME)) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


def test_fmpy_validates_the_model_exchange_description():
    assert validate_fmu(str(fmi3_path(NAME))) == []


def test_the_fmi3_description_declares_model_exchange(description):
    me = description.find("ModelExchange")
    assert me is not None and me.get("modelIdentifier") == NAME
    by_vr = {int(v.get("valueReference")): v for v in description.find("ModelVariables")}
    derivatives = [v for v in by_vr.values() if v.get("derivative") is not None]
    assert len(derivatives) == STATE_COUNT
    for d in derivatives:
        assert d.tag == "Float64"
        state = by_vr[int(d.get("derivative"))]
        assert d.get("name") == f"der({state.get('name')})"
    listed = [int(u.get("valueReference"))
              for u in description.find("ModelStructure").findall("ContinuousStateDerivative")]
    assert listed == sorted(int(d.get("valueReference")) for d in derivatives)
    initial = {int(u.get("valueReference"))
               for u in description.find("ModelStructure").findall("InitialUnknown")}
    for d in derivatives:
        assert int(d.get("valueReference")) in initial
        assert int(d.get("derivative")) in initial
    # FirstOrder, the layer's test model, is Model Exchange too; the controller stays
    # Co-Simulation only.
    for other, model_exchange in (("FirstOrder", True), ("SmrcController", False)):
        with zipfile.ZipFile(fmi3_path(other)) as archive:
            root = ET.fromstring(archive.read("modelDescription.xml"))
        assert (root.find("ModelExchange") is not None) == model_exchange


def co_simulation_fmi3():
    """The manoeuvre through FMI 3.0 Co-Simulation, sampled every OUTPUT_INTERVAL."""
    result = simulate_fmu(
        str(fmi3_path(NAME)), fmi_type="CoSimulation", start_time=0.0,
        stop_time=float(MANOEUVRE_SECONDS), step_size=OUTPUT_INTERVAL,
        output_interval=OUTPUT_INTERVAL, start_values=start_values_fmi3(),
        input=input_signal_fmi3(), output=pose_names())
    return split(result)


def input_signal_fmi3():
    """test_model_exchange's commands as FMI 3.0's array `thruster_cmd` (fmpy stacks all
    continuous inputs into one table, so the constant current goes in as start values:
    `start_values_fmi3`)."""
    signal = input_signal()
    out = np.zeros(len(signal), dtype=[("time", np.float64), ("thruster_cmd", np.float64, (6,))])
    out["time"] = signal["time"]
    out["thruster_cmd"] = np.column_stack([signal[n] for n in command_names()])
    return out


def start_values_fmi3():
    """The manoeuvre's parameters and its constant current."""
    return {**manoeuvre_parameters(), **dict(zip(current_names(), CURRENT_NED))}


def split(result):
    names = pose_names()
    return (result["time"], np.column_stack([result[n] for n in names[:3]]),
            np.column_stack([result[n] for n in names[3:6]]))


def test_fmi3_model_exchange_cvode_agrees_with_co_simulation():
    reference = co_simulation_fmi3()
    result = simulate_fmu(
        str(fmi3_path(NAME)), fmi_type="ModelExchange", solver="CVode",
        relative_tolerance=1e-8, start_time=0.0, stop_time=float(MANOEUVRE_SECONDS),
        output_interval=OUTPUT_INTERVAL, record_events=False,
        start_values=start_values_fmi3(), input=input_signal_fmi3(), output=pose_names())
    position, angle = differences(reference, split(result))
    travel = np.max(np.linalg.norm(reference[1], axis=1))
    print(f"\nFMI 3.0, 60 s manoeuvre, Model Exchange (fmpy CVode, rtol 1e-8) vs "
          f"Co-Simulation: max position difference {position:.2e} m, max angle difference "
          f"{angle:.2e} rad (travel up to {travel:.2f} m)")
    assert travel > 1.0
    # As for FMI 2.0 (test_model_exchange.py): the same equations, CVode to 1e-8, the RK4
    # within 1e-7 m; 1e-5 m is a hundredth of the millimetre asked for.
    assert position < 1e-5 and angle < 1e-5


class RawMe(Raw):
    """Raw with the Model Exchange functions."""

    def __init__(self, name, tmp_path):
        super().__init__(name, tmp_path)
        d = self.dll
        d.fmi3InstantiateModelExchange.restype = c_void_p
        d.fmi3InstantiateModelExchange.argtypes = [
            c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p, LOG_MESSAGE]
        for f in ("fmi3EnterContinuousTimeMode",):
            getattr(d, f).argtypes = [c_void_p]
        d.fmi3SetTime.argtypes = [c_void_p, c_double]
        for f in ("fmi3SetContinuousStates",):
            getattr(d, f).argtypes = [c_void_p, POINTER(c_double), c_size_t]
        for f in ("fmi3GetContinuousStates", "fmi3GetContinuousStateDerivatives",
                  "fmi3GetNominalsOfContinuousStates", "fmi3GetEventIndicators"):
            getattr(d, f).argtypes = [c_void_p, POINTER(c_double), c_size_t]
        for f in ("fmi3GetNumberOfContinuousStates", "fmi3GetNumberOfEventIndicators"):
            getattr(d, f).argtypes = [c_void_p, POINTER(c_size_t)]
        d.fmi3CompletedIntegratorStep.argtypes = [c_void_p, c_bool, POINTER(c_bool), POINTER(c_bool)]
        d.fmi3UpdateDiscreteStates.argtypes = [c_void_p] + [POINTER(c_bool)] * 5 + [POINTER(c_double)]

    def instantiate_me(self, token=None):
        token = token or self.description.instantiationToken
        return self.dll.fmi3InstantiateModelExchange(
            b"raw-me", token.encode(), self.resources.encode(), False, False, None, self.callback)

    def vector(self, function, i, n=STATE_COUNT):
        out = (c_double * max(n, 1))()
        return getattr(self.dll, function)(i, out, n), list(out)[:n]

    def count(self, function, i):
        n = c_size_t(99)
        return getattr(self.dll, function)(i, byref(n)), n.value

    def update(self, i):
        flags = [c_bool(True) for _ in range(5)]
        t = c_double(-1.0)
        return self.dll.fmi3UpdateDiscreteStates(i, *(byref(f) for f in flags), byref(t)), \
            [f.value for f in flags]

    def completed(self, i):
        e, t = c_bool(True), c_bool(True)
        return self.dll.fmi3CompletedIntegratorStep(i, True, byref(e), byref(t)), (e.value, t.value)


def test_the_fmi3_model_exchange_state_machine(tmp_path):
    raw = RawMe(NAME, tmp_path)
    i = raw.instantiate_me()
    assert i
    # Instantiated: the counts and the nominals, no states or derivatives yet.
    assert raw.count("fmi3GetNumberOfContinuousStates", i) == (OK, STATE_COUNT)
    assert raw.count("fmi3GetNumberOfEventIndicators", i) == (OK, 0)
    status, nominals = raw.vector("fmi3GetNominalsOfContinuousStates", i)
    assert status == OK and nominals == [1.0] * 13 + [14.71] * 6
    assert raw.vector("fmi3GetContinuousStates", i)[0] == ERROR
    assert raw.errors("fmi3GetContinuousStates is not allowed in state instantiated")
    assert raw.dll.fmi3EnterContinuousTimeMode(i) == ERROR
    raw.initialize(i)
    # Event mode after initialization: update, no event, no new states.
    status, flags = raw.update(i)
    assert status == OK and flags == [False] * 5
    assert raw.completed(i)[0] == ERROR
    assert raw.errors("fmi3CompletedIntegratorStep is not allowed in state eventMode")
    x = (c_double * STATE_COUNT)(*raw.vector("fmi3GetContinuousStates", i)[1])
    assert raw.dll.fmi3SetContinuousStates(i, x, STATE_COUNT) == ERROR
    assert raw.errors("fmi3SetContinuousStates is not allowed in state eventMode")
    assert raw.dll.fmi3EnterContinuousTimeMode(i) == OK
    # Continuous-time mode: no update, integrator calls.
    assert raw.update(i)[0] == ERROR
    assert raw.errors("fmi3UpdateDiscreteStates is not allowed in state continuousTimeMode")
    assert raw.dll.fmi3SetContinuousStates(i, x, STATE_COUNT - 1) == ERROR
    assert raw.errors("18 elements", "19")
    # Thrusters full ahead: the lag's states rise (thrust rate > 0 at rest, T_max / tau).
    assert raw.set(i, ["thruster_cmd"], [1.0, 1.0, 1.0, 1.0, 0.0, 0.0]) == OK
    status, dx = raw.vector("fmi3GetContinuousStateDerivatives", i)
    assert status == OK and all(d > 0 for d in dx[13:17]) and dx[17] == dx[18] == 0.0
    assert raw.vector("fmi3GetEventIndicators", i, 0)[0] == OK
    assert raw.vector("fmi3GetEventIndicators", i, 1)[0] == ERROR
    assert raw.dll.fmi3SetTime(i, 0.5) == OK
    assert raw.completed(i) == (OK, (False, False))
    assert raw.get(i, ["time"], 1) == (OK, [0.5])
    # FMU state round trip: save, move the states, restore: the saved states and time.
    state = c_void_p()
    assert raw.dll.fmi3GetFMUState(i, byref(state)) == OK
    saved = raw.vector("fmi3GetContinuousStates", i)[1]
    moved = (c_double * STATE_COUNT)(*[v + 0.25 for v in saved])
    assert raw.dll.fmi3SetTime(i, 0.75) == OK
    assert raw.dll.fmi3SetContinuousStates(i, moved, STATE_COUNT) == OK
    assert raw.vector("fmi3GetContinuousStates", i)[1] != saved
    assert raw.dll.fmi3SetFMUState(i, state) == OK
    assert raw.vector("fmi3GetContinuousStates", i)[1] == saved
    assert raw.get(i, ["time"], 1) == (OK, [0.5])
    # ... and serialized into a second Model Exchange instance.
    j = raw.instantiate_me()
    copy = raw.restore_serialized(i, state, j)
    assert raw.vector("fmi3GetContinuousStates", j)[1] == saved
    # Back to event mode and out.
    assert raw.dll.fmi3EnterEventMode(i) == OK
    assert raw.dll.fmi3DoStep(i, 0.5, 0.1, True, None, None, None, None) == ERROR
    assert raw.errors("fmi3DoStep is a Co-Simulation function")
    assert raw.dll.fmi3Terminate(i) == OK
    assert raw.dll.fmi3EnterEventMode(i) == ERROR
    # Each FMU state is freed through the instance that made it.
    assert raw.dll.fmi3FreeFMUState(i, byref(state)) == OK
    assert raw.dll.fmi3FreeFMUState(j, byref(copy)) == OK
    raw.dll.fmi3FreeInstance(i)
    raw.dll.fmi3FreeInstance(j)


def test_model_exchange_is_refused_where_it_does_not_belong(tmp_path):
    # A Co-Simulation instance refuses the Model Exchange functions, event mode as before.
    raw = RawMe(NAME, tmp_path)
    i = raw.instantiate()
    raw.initialize(i)
    assert raw.dll.fmi3EnterEventMode(i) == ERROR and raw.errors("no event mode")
    assert raw.vector("fmi3GetContinuousStateDerivatives", i)[0] == ERROR
    assert raw.errors("fmi3GetContinuousStateDerivatives is a Model Exchange function")
    raw.dll.fmi3FreeInstance(i)
    assert raw.instantiate_me(token="{not-this-one}") is None
    assert raw.errors("fmi3InstantiateModelExchange", "not this FMU")
    # The controller declares no states: no Model Exchange instance.
    controller = RawMe("SmrcController", tmp_path)
    assert controller.instantiate_me() is None
    assert controller.errors("fmi3InstantiateModelExchange", "Co-Simulation FMU only")


def test_a_panic_in_a_model_exchange_call_is_fatal_and_the_instance_still_freeable(tmp_path):
    # FirstOrder's hook: it panics at fmi3SetContinuousStates while trigger_panic is true.
    raw = RawMe("FirstOrder", tmp_path)
    victim, bystander = raw.instantiate_me(), raw.instantiate_me()
    assert victim and bystander
    for i in (victim, bystander):
        raw.initialize(i)
    assert raw.set(victim, ["trigger_panic"], [True], kind="Boolean", ctype=c_bool) == OK
    for i in (victim, bystander):
        assert raw.dll.fmi3EnterContinuousTimeMode(i) == OK
    x = (c_double * 1)(0.25)
    assert raw.dll.fmi3SetContinuousStates(victim, x, 1) == FATAL
    assert any(s == FATAL and "panicked" in m and "trigger_panic" in m for s, m in raw.messages)
    assert raw.vector("fmi3GetContinuousStateDerivatives", victim, 1)[0] == ERROR
    # The other instance integrates on: der(x) = (k (u + u_sat) - x) / tau = -x at the start
    # values (k = tau = 1, u = u_sat = 0).
    assert raw.dll.fmi3SetContinuousStates(bystander, x, 1) == OK
    assert raw.vector("fmi3GetContinuousStateDerivatives", bystander, 1) == (OK, [-0.25])
    raw.dll.fmi3FreeInstance(victim)
    assert raw.vector("fmi3GetContinuousStates", bystander, 1) == (OK, [0.25])
    raw.dll.fmi3FreeInstance(bystander)


# A generic point: a turned, moving vehicle with thrusts off their targets and every
# command outside the dead zone and inside saturation, a current on all three axes.
GENERIC_COMMANDS = [0.62, -0.48, 0.71, -0.55, 0.66, -0.59]
GENERIC_CURRENT = [0.21, -0.13, 0.07]


def generic_state():
    q = np.array([0.9, 0.2, -0.3, 0.25])
    q /= np.linalg.norm(q)
    return ([1.5, -2.0, 0.8] + list(q) + [0.31, -0.12, 0.09, 0.05, -0.04, 0.11]
            + [3.1, -2.4, 1.7, -4.2, 2.9, -1.3])


def fmi2_dependencies():
    """{derivative name: set of declared state and input names} of the FMI 2.0 description."""
    md = read_model_description(str(fmu_path(NAME)))
    declared = {}
    for unknown in md.derivatives:
        assert unknown.dependencies is not None, f"{unknown.variable.name}: no dependencies"
        declared[unknown.variable.name] = {v.name for v in unknown.dependencies}
    return md, declared


def test_declared_dependencies_cover_every_observed_one(tmp_path):
    md, declared = fmi2_dependencies()
    by_name = {v.name: v for v in md.modelVariables}
    derivative_names = [u.variable.name for u in md.derivatives]
    states = [d[len("der("):-1] for d in derivative_names]
    inputs = command_names() + current_names()
    folder = extract(str(fmu_path(NAME)), unzipdir=str(tmp_path / "fmi2"))
    fmu = FMU2Model(guid=md.guid, unzipDirectory=folder,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="deps")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    u0 = GENERIC_COMMANDS + GENERIC_CURRENT
    input_vrs = [by_name[n].valueReference for n in inputs]

    def derivatives(x, u):
        fmu.setReal(input_vrs, u)
        fmu.setContinuousStates((c_double * STATE_COUNT)(*x), STATE_COUNT)
        dx = (c_double * STATE_COUNT)()
        fmu.getDerivatives(dx, STATE_COUNT)
        return np.array(dx)

    x0 = generic_state()
    dx0 = derivatives(x0, u0)
    observed = {d: set() for d in derivative_names}
    for k, name in enumerate(states + inputs):
        x, u = list(x0), list(u0)
        if k < STATE_COUNT:
            x[k] += 1e-3 * max(1.0, abs(x[k]))
        else:
            u[k - STATE_COUNT] += 1e-3
        dx = derivatives(x, u)
        for d, changed in zip(derivative_names, dx != dx0):
            if changed:
                observed[d].add(name)
    fmu.terminate()
    fmu.freeInstance()
    missing = {d: observed[d] - declared[d] for d in derivative_names if observed[d] - declared[d]}
    assert not missing, f"derivatives that change but are not declared: {missing}"
    # Position, attitude and thrust rows: exactly the declared ones (generic point).
    for d in derivative_names[:7] + derivative_names[13:]:
        assert observed[d] == declared[d], d
    unchanged = sum(len(declared[d] - observed[d]) for d in derivative_names)
    total = sum(len(declared[d]) for d in derivative_names)
    print(f"\ndependencies: {total} declared, all {total - unchanged} observed ones among "
          f"them; {unchanged} declared but unchanged at the generic point (the nu rows, "
          f"declared as a block)")


def test_fmi3_dependencies_are_the_fmi2_ones_by_name():
    _, declared = fmi2_dependencies()
    md3 = read_model_description(str(fmi3_path(NAME)))
    three = {}
    for unknown in md3.derivatives:
        assert unknown.dependencies is not None
        three[unknown.variable.name] = {v.name for v in unknown.dependencies}
    commands = set(command_names())
    for name, names in declared.items():
        expected = {n for n in names if n not in commands}
        if names & commands:
            expected.add("thruster_cmd")
        assert three[name] == expected, name
