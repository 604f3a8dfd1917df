// mslv-run: run a mission file, write trajectory CSV, events CSV and summary JSON.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include <unistd.h>

#include "mslv/io/mission_loader.hpp"
#include "mslv/io/output_writers.hpp"
#include "mslv/simulation/realtime_pacer.hpp"
#include "mslv/simulation/simulation.hpp"
#include "frame_stream.hpp"

namespace {
constexpr int kExitOk = 0, kExitBadInput = 2, kExitSimulationFailed = 3;

/// SIGINT/SIGTERM: remove the temporaries of outputs being written, say so, exit 128 + signal.
/// Only async-signal-safe calls.
extern "C" void on_stop_signal(int sig) {
  mslv::remove_pending_outputs();
  static const char kInt[] = "mslv-run: interrupted (SIGINT); no output file was left half-written\n";
  static const char kTerm[] = "mslv-run: terminated (SIGTERM); no output file was left half-written\n";
  const char* msg = sig == SIGINT ? kInt : kTerm;
  const std::size_t len = sig == SIGINT ? sizeof kInt - 1 : sizeof kTerm - 1;
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg, len);
  ::_exit(128 + sig);
}

/// Installed whatever the inherited disposition (a shell's `cmd &` starts children with SIGINT ignored).
void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
/// A check of an option's value: a positive finite number (`what` completes "must be a positive
/// ..." in the message; `name` is the value's placeholder in --help).
CLI::Validator positive(const std::string& what, const std::string& name) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(v > 0.0) || !std::isfinite(v))
          return "must be a positive " + what + ", got '" + text + "'";
        return {};
      },
      name);
}

/// Flies `sim` in frames of `frame_s` (advance_to each frame's end), paced to the wall clock at
/// `speed` times real time when speed > 0, each frame's state sent to `stream` when given.
mslv::PacerStats fly_frames(mslv::Simulation& sim, double frame_s, double speed, mslv_cli::FrameStream* stream) {
  std::unique_ptr<mslv::RealtimePacer> pacer;
  if (speed > 0.0) pacer = std::make_unique<mslv::RealtimePacer>(frame_s, speed);
  if (stream) {
    stream->header();
    stream->frame(sim);
  }
  for (long k = 0; sim.status() == mslv::Status::kRunning; ++k) {
    if (pacer) pacer->begin_frame(k + 1);  // frame k + 1 (its state at (k + 1) frame_s) is due then
    sim.advance_to(static_cast<double>(k + 1) * frame_s);
    if (stream) stream->frame(sim);
    if (pacer) pacer->end_frame();
  }
  return pacer ? pacer->stats() : mslv::PacerStats{};
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Simulate a launch-vehicle ascent from a mission file (TOML) and write CSV/JSON.\n"
               "Exit codes: 0 the flight was simulated (any ending: orbit, impact, ...), 2 bad input,\n"
               "3 the simulation failed numerically.",
               "mslv-run"};
  std::string mission_path, traj_path, events_path, summary_path;
  double dt = 0.0;
  bool quiet = false;
  app.add_option("mission", mission_path, "Mission file (TOML); schema in docs/mission-format.md")
      ->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", traj_path, "Trajectory CSV (default: standard output)");
  app.add_option("--events", events_path, "Event table CSV");
  app.add_option("--summary", summary_path, "Summary JSON");
  app.add_option("--dt", dt, "Output grid spacing in seconds (overrides output.dt_s)")
      ->check(positive("number of seconds", "SECONDS > 0"));
  app.add_flag("-q,--quiet", quiet, "Do not print the summary line on standard error");
  std::vector<std::string> columns;
  app.add_option("--columns", columns,
                 "Trajectory columns to record and write, comma-separated (overrides output.columns; "
                 "names in docs/outputs.md)")
      ->delimiter(',');
  bool summary_only = false;
  app.add_flag("--summary-only", summary_only,
               "Keep no trajectory (output.record_trajectory = false): the summary JSON goes to standard "
               "output (or to --summary), the events to --events; for scripted sweeps")
      ->excludes(app.get_option("-o"))
      ->excludes(app.get_option("--columns"));
  double realtime = 0.0, frame_hz = 0.0;
  std::string stream_dest;
  app.add_option("--realtime", realtime,
                 "Fly paced to the wall clock at SPEED times real time (1: real time), in frames of "
                 "--frame-hz; overruns are reported on standard error")
      ->check(positive("number", "SPEED > 0"));
  app.add_option("--frame-hz", frame_hz, "Frame rate of --realtime and --stream [Hz] (default 100)")
      ->check(positive("number of hertz", "HZ > 0"));
  app.add_option("--stream", stream_dest,
                 "Send each frame's state as a CSV line to - (standard output; the trajectory then goes "
                 "only to -o) or to udp:PORT on localhost (docs/testbed.md)");
  bool untrusted = false;
  app.add_flag("--untrusted", untrusted,
               "The mission comes from an untrusted source: its table files must lie inside its folder");
  app.set_version_flag("--version", std::string("mslv-run ") + MSLV_VERSION);
  install_stop_handlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }

  for (const auto& [option, path] : {std::pair<const char*, const std::string*>{"-o", &traj_path},
                                      {"--events", &events_path}, {"--summary", &summary_path}})
    if (app.count(option) > 0 && path->empty()) {
      std::cerr << "mslv-run: error: " << option << ": empty file name\n";
      return kExitBadInput;
    }

  mslv::Mission mission;
  try {
    mslv::LoadOptions options;
    options.confine_tables = untrusted;
    mission = mslv::load_mission(mission_path, options);
    if (dt > 0.0) mission.output.dt_s = dt;
    if (summary_only) mission.output.record_trajectory = false;
    if (!mission.output.record_trajectory && !summary_only) {
      if (!traj_path.empty())
        throw mslv::ConfigError("output.record_trajectory = false keeps no trajectory to write to -o " + traj_path +
                                " (leave out -o, or set it to true)", mission_path, "output.record_trajectory");
      summary_only = true;  // the file asks for a summary-only run: the summary goes to stdout
    }
    if (!columns.empty()) {
      mission.output.columns = columns;
      mslv::validate(mission);  // names the unknown column
    }
  } catch (const mslv::ConfigError& e) {
    std::cerr << "mslv-run: error: " << e.what() << '\n';
    return kExitBadInput;
  }
  try {
    std::unique_ptr<mslv_cli::FrameStream> stream;
    if (!stream_dest.empty()) stream = std::make_unique<mslv_cli::FrameStream>(stream_dest);
    if (stream && stream->to_stdout()) {
      if (summary_only && summary_path.empty())
        throw mslv::ConfigError("standard output carries the frames: give the summary a file with --summary", "",
                                "--stream -");
      for (const auto& [option, path] : {std::pair<const char*, const std::string*>{"-o", &traj_path},
                                          {"--events", &events_path}, {"--summary", &summary_path}})
        if (*path == "/dev/stdout" || *path == "/dev/fd/1" || *path == "-")
          throw mslv::ConfigError(std::string("standard output carries the frames: ") + option + " " + *path +
                                  " would mix with them", "", "--stream -");
    }
    const bool framed = realtime > 0.0 || stream || frame_hz > 0.0;
    if (framed && frame_hz <= 0.0) frame_hz = 100.0;
    mslv::Simulation sim(mission);
    std::vector<mslv::OutputFile> outputs;
    if (!traj_path.empty())
      outputs.push_back({"-o/--output", traj_path, [&](std::ostream& o) { mslv::write_trajectory_csv(o, sim.trajectory()); }});
    if (!events_path.empty())
      outputs.push_back({"--events", events_path, [&](std::ostream& o) { mslv::write_events_csv(o, sim.event_table()); }});
    if (!summary_path.empty())
      outputs.push_back({"--summary", summary_path,
                         [&](std::ostream& o) { mslv::write_summary_json(o, sim.summary(), mission); }});
    mslv::check_outputs(outputs, mission.input_files);  // before the run, not after it
    mslv::PacerStats paced;
    if (framed) paced = fly_frames(sim, 1.0 / frame_hz, realtime, stream.get());
    else sim.run();
    const mslv::Summary s = sim.summary();
    mslv::write_outputs(outputs, mission.input_files);
    const bool stdout_taken = stream && stream->to_stdout();
    if (summary_only) {
      if (summary_path.empty() && !stdout_taken) mslv::write_summary_json(std::cout, s, mission);
    } else if (traj_path.empty() && !stdout_taken) {
      mslv::write_trajectory_csv(std::cout, sim.trajectory());
    }
    if (realtime > 0.0 && !quiet) {
      std::fprintf(stderr,
                   "mslv-run: paced at %g x real time: %ld frames at %g Hz, %ld overrun(s) (worst %.3f ms late), "
                   "work %.1f us mean, %.1f us worst per frame\n",
                   realtime, paced.frames, frame_hz, paced.overruns, 1e3 * paced.max_lateness_s,
                   1e6 * paced.mean_work_s(), 1e6 * paced.max_work_s);
    }
    if (!quiet) {
      for (const std::string& w : s.warnings) std::fprintf(stderr, "mslv-run: warning: %s\n", w.c_str());
      std::fprintf(stderr, "mslv-run: %s: %s (t = %.3f s, %ld steps, %.2f ms CPU)\n", mission.name.c_str(),
                   s.message.c_str(), s.t_final_s, s.integrator.steps, 1e3 * s.cpu_time_s);
    }
    return kExitOk;
  } catch (const mslv::ConfigError& e) {
    std::cerr << "mslv-run: error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const mslv::IntegrationError& e) {
    std::cerr << "mslv-run: simulation failed: " << e.what() << '\n';
    return kExitSimulationFailed;
  } catch (const mslv::Error& e) {
    std::cerr << "mslv-run: error: " << e.what() << '\n';
    return kExitBadInput;
  }
}
