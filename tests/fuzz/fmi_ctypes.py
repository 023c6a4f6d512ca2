"""ctypes access to an FMI 2.0 Co-Simulation FMU's shared library, for the fuzzer.

Every pointer argument is declared ``c_void_p`` so that the fuzzer can pass NULL, a
misaligned address or a foreign object where a careless caller would; strings are
``c_char_p`` (``None`` is NULL). Signatures follow the FMI 2.0 specification, sections 2.1.4
to 2.1.9 and 4.2, as written in this project's ``include/fmi2.h``.

The logger callback is C-variadic (spec 2.1.5). On x86-64 System V (our only platform,
``binaries/linux64``) variadic pointer arguments travel in the same registers as fixed ones,
so a callback declared with six fixed arguments receives the format string and its first
variadic argument. ``fmi-export`` always calls it with the format ``"%s"`` and the message as
that argument (``crates/fmi-export/src/logging.rs``); the receiver reads the argument only
when the format is exactly ``"%s"`` and counts any other format as a finding.
"""

from __future__ import annotations

import ctypes
import dataclasses
import pathlib
import xml.etree.ElementTree as ET
import zipfile
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)

# fmi2Status (spec 2.1.3)
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")
# fmi2Type
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
# fmi2StatusKind
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

# void logger(env, instanceName, status, category, format, <first vararg>)
LOGGER_TYPE = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_void_p)


class CallbackFunctions(Structure):
    """fmi2CallbackFunctions (spec 2.1.5); every member a raw pointer so any may be NULL."""

    _fields_ = [
        ("logger", c_void_p),
        ("allocateMemory", c_void_p),
        ("freeMemory", c_void_p),
        ("stepFinished", c_void_p),
        ("componentEnvironment", c_void_p),
    ]


P = c_void_p  # any pointer argument
STATUS = c_int

# name: (restype, argtypes)
SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (STATUS, [P, c_int, c_size_t, P]),
    "fmi2Instantiate": (P, [c_char_p, c_uint, c_char_p, c_char_p, P, c_int, c_int]),
    "fmi2FreeInstance": (None, [P]),
    "fmi2SetupExperiment": (STATUS, [P, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (STATUS, [P]),
    "fmi2ExitInitializationMode": (STATUS, [P]),
    "fmi2Terminate": (STATUS, [P]),
    "fmi2Reset": (STATUS, [P]),
    "fmi2GetReal": (STATUS, [P, P, c_size_t, P]),
    "fmi2GetInteger": (STATUS, [P, P, c_size_t, P]),
    "fmi2GetBoolean": (STATUS, [P, P, c_size_t, P]),
    "fmi2GetString": (STATUS, [P, P, c_size_t, P]),
    "fmi2SetReal": (STATUS, [P, P, c_size_t, P]),
    "fmi2SetInteger": (STATUS, [P, P, c_size_t, P]),
    "fmi2SetBoolean": (STATUS, [P, P, c_size_t, P]),
    "fmi2SetString": (STATUS, [P, P, c_size_t, P]),
    "fmi2GetFMUstate": (STATUS, [P, P]),
    "fmi2SetFMUstate": (STATUS, [P, P]),
    "fmi2FreeFMUstate": (STATUS, [P, P]),
    "fmi2SerializedFMUstateSize": (STATUS, [P, P, P]),
    "fmi2SerializeFMUstate": (STATUS, [P, P, P, c_size_t]),
    "fmi2DeSerializeFMUstate": (STATUS, [P, P, c_size_t, P]),
    "fmi2GetDirectionalDerivative": (STATUS, [P, P, c_size_t, P, c_size_t, P, P]),
    "fmi2SetRealInputDerivatives": (STATUS, [P, P, c_size_t, P, P]),
    "fmi2GetRealOutputDerivatives": (STATUS, [P, P, c_size_t, P, P]),
    "fmi2DoStep": (STATUS, [P, c_double, c_double, c_int]),
    "fmi2CancelStep": (STATUS, [P]),
    "fmi2GetStatus": (STATUS, [P, c_uint, P]),
    "fmi2GetRealStatus": (STATUS, [P, c_uint, P]),
    "fmi2GetIntegerStatus": (STATUS, [P, c_uint, P]),
    "fmi2GetBooleanStatus": (STATUS, [P, c_uint, P]),
    "fmi2GetStringStatus": (STATUS, [P, c_uint, P]),
    # Model Exchange (spec 3.2), for FMUs that declare it.
    "fmi2EnterEventMode": (STATUS, [P]),
    "fmi2NewDiscreteStates": (STATUS, [P, P]),
    "fmi2EnterContinuousTimeMode": (STATUS, [P]),
    "fmi2CompletedIntegratorStep": (STATUS, [P, c_int, P, P]),
    "fmi2SetTime": (STATUS, [P, c_double]),
    "fmi2SetContinuousStates": (STATUS, [P, P, c_size_t]),
    "fmi2GetEventIndicators": (STATUS, [P, P, c_size_t]),
    "fmi2GetContinuousStates": (STATUS, [P, P, c_size_t]),
    "fmi2GetDerivatives": (STATUS, [P, P, c_size_t]),
    "fmi2GetNominalsOfContinuousStates": (STATUS, [P, P, c_size_t]),
}


@dataclasses.dataclass(frozen=True)
class Variable:
    name: str
    vr: int
    type: str  # Real, Integer, Boolean, String
    causality: str
    variability: str
    min: float | None
    max: float | None


@dataclasses.dataclass(frozen=True)
class FmuInfo:
    """What the fuzzer needs of an unpacked FMU."""

    fmu_path: pathlib.Path
    unzip_dir: pathlib.Path
    identifier: str
    guid: str
    variables: tuple[Variable, ...]
    step_size: float
    start_time: float
    stop_time: float
    log_categories: tuple[str, ...]
    # Whether the FMU is Model Exchange too (docs/model-exchange.md), and its state count.
    model_exchange: bool = False
    state_count: int = 0

    @property
    def library(self) -> pathlib.Path:
        return self.unzip_dir / "binaries" / "linux64" / f"{self.identifier}.so"

    def of_type(self, type_: str) -> list[Variable]:
        return [v for v in self.variables if v.type == type_]


def number(text: str | None) -> float | None:
    return None if text is None else float(text)


def unpack(fmu_path: pathlib.Path, into: pathlib.Path, read=None):
    """Unzips ``fmu_path`` into ``into`` and reads its modelDescription.xml with ``read``
    (``unpack_existing``: FMI 2.0; fmi3_ctypes passes its own)."""
    with zipfile.ZipFile(fmu_path) as archive:
        archive.extractall(into)
    return (read or unpack_existing)(into, fmu_path)


def unpack_existing(into: pathlib.Path, fmu_path: pathlib.Path) -> FmuInfo:
    """The FmuInfo of an FMU already unzipped into ``into``."""
    root = ET.parse(into / "modelDescription.xml").getroot()
    co_simulation = root.find("CoSimulation")
    if co_simulation is None:
        raise ValueError(f"{fmu_path} is not a Co-Simulation FMU")
    variables = []
    for sv in root.iter("ScalarVariable"):
        typed = next(iter(sv))
        variables.append(
            Variable(
                name=sv.get("name"),
                vr=int(sv.get("valueReference")),
                type=typed.tag,
                causality=sv.get("causality", "local"),
                variability=sv.get("variability", "continuous"),
                min=number(typed.get("min")),
                max=number(typed.get("max")),
            )
        )
    experiment = root.find("DefaultExperiment")
    attrib = experiment.attrib if experiment is not None else {}
    return FmuInfo(
        fmu_path=fmu_path,
        unzip_dir=into,
        identifier=co_simulation.get("modelIdentifier"),
        guid=root.get("guid"),
        variables=tuple(variables),
        step_size=float(attrib.get("stepSize", "0.01")),
        start_time=float(attrib.get("startTime", "0.0")),
        stop_time=float(attrib.get("stopTime", "1.0")),
        log_categories=tuple(c.get("name") for c in root.iter("Category")),
        model_exchange=root.find("ModelExchange") is not None,
        state_count=sum(1 for r in root.iter("Real") if r.get("derivative") is not None),
    )


class Library:
    """The functions of one FMU's shared library, typed as in ``signatures`` (SIGNATURES: the
    34 of FMI 2.0)."""

    def __init__(self, path: pathlib.Path, signatures=None):
        # RTLD_LOCAL (the default): two FMUs in one process do not see each other's symbols.
        self.dll = ctypes.CDLL(str(path))
        self.functions = {}
        for name, (restype, argtypes) in (signatures or SIGNATURES).items():
            function = getattr(self.dll, name)
            function.restype = restype
            function.argtypes = argtypes
            self.functions[name] = function

    def __getitem__(self, name: str):
        return self.functions[name]


def libc_function(name: str) -> int:
    """The address of a libc function (for the memory callbacks)."""
    libc = ctypes.CDLL(None)
    return ctypes.cast(getattr(libc, name), c_void_p).value


__all__ = [
    "CallbackFunctions",
    "FmuInfo",
    "LOGGER_TYPE",
    "Library",
    "POINTER",
    "STATUS_NAMES",
    "unpack",
    "unpack_existing",
]
