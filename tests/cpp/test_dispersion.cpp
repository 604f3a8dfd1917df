// Dispersion draws: the distributions have the moments and frequencies they are declared with
// (sample statistics against the declared values, at 4-5 standard errors), correlations come
// out as declared, run i's draw depends on nothing but (seed, i), and bad specs are errors that
// name the entry. Campaign chunks fly the same runs however a campaign is cut.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "catch_compat.hpp"
#include "mslv/analysis/sensitivity.hpp"
#include "mslv/campaign/campaign.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/mission_parameters.hpp"
#include "test_support.hpp"

using namespace mslv;
using D = DispersionConfig::Distribution;
using M = DispersionConfig::Mode;

namespace {
Mission load(const std::string& name) { return load_mission(mslv_test::source_path("data/missions/" + name)); }

DispersionConfig normal(const std::string& path, double sigma, M mode = M::kAdditive, double mean = 0.0) {
  DispersionConfig d;
  d.path = path;
  d.sigma = sigma;
  d.mode = mode;
  d.mean = mean;
  return d;
}

double mean_of(const Eigen::VectorXd& v) { return v.mean(); }
double std_of(const Eigen::VectorXd& v) { return std::sqrt((v.array() - v.mean()).square().sum() / (v.size() - 1.0)); }

std::string config_error(const Mission& m) {
  try {
    DispersionSampler s(m);
  } catch (const ConfigError& e) {
    return e.key() + ": " + e.detail();
  }
  return "";
}
}  // namespace

TEST_CASE("campaign uniforms are uniform on (0, 1) and independent of each other", "[dispersion]") {
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0, lag = 0.0, prev = 0.5;
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = campaign_uniform(42, static_cast<std::uint64_t>(i), 3, 0);
    sum += u;
    sum_sq += u * u;
    lag += (u - 0.5) * (prev - 0.5);
    prev = u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double se_mean = std::sqrt(1.0 / 12.0 / n);
  CHECK(std::abs(sum / n - 0.5) < 5 * se_mean);
  CHECK(std::abs(sum_sq / n - 1.0 / 3.0) < 5 * std::sqrt((1.0 / 5 - 1.0 / 9) / n));
  CHECK(std::abs(lag / n) < 5 * (1.0 / 12.0) / std::sqrt(n));  // neighbouring runs uncorrelated
  CHECK(lo > 0.0);
  CHECK(hi < 1.0);
  // Every key changes the number.
  const double u = campaign_uniform(1, 2, 3, 4);
  CHECK(u != campaign_uniform(2, 2, 3, 4));
  CHECK(u != campaign_uniform(1, 3, 3, 4));
  CHECK(u != campaign_uniform(1, 2, 4, 4));
  CHECK(u != campaign_uniform(1, 2, 3, 5));
  CHECK(u == campaign_uniform(1, 2, 3, 4));
}

TEST_CASE("normal, uniform and choice draws have their declared statistics", "[dispersion]") {
  Mission m = load("mslv_default.toml");
  const double isp1 = get_parameter(m, "vehicle.stage[1].isp_vac_s");
  const double payload = get_parameter(m, "vehicle.payload_mass_kg");
  m.dispersions.push_back(normal("vehicle.stage[1].isp_vac_s", 2.0, M::kAdditive, 0.5));
  m.dispersions.push_back(normal("vehicle.payload_mass_kg", 0.01, M::kMultiplicative));
  DispersionConfig az;
  az.path = "launch.azimuth_deg";
  az.distribution = D::kUniform;
  az.mode = M::kAbsolute;
  az.lower = 80.0;
  az.upper = 100.0;
  m.dispersions.push_back(az);
  DispersionConfig kick;
  kick.path = "flight.phase[2].pitch_kick_deg";
  kick.distribution = D::kChoice;
  kick.mode = M::kAbsolute;
  kick.values = {0.5, 1.0, 1.5};
  kick.weights = {1.0, 2.0, 1.0};
  m.dispersions.push_back(kick);
  DispersionConfig trunc = normal("vehicle.stage[2].isp_vac_s", 1.0);
  trunc.truncation_sigma = 1.0;
  m.dispersions.push_back(trunc);

  const DispersionSampler s(m);
  REQUIRE(s.paths().size() == 5);
  const int n = 40000;
  const Eigen::MatrixXd v = s.draw(7, 0, n);
  const Eigen::VectorXd a = v.col(0), p = v.col(1), z = v.col(2), k = v.col(3), t = v.col(4);
  CHECK(std::abs(mean_of(a) - (isp1 + 0.5)) < 5 * 2.0 / std::sqrt(n));
  CHECK(std::abs(std_of(a) - 2.0) < 5 * 2.0 / std::sqrt(2.0 * n));
  // Fourth moment of a normal: 3 sigma^4 (Box-Muller gives the right tails).
  const double kurt = ((a.array() - a.mean()).pow(4).mean()) / std::pow(std_of(a), 4);
  CHECK(std::abs(kurt - 3.0) < 5 * std::sqrt(24.0 / n));
  CHECK(std::abs(mean_of(p) / payload - 1.0) < 5 * 0.01 / std::sqrt(n));
  CHECK(std::abs(std_of(p) / payload - 0.01) < 5 * 0.01 / std::sqrt(2.0 * n));
  CHECK(z.minCoeff() >= 80.0);
  CHECK(z.maxCoeff() < 100.0);
  CHECK(std::abs(mean_of(z) - 90.0) < 5 * 20.0 / std::sqrt(12.0 * n));
  for (double value : {0.5, 1.0, 1.5}) {
    const double share = (k.array() == value).cast<double>().mean();
    const double expect = value == 1.0 ? 0.5 : 0.25;
    CHECK(std::abs(share - expect) < 5 * std::sqrt(expect * (1 - expect) / n));
  }
  CHECK(((k.array() == 0.5) || (k.array() == 1.0) || (k.array() == 1.5)).all());
  // Truncated at 1 sigma: inside, and with the truncated normal's variance 1 - 2 phi(1)/(2 Phi(1) - 1) = 0.2911.
  const double isp2 = get_parameter(m, "vehicle.stage[2].isp_vac_s");
  CHECK((t.array() - isp2).abs().maxCoeff() <= 1.0);
  CHECK(std::abs(std_of(t) * std_of(t) - 0.29112) < 5 * 0.29112 * std::sqrt(0.8 / n) + 1e-3);
}

TEST_CASE("correlated normals come out with the declared correlation", "[dispersion]") {
  Mission m = load("mslv_default.toml");
  m.dispersions.push_back(normal("vehicle.stage[1].isp_vac_s", 1.0));
  m.dispersions.push_back(normal("vehicle.stage[1].thrust_vac_N", 0.02, M::kMultiplicative));
  m.dispersions.push_back(normal("vehicle.stage[2].isp_vac_s", 1.0));
  m.correlations.push_back({"vehicle.stage[1].isp_vac_s", "vehicle.stage[1].thrust_vac_N", 0.8});
  m.correlations.push_back({"vehicle.stage[2].isp_vac_s", "vehicle.stage[1].thrust_vac_N", -0.3});
  const DispersionSampler s(m);
  const int n = 40000;
  const Eigen::MatrixXd v = s.draw(11, 0, n);
  auto corr = [&](int i, int j) {
    const Eigen::ArrayXd a = v.col(i).array() - v.col(i).mean(), b = v.col(j).array() - v.col(j).mean();
    return (a * b).sum() / std::sqrt(a.square().sum() * b.square().sum());
  };
  // Standard error of a sample correlation: (1 - rho^2) / sqrt(n).
  CHECK(std::abs(corr(0, 1) - 0.8) < 5 * (1 - 0.64) / std::sqrt(n));
  CHECK(std::abs(corr(2, 1) + 0.3) < 5 * (1 - 0.09) / std::sqrt(n));
  CHECK(std::abs(corr(0, 2)) < 5 * 1.0 / std::sqrt(n) + 0.8 * 0.3);  // implied, not set: |.| <= 0.24 +- noise
}

TEST_CASE("run i's draw depends only on the seed and i", "[dispersion]") {
  Mission m = load("mslv_default.toml");
  DispersionConfig all = normal("vehicle.stage[*].isp_vac_s", 1.5);
  all.truncation_sigma = 3.0;
  m.dispersions.push_back(all);
  m.dispersions.push_back(normal("launch.azimuth_deg", 0.1));
  const DispersionSampler s(m);
  REQUIRE(s.paths() == std::vector<std::string>{"vehicle.stage[1].isp_vac_s", "vehicle.stage[2].isp_vac_s",
                                                  "vehicle.stage[3].isp_vac_s", "launch.azimuth_deg"});
  const Eigen::MatrixXd block = s.draw(99, 0, 50);
  for (std::uint64_t i : {0u, 7u, 49u}) {
    CHECK(block.row(static_cast<Eigen::Index>(i)).transpose() == s.draw(99, i));
    CHECK(s.draw(99, i, 1).row(0) == block.row(static_cast<Eigen::Index>(i)));
  }
  CHECK(s.draw(98, 7) != s.draw(99, 7));
  // Adding a dispersion after the others leaves their draws as they were (each has its own stream).
  Mission more = m;
  more.dispersions.push_back(normal("vehicle.payload_mass_kg", 1.0));
  const DispersionSampler s2(more);
  CHECK(s2.draw(99, 0, 50).leftCols(4) == block);
}

TEST_CASE("bad dispersion specs are errors naming the entry", "[dispersion]") {
  const Mission base = load("mslv_default.toml");
  auto with = [&](std::vector<DispersionConfig> d, std::vector<CorrelationConfig> c = {}) {
    Mission m = base;
    m.dispersions = std::move(d);
    m.correlations = std::move(c);
    return config_error(m);
  };
  CHECK_THAT(with({normal("vehicle.stage[1].isp_vac", 1.0)}),
             mslv_test::contains("dispersion[1].path") &&
                 mslv_test::contains("vehicle.stage[1].isp_vac_s"));
  CHECK_THAT(with({normal("vehicle.stage[1].isp_vac_s", 0.0)}), mslv_test::contains("dispersion[1].sigma"));
  CHECK_THAT(with({normal("vehicle.stage[*].isp_vac_s", 1.0), normal("vehicle.stage[2].isp_vac_s", 1.0)}),
             mslv_test::contains("dispersed twice"));
  CHECK_THAT(with({normal("vehicle.stage[*].nothing", 1.0)}), mslv_test::contains("matches no"));
  DispersionConfig u;
  u.path = "launch.azimuth_deg";
  u.distribution = D::kUniform;
  u.lower = 1.0;
  u.upper = -1.0;
  CHECK_THAT(with({u}), mslv_test::contains("dispersion[1].min"));
  std::swap(u.lower, u.upper);
  DispersionConfig c;
  c.path = "launch.azimuth_deg";
  c.distribution = D::kChoice;
  c.values = {1.0, 2.0};
  c.weights = {1.0};
  CHECK_THAT(with({c}), mslv_test::contains("dispersion[1].weights"));
  CHECK_THAT(with({u, normal("vehicle.payload_mass_kg", 1.0)}, {{"launch.azimuth_deg", "vehicle.payload_mass_kg", 0.5}}),
             mslv_test::contains("not a normal"));
  CHECK_THAT(with({normal("vehicle.payload_mass_kg", 1.0)}, {{"launch.azimuth_deg", "vehicle.payload_mass_kg", 0.5}}),
             mslv_test::contains("has no [[dispersion]]"));
  CHECK_THAT(with({normal("launch.azimuth_deg", 1.0), normal("vehicle.payload_mass_kg", 1.0)},
                  {{"launch.azimuth_deg", "vehicle.payload_mass_kg", 1.0}}),
             mslv_test::contains("correlation[1].coefficient"));
  // Pairwise fine, jointly impossible: a = b, b = c, a = -c.
  CHECK_THAT(with({normal("launch.azimuth_deg", 1.0), normal("vehicle.payload_mass_kg", 1.0),
                   normal("launch.latitude_deg", 1.0)},
                  {{"launch.azimuth_deg", "vehicle.payload_mass_kg", 0.9},
                   {"vehicle.payload_mass_kg", "launch.latitude_deg", 0.9},
                   {"launch.azimuth_deg", "launch.latitude_deg", -0.9}}),
             mslv_test::contains("not positive definite"));
}

TEST_CASE("a mission file's dispersions load with line numbers in their errors", "[dispersion]") {
  const std::string base = mslv_test::read_text(mslv_test::source_path("data/missions/mslv_default.toml"));
  const std::string dir = mslv_test::source_path("data/missions");
  const Mission m = load_mission_string(base + R"(
[[dispersion]]
path = "vehicle.stage[*].isp_vac_s"
sigma = 0.004
mode = "multiplicative"
truncate_sigma = 3

[[dispersion]]
path = "launch.azimuth_deg"
distribution = "uniform"
min = -0.2
max = 0.2

[[correlation]]
paths = ["vehicle.stage[1].isp_vac_s", "vehicle.stage[2].isp_vac_s"]
coefficient = 0.5
)", dir, "<string>", LoadOptions{});
  REQUIRE(m.dispersions.size() == 2);
  CHECK(m.dispersions[0].mode == M::kMultiplicative);
  CHECK(m.dispersions[0].truncation_sigma == 3.0);
  CHECK(m.dispersions[1].distribution == D::kUniform);
  CHECK(m.correlations.size() == 1);
  const int base_lines = static_cast<int>(std::count(base.begin(), base.end(), '\n'));
  try {
    load_mission_string(base + "\n[[dispersion]]\npath = \"launch.azimuth_deg\"\nsigma = -1\n", dir, "<string>", LoadOptions{});
    FAIL("accepted sigma = -1");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "dispersion[1].sigma");
    CHECK(e.line() == base_lines + 4);
  }
  try {
    load_mission_string(base + "\n[[dispersion]]\npath = \"launch.azimuth_deg\"\nsigma = 1\nmin = 3\n", dir, "<string>", LoadOptions{});
    FAIL("accepted min with a normal");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "dispersion[1].min");
  }
  Mission edited = m;
  load_dispersions_string(edited, "[[dispersion]]\npath = \"vehicle.payload_mass_kg\"\ndistribution = \"choice\"\n"
                                  "values = [100, 120]\nmode = \"absolute\"\n");
  CHECK(edited.dispersions.size() == 1);
  CHECK(edited.correlations.empty());
  CHECK_THROWS_AS(load_dispersions_string(edited, "[[dispersion]]\npath = \"vehicle.payload\"\nsigma = 1\n"), ConfigError);
  CHECK(edited.dispersions.size() == 1);  // unchanged after the error
}

TEST_CASE("campaign chunks fly the same runs however the campaign is cut or threaded", "[dispersion][campaign]") {
  Mission m = load("mslv_default.toml");
  m.dispersions.push_back(normal("vehicle.stage[*].isp_vac_s", 0.005, M::kMultiplicative));
  m.dispersions.push_back(normal("flight.phase[2].pitch_kick_deg", 0.05));
  BatchOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const CampaignChunk whole = run_campaign(m, 5, 0, 6, two);
  const CampaignChunk tail = run_campaign(m, 5, 3, 3, one);
  REQUIRE(whole.runs.failed() == 0);
  CHECK(tail.first == 3);
  CHECK(tail.runs.values == whole.runs.values.bottomRows(3));
  CHECK(tail.runs.outputs == whole.runs.outputs.bottomRows(3));  // bit for bit
  // The dispersions matter: perigee spreads by kilometres for 0.5 % Isp.
  const Eigen::VectorXd perigee = whole.runs.outputs.col(static_cast<int>(FlightOutput::kPerigeeAltitude));
  CHECK(perigee.maxCoeff() - perigee.minCoeff() > 1e3);
  // And a run equals the mission flown alone with its drawn values.
  Mission alone = m;
  const DispersionSampler s(m);
  const Eigen::VectorXd v = s.draw(5, 4);
  set_parameters(alone, s.paths(), v.data());
  Simulation sim(alone);
  sim.run();
  CHECK(flight_report(sim).values.transpose() == whole.runs.outputs.row(4));
}

TEST_CASE("thrust, burn-time and drag scales act as their definitions say", "[dispersion][models]") {
  // A thrust curve falling from 200 kN to 0 over 100 s: burn_time_scale k stretches the burn by k
  // at the same impulse (depletion k times later, the same ideal delta-v); thrust_scale and
  // aero.cd_scale equal scaling the constant thrust and the constant C_D themselves.
  Mission curve = mslv_test::vertical_burn(1000.0, 4000.0, 250.0, 200e3, 9.80665, 6371e3, 0.4);
  curve.vehicle.stages[0].thrust_vac_N = Table1D({0.0, 100.0}, {200e3, 0.0});
  curve.vehicle.stages[0].thrust_source = "test curve";
  auto burn = [](const Mission& m) {
    Simulation s(m);
    s.run();
    const EventRecord& e = s.events().front();
    return std::pair<double, double>(e.t_s, s.summary().losses.ideal_mps);
  };
  const auto [t1, dv1] = burn(curve);
  Mission slow = curve;
  slow.vehicle.stages[0].burn_time_scale = 1.25;
  const auto [t2, dv2] = burn(slow);
  auto rel = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); };
  CHECK(rel(t2, 1.25 * t1) < 1e-9);
  CHECK(rel(dv2, dv1) < 1e-10);
  CHECK(rel(dv1, 250.0 * 9.80665 * std::log(5000.0 / 1000.0)) < 1e-10);
  // A weaker curve cannot burn the propellant: a clear error naming the curve and the scale.
  Mission weak = curve;
  weak.vehicle.stages[0].thrust_scale = 0.9;
  try {
    validate(weak);
    FAIL("accepted a curve that cannot burn its propellant");
  } catch (const ConfigError& e) {
    CHECK_THAT(std::string(e.what()), mslv_test::contains("thrust_scale 0.9"));
  }

  Mission base = mslv_test::vertical_burn(1000.0, 4000.0, 250.0, 150e3, 9.80665, 6371e3, 0.4);
  Mission scaled = base, direct = base;
  scaled.vehicle.stages[0].thrust_scale = 1.1;
  scaled.vehicle.stages[0].aerodynamics.cd_scale = 1.7;
  direct.vehicle.stages[0].thrust_vac_N = Table1D({0.0}, {150e3 * 1.1});
  direct.vehicle.stages[0].aerodynamics.drag = ConstantDragConfig{0.4 * 1.7};
  Simulation a(scaled), b(direct);
  a.run();
  b.run();
  for (std::size_t i = 0; i < kStateSize; ++i)
    CHECK(std::abs(a.state()[i] - b.state()[i]) <= 1e-10 * std::abs(b.state()[i]) + 1e-9);
  CHECK(std::abs(a.time_s() - b.time_s()) <= 1e-12 * b.time_s());
  CHECK(get_parameter(scaled, "vehicle.stage[1].aero.cd_scale") == 1.7);
}
