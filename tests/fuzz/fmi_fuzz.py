#!/usr/bin/env python3
"""A fuzzer of FMI 2.0 call sequences against FMUs' shared libraries (ctypes).

Each sequence is a random series of calls of all 34 exported fmi2 functions, in whatever
state the instances happen to be in, with random and hostile arguments: value references in
and out of range and of the wrong type, NaN, infinities, tiny values (5e-324, 1e-300) and
each variable's bounds and their neighbouring doubles (so parameters such as sample_period or
internal_step at absurd sizes), huge, tiny, zero and negative steps, wrong communication
points, NULL where a careless caller would pass it (component, value arrays with n > 0, the
callbacks struct, the logger, GUID, instance name, FMU state pointers), impossible lengths,
misaligned arrays, serialized states truncated, bit-flipped, re-checksummed after corruption
or from another FMU, live states of another FMU, and strings with odd content (printf
conversions, invalid UTF-8, 64 KiB).

What is checked (see docs/robustness.md):
- no crash: every batch of sequences runs in a child process; a child killed by a signal
  (or dying otherwise) is a crash of the sequence it was running;
- no hang: a sequence that does not finish within ``--timeout`` seconds is a hang;
- every fmi2Error/fmi2Fatal returned on an instance with a logger came with at least one
  message during that call, and every NULL from fmi2Instantiate with a logger too;
- the logger is always called with the format "%s" and non-NULL strings;
- cheap oracles of docs/fmi-layer.md: calls with a NULL component, NULL arrays with n > 0,
  impossible lengths, misaligned arrays, non-finite or non-positive steps, foreign or bogus
  FMU states and corrupted serialized states return fmi2Error; fmi2Instantiate refuses a
  wrong GUID, a NULL name or GUID, an fmuType other than 0 and 1, and fmuType
  ModelExchange of an FMU without <ModelExchange> (one with it is accepted and freed at once);
- for an FMU with <ModelExchange>, natural Model Exchange runs (``act_model_exchange``:
  initialization, event mode, explicit Euler steps in continuous-time mode, an FMU state
  round trip) with each state's forbidden calls, wrong lengths, non-finite states and times
  and NULL arrays mixed in: the natural calls must answer fmi2OK, the hostile ones fmi2Error
  with a message.

Sequences are seeded by (seed, model identifier, index): the same seed gives the same
sequences and the same summary (the digest line hashes every call's status and message
count).

    python tests/fuzz/fmi_fuzz.py --sequences 10000 --seed 1 dist/*.fmu
    python tests/fuzz/fmi_fuzz.py --replay 1234 --seed 1 dist/FirstOrder.fmu   # one sequence, verbose
"""

from __future__ import annotations

import argparse
import collections
import ctypes
import hashlib
import json
import math
import os
import pathlib
import random
import re
import select
import struct
import subprocess
import sys
import tempfile
import time
from ctypes import addressof, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import fmi_ctypes as F  # noqa: E402

# ---- Limits of the run (documented in docs/robustness.md) -------------------------------

DEFAULT_SEQUENCES = 1000
DEFAULT_BATCH = 250  # sequences per child process
DEFAULT_TIMEOUT_S = 10.0  # a sequence running longer than this is a hang (normal: < 0.1 s)
MAX_CALLS = 60  # calls per sequence (uniform 1..MAX_CALLS), cleanup not counted
MAX_INSTANCES = 4  # live instances per sequence
MAX_ARRAY = 5  # elements of a value array
KEPT_DETAILS = 20  # findings of each kind kept with full details

# An "impossible" length: more elements than isize::MAX bytes can hold for any element type,
# so the layer must refuse it before touching the pointer. (A length between the real buffer
# size and that bound would be the caller's undefined behaviour; it is not tried.)
IMPOSSIBLE_LENGTHS = (1 << 63, (1 << 64) - 1)

# Huge communication steps, s. 1e3 s is 10^5 internal steps of the plant (tens of ms) and
# 1e4 s its longest step (10^6 sub-steps of 0.01 s); 1e9 s and 1e300 s have no bounded answer
# unless the FMU refuses them (its step limit) or solves the step in closed form (FirstOrder).
HUGE_STEPS_S = (1e3, 1e4, 1e9, 1e300)

# Tiny positive Reals, for parameters whose size sets the work of a step (sample_period,
# internal_step, tau) and for divisors: the smallest subnormal, a tiny normal, the smallest
# normal, 1 ps. Each variable's own bounds and their neighbours are tried too (real_value).
TINY_REALS = (5e-324, 1e-300, 2.2250738585072014e-308, 1e-12)

# Strings with odd content (instance names, string values, resource locations).
ODD_STRINGS = (
    b"",
    b"%s%s%s%n%x%p",
    b"%",
    b"\xff\xfe\xfd",  # not UTF-8
    b"caf\xc3\xa9 \xf0\x9f\x90\x9f",  # UTF-8 with an emoji
    b"tab\tnew\nline\rcr",
    b"x" * 65536,
    b"\x1b[31mred\x1b[0m",
    b"'; DROP TABLE fmu; --",
    b"{00000000-0000-0000-0000-000000000000}",
)
ODD_LOCATIONS = (
    b"",
    b"file:",
    b"file:///nonexistent/folder",
    b"file://remote-host/share/resources",
    b"http://resources.invalid/x",
    b"file:///tmp/%zz%",
    b"file:///" + b"a/" * 5000,
    b"\xff\xfe",
    b"relative/path",
)
ODD_CATEGORIES = (b"", b"logNope", b"%s", b"\xff\xfe", b"logevents", b"x" * 4096)

NAN = float("nan")
INF = float("inf")

# FNV-1a 64 (Fowler, Noll, Vo): the checksum of the serialized state's payload, per
# docs/fmi-layer.md, so that a corrupted payload can be re-framed with a valid checksum.
FNV_OFFSET = 0xCBF29CE484222325
FNV_PRIME = 0x100000001B3
SERIAL_MAGIC = b"FMI2RsSt"


def fnv1a64(data: bytes) -> int:
    h = FNV_OFFSET
    for byte in data:
        h = ((h ^ byte) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def payload_offset(blob: bytes) -> int | None:
    """Where the payload of a well-formed serialized state starts (None if not framed)."""
    if len(blob) < 16 or blob[:8] != SERIAL_MAGIC:
        return None
    (guid_len,) = struct.unpack_from("<I", blob, 12)
    start = 16 + guid_len + 16
    return start if start <= len(blob) else None


# ---- The logger (one per process) --------------------------------------------------------


class LogSink:
    """Everything that reached the logger: (env, instance name, status, category, message)."""

    def __init__(self):
        self.records: list[tuple] = []
        self.bad_format = 0
        self.null_strings = 0
        self.callback = F.LOGGER_TYPE(self._receive)
        self.address = ctypes.cast(self.callback, c_void_p).value
        self.verbose = False

    def _receive(self, env, instance_name, status, category, fmt, arg):
        if fmt == b"%s" and arg:
            message = ctypes.string_at(arg)
        else:
            # Any other format would be a bug of the FMU (a message used as the format);
            # the variadic argument is then not read.
            if fmt != b"%s":
                self.bad_format += 1
            message = fmt
        if instance_name is None or category is None or message is None:
            self.null_strings += 1
        self.records.append((env, instance_name, status, category, message))
        if self.verbose:
            text = (message or b"").decode("utf-8", "replace")
            print(f"      log[{F.STATUS_NAMES[status] if 0 <= status < 6 else status}] "
                  f"{(category or b'').decode()}: {text[:300]}")


# ---- One sequence ------------------------------------------------------------------------


class Instance:
    def __init__(self, ptr: int, env: int, has_logger: bool, functions):
        self.ptr = ptr
        self.env = env
        self.has_logger = has_logger
        self.functions = functions  # kept alive for the instance's lifetime (spec 2.1.5)
        # The fuzzer's guess of the FSM state (spec 4.2.4), from the statuses it saw; it only
        # steers the "natural" actions, nothing is checked against it.
        self.phase = "instantiated"


# What a well-behaved importer does next in each phase (method, argument, weight).
NATURAL = {
    "instantiated": [("act_setup_experiment", None, 3), ("act_simple", "fmi2EnterInitializationMode", 4),
                     ("act_set", "Real", 2), ("act_set", "Integer", 1), ("act_set", "Boolean", 1),
                     ("act_set", "String", 1)],
    "init": [("act_simple", "fmi2ExitInitializationMode", 5), ("act_set", "Real", 2),
             ("act_get", "Real", 1), ("act_set", "Boolean", 1), ("act_set", "Integer", 1)],
    "step": [("act_do_step", None, 12), ("act_set", "Real", 3), ("act_get", "Real", 2),
             ("act_get", "Integer", 1), ("act_get", "String", 1), ("act_get_fmu_state", None, 2),
             ("act_set_fmu_state", None, 1), ("act_serialize", None, 1), ("act_deserialize", None, 1),
             ("act_get_status", None, 1), ("act_simple", "fmi2Terminate", 1),
             ("act_set", "Integer", 1), ("act_set", "Boolean", 1)],
    "stepFailed": [("act_set_fmu_state", None, 2), ("act_simple", "fmi2Terminate", 1),
                   ("act_simple", "fmi2Reset", 1), ("act_get_status", None, 1)],
    "terminated": [("act_simple", "fmi2Reset", 2), ("act_get", "Real", 1), ("act_free_instance", None, 1)],
    "error": [("act_set_fmu_state", None, 2), ("act_simple", "fmi2Reset", 2), ("act_get", "Real", 1)],
    "fatal": [("act_free_instance", None, 1)],
}

# The layer's state names (crates/fmi-export/src/fsm.rs) as phases, for resynchronizing from
# a "not allowed in state X" message.
STATE_IN_MESSAGE = re.compile(rb"is not allowed in state (\w+)")
PHASE_OF_STATE = {
    "instantiated": "instantiated", "initializationMode": "init", "stepComplete": "step",
    "stepFailed": "stepFailed", "stepCanceled": "stepFailed", "terminated": "terminated",
    "error": "error", "fatal": "fatal",
}

# Phase after a call returned fmi2OK (None: unchanged).
PHASE_AFTER_OK = {
    "fmi2EnterInitializationMode": "init",
    "fmi2ExitInitializationMode": "step",
    "fmi2Terminate": "terminated",
    "fmi2Reset": "instantiated",
}


class Context:
    """What a worker process sets up once: the FMU, a foreign FMU, reference states."""

    def __init__(self, info: F.FmuInfo, other: F.FmuInfo | None, seed: int):
        self.info = info
        self.seed = seed
        self.lib = F.Library(info.library)
        self.sink = LogSink()
        self.calloc = F.libc_function("calloc")
        self.free = F.libc_function("free")
        self.vrs = {t: [v.vr for v in info.of_type(t)] for t in ("Real", "Integer", "Boolean", "String")}
        self.vars_by_vr = {(v.type, v.vr): v for v in info.variables}
        self.max_vr = max((v.vr for v in info.variables), default=0)
        # Serialized states of this FMU made the same way in every worker.
        self.own_blobs = self._reference_blobs(self.lib, info)
        self.foreign_state = None
        self.foreign_blob = b""
        self.foreign_guid = b"{not-this-fmu}"
        if other is not None:
            self.other_lib = F.Library(other.library)
            self.foreign_guid = other.guid.encode()
            self.foreign_state, self.foreign_blob = self._foreign(other)

    def functions(self, logger: bool = True, memory: bool = True, env: int = 1):
        return F.CallbackFunctions(
            self.sink.address if logger else None,
            self.calloc if memory else None,
            self.free if memory else None,
            None,
            env,
        )

    def _reference_blobs(self, lib, info) -> list[bytes]:
        """Serializations of a fresh instance and of one stepped a few times."""
        functions = self.functions(env=2)
        c = lib["fmi2Instantiate"](b"reference", F.CO_SIMULATION, info.guid.encode(), None,
                                   addressof(functions), 0, 0)
        assert c, f"{info.identifier}: a plain fmi2Instantiate failed"
        blobs = [self._serialize(lib, c)]
        lib["fmi2SetupExperiment"](c, 0, 0.0, info.start_time, 0, 0.0)
        lib["fmi2EnterInitializationMode"](c)
        lib["fmi2ExitInitializationMode"](c)
        for k in range(3):
            lib["fmi2DoStep"](c, info.start_time + k * info.step_size, info.step_size, 1)
        blobs.append(self._serialize(lib, c))
        lib["fmi2FreeInstance"](c)
        return [b for b in blobs if b]

    def _foreign(self, other: F.FmuInfo):
        functions = self.functions(env=3)
        self._foreign_functions = functions
        c = self.other_lib["fmi2Instantiate"](b"foreign", F.CO_SIMULATION, other.guid.encode(),
                                              None, addressof(functions), 0, 0)
        assert c, f"{other.identifier}: a plain fmi2Instantiate failed"
        self._foreign_instance = c  # lives as long as the worker
        blob = self._serialize(self.other_lib, c)
        slot = c_void_p(None)
        self.other_lib["fmi2GetFMUstate"](c, addressof(slot))
        return slot.value, blob

    @staticmethod
    def _serialize(lib, c) -> bytes:
        slot = c_void_p(None)
        if lib["fmi2GetFMUstate"](c, addressof(slot)) != F.OK:
            return b""
        size = c_size_t(0)
        lib["fmi2SerializedFMUstateSize"](c, slot, addressof(size))
        buf = ctypes.create_string_buffer(size.value)
        lib["fmi2SerializeFMUstate"](c, slot, buf, size.value)
        lib["fmi2FreeFMUstate"](c, addressof(slot))
        return buf.raw[: size.value]


class Sequence:
    # The status names of the FMI version called (a status outside them is a finding), and the
    # functions whose result is not a status.
    STATUS_NAMES = F.STATUS_NAMES
    NOT_A_STATUS = ("fmi2Instantiate", "fmi2FreeInstance", "fmi2GetTypesPlatform", "fmi2GetVersion")

    def __init__(self, ctx: Context, index: int, verbose: bool = False):
        self.ctx = ctx
        self.info = ctx.info
        self.lib = ctx.lib
        self.index = index
        self.rng = random.Random(f"{ctx.seed}/{ctx.info.identifier}/{index}")
        self.verbose = verbose
        self.instances: list[Instance] = []
        # Live FMU states, with the instance that made them (docs/fmi-layer.md: a state
        # belongs to its instance, is accepted only there, and is freed with it).
        self.states: list[tuple[Instance, int]] = []
        self.blobs: list[bytes] = list(ctx.own_blobs)
        self.next_env = 100
        self.calls = 0
        self.statuses: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
        self.findings: list[dict] = []
        self.warn_unlogged = 0
        self.errors_checked = 0  # Error/Fatal returns on an instance with a logger
        self.misrouted = 0
        self.digest = hashlib.sha256()
        # A sequence is more or less careful: how often the next action is the natural one
        # of an instance's phase, with valid arguments.
        self.care = self.rng.uniform(0.2, 0.9)
        self.good = False  # the current action is a natural one
        self.target: Instance | None = None
        self.keepalive: list = []  # buffers that must outlive the sequence's calls
        # A bogus FMU state: random bytes, aligned, large enough for any header.
        self.bogus = ctypes.create_string_buffer(bytes(self.rng.getrandbits(8) for _ in range(256)))

    # -- bookkeeping --

    def finding(self, kind: str, function: str, desc: str, status):
        self.findings.append({
            "kind": kind,
            "sequence": self.index,
            "call": self.calls,
            "function": function,
            "args": desc[:400],
            "status": status,
        })

    def call(self, name: str, inst: Instance | None, args: tuple, desc: str = "",
             expect: int | None = None):
        """Calls `name`; checks the status and the messages of the call."""
        sink = self.ctx.sink
        before = len(sink.records)
        if self.verbose:
            print(f"  [{self.calls:3d}] {name}({desc})")
        result = self.lib[name](*args)
        self.calls += 1
        messages = sink.records[before:]
        if name in self.NOT_A_STATUS:
            return result, messages
        status = result
        names = self.STATUS_NAMES
        label = names[status] if 0 <= status < len(names) else str(status)
        self.statuses[name][label] += 1
        self.digest.update(f"{name}:{status}:{len(messages)};".encode())
        if self.verbose:
            print(f"        -> {label}")
            for m in messages:
                text = (m[4] or b"")[:300].decode("utf-8", "replace")
                print(f"      log[{m[2]}] {(m[3] or b'').decode()}: {text}")
        if not 0 <= status < len(names):
            self.finding("status_out_of_range", name, desc, status)
        if inst is not None and inst.has_logger:
            if status in (F.ERROR, F.FATAL):
                self.errors_checked += 1
                if not messages:
                    self.finding("error_unlogged", name, desc, status)
            elif status in (F.WARNING, F.DISCARD) and not messages:
                self.warn_unlogged += 1
            if any(m[0] != inst.env for m in messages):
                self.misrouted += 1
        if expect is not None and status != expect:
            self.finding("oracle", name, f"expected {names[expect]}: {desc}", status)
        if inst is not None:
            self.track(inst, name, status, messages)
        return status, messages

    def track(self, inst: Instance, name: str, status: int, messages: list) -> None:
        """The instance's phase after a call that returned `status` with `messages`."""
        if status == F.OK and name in PHASE_AFTER_OK:
            inst.phase = PHASE_AFTER_OK[name]
        elif status == F.FATAL:
            inst.phase = "fatal"
        elif name == "fmi2DoStep" and status == F.DISCARD:
            inst.phase = "stepFailed"
        elif status == F.ERROR and messages:
            # "... is not allowed in state X ...": the layer names the state; resync.
            m = STATE_IN_MESSAGE.search(messages[0][4] or b"")
            if m and m.group(1).decode() in PHASE_OF_STATE:
                inst.phase = PHASE_OF_STATE[m.group(1).decode()]
        elif name == "fmi2SetFMUstate" and status == F.OK:
            inst.phase = "step"  # most saved states are; a wrong guess only costs an Error

    # -- argument generators --

    def component(self):
        """(instance or None, pointer): a live instance mostly, NULL sometimes."""
        if self.good and self.target is not None:
            return self.target, self.target.ptr
        if not self.instances or self.rng.random() < 0.04:
            return None, None
        inst = self.rng.choice(self.instances)
        return inst, inst.ptr

    def vr_list(self, type_: str, n: int) -> list[int]:
        out = []
        own = self.ctx.vrs[type_]
        for _ in range(n):
            r = self.rng.random()
            if own and (r < 0.7 or self.good):
                out.append(self.rng.choice(own))
            elif r < 0.82:
                other = self.rng.choice([t for t in self.ctx.vrs if t != type_])
                pool = self.ctx.vrs[other]
                out.append(self.rng.choice(pool) if pool else self.ctx.max_vr + 1)
            else:
                out.append(self.rng.choice([self.ctx.max_vr + 1, self.ctx.max_vr + 1000,
                                            0xFFFFFFFF, 0x7FFFFFFF,
                                            self.rng.getrandbits(32)]))
        return out

    def real_value(self, vr: int) -> float:
        """A value for fmi2SetReal: in range (mostly), tiny or at a bound, or absurd."""
        var = self.ctx.vars_by_vr.get(("Real", vr))
        r = self.rng.random()
        if var is not None and r < 0.5:
            lo = var.min if var.min is not None and math.isfinite(var.min) else -10.0
            hi = var.max if var.max is not None and math.isfinite(var.max) else 10.0
            if lo > hi:
                lo, hi = hi, lo
            if var.min is not None and var.min > 0 and hi > 10 * var.min:
                hi = 10.0 * max(var.min, 1e-3)
            return self.rng.uniform(lo, hi)
        if r < 0.7:
            return self.rng.choice(TINY_REALS + (-5e-324,) + self.bounds(var))
        return self.rng.choice([NAN, INF, -INF, 1e308, -1e308, 0.0, -0.0, -1.0,
                                1e9, -1e9, 1.5,
                                (var.min - 1.0) if var is not None and var.min is not None else -1e6,
                                (var.max + 1.0) if var is not None and var.max is not None else 1e6])

    @staticmethod
    def bounds(var) -> tuple[float, ...]:
        """A variable's min and max and the doubles next to them (inside and outside)."""
        out: tuple[float, ...] = ()
        for bound in (var.min, var.max) if var is not None else ():
            if bound is not None and math.isfinite(bound):
                out += (bound, math.nextafter(bound, -INF), math.nextafter(bound, INF))
        return out

    def int_value(self, vr: int) -> int:
        var = self.ctx.vars_by_vr.get(("Integer", vr))
        if var is not None and self.rng.random() < 0.6:
            lo = int(var.min) if var.min is not None else -100
            hi = int(var.max) if var.max is not None else 100
            return self.rng.randint(lo, min(hi, lo + 1000))
        return self.rng.choice([-(1 << 31), (1 << 31) - 1, 0, -1, 1, 2, 1000001])

    def odd_string(self) -> bytes:
        return self.rng.choice(ODD_STRINGS)

    def array_len(self) -> int:
        return self.rng.choice([0, 1, 1, 2, 3, MAX_ARRAY])

    def buffer(self, ctype, n: int):
        buf = (ctype * max(n, 1))()
        self.keepalive.append(buf)
        return buf

    def pointer_variant(self, buf, n: int):
        """(address, description, must-refuse): the buffer mostly, NULL or misaligned sometimes."""
        r = self.rng.random()
        if self.good:
            return addressof(buf), "buf", False
        if r < 0.06 and n > 0:
            return None, "NULL", True
        if r < 0.09 and n > 0 and ctypes.alignment(buf._type_) > 1:
            return addressof(buf) + 1, "misaligned", True
        return addressof(buf), "buf", False

    # -- actions --

    def act_instantiate(self):
        rng = self.rng
        r = rng.random() * (0.5 if self.good else 1.0)
        name = f"inst{self.next_env}".encode() if r < 0.6 else (None if r < 0.7 else self.odd_string())
        fmu_type = (F.CO_SIMULATION if self.good else
                    rng.choice([F.CO_SIMULATION] * 12 + [F.MODEL_EXCHANGE, 2, 0xFFFFFFFF]))
        r = rng.random() * (0.8 if self.good else 1.0)
        guid_ok = self.info.guid.encode()
        if r < 0.82:
            guid = guid_ok
        elif r < 0.87:
            guid = None
        else:
            guid = rng.choice([self.ctx.foreign_guid, b"", guid_ok.strip(b"{}"), guid_ok + b" ",
                               guid_ok.upper(), guid_ok[:-1], self.odd_string()])
        r = rng.random()
        if r < 0.4:
            location = None
        elif r < 0.7:
            location = (self.info.unzip_dir / "resources").as_uri().encode()
        else:
            location = rng.choice(ODD_LOCATIONS)
        r = rng.random()
        if self.good:
            r = max(r, 0.15)
        env = self.next_env
        self.next_env += 1
        if r < 0.08:
            functions, fptr, has_logger, fdesc = None, None, False, "functions=NULL"
        else:
            logger = r >= 0.15
            memory = rng.random() > 0.1
            functions = self.ctx.functions(logger=logger, memory=memory, env=env)
            fptr, has_logger = addressof(functions), logger
            fdesc = f"logger={'yes' if logger else 'NULL'} memory={'yes' if memory else 'NULL'}"
        visible = rng.choice([0, 1, 2, -1])
        logging_on = rng.choice([0, 0, 1, 2, -1])
        desc = (f"name={name[:40] if name is not None else None!r} type={fmu_type} "
                f"guid={guid[:60] if guid is not None else None!r} "
                f"location={location[:60] if location is not None else None!r} {fdesc} "
                f"visible={visible} loggingOn={logging_on}")
        ptr, messages = self.call("fmi2Instantiate", None,
                                  (name, fmu_type, guid, location, fptr, visible, logging_on), desc)
        # fmuType ModelExchange is accepted by an FMU that declares it (docs/model-exchange.md).
        model_exchange = fmu_type == F.MODEL_EXCHANGE and self.info.model_exchange
        must_refuse = (name is None or guid != guid_ok
                       or (fmu_type != F.CO_SIMULATION and not model_exchange))
        self.digest.update(f"inst:{bool(ptr)}:{len(messages)};".encode())
        if self.verbose:
            print(f"        -> {'instance' if ptr else 'NULL'}")
        if ptr and must_refuse:
            self.finding("oracle", "fmi2Instantiate", "accepted: " + desc, "instance")
        if not ptr and not must_refuse:
            self.finding("oracle", "fmi2Instantiate", "refused valid arguments: " + desc, "NULL")
        if not ptr and has_logger and not messages:
            self.finding("instantiate_unlogged", "fmi2Instantiate", desc, "NULL")
        if ptr and model_exchange:
            # The sequences drive Co-Simulation instances; Model Exchange's state machine has
            # its own tests (tests/python/test_model_exchange.py): freed at once.
            self.call("fmi2FreeInstance", None, (ptr,), "c (Model Exchange)")
        elif ptr:
            self.instances.append(Instance(ptr, env, has_logger, functions))

    def act_free_instance(self):
        inst, c = self.component()
        self.call("fmi2FreeInstance", inst, (c,), "c=NULL" if c is None else "c")
        self.digest.update(b"free;")
        if inst is not None:
            self.instances.remove(inst)
            # fmi2FreeInstance freed the states it made.
            self.states = [(owner, p) for owner, p in self.states if owner is not inst]

    def act_set_debug_logging(self):
        inst, c = self.component()
        rng = self.rng
        n = rng.choice([0, 0, 1, 2, 3])
        names = []
        for _ in range(n):
            r = rng.random()
            if r < 0.6 and self.info.log_categories:
                names.append(rng.choice(self.info.log_categories).encode())
            elif r < 0.8:
                names.append(rng.choice(ODD_CATEGORIES))
            else:
                names.append(None)
        arr = (c_char_p * max(n, 1))(*names)
        self.keepalive.append(arr)
        r = rng.random()
        if r < 0.05 and n == 0:
            ptr, pdesc = None, "NULL"
        elif r < 0.1:
            n, ptr, pdesc = rng.choice(IMPOSSIBLE_LENGTHS), addressof(arr), "impossible length"
        elif r < 0.16 and n > 0:
            ptr, pdesc = None, "NULL"
        else:
            ptr, pdesc = addressof(arr), "array"
        on = rng.choice([0, 1, 1, 2, -1])
        must_refuse = c is None or (n > 0 and ptr is None) or n in IMPOSSIBLE_LENGTHS
        self.call("fmi2SetDebugLogging", inst, (c, on, n, ptr),
                  f"c={'NULL' if c is None else 'c'} on={on} n={n} categories={pdesc} "
                  f"{[x[:20] if x else x for x in names]}",
                  expect=F.ERROR if must_refuse else None)

    def act_setup_experiment(self):
        inst, c = self.component()
        rng = self.rng
        good = self.good or rng.random() < 0.5
        tol_def = rng.choice([0, 1, 2])
        tol = 1e-6 if good else rng.choice([0.0, -1.0, NAN, INF, 1e-300, 1.0])
        start = self.info.start_time if good else rng.choice([0.0, 1.5, -10.0, NAN, INF, -INF, 1e300, -1e300])
        stop_def = rng.choice([0, 1])
        stop = (self.info.stop_time if good else
                rng.choice([start - 1.0, NAN, INF, start, start + 1e-9, 1e300, -1e300]))
        bad = (not math.isfinite(start) or (stop_def and (not math.isfinite(stop) or stop < start))
               or (tol_def and not (math.isfinite(tol) and tol > 0)))
        self.call("fmi2SetupExperiment", inst, (c, tol_def, tol, start, stop_def, stop),
                  f"toleranceDefined={tol_def} tolerance={tol} startTime={start} "
                  f"stopTimeDefined={stop_def} stopTime={stop}",
                  expect=F.ERROR if (bad or c is None) else None)

    def act_simple(self, name: str):
        inst, c = self.component()
        self.call(name, inst, (c,), "c=NULL" if c is None else "c",
                  expect=F.ERROR if c is None else None)

    def act_get(self, type_: str):
        inst, c = self.component()
        n = self.array_len()
        vrs = self.vr_list(type_, n)
        vr_buf = self.buffer(c_uint, n)
        for i, v in enumerate(vrs):
            vr_buf[i] = v
        ctype = {"Real": c_double, "Integer": c_int, "Boolean": c_int, "String": c_void_p}[type_]
        out = self.buffer(ctype, n)
        vr_ptr, vr_desc, vr_bad = self.pointer_variant(vr_buf, n)
        out_ptr, out_desc, out_bad = self.pointer_variant(out, n)
        if self.rng.random() < 0.03 and not self.good:
            n, vr_desc, vr_bad = self.rng.choice(IMPOSSIBLE_LENGTHS), "impossible length", True
        name = f"fmi2Get{type_}"
        status, _ = self.call(name, inst, (c, vr_ptr, n, out_ptr),
                              f"vr={vrs} ({vr_desc}) n={n} value={out_desc}",
                              expect=F.ERROR if (c is None or vr_bad or out_bad) else None)
        if type_ == "String" and status == F.OK and not out_bad:
            for i in range(n):
                if not out[i]:
                    self.finding("oracle", name, f"fmi2OK with value[{i}] NULL: vr={vrs}", status)
                else:
                    ctypes.string_at(out[i])  # must be readable

    def act_set(self, type_: str):
        inst, c = self.component()
        n = self.array_len()
        vrs = self.vr_list(type_, n)
        vr_buf = self.buffer(c_uint, n)
        for i, v in enumerate(vrs):
            vr_buf[i] = v
        if type_ == "Real":
            values = [self.real_value(v) for v in vrs]
            buf = self.buffer(c_double, n)
        elif type_ == "Integer":
            values = [self.int_value(v) for v in vrs]
            buf = self.buffer(c_int, n)
        elif type_ == "Boolean":
            values = [self.rng.choice([0, 1, 1, 0, 2, -1, 255]) for _ in vrs]
            buf = self.buffer(c_int, n)
        else:
            values = [None if self.rng.random() < 0.15 else
                      (self.rng.choice([b"hello", b"FirstOrder"]) if self.rng.random() < 0.5
                       else self.odd_string()) for _ in vrs]
            buf = self.buffer(c_char_p, n)
        for i, v in enumerate(values):
            buf[i] = v
        vr_ptr, vr_desc, vr_bad = self.pointer_variant(vr_buf, n)
        val_ptr, val_desc, val_bad = self.pointer_variant(buf, n)
        if self.rng.random() < 0.03 and not self.good:
            n, vr_desc, vr_bad = self.rng.choice(IMPOSSIBLE_LENGTHS), "impossible length", True
        shown = [v[:20] if isinstance(v, bytes) else v for v in values]
        self.call(f"fmi2Set{type_}", inst, (c, vr_ptr, n, val_ptr),
                  f"vr={vrs} ({vr_desc}) n={n} value={shown} ({val_desc})",
                  expect=F.ERROR if (c is None or vr_bad or val_bad) else None)

    def state_arg(self, inst):
        """(pointer, description, must-refuse) for an fmi2FMUstate argument of a call on
        `inst`: its own states are valid, any other instance's are not."""
        r = self.rng.random()
        own = [p for owner, p in self.states if owner is inst]
        others = [p for owner, p in self.states if owner is not inst]
        if own and (r < 0.6 or self.good):
            return self.rng.choice(own), "own state", False
        if r < 0.65 and others:
            return self.rng.choice(others), "state of another instance", True
        if r < 0.7:
            return None, "NULL", True
        if r < 0.8 and self.ctx.foreign_state:
            return self.ctx.foreign_state, "state of another FMU", True
        if r < 0.9:
            return addressof(self.bogus), "bogus bytes", True
        return addressof(self.bogus) + 1, "misaligned bogus", True

    def act_get_fmu_state(self):
        inst, c = self.component()
        r = self.rng.random()
        if r < 0.06:
            self.call("fmi2GetFMUstate", inst, (c, None), "FMUstate*=NULL", expect=F.ERROR)
            return
        existing, desc, bad = (None, "new", False) if r < 0.6 else self.state_arg(inst)
        slot = c_void_p(existing)
        status, _ = self.call("fmi2GetFMUstate", inst, (c, addressof(slot)), f"*FMUstate={desc}",
                              expect=F.ERROR if (c is None or (bad and existing)) else None)
        if status == F.OK and existing is None and slot.value:
            self.states.append((inst, slot.value))
        elif existing is not None and slot.value != existing:
            self.finding("oracle", "fmi2GetFMUstate", f"changed *FMUstate ({desc})", status)

    def act_set_fmu_state(self):
        inst, c = self.component()
        state, desc, bad = self.state_arg(inst)
        self.call("fmi2SetFMUstate", inst, (c, state), f"FMUstate={desc}",
                  expect=F.ERROR if (c is None or bad) else None)

    def act_free_fmu_state(self):
        inst, c = self.component()
        if self.rng.random() < 0.06:
            self.call("fmi2FreeFMUstate", inst, (c, None), "FMUstate*=NULL", expect=F.ERROR)
            return
        state, desc, bad = self.state_arg(inst)
        slot = c_void_p(state)
        status, _ = self.call("fmi2FreeFMUstate", inst, (c, addressof(slot)), f"*FMUstate={desc}",
                              expect=F.ERROR if (c is None or (bad and state)) else None)
        if status == F.OK and state is not None and not bad:
            if slot.value:
                self.finding("oracle", "fmi2FreeFMUstate", "fmi2OK but *FMUstate not NULL", status)
            self.states.remove((inst, state))

    def act_serialized_size(self):
        inst, c = self.component()
        state, desc, bad = self.state_arg(inst)
        size = c_size_t(0)
        null_size = self.rng.random() < 0.08
        self.call("fmi2SerializedFMUstateSize", inst,
                  (c, state, None if null_size else addressof(size)),
                  f"FMUstate={desc} size*={'NULL' if null_size else 'ok'}",
                  expect=F.ERROR if (c is None or bad or null_size) else None)

    def act_serialize(self):
        inst, c = self.component()
        state, desc, bad = self.state_arg(inst)
        needed = 0
        if not bad and inst is not None:
            size = c_size_t(0)
            status, _ = self.call("fmi2SerializedFMUstateSize", inst, (c, state, addressof(size)),
                                  f"FMUstate={desc} (size for fmi2SerializeFMUstate)")
            if status == F.OK:
                needed = size.value
        r = self.rng.random()
        if r < 0.6:
            size = needed
        elif r < 0.8:
            size = self.rng.randint(0, max(needed - 1, 0))
        else:
            size = needed + self.rng.randint(1, 64)
        buf = ctypes.create_string_buffer(max(size, 1))
        ptr = addressof(buf)
        if self.rng.random() < 0.06 and size > 0:
            ptr = None
        if self.rng.random() < 0.03:
            size = self.rng.choice(IMPOSSIBLE_LENGTHS)
        refuse = (c is None or bad or ptr is None or size in IMPOSSIBLE_LENGTHS
                  or (needed > 0 and size < needed))
        status, _ = self.call("fmi2SerializeFMUstate", inst, (c, state, ptr, size),
                              f"FMUstate={desc} buffer={'NULL' if ptr is None else 'ok'} "
                              f"size={size} (needed {needed})",
                              expect=F.ERROR if refuse else None)
        if status == F.OK and needed and len(self.blobs) < 32:
            self.blobs.append(buf.raw[:needed])

    def corrupted_blob(self):
        """(bytes, description, must-refuse)."""
        rng = self.rng
        base = rng.choice(self.blobs) if self.blobs else b""
        r = rng.random()
        if r < 0.3 or not base:
            return base, "valid", False
        if r < 0.45:
            cut = rng.randint(0, len(base) - 1)
            return base[:cut], f"truncated to {cut} of {len(base)}", True
        if r < 0.6:
            data = bytearray(base)
            flips = rng.randint(1, 8)
            for _ in range(flips):
                bit = rng.randrange(len(data) * 8)
                data[bit // 8] ^= 1 << (bit % 8)
            # A single flip is always caught (magic, version, GUID, lengths or the checksum).
            return bytes(data), f"{flips} bit flips", flips == 1
        if r < 0.78:
            start = payload_offset(base)
            if start is None or start >= len(base):
                return base, "valid", False
            payload = bytearray(base[start:])
            for _ in range(rng.randint(1, 6)):
                i = rng.randrange(len(payload))
                payload[i] = rng.choice([0, 0xFF, rng.getrandbits(8), payload[i] ^ 0x80])
            if rng.random() < 0.3:
                # Grow or shrink the payload, fixing its length field.
                if rng.random() < 0.5:
                    payload += bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 16)))
                else:
                    del payload[rng.randrange(len(payload)):]
            header = bytearray(base[: start - 16])
            header += struct.pack("<QQ", len(payload), fnv1a64(bytes(payload)))
            return bytes(header) + bytes(payload), "payload corrupted, checksum refitted", False
        if r < 0.86:
            return self.ctx.foreign_blob, "serialized state of another FMU", bool(self.ctx.foreign_blob)
        if r < 0.93:
            n = rng.randint(0, 300)
            return bytes(rng.getrandbits(8) for _ in range(n)), f"{n} random bytes", True
        data = bytearray(base)
        struct.pack_into("<I", data, 8, rng.choice([0, 2, 0xFFFFFFFF]))
        return bytes(data), "wrong format version", True

    def act_deserialize(self):
        inst, c = self.component()
        data, desc, bad = self.corrupted_blob()
        buf = ctypes.create_string_buffer(data, max(len(data), 1))
        size = len(data)
        ptr = addressof(buf)
        if self.rng.random() < 0.05:
            ptr, desc, bad = None, desc + ", buffer NULL", bad or size > 0
        if self.rng.random() < 0.03:
            size, desc, bad = self.rng.choice(IMPOSSIBLE_LENGTHS), desc + ", impossible size", True
        if size == 0:
            bad = True
        r = self.rng.random()
        if r < 0.05:
            self.call("fmi2DeSerializeFMUstate", inst, (c, ptr, size, None),
                      f"{desc}, FMUstate*=NULL", expect=F.ERROR)
            return
        existing, sdesc, sbad = (None, "new", False) if r < 0.7 else self.state_arg(inst)
        slot = c_void_p(existing)
        status, _ = self.call("fmi2DeSerializeFMUstate", inst, (c, ptr, size, addressof(slot)),
                              f"{desc}, *FMUstate={sdesc}",
                              expect=F.ERROR if (c is None or bad or (sbad and existing)) else None)
        if status == F.OK and existing is None and slot.value:
            self.states.append((inst, slot.value))

    def act_unsupported(self):
        inst, c = self.component()
        rng = self.rng
        name = rng.choice(["fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
                           "fmi2GetRealOutputDerivatives"])
        n = self.array_len()
        vr = self.buffer(c_uint, n)
        for i, v in enumerate(self.vr_list("Real", n)):
            vr[i] = v
        order = self.buffer(c_int, n)
        vals = self.buffer(c_double, n)
        pick = lambda b: None if rng.random() < 0.2 else addressof(b)  # noqa: E731
        if name == "fmi2GetDirectionalDerivative":
            m = self.array_len()
            known = self.buffer(c_uint, m)
            dv = self.buffer(c_double, m)
            args = (c, pick(vr), n, pick(known), m, pick(dv), pick(vals))
        else:
            args = (c, pick(vr), n, pick(order), pick(vals))
        self.call(name, inst, args, f"n={n}", expect=F.ERROR)

    def fmu_time(self, inst: Instance | None) -> float | None:
        out = c_double(NAN)
        status, _ = self.call("fmi2GetRealStatus", inst,
                              (inst.ptr if inst else None, F.LAST_SUCCESSFUL_TIME, addressof(out)),
                              "fmi2LastSuccessfulTime (for fmi2DoStep)")
        return out.value if status == F.OK else None

    def act_do_step(self):
        inst, c = self.component()
        rng = self.rng
        h0 = self.info.step_size
        r = rng.random() * (0.8 if self.good else 1.0)
        if r < 0.6:
            h = h0
        elif r < 0.75:
            h = rng.uniform(1e-4, 1.0)
        elif r < 0.78:
            h = rng.choice([1e-300, 5e-324, 1e-12])
        elif r < 0.81:
            h = rng.choice(HUGE_STEPS_S)
        else:
            h = rng.choice([0.0, -0.0, -h0, -1e300, NAN, INF, -INF])
        t = self.fmu_time(inst) if (inst is not None and (self.good or rng.random() < 0.8)) else None
        base = t if t is not None else self.info.start_time
        r = rng.random() * (0.75 if self.good else 1.0)
        if r < 0.75:
            tc = base
        elif r < 0.8:
            tc = base * (1 + 1e-15)
        elif r < 0.85:
            tc = base + h0
        elif r < 0.9:
            tc = base - h0 / 2
        else:
            tc = rng.choice([NAN, INF, -INF, -1e300, 1e300, 0.0])
        no_set = rng.choice([0, 1, 2, -1])
        bad = not (math.isfinite(h) and h > 0) or not math.isfinite(tc)
        self.call("fmi2DoStep", inst, (c, tc, h, no_set),
                  f"currentCommunicationPoint={tc!r} communicationStepSize={h!r} "
                  f"noSetFMUStatePriorToCurrentPoint={no_set} (FMU time {t!r})",
                  expect=F.ERROR if (bad or c is None) else None)

    def act_get_status(self):
        inst, c = self.component()
        rng = self.rng
        name, ctype = rng.choice([("fmi2GetStatus", c_int), ("fmi2GetRealStatus", c_double),
                                  ("fmi2GetIntegerStatus", c_int), ("fmi2GetBooleanStatus", c_int),
                                  ("fmi2GetStringStatus", c_void_p)])
        kind = rng.choice([0, 1, 2, 3, 2, 3, 4, 99, 0xFFFFFFFF])
        out = self.buffer(ctype, 1)
        r = rng.random()
        ptr, pdesc, bad = ((None, "NULL", True) if r < 0.08 else
                           (addressof(out) + 1, "misaligned", True) if r < 0.12 else
                           (addressof(out), "ok", False))
        self.call(name, inst, (c, kind, ptr), f"kind={kind} value={pdesc}",
                  expect=F.ERROR if (c is None or bad) else None)

    def act_platform(self):
        rng = self.rng
        if rng.random() < 0.5:
            value, _ = self.call("fmi2GetTypesPlatform", None, (), "")
            if value != b"default":
                self.finding("oracle", "fmi2GetTypesPlatform", repr(value), None)
        else:
            value, _ = self.call("fmi2GetVersion", None, (), "")
            if value != b"2.0":
                self.finding("oracle", "fmi2GetVersion", repr(value), None)

    def act_model_exchange(self):
        """A natural Model Exchange run of an FMU that declares it (docs/model-exchange.md):
        instantiate, initialize, event mode, continuous-time mode, explicit Euler steps of
        fmi2SetTime / fmi2GetDerivatives / fmi2SetContinuousStates /
        fmi2CompletedIntegratorStep, with hostile calls mixed in (each state's forbidden
        calls, wrong lengths, NaN states and times, NULL arrays, an FMU state round trip);
        freed at the end. Natural calls must answer fmi2OK, hostile ones fmi2Error with a
        message."""
        if not self.info.model_exchange:
            return
        rng, n = self.rng, self.info.state_count
        env = self.next_env
        self.next_env += 1
        functions = self.ctx.functions(logger=True, memory=True, env=env)
        location = (self.info.unzip_dir / "resources").as_uri().encode()
        ptr, _ = self.call("fmi2Instantiate", None,
                           (f"me{env}".encode(), F.MODEL_EXCHANGE, self.info.guid.encode(),
                            location, addressof(functions), 0, 0), "ModelExchange")
        if not ptr:
            self.finding("oracle", "fmi2Instantiate", "refused Model Exchange", "NULL")
            return
        inst = Instance(ptr, env, True, functions)
        ok, err = F.OK, F.ERROR
        x, dx = (c_double * n)(), (c_double * n)()
        flag, flag2 = c_int(), c_int()
        info = (c_double * 8)()  # room for fmi2EventInfo, 8-byte aligned
        self.call("fmi2SetContinuousStates", inst, (ptr, x, n), "instantiated", expect=err)
        self.call("fmi2SetupExperiment", inst, (ptr, 0, 0.0, 0.0, 0, 0.0), "", expect=ok)
        self.call("fmi2EnterInitializationMode", inst, (ptr,), "", expect=ok)
        self.call("fmi2CompletedIntegratorStep", inst, (ptr, 1, addressof(flag), addressof(flag2)),
                  "initializationMode", expect=err)
        self.call("fmi2ExitInitializationMode", inst, (ptr,), "", expect=ok)
        self.call("fmi2NewDiscreteStates", inst, (ptr, addressof(info)), "eventMode", expect=ok)
        self.call("fmi2SetContinuousStates", inst, (ptr, x, n), "eventMode", expect=err)
        self.call("fmi2EnterContinuousTimeMode", inst, (ptr,), "", expect=ok)
        self.call("fmi2GetContinuousStates", inst, (ptr, x, n), "", expect=ok)
        t, h = 0.0, self.info.step_size
        saved = c_void_p()
        for k in range(rng.randint(5, 40)):
            r = rng.random()
            if r < 0.05:
                self.call("fmi2NewDiscreteStates", inst, (ptr, addressof(info)),
                          "continuousTimeMode", expect=err)
            elif r < 0.1:
                self.call("fmi2SetContinuousStates", inst, (ptr, x, rng.choice([0, n - 1, n + 1])),
                          "wrong length", expect=err)
            elif r < 0.13:
                bad = (c_double * n)(*x)
                bad[rng.randrange(n)] = rng.choice([NAN, INF, -INF])
                self.call("fmi2SetContinuousStates", inst, (ptr, bad, n), "non-finite", expect=err)
            elif r < 0.16:
                self.call("fmi2SetTime", inst, (ptr, rng.choice([NAN, INF, -INF])), "non-finite",
                          expect=err)
            elif r < 0.19:
                self.call("fmi2GetDerivatives", inst, (ptr, None, n), "derivatives=NULL",
                          expect=err)
            elif r < 0.22:
                self.call("fmi2DoStep", inst, (ptr, t, h, 1), "a Co-Simulation call", expect=err)
            elif r < 0.26 and not saved.value:
                self.call("fmi2GetFMUstate", inst, (ptr, addressof(saved)), "", expect=ok)
            elif r < 0.3 and saved.value:
                self.call("fmi2SetFMUstate", inst, (ptr, saved), "", expect=ok)
                self.call("fmi2GetContinuousStates", inst, (ptr, x, n), "", expect=ok)
            # The natural step: explicit Euler.
            self.call("fmi2SetTime", inst, (ptr, t), "", expect=ok)
            status = self.call("fmi2GetDerivatives", inst, (ptr, dx, n), "", expect=ok)[0]
            if status != ok:
                break
            for i in range(n):
                x[i] += h * dx[i]
            t += h
            self.call("fmi2SetTime", inst, (ptr, t), "", expect=ok)
            self.call("fmi2SetContinuousStates", inst, (ptr, x, n), "", expect=ok)
            self.call("fmi2CompletedIntegratorStep", inst,
                      (ptr, 1, addressof(flag), addressof(flag2)), "", expect=ok)
            if flag.value or flag2.value:
                self.finding("oracle", "fmi2CompletedIntegratorStep", "asked for an event", flag.value)
        self.call("fmi2EnterEventMode", inst, (ptr,), "", expect=ok)
        self.call("fmi2Terminate", inst, (ptr,), "", expect=ok)
        if saved.value:
            self.call("fmi2FreeFMUstate", inst, (ptr, addressof(saved)), "", expect=ok)
        self.call("fmi2FreeInstance", None, (ptr,), "c (Model Exchange)")
        self.digest.update(b"me;")

    ACTIONS = (
        # (weight, method, argument)
        (8, "act_instantiate", None),
        (2, "act_free_instance", None),
        (3, "act_set_debug_logging", None),
        (5, "act_setup_experiment", None),
        (6, "act_simple", "fmi2EnterInitializationMode"),
        (6, "act_simple", "fmi2ExitInitializationMode"),
        (2, "act_simple", "fmi2Terminate"),
        (2, "act_simple", "fmi2Reset"),
        (1, "act_simple", "fmi2CancelStep"),
        (3, "act_get", "Real"),
        (2, "act_get", "Integer"),
        (2, "act_get", "Boolean"),
        (2, "act_get", "String"),
        (5, "act_set", "Real"),
        (2, "act_set", "Integer"),
        (2, "act_set", "Boolean"),
        (2, "act_set", "String"),
        (3, "act_get_fmu_state", None),
        (3, "act_set_fmu_state", None),
        (2, "act_free_fmu_state", None),
        (2, "act_serialized_size", None),
        (2, "act_serialize", None),
        (3, "act_deserialize", None),
        (1, "act_unsupported", None),
        (14, "act_do_step", None),
        (3, "act_get_status", None),
        (1, "act_platform", None),
        (1, "act_model_exchange", None),
    )

    def run(self, n_calls: int):
        weights = [w for w, _, _ in self.ACTIONS]
        steps = 0
        while steps < n_calls:
            rng = self.rng
            self.good = rng.random() < self.care
            self.target = None
            if self.good and not self.instances:
                method, arg = "act_instantiate", None
            elif self.good:
                self.target = rng.choice(self.instances)
                options = NATURAL[self.target.phase]
                method, arg, _ = rng.choices(options, [w for _, _, w in options])[0]
            else:
                _, method, arg, = rng.choices(self.ACTIONS, weights)[0]
            if method == "act_instantiate" and len(self.instances) >= MAX_INSTANCES:
                method, arg = "act_free_instance", None
            getattr(self, method)(*(() if arg is None else (arg,)))
            steps += 1
        self.good, self.target = False, None
        self.cleanup()

    def cleanup(self):
        """Frees every state through the instance that made it, then every instance
        (recorded like any call)."""
        for owner, state in list(self.states):
            if owner.phase == "fatal":
                continue  # only fmi2FreeInstance is allowed there, and it frees the states
            slot = c_void_p(state)
            self.call("fmi2FreeFMUstate", owner, (owner.ptr, addressof(slot)), "cleanup",
                      expect=F.OK)
        self.states.clear()
        for inst in list(self.instances):
            self.call("fmi2FreeInstance", inst, (inst.ptr,), "cleanup")
        self.instances.clear()
        self.keepalive.clear()

    def result(self) -> dict:
        return {
            "calls": self.calls,
            "statuses": {k: dict(v) for k, v in self.statuses.items()},
            "findings": self.findings,
            "errors_checked": self.errors_checked,
            "warn_unlogged": self.warn_unlogged,
            "misrouted": self.misrouted,
            "digest": self.digest.hexdigest()[:16],
        }


def sequence_length(seed: int, identifier: str, index: int) -> int:
    return random.Random(f"len/{seed}/{identifier}/{index}").randint(1, MAX_CALLS)


# ---- The worker (child process) ----------------------------------------------------------


def worker(args) -> int:
    info = F.unpack_existing(pathlib.Path(args.unzip_dir), pathlib.Path(args.fmu))
    other = (F.unpack_existing(pathlib.Path(args.other_unzip_dir), pathlib.Path(args.other_fmu))
             if args.other_fmu else None)
    ctx = Context(info, other, args.seed)
    out = sys.stdout
    for index in range(args.start, args.start + args.count):
        out.write(json.dumps({"start": index}) + "\n")
        out.flush()
        before_fmt, before_null = ctx.sink.bad_format, ctx.sink.null_strings
        seq = Sequence(ctx, index)
        seq.run(sequence_length(args.seed, info.identifier, index))
        result = seq.result()
        result["bad_format"] = ctx.sink.bad_format - before_fmt
        result["null_strings"] = ctx.sink.null_strings - before_null
        ctx.sink.records.clear()
        out.write(json.dumps({"done": index, "result": result}) + "\n")
        out.flush()
    return 0


# ---- The parent ---------------------------------------------------------------------------


class Summary:
    def __init__(self, identifier: str):
        self.identifier = identifier
        self.sequences = 0
        self.calls = 0
        self.crashes: list[dict] = []
        self.hangs: list[dict] = []
        self.findings: dict[str, list] = collections.defaultdict(list)
        self.finding_counts: collections.Counter = collections.Counter()
        self.statuses: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
        self.errors_checked = 0
        self.warn_unlogged = 0
        self.misrouted = 0
        self.bad_format = 0
        self.null_strings = 0
        self.digests: dict[int, str] = {}
        self.elapsed_s = 0.0

    def add(self, index: int, result: dict):
        self.sequences += 1
        self.calls += result["calls"]
        for name, counts in result["statuses"].items():
            self.statuses[name].update(counts)
        for f in result["findings"]:
            self.finding_counts[f["kind"]] += 1
            if len(self.findings[f["kind"]]) < KEPT_DETAILS:
                self.findings[f["kind"]].append(f)
        self.errors_checked += result["errors_checked"]
        self.warn_unlogged += result["warn_unlogged"]
        self.misrouted += result["misrouted"]
        self.bad_format += result["bad_format"]
        self.null_strings += result["null_strings"]
        self.digests[index] = result["digest"]

    def digest(self) -> str:
        h = hashlib.sha256()
        for index in sorted(self.digests):
            h.update(f"{index}:{self.digests[index]};".encode())
        for c in self.crashes:
            h.update(f"crash:{c['sequence']};".encode())
        for c in self.hangs:
            h.update(f"hang:{c['sequence']};".encode())
        return h.hexdigest()[:16]

    @property
    def unlogged(self) -> int:
        return self.finding_counts["error_unlogged"] + self.finding_counts["instantiate_unlogged"]

    def passed(self) -> bool:
        return (not self.crashes and not self.hangs and self.unlogged == 0
                and self.bad_format == 0 and self.null_strings == 0
                and self.finding_counts["oracle"] == 0
                and self.finding_counts["status_out_of_range"] == 0)

    def to_json(self) -> dict:
        return {
            "fmu": self.identifier,
            "sequences": self.sequences,
            "calls": self.calls,
            "crashes": self.crashes,
            "hangs": self.hangs,
            "errors_checked": self.errors_checked,
            "errors_unlogged": self.unlogged,
            "oracle_violations": self.finding_counts["oracle"],
            "finding_counts": dict(self.finding_counts),
            "findings": dict(self.findings),
            "warnings_or_discards_unlogged": self.warn_unlogged,
            "misrouted_messages": self.misrouted,
            "bad_format": self.bad_format,
            "null_strings": self.null_strings,
            "statuses": {k: dict(v) for k, v in sorted(self.statuses.items())},
            "digest": self.digest(),
            "elapsed_s": round(self.elapsed_s, 1),
            "passed": self.passed(),
        }


def run_batch(script: pathlib.Path, fmu, other, seed: int, start: int, count: int,
              timeout_s: float, summary: Summary) -> int:
    """Runs sequences [start, start+count) in one child; returns the next index to run."""
    cmd = [sys.executable, str(script), "--worker", "--seed", str(seed),
           "--start", str(start), "--count", str(count),
           "--fmu", str(fmu.fmu_path), "--unzip-dir", str(fmu.unzip_dir)]
    if other is not None:
        cmd += ["--other-fmu", str(other.fmu_path), "--other-unzip-dir", str(other.unzip_dir)]
    with tempfile.TemporaryFile() as stderr:
        # A panic's message still reaches stderr and the logger; its backtrace would only
        # slow the caught panics down (symbolization), so it is off.
        env = dict(os.environ, RUST_BACKTRACE="0")
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=stderr,
                                stdin=subprocess.DEVNULL, env=env)
        current = start
        started = False
        pending = b""
        deadline = time.monotonic() + timeout_s * 3  # worker start-up included
        fd = proc.stdout.fileno()
        while True:
            remaining = deadline - time.monotonic()
            ready = select.select([fd], [], [], max(remaining, 0))[0] if remaining > 0 else []
            if not ready:
                proc.kill()
                proc.wait()
                summary.hangs.append({"sequence": current, "timeout_s": timeout_s})
                return current + 1
            chunk = os.read(fd, 65536)
            if not chunk:
                break
            pending += chunk
            *lines, pending = pending.split(b"\n")
            for line in lines:
                message = json.loads(line)
                if "start" in message:
                    current, started = message["start"], True
                    deadline = time.monotonic() + timeout_s
                else:
                    summary.add(message["done"], message["result"])
                    started = False
        code = proc.wait()
        if started or code != 0:
            stderr.seek(0)
            tail = stderr.read()[-1500:].decode("utf-8", "replace")
            summary.crashes.append({
                "sequence": current,
                "exit": code,
                "signal": -code if code < 0 else None,
                "stderr_tail": tail,
            })
            return current + 1
        return start + count


def fuzz_fmu(fmu, other, args) -> Summary:
    summary = Summary(fmu.identifier)
    script = pathlib.Path(__file__).resolve()
    t0 = time.monotonic()
    index = 0
    while index < args.sequences:
        count = min(args.batch, args.sequences - index)
        index = run_batch(script, fmu, other, args.seed, index, count, args.timeout, summary)
    summary.elapsed_s = time.monotonic() - t0
    return summary


def print_summary(s: Summary, out=sys.stdout):
    j = s.to_json()
    print(f"{s.identifier}: {j['sequences']} sequences completed, {j['calls']} calls, "
          f"{len(s.crashes)} crashes, {len(s.hangs)} hangs, "
          f"{j['errors_checked']} error returns checked, {j['errors_unlogged']} unlogged, "
          f"{j['oracle_violations']} oracle violations, {j['bad_format']} bad log formats, "
          f"digest {j['digest']}, {j['elapsed_s']} s -> {'PASS' if j['passed'] else 'FAIL'}",
          file=out)
    print(f"  (informational: {j['warnings_or_discards_unlogged']} warnings/discards without "
          f"message, {j['misrouted_messages']} calls with a message of another instance)", file=out)
    for c in s.crashes[:KEPT_DETAILS]:
        print(f"  CRASH in sequence {c['sequence']} (exit {c['exit']}): "
              f"{c['stderr_tail'][-300:]!r}", file=out)
    for h in s.hangs[:KEPT_DETAILS]:
        print(f"  HANG in sequence {h['sequence']} (> {h['timeout_s']} s)", file=out)
    for kind, items in s.findings.items():
        for f in items[:5]:
            print(f"  {kind.upper()}: sequence {f['sequence']} call {f['call']} {f['function']} "
                  f"-> {f['status']}: {f['args']}", file=out)


def replay(fmu, other, args) -> int:
    ctx = Context(fmu, other, args.seed)
    ctx.sink.verbose = True
    seq = Sequence(ctx, args.replay, verbose=True)
    print(f"{fmu.identifier} sequence {args.replay} (seed {args.seed}):")
    seq.run(sequence_length(args.seed, fmu.identifier, args.replay))
    print(json.dumps(seq.result(), indent=1))
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("fmus", nargs="*", type=pathlib.Path)
    p.add_argument("--sequences", type=int, default=DEFAULT_SEQUENCES)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--batch", type=int, default=DEFAULT_BATCH)
    p.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S,
                   help="seconds after which a sequence counts as a hang")
    p.add_argument("--json", type=pathlib.Path, help="write the full summary here")
    p.add_argument("--replay", type=int, help="run this one sequence in-process, verbosely")
    # worker mode (internal)
    p.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--start", type=int, help=argparse.SUPPRESS)
    p.add_argument("--count", type=int, help=argparse.SUPPRESS)
    p.add_argument("--fmu", help=argparse.SUPPRESS)
    p.add_argument("--unzip-dir", help=argparse.SUPPRESS)
    p.add_argument("--other-fmu", help=argparse.SUPPRESS)
    p.add_argument("--other-unzip-dir", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.worker:
        return worker(args)
    if not args.fmus:
        p.error("name at least one .fmu")
    with tempfile.TemporaryDirectory(prefix="fmi_fuzz_") as tmp:
        infos = [F.unpack(path, pathlib.Path(tmp) / f"{i}_{path.stem}") for i, path in enumerate(args.fmus)]
        # The foreign FMU of each: the next one named (a state of it must be refused).
        others = [infos[(i + 1) % len(infos)] if len(infos) > 1 else None for i in range(len(infos))]
        if args.replay is not None:
            return replay(infos[0], others[0], args)
        summaries = []
        for info, other in zip(infos, others):
            summary = fuzz_fmu(info, other, args)
            print_summary(summary)
            sys.stdout.flush()
            summaries.append(summary)
        if args.json:
            args.json.write_text(json.dumps({"seed": args.seed, "sequences": args.sequences,
                                             "fmus": [s.to_json() for s in summaries]}, indent=1))
        ok = all(s.passed() for s in summaries)
        print(f"fmi_fuzz: seed {args.seed}, {args.sequences} sequences per FMU: "
              f"{'all checks passed' if ok else 'FINDINGS (see above)'}")
        return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
