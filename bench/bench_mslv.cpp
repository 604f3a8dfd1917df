// bench_mslv: in-process benchmarks of the mslv engine. Every subcommand prints one JSON object
// on standard output; bench/run_all.py drives them and builds the report. Nothing here asserts
// anything about time.
//
//   bench_mslv single     MISSION [--reps N] [--warmup N] [--rtol R] [--dt S] [--method adams|bdf] [--engine mslv|cvode]
//                         [--no-trajectory] [--integrals-out-of-error-test] [--columns C1,C2,...]
//                         [--drops]
//                         (these also for the other commands; the dropped bodies' falls to the
//                         ground, output.drop_impacts, are left out unless --drops is given:
//                         the numbers are the vehicle's flight)
//   bench_mslv ladder     MISSION --rtols R1,R2,... [--reps N] [--dt S]
//   bench_mslv duration   MISSION --times T1,T2,...       [--reps N]  (advance_to(T): truncated ascent)
//   bench_mslv coast      MISSION --durations D1,D2,...   [--reps N]  (an orbital coast appended)
//   bench_mslv grid       MISSION --dts S1,S2,...         [--reps N]  (output.dt_s)
//   bench_mslv throughput MISSION --threads 1,2 --runs N  [--trials K]
//   bench_mslv batch      MISSION --threads 1,2 --runs N  [--trials K] [--seed S]  (run_batch on
//                                                           dispersed parameters: summaries/s)
//   bench_mslv rss        MISSION --runs N [--keep]      (peak and current RSS; use a fresh process)
//   bench_mslv loop       MISSION --reps N                (just runs: the workload for a profiler)
//   bench_mslv spawn      N -- PROGRAM ARGS...            (runs a program N times: CPU, wall, peak RSS)
//   bench_mslv sensitivity MISSION --params P1,P2,...  [--reps N]  (sensitivity runs of 1..n of the
//                                                                 paths against a plain run, same process)
//   bench_mslv target     MISSION [--reps N]             (the mission's [target] solve, exact Jacobian
//                                                         against forward differences, same process)
//   bench_mslv atmosphere - [--reps N]                   (ns per US76 sample, double and AutoDiff, in
//                                                         altitude bands, against the exponential model)
//   bench_mslv sampled    MISSION [--hz 10,100,1000]     (held commands per tick against the continuous
//                                                         flight and an external callback: docs/testbed.md)
//   bench_mslv snapshot   MISSION [--hz 100] [--at T1,T2,...]  (a testbed frame, save_state, restore_state
//                                                         against flying to T: docs/testbed.md)
//
// A "run" is what a user pays for one flight given a loaded Mission: constructing the Simulation
// (validation, models, first phase) and run(). The TOML load is timed separately (load_cpu_s).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <random>
#include <thread>
#include <vector>

#include "mslv/core/constants.hpp"
#include "mslv/environment/exponential_atmosphere.hpp"
#include "mslv/environment/us76_atmosphere.hpp"
#include "mslv/core/state.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/simulation/simulation.hpp"
#include "mslv/analysis/batch.hpp"
#include "mslv/analysis/targeting.hpp"
#include "mslv/simulation/mission_parameters.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double wall_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

/// Peak resident set of this process image [kB]: VmHWM. (getrusage's ru_maxrss also counts the
/// image before exec, i.e. the parent's at fork: a benchmark started from Python would report
/// Python's RSS.)
long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}
long current_rss_kb() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// ---- a minimal JSON writer -------------------------------------------------------------
class Json {
 public:
  Json& begin_object() { sep(); out_ << '{'; first_ = true; return *this; }
  Json& end_object() { out_ << '}'; first_ = false; return *this; }
  Json& begin_array() { sep(); out_ << '['; first_ = true; return *this; }
  Json& end_array() { out_ << ']'; first_ = false; return *this; }
  Json& key(const std::string& k) { sep(); string_literal(k); out_ << ':'; first_ = true; return *this; }
  Json& value(double v) {
    sep();
    if (!std::isfinite(v)) { out_ << "null"; return *this; }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out_ << buf;
    return *this;
  }
  Json& value(long v) { sep(); out_ << v; return *this; }
  Json& value(int v) { return value(static_cast<long>(v)); }
  Json& value(std::size_t v) { return value(static_cast<long>(v)); }
  Json& value(bool v) { sep(); out_ << (v ? "true" : "false"); return *this; }
  Json& value(const std::string& s) { sep(); string_literal(s); return *this; }
  Json& value(const char* s) { return value(std::string(s)); }
  template <class T> Json& field(const std::string& k, const T& v) { key(k); return value(v); }
  std::string str() const { return out_.str(); }

 private:
  void sep() {
    if (!first_) out_ << ',';
    first_ = false;
  }
  void string_literal(const std::string& s) {
    out_ << '"';
    for (char c : s) {
      if (c == '"' || c == '\\') out_ << '\\' << c;
      else if (static_cast<unsigned char>(c) < 0x20) out_ << ' ';
      else out_ << c;
    }
    out_ << '"';
  }
  std::ostringstream out_;
  bool first_ = true;
};

// ---- command line --------------------------------------------------------------------------
struct Args {
  std::string command, mission;
  std::vector<std::string> rest;
  std::string get(const std::string& name, const std::string& fallback) const {
    for (std::size_t i = 0; i + 1 < rest.size(); ++i)
      if (rest[i] == name) return rest[i + 1];
    return fallback;
  }
  bool flag(const std::string& name) const { return std::find(rest.begin(), rest.end(), name) != rest.end(); }
  long get_long(const std::string& name, long fallback) const { return std::stol(get(name, std::to_string(fallback))); }
  double get_double(const std::string& name, double fallback) const {
    const std::string s = get(name, "");
    return s.empty() ? fallback : std::stod(s);
  }
  std::vector<double> get_list(const std::string& name) const {
    std::vector<double> v;
    std::stringstream ss(get(name, ""));
    std::string item;
    while (std::getline(ss, item, ','))
      if (!item.empty()) v.push_back(std::stod(item));
    return v;
  }
};

// ---- statistics ----------------------------------------------------------------------------
struct Stats {
  double median = 0, p10 = 0, p90 = 0, min = 0, max = 0, mean = 0;
};
Stats stats_of(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto q = [&](double p) {
    const double pos = p * static_cast<double>(v.size() - 1);
    const auto i = static_cast<std::size_t>(pos);
    const double w = pos - static_cast<double>(i);
    return i + 1 < v.size() ? v[i] * (1 - w) + v[i + 1] * w : v[i];
  };
  s.median = q(0.5);
  s.p10 = q(0.1);
  s.p90 = q(0.9);
  s.min = v.front();
  s.max = v.back();
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}
void write_stats(Json& j, const std::string& name, const std::vector<double>& v) {
  const Stats s = stats_of(v);
  j.key(name).begin_object();
  j.field("median", s.median).field("p10", s.p10).field("p90", s.p90);
  j.field("min", s.min).field("max", s.max).field("mean", s.mean).field("n", v.size());
  j.end_object();
}

// ---- one run -----------------------------------------------------------------------------
struct RunResult {
  double cpu_s = 0, wall_s = 0, engine_cpu_s = 0;  // engine: Summary.cpu_time_s (advance_to only)
  mslv::Summary summary;
  mslv::StateVector x{};
  std::vector<std::pair<std::string, double>> events;
  std::size_t rows = 0;
};

/// Constructs and flies one Simulation; `until` < 0: run() to the end, else advance_to(until).
RunResult run_once(const mslv::Mission& mission, double until = -1.0) {
  RunResult r;
  const double c0 = thread_cpu_s(), w0 = wall_s();
  {
    mslv::Simulation sim(mission);
    if (until < 0) sim.run();
    else sim.advance_to(until);
    const double c1 = thread_cpu_s(), w1 = wall_s();
    r.cpu_s = c1 - c0;
    r.wall_s = w1 - w0;
    r.summary = sim.summary();
    r.engine_cpu_s = r.summary.cpu_time_s;
    r.x = sim.state();
    r.rows = sim.trajectory().rows();
    for (const auto& e : sim.events()) r.events.emplace_back(e.name, e.t_s);
  }
  return r;
}

void write_run_detail(Json& j, const RunResult& r) {
  const mslv::Summary& s = r.summary;
  j.field("status", mslv::status_name(s.status));
  j.field("t_final_s", s.t_final_s);
  j.field("steps", s.integrator.steps);
  j.field("rhs_evaluations", s.integrator.rhs_evaluations);
  j.field("root_evaluations", s.integrator.root_evaluations);
  j.field("error_test_failures", s.integrator.error_test_failures);
  j.field("nonlinear_failures", s.integrator.nonlinear_failures);
  j.field("reinitialisations", s.integrator.reinitialisations);
  j.field("rows", r.rows);
  j.key("final_state").begin_object();
  j.field("t_s", s.t_final_s);
  j.field("r_m", r.x[mslv::kRadius]).field("lon_rad", r.x[mslv::kLongitude]).field("lat_rad", r.x[mslv::kLatitude]);
  j.field("speed_m_s", r.x[mslv::kSpeed]).field("gamma_rad", r.x[mslv::kFlightPathAngle]);
  j.field("chi_rad", r.x[mslv::kHeading]).field("mass_kg", r.x[mslv::kMass]);
  j.field("downrange_m", r.x[mslv::kDownrange]);
  j.field("perigee_alt_m", s.perigee_alt_m).field("apogee_alt_m", s.apogee_alt_m);
  j.end_object();
  j.key("events").begin_array();
  for (const auto& e : r.events) j.begin_object().field("name", e.first).field("t_s", e.second).end_object();
  j.end_array();
}

/// Repeats a run and reports its cost distribution and the details of the last repetition.
void measure(Json& j, const mslv::Mission& mission, long reps, long warmup, double until = -1.0) {
  for (long i = 0; i < warmup; ++i) run_once(mission, until);
  std::vector<double> cpu, wall, engine;
  RunResult last;
  for (long i = 0; i < reps; ++i) {
    last = run_once(mission, until);
    cpu.push_back(last.cpu_s);
    wall.push_back(last.wall_s);
    engine.push_back(last.engine_cpu_s);
  }
  j.field("reps", reps);
  write_stats(j, "cpu_s", cpu);
  write_stats(j, "wall_s", wall);
  write_stats(j, "engine_cpu_s", engine);
  write_run_detail(j, last);
}

mslv::Mission load(const Args& a, double& load_cpu) {
  const double c0 = thread_cpu_s();
  mslv::Mission m = mslv::load_mission(a.mission);
  load_cpu = thread_cpu_s() - c0;
  const std::string method = a.get("--method", "");
  if (method == "bdf") m.integrator.method = mslv::IntegratorSettings::Method::kBdf;
  if (method == "adams") m.integrator.method = mslv::IntegratorSettings::Method::kAdams;
  const std::string engine = a.get("--engine", "");
  if (engine == "cvode") m.integrator.engine = mslv::IntegratorSettings::Engine::kCvode;
  if (engine == "mslv") m.integrator.engine = mslv::IntegratorSettings::Engine::kMslv;
  if (!engine.empty() && engine != "cvode" && engine != "mslv") throw std::runtime_error("--engine: mslv or cvode");
  if (!a.get("--rtol", "").empty()) m.integrator.rtol = a.get_double("--rtol", m.integrator.rtol);
  if (!a.get("--dt", "").empty()) m.output.dt_s = a.get_double("--dt", m.output.dt_s);
  if (a.flag("--no-trajectory")) m.output.record_trajectory = false;
  if (!a.get("--columns", "").empty()) {
    std::stringstream ss(a.get("--columns", ""));
    for (std::string c; std::getline(ss, c, ',');) m.output.columns.push_back(c);
  }
  if (a.flag("--integrals-out-of-error-test")) m.integrator.integrals_in_error_test = false;
  m.output.drop_impacts = a.flag("--drops");
  m.integrator.max_steps = std::max<long>(m.integrator.max_steps, 10000000);
  return m;
}

void header(Json& j, const Args& a, const mslv::Mission& m, double load_cpu) {
  j.field("command", a.command).field("mission", m.name).field("mission_file", a.mission);
  j.field("method", m.integrator.method == mslv::IntegratorSettings::Method::kBdf ? "bdf" : "adams");
  j.field("engine", m.integrator.engine == mslv::IntegratorSettings::Engine::kCvode ? "cvode" : "mslv");
  j.field("rtol", m.integrator.rtol).field("dt_s", m.output.dt_s).field("load_cpu_s", load_cpu);
}

// ---- subcommands -------------------------------------------------------------------------
int cmd_single(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission m = load(a, load_cpu);
  Json j;
  j.begin_object();
  header(j, a, m, load_cpu);
  measure(j, m, a.get_long("--reps", 100), a.get_long("--warmup", 5));
  j.field("peak_rss_kb", peak_rss_kb());
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

int cmd_ladder(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission base = load(a, load_cpu);
  Json j;
  j.begin_object();
  header(j, a, base, load_cpu);
  j.key("points").begin_array();
  for (double rtol : a.get_list("--rtols")) {
    mslv::Mission m = base;
    m.integrator.rtol = rtol;
    // fewer repetitions where a run is expensive; always at least 3
    const RunResult probe = run_once(m);
    const long reps = std::max<long>(3, std::min<long>(a.get_long("--reps", 30), static_cast<long>(0.3 / std::max(probe.cpu_s, 1e-6))));
    j.begin_object().field("rtol", rtol);
    measure(j, m, reps, 1);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

int cmd_duration(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission m = load(a, load_cpu);
  Json j;
  j.begin_object();
  header(j, a, m, load_cpu);
  j.key("points").begin_array();
  for (double t : a.get_list("--times")) {
    j.begin_object().field("until_s", t);
    measure(j, m, a.get_long("--reps", 50), 2, t);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

int cmd_coast(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission base = load(a, load_cpu);
  Json j;
  j.begin_object();
  header(j, a, base, load_cpu);
  j.key("points").begin_array();
  for (double d : a.get_list("--durations")) {
    mslv::Mission m = base;
    if (d > 0) {
      mslv::PhaseConfig coast;
      coast.name = "orbital coast";
      coast.thrust = false;
      coast.steering = mslv::GravityTurnConfig{};
      coast.end.push_back({mslv::Trigger::Kind::kDuration, d});
      m.flight.phases.push_back(coast);
      m.flight.max_time_s = std::max(m.flight.max_time_s, 10.0 * d + 1e4);
    }
    j.begin_object().field("coast_s", d);
    measure(j, m, a.get_long("--reps", 20), 1);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

int cmd_grid(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission base = load(a, load_cpu);
  Json j;
  j.begin_object();
  header(j, a, base, load_cpu);
  j.key("points").begin_array();
  for (double dt : a.get_list("--dts")) {
    mslv::Mission m = base;
    m.output.dt_s = dt;
    j.begin_object().field("output_dt_s", dt);
    measure(j, m, a.get_long("--reps", 30), 2);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

/// A fixed amount of pure computation (no memory traffic, no allocation): the calibration
/// workload that shows how many cores the machine actually gives right now.
double spin_work(long n) {
  double acc = 0.0;
  for (long i = 0; i < n; ++i) acc += std::sin(1e-6 * static_cast<double>(i)) * 1e-9;
  return acc;
}

struct PoolResult {
  double wall_s = 0, cpu_s = 0;
};
/// Runs `jobs` jobs on `threads` threads (a shared counter hands them out).
template <class Job> PoolResult run_pool(long threads, long jobs, Job job) {
  std::atomic<long> next{0};
  const double c0 = process_cpu_s(), w0 = wall_s();
  std::vector<std::thread> pool;
  for (long k = 0; k < threads; ++k)
    pool.emplace_back([&] {
      for (long i = next++; i < jobs; i = next++) job();
    });
  for (auto& t : pool) t.join();
  return {wall_s() - w0, process_cpu_s() - c0};
}

/// One thread count's trials of a pool benchmark (throughput, batch) with its calibration.
void write_pool_point(Json& j, long threads, const char* rate_name, const std::vector<double>& rate,
                      const std::vector<double>& cpu_per_run, const std::vector<double>& cores,
                      const std::vector<double>& cal_rate, const std::vector<double>& cal_cores) {
  j.begin_object().field("threads", threads);
  write_stats(j, rate_name, rate);
  write_stats(j, "process_cpu_s_per_run", cpu_per_run);
  write_stats(j, "cores_used", cores);
  write_stats(j, "calibration_jobs_per_s", cal_rate);
  write_stats(j, "calibration_cores_used", cal_cores);
  j.end_object();
}

/// Iterations of spin_work that cost about one run of `m`: the calibration job.
long calibration_iterations(const mslv::Mission& m) {
  const long n = 200000;
  volatile double sink = 0.0;
  const double c0 = thread_cpu_s();
  sink = sink + spin_work(n);
  const double per = thread_cpu_s() - c0;
  const double c1 = thread_cpu_s();
  mslv::Simulation(m).run();
  return static_cast<long>(static_cast<double>(n) * (thread_cpu_s() - c1) / std::max(per, 1e-9));
}

/// run_batch (the campaign API) on dispersed parameters: summaries per second on 1..n threads,
/// each trial preceded by the calibration workload on the same threads (see throughput).
int cmd_batch(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission m = load(a, load_cpu);
  const long runs = std::max(1L, a.get_long("--runs", 2000));
  const long trials = std::max(1L, a.get_long("--trials", 3));
  // Dispersions of a Monte Carlo campaign: payload, launch azimuth, first-stage Isp, second-stage
  // propellant (normal, seeded: every trial flies the same draws).
  const std::vector<std::string> paths = {"vehicle.payload_mass_kg", "launch.azimuth_deg",
                                          "vehicle.stage[1].isp_vac_s", "vehicle.stage[2].propellant_mass_kg"};
  const std::vector<double> sigma = {1.0, 0.1, 0.5, 1.0};
  std::mt19937_64 rng(static_cast<unsigned long long>(a.get_long("--seed", 1)));
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd values(runs, static_cast<Eigen::Index>(paths.size()));
  for (std::size_t j = 0; j < paths.size(); ++j) {
    const double v0 = mslv::get_parameter(m, paths[j]);
    for (long i = 0; i < runs; ++i) values(i, static_cast<Eigen::Index>(j)) = v0 + sigma[j] * normal(rng);
  }
  mslv::Mission bare = m;
  bare.output.record_trajectory = false;
  const long spin_n = calibration_iterations(bare);
  volatile double sink = 0.0;
  Json j;
  j.begin_object();
  header(j, a, m, load_cpu);
  j.field("runs_per_trial", runs).field("hardware_concurrency", static_cast<long>(std::thread::hardware_concurrency()));
  j.key("parameters").begin_array();
  for (const auto& p : paths) j.value(p);
  j.end_array();
  j.key("points").begin_array();
  long failed = 0, not_orbit = 0;
  for (double threads_d : a.get_list("--threads")) {
    const long threads = static_cast<long>(threads_d);
    std::vector<double> rate, cpu_per_run, cores, cal_rate, cal_cores;
    for (long trial = 0; trial < trials; ++trial) {
      const PoolResult cal = run_pool(threads, runs, [&] { sink = sink + spin_work(spin_n); });
      cal_rate.push_back(static_cast<double>(runs) / cal.wall_s);
      cal_cores.push_back(cal.cpu_s / cal.wall_s);
      mslv::BatchOptions o;
      o.threads = static_cast<int>(threads);
      const double c0 = process_cpu_s();
      const mslv::BatchResult r = mslv::run_batch(m, paths, values, o);
      const double cpu = process_cpu_s() - c0;
      rate.push_back(static_cast<double>(runs) / r.wall_time_s);
      cpu_per_run.push_back(cpu / static_cast<double>(runs));
      cores.push_back(cpu / r.wall_time_s);
      failed = std::max(failed, static_cast<long>(r.failed()));  // the same draws every trial
      not_orbit = std::max(not_orbit, static_cast<long>(std::count_if(
                                          r.status.begin(), r.status.end(),
                                          [](mslv::Status s) { return s != mslv::Status::kOrbit; })));
    }
    write_pool_point(j, threads, "summaries_per_s", rate, cpu_per_run, cores, cal_rate, cal_cores);
  }
  j.end_array();
  j.field("failed_runs", failed).field("runs_not_in_orbit", not_orbit);
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

int cmd_throughput(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission m = load(a, load_cpu);
  const long runs = a.get_long("--runs", 400);
  const long trials = a.get_long("--trials", 3);
  const long spin_n = calibration_iterations(m);
  volatile double sink = 0.0;
  Json j;
  j.begin_object();
  header(j, a, m, load_cpu);
  j.field("runs_per_trial", runs).field("hardware_concurrency", static_cast<long>(std::thread::hardware_concurrency()));
  j.field("calibration_iterations_per_job", spin_n);
  j.key("points").begin_array();
  std::atomic<long> failures{0};
  for (double threads_d : a.get_list("--threads")) {
    const long threads = static_cast<long>(threads_d);
    std::vector<double> rate, cpu_per_run, cores, cal_rate, cal_cores;
    for (long trial = 0; trial < trials; ++trial) {
      const PoolResult cal = run_pool(threads, runs, [&] { sink = sink + spin_work(spin_n); });
      cal_rate.push_back(static_cast<double>(runs) / cal.wall_s);
      cal_cores.push_back(cal.cpu_s / cal.wall_s);
      const PoolResult r = run_pool(threads, runs, [&] {
        mslv::Simulation sim(m);  // each run its own Simulation, on this thread
        if (sim.run() != mslv::Status::kOrbit) ++failures;
      });
      rate.push_back(static_cast<double>(runs) / r.wall_s);
      cpu_per_run.push_back(r.cpu_s / static_cast<double>(runs));
      cores.push_back(r.cpu_s / r.wall_s);
    }
    write_pool_point(j, threads, "runs_per_s", rate, cpu_per_run, cores, cal_rate, cal_cores);
  }
  j.end_array();
  j.field("failures", static_cast<long>(failures));
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

int cmd_rss(const Args& a) {
  const long start_kb = peak_rss_kb();
  double load_cpu = 0;
  const mslv::Mission m = load(a, load_cpu);
  const long loaded_kb = peak_rss_kb();
  const long runs = a.get_long("--runs", 1);
  const bool keep = a.flag("--keep");
  std::vector<mslv::Simulation> kept;
  std::vector<mslv::Summary> summaries;
  long after_first_kb = 0, current_after_first_kb = 0;
  for (long i = 0; i < runs; ++i) {
    mslv::Simulation sim(m);
    sim.run();
    summaries.push_back(sim.summary());
    if (keep) kept.push_back(std::move(sim));
    if (i == 0) {
      after_first_kb = peak_rss_kb();
      current_after_first_kb = current_rss_kb();
    }
  }
  std::size_t rows = 0, cols = 0;
  if (keep && !kept.empty()) {
    rows = kept.front().trajectory().rows();
    cols = kept.front().trajectory().names().size();
  }
  Json j;
  j.begin_object();
  header(j, a, m, load_cpu);
  j.field("runs", runs).field("keep_simulations", keep);
  j.field("peak_rss_kb_at_start", start_kb).field("peak_rss_kb_after_load", loaded_kb);
  j.field("peak_rss_kb_after_first_run", after_first_kb).field("current_rss_kb_after_first_run", current_after_first_kb);
  j.field("peak_rss_kb", peak_rss_kb()).field("current_rss_kb", current_rss_kb());
  if (keep) j.field("rows_per_run", rows).field("columns", cols);
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

std::vector<std::string> split_paths(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

/// Best-of-N CPU of a plain run and of sensitivity runs with the first 1, 2, ... n parameters.
int cmd_sensitivity(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission m = load(a, load_cpu);
  const auto params = split_paths(a.get("--params", ""));
  const long reps = a.get_long("--reps", 20);
  Json j;
  j.begin_object();
  header(j, a, m, load_cpu);
  j.key("runs").begin_array();
  for (std::size_t n = 0; n <= params.size(); ++n) {
    const std::vector<std::string> p(params.begin(), params.begin() + static_cast<long>(n));
    std::vector<double> cpu;
    long steps = 0, rhs = 0;
    for (long r = 0; r < reps; ++r) {
      const double c0 = thread_cpu_s();
      mslv::Simulation sim = n == 0 ? mslv::Simulation(m) : mslv::Simulation(m, p);
      sim.run();
      cpu.push_back(thread_cpu_s() - c0);
      steps = sim.summary().integrator.steps;
      rhs = sim.summary().integrator.rhs_evaluations;
    }
    j.begin_object();
    j.field("parameters", static_cast<long>(n)).field("steps", steps).field("rhs_evaluations", rhs);
    write_stats(j, "cpu_s", cpu);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

/// The mission's [target] solved with exact and with finite-difference Jacobians.
int cmd_target(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission m = load(a, load_cpu);
  const long reps = a.get_long("--reps", 5);
  Json j;
  j.begin_object();
  header(j, a, m, load_cpu);
  for (const bool exact : {true, false}) {
    mslv::TargetOptions o;
    if (!exact) o.jacobian = mslv::TargetOptions::Jacobian::kFiniteDifference;
    std::vector<double> cpu;
    mslv::TargetResult r;
    for (long k = 0; k < reps; ++k) {
      const double c0 = thread_cpu_s();
      r = mslv::solve_targets(m, o);
      cpu.push_back(thread_cpu_s() - c0);
    }
    j.key(exact ? "exact" : "finite_difference").begin_object();
    j.field("converged", r.converged).field("iterations", static_cast<long>(r.history.size()) - 1).field("flights", static_cast<long>(r.runs));
    write_stats(j, "cpu_s", cpu);
    j.end_object();
  }
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

int cmd_loop(const Args& a) {
  double load_cpu = 0;
  const mslv::Mission m = load(a, load_cpu);
  const long reps = a.get_long("--reps", 20);
  long steps = 0;
  for (long i = 0; i < reps; ++i) {
    mslv::Simulation sim(m);
    sim.run();
    steps += sim.summary().integrator.steps;
  }
  Json j;
  j.begin_object();
  header(j, a, m, load_cpu);
  j.field("reps", reps).field("steps", steps);
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

/// Runs a program N times from this (small) process and reports each run's CPU time, wall time
/// and peak RSS from wait4. Started from here rather than from Python, the child's ru_maxrss does
/// not include the 80+ MB of a Python parent copied at fork.
int cmd_spawn(int argc, char** argv) {
  const long n = std::stol(argv[2]);
  int first = 3;
  while (first < argc && std::string(argv[first]) != "--") ++first;
  ++first;
  if (first >= argc) {
    std::cerr << "usage: bench_mslv spawn N -- PROGRAM ARGS...\n";
    return 2;
  }
  std::vector<double> cpu, wall, rss;
  for (long i = 0; i < n; ++i) {
    const double w0 = wall_s();
    const pid_t pid = fork();
    if (pid == 0) {
      execv(argv[first], argv + first);
      _exit(127);
    }
    int status = 0;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    wall.push_back(wall_s() - w0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::cerr << "bench_mslv: " << argv[first] << " failed (status " << status << ")\n";
      return 1;
    }
    cpu.push_back(static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                  1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec));
    rss.push_back(static_cast<double>(ru.ru_maxrss));
  }
  Json j;
  j.begin_object().field("command", "spawn").field("program", argv[first]).field("runs", n);
  write_stats(j, "cpu_s", cpu);
  write_stats(j, "wall_s", wall);
  write_stats(j, "peak_rss_kb", rss);
  j.field("spawner_peak_rss_kb", peak_rss_kb());
  j.end_object();
  std::cout << j.str() << '\n';
  return 0;
}

}  // namespace

/// Cost of one atmosphere sample [ns] in altitude bands: US76 (layers below 86 km, the number-
/// density profile above) against the exponential model in the same process; and the one-off
/// cost of the first construction (copying the compiled-in upper profile: the build integrates it).
int cmd_atmosphere(const Args& a) {
  const int reps = static_cast<int>(a.get_long("--reps", 5));
  const double c0 = thread_cpu_s();
  const mslv::Us76Atmosphere us76;  // the first construction copies the compiled-in profile
  const double profile_s = thread_cpu_s() - c0;
  const mslv::ExponentialAtmosphere exponential;
  struct Band { const char* name; double lo, hi; };
  const Band bands[] = {{"0-86 km", 0.0, 86e3}, {"86-150 km", 86e3, 150e3}, {"150-1000 km", 150e3, 1000e3}};
  constexpr int kSamples = 200000;
  Json j;
  j.begin_object().field("command", std::string("atmosphere")).field("profile_cpu_s", profile_s);
  j.key("bands").begin_array();
  volatile double sink = 0.0;
  for (const Band& b : bands) {
    auto time_ns = [&](auto&& sample) {
      std::vector<double> v;
      for (int r = 0; r < reps; ++r) {
        const double t0 = thread_cpu_s();
        double acc = 0.0;
        for (int i = 0; i < kSamples; ++i) acc += sample(b.lo + (b.hi - b.lo) * (i + 0.5) / kSamples);
        v.push_back((thread_cpu_s() - t0) / kSamples * 1e9);
        sink = sink + acc;
      }
      return stats_of(v);
    };
    const Stats s_us76 = time_ns([&](double z) { return us76.sample(z).density_kgpm3; });
    const Stats s_exp = time_ns([&](double z) { return exponential.sample(z).density_kgpm3; });
    const Stats s_ad = time_ns([&](double z) {
      return us76.sample(mslv::AutoDiff(z, mslv::derivative_direction(0, 1.0))).density_kgpm3.value();
    });
    j.begin_object().field("band", std::string(b.name));
    j.field("us76_ns", s_us76.median).field("us76_autodiff_ns", s_ad.median).field("exponential_ns", s_exp.median);
    j.field("us76_over_exponential", s_us76.median / s_exp.median);
    j.end_object();
  }
  j.end_array().end_object();
  std::cout << j.str() << '\n';
  return 0;
}

/// Held commands at --hz rates (default 10,100,1000) against the mission's own continuous laws:
/// every non-vertical phase flies "sampled", commanded at each tick with the thrust axis (pitch,
/// azimuth) that the continuous flight has at that tick, held to the next; and, for comparison,
/// today's alternative, an "external" callback that returns the same held axis (a jump inside the
/// integrator's steps). Steps, right-hand sides and CPU per flight; final-state gaps.
/// The host guidance the testbed benchmarks replay: the continuous flight's thrust axis (pitch,
/// and the velocity's heading as azimuth: the missions fly beta = 0 on a sphere) at each tick of
/// `dt`, and the mission with every non-vertical phase flown as `law`.
struct HeldAxes {
  double dt = 0.0;
  std::vector<double> pitch, yaw;
  void at(double t, double& p, double& y) const {
    const std::size_t k = std::min(pitch.size() - 1, static_cast<std::size_t>(std::floor(t / dt + 1e-9)));
    p = pitch[k];
    y = yaw[k];
  }
  mslv::SampledCommand command(long k) const {
    mslv::SampledCommand c;
    c.kind = mslv::SampledCommand::Kind::kAttitude;
    at(static_cast<double>(k) * dt, c.pitch_rad, c.yaw_rad);
    return c;
  }
};
HeldAxes held_axes(const mslv::Mission& base, double dt) {
  HeldAxes h;
  h.dt = dt;
  mslv::Simulation sim(base);
  for (long k = 0; sim.status() == mslv::Status::kRunning; ++k) {
    const mslv::FlightConditions fc = sim.flight_conditions();
    h.pitch.push_back(mslv::pitch_angle(fc));
    h.yaw.push_back(sim.state()[mslv::kHeading]);
    sim.advance_to(static_cast<double>(k + 1) * dt);
  }
  return h;
}
template <class Law>
mslv::Mission with_law(const mslv::Mission& base) {
  mslv::Mission m = base;
  for (auto& p : m.flight.phases)
    if (!std::holds_alternative<mslv::VerticalRiseConfig>(p.steering)) p.steering = Law{};
  return m;
}

int cmd_sampled(const Args& a) {
  double load_cpu = 0.0;
  const mslv::Mission base = load(a, load_cpu);
  std::vector<double> rates = a.get_list("--hz");
  if (rates.empty()) rates = {10.0, 100.0, 1000.0};
  const RunResult ref = run_once(base);
  Json j;
  j.begin_object().field("command", std::string("sampled")).field("mission", base.name);
  j.key("continuous").begin_object();
  write_run_detail(j, ref);
  j.field("cpu_s", ref.cpu_s).end_object();
  j.key("rates").begin_array();
  for (double hz : rates) {
    const double dt = 1.0 / hz;
    const HeldAxes axes = held_axes(base, dt);
    const mslv::Mission sampled = with_law<mslv::SampledSteeringConfig>(base);
    const mslv::Mission callback = with_law<mslv::ExternalSteeringConfig>(base);
    const double c0 = thread_cpu_s();
    mslv::Simulation s(sampled);
    long ticks = 0;
    for (long k = 0; s.status() == mslv::Status::kRunning; ++k, ++ticks) {
      s.set_command(axes.command(k));
      s.advance_to(static_cast<double>(k + 1) * dt);
    }
    const double sampled_cpu = thread_cpu_s() - c0;
    const mslv::Summary ss = s.summary();
    const double c1 = thread_cpu_s();
    mslv::Simulation cb(callback, [&](const mslv::SteeringInput& in) {
      double p = 0.0, y = 0.0;
      axes.at(in.t_s, p, y);
      return mslv::attitude_command(p, y, in);
    });
    cb.run();
    const double callback_cpu = thread_cpu_s() - c1;
    const mslv::Summary cs = cb.summary();
    j.begin_object().field("hz", hz).field("ticks", ticks);
    j.field("steps", ss.integrator.steps).field("rhs_evaluations", ss.integrator.rhs_evaluations);
    j.field("command_changes", s.command_changes());
    j.field("steps_per_tick", static_cast<double>(ss.integrator.steps) / static_cast<double>(ticks));
    j.field("cpu_s", sampled_cpu).field("cpu_per_tick_s", sampled_cpu / static_cast<double>(ticks));
    j.field("status", mslv::status_name(ss.status));
    j.field("perigee_alt_m", ss.perigee_alt_m).field("perigee_gap_m", ss.perigee_alt_m - ref.summary.perigee_alt_m);
    j.field("final_speed_gap_m_s", s.state()[mslv::kSpeed] - ref.x[mslv::kSpeed]);
    j.key("callback").begin_object();
    j.field("steps", cs.integrator.steps).field("rhs_evaluations", cs.integrator.rhs_evaluations);
    j.field("cpu_s", callback_cpu).field("status", mslv::status_name(cs.status));
    j.field("perigee_gap_m", cs.perigee_alt_m - ref.summary.perigee_alt_m);
    j.end_object().end_object();
  }
  j.end_array().end_object();
  std::cout << j.str() << '\n';
  return 0;
}

/// Testbed costs at --hz (default 100): a frame (set_command, advance_to one tick, navigation()),
/// save_state, and restore_state against flying to the same time, at --at times (default 100,
/// 300, 500 s), for the continuous mission and for its held-command replay (cmd_sampled).
int cmd_snapshot(const Args& a) {
  double load_cpu = 0.0;
  const mslv::Mission base = load(a, load_cpu);
  const double hz = a.get_double("--hz", 100.0), dt = 1.0 / hz;
  std::vector<double> times = a.get_list("--at");
  if (times.empty()) times = {100.0, 300.0, 500.0};
  const HeldAxes axes = held_axes(base, dt);
  const mslv::Mission sampled = with_law<mslv::SampledSteeringConfig>(base);
  Json j;
  j.begin_object().field("command", std::string("snapshot")).field("mission", base.name).field("hz", hz);
  {  // a frame: the command, one tick, the navigation state a testbed reads
    mslv::Simulation s(sampled);
    double nav_cpu = 0.0, sink = 0.0;
    long ticks = 0;
    const double c0 = thread_cpu_s();
    for (long k = 0; s.status() == mslv::Status::kRunning; ++k, ++ticks) {
      s.set_command(axes.command(k));
      s.advance_to(static_cast<double>(k + 1) * dt);
      const double n0 = thread_cpu_s();
      sink += s.navigation().specific_force_body_mps2.x();
      nav_cpu += thread_cpu_s() - n0;
    }
    const double total = thread_cpu_s() - c0;
    j.field("ticks", ticks).field("frame_cpu_s", total / static_cast<double>(ticks));
    j.field("navigation_cpu_s", nav_cpu / static_cast<double>(ticks)).field("sink", sink);
  }
  j.key("at").begin_array();
  for (double ts : times) {
    for (int held = 0; held < 2; ++held) {
      const mslv::Mission& m = held ? sampled : base;
      const double c0 = thread_cpu_s();
      mslv::Simulation s(m);
      for (long k = 0; s.status() == mslv::Status::kRunning && static_cast<double>(k) * dt < ts - 0.5 * dt; ++k) {
        if (held) s.set_command(axes.command(k));
        s.advance_to(held ? static_cast<double>(k + 1) * dt : ts);
        if (!held) break;
      }
      const double fly_cpu = thread_cpu_s() - c0;
      std::vector<double> save_cpu;
      mslv::Snapshot snap;
      for (int r = 0; r < 21; ++r) {
        const double c1 = thread_cpu_s();
        snap = s.save_state();
        save_cpu.push_back(thread_cpu_s() - c1);
      }
      std::vector<double> restore_cpu;
      for (int r = 0; r < 3; ++r) {
        const double c2 = thread_cpu_s();
        s.restore_state(snap);
        restore_cpu.push_back(thread_cpu_s() - c2);
      }
      const double restore = stats_of(restore_cpu).median;
      j.begin_object().field("t_s", s.time_s()).field("held_commands", held != 0).field("calls", snap.calls());
      j.field("fly_there_cpu_s", fly_cpu).field("save_cpu_s", stats_of(save_cpu).median);
      j.field("restore_cpu_s", restore).field("restore_over_fly", restore / fly_cpu);
      j.end_object();
    }
  }
  j.end_array().end_object();
  std::cout << j.str() << '\n';
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: bench_mslv {single|ladder|duration|coast|grid|throughput|rss|loop|sampled|snapshot|...} MISSION [options]\n"
                 "(see the comment at the top of bench/bench_mslv.cpp)\n";
    return 2;
  }
  if (std::string(argv[1]) == "spawn") return cmd_spawn(argc, argv);
  Args a;
  a.command = argv[1];
  a.mission = argv[2];
  for (int i = 3; i < argc; ++i) a.rest.emplace_back(argv[i]);
  try {
    if (a.command == "single") return cmd_single(a);
    if (a.command == "ladder") return cmd_ladder(a);
    if (a.command == "duration") return cmd_duration(a);
    if (a.command == "coast") return cmd_coast(a);
    if (a.command == "grid") return cmd_grid(a);
    if (a.command == "throughput") return cmd_throughput(a);
    if (a.command == "batch") return cmd_batch(a);
    if (a.command == "rss") return cmd_rss(a);
    if (a.command == "loop") return cmd_loop(a);
    if (a.command == "sensitivity") return cmd_sensitivity(a);
    if (a.command == "target") return cmd_target(a);
    if (a.command == "atmosphere") return cmd_atmosphere(a);
    if (a.command == "sampled") return cmd_sampled(a);
    if (a.command == "snapshot") return cmd_snapshot(a);
    std::cerr << "bench_mslv: unknown command '" << a.command << "'\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_mslv: " << e.what() << '\n';
    return 1;
  }
}
