"""Runs every mslv benchmark, prints the results table and writes bench/results.json.

Called by bench/run.sh (which prepares the venv and builds bench_mslv); it can also be run by
hand from the venv: python bench/run_all.py [--quick] [--build build] [--out bench/results.json].

Nothing here asserts anything about time: it measures and reports, and says which targets
(issue 5) the numbers meet. Timings are CPU time unless a name says wall.
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

import numpy as np  # noqa: E402
import scipy  # noqa: E402

import scipy_baseline as sb  # noqa: E402

MISSIONS = {"mslv_default": os.path.join(ROOT, "data", "missions", "mslv_default.toml"),
            "vega": os.path.join(ROOT, "data", "missions", "vega.toml")}
TARGET_ERRORS = [1e-6, 1e-9]
REFERENCE = ("DOP853", 3e-14)  # the tightest computation: scipy DOP853 near its rtol floor

TARGETS = {
    "cpu_per_run_ms": 1.0,            # default mission, in-process, default tolerance, at most
    "cpu_per_run_no_rows_ms": 0.7,    # the same without trajectory rows, at most
    "mslv_run_process_ms": 3.0,       # a whole mslv-run process writing its three files, at most
    "summaries_per_s_2_cores": 2000.0,  # run_batch on dispersed parameters, 2 threads, at least
    "batch_parallel_efficiency": 0.9,   # the same, 2 threads over 1, at least
    "speedup_vs_dop853": 300.0,       # at equal accuracy, at least
    "python_overhead_pct": 10.0,      # at most
    "two_thread_speedup": 1.8,        # at least
    "mslv_run_peak_rss_mb": 30.0,     # at most
}


def log(msg):
    print(f"[bench] {msg}", file=sys.stderr, flush=True)


# ---- helpers ------------------------------------------------------------------------------
def bench_cpp(build, *args):
    exe = os.path.join(build, "bench", "bench_mslv")
    out = subprocess.run([exe, *map(str, args)], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def injection_vectors(fs, omega):
    """Inertial position and velocity of a final state (dict with r_m, lon_rad, ...)."""
    rv, vv = sb.inertial(fs["t_s"], fs["r_m"], fs["lon_rad"], fs["lat_rad"], fs["speed_m_s"], fs["gamma_rad"],
                         fs["chi_rad"], omega)
    return np.array(rv), np.array(vv)


def final_state_error(fs, ref, omega):
    """Relative error of the injection state: max(|dr|/|r|, |dv|/|v|), inertial vectors."""
    r, v = injection_vectors(fs, omega)
    r0, v0 = injection_vectors(ref, omega)
    er = float(np.linalg.norm(r - r0) / np.linalg.norm(r0))
    ev = float(np.linalg.norm(v - v0) / np.linalg.norm(v0))
    return max(er, ev), er, ev


def pareto(points):
    """(error, cost) points -> the front: sorted by cost, each more accurate than all cheaper ones."""
    pts = sorted((c, e) for e, c in points if e > 0 and c > 0)
    front, best = [], math.inf
    for c, e in pts:
        if e < best:
            front.append((e, c))
            best = e
    return front


def cost_at_error(points, target):
    """Cost at `target` error by log-log interpolation on the work-precision front. A target above
    the front's least accurate point gets that point's cost (an upper bound); below its most
    accurate point, None (not reached)."""
    front = pareto(points)
    if not front or target < front[-1][0]:
        return None
    if target >= front[0][0]:
        return front[0][1]
    for (e1, c1), (e2, c2) in zip(front, front[1:]):
        if e2 <= target <= e1:
            if e1 == e2:
                return c1
            w = (math.log(target) - math.log(e1)) / (math.log(e2) - math.log(e1))
            return math.exp(math.log(c1) + w * (math.log(c2) - math.log(c1)))
    return None


def cheapest_below(points, target):
    ok = [c for e, c in points if e <= target]
    return min(ok) if ok else None


def machine_info(build):
    info = {"date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "hostname": platform.node(), "platform": platform.platform(), "nproc": os.cpu_count(),
            "python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
            "loadavg_start": list(os.getloadavg())}
    try:
        lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for key in ("Model name", "CPU(s)", "Thread(s) per core", "Hypervisor vendor", "L2 cache", "L3 cache"):
            m = re.search(rf"^{re.escape(key)}:\s*(.+)$", lscpu, re.M)
            if m:
                info[key.lower().replace(" ", "_").replace("(s)", "s")] = m.group(1).strip()
    except OSError:
        pass
    try:
        info["compiler"] = subprocess.run(["c++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        pass
    cache = os.path.join(build, "CMakeCache.txt")
    if os.path.exists(cache):
        text = open(cache).read()
        for key in ("CMAKE_BUILD_TYPE", "CMAKE_CXX_FLAGS_RELEASE", "CMAKE_CXX_COMPILER"):
            m = re.search(rf"^{key}:[A-Z]+=(.*)$", text, re.M)
            if m:
                info[key.lower()] = m.group(1)
    for hdr in ("/usr/include/sundials/sundials_config.h", "/usr/local/include/sundials/sundials_config.h"):
        if os.path.exists(hdr):
            m = re.search(r'SUNDIALS_VERSION "([^"]+)"', open(hdr).read())
            if m:
                info["sundials"] = m.group(1)
            break
    try:
        info["git_commit"] = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                            text=True).stdout.strip()
        # uncommitted engine changes in the tree that was built (the numbers are for that tree)
        info["engine_changes_not_committed"] = subprocess.run(
            ["git", "-C", ROOT, "status", "--porcelain", "--", "include", "src", "bindings", "python",
             "CMakeLists.txt"], capture_output=True, text=True).stdout.splitlines()
    except OSError:
        pass
    return info


# ---- 1. single-run cost ---------------------------------------------------------------------
def single_run(build, quick):
    out = {}
    for name, path in MISSIONS.items():
        reps = 50 if quick else (300 if name == "mslv_default" else 100)
        out[name] = bench_cpp(build, "single", path, "--reps", reps, "--warmup", 5)
        c = out[name]
        log(f"C++ in-process {name}: {1e3 * c['cpu_s']['median']:.3f} ms CPU/run, {c['steps']} steps, "
            f"{c['rhs_evaluations']} RHS")
    # no output grid (dt beyond the flight): what the rows cost
    d = bench_cpp(build, "single", MISSIONS["mslv_default"], "--reps", 100 if not quick else 30, "--dt", 1e6)
    out["mslv_default_no_grid"] = d
    return out


def python_mslv(single_cpp, quick):
    try:
        import mslv
    except Exception as e:  # noqa: BLE001 - report why
        return {"available": False, "reason": f"import mslv failed: {type(e).__name__}: {e}"}
    out = {"available": True, "module": getattr(mslv, "__file__", "?"), "version": getattr(mslv, "__version__", "?")}
    for name, path in MISSIONS.items():
        mission = mslv.load_mission(path)
        # As bench_mslv single flies it: the vehicle only, not the dropped bodies' falls (without
        # this the "overhead" was the falls: +90 % to +150 % on the default mission).
        mission.output.drop_impacts = False
        reps = 50 if quick else (300 if name == "mslv_default" else 100)
        for _ in range(5):
            mslv.simulate(mission)
        cpu, engine = [], []
        for _ in range(reps):
            c0 = time.process_time()
            r = mslv.simulate(mission)
            cpu.append(time.process_time() - c0)
            engine.append(r.summary["integrator"]["cpu_time_s"])
        cpp = single_cpp[name]["cpu_s"]["median"]
        med = statistics.median(cpu)
        out[name] = {"reps": reps, "cpu_median_s": med, "cpu_p10_s": float(np.percentile(cpu, 10)),
                     "cpu_p90_s": float(np.percentile(cpu, 90)), "engine_cpu_median_s": statistics.median(engine),
                     "status": r.status, "rows": r.trajectory.rows, "cpp_in_process_cpu_median_s": cpp,
                     "overhead_pct": 100.0 * (med - cpp) / cpp, "overhead_s": med - cpp,
                     "cpu_min_s": min(cpu), "cpp_in_process_cpu_min_s": single_cpp[name]["cpu_s"]["min"],
                     "overhead_min_pct": 100.0 * (min(cpu) - single_cpp[name]["cpu_s"]["min"]) /
                     single_cpp[name]["cpu_s"]["min"]}
        log(f"Python mslv.simulate {name}: {1e3 * med:.3f} ms CPU/run, overhead {out[name]['overhead_pct']:+.1f} % "
            f"over C++ in-process")
    return out


def mslv_run_process(build, quick):
    """The mslv-run process, started by bench_mslv spawn (a small parent: see cmd_spawn)."""
    exe = os.path.join(build, "mslv-run")
    out = {}
    tmp = tempfile.mkdtemp(prefix="mslv-bench-")
    n = 5 if quick else 20
    try:
        for name, path in MISSIONS.items():
            d = bench_cpp(build, "spawn", n, "--", exe, path, "-o", os.path.join(tmp, "t.csv"), "--events",
                          os.path.join(tmp, "e.csv"), "--summary", os.path.join(tmp, "s.json"), "-q")
            s = json.load(open(os.path.join(tmp, "s.json")))
            out[name] = {"runs": n, "cpu_median_s": d["cpu_s"]["median"], "cpu_min_s": d["cpu_s"]["min"],
                         "wall_median_s": d["wall_s"]["median"], "peak_rss_kb_max": d["peak_rss_kb"]["max"],
                         "peak_rss_kb_median": d["peak_rss_kb"]["median"], "spawner_peak_rss_kb": d["spawner_peak_rss_kb"],
                         "engine_cpu_s": s["integrator"]["cpu_time_s"],
                         "csv_bytes": os.path.getsize(os.path.join(tmp, "t.csv"))}
            log(f"mslv-run {name}: {1e3 * out[name]['cpu_median_s']:.2f} ms CPU/process, "
                f"peak RSS {out[name]['peak_rss_kb_max'] / 1024:.1f} MB")
        # the same process with the trajectory going to stdout (/dev/null), no files
        with open(os.devnull, "w") as devnull:
            r = subprocess.run([os.path.join(build, "bench", "bench_mslv"), "spawn", str(n), "--", exe,
                                MISSIONS["mslv_default"], "-q"], check=True, capture_output=True, text=True)
        d = json.loads(r.stdout.splitlines()[-1])
        out["mslv_default_stdout_cpu_median_s"] = d["cpu_s"]["median"]
        # and a process that does nothing but start: --version
        r = subprocess.run([os.path.join(build, "bench", "bench_mslv"), "spawn", str(n), "--", exe, "--version"],
                           check=True, capture_output=True, text=True)
        d = json.loads(r.stdout.splitlines()[-1])
        out["startup_only_cpu_median_s"] = d["cpu_s"]["median"]
        out["startup_only_peak_rss_kb"] = d["peak_rss_kb"]["max"]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return out


def callgrind_profile(build, quick):
    """Instruction shares (callgrind) of one default-mission run: where the time goes."""
    if not shutil.which("valgrind"):
        return {"available": False, "reason": "valgrind not installed"}
    tmp = tempfile.mkdtemp(prefix="mslv-cg-")
    try:
        cg = os.path.join(tmp, "callgrind.out")
        reps = 3 if quick else 10
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}",
                        os.path.join(build, "bench", "bench_mslv"), "loop", MISSIONS["mslv_default"], "--reps",
                        str(reps)], check=True, capture_output=True)
        text = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", cg], check=True,
                              capture_output=True, text=True).stdout
        self_text = subprocess.run(["callgrind_annotate", "--threshold=100", cg], check=True, capture_output=True,
                                   text=True).stdout
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    def table(txt):
        rows = []
        for line in txt.splitlines():
            m = re.match(r"^\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(.*)$", line)
            if m:
                rows.append((int(m.group(1).replace(",", "")), m.group(2)))
        return rows

    incl, selfc = table(text), table(self_text)

    def inclusive(pattern):
        return max((n for n, f in incl if re.search(pattern, f)), default=0)

    total = inclusive(r"cmd_loop")
    parts = {
        "simulation_construct": inclusive(r"Simulation::Impl::Impl\("),
        "simulation_run": inclusive(r"Simulation::run\(\)"),
        "integrator_step (incl. RHS and roots)": inclusive(r"mslv::Integrator::step\("),
        # Simulation::Impl::rhs/roots: what either engine calls (CVODES through its callbacks)
        "rhs (Simulation::Impl::rhs)": inclusive(r"Simulation::Impl::rhs\(double"),
        "roots (Simulation::Impl::roots)": inclusive(r"Simulation::Impl::roots\(double"),
        "output rows (record_row)": inclusive(r"Simulation::Impl::record_row"),
        "dense output (Integrator::dense_output: grid rows, the per-step q/heat maxima)": inclusive(r"Integrator::dense_output\("),
        "flight conditions outside the RHS (Simulation::Impl::conditions: rows, pitch rate, events)": inclusive(r"Simulation::Impl::conditions\("),
        "columns appended (for_each_column into Trajectory)": inclusive(r"for_each_column<mslv::Trajectory::append"),
        "compute_flight_conditions (all callers)": inclusive(r"mslv::(detail::flight_conditions|compute_flight_conditions)(<double>)?\("),
        "US76 sample (all callers)": inclusive(r"Us76Atmosphere::sample"),
        "libm sin/cos (all callers)": sum(n for n, f in selfc if re.search(r"__(sincos|sin|cos)_fma", f)),
        "restarts (Integrator::reset)": inclusive(r"Integrator::reset\("),
    }
    parts["integrator internals (step less RHS and roots)"] = (parts["integrator_step (incl. RHS and roots)"]
                                                              - parts["rhs (Simulation::Impl::rhs)"]
                                                              - parts["roots (Simulation::Impl::roots)"])
    program = next((n for n, f in selfc if "PROGRAM TOTALS" in f), total)
    by_object = {}
    for n, f in selfc:
        if "PROGRAM TOTALS" in f:
            continue
        m = re.search(r"\[(.*?)\]\s*$", f)
        obj = os.path.basename(m.group(1)) if m else "?"
        obj = re.sub(r"\.so[\d.]*$", ".so", obj)
        by_object[obj] = by_object.get(obj, 0) + n
    hot_self = [{"function": re.sub(r"\s*\[.*\]$", "", f)[:140], "self_pct": 100.0 * n / total}
                for n, f in selfc if "PROGRAM TOTALS" not in f][:15]
    return {"available": True, "tool": "callgrind (instructions, Ir)", "workload": f"{reps} default-mission runs",
            "total_ir_per_run": total / reps,
            "inclusive_pct": {k: 100.0 * v / total for k, v in parts.items()},
            "self_pct_by_object (of the whole process)": {
                k: 100.0 * v / program for k, v in sorted(by_object.items(), key=lambda kv: -kv[1])
                if 100.0 * v / program >= 0.5},
            "hot_functions_self": hot_self}


def perf_profile(build, quick):
    """Time-based cross-check of the callgrind shares: perf samples per shared object."""
    if not shutil.which("perf"):
        return {"available": False, "reason": "perf not installed"}
    tmp = tempfile.mkdtemp(prefix="mslv-perf-")
    try:
        data = os.path.join(tmp, "perf.data")
        r = subprocess.run(["perf", "record", "-e", "cpu-clock", "-F", "4000", "-o", data,
                            os.path.join(build, "bench", "bench_mslv"), "loop", MISSIONS["mslv_default"], "--reps",
                            "100" if quick else "400"], capture_output=True, text=True)
        if r.returncode != 0:
            return {"available": False, "reason": r.stderr.strip()[-300:]}
        rep = subprocess.run(["perf", "report", "-i", data, "--stdio", "--sort", "dso", "--no-children"],
                             capture_output=True, text=True).stdout
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    shares = {}
    for line in rep.splitlines():
        m = re.match(r"^\s*([\d.]+)%\s+(\S+)", line)
        if m and float(m.group(1)) >= 0.5:
            shares[re.sub(r"\.so[\d.]*$", ".so", m.group(2))] = float(m.group(1))
    return {"available": True, "tool": "perf record -e cpu-clock (time samples)", "pct_by_object": shares}


# ---- 1b. engine variants, the optimised SUNDIALS, batches (issue 14) --------------------------
def instructions_per_run(build, *flags, reps=(4, 8)):
    """Instructions (callgrind Ir) of one default-mission run: the difference of two loop lengths,
    so that start-up and the mission load drop out. Also the instructions per RHS evaluation."""
    counts = []
    rhs = []
    tmp = tempfile.mkdtemp(prefix="mslv-cg-")
    try:
        for n in reps:
            cg = os.path.join(tmp, f"cg.{n}")
            subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}",
                            os.path.join(build, "bench", "bench_mslv"), "loop", MISSIONS["mslv_default"], "--reps",
                            str(n), *flags], check=True, capture_output=True)
            text = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", cg], check=True,
                                  capture_output=True, text=True).stdout
            total = rhs_ir = 0
            for line in text.splitlines():
                m = re.match(r"^\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(.*)$", line)
                if not m:
                    continue
                v = int(m.group(1).replace(",", ""))
                if "PROGRAM TOTALS" in m.group(2):
                    total = v
                if re.search(r"Simulation::Impl::rhs\(double", m.group(2)):
                    rhs_ir = max(rhs_ir, v)
            counts.append(total)
            rhs.append(rhs_ir)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    per_run = (counts[1] - counts[0]) / (reps[1] - reps[0])
    return per_run, (rhs[1] - rhs[0]) / (reps[1] - reps[0])


def engine_variants(build, opt_build, quick):
    """The default mission with each of this issue's options, on Debian's SUNDIALS and on the
    optimised one (scripts/build-sundials.sh) when built: CPU per run (interleaved, median) and
    instructions per run (deterministic)."""
    variants = {
        "default": [],
        "CVODES engine (integrator.engine = \"cvode\")": ["--engine", "cvode"],
        "CVODES engine, no trajectory": ["--engine", "cvode", "--no-trajectory"],
        "integrals out of the error test (integrator.integrals_in_error_test = false)": ["--integrals-out-of-error-test"],
        "integrals out, no trajectory": ["--integrals-out-of-error-test", "--no-trajectory"],
        "no trajectory (output.record_trajectory = false)": ["--no-trajectory"],
        "four columns (output.columns = t_s, alt_m, speed_m_s, mass_kg)": ["--columns", "t_s,alt_m,speed_m_s,mass_kg"],
    }
    builds = {"debian": build}
    if opt_build:
        builds["optimised"] = opt_build
    out = {"builds": builds, "variants": {}}
    reps = 30 if quick else 150
    for name, flags in variants.items():
        row = {}
        for b, path in builds.items():
            row[b] = {"cpu": [], "flags": flags}
        for _ in range(2 if quick else 3):  # interleaved: a load change hits both builds alike
            for b in row:
                d = bench_cpp(builds[b], "single", MISSIONS["mslv_default"], "--reps", reps, "--warmup", 3, *flags)
                row[b]["cpu"].append(d["cpu_s"]["median"])
                row[b].update(steps=d["steps"], rhs_evaluations=d["rhs_evaluations"], rows=d["rows"],
                              final_state=d["final_state"])
        for b in row:
            row[b]["cpu_median_s"] = statistics.median(row[b]["cpu"])
            row[b]["cpu_min_s"] = min(row[b]["cpu"])
            if shutil.which("valgrind"):
                ir, rhs_ir = instructions_per_run(builds[b], *flags, reps=(2, 4) if quick else (4, 8))
                row[b]["instructions_per_run"] = ir
                row[b]["instructions_per_rhs"] = rhs_ir / row[b]["rhs_evaluations"]
            log(f"variant {name} [{b}]: {1e3 * row[b]['cpu_median_s']:.3f} ms, {row[b]['steps']} steps, "
                f"{row[b].get('instructions_per_run', 0) / 1e6:.2f} M instructions")
        out["variants"][name] = row
    return out


def two_core_trials(label, rate_key, measure, quick):
    """Runs `measure()` (a bench_mslv command on 1 and 2 threads with the calibration workload)
    until the calibration itself scales to 2 cores (the machine may be shared), at most four
    times; returns the best attempt with its speed-ups."""
    attempts = []
    for attempt in range(1 if quick else 4):
        d = measure()
        pts = {p["threads"]: p for p in d["points"]}
        r1, r2 = pts[1][rate_key]["median"], pts[2][rate_key]["median"]
        c1, c2 = pts[1]["calibration_jobs_per_s"]["median"], pts[2]["calibration_jobs_per_s"]["median"]
        d.update(speedup_2_threads=r2 / r1, parallel_efficiency_2_threads=r2 / (2 * r1),
                 calibration_speedup_2_threads=c2 / c1, speedup_relative_to_calibration=(r2 / r1) / (c2 / c1),
                 loadavg_after=list(os.getloadavg()), attempt=attempt + 1)
        attempts.append(d)
        log(f"{label} attempt {attempt + 1}: {r1:.0f}/s on 1 thread, {r2:.0f} on 2 ({r2 / r1:.2f}x); "
            f"calibration {c2 / c1:.2f}x; load {os.getloadavg()[0]:.2f}")
        if c2 / c1 >= 1.8:
            break
        time.sleep(20)
    best = max(attempts, key=lambda a: a["calibration_speedup_2_threads"])
    best["attempts"] = [{k: a[k] for k in ("speedup_2_threads", "calibration_speedup_2_threads", "loadavg_after")}
                        for a in attempts]
    return best


def batch_throughput(build, quick):
    """run_batch on dispersed parameters: summaries per second on 1 and 2 threads."""
    return two_core_trials("batch", "summaries_per_s", lambda: bench_cpp(
        build, "batch", MISSIONS["mslv_default"], "--threads", "1,2", "--runs", 300 if quick else 2000,
        "--trials", 2 if quick else 3), quick)


def process_variants(build, quick):
    """mslv-run --summary-only (no trajectory, summary on stdout) against the three-file run."""
    exe = os.path.join(build, "mslv-run")
    n = 5 if quick else 20
    tmp = tempfile.mkdtemp(prefix="mslv-bench-")
    try:
        full = bench_cpp(build, "spawn", n, "--", exe, MISSIONS["mslv_default"], "-o", os.path.join(tmp, "t.csv"),
                         "--events", os.path.join(tmp, "e.csv"), "--summary", os.path.join(tmp, "s.json"), "-q")
        summ = bench_cpp(build, "spawn", n, "--", exe, MISSIONS["mslv_default"], "--summary-only", "-q", "--summary",
                         os.path.join(tmp, "s2.json"))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return {"three_files_cpu_median_s": full["cpu_s"]["median"], "summary_only_cpu_median_s": summ["cpu_s"]["median"]}


# ---- 2. accuracy-matched comparison -------------------------------------------------------
def ladder(build, quick, rhs_cost=None):
    """`rhs_cost`: C++ CPU seconds per right-hand side (for the bound an ideal engine would reach)."""
    rtols = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13] if quick else \
        [1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10, 3e-11, 1e-11, 3e-12, 1e-12,
         3e-13, 1e-13]
    out = {}
    for name, path in MISSIONS.items():
        base = sb.Baseline(sb.load_mission(path))
        omega = base.m.earth["omega"]
        log(f"{name}: reference {REFERENCE[0]} rtol={REFERENCE[1]:g}")
        ref = sb.timed_runs(base, REFERENCE[0], REFERENCE[1], reps=1)
        refs = {"reference": ref}
        # cross-checks of the reference: mslv and LSODA at their tightest
        m_tight = bench_cpp(build, "single", path, "--reps", 1, "--warmup", 0, "--rtol", 1e-14)
        refs["mslv_rtol_1e-14_error"] = final_state_error(m_tight["final_state"], ref["final_state"], omega)[0]
        ls_tight = sb.timed_runs(base, "LSODA", 1e-13, reps=1)
        refs["lsoda_rtol_1e-13_error"] = final_state_error(ls_tight["final_state"], ref["final_state"], omega)[0]
        dop_2 = sb.timed_runs(base, "DOP853", 1e-13, reps=1)
        refs["dop853_rtol_1e-13_error"] = final_state_error(dop_2["final_state"], ref["final_state"], omega)[0]
        tools = {}
        cpp = bench_cpp(build, "ladder", path, "--rtols", ",".join(f"{r:g}" for r in rtols), "--reps",
                        10 if quick else 30)
        tools["mslv"] = [dict(rtol=p["rtol"], cpu_s=p["cpu_s"]["min"], cpu_median_s=p["cpu_s"]["median"], reps=p["reps"],
                              steps=p["steps"], rhs=p["rhs_evaluations"],
                              status=p["status"], error=final_state_error(p["final_state"], ref["final_state"], omega)[0])
                         for p in cpp["points"]]
        for method in ("DOP853", "LSODA"):
            pts = []
            for rtol in rtols:
                reps = 1 if quick else (3 if rtol >= 1e-10 else 2)
                r = sb.timed_runs(base, method, rtol, reps=reps)
                pts.append(dict(rtol=rtol, cpu_s=r["cpu_s"][0], cpu_median_s=r["cpu_median_s"], reps=reps,
                                steps=r["steps"], rhs=r["nfev"],
                                status=r["status"],
                                error=final_state_error(r["final_state"], ref["final_state"], omega)[0]))
            tools["scipy_" + method] = pts
            log(f"{name}: scipy {method} ladder done")
        summary = {}
        for target in TARGET_ERRORS:
            row = {}
            for tool, pts in tools.items():
                xy = [(p["error"], p["cpu_s"]) for p in pts if p["status"] == "orbit"]
                row[tool] = {"cpu_s_interpolated": cost_at_error(xy, target),
                             "cpu_s_cheapest_measured": cheapest_below(xy, target)}
            if rhs_cost:
                xy = [(p["error"], p["rhs"] * rhs_cost) for p in tools["mslv"] if p["status"] == "orbit"]
                row["mslv_rhs_only_cpu_s"] = cost_at_error(xy, target)
                b = row["scipy_DOP853"]["cpu_s_interpolated"]
                row["speedup_vs_DOP853_if_mslv_were_only_its_rhs"] = (b / row["mslv_rhs_only_cpu_s"]
                                                                      if b and row["mslv_rhs_only_cpu_s"] else None)
            for method in ("DOP853", "LSODA"):
                a, b = row["mslv"]["cpu_s_interpolated"], row["scipy_" + method]["cpu_s_interpolated"]
                row["speedup_vs_" + method] = b / a if a and b else None
                row["ratio_mslv_over_" + method] = a / b if a and b else None
                a2, b2 = row["mslv"]["cpu_s_cheapest_measured"], row["scipy_" + method]["cpu_s_cheapest_measured"]
                row["speedup_vs_" + method + "_cheapest_measured"] = b2 / a2 if a2 and b2 else None
            summary[f"{target:g}"] = row
        # same tolerance, no output grid: the cost of the rows on either side
        nogrid = {"scipy_DOP853_rtol_1e-8_no_grid_cpu_s":
                  sb.timed_runs(base, "DOP853", 1e-8, reps=1 if quick else 3, grid=False)["cpu_median_s"],
                  "scipy_DOP853_rtol_1e-8_grid_cpu_s": next(p["cpu_s"] for p in tools["scipy_DOP853"]
                                                            if p["rtol"] == 1e-8)}
        out[name] = {"rtols": rtols, "reference": {"tool": REFERENCE[0], "rtol": REFERENCE[1],
                                                    "final_state": ref["final_state"], "cpu_s": ref["cpu_median_s"],
                                                    "cross_check_errors": {k: v for k, v in refs.items()
                                                                           if k != "reference"}},
                     "tools": tools, "at_error": summary, "output_grid_cost": nogrid}
    return out


def scipy_profile(quick):
    """Where the scipy baseline's time goes: its right-hand side costs (CPU time of a tight loop of
    calls at each segment's start state) times its evaluations, against the run's CPU time."""
    base = sb.Baseline(sb.load_mission(MISSIONS["mslv_default"]))
    base.run()
    segs = []
    base.run(segment_log=segs)
    per = []
    for seg, t0, x0 in segs:
        fun = base.make_rhs(seg)
        y = np.array(x0)
        if seg["law"] != "vertical" or x0[sb.V] > 0:
            n = 2000 if quick else 10000
            c0 = time.process_time()
            for _ in range(n):
                fun(t0, y)
            per.append((time.process_time() - c0) / n)
    s_per_rhs = statistics.median(per)
    out = {"s_per_rhs": s_per_rhs, "per_segment_s_per_rhs": per}
    for method in ("DOP853", "LSODA"):
        cpu = []
        for _ in range(1 if quick else 3):
            c0 = time.process_time()
            res = base.run(method=method)
            cpu.append(time.process_time() - c0)
        out[method] = {"rtol": base.m.rtol, "cpu_s": min(cpu), "nfev": res.nfev,
                       "rhs_pct": 100.0 * s_per_rhs * res.nfev / min(cpu)}
    return out


# ---- 3. scaling -------------------------------------------------------------------------
def scaling(build, quick):
    path = MISSIONS["mslv_default"]
    out = {}
    out["duration_truncated"] = bench_cpp(build, "duration", path, "--times", "25,50,100,200,300,400,500,600",
                                          "--reps", 10 if quick else 50)
    out["orbital_coast"] = bench_cpp(build, "coast", path, "--durations", "0,1000,3000,10000,30000" if not quick
                                     else "0,3000", "--reps", 5 if quick else 20)
    out["output_grid"] = bench_cpp(build, "grid", path, "--dts", "100,10,1,0.1,0.01" if not quick else "10,1,0.1",
                                   "--reps", 5 if quick else 20)
    runs = 100 if quick else 400
    # The machine may be shared: a calibration workload (pure computation, one job = one run's CPU
    # time) runs on the same threads just before each trial and shows how many cores there are.
    out["throughput"] = two_core_trials("throughput", "runs_per_s", lambda: bench_cpp(
        build, "throughput", path, "--threads", "1,2", "--runs", runs, "--trials", 2 if quick else 3), quick)
    out["rss"] = {
        "one_run": bench_cpp(build, "rss", path, "--runs", 1),
        "1000_runs_discarded": bench_cpp(build, "rss", path, "--runs", 100 if quick else 1000),
        "1000_runs_kept": bench_cpp(build, "rss", path, "--runs", 100 if quick else 1000, "--keep"),
    }
    return out


# ---- report ---------------------------------------------------------------------------------
def fmt_ms(s):
    return "n/a" if s is None else (f"{1e3 * s:.3f} ms" if s < 1 else f"{s:.3f} s")


def fmt_x(v):
    return "n/a" if v is None else f"{v:.0f}x" if v >= 10 else f"{v:.2f}x"


def make_table(R):
    L = []
    s = R["single_run"]
    L.append("## Single run (CPU time per run, median [p10-p90], min)")
    L.append("| mission | C++ in-process | steps | RHS evals | root evals | rows | Python mslv.simulate | "
             "Python overhead | mslv-run process | mslv-run peak RSS |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for name in MISSIONS:
        c = s[name]
        py = R["python"].get(name) if R["python"].get("available") else None
        pr = R["mslv_run"][name]
        L.append(f"| {name} | {fmt_ms(c['cpu_s']['median'])} [{fmt_ms(c['cpu_s']['p10'])}-{fmt_ms(c['cpu_s']['p90'])}], "
                 f"{fmt_ms(c['cpu_s']['min'])}"
                 f" | {c['steps']} | {c['rhs_evaluations']} | {c['root_evaluations']} | {c['rows']} | "
                 f"{fmt_ms(py['cpu_median_s']) if py else 'n/a'} | "
                 f"{(format(py['overhead_pct'], '+.1f') + ' %') if py else 'n/a'} | {fmt_ms(pr['cpu_median_s'])} | "
                 f"{pr['peak_rss_kb_max'] / 1024:.1f} MB |")
    ng = s["mslv_default_no_grid"]
    L.append(f"\nmslv_default without output rows (dt = 1e6 s): {fmt_ms(ng['cpu_s']['median'])} "
             f"({ng['rows']} rows); engine only (Summary.cpu_time_s, no construction): "
             f"{fmt_ms(s['mslv_default']['engine_cpu_s']['median'])}")
    p = R["profile"]
    if p.get("available"):
        L.append("\n## Where the time goes (callgrind, default mission, share of instructions)")
        for k, v in p["inclusive_pct"].items():
            L.append(f"- {k}: {v:.1f} %")
        L.append("- by object (self, whole process): " + ", ".join(
            f"{k} {v:.1f} %" for k, v in p["self_pct_by_object (of the whole process)"].items()))
    if R.get("perf", {}).get("available"):
        L.append("- perf time samples by object: " + ", ".join(f"{k} {v:.1f} %"
                                                               for k, v in R["perf"]["pct_by_object"].items()))
    L.append("\n## Accuracy-matched: CPU time (best of N) at equal injection-state error (reference: scipy "
             f"{REFERENCE[0]} rtol={REFERENCE[1]:g})")
    L.append("| mission | error | mslv | scipy DOP853 | scipy LSODA | DOP853/mslv | LSODA/mslv | mslv/DOP853 | "
             "DOP853/(mslv RHS only) |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for name in MISSIONS:
        for t, row in R["ladder"][name]["at_error"].items():
            L.append(f"| {name} | {t} | {fmt_ms(row['mslv']['cpu_s_interpolated'])} | "
                     f"{fmt_ms(row['scipy_DOP853']['cpu_s_interpolated'])} | "
                     f"{fmt_ms(row['scipy_LSODA']['cpu_s_interpolated'])} | {fmt_x(row['speedup_vs_DOP853'])} | "
                     f"{fmt_x(row['speedup_vs_LSODA'])} | "
                     f"{'n/a' if row['ratio_mslv_over_DOP853'] is None else format(row['ratio_mslv_over_DOP853'], '.4f')} | "
                     f"{fmt_x(row.get('speedup_vs_DOP853_if_mslv_were_only_its_rhs'))} |")
    L.append("\n### Work-precision points (rtol: error, CPU)")
    for name in MISSIONS:
        for tool, pts in R["ladder"][name]["tools"].items():
            L.append(f"- {name} {tool}: " + "; ".join(f"{p['rtol']:g}: {p['error']:.1e}, {fmt_ms(p['cpu_s'])}"
                                                       for p in pts))
    sc = R["scaling"]
    L.append("\n## Scaling (default mission, C++ in-process)")
    L.append("| case | value | CPU/run | steps | RHS | rows |")
    L.append("|---|---|---|---|---|---|")
    for key, label, field in (("duration_truncated", "advance_to(t) [s]", "until_s"),
                              ("orbital_coast", "orbital coast appended [s]", "coast_s"),
                              ("output_grid", "output.dt_s [s]", "output_dt_s")):
        for pt in sc[key]["points"]:
            L.append(f"| {label} | {pt[field]:g} | {fmt_ms(pt['cpu_s']['median'])} | {pt['steps']} | "
                     f"{pt['rhs_evaluations']} | {pt['rows']} |")
    th = sc["throughput"]
    pts = {p["threads"]: p for p in th["points"]}
    L.append(f"\nThroughput: {pts[1]['runs_per_s']['median']:.0f} runs/s on 1 thread, "
             f"{pts[2]['runs_per_s']['median']:.0f} runs/s on 2 threads: {th['speedup_2_threads']:.2f}x, parallel "
             f"efficiency {100 * th['parallel_efficiency_2_threads']:.0f} %; cores obtained "
             f"{pts[1]['cores_used']['median']:.2f} and {pts[2]['cores_used']['median']:.2f}; the calibration "
             f"workload scaled {th['calibration_speedup_2_threads']:.2f}x at the same time, so mslv scaled "
             f"{100 * th['speedup_relative_to_calibration']:.0f} % as well as pure computation "
             f"(load average {th['loadavg_after'][0]:.2f})")
    rss = sc["rss"]
    L.append(f"Peak RSS (VmHWM of a bench_mslv process): after load {rss['one_run']['peak_rss_kb_after_load'] / 1024:.1f} MB, "
             f"one run {rss['one_run']['peak_rss_kb'] / 1024:.1f} MB, {rss['1000_runs_discarded']['runs']} runs "
             f"(each discarded) {rss['1000_runs_discarded']['peak_rss_kb'] / 1024:.1f} MB (current "
             f"{rss['1000_runs_discarded']['current_rss_kb'] / 1024:.1f} MB), "
             f"{rss['1000_runs_kept']['runs']} runs kept {rss['1000_runs_kept']['peak_rss_kb'] / 1024:.1f} MB "
             f"({rss['1000_runs_kept'].get('rows_per_run', 0)} rows x {rss['1000_runs_kept'].get('columns', 0)} "
             f"columns each)")
    mr = R["mslv_run"]
    L.append(f"mslv-run process (default mission): {fmt_ms(mr['mslv_default']['cpu_median_s'])} CPU writing the three "
             f"files, {fmt_ms(mr['mslv_default_stdout_cpu_median_s'])} with the trajectory on stdout, "
             f"{fmt_ms(mr['startup_only_cpu_median_s'])} for --version (start-up alone, "
             f"{mr['startup_only_peak_rss_kb'] / 1024:.1f} MB)")
    cost = R.get("rhs_cost", {})
    if cost:
        L.append(f"Right-hand side: C++ {1e6 * cost['cpp_s_per_rhs']:.2f} us per evaluation "
                 f"({cost['cpp_rhs_pct']:.1f} % of a run, callgrind share x CPU time); Python baseline "
                 f"{1e6 * cost['python_s_per_rhs']:.1f} us per evaluation ({cost['python_rhs_pct']:.0f} % of a "
                 f"DOP853 run at the mission's rtol): {cost['python_s_per_rhs'] / cost['cpp_s_per_rhs']:.0f}x")
    V = R.get("variants")
    if V:
        L.append("\n## Engine variants (default mission; CPU median of interleaved repetitions; instructions per run "
                 "and per RHS evaluation from callgrind)")
        L.append("| variant | SUNDIALS | CPU/run | steps | RHS evals | rows | instructions/run | instructions/RHS |")
        L.append("|---|---|---|---|---|---|---|---|")
        for name, row in V["variants"].items():
            for b, v in row.items():
                ir = v.get("instructions_per_run")
                L.append(f"| {name} | {b} | {fmt_ms(v['cpu_median_s'])} | {v['steps']} | {v['rhs_evaluations']} | "
                         f"{v['rows']} | {'n/a' if ir is None else format(ir / 1e6, '.2f') + ' M'} | "
                         f"{'n/a' if ir is None else format(v['instructions_per_rhs'], '.0f')} |")
    PV = R.get("process_variants")
    if PV:
        for b, v in PV.items():
            L.append(f"mslv-run [{b} SUNDIALS]: {fmt_ms(v['three_files_cpu_median_s'])} writing the three files, "
                     f"{fmt_ms(v['summary_only_cpu_median_s'])} with --summary-only")
    B = R.get("batch")
    if B:
        for b, d in B.items():
            pts = {p["threads"]: p for p in d["points"]}
            L.append(f"run_batch [{b} SUNDIALS], {d['runs_per_trial']} dispersed runs: "
                     f"{pts[1]['summaries_per_s']['median']:.0f} summaries/s on 1 thread, "
                     f"{pts[2]['summaries_per_s']['median']:.0f} on 2 ({d['speedup_2_threads']:.2f}x, efficiency "
                     f"{100 * d['parallel_efficiency_2_threads']:.0f} %; calibration {d['calibration_speedup_2_threads']:.2f}x); "
                     f"{d['failed_runs']} failed, {d['runs_not_in_orbit']} not in orbit")
    L.append("\n## Targets")
    for t in R["targets"]:
        L.append(f"- {t['name']}: {t['value_text']} (target {t['target_text']}): {'MET' if t['met'] else 'MISSED'}")
    return "\n".join(L)


def evaluate_targets(R):
    out = []
    cpu = R["single_run"]["mslv_default"]["cpu_s"]["median"] * 1e3
    out.append(dict(name="default mission CPU per run, in-process, default tolerance", value=cpu,
                    value_text=f"{cpu:.3f} ms", target_text=f"<= {TARGETS['cpu_per_run_ms']} ms",
                    met=cpu <= TARGETS["cpu_per_run_ms"]))
    V = R.get("variants", {}).get("variants", {})
    best = "optimised" if R.get("variants", {}).get("builds", {}).get("optimised") else "debian"
    for key, label, target in (("default", "default mission CPU per run", "cpu_per_run_ms"),
                               ("no trajectory (output.record_trajectory = false)", "default mission CPU per run without rows",
                                "cpu_per_run_no_rows_ms")):
        if key in V and best in V[key]:
            v = V[key][best]["cpu_median_s"] * 1e3
            out.append(dict(name=f"{label} ({best} SUNDIALS)", value=v, value_text=f"{v:.3f} ms",
                            target_text=f"<= {TARGETS[target]} ms", met=v <= TARGETS[target]))
    PV = R.get("process_variants", {}).get(best)
    if PV:
        v = PV["three_files_cpu_median_s"] * 1e3
        out.append(dict(name=f"mslv-run process writing three files ({best} SUNDIALS)", value=v, value_text=f"{v:.2f} ms",
                        target_text=f"<= {TARGETS['mslv_run_process_ms']} ms", met=v <= TARGETS["mslv_run_process_ms"]))
    B = R.get("batch", {}).get(best)
    if B:
        pts = {p["threads"]: p for p in B["points"]}
        v = pts[2]["summaries_per_s"]["median"]
        out.append(dict(name=f"run_batch summaries per second on 2 threads ({best} SUNDIALS)", value=v,
                        value_text=f"{v:.0f}", target_text=f">= {TARGETS['summaries_per_s_2_cores']:.0f}",
                        met=v >= TARGETS["summaries_per_s_2_cores"]))
        v = B["parallel_efficiency_2_threads"]
        out.append(dict(name=f"run_batch parallel efficiency on 2 threads ({best} SUNDIALS)", value=v,
                        value_text=f"{100 * v:.0f} %", target_text=f">= {100 * TARGETS['batch_parallel_efficiency']:.0f} %",
                        met=v >= TARGETS["batch_parallel_efficiency"]))
    for name in MISSIONS:
        for t, row in R["ladder"][name]["at_error"].items():
            v = row["speedup_vs_DOP853"]
            out.append(dict(name=f"speed-up over scipy DOP853 at equal accuracy ({name}, error {t})", value=v,
                            value_text=fmt_x(v), target_text=f">= {TARGETS['speedup_vs_dop853']:.0f}x",
                            met=v is not None and v >= TARGETS["speedup_vs_dop853"]))
    if R["python"].get("available"):
        for name in MISSIONS:
            v = R["python"][name]["overhead_pct"]
            out.append(dict(name=f"Python overhead over C++ in-process ({name})", value=v, value_text=f"{v:+.1f} %",
                            target_text=f"<= {TARGETS['python_overhead_pct']:.0f} %",
                            met=v <= TARGETS["python_overhead_pct"]))
    else:
        out.append(dict(name="Python overhead", value=None, value_text="not measured: " + R["python"]["reason"],
                        target_text=f"<= {TARGETS['python_overhead_pct']:.0f} %", met=False))
    v = R["scaling"]["throughput"]["speedup_2_threads"]
    out.append(dict(name="throughput on 2 threads over 1", value=v, value_text=f"{v:.2f}x",
                    target_text=f">= {TARGETS['two_thread_speedup']}x", met=v >= TARGETS["two_thread_speedup"]))
    v = max(R["mslv_run"][n]["peak_rss_kb_max"] for n in MISSIONS) / 1024
    out.append(dict(name="peak RSS of one mslv-run process (largest of the two missions)", value=v,
                    value_text=f"{v:.1f} MB", target_text=f"<= {TARGETS['mslv_run_peak_rss_mb']:.0f} MB",
                    met=v <= TARGETS["mslv_run_peak_rss_mb"]))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(HERE, "results.json"))
    ap.add_argument("--quick", action="store_true", help="fewer repetitions and ladder points (a smoke run)")
    ap.add_argument("--opt-build", default="", help="a build folder linked to the optimised SUNDIALS "
                    "(scripts/build-sundials.sh; bench/run.sh passes it when that exists)")
    a = ap.parse_args(argv)
    t0 = time.time()
    R = {"machine": machine_info(a.build), "quick": a.quick}
    log("single-run cost (C++ in-process)")
    R["single_run"] = single_run(a.build, a.quick)
    log("Python mslv.simulate")
    R["python"] = python_mslv(R["single_run"], a.quick)
    log("mslv-run processes")
    R["mslv_run"] = mslv_run_process(a.build, a.quick)
    log("engine variants and SUNDIALS builds")
    R["variants"] = engine_variants(a.build, a.opt_build, a.quick)
    R["process_variants"] = {"debian": process_variants(a.build, a.quick)}
    if a.opt_build:
        R["process_variants"]["optimised"] = process_variants(a.opt_build, a.quick)
    log("batches (run_batch)")
    R["batch"] = {"debian": batch_throughput(a.build, a.quick)}
    if a.opt_build:
        R["batch"]["optimised"] = batch_throughput(a.opt_build, a.quick)
    log("profiles (callgrind, perf, cProfile)")
    R["profile"] = callgrind_profile(a.build, a.quick)
    R["perf"] = perf_profile(a.build, a.quick)
    R["scipy_profile"] = scipy_profile(a.quick)
    if R["profile"].get("available"):
        c = R["single_run"]["mslv_default"]
        share = R["profile"]["inclusive_pct"]["rhs (Simulation::Impl::rhs)"] / 100.0
        R["rhs_cost"] = {"cpp_rhs_pct": 100 * share, "cpp_s_per_rhs": share * c["cpu_s"]["median"] / c["rhs_evaluations"],
                         "python_rhs_pct": R["scipy_profile"]["DOP853"]["rhs_pct"],
                         "python_s_per_rhs": R["scipy_profile"]["s_per_rhs"]}
    log("scaling")
    R["scaling"] = scaling(a.build, a.quick)
    log("accuracy ladders (this is the long part)")
    R["ladder"] = ladder(a.build, a.quick, R.get("rhs_cost", {}).get("cpp_s_per_rhs"))
    R["targets"] = evaluate_targets(R)
    R["machine"]["loadavg_end"] = list(os.getloadavg())
    R["elapsed_s"] = time.time() - t0
    with open(a.out, "w") as f:
        json.dump(R, f, indent=1)
    print(make_table(R))
    print(f"\nwrote {os.path.relpath(a.out, os.getcwd())} ({R['elapsed_s']:.0f} s)")


if __name__ == "__main__":
    main()
