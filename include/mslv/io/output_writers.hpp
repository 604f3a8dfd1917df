#pragma once
/// Trajectory and event CSV, summary JSON. Files are written to a temporary name in the same
/// folder and renamed when complete, so a failed run never leaves a file that looks finished.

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

/// File versions: written atomically. Throw mslv::Error on I/O failure.
void write_trajectory_csv(const std::string& path, const Trajectory& trajectory);
void write_events_csv(const std::string& path, const std::vector<EventRecord>& events);
void write_summary_json(const std::string& path, const Summary& summary, const Mission& mission);

}  // namespace mslv
