"""The model's derived parameters, computed once from an :class:`~mcec.config.EnvConfig`:
:class:`ModelParams` (:func:`derive`), read by the reference step, the safety filter and the
Numba kernel, whose parameter vectors :func:`kernel_vectors` fills from one declarative table.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from mcec.config.schema import EnvConfig
from mcec.sim import kernel, physics
from mcec.sim.observation import z_scale

__all__ = ["FLAG_TABLE", "PARAM_TABLE", "ModelParams", "derive", "kernel_vectors"]

F = NDArray[np.float64]


@dataclass(frozen=True)
class ModelParams:
    """Quantities of the model that are functions of the config, for M UAVs and K depots."""

    fixed_altitude: bool  # uav.altitude_mode == "fixed": the vertical command is ignored
    z_lo: float  # lowest flight altitude, m (the flight altitude H when fixed)
    z_hi: float  # highest flight altitude, m
    gain: float  # eta_0 of eq. (1), so that P_r(H) = charging.effective_power_w
    depots: F  # (K, 2) depot ground positions, m
    swap_slots: int  # slots a battery swap takes (at least one)
    vmax: F  # (M,) each UAV's V_max, m/s
    hover_speed: F  # (M,) the hover rule's speed bound of eq. (13), m/s
    radius: F  # (M,) each UAV's charging radius, m
    needy_j: float  # a node reports below this energy (information.request_threshold), J
    prop: dict[str, float]  # physics.propulsion_power's keyword arguments (eq. 4's constants)

    @property
    def uav_params(self) -> F:
        """(M, 3) V_max, hover speed and charging radius per UAV: the kernel's view of them."""
        return np.ascontiguousarray(np.stack([self.vmax, self.hover_speed, self.radius], axis=1))


def derive(cfg: EnvConfig) -> ModelParams:
    """The :class:`ModelParams` of ``cfg``."""
    sc, uc, cc = cfg.scenario, cfg.uav, cfg.charging
    fixed = uc.altitude_mode == "fixed"
    vmax = np.array(cfg.uav_speeds)
    return ModelParams(
        fixed_altitude=fixed,
        z_lo=uc.altitude_m if fixed else uc.min_altitude_m,
        z_hi=uc.altitude_m if fixed else uc.max_altitude_m,
        gain=cc.gain(cfg.hover_reference_distance_m),
        depots=np.array(cfg.depot_positions, dtype=np.float64).reshape(-1, 2),
        swap_slots=max(1, math.ceil(cfg.depots.swap_time_s / sc.slot_s - 1e-9)),
        vmax=vmax, hover_speed=cc.hover_speed_fraction * vmax,
        radius=np.array(cfg.charging_radii),
        needy_j=cfg.information.request_threshold * cfg.nodes.capacitor_j,
        prop=dict(p0_w=uc.blade_profile_power_w, pi_w=uc.induced_power_w,
                  tip_speed_mps=uc.tip_speed, v0_mps=uc.induced_velocity_mps,
                  d0=uc.fuselage_drag_ratio, rho=uc.air_density, s=uc.rotor_solidity,
                  area_m2=uc.rotor_disc_area_m2),
    )


Getter = Callable[[EnvConfig, ModelParams], Any]


def _decay(c: EnvConfig) -> float:
    """The OU consumption's per-slot decay, as :func:`mcec.sim.physics.consumption_step`."""
    return float(np.exp(-c.scenario.slot_s / c.nodes.consumption_reversion_s))


def _channel(k: int) -> Getter:
    """Entry k of the air-to-ground channel's (a, b, LoS gain, NLoS gain); 0 in free space."""
    def get(c: EnvConfig, _: ModelParams) -> float:
        if c.charging.channel == "free_space":
            return 0.0
        ca, cb, eta_los, eta_nlos = physics.CHANNELS[c.charging.channel]
        return (ca, cb, 10.0 ** (-eta_los / 10.0), 10.0 ** (-eta_nlos / 10.0))[k]
    return get


PARAM_TABLE: tuple[tuple[int, Getter], ...] = (
    (kernel.P_DT, lambda c, d: c.scenario.slot_s),
    (kernel.P_AREA, lambda c, d: c.scenario.area_size_m),
    (kernel.P_ZLO, lambda c, d: d.z_lo),
    (kernel.P_ZHI, lambda c, d: d.z_hi),
    (kernel.P_GAIN, lambda c, d: d.gain),
    (kernel.P_PT, lambda c, d: c.charging.transmit_power_w),
    (kernel.P_DELTA, lambda c, d: c.charging.delta_m),
    (kernel.P_ALPHA, lambda c, d: c.charging.path_loss_exponent),
    (kernel.P_CAP, lambda c, d: c.nodes.capacitor_j),
    (kernel.P_P0, lambda c, d: d.prop["p0_w"]),
    (kernel.P_PI, lambda c, d: d.prop["pi_w"]),
    (kernel.P_UTIP, lambda c, d: d.prop["tip_speed_mps"]),
    (kernel.P_V0, lambda c, d: d.prop["v0_mps"]),
    # the same left-to-right product as physics.propulsion_power
    (kernel.P_PARASITE, lambda c, d: 0.5 * d.prop["d0"] * d.prop["rho"] * d.prop["s"]
     * d.prop["area_m2"]),
    (kernel.P_DSAFE, lambda c, d: c.uav.safe_distance_m),
    (kernel.P_SENSE, lambda c, d: c.observation.sensing_radius_m),
    (kernel.P_DECAY, lambda c, d: _decay(c)),
    (kernel.P_STEPSTD, lambda c, d: c.nodes.consumption_std_w
     * np.sqrt(1.0 - _decay(c) * _decay(c))),
    (kernel.P_CMIN, lambda c, d: c.nodes.consumption_min_w),
    (kernel.P_CMAX, lambda c, d: c.nodes.consumption_max_w),
    (kernel.P_WAVG, lambda c, d: c.reward.avg_weight),
    (kernel.P_LAMBDA, lambda c, d: c.reward.death_penalty),
    (kernel.P_C, lambda c, d: c.reward.collision_penalty),
    (kernel.P_INV_L, lambda c, d: 1.0 / c.scenario.area_size_m),
    (kernel.P_INV_Z, lambda c, d: 1.0 / z_scale(c)),
    (kernel.P_INV_BATT, lambda c, d: 1.0 / c.uav.battery_j),
    (kernel.P_INV_T, lambda c, d: 1.0 / c.scenario.episode_steps),
    (kernel.P_RATE_KBPS, lambda c, d: c.nodes.data_rate_kbps),
    (kernel.P_DEPOT_W, lambda c, d: c.depots.recharge_power_w),
    (kernel.P_DOCK_R, lambda c, d: c.depots.radius_m),
    (kernel.P_SWAP_SLOTS, lambda c, d: d.swap_slots),
    (kernel.P_BATT, lambda c, d: c.uav.battery_j),
    (kernel.P_BURST_X, lambda c, d: c.nodes.burst_factor),
    (kernel.P_BURST_ON, lambda c, d: c.nodes.burst_start_prob),
    (kernel.P_BURST_OFF, lambda c, d: 1.0 / c.nodes.burst_mean_slots),
    (kernel.P_WMIN, lambda c, d: c.reward.min_weight),
    (kernel.P_WFAIR, lambda c, d: c.reward.fairness_weight),
    (kernel.P_WTP, lambda c, d: c.reward.throughput_weight),
    (kernel.P_WLIFE, lambda c, d: c.reward.lifetime_weight),
    (kernel.P_VNODE_MIN, lambda c, d: c.nodes.speed_min_mps),
    (kernel.P_VNODE_MAX, lambda c, d: c.nodes.speed_max_mps),
    (kernel.P_CH_A, _channel(0)),
    (kernel.P_CH_B, _channel(1)),
    (kernel.P_G_LOS, _channel(2)),
    (kernel.P_G_NLOS, _channel(3)),
    (kernel.P_JITTER, lambda c, d: c.charging.hover_jitter_m),
    (kernel.P_HM, lambda c, d: c.charging.harvest_saturation_w),
    (kernel.P_HA, lambda c, d: c.charging.harvest_slope_per_w),
    (kernel.P_HB, lambda c, d: c.charging.harvest_midpoint_w),
    (kernel.P_NEEDY, lambda c, d: d.needy_j),
)
"""(index into the kernel's float vector, its value): every entry of kernel.NUM_PARAMS once."""

FLAG_TABLE: tuple[tuple[int, Getter], ...] = (
    (kernel.I_FIXED_ALT, lambda c, d: d.fixed_altitude),
    (kernel.I_REVIVE, lambda c, d: c.nodes.revive_on_charge),
    (kernel.I_PROCESS, lambda c, d: kernel.PROCESS_CODE[c.nodes.consumption_process]),
    (kernel.I_DEATH_EVENT, lambda c, d: c.reward.death_mode == "event"),
    (kernel.I_GLOBAL, lambda c, d: c.observation.global_nodes),
    (kernel.I_SHARED, lambda c, d: c.observation.share_memory),
    (kernel.I_RELATIVE, lambda c, d: c.observation.node_frame == "relative"),
    (kernel.I_TEAMMATES, lambda c, d: c.observation.see_teammates and c.scenario.num_uavs > 1),
    (kernel.I_AVG_DELTA, lambda c, d: c.reward.avg_mode == "delta"),
    (kernel.I_SWAP, lambda c, d: c.depots.mode == "swap"),
    (kernel.I_MOBILE, lambda c, d: c.nodes.mobility == "random_waypoint"),
    (kernel.I_CHANNEL, lambda c, d: (0 if c.charging.channel == "free_space" else
                                     1 if c.charging.channel_draw == "expected" else 2)),
    (kernel.I_RAYLEIGH, lambda c, d: c.charging.fading == "rayleigh"),
    (kernel.I_LOGISTIC, lambda c, d: c.charging.harvester == "logistic"),
)
"""(index into the kernel's integer flags, its value): every entry of kernel.NUM_FLAGS once."""


def kernel_vectors(cfg: EnvConfig, d: ModelParams | None = None
                   ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The kernel's (kernel.NUM_PARAMS,) floats and (kernel.NUM_FLAGS,) flags for ``cfg``."""
    d = derive(cfg) if d is None else d
    p = np.zeros(kernel.NUM_PARAMS)
    for i, get in PARAM_TABLE:
        p[i] = get(cfg, d)
    flags = np.zeros(kernel.NUM_FLAGS, dtype=np.int64)
    for i, get in FLAG_TABLE:
        flags[i] = get(cfg, d)
    return p, flags
