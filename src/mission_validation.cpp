// validate(Mission): one set of checks for missions from files and from code.
#include <cmath>
#include <set>
#include <string>

#include "mslv/simulation/mission.hpp"
#include "mslv/simulation/model_factory.hpp"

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
void in_range(const std::string& key, double v, double lo, double hi, const std::string& unit = "") {
  require(std::isfinite(v) && v >= lo && v <= hi, key, v, "between " + num(lo) + " and " + num(hi) + unit);
}

std::string idx(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i + 1) + "]"; }

void check_trigger(const Trigger& tr, const std::string& key) {
  const std::string k = key + "." + trigger_name(tr.kind);
  switch (tr.kind) {
    case Trigger::Kind::kDuration: non_negative(k, tr.value); break;
    case Trigger::Kind::kTime: non_negative(k, tr.value); break;
    case Trigger::Kind::kAltitude: finite(k, tr.value); break;
    case Trigger::Kind::kSpeed: non_negative(k, tr.value); break;
    case Trigger::Kind::kDynamicPressureBelow: positive(k, tr.value); break;
    case Trigger::Kind::kHeatFluxBelow: positive(k, tr.value); break;
    case Trigger::Kind::kApogeeAltitude: positive(k, tr.value); break;
    default: break;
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

}  // namespace

void validate(const Mission& m) {
  positive("earth.radius_m", m.earth.radius_m);
  positive("earth.mu_m3_s2", m.earth.mu_m3ps2);
  in_range("earth.rotation_rad_s", m.earth.rotation_radps, -1e-2, 1e-2);
  positive("earth.g0_m_s2", m.earth.g0_mps2);
  in_range("launch.latitude_deg", m.launch.latitude_rad * kRadToDeg, -89.9, 89.9, " deg (poles excluded)");
  in_range("launch.longitude_deg", m.launch.longitude_rad * kRadToDeg, -360.0, 360.0, " deg");
  in_range("launch.altitude_m", m.launch.altitude_m, -500.0, 1e5, " m");
  finite("launch.azimuth_deg", m.launch.azimuth_rad);
  build_under("atmosphere", [&] { make_atmosphere(m.atmosphere); });
  if (const auto* g = std::get_if<InverseSquareGravityConfig>(&m.gravity)) {
    positive("gravity.g0_m_s2", g->g0_mps2);
    positive("gravity.radius_m", g->radius_m);
  }
  if (const auto* g = std::get_if<J2GravityConfig>(&m.gravity)) in_range("gravity.j2", g->j2, -0.1, 0.1);

  const auto& v = m.vehicle;
  if (v.stages.empty()) throw ConfigError("a vehicle needs at least one [[vehicle.stage]]", "", "vehicle.stage");
  non_negative("vehicle.payload_mass_kg", v.payload_mass_kg);
  for (std::size_t i = 0; i < v.stages.size(); ++i) {
    const auto& s = v.stages[i];
    const std::string k = idx("vehicle.stage", i);
    non_negative(k + ".inert_mass_kg", s.inert_mass_kg);
    non_negative(k + ".propellant_mass_kg", s.propellant_mass_kg);
    positive(k + ".reference_area_m2", s.reference_area_m2);
    non_negative(k + ".nozzle_exit_area_m2", s.nozzle_exit_area_m2);
    non_negative(k + ".nozzle_area_factor", s.exit_area_factor);
    if (s.propellant_mass_kg > 0.0) {
      positive(k + ".isp_vac_s", s.isp_vac_s);
      const std::string tk = k + (s.thrust_source.empty() ? ".thrust_vac_N" : ".thrust_curve");
      if (s.thrust_vac_N.empty()) throw ConfigError("missing: give thrust_vac_N or thrust_curve", "", k + ".thrust_vac_N");
      double peak = 0.0;
      for (double f : s.thrust_vac_N.y()) {
        require(f >= 0.0, tk, f, ">= 0 N");
        peak = std::max(peak, f);
      }
      require(peak > 0.0, tk, peak, "> 0 N somewhere");
      const auto& tx = s.thrust_vac_N.x();
      const auto& ty = s.thrust_vac_N.y();
      if (tx.size() > 1 && ty.back() == 0.0) {  // the curve ends: it must burn all the propellant
        double impulse = 0.0;
        for (std::size_t j = 1; j < tx.size(); ++j) impulse += 0.5 * (ty[j] + ty[j - 1]) * (tx[j] - tx[j - 1]);
        const double burned = impulse / (s.isp_vac_s * m.earth.g0_mps2);
        if (burned < s.propellant_mass_kg * (1.0 - 1e-9))
          throw ConfigError("the curve's total impulse " + num(impulse) + " N s burns only " + num(burned) +
                                " kg of the stage's " + num(s.propellant_mass_kg) +
                                " kg propellant at Isp " + num(s.isp_vac_s) +
                                " s: scale the curve or lower propellant_mass_kg", "", tk);
      }
    }
    if (const auto* c = std::get_if<ConstantDragConfig>(&s.aerodynamics.drag)) non_negative(k + ".aero.cd", c->cd);
    build_under(k + ".aero", [&] { make_aerodynamics(s.aerodynamics); });
  }
  std::set<std::string> items;
  for (std::size_t i = 0; i < v.jettison_items.size(); ++i) {
    const auto& j = v.jettison_items[i];
    const std::string k = idx("vehicle.jettison", i);
    if (j.name.empty()) throw ConfigError("every jettison item needs a name", "", k + ".name");
    if (!items.insert(j.name).second) throw ConfigError("duplicate jettison item '" + j.name + "'", "", k + ".name");
    non_negative(k + ".mass_kg", j.mass_kg);
  }

  const auto& f = m.flight;
  positive("flight.max_time_s", f.max_time_s);
  finite("flight.impact_altitude_m", f.impact_altitude_m);
  finite("flight.min_perigee_altitude_m", f.min_perigee_altitude_m);
  if (f.phases.empty()) throw ConfigError("the flight plan needs at least one [[flight.phase]]", "", "flight.phase");
  if (!std::holds_alternative<VerticalRiseConfig>(f.phases.front().steering))
    throw ConfigError("the first phase must use steering law 'vertical': the flight starts at rest (V = 0, gamma = 90 deg)",
                      "", "flight.phase[1].steering.law");
  std::set<std::string> dropped;
  auto drop = [&](const std::string& item, const std::string& key) {
    if (!items.count(item)) {
      std::string known;
      for (const auto& n : items) known += (known.empty() ? "" : ", ") + n;
      throw ConfigError("unknown jettison item '" + item + "' (items: " + (known.empty() ? "none" : known) + ")", "", key);
    }
    if (!dropped.insert(item).second) throw ConfigError("item '" + item + "' is jettisoned twice", "", key);
  };
  std::size_t separations = 0;
  for (std::size_t i = 0; i < f.phases.size(); ++i) {
    const auto& p = f.phases[i];
    const std::string k = idx("flight.phase", i);
    if (!p.thrust && p.end.empty())
      throw ConfigError("a coast phase needs an end condition (e.g. end = { duration_s = 10 })", "", k + ".end");
    in_range(k + ".pitch_kick_deg", p.pitch_kick_rad * kRadToDeg, 0.0, 89.0, " deg");
    for (const auto& tr : p.end) check_trigger(tr, k + ".end");
    for (const auto& item : p.jettison) drop(item, k + ".jettison");
    if (p.separate && ++separations >= v.stages.size())
      throw ConfigError("separates the last stage: the stack would have no stage left (payload separation is not modelled)",
                        "", k + ".separate");
    const std::string sk = k + ".steering";
    if (const auto* g = std::get_if<GammaProgramConfig>(&p.steering)) {
      in_range(sk + ".mu1", g->mu1, 0.0, 1.0);
      in_range(sk + ".mu2", g->mu2, 0.0, 1.0);
      require(g->mu2 > g->mu1, sk + ".mu2", g->mu2, "> mu1 (" + num(g->mu1) + ")");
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
  positive("integrator.atol_scale", it.atol_scale);
  non_negative("integrator.max_step_s", it.max_step_s);
  require(it.max_steps > 0, "integrator.max_steps", static_cast<double>(it.max_steps), "> 0");
  positive("output.dt_s", m.output.dt_s);
}

}  // namespace mslv
