"""Bit-equality with the C++ program: the same configuration, seed and
actions give the same numbers, to the last bit."""
import csv
import json
import subprocess

import numpy as np

import dtec


def reward_column(path):
    with open(path) as f:
        return [row["reward"] for row in csv.DictReader(f)]


def scripted_action(t, n):
    # python/tests/reference.cpp's scripted_action, in the same double arithmetic.
    return np.array([((t * 7 + i * 13) % 41) / 20.0 - 1.0 for i in range(n)]).astype(np.float32)


def test_run_avg2k_equals_cli(config, dtec_binary, tmp_path):
    py = dtec.run(config, policy="avg2k", rounds=3, seed=1, out=str(tmp_path / "py"))
    assert py["dir"] == str(tmp_path / "py")
    subprocess.run([dtec_binary, "run", "--config", config, "--algorithm", "avg2k", "--rounds", "3",
                    "--seed", "1", "--out", str(tmp_path / "cli"), "--quiet"], check=True,
                   capture_output=True)
    a, b = reward_column(tmp_path / "py" / "metrics.csv"), reward_column(tmp_path / "cli" / "metrics.csv")
    assert len(a) == 3 and a == b
    assert (tmp_path / "py" / "metrics.csv").read_text() == (tmp_path / "cli" / "metrics.csv").read_text()
    for f in ("summary.json", "run.json", "config.toml"):
        assert (tmp_path / "py" / f).exists()


def test_env_step_equals_cpp_env(config, reference_binary):
    rounds, seed = 2, 5
    out = subprocess.run([reference_binary, "steps", config, str(rounds), str(seed)], check=True,
                         capture_output=True, text=True).stdout.split("\n")
    expected = [tuple(float(x) for x in line.split()) for line in out if line]
    env = dtec.Env(config, seed=seed, rounds=rounds)
    env.reset()
    got = []
    for t in range(env.total_slots):
        _, reward, _, _, info = env.step(scripted_action(t, env.action_dim))
        assert reward == info["twin_reward"]
        got.append((reward, info["physical_reward"]))
    assert len(got) == len(expected) == rounds * env.slots_per_round
    assert got == expected


def test_callable_run_equals_cpp_run_loop(config, reference_binary, tmp_path):
    rounds, seed = 2, 4
    expected = subprocess.run([reference_binary, "metrics", config, str(rounds), str(seed)],
                              check=True, capture_output=True, text=True).stdout
    env = dtec.Env(config, seed=seed, rounds=rounds)
    env.reset()
    slot = [0]

    def scripted(obs):
        # The callable sees the env's observation; the script needs the slot.
        a = scripted_action(slot[0], env.action_dim)
        slot[0] += 1
        return a

    s = dtec.run(config, policy=scripted, rounds=rounds, seed=seed, out=str(tmp_path / "r"),
                 name="py-scripted")
    assert (tmp_path / "r" / "metrics.csv").read_text() == expected
    assert s["all_rounds"]["reward"] is not None
    assert json.loads((tmp_path / "r" / "run.json").read_text())["algorithm"] == "py-scripted"
    # And Env.step with the same actions: each round's mean physical reward.
    rewards = []
    for t in range(env.total_slots):
        rewards.append(env.step(scripted_action(t, env.action_dim))[4]["physical_reward"])
    means = []
    for r in range(rounds):
        acc = 0.0
        for x in rewards[r * env.slots_per_round:(r + 1) * env.slots_per_round]:
            acc += x
        means.append(f"{acc / env.slots_per_round:.6f}")  # metrics.csv's format
    assert means == reward_column(tmp_path / "r" / "metrics.csv")


def test_policy_step_equals_run(config, tmp_path):
    # avg2k through dtec.policy and Env.step_allocation, against dtec.run.
    s = dtec.run(config, policy="avg2k", rounds=1, seed=2, out=str(tmp_path / "r"))
    env = dtec.Env(config, seed=2, rounds=1)
    env.reset()
    p = dtec.policy("avg2k", env)
    acc = 0.0
    for _ in range(env.total_slots):
        acc += env.step_allocation(p())[4]["physical_reward"]
    with open(tmp_path / "r" / "metrics.csv") as f:
        assert next(csv.DictReader(f))["reward"] == f"{acc / env.total_slots:.6f}"
