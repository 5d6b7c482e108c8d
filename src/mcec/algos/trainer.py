"""The training loop of Algorithm 1 over B parallel environments, with evaluation, logging,
checkpoints and exact resume.

Rounds: training proceeds in rounds of T = ``episode_steps`` batched steps. Each round starts with
``env.reset(seed=...)`` from a seed that depends only on (``cfg.seed``, round index), so a round is
a pure function of the trainer state at its start, and checkpoints are taken between rounds: a run
resumed from a checkpoint replays exactly what the uninterrupted run did. An env that terminates
inside a round autoresets and plays on; the round's end cuts that episode, which is stored as a
bootstrapped (non-terminal) transition and not logged as an episode.

Counters are in env steps summed over the parallel environments (transitions): warm-up, noise
annealing and the update-to-data ratio all use them.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml

from mcec.algos import resume
from mcec.algos.buffer import ReplayBuffer
from mcec.algos.checkpoint import CheckpointError, checkpoint_name, save_checkpoint
from mcec.algos.config import TrainConfig
from mcec.algos.diagnostics import q_calibration
from mcec.algos.features import make_features
from mcec.algos.guards import (
    TrainingDiverged,
    check_buffer_memory,
    check_device,
    check_network_memory,
)
from mcec.algos.learner import Learner
from mcec.algos.logger import RunLogger
from mcec.algos.loop import record_evaluation, run_rounds, selection_score, validate
from mcec.algos.noise import ExplorationNoise
from mcec.algos.nstep import NStepAccumulator, Step, Transition
from mcec.algos.policy import LearnedPolicy
from mcec.algos.resume import EnvFactory, bssn_factory
from mcec.algos.rollout import held_out_seeds
from mcec.algos.threads import configure_threads
from mcec.algos.vecenv import AgentSpec, fingerprint_mismatch, space_fingerprint
from mcec.algos.wrappers import Guided, wrap_for_training
from mcec.config import EnvConfig
from mcec.version import __version__

__all__ = ["EnvFactory", "Trainer", "bssn_factory", "round_seed", "selection_score"]
STAT_KEYS = ("critic_loss", "actor_loss", "q", "q_target", "cql_gap", "prior_kl")
"""Learner statistics logged per round (means over the round's updates)."""
CALIBRATION_SEEDS = 4
"""Evaluation episodes on which the critic's values are compared with realised returns."""


def round_seed(seed: int, round_index: int, num_envs: int) -> int:
    """Env seed of a training round: env b gets this + b, and all of them stay below
    :data:`mcec.evaluation.TRAIN_SEED_LIMIT`, so evaluation seeds are never trained on."""
    from mcec.evaluation import TRAIN_SEED_LIMIT, check_train_seeds

    span = TRAIN_SEED_LIMIT - num_envs + 1
    if span < 1:
        raise ValueError(f"num_envs {num_envs} exceeds the training seed range")
    # Consecutive rounds use consecutive, disjoint seed blocks; training seeds start far apart.
    base = (seed * 104_729 + round_index * num_envs) % span
    check_train_seeds(base, num_envs)
    return base


class Trainer:
    """MADDPG / IDDPG / MATD3 on a batched multi-agent env; writes a run folder.

    Args:
        cfg: training configuration.
        make_env: ``n -> VecEnv`` with n environments (training and, without ``env_cfg``,
            evaluation).
        run_dir: the run folder (created).
        env_cfg: the BSSN config, when training on BSSN: stored in the run's config and used to
            evaluate through :func:`mcec.algos.rollout.evaluate_bssn`.
        progress: show a progress bar.
    """

    def __init__(self, cfg: TrainConfig, make_env: EnvFactory, run_dir: Path,
                 env_cfg: EnvConfig | None = None, progress: bool = False,
                 _resume_episode: int | None = None) -> None:
        self.cfg, self.make_env, self.run_dir = cfg, make_env, Path(run_dir)
        self.env_cfg, self.progress = env_cfg, progress
        if env_cfg is not None:
            from mcec.evaluation.seeds import check_train_layout

            check_train_layout(env_cfg.scenario.layout, env_cfg.scenario.layout_seed)
        if cfg.played_episodes != cfg.episodes and _resume_episode is None:
            warnings.warn(f"episodes={cfg.episodes} is not a multiple of num_envs="
                          f"{cfg.num_envs}: the run plays {cfg.played_episodes} episodes "
                          "(whole rounds)", UserWarning, stacklevel=2)
        configure_threads(cfg.torch_threads)
        check_device(cfg.device)
        features = make_features(cfg, env_cfg)  # refuses the BSSN aids without the env config
        self.env = wrap_for_training(make_env(cfg.num_envs), cfg, env_cfg)
        self.guided = self.env if isinstance(self.env, Guided) else None
        self.spec = AgentSpec.of(self.env)
        check_buffer_memory(cfg, self.spec)
        check_network_memory(cfg, self.spec)
        self.spaces = space_fingerprint(self.env)
        steps = getattr(self.env, "episode_steps", None)
        if steps is None and env_cfg is not None:
            steps = env_cfg.scenario.episode_steps
        if steps is None:
            raise ValueError("the env must say its episode length (attribute episode_steps)")
        self.episode_steps = int(steps)
        s_torch, s_explore, s_noise = np.random.SeedSequence(cfg.seed).spawn(3)
        gen = torch.Generator().manual_seed(int(s_torch.generate_state(1, np.uint32)[0]))
        self.learner = Learner(cfg, self.spec, gen, cfg.device, features)
        uses_state = cfg.critic_scope == "joint" and cfg.critic_input == "state"
        self.buffer = ReplayBuffer(cfg.buffer_size, self.spec.num_agents, self.spec.obs_dim,
                                   self.spec.act_dim, self.spec.state_dim if uses_state else None,
                                   cfg.device, discounts=cfg.experimental.n_step > 1)
        n = cfg.experimental.n_step
        self.nstep = NStepAccumulator(n, cfg.gamma, cfg.num_envs) if n > 1 else None
        self.rng = np.random.default_rng(s_explore)
        shape = (cfg.num_envs, self.spec.num_agents, self.spec.act_dim)
        total = cfg.episodes * self.episode_steps
        self.noise = ExplorationNoise(cfg.noise, shape, total, np.random.default_rng(s_noise))
        self.episodes = self.env_steps = self.rounds = self.learn_steps = self.updates = 0
        self.wall_s = 0.0
        self.last_eval: dict[str, float] = {}
        self.last_eval_episode = self.last_save_episode = -1
        self.best_score: tuple[float, ...] | None = None
        self.best_episode = -1
        if _resume_episode is None:
            self._write_config()
        self.logger = RunLogger(self.run_dir, cfg.tensorboard, _resume_episode)

    # ------------------------------------------------------------------ setup
    def _write_config(self) -> None:
        self.run_dir.mkdir(parents=True, exist_ok=True)
        resolved = {"train": self.cfg.model_dump(mode="json"),
                    "env": self.env_cfg.model_dump(mode="json") if self.env_cfg else None}
        (self.run_dir / "config.yaml").write_text(yaml.safe_dump(resolved, sort_keys=False))

    @classmethod
    def resume(cls, path: Path, make_env: EnvFactory | None = None,
               progress: bool = False) -> Trainer:
        """Continue a run from its newest checkpoint (``path`` a run folder) or from a given
        checkpoint file inside ``RUN/checkpoints`` (:mod:`mcec.algos.resume`)."""
        run_dir, ckpt, payload = resume.locate(Path(path))
        if ckpt is None or payload is None:  # killed before its first checkpoint
            cfg, env_cfg = resume.configs(resume.read_config(run_dir), run_dir)
            factory = resume.factory(make_env, env_cfg, run_dir)
            resume.restart(run_dir)  # only once the config is known to be good
            return cls(cfg, factory, run_dir, env_cfg, progress)
        cfg, env_cfg = resume.configs(payload["config"], ckpt)
        episodes = int(payload["counters"]["episodes"])
        trainer = cls(cfg, resume.factory(make_env, env_cfg, ckpt), run_dir, env_cfg, progress,
                      _resume_episode=episodes)
        diff = fingerprint_mismatch(payload["spaces"], trainer.spaces)
        if diff:
            raise CheckpointError(f"{ckpt}: the checkpoint's spaces do not match the "
                                  "environment: " + "; ".join(diff))
        trainer.load_state_dict(payload, ckpt)
        resume.abandon_newer(ckpt)
        return trainer

    # ------------------------------------------------------------------ loop
    def train(self) -> dict[str, float]:
        """Run until ``cfg.episodes`` episodes; returns the final evaluation."""
        cfg = self.cfg
        run_rounds(self)
        self._write_summary()
        if self.updates == 0 and cfg.episodes > 0:
            msg = (f"no update ran: {self.env_steps} env steps of training, and learning starts "
                   f"after warmup_steps = {cfg.warmup_steps}; the policy is the untrained one "
                   "(raise episodes or lower warmup_steps)")
            warnings.warn(msg, RuntimeWarning, stacklevel=2)
        return self.last_eval

    def _round(self) -> tuple[list[dict[str, Any]], dict[str, float]]:
        """T batched steps from a fresh, seeded reset (Algorithm 1 lines 8-29, for B envs)."""
        cfg, env, b = self.cfg, self.env, self.cfg.num_envs
        obs, info = env.reset(seed=round_seed(cfg.seed, self.rounds, b))
        state = info["state"]
        self.noise.reset(np.ones(b, dtype=bool))
        rows: list[dict[str, Any]] = []
        sums: dict[str, torch.Tensor] = {}
        counts: dict[str, int] = {}
        store_state = self.buffer.state is not None
        for _ in range(self.episode_steps):
            warm = self.env_steps < cfg.warmup_steps
            if warm and self.guided is None:
                actions = self.rng.uniform(-1.0, 1.0, self.noise.shape)
            else:  # eq. 16: mu_j(o_j) + xi_j, kept inside the action bounds
                actions = np.clip(self.learner.act(obs) + self.noise.sample(self.env_steps),
                                  -1.0, 1.0)
            if self.guided is not None:  # the warm-up is the controller's in every env
                self.guided.n = b if warm else cfg.guided_envs
            sigma = self.noise.sigma(self.env_steps)
            played = actions[self.guided.n:] if self.guided is not None else actions
            if not np.isfinite(played).all():  # the rows a controller replaces do not count
                raise self._diverged("the actor's actions are")
            next_obs, rewards, term, _, infos = env.step(actions)
            if self.guided is not None:  # store what the controller played
                actions = infos["actor_actions"]
                if not np.isfinite(actions).all():
                    raise self._diverged(f"{cfg.warmup_controller}'s actions are")
            # Store the *true* next observation (final_observation where an env just ended) and
            # only termination as terminal: truncation at the step limit bootstraps.
            done = infos["episode_done"]
            self._store(Step(obs, actions, rewards, infos["final_observation"], term,
                             state if store_state else None,
                             infos["final_state"] if store_state else None, done=done))
            self.env_steps += b
            if done.any():
                self.noise.reset(done)
                for i in np.flatnonzero(done):
                    self.episodes += 1
                    row = {"episode": self.episodes, "env_steps": self.env_steps,
                           "updates": self.updates, "sigma": round(sigma, 6)}
                    row.update({k: float(v[i]) for k, v in infos["episode"].items()})
                    rows.append(row)
            obs, state = next_obs, infos["state"]
            if len(self.buffer) >= cfg.learning_starts:
                self.learn_steps += b
                due = int(cfg.utd_ratio * self.learn_steps) - self.updates
                for _ in range(due):
                    out = self.learner.update(self.buffer.sample(cfg.batch_size,
                                                                 self.learner.gen))
                    for k, v in out.items():
                        sums[k] = sums[k] + v if k in sums else v
                        counts[k] = counts.get(k, 0) + 1
                self.updates += max(due, 0)
        if self.nstep is not None:  # the next round resets every env: a truncation
            self._add(self.nstep.flush())
        self.rounds += 1
        stats = {k: float("nan") for k in STAT_KEYS}  # fixed CSV columns, NaN before learning
        stats.update({k: float(v) / counts[k] for k, v in sums.items()})
        bad = sorted(k for k in sums if not np.isfinite(stats[k]))
        if bad:
            raise self._diverged(", ".join(bad) + " are")
        return rows, stats

    def _diverged(self, what: str) -> TrainingDiverged:
        kept = (f"the last checkpoint, after episode {self.last_save_episode}, is kept in "
                f"{self.run_dir / 'checkpoints'}" if self.last_save_episode >= 0
                else "no checkpoint had been written")
        return TrainingDiverged(f"training diverged after {self.episodes} episodes: {what} not "
                                f"finite (lower the learning rates or the reward scale); {kept}")

    def _store(self, step: Step) -> None:
        """Step t into the buffer: as it is, or as the n-step transitions complete at t."""
        if self.nstep is None:
            self.buffer.add(step.obs, step.actions, step.rewards, step.next_obs,
                            step.terminated, step.state, step.next_state)
            return
        self._add(self.nstep.push(step))

    def _add(self, transitions: list[Transition]) -> None:
        for tr in transitions:
            self.buffer.add(tr.obs, tr.actions, tr.rewards, tr.next_obs, tr.terminated,
                            tr.state, tr.next_state, tr.discount)

    # ------------------------------------------------------------------ evaluation
    def policy(self) -> LearnedPolicy:
        return LearnedPolicy(self.learner.actor, f"{self.cfg.algo}@{self.episodes}",
                             self.spec.obs_dim, self.spec.num_agents, self.env_cfg,
                             self.cfg.device, hover=self.cfg.hover_deadzone)

    def eval_seeds(self) -> list[int]:
        return held_out_seeds(self.cfg.evaluation.episodes)

    def evaluate(self) -> dict[str, float]:
        """Deterministic actors on the held-out seeds; logged to eval.csv and TensorBoard, with
        the critic's calibration on the first :data:`CALIBRATION_SEEDS` of them
        (:func:`mcec.algos.diagnostics.q_calibration`)."""
        seeds = self.eval_seeds()
        res = validate(self.policy(), self.env_cfg, self.make_env, seeds)
        few = seeds[:CALIBRATION_SEEDS]
        res.update(q_calibration(self.learner, self.make_env(len(few)), few, self.cfg.gamma,
                                 self.cfg.hover_deadzone,
                                 self.episode_steps))
        return record_evaluation(self, res, lambda: self.state_dict(False))

    # ------------------------------------------------------------------ state
    def state_dict(self, with_buffer: bool | None = None) -> dict[str, Any]:
        """Everything needed to continue exactly (see :mod:`mcec.algos.checkpoint`)."""
        with_buffer = self.cfg.checkpoints.save_buffer if with_buffer is None else with_buffer
        return {
            "config": {"train": self.cfg.model_dump(mode="json"),
                       "env": self.env_cfg.model_dump(mode="json") if self.env_cfg else None},
            "spaces": self.spaces,
            "learner": self.learner.state_dict(),
            "noise": self.noise.state_dict(),
            "rng": {"explore": self.rng.bit_generator.state},
            "counters": {"episodes": self.episodes, "env_steps": self.env_steps,
                         "rounds": self.rounds, "learn_steps": self.learn_steps,
                         "updates": self.updates, "wall_s": self.wall_s,
                         "last_eval_episode": self.last_eval_episode,
                         "best_episode": self.best_episode,
                         "best_score": list(self.best_score) if self.best_score else None},
            "last_eval": dict(self.last_eval),
            "buffer": self.buffer.state_dict() if with_buffer else None,
            "versions": {"mcec": __version__, "torch": str(torch.__version__)},
        }

    def load_state_dict(self, d: dict[str, Any], source: object = "checkpoint") -> None:
        self.learner.load_state_dict(d["learner"], source)
        self.noise.load_state_dict(d["noise"])
        self.rng.bit_generator.state = d["rng"]["explore"]
        c = d["counters"]
        self.episodes, self.env_steps, self.rounds = c["episodes"], c["env_steps"], c["rounds"]
        self.learn_steps, self.updates, self.wall_s = c["learn_steps"], c["updates"], c["wall_s"]
        self.last_eval_episode = c.get("last_eval_episode", -1)
        self.best_episode = c.get("best_episode", -1)
        best = c.get("best_score")
        self.best_score = tuple(float(x) for x in best) if best else None
        self.last_eval = dict(d.get("last_eval") or {})
        self.last_save_episode = self.episodes
        if d.get("buffer") is not None:
            self.buffer.load_state_dict(d["buffer"])
        elif self.learn_steps > 0:
            import warnings

            warnings.warn("checkpoint has no replay buffer: the resumed run starts with an "
                          "empty one and will not match an uninterrupted run", stacklevel=2)

    def save(self) -> Path:
        """Checkpoint now (between rounds); keeps the newest ``checkpoints.keep``."""
        path = self.run_dir / "checkpoints" / checkpoint_name(self.episodes)
        self.last_save_episode = self.episodes
        return save_checkpoint(path, self.state_dict(), keep=self.cfg.checkpoints.keep)

    def _write_summary(self) -> None:
        summary = {"episodes": self.episodes, "env_steps": self.env_steps,
                   "updates": self.updates, "wall_s": round(self.wall_s, 2),
                   "env_steps_per_s": round(self.env_steps / max(self.wall_s, 1e-9), 1),
                   "final_eval": self.last_eval,
                   "best_episode": self.best_episode if self.cfg.evaluation.keep_best else None}
        (self.run_dir / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")

