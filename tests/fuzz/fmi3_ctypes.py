"""ctypes access to an FMI 3.0 FMU's shared library, for the FMI 3.0 fuzzer (fmi3_fuzz.py).

As in ``fmi_ctypes`` (FMI 2.0), every pointer argument is ``c_void_p`` so that the fuzzer can
pass NULL or a foreign object; signatures follow the FMI 3.0 specification as written in this
project's ``include/fmi3.h``. FMI 3.0's logger is not variadic: (instanceEnvironment, status,
category, message), the message complete.
"""

from __future__ import annotations

import ctypes
import dataclasses
import math
import pathlib
import xml.etree.ElementTree as ET
from ctypes import CFUNCTYPE, c_bool, c_char_p, c_double, c_int, c_size_t, c_void_p

import fmi_ctypes  # beside this file: the fuzzers put their folder on sys.path

# fmi3Status (spec 2.2.3)
OK, WARNING, DISCARD, ERROR, FATAL = range(5)
STATUS_NAMES = ("OK", "Warning", "Discard", "Error", "Fatal")

# void logMessage(instanceEnvironment, status, category, message)
LOGGER_TYPE = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)

P = c_void_p
STATUS = c_int
VALUES = [P, P, c_size_t, P, c_size_t]  # instance, vr[], nvr, values[], nValues
ARRAY = [P, P, c_size_t]  # instance, values[], n

SIGNATURES = {
    "fmi3GetVersion": (c_char_p, []),
    "fmi3SetDebugLogging": (STATUS, [P, c_bool, c_size_t, P]),
    "fmi3InstantiateModelExchange": (P, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, P, P]),
    "fmi3InstantiateCoSimulation": (P, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool,
                                        c_bool, P, c_size_t, P, P, P]),
    "fmi3FreeInstance": (None, [P]),
    "fmi3EnterInitializationMode": (STATUS, [P, c_bool, c_double, c_double, c_bool, c_double]),
    "fmi3ExitInitializationMode": (STATUS, [P]),
    "fmi3EnterEventMode": (STATUS, [P]),
    "fmi3Terminate": (STATUS, [P]),
    "fmi3Reset": (STATUS, [P]),
    "fmi3EnterContinuousTimeMode": (STATUS, [P]),
    "fmi3EnterStepMode": (STATUS, [P]),
    "fmi3GetFloat64": (STATUS, VALUES),
    "fmi3SetFloat64": (STATUS, VALUES),
    "fmi3GetInt32": (STATUS, VALUES),
    "fmi3SetInt32": (STATUS, VALUES),
    "fmi3GetBoolean": (STATUS, VALUES),
    "fmi3SetBoolean": (STATUS, VALUES),
    "fmi3GetString": (STATUS, VALUES),
    "fmi3SetString": (STATUS, VALUES),
    "fmi3GetFMUState": (STATUS, [P, P]),
    "fmi3SetFMUState": (STATUS, [P, P]),
    "fmi3FreeFMUState": (STATUS, [P, P]),
    "fmi3SerializedFMUStateSize": (STATUS, [P, P, P]),
    "fmi3SerializeFMUState": (STATUS, [P, P, P, c_size_t]),
    "fmi3DeserializeFMUState": (STATUS, [P, P, c_size_t, P]),
    "fmi3UpdateDiscreteStates": (STATUS, [P, P, P, P, P, P, P]),
    "fmi3CompletedIntegratorStep": (STATUS, [P, c_bool, P, P]),
    "fmi3SetTime": (STATUS, [P, c_double]),
    "fmi3SetContinuousStates": (STATUS, ARRAY),
    "fmi3GetContinuousStates": (STATUS, ARRAY),
    "fmi3GetContinuousStateDerivatives": (STATUS, ARRAY),
    "fmi3GetNominalsOfContinuousStates": (STATUS, ARRAY),
    "fmi3GetEventIndicators": (STATUS, ARRAY),
    "fmi3GetNumberOfContinuousStates": (STATUS, [P, P]),
    "fmi3GetNumberOfEventIndicators": (STATUS, [P, P]),
    "fmi3DoStep": (STATUS, [P, c_double, c_double, c_bool, P, P, P, P]),
}

# The value types the fuzzer sets and gets, with their C element types.
CTYPES = {"Float64": c_double, "Int32": ctypes.c_int32, "Boolean": c_bool, "String": c_char_p}


@dataclasses.dataclass(frozen=True)
class Variable:
    name: str
    vr: int
    type: str  # Float64, Int32, Boolean, String, ...
    causality: str
    variability: str
    min: float | None
    max: float | None
    size: int  # elements (the product of the Dimension starts; 1 for a scalar)


@dataclasses.dataclass(frozen=True)
class FmuInfo:
    fmu_path: pathlib.Path
    unzip_dir: pathlib.Path
    identifier: str
    token: str
    variables: tuple[Variable, ...]
    step_size: float
    start_time: float
    stop_time: float
    log_categories: tuple[str, ...]
    co_simulation: bool
    model_exchange: bool
    state_count: int

    @property
    def library(self) -> pathlib.Path:
        return self.unzip_dir / "binaries" / "x86_64-linux" / f"{self.identifier}.so"

    @property
    def guid(self) -> str:  # the name fmi_fuzz's helpers use
        return self.token

    def of_type(self, type_: str) -> list[Variable]:
        return [v for v in self.variables if v.type == type_]


def unpack(fmu_path: pathlib.Path, into: pathlib.Path) -> FmuInfo:
    return fmi_ctypes.unpack(fmu_path, into, unpack_existing)


def unpack_existing(into: pathlib.Path, fmu_path: pathlib.Path) -> FmuInfo:
    root = ET.parse(into / "modelDescription.xml").getroot()
    cs, me = root.find("CoSimulation"), root.find("ModelExchange")
    variables = []
    for v in root.find("ModelVariables"):
        dims = [int(d.get("start", "1")) for d in v.findall("Dimension")]
        variables.append(Variable(
            name=v.get("name"), vr=int(v.get("valueReference")), type=v.tag,
            causality=v.get("causality", "local"), variability=v.get("variability", "continuous"),
            min=fmi_ctypes.number(v.get("min")), max=fmi_ctypes.number(v.get("max")),
            size=math.prod(dims)))
    experiment = root.find("DefaultExperiment")
    attrib = experiment.attrib if experiment is not None else {}
    structure = root.find("ModelStructure")
    by_vr = {v.vr: v for v in variables}
    states = sum(by_vr[int(d.get("valueReference"))].size
                 for d in structure.iter("ContinuousStateDerivative"))
    return FmuInfo(
        fmu_path=fmu_path, unzip_dir=into,
        identifier=(cs if cs is not None else me).get("modelIdentifier"),
        token=root.get("instantiationToken"), variables=tuple(variables),
        step_size=float(attrib.get("stepSize", "0.01")),
        start_time=float(attrib.get("startTime", "0.0")),
        stop_time=float(attrib.get("stopTime", "1.0")),
        log_categories=tuple(c.get("name") for c in root.iter("Category")),
        co_simulation=cs is not None, model_exchange=me is not None, state_count=states,
    )


class Library(fmi_ctypes.Library):
    """The fmi3 functions of SIGNATURES of one shared library."""

    def __init__(self, path: pathlib.Path):
        super().__init__(path, SIGNATURES)
