"""Env: observations, info, truncation, episodes and the spaces."""
import numpy as np
import pytest

import dtec


def test_reset_and_step_shapes(config):
    env = dtec.Env(config, seed=1, rounds=1)
    obs, info = env.reset()
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert info["slot"] == 0 and info["seed"] == 1
    k = env.users
    assert env.action_space.shape == (4 * k,)
    obs, reward, terminated, truncated, info = env.step(np.zeros(4 * k, np.float32))
    assert obs.dtype == np.float32 and obs.shape == (env.state_dim,)
    assert isinstance(reward, float) and reward == info["twin_reward"]
    assert terminated is False and truncated is False
    for key in ("delivered", "latency_s", "qoe", "twin_delivered", "twin_latency_s", "twin_qoe"):
        assert isinstance(info[key], np.ndarray) and info[key].shape == (k,)
    assert info["delivered"].dtype == np.bool_
    for key in ("physical_reward", "physical_hfqoe", "twin_hfqoe"):
        assert isinstance(info[key], float)
    assert info["slot"] == 0 and info["round"] == 0 and info["episode_end"] is False


def test_truncation_at_round_ends_and_episode_end(config):
    env = dtec.Env(config, seed=3, rounds=2)
    env.reset()
    per_round = env.slots_per_round
    a = np.zeros(env.action_dim, np.float32)
    truncs, ends = [], []
    for _ in range(2 * per_round):
        _, _, term, trunc, info = env.step(a)
        assert not term
        truncs.append(trunc)
        ends.append(info["episode_end"])
    assert [i for i, t in enumerate(truncs) if t] == [per_round - 1, 2 * per_round - 1]
    assert [i for i, e in enumerate(ends) if e] == [2 * per_round - 1]
    with pytest.raises(IndexError, match="the episode ended at slot"):
        env.step(a)
    obs, info = env.reset()  # no seed after an episode: the next one
    assert info["seed"] == 4 and env.slot == 0


def test_same_seed_same_episode(config):
    def episode(seed):
        env = dtec.Env(config, seed=seed, rounds=1)
        obs, _ = env.reset()
        rng = np.random.default_rng(5)
        out = [obs]
        for _ in range(20):
            o, r, *_ = env.step(env.action_space.sample(rng))
            out.append(o)
            out.append(np.float32(r))
        return np.concatenate([np.atleast_1d(x) for x in out])

    assert np.array_equal(episode(2), episode(2))
    assert not np.array_equal(episode(2), episode(9))


def test_reset_with_seed_equals_constructor_seed(config):
    a = dtec.Env(config, seed=7, rounds=1)
    b = dtec.Env(config, seed=1, rounds=1)
    oa, _ = a.reset()
    ob, _ = b.reset(seed=7)
    assert np.array_equal(oa, ob)
    act = np.full(a.action_dim, 0.25, np.float32)
    assert a.step(act)[1] == b.step(act)[1]


def test_float64_actions_are_rounded_to_float32(config):
    a = dtec.Env(config, seed=1, rounds=1)
    b = dtec.Env(config, seed=1, rounds=1)
    a.reset()
    b.reset()
    x = np.linspace(-1.3, 1.3, a.action_dim)
    assert a.step(x)[1] == b.step(x.astype(np.float32))[1]


def test_overrides_dict_and_list(config):
    e1 = dtec.Env(config, overrides={"system.users": 6, "system.user_placement": "extend_uniform"},
                  rounds=1)
    e2 = dtec.Env(config, overrides=["system.users=6", "system.user_placement=extend_uniform"],
                  rounds=1)
    e3 = dtec.Env(config, overrides=[{"system.users": 6}, "system.user_placement=extend_uniform"],
                  rounds=1)
    assert e1.users == e2.users == e3.users == 6 and e1.action_space.shape == (24,)
    assert e1.config_toml == e2.config_toml == e3.config_toml
    assert np.array_equal(e1.reset()[0], e2.reset()[0])


def test_action_space():
    env_space = dtec.Box(-1.0, 1.0, (8,), seed=3)
    x = env_space.sample()
    assert x.dtype == np.float32 and x.shape == (8,) and env_space.contains(x)
    env_space.seed(3)
    assert np.array_equal(env_space.sample(), x)
    assert np.array_equal(env_space.sample(np.random.default_rng(1)),
                          dtec.Box(-1.0, 1.0, (8,)).sample(np.random.default_rng(1)))
    assert not env_space.contains(np.full(8, 1.5, np.float32))
    assert not env_space.contains(np.zeros(7, np.float32))
    assert np.all(env_space.low == -1) and np.all(env_space.high == 1)


def test_observation_space_contains_observations(config):
    env = dtec.Env(config, rounds=1)
    obs, _ = env.reset()
    assert env.observation_space.contains(obs)
    assert env.observation_space.dtype == np.float32
    s = env.observation_space.sample()
    assert s.shape == obs.shape and np.all(np.isfinite(s))
