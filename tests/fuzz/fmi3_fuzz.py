#!/usr/bin/env python3
"""A fuzzer of FMI 3.0 call sequences against FMUs' shared libraries (ctypes).

The FMI 3.0 counterpart of ``fmi_fuzz.py``, whose machinery it reuses: worker processes
(a crash or a hang is caught and attributed to its sequence), seeded sequences, the summary
and its digest, the argument generators (value references in and out of range, NaN,
infinities, tiny values and bounds, NULL and misaligned arrays, foreign and bogus FMU states,
truncated, bit-flipped and re-checksummed serialized states). Each sequence drives instances
made by fmi3InstantiateCoSimulation, and fmi3InstantiateModelExchange for an FMU that declares
<ModelExchange>, through natural calls of their state (initialization, Set/GetFloat64 of
scalars and arrays, fmi3DoStep; or SetTime, Get/SetContinuousStates,
GetContinuousStateDerivatives, CompletedIntegratorStep, EnterEventMode, UpdateDiscreteStates,
EnterContinuousTimeMode; FMU state get/set/serialize/deserialize/free; terminate, reset,
free) mixed with hostile ones: NULL instance, NULL arrays with n > 0, wrong and impossible
nValues, unknown value references, non-finite values, times and steps, a wrong
instantiation token, calls in the wrong state, corrupted serialized states, and an FMI 2.0
instance of the same library passed to fmi3 functions.

Oracles (docs/robustness.md): no crash, no hang, no status outside fmi3Status, every
fmi3Error/fmi3Fatal (and every NULL from an fmi3Instantiate*) logged during the call; the
hostile calls whose refusal docs/fmi-layer.md promises return fmi3Error; after a refusal a
natural call on the same instance still succeeds.

    python tests/fuzz/fmi3_fuzz.py --sequences 300 --seed 1 dist/fmi3/*.fmu
    python tests/fuzz/fmi3_fuzz.py --replay 12 --seed 1 dist/fmi3/CiscreaAuv.fmu
"""

from __future__ import annotations

import argparse
import ctypes
import json
import math
import pathlib
import sys
import tempfile
import time
from ctypes import addressof, c_bool, c_char_p, c_double, c_size_t, c_uint32, c_void_p

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import fmi3_ctypes as F3  # noqa: E402
import fmi_ctypes as F2  # noqa: E402
import fmi_fuzz as base  # noqa: E402

OK, ERROR = F3.OK, F3.ERROR
NAN, INF = float("nan"), float("inf")
MAX_CALLS = 80  # calls per sequence (uniform 1..MAX_CALLS), cleanup not counted

# The layer's state names (crates/fmi-export/src/fsm.rs, FMI 3.0 wording) as phases.
PHASE_OF_STATE = {
    "instantiated": "instantiated", "initializationMode": "init", "stepMode": "step",
    "stepComplete": "step", "eventMode": "event", "continuousTimeMode": "cont",
    "stepFailed": "stepFailed", "stepCanceled": "stepFailed", "terminated": "terminated",
    "error": "error", "fatal": "fatal",
}
PHASE_AFTER_OK = {
    "fmi3EnterInitializationMode": "init",
    "fmi3EnterEventMode": "event",
    "fmi3EnterContinuousTimeMode": "cont",
    "fmi3Terminate": "terminated",
    "fmi3Reset": "instantiated",
}


class LogSink3(base.LogSink):
    """fmi_fuzz's sink behind FMI 3.0's non-variadic logger (env, status, category, message)."""

    def __init__(self):
        super().__init__()
        self.callback3 = F3.LOGGER_TYPE(self._receive3)
        self.address3 = ctypes.cast(self.callback3, c_void_p).value

    def _receive3(self, env, status, category, message):
        if category is None or message is None:
            self.null_strings += 1
        self.records.append((env, b"", status, category, message))


class Instance3(base.Instance):
    def __init__(self, ptr, env, has_logger, kind):
        super().__init__(ptr, env, has_logger, None)
        self.kind = kind  # "cs" or "me"
        self.x = (c_double * 1)()  # ME: the states of the last natural read
        self.t = 0.0  # the time of the last natural step
        # False after fmi3SetFMUState of a state whose mode the fuzzer does not know (a
        # deserialized one): an FMU state restores the instance's mode too.
        self.sure = True


class Context3:
    """Per worker: the library, the foreign FMU's state and serialization, an FMI 2.0
    instance of the same library, reference serializations."""

    def __init__(self, info: F3.FmuInfo, other: F3.FmuInfo | None, seed: int):
        self.info, self.seed = info, seed
        self.lib = F3.Library(info.library)
        self.sink = LogSink3()
        # fmi_fuzz.Sequence's generators know the FMI 2.0 type names Real and Integer.
        self.vrs = {"Real": [v.vr for v in info.of_type("Float64")],
                    "Integer": [v.vr for v in info.of_type("Int32")],
                    "Boolean": [v.vr for v in info.of_type("Boolean")],
                    "String": [v.vr for v in info.of_type("String")]}
        alias = {"Float64": "Real", "Int32": "Integer"}
        self.vars_by_vr = {(alias.get(v.type, v.type), v.vr): v for v in info.variables}
        self.size_of = {v.vr: v.size for v in info.variables}
        self.max_vr = max((v.vr for v in info.variables), default=0)
        self.own_blobs = self._reference_blobs()
        self.foreign_state, self.foreign_blob = None, b""
        self.foreign_guid = b"{not-this-fmu}"
        if other is not None:
            self.other_lib = F3.Library(other.library)
            self.foreign_guid = other.token.encode()
            c = self.instantiate(self.other_lib, other, b"foreign", "cs", env=3)
            assert c, f"{other.identifier}: a plain fmi3InstantiateCoSimulation failed"
            self.foreign_blob = self.serialize(self.other_lib, c)
            slot = c_void_p()
            self.other_lib["fmi3GetFMUState"](c, addressof(slot))
            self.foreign_state = slot.value
        # An FMI 2.0 Co-Simulation instance of the same library (it exports both APIs).
        self.lib2 = F2.Library(info.library)
        self.functions2 = F2.CallbackFunctions(self.sink.address, None, None, None, 4)
        self.fmi2_instance = self.lib2["fmi2Instantiate"](
            b"fmi2", F2.CO_SIMULATION, info.token.encode(), None, addressof(self.functions2), 0, 0)

    def instantiate(self, lib, info, name, kind, env, token=b"", logger=True):
        """fmi3Instantiate<kind>; ``token`` b"" is the FMU's own (None is NULL)."""
        token = info.token.encode() if token == b"" else token
        log = self.sink.address3 if logger else None
        if kind == "me":
            return lib["fmi3InstantiateModelExchange"](name, token, None, False, False, env, log)
        return lib["fmi3InstantiateCoSimulation"](name, token, None, False, False, False, False,
                                                  None, 0, env, log, None)

    def _reference_blobs(self):
        c = self.instantiate(self.lib, self.info, b"reference", "cs", env=2)
        assert c, f"{self.info.identifier}: a plain fmi3InstantiateCoSimulation failed"
        blobs = [self.serialize(self.lib, c)]
        self.lib["fmi3EnterInitializationMode"](c, False, 0.0, self.info.start_time, False, 0.0)
        self.lib["fmi3ExitInitializationMode"](c)
        flags = (c_bool * 3)()
        last = c_double()
        for k in range(3):
            self.lib["fmi3DoStep"](c, self.info.start_time + k * self.info.step_size,
                                   self.info.step_size, True, addressof(flags),
                                   addressof(flags) + 1, addressof(flags) + 2, addressof(last))
        blobs.append(self.serialize(self.lib, c))
        self.lib["fmi3FreeInstance"](c)
        return [b for b in blobs if b]

    @staticmethod
    def serialize(lib, c) -> bytes:
        slot = c_void_p()
        if lib["fmi3GetFMUState"](c, addressof(slot)) != OK:
            return b""
        size = c_size_t()
        lib["fmi3SerializedFMUStateSize"](c, slot, addressof(size))
        buf = ctypes.create_string_buffer(max(size.value, 1))
        lib["fmi3SerializeFMUState"](c, slot, buf, size.value)
        lib["fmi3FreeFMUState"](c, addressof(slot))
        return buf.raw[: size.value]


class Sequence3(base.Sequence):
    """One seeded sequence; the generators are fmi_fuzz.Sequence's, the calls FMI 3.0's."""

    def __init__(self, ctx: Context3, index: int, verbose: bool = False):
        super().__init__(ctx, index, verbose)
        self.refused: list[Instance3] = []  # instances that refused a call since their last OK
        self.state_phase: dict[int, str] = {}  # the phase of the instance when a state was got

    # -- the call and its oracles (fmi_fuzz.Sequence.call, with FMI 3.0's names) --

    STATUS_NAMES = F3.STATUS_NAMES
    NOT_A_STATUS = ("fmi3InstantiateCoSimulation", "fmi3InstantiateModelExchange",
                    "fmi3InstantiateScheduledExecution", "fmi3FreeInstance", "fmi3GetVersion")

    def track(self, inst, name, status, messages):
        """The instance's phase after a call; an instance that refused a natural call is
        listed in `refused` until it succeeds at one. (The FMI 2.0 instance handed to FMI 3.0
        functions has no phase.)"""
        if not isinstance(inst, Instance3):
            return
        natural = self.good
        if status == OK:
            if name in PHASE_AFTER_OK:
                inst.phase, inst.sure = PHASE_AFTER_OK[name], True
            elif name == "fmi3ExitInitializationMode":
                inst.phase, inst.sure = ("step" if inst.kind == "cs" else "event"), True
            if natural and inst in self.refused:
                self.refused.remove(inst)
        elif status == F3.FATAL:
            inst.phase = "fatal"
        elif name == "fmi3DoStep" and status == F3.DISCARD:
            inst.phase = "stepFailed"
        elif status == ERROR and messages:
            m = base.STATE_IN_MESSAGE.search(messages[0][4] or b"")
            if m and m.group(1).decode() in PHASE_OF_STATE:
                inst.phase, inst.sure = PHASE_OF_STATE[m.group(1).decode()], True
            if inst not in self.refused and inst.phase not in ("error", "fatal"):
                self.refused.append(inst)

    # -- actions --

    def act_instantiate(self):
        rng, info = self.rng, self.info
        kinds = (["cs"] if info.co_simulation else []) + (["me"] if info.model_exchange else [])
        kind = rng.choice(kinds)
        env = self.next_env
        self.next_env += 1
        r = rng.random() * (0.8 if self.good else 1.0)
        token = info.token.encode()
        if r < 0.85:
            token_desc, bad = "token", False
        elif r < 0.9:
            token, token_desc, bad = None, "token=NULL", True
        else:
            token = rng.choice([self.ctx.foreign_guid, b" ", token.upper(), token[:-1],
                                self.odd_string() or b"%"])
            token_desc, bad = f"token={token[:40]!r}", token != info.token.encode()
        name = f"inst{env}".encode() if (self.good or rng.random() < 0.9) else None
        bad = bad or name is None
        logger = self.good or rng.random() > 0.05
        if kind == "cs" and not self.good and rng.random() < 0.1:
            # Event mode and early return are not offered (hasEventMode, mightReturnEarly...).
            fn = "fmi3InstantiateCoSimulation"
            ptr, messages = self.call(fn, None, (name, token, None, False, False, True, True,
                                                 None, 0, env, self.ctx.sink.address3, None),
                                      "eventModeUsed earlyReturnAllowed")
            bad, logger = True, True
        else:
            fn = "fmi3InstantiateModelExchange" if kind == "me" else "fmi3InstantiateCoSimulation"
            before = len(self.ctx.sink.records)
            ptr = self.ctx.instantiate(self.lib, info, name, kind, env, token, logger)
            self.calls += 1
            messages = self.ctx.sink.records[before:]
        desc = f"{kind} name={name!r} {token_desc} logger={logger}"
        self.digest.update(f"inst:{kind}:{bool(ptr)}:{len(messages)};".encode())
        if self.verbose:
            print(f"  [{self.calls:3d}] {fn}({desc}) -> {'instance' if ptr else 'NULL'}")
        if ptr and bad:
            self.finding("oracle", fn, "accepted: " + desc, "instance")
            self.lib["fmi3FreeInstance"](ptr)
        elif not ptr and not bad:
            self.finding("oracle", fn, "refused valid arguments: " + desc, "NULL")
        elif not ptr and logger and not messages:
            self.finding("instantiate_unlogged", fn, desc, "NULL")
        elif ptr:
            inst = Instance3(ptr, env, logger, kind)
            inst.x = (c_double * max(info.state_count, 1))()
            self.instances.append(inst)

    def act_free_instance(self):
        inst, c = self.component()
        self.call("fmi3FreeInstance", inst, (c,), "c=NULL" if c is None else "c")
        self.digest.update(b"free;")
        if inst is not None:
            self.instances.remove(inst)
            if inst in self.refused:
                self.refused.remove(inst)
            for owner, p in self.states:
                if owner is inst:
                    self.state_phase.pop(p, None)
            self.states = [(owner, p) for owner, p in self.states if owner is not inst]

    def act_simple(self, name):
        inst, c = self.component()
        self.call(name, inst, (c,), "c=NULL" if c is None else "c",
                  expect=ERROR if c is None else None)

    def act_enter_init(self):
        inst, c = self.component()
        rng = self.rng
        good = self.good or rng.random() < 0.6
        tol_def = rng.choice([False, True])
        tol = 1e-6 if good else rng.choice([0.0, -1.0, NAN, INF])
        start = self.info.start_time if good else rng.choice([NAN, INF, -INF, 1.5, -10.0])
        stop_def = rng.choice([False, True])
        stop = self.info.stop_time if good else rng.choice([start - 1.0, NAN, INF, start])
        bad = (not math.isfinite(start) or (stop_def and (not math.isfinite(stop) or stop < start))
               or (tol_def and not (math.isfinite(tol) and tol > 0)))
        self.call("fmi3EnterInitializationMode", inst, (c, tol_def, tol, start, stop_def, stop),
                  f"tol={tol_def}/{tol} start={start} stop={stop_def}/{stop}",
                  expect=ERROR if (bad or c is None) else None)
        if inst is not None:
            inst.t = start if math.isfinite(start) else inst.t

    def n_values(self, type_, vrs):
        return sum(self.ctx.size_of.get(v, 1) for v in vrs)

    def values_call(self, setter: bool, type_: str):
        """fmi3Get/Set<type_>: the right nValues (arrays counted by their elements) mostly;
        one off, zero with value references, or impossible sometimes."""
        inst, c = self.component()
        fmi2_type = {"Float64": "Real", "Int32": "Integer"}.get(type_, type_)
        n = self.array_len()
        vrs = self.vr_list(fmi2_type, n)
        if type_ == "Float64" and (self.good or self.rng.random() < 0.5):
            arrays = [v.vr for v in self.info.of_type("Float64") if v.size > 1]
            if arrays and self.rng.random() < 0.4:
                vrs = vrs[:-1] + [self.rng.choice(arrays)] if vrs else [self.rng.choice(arrays)]
                n = len(vrs)
        unknown = any(v not in self.ctx.size_of or self.ctx.vars_by_vr.get((fmi2_type, v)) is None
                      for v in vrs)
        right = self.n_values(type_, vrs)
        nv, nv_desc, nv_bad = right, "nValues right", False
        r = self.rng.random()
        if not self.good and r < 0.15:
            nv = self.rng.choice([right + 1, max(right - 1, 0), right * 2 + 1, 0])
            nv_desc, nv_bad = f"nValues {nv} (right {right})", nv != right
        ctype = F3.CTYPES[type_]
        vr_buf = self.buffer(c_uint32, n)
        for i, v in enumerate(vrs):
            vr_buf[i] = v
        values = self.buffer(ctype, max(nv, right))
        desc_values = ""
        if setter:
            for i in range(right):
                if type_ == "Float64":
                    values[i] = self.real_value(vrs[min(i, n - 1)]) if not self.good else \
                        self.good_real(vrs, i)
                elif type_ == "Int32":
                    values[i] = self.int_value(vrs[min(i, n - 1)])
                elif type_ == "Boolean":
                    values[i] = self.rng.random() < 0.5
                else:
                    values[i] = self.rng.choice([b"hello", self.odd_string()])
            desc_values = f" values={[values[i] for i in range(min(right, 6))]}"
        vr_ptr, vr_desc, vr_bad = self.pointer_variant(vr_buf, n)
        val_ptr, val_desc, val_bad = self.pointer_variant(values, nv)
        if not self.good and self.rng.random() < 0.03:
            nv, nv_desc, nv_bad = self.rng.choice(base.IMPOSSIBLE_LENGTHS), "nValues impossible", True
        name = f"fmi3{'Set' if setter else 'Get'}{type_}"
        refuse = c is None or vr_bad or val_bad or nv_bad or (unknown and n > 0)
        status, _ = self.call(name, inst, (c, vr_ptr, n, val_ptr, nv),
                              f"vr={vrs} ({vr_desc}) {nv_desc} values={val_desc}{desc_values}",
                              expect=ERROR if refuse else None)
        if type_ == "Float64" and any(self.ctx.size_of.get(v, 1) > 1 for v in vrs):
            # Calls naming an array variable, counted apart (the test asserts they succeed).
            label = F3.STATUS_NAMES[status] if 0 <= status < 5 else str(status)
            self.statuses[f"{name} (array, nValues {'right' if nv == right else 'wrong'})"][label] += 1
        if type_ == "String" and not setter and status == OK and not val_bad:
            for i in range(nv):
                if values[i] is None:  # b"" (an empty string) is fine
                    self.finding("oracle", name, f"fmi3OK with value[{i}] NULL: vr={vrs}", status)

    def good_real(self, vrs, i):
        """An in-range value for element i of a natural fmi3SetFloat64: within the
        variable's bounds and [-1, 1] (or up to twice a positive minimum)."""
        k = 0
        for v in vrs:
            k += self.ctx.size_of.get(v, 1)
            if i < k:
                var = self.ctx.vars_by_vr.get(("Real", v))
                lo = var.min if var is not None and var.min is not None else -1.0
                hi = var.max if var is not None and var.max is not None else 1.0
                if lo > 0:
                    return lo * self.rng.uniform(1.0, 2.0)
                return self.rng.uniform(max(lo, -1.0), min(hi, 1.0))
        return 0.0

    def act_get(self, type_):
        self.values_call(False, type_)

    def act_set(self, type_):
        self.values_call(True, type_)

    def act_do_step(self):
        inst, c = self.component()
        rng = self.rng
        h0 = self.info.step_size
        r = rng.random() * (0.8 if self.good else 1.0)
        h = (h0 if r < 0.6 else rng.uniform(1e-4, 0.5) if r < 0.75 else
             rng.choice([1e-300, 5e-324, 1e-12]) if r < 0.78 else
             rng.choice(base.HUGE_STEPS_S) if r < 0.81 else
             rng.choice([0.0, -0.0, -h0, NAN, INF, -INF]))
        t = inst.t if inst is not None else 0.0
        r = rng.random() * (0.8 if self.good else 1.0)
        tc = t if r < 0.8 else rng.choice([t + h0, t - h0 / 2, NAN, INF, -INF])
        flags = self.buffer(c_bool, 3)
        last = self.buffer(c_double, 1)
        outs = [addressof(flags), addressof(flags) + 1, addressof(flags) + 2, addressof(last)]
        out_bad = False
        if not self.good and rng.random() < 0.08:
            outs[rng.randrange(4)], out_bad = None, True
        bad = not (math.isfinite(h) and h > 0) or not math.isfinite(tc) or out_bad
        status, _ = self.call("fmi3DoStep", inst, (c, tc, h, True, *outs),
                              f"t={tc!r} h={h!r} outs={'NULL one' if out_bad else 'ok'}",
                              expect=ERROR if (bad or c is None) else None)
        if status == OK and inst is not None:
            inst.t = last[0]

    def act_me_step(self):
        """A natural explicit Euler step of a Model Exchange instance in continuous-time mode,
        or one hostile variant of its calls."""
        inst, c = self.component()
        n = self.info.state_count
        if inst is None or inst.kind != "me" or n == 0:
            return self.act_simple("fmi3EnterContinuousTimeMode")
        rng, h = self.rng, self.info.step_size
        x, dx = inst.x, (c_double * n)()
        if not self.good and rng.random() < 0.5:
            r = rng.random()
            if r < 0.2:
                return self.call("fmi3SetContinuousStates", inst, (c, x, rng.choice([0, n - 1, n + 1])),
                                 "wrong length", expect=ERROR)
            if r < 0.35:
                bad = (c_double * n)(*x)
                bad[rng.randrange(n)] = rng.choice([NAN, INF, -INF])
                return self.call("fmi3SetContinuousStates", inst, (c, bad, n), "non-finite",
                                 expect=ERROR)
            if r < 0.5:
                return self.call("fmi3SetTime", inst, (c, rng.choice([NAN, INF, -INF])),
                                 "non-finite", expect=ERROR)
            if r < 0.65:
                name = rng.choice(["fmi3GetContinuousStateDerivatives", "fmi3GetContinuousStates",
                                   "fmi3GetNominalsOfContinuousStates"])
                return self.call(name, inst, (c, None, n), "NULL array", expect=ERROR)
            if r < 0.8:
                name = rng.choice(["fmi3GetContinuousStateDerivatives", "fmi3GetContinuousStates"])
                return self.call(name, inst, (c, dx, rng.choice([n + 1, n - 1, 1 << 63])),
                                 "wrong length", expect=ERROR)
            flags = self.buffer(c_bool, 2)
            return self.call("fmi3CompletedIntegratorStep", inst, (c, True, None, addressof(flags)),
                             "enterEventMode=NULL", expect=ERROR)
        status, _ = self.call("fmi3GetContinuousStates", inst, (c, x, n), "")
        if status != OK:
            return
        self.call("fmi3SetTime", inst, (c, inst.t), "")
        status, _ = self.call("fmi3GetContinuousStateDerivatives", inst, (c, dx, n), "")
        if status != OK:
            return
        for i in range(n):
            x[i] += h * dx[i]
        inst.t += h
        # In continuous-time mode (and only there) the rest of the step must succeed.
        expect = OK if inst.phase == "cont" and inst.sure else None
        self.call("fmi3SetTime", inst, (c, inst.t), "", expect=expect)
        # FirstOrder's test hook trigger_panic (a Boolean this fuzzer sets at random) makes
        # fmi3SetContinuousStates panic: fmi3Fatal, logged, is then the right answer.
        hooked = any(v.name == "trigger_panic" for v in self.info.variables)
        status, _ = self.call("fmi3SetContinuousStates", inst, (c, x, n), "",
                              expect=None if hooked else expect)
        if status == F3.FATAL and hooked:
            return
        flags = self.buffer(c_bool, 2)
        self.call("fmi3CompletedIntegratorStep", inst,
                  (c, True, addressof(flags), addressof(flags) + 1), "", expect=expect)
        if expect == OK and (flags[0] or flags[1]):
            self.finding("oracle", "fmi3CompletedIntegratorStep", "asked for an event", OK)

    def act_update_discrete_states(self):
        inst, c = self.component()
        outs = self.buffer(c_double, 2)
        flags = self.buffer(c_bool, 5)
        args = [addressof(flags) + i for i in range(5)] + [addressof(outs)]
        bad = False
        if not self.good and self.rng.random() < 0.1:
            args[self.rng.randrange(6)], bad = None, True
        cs = inst is not None and getattr(inst, "kind", "") == "cs"
        self.call("fmi3UpdateDiscreteStates", inst, (c, *args),
                  "one out NULL" if bad else "", expect=ERROR if (c is None or bad or cs) else None)

    def act_counts(self):
        inst, c = self.component()
        name = self.rng.choice(["fmi3GetNumberOfContinuousStates", "fmi3GetNumberOfEventIndicators"])
        out = self.buffer(c_size_t, 1)
        null = not self.good and self.rng.random() < 0.1
        status, _ = self.call(name, inst, (c, None if null else addressof(out)),
                              "NULL" if null else "", expect=ERROR if (c is None or null) else None)
        if status == OK and name == "fmi3GetNumberOfContinuousStates" and getattr(inst, "kind", "") == "me":
            if out[0] != self.info.state_count:
                self.finding("oracle", name, f"{out[0]} states, modelDescription "
                             f"{self.info.state_count}", status)

    def act_fmi2_handle(self):
        """An FMI 2.0 instance of the same library passed to an fmi3 function: refused."""
        c = self.ctx.fmi2_instance
        if not c:
            return
        rng = self.rng
        vr = self.buffer(c_uint32, 1)
        vr[0] = self.ctx.vrs["Real"][0] if self.ctx.vrs["Real"] else 0
        val = self.buffer(c_double, 8)
        flags = self.buffer(c_bool, 3)
        name, args = rng.choice([
            ("fmi3GetFloat64", (c, addressof(vr), 1, addressof(val), 1)),
            ("fmi3SetFloat64", (c, addressof(vr), 1, addressof(val), 1)),
            ("fmi3EnterInitializationMode", (c, False, 0.0, 0.0, False, 0.0)),
            ("fmi3DoStep", (c, 0.0, 0.01, True, addressof(flags), addressof(flags) + 1,
                            addressof(flags) + 2, addressof(val))),
        ])
        before = len(self.ctx.sink.records)
        status = self.lib[name](c, *args[1:])
        self.calls += 1
        messages = self.ctx.sink.records[before:]
        label = F3.STATUS_NAMES[status] if 0 <= status < 5 else str(status)
        self.statuses[name + " (FMI 2.0 instance)"][label] += 1
        self.digest.update(f"fmi2h:{name}:{status}:{len(messages)};".encode())
        if status != ERROR:
            self.finding("oracle", name, "FMI 2.0 instance not refused", status)
        elif not messages:
            self.finding("error_unlogged", name, "FMI 2.0 instance", status)

    def act_get_fmu_state(self):
        inst, c = self.component()
        slot = c_void_p()
        null = not self.good and self.rng.random() < 0.06
        status, _ = self.call("fmi3GetFMUState", inst, (c, None if null else addressof(slot)),
                              "NULL" if null else "new", expect=ERROR if (c is None or null) else None)
        if status == OK and slot.value and len([s for s in self.states if s[0] is inst]) < 4:
            self.states.append((inst, slot.value))
            if inst.sure:
                self.state_phase[slot.value] = inst.phase
            else:
                self.state_phase.pop(slot.value, None)
        elif status == OK and slot.value:
            self.call("fmi3FreeFMUState", inst, (c, addressof(slot)), "too many", expect=OK)

    def act_set_fmu_state(self):
        inst, c = self.component()
        state, desc, bad = self.state_arg(inst)
        status, _ = self.call("fmi3SetFMUState", inst, (c, state), desc,
                              expect=ERROR if (c is None or bad) else None)
        if status == OK and inst is not None:
            # The instance is back in the mode it was in when the state was got.
            known = self.state_phase.get(state)
            inst.phase, inst.sure = (known, True) if known else (inst.phase, False)

    def act_free_fmu_state(self):
        inst, c = self.component()
        state, desc, bad = self.state_arg(inst)
        slot = c_void_p(state)
        status, _ = self.call("fmi3FreeFMUState", inst, (c, addressof(slot)), desc,
                              expect=ERROR if (c is None or (bad and state)) else None)
        if status == OK and state is not None and not bad:
            self.states.remove((inst, state))
            self.state_phase.pop(state, None)

    def act_serialize(self):
        inst, c = self.component()
        state, desc, bad = self.state_arg(inst)
        size = c_size_t()
        status, _ = self.call("fmi3SerializedFMUStateSize", inst, (c, state, addressof(size)), desc,
                              expect=ERROR if (c is None or bad) else None)
        needed = size.value if status == OK else 0
        short = not self.good and self.rng.random() < 0.2 and needed > 0
        n = self.rng.randint(0, needed - 1) if short else needed
        buf = ctypes.create_string_buffer(max(n, 1))
        status, _ = self.call("fmi3SerializeFMUState", inst, (c, state, buf, n),
                              f"{desc} size={n} (needed {needed})",
                              expect=ERROR if (c is None or bad or short) else None)
        if status == OK and needed and len(self.blobs) < 32:
            self.blobs.append(buf.raw[:needed])

    def act_deserialize(self):
        inst, c = self.component()
        data, desc, bad = self.corrupted_blob()
        buf = ctypes.create_string_buffer(data, max(len(data), 1))
        slot = c_void_p()
        status, _ = self.call("fmi3DeserializeFMUState", inst, (c, buf, len(data), addressof(slot)),
                              desc, expect=ERROR if (c is None or bad or not data) else None)
        if status == OK and slot.value:
            self.states.append((inst, slot.value))
            self.state_phase.pop(slot.value, None)  # a new state (the address may be reused)
            if len([s for s in self.states if s[0] is inst]) > 4:
                self.act_free_fmu_state()

    def act_debug_logging(self):
        inst, c = self.component()
        cats = [self.rng.choice(self.info.log_categories or ("x",)).encode(),
                self.rng.choice(base.ODD_CATEGORIES)]
        n = self.rng.choice([0, 1, 2])
        arr = (c_char_p * 2)(*cats)
        self.keepalive.append(arr)
        null = n > 0 and self.rng.random() < 0.1
        self.call("fmi3SetDebugLogging", inst, (c, self.rng.random() < 0.5, n, None if null else arr),
                  f"n={n} {cats[:n]}", expect=ERROR if (c is None or null) else None)

    def act_version(self):
        value, _ = self.call("fmi3GetVersion", None, (), "")
        if value != b"3.0":
            self.finding("oracle", "fmi3GetVersion", repr(value), None)

    # What a well-behaved importer does next in each phase, per interface (method, arg, weight).
    NATURAL3 = {
        "instantiated": [("act_enter_init", None, 5), ("act_set", "Float64", 2)],
        "init": [("act_simple", "fmi3ExitInitializationMode", 5), ("act_set", "Float64", 2),
                 ("act_get", "Float64", 1)],
        "step": [("act_do_step", None, 12), ("act_set", "Float64", 3), ("act_get", "Float64", 3),
                 ("act_get", "Int32", 1), ("act_get", "Boolean", 1), ("act_get", "String", 1),
                 ("act_get_fmu_state", None, 2), ("act_set_fmu_state", None, 1),
                 ("act_serialize", None, 1), ("act_deserialize", None, 1),
                 ("act_simple", "fmi3Terminate", 1)],
        "event": [("act_update_discrete_states", None, 3), ("act_simple", "fmi3EnterContinuousTimeMode", 6),
                  ("act_get", "Float64", 1), ("act_counts", None, 1)],
        "cont": [("act_me_step", None, 14), ("act_set", "Float64", 2), ("act_get", "Float64", 2),
                 ("act_simple", "fmi3EnterEventMode", 1), ("act_get_fmu_state", None, 2),
                 ("act_set_fmu_state", None, 1), ("act_serialize", None, 1),
                 ("act_deserialize", None, 1), ("act_simple", "fmi3Terminate", 1)],
        "stepFailed": [("act_set_fmu_state", None, 2), ("act_simple", "fmi3Reset", 1)],
        "terminated": [("act_simple", "fmi3Reset", 2), ("act_get", "Float64", 1),
                       ("act_free_instance", None, 1)],
        "error": [("act_set_fmu_state", None, 2), ("act_simple", "fmi3Reset", 2)],
        "fatal": [("act_free_instance", None, 1)],
    }

    ACTIONS = (
        (6, "act_instantiate", None),
        (2, "act_free_instance", None),
        (2, "act_debug_logging", None),
        (5, "act_enter_init", None),
        (4, "act_simple", "fmi3ExitInitializationMode"),
        (2, "act_simple", "fmi3EnterEventMode"),
        (2, "act_simple", "fmi3EnterContinuousTimeMode"),
        (1, "act_simple", "fmi3EnterStepMode"),
        (2, "act_simple", "fmi3Terminate"),
        (2, "act_simple", "fmi3Reset"),
        (5, "act_get", "Float64"), (6, "act_set", "Float64"),
        (2, "act_get", "Int32"), (2, "act_set", "Int32"),
        (2, "act_get", "Boolean"), (2, "act_set", "Boolean"),
        (2, "act_get", "String"), (2, "act_set", "String"),
        (3, "act_get_fmu_state", None), (3, "act_set_fmu_state", None),
        (2, "act_free_fmu_state", None), (2, "act_serialize", None), (3, "act_deserialize", None),
        (10, "act_do_step", None), (10, "act_me_step", None),
        (2, "act_update_discrete_states", None), (2, "act_counts", None),
        (2, "act_fmi2_handle", None), (1, "act_version", None),
    )

    def run(self, n_calls: int):
        weights = [w for w, _, _ in self.ACTIONS]
        for _ in range(n_calls):
            rng = self.rng
            self.good = rng.random() < self.care
            self.target = None
            if self.good and not self.instances:
                method, arg = "act_instantiate", None
            elif self.good:
                self.target = rng.choice(self.instances)
                options = self.NATURAL3[self.target.phase]
                method, arg, _ = rng.choices(options, [w for _, _, w in options])[0]
            else:
                _, method, arg = rng.choices(self.ACTIONS, weights)[0]
            if method == "act_instantiate" and len(self.instances) >= base.MAX_INSTANCES:
                method, arg = "act_free_instance", None
            getattr(self, method)(*(() if arg is None else (arg,)))
        self.good, self.target = False, None
        self.check_recovery()
        self.cleanup()

    def check_recovery(self):
        """Oracle: an instance that refused a call (fmi3Error) keeps working: fmi3Reset (allowed
        in every state but fatal), fmi3EnterInitializationMode and
        fmi3ExitInitializationMode with natural arguments return fmi3OK, and so does a read of
        its first Float64 variable. (The fuzzer's guess of the state is not needed for this.)"""
        vr0 = self.ctx.vrs["Real"][0]
        for inst in list(self.refused):
            if inst.phase == "fatal":
                continue
            self.good = True
            vr = (c_uint32 * 1)(vr0)
            out = (c_double * self.ctx.size_of[vr0])()
            start = self.info.start_time
            self.call("fmi3Reset", inst, (inst.ptr,), "after a refusal", expect=OK)
            self.call("fmi3EnterInitializationMode", inst, (inst.ptr, False, 0.0, start, False, 0.0),
                      "after a refusal", expect=OK)
            self.call("fmi3ExitInitializationMode", inst, (inst.ptr,), "after a refusal", expect=OK)
            self.call("fmi3GetFloat64", inst, (inst.ptr, vr, 1, out, len(out)), "after a refusal",
                      expect=OK)
            self.good = False

    def cleanup(self):
        for owner, state in list(self.states):
            if owner.phase == "fatal":
                continue
            slot = c_void_p(state)
            self.call("fmi3FreeFMUState", owner, (owner.ptr, addressof(slot)), "cleanup", expect=OK)
        self.states.clear()
        for inst in list(self.instances):
            self.call("fmi3FreeInstance", inst, (inst.ptr,), "cleanup")
        self.instances.clear()
        self.keepalive.clear()


def sequence_length(seed: int, identifier: str, index: int) -> int:
    return base.random.Random(f"len3/{seed}/{identifier}/{index}").randint(1, MAX_CALLS)


def worker(args) -> int:
    info = F3.unpack_existing(pathlib.Path(args.unzip_dir), pathlib.Path(args.fmu))
    other = (F3.unpack_existing(pathlib.Path(args.other_unzip_dir), pathlib.Path(args.other_fmu))
             if args.other_fmu else None)
    ctx = Context3(info, other, args.seed)
    for index in range(args.start, args.start + args.count):
        print(json.dumps({"start": index}), flush=True)
        before = ctx.sink.bad_format, ctx.sink.null_strings
        seq = Sequence3(ctx, index)
        seq.run(sequence_length(args.seed, info.identifier, index))
        result = seq.result()
        result["bad_format"] = ctx.sink.bad_format - before[0]
        result["null_strings"] = ctx.sink.null_strings - before[1]
        ctx.sink.records.clear()
        print(json.dumps({"done": index, "result": result}), flush=True)
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("fmus", nargs="*", type=pathlib.Path)
    p.add_argument("--sequences", type=int, default=base.DEFAULT_SEQUENCES)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--batch", type=int, default=base.DEFAULT_BATCH)
    p.add_argument("--timeout", type=float, default=base.DEFAULT_TIMEOUT_S)
    p.add_argument("--json", type=pathlib.Path)
    p.add_argument("--replay", type=int)
    for hidden in ("--start", "--count"):
        p.add_argument(hidden, type=int, help=argparse.SUPPRESS)
    p.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    for hidden in ("--fmu", "--unzip-dir", "--other-fmu", "--other-unzip-dir"):
        p.add_argument(hidden, help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.worker:
        return worker(args)
    if not args.fmus:
        p.error("name at least one FMI 3.0 .fmu")
    script = pathlib.Path(__file__).resolve()
    with tempfile.TemporaryDirectory(prefix="fmi3_fuzz_") as tmp:
        infos = [F3.unpack(path, pathlib.Path(tmp) / f"{i}_{path.stem}") for i, path in enumerate(args.fmus)]
        others = [infos[(i + 1) % len(infos)] if len(infos) > 1 else None for i in range(len(infos))]
        if args.replay is not None:
            ctx = Context3(infos[0], others[0], args.seed)
            seq = Sequence3(ctx, args.replay, verbose=True)
            seq.run(sequence_length(args.seed, infos[0].identifier, args.replay))
            print(json.dumps(seq.result(), indent=1))
            return 0
        summaries = []
        for info, other in zip(infos, others):
            summary = base.Summary(info.identifier)
            t0, index = time.monotonic(), 0
            while index < args.sequences:
                count = min(args.batch, args.sequences - index)
                index = base.run_batch(script, info, other, args.seed, index, count,
                                       args.timeout, summary)
            summary.elapsed_s = time.monotonic() - t0
            base.print_summary(summary)
            sys.stdout.flush()
            summaries.append(summary)
        if args.json:
            args.json.write_text(json.dumps({"seed": args.seed, "sequences": args.sequences,
                                             "fmus": [s.to_json() for s in summaries]}, indent=1))
        ok = all(s.passed() for s in summaries)
        print(f"fmi3_fuzz: seed {args.seed}, {args.sequences} sequences per FMU: "
              f"{'all checks passed' if ok else 'FINDINGS (see above)'}")
        return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
