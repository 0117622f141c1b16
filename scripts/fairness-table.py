#!/usr/bin/env python3
"""The table of docs/fairness.md from scripts/fairness-study.sh's runs: per
K and controller, the reward-maximiser (mode none) and the guarantee over
the last 100 rounds (summary.json), paired by seed, 95% CIs (Student t).
Usage: scripts/fairness-table.py OUT_DIR"""
import json
import math
import pathlib
import sys

T975 = [12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622]


def mean_ci(xs):
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, float("nan")
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, T975[n - 2] * sd / math.sqrt(n)


def fmt(xs, digits=3):
    m, ci = mean_ci(xs)
    return f"{m:.{digits}f} ± {ci:.{digits}f}"


def main():
    out = pathlib.Path(sys.argv[1])
    print("| K | controller | reward (none) | reward (guarantee) | guarantee − none | "
          "price of fairness | Jain delivered (none → guarantee) | Jain QoE (guarantee) | "
          "longest starvation, slots (none → guarantee) | starved users (none → guarantee) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for users in (8, 16):
        for alg in ("dt-opt", "fper-cddpg"):
            rows = {}
            for mode in ("none", "guarantee"):
                rows[mode] = {}
                for seed in range(1, 6):
                    f = out / f"{alg}-k{users}-{mode}-seed{seed}" / "summary.json"
                    if f.exists():
                        rows[mode][seed] = json.loads(f.read_text())["last_100_rounds"]
            seeds = sorted(set(rows["none"]) & set(rows["guarantee"]))
            if not seeds:
                continue
            none = [rows["none"][s] for s in seeds]
            fair = [rows["guarantee"][s] for s in seeds]
            diff = [f["reward"] - n["reward"] for n, f in zip(none, fair)]
            price = [100 * (n["reward"] - f["reward"]) / n["reward"] for n, f in zip(none, fair)]
            longest = lambda rs: "/".join(str(r["longest_starvation_slots"]) for r in rs)
            starved = lambda rs: "/".join(str(r["starved_users"]) for r in rs)
            def reward(rs):
                text = fmt([r["reward"] for r in rs])
                if alg != "dt-opt":  # a learner: executed, then greedy
                    text += f" (greedy {fmt([r['greedy_reward'] for r in rs])})"
                return text
            print(f"| {users} | {alg} (seeds {seeds[0]}–{seeds[-1]}) | "
                  f"{reward(none)} | {reward(fair)} | "
                  f"{fmt(diff)} | {fmt(price, 2)}% | "
                  f"{fmt([r['jain_delivered'] for r in none])} → "
                  f"{fmt([r['jain_delivered'] for r in fair])} | "
                  f"{fmt([r['jain_qoe'] for r in fair])} | "
                  f"{longest(none)} → {longest(fair)} | {starved(none)} → {starved(fair)} |")
    print("\nA learner's reward: executed, then greedy. Price of fairness: (none − guarantee) / none. "
          "Longest starvation and starved users: per seed, 1/2/3/4/5.")


if __name__ == "__main__":
    main()
