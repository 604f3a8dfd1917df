// Mission-file errors: every malformed input gives a ConfigError naming the key path, the line,
// the bad value and what is allowed (docs/mission-format.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>
#include <variant>

#include "catch_compat.hpp"
#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/mission.hpp"

namespace {

namespace fs = std::filesystem;

// A small valid two-stage mission; the tests mutate one line of it at a time.
const std::string kBase = R"(name = "base"
description = "two-stage test vehicle"

[earth]
g0_m_s2 = 9.80665

[launch]
latitude_deg = 5.2
longitude_deg = -52.8
azimuth_deg = 90.0

[atmosphere]
model = "us76"

[gravity]
model = "igf1980"

[vehicle]
payload_mass_kg = 1000.0

[[vehicle.stage]]
name = "first"
inert_mass_kg = 10000.0
propellant_mass_kg = 90000.0
isp_vac_s = 300.0
thrust_vac_N = 2.0e6
diameter_m = 3.0

[[vehicle.stage]]
name = "second"
inert_mass_kg = 2000.0
propellant_mass_kg = 20000.0
isp_vac_s = 340.0
thrust_vac_N = 4.0e5
reference_area_m2 = 4.9
aero = { drag = "constant", cd = 0.3 }

[[vehicle.jettison]]
name = "fairing"
mass_kg = 500.0

[flight]
max_time_s = 2000.0

[[flight.phase]]
name = "rise"
thrust = true
steering = { law = "vertical" }
end = { altitude_m = 200.0 }

[[flight.phase]]
name = "turn"
thrust = true
pitch_kick_deg = 0.5
separate = true

[[flight.phase]]
name = "upper"
thrust = true
steering = { law = "gamma_program", mu1 = 0.1, mu2 = 0.8, gamma_end_deg = 5.0 }

[[flight.jettison]]
item = "fairing"
when = { heat_flux_below_W_m2 = 1135.0 }

[integrator]
rtol = 1e-8

[output]
dt_s = 1.0
)";

const std::string kFile = "m.toml";  // the name messages use for the mission text

/// `text` with its only occurrence of `from` replaced by `to`.
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  REQUIRE(text.find(from, pos + 1) == std::string::npos);
  return text.replace(pos, from.size(), to);
}

/// 1-based line of the first occurrence of `needle` (after `after`, if given).
int line_of(const std::string& text, const std::string& needle, const std::string& after = "") {
  const auto start = after.empty() ? 0 : text.find(after);
  REQUIRE(start != std::string::npos);
  const auto pos = text.find(needle, start);
  REQUIRE(pos != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

/// The ConfigError loading `text` throws (fails the test if it loads).
mslv::ConfigError error_of(const std::string& text, const std::string& base_dir = ".") {
  try {
    mslv::load_mission_string(text, base_dir, kFile);
  } catch (const mslv::ConfigError& e) {
    return e;
  }
  FAIL("the mission loaded, a ConfigError was expected");
  return mslv::ConfigError("unreachable");
}

/// Checks key path, line, file and that what() holds every part (bad value, allowed values...).
void check_error(const mslv::ConfigError& e, const std::string& key, int line,
                 std::initializer_list<std::string> parts, const std::string& file = kFile) {
  INFO("what(): " << e.what());
  CHECK(e.key() == key);
  CHECK(e.line() == line);
  CHECK(e.file() == file);
  const std::string what = e.what();
  CHECK(what.find(file + ":" + std::to_string(line) + ": " + key + ": ") == 0);
  for (const auto& p : parts) {
    INFO("expected in what(): " << p);
    CHECK(what.find(p) != std::string::npos);
  }
}

/// A fresh folder for table files, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    do path = fs::temp_directory_path() / ("mslv_errors_" + std::to_string(rd()) + std::to_string(rd()));
    while (!fs::create_directory(path));
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path / name;
    std::ofstream(p) << text;
    return p.lexically_normal().string();
  }
  std::string dir() const { return path.string(); }
};

/// The base mission with stage 1 flying the thrust curve in `thrust.csv`.
std::string with_thrust_curve() { return edit(kBase, "thrust_vac_N = 2.0e6", "thrust_curve = \"thrust.csv\""); }

}  // namespace

// ---- the valid base mission ----------------------------------------------------------------

TEST_CASE("mission errors: the base mission loads and converts units", "[errors]") {
  const mslv::Mission m = mslv::load_mission_string(kBase, ".", kFile);
  CHECK(m.name == "base");
  CHECK(m.source_file == kFile);
  REQUIRE(m.vehicle.stages.size() == 2);
  CHECK(m.vehicle.stages[0].name == "first");
  CHECK(m.vehicle.stages[0].isp_vac_s == 300.0);
  CHECK(m.vehicle.stages[1].isp_vac_s == 340.0);
  CHECK(m.vehicle.stages[0].thrust_vac_N(0.0) == 2.0e6);
  CHECK(m.vehicle.stages[0].reference_area_m2 == Approx(0.25 * mslv::kPi * 9.0));
  CHECK(m.vehicle.stages[1].reference_area_m2 == 4.9);
  CHECK(std::holds_alternative<mslv::PaperDragConfig>(m.vehicle.stages[0].aerodynamics.drag));
  REQUIRE(std::holds_alternative<mslv::ConstantDragConfig>(m.vehicle.stages[1].aerodynamics.drag));
  CHECK(std::get<mslv::ConstantDragConfig>(m.vehicle.stages[1].aerodynamics.drag).cd == 0.3);
  CHECK(m.vehicle.payload_mass_kg == 1000.0);
  REQUIRE(m.vehicle.jettison_items.size() == 1);
  CHECK(m.vehicle.jettison_items[0].mass_kg == 500.0);
  CHECK(m.launch.latitude_rad == Approx(5.2 * mslv::kPi / 180.0));
  CHECK(m.launch.longitude_rad == Approx(-52.8 * mslv::kPi / 180.0));
  CHECK(m.launch.azimuth_rad == Approx(0.5 * mslv::kPi));
  REQUIRE(m.flight.phases.size() == 3);
  CHECK(std::holds_alternative<mslv::VerticalRiseConfig>(m.flight.phases[0].steering));
  CHECK(std::holds_alternative<mslv::GravityTurnConfig>(m.flight.phases[1].steering));  // default after phase 1
  REQUIRE(m.flight.phases[0].end.size() == 1);
  CHECK(m.flight.phases[0].end[0].kind == mslv::Trigger::Kind::kAltitude);
  CHECK(m.flight.phases[0].end[0].value == 200.0);
  CHECK(m.flight.phases[1].pitch_kick_rad == Approx(0.5 * mslv::kPi / 180.0));
  CHECK(m.flight.phases[1].separate);
  const auto* g = std::get_if<mslv::GammaProgramConfig>(&m.flight.phases[2].steering);
  REQUIRE(g != nullptr);
  CHECK(g->mu1 == 0.1);
  CHECK(g->mu2 == 0.8);
  CHECK(g->gamma_end_rad == Approx(5.0 * mslv::kPi / 180.0));
  CHECK_FALSE(g->gamma_start_rad.has_value());
  REQUIRE(m.flight.jettison_events.size() == 1);
  CHECK(m.flight.jettison_events[0].item == "fairing");
  CHECK(m.flight.jettison_events[0].when.kind == mslv::Trigger::Kind::kHeatFluxBelow);
  CHECK(m.flight.jettison_events[0].when.value == 1135.0);
  CHECK(m.integrator.rtol == 1e-8);
  CHECK(m.output.dt_s == 1.0);
}

// ---- syntax, unknown keys, types -----------------------------------------------------------

TEST_CASE("mission errors: TOML syntax error reports its line", "[errors]") {
  const std::string text = edit(kBase, "isp_vac_s = 340.0", "isp_vac_s = = 340.0");
  const auto e = error_of(text);
  INFO(e.what());
  CHECK(e.key().empty());
  CHECK(e.line() == line_of(text, "isp_vac_s = = 340.0"));
  CHECK(e.file() == kFile);
  CHECK(std::string(e.what()).find("m.toml:" + std::to_string(e.line()) + ": TOML syntax error") == 0);
}

TEST_CASE("mission errors: unknown top-level key suggests the near one", "[errors]") {
  const std::string text = kBase + "\n[integrater]\nrtol = 1e-9\n";
  check_error(error_of(text), "integrater", line_of(text, "[integrater]"),
              {"unknown key 'integrater'", "did you mean 'integrator'?", "allowed here:", "vehicle"});
}

TEST_CASE("mission errors: unknown nested key suggests the near one", "[errors]") {
  const std::string text = edit(kBase, "diameter_m = 3.0", "diameter_m = 3.0\nnozzle_area_factr = 1.0");
  check_error(error_of(text), "vehicle.stage[1].nozzle_area_factr", line_of(text, "nozzle_area_factr"),
              {"unknown key 'nozzle_area_factr'", "did you mean 'nozzle_area_factor'?", "isp_vac_s"});
}

TEST_CASE("mission errors: a misspelt required key is reported as the typo, not as missing", "[errors]") {
  SECTION("in a stage") {
    const std::string text = edit(kBase, "isp_vac_s = 340.0", "isp_vac = 340.0");
    check_error(error_of(text), "vehicle.stage[2].isp_vac", line_of(text, "isp_vac = 340.0"),
                {"unknown key 'isp_vac'", "did you mean 'isp_vac_s'?", "required"});
  }
  SECTION("in an inline table") {
    const std::string text = edit(kBase, "cd = 0.3", "cdd = 0.3");
    check_error(error_of(text), "vehicle.stage[2].aero.cdd", line_of(text, "cdd = 0.3"),
                {"unknown key 'cdd'", "did you mean 'cd'?"});
  }
}

TEST_CASE("mission errors: a key of another model does not apply", "[errors]") {
  const std::string text = edit(kBase, "model = \"us76\"", "model = \"us76\"\nfile = \"atmosphere.csv\"");
  check_error(error_of(text), "atmosphere.file", line_of(text, "file = \"atmosphere.csv\""),
              {"'file' does not apply with model = \"us76\"", "keys used here: model"});
}

TEST_CASE("mission errors: a string where a number belongs", "[errors]") {
  const std::string text = edit(kBase, "inert_mass_kg = 10000.0", "inert_mass_kg = \"10000\"");
  check_error(error_of(text), "vehicle.stage[1].inert_mass_kg", line_of(text, "inert_mass_kg = \"10000\""),
              {"expected a number in kg", "got string \"10000\""});
}

// ---- masses, engines, geometry ----------------------------------------------------------------

TEST_CASE("mission errors: negative propellant mass", "[errors]") {
  const std::string text = edit(kBase, "propellant_mass_kg = 20000.0", "propellant_mass_kg = -20000.0");
  check_error(error_of(text), "vehicle.stage[2].propellant_mass_kg", line_of(text, "propellant_mass_kg = -20000.0"),
              {"invalid value -20000", "must be between 0 and 10000000 kg"});
}

TEST_CASE("mission errors: negative jettison mass", "[errors]") {
  const std::string text = edit(kBase, "mass_kg = 500.0", "mass_kg = -500.0");
  check_error(error_of(text), "vehicle.jettison[1].mass_kg", line_of(text, "mass_kg = -500.0"),
              {"invalid value -500", "must be between 0 and 10000000 kg"});
}

TEST_CASE("mission errors: isp must be positive", "[errors]") {
  const std::string text = edit(kBase, "isp_vac_s = 340.0", "isp_vac_s = 0");
  check_error(error_of(text), "vehicle.stage[2].isp_vac_s", line_of(text, "isp_vac_s = 0"),
              {"invalid value 0", "must be > 0"});
}

TEST_CASE("mission errors: missing required keys", "[errors]") {
  SECTION("a stage's propellant mass") {
    const std::string text = edit(kBase, "propellant_mass_kg = 90000.0\n", "");
    check_error(error_of(text), "vehicle.stage[1].propellant_mass_kg", line_of(text, "[[vehicle.stage]]"),
                {"missing required key", "a number in kg"});
  }
  SECTION("a stage's thrust") {
    const std::string text = edit(kBase, "thrust_vac_N = 4.0e5\n", "");
    check_error(error_of(text), "vehicle.stage[2].thrust_vac_N", line_of(text, "[[vehicle.stage]]", "name = \"first\""),
                {"missing required key", "thrust_curve"});
  }
  SECTION("a stage's size") {
    const std::string text = edit(kBase, "reference_area_m2 = 4.9\n", "");
    check_error(error_of(text), "vehicle.stage[2].diameter_m", line_of(text, "[[vehicle.stage]]", "name = \"first\""),
                {"missing required key", "reference_area_m2"});
  }
  SECTION("the flight plan") {
    const std::string text = kBase.substr(0, kBase.find("[flight]")) + kBase.substr(kBase.find("[integrator]"));
    check_error(error_of(text), "flight", 1, {"missing required key", "[flight]"});
  }
}

TEST_CASE("mission errors: unknown model name lists the allowed ones", "[errors]") {
  const std::string text = edit(kBase, "model = \"us76\"", "model = \"us1976\"");
  check_error(error_of(text), "atmosphere.model", line_of(text, "us1976"),
              {"unknown value \"us1976\"", "allowed are us76, exponential, table", "did you mean 'us76'?"});
}

TEST_CASE("mission errors: unknown steering law lists the allowed ones", "[errors]") {
  const std::string text = edit(kBase, "law = \"gamma_program\"", "law = \"gamma_programme\"");
  check_error(error_of(text), "flight.phase[3].steering.law", line_of(text, "gamma_programme"),
              {"unknown value \"gamma_programme\"",
               "allowed are vertical, gravity_turn, gamma_program, alpha_program, attitude_table, external",
               "did you mean 'gamma_program'?"});
}

TEST_CASE("mission errors: diameter_m and reference_area_m2 together", "[errors]") {
  const std::string text = edit(kBase, "diameter_m = 3.0", "diameter_m = 3.0\nreference_area_m2 = 7.0");
  check_error(error_of(text), "vehicle.stage[1].diameter_m", line_of(text, "diameter_m = 3.0"),
              {"give reference_area_m2 or diameter_m, not both"});
}

TEST_CASE("mission errors: thrust_vac_N and thrust_curve together", "[errors]") {
  const std::string text = edit(kBase, "thrust_vac_N = 2.0e6", "thrust_vac_N = 2.0e6\nthrust_curve = \"t.csv\"");
  check_error(error_of(text), "vehicle.stage[1].thrust_curve", line_of(text, "thrust_curve"),
              {"give thrust_vac_N or thrust_curve, not both"});
}

TEST_CASE("mission errors: duplicate jettison item names", "[errors]") {
  const std::string text = kBase + "\n[[vehicle.jettison]]\nname = \"fairing\"\nmass_kg = 10.0\n";
  // the second item sits after [output] in the text, its table header is the last one
  const auto e = error_of(text);
  check_error(e, "vehicle.jettison[2].name", line_of(text, "name = \"fairing\"\nmass_kg = 10.0"),
              {"duplicate jettison item 'fairing'"});
}

// ---- steering and flight plan ------------------------------------------------------------------

TEST_CASE("mission errors: gamma program needs mu1 < mu2", "[errors]") {
  const std::string text = edit(kBase, "mu1 = 0.1", "mu1 = 0.9");
  check_error(error_of(text), "flight.phase[3].steering.mu2", line_of(text, "mu1 = 0.9"),
              {"invalid value 0.8", "must be > mu1 (0.9)"});
}

TEST_CASE("mission errors: gamma program end angle out of range", "[errors]") {
  const std::string text = edit(kBase, "gamma_end_deg = 5.0", "gamma_end_deg = 95.0");
  check_error(error_of(text), "flight.phase[3].steering.gamma_end_deg", line_of(text, "gamma_end_deg = 95.0"),
              {"invalid value 95", "between -90 and 90 deg"});
}

TEST_CASE("mission errors: a coast phase needs an end condition", "[errors]") {
  const std::string text = edit(kBase, "name = \"upper\"\nthrust = true", "name = \"upper\"\nthrust = false");
  check_error(error_of(text), "flight.phase[3].end", line_of(text, "[[flight.phase]]", "name = \"turn\""),
              {"a coast phase needs an end condition", "duration_s"});
}

TEST_CASE("mission errors: depletion cannot end a coast phase", "[errors]") {
  const std::string text = edit(kBase, "name = \"upper\"\nthrust = true", "name = \"upper\"\nend = { depletion = true }");
  check_error(error_of(text), "flight.phase[3].end.depletion", line_of(text, "end = { depletion = true }"),
              {"depletion cannot end a coast phase", "thrust = false"});
}

TEST_CASE("mission errors: the first phase must be vertical", "[errors]") {
  const std::string text = edit(kBase, "law = \"vertical\"", "law = \"gravity_turn\"");
  check_error(error_of(text), "flight.phase[1].steering.law", line_of(text, "law = \"gravity_turn\""),
              {"\"gravity_turn\" is not allowed in the first phase", "must be 'vertical'"});
}

TEST_CASE("mission errors: separating the last stage", "[errors]") {
  const std::string text = edit(kBase, "name = \"upper\"", "name = \"upper\"\nseparate = true");
  check_error(error_of(text), "flight.phase[3].separate", line_of(text, "separate = true", "name = \"upper\""),
              {"stage 2 of 2, the last one", "at most 1 phase may separate"});
}

TEST_CASE("mission errors: unknown jettison item", "[errors]") {
  const std::string text = edit(kBase, "item = \"fairing\"", "item = \"fairng\"");
  check_error(error_of(text), "flight.jettison[1].item", line_of(text, "item = \"fairng\""),
              {"unknown jettison item 'fairng'", "[[vehicle.jettison]]: fairing"});
}

TEST_CASE("mission errors: an item jettisoned twice", "[errors]") {
  const std::string text = edit(kBase, "separate = true", "separate = true\njettison = [\"fairing\"]");
  check_error(error_of(text), "flight.jettison[1].item", line_of(text, "item = \"fairing\""),
              {"item 'fairing' is jettisoned twice", "already by flight.phase[2].jettison"});
}

TEST_CASE("mission errors: a jettison event needs exactly one condition", "[errors]") {
  const std::string text =
      edit(kBase, "when = { heat_flux_below_W_m2 = 1135.0 }", "when = { heat_flux_below_W_m2 = 1135.0, time_s = 200.0 }");
  check_error(error_of(text), "flight.jettison[1].when", line_of(text, "when = {"),
              {"exactly one condition (got 2)", "dynamic_pressure_below_Pa"});
}

TEST_CASE("mission errors: bad trigger values", "[errors]") {
  SECTION("negative duration") {
    const std::string text = edit(kBase, "end = { altitude_m = 200.0 }", "end = { duration_s = -5.0 }");
    check_error(error_of(text), "flight.phase[1].end.duration_s", line_of(text, "end = { duration_s"),
                {"invalid value -5", "must be between 0 and 1e+10 s"});
  }
  SECTION("zero dynamic pressure in a jettison condition") {
    const std::string text = edit(kBase, "heat_flux_below_W_m2 = 1135.0", "dynamic_pressure_below_Pa = 0.0");
    check_error(error_of(text), "flight.jettison[1].when.dynamic_pressure_below_Pa",
                line_of(text, "dynamic_pressure_below_Pa"), {"invalid value 0", "must be > 0"});
  }
  SECTION("misspelt condition") {
    const std::string text = edit(kBase, "end = { altitude_m = 200.0 }", "end = { altitude = 200.0 }");
    check_error(error_of(text), "flight.phase[1].end.altitude", line_of(text, "end = { altitude"),
                {"unknown key 'altitude'", "did you mean 'altitude_m'?", "heat_flux_below_W_m2"});
  }
}

TEST_CASE("mission errors: depletion = false", "[errors]") {
  const std::string text = edit(kBase, "end = { altitude_m = 200.0 }", "end = { depletion = false }");
  check_error(error_of(text), "flight.phase[1].end.depletion", line_of(text, "depletion = false"),
              {"depletion = false is not allowed", "set it to true or leave the key out"});
}

// ---- site, numerics, output -------------------------------------------------------------------

TEST_CASE("mission errors: latitude out of range", "[errors]") {
  const std::string text = edit(kBase, "latitude_deg = 5.2", "latitude_deg = 95.0");
  check_error(error_of(text), "launch.latitude_deg", line_of(text, "latitude_deg = 95.0"),
              {"invalid value 95", "between -89.9 and 89.9 deg"});
}

TEST_CASE("mission errors: rtol out of range", "[errors]") {
  const std::string text = edit(kBase, "rtol = 1e-8", "rtol = 0.1");
  check_error(error_of(text), "integrator.rtol", line_of(text, "rtol = 0.1"),
              {"invalid value 0.1", "between 1e-14 and 0.01"});
}

TEST_CASE("mission errors: max_steps must be a whole number", "[errors]") {
  const std::string text = edit(kBase, "rtol = 1e-8", "rtol = 1e-8\nmax_steps = 2.5");
  check_error(error_of(text), "integrator.max_steps", line_of(text, "max_steps = 2.5"),
              {"invalid value 2.5", "whole number between 1 and 1e9"});
}

TEST_CASE("mission errors: output dt must be positive", "[errors]") {
  const std::string text = edit(kBase, "dt_s = 1.0", "dt_s = 0.0");
  check_error(error_of(text), "output.dt_s", line_of(text, "dt_s = 0.0"), {"invalid value 0", "must be > 0"});
}

TEST_CASE("mission errors: exponential layer with negative density", "[errors]") {
  const std::string text =
      edit(kBase, "model = \"us76\"",
           "model = \"exponential\"\nlayers = [ { base_alt_m = 0.0, density_kg_m3 = -1.2, scale_height_m = 7500.0 } ]");
  check_error(error_of(text), "atmosphere.layers[1].density_kg_m3", line_of(text, "layers = ["),
              {"invalid value -1.2", "must be > 0"});
}

// ---- table files ----------------------------------------------------------------------------------

TEST_CASE("mission errors: thrust curve file missing", "[errors]") {
  TempDir tmp;
  const std::string text = with_thrust_curve();
  const std::string csv = (tmp.path / "thrust.csv").lexically_normal().string();
  check_error(error_of(text, tmp.dir()), "vehicle.stage[1].thrust_curve", line_of(text, "thrust_curve"),
              {csv + ": table file not found"});
}

TEST_CASE("mission errors: thrust curve with a bad header", "[errors]") {
  TempDir tmp;
  const std::string csv = tmp.write("thrust.csv", "time,thrust_vac_N\n0,2e6\n");
  const std::string text = with_thrust_curve();
  check_error(error_of(text, tmp.dir()), "vehicle.stage[1].thrust_curve", 1,
              {"header lacks column 'time_s'", "needs time_s, thrust_vac_N", "found time, thrust_vac_N",
               "table given at m.toml:" + std::to_string(line_of(text, "thrust_curve"))},
              csv);
}

TEST_CASE("mission errors: thrust curve with a non-numeric cell names the file and line", "[errors]") {
  TempDir tmp;
  const std::string csv = tmp.write("thrust.csv", "# burn time, vacuum thrust\ntime_s,thrust_vac_N\n0,2e6\n10,2e6x\n");
  const std::string text = with_thrust_curve();
  const auto e = error_of(text, tmp.dir());
  check_error(e, "vehicle.stage[1].thrust_curve", 4,
              {"column 'thrust_vac_N': '2e6x' is not a finite number",
               "table given at m.toml:" + std::to_string(line_of(text, "thrust_curve"))},
              csv);
  CHECK(std::string(e.what()).find(csv + ":4:") == 0);
}

TEST_CASE("mission errors: thrust curve with non-increasing time", "[errors]") {
  TempDir tmp;
  const std::string csv = tmp.write("thrust.csv", "time_s,thrust_vac_N\n0,2e6\n10,2e6\n10,0\n");
  check_error(error_of(with_thrust_curve(), tmp.dir()), "vehicle.stage[1].thrust_curve", 4,
              {"column 'time_s' must increase strictly: 10 follows 10"}, csv);
}

TEST_CASE("mission errors: thrust curve with negative thrust", "[errors]") {
  TempDir tmp;
  const std::string csv = tmp.write("thrust.csv", "time_s,thrust_vac_N\n0,2e6\n10,-1\n");
  check_error(error_of(with_thrust_curve(), tmp.dir()), "vehicle.stage[1].thrust_curve", 3,
              {"column 'thrust_vac_N': invalid value -1: must be between 0 and 1e9 N"}, csv);
}

TEST_CASE("mission errors: thrust curve too short to burn the propellant", "[errors]") {
  TempDir tmp;
  const std::string text = with_thrust_curve();
  SECTION("too little impulse") {
    // 2 MN for 100 s plus a 1 s ramp: 2.01e8 N s < 90 t * 300 s * g0 = 2.648e8 N s
    const std::string csv = tmp.write("thrust.csv", "time_s,thrust_vac_N\n0,2e6\n100,2e6\n101,0\n");
    check_error(error_of(text, tmp.dir()), "vehicle.stage[1].thrust_curve", line_of(text, "thrust_curve"),
                {csv, "burns only", "of the stage's 90000 kg propellant", "scale the curve or lower propellant_mass_kg"});
  }
  SECTION("enough impulse loads") {
    tmp.write("thrust.csv", "time_s,thrust_vac_N\n0,2e6\n140,2e6\n141,0\n");
    const auto m = mslv::load_mission_string(text, tmp.dir(), kFile);
    CHECK(m.vehicle.stages[0].thrust_vac_N(50.0) == 2e6);
    CHECK(m.vehicle.stages[0].thrust_source == (tmp.path / "thrust.csv").lexically_normal().string());
  }
}

TEST_CASE("mission errors: C_D(M, alpha) table with a missing grid point", "[errors]") {
  TempDir tmp;
  const std::string text = edit(kBase, "aero = { drag = \"constant\", cd = 0.3 }", "aero = { drag = \"table\", file = \"cd.csv\" }");
  SECTION("missing point") {
    const std::string csv = tmp.write("cd.csv", "mach,alpha_deg,cd\n0.5,0,0.30\n0.5,5,0.35\n2.0,0,0.25\n");
    check_error(error_of(text, tmp.dir()), "vehicle.stage[2].aero.file", line_of(text, "aero = {"),
                {csv, "lacks the point mach = 2, alpha_deg = 5", "2 Mach numbers and 2 angles (4 rows), it has 3 rows"});
  }
  SECTION("duplicate point") {
    const std::string csv = tmp.write("cd.csv", "mach,alpha_deg,cd\n0.5,0,0.30\n0.5,5,0.35\n2.0,0,0.25\n0.5,5,0.36\n");
    check_error(error_of(text, tmp.dir()), "vehicle.stage[2].aero.file", 5,
                {"duplicate point mach = 0.5, alpha_deg = 5 (first given at line 3)"}, csv);
  }
  SECTION("full grid in any order loads") {
    tmp.write("cd.csv", "mach,alpha_deg,cd\n2.0,5,0.28\n0.5,0,0.30\n0.5,5,0.35\n2.0,0,0.25\n");
    const auto m = mslv::load_mission_string(text, tmp.dir(), kFile);
    const auto* c = std::get_if<mslv::TableDragConfig>(&m.vehicle.stages[1].aerodynamics.drag);
    REQUIRE(c != nullptr);
    const auto* t2 = std::get_if<mslv::Table2D>(&c->cd);
    REQUIRE(t2 != nullptr);
    CHECK((*t2)(2.0, 5.0 * mslv::kPi / 180.0) == Approx(0.28));
    CHECK((*t2)(0.5, 0.0) == Approx(0.30));
  }
}

TEST_CASE("mission errors: C_L(M, alpha) lift table", "[errors][lift]") {
  TempDir tmp;
  const std::string text =
      edit(kBase, "aero = { drag = \"constant\", cd = 0.3 }", "aero = { drag = \"constant\", cd = 0.3, lift_file = \"cl.csv\" }");
  SECTION("loads as a table over Mach and alpha in radians") {
    tmp.write("cl.csv", "mach,alpha_deg,cl\n0.5,0,0\n0.5,10,0.3\n2.0,0,0\n2.0,10,0.25\n");
    const auto m = mslv::load_mission_string(text, tmp.dir(), kFile);
    const mslv::Table2D& cl = m.vehicle.stages[1].aerodynamics.lift_coefficient;
    CHECK(cl(2.0, 5.0 * mslv::kPi / 180.0) == Approx(0.125));
    CHECK(cl(1.25, 10.0 * mslv::kPi / 180.0) == Approx(0.275));
  }
  SECTION("C_L at zero angle must be zero, with the file's line") {
    const std::string csv = tmp.write("cl.csv", "mach,alpha_deg,cl\n0.5,0,0\n0.5,10,0.3\n2.0,0,0.01\n2.0,10,0.25\n");
    check_error(error_of(text, tmp.dir()), "vehicle.stage[2].aero.lift_file", 4, {"must be 0 (odd in alpha)"}, csv);
  }
  SECTION("negative angles are refused") {
    const std::string csv = tmp.write("cl.csv", "mach,alpha_deg,cl\n0.5,-10,-0.3\n0.5,0,0\n0.5,10,0.3\n");
    check_error(error_of(text, tmp.dir()), "vehicle.stage[2].aero.lift_file", 2, {"give alpha >= 0"}, csv);
  }
  SECTION("a lift table and a slope together are refused") {
    tmp.write("cl.csv", "mach,alpha_deg,cl\n0.5,0,0\n0.5,10,0.3\n");
    const std::string both = edit(text, "lift_file = \"cl.csv\"", "lift_file = \"cl.csv\", lift_slope_per_rad = 2.0");
    check_error(error_of(both, tmp.dir()), "vehicle.stage[2].aero.lift_file", line_of(both, "aero = {"), {"not both"});
  }
}

TEST_CASE("mission errors: atmosphere table with a non-positive density", "[errors]") {
  TempDir tmp;
  const std::string csv = tmp.write("atm.csv",
                                    "alt_m,density_kg_m3,pressure_Pa,temperature_K\n"
                                    "0,1.225,101325,288.15\n"
                                    "10000,0,26500,223.3\n");
  const std::string text = edit(kBase, "model = \"us76\"", "model = \"table\"\nfile = \"atm.csv\"");
  check_error(error_of(text, tmp.dir()), "atmosphere.file", 3,
              {"column 'density_kg_m3': invalid value 0: must be > 0"}, csv);
}

TEST_CASE("mission errors: attitude table arrays of different lengths", "[errors]") {
  const std::string text =
      edit(kBase, "steering = { law = \"gamma_program\", mu1 = 0.1, mu2 = 0.8, gamma_end_deg = 5.0 }",
           "steering = { law = \"attitude_table\", time_s = [100.0, 200.0, 300.0], pitch_deg = [60.0, 30.0] }");
  check_error(error_of(text), "flight.phase[3].steering.pitch_deg", line_of(text, "attitude_table"),
              {"has 2 values, time_s has 3"});
}

TEST_CASE("mission errors: a required key of the same law is not taken for a typo", "[errors]") {
  // mu2 is a valid key of the law: missing mu1 must be reported as missing, not as "did you mean"
  const std::string text = edit(kBase, "mu1 = 0.1, ", "");
  check_error(error_of(text), "flight.phase[3].steering.mu1", line_of(text, "law = \"gamma_program\""),
              {"missing required key", "mu1"});
}

TEST_CASE("mission errors: relative table paths resolve against the mission file's folder", "[errors]") {
  TempDir tmp;
  fs::create_directories(tmp.path / "missions");
  const std::string csv = tmp.write("thrust.csv", "time_s,thrust_vac_N\n0,2e6\n10,2e6x\n");
  const std::string text = edit(kBase, "thrust_vac_N = 2.0e6", "thrust_curve = \"../thrust.csv\"");
  const std::string mission = tmp.write("missions/m.toml", text);
  try {
    mslv::load_mission(mission);
    FAIL("a ConfigError was expected");
  } catch (const mslv::ConfigError& e) {
    INFO(e.what());
    CHECK(e.file() == csv);
    CHECK(e.line() == 3);
    CHECK(e.key() == "vehicle.stage[1].thrust_curve");
    CHECK(std::string(e.what()).find("table given at " + mission + ":" + std::to_string(line_of(text, "thrust_curve"))) !=
          std::string::npos);
  }
}

TEST_CASE("mission errors: validate() on a mission built in code names the key path", "[errors]") {
  mslv::Mission m = mslv::load_mission_string(kBase, ".", kFile);
  m.vehicle.stages[1].isp_vac_s = -1.0;
  try {
    mslv::validate(m);
    FAIL("a ConfigError was expected");
  } catch (const mslv::ConfigError& e) {
    CHECK(e.key() == "vehicle.stage[2].isp_vac_s");
    CHECK(e.line() == 0);
    CHECK(e.file().empty());
    CHECK(std::string(e.what()) == "vehicle.stage[2].isp_vac_s: invalid value -1: must be > 0 and <= 10000 s");
  }
}

TEST_CASE("mission errors: in-air starts set in code are checked too", "[errors]") {
  mslv::Mission m = mslv::load_mission_string(kBase, ".", kFile);
  SECTION("at rest the flight must point up") {
    m.launch.flight_path_angle_rad = 80.0 * mslv::kPi / 180.0;
    try {
      mslv::validate(m);
      FAIL("a ConfigError was expected");
    } catch (const mslv::ConfigError& e) {
      CHECK(e.key() == "launch.flight_path_angle_deg");
      CHECK(std::string(e.what()).find("invalid value 80: must be 90 deg when the flight starts at rest") !=
            std::string::npos);
    }
  }
  SECTION("in the air, below 90 deg, the first phase may steer") {
    m.launch.speed_mps = 2000.0;
    m.launch.flight_path_angle_rad = 30.0 * mslv::kPi / 180.0;
    m.flight.phases[0].steering = mslv::GravityTurnConfig{};
    CHECK_NOTHROW(mslv::validate(m));
  }
}
