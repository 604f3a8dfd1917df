#include "mslv/io/output_writers.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <streambuf>

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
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

// Temporaries of writes in progress, for remove_pending_outputs() (called from signal handlers,
// so a fixed table of C strings and atomic flags: no allocation, no locks).
constexpr std::size_t kPendingSlots = 64, kPendingPathBytes = 4096;
struct PendingSlot {
  std::atomic<bool> used{false};
  char path[kPendingPathBytes];
};
PendingSlot g_pending[kPendingSlots];
std::mutex g_pending_mutex;  // serialises claiming slots between threads (never taken in a handler)

/// A temporary file beside its target, created exclusively (O_EXCL, never through a link planted
/// under its name) and removed unless renamed into place.
class Temporary {
 public:
  /// `given` names the output in messages.
  Temporary(const std::filesystem::path& target, const std::string& given) {
    for (int attempt = 0;; ++attempt) {
      path_ = target.parent_path() / ("." + target.filename().string() + ".part-" + std::to_string(::getpid()) + "-" +
                                      std::to_string(counter_++));
      claim_slot();  // before the file exists, so that a signal handler can always remove it
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (fd_ >= 0) return;
      const int err = errno;
      release();
      if (err != EEXIST || attempt == 100) throw Error("cannot write " + given + ": " + std::strerror(err));
    }
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  ~Temporary() {
    if (fd_ >= 0) ::close(fd_);
    if (!renamed_) ::unlink(path_.c_str());
    release();
  }
  int fd() const { return fd_; }
  /// Closes the file and renames it onto `target`; false (with `error`) on failure.
  bool rename_to(const std::filesystem::path& target, std::error_code& error) {
    if (::close(fd_) != 0) {
      fd_ = -1;
      error = std::error_code(errno, std::generic_category());
      return false;
    }
    fd_ = -1;
    std::filesystem::rename(path_, target, error);
    if (error) return false;
    renamed_ = true;
    release();
    return true;
  }

 private:
  void claim_slot() {
    const std::string s = path_.string();
    if (s.size() >= kPendingPathBytes) return;  // not tracked by the handler; still removed normally
    std::lock_guard<std::mutex> lock(g_pending_mutex);
    for (std::size_t i = 0; i < kPendingSlots; ++i) {
      if (g_pending[i].used.load(std::memory_order_acquire)) continue;
      std::memcpy(g_pending[i].path, s.c_str(), s.size() + 1);
      g_pending[i].used.store(true, std::memory_order_release);
      slot_ = static_cast<int>(i);
      break;
    }
  }
  void release() {
    if (slot_ >= 0) g_pending[slot_].used.store(false, std::memory_order_release);
    slot_ = -1;
  }
  static inline std::atomic<unsigned> counter_{0};
  std::filesystem::path path_;
  int fd_ = -1;
  int slot_ = -1;
  bool renamed_ = false;
};

/// An output stream buffer over a file descriptor (the temporary's), buffered in 64 KiB.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
  ~DescriptorBuffer() override { drain(); }
  int error() const { return error_; }  ///< errno of the first failed write, 0 if none

 protected:
  int overflow(int c) override {
    if (drain() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain(); }

 private:
  int drain() {
    for (const char* p = pbase(); p < pptr();) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0) {
        if (errno == EINTR) continue;
        if (error_ == 0) error_ = errno;
        setp(buf_, buf_ + sizeof buf_);
        return -1;
      }
      p += n;
    }
    setp(buf_, buf_ + sizeof buf_);
    return 0;
  }
  int fd_;
  int error_ = 0;
  char buf_[1 << 16];
};

/// Whether two paths name one file (the same spelling after resolving links and dots, or the same
/// existing file under two names).
bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec1, ec2;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a), ec1), cb = fs::weakly_canonical(fs::absolute(b), ec2);
  if (!ec1 && !ec2 && ca == cb) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

void write_trajectory_csv(std::ostream& out, const Trajectory& tr) {
  const auto& names = tr.names();
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i];
  out << '\n';
  const auto& cols = tr.columns();
  // One row formatted in place, written at once. A cell takes at most 25 characters with its comma
  // (the shortest form of a double is at most 24, e.g. -2.2250738585072014e-308; "-inf" 4), so
  // 32 per cell always leaves std::to_chars room: it cannot fail here.
  std::vector<char> line(32 * cols.size() + 32);
  char* const end = line.data() + line.size();
  for (std::size_t r = 0; r < tr.rows(); ++r) {
    char* p = line.data();
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (c) *p++ = ',';
      const double v = cols[c][r];
      if (std::isfinite(v)) {
        p = std::to_chars(p, end, v).ptr;
      } else {
        const std::string text = number(v);
        p = std::copy(text.begin(), text.end(), p);
      }
    }
    *p++ = '\n';
    out.write(line.data(), static_cast<std::streamsize>(p - line.data()));
  }
}

void write_events_csv(std::ostream& out, const std::vector<EventRecord>& events) {
  out << "index,name,trigger,t_s,phase_before,phase_after,stage_before,stage_after,alt_m,speed_m_s,"
         "gamma_deg,downrange_m,mass_before_kg,mass_after_kg,alpha_before_deg,alpha_after_deg,"
         "gamma_rate_before_deg_s,gamma_rate_after_deg_s,thrust_before_N,thrust_after_N,lat_deg,lon_deg\n";
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventRecord& e = events[i];
    out << i + 1 << ',' << csv_text(e.name) << ',' << e.trigger << ',' << number(e.t_s) << ','
        << csv_text(e.phase_before) << ',' << csv_text(e.phase_after) << ',' << e.stage_before << ','
        << e.stage_after << ',' << number(e.alt_m) << ',' << number(e.speed_mps) << ','
        << number(e.gamma_rad * kRadToDeg) << ',' << number(e.downrange_m) << ',' << number(e.mass_before_kg)
        << ',' << number(e.mass_after_kg) << ',' << number(e.alpha_before_rad * kRadToDeg) << ','
        << number(e.alpha_after_rad * kRadToDeg) << ',' << number(e.gamma_rate_before_radps * kRadToDeg) << ','
        << number(e.gamma_rate_after_radps * kRadToDeg) << ',' << number(e.thrust_before_N) << ','
        << number(e.thrust_after_N) << ',' << number(e.lat_rad * kRadToDeg) << ','
        << number(wrap_longitude_deg(e.lon_rad)) << '\n';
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
    << ", \"apogee_alt_m\": " << json_number(s.apogee_alt_m) << ", \"raan_of_date_deg\": "
    << json_number(s.raan_of_date_rad * kRadToDeg) << ", \"ltan_h\": " << json_number(s.ltan_h) << "},\n";
  o << "  \"epoch_utc\": " << (s.epoch_utc.empty() ? std::string("null") : json_string(s.epoch_utc)) << ",\n";
  const auto& l = s.losses;
  o << "  \"delta_v_budget\": {\"ideal_m_s\": " << json_number(l.ideal_mps) << ", \"gravity_loss_m_s\": "
    << json_number(l.gravity_mps) << ", \"gravity_loss_burn_m_s\": " << json_number(l.gravity_mps - l.gravity_coast_mps)
    << ", \"gravity_loss_coast_m_s\": " << json_number(l.gravity_coast_mps) << ", \"drag_loss_m_s\": "
    << json_number(l.drag_mps)
    << ", \"steering_loss_m_s\": " << json_number(l.steering_mps) << ", \"back_pressure_loss_m_s\": "
    << json_number(l.back_pressure_mps) << ", \"frame_terms_m_s\": " << json_number(l.frame_mps)
    << ", \"relative_speed_gain_m_s\": " << json_number(l.relative_speed_gain_mps)
    << ", \"inertial_speed_gain_m_s\": " << json_number(l.inertial_speed_gain_mps)
    << ", \"residual_m_s\": " << json_number(l.residual_mps()) << "},\n";
  o << "  \"max_q_Pa\": " << ext(s.max_q_Pa) << ",\n";
  o << "  \"max_axial_accel_g\": " << ext(s.max_axial_accel_g) << ",\n";
  o << "  \"max_heat_flux_W_m2\": " << ext(s.max_heat_flux_Wpm2) << ",\n";
  o << "  \"max_stagnation_heat_flux_W_m2\": " << ext(s.max_stagnation_heat_flux_Wpm2) << ",\n";
  o << "  \"alpha_limit\": {\"first_t_s\": " << (s.first_alpha_limited_t_s < 0 ? "null" : json_number(s.first_alpha_limited_t_s))
    << ", \"rows\": " << s.alpha_limited_rows << ", \"time_s\": " << json_number(s.alpha_limited_s) << "},\n";
  o << "  \"warnings\": [";
  for (std::size_t i = 0; i < s.warnings.size(); ++i) o << (i ? ", " : "") << json_string(s.warnings[i]);
  o << "],\n";
  o << "  \"drops\": [";
  for (std::size_t i = 0; i < s.drops.size(); ++i) {
    const DropImpact& d = s.drops[i];
    o << (i ? ",\n" : "\n") << "    {\"name\": " << json_string(d.name) << ", \"kind\": " << json_string(d.kind)
      << ", \"separation\": {\"t_s\": " << json_number(d.separation_t_s) << ", \"alt_m\": "
      << json_number(d.separation_alt_m) << ", \"lat_deg\": " << json_number(d.separation_lat_rad * kRadToDeg)
      << ", \"lon_deg\": " << json_number(wrap_longitude_deg(d.separation_lon_rad)) << ", \"speed_m_s\": "
      << json_number(d.separation_speed_mps) << ", \"gamma_deg\": " << json_number(d.separation_gamma_rad * kRadToDeg)
      << ", \"chi_deg\": " << json_number(wrap_heading_deg(d.separation_chi_rad)) << "}, \"mass_kg\": " << json_number(d.mass_kg) << ", \"area_m2\": "
      << json_number(d.area_m2) << ", \"cd\": " << json_number(d.cd) << ", \"impacted\": "
      << (d.impacted ? "true" : "false") << ", \"message\": " << json_string(d.message) << ", \"t_s\": "
      << json_number(d.t_s) << ", \"lat_deg\": " << json_number(d.lat_rad * kRadToDeg) << ", \"lon_deg\": "
      << json_number(d.impacted ? wrap_longitude_deg(d.lon_rad) : d.lon_rad) << ", \"speed_m_s\": "
      << json_number(d.speed_mps) << ", \"gamma_deg\": " << json_number(d.gamma_rad * kRadToDeg)
      << ", \"range_m\": " << json_number(d.range_m) << "}";
  }
  o << (s.drops.empty() ? "],\n" : "\n  ],\n");
  const auto& st = s.integrator;
  o << "  \"integrator\": {\"method\": " << json_string(m.integrator.method == IntegratorSettings::Method::kBdf ? "bdf" : "adams")
    << ", \"rtol\": " << json_number(m.integrator.rtol) << ", \"steps\": " << st.steps
    << ", \"rhs_evaluations\": " << st.rhs_evaluations << ", \"root_evaluations\": " << st.root_evaluations
    << ", \"error_test_failures\": " << st.error_test_failures << ", \"nonlinear_failures\": " << st.nonlinear_failures
    << ", \"reinitialisations\": " << st.reinitialisations << ", \"cpu_time_s\": " << json_number(s.cpu_time_s) << "}\n";
  o << "}\n";
}

void check_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputFile& o = outputs[i];
    if (o.path.empty()) throw Error(o.option + ": empty output path");
    std::error_code ec;
    const fs::file_status st = fs::status(o.path, ec);
    if (fs::is_directory(st)) throw Error("cannot write " + o.path + ": it is a directory");
    if (fs::exists(st) && !fs::is_regular_file(st)) continue;  // a device or pipe (/dev/null): may be shared
    const fs::path folder = fs::path(o.path).parent_path();
    if (!folder.empty() && !fs::is_directory(folder, ec))
      throw Error("cannot write " + o.path + ": folder " + folder.string() + " does not exist");
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(o.path, outputs[j].path))
        throw ConfigError(o.option + " " + o.path + " names the same file as " + outputs[j].option + " " +
                          outputs[j].path + "; give each output its own file");
    for (const std::string& in : inputs)
      if (same_file(o.path, in))
        throw ConfigError(o.option + " " + o.path + " names an input of the run (" + in +
                          "); refusing to overwrite it");
  }
}

void write_outputs(const std::vector<OutputFile>& outputs, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  check_outputs(outputs, inputs);
  // Write every regular-file output to its temporary (devices and pipes in place), then rename.
  std::vector<std::unique_ptr<Temporary>> temporaries(outputs.size());
  std::vector<fs::path> targets(outputs.size());
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputFile& o = outputs[i];
    fs::path target(o.path);
    std::error_code ec;
    // Through a link (/dev/stdout redirected to a file, a user's link): write the file it names,
    // beside that file, and leave the link alone. A link to a pipe or terminal is written in place.
    if (fs::is_symlink(fs::symlink_status(target, ec))) {
      const fs::path real = fs::canonical(target, ec);
      if (!ec) target = real;
    }
    targets[i] = target;
    const fs::file_status st = fs::status(target, ec);
    if (fs::exists(st) && !fs::is_regular_file(st)) {
      errno = 0;
      std::ofstream out(target, std::ios::binary);
      if (!out) throw Error("cannot write " + o.path + (errno ? ": " + std::string(std::strerror(errno)) : std::string()));
      o.write(out);
      out.flush();
      if (!out) throw Error("error while writing " + o.path + (errno ? ": " + std::string(std::strerror(errno)) : std::string()));
      continue;
    }
    temporaries[i] = std::make_unique<Temporary>(target, o.path);
    DescriptorBuffer buf(temporaries[i]->fd());
    std::ostream out(&buf);
    o.write(out);
    out.flush();
    if (!out || buf.error() != 0)
      throw Error("error while writing " + o.path + (buf.error() ? ": " + std::string(std::strerror(buf.error())) : std::string()));
  }
  // Renaming is quick; SIGINT/SIGTERM wait until it is done so that a handler never sees half a
  // set. (A rename in the target's own folder needs no space; should one fail all the same, the
  // outputs renamed before it stay.)
  sigset_t block, previous;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &block, &previous);
  std::string failure;
  for (std::size_t i = 0; i < outputs.size() && failure.empty(); ++i) {
    std::error_code ec;
    if (temporaries[i] && !temporaries[i]->rename_to(targets[i], ec))
      failure = "cannot write " + outputs[i].path + ": " + ec.message();
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  if (!failure.empty()) throw Error(failure);
}

void remove_pending_outputs() noexcept {
  for (auto& slot : g_pending)
    if (slot.used.load(std::memory_order_acquire)) ::unlink(slot.path);
}

void write_trajectory_csv(const std::string& path, const Trajectory& t) {
  write_outputs({{"trajectory", path, [&](std::ostream& o) { write_trajectory_csv(o, t); }}});
}
void write_events_csv(const std::string& path, const std::vector<EventRecord>& e) {
  write_outputs({{"events", path, [&](std::ostream& o) { write_events_csv(o, e); }}});
}
void write_summary_json(const std::string& path, const Summary& s, const Mission& m) {
  write_outputs({{"summary", path, [&](std::ostream& o) { write_summary_json(o, s, m); }}});
}

}  // namespace mslv
