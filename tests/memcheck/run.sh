#!/usr/bin/env bash
# The C-driver checks of docs/robustness.md on the FMUs of dist/ (or those named):
#
#   tests/memcheck/run.sh memcheck [FMU...]  100 instantiate-initialize-simulate-free cycles of
#                                            each FMU under valgrind memcheck: 0 errors, 0 bytes
#                                            definitely, indirectly or possibly lost
#   tests/memcheck/run.sh memcheck-unload [FMU...]  the same, with the library dlclosed before
#                                            exit as an importer may do (fmpy does)
#   tests/memcheck/run.sh growth   [FMU...]  heap and RSS after 1e5 and after 1e6 steps
#   tests/memcheck/run.sh threads  [FMU...]  8 instances in 8 threads = each run alone, bit for bit
#   tests/memcheck/run.sh longrun  [FMU...]  STEPS (default 1e7) steps of 1 ms of FirstOrder:
#                                            every step accepted, final time STEPS * 1 ms +- 4 ulps
#   tests/memcheck/run.sh all      [FMU...]  memcheck, memcheck-unload, growth, threads and longrun
#   tests/memcheck/run.sh interfaces [FMU...] the other interfaces (interfaces.c): FMI 2.0 Model
#                                            Exchange, FMI 3.0 Co-Simulation and Model Exchange,
#                                            each under memcheck (kept, dlclosed) and in threads;
#                                            the FMUs of dist/ and dist/fmi3/ by default
#
# Environment: LONGRUN_STEPS (default 10000000), MEMCHECK_CYCLES (100), MEMCHECK_STEPS (100),
# GROWTH_STEPS1 / GROWTH_STEPS2 (1e5 / 1e6), THREADS (8), THREAD_STEPS (2000), WORK_DIR (a
# temporary folder by default). Needs gcc and python3; memcheck needs valgrind (Debian
# package "valgrind").
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"

mode="${1:-all}"
shift || true
if [[ $# -gt 0 ]]; then
    fmus=("$@")
elif [[ "$mode" == interfaces ]]; then
    fmus=("$repo"/dist/*.fmu "$repo"/dist/fmi3/*.fmu)
else
    fmus=("$repo"/dist/*.fmu)
fi

work="${WORK_DIR:-$(mktemp -d /tmp/fmu-memcheck.XXXXXX)}"
mkdir -p "$work"
cleanup() { [[ -n "${WORK_DIR:-}" ]] || rm -rf "$work"; }
trap cleanup EXIT

# A caught panic (FirstOrder's trigger_panic cycles) must not depend on the caller's
# environment: no backtrace capture (its symbolization caches would show as reachable memory).
export RUST_BACKTRACE=0

driver="$work/driver"
gcc -std=c11 -O2 -g -Wall -Wextra -Werror -I"$repo/include" -o "$driver" "$here/driver.c" \
    -ldl -lm -lpthread
interfaces="$work/interfaces"
gcc -std=c11 -O2 -g -Wall -Wextra -Werror -I"$repo/include" -o "$interfaces" \
    "$here/interfaces.c" -ldl -lm -lpthread

# Limits (docs/robustness.md).
cycles="${MEMCHECK_CYCLES:-100}"
cycle_steps="${MEMCHECK_STEPS:-100}"
growth1="${GROWTH_STEPS1:-100000}"
growth2="${GROWTH_STEPS2:-1000000}"
# Leak kinds that fail memcheck: every kind but "still reachable" (libstd's thread info and
# panic count, which glibc frees only at thread exit).
lost_kinds=definite,indirect,possible
max_heap_growth_b=4096      # the success path allocates nothing: any growth is a leak
max_rss_growth_kib=1024     # page-level noise of the allocator, far below a leak of 1e6 steps
threads="${THREADS:-8}"
thread_steps="${THREAD_STEPS:-2000}"
longrun_steps="${LONGRUN_STEPS:-10000000}"
longrun_h=0.001
longrun_max_ulps=4

# "ID GUID IN OUT H PANIC_VR" of an unpacked FMU (Real inputs and outputs as vr lists).
describe() {
    python3 - "$1/modelDescription.xml" <<'EOF'
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
ident = root.find("CoSimulation").get("modelIdentifier")
exp = root.find("DefaultExperiment")
h = exp.get("stepSize", "0.01") if exp is not None else "0.01"
ins, outs, panic = [], [], "-1"
for sv in root.iter("ScalarVariable"):
    typed = next(iter(sv))
    vr, causality = sv.get("valueReference"), sv.get("causality", "local")
    if typed.tag == "Real" and causality == "input":
        ins.append(vr)
    elif typed.tag == "Real" and causality == "output":
        outs.append(vr)
    elif typed.tag == "Boolean" and causality == "input" and sv.get("name") == "trigger_panic":
        panic = vr
print(ident, root.get("guid"), ",".join(ins) or "-", ",".join(outs) or "-", h, panic)
EOF
}

failures=0
# valgrind memcheck of one command: valgrind_check LOG VERDICT DETAIL LIBRARY COMMAND...
# prints "VERDICT: PASS (DETAIL)" when valgrind reports no error and nothing lost, else
# "VERDICT: FAIL (DETAIL)" with the leaks' stacks (and counts a failure); then valgrind's heap
# summary. LIBRARY is kept (loaded until exit) or unload (DRIVER_DLCLOSE=1: dlclosed before
# exit, for driver.c and interfaces.c alike).
valgrind_check() {
    local log="$1" verdict="$2" detail="$3" unload=()
    [[ "$4" == unload ]] && unload=(env DRIVER_DLCLOSE=1)
    shift 4
    if "${unload[@]}" valgrind --leak-check=full --errors-for-leak-kinds="$lost_kinds" \
        --show-leak-kinds="$lost_kinds" --keep-debuginfo=yes --error-exitcode=1 \
        --log-file="$log" "$@" \
        && grep -q "ERROR SUMMARY: 0 errors" "$log" \
        && ! grep -E "(definitely|indirectly|possibly) lost: [1-9]" "$log" >/dev/null; then
        echo "$verdict: PASS ($detail)"
    else
        echo "$verdict: FAIL ($detail)"
        sed -n -E '/(definitely|indirectly|possibly) lost in/,/^==[0-9]*== $/p' "$log" | head -60
        failures=$((failures + 1))
    fi
    grep -E "total heap usage|All heap blocks were freed|definitely lost:|indirectly lost:|possibly lost:|still reachable:|ERROR SUMMARY" \
        "$log" | sed -E "s/^==[0-9]+== +/  valgrind: /" || true
}

# valgrind memcheck of the driver's cycles; $1 = kept (library loaded until exit) or unload
# (dlclosed before exit). Uses run_one's locals id, guid, dir, lib, in, out, h, panic_arg.
memcheck_one() {
    local what="library kept loaded"
    [[ "$1" == unload ]] && what="library dlclosed before exit"
    echo "== memcheck $id: $cycles cycles of $cycle_steps steps of $h s ($what)"
    valgrind_check "$work/$id.valgrind-$1.txt" "memcheck $id" "$what" "$1" \
        "$driver" cycles "$lib" "$guid" "$dir/resources" "$cycles" "$cycle_steps" "$h" "$in" \
        "$out" "${panic_arg[@]}"
}

run_one() {
    local fmu="$1" dir id guid in out h panic lib
    dir="$work/$(basename "$fmu" .fmu)"
    rm -rf "$dir" && mkdir -p "$dir/resources"
    python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' "$fmu" "$dir"
    read -r id guid in out h panic < <(describe "$dir")
    lib="$dir/binaries/linux64/$id.so"
    local panic_arg=()
    [[ "$panic" != "-1" ]] && panic_arg=("$panic")

    if [[ "$mode" == memcheck || "$mode" == all ]]; then
        memcheck_one kept
    fi
    if [[ "$mode" == memcheck-unload || "$mode" == all ]]; then
        memcheck_one unload
    fi
    if [[ "$mode" == growth || "$mode" == all ]]; then
        echo "== growth $id: $growth1 vs $growth2 steps of $h s"
        if "$driver" growth "$lib" "$guid" "$dir/resources" "$growth1" "$growth2" "$h" "$in" \
            "$out" "$max_heap_growth_b" "$max_rss_growth_kib"; then
            echo "growth $id: PASS"
        else
            echo "growth $id: FAIL"; failures=$((failures + 1))
        fi
    fi
    if [[ "$mode" == threads || "$mode" == all ]]; then
        echo "== threads $id: $threads instances x $thread_steps steps"
        if "$driver" threads "$lib" "$guid" "$dir/resources" "$threads" "$thread_steps" "$h" \
            "$in" "$out"; then
            echo "threads $id: PASS"
        else
            echo "threads $id: FAIL"; failures=$((failures + 1))
        fi
    fi
    if [[ "$mode" == longrun || "$mode" == all ]] && [[ "$id" == FirstOrder ]]; then
        echo "== longrun $id: $longrun_steps steps of $longrun_h s"
        if "$driver" longrun "$lib" "$guid" "$dir/resources" "$longrun_steps" "$longrun_h" \
            "$longrun_max_ulps"; then
            echo "longrun $id: PASS"
        else
            echo "longrun $id: FAIL"; failures=$((failures + 1))
        fi
    fi
}

# One line "KIND ID TOKEN BINDIR IN OUT H NX" per interface of an unpacked FMU that
# interfaces.c drives (FMI 2.0 Model Exchange; FMI 3.0 Co-Simulation and Model Exchange).
describe_interfaces() {
    python3 - "$1/modelDescription.xml" <<'EOF'
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
exp = root.find("DefaultExperiment")
h = exp.get("stepSize", "0.01") if exp is not None else "0.01"
ins, outs = [], []
if root.get("fmiVersion") == "3.0":
    token, bindir = root.get("instantiationToken"), "x86_64-linux"
    variables = list(root.find("ModelVariables"))
    for v in variables:
        if v.tag != "Float64":
            continue
        count = 1
        for d in v.findall("Dimension"):
            count *= int(d.get("start"))
        entry = v.get("valueReference") + (f":{count}" if v.find("Dimension") is not None else "")
        if v.get("causality") == "input":
            ins.append(entry)
        elif v.get("causality") == "output":
            outs.append(entry)
    nx = sum(1 for v in variables if v.get("derivative") is not None)
    kinds = [("cs3", "CoSimulation", "0"), ("me3", "ModelExchange", str(nx))]
else:
    token, bindir = root.get("guid"), "linux64"
    scalars = list(root.iter("ScalarVariable"))
    for sv in scalars:
        if next(iter(sv)).tag != "Real":
            continue
        if sv.get("causality") == "input":
            ins.append(sv.get("valueReference"))
        elif sv.get("causality") == "output":
            outs.append(sv.get("valueReference"))
    nx = sum(1 for sv in scalars if next(iter(sv)).get("derivative") is not None)
    kinds = [("me2", "ModelExchange", str(nx))]
for kind, element, states in kinds:
    found = root.find(element)
    if found is not None:
        print(kind, found.get("modelIdentifier"), token, bindir, ",".join(ins) or "-",
              ",".join(outs) or "-", h, states)
EOF
}

# interfaces.c's checks of every interface of one FMU that driver.c does not drive.
run_interfaces() {
    local fmu="$1" dir name kind id token bindir in out h nx lib any=0
    name="$(basename "$(dirname "$fmu")")-$(basename "$fmu" .fmu)"
    dir="$work/$name"
    rm -rf "$dir" && mkdir -p "$dir/resources"
    python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' "$fmu" "$dir"
    while read -r kind id token bindir in out h nx; do
        any=1
        lib="$dir/binaries/$bindir/$id.so"
        for unload in kept unload; do
            echo "== interfaces memcheck $kind $id: $cycles cycles of $cycle_steps steps of $h s (library $unload)"
            valgrind_check "$work/$name.$kind.valgrind-$unload.txt" "interfaces memcheck $kind $id" \
                "library $unload" "$unload" "$interfaces" "$kind" cycles "$lib" "$token" \
                "$dir/resources" "$cycles" "$cycle_steps" "$h" "$in" "$out" "$nx"
        done
        echo "== interfaces threads $kind $id: $threads instances x $thread_steps steps"
        if "$interfaces" "$kind" threads "$lib" "$token" "$dir/resources" "$threads" \
            "$thread_steps" "$h" "$in" "$out" "$nx"; then
            echo "interfaces threads $kind $id: PASS"
        else
            echo "interfaces threads $kind $id: FAIL"; failures=$((failures + 1))
        fi
    done < <(describe_interfaces "$dir")
    if [[ $any == 0 ]]; then
        echo "== interfaces $name: none besides FMI 2.0 Co-Simulation (memcheck and threads drive that)"
    fi
}

case "$mode" in
    memcheck | memcheck-unload | interfaces)
        if ! command -v valgrind >/dev/null; then
            echo "valgrind is not installed (Debian: apt-get install valgrind)" >&2
            exit 3
        fi ;;
    growth | threads | longrun | all) ;;
    *) echo "usage: $0 memcheck|memcheck-unload|growth|threads|longrun|all|interfaces [FMU...]" >&2; exit 2 ;;
esac

for fmu in "${fmus[@]}"; do
    if [[ "$mode" == interfaces ]]; then
        run_interfaces "$fmu"
    else
        run_one "$fmu"
    fi
done
if [[ $failures -gt 0 ]]; then
    echo "run.sh $mode: $failures checks FAILED"
    exit 1
fi
echo "run.sh $mode: all checks passed"
