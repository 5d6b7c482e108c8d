"""The power a charging UAV puts into its node: eq. (1) and the options of docs/model.md
'Realistic power transfer' (hover jitter, LoS/NLoS channel, fading, non-linear harvester).

The compiled kernel has the same computation for one UAV (:func:`mcec.sim.kernel._charging_power`);
``tests/sim/test_kernel.py`` checks the two against each other.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from mcec.config.schema import EnvConfig
from mcec.sim import kernel, physics
from mcec.sim.rng import counter_uniform
from mcec.sim.state import EnvState

CHANNEL_SALT = np.uint64(kernel.CHANNEL_SALT)
_SQRT12 = math.sqrt(12.0)


def charging_power(s: EnvState, cfg: EnvConfig, gain: float, near_d: NDArray[np.float64],
                   ox: NDArray[np.float64], oy: NDArray[np.float64]) -> NDArray[np.float64]:
    """(B, M) power each UAV would put into its nearest node this slot, W: eq. (1), then the
    options of docs/model.md 'Realistic power transfer' (jitter, LoS/NLoS, fading, harvester).

    Args:
        gain: eta_0 of eq. (1) (``ChargingConfig.gain`` at the hover reference distance).
        near_d: (B, M) horizontal distance to the nearest node; ox, oy: its offset, m.
    """
    cc = cfg.charging
    m = s.uav_pos.shape[1]
    z = s.uav_pos[..., 2]
    u = None
    if cc.hover_jitter_m > 0 or cc.fading != "none" or (
            cc.channel != "free_space" and cc.channel_draw == "random"):
        u = counter_uniform(s.key ^ CHANNEL_SALT, s.t, 4 * m).reshape(-1, m, 4)
    d_h = near_d
    if cc.hover_jitter_m > 0 and u is not None:
        jx = ox + (u[..., 2] - 0.5) * (_SQRT12 * cc.hover_jitter_m)
        jy = oy + (u[..., 3] - 0.5) * (_SQRT12 * cc.hover_jitter_m)
        d_h = np.sqrt(jx * jx + jy * jy)
    d3 = np.sqrt(d_h * d_h + z * z)
    p_r = physics.received_power(d3, gain, cc.transmit_power_w, cc.delta_m,
                                 cc.path_loss_exponent)
    if cc.channel != "free_space":
        a, b, eta_los, eta_nlos = physics.CHANNELS[cc.channel]
        p_los = physics.los_probability(d_h, z, a, b)
        draw = u[..., 0] if (u is not None and cc.channel_draw == "random") else None
        p_r = p_r * physics.channel_multiplier(p_los, 10.0 ** (-eta_los / 10.0),
                                               10.0 ** (-eta_nlos / 10.0), draw)
    if cc.fading == "rayleigh" and u is not None:
        p_r = p_r * -np.log(u[..., 1])
    # Received power cannot exceed the transmitted: the unbounded fading gain -ln(u), or a UAV
    # a metre above a node, would otherwise create energy.
    p_r = np.minimum(p_r, cc.transmit_power_w)
    if cc.harvester == "logistic":
        p_r = physics.harvest_logistic(p_r, cc.harvest_saturation_w, cc.harvest_slope_per_w,
                                       cc.harvest_midpoint_w)
    return p_r
