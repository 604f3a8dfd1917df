// validate(Mission): one set of checks for missions from files and from code.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "mslv/environment/earth_orientation.hpp"
#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/model_factory.hpp"
#include "mslv/simulation/trajectory.hpp"
#include "suggestion.hpp"
#include "physical_limits.hpp"

namespace mslv {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void require(bool ok, const std::string& key, double value, const std::string& allowed) {
  if (!ok) throw ConfigError("invalid value " + num(value) + ": must be " + allowed, "", key);
}
void finite(const std::string& key, double v) { require(std::isfinite(v), key, v, "a finite number"); }
void positive(const std::string& key, double v) { require(std::isfinite(v) && v > 0.0, key, v, "> 0"); }
void non_negative(const std::string& key, double v) { require(std::isfinite(v) && v >= 0.0, key, v, ">= 0"); }
// The range texts are formatted only for a message (validation runs at every Simulation).
void in_range(const std::string& key, double v, double lo, double hi, const std::string& unit = "") {
  if (!(std::isfinite(v) && v >= lo && v <= hi)) require(false, key, v, "between " + num(lo) + " and " + num(hi) + unit);
}
/// lo < v <= hi.
void positive_up_to(const std::string& key, double v, double hi, const std::string& unit) {
  if (!(std::isfinite(v) && v > 0.0 && v <= hi)) require(false, key, v, "> 0 and <= " + num(hi) + unit);
}

using namespace limits;

/// The mission-file name of a steering law.
const char* law_name(const SteeringConfig& s) {
  if (std::holds_alternative<VerticalRiseConfig>(s)) return "vertical";
  if (std::holds_alternative<GravityTurnConfig>(s)) return "gravity_turn";
  if (std::holds_alternative<GammaProgramConfig>(s)) return "gamma_program";
  if (std::holds_alternative<AlphaProgramConfig>(s)) return "alpha_program";
  if (std::holds_alternative<AttitudeTableConfig>(s)) return "attitude_table";
  if (std::holds_alternative<ExternalSteeringConfig>(s)) return "external";
  if (std::holds_alternative<SampledSteeringConfig>(s)) return "sampled";
  if (std::holds_alternative<LinearTangentConfig>(s)) return "linear_tangent";
  return "?";
}

std::string idx(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i + 1) + "]"; }

void check_drop(const DropConfig& d, const std::string& key) {
  if (d.cd) positive_up_to(key + ".cd", *d.cd, 100.0, "");
  if (d.area_m2) positive_up_to(key + ".area_m2", *d.area_m2, kMaxArea_m2, " m^2");
}

void check_trigger(const Trigger& tr, const std::string& key) {
  if (static_cast<int>(tr.kind) < 0 || tr.kind > Trigger::Kind::kStall)
    throw ConfigError("trigger kind " + std::to_string(static_cast<int>(tr.kind)) +
                          " is internal to the simulation, not a condition a mission can set", "", key);
  const std::string k = key + "." + trigger_name(tr.kind);
  switch (tr.kind) {
    case Trigger::Kind::kDuration: in_range(k, tr.value, 0.0, 1e10, " s"); break;
    case Trigger::Kind::kTime: in_range(k, tr.value, 0.0, 1e10, " s"); break;
    case Trigger::Kind::kAltitude: in_range(k, tr.value, -1e6, 1e9, " m"); break;
    case Trigger::Kind::kSpeed: in_range(k, tr.value, 0.0, 1e6, " m/s"); break;
    case Trigger::Kind::kDynamicPressureBelow: positive_up_to(k, tr.value, 1e8, " Pa"); break;
    case Trigger::Kind::kHeatFluxBelow: positive_up_to(k, tr.value, 1e12, " W/m^2"); break;
    case Trigger::Kind::kApogeeAltitude: positive_up_to(k, tr.value, 1e9, " m"); break;
    case Trigger::Kind::kPerigeeAltitude: in_range(k, tr.value, -1e8, 1e9, " m"); break;
    case Trigger::Kind::kImpact: in_range(k, tr.value, -1e6, 1e9, " m"); break;
    case Trigger::Kind::kStall: in_range(k, tr.value, 0.0, 1e6, " m/s"); break;
    default: finite(k, tr.value); break;
  }
}

/// Rethrows a model constructor's ConfigError under `key`.
template <class F>
void build_under(const std::string& key, F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    if (!e.key().empty()) throw;
    throw ConfigError(e.detail(), "", key);
  }
}

void check_wind(const WindConfig& w) {
  const std::size_t n = w.alt_m.size();
  if (w.speed_mps.size() != n || w.from_azimuth_rad.size() != n)
    throw ConfigError("the wind profile needs as many speeds and directions as altitudes", "", "wind");
  const bool constant = n == 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = constant ? "wind." : idx("wind.file", i) + ".";
    in_range(at + "alt_m", w.alt_m[i], kMinTableAltitude_m, kMaxTableAltitude_m, " m");
    if (i > 0 && !(w.alt_m[i] > w.alt_m[i - 1])) require(false, at + "alt_m", w.alt_m[i], "above the altitude before it");
    in_range(at + "speed_m_s", w.speed_mps[i], 0.0, 1000.0, " m/s");
    in_range(at + "from_azimuth_deg", w.from_azimuth_rad[i] * kRadToDeg, -360.0, 360.0, " deg");
  }
  if (n == 0 && (w.speed_scale != 1.0 || w.direction_offset_rad != 0.0))
    throw ConfigError("speed_scale and direction_offset_deg act on a steady wind: give speed_m_s and "
                      "from_azimuth_deg, or a profile file", "", w.speed_scale != 1.0 ? "wind.speed_scale" : "wind.direction_offset_deg");
  in_range("wind.speed_scale", w.speed_scale, 0.0, 100.0);
  in_range("wind.direction_offset_deg", w.direction_offset_rad * kRadToDeg, -360.0, 360.0, " deg");
  for (std::size_t i = 0; i < w.gusts.size(); ++i) {
    const std::string k = idx("wind.gust", i) + ".";
    const DiscreteGust& g = w.gusts[i];
    in_range(k + "base_alt_m", g.base_alt_m, kMinTableAltitude_m, kMaxTableAltitude_m, " m");
    positive_up_to(k + "thickness_m", g.thickness_m, 1e7, " m");
    in_range(k + "speed_m_s", g.speed_mps, -1000.0, 1000.0, " m/s");
    in_range(k + "from_azimuth_deg", g.from_azimuth_rad * kRadToDeg, -360.0, 360.0, " deg");
  }
  if (const auto& d = w.turbulence) {
    positive_up_to("wind.turbulence.sigma_m_s", d->sigma_mps, 100.0, " m/s");
    positive_up_to("wind.turbulence.scale_length_m", d->scale_length_m, 1e6, " m");
    positive_up_to("wind.turbulence.top_alt_m", d->top_alt_m, 1e6, " m");
    in_range("wind.turbulence.min_wavelength_m", d->min_wavelength_m, 1.0, 1e7, " m");
    // The grid has eight nodes per shortest wavelength: at most a million.
    if (d->top_alt_m / d->min_wavelength_m > 125000.0)
      require(false, "wind.turbulence.min_wavelength_m", d->min_wavelength_m,
              ">= top_alt_m / 125000 = " + num(d->top_alt_m / 125000.0) + " m (at most a million grid nodes)");
    in_range("wind.turbulence.modes", d->modes, 1.0, 100000.0);
    if (d->seed > (std::uint64_t{1} << 53))
      require(false, "wind.turbulence.seed", static_cast<double>(d->seed), "at most 2^53");
  }
}

}  // namespace

void validate(const Mission& m) {
  // Wide enough for the limits analytic checks use (a flat Earth as R -> 1e13 m, gravity off as mu -> 0).
  in_range("earth.radius_m", m.earth.radius_m, 1e3, 1e15, " m");
  positive_up_to("earth.mu_m3_s2", m.earth.mu_m3ps2, 1e30, " m^3/s^2");
  in_range("earth.rotation_rad_s", m.earth.rotation_radps, -1e-2, 1e-2);
  in_range("earth.g0_m_s2", m.earth.g0_mps2, 0.1, 100.0, " m/s^2");
  in_range("launch.latitude_deg", m.launch.latitude_rad * kRadToDeg, -89.9, 89.9, " deg (poles excluded)");
  in_range("launch.longitude_deg", m.launch.longitude_rad * kRadToDeg, -360.0, 360.0, " deg");
  // On the pad: a real site. In the air (speed > 0): anywhere up to lunar distance.
  in_range("launch.altitude_m", m.launch.altitude_m, -500.0, m.launch.speed_mps > 0.0 ? 4e8 : 1e5, " m");
  in_range("launch.azimuth_deg", m.launch.azimuth_rad * kRadToDeg, -360.0, 360.0, " deg");
  // Initial speed and flight-path angle ([launch] speed_m_s, flight_path_angle_deg; default: at rest, pointing up).
  in_range("launch.speed_m_s", m.launch.speed_mps, 0.0, 1e5, " m/s");
  if (!m.launch.epoch_utc.empty()) {
    std::string why;
    if (!parse_utc_julian_date(m.launch.epoch_utc, why))
      throw ConfigError("invalid launch epoch \"" + m.launch.epoch_utc + "\": " + why, "", "launch.epoch_utc");
  }
  in_range("launch.flight_path_angle_deg", m.launch.flight_path_angle_rad * kRadToDeg, -90.0, 90.0, " deg");
  const bool starts_vertical = std::abs(m.launch.flight_path_angle_rad - 0.5 * kPi) < 1e-12;
  if (m.launch.speed_mps == 0.0 && !starts_vertical)
    require(false, "launch.flight_path_angle_deg", m.launch.flight_path_angle_rad * kRadToDeg,
            "90 deg when the flight starts at rest (launch.speed_m_s = 0)");
  if (const auto* a = std::get_if<ExponentialAtmosphereConfig>(&m.atmosphere)) {
    if (a->layers.empty()) throw ConfigError("the exponential atmosphere needs at least one layer", "", "atmosphere.layers");
    for (std::size_t i = 0; i < a->layers.size(); ++i) {
      const std::string k = idx("atmosphere.layers", i);
      finite(k + ".base_alt_m", a->layers[i].base_alt_m);
      if (i > 0 && !(a->layers[i].base_alt_m > a->layers[i - 1].base_alt_m))
        require(false, k + ".base_alt_m", a->layers[i].base_alt_m,
                "> the previous layer's base_alt_m (" + num(a->layers[i - 1].base_alt_m) + " m)");
      positive_up_to(k + ".density_kg_m3", a->layers[i].density_kgpm3, 1e3, " kg/m^3");
      in_range(k + ".scale_height_m", a->layers[i].scale_height_m, 1.0, 1e12, " m");  // 1e9 m: "no atmosphere" in tests
    }
  }
  if (const auto* a = std::get_if<TableAtmosphereConfig>(&m.atmosphere)) {
    // Per row, as the file loader checks them (there with the table's line; a table set in code
    // gets the same ranges).
    const auto rows = [&](const char* key, const std::vector<double>& v, double hi, const char* unit) {
      for (std::size_t i = 0; i < v.size(); ++i) positive_up_to(idx(std::string("atmosphere.") + key, i), v[i], hi, unit);
    };
    rows("density_kg_m3", a->density_kgpm3, kMaxDensity_kgpm3, " kg/m^3");
    rows("pressure_Pa", a->pressure_Pa, kMaxPressure_Pa, " Pa");
    rows("temperature_K", a->temperature_K, kMaxTemperature_K, " K");
    for (std::size_t i = 0; i < a->alt_m.size(); ++i)
      in_range(idx("atmosphere.alt_m", i), a->alt_m[i], kMinTableAltitude_m, kMaxTableAltitude_m, " m");
  }
  build_under("atmosphere", [&] { make_atmosphere(m.atmosphere); });
  if (const auto* g = std::get_if<InverseSquareGravityConfig>(&m.gravity)) {
    in_range("gravity.g0_m_s2", g->g0_mps2, 0.1, 100.0, " m/s^2");
    in_range("gravity.radius_m", g->radius_m, 1e3, 1e15, " m");
  }
  if (const auto* g = std::get_if<J2GravityConfig>(&m.gravity)) {
    in_range("gravity.j2", g->j2, -0.1, 0.1);
    in_range("gravity.j3", g->j3, -0.1, 0.1);
    in_range("gravity.j4", g->j4, -0.1, 0.1);
  }
  in_range("earth.flattening", m.earth.flattening, 0.0, 0.1);
  check_wind(m.wind);

  const auto& v = m.vehicle;
  if (v.stages.empty()) throw ConfigError("a vehicle needs at least one [[vehicle.stage]]", "", "vehicle.stage");
  in_range("vehicle.payload_mass_kg", v.payload_mass_kg, 0.0, kMaxMass_kg, " kg");
  positive_up_to("vehicle.nose_radius_m", v.nose_radius_m, 100.0, " m");
  for (std::size_t i = 0; i < v.jettison_items.size(); ++i) {
    in_range(idx("vehicle.jettison", i) + ".mass_kg", v.jettison_items[i].mass_kg, 0.0, kMaxMass_kg, " kg");
    check_drop(v.jettison_items[i].drop, idx("vehicle.jettison", i) + ".drop");
  }
  for (std::size_t i = 0; i < v.stages.size(); ++i) check_drop(v.stages[i].drop, idx("vehicle.stage", i) + ".drop");
  // Mass of the stack above stage i (upper stages, payload; jettison items conservatively left out).
  std::vector<double> above(v.stages.size() + 1, v.payload_mass_kg);
  for (std::size_t i = v.stages.size(); i-- > 0;)
    above[i] = above[i + 1] + std::max(0.0, v.stages[i].inert_mass_kg) + std::max(0.0, v.stages[i].propellant_mass_kg);
  for (std::size_t i = 0; i < v.stages.size(); ++i) {
    const auto& s = v.stages[i];
    const std::string k = idx("vehicle.stage", i);
    in_range(k + ".inert_mass_kg", s.inert_mass_kg, 0.0, kMaxMass_kg, " kg");
    in_range(k + ".propellant_mass_kg", s.propellant_mass_kg, 0.0, kMaxMass_kg, " kg");
    const double burnout_kg = above[i + 1] + s.inert_mass_kg;
    if (!(burnout_kg >= kMinFinalMass_kg))
      throw ConfigError("the stack would weigh " + num(burnout_kg) + " kg when this stage's propellant is gone (inert " +
                            num(s.inert_mass_kg) + " kg + the stages above and the payload): it must be at least " +
                            num(kMinFinalMass_kg) + " kg",
                        "", k + ".inert_mass_kg");
    positive_up_to(k + ".reference_area_m2", s.reference_area_m2, kMaxArea_m2, " m^2");
    in_range(k + ".nozzle_exit_area_m2", s.nozzle_exit_area_m2, 0.0, kMaxArea_m2, " m^2");
    in_range(k + ".nozzle_area_factor", s.exit_area_factor, 0.0, 10.0);
    positive_up_to(k + ".thrust_scale", s.thrust_scale, 10.0, "");
    positive_up_to(k + ".burn_time_scale", s.burn_time_scale, 10.0, "");
    positive_up_to(k + ".aero.cd_scale", s.aerodynamics.cd_scale, 10.0, "");
    if (s.propellant_mass_kg > 0.0) {
      positive_up_to(k + ".isp_vac_s", s.isp_vac_s, kMaxIsp_s, " s");
      const std::string tk = k + (s.thrust_source.empty() ? ".thrust_vac_N" : ".thrust_curve");
      if (s.thrust_vac_N.empty()) throw ConfigError("missing: give thrust_vac_N or thrust_curve", "", k + ".thrust_vac_N");
      const auto& tx = s.thrust_vac_N.x();
      const auto& ty = s.thrust_vac_N.y();
      double peak = 0.0;
      const double scale = s.thrust_scale / s.burn_time_scale;
      for (double f : ty) {
        if (!(f >= 0.0 && f * scale <= kMaxThrust_N))
          require(false, tk, f * scale, "between 0 and " + num(kMaxThrust_N) + " N (thrust_scale / burn_time_scale included)");
        peak = std::max(peak, f);
      }
      peak *= scale;
      require(peak > 0.0, tk, peak, tx.size() == 1 ? "> 0 N" : "> 0 N at some point of the curve");
      const double burnout_g = peak / (burnout_kg * m.earth.g0_mps2);
      if (!(burnout_g <= kMaxAcceleration_g))
        throw ConfigError("thrust " + num(peak) + " N on the " + num(burnout_kg) + " kg left at burn-out is " +
                              num(burnout_g) + " g; the limit is " + num(kMaxAcceleration_g) + " g (check the thrust and masses)",
                          "", tk);
      if (tx.size() > 1 && ty.back() == 0.0) {  // the curve ends: it must burn all the propellant
        // Burn time runs from 0 at ignition; before the first knot the first value holds.
        double impulse = ty.front() * std::max(0.0, tx.front());
        for (std::size_t j = 1; j < tx.size(); ++j) {
          const double a = std::max(0.0, tx[j - 1]), b = tx[j];
          if (b <= a) continue;
          const double slope = (ty[j] - ty[j - 1]) / (tx[j] - tx[j - 1]);
          const double fa = ty[j - 1] + slope * (a - tx[j - 1]);
          impulse += 0.5 * (fa + ty[j]) * (b - a);
        }
        impulse *= s.thrust_scale;  // burn_time_scale keeps the impulse
        const double burned = impulse / (s.isp_vac_s * m.earth.g0_mps2);
        if (burned < s.propellant_mass_kg * (1.0 - 1e-9))
          throw ConfigError("the curve" + (s.thrust_source.empty() ? std::string() : " " + s.thrust_source) +
                                " ends at zero thrust with a total impulse of " + num(impulse) + " N s, which burns only " +
                                num(burned) + " kg of the stage's " + num(s.propellant_mass_kg) +
                                " kg propellant at Isp " + num(s.isp_vac_s) + " s and g0 " + num(m.earth.g0_mps2) +
                                " m/s^2: the impulse must be >= " +
                                num(s.propellant_mass_kg * s.isp_vac_s * m.earth.g0_mps2) +
                                " N s (scale the curve or lower propellant_mass_kg; thrust_scale " +
                                num(s.thrust_scale) + " is included)",
                            "", tk);
      }
    }
    if (const auto* c = std::get_if<ConstantDragConfig>(&s.aerodynamics.drag)) in_range(k + ".aero.cd", c->cd, 0.0, kMaxDragCoefficient);
    if (const auto* c = std::get_if<TableDragConfig>(&s.aerodynamics.drag)) {
      const auto check_cd = [&](double cd) { in_range(k + ".aero.cd", cd, 0.0, kMaxDragCoefficient); };
      if (const auto* t1 = std::get_if<Table1D>(&c->cd)) for (double cd : t1->y()) check_cd(cd);
      if (const auto* t2 = std::get_if<Table2D>(&c->cd)) for (double cd : t2->z()) check_cd(cd);
    }
    for (double slope : s.aerodynamics.lift_slope_per_rad.y())
      in_range(k + ".aero.lift_slope_per_rad", slope, -kMaxLiftSlope_per_rad, kMaxLiftSlope_per_rad, " 1/rad");
    if (const Table2D& cl = s.aerodynamics.lift_coefficient; !cl.empty()) {
      const std::string lk = k + ".aero.lift_file";
      if (!s.aerodynamics.lift_slope_per_rad.empty())
        throw ConfigError("give a lift table or a lift-curve slope, not both", "", lk);
      if (cl.y().front() != 0.0)
        throw ConfigError("the C_L(M, alpha) table must start at alpha = 0 (C_L is odd in alpha)", "", lk);
      for (double a : cl.y()) in_range(lk, a * kRadToDeg, 0.0, 90.0, " deg (alpha)");
      for (std::size_t i = 0; i < cl.x().size(); ++i) {
        if (cl.z()[i * cl.y().size()] != 0.0)
          throw ConfigError("C_L at alpha = 0 must be 0 (odd in alpha); Mach " + std::to_string(cl.x()[i]) + " has " +
                                std::to_string(cl.z()[i * cl.y().size()]), "", lk);
        for (std::size_t j = 0; j < cl.y().size(); ++j) in_range(lk, cl.z()[i * cl.y().size() + j], -100.0, 100.0, " (C_L)");
      }
    }
    build_under(k + ".aero", [&] { make_aerodynamics(s.aerodynamics); });
  }
  std::set<std::string> items;
  for (std::size_t i = 0; i < v.jettison_items.size(); ++i) {
    const auto& j = v.jettison_items[i];
    const std::string k = idx("vehicle.jettison", i);
    if (j.name.empty()) throw ConfigError("every jettison item needs a name", "", k + ".name");
    if (!items.insert(j.name).second) throw ConfigError("duplicate jettison item '" + j.name + "'", "", k + ".name");
  }

  const auto& f = m.flight;
  positive_up_to("flight.max_time_s", f.max_time_s, 1e10, " s");
  finite("flight.impact_altitude_m", f.impact_altitude_m);  // only compared: any finite value is safe
  finite("flight.min_perigee_altitude_m", f.min_perigee_altitude_m);
  if (f.phases.empty()) throw ConfigError("the flight plan needs at least one [[flight.phase]]", "", "flight.phase");
  // An attitude-steered lift-off is regular in the inertial Cartesian form only (docs/theory.md 4).
  const bool attitude_liftoff = std::holds_alternative<AttitudeTableConfig>(f.phases.front().steering) &&
                                m.integrator.formulation == IntegratorSettings::Formulation::kInertial;
  if (starts_vertical && !std::holds_alternative<VerticalRiseConfig>(f.phases.front().steering) && !attitude_liftoff)
    throw ConfigError("law \"" + std::string(law_name(f.phases.front().steering)) +
                          "\" is not allowed in the first phase: it must be 'vertical' (the flight starts " +
                          (m.launch.speed_mps == 0.0 ? std::string("at rest, V = 0, ") : std::string()) +
                          "pointing up, gamma = 90 deg, where the flight-path equations are singular; pitch over "
                          "in a later phase), or 'attitude_table' with integrator.formulation = \"inertial\", "
                          "which has no singularity there",
                      "", "flight.phase[1].steering.law");
  if (starts_vertical && attitude_liftoff && std::get<AttitudeTableConfig>(f.phases.front().steering).yaw_rad.empty())
    throw ConfigError("an attitude-steered lift-off needs yaw_deg: without it the thrust axis follows the "
                      "velocity's heading, which a vehicle at rest does not have",
                      "", "flight.phase[1].steering.yaw_deg");
  std::map<std::string, std::string> dropped;  // item -> key that drops it
  auto drop = [&](const std::string& item, const std::string& key) {
    if (!items.count(item)) {
      std::string known;
      for (const auto& n : items) known += (known.empty() ? "" : ", ") + n;
      throw ConfigError("unknown jettison item '" + item + "' (defined by [[vehicle.jettison]]: " +
                            (known.empty() ? "none" : known) + ")", "", key);
    }
    const auto done = dropped.emplace(item, key);
    if (!done.second)
      throw ConfigError("item '" + item + "' is jettisoned twice (already by " + done.first->second + ")", "", key);
  };
  std::size_t separations = 0;
  for (std::size_t i = 0; i < f.phases.size(); ++i) {
    const auto& p = f.phases[i];
    const std::string k = idx("flight.phase", i);
    if (!p.thrust && p.end.empty())
      throw ConfigError("a coast phase needs an end condition (e.g. end = { duration_s = 10 })", "", k + ".end");
    in_range(k + ".pitch_kick_deg", p.pitch_kick_rad * kRadToDeg, 0.0, 89.0, " deg");
    in_range(k + ".max_thrust_accel_g", p.max_thrust_accel_g, 0.0, 1000.0, " g (0 = no limit)");
    if (p.throttle_curve) {
      for (double x : p.throttle_curve->x()) in_range(k + ".throttle_curve", x, 0.0, 1e10, " s (time since the phase began)");
      for (double y : p.throttle_curve->y()) in_range(k + ".throttle_curve", y, 0.0, 1.0, " (throttle)");
    }
    if (!p.thrust && (p.max_thrust_accel_g > 0.0 || p.throttle_curve))
      throw ConfigError("a throttle limit or schedule needs a burning phase (thrust = true)", "",
                        k + (p.throttle_curve ? ".throttle_curve" : ".max_thrust_accel_g"));
    for (const auto& tr : p.end) {
      check_trigger(tr, k + ".end");
      if (tr.kind == Trigger::Kind::kDepletion && !p.thrust)
        throw ConfigError("depletion cannot end a coast phase (thrust = false): no propellant burns; "
                          "use another condition, e.g. duration_s", "", k + ".end.depletion");
    }
    for (const auto& item : p.jettison) drop(item, k + ".jettison");
    if (p.separate && ++separations >= v.stages.size())
      throw ConfigError("separate = true here would drop stage " + std::to_string(separations) + " of " +
                            std::to_string(v.stages.size()) +
                            ", the last one: the stack would have no stage left (payload separation is not "
                            "modelled); at most " + std::to_string(v.stages.size() - 1) +
                            (v.stages.size() == 2 ? " phase" : " phases") + " may separate",
                        "", k + ".separate");
    const std::string sk = k + ".steering";
    if (const auto* g = std::get_if<GammaProgramConfig>(&p.steering)) {
      in_range(sk + ".mu1", g->mu1, 0.0, 1.0);
      in_range(sk + ".mu2", g->mu2, 0.0, 1.0);
      if (!(g->mu2 > g->mu1)) require(false, sk + ".mu2", g->mu2, "> mu1 (" + num(g->mu1) + ")");
      in_range(sk + ".gamma_end_deg", g->gamma_end_rad * kRadToDeg, -90.0, 90.0, " deg");
      if (g->gamma_start_rad) in_range(sk + ".gamma_start_deg", *g->gamma_start_rad * kRadToDeg, -90.0, 90.0, " deg");
      in_range(sk + ".alpha_max_deg", g->alpha_max_rad * kRadToDeg, 0.0, 90.0, " deg");
      positive(sk + ".tracking_time_s", g->tracking_time_s);
    }
    if (const auto* a = std::get_if<AlphaProgramConfig>(&p.steering)) {
      in_range(sk + ".alpha_m_deg", a->alpha_m_rad * kRadToDeg, -45.0, 45.0, " deg");
      positive(sk + ".a_per_s", a->a_ps);
      if (a->t1_s) non_negative(sk + ".t1_s", *a->t1_s);
    }
    if (const auto* l = std::get_if<LinearTangentConfig>(&p.steering)) {
      in_range(sk + ".pitch_start_deg", l->pitch_start_rad * kRadToDeg, -89.0, 89.0, " deg");
      require(std::isfinite(l->a_per_s), sk + ".a_per_s", l->a_per_s, "a finite number");
      require(std::isfinite(l->b_per_s), sk + ".b_per_s", l->b_per_s, "a finite number");
    }
    if (const auto* a = std::get_if<AttitudeTableConfig>(&p.steering))
      if (a->pitch_rad.empty()) throw ConfigError("attitude table needs pitch_deg values", "", sk + ".pitch_deg");
  }
  for (std::size_t j = 0; j < f.jettison_events.size(); ++j) {
    const std::string k = idx("flight.jettison", j);
    drop(f.jettison_events[j].item, k + ".item");
    check_trigger(f.jettison_events[j].when, k + ".when");
  }
  const auto& it = m.integrator;
  in_range("integrator.rtol", it.rtol, 1e-14, 1e-2);
  in_range("integrator.drop_rtol", it.drop_rtol, 1e-14, 1e-2);
  in_range("integrator.atol_scale", it.atol_scale, 1e-6, 1e6);
  non_negative("integrator.max_step_s", it.max_step_s);
  require(it.max_steps > 0, "integrator.max_steps", static_cast<double>(it.max_steps), "> 0");
  const int order_cap = it.method == IntegratorSettings::Method::kBdf ? 5 : 12;
  require(it.max_order >= 0 && it.max_order <= order_cap, "integrator.max_order", it.max_order,
          "a whole number from 1 to " + std::to_string(order_cap) + " for this method (0 = the method's maximum)");
  positive("output.dt_s", m.output.dt_s);
  for (std::size_t i = 0; i < m.output.columns.size(); ++i) {
    const auto& all = trajectory_column_names();
    if (std::find(all.begin(), all.end(), m.output.columns[i]) == all.end()) {
      const std::string near = detail::closest(m.output.columns[i], all);
      throw ConfigError("unknown column '" + m.output.columns[i] + "'" +
                            (near.empty() ? "" : "; did you mean '" + near + "'?") + " (columns: docs/outputs.md)",
                        "", "output.columns[" + std::to_string(i + 1) + "]");
    }
  }
  constexpr double kMaxGridRows = 2e6;  // 46 columns: about 0.7 GB of trajectory
  if (m.output.record_trajectory && f.max_time_s / m.output.dt_s > kMaxGridRows)
    throw ConfigError("invalid value " + num(m.output.dt_s) + ": over flight.max_time_s = " + num(f.max_time_s) +
                          " s it would record up to " + num(std::floor(f.max_time_s / m.output.dt_s)) +
                          " rows; the limit is 2e6 rows (raise dt_s or lower flight.max_time_s)", "", "output.dt_s");
}

}  // namespace mslv
