"""The mslv model in plain Python + scipy.integrate.solve_ivp: the benchmark baseline.

This is what a competent Python user would write to fly an mslv mission file without mslv: the
same TOML file (tomllib) and CSV tables, the same models as docs/theory.md and the headers in
include/mslv/ describe, integrated with scipy.integrate.solve_ivp (DOP853 or LSODA), one
solve_ivp call per segment between discontinuities, with solve_ivp's event functions (terminal,
directional) for every phase end, jettison, impact and stall, restarting at each event.

It is written for speed the way a careful user would: scalar `math` in the right-hand side (NumPy
calls on 14-element vectors cost more than they save), `tolist()` once per call, model constants
bound as locals of a closure built per segment, tables looked up with `bisect` (exactly mslv's
clamped linear Table1D), the US76 layer bases and logarithms precomputed, nothing computed in the
right-hand side that the dynamics do not use (temperature, outputs). The output grid
(`output.dt_s`) comes from solve_ivp's t_eval, as mslv produces it. It is not part of the mslv
package; bench/run_all.py times it and tests/bench/test_baseline_agreement.py checks it against
mslv.

Supported: atmospheres us76 and exponential; gravity j2, point_mass, inverse_square, igf1980;
drag paper, constant and C_D(M) tables; constant or tabulated lift slope; constant thrust or
thrust curves with back-pressure; steering vertical, gravity_turn, gamma_program, alpha_program;
every end/when condition; separation, phase jettison lists and jettison events; impact, stall,
time limit. Not supported (ValueError): C_D(M, alpha) tables, attitude tables, external steering,
table atmospheres, the inertial formulation.

Usage: python bench/scipy_baseline.py MISSION.toml [--method DOP853|LSODA] [--rtol R] [--reps N]
"""

from __future__ import annotations

import argparse
import bisect
import csv
import json
import math
import os
import sys
import time
import tomllib
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

DEG = math.pi / 180.0

# State layout (include/mslv/core/state.hpp)
R, LON, LAT, V, GAM, CHI, M, DR, LG, LD, LS, LP, DVID, DVFR = range(14)
STATE_SCALE = [1.0e3, 1.0e-4, 1.0e-4, 1.0, 1.0e-4, 1.0e-4, 1.0, 1.0e3, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]


# ---- tables -----------------------------------------------------------------------------
class Table1D:
    """Linear interpolation, clamped at the ends (mslv::Table1D)."""

    def __init__(self, x, y):
        self.x = [float(v) for v in x]
        self.y = [float(v) for v in y]
        if not self.x or len(self.x) != len(self.y):
            raise ValueError("table needs at least one point and as many y as x")
        self.x0, self.xn, self.y0, self.yn = self.x[0], self.x[-1], self.y[0], self.y[-1]

    def __call__(self, v):
        if v <= self.x0:
            return self.y0
        if v >= self.xn:
            return self.yn
        x, y = self.x, self.y
        i = bisect.bisect_right(x, v) - 1
        return y[i] + (v - x[i]) / (x[i + 1] - x[i]) * (y[i + 1] - y[i])


def read_csv(path, required, optional=()):
    with open(path, newline="", encoding="utf-8-sig") as f:
        rows = [r for r in csv.reader(line for line in f if line.strip() and not line.lstrip().startswith("#"))]
    header = [h.strip() for h in rows[0]]
    for name in required:
        if name not in header:
            raise ValueError(f"{path}: missing column {name}")
    cols = {h: [] for h in header}
    for r in rows[1:]:
        for h, v in zip(header, r):
            cols[h].append(float(v.strip()))
    if any(h not in required and h not in optional for h in header):
        raise ValueError(f"{path}: unsupported column in {header}")
    return cols


# ---- US76 above 86 km: the standard's number densities (NOAA-S/T 76-1562, section 1.3) ----
class Us76UpperTable:
    """N2, O, O2, Ar, He from 86 km and H from 150 km, integrated with solve_ivp (DOP853, rtol
    1e-12) one segment at a time between the standard's switch altitudes (100 km: N2's molecular
    weight; 115 km: end of eddy diffusion; 150 km: H begins; 500 km: H's flux term ends), then
    tabulated per 100 m cell as (ln rho, d ln rho/dz, ln p, d ln p/dz) at both ends for a cubic
    Hermite interpolant. Written from the standard's equations as docs/theory.md 5.1 states them,
    independently of src/us76_atmosphere.cpp (another integrator, other nodes)."""

    CELL_M = 100.0
    TOP_M = 1000e3
    M = (28.0134, 15.9994, 31.9988, 39.948, 4.0026, 1.00797)
    N86 = (1.129794e20, 8.6e16, 3.030898e19, 1.3514e18, 7.58173e14)
    ALPHA = (0.0, 0.0, 0.0, 0.0, -0.40, -0.25)
    DA = (0.0, 6.986e20, 4.863e20, 4.487e20, 1.700e21, 3.305e21)
    DB = (0.0, 0.750, 0.750, 0.870, 0.691, 0.500)
    Q = (0.0, -5.809644e-13, 1.366212e-13, 9.434079e-14, -2.457369e-13)
    U = (0.0, 56903.11, 86000.0, 86000.0, 86000.0)
    W = (0.0, 2.706240e-14, 8.333333e-14, 8.333333e-14, 6.666667e-13)
    K_BOLTZMANN, N_AVOGADRO = 1.380622e-23, 6.022169e26
    NH500, PHI = 8.0e10, 7.2e11
    SEGMENTS = ((86e3, 100e3), (100e3, 115e3), (115e3, 150e3), (150e3, 500e3), (500e3, 1000e3))

    @staticmethod
    def temperature(z, below=False):
        """Kinetic temperature [K] and dT/dz [K/m] (the standard's four segments). At 110 km the
        standard's rounded constants leave a step of 2.7e-4 K: `below` takes the lower segment's
        end there (for the top of the cell below)."""
        if z < 91e3:
            return 186.8673, 0.0
        if z < 110e3 or (z == 110e3 and below):
            a = 19942.9
            b = (z - 91e3) / a
            root = math.sqrt(1.0 - b * b)
            return 263.1905 - 76.3232 * root, 76.3232 * b / (a * root)
        if z < 120e3:
            return 240.0 + 0.012 * (z - 110e3), 0.012
        r0 = Us76.R0
        xi = (z - 120e3) * (r0 + 120e3) / (r0 + z)
        excess = 640.0 * math.exp(-1.875e-5 * xi)
        return 1000.0 - excess, 1.875e-5 * excess * ((r0 + 120e3) / (r0 + z)) ** 2

    def __init__(self, segment_index):
        lo, hi = self.SEGMENTS[segment_index]
        self.mixed = hi <= 100e3
        self.eddy_on = hi <= 115e3
        self.hydrogen = lo >= 150e3
        self.flux_h = self.hydrogen and hi <= 500e3
        self.t500 = self.temperature(500e3)[0]

    def rhs(self, z, y, below=False):
        """d/dz of (ln n_N2, ln n_O, ln n_O2, ln n_Ar, ln n_He, tau, W)."""
        t, dt = self.temperature(z, below)
        g = Us76.G0 * (Us76.R0 / (Us76.R0 + z)) ** 2
        rs = Us76.RSTAR
        n = [math.exp(v) for v in y[:5]]
        k = 0.0
        if self.eddy_on:
            d2 = (z - 95e3) ** 2
            k = 120.0 if z < 95e3 else (120.0 * math.exp(1.0 - 4e8 / (4e8 - d2)) if d2 < 4e8 else 0.0)
        out = [0.0] * 7
        out[0] = -((Us76.M0 if self.mixed else self.M[0]) * g / (rs * t) + dt / t)
        for i in range(1, 5):
            background = range(1) if i <= 2 else range(3)
            nb = sum(n[j] for j in background)
            mb = Us76.M0 if self.mixed else sum(n[j] * self.M[j] for j in background) / nb
            thermal = self.ALPHA[i] * rs * dt / g
            if self.eddy_on:
                d = self.DA[i] * (t / 273.15) ** self.DB[i] / nb
                f = d * (self.M[i] + mb * k / d + thermal) / (d + k)
            else:
                f = self.M[i] + thermal
            x = z - self.U[i]
            transport = self.Q[i] * x * x * math.exp(-self.W[i] * x ** 3)
            if i == 1 and z < 97e3:
                e = 97e3 - z
                transport += -3.416248e-12 * e * e * math.exp(-5.008765e-13 * e ** 3)
            out[i] = -(g * f / (rs * t) + transport + dt / t)
        if self.hydrogen:
            out[5] = g * self.M[5] / (rs * t)
            if self.flux_h:
                d = self.DA[5] * (t / 273.15) ** self.DB[5] / sum(n)
                out[6] = self.PHI / d * (t / self.t500) ** (1.0 + self.ALPHA[5]) * math.exp(y[5])
        return out


def us76_upper_table():
    """The cells of the Hermite table (computed once per process)."""
    global _US76_UPPER
    if _US76_UPPER is not None:
        return _US76_UPPER
    T = Us76UpperTable
    y = [math.log(v) for v in T.N86] + [0.0, 0.0]
    sols = []
    for s, (lo, hi) in enumerate(T.SEGMENTS):
        seg = T(s)
        sol = solve_ivp(seg.rhs, (lo, hi), y, method="DOP853", rtol=1e-12, atol=1e-12, dense_output=True)
        sols.append((seg, sol))
        y = list(sol.y[:, -1])
    tau500, w500 = sols[3][1].y[5, -1], sols[3][1].y[6, -1]

    def state(z, segment, below=False):
        seg, sol = sols[segment]
        y = list(sol.sol(z))
        dy = seg.rhs(z, y, below)
        t, dt = T.temperature(z, below)
        n = [math.exp(v) for v in y[:5]] + [0.0]
        dln = list(dy[:5]) + [0.0]
        if seg.hydrogen:
            e = 1.0 + T.ALPHA[5]
            j = T.NH500 + ((w500 - y[6]) * math.exp(-tau500) if seg.flux_h else 0.0)
            n[5] = j * (seg.t500 / t) ** e * math.exp(tau500 - y[5])
            dln[5] = -dy[6] * math.exp(-tau500) / j - e * dt / t - dy[5]
        sn = sum(n)
        snm = sum(ni * mi for ni, mi in zip(n, T.M))
        return (math.log(snm / T.N_AVOGADRO), sum(ni * mi * d for ni, mi, d in zip(n, T.M, dln)) / snm,
                math.log(sn * T.K_BOLTZMANN * t), sum(ni * d for ni, d in zip(n, dln)) / sn + dt / t)

    cells = []
    count = int(round((T.TOP_M - 86e3) / T.CELL_M))
    for c in range(count):
        lo = 86e3 + c * T.CELL_M
        hi = lo + T.CELL_M
        segment = next(i for i, (a, b) in enumerate(T.SEGMENTS) if a <= lo < b)
        a0, s0, b0, t0 = state(lo, segment)
        a1, s1, b1, t1 = state(hi, segment, below=True)
        cells.append((a0, s0, a1, s1, b0, t0, b1, t1))
    _US76_UPPER = cells
    return cells


_US76_UPPER = None


# ---- US Standard Atmosphere 1976 (include/mslv/environment/us76_atmosphere.hpp) ---------
class Us76:
    R0 = 6356766.0
    RSTAR = 8314.32
    M0 = 28.9644
    G0 = 9.80665
    HB = [0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0]
    TB = [288.15, 216.65, 216.65, 228.65, 270.65, 270.65, 214.65, 186.946]
    LB = [-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002, 0.0]
    RATIO = [1.0, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
             0.999694, 0.999641, 0.999579]

    def __init__(self):
        k = self.G0 * self.M0 / self.RSTAR
        self.k = k
        self.pb = [101325.0]
        for b in range(7):
            self.pb.append(self._layer_p(b, self.pb[b], self.HB[b + 1] - self.HB[b]))
        self.upper = us76_upper_table()

    def _layer_p(self, b, pb, dh):
        if self.LB[b] == 0.0:
            return pb * math.exp(-self.k * dh / self.TB[b])
        return pb * math.pow(self.TB[b] / (self.TB[b] + self.LB[b] * dh), self.k / self.LB[b])

    def _lower(self, z):
        h = self.R0 * z / (self.R0 + z)
        b = 0
        hb = self.HB
        while b < 6 and h >= hb[b + 1]:
            b += 1
        tm = self.TB[b] + self.LB[b] * (h - hb[b])
        p = self._layer_p(b, self.pb[b], h - hb[b])
        rho = p * self.M0 / (self.RSTAR * tm)
        return rho, p, tm * self.mw_ratio(z), math.sqrt(1.4 * p / rho)

    def mw_ratio(self, z):
        if z <= 80000.0:
            return 1.0
        u = (z - 80000.0) / 500.0
        i = 11 if u >= 12.0 else int(u)
        w = u - i
        return self.RATIO[i] + w * (self.RATIO[i + 1] - self.RATIO[i])

    @staticmethod
    def upper_temperature(zk):
        if zk < 91.0:
            return 186.8673
        if zk < 110.0:
            u = (zk - 91.0) / -19.9429
            return 263.1905 - 76.3232 * math.sqrt(1.0 - u * u)
        if zk < 120.0:
            return 240.0 + 12.0 * (zk - 110.0)
        r0 = Us76.R0 / 1000.0
        xi = (zk - 120.0) * (r0 + 120.0) / (r0 + zk)
        return 1000.0 - 640.0 * math.exp(-0.01875 * xi)

    def make_sampler(self):
        """Returns f(alt) -> (rho, p, a): what the dynamics need, as fast as Python allows."""
        R0, HB, TB, LB, PB, k = self.R0, self.HB, self.TB, self.LB, self.pb, self.k
        C = self.M0 / self.RSTAR
        EXP = [-k / TB[b] for b in range(7)]
        POW = [k / LB[b] if LB[b] != 0.0 else 0.0 for b in range(7)]
        cells, cell_m, top = self.upper, Us76UpperTable.CELL_M, Us76UpperTable.TOP_M
        last = len(cells) - 1
        exp, pw, sqrt = math.exp, math.pow, math.sqrt
        def sample(alt):
            z = -5000.0 if alt < -5000.0 else alt
            if z <= 86000.0:
                h = R0 * z / (R0 + z)
                if h < 11000.0:
                    b = 0
                elif h < 20000.0:
                    b = 1
                elif h < 32000.0:
                    b = 2
                elif h < 47000.0:
                    b = 3
                elif h < 51000.0:
                    b = 4
                elif h < 71000.0:
                    b = 5
                else:
                    b = 6
                dh = h - HB[b]
                lb = LB[b]
                tm = TB[b] + lb * dh
                if lb == 0.0:
                    p = PB[b] * exp(EXP[b] * dh)
                else:
                    p = PB[b] * pw(TB[b] / (TB[b] + lb * dh), POW[b])
                rho = p * C / tm
                return rho, p, sqrt(1.4 * p / rho)
            u = (z - 86000.0) / cell_m
            i = min(int(u), last)
            a0, s0, a1, s1, b0, t0, b1, t1 = cells[i]
            if z >= top:  # beyond 1000 km: the last slopes
                dz = z - top
                rho, p = exp(a1 + s1 * dz), exp(b1 + t1 * dz)
            else:
                w = u - i
                w1 = 1.0 - w
                h00, h10 = (1.0 + 2.0 * w) * w1 * w1, w * w1 * w1 * cell_m
                h01, h11 = w * w * (3.0 - 2.0 * w), w * w * (w - 1.0) * cell_m
                rho = exp(h00 * a0 + h10 * s0 + h01 * a1 + h11 * s1)
                p = exp(h00 * b0 + h10 * t0 + h01 * b1 + h11 * t1)
            return rho, p, sqrt(1.4 * p / rho)

        return sample


def make_exponential_sampler(layers, us76_sample):
    bases = [l[0] for l in layers]

    def sample(alt):
        i = 0
        while i + 1 < len(layers) and alt > bases[i + 1]:
            i += 1
        rho76, p76, a = us76_sample(alt)
        rho = layers[i][1] * math.exp(-alt / layers[i][2])
        return rho, rho * (p76 / rho76), a

    return sample


# ---- mission -----------------------------------------------------------------------------
@dataclass
class Stage:
    name: str
    inert: float
    prop: float
    isp: float
    thrust: Table1D
    exit_area: float
    area_factor: float
    ref_area: float
    drag: object  # callable cd(mach)
    lift: object  # callable or None


@dataclass
class Phase:
    name: str
    thrust: bool
    law: str
    steer: dict
    kick: float
    end: list  # [(kind, value)]
    separate: bool
    jettison: list
    terminate: bool


@dataclass
class Mission:
    name: str
    earth: dict
    launch: dict
    atmosphere: dict
    gravity: dict
    stages: list
    payload: float
    items: dict  # name -> mass, in file order
    phases: list
    jettison_events: list  # [(item, (kind, value))]
    max_time: float
    impact_alt: float
    min_perigee: float
    method: str
    rtol: float
    atol_scale: float
    max_step: float
    dt: float
    base_dir: str = ""
    integrals_in_error_test: bool = True  # as mslv's integrator.integrals_in_error_test


TRIGGER_KEYS = ["depletion", "duration_s", "time_s", "altitude_m", "speed_m_s", "dynamic_pressure_below_Pa",
                "heat_flux_below_W_m2", "apogee", "apogee_altitude_m", "perigee_altitude_m"]
RISING = {"duration_s", "time_s", "altitude_m", "speed_m_s", "apogee_altitude_m", "perigee_altitude_m"}


def triggers(table):
    # the order of src/mission_loader.cpp (read_triggers): the first one names the event
    return [(k, 0.0 if isinstance(table[k], bool) else float(table[k])) for k in TRIGGER_KEYS if k in table]


def load_mission(path):
    with open(path, "rb") as f:
        doc = tomllib.load(f)
    base = os.path.dirname(os.path.abspath(path))

    def rel(p):
        return p if os.path.isabs(p) else os.path.join(base, p)

    e = doc.get("earth", {})
    earth = dict(R=e.get("radius_m", 6378137.0), mu=e.get("mu_m3_s2", 3.986004418e14),
                 omega=e.get("rotation_rad_s", 7.292115e-5), g0=e.get("g0_m_s2", 9.80665))
    la = doc.get("launch", {})
    launch = dict(lat=la.get("latitude_deg", 0.0) * DEG, lon=la.get("longitude_deg", 0.0) * DEG,
                  alt=la.get("altitude_m", 0.0), azimuth=la.get("azimuth_deg", 90.0) * DEG,
                  speed=la.get("speed_m_s", 0.0), fpa=la.get("flight_path_angle_deg", 90.0) * DEG)
    at = doc.get("atmosphere", {})
    atmosphere = dict(model=at.get("model", "us76"))
    if atmosphere["model"] == "exponential":
        atmosphere["layers"] = [(l.get("base_alt_m", 0.0), l["density_kg_m3"], l["scale_height_m"])
                                for l in at.get("layers", [])] or [(0.0, 1.2256, 9144.0), (9144.0, 1.7523, 6705.6)]
    elif atmosphere["model"] != "us76":
        raise ValueError(f"atmosphere {atmosphere['model']} not supported by the baseline")
    gv = doc.get("gravity", {})
    gravity = dict(model=gv.get("model", "j2"), j2=gv.get("j2", 1.08263e-3), g0=gv.get("g0_m_s2", 9.80665),
                   radius=gv.get("radius_m", earth["R"]))
    veh = doc.get("vehicle", {})
    stages = []
    for i, s in enumerate(veh.get("stage", [])):
        if "thrust_curve" in s:
            c = read_csv(rel(s["thrust_curve"]), ["time_s", "thrust_vac_N"])
            thrust = Table1D(c["time_s"], c["thrust_vac_N"])
        else:
            thrust = Table1D([0.0], [s["thrust_vac_N"]])
        if "nozzle_exit_diameter_m" in s:
            ae = math.pi * s["nozzle_exit_diameter_m"] ** 2 / 4.0
        else:
            ae = s.get("nozzle_exit_area_m2", 0.0)
        sref = s["reference_area_m2"] if "reference_area_m2" in s else math.pi * s["diameter_m"] ** 2 / 4.0
        aero = s.get("aero", {"drag": "paper"})
        kind = aero.get("drag", "paper")
        if kind == "paper":
            drag = lambda mach: 0.25 * (1.0 + mach * mach) if mach < 1.3 else 0.765 / math.sqrt(mach)
        elif kind == "constant":
            cd0 = float(aero["cd"])
            drag = lambda mach, cd0=cd0: cd0
        elif kind == "table":
            c = read_csv(rel(aero["file"]), ["mach", "cd"])
            drag = Table1D(c["mach"], c["cd"])
        else:
            raise ValueError(f"drag model {kind} not supported by the baseline")
        lift = None
        if "lift_slope_per_rad" in aero:
            lift = Table1D([0.0], [aero["lift_slope_per_rad"]])
        elif "lift_slope_file" in aero:
            c = read_csv(rel(aero["lift_slope_file"]), ["mach", "cl_alpha_per_rad"])
            lift = Table1D(c["mach"], c["cl_alpha_per_rad"])
        stages.append(Stage(s.get("name", f"stage{i + 1}"), s["inert_mass_kg"], s["propellant_mass_kg"],
                            s["isp_vac_s"], thrust, ae, s.get("nozzle_area_factor", 1.0), sref, drag, lift))
    items = {j["name"]: j["mass_kg"] for j in veh.get("jettison", [])}
    fl = doc.get("flight", {})
    phases = []
    for i, p in enumerate(fl.get("phase", [])):
        steer = p.get("steering", {"law": "vertical" if i == 0 else "gravity_turn"})
        law = steer["law"]
        if law not in ("vertical", "gravity_turn", "gamma_program", "alpha_program"):
            raise ValueError(f"steering law {law} not supported by the baseline")
        jett = p.get("jettison", [])
        phases.append(Phase(p.get("name", f"phase{i + 1}"), p.get("thrust", False), law, steer,
                            p.get("pitch_kick_deg", 0.0) * DEG, triggers(p.get("end", {})),
                            p.get("separate", False), [jett] if isinstance(jett, str) else list(jett),
                            p.get("terminate", False)))
    jevents = [(j["item"], triggers(j["when"])[0]) for j in fl.get("jettison", [])]
    it = doc.get("integrator", {})
    if it.get("formulation", "flight_path") != "flight_path":
        raise ValueError("the baseline integrates the flight-path formulation only")
    out = doc.get("output", {})
    return Mission(doc.get("name", os.path.splitext(os.path.basename(path))[0]), earth, launch, atmosphere,
                   gravity, stages, veh.get("payload_mass_kg", 0.0), items, phases, jevents,
                   fl.get("max_time_s", 10000.0), fl.get("impact_altitude_m", 0.0),
                   fl.get("min_perigee_altitude_m", 100e3), it.get("method", "adams"), it.get("rtol", 1e-8),
                   it.get("atol_scale", 1.0), it.get("max_step_s", 0.0), out.get("dt_s", 1.0), base,
                   it.get("integrals_in_error_test", True))


# ---- orbit (include/mslv/analysis/orbit.hpp) and frames (core/frames.hpp) ----------------
def inertial(t, r, lon, lat, v, gam, chi, omega):
    th = lon + omega * t
    cl, sl, ct, st = math.cos(lat), math.sin(lat), math.cos(th), math.sin(th)
    north = (-sl * ct, -sl * st, cl)
    east = (-st, ct, 0.0)
    up = (cl * ct, cl * st, sl)
    vn = v * math.cos(gam) * math.cos(chi)
    ve = v * math.cos(gam) * math.sin(chi) + omega * r * cl
    vu = v * math.sin(gam)
    rv = (r * up[0], r * up[1], r * up[2])
    vv = tuple(vn * north[i] + ve * east[i] + vu * up[i] for i in range(3))
    return rv, vv


def apsides(rv, vv, mu):
    """(periapsis radius, apoapsis radius or inf, eccentricity)."""
    rx, ry, rz = rv
    vx, vy, vz = vv
    rn = math.sqrt(rx * rx + ry * ry + rz * rz)
    v2 = vx * vx + vy * vy + vz * vz
    hx, hy, hz = ry * vz - rz * vy, rz * vx - rx * vz, rx * vy - ry * vx
    h2 = hx * hx + hy * hy + hz * hz
    rdv = rx * vx + ry * vy + rz * vz
    c = v2 - mu / rn
    ex, ey, ez = (c * rx - rdv * vx) / mu, (c * ry - rdv * vy) / mu, (c * rz - rdv * vz) / mu
    e = math.sqrt(ex * ex + ey * ey + ez * ez)
    p = h2 / mu
    return p / (1.0 + e), (p / (1.0 - e) if e < 1.0 else math.inf), e


# ---- the simulation ------------------------------------------------------------------------
@dataclass
class Result:
    status: str = "running"
    t: float = 0.0
    x: list = field(default_factory=list)
    events: list = field(default_factory=list)  # [(name, trigger, t)]
    nfev: int = 0
    njev: int = 0
    steps: int = 0
    segments: int = 0
    grid_t: object = None
    grid_y: object = None


class Baseline:
    def __init__(self, mission: Mission):
        self.m = mission
        us = Us76().make_sampler()
        if mission.atmosphere["model"] == "exponential":
            self.air = make_exponential_sampler(mission.atmosphere["layers"], us)
        else:
            self.air = us
        e, g = mission.earth, mission.gravity
        self.mu_kepler = g["g0"] * g["radius"] ** 2 if g["model"] == "inverse_square" else e["mu"]
        self.gravity = self._make_gravity()

    def _make_gravity(self):
        e, g = self.m.earth, self.m.gravity
        model = g["model"]
        if model == "j2":
            mu, Re, j2 = e["mu"], e["R"], g["j2"]

            def grav(r, lat):
                gg = mu / (r * r)
                k = j2 * (Re / r) * (Re / r)
                s, c = math.sin(lat), math.cos(lat)
                return gg * (1.0 - 1.5 * k * (3.0 * s * s - 1.0)), -3.0 * gg * k * s * c
        elif model in ("point_mass", "inverse_square"):
            mu = e["mu"] if model == "point_mass" else g["g0"] * g["radius"] ** 2

            def grav(r, lat):
                return mu / (r * r), 0.0
        elif model == "igf1980":
            Re = e["R"]

            def grav(r, lat):
                s2 = math.sin(lat) ** 2
                g0 = 9.7803267715 * (1.0 + 0.001931851353 * s2) / math.sqrt(1.0 - 0.0066943800229 * s2)
                k = Re / r
                return g0 * k * k, 0.0
        else:
            raise ValueError(f"gravity {model} not supported")
        return grav

    # -- right-hand side of one segment (phase configuration fixed) --
    def make_rhs(self, seg):
        m_ = self.m
        air, grav = self.air, self.gravity
        Re, omega, g0 = m_.earth["R"], m_.earth["omega"], m_.earth["g0"]
        st = seg["stage"]
        thrusting = seg["thrusting"]
        t_ign, m0i, t_phase = seg["ignition_time"], seg["m0i"], seg["phase_start"]
        thrust_table, isp = st.thrust, st.isp
        const_thrust = len(thrust_table.x) == 1
        tvac_const = thrust_table.y0
        backp = st.area_factor * st.exit_area
        sref, drag, lift = st.ref_area, st.drag, st.lift
        law = seg["law"]
        hold = law == "vertical"
        gp = seg.get("gp")
        ap = seg.get("ap")
        w2 = omega * omega
        sin, cos, tan, sqrt, acos = math.sin, math.cos, math.tan, math.sqrt, math.acos
        half_pi = 0.5 * math.pi

        def rhs(t, y):
            r, lon, lat, v, gam, chi, m = y[:7].tolist()
            rho, p, a = air(r - Re)
            gr, gn = grav(r, lat)
            mach = abs(v) / a
            q = 0.5 * rho * v * v
            if thrusting:
                tvac = tvac_const if const_thrust else thrust_table(t - t_ign)
                mdot = tvac / (isp * g0)
                thr = tvac - backp * p
                if thr < 0.0:
                    thr = 0.0
            else:
                tvac = mdot = thr = 0.0
            sg, cg, sc, cc, sl, cl = sin(gam), cos(gam), sin(chi), cos(chi), sin(lat), cos(lat)
            w2r = w2 * r
            v2r = v * v / r
            f_along = -gr * sg + gn * cg * cc + w2r * cl * (sg * cl - cg * sl * cc)
            f_normal = (-gr * cg - gn * sg * cc + v2r * cg + 2.0 * omega * v * cl * sc
                        + w2r * cl * (cg * cl + sg * sl * cc))
            qs = q * sref
            cla = lift(mach) if lift is not None else 0.0
            alpha = 0.0
            if gp is not None:  # gamma(mu) program: realise the commanded rate by alpha
                mu1, mu2, gs, ge, amax, tau = gp
                mu_ = 1.0 - m / m0i
                if mu_ < mu1:
                    gprog, slope = gs, 0.0
                elif mu_ >= mu2:
                    gprog, slope = ge, 0.0
                else:
                    d = mu1 - mu2
                    z = (mu_ - mu2) / d
                    gprog = ge + (gs - ge) * z * z
                    slope = 2.0 * (gs - ge) * (mu_ - mu2) / (d * d)
                rate = slope * (mdot / m0i) + (gprog - gam) / tau
                f = m * (v * rate - f_normal)
                k = qs * cla
                cap = amax if amax > 0.0 else half_pi
                if thr + k <= 1e-9:
                    alpha = 0.0
                elif abs(f) >= thr * sin(cap) + k * cap:
                    alpha = cap if f > 0.0 else -cap
                else:
                    al = f / (thr + k)
                    for _ in range(8):
                        step = (thr * sin(al) + k * al - f) / (thr * cos(al) + k)
                        al -= step
                        if abs(step) < 1e-15:
                            break
                    alpha = cap if al > cap else (-cap if al < -cap else al)
            elif ap is not None:  # alpha program
                am, aps, t1 = ap
                if t >= t1:
                    zz = math.exp(-aps * (t - t1))
                    alpha = -4.0 * am * zz * (1.0 - zz)
            cd = drag(mach)
            dragf = qs * cd
            if alpha != 0.0:
                ca, sa = cos(alpha), sin(alpha)
            else:
                ca, sa = 1.0, 0.0
            liftf = qs * cla * alpha
            fv = thr * ca - dragf
            fn = thr * sa + liftf
            vdot = fv / m + f_along
            if hold:
                gdot = cdot = 0.0
            else:
                gdot = (fn / m + f_normal) / v
                f_side = (-gn * sc + v2r * cg * cg * sc * tan(lat) - 2.0 * omega * v * (sg * cl * cc - cg * sl)
                          + w2r * sl * cl * sc)
                cdot = f_side / (v * cg)
            return [v * sg, v * cg * sc / (r * cl), v * cg * cc / r, vdot, gdot, cdot, -mdot,
                    Re / r * v * cg, gr * sg, dragf / m, thr * (1.0 - ca) / m, (tvac - thr) / m, tvac / m,
                    f_along + gr * sg]

        return rhs

    # -- root functions --
    def make_event(self, kind, value, seg, tag):
        Re, omega, mu, air = self.m.earth["R"], self.m.earth["omega"], self.mu_kepler, self.air
        if kind == "depletion":
            mbo = seg["burnout"]
            f = lambda t, y: y[M] - mbo
        elif kind == "duration_s":
            t_end = seg["phase_start"] + value
            f = lambda t, y: t - t_end
        elif kind == "time_s":
            f = lambda t, y: t - value
        elif kind == "altitude_m":
            f = lambda t, y: y[R] - Re - value
        elif kind in ("speed_m_s", "stall"):
            f = lambda t, y: y[V] - value
        elif kind == "dynamic_pressure_below_Pa":
            f = lambda t, y: 0.5 * air(y[R] - Re)[0] * y[V] * y[V] - value
        elif kind == "heat_flux_below_W_m2":
            f = lambda t, y: 0.5 * air(y[R] - Re)[0] * abs(y[V]) * y[V] * y[V] - value
        elif kind == "apogee":
            f = lambda t, y: math.sin(y[GAM])
        elif kind == "apogee_altitude_m":
            def f(t, y):
                ra = apsides(*inertial(t, *y[:6].tolist(), omega), mu)[1]
                return (ra if math.isfinite(ra) else 1e15) - Re - value
        elif kind == "perigee_altitude_m":
            f = lambda t, y: apsides(*inertial(t, *y[:6].tolist(), omega), mu)[0] - Re - value
        elif kind == "impact":
            f = lambda t, y: y[R] - Re - (value - 1e-3)
        else:
            raise ValueError(kind)
        f.terminal = True
        f.direction = 1.0 if kind in RISING else -1.0
        f.tag = tag
        return f

    # -- the executive (src/simulation.cpp) --
    def run(self, method="DOP853", rtol=None, dt=None, grid=True, count_steps=False, rhs_timer=None,
            segment_log=None):
        """Flies the mission. `rhs_timer`: a one-element list that accumulates the time spent in
        the right-hand side (perf_counter around each call; for the profile, not for timing).
        `segment_log`: a list that gets (segment, t0, x0) of every solve_ivp call."""
        m_ = self.m
        rtol = m_.rtol if rtol is None else rtol
        dt = m_.dt if dt is None else dt
        la = m_.launch
        x = [0.0] * 14
        x[R] = m_.earth["R"] + la["alt"]
        x[LON], x[LAT], x[V], x[GAM], x[CHI] = la["lon"], la["lat"], la["speed"], la["fpa"], la["azimuth"]
        x[M] = m_.payload + sum(s.inert + s.prop for s in m_.stages) + sum(m_.items.values())
        scale = list(STATE_SCALE)
        scale[M] *= max(1.0, 1e-3 * x[M])
        atol = np.array([rtol * m_.atol_scale * s for s in scale])
        rtol_used = rtol
        if not m_.integrals_in_error_test:
            # As mslv does with integrals_in_error_test = false: the auxiliary integrals (components
            # 7-13) out of the error test, and for DOP853's RMS norm the weights scaled by sqrt(14/7) so that the norm is
            # the one over the flight state alone (LSODA's max norm needs no scaling).
            atol[7:] = 1e300
            if method != "LSODA":
                rtol_used = rtol / math.sqrt(2.0)
                atol[:7] /= math.sqrt(2.0)
        opts = dict(method=method, rtol=rtol_used, atol=atol)
        if m_.max_step > 0:
            opts["max_step"] = m_.max_step
        ns = len(m_.stages)
        prop_left = [s.prop for s in m_.stages]
        ignited, ign_time, ign_mass = [False] * ns, [0.0] * ns, [0.0] * ns
        attached = {k: True for k in m_.items}
        fired = [False] * len(m_.jettison_events)
        res = Result()
        grid_t, grid_y = [], []
        state = dict(t=0.0, x=x, phase=0, stage=0, seg=None)

        def begin_phase():
            p = m_.phases[state["phase"]]
            s = state["stage"]
            x = state["x"]
            t = state["t"]
            x[GAM] -= p.kick
            if p.thrust and not ignited[s]:
                ignited[s], ign_time[s], ign_mass[s] = True, t, x[M]
            seg = dict(stage=m_.stages[s], thrusting=p.thrust, phase_start=t, law=p.law,
                       ignition_time=ign_time[s] if ignited[s] else t,
                       m0i=ign_mass[s] if ignited[s] else x[M], burnout=x[M] - prop_left[s])
            if p.law == "gamma_program":
                st = p.steer
                gs = st["gamma_start_deg"] * DEG if "gamma_start_deg" in st else x[GAM]
                seg["gp"] = (st["mu1"], st["mu2"], gs, st["gamma_end_deg"] * DEG, st.get("alpha_max_deg", 0.0) * DEG,
                             st.get("tracking_time_s", 2.0))
            elif p.law == "alpha_program":
                st = p.steer
                seg["ap"] = (st["alpha_m_deg"] * DEG, st["a_per_s"], st.get("t1_s", t))
            state["seg"] = seg
            roots = [("end", k, v, -1) for k, v in p.end]
            immediate = next((k for k, v in p.end if (k == "duration_s" and v <= 0.0) or (k == "time_s" and v <= t)),
                             None)
            if p.thrust:
                roots.append(("depletion", "depletion", 0.0, -1))
                if prop_left[s] <= 0.0 and immediate is None:
                    immediate = "depletion"
            roots += [("jettison", k, v, j) for j, (item, (k, v)) in enumerate(m_.jettison_events) if not fired[j]]
            roots.append(("impact", "impact", m_.impact_alt, -1))
            if p.law != "vertical":
                roots.append(("stall", "stall", 1.0, -1))
            state["roots"] = roots
            if immediate is not None:
                end_phase(immediate)

        def drop_item(name):
            if not attached[name]:
                return
            attached[name] = False
            seg, x = state["seg"], state["x"]
            mu_before = 1.0 - x[M] / seg["m0i"]
            x[M] -= m_.items[name]
            seg["burnout"] -= m_.items[name]
            seg["m0i"] = x[M] / (1.0 - mu_before)
            if ignited[state["stage"]]:
                ign_mass[state["stage"]] = seg["m0i"]

        def end_phase(trigger):
            p = m_.phases[state["phase"]]
            s = state["stage"]
            x, seg = state["x"], state["seg"]
            if seg["thrusting"]:
                prop_left[s] = max(0.0, x[M] - seg["burnout"])
            name = p.name + " end"
            for item in p.jettison:
                drop_item(item)
            if p.separate:
                x[M] -= m_.stages[s].inert + prop_left[s]
                prop_left[s] = 0.0
                state["stage"] += 1
                name += ", " + m_.stages[s].name + " separation"
            res.events.append((name, trigger, state["t"]))
            if p.terminate or state["phase"] + 1 >= len(m_.phases):
                rv, vv = inertial(state["t"], *x[:6], m_.earth["omega"])
                rp, ra, e = apsides(rv, vv, self.mu_kepler)
                res.status = "orbit" if e < 1.0 and rp - m_.earth["R"] > m_.min_perigee else "suborbital"
                return
            state["phase"] += 1
            begin_phase()

        begin_phase()
        # lift-off check for a start at rest
        if res.status == "running" and la["speed"] == 0.0:
            xd = self.make_rhs(state["seg"])(0.0, np.array(state["x"]))
            if xd[V] <= 0.0:
                res.status = "no_liftoff"
        k_grid = 1
        while res.status == "running":
            t0, x0, seg = state["t"], state["x"], state["seg"]
            events = [self.make_event(kind if src not in ("impact", "stall") else src, v, seg, i)
                      for i, (src, kind, v, j) in enumerate(state["roots"])]
            counter = None
            if count_steps:  # called once per step (never changes sign): counts steps
                counter = [0]

                def count(t, y):
                    counter[0] += 1
                    return 1.0
                events.append(count)
            t_eval = None
            if grid:
                while k_grid * dt <= t0:
                    k_grid += 1
                n_max = int((m_.max_time - k_grid * dt) / dt) + 1
                t_eval = (k_grid + np.arange(max(n_max, 0))) * dt
                t_eval = t_eval[t_eval <= m_.max_time]
                if t_eval.size == 0:
                    t_eval = None
            fun = self.make_rhs(seg)
            if segment_log is not None:
                segment_log.append((dict(seg), t0, list(x0)))
            if rhs_timer is not None:
                inner, clock = fun, time.perf_counter

                def fun(t, y):
                    c0 = clock()
                    out = inner(t, y)
                    rhs_timer[0] += clock() - c0
                    return out
            sol = solve_ivp(fun, (t0, m_.max_time), np.array(x0), events=events, t_eval=t_eval, **opts)
            if sol.status < 0:
                raise RuntimeError(f"solve_ivp failed at t = {sol.t[-1] if sol.t.size else t0}: {sol.message}")
            res.nfev += int(sol.nfev)
            res.njev += int(sol.njev)
            res.segments += 1
            if counter is not None:
                res.steps += counter[0] - 1
            if grid and sol.t.size:
                grid_t.append(sol.t)
                grid_y.append(sol.y)
                k_grid = int(round(sol.t[-1] / dt)) + 1
            if sol.status == 0:  # reached max_time
                state["t"], state["x"] = float(sol.t[-1]), sol.y[:, -1].tolist()
                res.status = "time_limit"
                break
            # a terminal event: the earliest one(s)
            t_hit = min(te[0] for te in sol.t_events if te.size)
            fired_now = [i for i, te in enumerate(sol.t_events[:len(state["roots"])]) if te.size and te[0] == t_hit]
            state["t"] = float(t_hit)
            state["x"] = sol.y_events[fired_now[0]][0].tolist()
            phase_trigger = None
            for i in fired_now:
                src, kind, v, j = state["roots"][i]
                if src in ("impact", "stall"):
                    res.status = "impact" if src == "impact" else "stalled"
                    res.events.append((src, src, state["t"]))
                elif src == "jettison":
                    fired[j] = True
                    drop_item(m_.jettison_events[j][0])
                    res.events.append(("jettison " + m_.jettison_events[j][0], kind, state["t"]))
                elif phase_trigger is None:
                    phase_trigger = kind
            if res.status != "running":
                break
            if phase_trigger is not None:
                end_phase(phase_trigger)
            else:
                state["roots"] = [r for r in state["roots"] if r[0] != "jettison" or not fired[r[3]]]
        res.t, res.x = state["t"], list(state["x"])
        if grid_t:
            res.grid_t = np.concatenate(grid_t)
            res.grid_y = np.concatenate(grid_y, axis=1)
        return res


def final_state_dict(res: Result):
    x = res.x
    return dict(t_s=res.t, r_m=x[R], lon_rad=x[LON], lat_rad=x[LAT], speed_m_s=x[V], gamma_rad=x[GAM],
                chi_rad=x[CHI], mass_kg=x[M], downrange_m=x[DR])


def timed_runs(baseline: Baseline, method, rtol, reps=3, grid=True):
    """CPU time (process_time) of `reps` runs and the details of the last one. Steps are counted by
    an extra event function that never fires (one Python call per step: below 0.1 % of a run)."""
    cpu = []
    res = None
    for _ in range(reps):
        c0 = time.process_time()
        res = baseline.run(method=method, rtol=rtol, grid=grid, count_steps=True)
        cpu.append(time.process_time() - c0)
    return dict(method=method, rtol=rtol, reps=reps, grid=grid, cpu_s=sorted(cpu), cpu_median_s=float(np.median(cpu)),
                status=res.status, nfev=res.nfev, njev=res.njev, steps=res.steps, segments=res.segments,
                final_state=final_state_dict(res), events=[dict(name=n, trigger=k, t_s=t) for n, k, t in res.events])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mission")
    ap.add_argument("--method", default="DOP853")
    ap.add_argument("--rtol", type=float, default=None)
    ap.add_argument("--reps", type=int, default=1)
    ap.add_argument("--no-grid", action="store_true", help="no output grid (events only)")
    a = ap.parse_args(argv)
    b = Baseline(load_mission(a.mission))
    out = timed_runs(b, a.method, a.rtol if a.rtol is not None else b.m.rtol, a.reps, grid=not a.no_grid)
    out["mission"] = b.m.name
    json.dump(out, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
