#!/usr/bin/env python3
"""A compact PyTorch DDPG trained through dtec.VectorEnv, then evaluated
(frozen, without exploration noise) by dtec.run into a run directory that
sits beside the built-in algorithms' runs.

  PYTHONPATH=build/python /usr/bin/python3 examples/python/ddpg_torch.py --rounds 20 --out out/torch-ddpg

--rounds counts the DT-update rounds of training per environment (each of
--num-envs environments steps 100 slots a round); --eval-rounds the rounds
of the evaluation run written to --out."""
import argparse

import numpy as np
import torch
from torch import nn

import dtec


def mlp(inp, out, hidden, final=None):
    layers = [nn.Linear(inp, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(),
              nn.Linear(hidden, out)]
    if final is not None:
        layers.append(final)
    return nn.Sequential(*layers)


class Replay:
    """A ring buffer of transitions in preallocated NumPy arrays."""

    def __init__(self, capacity, s_dim, a_dim):
        self.s = np.zeros((capacity, s_dim), np.float32)
        self.a = np.zeros((capacity, a_dim), np.float32)
        self.r = np.zeros((capacity, 1), np.float32)
        self.s2 = np.zeros((capacity, s_dim), np.float32)
        self.capacity, self.size, self.pos = capacity, 0, 0

    def add(self, s, a, r, s2):
        n = len(s)
        idx = (self.pos + np.arange(n)) % self.capacity
        self.s[idx], self.a[idx], self.r[idx, 0], self.s2[idx] = s, a, r, s2
        self.pos = (self.pos + n) % self.capacity
        self.size = min(self.size + n, self.capacity)

    def sample(self, rng, batch):
        i = rng.integers(0, self.size, batch)
        return (torch.from_numpy(self.s[i]), torch.from_numpy(self.a[i]),
                torch.from_numpy(self.r[i]), torch.from_numpy(self.s2[i]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="configs/paper.toml")
    ap.add_argument("--rounds", type=int, default=20, help="training rounds per environment")
    ap.add_argument("--num-envs", type=int, default=8)
    ap.add_argument("--eval-rounds", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="out/torch-ddpg")
    ap.add_argument("--updates-every", type=int, default=1, help="vector steps between updates")
    ap.add_argument("--batch", type=int, default=128)
    ap.add_argument("--hidden", type=int, default=128)
    args = ap.parse_args()

    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng(args.seed)
    gamma, tau, noise = 0.99, 0.005, 0.2

    # Training environments: seeds disjoint from the evaluation run's.
    venv = dtec.VectorEnv(args.num_envs, args.config,
                          seeds=[1000 + args.seed * args.num_envs + i for i in range(args.num_envs)],
                          rounds=args.rounds)
    s_dim, a_dim = venv.state_dim, venv.action_dim
    actor = mlp(s_dim, a_dim, args.hidden, nn.Tanh())
    critic = mlp(s_dim + a_dim, 1, args.hidden)
    actor_t = mlp(s_dim, a_dim, args.hidden, nn.Tanh())
    critic_t = mlp(s_dim + a_dim, 1, args.hidden)
    actor_t.load_state_dict(actor.state_dict())
    critic_t.load_state_dict(critic.state_dict())
    opt_a = torch.optim.Adam(actor.parameters(), lr=1e-4)
    opt_c = torch.optim.Adam(critic.parameters(), lr=1e-3)
    replay = Replay(100_000, s_dim, a_dim)

    obs, _ = venv.reset()
    obs = obs.copy()
    steps = args.rounds * 100
    round_reward = 0.0
    for t in range(steps):
        with torch.no_grad():
            a = actor(torch.from_numpy(obs)).numpy()
        a = np.clip(a + noise * rng.standard_normal(a.shape), -1, 1).astype(np.float32)
        nobs, rew, term, trunc, info = venv.step(a)
        # Same-step autoreset: the true next state of an ended episode is in
        # final_obs. Rounds end by truncation only: bootstrap through all.
        s2 = np.where(info["_final_obs"][:, None], info["final_obs"], nobs)
        replay.add(obs, a, rew, s2)
        obs = nobs.copy()
        round_reward += float(rew.mean())
        if replay.size >= args.batch and t % args.updates_every == 0:
            s, act, r, sn = replay.sample(rng, args.batch)
            with torch.no_grad():
                y = r + gamma * critic_t(torch.cat([sn, actor_t(sn)], 1))
            loss_c = ((critic(torch.cat([s, act], 1)) - y) ** 2).mean()
            opt_c.zero_grad()
            loss_c.backward()
            opt_c.step()
            loss_a = -critic(torch.cat([s, actor(s)], 1)).mean()
            opt_a.zero_grad()
            loss_a.backward()
            opt_a.step()
            with torch.no_grad():
                for net, tgt in ((actor, actor_t), (critic, critic_t)):
                    for p, pt in zip(net.parameters(), tgt.parameters()):
                        pt.mul_(1 - tau).add_(tau * p)
        if (t + 1) % 100 == 0:
            print(f"training round {(t + 1) // 100}/{args.rounds}: mean twin reward "
                  f"{round_reward / 100:.3f}", flush=True)
            round_reward = 0.0

    def greedy(o):
        with torch.no_grad():
            return actor(torch.from_numpy(o)).numpy()

    s = dtec.run(args.config, policy=greedy, name="torch-ddpg", rounds=args.eval_rounds,
                 seed=args.seed, out=args.out, force=True)
    a = s["all_rounds"]
    print(f"torch-ddpg, {args.eval_rounds} rounds, seed {args.seed}: reward {a['reward']:.3f}, "
          f"latency {a['latency_ms']:.1f} ms, delivery rate {a['delivery_rate']:.4f}")
    print(f"outputs: {s['dir']}/{{metrics.csv,summary.json,config.toml,run.json}}")


if __name__ == "__main__":
    main()
