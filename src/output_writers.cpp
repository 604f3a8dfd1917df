#include "mslv/io/output_writers.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include <unistd.h>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"

namespace mslv {
namespace {

/// Shortest text that reads back to the same double.
std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string json_number(double v) { return std::isfinite(v) ? number(v) : "null"; }

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          out += b;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void atomic_write(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  // Only regular files are replaced by rename; a device, pipe or socket (/dev/null, /dev/stdout,
  // a FIFO) is written in place, never renamed over.
  std::error_code stat_error;
  const fs::file_status st = fs::status(target, stat_error);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    if (fs::is_directory(st)) throw Error("cannot write " + path + ": it is a directory");
    std::ofstream out(target, std::ios::binary);
    if (!out) throw Error("cannot write " + path + ": " + std::strerror(errno));
    writer(out);
    out.flush();
    if (!out) throw Error("error while writing " + path);
    return;
  }
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".part-" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write " + tmp.string() + ": " + std::strerror(errno));
    try {
      writer(out);
      out.flush();
    } catch (...) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw;
    }
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error("error while writing " + tmp.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error("cannot rename " + tmp.string() + " to " + path + ": " + ec.message());
  }
}

}  // namespace

void write_trajectory_csv(std::ostream& out, const Trajectory& tr) {
  const auto& names = tr.names();
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i];
  out << '\n';
  const auto& cols = tr.columns();
  std::string line;  // one row formatted in place, written at once
  char cell[32];
  for (std::size_t r = 0; r < tr.rows(); ++r) {
    line.clear();
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (c) line += ',';
      const double v = cols[c][r];
      if (std::isfinite(v)) line.append(cell, std::to_chars(cell, cell + sizeof cell, v).ptr);
      else line += number(v);
    }
    line += '\n';
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

void write_events_csv(std::ostream& out, const std::vector<EventRecord>& events) {
  out << "index,name,trigger,t_s,phase_before,phase_after,stage_before,stage_after,alt_m,speed_m_s,"
         "gamma_deg,downrange_m,mass_before_kg,mass_after_kg,alpha_before_deg,alpha_after_deg,"
         "gamma_rate_before_deg_s,gamma_rate_after_deg_s,thrust_before_N,thrust_after_N\n";
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventRecord& e = events[i];
    out << i + 1 << ',' << csv_text(e.name) << ',' << e.trigger << ',' << number(e.t_s) << ','
        << csv_text(e.phase_before) << ',' << csv_text(e.phase_after) << ',' << e.stage_before << ','
        << e.stage_after << ',' << number(e.alt_m) << ',' << number(e.speed_mps) << ','
        << number(e.gamma_rad * kRadToDeg) << ',' << number(e.downrange_m) << ',' << number(e.mass_before_kg)
        << ',' << number(e.mass_after_kg) << ',' << number(e.alpha_before_rad * kRadToDeg) << ','
        << number(e.alpha_after_rad * kRadToDeg) << ',' << number(e.gamma_rate_before_radps * kRadToDeg) << ','
        << number(e.gamma_rate_after_radps * kRadToDeg) << ',' << number(e.thrust_before_N) << ','
        << number(e.thrust_after_N) << '\n';
  }
}

void write_summary_json(std::ostream& o, const Summary& s, const Mission& m) {
  const auto& ob = s.orbit;
  auto ext = [&](const Extremum& e) {
    return "{\"value\": " + json_number(e.value) + ", \"t_s\": " + json_number(e.t_s) +
           ", \"alt_m\": " + json_number(e.alt_m) + "}";
  };
  o << "{\n";
  o << "  \"mission\": " << json_string(m.name) << ",\n";
  o << "  \"status\": " << json_string(status_name(s.status)) << ",\n";
  o << "  \"message\": " << json_string(s.message) << ",\n";
  o << "  \"t_final_s\": " << json_number(s.t_final_s) << ",\n";
  o << "  \"final_phase\": " << json_string(s.final_phase) << ",\n";
  o << "  \"final_state\": {\"alt_m\": " << json_number(s.alt_m) << ", \"lat_deg\": " << json_number(s.lat_rad * kRadToDeg)
    << ", \"lon_deg\": " << json_number(wrap_longitude_deg(s.lon_rad)) << ", \"speed_m_s\": " << json_number(s.speed_mps)
    << ", \"inertial_speed_m_s\": " << json_number(s.inertial_speed_mps) << ", \"gamma_deg\": "
    << json_number(s.gamma_rad * kRadToDeg) << ", \"chi_deg\": " << json_number(wrap_heading_deg(s.chi_rad))
    << ", \"mass_kg\": " << json_number(s.mass_kg) << ", \"downrange_m\": " << json_number(s.downrange_m) << "},\n";
  o << "  \"orbit\": {\"semi_major_axis_m\": " << json_number(ob.semi_major_axis_m) << ", \"eccentricity\": "
    << json_number(ob.eccentricity) << ", \"inclination_deg\": " << json_number(ob.inclination_rad * kRadToDeg)
    << ", \"raan_deg\": " << json_number(ob.raan_rad * kRadToDeg) << ", \"arg_perigee_deg\": "
    << json_number(ob.arg_perigee_rad * kRadToDeg) << ", \"true_anomaly_deg\": "
    << json_number(ob.true_anomaly_rad * kRadToDeg) << ", \"perigee_alt_m\": " << json_number(s.perigee_alt_m)
    << ", \"apogee_alt_m\": " << json_number(s.apogee_alt_m) << "},\n";
  const auto& l = s.losses;
  o << "  \"delta_v_budget\": {\"ideal_m_s\": " << json_number(l.ideal_mps) << ", \"gravity_loss_m_s\": "
    << json_number(l.gravity_mps) << ", \"drag_loss_m_s\": " << json_number(l.drag_mps)
    << ", \"steering_loss_m_s\": " << json_number(l.steering_mps) << ", \"back_pressure_loss_m_s\": "
    << json_number(l.back_pressure_mps) << ", \"frame_terms_m_s\": " << json_number(l.frame_mps)
    << ", \"relative_speed_gain_m_s\": " << json_number(l.relative_speed_gain_mps)
    << ", \"inertial_speed_gain_m_s\": " << json_number(l.inertial_speed_gain_mps)
    << ", \"residual_m_s\": " << json_number(l.residual_mps()) << "},\n";
  o << "  \"max_q_Pa\": " << ext(s.max_q_Pa) << ",\n";
  o << "  \"max_axial_accel_g\": " << ext(s.max_axial_accel_g) << ",\n";
  o << "  \"max_heat_flux_W_m2\": " << ext(s.max_heat_flux_Wpm2) << ",\n";
  o << "  \"alpha_limit\": {\"first_t_s\": " << (s.first_alpha_limited_t_s < 0 ? "null" : json_number(s.first_alpha_limited_t_s))
    << ", \"rows\": " << s.alpha_limited_rows << "},\n";
  const auto& st = s.integrator;
  o << "  \"integrator\": {\"method\": " << json_string(m.integrator.method == IntegratorSettings::Method::kBdf ? "bdf" : "adams")
    << ", \"rtol\": " << json_number(m.integrator.rtol) << ", \"steps\": " << st.steps
    << ", \"rhs_evaluations\": " << st.rhs_evaluations << ", \"root_evaluations\": " << st.root_evaluations
    << ", \"error_test_failures\": " << st.error_test_failures << ", \"nonlinear_failures\": " << st.nonlinear_failures
    << ", \"reinitialisations\": " << st.reinitialisations << ", \"cpu_time_s\": " << json_number(s.cpu_time_s) << "}\n";
  o << "}\n";
}

void write_trajectory_csv(const std::string& path, const Trajectory& t) {
  atomic_write(path, [&](std::ostream& o) { write_trajectory_csv(o, t); });
}
void write_events_csv(const std::string& path, const std::vector<EventRecord>& e) {
  atomic_write(path, [&](std::ostream& o) { write_events_csv(o, e); });
}
void write_summary_json(const std::string& path, const Summary& s, const Mission& m) {
  atomic_write(path, [&](std::ostream& o) { write_summary_json(o, s, m); });
}

}  // namespace mslv
