"""The derived model parameters (mcec.sim.params): one table fills every kernel entry once,
from the same derived values the reference step reads."""

from __future__ import annotations

import numpy as np
import pytest

from mcec.config import load_env_config
from mcec.sim import kernel
from mcec.sim.core import BatchedCore
from mcec.sim.params import FLAG_TABLE, PARAM_TABLE, derive, kernel_vectors


def test_tables_cover_every_kernel_entry_once() -> None:
    assert sorted(i for i, _ in PARAM_TABLE) == list(range(kernel.NUM_PARAMS))
    assert sorted(i for i, _ in FLAG_TABLE) == list(range(kernel.NUM_FLAGS))


@pytest.mark.parametrize("over", [
    {},
    {"charging.channel": "urban", "charging.channel_draw": "random",
     "charging.fading": "rayleigh", "charging.harvester": "logistic"},
    {"depots.mode": "swap", "depots.positions_m": [[10.0, 20.0]], "depots.swap_time_s": 12.8},
    {"uav.altitude_mode": "free", "uav.speeds_mps": [5.0, 10.0, 20.0],
     "charging.radii_m": [5.0, 10.0, 15.0]},
])
def test_entries_are_the_configs_values(over: dict[str, object]) -> None:
    """Spot values against the config by hand, and the core reads the same derived object."""
    cfg = load_env_config("paper", over)
    d = derive(cfg)
    p, flags = kernel_vectors(cfg)
    uc, cc = cfg.uav, cfg.charging
    assert p[kernel.P_DT] == cfg.scenario.slot_s
    assert p[kernel.P_GAIN] == pytest.approx(
        cc.effective_power_w * (uc.altitude_m + cc.delta_m) ** cc.path_loss_exponent
        / cc.transmit_power_w)
    assert p[kernel.P_PARASITE] == pytest.approx(
        0.5 * uc.fuselage_drag_ratio * uc.air_density * uc.rotor_solidity
        * uc.rotor_disc_area_m2)
    assert p[kernel.P_ZLO] == (uc.altitude_m if uc.altitude_mode == "fixed"
                               else uc.min_altitude_m)
    assert flags[kernel.I_FIXED_ALT] == (uc.altitude_mode == "fixed")
    assert flags[kernel.I_RAYLEIGH] == (cc.fading == "rayleigh")
    assert (p[kernel.P_CH_A] != 0) == (cc.channel != "free_space")
    assert p[kernel.P_SWAP_SLOTS] == max(1, -(-cfg.depots.swap_time_s // cfg.scenario.slot_s))
    np.testing.assert_array_equal(d.vmax, cfg.uav_speeds)
    np.testing.assert_array_equal(d.hover_speed, cc.hover_speed_fraction * d.vmax)
    np.testing.assert_array_equal(d.uav_params[:, 2], cfg.charging_radii)
    core = BatchedCore(cfg, 1, backend="numpy")
    np.testing.assert_array_equal(core._params, p)
    np.testing.assert_array_equal(core._flags, flags)
    np.testing.assert_array_equal(core._uav_params, d.uav_params)
    assert (core.params.gain, core.params.prop) == (d.gain, d.prop)
