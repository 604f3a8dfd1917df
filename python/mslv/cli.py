"""The ``mslv`` command: run a mission (CSV, JSON, plots), plot a saved run, show a vehicle,
solve its design problems, fly a Monte Carlo campaign.

Exit codes as mslv-run: 0 ok (any ending of the flight), 2 bad input, 3 the simulation failed;
``target`` and ``optimise`` exit with 4 when the solver ends without meeting the problem.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import threading
import time
from typing import List, Optional

EXIT_OK, EXIT_BAD_INPUT, EXIT_SIMULATION_FAILED, EXIT_NOT_SOLVED = 0, 2, 3, 4


def _add_output_flags(p: argparse.ArgumentParser, no_plots: Optional[str], quiet: Optional[str]) -> None:
    """The flags the commands that fly a mission share: --no-plots and -q (with each command's own
    help, or left out when None) and --untrusted."""
    if no_plots is not None:
        p.add_argument("--no-plots", action="store_true", help=no_plots)
    if quiet is not None:
        p.add_argument("-q", "--quiet", action="store_true", help=quiet)
    p.add_argument("--untrusted", action="store_true",
                   help="the mission comes from an untrusted source: its table files must lie inside its folder")


def _parser() -> argparse.ArgumentParser:
    from . import __version__
    p = argparse.ArgumentParser(
        prog="mslv",
        description="Launch-vehicle trajectory simulation (mslv). Exit codes: 0 ok, 2 bad input, "
                    "3 the simulation failed numerically.")
    p.add_argument("--version", action="version", version=f"mslv {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="{run,plot,info,target,optimise,montecarlo,linearise}")

    r = sub.add_parser("run", help="simulate a mission file: trajectory/events CSV, summary JSON, plots",
                       description="Simulates MISSION and writes DIR/trajectory.csv, DIR/events.csv, "
                                   "DIR/summary.json (the same bytes as mslv-run), DIR/ground_track.kml and "
                                   "DIR/ground_track.geojson (for Google Earth, QGIS) and DIR/plots/.")
    r.add_argument("mission", help="mission file (TOML, docs/mission-format.md)")
    r.add_argument("-o", "--output", default="out", metavar="DIR", help="output folder (default: out)")
    r.add_argument("--dt", type=float, default=None, metavar="SECONDS", help="output grid spacing (overrides output.dt_s)")
    r.add_argument("--format", choices=("png", "svg", "pdf"), default="png", help="plot file format (default png)")
    _add_output_flags(r, "write no plots (the CSV, JSON, KML and GeoJSON files only)",
                      "do not print the summary line")

    pl = sub.add_parser("plot", help="plot a saved trajectory CSV",
                        description="Plots TRAJ.csv (events from --events, or events.csv beside it; dropped "
                                    "bodies' impacts from the same events file) into DIR, with "
                                    "DIR/ground_track.kml and DIR/ground_track.geojson.")
    pl.add_argument("trajectory", help="trajectory CSV written by mslv-run or mslv run")
    pl.add_argument("-o", "--output", default="plots", metavar="DIR", help="output folder (default: plots)")
    pl.add_argument("--events", default=None, metavar="CSV", help="events CSV for the stage-event markers")
    pl.add_argument("--format", choices=("png", "svg", "pdf"), default="png", help="file format (default png)")

    for name, what in (("target", "the [target] section: reach its end conditions by moving its free parameters"),
                       ("optimise", "the [optimise] section: best objective under its conditions and bounds")):
        d = sub.add_parser(name, help=f"solve {what}",
                           description=f"Solves {what} (docs/targeting.md), printing each iteration, and writes "
                                       "DIR/mission.toml (the solved mission), DIR/trajectory.csv, DIR/events.csv, "
                                       "DIR/summary.json and DIR/plots/ of the solution. Exit 4 if not solved "
                                       "(the files then hold the closest flight).")
        d.add_argument("mission", help="mission file (TOML) with a [" + name + "] section")
        d.add_argument("-o", "--output", default="out", metavar="DIR", help="output folder (default: out)")
        _add_output_flags(d, "write only the mission, CSV and JSON files",
                          "do not print the iterations")
        if name == "target":
            d.add_argument("--jacobian", choices=("exact", "finite_difference"), default="exact",
                           help="exact sensitivities (default) or forward differences, for comparison")
        else:
            d.add_argument("--method", choices=("slsqp", "differential_evolution"), default=None,
                           help="override the section's method")
            d.add_argument("--workers", type=int, default=1, metavar="N",
                           help="differential evolution: flights on N threads (default 1)")

    mc = sub.add_parser("montecarlo", help="fly a Monte Carlo campaign of the mission's [[dispersion]] tables",
                        description="Flies RUNS runs of MISSION with its [[dispersion]] / [[correlation]] tables drawn "
                                    "per run (docs/monte-carlo.md) and writes DIR/runs-*.parquet|csv (one record per "
                                    "run, in chunks), DIR/statistics.csv, DIR/drop_zones.csv, DIR/summary.md and "
                                    "DIR/plots/. Killed, the same command with --resume continues it.")
    mc.add_argument("mission", help="mission file (TOML) with [[dispersion]] tables")
    mc.add_argument("--dispersions", default=None, metavar="FILE",
                    help="TOML file of [[dispersion]] / [[correlation]] tables to use instead of the mission's own")
    mc.add_argument("--runs", type=int, required=True, metavar="N", help="number of runs (a larger N extends a campaign)")
    mc.add_argument("--seed", type=int, default=0, metavar="S", help="campaign seed (default 0)")
    mc.add_argument("-o", "--output", required=True, metavar="DIR", help="campaign folder")
    mc.add_argument("--resume", action="store_true", help="continue the campaign already in DIR")
    mc.add_argument("--threads", type=int, default=0, metavar="N", help="worker threads (default: all cores)")
    mc.add_argument("--dask", default=None, metavar="ADDRESS|local",
                    help="fly on a Dask cluster: a scheduler address, or 'local' for a LocalCluster")
    mc.add_argument("--chunk-size", type=int, default=1000, metavar="N", help="runs per record file (default 1000)")
    mc.add_argument("--format", choices=("parquet", "csv"), default=None,
                    help="record files (default parquet when pyarrow is installed, else csv)")
    _add_output_flags(mc, "write no plots",
                      "no progress bar")

    li = sub.add_parser("linearise", help="linearise the flight: A(t), B(t), eigenvalues, Gramians per segment",
                        description="Linearises the flight of MISSION every DT seconds (docs/linearisation.md) and "
                                    "writes DIR/linearisation.npz, DIR/jacobians.csv, DIR/eigenvalues.csv, "
                                    "DIR/gramians.csv (state-transition matrix and Gramians over each segment) "
                                    "and DIR/plots/.")
    li.add_argument("mission", help="mission file (TOML)")
    li.add_argument("-o", "--output", default="linearisation", metavar="DIR", help="output folder (default: linearisation)")
    li.add_argument("--dt", type=float, default=1.0, metavar="SECONDS", help="spacing of the linearisations (default 1)")
    li.add_argument("--inputs", default="alpha_rad,beta_rad,throttle", metavar="U1,U2",
                    help="inputs of the controllability Gramian (default all three)")
    li.add_argument("--sensors", default="r_m,speed_m_s", metavar="X1,X2",
                    help="what is measured, for the observability Gramian: state variables, or imu (an "
                         "accelerometer's specific force; imu_x, imu_y, imu_z for one axis) (default r_m,speed_m_s)")
    _add_output_flags(li, "write only the NPZ and CSV files",
                      "no progress lines")

    i = sub.add_parser("info", help="print the validated vehicle: masses, T/W, ideal delta-v planned and flown",
                       description="Validates MISSION and prints stage masses, T/W and ideal delta-v per stage: as "
                                   "planned (no simulation) and as flown (one quick flight of the mission, also "
                                   "giving the gravity loss in burns and coasts).")
    i.add_argument("mission", help="mission file (TOML)")
    _add_output_flags(i, None, None)
    return p


def _err(msg: str) -> None:
    print(f"mslv: {msg}", file=sys.stderr)


def _run(args: argparse.Namespace) -> int:
    from . import ConfigError, Error, SimulationError, Simulation, load_mission
    from .plotting import plot_all
    from .result import Result
    if args.dt is not None and not args.dt > 0:
        _err(f"error: --dt must be > 0 (got {args.dt})")
        return EXIT_BAD_INPUT
    if not os.path.isfile(args.mission):
        _err(f"error: mission file not found: {args.mission}")
        return EXIT_BAD_INPUT
    try:
        mission = load_mission(args.mission, confine_tables=args.untrusted)
        if args.dt is not None:
            mission.output.dt_s = args.dt
    except ConfigError as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    try:
        sim = Simulation(mission)
        sim.run()
        result = Result(sim)
    except ConfigError as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    except SimulationError as e:
        _err(f"simulation failed: {e}")
        return EXIT_SIMULATION_FAILED
    try:
        written = result.write(args.output)
        written.update(_write_maps(result, args.output))
        if not args.no_plots:
            t0 = time.perf_counter()
            plots = plot_all(result, os.path.join(args.output, "plots"), fmt=args.format,
                             progress=None if args.quiet else _plot_progress)
            written["plots"] = f"{len(plots)} files in {os.path.join(args.output, 'plots')}"
            plot_s = time.perf_counter() - t0
    except (Error, OSError) as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    if not args.quiet:
        s = result.summary
        for w in s["warnings"]:
            print(f"mslv: warning: {w}", file=sys.stderr)
        print(f"mslv: {mission.name}: {s['message']} (t = {s['t_final_s']:.3f} s, {s['integrator']['steps']} steps, "
              f"{1e3 * s['integrator']['cpu_time_s']:.2f} ms CPU)", file=sys.stderr)
        for k, v in written.items():
            print(f"mslv: wrote {k}: {v}" + (f" ({plot_s:.1f} s)" if k == "plots" else ""), file=sys.stderr)
    return EXIT_OK


def _plot(args: argparse.Namespace) -> int:
    from .plotting import load_drops_csv, load_events_csv, plot_all
    from .result import Trajectory
    try:
        traj = Trajectory.from_csv(args.trajectory)
        events = None
        ev_path = args.events
        if ev_path is None:
            sibling = os.path.join(os.path.dirname(os.path.abspath(args.trajectory)), "events.csv")
            ev_path = sibling if os.path.exists(sibling) else None
        if ev_path is not None:
            events = load_events_csv(ev_path)
        missing = [c for c in ("t_s", "alt_m", "stage") if c not in traj]
        if missing:
            _err(f"error: {args.trajectory}: not an mslv trajectory CSV (missing columns {', '.join(missing)})")
            return EXIT_BAD_INPUT
        drops = load_drops_csv(ev_path) if ev_path is not None else []
        paths = plot_all(traj, args.output, fmt=args.format, events=events, drops=drops, progress=_plot_progress)
        maps = _write_maps(traj, args.output, events, drops)
    except (OSError, ValueError, KeyError) as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    maps_text = "".join(f" and {os.path.basename(m)}" for m in maps.values())
    print(f"mslv: wrote {len(paths)} plots{maps_text} into {args.output}", file=sys.stderr)
    return EXIT_OK


def _write_maps(source: object, directory: str, events: Optional[list] = None, drops: Optional[list] = None) -> dict:
    """DIR/ground_track.kml and DIR/ground_track.geojson (mslv.export); none, with a note, for a
    trajectory recorded without rows or without the position columns (output.columns)."""
    from .export import MAP_COLUMNS, has_map_columns, write_geojson, write_kml
    if not has_map_columns(source):
        print(f"mslv: no ground_track.kml/.geojson: the trajectory has no rows or lacks one of {', '.join(MAP_COLUMNS)}",
              file=sys.stderr)
        return {}
    os.makedirs(directory, exist_ok=True)
    return {"kml": write_kml(source, os.path.join(directory, "ground_track.kml"), events, drops),
            "geojson": write_geojson(source, os.path.join(directory, "ground_track.geojson"), events, drops)}


def _plot_progress(i: int, n: int, name: str) -> None:
    """One line on stderr, rewritten per plot on a terminal; elsewhere a line at the start only."""
    if sys.stderr.isatty():
        end = "\n" if i == n else ""
        print(f"\rmslv: plotting {i}/{n}: {name:<20}", end=end, file=sys.stderr, flush=True)
    elif i == 1:
        print(f"mslv: plotting {n} figures ...", file=sys.stderr, flush=True)


def _linearise(args: argparse.Namespace) -> int:
    from . import ConfigError, Error, SimulationError, load_mission
    from .linearisation import write_report
    if not (args.dt > 0 and args.dt < float("inf")):
        _err(f"error: --dt must be a positive number of seconds (got {args.dt})")
        return EXIT_BAD_INPUT
    say = None if args.quiet else (lambda msg: print(f"mslv: {msg}", file=sys.stderr, flush=True))
    try:
        mission = load_mission(args.mission, confine_tables=args.untrusted)
        paths = write_report(mission, args.output, dt_s=args.dt, inputs=[s for s in args.inputs.split(",") if s],
                             sensors=[s for s in args.sensors.split(",") if s], plots=not args.no_plots, progress=say)
    except SimulationError as e:
        _err(f"simulation failed: {e}")
        return EXIT_SIMULATION_FAILED
    except (ConfigError, Error, OSError, ValueError) as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    if not args.quiet:
        for k, v in paths.items():
            print(f"mslv: wrote {k}: {v}", file=sys.stderr)
    return EXIT_OK


def _info(args: argparse.Namespace) -> int:
    from . import ConfigError, format_vehicle_info, load_mission
    if not os.path.isfile(args.mission):
        _err(f"error: mission file not found: {args.mission}")
        return EXIT_BAD_INPUT
    try:
        print(format_vehicle_info(load_mission(args.mission, confine_tables=args.untrusted)))
    except ConfigError as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    return EXIT_OK


def _design(args: argparse.Namespace) -> int:
    from . import ConfigError, Error, SimulationError, Simulation, load_mission
    from . import design
    from .result import Result
    if not os.path.isfile(args.mission):
        _err(f"error: mission file not found: {args.mission}")
        return EXIT_BAD_INPUT
    try:
        mission = load_mission(args.mission, confine_tables=args.untrusted)
        solved_path = os.path.join(args.output, "mission.toml")
        if any(os.path.exists(solved_path) and os.path.samefile(solved_path, f) for f in mission.input_files):
            _err(f"error: {solved_path} is an input of this run; give another -o folder")
            return EXIT_BAD_INPUT
        problem = design._core.design_problems(mission).get(args.command)
        if problem is None:
            _err(f"error: {args.mission}: no [{args.command}] section (see docs/targeting.md)")
            return EXIT_BAD_INPUT
        progress = False if args.quiet else True
        t0 = time.perf_counter()
        if args.command == "target":
            res = design.target(mission, problem["free"], {c[0]: (c[1], c[2]) for c in problem["conditions"]},
                                max_iterations=problem["max_iterations"], jacobian=args.jacobian, progress=progress)
            solved, summary_line = res.converged, res.message
        else:
            res = design.optimise(mission, problem["free"], problem["objective"], maximise=problem["maximise"],
                                  targets={c[0]: (c[1], c[2]) for c in problem["conditions"]},
                                  constraints={b[0]: (b[1], b[2]) for b in problem["constraints"]},
                                  method=args.method or problem["method"], max_iterations=problem["max_iterations"],
                                  workers=args.workers, progress=progress)
            solved = res.success
            summary_line = (f"{'maximum' if problem['maximise'] else 'minimum'} {problem['objective']} = "
                            f"{res.objective:.6g} ({res.method}: {res.message})")
        wall = time.perf_counter() - t0
    except ConfigError as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    except (ValueError, KeyError) as e:
        _err(f"error: {args.mission}: [{args.command}]: {e}")
        return EXIT_BAD_INPUT
    except SimulationError as e:
        _err(f"simulation failed: {e}")
        return EXIT_SIMULATION_FAILED
    try:
        os.makedirs(args.output, exist_ok=True)
        res.save(solved_path)
        sim = Simulation(res.mission)
        sim.run()
        result = Result(sim)
        written = result.write(args.output)
        if not args.no_plots:
            result.plot(os.path.join(args.output, "plots"))
    except (Error, OSError, ValueError) as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    print(f"mslv: {mission.name}: {summary_line}", file=sys.stderr)
    print(f"mslv: {res.runs} flights, {res.cpu_time_s:.2f} s CPU, {wall:.2f} s wall", file=sys.stderr)
    for path, value in res.parameters.items():
        print(f"mslv:   {path} = {value:.9g}", file=sys.stderr)
    if not args.quiet:
        print(f"mslv: wrote {os.path.join(args.output, 'mission.toml')}, " + ", ".join(str(v) for v in written.values()),
              file=sys.stderr)
    return EXIT_OK if solved else EXIT_NOT_SOLVED


def _montecarlo(args: argparse.Namespace) -> int:
    from . import ConfigError, Error, load_mission, simulate
    from . import _atomic, campaign
    if not os.path.isfile(args.mission):
        _err(f"error: mission file not found: {args.mission}")
        return EXIT_BAD_INPUT
    t0 = time.perf_counter()
    try:
        mission = load_mission(args.mission, confine_tables=args.untrusted)
        if args.dispersions is not None:
            mission = campaign.load_dispersions(mission, args.dispersions)
        records = campaign.monte_carlo(mission, args.runs, seed=args.seed, out=args.output, resume=args.resume,
                                       backend="dask" if args.dask else "threads", threads=args.threads,
                                       dask=args.dask, chunk_size=args.chunk_size, format=args.format,
                                       progress=not args.quiet)
        wall = time.perf_counter() - t0
        stats = campaign.campaign_statistics(records)
        ellipses = campaign.drop_ellipses(records, radius_m=mission.earth.radius_m)
        _atomic.write_atomic(os.path.join(args.output, "statistics.csv"), lambda p: stats.to_csv(p))
        _atomic.write_atomic(os.path.join(args.output, "drop_zones.csv"), lambda p: ellipses.to_csv(p))
        plots: List[str] = []
        if not args.no_plots:
            nominal = mission.copy()
            plots = campaign.plot_campaign(records, os.path.join(args.output, "plots"), nominal=simulate(nominal))
        text = campaign.summary_page(mission, records, stats, ellipses, args.seed, plots, args.output)
        _atomic.write_text(os.path.join(args.output, "summary.md"), text)
    except ConfigError as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    except (Error, OSError, ValueError, ImportError) as e:
        _err(f"error: {e}")
        return EXIT_BAD_INPUT
    failed = int((records["error"] != "").sum())
    print(f"mslv: {mission.name}: {len(records)} runs ({failed} not flown), {wall:.1f} s; wrote {args.output}/summary.md, "
          f"statistics.csv, drop_zones.csv" + (f", {len(plots)} plots" if plots else ""), file=sys.stderr)
    return EXIT_OK


class _Terminated(Exception):
    """SIGTERM, raised in the main thread like KeyboardInterrupt for SIGINT."""


def _on_sigterm(signum: int, frame: object) -> None:
    raise _Terminated()


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point of the ``mslv`` console command; returns the exit code (130 after SIGINT, 143
    after SIGTERM: the run stops, output files being written are removed, finished ones stay)."""
    args = _parser().parse_args(argv)
    # Installed whatever was inherited (a shell's `cmd &` starts children with SIGINT ignored).
    main_thread = threading.current_thread() is threading.main_thread()
    if main_thread:
        previous = (signal.signal(signal.SIGINT, signal.default_int_handler), signal.signal(signal.SIGTERM, _on_sigterm))
    try:
        return {"run": _run, "plot": _plot, "info": _info, "target": _design, "optimise": _design,
                "montecarlo": _montecarlo, "linearise": _linearise}[args.command](args)
    except KeyboardInterrupt:
        _err("interrupted (SIGINT); no output file was left half-written")
        return 130
    except _Terminated:
        _err("terminated (SIGTERM); no output file was left half-written")
        return 143
    finally:
        if main_thread:
            signal.signal(signal.SIGINT, previous[0])
            signal.signal(signal.SIGTERM, previous[1])


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
