"""mslv.linearise: the kinematic rows of A against the flight-path equations (theory.md section
3: r' = V sin(gamma), lambda' = V cos(gamma) sin(chi) / (r cos(phi)), phi' = V cos(gamma)
cos(chi) / r), differentiated by hand here; B against central differences through the API;
exports; what cannot be differentiated."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

import mslv
from conftest import DEFAULT_MISSION


@pytest.fixture(scope="module")
def lin():
    return mslv.linearise(DEFAULT_MISSION, times=[3.0, 30.0, 120.0, 300.0, 520.0])


def test_shapes_names_and_times(lin):
    assert len(lin) == 5 and lin.A.shape == (5, 14, 14) and lin.B.shape == (5, 14, 3)
    assert list(lin.t_s) == [3.0, 30.0, 120.0, 300.0, 520.0]
    assert lin.mode[0] == "hold" and lin.mode[1] == "attitude"
    assert lin.index("gamma_rad") == 4 and lin.index("throttle") == 2
    with pytest.raises(KeyError, match="unknown state or input 'gama'"):
        lin.index("gama")
    assert np.all(lin.closed_loop)
    assert np.all(lin.A[:, :, 7:] == 0.0)  # the running integrals never feed back


def test_kinematic_rows_are_the_flight_path_equations_differentiated_by_hand(lin):
    r, lon, lat, v, g, chi = (lin.x[:, k] for k in range(6))
    i = {n: lin.index(n) for n in ("r_m", "lon_rad", "lat_rad", "speed_m_s", "gamma_rad", "chi_rad")}
    for k in range(len(lin)):
        A = lin.A[k]
        # r' = V sin(gamma)
        assert A[i["r_m"], i["speed_m_s"]] == pytest.approx(math.sin(g[k]), rel=1e-14, abs=1e-16)
        assert A[i["r_m"], i["gamma_rad"]] == pytest.approx(v[k] * math.cos(g[k]), rel=1e-13, abs=1e-12)
        assert A[i["r_m"], i["r_m"]] == 0.0 and A[i["r_m"], i["chi_rad"]] == 0.0
        # phi' = V cos(gamma) cos(chi) / r
        assert A[i["lat_rad"], i["r_m"]] == pytest.approx(-v[k] * math.cos(g[k]) * math.cos(chi[k]) / r[k] ** 2,
                                                          rel=1e-12, abs=1e-25)
        assert A[i["lat_rad"], i["chi_rad"]] == pytest.approx(-v[k] * math.cos(g[k]) * math.sin(chi[k]) / r[k],
                                                              rel=1e-12, abs=1e-20)
        # lambda' = V cos(gamma) sin(chi) / (r cos(phi))
        assert A[i["lon_rad"], i["lat_rad"]] == pytest.approx(
            v[k] * math.cos(g[k]) * math.sin(chi[k]) * math.sin(lat[k]) / (r[k] * math.cos(lat[k]) ** 2),
            rel=1e-12, abs=1e-20)
        assert A[i["lon_rad"], i["speed_m_s"]] == pytest.approx(
            math.cos(g[k]) * math.sin(chi[k]) / (r[k] * math.cos(lat[k])), rel=1e-12, abs=1e-22)
        # the kinematics do not depend on the command
        assert np.all(lin.B[k, :3, :] == 0.0)


def test_b_against_central_differences_through_the_api():
    sim = mslv.Simulation(mslv.load_mission(DEFAULT_MISSION))
    sim.advance_to(60.0)
    d = sim.linearise()
    u = np.asarray(d["u"])
    for k, h in ((0, 1e-5), (1, 1e-5)):  # alpha, beta (the throttle is at its limit: one-sided)
        up, um = u.copy(), u.copy()
        up[k] += h
        um[k] -= h
        fd = (np.asarray(sim.linearise(u=list(up))["xdot"]) - np.asarray(sim.linearise(u=list(um))["xdot"])) / (2 * h)
        scale = np.abs(fd[:7]).max()
        np.testing.assert_allclose(d["B"][:7, k], fd[:7], rtol=2e-5, atol=1e-8 * scale)
    # linearising about a neighbouring state: its xdot is the model's there
    x = np.asarray(d["x"])
    x2 = x.copy()
    x2[3] += 1.0
    d2 = sim.linearise(x=list(x2))
    assert np.asarray(d2["x"])[3] == x[3] + 1.0 and not np.array_equal(d2["xdot"], d["xdot"])
    with pytest.raises(mslv.ConfigError, match="x must have 14 values"):
        sim.linearise(x=[1.0, 2.0])
    with pytest.raises(mslv.ConfigError, match="u must have 3 values"):
        sim.linearise(u=[0.0])


def test_eigenvalues_and_npz(lin, tmp_path):
    ev = lin.eigenvalues()
    assert ev.shape == (5, 7)
    for k in range(5):  # the invariants of the flight-state block: trace and determinant
        a = lin.A[k, :7, :7]
        assert np.sum(ev[k]).real == pytest.approx(np.trace(a), rel=1e-9, abs=1e-15)
        assert abs(np.sum(ev[k]).imag) < 1e-12
        assert np.prod(ev[k]).real == pytest.approx(np.linalg.det(a), rel=1e-6, abs=1e-40)
    p = lin.to_npz(tmp_path / "lin.npz")
    back = np.load(p)
    np.testing.assert_array_equal(back["A"], lin.A)
    assert list(back["state_names"]) == list(mslv.STATE_NAMES) and list(back["input_names"]) == list(mslv.INPUT_NAMES)
    assert list(back["phase_names"]) == lin.phase_names and back["phase_names"][back["phase_index"][1]] == "S1 turn"
    assert [f.name for f in tmp_path.iterdir()] == ["lin.npz"]


def test_python_steering_has_no_closed_loop():
    m = mslv.load_mission(DEFAULT_MISSION)

    def steer(inp):
        return mslv.SteeringCommand(alpha_rad=math.radians(-3.0) if inp.phase_time_s < 4.0 else 0.0, beta_rad=0.0,
                                    throttle=1.0)
    assert m.phases[1].name == "S1 turn"
    m.phases[1].steering = mslv.ExternalSteeringConfig()
    lin = mslv.linearise(m, times=[10.0, 40.0], steering=steer)
    assert not lin.closed_loop[1] and np.all(np.isnan(lin.A_closed[1]))
    assert np.all(np.isfinite(lin.A[1])) and np.all(np.isfinite(lin.B[1]))


def test_times_are_sorted_once_and_not_before_the_launch():
    lin = mslv.linearise(DEFAULT_MISSION, times=[30.0, 0.0, 30.0, 1e5])
    assert list(lin.t_s) == [0.0, 30.0]  # sorted, once, and nothing after the flight's end
    with pytest.raises(ValueError, match="times must be >= 0"):
        mslv.linearise(DEFAULT_MISSION, times=[-5.0, 10.0])


def test_default_times_need_rows():
    m = mslv.load_mission(DEFAULT_MISSION)
    m.output.record_trajectory = False
    with pytest.raises(ValueError, match="give times"):
        mslv.linearise(m)
    assert len(mslv.linearise(m, times=[10.0])) == 1


def test_default_times_are_the_rows_without_events(default_result):
    lin = mslv.linearise(default_result)
    t = default_result.trajectory["t_s"]
    ev = default_result.trajectory["event"]
    assert list(lin.t_s) == sorted(set(t[ev == 0].tolist()))


# ---- state-transition matrix and Gramians -------------------------------------------------------
def _planar_mission():
    """The default mission on a non-rotating Earth from the equator due east: the flight stays in
    the equatorial plane, and J2 is symmetric about it, so the out-of-plane motion (latitude,
    heading) decouples from the in-plane one, and nothing depends on longitude."""
    m = mslv.load_mission(DEFAULT_MISSION)
    m.earth.rotation_radps = 0.0
    m.launch.latitude_deg = 0.0
    m.launch.azimuth_deg = 90.0
    return m


def _reference_phi(m, t0, t1, t_eval):
    """Phi by another method: A on a fine grid (2401 times), splined, and dPhi/dt = A Phi by an
    adaptive Dormand-Prince 8(5,3) (scipy) at tight tolerances."""
    scipy = pytest.importorskip("scipy.integrate")
    from scipy.interpolate import CubicSpline
    fine = mslv.linearise(m, times=np.linspace(t0, t1, 2401))
    spline = CubicSpline(fine.t_s, fine.A[:, :7, :7], axis=0)
    sol = scipy.solve_ivp(lambda t, y: (spline(t) @ y.reshape(7, 7)).ravel(), (t0, t1), np.eye(7).ravel(),
                          method="DOP853", rtol=1e-12, atol=1e-15, t_eval=t_eval)
    assert sol.success
    return sol.y.T.reshape(-1, 7, 7)


def _worst_relative(phi, ref):
    """Largest difference, element by element in the Gramians' scaled units, against the size
    of the matrix, over the times."""
    d = np.array([mslv.linearisation.DEFAULT_SCALES[n] for n in mslv.linearisation.FLIGHT_STATE])
    scaled = lambda p: p / d[:, None] * d[None, :]  # noqa: E731
    return max(np.abs(scaled(a) - scaled(b)).max() / np.abs(scaled(b)).max() for a, b in zip(phi, ref))


def test_phi_against_an_independent_variational_integration():
    m = mslv.load_mission(DEFAULT_MISSION)
    # the coast between S2 and S3 (no thrust, no air worth the name): A is smooth
    la = mslv.linear_analysis(m, 200.0, 400.0, dt_s=0.5)
    assert np.allclose(la.Phi[0], np.eye(7), rtol=0, atol=0)
    assert _worst_relative(la.Phi, _reference_phi(m, 200.0, 400.0, la.t_s)) < 1e-9
    # in a burn through the air A jumps where the Mach number crosses a node of the drag table
    # (dCd/dMach is piecewise constant) and kinks at the thrust curve's: both methods step over
    # them, so they agree to first order in the step only (docs/linearisation.md, section 5)
    la = mslv.linear_analysis(m, 20.0, 80.0, dt_s=0.5)
    assert _worst_relative(la.Phi, _reference_phi(m, 20.0, 80.0, la.t_s)) < 2e-3


def test_gramian_ranks_of_a_planar_flight():
    m = _planar_mission()
    lat, chi = 2, 5  # FLIGHT_STATE indices
    # alpha and throttle act in the plane: latitude and heading cannot be reached
    c = mslv.linear_analysis(m, 20.0, 80.0, inputs=("alpha_rad", "throttle")).controllability
    assert c.rank == 5
    assert np.abs(c.weakest_direction[[lat, chi]]).sum() > 0.999  # the uncontrollable pair
    assert c.singular_values[5] < 1e-15 * c.singular_values[0]
    # beta alone reaches the out-of-plane pair only; all three inputs reach everything
    assert mslv.linear_analysis(m, 20.0, 80.0, inputs=("beta_rad",)).controllability.rank == 2
    assert mslv.linear_analysis(m, 20.0, 80.0).controllability.rank == 7
    # an altimeter sees the in-plane motion but not the longitude (nothing depends on it) nor the
    # out-of-plane pair; adding longitude, then latitude, makes it 5, then 7
    assert mslv.linear_analysis(m, 20.0, 80.0, sensors=("r_m",)).observability.rank == 4
    assert mslv.linear_analysis(m, 20.0, 80.0, sensors=("r_m", "lon_rad")).observability.rank == 5
    assert mslv.linear_analysis(m, 20.0, 80.0, sensors=("r_m", "lon_rad", "lat_rad")).observability.rank == 7


def test_a_vertical_rise_is_not_controllable_by_alpha_or_beta():
    # gamma and chi are held in a vertical rise: the attitude angles do nothing there
    m = mslv.load_mission(DEFAULT_MISSION)
    c = mslv.linear_analysis(m, 1.0, 7.0, inputs=("alpha_rad", "beta_rad")).controllability
    assert c.rank == 0 and c.singular_values[0] == 0.0
    assert mslv.linear_analysis(m, 1.0, 7.0, inputs=("throttle",)).controllability.rank >= 1


def test_linear_analysis_refuses_windows_across_events_and_bad_names():
    m = mslv.load_mission(DEFAULT_MISSION)
    with pytest.raises(ValueError, match="crosses the event 'S1 turn end, S1 separation' at 86.6.* 'S1 turn' -> 'S2 burn'"):
        mslv.linear_analysis(m, 80.0, 100.0)
    # an event that changes neither phase nor stage is a jump too (the fairing's mass)
    with pytest.raises(ValueError, match="crosses the event 'jettison fairing'"):
        mslv.linear_analysis(m, 150.0, 160.0)
    with pytest.raises(ValueError, match="unknown input 'pitch'"):
        mslv.linear_analysis(m, 20.0, 30.0, inputs=("pitch",))
    with pytest.raises(ValueError, match="unknown sensor 'alt_m'"):
        mslv.linear_analysis(m, 20.0, 30.0, sensors=("alt_m",))
    with pytest.raises(ValueError, match="need t0_s < t1_s"):
        mslv.linear_analysis(m, 30.0, 20.0)


def _air_launch():
    """The default vehicle launched at 10 km, 300 m/s, 40 deg, in a gravity turn from t = 0
    (no vertical rise): the initial state is the launch fields, and 0-60 s is one segment."""
    m = mslv.load_mission(DEFAULT_MISSION)
    m.flight.phases = m.flight.phases[1:]
    m.phases[0].steering = mslv.GravityTurnConfig()
    m.launch.altitude_m = 10000.0
    m.launch.speed_mps = 300.0
    m.launch.flight_path_angle_deg = 40.0
    return m


def test_phi_predicts_the_nonlinear_flight_to_first_order(tmp_path):
    rep = mslv.linearisation.compare_with_nonlinear(_air_launch(), 60.0, sizes=(1e-2, 1e-1, 1.0))
    assert rep.error.shape == (3, 7, len(rep.t_s))
    assert np.all(rep.error[:, :, 0] == 0.0)  # at t0 the prediction is the change itself
    # every column of Phi predicts its nonlinear change to 0.1 % at some size, 60 s later
    assert np.all(np.nanmin(rep.error[:, :, -1], axis=0) < 1e-3), rep.error[:, :, -1]
    # and where the flight is nonlinear (altitude, speed), the error grows with the change, like
    # the second-order term it is: about ten times for ten times the change
    for name in ("r_m", "speed_m_s"):
        j = rep.variables.index(name)
        ratio = rep.error[2, j, -1] / rep.error[1, j, -1]
        assert 5.0 < ratio < 20.0, (name, ratio)
    png = rep.plot(tmp_path / "linearity.png")
    assert open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n"


def test_compare_with_nonlinear_refuses_a_vertical_start():
    with pytest.raises(ValueError, match="vertical rise"):
        mslv.linearisation.compare_with_nonlinear(mslv.load_mission(DEFAULT_MISSION), 5.0)


def test_imu_output_matrix():
    sim = mslv.Simulation(mslv.load_mission(DEFAULT_MISSION))
    sim.advance_to(520.0)  # the third stage's burn, above the air
    d = sim.linearise()
    fb = np.asarray(d["specific_force_body_mps2"])
    nav = sim.navigation()
    np.testing.assert_allclose(fb, nav.specific_force_body_mps2, rtol=1e-12, atol=1e-12)
    m = d["x"][6]
    # in a vacuum an accelerometer along the thrust axis reads T/m: d/dm = -(T/m)/m
    assert d["C_imu"][0, 6] == pytest.approx(-fb[0] / m, rel=1e-6)
    assert np.all(d["C_imu"][:, 7:] == 0.0)
    # the planar flight: an accelerometer and an altimeter see the in-plane motion (r, V, gamma,
    # m) but neither the longitude nor the out-of-plane pair
    m2 = _planar_mission()
    o = mslv.linear_analysis(m2, 20.0, 80.0, sensors=("r_m", "imu")).observability
    assert o.rank == 4
    assert np.abs(o.weakest_direction[[1, 2, 5]]).sum() > 0.99
    with pytest.raises(ValueError, match="unknown sensor 'gyro'"):
        mslv.linear_analysis(m2, 20.0, 30.0, sensors=("gyro",))


def test_the_report_of_an_air_launch_has_the_linearity_plot(tmp_path):
    notes = []
    paths = mslv.linearisation.write_report(_air_launch(), tmp_path, dt_s=2.0, progress=notes.append)
    assert os.path.basename(paths["plot_linearity"]) == "linearity.png"
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == [
        "eigenvalues.png", "gramian_singular_values.png", "linearity.png"]
    assert any("window 1.0-" in n and "controllability rank" in n for n in notes)
