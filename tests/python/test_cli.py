"""The mslv command in a subprocess: run / plot / info, exit codes, identical CSV to mslv-run."""

from __future__ import annotations

import json
import math
import signal
import subprocess
import time

import pytest

import mslv

from conftest import DATA, DEFAULT_MISSION, G0


def _run(cmd, **kw):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=300, **kw)


def _strip_cpu(summary):
    s = json.loads(summary)
    s["integrator"].pop("cpu_time_s")
    return s


@pytest.mark.parametrize("mission", ["mslv_default.toml", "vega.toml"])
def test_run_writes_the_same_bytes_as_mslv_run(tmp_path, mslv_cmd, mslv_run_cmd, cpp_build_mslv_run, mission):
    path = DATA / "missions" / mission
    py_dir = tmp_path / "py"
    r = _run([mslv_cmd, "run", path, "-o", py_dir, "--no-plots"])
    assert r.returncode == 0, r.stderr
    assert "orbit reached" in r.stderr
    runners = [mslv_run_cmd, cpp_build_mslv_run]
    for k, exe in enumerate(runners):
        d = tmp_path / f"cpp{k}"
        d.mkdir()
        c = _run([exe, path, "-o", d / "trajectory.csv", "--events", d / "events.csv", "--summary", d / "summary.json"])
        assert c.returncode == 0, c.stderr
        py_traj = (py_dir / "trajectory.csv").read_bytes()
        assert len(py_traj) > 100_000
        assert py_traj == (d / "trajectory.csv").read_bytes(), exe
        assert (py_dir / "events.csv").read_bytes() == (d / "events.csv").read_bytes(), exe
        assert _strip_cpu((py_dir / "summary.json").read_text()) == _strip_cpu((d / "summary.json").read_text())


def test_run_with_dt_and_plots(tmp_path, mslv_cmd, mslv_run_cmd):
    r = _run([mslv_cmd, "run", DEFAULT_MISSION, "-o", tmp_path, "--dt", "5"])
    assert r.returncode == 0, r.stderr
    c = _run([mslv_run_cmd, DEFAULT_MISSION, "-o", tmp_path / "c.csv", "--dt", "5"])
    assert c.returncode == 0
    assert (tmp_path / "trajectory.csv").read_bytes() == (tmp_path / "c.csv").read_bytes()
    pngs = sorted(p.name for p in (tmp_path / "plots").glob("*.png"))
    assert "overview.png" in pngs and "ground_track.png" in pngs and "loss_budget.png" in pngs
    assert len(pngs) == 15
    assert "mslv: plotting 15 figures" in r.stderr  # the progress line (stderr is not a terminal here)
    track = json.loads((tmp_path / "ground_track.geojson").read_text())
    assert len(track["features"][0]["geometry"]["coordinates"][0]) == len((tmp_path / "trajectory.csv").read_text().splitlines()) - 1
    assert (tmp_path / "ground_track.kml").read_text().startswith("<?xml")
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["status"] == "orbit" and s["orbit"]["perigee_alt_m"] > 100e3


def test_run_and_plot_a_trajectory_without_positions(tmp_path, mslv_cmd):
    # output.columns without lon/lat: the runs succeed, the map files are skipped with a note
    text = open(DEFAULT_MISSION).read().replace('"../aero/', f'"{DATA / "aero"}/')  # its tables, from here
    assert text.count("\n[output]\n") == 1
    mission = tmp_path / "few.toml"
    mission.write_text(text.replace("\n[output]\n", '\n[output]\ncolumns = ["t_s", "alt_m", "stage", "speed_m_s", "mach"]\n'))
    r = _run([mslv_cmd, "run", mission, "-o", tmp_path / "out"])
    assert r.returncode == 0, r.stderr
    assert "no ground_track.kml/.geojson" in r.stderr and not (tmp_path / "out" / "ground_track.kml").exists()
    assert (tmp_path / "out" / "plots" / "altitude.png").exists()
    p = _run([mslv_cmd, "plot", tmp_path / "out" / "trajectory.csv", "-o", tmp_path / "p"])
    assert p.returncode == 0, p.stderr
    assert "no ground_track.kml/.geojson" in p.stderr and (tmp_path / "p" / "mach.png").exists()


def test_plot_a_saved_run(tmp_path, mslv_cmd, mslv_run_cmd):
    c = _run([mslv_run_cmd, DEFAULT_MISSION, "-o", tmp_path / "trajectory.csv", "--events", tmp_path / "events.csv"])
    assert c.returncode == 0
    r = _run([mslv_cmd, "plot", tmp_path / "trajectory.csv", "-o", tmp_path / "plots", "--format", "svg"])
    assert r.returncode == 0, r.stderr
    svgs = list((tmp_path / "plots").glob("*.svg"))
    assert len(svgs) == 15
    thrust = (tmp_path / "plots" / "thrust.svg").read_text()
    assert "S1 separation" in thrust  # the event labels come from events.csv beside the trajectory
    assert "thrust [kN]" in thrust  # the axis label (svg keeps text as text)


def test_info_prints_stage_figures(mslv_cmd):
    r = _run([mslv_cmd, "info", DEFAULT_MISSION])
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "lift-off mass 14240.0 kg" in out
    m0 = [14240.0, 14240.0 - 10000.0, 14240.0 - 10000.0 - 3150.0]
    mp = [9000.0, 2800.0, 700.0]
    isp = [275.0, 290.0, 295.0]
    dvs = [i * G0 * math.log(m / (m - p)) for i, m, p in zip(isp, m0, mp)]
    lines = [l.split() for l in out.splitlines() if l[:1] in "123" and len(l.split()) == 12]
    assert [l[1] for l in lines] == ["S1", "S2", "S3"]
    for l, dv, m in zip(lines, dvs, m0):
        assert float(l[4]) == pytest.approx(m, abs=0.05)
        assert float(l[10]) == pytest.approx(dv, abs=0.05)
    # As flown: the fairing (100 kg) goes during stage 2, so stage 3 starts 100 kg lighter than
    # planned (Tsiolkovsky by hand), and the three stages add up to the summary's ideal delta-v.
    flown = [float(l[11]) for l in lines]
    dv3 = isp[2] * G0 * math.log((m0[2] - 100.0) / (m0[2] - 100.0 - mp[2]))
    assert flown[2] == pytest.approx(dv3, abs=0.5)
    assert flown[0] == pytest.approx(dvs[0], abs=0.5)
    # Stage 2 drops the fairing during its burn: between Tsiolkovsky with and without it aboard.
    assert isp[1] * G0 * math.log(m0[1] / (m0[1] - mp[1])) < flown[1]
    assert flown[1] < isp[1] * G0 * math.log((m0[1] - 100.0) / (m0[1] - 100.0 - mp[1]))
    summary = mslv.simulate(mslv.load_mission(str(DEFAULT_MISSION))).summary
    assert sum(flown) == pytest.approx(summary["delta_v_budget"]["ideal_m_s"], abs=0.3)
    assert f"total ideal delta-v {sum(dvs):.1f} m/s planned, " in out


def test_exit_code_2_for_bad_input(tmp_path, mslv_cmd, mslv_run_cmd):
    bad = tmp_path / "bad.toml"
    bad.write_text(DEFAULT_MISSION.read_text().replace("isp_vac_s = 275.0", "isp_vac_s = -3", 1)
                   .replace('"../aero/mv_cd.csv"', f'"{DATA}/aero/mv_cd.csv"'))
    for cmd in ([mslv_cmd, "run", bad, "-o", tmp_path / "o"], [mslv_cmd, "info", bad], [mslv_run_cmd, bad, "-q"]):
        r = _run(cmd)
        assert r.returncode == 2, (cmd, r.stderr)
        assert f"{bad}:" in r.stderr and "vehicle.stage[1].isp_vac_s: invalid value -3: must be > 0" in r.stderr
    assert not (tmp_path / "o" / "trajectory.csv").exists()
    assert _run([mslv_cmd, "run", tmp_path / "missing.toml"]).returncode == 2
    assert _run([mslv_cmd, "run", DEFAULT_MISSION, "--dt", "-1"]).returncode == 2
    assert _run([mslv_cmd, "frobnicate"]).returncode == 2
    assert _run([mslv_cmd, "plot", bad, "-o", tmp_path / "p"]).returncode == 2


def test_exit_code_3_when_the_simulation_fails(tmp_path, mslv_cmd, mslv_run_cmd):
    text = DEFAULT_MISSION.read_text().replace('"../aero/mv_cd.csv"', f'"{DATA}/aero/mv_cd.csv"')
    assert text.count("[integrator]\n") == 1
    text = text.replace("[integrator]\n", "[integrator]\nmax_steps = 20\n")
    m = tmp_path / "tight.toml"
    m.write_text(text)
    r = _run([mslv_cmd, "run", m, "-o", tmp_path / "o"])
    c = _run([mslv_run_cmd, m, "-o", tmp_path / "c.csv"])
    assert r.returncode == 3 == c.returncode, (r.stderr, c.stderr)
    assert "simulation failed: more than integrator.max_steps = 20 steps" in r.stderr
    assert not (tmp_path / "o" / "trajectory.csv").exists()


def test_version(mslv_cmd):
    import mslv
    r = _run([mslv_cmd, "--version"])
    assert r.returncode == 0 and r.stdout.strip() == f"mslv {mslv.__version__}" == "mslv 0.1.0"
    from importlib.metadata import version
    assert version("mslv") == mslv.__version__


def test_outputs_never_overwrite_an_input(tmp_path, mslv_cmd):
    # The mission's drag table is named trajectory.csv and lives in the output folder; the solved
    # mission of `target` would be DIR/mission.toml, the input itself. Both are refused, unchanged.
    table = tmp_path / "trajectory.csv"
    table.write_bytes((DATA / "aero" / "mv_cd.csv").read_bytes())
    mission = tmp_path / "mission.toml"
    mission.write_text(DEFAULT_MISSION.read_text().replace('"../aero/mv_cd.csv"', '"trajectory.csv"'))
    before = (mission.read_bytes(), table.read_bytes())
    r = _run([mslv_cmd, "run", mission, "-o", tmp_path, "--no-plots"])
    assert r.returncode == 2, r.stderr
    assert "names an input of the run" in r.stderr and "trajectory.csv" in r.stderr
    assert not (tmp_path / "events.csv").exists() and not (tmp_path / "summary.json").exists()
    r = _run([mslv_cmd, "target", mission, "-o", tmp_path, "--no-plots", "-q"])
    assert r.returncode == 2, r.stderr
    assert "is an input of this run" in r.stderr
    assert (mission.read_bytes(), table.read_bytes()) == before
    assert not list(tmp_path.glob(".*part*"))


LONG_COAST = """
name = "long coast"
[launch]
altitude_m = 400e3
speed_m_s = 7670.0
flight_path_angle_deg = 0.0
[vehicle]
[[vehicle.stage]]
name = "bus"
inert_mass_kg = 100.0
propellant_mass_kg = 0.0
isp_vac_s = 300.0
thrust_vac_N = 1000.0
reference_area_m2 = 1.0
[flight]
max_time_s = 1e9
[[flight.phase]]
name = "coast"
thrust = false
steering = { law = "gravity_turn" }
end = { duration_s = 1e9 }
[integrator]
max_steps = 1000000000
[output]
dt_s = 1000.0
"""


@pytest.mark.parametrize("sig, code, word", [(signal.SIGINT, 130, "interrupted"), (signal.SIGTERM, 143, "terminated")])
def test_mslv_run_stops_cleanly_on_a_signal(tmp_path, mslv_cmd, sig, code, word):
    """A years-long coast, stopped by SIGINT or SIGTERM: the exit code, a message, and no output
    (not even a temporary). Started with SIGINT ignored, as a shell starts background jobs."""
    mission = tmp_path / "coast.toml"
    mission.write_text(LONG_COAST)
    out = tmp_path / "out"
    p = subprocess.Popen([str(mslv_cmd), "run", str(mission), "-o", str(out), "--no-plots"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    try:
        time.sleep(3.0)  # past the start-up, inside the integration
        assert p.poll() is None, p.communicate()
        p.send_signal(sig)
        _, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == code, err
    assert word in err
    assert not out.exists() or not any(out.iterdir())


def test_stream_frames_over_udp(mslv_run_cmd):
    # A display listening on a local UDP port receives the header, then one datagram per frame
    # (paced at 200x real time, 2.5 ms apart, so that a busy machine's socket buffer keeps up;
    # a lost datagram is allowed).
    import socket

    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    sock.settimeout(0.5)
    port = sock.getsockname()[1]
    proc = subprocess.Popen([mslv_run_cmd, DEFAULT_MISSION, "--stream", f"udp:{port}", "--frame-hz", "2",
                             "--realtime", "200", "-o", "/dev/null", "-q"], stderr=subprocess.PIPE, text=True)
    datagrams = []
    try:
        deadline = time.monotonic() + 120.0
        while time.monotonic() < deadline:
            try:
                datagrams.append(sock.recv(4096).decode())
            except socket.timeout:
                if proc.poll() is not None:
                    break
    finally:
        _, err = proc.communicate(timeout=60)
        sock.close()
    assert proc.returncode == 0, err
    header = [d for d in datagrams if d.startswith("t_s,")]
    frames = [d for d in datagrams if not d.startswith("t_s,")]
    assert header and header[0].startswith("t_s,phase,stage,lat_deg,lon_deg,alt_m,")
    assert len(header) >= 10  # the header again every 100 frames
    times = [float(x.split(",")[0]) for x in frames]
    assert times[0] == 0.0
    assert all(b > a for a, b in zip(times, times[1:]))
    assert all(abs(2 * t - round(2 * t)) < 1e-9 for t in times[:-1])  # on the 2 Hz frames
    assert 1100 <= len(times) <= 1148  # 573.4 s at 2 Hz, and the t = 0 line
    last = dict(zip(header[0].split(","), frames[-1].split(",")))
    assert float(last["alt_m"]) > 400e3


def test_linearise_writes_the_jacobians_eigenvalues_gramians_and_plots(tmp_path, mslv_cmd):
    import csv
    import numpy as np
    out = tmp_path / "lin"
    r = _run([mslv_cmd, "linearise", DEFAULT_MISSION, "-o", out, "--dt", "5"])
    assert r.returncode == 0, r.stderr
    assert "controllability rank" in r.stderr
    lin = np.load(out / "linearisation.npz")
    t = lin["t_s"]
    assert t[0] == 0.0 and np.all(np.diff(t) == 5.0)
    # dr/dt = V sin(gamma): its derivative by V is sin(gamma) at every time (theory eq. 3b)
    np.testing.assert_allclose(lin["A"][:, 0, 3], np.sin(lin["x"][:, 4]), rtol=1e-14, atol=1e-16)
    rows = list(csv.DictReader(open(out / "jacobians.csv")))
    assert len(rows) == len(t) and len(rows[0]) == 3 + 49 + 21 + 49
    assert float(rows[3]["A[r_m,speed_m_s]"]) == lin["A"][3, 0, 3]
    ev = list(csv.DictReader(open(out / "eigenvalues.csv")))
    assert len(ev) == len(t) and "closed_re7_per_s" in ev[0]
    g = list(csv.DictReader(open(out / "gramians.csv")))
    # the segments between events: the fairing's jettison splits the second stage's burn
    assert [row["phase"] for row in g] == ["vertical rise", "S1 turn", "S2 burn", "S2 burn", "coast to apogee",
                                           "S3 circularisation"]
    assert int(g[0]["controllability_rank"]) < 7 and int(g[1]["controllability_rank"]) == 7
    assert sorted(p.name for p in (out / "plots").iterdir()) == ["eigenvalues.png", "gramian_singular_values.png"]
    bad = _run([mslv_cmd, "linearise", DEFAULT_MISSION, "-o", tmp_path / "x", "--sensors", "alt_m"])
    assert bad.returncode == 2 and "unknown sensor 'alt_m'" in bad.stderr
    assert not (tmp_path / "x").exists()  # refused before any work or file
    bad = _run([mslv_cmd, "linearise", DEFAULT_MISSION, "-o", tmp_path / "y", "--sensors", ""])
    assert bad.returncode == 2 and "need at least one sensor" in bad.stderr
