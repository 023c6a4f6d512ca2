"""The closed loop in libcosim (OSP) against the Rust master (`cosim run`), and the OSP files.

libcosim's fixed-step algorithm (fixed_step_algorithm.cpp, slave_simulator.cpp of libcosim;
docs/interop.md) steps every FMU from the inputs transferred at the end of the previous step
(set inputs, fmi2DoStep, get outputs, for all FMUs in parallel; then all outputs are copied
to the connected inputs): the Jacobi scheme of `cosim run --jacobi`. So libcosim must agree
with `cosim run --jacobi` to rounding (here: exactly), and differ from the default
Gauss-Seidel run by the effect of a one-step delay of the commands.

Needs dist/ (scripts/dist), the `cosim` binary (built with cargo if not found; $COSIM_BIN
names one) and libcosimpy (requirements-test.txt); a missing one fails the test. The connected
signals are read from the FMUs (conftest.signals()).
"""

from __future__ import annotations

import csv
import math
import os
import pathlib
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import CONTROLLER, PLANT, REPO_ROOT, fmu_path, signals

OSP = REPO_ROOT / "osp"
EXAMPLES = REPO_ROOT / "examples"

MD_NS = "https://open-simulation-platform.com/OspModelDescription/1.0.0"
SS_NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
# OSP-IS (OspModelDescription-1.0.0.xsd): the group elements used here in the order of the
# schema's VariableGroupsType sequence, and at most 3 variables in a physical group.
OSP_IS_ORDER = [
    "Generic", "Force", "Torque", "Voltage", "Pressure", "LinearVelocity",
    "AngularVelocity", "Current", "VolumeFlowRate", "LinearDisplacement",
    "AngularDisplacement",
]
PHYSICAL_GROUP_MAX = 3

# The benchmark mission (docs/smrc.md): the paper's path with tight curves at e_max = 0.25 m and nominal speed 1 m/s, SMRC on, 60 s at the plant's 0.01 s step.
MISSION = {"path": "benchmark", "e_max": "0.25", "speed_nominal": "1.0", "smrc_enabled": "true"}
STEP_S = 0.01
STOP_S = 60.0
# The benchmark path ends at (0, 7, 0) m (docs/smrc.md, "benchmark").
PATH_END_M = (0.0, 7.0, 0.0)
E_MAX_M = 0.25
# Agreement of two runs of the same algorithm on the same FMUs: rounding only.
SAME_ALGORITHM_M = 1e-9


def cosim_binary() -> pathlib.Path:
    """$COSIM_BIN, else the newest built `cosim` in the cargo target dir, else build it."""
    if os.environ.get("COSIM_BIN"):
        return pathlib.Path(os.environ["COSIM_BIN"])
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR") or REPO_ROOT / "target")
    built = [p for p in (target / "release/cosim", target / "debug/cosim") if p.is_file()]
    if not built:
        subprocess.run(
            ["cargo", "build", "--quiet", "-p", "cosim-master", "--bin", "cosim"],
            cwd=REPO_ROOT,
            check=True,
        )
        built = [target / "debug/cosim"]
    return max(built, key=lambda p: p.stat().st_mtime)


@pytest.fixture(scope="module")
def cosim():
    return cosim_binary()


@pytest.fixture(scope="module")
def fmus():
    return {m: fmu_path(m) for m in (PLANT, CONTROLLER)}


def run_cosim(cosim, fmus, out, *extra, stop=STOP_S, step=STEP_S):
    subprocess.run(
        [str(cosim), "run", "--plant", str(fmus[PLANT]), "--controller", str(fmus[CONTROLLER]),
         "--step", repr(step), "--stop", repr(stop), "--out", str(out), *extra],
        check=True, capture_output=True,
    )
    return out


def run_example(script, *args):
    subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)], check=True,
                   capture_output=True)


def positions(path) -> dict[float, tuple]:
    with open(path, newline="") as handle:
        return {
            round(float(r["time"]), 9): (float(r["plant.x"]), float(r["plant.y"]), float(r["plant.z"]))
            for r in csv.DictReader(handle)
        }


def max_difference(a, b, until=math.inf) -> float:
    pa, pb = positions(a), positions(b)
    common = [t for t in pa.keys() & pb.keys() if t <= until]
    assert len(common) > 0
    return max(math.dist(pa[t], pb[t]) for t in common)


@pytest.fixture(scope="module")
def osp_case(fmus, tmp_path_factory):
    """A folder with the FMUs and the OSP files of osp/ beside them (as dist/ holds them)."""
    folder = tmp_path_factory.mktemp("osp")
    for path in fmus.values():
        shutil.copy(path, folder)
    for path in OSP.glob("*.xml"):
        shutil.copy(path, folder)
    return folder


@pytest.fixture(scope="module")
def jacobi_csv(cosim, fmus, tmp_path_factory):
    return run_cosim(cosim, fmus, tmp_path_factory.mktemp("rust") / "jacobi.csv", "--jacobi")


@pytest.fixture(scope="module")
def gauss_seidel_csv(cosim, fmus, tmp_path_factory):
    return run_cosim(cosim, fmus, tmp_path_factory.mktemp("rust") / "gs.csv")


def libcosimpy():
    try:
        import libcosimpy
    except ImportError as error:
        pytest.fail(f"libcosimpy cannot be imported ({error}): it is pinned in "
                    "requirements-test.txt, which scripts/test installs into .venv")
    return libcosimpy


# --- the OSP files --------------------------------------------------------------------------


def test_osp_files_are_generated_from_the_committed_descriptions():
    result = subprocess.run([sys.executable, str(REPO_ROOT / "scripts/osp"), "--check"],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def md_variables(model):
    root = ET.parse(REPO_ROOT / "modelDescription" / f"{model}.xml").getroot()
    declared = {t.get("name"): t[0].get("unit") for t in root.iter("SimpleType")}
    return {
        sv.get("name"): (sv.get("causality"), sv[0].get("unit") or declared.get(sv[0].get("declaredType")))
        for sv in root.iter("ScalarVariable")
    }


def osp_groups(model):
    """{group name: (element, [(ref, unit)])}, nested groups included; checks OSP-IS rules."""
    root = ET.parse(OSP / f"{model}_OspModelDescription.xml").getroot()
    assert root.tag == f"{{{MD_NS}}}OspModelDescription" and root.get("version") == "1.0"
    (container,) = list(root)
    assert container.tag == f"{{{MD_NS}}}VariableGroups"
    order = [OSP_IS_ORDER.index(g.tag.split("}")[1]) for g in container]
    assert order == sorted(order), "groups out of the OSP-IS schema's order"
    groups = {}

    def visit(node):
        element = node.tag.split("}")[1]
        variables = [(v.get("ref"), v.get("unit")) for v in node if v.tag.endswith("}Variable")]
        if element != "Generic":
            assert 1 <= len(variables) <= PHYSICAL_GROUP_MAX, node.get("name")
        assert node.get("name") not in groups, "group names must be unique"
        groups[node.get("name")] = (element, variables)
        for child in node:
            if not child.tag.endswith("}Variable"):
                visit(child)

    for node in container:
        visit(node)
    return groups


@pytest.mark.parametrize("model", [PLANT, CONTROLLER])
def test_osp_model_description_refers_to_real_variables(model):
    variables = md_variables(model)
    for name, (_, members) in osp_groups(model).items():
        causalities = set()
        for ref, unit in members:
            assert ref in variables, f"{model}: group {name} refers to unknown {ref}"
            causality, md_unit = variables[ref]
            assert unit == md_unit, f"{model}.{ref}: unit {unit} != {md_unit}"
            causalities.add(causality)
        assert len(causalities) <= 1, f"{model}: group {name} mixes causalities"


def test_osp_groups_are_the_fmu_contract():
    plant, controller = osp_groups(PLANT), osp_groups(CONTROLLER)
    measurements, commands = list(signals().measurements), list(signals().commands)
    expected = {
        "position": ("LinearDisplacement", measurements[0:3]),
        "orientation": ("AngularDisplacement", measurements[3:6]),
        "linear_velocity": ("LinearVelocity", measurements[6:9]),
        "angular_velocity": ("AngularVelocity", measurements[9:12]),
        "thruster_commands": ("Generic", commands),
    }
    for groups in (plant, controller):
        for name, (element, refs) in expected.items():
            assert groups[name][0] == element
            assert [r for r, _ in groups[name][1]] == refs
    # The plant's other outputs, the thrusts: one Force group each, thrust_1 .. thrust_6.
    thrust_names = signals().plant_other_outputs
    thrusts = [plant[f"thrust_{i}"] for i in range(1, len(thrust_names) + 1)]
    assert [(e, [r for r, _ in v]) for e, v in thrusts] == [
        ("Force", [name]) for name in thrust_names
    ]
    assert all(unit == "N" for _, v in thrusts for _, unit in v)


def test_system_structure_is_the_benchmark_closed_loop():
    ns = {"osp": SS_NS}
    root = ET.parse(OSP / "OspSystemStructure.xml").getroot()
    assert root.tag == f"{{{SS_NS}}}OspSystemStructure" and root.get("version") == "0.1"
    plant_md = ET.parse(REPO_ROOT / "modelDescription" / f"{PLANT}.xml").getroot()
    step = float(plant_md.find("DefaultExperiment").get("stepSize"))
    assert step == STEP_S
    assert float(root.findtext("osp:BaseStepSize", namespaces=ns)) == STEP_S
    assert float(root.findtext("osp:EndTime", namespaces=ns)) == STOP_S
    simulators = {s.get("name"): s for s in root.iterfind("osp:Simulators/osp:Simulator", ns)}
    assert {n: s.get("source") for n, s in simulators.items()} == {
        "plant": f"{PLANT}.fmu", "controller": f"{CONTROLLER}.fmu"}
    assert all(float(s.get("stepSize")) == STEP_S for s in simulators.values())
    values = {
        iv.get("variable"): iv[0].get("value")
        for iv in simulators["controller"].iterfind("osp:InitialValues/osp:InitialValue", ns)
    }
    assert values["path"] == MISSION["path"]
    assert values["smrc_enabled"] == MISSION["smrc_enabled"]
    for name in ("e_max", "speed_nominal"):
        assert float(values[name]) == float(MISSION[name]), name
    # Expand the group connections through the model descriptions: 18 same-named pairs.
    groups = {"plant": osp_groups(PLANT), "controller": osp_groups(CONTROLLER)}
    pairs = set()
    for connection in root.iterfind("osp:Connections/osp:VariableGroupConnection", ns):
        a, b = [(g.get("simulator"), g.get("name")) for g in connection]
        refs_a = [r for r, _ in groups[a[0]][a[1]][1]]
        refs_b = [r for r, _ in groups[b[0]][b[1]][1]]
        assert len(refs_a) == len(refs_b)
        pairs |= {(a[0], ra, b[0], rb) for ra, rb in zip(refs_a, refs_b)}
    assert pairs == {("plant", n, "controller", n) for n in signals().measurements} | {
        ("controller", n, "plant", n) for n in signals().commands}


# --- libcosim against the Rust master -------------------------------------------------------


def test_libcosim_needs_the_osp_model_descriptions(fmus, tmp_path):
    """The group connections are resolved through <ModelName>_OspModelDescription.xml: without
    them libcosim refuses the system (so the files are really read)."""
    libcosimpy()
    from libcosimpy.CosimExecution import CosimExecution
    for path in fmus.values():
        shutil.copy(path, tmp_path)
    shutil.copy(OSP / "OspSystemStructure.xml", tmp_path)
    with pytest.raises(AssertionError):
        CosimExecution.from_osp_config_file(str(tmp_path / "OspSystemStructure.xml"))


@pytest.fixture(scope="module")
def libcosim_osp_csv(osp_case):
    libcosimpy()
    out = osp_case / "libcosim.csv"
    run_example("libcosim_closed_loop.py", "--osp", osp_case / "OspSystemStructure.xml", "--out", out)
    return out


def test_libcosim_from_osp_files_matches_the_jacobi_master(libcosim_osp_csv, jacobi_csv):
    assert max_difference(libcosim_osp_csv, jacobi_csv) <= SAME_ALGORITHM_M
    final = positions(libcosim_osp_csv)[round(STOP_S, 9)]
    assert math.dist(final, PATH_END_M) <= E_MAX_M, "the vehicle reached the path's end"
    assert len(positions(libcosim_osp_csv)) == round(STOP_S / STEP_S)


def test_libcosim_from_osp_files_keeps_the_bound(libcosim_osp_csv):
    """libcosim is Jacobi (each command one step late); SMRC keeps the error bound all the
    same with the shipped OSP files at their 0.01 s step (docs/interop.md)."""
    with open(libcosim_osp_csv, newline="") as handle:
        errors = [float(r["controller.tracking_error"]) for r in csv.DictReader(handle)]
    assert len(errors) == round(STOP_S / STEP_S)
    print(f"libcosim, shipped OSP files: max tracking error {max(errors):.4f} m "
          f"(e_max {E_MAX_M} m)")
    assert max(errors) <= E_MAX_M


def test_libcosim_built_in_code_matches_the_jacobi_master(fmus, jacobi_csv, tmp_path):
    libcosimpy()
    out = tmp_path / "libcosim.csv"
    run_example("libcosim_closed_loop.py", "--fmus", fmus[PLANT].parent, "--step", STEP_S,
                "--stop", STOP_S, "--out", out)
    assert max_difference(out, jacobi_csv) <= SAME_ALGORITHM_M


def test_libcosim_is_not_gauss_seidel(libcosim_osp_csv, gauss_seidel_csv):
    """The default `cosim run` (controller, then plant from the new command) differs: the
    plant sees each new command one step (0.01 s) later in libcosim."""
    assert max_difference(libcosim_osp_csv, gauss_seidel_csv) > 1e-3


# The first leg of the benchmark (6 m north): before the first corner, where the two runs'
# SMRC decisions part (a sample's constraint, switched in one run and not in the other) and
# the gap stops scaling with h (at 10 s: 0.050 m at h = 0.01 s, 0.036 m at 0.0025 s).
FIRST_SECONDS = 5.0


def test_the_jacobi_gauss_seidel_gap_is_the_one_step_delay(cosim, fmus, tmp_path):
    """The gap between the two schedules comes from the command's delay by one step h: it
    shrinks with h (the controller's 0.1 s sampling is unchanged), at least halving when h is
    quartered (a delay of h is a first-order effect: about a quarter), over the first leg."""
    gaps = {}
    for step in (0.01, 0.0025):
        gs = run_cosim(cosim, fmus, tmp_path / f"gs_{step}.csv", stop=FIRST_SECONDS, step=step)
        jac = run_cosim(cosim, fmus, tmp_path / f"j_{step}.csv", "--jacobi",
                        stop=FIRST_SECONDS, step=step)
        gaps[step] = max_difference(gs, jac)
    assert 0 < gaps[0.0025] <= gaps[0.01] / 2, gaps
