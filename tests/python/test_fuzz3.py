"""A short run of the FMI 3.0 call-sequence fuzzer (tests/fuzz/fmi3_fuzz.py) on every FMU of
dist/fmi3/: 300 seeded sequences each (Co-Simulation instances, and Model Exchange ones for
CiscreaAuv and FirstOrder, which declare it), no crash, no hang, every fmi3Error/fmi3Fatal logged, no
oracle violation (the refusals docs/fmi-layer.md promises, an instance that refused a call
still resets, initializes and reads); the natural path went deep; the same seed gives the
same summary. The longer run is
``python tests/fuzz/fmi3_fuzz.py --sequences 10000 --seed 1 dist/fmi3/*.fmu`` (docs/robustness.md).
"""

from __future__ import annotations

import pytest

import test_fuzz
from conftest import REPO_ROOT, fmu_path

FUZZ = REPO_ROOT / "tests" / "fuzz" / "fmi3_fuzz.py"
FMUS = ["FirstOrder", "CiscreaAuv", "SmrcController"]
MODEL_EXCHANGE = {"CiscreaAuv", "FirstOrder"}  # the FMUs whose modelDescription.xml has <ModelExchange>
# Those with a settable Float64 array (CiscreaAuv's thruster_cmd, an input of 6 elements);
# SmrcController's array (its thruster commands) is an output, FirstOrder has none.
SETTABLE_ARRAY = {"CiscreaAuv"}
WITH_ARRAY = {"CiscreaAuv", "SmrcController"}
SEQUENCES = 300
SEED = 1
# "Deep": with 300 sequences of 1..80 calls (about 12 000 calls) of which a fifth to nine
# tenths are the natural next call of an instance's state, a path that works gives far more
# than this many successes of each natural call; one that is stuck (refused instantiation,
# initialization or mode change) gives none.
DEEP = 100
SOME = 10


def fuzz(tmp_path, fmus, sequences=SEQUENCES, seed=SEED) -> dict:
    return test_fuzz.fuzz(tmp_path, fmus, sequences, seed, script=FUZZ)


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    return fuzz(tmp_path_factory.mktemp("fuzz3"), [fmu_path(f"fmi3/{n}") for n in FMUS])


def ok(s: dict, name: str) -> int:
    return s["statuses"].get(name, {}).get("OK", 0)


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
    assert s["finding_counts"].get("status_out_of_range", 0) == 0, report
    assert s["bad_format"] == 0 and s["null_strings"] == 0, report
    assert s["passed"], report
    # The natural path went deep.
    assert ok(s, "fmi3DoStep") > DEEP
    assert ok(s, "fmi3GetFloat64") > DEEP
    assert ok(s, "fmi3SetFMUState") > SOME
    assert ok(s, "fmi3DeserializeFMUState") > SOME
    assert ok(s, "fmi3Reset") > SOME
    assert s["errors_checked"] > 1000
    if name in MODEL_EXCHANGE:
        assert ok(s, "fmi3EnterContinuousTimeMode") > SOME
        assert ok(s, "fmi3UpdateDiscreteStates") > SOME
        assert ok(s, "fmi3GetContinuousStateDerivatives") > DEEP
        assert ok(s, "fmi3CompletedIntegratorStep") > DEEP
    else:
        # A Co-Simulation-only FMU refuses every Model Exchange call.
        assert ok(s, "fmi3EnterContinuousTimeMode") == 0
        assert ok(s, "fmi3GetContinuousStateDerivatives") == 0
    # Arrays: the right nValues (elements, not value references) is accepted, a wrong one never.
    if name in WITH_ARRAY:
        assert ok(s, "fmi3GetFloat64 (array, nValues right)") > SOME
    if name in SETTABLE_ARRAY:
        assert ok(s, "fmi3SetFloat64 (array, nValues right)") > SOME
    for call in ("fmi3GetFloat64", "fmi3SetFloat64"):
        wrong = s["statuses"].get(f"{call} (array, nValues wrong)", {})
        assert set(wrong) <= {"Error"}, wrong
    # An FMI 2.0 instance of the same library passed to fmi3 functions: always refused.
    handed = {k: v for k, v in s["statuses"].items() if "(FMI 2.0 instance)" in k}
    assert handed and all(set(v) == {"Error"} for v in handed.values()), handed


def test_same_seed_same_summary(tmp_path):
    auv = fmu_path("fmi3/CiscreaAuv")
    runs = []
    for label, seed in (("a", SEED), ("b", SEED), ("c", SEED + 1)):
        (tmp_path / label).mkdir()
        runs.append(fuzz(tmp_path / label, [auv], sequences=60, seed=seed))
    a, b, c = runs
    strip = lambda s: {k: v for k, v in s["fmus"][0].items() if k != "elapsed_s"}  # noqa: E731
    assert strip(a) == strip(b)
    assert strip(a)["digest"] != strip(c)["digest"]
