"""Monte Carlo campaigns: the mission's dispersions drawn per run, flown on C++ threads or on a
Dask cluster, recorded in chunks on disk that a killed campaign resumes from (docs/monte-carlo.md).

Run i of a campaign with seed s is a pure function of (mission, spec, s, i): any backend, thread
count or chunking gives the same records, bit for bit (the CPU time column aside).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import sys
import time
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from . import _core, _toml
from ._atomic import remove_temporaries, write_atomic, write_text

__all__ = ["monte_carlo", "with_dispersions", "campaign_statistics", "drop_ellipses", "read_campaign",
           "plot_campaign"]

_CHUNK = re.compile(r"^runs-(\d{9,})-(\d{9,})\.(csv|parquet)$")
_MANIFEST = "campaign.json"
_FORMAT = 1


def with_dispersions(mission: Any, dispersions: Sequence[Mapping[str, Any]],
                     correlations: Sequence[Mapping[str, Any]] = ()) -> "_core.Mission":
    """A copy of ``mission`` whose dispersions are ``dispersions`` (dicts with the keys of a
    ``[[dispersion]]`` table: path, distribution, mode, mean, sigma, truncate_sigma, min, max,
    values, weights) and ``correlations`` (dicts with paths = [a, b] and coefficient), checked
    as in a mission file (ConfigError names the entry: ``dispersion[2].sigma``)."""
    from . import _as_mission
    m = _as_mission(mission).copy()
    doc: Dict[str, Any] = {}
    if dispersions:
        doc["dispersion"] = [dict(d) for d in dispersions]
    if correlations:
        doc["correlation"] = [dict(c) for c in correlations]
    _core.set_dispersions(m, _toml.dumps(doc) if doc else "", name="<dispersions>")
    return m


def load_dispersions(mission: Any, path: str) -> "_core.Mission":
    """A copy of ``mission`` with the [[dispersion]] / [[correlation]] tables of the TOML file
    at ``path`` (nothing else may be in it) instead of its own; errors name the file and line."""
    from . import _as_mission
    m = _as_mission(mission).copy()
    with open(path, encoding="utf-8") as f:
        text = f.read()
    _core.set_dispersions(m, text, name=os.fspath(path))
    return m


def _records(d: Mapping[str, Any]):
    """The DataFrame of one chunk (a run_campaign dict)."""
    import pandas as pd
    n = len(d["status"])
    first = int(d["first"])
    cols: Dict[str, Any] = {"run": np.arange(first, first + n, dtype=np.int64),
                            "seed": np.full(n, int(d["seed"]), dtype=np.uint64)}
    values = np.asarray(d["values"]).reshape(n, len(d["parameters"]))
    for j, p in enumerate(d["parameters"]):
        cols[p] = values[:, j]
    cols["status"] = list(d["status"])
    cols["error"] = list(d["error"])
    cols["steps"] = np.asarray(d["steps"], dtype=np.int64)
    cols["cpu_time_s"] = np.asarray(d["cpu_time_s"], dtype=float)
    cols["alpha_limited"] = np.asarray(d["alpha_limited"], dtype=bool)
    table = np.asarray(d["results"]).reshape(n, len(d["outputs"]))
    for j, name in enumerate(d["outputs"]):
        cols[name] = table[:, j]
    for body, c in d["drops"].items():
        for k, v in c.items():
            cols[f"drop[{body}].{k}"] = np.asarray(v, dtype=float)
    return pd.DataFrame(cols)


def _fingerprint(mission: "_core.Mission") -> str:
    m = mission.copy()
    m.source_file = ""  # where the mission and its tables were read from does not change the runs
    m.input_files = []
    for s in m.stages:
        s.thrust_source = ""
        if hasattr(s.aerodynamics.drag, "source"):
            s.aerodynamics.drag.source = ""
    if hasattr(m.atmosphere, "source"):
        m.atmosphere.source = ""
    return hashlib.sha256(m.to_bytes()).hexdigest()


def _write_chunk(out: str, frame, fmt: str) -> str:
    first, last = int(frame["run"].iloc[0]), int(frame["run"].iloc[-1])
    path = os.path.join(out, f"runs-{first:09d}-{last:09d}.{fmt}")
    if fmt == "parquet":
        write_atomic(path, lambda p: frame.to_parquet(p, index=False))
    else:
        write_atomic(path, lambda p: frame.to_csv(p, index=False, na_rep="nan"))
    return path


def _read_chunk(path: str):
    import pandas as pd
    if path.endswith(".parquet"):
        return pd.read_parquet(path)
    # Exact float parsing: the default from pandas 3 on, an option before.
    exact = {"float_precision": "round_trip"} if int(pd.__version__.split(".")[0]) < 3 else {}
    f = pd.read_csv(path, keep_default_na=False, na_values=["nan"], dtype={"status": str, "error": str}, **exact)
    f["error"] = f["error"].fillna("")
    return f


def _chunks_on_disk(out: str) -> List[Tuple[int, int, str]]:
    found = []
    for name in sorted(os.listdir(out)):
        m = _CHUNK.match(name)
        if m:
            found.append((int(m.group(1)), int(m.group(2)), os.path.join(out, name)))
    return found


def read_campaign(out: str, runs: Optional[int] = None):
    """The records of the campaign in folder ``out`` (every complete chunk), one row per run in
    run order, duplicates dropped; ``runs`` keeps runs 0 .. runs-1 only."""
    import pandas as pd
    frames = [_read_chunk(p) for _, _, p in _chunks_on_disk(out)]
    if not frames:
        return pd.DataFrame()
    f = pd.concat(frames, ignore_index=True).drop_duplicates("run").sort_values("run", kind="stable")
    if runs is not None:
        f = f[f["run"] < runs]
    return f.reset_index(drop=True)


def _missing_ranges(done: Iterable[Tuple[int, int]], runs: int, chunk: int) -> List[Tuple[int, int]]:
    """(first, count) of the chunks still to fly: what no chunk on disk covers, cut at
    multiples of `chunk`."""
    covered = np.zeros(runs, dtype=bool)
    for a, b in done:
        covered[a:min(b, runs - 1) + 1] = True
    todo = []
    i = 0
    while i < runs:
        if covered[i]:
            i += 1
            continue
        end = min(runs, (i // chunk + 1) * chunk)
        j = i
        while j < end and not covered[j]:
            j += 1
        todo.append((i, j - i))
        i = j
    return todo


class _Progress:
    """tqdm when installed (runs/s and ETA), else a line on standard error."""

    def __init__(self, total: int, initial: int, enabled: bool, desc: str = "mslv campaign"):
        self.bar = None
        self.enabled = enabled
        self.total, self.n, self.t0 = total, initial, time.monotonic()
        if not enabled:
            return
        try:
            from tqdm import tqdm
            self.bar = tqdm(total=total, initial=initial, unit="run", desc=desc, file=sys.stderr, smoothing=0.1)
        except ImportError:
            self.bar = None

    def update(self, n: int) -> None:
        self.n += n
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.update(n)
        else:
            rate = self.n / max(1e-9, time.monotonic() - self.t0)
            print(f"\r[mslv] campaign: {self.n}/{self.total} runs ({rate:.0f} runs/s)", end="", file=sys.stderr,
                  flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        elif self.enabled:
            print(file=sys.stderr, flush=True)


def _dask_chunk(mission_bytes: bytes, seed: int, first: int, count: int) -> Dict[str, Any]:
    """One chunk on a Dask worker (one thread per task: the workers are the parallelism)."""
    m = _core.Mission.from_bytes(mission_bytes)
    return _core.run_campaign(m, seed, first, count, threads=1)


def monte_carlo(mission: Any, runs: int, *, seed: int = 0, dispersions: Optional[Sequence[Mapping[str, Any]]] = None,
                correlations: Sequence[Mapping[str, Any]] = (), out: Optional[str] = None, resume: bool = False,
                backend: str = "threads", threads: int = 0, dask: Optional[str] = None, chunk_size: int = 1000,
                format: Optional[str] = None, progress: bool = True):
    """Flies ``runs`` runs of ``mission`` with its dispersions drawn per run, and returns their
    records as a pandas DataFrame (one row per run: run, seed, the drawn values by key path,
    status, error, steps, cpu_time_s, alpha_limited, the end-of-flight outputs, and
    ``drop[<body>].t_s / lat_deg / lon_deg / speed_m_s / range_m`` per dropped body).

    ``dispersions`` / ``correlations`` (dicts as in :func:`with_dispersions`) replace the
    mission's own ``[[dispersion]]`` / ``[[correlation]]``. ``backend``: "threads" (C++ worker
    threads, ``threads`` = 0 for all cores), "serial" (one thread) or "dask" (``dask`` = a
    scheduler address, or None / "local" for a LocalCluster of one single-threaded worker per
    core). ``out``: a folder for the records, written in chunks of ``chunk_size`` runs, each
    complete before it is renamed into place (``format`` "parquet" when pyarrow is installed,
    else "csv"). A folder that already holds runs of this campaign is continued only with
    ``resume=True`` (runs on disk are kept, the rest flown; a larger ``runs`` extends it); one
    holding another campaign (mission, spec, seed) is refused. A run that cannot be flown is a
    record with its status and error, never an exception."""
    import pandas as pd
    from . import _as_mission
    if backend not in ("threads", "serial", "dask"):
        raise ValueError(f"backend must be 'threads', 'serial' or 'dask', got {backend!r}")
    if not (isinstance(runs, (int, np.integer)) and runs >= 1):
        raise ValueError(f"runs must be a whole number >= 1, got {runs!r}")
    if not (isinstance(seed, (int, np.integer)) and 0 <= seed < 2**64):
        raise ValueError(f"seed must be a whole number from 0 to 2**64 - 1, got {seed!r}")
    if not (isinstance(chunk_size, (int, np.integer)) and chunk_size >= 1):
        raise ValueError(f"chunk_size must be a whole number >= 1, got {chunk_size!r}")
    m = _as_mission(mission)
    if dispersions is not None:
        m = with_dispersions(m, dispersions, correlations)
    paths, _ = _core.dispersion_paths(m)  # checks the spec
    if not paths:
        raise ValueError(f"mission {m.name!r} has no dispersions: add [[dispersion]] tables or pass dispersions=[...]")
    m = m.copy()
    m.output.record_trajectory = False
    runs, seed, chunk_size = int(runs), int(seed), int(chunk_size)

    frames: List[Any] = []
    done: List[Tuple[int, int]] = []
    fmt = format
    if out is not None:
        os.makedirs(out, exist_ok=True)
        # What a killed campaign was writing: records, manifest, the CLI's statistics and summary.
        remove_temporaries(out)
        manifest = {"format": _FORMAT, "mslv_version": _core.__version__, "mission": m.name,
                    "mission_sha256": _fingerprint(m), "seed": seed, "parameters": list(paths)}
        mpath = os.path.join(out, _MANIFEST)
        on_disk = _chunks_on_disk(out)
        if os.path.exists(mpath):
            with open(mpath, encoding="utf-8") as f:
                old = json.load(f)
            if {k: old.get(k) for k in manifest} != manifest:
                diff = [k for k in manifest if old.get(k) != manifest[k]]
                raise ValueError(f"{out} holds another campaign (its {', '.join(diff)} differ): give another folder, "
                                 "or delete it to start again")
        elif on_disk:
            raise ValueError(f"{out} holds run records but no {_MANIFEST}: not a folder this campaign can continue")
        if on_disk and not resume:
            n = sum(b - a + 1 for a, b, _ in on_disk)
            raise ValueError(f"{out} already holds {n} runs of this campaign: pass resume=True (--resume) to continue "
                             "it, or give another folder")
        if not os.path.exists(mpath):
            write_text(mpath, json.dumps(manifest, indent=2) + "\n")
        done = [(a, b) for a, b, _ in on_disk]
        kinds = {p.rsplit(".", 1)[1] for _, _, p in on_disk}
        if fmt is None:
            fmt = kinds.pop() if len(kinds) == 1 else None
    if fmt is None:
        try:
            import pyarrow  # noqa: F401
            fmt = "parquet"
        except ImportError:
            fmt = "csv"
    if fmt not in ("csv", "parquet"):
        raise ValueError(f"format must be 'csv' or 'parquet', got {fmt!r}")

    todo = _missing_ranges(done, runs, chunk_size)
    already = runs - sum(c for _, c in todo)
    bar = _Progress(runs, already, progress and bool(todo))

    def finished(d: Mapping[str, Any]) -> None:
        frame = _records(d)
        if out is not None:
            _write_chunk(out, frame, fmt)
        else:
            frames.append(frame)
        bar.update(len(frame))

    try:
        if backend == "dask":
            _fly_dask(m, seed, todo, dask, finished)
        else:
            nthreads = 1 if backend == "serial" else threads
            for first, count in todo:
                finished(_core.run_campaign(m, seed, first, count, threads=nthreads))
    finally:
        bar.close()
    if out is not None:
        return read_campaign(out, runs)
    f = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
    return f.sort_values("run", kind="stable").reset_index(drop=True) if len(f) else f


def _fly_dask(m: "_core.Mission", seed: int, todo: List[Tuple[int, int]], address: Optional[str],
              finished: Callable[[Mapping[str, Any]], None]) -> None:
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError as e:
        raise ImportError("backend='dask' needs dask.distributed: pip install 'dask[distributed]'") from e
    cluster = None
    if address in (None, "", "local"):
        cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(address)
    try:
        data = client.scatter(m.to_bytes(), broadcast=True)
        futures = [client.submit(_dask_chunk, data, seed, first, count, pure=False) for first, count in todo]
        for fut in as_completed(futures):
            finished(fut.result())
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


# ---- statistics ----------------------------------------------------------------------------

def campaign_statistics(records, columns: Optional[Sequence[str]] = None):
    """Mean, sigma, min, percentiles (0.135, 2.5, 50, 97.5, 99.865), max and mean -/+ 3 sigma of
    every numeric column of ``records`` (the flown runs only: runs with an error are left out),
    one row per quantity. The 0.135 and 99.865 percentiles are where +-3 sigma falls for a
    normal distribution: compare them with mean -/+ 3 sigma to see how normal a quantity is."""
    import pandas as pd
    ok = records[records["error"] == ""] if "error" in records else records
    skip = {"run", "seed", "steps", "cpu_time_s", "alpha_limited"}
    cols = columns or [c for c in ok.columns if c not in skip and pd.api.types.is_numeric_dtype(ok[c])]
    rows = []
    for c in cols:
        v = ok[c].to_numpy(dtype=float)
        v = v[np.isfinite(v)]
        if len(v) == 0:
            continue
        mean, sd = float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0
        p = np.percentile(v, [0.135, 2.5, 50.0, 97.5, 99.865])
        rows.append({"quantity": c, "n": len(v), "mean": mean, "sigma": sd, "min": float(v.min()),
                     "p0.135": p[0], "p2.5": p[1], "median": p[2], "p97.5": p[3], "p99.865": p[4],
                     "max": float(v.max()), "mean-3sigma": mean - 3 * sd, "mean+3sigma": mean + 3 * sd})
    return pd.DataFrame(rows).set_index("quantity") if rows else pd.DataFrame()


def drop_ellipses(records, radius_m: float = 6378137.0, k_sigma: float = 3.0):
    """The k-sigma ellipse of every dropped body's impact points: centre (mean latitude and
    longitude), semi-axes [km] and the major axis' azimuth [deg from north], from the covariance
    of the points in the local east/north plane at the centre. For normally distributed points a
    3-sigma ellipse holds 98.9 % of them (1 - exp(-9/2)); ``inside`` counts the share that does."""
    import pandas as pd
    rows = []
    bodies = sorted({c[5:].split("].")[0] for c in records.columns if c.startswith("drop[") and c.endswith("].lat_deg")})
    for b in bodies:
        lat = records[f"drop[{b}].lat_deg"].to_numpy(dtype=float)
        lon = records[f"drop[{b}].lon_deg"].to_numpy(dtype=float)
        ok = np.isfinite(lat) & np.isfinite(lon)
        if ok.sum() < 3:
            continue
        lat, lon = np.radians(lat[ok]), np.radians(lon[ok])
        lat0 = float(np.mean(lat))
        lon0 = float(np.angle(np.mean(np.exp(1j * lon))))  # mean across the +-180 deg seam
        east = radius_m * np.cos(lat0) * np.angle(np.exp(1j * (lon - lon0)))
        north = radius_m * (lat - lat0)
        xy = np.vstack([east, north])
        cov = np.cov(xy)
        w, v = np.linalg.eigh(cov)
        major = v[:, 1]
        a, b_ = k_sigma * math.sqrt(max(w[1], 0.0)), k_sigma * math.sqrt(max(w[0], 0.0))
        d = xy - xy.mean(axis=1, keepdims=True)
        m2 = np.einsum("ij,ij->j", d, np.linalg.solve(cov, d)) if np.linalg.det(cov) > 0 else np.full(d.shape[1], np.inf)
        rows.append({"body": b, "n": int(ok.sum()), "lat_deg": math.degrees(lat0), "lon_deg": math.degrees(lon0),
                     "semi_major_km": a / 1e3, "semi_minor_km": b_ / 1e3,
                     "azimuth_deg": math.degrees(math.atan2(major[0], major[1])) % 180.0,
                     "inside": float(np.mean(m2 <= k_sigma**2))})
    return pd.DataFrame(rows).set_index("body") if rows else pd.DataFrame()


def plot_campaign(records, directory: str, fmt: str = "png", nominal: Any = None) -> List[str]:
    """Histograms of the injection orbit and loads, perigee against apogee, and the drop zones
    with their 3-sigma ellipses over the nominal ground track (``nominal``: a Result)."""
    from .plotting import plot_campaign as _plot
    return _plot(records, directory, fmt=fmt, nominal=nominal, ellipses=drop_ellipses(records))


def summary_page(mission: "_core.Mission", records, stats, ellipses, seed: int, plots: Sequence[str], out: str) -> str:
    """The campaign's summary.md: runs and endings, the key statistics, drop-zone ellipses, plots."""
    lines = [f"# Monte Carlo campaign: {mission.name}", "",
             f"{len(records)} runs, seed {seed}, mslv {_core.__version__}.", ""]
    ends = records["status"].value_counts()
    lines += ["| ending | runs |", "|---|---|"] + [f"| {k} | {v} |" for k, v in ends.items()]
    failed = records[records["error"] != ""]
    if len(failed):
        lines += ["", f"{len(failed)} runs could not be flown; first: run {int(failed['run'].iloc[0])}: "
                      f"{failed['error'].iloc[0]}"]
    lines += ["", "## Statistics (flown runs)", "",
              "| quantity | mean | sigma | mean-3sigma | mean+3sigma | p0.135 | p99.865 |", "|---|---|---|---|---|---|---|"]
    for q, r in stats.iterrows():
        lines.append(f"| {q} | {r['mean']:.6g} | {r['sigma']:.4g} | {r['mean-3sigma']:.6g} | {r['mean+3sigma']:.6g} | "
                     f"{r['p0.135']:.6g} | {r['p99.865']:.6g} |")
    if len(ellipses):
        lines += ["", "## Drop zones (3-sigma ellipses)", "",
                  "| body | runs | lat [deg] | lon [deg] | semi-major [km] | semi-minor [km] | azimuth [deg] | inside |",
                  "|---|---|---|---|---|---|---|---|"]
        for b, e in ellipses.iterrows():
            lines.append(f"| {b} | {int(e['n'])} | {e['lat_deg']:.4f} | {e['lon_deg']:.4f} | {e['semi_major_km']:.2f} | "
                         f"{e['semi_minor_km']:.2f} | {e['azimuth_deg']:.1f} | {100 * e['inside']:.1f} % |")
    if plots:
        lines += ["", "## Plots", ""] + [f"![{os.path.basename(p)}]({os.path.relpath(p, out)})" for p in plots]
    return "\n".join(lines) + "\n"
