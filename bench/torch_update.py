#!/usr/bin/env python3
"""PyTorch's version of one FPER-CDDPG behavioural-model update at K users,
the comparison of docs/performance.md: the same networks (actor 14K+1 ->
256^3 -> 4K tanh, critic 18K+1 -> 256^3 -> 1, ReLU), batch 64, Adam for
both, gamma 0.99, the soft target update tau = 0.01 (configs/paper.toml's
profile paper), importance-weighted critic loss, one thread.

What it does per update (as src/agent/ddpg.cpp does):
  sample 64 rows of a full 10^4 replay (uniform indices here: dtec's FPER
  tree sampling is ~10 us of its update, docs/performance.md), targets
  y = r + gamma Q'(s', mu'(s')) under no_grad, critic step on the weighted
  squared TD error, the actor step through the just-updated critic, both
  soft target updates (torch._foreach_mul_/add_ on the parameter lists).

Prints one JSON line: the median and minimum of `--repetitions` timed
updates after `--warmup`, in ms. Run it on the same core as dtec bench, e.g.
  OMP_NUM_THREADS=1 taskset -c 0 /usr/bin/python3 bench/torch_update.py
"""
import argparse
import json
import statistics
import time

import torch


def mlp(sizes, out_act):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(torch.nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append(torch.nn.ReLU())
    if out_act is not None:
        layers.append(out_act)
    return torch.nn.Sequential(*layers)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--users", type=int, default=4)
    p.add_argument("--repetitions", type=int, default=200)
    p.add_argument("--warmup", type=int, default=20)
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--hidden", type=int, default=256)
    args = p.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(1)
    k = args.users
    s_dim, a_dim, h, b = 14 * k + 1, 4 * k, args.hidden, args.batch
    actor = mlp([s_dim, h, h, h, a_dim], torch.nn.Tanh())
    critic = mlp([s_dim + a_dim, h, h, h, 1], None)
    actor_t = mlp([s_dim, h, h, h, a_dim], torch.nn.Tanh())
    critic_t = mlp([s_dim + a_dim, h, h, h, 1], None)
    actor_t.load_state_dict(actor.state_dict())
    critic_t.load_state_dict(critic.state_dict())
    for net in (actor_t, critic_t):
        for q in net.parameters():
            q.requires_grad_(False)
    # Profile paper's learning rates (they do not change the cost).
    actor_opt = torch.optim.Adam(actor.parameters(), lr=1e-7)
    critic_opt = torch.optim.Adam(critic.parameters(), lr=2e-4)
    gamma, tau = 0.99, 0.01
    n = 10000
    states = torch.rand(n, s_dim) * 2 - 1
    actions = torch.rand(n, a_dim) * 2 - 1
    rewards = torch.rand(n, 1) * 16 + 40
    next_states = torch.rand(n, s_dim) * 2 - 1
    done = torch.zeros(n, 1)
    gen = torch.Generator().manual_seed(2)
    a_params, c_params = list(actor.parameters()), list(critic.parameters())
    at_params, ct_params = list(actor_t.parameters()), list(critic_t.parameters())

    def update():
        idx = torch.randint(0, n, (b,), generator=gen)
        s, a, r, s2, d = states[idx], actions[idx], rewards[idx], next_states[idx], done[idx]
        w = torch.ones(b, 1)  # importance weights (PER/FPER)
        with torch.no_grad():
            y = r + gamma * (1 - d) * critic_t(torch.cat([s2, actor_t(s2)], 1))
        q = critic(torch.cat([s, a], 1))
        td = y - q
        critic_loss = (w * td.pow(2)).mean()
        critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        critic_opt.step()
        _priorities = td.detach().abs()  # FPER's new priorities
        actor_loss = -critic(torch.cat([s, actor(s)], 1)).mean()
        actor_opt.zero_grad(set_to_none=True)
        actor_loss.backward()  # critic grads computed too, then discarded
        actor_opt.step()
        with torch.no_grad():
            torch._foreach_mul_(at_params, 1 - tau)
            torch._foreach_add_(at_params, a_params, alpha=tau)
            torch._foreach_mul_(ct_params, 1 - tau)
            torch._foreach_add_(ct_params, c_params, alpha=tau)

    for _ in range(args.warmup):
        update()
    ms = []
    for _ in range(args.repetitions):
        t0 = time.perf_counter()
        update()
        ms.append((time.perf_counter() - t0) * 1e3)
    print(json.dumps({"torch": torch.__version__, "threads": torch.get_num_threads(),
                      "users": k, "batch": b, "repetitions": args.repetitions,
                      "median_ms": statistics.median(ms), "min_ms": min(ms)}))


if __name__ == "__main__":
    main()
