// The C interface (include/mslv/mslv_c.h): handles over Simulation, exceptions turned into
// result codes and a per-thread message.
#include "mslv/mslv_c.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "mslv/core/errors.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/io/output_writers.hpp"
#include "mslv/simulation/simulation.hpp"
#include "mslv/version.hpp"

struct mslv_sim {
  mslv::Simulation sim;
};
struct mslv_snapshot {
  mslv::Snapshot snapshot;
};

namespace {

static_assert(MSLV_RUNNING == static_cast<int>(mslv::Status::kRunning) &&
                  MSLV_ORBIT == static_cast<int>(mslv::Status::kOrbit) &&
                  MSLV_SUBORBITAL == static_cast<int>(mslv::Status::kSuborbital) &&
                  MSLV_IMPACT == static_cast<int>(mslv::Status::kImpact) &&
                  MSLV_STALLED == static_cast<int>(mslv::Status::kStalled) &&
                  MSLV_TIME_LIMIT == static_cast<int>(mslv::Status::kTimeLimit) &&
                  MSLV_NO_LIFTOFF == static_cast<int>(mslv::Status::kNoLiftoff),
              "mslv_flight_status must number the endings as mslv::Status does");

/// The calling thread's last error, in a fixed buffer: recording it cannot throw.
thread_local char last_error[1024] = "";

mslv_result fail(mslv_result r, const char* message) noexcept {
  std::snprintf(last_error, sizeof last_error, "%s", message);
  return r;
}

/// Runs `f`, turning every exception into a result code and the thread's message.
template <class F>
mslv_result guarded(F&& f) noexcept {
  try {
    f();
    return MSLV_OK;
  } catch (const mslv::ConfigError& e) {
    return fail(MSLV_ERROR_CONFIG, e.what());
  } catch (const mslv::IntegrationError& e) {
    return fail(MSLV_ERROR_INTEGRATION, e.what());
  } catch (const mslv::Error& e) {  // the loader's and the writers' file errors
    return fail(MSLV_ERROR_IO, e.what());
  } catch (const std::bad_alloc&) {
    return fail(MSLV_ERROR_INTERNAL, "out of memory");
  } catch (const std::exception& e) {
    return fail(MSLV_ERROR_INTERNAL, e.what());
  } catch (...) {
    return fail(MSLV_ERROR_INTERNAL, "unknown exception");
  }
}

mslv_result null_argument(const char* function, const char* what) noexcept {
  std::snprintf(last_error, sizeof last_error, "%s: %s is NULL", function, what);
  return MSLV_ERROR_ARGUMENT;
}

void copy3(const Eigen::Vector3d& v, double* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}
void copy4(const Eigen::Quaterniond& q, double* out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

mslv_result set_command(mslv_sim* sim, const mslv::SampledCommand& c, const char* function) {
  if (!sim) return null_argument(function, "sim");
  return guarded([&] { sim->sim.set_command(c); });
}

}  // namespace

extern "C" {

const char* mslv_version(void) { return mslv::library_version(); }
int mslv_c_abi_version(void) { return MSLV_C_ABI_VERSION; }
const char* mslv_last_error(void) { return last_error; }

const char* mslv_result_name(mslv_result r) {
  switch (r) {
    case MSLV_OK: return "ok";
    case MSLV_ERROR_CONFIG: return "config error";
    case MSLV_ERROR_INTEGRATION: return "integration error";
    case MSLV_ERROR_IO: return "i/o error";
    case MSLV_ERROR_ARGUMENT: return "bad argument";
    case MSLV_ERROR_INTERNAL: return "internal error";
  }
  return "unknown result";
}

const char* mslv_flight_status_name(mslv_flight_status s) {
  if (static_cast<int>(s) < MSLV_RUNNING || static_cast<int>(s) > MSLV_NO_LIFTOFF) return "invalid (no flight)";
  return mslv::status_name(static_cast<mslv::Status>(s));
}

mslv_result mslv_create_from_file(const char* path, mslv_sim** out) {
  if (!out) return null_argument("mslv_create_from_file", "out");
  *out = nullptr;
  if (!path) return null_argument("mslv_create_from_file", "path");
  return guarded([&] { *out = new mslv_sim{mslv::Simulation(mslv::load_mission(path))}; });
}

mslv_result mslv_create_from_string(const char* toml, const char* base_dir, const char* name, mslv_sim** out) {
  if (!out) return null_argument("mslv_create_from_string", "out");
  *out = nullptr;
  if (!toml) return null_argument("mslv_create_from_string", "toml");
  return guarded([&] {
    const mslv::Mission m = mslv::load_mission_string(toml, base_dir ? base_dir : ".", name ? name : "<string>");
    *out = new mslv_sim{mslv::Simulation(m)};
  });
}

void mslv_destroy(mslv_sim* sim) { delete sim; }

mslv_result mslv_set_command_angles(mslv_sim* sim, double alpha_rad, double beta_rad, double throttle) {
  mslv::SampledCommand c;
  c.kind = mslv::SampledCommand::Kind::kAngles;
  c.alpha_rad = alpha_rad;
  c.beta_rad = beta_rad;
  c.throttle = throttle;
  return set_command(sim, c, "mslv_set_command_angles");
}

mslv_result mslv_set_command_attitude(mslv_sim* sim, double pitch_rad, double yaw_rad, double throttle) {
  mslv::SampledCommand c;
  c.kind = mslv::SampledCommand::Kind::kAttitude;
  c.pitch_rad = pitch_rad;
  c.yaw_rad = yaw_rad;
  c.throttle = throttle;
  return set_command(sim, c, "mslv_set_command_attitude");
}

mslv_result mslv_advance_to(mslv_sim* sim, double t_s, mslv_flight_status* status) {
  if (!sim) return null_argument("mslv_advance_to", "sim");
  if (std::isnan(t_s)) return fail(MSLV_ERROR_ARGUMENT, "mslv_advance_to: t_s is NaN");
  const mslv_result r = guarded([&] { sim->sim.advance_to(t_s); });
  if (status) *status = static_cast<mslv_flight_status>(sim->sim.status());
  return r;
}

mslv_result mslv_run(mslv_sim* sim, mslv_flight_status* status) {
  if (!sim) return null_argument("mslv_run", "sim");
  const mslv_result r = guarded([&] { sim->sim.run(); });
  if (status) *status = static_cast<mslv_flight_status>(sim->sim.status());
  return r;
}

double mslv_time_s(const mslv_sim* sim) { return sim ? sim->sim.time_s() : std::nan(""); }
mslv_flight_status mslv_status(const mslv_sim* sim) {
  return sim ? static_cast<mslv_flight_status>(sim->sim.status()) : MSLV_STATUS_INVALID;
}
const char* mslv_phase_name(const mslv_sim* sim) { return sim ? sim->sim.phase_name().c_str() : ""; }

mslv_result mslv_navigation_state(const mslv_sim* sim, mslv_navigation* out) {
  if (!sim) return null_argument("mslv_navigation_state", "sim");
  if (!out) return null_argument("mslv_navigation_state", "out");
  return guarded([&] {
    const mslv::FlightConditions fc = sim->sim.flight_conditions();
    const mslv::NavigationState n = mslv::navigation_state(fc, sim->sim.mission().earth.rotation_radps);
    mslv_navigation v{};
    v.t_s = n.t_s;
    v.lat_rad = n.lat_rad;
    v.lon_rad = n.lon_rad;
    v.alt_m = n.alt_m;
    copy3(n.r_eci_m, v.r_eci_m);
    copy3(n.v_eci_mps, v.v_eci_mps);
    copy3(n.r_ecef_m, v.r_ecef_m);
    copy3(n.v_ecef_mps, v.v_ecef_mps);
    copy3(n.v_ned_mps, v.v_ned_mps);
    copy4(n.q_ned_from_body, v.q_ned_from_body);
    copy4(n.q_eci_from_body, v.q_eci_from_body);
    v.roll_rad = n.roll_rad;
    v.pitch_rad = n.pitch_rad;
    v.yaw_rad = n.yaw_rad;
    copy3(n.specific_force_body_mps2, v.specific_force_body_mps2);
    v.mass_kg = fc.x.mass_kg;
    v.speed_mps = fc.x.speed_mps;
    v.airspeed_mps = fc.air_velocity.speed_mps;
    v.mach = fc.mach;
    v.dynamic_pressure_Pa = fc.q_Pa;
    v.thrust_N = fc.thrust_N;
    v.phase_index = sim->sim.phase_index();
    v.stage_index = sim->sim.stage_index();
    *out = v;
  });
}

size_t mslv_state_size(void) { return mslv::kStateSize; }
const char* mslv_state_name(size_t i) { return i < mslv::kStateSize ? mslv::kStateNames[i] : ""; }

mslv_result mslv_state(const mslv_sim* sim, double* out, size_t n) {
  if (!sim) return null_argument("mslv_state", "sim");
  if (!out) return null_argument("mslv_state", "out");
  if (n < mslv::kStateSize) {
    std::snprintf(last_error, sizeof last_error, "mslv_state: the buffer holds %zu doubles, the state %zu", n,
                  static_cast<std::size_t>(mslv::kStateSize));
    return MSLV_ERROR_ARGUMENT;
  }
  const mslv::StateVector& x = sim->sim.state();
  for (std::size_t i = 0; i < mslv::kStateSize; ++i) out[i] = x[i];
  return MSLV_OK;
}

mslv_result mslv_get_summary(const mslv_sim* sim, mslv_summary* out) {
  if (!sim) return null_argument("mslv_get_summary", "sim");
  if (!out) return null_argument("mslv_get_summary", "out");
  return guarded([&] {
    const mslv::Summary s = sim->sim.summary();
    mslv_summary v{};
    v.status = static_cast<int>(s.status);
    v.t_final_s = s.t_final_s;
    v.alt_m = s.alt_m;
    v.speed_mps = s.speed_mps;
    v.inertial_speed_mps = s.inertial_speed_mps;
    v.mass_kg = s.mass_kg;
    v.perigee_alt_m = s.perigee_alt_m;
    v.apogee_alt_m = s.apogee_alt_m;
    v.inclination_rad = s.orbit.inclination_rad;
    v.eccentricity = s.orbit.eccentricity;
    v.max_q_Pa = s.max_q_Pa.value;
    v.max_axial_accel_g = s.max_axial_accel_g.value;
    v.steps = static_cast<double>(s.integrator.steps);
    *out = v;
  });
}

mslv_result mslv_save_state(const mslv_sim* sim, mslv_snapshot** out) {
  if (!out) return null_argument("mslv_save_state", "out");
  *out = nullptr;
  if (!sim) return null_argument("mslv_save_state", "sim");
  return guarded([&] { *out = new mslv_snapshot{sim->sim.save_state()}; });
}

mslv_result mslv_restore_state(mslv_sim* sim, const mslv_snapshot* snapshot) {
  if (!sim) return null_argument("mslv_restore_state", "sim");
  if (!snapshot) return null_argument("mslv_restore_state", "snapshot");
  return guarded([&] { sim->sim.restore_state(snapshot->snapshot); });
}

void mslv_snapshot_destroy(mslv_snapshot* snapshot) { delete snapshot; }

mslv_result mslv_write_outputs(const mslv_sim* sim, const char* trajectory_csv, const char* events_csv,
                               const char* summary_json) {
  if (!sim) return null_argument("mslv_write_outputs", "sim");
  return guarded([&] {
    const mslv::Simulation& s = sim->sim;
    std::vector<mslv::OutputFile> outputs;
    if (trajectory_csv)
      outputs.push_back({"trajectory_csv", trajectory_csv, [&](std::ostream& o) { mslv::write_trajectory_csv(o, s.trajectory()); }});
    if (events_csv)
      outputs.push_back({"events_csv", events_csv, [&](std::ostream& o) { mslv::write_events_csv(o, s.event_table()); }});
    if (summary_json)
      outputs.push_back({"summary_json", summary_json,
                         [&](std::ostream& o) { mslv::write_summary_json(o, s.summary(), s.mission()); }});
    mslv::write_outputs(outputs, s.mission().input_files);
  });
}

}  // extern "C"
