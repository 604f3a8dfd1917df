// TOML mission files -> Mission. The only translation unit that includes the TOML parser.
#include "mslv/io/mission_loader.hpp"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "mslv/core/errors.hpp"
#include "mslv/environment/earth_orientation.hpp"
#include "mslv/analysis/sensitivity.hpp"
#include "mslv/campaign/dispersion.hpp"
#include "input_file.hpp"
#include "physical_limits.hpp"
#include "mslv/io/csv_table.hpp"
#include "mslv/simulation/mission_parameters.hpp"
#include "suggestion.hpp"

namespace mslv {
namespace {

namespace fs = std::filesystem;

using limits::kMaxDiameter_m;  // diameters are checked as diameters, not as the areas they become

struct Context {
  std::string file;
  fs::path base_dir;
  std::map<std::string, int> lines;  // key path -> line, for validation messages
  std::vector<std::string> inputs;   // files read: the mission file, then each table
  LoadOptions options;
};

std::string quote_node(const toml::node& n) {
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  if (n.is_string()) return "string \"" + excerpt(n.value<std::string>().value_or(""), 60) + "\"";
  std::ostringstream os;
  n.visit([&](auto&& v) { os << v; });
  return (n.is_boolean() ? "boolean " : "") + os.str();
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

using Keys = std::vector<std::string>;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

using detail::suggest;

/// A TOML table being read: typed accessors that record lines and remember which keys were
/// asked for, so that `finish()` can reject the rest with a suggestion. `schema` lists every key
/// the table can hold under any choice (of model, law, ...); a key of the schema that the chosen
/// variant does not read is reported as "does not apply", any other as unknown.
class Table {
 public:
  Table(const toml::table& t, std::string path, Context& ctx, const Keys& schema)
      : t_(t), path_(std::move(path)), ctx_(ctx), schema_(schema.begin(), schema.end()) {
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
  /// Reports required key `k` as missing, unless an unknown key of this table looks like a
  /// misspelling of it: then that key is reported, with the suggestion.
  [[noreturn]] void missing(const std::string& k, const std::string& what) const {
    for (auto&& [name, v] : t_) {
      const std::string n(name.str());
      if (known_.count(n) || schema_.count(n)) continue;
      if (!suggest(n, {k}).empty())
        throw ConfigError("unknown key '" + n + "'" + suggest(n, {k}) + " (" + k + " is required here: " + what + ")",
                          ctx_.file, key(n), line(v));
    }
    fail(k, "missing required key (" + what + ")");
  }
  /// A problem in the table file named by key `k`: reported at the file's line `csv_line` when
  /// there is one, else at the key's line in the mission file.
  [[noreturn]] void table_fail(const std::string& k, const std::string& csv_path, const std::string& msg,
                               int csv_line) const {
    if (csv_line > 0)
      throw ConfigError(msg + " (table given at " + ctx_.file + ":" + std::to_string(line_of(k)) + ")", csv_path,
                        key(k), csv_line);
    throw ConfigError(csv_path + ": " + msg, ctx_.file, key(k), line_of(k));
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
    if (!n->is_number()) fail(k, "expected a number" + in_unit(unit) + ", got " + quote_node(*n));
    const double v = n->value<double>().value_or(NAN);
    if (!std::isfinite(v)) fail(k, "expected a finite number" + in_unit(unit) + ", got " + fmt(v));
    return v;
  }
  double number(const std::string& k, double def, const std::string& unit) {
    return maybe_number(k, unit).value_or(def);
  }
  double required_number(const std::string& k, const std::string& unit) {
    auto v = maybe_number(k, unit);
    if (!v) missing(k, "a number" + in_unit(unit));
    return *v;
  }
  /// A date and time as ISO 8601 text: a string as written, or a TOML offset date-time
  /// (epoch_utc = 2026-12-17T09:30:00Z) formatted as one; "" when the key is absent.
  std::string date_time(const std::string& k) {
    const toml::node* n = node(k);
    if (!n) return "";
    if (n->is_string()) return n->value<std::string>().value_or("");
    if (const auto* dt = n->as_date_time()) {
      const toml::date_time& v = dt->get();
      if (!v.offset) fail(k, "a local date-time has no time zone: add \"Z\" for UTC or an offset such as \"+01:00\"");
      char buf[64];
      const int off = v.offset->minutes;
      std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%09u%c%02d:%02d", static_cast<int>(v.date.year),
                    static_cast<int>(v.date.month), static_cast<int>(v.date.day), static_cast<int>(v.time.hour),
                    static_cast<int>(v.time.minute), static_cast<int>(v.time.second), static_cast<unsigned>(v.time.nanosecond),
                    off < 0 ? '-' : '+', std::abs(off) / 60, std::abs(off) % 60);
      return buf;
    }
    fail(k, "expected a date and time (2026-12-17T09:30:00Z, quoted or not), got " + quote_node(*n));
  }
  std::optional<std::string> maybe_string(const std::string& k) {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(k, "expected a string, got " + quote_node(*n));
    return n->value<std::string>().value_or("");
  }
  /// A string from `allowed`; `def` empty makes the key required. Remembers the choice for the
  /// "does not apply" message of finish().
  std::string choice(const std::string& k, const std::string& def, const std::vector<std::string>& allowed) {
    const toml::node* n = node(k);
    std::string v = def;
    if (!n) {
      if (def.empty()) missing(k, "one of " + join(allowed));
    } else {
      if (!n->is_string()) fail(k, "expected a string, one of " + join(allowed) + "; got " + quote_node(*n));
      v = n->value<std::string>().value_or("");
      if (std::find(allowed.begin(), allowed.end(), v) == allowed.end())
        fail(k, "unknown value \"" + v + "\": allowed are " + join(allowed) + suggest(v, allowed));
    }
    selector_ = k + " = \"" + v + "\"";
    return v;
  }
  bool boolean(const std::string& k, bool def) {
    const toml::node* n = node(k);
    if (!n) return def;
    if (!n->is_boolean()) fail(k, "expected true or false, got " + quote_node(*n));
    return n->value<bool>().value_or(def);
  }
  std::optional<Table> table(const std::string& k, const Keys& schema) {
    const toml::node* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_table()) fail(k, "expected a table, got " + quote_node(*n));
    return Table(*n->as_table(), key(k), ctx_, schema);
  }
  std::vector<Table> tables(const std::string& k, const Keys& schema) {
    std::vector<Table> out;
    const toml::node* n = node(k);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(k, "expected an array of tables ([[" + key(k) + "]]), got " + quote_node(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string ki = key(k) + "[" + std::to_string(i + 1) + "]";
      const toml::table* t = (*a)[i].as_table();
      if (!t) throw ConfigError("expected a table, got " + quote_node((*a)[i]), ctx_.file, ki, line((*a)[i]));
      out.emplace_back(*t, ki, ctx_, schema);
    }
    return out;
  }
  std::vector<double> numbers(const std::string& k, const std::string& unit) {
    std::vector<double> out;
    const toml::node* n = node(k);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(k, "expected an array of numbers" + in_unit(unit) + ", got " + quote_node(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = (*a)[i];
      const std::string at = "element " + std::to_string(i + 1) + ": ";
      if (!e.is_number()) fail(k, at + "expected a number" + in_unit(unit) + ", got " + quote_node(e));
      const double v = e.value<double>().value_or(NAN);
      if (!std::isfinite(v)) fail(k, at + "expected a finite number" + in_unit(unit) + ", got " + fmt(v));
      out.push_back(v);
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
      if (!(*a)[i].is_string())
        fail(k, "element " + std::to_string(i + 1) + ": expected a string, got " + quote_node((*a)[i]));
      out.push_back((*a)[i].value<std::string>().value_or(""));
    }
    return out;
  }
  /// A file named by key `k`, resolved against the mission's folder.
  std::string file(const std::string& k) {
    const auto s = maybe_string(k);
    if (!s) missing(k, "a file name");
    if (s->empty()) fail(k, "empty file name");
    const fs::path p(*s);
    const fs::path resolved = (p.is_absolute() ? p : ctx_.base_dir / p).lexically_normal();
    if (ctx_.options.confine_tables) {
      // Inside the mission's folder after resolving "..", links and the like.
      std::error_code e1, e2;
      const fs::path real = fs::weakly_canonical(fs::absolute(resolved), e1);
      fs::path base = fs::weakly_canonical(fs::absolute(ctx_.base_dir), e2);
      if (base.filename().empty()) base = base.parent_path();  // "dir/" -> "dir"
      const auto mis = std::mismatch(base.begin(), base.end(), real.begin(), real.end());
      if (e1 || e2 || mis.first != base.end())
        fail(k, "table path \"" + excerpt(*s, 60) + "\" is outside the mission's folder " + base.string() +
                    " (tables of an untrusted mission must be inside it)");
    }
    return resolved.string();
  }
  /// Reads a CSV named by key `k`; its errors carry this key (see table_fail for the place).
  CsvTable csv(const std::string& k, const std::vector<std::string>& required, const std::vector<std::string>& optional = {}) {
    const std::string path = file(k);
    ctx_.inputs.push_back(path);
    try {
      return read_csv_table(path, required, optional);
    } catch (const ConfigError& e) {
      table_fail(k, path, e.detail(), e.line());
    }
  }

  /// Rejects keys that no accessor asked for.
  void finish() const {
    for (auto&& [k, v] : t_) {
      const std::string name(k.str());
      if (known_.count(name)) continue;
      const std::vector<std::string> used(known_.begin(), known_.end());
      if (schema_.count(name))
        throw ConfigError("key '" + name + "' does not apply " + (selector_.empty() ? "here" : "with " + selector_) +
                              " (keys used here: " + join(used) + ")",
                          ctx_.file, key(name), line(v));
      throw ConfigError("unknown key '" + name + "'" + suggest(name, used) + " (allowed here: " + join(used) + ")",
                        ctx_.file, key(name), line(v));
    }
  }

 private:
  static std::string in_unit(const std::string& unit) { return unit.empty() || unit == "-" ? "" : " in " + unit; }

  const toml::table& t_;
  std::string path_;
  Context& ctx_;
  std::set<std::string> schema_;
  std::set<std::string> known_;
  std::string selector_;
};

// ---- schemas: every key a table can hold ---------------------------------------------------
const Keys kRootKeys = {"name", "description", "earth", "launch", "atmosphere", "gravity", "wind",
                        "vehicle", "flight", "integrator", "output", "target", "optimise",
                        "dispersion", "correlation"};
const Keys kDispersionKeys = {"path", "distribution", "mode", "mean", "sigma", "truncate_sigma", "min", "max",
                              "values", "weights"};
const Keys kEarthKeys = {"shape", "radius_m", "mu_m3_s2", "rotation_rad_s", "g0_m_s2"};
const Keys kLaunchKeys = {"latitude_deg", "longitude_deg", "altitude_m", "azimuth_deg", "speed_m_s",
                          "flight_path_angle_deg", "epoch_utc"};
const Keys kAtmosphereKeys = {"model", "layers", "file"};
const Keys kLayerKeys = {"base_alt_m", "density_kg_m3", "scale_height_m"};
const Keys kGravityKeys = {"model", "g0_m_s2", "radius_m", "j2", "j3", "j4"};
const Keys kWindKeys = {"speed_m_s", "from_azimuth_deg", "file", "speed_scale", "direction_offset_deg", "gust", "turbulence"};
const Keys kGustKeys = {"base_alt_m", "thickness_m", "speed_m_s", "from_azimuth_deg"};
const Keys kTurbulenceKeys = {"model", "sigma_m_s", "scale_length_m", "min_wavelength_m", "top_alt_m", "seed", "modes"};
const Keys kVehicleKeys = {"payload_mass_kg", "nose_radius_m", "stage", "jettison"};
const Keys kStageKeys = {"name", "inert_mass_kg", "propellant_mass_kg", "isp_vac_s", "thrust_vac_N", "thrust_curve",
                         "nozzle_exit_area_m2", "nozzle_exit_diameter_m", "nozzle_area_factor",
                         "reference_area_m2", "diameter_m", "aero", "drop", "thrust_scale",
                         "burn_time_scale"};
const Keys kAeroKeys = {"drag", "cd", "file", "lift_slope_per_rad", "lift_slope_file", "lift_file", "cd_scale"};
const Keys kItemKeys = {"name", "mass_kg", "drop"};
const Keys kDropKeys = {"cd", "area_m2"};
const Keys kFlightKeys = {"max_time_s", "impact_altitude_m", "min_perigee_altitude_m", "phase", "jettison"};
const Keys kPhaseKeys = {"name", "thrust", "pitch_kick_deg", "separate", "jettison", "terminate", "end", "steering",
                         "max_thrust_accel_g", "throttle_curve"};
const Keys kTriggerKeys = {"depletion", "duration_s", "time_s", "altitude_m", "speed_m_s",
                           "dynamic_pressure_below_Pa", "heat_flux_below_W_m2", "apogee", "apogee_altitude_m",
                           "perigee_altitude_m"};
const Keys kSteeringKeys = {"law", "mu1", "mu2", "gamma_start_deg", "gamma_end_deg", "alpha_max_deg",
                            "tracking_time_s", "alpha_m_deg", "a_per_s", "t1_s", "file", "time_s",
                            "pitch_deg", "yaw_deg", "pitch_start_deg", "b_per_s"};
const Keys kJettisonEventKeys = {"item", "when"};
const Keys kIntegratorKeys = {"method",    "engine",      "formulation", "rtol",     "atol_scale",
                              "max_step_s", "max_steps",  "max_order", "integrals_in_error_test",
                              "drop_rtol"};
const Keys kOutputKeys = {"dt_s", "record_trajectory", "columns", "drop_impacts", "step_maxima"};

// ---- checks on table columns, reported at the row's line -----------------------------------
void increasing(const Table& t, const std::string& k, const CsvTable& csv, const std::string& col) {
  const auto& c = csv.column(col);
  for (std::size_t r = 1; r < c.size(); ++r)
    if (!(c[r] > c[r - 1]))
      t.table_fail(k, csv.path, "column '" + col + "' must increase strictly: " + fmt(c[r]) + " follows " +
                                    fmt(c[r - 1]) + " (line " + std::to_string(csv.lines[r - 1]) + ")",
                   csv.lines[r]);
}
template <class Pred>
void each_row(const Table& t, const std::string& k, const CsvTable& csv, const std::string& col, Pred ok,
              const std::string& allowed) {
  const auto& c = csv.column(col);
  for (std::size_t r = 0; r < c.size(); ++r)
    if (!ok(c[r])) t.table_fail(k, csv.path, "column '" + col + "': invalid value " + fmt(c[r]) + ": must be " + allowed, csv.lines[r]);
}
bool is_non_negative(double v) { return v >= 0.0; }
bool is_throttle(double v) { return v >= 0.0 && v <= 1.0; }
// The ranges validate() applies to the same values (physical_limits.hpp), checked here per row so
// that the message names the table's line.
bool is_drag_coefficient(double v) { return v >= 0.0 && v <= limits::kMaxDragCoefficient; }
bool is_lift_slope(double v) { return std::abs(v) <= limits::kMaxLiftSlope_per_rad; }
bool is_wind_speed(double v) { return v >= 0.0 && v <= 1000.0; }
bool is_azimuth(double v) { return v >= -360.0 && v <= 360.0; }
bool is_lift_angle(double v) { return v >= 0.0 && v <= 90.0; }
bool is_lift_coefficient(double v) { return std::abs(v) <= 100.0; }
bool is_thrust(double v) { return v >= 0.0 && v <= limits::kMaxThrust_N; }
bool is_table_altitude(double v) { return v >= limits::kMinTableAltitude_m && v <= limits::kMaxTableAltitude_m; }
bool is_density(double v) { return v > 0.0 && v <= limits::kMaxDensity_kgpm3; }
bool is_pressure(double v) { return v > 0.0 && v <= limits::kMaxPressure_Pa; }
bool is_temperature(double v) { return v > 0.0 && v <= limits::kMaxTemperature_K; }

/// y(x) from two columns of the table named by `k`; x must increase strictly.
Table1D table1d(const Table& t, const std::string& k, const CsvTable& csv, const std::string& x, const std::string& y) {
  increasing(t, k, csv, x);
  try {
    return Table1D(csv.column(x), csv.column(y), csv.path);
  } catch (const ConfigError& e) {
    t.table_fail(k, csv.path, e.detail(), 0);
  }
}

double deg(double v) { return v * kDegToRad; }

// ---- sections -------------------------------------------------------------------------------

void read_earth(Table t, EarthConstants& e) {
  const std::string shape = t.choice("shape", "sphere", {"sphere", "wgs84"});
  e.flattening = shape == "wgs84" ? kWgs84Flattening : 0.0;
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
  l.speed_mps = t.number("speed_m_s", 0.0, "m/s");
  l.flight_path_angle_rad = deg(t.number("flight_path_angle_deg", 90.0, "deg"));
  l.epoch_utc = t.date_time("epoch_utc");
  if (!l.epoch_utc.empty()) {
    std::string why;
    if (!parse_utc_julian_date(l.epoch_utc, why)) t.fail("epoch_utc", "invalid launch epoch \"" + l.epoch_utc + "\": " + why);
  }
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
      for (auto& l : t.tables("layers", kLayerKeys)) {
        ExponentialLayer layer;
        layer.base_alt_m = l.number("base_alt_m", 0.0, "m");
        layer.density_kgpm3 = l.required_number("density_kg_m3", "kg/m^3");
        layer.scale_height_m = l.required_number("scale_height_m", "m");
        l.finish();
        c.layers.push_back(layer);
      }
      if (c.layers.empty()) t.fail("layers", "empty: give at least one layer, or leave layers out for the paper's two-layer fit");
    }
    out = c;
  } else {
    TableAtmosphereConfig c;
    const CsvTable csv = t.csv("file", {"alt_m", "density_kg_m3", "pressure_Pa", "temperature_K"});
    if (csv.rows() < 2) t.table_fail("file", csv.path, "an atmosphere table needs at least two altitude rows", 0);
    increasing(t, "file", csv, "alt_m");
    each_row(t, "file", csv, "alt_m", is_table_altitude, "between -1e6 and 1e9 m");
    each_row(t, "file", csv, "density_kg_m3", is_density, "> 0 and <= 1000 kg/m^3");
    each_row(t, "file", csv, "pressure_Pa", is_pressure, "> 0 and <= 1e8 Pa");
    each_row(t, "file", csv, "temperature_K", is_temperature, "> 0 and <= 1e5 K");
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
  const std::string model = t.choice("model", "j2", {"igf1980", "point_mass", "inverse_square", "j2", "zonal"});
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
  if (model == "zonal") {  // J2 to J4, WGS-84's EGM96 values by default
    J2GravityConfig c;
    c.j2 = t.number("j2", kWgs84J2, "-");
    c.j3 = t.number("j3", kWgs84J3, "-");
    c.j4 = t.number("j4", kWgs84J4, "-");
    out = c;
  }
  t.finish();
  return out;
}

WindConfig read_wind(Table t) {
  WindConfig w;
  if (t.has("file")) {
    if (t.has("speed_m_s") || t.has("from_azimuth_deg"))
      t.fail("file", "give a wind profile (file) or a constant wind (speed_m_s, from_azimuth_deg), not both");
    const CsvTable csv = t.csv("file", {"alt_m", "speed_m_s", "from_azimuth_deg"});
    increasing(t, "file", csv, "alt_m");
    each_row(t, "file", csv, "alt_m", is_table_altitude, "between -1e6 and 1e9 m");
    each_row(t, "file", csv, "speed_m_s", is_wind_speed, ">= 0 and <= 1000 m/s");
    each_row(t, "file", csv, "from_azimuth_deg", is_azimuth, "between -360 and 360 deg");
    w.source = csv.path;
    w.alt_m = csv.column("alt_m");
    w.speed_mps = csv.column("speed_m_s");
    for (double a : csv.column("from_azimuth_deg")) w.from_azimuth_rad.push_back(deg(a));
  } else if (t.has("speed_m_s") || t.has("from_azimuth_deg")) {
    w.alt_m = {0.0};
    w.speed_mps = {t.required_number("speed_m_s", "m/s")};
    w.from_azimuth_rad = {deg(t.required_number("from_azimuth_deg", "deg"))};
  }
  w.speed_scale = t.number("speed_scale", w.speed_scale, "-");
  w.direction_offset_rad = deg(t.number("direction_offset_deg", 0.0, "deg"));
  for (auto& g : t.tables("gust", kGustKeys)) {
    DiscreteGust gust;
    gust.base_alt_m = g.required_number("base_alt_m", "m");
    gust.thickness_m = g.required_number("thickness_m", "m");
    gust.speed_mps = g.required_number("speed_m_s", "m/s");
    gust.from_azimuth_rad = deg(g.required_number("from_azimuth_deg", "deg"));
    g.finish();
    w.gusts.push_back(gust);
  }
  if (auto u = t.table("turbulence", kTurbulenceKeys)) {
    u->choice("model", "dryden", {"dryden"});
    DrydenTurbulenceSpec d;
    d.sigma_mps = u->required_number("sigma_m_s", "m/s");
    d.scale_length_m = u->number("scale_length_m", d.scale_length_m, "m");
    d.min_wavelength_m = u->number("min_wavelength_m", d.min_wavelength_m, "m");
    d.top_alt_m = u->number("top_alt_m", d.top_alt_m, "m");
    const double seed = u->number("seed", 1.0, "-");
    if (!(seed >= 0.0 && seed <= 9007199254740992.0 && seed == std::floor(seed)))
      u->fail("seed", "expected a whole number from 0 to 2^53, got " + fmt(seed));
    d.seed = static_cast<std::uint64_t>(seed);
    const double modes = u->number("modes", d.modes, "-");
    if (!(modes >= 1.0 && modes <= 100000.0 && modes == std::floor(modes)))
      u->fail("modes", "expected a whole number from 1 to 100000, got " + fmt(modes));
    d.modes = static_cast<int>(modes);
    u->finish();
    w.turbulence = d;
  }
  t.finish();
  return w;
}

/// A table of `value` against Mach (rows) and angle of attack (columns, alpha_deg in the file,
/// radians in the table) from a CSV in long format: every (mach, alpha_deg) pair of a full
/// grid, one per row, any order. `what` names the table in messages ("C_D(M, alpha)").
Table2D read_mach_alpha_table(Table& t, const std::string& key, const CsvTable& csv, const std::string& value,
                              const std::string& what) {
  const auto& mach_col = csv.column("mach");
  const auto& alpha_col = csv.column("alpha_deg");
  std::vector<double> machs = mach_col, alphas = alpha_col;
  std::sort(machs.begin(), machs.end());
  machs.erase(std::unique(machs.begin(), machs.end()), machs.end());
  std::sort(alphas.begin(), alphas.end());
  alphas.erase(std::unique(alphas.begin(), alphas.end()), alphas.end());
  const std::size_t na = alphas.size();
  std::vector<double> z(machs.size() * na, NAN);
  std::vector<int> first_line(z.size(), 0);
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const auto i = static_cast<std::size_t>(std::lower_bound(machs.begin(), machs.end(), mach_col[r]) - machs.begin());
    const auto j = static_cast<std::size_t>(std::lower_bound(alphas.begin(), alphas.end(), alpha_col[r]) - alphas.begin());
    if (first_line[i * na + j] > 0)
      t.table_fail(key, csv.path,
                   "duplicate point mach = " + fmt(mach_col[r]) + ", alpha_deg = " + fmt(alpha_col[r]) +
                       " (first given at line " + std::to_string(first_line[i * na + j]) + ")",
                   csv.lines[r]);
    z[i * na + j] = csv.column(value)[r];
    first_line[i * na + j] = csv.lines[r];
  }
  for (std::size_t i = 0; i < machs.size(); ++i)
    for (std::size_t j = 0; j < na; ++j)
      if (first_line[i * na + j] == 0)
        t.table_fail(key, csv.path,
                     what + " table lacks the point mach = " + fmt(machs[i]) + ", alpha_deg = " + fmt(alphas[j]) +
                         ": the long format needs every pair of its " + std::to_string(machs.size()) +
                         " Mach numbers and " + std::to_string(na) + " angles (" +
                         std::to_string(machs.size() * na) + " rows), it has " + std::to_string(csv.rows()) + " rows",
                     0);
  for (double& al : alphas) al *= kDegToRad;
  try {
    return Table2D(machs, alphas, z, csv.path);
  } catch (const ConfigError& e) {
    t.table_fail(key, csv.path, e.detail(), 0);
  }
}

AerodynamicsConfig read_aero(Table t) {
  AerodynamicsConfig a;
  a.cd_scale = t.number("cd_scale", a.cd_scale, "-");
  const std::string drag = t.choice("drag", "paper", {"paper", "constant", "table"});
  if (drag == "paper") a.drag = PaperDragConfig{};
  if (drag == "constant") a.drag = ConstantDragConfig{t.required_number("cd", "-")};
  if (drag == "table") {
    TableDragConfig c;
    const CsvTable csv = t.csv("file", {"mach", "cd"}, {"alpha_deg"});
    c.source = csv.path;
    each_row(t, "file", csv, "mach", is_non_negative, ">= 0");
    each_row(t, "file", csv, "cd", is_drag_coefficient, "between 0 and 100");
    const auto& names = csv.names;
    if (std::find(names.begin(), names.end(), "alpha_deg") == names.end()) {
      c.cd = table1d(t, "file", csv, "mach", "cd");
    } else {
      c.cd = read_mach_alpha_table(t, "file", csv, "cd", "C_D(M, alpha)");
    }
    a.drag = c;
  }
  const bool slope_file = t.has("lift_slope_file"), slope_value = t.has("lift_slope_per_rad");
  if (slope_file && slope_value) t.fail("lift_slope_per_rad", "give lift_slope_per_rad or lift_slope_file, not both");
  if (t.has("lift_file")) {
    if (slope_file || slope_value)
      t.fail("lift_file", "give a lift table (lift_file) or a lift-curve slope (lift_slope_per_rad, lift_slope_file), not both");
    const CsvTable csv = t.csv("lift_file", {"mach", "alpha_deg", "cl"});
    each_row(t, "lift_file", csv, "mach", is_non_negative, ">= 0");
    each_row(t, "lift_file", csv, "alpha_deg", is_lift_angle, "between 0 and 90 deg (C_L is odd in alpha: give alpha >= 0)");
    each_row(t, "lift_file", csv, "cl", is_lift_coefficient, "between -100 and 100");
    const auto& alpha_col = csv.column("alpha_deg");
    for (std::size_t r = 0; r < csv.rows(); ++r)
      if (alpha_col[r] == 0.0 && csv.column("cl")[r] != 0.0)
        t.table_fail("lift_file", csv.path, "C_L at alpha_deg = 0 must be 0 (odd in alpha), got " + fmt(csv.column("cl")[r]),
                     csv.lines[r]);
    if (*std::min_element(alpha_col.begin(), alpha_col.end()) != 0.0)
      t.table_fail("lift_file", csv.path, "the table must start at alpha_deg = 0 (C_L = 0 there)", 0);
    a.lift_source = csv.path;
    a.lift_coefficient = read_mach_alpha_table(t, "lift_file", csv, "cl", "C_L(M, alpha)");
  }
  if (slope_file) {
    const CsvTable csv = t.csv("lift_slope_file", {"mach", "cl_alpha_per_rad"});
    each_row(t, "lift_slope_file", csv, "cl_alpha_per_rad", is_lift_slope, "between -100 and 100 1/rad");
    a.lift_slope_per_rad = table1d(t, "lift_slope_file", csv, "mach", "cl_alpha_per_rad");
  } else if (auto v = t.maybe_number("lift_slope_per_rad", "1/rad")) {
    a.lift_slope_per_rad = Table1D({0.0}, {*v});
  }
  t.finish();
  return a;
}

/// `drop = { cd = ..., area_m2 = ... }` of a stage or an item (values checked by validate()).
DropConfig read_drop(Table& t) {
  DropConfig d;
  if (auto k = t.table("drop", kDropKeys)) {
    d.cd = k->maybe_number("cd", "");
    d.area_m2 = k->maybe_number("area_m2", "m^2");
    k->finish();
  }
  return d;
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
    each_row(t, "thrust_curve", csv, "time_s", is_non_negative, ">= 0 (burn time since ignition)");
    each_row(t, "thrust_curve", csv, "thrust_vac_N", is_thrust, "between 0 and 1e9 N");
    s.thrust_source = csv.path;
    s.thrust_vac_N = table1d(t, "thrust_curve", csv, "time_s", "thrust_vac_N");
  } else if (has_const) {
    s.thrust_vac_N = Table1D({0.0}, {t.required_number("thrust_vac_N", "N")});
  } else {
    t.missing("thrust_vac_N", "a number in N, or thrust_curve = a CSV file");
  }
  const bool ae = t.has("nozzle_exit_area_m2"), de = t.has("nozzle_exit_diameter_m");
  if (ae && de) t.fail("nozzle_exit_diameter_m", "give nozzle_exit_area_m2 or nozzle_exit_diameter_m, not both");
  if (de) {
    const double d = t.required_number("nozzle_exit_diameter_m", "m");
    if (!(d >= 0.0 && d <= kMaxDiameter_m))
      t.fail("nozzle_exit_diameter_m", "invalid value " + fmt(d) + ": must be between 0 and " + fmt(kMaxDiameter_m) + " m");
    s.nozzle_exit_area_m2 = 0.25 * kPi * d * d;
  } else {
    s.nozzle_exit_area_m2 = t.number("nozzle_exit_area_m2", 0.0, "m^2");
  }
  s.exit_area_factor = t.number("nozzle_area_factor", 1.0, "-");
  s.thrust_scale = t.number("thrust_scale", s.thrust_scale, "-");
  s.burn_time_scale = t.number("burn_time_scale", s.burn_time_scale, "-");
  const bool ar = t.has("reference_area_m2"), di = t.has("diameter_m");
  if (ar && di) t.fail("diameter_m", "give reference_area_m2 or diameter_m, not both");
  if (!ar && !di) t.missing("diameter_m", "a number in m, or reference_area_m2 in m^2");
  if (di) {
    const double d = t.required_number("diameter_m", "m");
    if (!(d > 0.0 && d <= kMaxDiameter_m))
      t.fail("diameter_m", "invalid value " + fmt(d) + ": must be > 0 and <= " + fmt(kMaxDiameter_m) + " m");
    s.reference_area_m2 = 0.25 * kPi * d * d;
  } else {
    s.reference_area_m2 = t.required_number("reference_area_m2", "m^2");
  }
  if (auto a = t.table("aero", kAeroKeys)) s.aerodynamics = read_aero(*a);
  s.drop = read_drop(t);
  t.finish();
  return s;
}

void read_vehicle(Table t, VehicleConfig& v) {
  v.payload_mass_kg = t.number("payload_mass_kg", 0.0, "kg");
  v.nose_radius_m = t.number("nose_radius_m", v.nose_radius_m, "m");
  std::size_t i = 0;
  for (auto& s : t.tables("stage", kStageKeys)) v.stages.push_back(read_stage(s, i++));
  for (auto& j : t.tables("jettison", kItemKeys)) {
    JettisonItemConfig item;
    item.name = j.maybe_string("name").value_or("");
    if (item.name.empty()) j.missing("name", "a non-empty string, used by jettison lists and [[flight.jettison]]");
    item.mass_kg = j.required_number("mass_kg", "kg");
    item.drop = read_drop(j);
    j.finish();
    v.jettison_items.push_back(item);
  }
  t.finish();
}

std::vector<Trigger> read_triggers(Table t) {
  std::vector<Trigger> out;
  auto flag = [&](const std::string& k, Trigger::Kind kind) {
    if (!t.has(k)) return;
    if (!t.boolean(k, false)) t.fail(k, k + " = false is not allowed: set it to true or leave the key out");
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
  value("perigee_altitude_m", Trigger::Kind::kPerigeeAltitude, "m");
  t.finish();
  return out;
}

SteeringConfig read_steering(Table t) {
  const std::string law = t.choice("law", "", {"vertical", "gravity_turn", "gamma_program", "alpha_program",
                                              "attitude_table", "external", "linear_tangent", "sampled"});
  SteeringConfig out;
  if (law == "vertical") out = VerticalRiseConfig{};
  if (law == "gravity_turn") out = GravityTurnConfig{};
  if (law == "external") out = ExternalSteeringConfig{};
  if (law == "sampled") out = SampledSteeringConfig{};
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
  if (law == "linear_tangent") {
    LinearTangentConfig l;
    l.pitch_start_rad = deg(t.required_number("pitch_start_deg", "deg"));
    l.a_per_s = t.required_number("a_per_s", "1/s");
    l.b_per_s = t.number("b_per_s", 0.0, "1/s");
    out = l;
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
    std::string what = "pitch_deg against time_s";
    const bool has_file = t.has("file");
    const bool has_arrays = t.has("time_s") || t.has("pitch_deg") || t.has("yaw_deg");
    if (has_file && has_arrays)
      t.fail(t.has("time_s") ? "time_s" : t.has("pitch_deg") ? "pitch_deg" : "yaw_deg",
             "give file or the time_s/pitch_deg (/yaw_deg) arrays, not both");
    if (has_file) {
      const CsvTable csv = t.csv("file", {"time_s", "pitch_deg"}, {"yaw_deg"});
      increasing(t, "file", csv, "time_s");
      time = csv.column("time_s");
      pitch = csv.column("pitch_deg");
      if (std::find(csv.names.begin(), csv.names.end(), "yaw_deg") != csv.names.end()) yaw = csv.column("yaw_deg");
      what = csv.path;
    } else {
      time = t.numbers("time_s", "s");
      pitch = t.numbers("pitch_deg", "deg");
      yaw = t.numbers("yaw_deg", "deg");
      if (time.empty()) t.missing("time_s", "an array of times in s with pitch_deg beside it, or file = a CSV file");
      if (pitch.size() != time.size())
        t.fail("pitch_deg", "has " + std::to_string(pitch.size()) + " values, time_s has " + std::to_string(time.size()) +
                                ": give one pitch angle per time");
      if (!yaw.empty() && yaw.size() != time.size())
        t.fail("yaw_deg", "has " + std::to_string(yaw.size()) + " values, time_s has " + std::to_string(time.size()) +
                              ": give one yaw angle per time, or leave yaw_deg out");
      for (std::size_t i = 1; i < time.size(); ++i)
        if (!(time[i] > time[i - 1]))
          t.fail("time_s", "element " + std::to_string(i + 1) + ": " + fmt(time[i]) + " follows " + fmt(time[i - 1]) +
                               ": times must increase strictly");
    }
    for (double& v : pitch) v *= kDegToRad;
    for (double& v : yaw) v *= kDegToRad;
    a.pitch_rad = Table1D(time, pitch, what);
    if (!yaw.empty()) a.yaw_rad = Table1D(time, yaw, what);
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
  for (auto& p : t.tables("phase", kPhaseKeys)) {
    PhaseConfig ph;
    ph.name = p.maybe_string("name").value_or("phase" + std::to_string(i + 1));
    ph.thrust = p.boolean("thrust", false);
    ph.pitch_kick_rad = deg(p.number("pitch_kick_deg", 0.0, "deg"));
    ph.separate = p.boolean("separate", false);
    ph.jettison = p.strings("jettison");
    ph.terminate = p.boolean("terminate", false);
    ph.max_thrust_accel_g = p.number("max_thrust_accel_g", 0.0, "g");
    if (p.has("throttle_curve")) {
      const CsvTable csv = p.csv("throttle_curve", {"time_s", "throttle"});
      each_row(p, "throttle_curve", csv, "time_s", is_non_negative, ">= 0 (time since the phase began)");
      each_row(p, "throttle_curve", csv, "throttle", is_throttle, "between 0 and 1");
      ph.throttle_source = csv.path;
      ph.throttle_curve = table1d(p, "throttle_curve", csv, "time_s", "throttle");
    }
    if (auto e = p.table("end", kTriggerKeys)) ph.end = read_triggers(*e);
    if (auto s = p.table("steering", kSteeringKeys)) ph.steering = read_steering(*s);
    else ph.steering = i == 0 ? SteeringConfig{VerticalRiseConfig{}} : SteeringConfig{GravityTurnConfig{}};
    p.finish();
    f.phases.push_back(ph);
    ++i;
  }
  for (auto& j : t.tables("jettison", kJettisonEventKeys)) {
    JettisonEventConfig ev;
    ev.item = j.maybe_string("item").value_or("");
    if (ev.item.empty()) j.missing("item", "the name of a [[vehicle.jettison]] item");
    auto w = j.table("when", kTriggerKeys);
    if (!w) j.missing("when", "a condition, e.g. when = { heat_flux_below_W_m2 = 1135 }");
    const auto triggers = read_triggers(*w);
    if (triggers.size() != 1)
      j.fail("when", "give exactly one condition (got " + std::to_string(triggers.size()) + "), one of " +
                         join(kTriggerKeys));
    ev.when = triggers.front();
    j.finish();
    f.jettison_events.push_back(ev);
  }
  t.finish();
}

void read_integrator(Table t, IntegratorSettings& s) {
  const std::string method = t.choice("method", "adams", {"adams", "bdf"});
  s.method = method == "bdf" ? IntegratorSettings::Method::kBdf : IntegratorSettings::Method::kAdams;
  const std::string engine = t.choice("engine", "mslv", {"mslv", "cvode"});
  s.engine = engine == "cvode" ? IntegratorSettings::Engine::kCvode : IntegratorSettings::Engine::kMslv;
  const std::string formulation = t.choice("formulation", "flight_path", {"flight_path", "inertial"});
  s.formulation = formulation == "inertial" ? IntegratorSettings::Formulation::kInertial
                                            : IntegratorSettings::Formulation::kFlightPath;
  s.rtol = t.number("rtol", s.rtol, "-");
  s.drop_rtol = t.number("drop_rtol", s.drop_rtol, "-");
  s.atol_scale = t.number("atol_scale", s.atol_scale, "-");
  s.max_step_s = t.number("max_step_s", s.max_step_s, "s");
  const double steps = t.number("max_steps", static_cast<double>(s.max_steps), "-");
  if (!(steps >= 1.0 && steps <= 1e9 && std::floor(steps) == steps))
    t.fail("max_steps", "invalid value " + fmt(steps) + ": must be a whole number between 1 and 1e9");
  s.max_steps = static_cast<long>(steps);
  const double order = t.number("max_order", 0.0, "-");
  const double order_cap = s.method == IntegratorSettings::Method::kBdf ? 5.0 : 12.0;
  if (!(order >= 0.0 && order <= order_cap && std::floor(order) == order))
    t.fail("max_order", "invalid value " + fmt(order) + ": must be a whole number from 1 to " + fmt(order_cap) +
                            " for method = \"" + method + "\" (0 = that maximum)");
  s.max_order = static_cast<int>(order);
  s.integrals_in_error_test = t.boolean("integrals_in_error_test", s.integrals_in_error_test);
  t.finish();
}

std::vector<FreeParameterConfig> read_free(Table& t, const Mission& m) {
  std::vector<FreeParameterConfig> out;
  if (!t.has("free")) t.missing("free", "an array of free parameters, e.g. free = [{ path = \"launch.azimuth_deg\", min = 80, max = 100 }]");
  for (auto& f : t.tables("free", {"path", "min", "max"})) {
    FreeParameterConfig p;
    p.path = f.maybe_string("path").value_or("");
    if (p.path.empty()) f.missing("path", "a key path such as \"vehicle.payload_mass_kg\"");
    p.lower = f.number("min", p.lower, "");
    p.upper = f.number("max", p.upper, "");
    try {
      find_parameter(m, p.path);
    } catch (const ConfigError& e) {
      f.fail("path", "\"" + p.path + "\" is " + e.detail());
    }
    if (!(p.lower <= p.upper)) f.fail("min", "min " + fmt(p.lower) + " is above max " + fmt(p.upper));
    f.finish();
    out.push_back(p);
  }
  if (out.empty()) t.fail("free", "needs at least one free parameter");
  return out;
}

/// The conditions (`name = value` or `{ value, tolerance }`) and bounds (`{ min, max }`) of a
/// design table, keyed by output name.
void read_conditions(Table& t, std::vector<OutputConditionConfig>& eq, std::vector<OutputBoundConfig>* bounds) {
  for (int i = 0; i < kFlightOutputCount; ++i) {
    const std::string name = flight_output_name(static_cast<FlightOutput>(i));
    const toml::node* n = t.node(name);
    if (!n) continue;
    if (n->is_number()) {
      eq.push_back({name, t.required_number(name, ""), 0.0});
      continue;
    }
    auto c = t.table(name, {"value", "tolerance", "min", "max"});
    if (!c) t.fail(name, "expected a number (the target value) or a table { value = ..., tolerance = ... }" +
                             std::string(bounds ? " or { min = ..., max = ... }" : ""));
    if (c->has("value")) {
      OutputConditionConfig k{name, c->required_number("value", ""), c->number("tolerance", 0.0, "")};
      if (!(k.tolerance >= 0.0)) c->fail("tolerance", "must be >= 0 (0 = the default tolerance)");
      eq.push_back(k);
    } else if (bounds && (c->has("min") || c->has("max"))) {
      OutputBoundConfig b{name};
      b.lower = c->number("min", b.lower, "");
      b.upper = c->number("max", b.upper, "");
      bounds->push_back(b);
    } else {
      c->missing("value", bounds ? "the target value, or min/max bounds" : "the target value");
    }
    c->finish();
  }
}

Keys design_keys(std::initializer_list<const char*> own) {
  Keys k(own.begin(), own.end());
  for (int i = 0; i < kFlightOutputCount; ++i) k.push_back(flight_output_name(static_cast<FlightOutput>(i)));
  return k;
}

void read_target(Table t, Mission& m) {
  TargetConfig c;
  c.free = read_free(t, m);
  read_conditions(t, c.conditions, nullptr);
  if (c.conditions.empty()) t.missing("perigee_alt_m", "at least one end condition, e.g. perigee_alt_m = 500e3");
  const double it = t.number("max_iterations", c.max_iterations, "");
  if (!(it >= 1 && it <= 1000 && std::floor(it) == it)) t.fail("max_iterations", "must be a whole number from 1 to 1000");
  c.max_iterations = static_cast<int>(it);
  t.finish();
  m.target = c;
}

void read_optimise(Table t, Mission& m) {
  OptimiseConfig c;
  const auto mx = t.maybe_string("maximise"), mn = t.maybe_string("minimise");
  if (mx && mn) t.fail("minimise", "give maximise or minimise, not both");
  if (!mx && !mn) t.missing("maximise", "the objective: a key path (\"vehicle.payload_mass_kg\") or an output (\"mass_kg\")");
  c.maximise = mx.has_value();
  c.objective = mx ? *mx : *mn;
  const std::string ok = c.maximise ? "maximise" : "minimise";
  bool is_output = false;
  for (int i = 0; i < kFlightOutputCount; ++i) is_output |= c.objective == flight_output_name(static_cast<FlightOutput>(i));
  if (!is_output) {
    try {
      find_parameter(m, c.objective);
    } catch (const ConfigError& e) {
      t.fail(ok, "\"" + c.objective + "\" is neither an output nor a mission field: " + e.detail());
    }
  }
  c.free = read_free(t, m);
  read_conditions(t, c.conditions, &c.constraints);
  c.method = t.choice("method", "slsqp", {"slsqp", "differential_evolution"});
  const double it = t.number("max_iterations", c.max_iterations, "");
  if (!(it >= 1 && it <= 100000 && std::floor(it) == it)) t.fail("max_iterations", "must be a whole number from 1 to 100000");
  c.max_iterations = static_cast<int>(it);
  t.finish();
  m.optimise = c;
}

void read_dispersions(Table& t, Mission& m) {
  using D = DispersionConfig::Distribution;
  using M = DispersionConfig::Mode;
  for (auto& e : t.tables("dispersion", kDispersionKeys)) {
    DispersionConfig d;
    d.path = e.maybe_string("path").value_or("");
    if (d.path.empty()) e.missing("path", "the key path of the field, e.g. \"vehicle.stage[1].isp_vac_s\" ([*] for every index)");
    const std::string mode = e.choice("mode", "additive", {"additive", "multiplicative", "absolute"});
    d.mode = mode == "additive" ? M::kAdditive : mode == "multiplicative" ? M::kMultiplicative : M::kAbsolute;
    const std::string dist = e.choice("distribution", "normal", {"normal", "uniform", "choice"});
    const std::string unit = d.mode == M::kMultiplicative ? "" : "the path's unit";
    if (dist == "normal") {
      d.distribution = D::kNormal;
      d.sigma = e.required_number("sigma", unit);
      d.mean = e.number("mean", d.mode == M::kAbsolute ? NAN : 0.0, unit);
      if (d.mode == M::kAbsolute && std::isnan(d.mean)) e.missing("mean", "the mean value (mode = \"absolute\")");
      d.truncation_sigma = e.number("truncate_sigma", d.truncation_sigma, "");
    } else if (dist == "uniform") {
      d.distribution = D::kUniform;
      d.lower = e.required_number("min", unit);
      d.upper = e.required_number("max", unit);
    } else {
      d.distribution = D::kChoice;
      if (!e.has("values")) e.missing("values", "the values to choose from, e.g. values = [1.0, 2.0]");
      d.values = e.numbers("values", unit);
      d.weights = e.numbers("weights", "");
    }
    e.finish();
    m.dispersions.push_back(d);
  }
  for (auto& c : t.tables("correlation", {"paths", "coefficient"})) {
    const std::vector<std::string> p = c.strings("paths");
    if (!c.has("paths")) c.missing("paths", "the two key paths, e.g. paths = [\"vehicle.stage[1].isp_vac_s\", \"vehicle.stage[1].thrust_vac_N\"]");
    if (p.size() != 2) c.fail("paths", "expected two key paths, got " + std::to_string(p.size()));
    m.correlations.push_back({p[0], p[1], c.required_number("coefficient", "")});
    c.finish();
  }
}

/// Runs `check` (validation of what was read); its ConfigError gets the file and the line of
/// the nearest key on its path that the reader recorded.
template <class F>
void check_at_lines(const Context& ctx, F&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    std::string k = e.key();
    int line = 0;
    while (!k.empty()) {  // nearest recorded key on the path
      auto it = ctx.lines.find(k);
      if (it != ctx.lines.end() && it->second > 0) { line = it->second; break; }
      const auto dot = k.find_last_of('.');
      k = dot == std::string::npos ? "" : k.substr(0, dot);
    }
    throw ConfigError(e.detail(), ctx.file, e.key(), line);
  }
}

Mission read_root(const toml::table& root, Context& ctx) {
  Mission m;
  m.source_file = ctx.file;
  Table t(root, "", ctx, kRootKeys);
  m.name = t.maybe_string("name").value_or(fs::path(ctx.file).stem().string());
  t.maybe_string("description");
  if (auto s = t.table("earth", kEarthKeys)) read_earth(*s, m.earth);
  if (auto s = t.table("launch", kLaunchKeys)) read_launch(*s, m.launch);
  if (auto s = t.table("atmosphere", kAtmosphereKeys)) m.atmosphere = read_atmosphere(*s);
  if (auto s = t.table("gravity", kGravityKeys)) m.gravity = read_gravity(*s, m.earth);
  if (auto s = t.table("wind", kWindKeys)) m.wind = read_wind(*s);
  if (auto s = t.table("vehicle", kVehicleKeys)) read_vehicle(*s, m.vehicle);
  else t.missing("vehicle", "the table [vehicle] with its [[vehicle.stage]] entries");
  if (auto s = t.table("flight", kFlightKeys)) read_flight(*s, m.flight);
  else t.missing("flight", "the table [flight] with its [[flight.phase]] entries");
  if (auto s = t.table("integrator", kIntegratorKeys)) read_integrator(*s, m.integrator);
  if (auto s = t.table("output", kOutputKeys)) {
    m.output.dt_s = s->number("dt_s", m.output.dt_s, "s");
    m.output.record_trajectory = s->boolean("record_trajectory", m.output.record_trajectory);
    m.output.columns = s->strings("columns");  // names checked by validate()
    m.output.drop_impacts = s->boolean("drop_impacts", m.output.drop_impacts);
    m.output.step_maxima = s->boolean("step_maxima", m.output.step_maxima);
    s->finish();
  }
  if (auto s = t.table("target", design_keys({"free", "max_iterations"}))) read_target(*s, m);
  if (auto s = t.table("optimise", design_keys({"free", "maximise", "minimise", "method", "max_iterations"}))) read_optimise(*s, m);
  read_dispersions(t, m);
  t.finish();
  m.input_files = ctx.inputs;
  check_at_lines(ctx, [&] {
    validate(m);
    if (!m.dispersions.empty() || !m.correlations.empty()) DispersionSampler check(m);
  });
  return m;
}

/// What the TOML parser must not see: the offset and a description of the first problem, or
/// offset npos. toml++ 3.3 has undefined behaviour on some input that is valid UTF-8: it reaches
/// __builtin_unreachable on a non-ASCII bare key ("\xd0\x9d") and recurses once per part of a
/// dotted key (a stack overflow at some 50 000 parts). TOML allows no non-ASCII byte outside
/// strings and comments, and no mission key has more than a few parts, so both are refused here.
struct TomlProblem {
  std::size_t offset = std::string::npos;
  std::string what;
};
constexpr int kMaxKeyParts = 32;
TomlProblem precheck_toml(const std::string& text) {
  enum class In { kCode, kComment, kBasic, kLiteral, kMultiBasic, kMultiLiteral } in = In::kCode;
  const std::size_t n = text.size();
  auto at = [&](std::size_t i, const char* s) { return text.compare(i, std::strlen(s), s) == 0; };
  int dots = 0;  // '.' outside strings since the last separator: the parts of one key, minus one
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    switch (in) {
      case In::kCode:
        if (static_cast<unsigned char>(c) >= 0x80)
          return {i, "a non-ASCII character outside a string or comment; TOML keys and values other than strings are ASCII"};
        if (c == '.' && ++dots >= kMaxKeyParts)
          return {i, "a dotted key of more than " + std::to_string(kMaxKeyParts) + " parts"};
        if (c == '=' || c == '\n' || c == ',' || c == '[' || c == ']' || c == '{' || c == '}') dots = 0;
        if (c == '#') {
          in = In::kComment;
        } else if (at(i, "\"\"\"")) {
          in = In::kMultiBasic;
          i += 2;
        } else if (at(i, "'''")) {
          in = In::kMultiLiteral;
          i += 2;
        } else if (c == '"') {
          in = In::kBasic;
        } else if (c == '\'') {
          in = In::kLiteral;
        }
        break;
      case In::kComment:
        if (c == '\n') {
          in = In::kCode;
          dots = 0;
        }
        break;
      case In::kBasic:
        if (c == '\\') ++i;
        else if (c == '"' || c == '\n') in = In::kCode;  // a newline: unterminated, the parser says so
        break;
      case In::kLiteral:
        if (c == '\'' || c == '\n') in = In::kCode;
        break;
      case In::kMultiBasic:
        if (c == '\\') {
          ++i;
        } else if (at(i, "\"\"\"")) {
          i += 2;
          while (i + 1 < n && text[i + 1] == '"') ++i;  // up to two quotes may end the content
          in = In::kCode;
        }
        break;
      case In::kMultiLiteral:
        if (at(i, "'''")) {
          i += 2;
          while (i + 1 < n && text[i + 1] == '\'') ++i;
          in = In::kCode;
        }
        break;
    }
  }
  return {};
}

/// Line (1-based) and column (1-based, in bytes) of `offset` in `text`.
std::pair<int, std::size_t> line_and_column(const std::string& text, std::size_t offset) {
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  const auto nl = offset == 0 ? std::string::npos : text.rfind('\n', offset - 1);
  return {line, offset - (nl == std::string::npos ? 0 : nl + 1) + 1};
}

toml::table parse_toml(const std::string& file_text, Context& ctx) {
  // A UTF-8 byte-order mark (some Windows editors write one) is not part of the TOML.
  const std::string text = file_text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? file_text.substr(3) : file_text;
  // toml++ has undefined behaviour on some malformed input, so the encoding is checked first.
  auto refuse = [&](std::size_t offset, const std::string& what) {
    const auto [line, column] = line_and_column(text, offset);
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[offset]));
    throw ConfigError(what + " (byte " + byte + " at column " + std::to_string(column) + ")", ctx.file, "", line);
  };
  if (const auto bad = invalid_utf8_offset(text); bad != std::string::npos)
    refuse(bad, "not valid UTF-8; a mission file must be UTF-8 text");
  if (const TomlProblem p = precheck_toml(text); p.offset != std::string::npos) refuse(p.offset, p.what);
  toml::table root;
  try {
    root = toml::parse(text, ctx.file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError("TOML syntax error (column " + std::to_string(b.column) + "): " + std::string(e.description()),
                      ctx.file, "", static_cast<int>(b.line));
  }
  return root;
}

Mission parse(const std::string& file_text, Context& ctx) { return read_root(parse_toml(file_text, ctx), ctx); }

}  // namespace

Mission load_mission(const std::string& path, const LoadOptions& options) {
  const std::string text = read_input_file(path, kMaxMissionFileBytes, "mission file");
  Context ctx;
  ctx.options = options;
  ctx.file = path;
  ctx.inputs.push_back(path);
  ctx.base_dir = fs::path(path).parent_path();
  if (ctx.base_dir.empty()) ctx.base_dir = ".";
  return parse(text, ctx);
}

namespace {
/// Text given in memory is held to the size limit of a mission file.
void check_text_size(const std::string& text, const char* what, const std::string& name) {
  if (text.size() > kMaxMissionFileBytes)
    throw ConfigError(std::string(what) + " text is " + std::to_string(text.size()) + " bytes; the limit is " +
                          std::to_string(kMaxMissionFileBytes),
                      name);
}
}  // namespace

Mission load_mission_string(const std::string& toml_text, const std::string& base_dir, const std::string& name,
                            const LoadOptions& options) {
  check_text_size(toml_text, "mission", name);
  Context ctx;
  ctx.options = options;
  ctx.file = name;
  ctx.base_dir = base_dir;
  return parse(toml_text, ctx);
}

void load_dispersions_string(Mission& mission, const std::string& toml_text, const std::string& name) {
  check_text_size(toml_text, "dispersion", name);
  Context ctx;
  ctx.file = name;
  const toml::table root = parse_toml(toml_text, ctx);
  Mission m = mission;
  m.dispersions.clear();
  m.correlations.clear();
  Table t(root, "", ctx, {"dispersion", "correlation"});
  read_dispersions(t, m);
  t.finish();
  check_at_lines(ctx, [&] { DispersionSampler check(m); });
  mission.dispersions = std::move(m.dispersions);
  mission.correlations = std::move(m.correlations);
}

}  // namespace mslv
