#pragma once
/// Trajectory and event CSV, summary JSON. Files are written to a temporary name in the same
/// folder and renamed when complete, so a failed run never leaves a file that looks finished.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/status.hpp"
#include "mslv/simulation/trajectory.hpp"

namespace mslv {

void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory);
void write_events_csv(std::ostream& out, const std::vector<EventRecord>& events);
void write_summary_json(std::ostream& out, const Summary& summary, const Mission& mission);

/// One output file of a run.
struct OutputFile {
  std::string option;                         ///< what names it in messages, e.g. "--events"
  std::string path;                           ///< as the user gave it
  std::function<void(std::ostream&)> write;   ///< writes the whole content
};

/// Writes `outputs` all or nothing. Before anything is written, two outputs naming one file or an
/// output naming one of `inputs` (the mission and its tables) is a ConfigError; a directory or a
/// missing folder is an Error.
/// Each regular-file output is written to a temporary beside it (".NAME.part-PID-N", created
/// exclusively); only when every one is complete are they renamed into place, so a failure (an
/// I/O error, an exception in a writer) leaves every target as it was and no temporary behind.
/// Devices and pipes (/dev/null, a FIFO) are written in place; a path through a symbolic link
/// (/dev/stdout redirected to a file) writes the file the link names. Errors (mslv::Error) name
/// the path as given.
void write_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs = {});

/// The checks write_outputs makes before writing (ConfigError naming the option and path), for
/// callers that want them before a long run.
void check_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs = {});

/// Removes the temporaries of every write_outputs in progress. Async-signal-safe (only unlink):
/// meant for a SIGINT/SIGTERM handler that then exits.
void remove_pending_outputs() noexcept;

/// File versions: one-output write_outputs. Throw mslv::Error on I/O failure.
void write_trajectory_csv(const std::string& path, const Trajectory& trajectory);
void write_events_csv(const std::string& path, const std::vector<EventRecord>& events);
void write_summary_json(const std::string& path, const Summary& summary, const Mission& mission);

}  // namespace mslv
