"""VectorEnv: batched arrays, equality with single envs, same-step
autoreset, the GIL released while stepping."""
import sys
import threading
import time

import numpy as np

import dtec


def test_vector_equals_single_envs(config):
    seeds = [3, 8, 11]
    v = dtec.VectorEnv(3, config, seeds=seeds, rounds=1)
    obs, _ = v.reset()
    assert obs.shape == (3, v.state_dim) and obs.dtype == np.float32
    singles = [dtec.Env(config, seed=s, rounds=1) for s in seeds]
    for i, e in enumerate(singles):
        assert np.array_equal(e.reset()[0], obs[i])
    rng = np.random.default_rng(0)
    for _ in range(30):
        a = v.action_space.sample(rng)
        assert a.shape == (3, v.action_dim)
        obs, rew, term, trunc, info = v.step(a)
        assert rew.shape == (3,) and rew.dtype == np.float64
        assert term.dtype == np.bool_ and trunc.dtype == np.bool_ and not term.any()
        assert info["delivered"].shape == (3, 4) and info["latency_s"].shape == (3, 4)
        for i, e in enumerate(singles):
            o, r, _, t, inf = e.step(a[i])
            assert np.array_equal(o, obs[i]) and r == rew[i] and t == trunc[i]
            assert inf["physical_reward"] == info["physical_reward"][i]
            assert np.array_equal(inf["qoe"], info["qoe"][i])


def test_arrays_are_preallocated(config):
    v = dtec.VectorEnv(2, config, rounds=1)
    obs0, _ = v.reset()
    a = np.zeros((2, v.action_dim), np.float32)
    obs1, rew1, _, _, info1 = v.step(a)
    obs2, rew2, _, _, info2 = v.step(a)
    assert obs1 is obs0 and obs2 is obs1 and rew1 is rew2 and info1 is info2


def test_same_step_autoreset(config):
    v = dtec.VectorEnv(2, config, seeds=[1, 2], rounds=1)
    v.reset()
    per_round = 100
    a = np.zeros((2, v.action_dim), np.float32)
    last = None
    for t in range(per_round):
        obs, rew, term, trunc, info = v.step(a)
        if t < per_round - 1:
            assert not trunc.any() and not info["episode_end"].any()
            last = obs.copy()
    assert trunc.all() and info["episode_end"].all() and info["_final_obs"].all()
    # obs is the next episode's first state (seeds + N), final_obs the last one.
    fresh = [dtec.Env(config, seed=s, rounds=1).reset()[0] for s in (3, 4)]
    assert np.array_equal(obs, np.stack(fresh))
    e = dtec.Env(config, seed=1, rounds=1)
    e.reset()
    for _ in range(per_round):
        final = e.step(a[0])[0]
    assert np.array_equal(info["final_obs"][0], final)
    assert not np.array_equal(info["final_obs"][0], obs[0])
    assert v.seeds == [3, 4]
    # The new episodes step on: slot 0 of round 0.
    obs, rew, term, trunc, info = v.step(a)
    assert list(info["slot"]) == [0, 0] and not trunc.any()


def test_round_truncation_without_reset(config):
    v = dtec.VectorEnv(1, config, rounds=2)
    v.reset()
    a = np.zeros((1, v.action_dim), np.float32)
    for _ in range(100):
        obs, _, _, trunc, info = v.step(a)
    assert trunc[0] and not info["episode_end"][0]
    assert np.array_equal(info["final_obs"][0], obs[0])  # no reset: the same state
    _, _, _, trunc, info = v.step(a)
    assert info["slot"][0] == 100 and info["round"][0] == 1


def test_gil_released_while_stepping(config):
    """Two threads step two VectorEnvs and record perf_counter_ns before and
    after each step(). Forced GIL switches are switched off (a switch
    interval of 1000 s), so a thread gives up the GIL only where C code
    releases it. If step() kept the GIL, the first thread would run its
    whole loop before the second took a single reading: the intervals would
    never overlap. An overlap is thus proof that step() released the GIL;
    no duration is compared with anything. The threads stop at the first
    overlap (or after a cap of calls)."""
    envs = [dtec.VectorEnv(64, config, rounds=2) for _ in range(2)]
    for v in envs:
        v.reset()
    intervals = [[], []]
    found = threading.Event()

    def worker(j):
        v = envs[j]
        a = np.zeros((64, v.action_dim), np.float32)
        for _ in range(300):
            if found.is_set():
                return
            t0 = time.perf_counter_ns()
            v.step(a)
            t1 = time.perf_counter_ns()
            intervals[j].append((t0, t1))
            if any(s < t1 and t0 < e for s, e in intervals[1 - j][-8:]):
                found.set()

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        threads = [threading.Thread(target=worker, args=(j,)) for j in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        sys.setswitchinterval(old)
    assert found.is_set(), "no two step() calls ever overlapped: step() holds the GIL"


def test_a_second_thread_on_the_same_vector_env_is_refused(config):
    """step() runs without the GIL, so a second thread could enter the same
    VectorEnv meanwhile: it gets a RuntimeError instead of a data race. With
    forced GIL switches off, the second thread runs only while the first is
    inside step() (or done), so it meets the refusal at its first call."""
    v = dtec.VectorEnv(64, config, rounds=2)
    v.reset()
    a = np.zeros((64, v.action_dim), np.float32)
    errors = []
    stop = threading.Event()

    def first():
        for _ in range(200):
            if stop.is_set():
                return
            v.step(a)

    def second():
        for _ in range(200):
            try:
                v.step(a)
            except RuntimeError as e:
                errors.append(str(e))
                stop.set()
                return

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        threads = [threading.Thread(target=first), threading.Thread(target=second)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        sys.setswitchinterval(old)
    assert errors and errors[0] == "VectorEnv: step() is running in another thread"
    v.step(a)  # the VectorEnv is still usable
