// TOML mission files -> Mission. The only translation unit that includes the TOML parser.
#include "mslv/io/mission_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "mslv/core/errors.hpp"
#include "mslv/io/csv_table.hpp"

namespace mslv {
namespace {

namespace fs = std::filesystem;

struct Context {
  std::string file;
  fs::path base_dir;
  std::map<std::string, int> lines;  // key path -> line, for validation messages
};

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string quote_node(const toml::node& n) {
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  std::ostringstream os;
  n.visit([&](auto&& v) { os << v; });
  return (n.is_string() ? "string " : n.is_boolean() ? "boolean " : "") + os.str();
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

/// A TOML table being read: typed accessors that record lines and remember which keys were
/// asked for, so that `finish()` can reject the rest with a suggestion.
class Table {
 public:
  Table(const toml::table& t, std::string path, Context& ctx) : t_(t), path_(std::move(path)), ctx_(ctx) {
    ctx_.lines.emplace(path_, line(t_));
  }

  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const std::string& path() const { return path_; }
  static int line(const toml::node& n) { return static_cast<int>(n.source().begin.line); }
  int line_of(const std::string& k) const {
    const toml::node* n = t_.get(k);
    return n ? line(*n) : line(t_);
  }

  [[noreturn]] void fail(const std::string& k, const std::string& msg) const {
    throw ConfigError(msg, ctx_.file, key(k), line_of(k));
  }

  bool has(const std::string& k) {
    known_.insert(k);
    return t_.get(k) != nullptr;
  }
  const toml::node* node(const std::string& k) {
    known_.insert(k);
    const toml::node* n = t_.get(k);
    if (n) ctx_.lines[key(k)] = line(*n);
    return n;
  }

  std::optional<double> maybe_number(const std::string& k, const std::string& unit) {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_number()) fail(k, "expected a number" + (unit.empty() ? "" : " in " + unit) + ", got " + quote_node(*n));
    const double v = n->value<double>().value_or(NAN);
    if (!std::isfinite(v)) fail(k, "expected a finite number, got " + fmt(v));
    return v;
  }
  double number(const std::string& k, double def, const std::string& unit) {
    return maybe_number(k, unit).value_or(def);
  }
  double required_number(const std::string& k, const std::string& unit) {
    auto v = maybe_number(k, unit);
    if (!v) fail(k, "missing required key (a number in " + unit + ")");
    return *v;
  }
  std::optional<std::string> maybe_string(const std::string& k) {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(k, "expected a string, got " + quote_node(*n));
    return n->value<std::string>().value_or("");
  }
  std::string choice(const std::string& k, const std::string& def, const std::vector<std::string>& allowed) {
    const auto v = maybe_string(k);
    if (!v) {
      if (def.empty()) fail(k, "missing required key (one of " + join(allowed) + ")");
      return def;
    }
    if (std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
      fail(k, "unknown value \"" + *v + "\": allowed are " + join(allowed) + suggest(*v, allowed));
    return *v;
  }
  bool boolean(const std::string& k, bool def) {
    const toml::node* n = node(k);
    if (!n) return def;
    if (!n->is_boolean()) fail(k, "expected true or false, got " + quote_node(*n));
    return n->value<bool>().value_or(def);
  }
  std::optional<Table> table(const std::string& k) {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_table()) fail(k, "expected a table, got " + quote_node(*n));
    return Table(*n->as_table(), key(k), ctx_);
  }
  std::vector<Table> tables(const std::string& k) {
    std::vector<Table> out;
    const toml::node* n = node(k);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(k, "expected an array of tables ([[" + key(k) + "]]), got " + quote_node(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table* t = (*a)[i].as_table();
      if (!t) fail(k, "element " + std::to_string(i + 1) + " is not a table");
      out.emplace_back(*t, key(k) + "[" + std::to_string(i + 1) + "]", ctx_);
    }
    return out;
  }
  std::vector<double> numbers(const std::string& k, const std::string& unit) {
    std::vector<double> out;
    const toml::node* n = node(k);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(k, "expected an array of numbers in " + unit + ", got " + quote_node(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = (*a)[i];
      if (!e.is_number()) fail(k, "element " + std::to_string(i + 1) + ": expected a number in " + unit + ", got " + quote_node(e));
      out.push_back(e.value<double>().value_or(NAN));
    }
    return out;
  }
  std::vector<std::string> strings(const std::string& k) {
    std::vector<std::string> out;
    const toml::node* n = node(k);
    if (!n) return out;
    if (n->is_string()) return {n->value<std::string>().value_or("")};
    const toml::array* a = n->as_array();
    if (!a) fail(k, "expected a string or an array of strings, got " + quote_node(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (!(*a)[i].is_string()) fail(k, "element " + std::to_string(i + 1) + " is not a string");
      out.push_back((*a)[i].value<std::string>().value_or(""));
    }
    return out;
  }
  /// A file named by key `k`, resolved against the mission's folder.
  std::string file(const std::string& k) {
    const auto s = maybe_string(k);
    if (!s) fail(k, "missing required key (a file name)");
    const fs::path p(*s);
    return (p.is_absolute() ? p : ctx_.base_dir / p).lexically_normal().string();
  }
  /// Reads a CSV named by key `k`; table errors are reported with this key and line too.
  CsvTable csv(const std::string& k, const std::vector<std::string>& required, const std::vector<std::string>& optional = {}) {
    const std::string path = file(k);
    try {
      return read_csv_table(path, required, optional);
    } catch (const ConfigError& e) {
      throw ConfigError(e.what() + std::string(" (table named by ") + key(k) + " at " + ctx_.file + ":" +
                            std::to_string(line_of(k)) + ")", "", "", 0);
    }
  }

  /// Rejects keys that no accessor asked for.
  void finish() const {
    for (auto&& [k, v] : t_) {
      const std::string name(k.str());
      if (known_.count(name)) continue;
      std::vector<std::string> known(known_.begin(), known_.end());
      throw ConfigError("unknown key '" + name + "'" + suggest(name, known) +
                            " (allowed here: " + join(known) + ")", ctx_.file, key(name), line(v));
    }
  }

  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }
  static std::string suggest(const std::string& word, const std::vector<std::string>& options) {
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const auto& o : options) {
      const std::size_t d = edit_distance(word, o);
      if (d < best_d) { best_d = d; best = o; }
    }
    if (best.empty() || best_d > std::max<std::size_t>(2, word.size() / 3)) return "";
    return "; did you mean '" + best + "'?";
  }

 private:
  const toml::table& t_;
  std::string path_;
  Context& ctx_;
  std::set<std::string> known_;
};

double deg(double v) { return v * kDegToRad; }

// ---- sections -------------------------------------------------------------------------------

void read_earth(Table t, EarthConstants& e) {
  e.radius_m = t.number("radius_m", e.radius_m, "m");
  e.mu_m3ps2 = t.number("mu_m3_s2", e.mu_m3ps2, "m^3/s^2");
  e.rotation_radps = t.number("rotation_rad_s", e.rotation_radps, "rad/s");
  e.g0_mps2 = t.number("g0_m_s2", e.g0_mps2, "m/s^2");
  t.finish();
}

void read_launch(Table t, LaunchSite& l) {
  l.latitude_rad = deg(t.number("latitude_deg", 0.0, "deg"));
  l.longitude_rad = deg(t.number("longitude_deg", 0.0, "deg"));
  l.altitude_m = t.number("altitude_m", 0.0, "m");
  l.azimuth_rad = deg(t.number("azimuth_deg", 90.0, "deg"));
  t.finish();
}

AtmosphereConfig read_atmosphere(Table t) {
  const std::string model = t.choice("model", "us76", {"us76", "exponential", "table"});
  AtmosphereConfig out;
  if (model == "us76") {
    out = Us76AtmosphereConfig{};
  } else if (model == "exponential") {
    ExponentialAtmosphereConfig c;
    if (t.has("layers")) {
      c.layers.clear();
      for (auto& l : t.tables("layers")) {
        ExponentialLayer layer;
        layer.base_alt_m = l.number("base_alt_m", 0.0, "m");
        layer.density_kgpm3 = l.required_number("density_kg_m3", "kg/m^3");
        layer.scale_height_m = l.required_number("scale_height_m", "m");
        l.finish();
        c.layers.push_back(layer);
      }
    }
    out = c;
  } else {
    TableAtmosphereConfig c;
    const CsvTable csv = t.csv("file", {"alt_m", "density_kg_m3", "pressure_Pa", "temperature_K"});
    c.source = csv.path;
    c.alt_m = csv.column("alt_m");
    c.density_kgpm3 = csv.column("density_kg_m3");
    c.pressure_Pa = csv.column("pressure_Pa");
    c.temperature_K = csv.column("temperature_K");
    out = c;
  }
  t.finish();
  return out;
}

GravityConfig read_gravity(Table t, const EarthConstants& earth) {
  const std::string model = t.choice("model", "igf1980", {"igf1980", "point_mass", "inverse_square", "j2"});
  GravityConfig out;
  if (model == "igf1980") out = Igf1980GravityConfig{};
  if (model == "point_mass") out = PointMassGravityConfig{};
  if (model == "inverse_square") {
    InverseSquareGravityConfig c;
    c.g0_mps2 = t.number("g0_m_s2", c.g0_mps2, "m/s^2");
    c.radius_m = t.number("radius_m", earth.radius_m, "m");
    out = c;
  }
  if (model == "j2") {
    J2GravityConfig c;
    c.j2 = t.number("j2", c.j2, "-");
    out = c;
  }
  t.finish();
  return out;
}

Table1D table1d(const CsvTable& csv, const std::string& x, const std::string& y, double y_scale = 1.0) {
  std::vector<double> ys = csv.column(y);
  for (double& v : ys) v *= y_scale;
  try {
    return Table1D(csv.column(x), ys, csv.path);
  } catch (const ConfigError& e) {
    throw ConfigError(e.what());
  }
}

AerodynamicsConfig read_aero(Table t) {
  AerodynamicsConfig a;
  const std::string drag = t.choice("drag", "paper", {"paper", "constant", "table"});
  if (drag == "paper") a.drag = PaperDragConfig{};
  if (drag == "constant") a.drag = ConstantDragConfig{t.required_number("cd", "-")};
  if (drag == "table") {
    TableDragConfig c;
    const CsvTable csv = t.csv("file", {"mach", "cd"}, {"alpha_deg"});
    c.source = csv.path;
    const auto& names = csv.names;
    if (std::find(names.begin(), names.end(), "alpha_deg") == names.end()) {
      c.cd = table1d(csv, "mach", "cd");
    } else {  // long format: every (mach, alpha) pair of a full grid, any order
      std::vector<double> machs = csv.column("mach"), alphas = csv.column("alpha_deg");
      std::sort(machs.begin(), machs.end());
      machs.erase(std::unique(machs.begin(), machs.end()), machs.end());
      std::sort(alphas.begin(), alphas.end());
      alphas.erase(std::unique(alphas.begin(), alphas.end()), alphas.end());
      if (machs.size() * alphas.size() != csv.rows())
        throw ConfigError("C_D(M, alpha) table must hold every pair of its " + std::to_string(machs.size()) +
                          " Mach numbers and " + std::to_string(alphas.size()) + " angles once (has " +
                          std::to_string(csv.rows()) + " rows)", csv.path);
      std::vector<double> z(csv.rows(), NAN);
      for (std::size_t r = 0; r < csv.rows(); ++r) {
        const auto i = static_cast<std::size_t>(std::lower_bound(machs.begin(), machs.end(), csv.column("mach")[r]) - machs.begin());
        const auto j = static_cast<std::size_t>(std::lower_bound(alphas.begin(), alphas.end(), csv.column("alpha_deg")[r]) - alphas.begin());
        if (!std::isnan(z[i * alphas.size() + j]))
          throw ConfigError("duplicate (mach, alpha_deg) pair", csv.path, "", csv.lines[r]);
        z[i * alphas.size() + j] = csv.column("cd")[r];
      }
      for (double& al : alphas) al *= kDegToRad;
      c.cd = Table2D(machs, alphas, z, csv.path);
    }
    a.drag = c;
  }
  if (t.has("lift_slope_file")) {
    a.lift_slope_per_rad = table1d(t.csv("lift_slope_file", {"mach", "cl_alpha_per_rad"}), "mach", "cl_alpha_per_rad");
    if (t.has("lift_slope_per_rad")) t.fail("lift_slope_per_rad", "give lift_slope_per_rad or lift_slope_file, not both");
  } else if (auto v = t.maybe_number("lift_slope_per_rad", "1/rad")) {
    a.lift_slope_per_rad = Table1D({0.0}, {*v});
  }
  t.finish();
  return a;
}

StageConfig read_stage(Table t, std::size_t index) {
  StageConfig s;
  s.name = t.maybe_string("name").value_or("stage" + std::to_string(index + 1));
  s.inert_mass_kg = t.required_number("inert_mass_kg", "kg");
  s.propellant_mass_kg = t.required_number("propellant_mass_kg", "kg");
  s.isp_vac_s = t.required_number("isp_vac_s", "s");
  const bool has_const = t.has("thrust_vac_N"), has_curve = t.has("thrust_curve");
  if (has_const && has_curve) t.fail("thrust_curve", "give thrust_vac_N or thrust_curve, not both");
  if (has_curve) {
    const CsvTable csv = t.csv("thrust_curve", {"time_s", "thrust_vac_N"});
    s.thrust_source = csv.path;
    s.thrust_vac_N = table1d(csv, "time_s", "thrust_vac_N");
  } else {
    s.thrust_vac_N = Table1D({0.0}, {t.required_number("thrust_vac_N", "N")});
  }
  const bool ae = t.has("nozzle_exit_area_m2"), de = t.has("nozzle_exit_diameter_m");
  if (ae && de) t.fail("nozzle_exit_diameter_m", "give nozzle_exit_area_m2 or nozzle_exit_diameter_m, not both");
  if (de) {
    const double d = t.required_number("nozzle_exit_diameter_m", "m");
    if (!(d >= 0.0)) t.fail("nozzle_exit_diameter_m", "invalid value " + fmt(d) + ": must be >= 0");
    s.nozzle_exit_area_m2 = 0.25 * kPi * d * d;
  } else {
    s.nozzle_exit_area_m2 = t.number("nozzle_exit_area_m2", 0.0, "m^2");
  }
  s.exit_area_factor = t.number("nozzle_area_factor", 1.0, "-");
  const bool ar = t.has("reference_area_m2"), di = t.has("diameter_m");
  if (ar && di) t.fail("diameter_m", "give reference_area_m2 or diameter_m, not both");
  if (!ar && !di) t.fail("diameter_m", "missing: give diameter_m or reference_area_m2");
  if (di) {
    const double d = t.required_number("diameter_m", "m");
    if (!(d > 0.0)) t.fail("diameter_m", "invalid value " + fmt(d) + ": must be > 0");
    s.reference_area_m2 = 0.25 * kPi * d * d;
  } else {
    s.reference_area_m2 = t.required_number("reference_area_m2", "m^2");
  }
  if (auto a = t.table("aero")) s.aerodynamics = read_aero(*a);
  t.finish();
  return s;
}

void read_vehicle(Table t, VehicleConfig& v) {
  v.payload_mass_kg = t.number("payload_mass_kg", 0.0, "kg");
  std::size_t i = 0;
  for (auto& s : t.tables("stage")) v.stages.push_back(read_stage(s, i++));
  for (auto& j : t.tables("jettison")) {
    JettisonItemConfig item;
    item.name = j.maybe_string("name").value_or("");
    item.mass_kg = j.required_number("mass_kg", "kg");
    j.finish();
    v.jettison_items.push_back(item);
  }
  t.finish();
}

std::vector<Trigger> read_triggers(Table t) {
  std::vector<Trigger> out;
  auto flag = [&](const std::string& k, Trigger::Kind kind) {
    if (!t.has(k)) return;
    if (!t.boolean(k, false)) t.fail(k, "set it to true or leave it out");
    out.push_back({kind, 0.0});
  };
  auto value = [&](const std::string& k, Trigger::Kind kind, const std::string& unit) {
    if (auto v = t.maybe_number(k, unit)) out.push_back({kind, *v});
  };
  flag("depletion", Trigger::Kind::kDepletion);
  value("duration_s", Trigger::Kind::kDuration, "s");
  value("time_s", Trigger::Kind::kTime, "s");
  value("altitude_m", Trigger::Kind::kAltitude, "m");
  value("speed_m_s", Trigger::Kind::kSpeed, "m/s");
  value("dynamic_pressure_below_Pa", Trigger::Kind::kDynamicPressureBelow, "Pa");
  value("heat_flux_below_W_m2", Trigger::Kind::kHeatFluxBelow, "W/m^2");
  flag("apogee", Trigger::Kind::kApogee);
  value("apogee_altitude_m", Trigger::Kind::kApogeeAltitude, "m");
  t.finish();
  return out;
}

SteeringConfig read_steering(Table t) {
  const std::string law = t.choice("law", "", {"vertical", "gravity_turn", "gamma_program", "alpha_program",
                                              "attitude_table", "external"});
  SteeringConfig out;
  if (law == "vertical") out = VerticalRiseConfig{};
  if (law == "gravity_turn") out = GravityTurnConfig{};
  if (law == "external") out = ExternalSteeringConfig{};
  if (law == "gamma_program") {
    GammaProgramConfig g;
    g.mu1 = t.required_number("mu1", "-");
    g.mu2 = t.required_number("mu2", "-");
    if (auto v = t.maybe_number("gamma_start_deg", "deg")) g.gamma_start_rad = deg(*v);
    g.gamma_end_rad = deg(t.required_number("gamma_end_deg", "deg"));
    g.alpha_max_rad = deg(t.number("alpha_max_deg", 0.0, "deg"));
    g.tracking_time_s = t.number("tracking_time_s", g.tracking_time_s, "s");
    out = g;
  }
  if (law == "alpha_program") {
    AlphaProgramConfig a;
    a.alpha_m_rad = deg(t.required_number("alpha_m_deg", "deg"));
    a.a_ps = t.required_number("a_per_s", "1/s");
    if (auto v = t.maybe_number("t1_s", "s")) a.t1_s = *v;
    out = a;
  }
  if (law == "attitude_table") {
    AttitudeTableConfig a;
    std::vector<double> time, pitch, yaw;
    if (t.has("file")) {
      const CsvTable csv = t.csv("file", {"time_s", "pitch_deg"}, {"yaw_deg"});
      time = csv.column("time_s");
      pitch = csv.column("pitch_deg");
      if (std::find(csv.names.begin(), csv.names.end(), "yaw_deg") != csv.names.end()) yaw = csv.column("yaw_deg");
    } else {
      time = t.numbers("time_s", "s");
      pitch = t.numbers("pitch_deg", "deg");
      yaw = t.numbers("yaw_deg", "deg");
      if (time.empty()) t.fail("time_s", "missing: give time_s and pitch_deg arrays, or file");
    }
    for (double& v : pitch) v *= kDegToRad;
    for (double& v : yaw) v *= kDegToRad;
    try {
      a.pitch_rad = Table1D(time, pitch, "pitch_deg against time_s");
      if (!yaw.empty()) a.yaw_rad = Table1D(time, yaw, "yaw_deg against time_s");
    } catch (const ConfigError& e) {
      t.fail("pitch_deg", e.what());
    }
    out = a;
  }
  t.finish();
  return out;
}

void read_flight(Table t, FlightPlan& f) {
  f.max_time_s = t.number("max_time_s", f.max_time_s, "s");
  f.impact_altitude_m = t.number("impact_altitude_m", f.impact_altitude_m, "m");
  f.min_perigee_altitude_m = t.number("min_perigee_altitude_m", f.min_perigee_altitude_m, "m");
  std::size_t i = 0;
  for (auto& p : t.tables("phase")) {
    PhaseConfig ph;
    ph.name = p.maybe_string("name").value_or("phase" + std::to_string(i + 1));
    ph.thrust = p.boolean("thrust", false);
    ph.pitch_kick_rad = deg(p.number("pitch_kick_deg", 0.0, "deg"));
    ph.separate = p.boolean("separate", false);
    ph.jettison = p.strings("jettison");
    if (auto e = p.table("end")) ph.end = read_triggers(*e);
    if (auto s = p.table("steering")) ph.steering = read_steering(*s);
    else ph.steering = i == 0 ? SteeringConfig{VerticalRiseConfig{}} : SteeringConfig{GravityTurnConfig{}};
    p.finish();
    f.phases.push_back(ph);
    ++i;
  }
  for (auto& j : t.tables("jettison")) {
    JettisonEventConfig ev;
    ev.item = j.maybe_string("item").value_or("");
    if (ev.item.empty()) j.fail("item", "missing required key (the name of a [[vehicle.jettison]] item)");
    auto w = j.table("when");
    if (!w) j.fail("when", "missing required key (a condition, e.g. when = { heat_flux_below_W_m2 = 1135 })");
    const auto triggers = read_triggers(*w);
    if (triggers.size() != 1) j.fail("when", "give exactly one condition (got " + std::to_string(triggers.size()) + ")");
    ev.when = triggers.front();
    j.finish();
    f.jettison_events.push_back(ev);
  }
  t.finish();
}

void read_integrator(Table t, IntegratorSettings& s) {
  const std::string method = t.choice("method", "adams", {"adams", "bdf"});
  s.method = method == "bdf" ? IntegratorSettings::Method::kBdf : IntegratorSettings::Method::kAdams;
  s.rtol = t.number("rtol", s.rtol, "-");
  s.atol_scale = t.number("atol_scale", s.atol_scale, "-");
  s.max_step_s = t.number("max_step_s", s.max_step_s, "s");
  const double steps = t.number("max_steps", static_cast<double>(s.max_steps), "-");
  if (!(steps >= 1.0 && steps <= 1e9 && std::floor(steps) == steps))
    t.fail("max_steps", "invalid value " + fmt(steps) + ": must be a whole number between 1 and 1e9");
  s.max_steps = static_cast<long>(steps);
  t.finish();
}

Mission read_root(const toml::table& root, Context& ctx) {
  Mission m;
  m.source_file = ctx.file;
  Table t(root, "", ctx);
  m.name = t.maybe_string("name").value_or(fs::path(ctx.file).stem().string());
  t.maybe_string("description");
  if (auto s = t.table("earth")) read_earth(*s, m.earth);
  if (auto s = t.table("launch")) read_launch(*s, m.launch);
  if (auto s = t.table("atmosphere")) m.atmosphere = read_atmosphere(*s);
  if (auto s = t.table("gravity")) m.gravity = read_gravity(*s, m.earth);
  if (auto s = t.table("vehicle")) read_vehicle(*s, m.vehicle);
  else t.fail("vehicle", "missing required table [vehicle]");
  if (auto s = t.table("flight")) read_flight(*s, m.flight);
  else t.fail("flight", "missing required table [flight]");
  if (auto s = t.table("integrator")) read_integrator(*s, m.integrator);
  if (auto s = t.table("output")) {
    m.output.dt_s = s->number("dt_s", m.output.dt_s, "s");
    s->finish();
  }
  t.finish();
  try {
    validate(m);
  } catch (const ConfigError& e) {
    std::string k = e.key();
    int line = 0;
    while (!k.empty()) {  // nearest recorded key on the path
      auto it = ctx.lines.find(k);
      if (it != ctx.lines.end()) { line = it->second; break; }
      const auto dot = k.find_last_of('.');
      k = dot == std::string::npos ? "" : k.substr(0, dot);
    }
    throw ConfigError(e.detail(), ctx.file, e.key(), line);
  }
  return m;
}

Mission parse(const std::string& text, Context& ctx) {
  toml::table root;
  try {
    root = toml::parse(text, ctx.file);
  } catch (const toml::parse_error& e) {
    throw ConfigError("TOML syntax error: " + std::string(e.description()), ctx.file, "",
                      static_cast<int>(e.source().begin.line));
  }
  return read_root(root, ctx);
}

}  // namespace

Mission load_mission(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot open mission file", path);
  std::ostringstream ss;
  ss << in.rdbuf();
  Context ctx;
  ctx.file = path;
  ctx.base_dir = fs::path(path).parent_path();
  if (ctx.base_dir.empty()) ctx.base_dir = ".";
  return parse(ss.str(), ctx);
}

Mission load_mission_string(const std::string& toml_text, const std::string& base_dir, const std::string& name) {
  Context ctx;
  ctx.file = name;
  ctx.base_dir = base_dir;
  return parse(toml_text, ctx);
}

}  // namespace mslv
