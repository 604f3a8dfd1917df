"""Monte Carlo campaign throughput (docs/monte-carlo.md, "Cost"): runs/s of a campaign of the
default mission with the dispersions of data/dispersions/mslv_default.toml on 1 and 2 C++ threads and on a Dask LocalCluster
of 2 single-threaded workers, against the single-run cost measured in the same process
(parallel efficiency); the cost of the drop zones (the same campaign with output.drop_impacts
off); and the peak memory of a campaign written to disk at N and 4 N runs (a separate process
each), which should not grow with N.

    python bench/bench_campaign.py [--runs N] [--json FILE]

The default N = 1000 takes about a minute on 2 cores; N = 100000 is the long run of the issue.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import mslv

def mission(drops: bool = True):
    m = mslv.load_dispersions(mslv.data_path("missions", "mslv_default.toml"),
                              mslv.data_path("dispersions", "mslv_default.toml"))
    m.output.drop_impacts = drops
    return m


RUN_CPU_S: list = []


def rate(runs: int, **kw) -> float:
    t0 = time.perf_counter()
    r = mslv.monte_carlo(mission(kw.pop("drops", True)), runs, seed=1, progress=False, **kw)
    wall = time.perf_counter() - t0
    assert len(r) == runs and (r["error"] == "").all()
    if kw.get("threads") == 1:
        RUN_CPU_S.append(float(r["cpu_time_s"].median()))
    return runs / wall


def peak_rss_mb(runs: int) -> float:
    """Peak resident memory [MiB] of a fresh process flying `runs` runs into a folder (no
    records are kept in memory while flying; the final read of the records is included)."""
    with tempfile.TemporaryDirectory() as d:
        code = ("import sys, resource, mslv; sys.path.insert(0, %r); import bench_campaign as b; "
                "mslv.monte_carlo(b.mission(), %d, seed=1, out=%r, chunk_size=1000, progress=False); "
                "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)"
                % (os.path.dirname(os.path.abspath(__file__)), runs, d))
        out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout
        return int(out.split()[-1]) / 1024.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    n = a.runs
    res = {"runs": n}
    res["threads_1"] = rate(n, threads=1)
    # The single-run cost: the median thread CPU time of one run in that campaign (building the
    # Simulation, the flight and the falls), measured by the C++ runner around each run.
    one_run_s = RUN_CPU_S[0]
    res["single_run_cpu_ms"] = 1e3 * one_run_s
    res["single_run_rate"] = 1.0 / one_run_s
    res["threads_2"] = rate(n, threads=2)
    res["threads_2_no_drops"] = rate(n, threads=2, drops=False)
    try:
        from dask.distributed import LocalCluster
        t0 = time.perf_counter()
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
            res["dask_cluster_start_s"] = time.perf_counter() - t0
            res["dask_2_workers"] = rate(n, backend="dask", dask=cluster.scheduler_address, chunk_size=max(50, n // 20))
        res["dask_local_with_start"] = rate(n, backend="dask", chunk_size=max(50, n // 20))
    except ImportError:
        res["dask_2_workers"] = None
    res["efficiency_1_thread"] = res["threads_1"] / res["single_run_rate"]
    res["efficiency_2_threads"] = res["threads_2"] / (2 * res["single_run_rate"])
    if res["dask_2_workers"]:
        res["dask_over_threads"] = res["dask_2_workers"] / res["threads_2"]
    res["peak_rss_mb"] = {str(k): peak_rss_mb(k) for k in (n, 4 * n)}
    for k, v in res.items():
        print(f"{k:24s} {v:.4g}" if isinstance(v, float) else f"{k:24s} {v}")
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            json.dump(res, f, indent=2)


if __name__ == "__main__":
    main()
