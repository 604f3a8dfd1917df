// A flight-software testbed in ~100 lines: mslv as the plant, a 100 Hz host loop, closed-loop
// guidance on the navigation state, an IMU model on the specific force. docs/testbed.md.
//
// The host takes over the last phase of the mission (the upper stage's burn from apogee to
// orbit): it commands the thrust attitude at each tick from what it measures, holding the
// flight-path angle at zero: the angle of attack that balances gravity less the centrifugal
// term with the measured thrust acceleration, plus a proportional correction (pitch = gamma +
// alpha). The
// earlier phases keep the mission's own laws. At the end it compares the orbit reached with the
// mission flown by its own continuous law, and exits 0 when the two agree.
//
//   testbed_loop MISSION.toml [--hz 100] [--quiet]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <mslv/io/mission_loader.hpp>
#include <mslv/simulation/simulation.hpp>

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

constexpr double kMu = 3.986004418e14;  // the host's own Earth model [m^3/s^2]

/// What the host's navigation extracts from the plant's state (a perfect sensor here).
struct Measured {
  double gamma_rad, chi_rad;   // flight-path angle and heading of the Earth-relative velocity
  double r_m, v_horizontal_mps;
  double accel_body_mps2[3];   // the IMU's specific force
};
Measured measure(const mslv::NavigationState& n) {
  const Eigen::Vector3d& v = n.v_ned_mps;
  Measured m{};
  m.gamma_rad = std::atan2(-v.z(), std::hypot(v.x(), v.y()));
  m.chi_rad = std::atan2(v.y(), v.x());
  m.r_m = n.r_eci_m.norm();
  // Inertial horizontal speed: what the centrifugal relief depends on.
  const Eigen::Vector3d up = n.r_eci_m / m.r_m;
  m.v_horizontal_mps = (n.v_eci_mps - n.v_eci_mps.dot(up) * up).norm();
  for (int i = 0; i < 3; ++i) m.accel_body_mps2[i] = n.specific_force_body_mps2[i];
  return m;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: testbed_loop MISSION.toml [--hz 100] [--quiet]\n");
    return 2;
  }
  double hz = 100.0;
  bool quiet = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--hz") && i + 1 < argc) hz = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--quiet")) quiet = true;
  }
  if (!(hz > 0.0 && std::isfinite(hz))) {
    std::fprintf(stderr, "testbed_loop: --hz must be a positive number\n");
    return 2;
  }
  const long print_every = std::max(1L, static_cast<long>(hz * 20.0));
  try {
    mslv::Mission mission = mslv::load_mission(argv[1]);
    const mslv::Summary reference = mslv::simulate(mission).summary();  // the mission's own law
    mission.flight.phases.back().steering = mslv::SampledSteeringConfig{};
    mission.output.drop_impacts = false;
    mslv::Simulation sim(mission);

    const double dt = 1.0 / hz, kp = 20.0, alpha_max = 20.0 * kDeg;
    const std::size_t host_phase = mission.flight.phases.size() - 1;
    double worst_frame_s = 0.0, total_frame_s = 0.0;
    long frames = 0;
    for (long k = 0; sim.status() == mslv::Status::kRunning; ++k) {
      const auto w0 = std::chrono::steady_clock::now();
      const Measured m = measure(sim.navigation());
      if (static_cast<std::size_t>(sim.phase_index()) == host_phase) {
        // Guidance: hold gamma = 0. Feed-forward: the angle whose thrust component normal to
        // the velocity carries gravity less the centrifugal term; feedback on gamma.
        const double net_gravity = kMu / (m.r_m * m.r_m) - m.v_horizontal_mps * m.v_horizontal_mps / m.r_m;
        const double thrust_accel = std::max(m.accel_body_mps2[0], 1e-3);
        const double feed_forward = std::asin(std::clamp(net_gravity * std::cos(m.gamma_rad) / thrust_accel, -1.0, 1.0));
        const double alpha = std::clamp(feed_forward - kp * m.gamma_rad, -alpha_max, alpha_max);
        mslv::SampledCommand c;
        c.kind = mslv::SampledCommand::Kind::kAttitude;
        c.pitch_rad = m.gamma_rad + alpha;
        c.yaw_rad = m.chi_rad;
        sim.set_command(c);
      }
      sim.advance_to(static_cast<double>(k + 1) * dt);
      const double frame_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      worst_frame_s = std::max(worst_frame_s, frame_s);
      total_frame_s += frame_s;
      ++frames;
      if (!quiet && k % print_every == 0) {
        const mslv::NavigationState n = sim.navigation();
        std::printf("t %7.2f s  phase %-22s alt %9.1f m  gamma %7.3f deg  IMU x %7.2f y %6.3f z %6.3f m/s^2\n",
                    n.t_s, sim.phase_name().c_str(), n.alt_m, m.gamma_rad / kDeg, m.accel_body_mps2[0],
                    m.accel_body_mps2[1], m.accel_body_mps2[2]);
      }
    }
    const mslv::Summary s = sim.summary();
    std::printf("%s: perigee %.2f km, apogee %.2f km (the mission's own law: %.2f km, %.2f km)\n",
                mslv::status_name(s.status), s.perigee_alt_m / 1e3, s.apogee_alt_m / 1e3,
                reference.perigee_alt_m / 1e3, reference.apogee_alt_m / 1e3);
    std::printf("%ld frames at %.0f Hz: %.1f us mean, %.1f us worst (wall clock, plant and host)\n", frames, hz,
                1e6 * total_frame_s / static_cast<double>(frames), 1e6 * worst_frame_s);
    // The host's law and the mission's both hold the flight-path angle at zero: on the default
    // mission the orbits agree to 0.1 km (264.33 x 418.99 km against 264.25 x 419.00 km).
    const bool ok = s.status == mslv::Status::kOrbit && std::abs(s.perigee_alt_m - reference.perigee_alt_m) < 1e3 &&
                    std::abs(s.apogee_alt_m - reference.apogee_alt_m) < 1e3;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "testbed_loop: %s\n", e.what());
    return 2;
  }
}
