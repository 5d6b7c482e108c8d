"""Simulator throughput: agent-steps per second of the batched core and the PettingZoo adapter,
with PettingZoo's MPE ``simple_spread_v4`` (package ``mpe2``) measured in the same run as the
reference."""

from __future__ import annotations

import numpy as np

from mcec.bench.timing import rate


def core_rate(num_envs: int, seconds: float, backend: str = "auto") -> float:
    """Agent-steps/s of :class:`mcec.sim.core.BatchedCore` on the paper preset (N=40, M=3)."""
    from mcec.config import load_env_config
    from mcec.sim.core import BatchedCore

    core = BatchedCore(load_env_config("paper"), num_envs, backend=backend)  # type: ignore[arg-type]
    core.seed(list(range(num_envs)))
    core.reset()
    acts = np.random.default_rng(0).uniform(-1, 1, size=(64, num_envs, core.m, 3))
    k = [0]

    def step() -> None:
        if k[0] % 500 == 499:
            core.reset()
        core.step(acts[k[0] % 64])
        k[0] += 1

    return rate(step, seconds, num_envs * core.m)


def vec_rate(num_envs: int, seconds: float) -> float:
    """Agent-steps/s of :class:`mcec.envs.BSSNVecEnv` (validation, autoreset, global state)."""
    from mcec.envs import make_vec_env

    env = make_vec_env(num_envs, "paper")
    env.reset(seed=0)
    acts = np.random.default_rng(0).uniform(-1, 1, size=(64, num_envs, env.num_agents, 3))
    k = [0]

    def step() -> None:
        env.step(acts[k[0] % 64])
        k[0] += 1

    return rate(step, seconds, num_envs * env.num_agents)


def parallel_rate(seconds: float) -> float:
    """Agent-steps/s of the PettingZoo adapter ``mcec.make_env()`` (resetting when done)."""
    from mcec.envs import make_env

    env = make_env()
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    acts = [{a: rng.uniform(-1, 1, 3).astype(np.float32) for a in env.possible_agents}
            for _ in range(64)]
    k = [0]

    def step() -> None:
        if not env.agents:
            env.reset()
        env.step(acts[k[0] % 64])
        k[0] += 1

    return rate(step, seconds, len(env.possible_agents))


def mpe_rate(seconds: float) -> float | None:
    """Agent-steps/s of MPE ``simple_spread_v4`` (3 agents, continuous actions), or None."""
    try:
        from mpe2 import simple_spread_v4
    except ImportError:
        return None
    env = simple_spread_v4.parallel_env(continuous_actions=True, max_cycles=25)
    env.reset(seed=0)
    agents = list(env.possible_agents)
    acts = {a: env.action_space(a).sample() for a in agents}

    def step() -> None:
        if not env.agents:
            env.reset()
        env.step(acts)

    return rate(step, seconds, len(agents))


def main(seconds: float = 2.0) -> int:
    from rich.console import Console
    from rich.table import Table

    from mcec.sim import kernel

    rows: list[tuple[str, float, float | None]] = []
    for b in (1, 64, 1024):
        ref = core_rate(b, seconds, backend="numpy")
        fast = core_rate(b, seconds, backend="numba") if kernel.AVAILABLE else None
        rows.append((f"batched core, B={b}, NumPy reference", ref, None))
        if fast is not None:
            rows.append((f"batched core, B={b}, fused kernel", fast, fast / ref))
    rows.append(("vec env (mcec.make_vec_env), B=1024", vec_rate(1024, seconds), None))
    rows.append(("PettingZoo adapter (mcec.make_env)", parallel_rate(seconds), None))
    mpe = mpe_rate(seconds)
    if mpe:
        rows.append(("MPE simple_spread_v4 (mpe2), reference", mpe, None))
    table = Table(title="mcec bench env: paper preset, N=40, M=3, random actions, one run")
    table.add_column("what")
    table.add_column("agent-steps/s", justify="right")
    table.add_column("kernel / NumPy", justify="right")
    table.add_column("vs MPE simple_spread", justify="right")
    for name, r, ratio in rows:
        table.add_row(name, f"{r:,.0f}", f"{ratio:.1f}x" if ratio else "",
                      f"{r / mpe:.1f}x" if mpe else "n/a")
    Console(width=110).print(table)
    return 0
