// Batches of flights on worker threads (include/mslv/analysis/batch.hpp).
#include "mslv/analysis/batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <thread>

#include "mslv/core/errors.hpp"
#include "mslv/simulation/mission_parameters.hpp"
#include "mslv/simulation/simulation.hpp"
#include "cpu_time.hpp"

namespace mslv {

using detail::thread_cpu_seconds;

std::size_t BatchResult::failed() const {
  return static_cast<std::size_t>(std::count_if(error.begin(), error.end(), [](const std::string& e) { return !e.empty(); }));
}

BatchResult run_batch(const Mission& mission, const std::vector<std::string>& parameters,
                      const Eigen::MatrixXd& values, const BatchOptions& options) {
  if (values.cols() != static_cast<Eigen::Index>(parameters.size()))
    throw ConfigError("run_batch: values has " + std::to_string(values.cols()) + " columns for " +
                          std::to_string(parameters.size()) + " parameters",
                      {}, "parameters");
  if (!(options.progress_interval_s > 0.0 && options.progress_interval_s <= 1e6))
    throw ConfigError("run_batch: progress_interval_s must be > 0 and <= 1e6 s", {}, "progress_interval_s");
  Mission base = mission;
  base.output.record_trajectory = false;
  for (const auto& p : parameters) find_parameter(base, p);  // names the nearest path if unknown
  const std::size_t runs = static_cast<std::size_t>(values.rows());

  BatchResult r;
  r.parameters = parameters;
  r.values = values;
  r.outputs = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(runs), kFlightOutputCount,
                                        std::numeric_limits<double>::quiet_NaN());
  r.status.assign(runs, Status::kRunning);
  r.error.assign(runs, "not flown: stopped");
  r.steps.assign(runs, 0);
  r.alpha_limited.assign(runs, 0);
  r.drops.assign(runs, {});
  r.cpu_time_s = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(runs));
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t want = options.threads > 0 ? static_cast<std::size_t>(options.threads) : hw;
  const std::size_t threads = std::min(want, runs);

  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  auto fly = [&](std::size_t i) {
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    const double c0 = thread_cpu_seconds();
    try {
      Mission m = base;
      const Eigen::VectorXd v = values.row(row).transpose();
      set_parameters(m, parameters, v.data());
      Simulation sim(std::move(m));
      sim.run();
      const SensitivityReport rep = flight_report(sim);
      r.outputs.row(row) = rep.values.transpose();
      r.status[i] = sim.status();
      const Summary sum = sim.summary();
      r.steps[i] = sum.integrator.steps;
      r.alpha_limited[i] = sum.first_alpha_limited_t_s >= 0.0;
      r.drops[i] = sum.drops;
      r.error[i].clear();
    } catch (const Error& e) {
      r.error[i] = e.what();
    } catch (const std::exception& e) {
      r.error[i] = std::string("unexpected error: ") + e.what();
    } catch (...) {
      r.error[i] = "unexpected error";
    }
    r.cpu_time_s(row) = thread_cpu_seconds() - c0;
  };
  auto worker = [&] {
    for (std::size_t i; !stop.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < runs;) {
      fly(i);  // each run writes only its own rows and entries
      if (done.fetch_add(1) + 1 == runs) {
        std::lock_guard<std::mutex> lock(mutex);
        finished.notify_all();
      }
    }
  };

  const auto w0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  pool.reserve(threads);
  try {
    for (std::size_t k = 0; k < threads; ++k) pool.emplace_back(worker);
  } catch (...) {  // could not start a thread: finish with those that started
    if (pool.empty()) throw;
  }
  r.threads = static_cast<int>(pool.size());
  std::size_t reported = runs + 1;
  if (options.progress) {
    std::unique_lock<std::mutex> lock(mutex);
    const auto interval = std::chrono::duration<double>(options.progress_interval_s);
    while (done.load() < runs && !stop.load()) {
      finished.wait_for(lock, interval, [&] { return done.load() >= runs; });
      lock.unlock();
      bool go = true;
      try {
        reported = done.load();
        go = options.progress(reported, runs);
      } catch (...) {
        stop = true;
        for (auto& t : pool) t.join();
        throw;
      }
      if (!go) stop = true;
      lock.lock();
    }
  }
  for (auto& t : pool) t.join();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  if (options.progress && !stop.load() && reported != done.load()) options.progress(done.load(), runs);
  return r;
}

}  // namespace mslv
