// Mission <-> bytes (include/mslv/io/mission_archive.hpp). One visitor lists every field once;
// the writer and the reader both walk it, so they cannot disagree on the layout.
#include "mslv/io/mission_archive.hpp"

#include <cstdint>
#include <cstring>

#include "mslv/core/errors.hpp"

namespace mslv {
namespace {

#ifndef MSLV_VERSION
#define MSLV_VERSION "unknown"
#endif
/// The layout's revision and the mslv version: bytes of another build are refused.
constexpr const char* kTag = "mslv-mission-archive-11 " MSLV_VERSION;

struct Writer {
  std::string out;
  static constexpr bool reading = false;
  void raw(const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }
  void operator()(double& v) { raw(&v, sizeof v); }
  void operator()(bool& v) { const char c = v ? 1 : 0; raw(&c, 1); }
  void operator()(int& v) { const std::int64_t w = v; raw(&w, sizeof w); }
  void operator()(long& v) { const std::int64_t w = v; raw(&w, sizeof w); }
  void size(std::size_t n) { const std::uint64_t w = n; raw(&w, sizeof w); }
  void operator()(std::string& s) { size(s.size()); out.append(s); }
};

struct Reader {
  const std::string& in;
  std::size_t pos = 0;
  static constexpr bool reading = true;
  void raw(void* p, std::size_t n) {
    if (in.size() - pos < n) throw ConfigError("mission archive: truncated data");
    std::memcpy(p, in.data() + pos, n);
    pos += n;
  }
  void operator()(double& v) { raw(&v, sizeof v); }
  void operator()(bool& v) { char c = 0; raw(&c, 1); v = c != 0; }
  void operator()(int& v) { std::int64_t w = 0; raw(&w, sizeof w); v = static_cast<int>(w); }
  void operator()(long& v) { std::int64_t w = 0; raw(&w, sizeof w); v = static_cast<long>(w); }
  std::size_t size(std::size_t = 0) {
    std::uint64_t w = 0;
    raw(&w, sizeof w);
    // Every element of a list takes at least 8 bytes: a longer count is corrupted data.
    if (w > (in.size() - pos) / 8) throw ConfigError("mission archive: corrupted length");
    return static_cast<std::size_t>(w);
  }
  void operator()(std::string& s) {
    std::uint64_t n = 0;
    raw(&n, sizeof n);
    if (in.size() - pos < n) throw ConfigError("mission archive: truncated data");
    s.assign(in, pos, n);
    pos += n;
  }
};

/// An enumeration whose last value is `last`; out-of-range values are corrupted data.
template <class A, class E>
void enumeration(A& a, E& e, E last) {
  int v = static_cast<int>(e);
  a(v);
  if (v < 0 || v > static_cast<int>(last)) throw ConfigError("mission archive: corrupted enumeration");
  e = static_cast<E>(v);
}
template <class A, class T, class F>
void vec(A& a, std::vector<T>& v, F&& each) {
  std::size_t n = v.size();
  if constexpr (A::reading) n = a.size(); else a.size(n);
  if constexpr (A::reading) v.assign(n, T{});
  for (auto& x : v) each(x);
}
template <class A>
void doubles(A& a, std::vector<double>& v) { vec(a, v, [&](double& x) { a(x); }); }
template <class A>
void strings(A& a, std::vector<std::string>& v) { vec(a, v, [&](std::string& x) { a(x); }); }
template <class A>
void opt(A& a, std::optional<double>& o) {
  bool has = o.has_value();
  a(has);
  double v = o.value_or(0.0);
  a(v);
  o = has ? std::optional<double>(v) : std::nullopt;
}
template <class A>
void table(A& a, Table1D& t) {
  std::vector<double> x = t.x(), y = t.y();
  doubles(a, x);
  doubles(a, y);
  if constexpr (A::reading) t = x.empty() ? Table1D() : Table1D(x, y);
}
template <class A>
void table(A& a, Table2D& t) {
  std::vector<double> x = t.x(), y = t.y(), z = t.z();
  doubles(a, x);
  doubles(a, y);
  doubles(a, z);
  if constexpr (A::reading) t = z.empty() ? Table2D() : Table2D(x, y, z);
}
/// A variant: its index, then the alternative's fields (`each` is called with the alternative).
template <std::size_t I = 0, class V>
void emplace_index(V& v, std::size_t i) {
  if constexpr (I < std::variant_size_v<V>) {
    if (i == I) v.template emplace<I>();
    else emplace_index<I + 1>(v, i);
  } else {
    throw ConfigError("mission archive: corrupted variant");
  }
}
template <class A, class V, class F>
void variant(A& a, V& v, F&& each) {
  int i = static_cast<int>(v.index());
  a(i);
  if constexpr (A::reading) emplace_index(v, static_cast<std::size_t>(i));
  std::visit(each, v);
}

template <class A>
void trigger(A& a, Trigger& t) {
  enumeration(a, t.kind, Trigger::Kind::kMachCrossing);
  a(t.value);
}
template <class A>
void drop(A& a, DropConfig& d) {
  opt(a, d.cd);
  opt(a, d.area_m2);
}
template <class A>
void free_params(A& a, std::vector<FreeParameterConfig>& v) {
  vec(a, v, [&](FreeParameterConfig& f) { a(f.path); a(f.lower); a(f.upper); });
}
template <class A>
void conditions(A& a, std::vector<OutputConditionConfig>& v) {
  vec(a, v, [&](OutputConditionConfig& c) { a(c.output); a(c.value); a(c.tolerance); });
}

template <class A>
void visit(A& a, Mission& m) {
  a(m.name);
  a(m.source_file);
  strings(a, m.input_files);
  a(m.earth.radius_m); a(m.earth.flattening); a(m.earth.mu_m3ps2); a(m.earth.rotation_radps); a(m.earth.g0_mps2);
  LaunchSite& l = m.launch;
  a(l.latitude_rad); a(l.longitude_rad); a(l.altitude_m); a(l.azimuth_rad); a(l.speed_mps); a(l.flight_path_angle_rad);
  variant(a, m.atmosphere, [&](auto& c) {
    using T = std::decay_t<decltype(c)>;
    if constexpr (std::is_same_v<T, ExponentialAtmosphereConfig>)
      vec(a, c.layers, [&](ExponentialLayer& y) { a(y.base_alt_m); a(y.density_kgpm3); a(y.scale_height_m); });
    if constexpr (std::is_same_v<T, TableAtmosphereConfig>) {
      a(c.source); doubles(a, c.alt_m); doubles(a, c.density_kgpm3); doubles(a, c.pressure_Pa); doubles(a, c.temperature_K);
    }
  });
  variant(a, m.gravity, [&](auto& c) {
    using T = std::decay_t<decltype(c)>;
    if constexpr (std::is_same_v<T, InverseSquareGravityConfig>) { a(c.g0_mps2); a(c.radius_m); }
    if constexpr (std::is_same_v<T, J2GravityConfig>) { a(c.j2); a(c.j3); a(c.j4); }
  });
  vec(a, m.vehicle.stages, [&](StageConfig& s) {
    a(s.name); a(s.inert_mass_kg); a(s.propellant_mass_kg); a(s.isp_vac_s);
    table(a, s.thrust_vac_N);
    a(s.thrust_source); a(s.thrust_scale); a(s.burn_time_scale); a(s.nozzle_exit_area_m2); a(s.exit_area_factor); a(s.reference_area_m2);
    variant(a, s.aerodynamics.drag, [&](auto& c) {
      using T = std::decay_t<decltype(c)>;
      if constexpr (std::is_same_v<T, ConstantDragConfig>) a(c.cd);
      if constexpr (std::is_same_v<T, TableDragConfig>) {
        a(c.source);
        variant(a, c.cd, [&](auto& t) { table(a, t); });
      }
    });
    table(a, s.aerodynamics.lift_slope_per_rad);
    table(a, s.aerodynamics.lift_coefficient);
    a(s.aerodynamics.lift_source);
    a(s.aerodynamics.cd_scale);
    drop(a, s.drop);
  });
  a(m.launch.epoch_utc);
  a(m.vehicle.payload_mass_kg);
  a(m.vehicle.nose_radius_m);
  WindConfig& w = m.wind;
  a(w.source); doubles(a, w.alt_m); doubles(a, w.speed_mps); doubles(a, w.from_azimuth_rad);
  a(w.speed_scale); a(w.direction_offset_rad);
  vec(a, w.gusts, [&](DiscreteGust& g) { a(g.base_alt_m); a(g.thickness_m); a(g.speed_mps); a(g.from_azimuth_rad); });
  bool has_turbulence = w.turbulence.has_value();
  a(has_turbulence);
  if (has_turbulence) {
    if constexpr (A::reading) w.turbulence.emplace();
    DrydenTurbulenceSpec& d = *w.turbulence;
    a(d.sigma_mps); a(d.scale_length_m); a(d.min_wavelength_m); a(d.top_alt_m); a(d.modes);
    double seed = static_cast<double>(d.seed);  // seeds are at most 2^53: exact in a double
    a(seed);
    d.seed = static_cast<std::uint64_t>(seed);
  }
  vec(a, m.vehicle.jettison_items, [&](JettisonItemConfig& j) { a(j.name); a(j.mass_kg); drop(a, j.drop); });
  vec(a, m.flight.phases, [&](PhaseConfig& p) {
    a(p.name); a(p.thrust);
    variant(a, p.steering, [&](auto& c) {
      using T = std::decay_t<decltype(c)>;
      if constexpr (std::is_same_v<T, GammaProgramConfig>) {
        a(c.mu1); a(c.mu2); opt(a, c.gamma_start_rad); a(c.gamma_end_rad); a(c.alpha_max_rad); a(c.tracking_time_s);
      }
      if constexpr (std::is_same_v<T, AlphaProgramConfig>) { a(c.alpha_m_rad); a(c.a_ps); opt(a, c.t1_s); }
      if constexpr (std::is_same_v<T, AttitudeTableConfig>) { table(a, c.pitch_rad); table(a, c.yaw_rad); }
      if constexpr (std::is_same_v<T, LinearTangentConfig>) { a(c.pitch_start_rad); a(c.a_per_s); a(c.b_per_s); }
    });
    a(p.pitch_kick_rad);
    vec(a, p.end, [&](Trigger& t) { trigger(a, t); });
    a(p.separate);
    strings(a, p.jettison);
    a(p.terminate);
    a(p.max_thrust_accel_g);
    bool has_throttle = p.throttle_curve.has_value();
    a(has_throttle);
    Table1D throttle = p.throttle_curve.value_or(Table1D());
    table(a, throttle);
    p.throttle_curve = has_throttle ? std::optional<Table1D>(throttle) : std::nullopt;
    a(p.throttle_source);
  });
  vec(a, m.flight.jettison_events, [&](JettisonEventConfig& j) { a(j.item); trigger(a, j.when); });
  a(m.flight.max_time_s); a(m.flight.impact_altitude_m); a(m.flight.min_perigee_altitude_m);
  IntegratorSettings& it = m.integrator;
  enumeration(a, it.method, IntegratorSettings::Method::kBdf);
  enumeration(a, it.engine, IntegratorSettings::Engine::kCvode);
  enumeration(a, it.formulation, IntegratorSettings::Formulation::kInertial);
  a(it.rtol); a(it.atol_scale); a(it.max_step_s); a(it.max_steps); a(it.max_order); a(it.integrals_in_error_test);
  a(it.drop_rtol);
  a(m.output.dt_s); a(m.output.record_trajectory); strings(a, m.output.columns); a(m.output.drop_impacts);
  a(m.output.step_maxima);
  bool has_target = m.target.has_value();
  a(has_target);
  if (has_target) {
    if constexpr (A::reading) m.target.emplace();
    free_params(a, m.target->free);
    conditions(a, m.target->conditions);
    a(m.target->max_iterations);
  }
  bool has_optimise = m.optimise.has_value();
  a(has_optimise);
  if (has_optimise) {
    if constexpr (A::reading) m.optimise.emplace();
    OptimiseConfig& o = *m.optimise;
    a(o.objective); a(o.maximise);
    free_params(a, o.free);
    conditions(a, o.conditions);
    vec(a, o.constraints, [&](OutputBoundConfig& b) { a(b.output); a(b.lower); a(b.upper); });
    a(o.method); a(o.max_iterations);
  }
  vec(a, m.dispersions, [&](DispersionConfig& d) {
    a(d.path);
    enumeration(a, d.distribution, DispersionConfig::Distribution::kChoice);
    enumeration(a, d.mode, DispersionConfig::Mode::kAbsolute);
    a(d.mean); a(d.sigma); a(d.truncation_sigma); a(d.lower); a(d.upper); doubles(a, d.values); doubles(a, d.weights);
  });
  vec(a, m.correlations, [&](CorrelationConfig& c) { a(c.first); a(c.second); a(c.coefficient); });
}

}  // namespace

std::string mission_to_bytes(const Mission& mission) {
  Writer w;
  std::string tag = kTag;
  w(tag);
  Mission copy = mission;  // the visitor takes references; the writer only reads them
  visit(w, copy);
  return w.out;
}

Mission mission_from_bytes(const std::string& bytes) {
  Reader r{bytes};
  std::string tag;
  try {
    r(tag);
  } catch (const ConfigError&) {
    tag.clear();
  }
  if (tag != kTag) throw ConfigError("not a mission archive of this mslv version (expected tag " + std::string(kTag) + ")");
  Mission m;
  visit(r, m);
  if (r.pos != bytes.size()) throw ConfigError("mission archive: " + std::to_string(bytes.size() - r.pos) + " bytes left over");
  return m;
}

}  // namespace mslv
