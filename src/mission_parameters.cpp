// Key paths -> numeric fields of a Mission: the single resolver (DESIGN 8).
#include "mslv/simulation/mission_parameters.hpp"

#include <cmath>
#include <functional>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"
#include "suggestion.hpp"

namespace mslv {
namespace {

/// Unit of a trigger's value (from its file key), or nullptr for triggers without a value.
const char* trigger_unit(Trigger::Kind k) {
  switch (k) {
    case Trigger::Kind::kDuration:
    case Trigger::Kind::kTime: return "s";
    case Trigger::Kind::kAltitude:
    case Trigger::Kind::kApogeeAltitude:
    case Trigger::Kind::kPerigeeAltitude: return "m";
    case Trigger::Kind::kSpeed: return "m/s";
    case Trigger::Kind::kDynamicPressureBelow: return "Pa";
    case Trigger::Kind::kHeatFluxBelow: return "W/m^2";
    default: return nullptr;
  }
}

/// Calls f(path, unit, per_unit, differentiable, field) for every numeric field, in file order.
using FieldVisitor = std::function<void(const std::string&, const char*, double, bool, double&)>;

/// A dropped body's C_D and area, when the mission sets them (they do not act on the flight).
void drop_fields(const std::string& prefix, DropConfig& d, const FieldVisitor& f) {
  if (d.cd) f(prefix + "cd", "-", 1.0, false, *d.cd);
  if (d.area_m2) f(prefix + "area_m2", "m^2", 1.0, false, *d.area_m2);
}

void for_each_field(Mission& m, const FieldVisitor& f) {
  const double deg = kDegToRad;
  f("earth.radius_m", "m", 1.0, false, m.earth.radius_m);
  f("earth.mu_m3_s2", "m^3/s^2", 1.0, false, m.earth.mu_m3ps2);
  f("earth.rotation_rad_s", "rad/s", 1.0, false, m.earth.rotation_radps);
  f("earth.g0_m_s2", "m/s^2", 1.0, false, m.earth.g0_mps2);
  f("launch.latitude_deg", "deg", deg, true, m.launch.latitude_rad);
  f("launch.longitude_deg", "deg", deg, true, m.launch.longitude_rad);
  f("launch.altitude_m", "m", 1.0, true, m.launch.altitude_m);
  f("launch.azimuth_deg", "deg", deg, true, m.launch.azimuth_rad);
  f("launch.speed_m_s", "m/s", 1.0, true, m.launch.speed_mps);
  f("launch.flight_path_angle_deg", "deg", deg, true, m.launch.flight_path_angle_rad);
  if (auto* g = std::get_if<InverseSquareGravityConfig>(&m.gravity)) {
    f("gravity.g0_m_s2", "m/s^2", 1.0, false, g->g0_mps2);
    f("gravity.radius_m", "m", 1.0, false, g->radius_m);
  }
  if (auto* g = std::get_if<J2GravityConfig>(&m.gravity)) {
    f("gravity.j2", "-", 1.0, false, g->j2);
    if (g->j3 != 0.0 || g->j4 != 0.0) {  // model "zonal" (model "j2" has neither)
      f("gravity.j3", "-", 1.0, false, g->j3);
      f("gravity.j4", "-", 1.0, false, g->j4);
    }
  }
  if (m.wind.alt_m.size() == 1) {  // a constant wind
    f("wind.speed_m_s", "m/s", 1.0, false, m.wind.speed_mps[0]);
    f("wind.from_azimuth_deg", "deg", deg, false, m.wind.from_azimuth_rad[0]);
  }
  if (!m.wind.alt_m.empty()) {
    f("wind.speed_scale", "-", 1.0, false, m.wind.speed_scale);
    f("wind.direction_offset_deg", "deg", deg, false, m.wind.direction_offset_rad);
  }
  for (std::size_t i = 0; i < m.wind.gusts.size(); ++i) {
    DiscreteGust& g = m.wind.gusts[i];
    const std::string p = "wind.gust[" + std::to_string(i + 1) + "].";
    f(p + "base_alt_m", "m", 1.0, false, g.base_alt_m);
    f(p + "thickness_m", "m", 1.0, false, g.thickness_m);
    f(p + "speed_m_s", "m/s", 1.0, false, g.speed_mps);
    f(p + "from_azimuth_deg", "deg", deg, false, g.from_azimuth_rad);
  }
  if (m.wind.turbulence) {
    f("wind.turbulence.sigma_m_s", "m/s", 1.0, false, m.wind.turbulence->sigma_mps);
    f("wind.turbulence.scale_length_m", "m", 1.0, false, m.wind.turbulence->scale_length_m);
  }

  f("vehicle.payload_mass_kg", "kg", 1.0, true, m.vehicle.payload_mass_kg);
  f("vehicle.nose_radius_m", "m", 1.0, false, m.vehicle.nose_radius_m);
  for (std::size_t i = 0; i < m.vehicle.stages.size(); ++i) {
    StageConfig& s = m.vehicle.stages[i];
    const std::string p = "vehicle.stage[" + std::to_string(i + 1) + "].";
    f(p + "inert_mass_kg", "kg", 1.0, true, s.inert_mass_kg);
    f(p + "propellant_mass_kg", "kg", 1.0, true, s.propellant_mass_kg);
    f(p + "isp_vac_s", "s", 1.0, true, s.isp_vac_s);
    if (double* t = s.thrust_vac_N.constant_value()) f(p + "thrust_vac_N", "N", 1.0, true, *t);
    f(p + "nozzle_exit_area_m2", "m^2", 1.0, true, s.nozzle_exit_area_m2);
    f(p + "nozzle_area_factor", "-", 1.0, true, s.exit_area_factor);
    f(p + "thrust_scale", "-", 1.0, false, s.thrust_scale);
    f(p + "burn_time_scale", "-", 1.0, false, s.burn_time_scale);
    f(p + "aero.cd_scale", "-", 1.0, false, s.aerodynamics.cd_scale);
    f(p + "reference_area_m2", "m^2", 1.0, true, s.reference_area_m2);
    if (auto* c = std::get_if<ConstantDragConfig>(&s.aerodynamics.drag)) f(p + "aero.cd", "-", 1.0, false, c->cd);
    drop_fields(p + "drop.", s.drop, f);
  }
  for (std::size_t i = 0; i < m.vehicle.jettison_items.size(); ++i) {
    const std::string p = "vehicle.jettison[" + std::to_string(i + 1) + "].";
    f(p + "mass_kg", "kg", 1.0, true, m.vehicle.jettison_items[i].mass_kg);
    drop_fields(p + "drop.", m.vehicle.jettison_items[i].drop, f);
  }

  f("flight.max_time_s", "s", 1.0, false, m.flight.max_time_s);
  f("flight.impact_altitude_m", "m", 1.0, false, m.flight.impact_altitude_m);
  f("flight.min_perigee_altitude_m", "m", 1.0, false, m.flight.min_perigee_altitude_m);
  auto trigger = [&](const std::string& prefix, Trigger& t) {
    if (const char* unit = trigger_unit(t.kind)) f(prefix + trigger_name(t.kind), unit, 1.0, true, t.value);
  };
  for (std::size_t i = 0; i < m.flight.phases.size(); ++i) {
    PhaseConfig& ph = m.flight.phases[i];
    const std::string p = "flight.phase[" + std::to_string(i + 1) + "].";
    f(p + "pitch_kick_deg", "deg", deg, true, ph.pitch_kick_rad);
    f(p + "max_thrust_accel_g", "g", 1.0, false, ph.max_thrust_accel_g);
    const std::string st = p + "steering.";
    if (auto* g = std::get_if<GammaProgramConfig>(&ph.steering)) {
      f(st + "mu1", "-", 1.0, true, g->mu1);
      f(st + "mu2", "-", 1.0, true, g->mu2);
      if (g->gamma_start_rad) f(st + "gamma_start_deg", "deg", deg, true, *g->gamma_start_rad);
      f(st + "gamma_end_deg", "deg", deg, true, g->gamma_end_rad);
      f(st + "alpha_max_deg", "deg", deg, true, g->alpha_max_rad);
      f(st + "tracking_time_s", "s", 1.0, true, g->tracking_time_s);
    } else if (auto* l = std::get_if<LinearTangentConfig>(&ph.steering)) {
      f(st + "pitch_start_deg", "deg", deg, true, l->pitch_start_rad);
      f(st + "a_per_s", "1/s", 1.0, true, l->a_per_s);
      f(st + "b_per_s", "1/s", 1.0, true, l->b_per_s);
    } else if (auto* a = std::get_if<AlphaProgramConfig>(&ph.steering)) {
      f(st + "alpha_m_deg", "deg", deg, true, a->alpha_m_rad);
      f(st + "a_per_s", "1/s", 1.0, true, a->a_ps);
      if (a->t1_s) f(st + "t1_s", "s", 1.0, true, *a->t1_s);
    }
    for (Trigger& t : ph.end) trigger(p + "end.", t);
  }
  for (std::size_t j = 0; j < m.flight.jettison_events.size(); ++j)
    trigger("flight.jettison[" + std::to_string(j + 1) + "].when.", m.flight.jettison_events[j].when);

  f("integrator.rtol", "-", 1.0, false, m.integrator.rtol);
  f("integrator.drop_rtol", "-", 1.0, false, m.integrator.drop_rtol);
  f("integrator.atol_scale", "-", 1.0, false, m.integrator.atol_scale);
  f("integrator.max_step_s", "s", 1.0, false, m.integrator.max_step_s);
  f("output.dt_s", "s", 1.0, false, m.output.dt_s);
}

/// The field at `path`, or nullptr.
double* locate(Mission& m, const std::string& path, MissionParameter* info) {
  double* found = nullptr;
  for_each_field(m, [&](const std::string& p, const char* unit, double per_unit, bool diff, double& field) {
    if (found || p != path) return;
    found = &field;
    if (info) *info = {p, unit, field / per_unit, per_unit, diff, &field};
  });
  return found;
}

[[noreturn]] void unknown_path(const Mission& m, const std::string& path) {
  std::vector<std::string> paths;
  for (const auto& p : mission_parameters(m)) paths.push_back(p.path);
  std::string hint = detail::suggest(path, paths);
  if (hint.empty())  // a path cut short: "vehicle.payload" for "vehicle.payload_mass_kg"
    for (const auto& p : paths)
      if (p.size() > path.size() && p.compare(0, path.size(), path) == 0) {
        hint = "; did you mean '" + p + "'?";
        break;
      }
  if (hint.empty()) {  // same leading sections: list the fields there
    const std::size_t dot = path.rfind('.');
    const std::string head = dot == std::string::npos ? std::string() : path.substr(0, dot + 1);
    std::string here;
    for (const auto& p : paths)
      if (!head.empty() && p.compare(0, head.size(), head) == 0) here += (here.empty() ? "" : ", ") + p.substr(head.size());
    if (!here.empty()) hint = " (numeric fields under " + head.substr(0, head.size() - 1) + ": " + here + ")";
  }
  throw ConfigError("not a numeric mission field" + hint, m.source_file, path);
}

}  // namespace

std::vector<MissionParameter> mission_parameters(const Mission& mission) {
  std::vector<MissionParameter> out;
  // Read-only walk: the visitor never writes through the references it is given.
  for_each_field(const_cast<Mission&>(mission),
                 [&](const std::string& p, const char* unit, double per_unit, bool diff, double& field) {
                   out.push_back({p, unit, field / per_unit, per_unit, diff, &field});
                 });
  return out;
}

MissionParameter find_parameter(const Mission& mission, const std::string& path) {
  MissionParameter info;
  if (!locate(const_cast<Mission&>(mission), path, &info)) unknown_path(mission, path);
  return info;
}

double get_parameter(const Mission& mission, const std::string& path) { return find_parameter(mission, path).value; }

void set_parameter(Mission& mission, const std::string& path, double value) {
  MissionParameter info;
  double* field = locate(mission, path, &info);
  if (!field) unknown_path(mission, path);
  if (!std::isfinite(value))
    throw ConfigError("invalid value " + std::to_string(value) + ": must be a finite number", mission.source_file, path);
  *field = value * info.per_unit;
}

void set_parameters(Mission& mission, const std::vector<std::string>& paths, const double* values) {
  std::vector<char> done(paths.size(), 0);
  for (std::size_t k = 0; k < paths.size(); ++k)
    if (!std::isfinite(values[k]))
      throw ConfigError("invalid value " + std::to_string(values[k]) + ": must be a finite number", mission.source_file,
                        paths[k]);
  for_each_field(mission, [&](const std::string& p, const char*, double per_unit, bool, double& field) {
    for (std::size_t k = 0; k < paths.size(); ++k)
      if (!done[k] && p == paths[k]) {
        field = values[k] * per_unit;
        done[k] = 1;
      }
  });
  for (std::size_t k = 0; k < paths.size(); ++k)
    if (!done[k]) unknown_path(mission, paths[k]);
}

}  // namespace mslv
