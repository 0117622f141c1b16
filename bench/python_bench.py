#!/usr/bin/env python3
"""The Python module's overhead (docs/performance.md, "Python"): the C++
DtecEnv::step rate (a bare C++ loop inside the module, no Python between
steps), one Env.step from Python, and VectorEnv(64) with random actions,
all in this process on the paper's configuration (K = 4).

  PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--quick]

Each figure is the best of --repeats timings (the machine may be shared).
Random actions are drawn beforehand (seeded), so the figures are the
environment's, not NumPy's generator's."""
import argparse
import time

import numpy as np

import dtec


def best(repeats, fn):
    return min(fn() for _ in range(repeats))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", default="configs/paper.toml")
    ap.add_argument("--steps", type=int, default=100000, help="single-env steps per timing")
    ap.add_argument("--vector-calls", type=int, default=1000, help="VectorEnv(64) steps per timing")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="a tenth of the steps")
    args = ap.parse_args()
    if args.quick:
        args.steps //= 10
        args.vector_calls //= 10

    rng = np.random.default_rng(1)
    rounds = args.steps // 100 + 1
    env = dtec.Env(args.config, seed=1, rounds=rounds)
    actions = rng.uniform(-1, 1, (64, env.action_dim)).astype(np.float32)

    def cpp():
        env.reset(seed=1)
        return env._time_cpp_steps(args.steps, actions[0])

    def single():
        env.reset(seed=1)
        step = env.step
        t0 = time.perf_counter()
        for i in range(args.steps):
            step(actions[i & 63])
        return (time.perf_counter() - t0) / args.steps

    n = 64
    venv = dtec.VectorEnv(n, args.config, rounds=args.vector_calls // 100 + 1)
    batches = rng.uniform(-1, 1, (8, n, venv.action_dim)).astype(np.float32)

    def vector():
        venv.reset(seed=1)
        step = venv.step
        t0 = time.perf_counter()
        for i in range(args.vector_calls):
            step(batches[i & 7])
        return (time.perf_counter() - t0) / (args.vector_calls * n)

    cpp_s = best(args.repeats, cpp)
    single_s = best(args.repeats, single)
    vector_s = best(args.repeats, vector)
    print(f"python bench: {args.config}, K = {env.users}, best of {args.repeats}")
    print(f"  C++ DtecEnv::step (loop in C++)   {cpp_s * 1e6:8.2f} us/step  {1 / cpp_s:10.0f} steps/s")
    print(f"  Env.step from Python              {single_s * 1e6:8.2f} us/step  "
          f"overhead {(single_s - cpp_s) * 1e6:+.2f} us (target <= +3 us)")
    print(f"  VectorEnv(64).step, per env step  {vector_s * 1e6:8.2f} us/step  {1 / vector_s:10.0f} steps/s "
          f"= {cpp_s / vector_s * 100:.0f}% of C++ (target >= 70%)")


if __name__ == "__main__":
    main()
