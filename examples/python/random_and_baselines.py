#!/usr/bin/env python3
"""Random actions vs avg2k vs dt-opt for a few rounds, one table.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/random_and_baselines.py --rounds 3

Each row is a run written by dtec.run (metrics.csv, summary.json, run.json
under --out); the random agent is a Python callable run through the same
loop and metrics code as the built-in policies. --with DIR adds the row of
a run directory written before (dtec run, dtec.run, ddpg_torch.py) of the
same rounds and seed."""
import argparse
import json
import os
import sys

import numpy as np

import dtec

COLUMNS = ("reward", "latency_ms", "delivery_rate", "qoe", "hfqoe")


def table(rows):
    """rows: (name, summary) pairs -> the text of a Markdown table."""
    lines = ["| algorithm | " + " | ".join(COLUMNS) + " |",
             "|---|" + "---:|" * len(COLUMNS)]
    for name, s in rows:
        a = s["all_rounds"]
        lines.append(f"| {name} | " + " | ".join(f"{a[c]:.4f}" for c in COLUMNS) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="configs/paper.toml")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="out/python-examples")
    ap.add_argument("--with", dest="extra", action="append", default=[], metavar="DIR",
                    help="a run directory to add as a row (same --rounds and --seed)")
    args = ap.parse_args()
    extra = []
    for d in args.extra:
        with open(os.path.join(d, "run.json")) as f:
            spec = json.load(f)
        if (spec["rounds"], spec["seed"]) != (args.rounds, args.seed):
            sys.exit(f"{d}: a run of {spec['rounds']} rounds, seed {spec['seed']}; the table's runs "
                     f"have {args.rounds} rounds, seed {args.seed}")
        with open(os.path.join(d, "summary.json")) as f:
            extra.append((spec["algorithm"], json.load(f)))

    env = dtec.Env(args.config, rounds=1)
    rng = np.random.default_rng(args.seed)  # seeded: the random agent's run is reproducible

    def random_agent(obs):
        return env.action_space.sample(rng)

    rows = [("random", dtec.run(args.config, policy=random_agent, name="random", rounds=args.rounds,
                                seed=args.seed, out=os.path.join(args.out, "random"), force=True))]
    for name in ("avg2k", "dt-opt"):
        rows.append((name, dtec.run(args.config, policy=name, rounds=args.rounds, seed=args.seed,
                                    out=os.path.join(args.out, name), force=True)))
    rows += extra
    print(f"{args.rounds} rounds, seed {args.seed} (physical world, means over all rounds)")
    print(table(rows))


if __name__ == "__main__":
    main()
