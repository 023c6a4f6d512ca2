"""Makes the benchmark table from the figures of one `scripts/bench` run ($BENCH_RESULTS, one
JSON line per figure), prints it, and writes it into docs/performance.md between the
markers `<!-- bench-table:begin -->` and `<!-- bench-table:end -->`.

Usage: table.py RESULTS.jsonl [docs/performance.md]
"""

from __future__ import annotations

import datetime
import json
import os
import pathlib
import platform
import subprocess
import sys

BEGIN = "<!-- bench-table:begin -->"
END = "<!-- bench-table:end -->"
# Table order; figures without a target are informational rows.
ORDER = [
    "fmu_step_vs_native",
    "derivative",
    "plant_numpy",
    "mission_master",
    "mission_fmpy",
    "sweep_efficiency",
    "sweep_cpu_overhead",
    "mission_master_vs_native",
    "mission_fmpy_vs_master",
]


def number(value: float) -> str:
    if value >= 100:
        return f"{value:,.0f}"
    if value >= 10:
        return f"{value:.1f}"
    return f"{value:.3f}"


def target_text(target) -> tuple[str, str]:
    if not target:
        return "-", "info"
    if "at_least" in target:
        return f">= {number(target['at_least'])}", None
    return f"<= {number(target['at_most'])}", None


def row(record: dict) -> str:
    text, verdict = target_text(record.get("target"))
    figure = record["figure"]
    if verdict is None:
        target = record["target"]
        met = figure >= target["at_least"] if "at_least" in target else figure <= target["at_most"]
        verdict = "met" if met else "**missed**"
    return (
        f"| `{record['key']}` | {record['subject']}: {number(record['subject_value'])} "
        f"{record['subject_unit']} | {record['baseline']}: {number(record['baseline_value'])} "
        f"{record['baseline_unit']} | **{number(figure)} {record['figure_unit']}** | {text} | "
        f"{verdict} |"
    )


def machine() -> str:
    cpu = platform.processor() or "unknown CPU"
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=True
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown"
    today = datetime.date.today().isoformat()
    return f"Run of {today} on {cpu}, {os.cpu_count()} cores (commit {commit}, working tree as built)."


def table(records: dict) -> str:
    lines = [
        machine(),
        "",
        "| figure | subject | baseline | figure | target | |",
        "|---|---|---|---|---|---|",
    ]
    for key in ORDER:
        if key in records:
            lines.append(row(records[key]))
    for key, record in records.items():
        if key not in ORDER:
            lines.append(row(record))
    return "\n".join(lines) + "\n"


def main() -> int:
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    records = {}
    with open(sys.argv[1], encoding="utf-8") as results:
        for line in results:
            if line.strip():
                record = json.loads(line)
                records[record["key"]] = record
    text = table(records)
    print(text)
    if len(sys.argv) > 2:
        doc = pathlib.Path(sys.argv[2])
        old = doc.read_text(encoding="utf-8") if doc.exists() else f"{BEGIN}\n{END}\n"
        if BEGIN not in old or END not in old:
            old = old.rstrip("\n") + f"\n\n{BEGIN}\n{END}\n"
        head, rest = old.split(BEGIN, 1)
        _, tail = rest.split(END, 1)
        doc.write_text(f"{head}{BEGIN}\n{text}{END}{tail}", encoding="utf-8")
        print(f"wrote the table into {doc}")
    missed = [
        k for k, r in records.items()
        if r.get("target") and row(r).endswith("**missed** |")
    ]
    if missed:
        print("targets missed: " + ", ".join(missed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
