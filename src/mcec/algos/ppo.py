"""MAPPO and IPPO from TorchRL's parts, on the batched simulator; writes the same run folder as
:class:`mcec.algos.trainer.Trainer`.

Parts (TorchRL 0.14): :class:`torchrl.modules.MultiAgentMLP` for the actors (one network per UAV
unless ``network.share_parameters``) and the critics (centralised over the joint observation for
MAPPO, or over the global state with ``critic_input: state``; local for IPPO), a
:class:`torchrl.modules.TanhNormal` policy with a learned, state-independent scale,
:class:`torchrl.objectives.multiagent.MAPPOLoss` / :class:`~torchrl.objectives.multiagent.IPPOLoss`
(clipped PPO with GAE and normalised advantages), and a :class:`torchrl.collectors.Collector`
over :class:`mcec.envs.torchrl.BSSNTorchRLEnv`.

Rounds, as in the off-policy trainer: round k plays ``episode_steps`` batched steps from a reset
seeded with :func:`mcec.algos.trainer.round_seed` (one episode in each of the ``num_envs`` envs,
B x T transitions), then ``ppo.epochs`` passes of ``ppo.minibatches`` minibatches over them.
Checkpoints fall between rounds and hold the networks, Adam's state, the minibatch generator and
torch's global generator (the collector's actions are drawn from it), so a resumed run repeats
the uninterrupted one exactly on the CPU.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml
from tensordict.nn import TensorDictModule
from torch import nn
from torchrl.collectors import Collector
from torchrl.modules import MaskedCategorical, ProbabilisticActor, TanhNormal
from torchrl.objectives.multiagent import IPPOLoss, MAPPOLoss

from mcec.algos import resume
from mcec.algos.checkpoint import CheckpointError, checkpoint_name, save_checkpoint
from mcec.algos.config import TrainConfig
from mcec.algos.guards import TrainingDiverged, check_device
from mcec.algos.logger import RunLogger
from mcec.algos.loop import record_evaluation, run_rounds, validate
from mcec.algos.policy import LearnedPolicy, TargetPolicy
from mcec.algos.ppo_config import CloneConfig
from mcec.algos.ppo_networks import DeterministicActor, actor_net, critic_net
from mcec.algos.resume import EnvFactory
from mcec.algos.rollout import held_out_seeds
from mcec.algos.threads import configure_threads
from mcec.algos.trainer import round_seed
from mcec.algos.vecenv import AgentSpec, fingerprint_mismatch, space_fingerprint
from mcec.config import EnvConfig
from mcec.envs.torchrl import BSSNTorchRLEnv, VecTorchRLEnv
from mcec.version import __version__

__all__ = ["PPOTrainer"]
STAT_KEYS = ("loss_objective", "loss_critic", "loss_entropy", "entropy", "clip_fraction", "kl")
"""Learner statistics logged per round (means over the round's minibatches)."""


class PPOTrainer:
    """MAPPO (``cfg.algo == "mappo"``) or IPPO (``"ippo"``); the arguments are
    :class:`mcec.algos.trainer.Trainer`'s. On the BSSN env (``env_cfg`` given) it trains on
    :class:`~mcec.envs.torchrl.BSSNTorchRLEnv`; elsewhere on ``make_env``'s vec env through
    :class:`~mcec.envs.torchrl.VecTorchRLEnv`."""

    def __init__(self, cfg: TrainConfig, make_env: EnvFactory, run_dir: Path,
                 env_cfg: EnvConfig | None = None, progress: bool = False,
                 _resume_episode: int | None = None) -> None:
        if not cfg.on_policy:
            raise ValueError(f"PPOTrainer trains mappo and ippo, not {cfg.algo}")
        self.cfg, self.make_env, self.run_dir = cfg, make_env, Path(run_dir)
        self.env_cfg, self.progress = env_cfg, progress
        if env_cfg is not None:
            from mcec.evaluation.seeds import check_train_layout

            check_train_layout(env_cfg.scenario.layout, env_cfg.scenario.layout_seed)
        if _resume_episode is None:
            _warn_partial(cfg)
        configure_threads(cfg.torch_threads)
        check_device(cfg.device)
        vec = make_env(1)
        self.spec, self.spaces = AgentSpec.of(vec), space_fingerprint(vec)
        box = vec.single_action_space
        self.low, self.high = float(np.min(box.low)), float(np.max(box.high))
        self.target = cfg.action_mode != "velocity"
        if cfg.ppo.delivery_reward and env_cfg is None:
            raise ValueError("ppo.delivery_reward needs the BSSN env (its nodes)")
        if self.target and env_cfg is None:
            raise ValueError(f"action_mode: {cfg.action_mode} needs the BSSN env (its nodes and "
                             "depots)")
        self.env: BSSNTorchRLEnv | VecTorchRLEnv = (
            BSSNTorchRLEnv(env_cfg, cfg.num_envs, actions=cfg.action_mode,
                           delivery_weight=cfg.ppo.delivery_reward,
                           job_level=cfg.ppo.job_level)
            if env_cfg is not None else VecTorchRLEnv(make_env(cfg.num_envs)))
        if self.target:
            k = int(self.env.num_choices)
            self.spec = AgentSpec(self.spec.num_agents, self.spec.obs_dim, k, self.spec.state_dim)
            self.spaces = target_fingerprint(self.spaces, k, cfg.action_mode)
        steps = getattr(self.env, "episode_steps", None)
        if steps is None:
            raise ValueError("the env must say its episode length (attribute episode_steps)")
        self.episode_steps = int(steps)
        s_torch, s_batch = np.random.SeedSequence(cfg.seed).spawn(2)
        torch.manual_seed(int(s_torch.generate_state(1, np.uint32)[0]))
        self.gen = torch.Generator().manual_seed(int(s_batch.generate_state(1, np.uint32)[0]))
        self.net = actor_net(cfg, self.spec, env_cfg)
        action_spec = self.env.full_action_spec[("agents", "action")]
        if self.target:  # logits over the K choices, the unavailable ones masked out
            self.policy_module = ProbabilisticActor(
                TensorDictModule(self.net, in_keys=[("agents", "observation")],
                                 out_keys=[("agents", "logits")]),
                spec=action_spec, in_keys={"logits": ("agents", "logits"),
                                           "mask": ("agents", "action_mask")},
                out_keys=[("agents", "action")], distribution_class=MaskedCategorical,
                return_log_prob=True)
        else:
            self.policy_module = ProbabilisticActor(
                TensorDictModule(self.net, in_keys=[("agents", "observation")],
                                 out_keys=[("agents", "loc"), ("agents", "scale")]),
                spec=action_spec, in_keys=[("agents", "loc"), ("agents", "scale")],
                out_keys=[("agents", "action")], distribution_class=TanhNormal,
                distribution_kwargs={"low": self.low, "high": self.high},
                return_log_prob=True)
        self.critic_net, critic_key = critic_net(cfg, self.spec)
        critic = TensorDictModule(self.critic_net, in_keys=[critic_key],
                                  out_keys=[("agents", "state_value")])
        loss_cls = MAPPOLoss if cfg.algo == "mappo" else IPPOLoss
        self.loss = loss_cls(self.policy_module, critic, clip_epsilon=cfg.ppo.clip_epsilon,
                             entropy_coeff=cfg.ppo.entropy_coef, critic_coeff=cfg.ppo.critic_coef,
                             loss_critic_type="l2")
        self.loss.set_keys(reward=("agents", "reward"), action=("agents", "action"),
                           value=("agents", "state_value"), done="done", terminated="terminated")
        self.loss.make_value_estimator(gamma=cfg.gamma, lmbda=cfg.ppo.gae_lambda)
        self.optim = torch.optim.Adam(self.loss.parameters(), lr=cfg.ppo.lr)
        self.collector = Collector(self.env, self.policy_module,
                                   frames_per_batch=cfg.num_envs * self.episode_steps,
                                   total_frames=-1, reset_at_each_iter=True,
                                   auto_register_policy_transforms=False)
        self.episodes = self.env_steps = self.rounds = self.updates = 0
        self.wall_s = 0.0
        self.cloned: dict[str, float] = {}
        if cfg.ppo.clone is not None and _resume_episode is None:
            self.cloned = self._clone(cfg.ppo.clone)
        self.last_eval: dict[str, float] = {}
        self.last_eval_episode = self.last_save_episode = -1
        self.best_score: tuple[float, ...] | None = None
        self.best_episode = -1
        if _resume_episode is None:
            self.run_dir.mkdir(parents=True, exist_ok=True)
            (self.run_dir / "config.yaml").write_text(yaml.safe_dump(self._config(),
                                                                     sort_keys=False))
            if self.cloned:
                (self.run_dir / "clone.json").write_text(json.dumps(self.cloned, indent=2) + "\n")
        self.logger = RunLogger(self.run_dir, cfg.tensorboard, _resume_episode)

    def _clone(self, clone: CloneConfig) -> dict[str, float]:
        """Fit the policy to the heuristic's decisions (:mod:`mcec.algos.clone`) on
        demonstration rounds seeded just below the training rounds' first block."""
        from mcec.algos import clone as bc

        if self.env_cfg is None:
            raise ValueError("ppo.clone needs the BSSN env (a heuristic to play it)")
        b = self.cfg.num_envs
        seeds = [round_seed(self.cfg.seed, -1 - r, b) for r in range(clone.rounds)]
        demos = bc.collect(clone, self.env_cfg, b, seeds, jobs=self.cfg.action_mode == "job")
        seed = int(np.random.SeedSequence([self.cfg.seed, 1]).generate_state(1, np.uint32)[0])
        stats = bc.fit(self.net, demos, clone, seed)
        stats.update({f"teacher_{k}": v for k, v in demos.teacher.items()
                      if k in ("survival_rate", "avg_residual_energy_j", "episode_reward")})
        return stats

    def _config(self) -> dict[str, Any]:
        return {"train": self.cfg.model_dump(mode="json"),
                "env": self.env_cfg.model_dump(mode="json") if self.env_cfg else None}

    @classmethod
    def resume(cls, path: Path, make_env: EnvFactory | None = None,
               progress: bool = False) -> PPOTrainer:
        """Continue a run from its newest checkpoint, as :meth:`Trainer.resume`."""
        run_dir, ckpt, payload = resume.locate(Path(path))
        if ckpt is None or payload is None:
            cfg, env_cfg = resume.configs(resume.read_config(run_dir), run_dir)
            factory = resume.factory(make_env, env_cfg, run_dir)
            resume.restart(run_dir)
            return cls(cfg, factory, run_dir, env_cfg, progress)
        cfg, env_cfg = resume.configs(payload["config"], ckpt)
        trainer = cls(cfg, resume.factory(make_env, env_cfg, ckpt), run_dir, env_cfg, progress,
                      _resume_episode=int(payload["counters"]["episodes"]))
        diff = fingerprint_mismatch(payload["spaces"], trainer.spaces)
        if diff:
            raise CheckpointError(f"{ckpt}: the checkpoint's spaces do not match the "
                                  "environment: " + "; ".join(diff))
        trainer.load_state_dict(payload)
        resume.abandon_newer(ckpt)
        return trainer

    # ------------------------------------------------------------------ loop
    def train(self) -> dict[str, float]:
        """Run until ``cfg.episodes`` episodes; returns the final evaluation."""
        cfg = self.cfg
        run_rounds(self)
        summary = {"episodes": self.episodes, "env_steps": self.env_steps,
                   "updates": self.updates, "wall_s": round(self.wall_s, 2),
                   "env_steps_per_s": round(self.env_steps / max(self.wall_s, 1e-9), 1),
                   "final_eval": self.last_eval,
                   "best_episode": self.best_episode if cfg.evaluation.keep_best else None}
        (self.run_dir / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        return self.last_eval

    def _round(self) -> tuple[list[dict[str, Any]], dict[str, float]]:
        """Collect B x T transitions from a seeded reset, then the PPO epochs over them."""
        cfg, b = self.cfg, self.cfg.num_envs
        self.env.set_seed(round_seed(cfg.seed, self.rounds, b))
        data = self.collector.next()  # (B, T), reset at the start of the iteration
        self.env_steps += int(data.numel())
        done = data.get(("next", "done")).reshape(data.shape)
        rows = []
        ended = data.get(("next", "episode"))[done].double().cpu().numpy()
        for values in ended:
            self.episodes += 1
            row: dict[str, Any] = {"episode": self.episodes, "env_steps": self.env_steps,
                                   "updates": self.updates}
            row.update({k: float(v) for k, v in zip(self.env.episode_keys, values, strict=True)})
            rows.append(row)
        with torch.no_grad():
            self.loss.value_estimator(data, params=self.loss.critic_network_params,
                                      target_params=self.loss.target_critic_network_params)
        flat = data.reshape(-1)
        if cfg.action_mode == "job":
            # Only frames where some UAV decides carry a gradient: a busy UAV's mask allows one
            # choice (probability 1). The advantages above used every frame.
            mask = flat.get(("agents", "action_mask"))
            flat = flat[(mask.sum(-1) > 1).any(-1)]
        sums = {k: 0.0 for k in STAT_KEYS}
        n = 0
        # A cloned start: the first rounds fit the value network alone (ppo.clone.critic_rounds).
        critic_only = cfg.ppo.clone.critic_rounds if cfg.ppo.clone is not None else 0
        for _ in range(cfg.ppo.epochs):
            perm = torch.randperm(flat.shape[0], generator=self.gen)
            for idx in perm.chunk(cfg.ppo.minibatches):
                out = self.loss(flat[idx])
                total = (out["loss_critic"] if self.rounds < critic_only
                         else out["loss_objective"] + out["loss_critic"] + out["loss_entropy"])
                if not torch.isfinite(total):
                    raise self._diverged("the PPO losses are")
                self.optim.zero_grad(set_to_none=True)
                total.backward()
                if cfg.grad_clip_norm is not None:
                    nn.utils.clip_grad_norm_(self.loss.parameters(), cfg.grad_clip_norm)
                self.optim.step()
                for k in STAT_KEYS:
                    key = "kl_approx" if k == "kl" else k
                    if key in out:
                        sums[k] += float(out[key].detach().mean())
                n += 1
        self.updates += n
        self.rounds += 1
        return rows, {k: v / max(n, 1) for k, v in sums.items()}

    def _diverged(self, what: str) -> TrainingDiverged:
        return TrainingDiverged(f"training diverged after {self.episodes} episodes: {what} not "
                                "finite (lower ppo.lr)")

    # ------------------------------------------------------------------ evaluation
    def policy(self) -> LearnedPolicy:
        if self.target:
            assert self.env_cfg is not None
            return TargetPolicy(self.net, f"{self.cfg.algo}@{self.episodes}", self.spec.obs_dim,
                                self.spec.num_agents, self.env_cfg, self.cfg.device,
                                jobs=self.cfg.action_mode == "job",
                                sample_seed=(self.cfg.seed if self.cfg.ppo.eval_choice == "sample"
                                             else None), job_level=self.cfg.ppo.job_level)
        actor = DeterministicActor(self.net, torch.full((self.spec.act_dim,), self.low),
                                   torch.full((self.spec.act_dim,), self.high))
        return LearnedPolicy(actor, f"{self.cfg.algo}@{self.episodes}", self.spec.obs_dim,
                             self.spec.num_agents, self.env_cfg, self.cfg.device)

    def evaluate(self) -> dict[str, float]:
        """The deterministic policy on the validation seeds; logged to eval.csv."""
        res = validate(self.policy(), self.env_cfg, self.make_env,
                       held_out_seeds(self.cfg.evaluation.episodes))
        return record_evaluation(self, res, self.state_dict)

    # ------------------------------------------------------------------ state
    def state_dict(self) -> dict[str, Any]:
        return {
            "config": self._config(), "spaces": self.spaces,
            "action_bounds": (self.low, self.high),
            "learner": {"actor": self.net.state_dict(), "critic": self.critic_net.state_dict(),
                        "optimizer": self.optim.state_dict()},
            "rng": {"torch": torch.get_rng_state(), "batches": self.gen.get_state()},
            "counters": {"episodes": self.episodes, "env_steps": self.env_steps,
                         "rounds": self.rounds, "updates": self.updates, "wall_s": self.wall_s,
                         "last_eval_episode": self.last_eval_episode,
                         "best_episode": self.best_episode,
                         "best_score": list(self.best_score) if self.best_score else None},
            "last_eval": dict(self.last_eval),
            "versions": {"mcec": __version__, "torch": str(torch.__version__)},
        }

    def load_state_dict(self, d: dict[str, Any]) -> None:
        from mcec.algos.checkpoint import load_weights

        load_weights(self.net, d["learner"]["actor"], "checkpoint", "actor")
        load_weights(self.critic_net, d["learner"]["critic"], "checkpoint", "critic")
        self.optim.load_state_dict(d["learner"]["optimizer"])
        torch.set_rng_state(d["rng"]["torch"])
        self.gen.set_state(d["rng"]["batches"])
        c = d["counters"]
        self.episodes, self.env_steps, self.rounds = c["episodes"], c["env_steps"], c["rounds"]
        self.updates, self.wall_s = c["updates"], c["wall_s"]
        self.last_eval_episode, self.best_episode = c["last_eval_episode"], c["best_episode"]
        self.best_score = tuple(float(x) for x in c["best_score"]) if c["best_score"] else None
        self.last_eval = dict(d.get("last_eval") or {})
        self.last_save_episode = self.episodes

    def save(self) -> Path:
        path = self.run_dir / "checkpoints" / checkpoint_name(self.episodes)
        self.last_save_episode = self.episodes
        return save_checkpoint(path, self.state_dict(), keep=self.cfg.checkpoints.keep)


def target_fingerprint(spaces: dict[str, Any], k: int, mode: str = "target") -> dict[str, Any]:
    """The fingerprint of a target- or job-action env: the velocity env's, with the K
    choices."""
    return {**spaces, "action_shape": [], "action_bounds": f"discrete-{k}", "actions": mode}


def _warn_partial(cfg: TrainConfig) -> None:
    if cfg.played_episodes != cfg.episodes:
        warnings.warn(f"episodes={cfg.episodes} is not a multiple of num_envs={cfg.num_envs}: "
                      f"the run plays {cfg.played_episodes} episodes (whole rounds)",
                      UserWarning, stacklevel=3)
