#pragma once
// mslv-run's live output (--stream): one CSV line per frame, to standard output or as a UDP
// datagram to a port on localhost, for a ground-station display or a plotting tool to follow a
// flight as it is flown. Columns: kFrameColumns (docs/testbed.md, "Real-time pacing"); over UDP
// the header is the first datagram and is repeated every 100 frames.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/simulation/simulation.hpp"

namespace mslv_cli {

inline constexpr const char* kFrameColumns =
    "t_s,phase,stage,lat_deg,lon_deg,alt_m,v_north_m_s,v_east_m_s,v_down_m_s,speed_m_s,mach,q_Pa,mass_kg,"
    "roll_deg,pitch_deg,yaw_deg,f_body_x_m_s2,f_body_y_m_s2,f_body_z_m_s2";

class FrameStream {
 public:
  /// `dest`: "-" (standard output) or "udp:PORT" (127.0.0.1). Throws mslv::ConfigError naming it.
  explicit FrameStream(const std::string& dest) {
    if (dest == "-") return;
    const std::string prefix = "udp:";
    char* end = nullptr;
    const long port = dest.rfind(prefix, 0) == 0 ? std::strtol(dest.c_str() + prefix.size(), &end, 10) : -1;
    if (port < 1 || port > 65535 || !end || *end != '\0')
      throw mslv::ConfigError("'" + dest + "': give - (standard output) or udp:PORT (1-65535, on localhost)", "",
                              "--stream");
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd_ < 0) throw mslv::Error("--stream " + dest + ": cannot open a UDP socket: " + std::strerror(errno));
    to_.sin_family = AF_INET;
    to_.sin_port = htons(static_cast<unsigned short>(port));
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    send(kFrameColumns);  // the header, as the first datagram
  }
  ~FrameStream() {
    if (fd_ >= 0) ::close(fd_);
  }
  FrameStream(const FrameStream&) = delete;
  FrameStream& operator=(const FrameStream&) = delete;

  bool to_stdout() const { return fd_ < 0; }

  /// The line of the current state of `sim`. Over UDP the header goes again every 100 frames,
  /// so that a display that attaches later learns the columns.
  void frame(const mslv::Simulation& sim) {
    if (fd_ >= 0 && ++frames_ % 100 == 0) send(kFrameColumns);
    const mslv::FlightConditions fc = sim.flight_conditions();  // once: navigation_state reads it too
    const mslv::NavigationState n = mslv::navigation_state(fc, sim.mission().earth.rotation_radps);
    constexpr double d = mslv::kRadToDeg;
    char line[640];
    std::snprintf(line, sizeof line,
                  "%.17g,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                  "%.17g,%.17g",
                  n.t_s, sim.phase_index() + 1, sim.stage_index() + 1, n.lat_rad * d, n.lon_rad * d, n.alt_m,
                  n.v_ned_mps.x(), n.v_ned_mps.y(), n.v_ned_mps.z(), fc.x.speed_mps, fc.mach, fc.q_Pa, fc.x.mass_kg,
                  n.roll_rad * d, n.pitch_rad * d, n.yaw_rad * d, n.specific_force_body_mps2.x(),
                  n.specific_force_body_mps2.y(), n.specific_force_body_mps2.z());
    send(line);
  }
  void header() {
    if (to_stdout()) send(kFrameColumns);
  }

 private:
  void send(const char* text) {
    if (fd_ < 0) {
      std::fputs(text, stdout);
      std::fputc('\n', stdout);
      std::fflush(stdout);  // a reader on a pipe sees each frame as it is flown
      return;
    }
    // A datagram nobody receives is dropped by the kernel: a display may come and go.
    [[maybe_unused]] const ssize_t n = ::sendto(fd_, text, std::strlen(text), 0, reinterpret_cast<const sockaddr*>(&to_),
                                                sizeof to_);
  }
  int fd_ = -1;
  long frames_ = 0;
  sockaddr_in to_{};
};

}  // namespace mslv_cli
