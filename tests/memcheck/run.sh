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
# valgrind memcheck of the driver's cycles; $1 = kept (library loaded until exit) or unload
# (dlclosed before exit). Uses run_one's locals id, guid, dir, lib, in, out, h, panic_arg.
memcheck_one() {
    local log="$work/$id.valgrind-$1.txt" unload=() what="library kept loaded"
    if [[ "$1" == unload ]]; then
        unload=(env DRIVER_DLCLOSE=1)
        what="library dlclosed before exit"
    fi
    echo "== memcheck $id: $cycles cycles of $cycle_steps steps of $h s ($what)"
    if "${unload[@]}" valgrind --leak-check=full --errors-for-leak-kinds="$lost_kinds" \
        --show-leak-kinds="$lost_kinds" --keep-debuginfo=yes --error-exitcode=1 \
        --log-file="$log" "$driver" cycles "$lib" "$guid" "$dir/resources" "$cycles" \
        "$cycle_steps" "$h" "$in" "$out" "${panic_arg[@]}" \
        && grep -q "ERROR SUMMARY: 0 errors" "$log" \
        && ! grep -E "(definitely|indirectly|possibly) lost: [1-9]" "$log" >/dev/null; then
        echo "memcheck $id: PASS ($what)"
    else
        echo "memcheck $id: FAIL ($what)"
        sed -n -E '/(definitely|indirectly|possibly) lost in/,/^==[0-9]*== $/p' "$log" | head -60
        failures=$((failures + 1))
    fi
    grep -E "total heap usage|All heap blocks were freed|definitely lost:|indirectly lost:|possibly lost:|still reachable:|ERROR SUMMARY" \
        "$log" | sed -E "s/^==[0-9]+== +/  valgrind: /" || true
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

case "$mode" in
    memcheck | memcheck-unload)
        if ! command -v valgrind >/dev/null; then
            echo "valgrind is not installed (Debian: apt-get install valgrind)" >&2
            exit 3
        fi ;;
    growth | threads | longrun | all) ;;
    *) echo "usage: $0 memcheck|memcheck-unload|growth|threads|longrun|all [FMU...]" >&2; exit 2 ;;
esac

for fmu in "${fmus[@]}"; do
    run_one "$fmu"
done
if [[ $failures -gt 0 ]]; then
    echo "run.sh $mode: $failures checks FAILED"
    exit 1
fi
echo "run.sh $mode: all checks passed"
