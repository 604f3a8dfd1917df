"""Batches of flights: one mission flown once per row of parameter values, keeping only the
end-of-flight outputs (sweeps, campaigns). The flights run in C++ on worker threads with the GIL
released; see docs/python.md."""
from __future__ import annotations

import sys
import time
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from . import _core


class BatchResult:
    """Outputs of a batch, one row per run, in the order of the value rows.

    ``parameters`` (key paths) and ``values`` (runs x parameters) as given; ``results[name]``
    the end-of-flight output ``name`` of every run (NaN where the run could not be flown);
    ``status`` how each run ended ("orbit", "suborbital", ..., "running" for a run not flown);
    ``error`` "" or why the run could not be flown; ``steps``, ``cpu_time_s`` per run;
    ``wall_time_s`` and ``threads`` of the whole batch."""

    def __init__(self, d: Dict[str, Any]):
        self.parameters: List[str] = list(d["parameters"])
        self.values: np.ndarray = np.asarray(d["values"])
        self.output_names: List[str] = list(d["outputs"])
        table = np.asarray(d["results"])
        self.results: Dict[str, np.ndarray] = {n: table[:, i] for i, n in enumerate(self.output_names)}
        self.status: List[str] = list(d["status"])
        self.error: List[str] = list(d["error"])
        self.steps: np.ndarray = np.asarray(d["steps"])
        self.cpu_time_s: np.ndarray = np.asarray(d["cpu_time_s"])
        self.wall_time_s: float = float(d["wall_time_s"])
        self.threads: int = int(d["threads"])

    def __len__(self) -> int:
        return len(self.status)

    @property
    def failed(self) -> int:
        """Number of runs that could not be flown."""
        return sum(1 for e in self.error if e)

    def to_pandas(self):
        """One row per run: the parameter values, status, error, steps, CPU time and outputs."""
        import pandas as pd
        cols: Dict[str, Any] = {p: self.values[:, j] for j, p in enumerate(self.parameters)}
        cols.update(status=self.status, error=self.error, steps=self.steps, cpu_time_s=self.cpu_time_s)
        cols.update(self.results)
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        return (f"<BatchResult {len(self)} runs, {self.failed} failed, {self.threads} threads, "
                f"{self.wall_time_s:.3f} s>")


def run_batch(mission: Any, parameters: Sequence[str], values: Any, *, threads: int = 0,
              progress: Any = True, progress_interval_s: float = 0.5) -> BatchResult:
    """Flies ``mission`` once per row of ``values`` (shape runs x len(parameters)), with the
    field at each key path set to that row's value (in the path's unit), no trajectory kept.

    ``threads``: worker threads (0 = one per hardware thread). ``progress``: True prints the
    runs done to standard error while a batch lasts more than a second; a function
    ``progress(done, total)`` is called instead (returning False stops the batch); False or
    None: silent. Reports come about every ``progress_interval_s``. Ctrl-C stops the batch and raises KeyboardInterrupt. A row whose values are
    invalid, or whose flight fails numerically, is recorded with its error; an unknown path is a
    ConfigError before any flight."""
    from . import _as_mission
    m = _as_mission(mission)
    v = np.asarray(values, dtype=float)
    if v.ndim == 1 and len(parameters) == 1:
        v = v.reshape(-1, 1)
    if v.ndim != 2:
        raise ValueError(f"values must be a 2-D array (runs x {len(parameters)} parameters), got shape {v.shape}")
    callback: Optional[Any]
    if progress is True:
        t0 = time.monotonic()
        shown = [False]

        def callback(done: int, total: int) -> bool:
            if time.monotonic() - t0 > 1.0 or shown[0]:
                print(f"\r[mslv] batch: {done}/{total} runs", end="", file=sys.stderr, flush=True)
                shown[0] = True
            return True
    elif progress is False or progress is None:
        callback = None
    else:
        callback = progress
    try:
        return BatchResult(_core.run_batch(m, list(parameters), v, threads=threads, progress=callback,
                                           progress_interval_s=progress_interval_s))
    finally:
        if progress is True and shown[0]:
            print(file=sys.stderr, flush=True)  # end the progress line (also after a stop or Ctrl-C)
