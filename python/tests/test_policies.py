"""The registry's policies from Python."""
import json

import numpy as np
import pytest

import dtec

SIX = {"system.users": 6, "system.user_placement": "extend_uniform"}


@pytest.mark.parametrize("name", ["avg2k", "avg", "oracle", "causal", "dt-opt"])
def test_builtin_policy_steps_the_env(config, name):
    env = dtec.Env(config, seed=1, rounds=1)
    env.reset()
    p = dtec.policy(name, env)
    assert p.name == name
    alloc = p()
    assert isinstance(alloc, dtec.Allocation) and alloc.users == env.users
    assert alloc.resolution.shape == (env.users, 3)
    assert sum(alloc.bandwidth_hz) > 0 and sum(alloc.cpu_hz) > 0
    a = p.action()
    assert a.dtype == np.float32 and env.action_space.contains(a)
    obs, reward, term, trunc, info = env.step_allocation(p())
    assert np.isfinite(reward) and info["slot"] == 0
    obs, reward, term, trunc, info = p.step()  # the policy's own step
    assert info["slot"] == 1 and env.slot == 2


def test_action_of_is_exact_on_mapped_actions(config):
    env = dtec.Env(config, rounds=1)
    env.reset()
    a = np.linspace(-0.9, 0.9, env.action_dim).astype(np.float32)
    a[3::4] = 1.0  # the largest CPU share: action_of's normal form
    a[2::4] = np.maximum(a[2::4], 0)
    a[2] = 1.0
    back = env.action_of(env.map_action(a))
    assert np.allclose(back, a, atol=1e-5)


def test_run_returns_the_summary(config, tmp_path):
    s = dtec.run(config, policy="avg", rounds=1, seed=3, out=tmp_path / "avg")
    on_disk = json.loads((tmp_path / "avg" / "summary.json").read_text())
    assert s["all_rounds"] == on_disk["all_rounds"]
    assert json.loads((tmp_path / "avg" / "run.json").read_text())["algorithm"] == "avg"
    with pytest.raises(dtec.InputError):  # the directory holds a run: force=True overwrites
        dtec.run(config, policy="avg", rounds=1, seed=3, out=tmp_path / "avg")
    dtec.run(config, policy="avg", rounds=1, seed=3, out=tmp_path / "avg", force=True)


def test_run_summary_has_the_per_user_fairness(config, tmp_path):
    s = dtec.run(config, policy="dt-opt", rounds=2, seed=1, out=tmp_path / "f", overrides=SIX)
    users = dtec.read_users(s["dir"])
    assert users["delivered_fraction"].shape == (2, 6)
    assert users["longest_starvation_slots"].dtype == np.int64
    for block in ("all_rounds", "last_100_rounds"):
        b = s[block]
        assert len(b["per_user_delivered_fraction"]) == 6 and len(b["per_user_qoe"]) == 6
        # Each user's mean over the rounds, then Jain's index of those means.
        assert np.allclose(b["per_user_delivered_fraction"], users["delivered_fraction"].mean(0))
        x = np.array(b["per_user_delivered_fraction"])
        jain = 1.0 if not x.any() else x.sum() ** 2 / (len(x) * (x ** 2).sum())
        assert abs(b["jain_delivered"] - jain) < 1e-12
        assert 0 <= b["starved_users"] <= 6
        assert b["longest_starvation_slots"] == users["longest_starvation_slots"].max()
    # The users' mean delivered fraction is the cell's delivery rate.
    assert abs(users["delivered_fraction"].mean() - s["all_rounds"]["delivery_rate"]) < 1e-6


def test_callable_policy_exception_propagates(config, tmp_path):
    def broken(obs):
        raise KeyError("agent failure")

    with pytest.raises(KeyError, match="agent failure"):
        dtec.run(config, policy=broken, rounds=1, out=tmp_path / "b", name="broken-agent")


def test_a_callable_is_released_after_its_run(config, tmp_path):
    """The run's table holds the callable for that run only, also when it fails."""
    import gc
    import weakref

    class Agent:
        def __init__(self, fail):
            self.fail = fail

        def __call__(self, obs):
            if self.fail:
                raise KeyError("agent failure")
            return np.zeros(16, np.float32)

    for fail in (False, True):
        agent = Agent(fail)
        ref = weakref.ref(agent)
        try:
            dtec.run(config, policy=agent, rounds=1, out=tmp_path / str(fail), name="held-agent")
        except KeyError:
            assert fail
        del agent
        gc.collect()
        assert ref() is None, "the package still holds the callable"


def test_callable_policy_runs_with_overrides(config, tmp_path):
    seen = []

    def agent(obs):
        seen.append(obs.shape)
        return np.zeros(24, np.float32)

    s = dtec.run(config, policy=agent, rounds=1, seed=2, out=tmp_path / "a", name="zero-agent",
                 overrides=SIX)
    assert seen[0] == (dtec.Env(config, overrides=SIX, rounds=1).state_dim,)
    assert len(seen) == 100 and s["dir"] == str(tmp_path / "a")
