// Batches of flights: each run equals the same flight run alone, whatever the thread count; a
// bad row is that row's error only; bad requests are errors before any flight.
#include <atomic>
#include <cmath>
#include <limits>

#include "catch_compat.hpp"
#include "mslv/analysis/batch.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/mission_parameters.hpp"
#include "test_support.hpp"

using namespace mslv;

namespace {
Mission load(const std::string& name) { return load_mission(mslv_test::source_path("data/missions/" + name)); }
}  // namespace

TEST_CASE("a batch flies each row as the same flight run alone, on any number of threads", "[batch]") {
  const Mission m = load("mslv_default.toml");
  const std::vector<std::string> paths = {"vehicle.payload_mass_kg", "launch.azimuth_deg",
                                          "flight.phase[2].steering.gamma_end_deg"};
  const double payload = get_parameter(m, paths[0]), azimuth = get_parameter(m, paths[1]),
               gamma_end = get_parameter(m, paths[2]);
  Eigen::MatrixXd values(5, 3);
  values << payload, azimuth, gamma_end,            //
      payload + 5.0, azimuth, gamma_end,            //
      payload, azimuth + 10.0, gamma_end,           //
      payload - 3.0, azimuth - 5.0, gamma_end + 1.0,  //
      -50.0, azimuth, gamma_end;                    // an invalid payload: this row's error
  BatchOptions one;
  one.threads = 1;
  BatchOptions two;
  two.threads = 2;
  const BatchResult a = run_batch(m, paths, values, one);
  const BatchResult b = run_batch(m, paths, values, two);
  REQUIRE(a.threads == 1);
  REQUIRE(b.threads == 2);
  REQUIRE(a.outputs.rows() == 5);
  REQUIRE(a.outputs.cols() == kFlightOutputCount);
  CHECK(a.failed() == 1);
  CHECK(a.error[4].find("vehicle.payload_mass_kg") != std::string::npos);
  CHECK(std::isnan(a.outputs(4, 0)));
  CHECK(a.status[4] == Status::kRunning);
  for (int i = 0; i < 4; ++i) {
    INFO("row " << i);
    CHECK(a.error[static_cast<std::size_t>(i)].empty());
    Mission alone = m;  // with its trajectory: the batch keeps none, the outputs are the same bits
    for (int j = 0; j < 3; ++j) set_parameter(alone, paths[static_cast<std::size_t>(j)], values(i, j));
    Simulation sim(alone);
    sim.run();
    const SensitivityReport rep = flight_report(sim);
    CHECK(a.status[static_cast<std::size_t>(i)] == sim.status());
    CHECK(a.steps[static_cast<std::size_t>(i)] == sim.summary().integrator.steps);
    for (int k = 0; k < kFlightOutputCount; ++k) {
      INFO(flight_output_name(static_cast<FlightOutput>(k)));
      CHECK(a.outputs(i, k) == rep.values(k));
      CHECK(b.outputs(i, k) == rep.values(k));
    }
  }
  // The flights end on the last stage's depletion: 5 kg more payload is 5 kg more final mass.
  const int mass = static_cast<int>(FlightOutput::kMass);
  CHECK_THAT(a.outputs(1, mass) - a.outputs(0, mass), Catch::Matchers::WithinAbs(5.0, 1e-9));
}

TEST_CASE("a batch refuses an unknown path or a shape mismatch before flying, and can be stopped", "[batch]") {
  const Mission m = load("mslv_default.toml");
  Eigen::MatrixXd values = Eigen::MatrixXd::Constant(3, 1, 40.0);
  try {
    run_batch(m, {"vehicle.payload_mass"}, values);
    FAIL("no error for an unknown path");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("vehicle.payload_mass_kg") != std::string::npos);  // the nearest path
  }
  CHECK_THROWS_AS(run_batch(m, {"vehicle.payload_mass_kg", "launch.azimuth_deg"}, values), ConfigError);
  BatchOptions forever;
  forever.progress_interval_s = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(run_batch(m, {"vehicle.payload_mass_kg"}, values, forever), ConfigError);
  const BatchResult empty = run_batch(m, {"vehicle.payload_mass_kg"}, Eigen::MatrixXd(0, 1));
  CHECK(empty.threads == 0);
  CHECK(empty.outputs.rows() == 0);

  values = Eigen::MatrixXd::Constant(40, 1, get_parameter(m, "vehicle.payload_mass_kg"));
  BatchOptions o;
  o.threads = 1;
  o.progress_interval_s = 1e-4;
  std::atomic<int> reports{0};
  o.progress = [&](std::size_t done, std::size_t total) {
    CHECK(total == 40);
    CHECK(done <= total);
    ++reports;
    return done < 2;  // stop after the second run
  };
  const BatchResult r = run_batch(m, {"vehicle.payload_mass_kg"}, values, o);
  CHECK(reports >= 1);
  CHECK(r.failed() > 0);
  CHECK(r.failed() < 40);
  for (std::size_t i = 0; i < 40; ++i)
    if (!r.error[i].empty()) CHECK(r.error[i] == "not flown: stopped");
  CHECK(r.error[0].empty());
}
