"""Vehicle figures of a mission: masses, T/W and ideal delta-v planned without simulating, and the
ideal delta-v each stage delivers in the flight (one quick simulation)."""

from __future__ import annotations

import math
from dataclasses import dataclass, asdict
from typing import Dict, List, Optional

from . import _core

__all__ = ["StageInfo", "vehicle_info", "format_vehicle_info"]

SEA_LEVEL_PRESSURE_PA = 101325.0


@dataclass(frozen=True)
class StageInfo:
    """Ideal figures of one stage.

    Masses [kg]; thrust [N]; burn time [s]; delta-v [m/s]. ``ignition_mass_kg`` is the stack
    at the stage's ignition: this stage and those above it, the payload, and the jettison items
    not dropped by an earlier stage's phases (items dropped by a ``[[flight.jettison]]`` event
    count as aboard: when they go depends on the flight).
    """

    index: int                      #: 1-based stage number
    name: str
    inert_mass_kg: float
    propellant_mass_kg: float
    ignition_mass_kg: float         #: m_0 of the stage
    burnout_mass_kg: float          #: m_0 - propellant
    isp_vac_s: float
    thrust_vac_N: float             #: vacuum thrust at ignition (first knot of a curve)
    thrust_to_weight: float         #: thrust_vac_N / (m_0 g0)
    thrust_to_weight_sea_level: Optional[float]  #: stage 1 only: (T_vac - eps A_e p0) / (m_0 g0)
    burn_time_s: Optional[float]    #: m_p Isp g0 / T for constant thrust, else None
    ideal_delta_v_mps: float        #: Isp g0 ln(m_0 / m_f)
    #: The ideal delta-v the stage delivers in the flight: the integral of T_vac / m over its
    #: burns (with the items it actually carried; throttle included), None unless asked for or
    #: when the flight cannot be simulated alone (external steering).
    ideal_delta_v_flown_mps: Optional[float] = None

    def as_dict(self) -> Dict[str, object]:
        return asdict(self)


def _items_dropped_before(mission: "_core.Mission") -> Dict[str, int]:
    """Item name -> 0-based index of the stage current when a phase's jettison list drops it."""
    dropped: Dict[str, int] = {}
    stage = 0
    for phase in mission.flight.phases:
        for item in phase.jettison:
            dropped.setdefault(item, stage)
        if phase.separate:
            stage += 1
    return dropped


def _flight(mission: "_core.Mission") -> Optional["_core.Simulation"]:
    """`mission` flown once, recording the two columns _delta_v_flown needs; None when it cannot
    fly alone (an external steering law) or fails."""
    m = mission.copy()
    m.output.drop_impacts = False
    m.output.record_trajectory = True  # the rows are what the figures come from
    m.output.columns = ["stage", "ideal_delta_v_m_s"]
    try:
        sim = _core.Simulation(m)
        sim.run()
    except Exception:  # noqa: BLE001 - external steering, a failing flight: no flown figures
        return None
    return sim


def _delta_v_flown(sim: Optional["_core.Simulation"], n_stages: int) -> Optional[List[float]]:
    """Per-stage increase of the ideal delta-v integral (column ideal_delta_v_m_s) in flight `sim`."""
    if sim is None:
        return None
    stage = sim.trajectory_column("stage")
    dv = sim.trajectory_column("ideal_delta_v_m_s")
    out = [0.0] * n_stages
    for i in range(1, len(dv)):  # the integral grows only while a stage burns
        s = int(stage[i - 1]) - 1
        if 0 <= s < n_stages:
            out[s] += dv[i] - dv[i - 1]
    return out


def vehicle_info(mission: "_core.Mission", *, flown: bool = False) -> List[StageInfo]:
    """Per-stage masses, thrust-to-weight and ideal (Tsiolkovsky) delta-v of a validated mission.

    Parameters
    ----------
    mission : Mission
        Validated first (raises ConfigError like the loader).
    flown : bool
        Also fly the mission once (a few milliseconds) for each stage's ideal delta-v as
        flown (``ideal_delta_v_flown_mps``): with the jettison items it actually carried when
        they went by a ``[[flight.jettison]]`` event, and with its throttle.

    Returns
    -------
    list of StageInfo
        One per stage, in burn order.
    """
    mission.validate()
    return _stage_figures(mission, _flight(mission) if flown else None, flown)


def _stage_figures(mission: "_core.Mission", sim: Optional["_core.Simulation"], flown: bool) -> List[StageInfo]:
    """vehicle_info's figures, the flown ones from `sim` (None: not flown, or it could not fly)."""
    g0 = mission.earth.g0_mps2
    stages = list(mission.vehicle.stages)
    items = list(mission.vehicle.jettison_items)
    dropped = _items_dropped_before(mission)
    dv_flown = _delta_v_flown(sim, len(stages)) if flown else None
    out: List[StageInfo] = []
    for i, s in enumerate(stages):
        above = sum(t.inert_mass_kg + t.propellant_mass_kg for t in stages[i:])
        aboard = sum(it.mass_kg for it in items if dropped.get(it.name, len(stages)) >= i)
        m0 = mission.vehicle.payload_mass_kg + above + aboard
        mf = m0 - s.propellant_mass_kg
        curve = s.thrust_curve
        thrust = curve.y[0] if len(curve) else 0.0
        tw = thrust / (m0 * g0)
        tw_sl = None
        if i == 0:
            t_sl = max(0.0, thrust - s.exit_area_factor * s.nozzle_exit_area_m2 * SEA_LEVEL_PRESSURE_PA)
            tw_sl = t_sl / (m0 * g0)
        burn = (s.propellant_mass_kg * s.isp_vac_s * g0 / thrust) if (len(curve) == 1 and thrust > 0) else None
        dv = s.isp_vac_s * g0 * math.log(m0 / mf) if mf > 0 else math.inf
        out.append(StageInfo(i + 1, s.name, s.inert_mass_kg, s.propellant_mass_kg, m0, mf, s.isp_vac_s, thrust, tw,
                             tw_sl, burn, dv, dv_flown[i] if dv_flown is not None else None))
    return out


def format_vehicle_info(mission: "_core.Mission") -> str:
    """The table ``mslv info`` prints: the planned figures, and each stage's ideal delta-v as
    flown (``dv_flown_m_s``) from one quick simulation."""
    mission.validate()
    sim = _flight(mission)
    info = _stage_figures(mission, sim, True)
    v = mission.vehicle
    lines = [f"mission {mission.name}" + (f" ({mission.source_file})" if mission.source_file else ""),
             f"lift-off mass {v.liftoff_mass_kg:.1f} kg, payload {v.payload_mass_kg:.1f} kg, "
             f"{len(info)} stage(s), {len(mission.flight.phases)} phase(s)"]
    if len(v.jettison_items):
        lines.append("jettison items: " + ", ".join(f"{j.name} {j.mass_kg:.1f} kg" for j in v.jettison_items))
    header = (f"{'stage':<6}{'name':<10}{'inert_kg':>10}{'prop_kg':>10}{'m0_kg':>10}{'mf_kg':>10}{'isp_s':>8}"
              f"{'T_vac_kN':>10}{'T/W':>7}{'burn_s':>8}{'dv_m_s':>9}{'dv_flown_m_s':>14}")
    lines += ["", header]
    for s in info:
        burn = f"{s.burn_time_s:8.1f}" if s.burn_time_s is not None else f"{'-':>8}"
        flown = f"{s.ideal_delta_v_flown_mps:14.1f}" if s.ideal_delta_v_flown_mps is not None else f"{'-':>14}"
        lines.append(f"{s.index:<6}{s.name[:9]:<10}{s.inert_mass_kg:10.1f}{s.propellant_mass_kg:10.1f}"
                     f"{s.ignition_mass_kg:10.1f}{s.burnout_mass_kg:10.1f}{s.isp_vac_s:8.1f}"
                     f"{s.thrust_vac_N / 1e3:10.1f}{s.thrust_to_weight:7.2f}{burn}{s.ideal_delta_v_mps:9.1f}{flown}")
    total = sum(s.ideal_delta_v_mps for s in info)
    line = f"total ideal delta-v {total:.1f} m/s"
    if info and all(s.ideal_delta_v_flown_mps is not None for s in info):
        line += f" planned, {sum(s.ideal_delta_v_flown_mps for s in info):.1f} m/s flown"
    lines.append(line)
    if info and info[0].thrust_to_weight_sea_level is not None:
        lines.append(f"lift-off T/W at sea-level pressure {info[0].thrust_to_weight_sea_level:.2f}")
    if sim is not None:
        budget = sim.summary()["delta_v_budget"]
        lines.append(f"gravity loss flown {budget['gravity_loss_m_s']:.1f} m/s: {budget['gravity_loss_burn_m_s']:.1f} "
                     f"in burns, {budget['gravity_loss_coast_m_s']:.1f} in coasts")
    lines.append("(T/W with vacuum thrust at ignition. dv_m_s: Isp g0 ln(m0/mf) with the items dropped by "
                 "[[flight.jettison]] events counted aboard; dv_flown_m_s: the integral of T_vac/m over each "
                 "stage's burns in the flight, with the items as they went)")
    return "\n".join(lines)
