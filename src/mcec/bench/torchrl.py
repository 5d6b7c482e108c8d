"""``mcec bench train --against torchrl``: mcec beside TorchRL, in one run, on the paper preset's
shapes (M = 3, obs 164), 64-64 networks and batch 256 (needs mcec[torchrl]).

1. MADDPG updates/s: mcec's batched learner against TorchRL's MADDPG as its multi-agent examples
   build it: ``MultiAgentMLP`` actors (one per agent) and centralised critics over the joint
   observation and action, one ``DDPGLoss`` over the agent group with a TD(0) target, Adam on
   actor and critic losses and ``SoftUpdate`` targets; each update samples 256 transitions from a
   20k-transition buffer (TorchRL's ``ReplayBuffer`` for TorchRL, mcec's for mcec).
2. env-steps/s of :class:`mcec.envs.torchrl.BSSNTorchRLEnv` (``step_and_maybe_reset``) against
   :func:`mcec.make_vec_env` at B = 1024, with the same actions.
3. MAPPO's whole training loop (collect B x T, GAE, the PPO epochs) in env-steps/s, and its
   collection alone, on B = 1024 paper envs with T = 64-slot rounds.

Both pairs of (1) and (2) are timed in turns (:func:`mcec.bench.timing.rates`).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule, TensorDictSequential
from torch import nn
from torchrl.data import LazyTensorStorage, ReplayBuffer
from torchrl.modules import MultiAgentMLP
from torchrl.objectives import DDPGLoss, SoftUpdate, ValueEstimators

from mcec.algos.config import TrainConfig
from mcec.algos.learner import Learner
from mcec.algos.threads import configure_threads
from mcec.algos.vecenv import AgentSpec
from mcec.bench.timing import rates
from mcec.bench.train import PAPER_SPEC, random_buffer

BUFFER = 20_000


class TorchRLMADDPG:
    """TorchRL's MADDPG update on random transitions of ``spec``'s shapes."""

    def __init__(self, cfg: TrainConfig, spec: AgentSpec, gen: torch.Generator) -> None:
        m, d, a = spec.num_agents, spec.obs_dim, spec.act_dim
        net = cfg.network
        actor = TensorDictModule(
            nn.Sequential(MultiAgentMLP(d, a, m, centralized=False, share_params=False,
                                        depth=len(net.actor_hidden),
                                        num_cells=list(net.actor_hidden),
                                        activation_class=nn.ReLU), nn.Tanh()),
            in_keys=[("agents", "observation")], out_keys=[("agents", "action")])
        joint = TensorDictModule(lambda o, u: torch.cat([o, u], dim=-1),
                                 in_keys=[("agents", "observation"), ("agents", "action")],
                                 out_keys=[("agents", "obs_action")])
        critic = TensorDictModule(
            MultiAgentMLP(d + a, 1, m, centralized=True, share_params=False,
                          depth=len(net.critic_hidden), num_cells=list(net.critic_hidden),
                          activation_class=nn.ReLU),
            in_keys=[("agents", "obs_action")], out_keys=[("agents", "state_action_value")])
        self.loss = DDPGLoss(actor, TensorDictSequential(joint, critic), delay_value=True,
                             loss_function="l2")
        self.loss.set_keys(state_action_value=("agents", "state_action_value"),
                           reward=("agents", "reward"), done=("agents", "done"),
                           terminated=("agents", "terminated"))
        self.loss.make_value_estimator(ValueEstimators.TD0, gamma=cfg.gamma)
        self.target = SoftUpdate(self.loss, tau=cfg.tau)
        self.a_opt = torch.optim.Adam(self.loss.actor_network_params.flatten_keys().values(),
                                      lr=cfg.actor_lr)
        self.c_opt = torch.optim.Adam(self.loss.value_network_params.flatten_keys().values(),
                                      lr=cfg.critic_lr)
        n = BUFFER
        agents = {"observation": torch.rand(n, m, d, generator=gen),
                  "action": torch.rand(n, m, a, generator=gen) * 2 - 1}
        nxt = {"observation": torch.rand(n, m, d, generator=gen),
               "reward": torch.rand(n, m, 1, generator=gen),
               "done": torch.zeros(n, m, 1, dtype=torch.bool),
               "terminated": torch.zeros(n, m, 1, dtype=torch.bool)}
        data = TensorDict({"agents": TensorDict(agents, [n, m]),
                           "next": TensorDict({"agents": TensorDict(nxt, [n, m])}, [n])}, [n])
        self.buffer = ReplayBuffer(storage=LazyTensorStorage(n), batch_size=cfg.batch_size)
        self.buffer.extend(data)
        self.clip = cfg.grad_clip_norm

    def update(self) -> None:
        # DDPGLoss detaches the critic's parameters in the actor loss: one backward serves both.
        out = self.loss(self.buffer.sample())
        for opt in (self.a_opt, self.c_opt):
            opt.zero_grad(set_to_none=True)
        (out["loss_actor"] + out["loss_value"]).backward()
        for opt in (self.a_opt, self.c_opt):
            if self.clip is not None:
                for g in opt.param_groups:
                    nn.utils.clip_grad_norm_(g["params"], self.clip)
            opt.step()
        self.target.step()


def maddpg_rates(seconds: float) -> dict[str, float]:
    cfg = TrainConfig()
    gen = torch.Generator().manual_seed(0)
    buf = random_buffer(PAPER_SPEC, BUFFER, gen)
    learner = Learner(cfg, PAPER_SPEC, torch.Generator().manual_seed(1))
    theirs = TorchRLMADDPG(cfg, PAPER_SPEC, gen)
    return rates({"mcec": lambda: learner.update(buf.sample(cfg.batch_size, gen)),
                  "torchrl": theirs.update}, seconds)


def env_rates(seconds: float, num_envs: int = 1024) -> dict[str, float]:
    from mcec.envs.torchrl import make_torchrl_env
    from mcec.envs.vector import make_vec_env

    trl, vec = make_torchrl_env(num_envs), make_vec_env(num_envs)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (num_envs, vec.num_agents, 3))
    trl.set_seed(0)
    td = trl.reset()
    vec.reset(seed=0)
    a32 = torch.as_tensor(actions, dtype=torch.float32)

    def trl_step() -> None:
        nonlocal td
        td.set(("agents", "action"), a32)
        td = trl.step_and_maybe_reset(td)[1]

    r = rates({"vec": lambda: vec.step(actions), "torchrl": trl_step}, seconds)
    return {k: v * num_envs for k, v in r.items()}


def mappo_rates(num_envs: int = 1024, steps: int = 64, rounds: int = 2) -> dict[str, float]:
    from mcec.algos.ppo import PPOTrainer
    from mcec.algos.resume import bssn_factory
    from mcec.config import load_env_config

    env_cfg = load_env_config("paper", {"scenario.episode_steps": steps})
    cfg = TrainConfig(algo="mappo", num_envs=num_envs, episodes=num_envs * rounds,
                      tensorboard=False)
    with tempfile.TemporaryDirectory() as tmp:
        trainer = PPOTrainer(cfg, bssn_factory(env_cfg), Path(tmp), env_cfg)
        trainer._round()  # warm-up: compilation and first allocations
        t0 = time.perf_counter()
        for _ in range(rounds):
            trainer._round()
        loop = rounds * num_envs * steps / (time.perf_counter() - t0)
        t0 = time.perf_counter()
        for _ in range(rounds):
            trainer.env.set_seed(0)
            trainer.collector.next()
        collect = rounds * num_envs * steps / (time.perf_counter() - t0)
    return {"loop": loop, "collect": collect}


def main(seconds: float = 2.0, threads: int = 1) -> int:
    configure_threads(threads)
    cfg = TrainConfig()
    r = maddpg_rates(seconds)
    print(f"MADDPG update, M={PAPER_SPEC.num_agents}, obs {PAPER_SPEC.obs_dim}, 64-64, batch "
          f"{cfg.batch_size}, torch threads {threads}")
    print(f"  mcec {r['mcec']:.1f} up/s, TorchRL DDPGLoss {r['torchrl']:.1f} up/s: "
          f"mcec / TorchRL = {r['mcec'] / r['torchrl']:.2f}x (target >= 1.5x)")
    e = env_rates(seconds)
    print("paper env, B = 1024, env-steps/s (one env-step = one slot of one environment)")
    print(f"  vec env {e['vec']:.0f}, TorchRL env {e['torchrl']:.0f}: TorchRL env costs "
          f"{100 * (e['vec'] / e['torchrl'] - 1):.0f}% over the vec env (target <= 20%)")
    p = mappo_rates()
    print("MAPPO on B = 1024 paper envs, 64-slot rounds, ppo defaults (10 epochs x 4 minibatches)")
    print(f"  whole loop {p['loop']:.0f} env-steps/s, collection alone {p['collect']:.0f} "
          f"env-steps/s (target >= 50,000); the paper's 2.5M transitions: "
          f"{2.5e6 / p['loop'] / 60:.1f} min of training, {2.5e6 / p['collect'] / 60:.1f} min "
          "of collection")
    return 0
