#!/usr/bin/env python3
"""Interleaved A/B of two dtec-bench binaries: runs A, B, A, B, ... `rounds`
times on the benchmarks `filter` selects and prints, per benchmark, each
binary's median time over the rounds and the median of the per-round B/A
ratios (what a code change costs, robust to the machine's drift).

  scripts/bench-ab.py OLD/dtec-bench NEW/dtec-bench 'REGEX' [ROUNDS]
"""
import json
import statistics
import subprocess
import sys


def run(binary, regex):
    out = subprocess.run([binary, f"--benchmark_filter={regex}", "--benchmark_format=json",
                          "--benchmark_min_time=0.3"],
                         check=True, capture_output=True, text=True).stdout
    rows = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    return {b["name"]: (b["real_time"], b["time_unit"]) for b in rows}


def main():
    a_bin, b_bin, regex = sys.argv[1:4]
    rounds = int(sys.argv[4]) if len(sys.argv) > 4 else 5
    a_times, b_times, ratios, units = {}, {}, {}, {}
    for _ in range(rounds):
        a = run(a_bin, regex)
        b = run(b_bin, regex)
        for name, (t, unit) in a.items():
            if name not in b or b[name][1] != unit:
                continue
            units[name] = unit
            a_times.setdefault(name, []).append(t)
            b_times.setdefault(name, []).append(b[name][0])
            ratios.setdefault(name, []).append(b[name][0] / t)
    print("| benchmark | A median | B median | B/A median (min-max) |")
    print("|---|---|---|---|")
    for name in a_times:
        r, u = ratios[name], units[name]
        print(f"| {name} | {statistics.median(a_times[name]):.4g} {u} | "
              f"{statistics.median(b_times[name]):.4g} {u} | "
              f"{statistics.median(r):.3f} ({min(r):.3f}-{max(r):.3f}) |")


if __name__ == "__main__":
    main()
