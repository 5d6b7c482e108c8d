"""Typed, frozen, validated configuration: one model per component.

Every default is the paper's Table 1 (section 5.1) where the paper gives a value; every other
default is a choice documented in ``docs/model.md`` (the section named in each field's
description).
Derived quantities are properties and are never written back into the config.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator


class _Frozen(BaseModel):
    model_config = ConfigDict(
        frozen=True, extra="forbid", allow_inf_nan=False, validate_default=True, strict=True
    )


class ScenarioConfig(_Frozen):
    """The network and the episode (section 5.1, Table 1)."""

    area_size_m: float = Field(1000.0, gt=0, le=100_000,
                               description="Side of the square area (Table 1); at most 100 km.")
    num_nodes: int = Field(40, gt=0, le=10_000, description="N sensor nodes (section 5.1).")
    num_uavs: int = Field(3, gt=0, le=64, description="M rotary-wing UAVs (Table 1).")
    episode_steps: int = Field(500, gt=0, description="T slots per episode (Table 1).")
    slot_s: float = Field(
        6.4, ge=0.01, le=3600, description="Slot length delta_t in s (eq. 6), 10 ms to 1 h; "
        "docs/model.md 'Slot'."
    )
    layout: Literal["fixed", "random"] = Field(
        "fixed", description="'fixed': one node map for every episode (drawn from layout_seed); "
        "'random': a new map each episode."
    )
    layout_seed: int = Field(0, ge=0, description="Seed of the node map when layout='fixed'.")


class NodeConfig(_Frozen):
    """Capacitor-powered SWIPT sensor nodes (sections 3.1, 5.1)."""

    capacitor_j: float = Field(800.0, gt=0, description="E_cap (Table 1).")
    initial_energy_min_j: float = Field(100.0, ge=0, description="Initial energy range (Table 1).")
    initial_energy_max_j: float = Field(600.0, ge=0, description="Initial energy range (Table 1).")
    consumption_min_w: float = Field(0.05, ge=0, description="Consumption range in J/s (Table 1).")
    consumption_max_w: float = Field(0.15, ge=0, description="Consumption range in J/s (Table 1).")
    consumption_process: Literal["ou", "constant", "iid", "bursty"] = Field(
        "ou", description="How each node's rate varies in time; docs/model.md 'Consumption'."
    )
    burst_factor: float = Field(
        4.0, gt=1, le=100, description="'bursty': a node in a burst consumes this times its "
        "mean rate."
    )
    burst_start_prob: float = Field(
        0.005, ge=0, le=1, description="'bursty': probability per slot that a burst starts."
    )
    burst_mean_slots: float = Field(
        25.0, ge=1, description="'bursty': mean burst length in slots (each slot in a burst "
        "ends it with probability 1 / this)."
    )
    consumption_reversion_s: float = Field(
        600.0, gt=0, description="OU mean-reversion time 1/theta in s."
    )
    consumption_std_w: float = Field(
        0.02, ge=0, description="OU stationary standard deviation in J/s."
    )
    revive_on_charge: bool = Field(
        False, description="Whether a dead node restarts when recharged; docs/model.md 'Death'."
    )
    data_rate_kbps: float = Field(
        2.0, ge=0, description="Data rate of each living node in kbps; docs/model.md 'Throughput'."
    )
    mobility: Literal["static", "random_waypoint"] = Field(
        "static", description="'static': the paper's fixed nodes; 'random_waypoint': each node "
        "walks to a uniform random goal at a uniform random speed, then draws the next "
        "(docs/model.md 'Mobile nodes')."
    )
    speed_min_mps: float = Field(0.2, ge=0, description="'random_waypoint': slowest speed, m/s.")
    speed_max_mps: float = Field(1.0, ge=0, le=50,
                                 description="'random_waypoint': fastest speed, m/s (at most 50).")

    @model_validator(mode="after")
    def _ranges(self) -> NodeConfig:
        if self.initial_energy_min_j > self.initial_energy_max_j:
            raise ValueError("initial_energy_min_j: must not exceed initial_energy_max_j")
        if self.initial_energy_max_j > self.capacitor_j:
            raise ValueError("initial_energy_max_j: must not exceed capacitor_j")
        if self.consumption_min_w > self.consumption_max_w:
            raise ValueError("consumption_min_w: must not exceed consumption_max_w")
        if self.speed_min_mps > self.speed_max_mps:
            raise ValueError("speed_min_mps: must not exceed speed_max_mps")
        return self


class ChargingConfig(_Frozen):
    """One-to-one hover charging, eq. (1)."""

    effective_power_w: float = Field(
        15.0, gt=0, description="Received power at the hover point, directly above the node "
        "at the flight altitude (Table 1)."
    )
    radius_m: float = Field(
        10.0, gt=0, description="Effective charging radius: horizontal UAV-node distance (Table 1)."
    )
    radii_m: list[float] | None = Field(
        None, description="Beyond the paper: each UAV's own charging radius, m (one per UAV); "
        "null: radius_m for all."
    )
    path_loss_exponent: float = Field(2.0, ge=2.0, le=6.0, description="alpha in eq. (1).")
    delta_m: float = Field(1.0, gt=0, description="Delta in eq. (1), avoids the d=0 singularity.")
    transmit_power_w: float = Field(
        100.0, gt=0, description="P_t, drawn from the UAV battery while charging."
    )
    hover_speed_fraction: float = Field(
        0.1, ge=0, le=1, description="A UAV hovers when its speed is at most this fraction of "
        "V_max (section 4.1, 'velocity approaches zero')."
    )
    # Realistic power transfer (beyond the paper; docs/model.md 'Realistic power transfer').
    harvester: Literal["linear", "logistic"] = Field(
        "linear", description="'linear': eq. (1)'s power is stored; 'logistic': the non-linear "
        "harvester of Boshkovska et al. (2015), rescaled to this power range."
    )
    harvest_saturation_w: float = Field(
        15.0, gt=0, description="'logistic': M, the harvester's saturation power, W."
    )
    harvest_midpoint_w: float = Field(
        7.5, ge=0, description="'logistic': b, the input power at the curve's midpoint, W."
    )
    harvest_slope_per_w: float = Field(
        0.4, gt=0, description="'logistic': a, the curve's steepness, 1/W."
    )
    channel: Literal["free_space", "suburban", "urban", "dense_urban", "highrise_urban"] = Field(
        "free_space", description="Air-to-ground LoS/NLoS model of Al-Hourani et al. (2014): "
        "excess loss by the elevation angle's LoS probability; 'free_space': eq. (1) alone."
    )
    channel_draw: Literal["expected", "random"] = Field(
        "random", description="'random': each charging slot is LoS or NLoS at random; "
        "'expected': the LoS-probability-weighted mean gain."
    )
    fading: Literal["none", "rayleigh"] = Field(
        "none", description="Small-scale fading of each charging slot's power: 'rayleigh' "
        "multiplies it by an exponential gain of mean 1."
    )
    hover_jitter_m: float = Field(
        0.0, ge=0, le=10, description="Hovering position jitter: each axis of the UAV-node "
        "offset moves by a zero-mean uniform of this standard deviation, m."
    )

    def gain(self, reference_distance_m: float) -> float:
        """eta_0 of eq. (1) such that P_r(reference_distance_m) equals ``effective_power_w``."""
        return (
            self.effective_power_w
            * (reference_distance_m + self.delta_m) ** self.path_loss_exponent
            / self.transmit_power_w
        )


class UAVConfig(_Frozen):
    """Rotary-wing UAVs: kinematics (eqs. 5, 6, 12, 13), battery (eq. 10), propulsion power.

    The propulsion parameters are those of Zeng, Xu and Zhang (IEEE TWC 2019, Table I).
    """

    max_speed_mps: float = Field(15.0, gt=0, le=100, description="V_max (Table 1).")
    speeds_mps: list[float] | None = Field(
        None, description="Beyond the paper: each UAV's own V_max, m/s (one per UAV); null: "
        "max_speed_mps for all (docs/model.md 'Heterogeneous UAVs')."
    )
    altitude_m: float = Field(10.0, gt=0, description="Fixed flight altitude H.")
    altitude_mode: Literal["fixed", "free"] = Field(
        "fixed", description="'fixed': v_z is ignored; 'free': v_z moves the UAV within "
        "[min_altitude_m, max_altitude_m]."
    )
    min_altitude_m: float = Field(5.0, gt=0)
    max_altitude_m: float = Field(50.0, gt=0)
    battery_j: float = Field(
        1.08e6, gt=0, description="Battery capacity in J (300 Wh); docs/model.md 'UAV energy'."
    )
    safe_distance_m: float = Field(10.0, ge=0, description="D_safe of eqs. (4), (14c).")
    start_spacing_m: float = Field(
        20.0, ge=0, description="UAVs start on a ring around the centre with this spacing."
    )
    # Zeng, Xu, Zhang 2019, Table I.
    weight_n: float = Field(20.0, gt=0, description="Aircraft weight W in N.")
    air_density: float = Field(1.225, gt=0, description="rho in kg/m^3.")
    rotor_radius_m: float = Field(0.4, gt=0, description="R.")
    rotor_disc_area_m2: float = Field(0.503, gt=0, description="A.")
    blade_angular_velocity: float = Field(300.0, gt=0, description="Omega in rad/s.")
    rotor_solidity: float = Field(0.05, gt=0, description="s.")
    fuselage_drag_ratio: float = Field(0.6, ge=0, description="d0.")
    induced_power_correction: float = Field(0.1, ge=0, description="k.")
    profile_drag_coefficient: float = Field(0.012, ge=0, description="delta.")

    @property
    def tip_speed(self) -> float:
        """U_tip = Omega R in m/s."""
        return self.blade_angular_velocity * self.rotor_radius_m

    @property
    def blade_profile_power_w(self) -> float:
        """P0 = delta/8 rho s A Omega^3 R^3."""
        return (
            self.profile_drag_coefficient / 8.0 * self.air_density * self.rotor_solidity
            * self.rotor_disc_area_m2 * self.blade_angular_velocity**3 * self.rotor_radius_m**3
        )

    @property
    def induced_power_w(self) -> float:
        """Pi = (1 + k) W^(3/2) / sqrt(2 rho A)."""
        return (1.0 + self.induced_power_correction) * self.weight_n**1.5 / math.sqrt(
            2.0 * self.air_density * self.rotor_disc_area_m2
        )

    @property
    def induced_velocity_mps(self) -> float:
        """v0 = sqrt(W / (2 rho A)), mean rotor induced velocity in hover."""
        return math.sqrt(self.weight_n / (2.0 * self.air_density * self.rotor_disc_area_m2))

    @model_validator(mode="after")
    def _altitudes(self) -> UAVConfig:
        if self.min_altitude_m > self.max_altitude_m:
            raise ValueError("min_altitude_m: must not exceed max_altitude_m")
        if self.altitude_mode == "free" and not (
            self.min_altitude_m <= self.altitude_m <= self.max_altitude_m
        ):
            raise ValueError("altitude_m: must lie in [min_altitude_m, max_altitude_m]")
        return self


class DepotConfig(_Frozen):
    """Charging stations where UAVs restore their batteries (beyond the paper; docs/model.md
    'Depots'). A UAV is docked while it hovers within ``radius_m`` of a depot."""

    positions_m: list[list[float]] | None = Field(
        None, description="Depot ground positions [[x, y], ...] in m; null: no depot (the "
        "paper's system has none)."
    )
    mode: Literal["recharge", "swap"] = Field(
        "recharge", description="'recharge': a docked UAV gains recharge_power_w; 'swap': its "
        "battery is replaced by a full one after swap_time_s docked."
    )
    recharge_power_w: float = Field(
        100.0, gt=0, description="Charging power at a depot, W (about 1C for a 100 Wh pack; "
        "docs/model.md 'Depots')."
    )
    swap_time_s: float = Field(
        120.0, gt=0, description="Time docked before a battery swap completes, s."
    )
    radius_m: float = Field(
        10.0, gt=0, description="A hovering UAV within this horizontal distance is docked, m."
    )

    @model_validator(mode="after")
    def _positions(self) -> DepotConfig:
        if self.positions_m is not None:
            if not self.positions_m:
                raise ValueError("positions_m: give at least one depot, or null for none")
            for k, xy in enumerate(self.positions_m):
                if len(xy) != 2:
                    raise ValueError(f"positions_m: depot {k} must be [x, y], got {xy}")
        return self


class SafetyConfig(_Frozen):
    """A hard collision shield every controller's actions pass through (beyond the paper;
    docs/model.md 'Safety filter')."""

    filter: bool = Field(
        False, description="Project each slot's velocity commands so that airborne UAVs stay "
        "more than uav.safe_distance_m apart (off: the paper's reward penalty only)."
    )
    margin_m: float = Field(
        0.5, ge=0, description="Extra clearance the projection aims for beyond D_safe, m."
    )


class InformationConfig(_Frozen):
    """What the controllers may know about the nodes (docs/model.md 'Information models')."""

    model: Literal["global", "requests", "local"] = Field(
        "global", description="'global': heuristics read every node's true state (the paper's "
        "baselines), actors their observation; 'requests': a node reports its energy when it "
        "falls below request_threshold (and whenever a UAV senses it), reports reach every "
        "UAV's memory and the heuristics; 'local': only what the UAVs sense."
    )
    request_threshold: float = Field(
        0.5, gt=0, lt=1, description="A node reports when its energy falls below this fraction "
        "of E_cap ('requests')."
    )
    report_delay_slots: int = Field(
        0, ge=0, le=1000, description="Slots a report takes to arrive ('requests')."
    )
    report_loss: float = Field(
        0.0, ge=0, lt=1, description="Probability that a report is lost ('requests')."
    )


class RewardConfig(_Frozen):
    """Eq. (14): r = w_avg r_avg + r_dead + r_collision."""

    avg_weight: float = Field(1.0, ge=0, description="Weight of r_avg (14a); the paper uses 1.")
    avg_mode: Literal["level", "delta"] = Field(
        "level", description="'level': r_avg = mean E / E_cap after the slot, eq. (14a); "
        "'delta': its change over the slot (potential-based shaping, docs/model.md 'Reward')."
    )
    death_penalty: float = Field(5.0, ge=0, description="lambda of (14b); > 1 per section 4.1.")
    collision_penalty: float = Field(10.0, ge=0, description="C of (14c); C >= lambda.")
    death_mode: Literal["event", "per_slot"] = Field(
        "event", description="'event': -lambda for each node in the slot it dies; 'per_slot': "
        "-lambda for each dead node in every slot. docs/model.md 'Reward'."
    )
    min_weight: float = Field(
        0.0, ge=0, description="Beyond the paper: + this x min_i E_i / E_cap per slot (the "
        "worst-off node; docs/model.md 'Multi-objective reward')."
    )
    fairness_weight: float = Field(
        0.0, ge=0, description="Beyond the paper: + this x Jain's index of the node energies."
    )
    throughput_weight: float = Field(
        0.0, ge=0, description="Beyond the paper: + this x the fraction of nodes alive (each "
        "delivers nodes.data_rate_kbps)."
    )
    lifetime_weight: float = Field(
        0.0, ge=0, description="Beyond the paper: + this in every slot before the first node "
        "dies (network lifetime to the first death)."
    )

    @model_validator(mode="after")
    def _c_ge_lambda(self) -> RewardConfig:
        if self.collision_penalty < self.death_penalty:
            raise ValueError(
                "collision_penalty: C must be >= death_penalty (lambda), section 4.1"
            )
        return self


class ObservationConfig(_Frozen):
    """Per-UAV observation, eq. (11), and the options beyond it."""

    sensing_radius_m: float = Field(
        10.0, ge=0, description="Nodes within this horizontal distance are sensed exactly; the "
        "paper senses 'within its charging range'."
    )
    global_nodes: bool = Field(
        False, description="Every UAV sees every node's true energy (a fully observed variant)."
    )
    share_memory: bool = Field(
        False, description="Teammates pool what they sensed (an ideal communication link)."
    )
    see_teammates: bool = Field(
        False, description="Append the other UAVs' relative positions to each observation."
    )
    node_frame: Literal["relative", "absolute"] = Field(
        "relative", description="Node map as offsets from the UAV ('relative') or as positions."
    )


class EnvConfig(_Frozen):
    """The whole environment: one sub-config per component."""

    scenario: ScenarioConfig = ScenarioConfig()
    nodes: NodeConfig = NodeConfig()
    charging: ChargingConfig = ChargingConfig()
    uav: UAVConfig = UAVConfig()
    depots: DepotConfig = DepotConfig()
    safety: SafetyConfig = SafetyConfig()
    reward: RewardConfig = RewardConfig()
    observation: ObservationConfig = ObservationConfig()
    information: InformationConfig = InformationConfig()

    @model_validator(mode="after")
    def _cross(self) -> EnvConfig:
        area = self.scenario.area_size_m
        if self.charging.radius_m >= area:
            raise ValueError("charging.radius_m: must be smaller than scenario.area_size_m")
        if max(self.charging_radii) > area / 4:
            import warnings

            warnings.warn(f"charging.radius_m: {max(self.charging_radii)} m, above a quarter of "
                          f"the {area} m area: one spot reaches most nodes (the paper: 10 m in "
                          "1000 m)", UserWarning, stacklevel=2)
        if self.observation.sensing_radius_m > area * math.sqrt(2.0):
            raise ValueError("observation.sensing_radius_m: exceeds the area's diagonal")
        if self.uav.start_spacing_m * self.scenario.num_uavs > area * math.pi:
            raise ValueError("uav.start_spacing_m: the start ring does not fit in the area")
        if self.charging.effective_power_w > self.charging.transmit_power_w:
            raise ValueError(
                "charging.effective_power_w: more than charging.transmit_power_w is received"
            )
        uc = self.uav
        if self.scenario.num_uavs > 1 and 0 < uc.safe_distance_m >= uc.start_spacing_m:
            raise ValueError(
                "uav.start_spacing_m: must exceed uav.safe_distance_m, or the UAVs start in "
                "collision (eq. 4)"
            )
        m = self.scenario.num_uavs
        for name, values, hi in (("uav.speeds_mps", self.uav.speeds_mps, 100.0),
                                 ("charging.radii_m", self.charging.radii_m, area)):
            if values is None:
                continue
            if len(values) != m:
                raise ValueError(f"{name}: give one value per UAV ({m}), got {len(values)}")
            if not all(0.0 < v < hi or (v == hi and hi == 100.0) for v in values):
                raise ValueError(f"{name}: every value must lie in (0, {hi:g}]")
        for k, (x, y) in enumerate(self.depot_positions):
            if not (0.0 <= x <= area and 0.0 <= y <= area):
                raise ValueError(f"depots.positions_m: depot {k} at ({x}, {y}) is outside the area")
        if self.uav.altitude_mode == "free":
            lowest = self.uav.min_altitude_m + self.charging.delta_m
            alpha = self.charging.path_loss_exponent
            peak = self.charging.gain(self.uav.altitude_m) / lowest**alpha
            if peak > 1.0:
                raise ValueError(
                    "uav.min_altitude_m: at this altitude eq. (1) would receive more than "
                    "charging.transmit_power_w"
                )
        return self

    @property
    def uav_speeds(self) -> list[float]:
        """Each UAV's V_max, m/s."""
        v = self.uav.speeds_mps
        return [float(x) for x in v] if v is not None else [self.uav.max_speed_mps] * (
            self.scenario.num_uavs)

    @property
    def charging_radii(self) -> list[float]:
        """Each UAV's charging radius, m."""
        r = self.charging.radii_m
        return [float(x) for x in r] if r is not None else [self.charging.radius_m] * (
            self.scenario.num_uavs)

    @property
    def depot_positions(self) -> list[tuple[float, float]]:
        """Depot ground positions in m; empty when none are configured."""
        if self.depots.positions_m is None:
            return []
        return [(float(x), float(y)) for x, y in self.depots.positions_m]

    @property
    def hover_reference_distance_m(self) -> float:
        """3-D UAV-node distance at the hover point: the flight altitude H."""
        return self.uav.altitude_m
