"""Training-update throughput: mcec's batched MADDPG update against a per-agent loop of separate
modules, and the update's achieved GFLOP/s against a large matmul, all measured in one run.

The loop baseline is written here, for the benchmark only: M ``nn.Sequential`` actors and critics,
M Adam optimizers each, and Algorithm 1 lines 17-28 as written (for each agent: target actions of
all agents, critic step, actor step; then the soft updates), except that all agents learn from
one minibatch, as the batched update does (line 18 draws one per agent), so both do the same
sampling. A second loop variant computes the target actions once per update instead of once
per agent, so the reader sees both.
"""

from __future__ import annotations

import itertools

import numpy as np
import torch
from torch import nn

from mcec.algos.buffer import Batch, ReplayBuffer
from mcec.algos.config import TrainConfig
from mcec.algos.learner import Learner
from mcec.algos.threads import configure_threads
from mcec.algos.vecenv import AgentSpec, VecEnv
from mcec.bench.timing import rates

# The paper preset: N = 40 nodes, M = 3 UAVs: obs 7 + 4N, state 3N + 4M + 1.
PAPER_SPEC = AgentSpec(num_agents=3, obs_dim=164, act_dim=3, state_dim=133)


def random_batch(spec: AgentSpec, w: int, gen: torch.Generator) -> Batch:
    """A batch of random transitions, laid out as :meth:`ReplayBuffer.sample` returns them."""
    return random_buffer(spec, w, gen).sample(w, gen)


def random_buffer(spec: AgentSpec, size: int, gen: torch.Generator) -> ReplayBuffer:
    """A full buffer of random transitions (no critic states)."""
    m, d, a = spec.num_agents, spec.obs_dim, spec.act_dim
    buf = ReplayBuffer(size, m, d, a, None)
    buf.obs.copy_(torch.rand(size, m, d, generator=gen))
    buf.next_obs.copy_(torch.rand(size, m, d, generator=gen))
    buf.actions.copy_(torch.rand(size, m, a, generator=gen) * 2 - 1)
    buf.rewards.copy_(torch.rand(size, m, generator=gen))
    buf.terminated.copy_((torch.rand(size, generator=gen) < 0.01).float())
    buf.size = size
    return buf


def played_buffer(env: VecEnv, steps: int, seed: int = 0) -> ReplayBuffer:
    """A buffer of ``steps`` batched steps of uniform random play in ``env`` (real
    observations, no critic states), holding ``steps * env.num_envs`` transitions."""
    spec = AgentSpec.of(env)
    buf = ReplayBuffer(steps * env.num_envs, spec.num_agents, spec.obs_dim, spec.act_dim, None)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        a = rng.uniform(-1, 1, (env.num_envs, spec.num_agents, spec.act_dim))
        nxt, r, term, _, infos = env.step(a)
        buf.add(obs, a, r, infos["final_observation"], term)
        obs = nxt
    return buf


def _mlp(sizes: list[int], out_act: nn.Module | None) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(itertools.pairwise(sizes)):
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2:
            layers.append(nn.ReLU())
    if out_act is not None:
        layers.append(out_act)
    return nn.Sequential(*layers)


class LoopMADDPG:
    """The straightforward implementation: one module and one optimizer per agent, a Python loop
    over agents. ``shared_targets`` computes the target actions once per update."""

    def __init__(self, cfg: TrainConfig, spec: AgentSpec, shared_targets: bool) -> None:
        m, d, a = spec.num_agents, spec.obs_dim, spec.act_dim
        net = cfg.network
        self.cfg, self.m, self.shared_targets = cfg, m, shared_targets
        self.actors = [_mlp([d, *net.actor_hidden, a], nn.Tanh()) for _ in range(m)]
        self.critics = [_mlp([m * (d + a), *net.critic_hidden, 1], None) for _ in range(m)]
        self.actor_t = [_mlp([d, *net.actor_hidden, a], nn.Tanh()) for _ in range(m)]
        self.critic_t = [_mlp([m * (d + a), *net.critic_hidden, 1], None) for _ in range(m)]
        for src, dst in zip(self.actors + self.critics, self.actor_t + self.critic_t, strict=True):
            dst.load_state_dict(src.state_dict())
        self.a_opt = [torch.optim.Adam(x.parameters(), lr=cfg.actor_lr) for x in self.actors]
        self.c_opt = [torch.optim.Adam(x.parameters(), lr=cfg.critic_lr) for x in self.critics]

    def update(self, b: Batch) -> None:
        cfg, m = self.cfg, self.m
        obs = [b.obs[j] for j in range(m)]
        nobs = [b.next_obs[j] for j in range(m)]
        acts = [b.actions[j] for j in range(m)]
        joint_o, joint_no = torch.cat(obs, 1), torch.cat(nobs, 1)
        if self.shared_targets:
            with torch.no_grad():
                shared = [self.actor_t[k](nobs[k]) for k in range(m)]
        for j in range(m):
            with torch.no_grad():
                na = shared if self.shared_targets else [self.actor_t[k](nobs[k])
                                                         for k in range(m)]
                q_next = self.critic_t[j](torch.cat([joint_no, *na], 1)).squeeze(1)
                z = b.rewards[j] + cfg.gamma * (1 - b.terminated) * q_next
            q = self.critics[j](torch.cat([joint_o, *acts], 1)).squeeze(1)
            loss = (q - z).pow(2).mean()
            self.c_opt[j].zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(self.critics[j].parameters(), 0.5)
            self.c_opt[j].step()
            mu = self.actors[j](obs[j])
            a_mix = [mu if k == j else acts[k] for k in range(m)]
            a_loss = -self.critics[j](torch.cat([joint_o, *a_mix], 1)).mean()
            self.a_opt[j].zero_grad()
            a_loss.backward()
            nn.utils.clip_grad_norm_(self.actors[j].parameters(), 0.5)
            self.a_opt[j].step()
        with torch.no_grad():
            for src, dst in zip(self.actors + self.critics, self.actor_t + self.critic_t,
                                strict=True):
                for p, t in zip(src.parameters(), dst.parameters(), strict=True):
                    t.lerp_(p, cfg.tau)


def update_flops(learner: Learner, batch: Batch) -> int:
    """Floating-point operations of one batched update, counted by torch's FlopCounterMode
    (matrix products only, forward and backward; in-place ``baddbmm_`` counted as ``baddbmm``)."""
    from torch.utils.flop_counter import FlopCounterMode

    with FlopCounterMode(display=False,
                         custom_mapping={torch.ops.aten.baddbmm_: _baddbmm_flop}) as fc:
        learner.update(batch)
    return int(fc.get_total_flops())


def _baddbmm_flop(self_shape: tuple[int, ...], a_shape: tuple[int, ...],
                  b_shape: tuple[int, ...], out_shape: object = None, **kwargs: object) -> int:
    """torch's formula for ``bmm``/``baddbmm``: 2 b m k n (the addition is not counted)."""
    b, m, k = a_shape
    return 2 * b * m * k * b_shape[-1]


MATMUL_N = 2048


def measure(cfg: TrainConfig, spec: AgentSpec, seconds: float) -> dict[str, float]:
    """Updates/s (each: sample a batch from a 20k-transition buffer, one update) of the batched
    learner, of the same learner on the opt-in fast path (``hand_backward``) and of both loops,
    and the GFLOP/s of a large matmul, measured in turns (:func:`mcec.bench.timing.rates`) so
    that all five see the same machine load."""
    gen = torch.Generator().manual_seed(0)
    buf = random_buffer(spec, 20_000, gen)
    w = cfg.batch_size
    learner = Learner(cfg, spec, torch.Generator().manual_seed(1))
    fast = Learner(cfg.model_copy(update={"hand_backward": True}), spec,
                   torch.Generator().manual_seed(1))
    flops = update_flops(learner, buf.sample(w, gen))
    literal, shared = LoopMADDPG(cfg, spec, False), LoopMADDPG(cfg, spec, True)
    n = MATMUL_N
    a, b = torch.rand(n, n), torch.rand(n, n)
    out = torch.empty(n, n)
    r = rates({
        "batched": lambda: learner.update(buf.sample(w, gen)),
        "fast": lambda: fast.update(buf.sample(w, gen)),
        "loop": lambda: literal.update(buf.sample(w, gen)),
        "loop_shared": lambda: shared.update(buf.sample(w, gen)),
        "matmul": lambda: torch.mm(a, b, out=out),
    }, seconds)
    return {"batched": r["batched"], "fast": r["fast"], "loop": r["loop"],
            "loop_shared": r["loop_shared"],
            "flops": flops, "gflops": r["batched"] * flops / 1e9,
            "matmul": r["matmul"] * 2 * n**3 / 1e9}


def main(seconds: float = 2.0, threads: int = 1, overrides: dict[str, object] | None = None,
         ) -> int:
    from mcec.algos.config import NetworkConfig

    configure_threads(threads)
    base = TrainConfig()
    rows = []
    for hidden in ((64, 64), (128, 128), (256, 256)):
        net = NetworkConfig(actor_hidden=hidden, critic_hidden=hidden)
        cfg = base.model_copy(update={"network": net, **(overrides or {})})
        rows.append((hidden, measure(cfg, PAPER_SPEC, seconds)))
    default = base.network.actor_hidden
    print(f"MADDPG update, M={PAPER_SPEC.num_agents}, batch {base.batch_size}, obs "
          f"{PAPER_SPEC.obs_dim}, joint-obs critics, torch threads {threads}")
    print(f"{'hidden':>10} {'batched up/s':>13} {'fast':>7} {'loop up/s':>10} {'ratio':>6} "
          f"{'loop1 up/s':>11} {'ratio1':>7} {'MFLOP/up':>9} {'GFLOP/s':>8} {'mm GFLOP/s':>11} "
          f"{'% mm':>5}")
    for hidden, r in rows:
        mark = " (default)" if hidden == default else ""
        print(f"{'x'.join(map(str, hidden)):>10} {r['batched']:13.1f} "
              f"{r['fast'] / r['batched']:6.2f}x {r['loop']:10.1f} "
              f"{r['batched'] / r['loop']:6.2f} {r['loop_shared']:11.1f} "
              f"{r['batched'] / r['loop_shared']:7.2f} {r['flops'] / 1e6:9.1f} "
              f"{r['gflops']:8.1f} {r['matmul']:11.1f} {100 * r['gflops'] / r['matmul']:5.1f}"
              f"{mark}")
    print("batched: the default update (autograd, Optimizer.step); fast: the opt-in "
          "hand_backward path's updates/s over batched's; loop: Algorithm 1 as written (target "
          "actions of all agents inside the agent loop); loop1: target actions computed once per "
          f"update; mm: {MATMUL_N}^3 fp32 matmul; all five measured in turns of 0.1 s")
    return 0
