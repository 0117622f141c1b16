"""dtec from Python: the DTEC environment, a vectorised form, the registry's
policies and runs that write what `dtec run` writes (docs/python.md), and
in dtec.client a client of `dtec serve` (imported on its own: it needs
grpcio and protobuf).

The compiled module ``dtec._dtec`` holds everything that steps or decides;
this file adds the spaces, the keyword signatures and the overrides' dict
form. Nothing here changes an outcome: results are bit-identical to the
C++ program's for the same configuration, seed and actions.
"""
from __future__ import annotations

import json
import os
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from ._dtec import Allocation, InputError, RunFailure, policy_names
from . import _dtec

__all__ = [
    "Allocation", "Box", "Env", "InputError", "RunFailure", "VectorEnv", "config_hash",
    "policy", "policy_names", "read_users", "run",
]

# The paper's configuration (configs/paper.toml), packaged next to this file
# (build/python/dtec/configs/, and in a pip install): the default never
# depends on the current directory. An explicit relative path is read from
# the current directory, as `dtec run --config` reads it.
DEFAULT_CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "configs", "paper.toml")
DEFAULT_ROUNDS = 10

Overrides = Union[None, Mapping[str, Any], Sequence[str]]


def _override_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_override_value(x) for x in v) + "]"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _overrides(overrides: Overrides) -> list:
    """`--set` strings from a dict {"system.users": 8} and/or "k=v" strings
    (a dict's values in TOML spelling; a later key wins, as with --set)."""
    if overrides is None:
        return []
    if isinstance(overrides, str):
        return [overrides]
    if isinstance(overrides, Mapping):
        return [f"{k}={_override_value(v)}" for k, v in overrides.items()]
    out = []
    for item in overrides:
        if isinstance(item, Mapping):
            out.extend(_overrides(item))
        elif isinstance(item, str):
            out.append(item)
        else:
            raise ValueError(f"overrides: expected 'section.key=value' strings or a dict, got {item!r}")
    return out


def _seed(seed: Optional[int], default: int = 1) -> int:
    if seed is None:
        return default
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= int(seed) < 2**64:
        raise InputError(f"seed: expected an integer in [0, {2**64 - 1}], got {seed!r}")
    return int(seed)


class Box:
    """A box of float32 values, duck-type compatible with gymnasium.spaces.Box
    (shape, low, high, dtype, sample(), contains(), seed())."""

    def __init__(self, low: float, high: float, shape: Sequence[int], dtype=np.float32,
                 seed: Optional[int] = None):
        self.shape = tuple(int(s) for s in shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._rng = np.random.default_rng(0 if seed is None else seed)

    def seed(self, seed: Optional[int] = None) -> list:
        """Reseeds sample()'s generator (None: 0; sampling is always seeded)."""
        self._rng = np.random.default_rng(0 if seed is None else seed)
        return [0 if seed is None else seed]

    def sample(self, rng: Optional[np.random.Generator] = None) -> np.ndarray:
        """A uniform draw in [low, high] (unbounded sides: a standard normal),
        from `rng` if given, else the space's own seeded generator."""
        g = self._rng if rng is None else rng
        lo, hi = self.low.astype(np.float64), self.high.astype(np.float64)
        bounded = np.isfinite(lo) & np.isfinite(hi)
        x = np.where(bounded, g.uniform(np.where(bounded, lo, 0), np.where(bounded, hi, 1)),
                     g.standard_normal(self.shape))
        return x.astype(self.dtype)

    def contains(self, x: Any) -> bool:
        try:
            a = np.asarray(x)
        except Exception:
            return False
        return (a.shape == self.shape and np.can_cast(a.dtype, self.dtype, "same_kind")
                and bool(np.all(a >= self.low)) and bool(np.all(a <= self.high)))

    __contains__ = contains

    def __repr__(self) -> str:
        return f"Box({self.low.flat[0]}, {self.high.flat[0]}, {self.shape}, {self.dtype})"


class Env(_dtec._Env):
    """The DTEC environment (eq. 12 state, eq. 13 reward) of one run.

    Env(config=DEFAULT_CONFIG, seed=None, overrides=None, rounds=10)

    `config` defaults to the paper's configuration packaged with dtec.

    An episode is `rounds` DT-update rounds (the attention data is built
    for them exactly as `dtec run --rounds` builds it). `truncated` is True
    at the end of every round (bootstrap through it, as DtecEnv says) and at
    the episode's end, where info["episode_end"] is True; stepping on after a
    round's end continues the same run, stepping past the episode's end
    raises. `reward` is the twin's (the learning signal); info has both.
    """

    metadata: dict = {}

    def __init__(self, config: str = DEFAULT_CONFIG, seed: Optional[int] = None,
                 overrides: Overrides = None, rounds: int = DEFAULT_ROUNDS):
        super().__init__(os.fspath(config), _seed(seed), _overrides(overrides), int(rounds))
        self.observation_space = Box(-np.inf, np.inf, (self.state_dim,))
        self.action_space = Box(-1.0, 1.0, (self.action_dim,))

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        """(obs, info). No seed: the constructor's for the first episode, then
        the previous episode's + 1."""
        return super().reset(None if seed is None else _seed(seed))


class VectorEnv(_dtec._VectorEnv):
    """N environments stepped in one call (GIL released while stepping).

    VectorEnv(num_envs, config=..., seeds=None, overrides=None, rounds=10):
    seeds default to 1..N. step(actions (N, 4K) float32) returns
    (obs (N, S) float32, rewards (N,) float64, terminated (N,), truncated (N,)
    bool, info) in arrays that the VectorEnv owns and overwrites at the next
    step (copy what you keep). Autoreset is same-step: an environment whose
    episode (`rounds` rounds) ends is reset within that step with the seed
    seed + N; obs holds the new episode's first state, info["final_obs"] the
    last state (for every truncated environment; info["_final_obs"] is the
    mask) and info["episode_end"] which environments were reset.
    """

    metadata: dict = {"autoreset_mode": "same-step"}

    def __init__(self, num_envs: int, config: str = DEFAULT_CONFIG,
                 seeds: Optional[Iterable[int]] = None, overrides: Overrides = None,
                 rounds: int = DEFAULT_ROUNDS):
        n = int(num_envs)
        s = list(range(1, n + 1)) if seeds is None else [_seed(x) for x in seeds]
        super().__init__(n, os.fspath(config), s, _overrides(overrides), int(rounds))
        self.single_observation_space = Box(-np.inf, np.inf, (self.state_dim,))
        self.single_action_space = Box(-1.0, 1.0, (self.action_dim,))
        self.observation_space = Box(-np.inf, np.inf, (n, self.state_dim))
        self.action_space = Box(-1.0, 1.0, (n, self.action_dim))

    def reset(self, seed: Union[None, int, Sequence[int]] = None, options: Optional[dict] = None):
        """(obs, info). seed: one per environment, or an int s for s..s+N-1;
        None keeps each environment's current seed."""
        if seed is None:
            return super().reset(None)
        if isinstance(seed, (int, np.integer)):
            seed = [int(seed) + i for i in range(self.num_envs)]
        return super().reset([_seed(x) for x in seed])


def policy(name: str, env: Env, profile: Optional[str] = None):
    """The registry policy `name` (avg2k, avg, oracle, causal, dt-opt, the
    learners) for `env`. p() / p.decide(): the Allocation of env's current
    slot, for env.step_allocation(); p.action(): the same as an actor output
    for env.step() (exact only on the action mapping's image); p.step(): one
    slot through the policy's own step (a learner acts, stores and trains)."""
    return _dtec._Policy(name, env, profile or "")


def run(config: str = DEFAULT_CONFIG, policy: Union[str, Callable] = "avg2k", rounds: int = 0,
        seed: int = 1, out: Optional[str] = None, overrides: Overrides = None,
        profile: Optional[str] = None, force: bool = False, name: Optional[str] = None,
        checkpoint_every: int = 0) -> dict:
    """A run as `dtec run` makes it: writes metrics.csv, summary.json,
    config.toml and run.json in `out` (default out/ALGORITHM-seedS) and
    returns summary.json's content plus "dir". Each of its blocks
    ("all_rounds", "last_100_rounds") holds the per-user fairness keys
    (per_user_delivered_fraction, per_user_qoe, jain_delivered, jain_qoe,
    starved_users, longest_starvation_slots); read_users(s["dir"]) gives the
    per-round, per-user rows of users.csv.

    `policy` is a registry name or a callable obs -> action (4K,) run through
    the same loop and metrics code; its run.json algorithm is `name`."""
    d = _dtec._run(os.fspath(config), policy, int(rounds), _seed(seed),
                   "" if out is None else os.fspath(out), _overrides(overrides), profile or "",
                   bool(force), name or "", int(checkpoint_every))
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    summary["dir"] = d
    return summary


def config_hash(config: str = DEFAULT_CONFIG, overrides: Overrides = None) -> str:
    """The configuration's fingerprint, as `dtec serve` computes it and
    compares in the handshake (dtec.client): FNV-1a 64 of the resolved
    configuration's TOML text, 16 hex digits."""
    return _dtec._config_hash(os.fspath(config), _overrides(overrides))


def read_users(run_dir: str) -> dict:
    """users.csv of a run directory as arrays of shape (rounds, K):
    "delivered_fraction", "qoe" (float64) and "longest_starvation_slots"
    (int64), row t and column k for round t + 1 and user k + 1
    (docs/model.md, "Outputs of a run")."""
    path = os.path.join(os.fspath(run_dir), "users.csv")
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    expected = ["round", "user", "delivered_fraction", "qoe", "longest_starvation_slots"]
    if header != expected:
        raise InputError(f"{path}: not a dtec users.csv (header {header})")
    users = max((int(r[1]) for r in rows), default=0)
    shape = (len(rows) // users if users else 0, users)
    return {
        "delivered_fraction": np.array([float(r[2]) for r in rows]).reshape(shape),
        "qoe": np.array([float(r[3]) for r in rows]).reshape(shape),
        "longest_starvation_slots": np.array([int(r[4]) for r in rows],
                                             dtype=np.int64).reshape(shape),
    }
