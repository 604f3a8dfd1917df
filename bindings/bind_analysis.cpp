// Design tools (include/mslv/analysis/, include/mslv/simulation/mission_parameters.hpp): key
// paths, sensitivities, targeting. Results are returned as plain dicts of NumPy arrays; the
// Pythonic wrappers (named rows and columns) are in python/mslv/design.py. The GIL is released
// while flights run; the targeting progress callback takes it back for each report.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>

#include "bindings.hpp"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mslv/analysis/batch.hpp"
#include "mslv/campaign/campaign.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/analysis/sensitivity.hpp"
#include "mslv/analysis/targeting.hpp"
#include "mslv/simulation/mission_parameters.hpp"

namespace mslv_py {
namespace {
using namespace mslv;

py::list output_names() {
  py::list l;
  for (int i = 0; i < kFlightOutputCount; ++i) l.append(flight_output_name(static_cast<FlightOutput>(i)));
  return l;
}

py::dict parameter_dict(const MissionParameter& p) {
  py::dict d;
  d["path"] = p.path;
  d["unit"] = p.unit;
  d["value"] = p.value;
  d["differentiable"] = p.differentiable;
  return d;
}

py::dict report_dict(const SensitivityReport& r) {
  py::dict d;
  d["status"] = status_name(r.status);
  d["message"] = r.message;
  d["outputs"] = output_names();
  py::list params;
  for (const auto& p : r.parameters) params.append(parameter_dict(p));
  d["parameters"] = params;
  d["values"] = r.values;
  d["jacobian"] = r.jacobian;
  d["final_state"] = Eigen::MatrixXd(r.final_state);
  d["cpu_time_s"] = r.cpu_time_s;
  return d;
}

py::dict iteration_dict(const TargetIteration& t) {
  py::dict d;
  d["iteration"] = t.iteration;
  d["parameters"] = t.parameters;
  d["outputs"] = t.outputs;
  d["residuals"] = t.residuals;
  d["scaled_norm"] = t.scaled_norm;
  d["step_norm"] = t.step_norm;
  d["damping"] = t.damping;
  d["status"] = t.status;
  return d;
}

py::dict batch_dict(const BatchResult& r) {
  py::dict d;
  d["parameters"] = r.parameters;
  d["values"] = r.values;
  d["outputs"] = output_names();
  d["results"] = r.outputs;
  py::list status;
  for (Status s : r.status) status.append(status_name(s));
  d["status"] = status;
  d["error"] = r.error;
  d["steps"] = r.steps;
  d["alpha_limited"] = std::vector<bool>(r.alpha_limited.begin(), r.alpha_limited.end());
  // Drop points as columns per body (first seen in run order); NaN where a run has none. A name
  // that two bodies of one run share (a stage and an item) gets " #2", " #3" on its repeats.
  auto keys_of = [](const std::vector<DropImpact>& run) {
    std::vector<std::string> keys;
    for (const auto& b : run) {
      const auto repeats = std::count_if(keys.begin(), keys.end(), [&](const std::string& k) {
        return k == b.name || k.rfind(b.name + " #", 0) == 0;
      });
      keys.push_back(repeats ? b.name + " #" + std::to_string(repeats + 1) : b.name);
    }
    return keys;
  };
  std::vector<std::string> names;
  for (const auto& run : r.drops)
    for (const auto& k : keys_of(run))
      if (std::find(names.begin(), names.end(), k) == names.end()) names.push_back(k);
  const auto n = static_cast<Eigen::Index>(r.drops.size());
  py::dict drops;
  for (const auto& name : names) {
    Eigen::MatrixXd c = Eigen::MatrixXd::Constant(n, 5, std::numeric_limits<double>::quiet_NaN());
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& run = r.drops[static_cast<std::size_t>(i)];
      const std::vector<std::string> keys = keys_of(run);
      for (std::size_t k = 0; k < run.size(); ++k) {
        const DropImpact& b = run[k];
        if (keys[k] == name && b.impacted)
          c.row(i) << b.t_s, b.lat_rad * kRadToDeg, std::remainder(b.lon_rad, 2 * kPi) * kRadToDeg, b.speed_mps, b.range_m;
      }
    }
    py::dict body;
    const char* cols[] = {"t_s", "lat_deg", "lon_deg", "speed_m_s", "range_m"};
    for (int k = 0; k < 5; ++k) body[cols[k]] = Eigen::VectorXd(c.col(k));
    drops[py::str(name)] = body;
  }
  d["drops"] = drops;
  d["cpu_time_s"] = r.cpu_time_s;
  d["wall_time_s"] = r.wall_time_s;
  d["threads"] = r.threads;
  return d;
}

/// Runs `fly(options)` with the GIL released and a progress function that takes the GIL back
/// for each report: Python's progress(done, total) and Ctrl-C, which stops the batch (runs in
/// flight finish) and raises KeyboardInterrupt.
template <class F>
BatchResult run_with_progress(int threads, const py::object& progress, double progress_interval_s, F&& fly) {
  BatchOptions o;
  o.threads = threads;
  o.progress_interval_s = progress_interval_s;
  bool interrupted = false;
  o.progress = [&](std::size_t done, std::size_t total) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;
      return false;
    }
    if (progress.is_none()) return true;
    const py::object go = progress(done, total);
    return go.is_none() || py::bool_(go);  // False (or anything falsy but None) stops
  };
  BatchResult r;
  {
    py::gil_scoped_release nogil;
    r = fly(o);
  }
  if (interrupted) throw py::error_already_set();
  return r;
}

py::dict dispersion_dict(const DispersionConfig& c) {
  using D = DispersionConfig::Distribution;
  using M = DispersionConfig::Mode;
  py::dict d;
  d["path"] = c.path;
  d["mode"] = c.mode == M::kAdditive ? "additive" : c.mode == M::kMultiplicative ? "multiplicative" : "absolute";
  switch (c.distribution) {
    case D::kNormal:
      d["distribution"] = "normal";
      d["mean"] = c.mean;
      d["sigma"] = c.sigma;
      if (std::isfinite(c.truncation_sigma)) d["truncate_sigma"] = c.truncation_sigma;
      break;
    case D::kUniform:
      d["distribution"] = "uniform";
      d["min"] = c.lower;
      d["max"] = c.upper;
      break;
    case D::kChoice:
      d["distribution"] = "choice";
      d["values"] = c.values;
      if (!c.weights.empty()) d["weights"] = c.weights;
      break;
  }
  return d;
}

}  // namespace

py::list free_list(const std::vector<FreeParameterConfig>& free) {
  py::list l;
  for (const auto& f : free) l.append(py::make_tuple(f.path, f.lower, f.upper));
  return l;
}
py::list condition_list(const std::vector<OutputConditionConfig>& c) {
  py::list l;
  for (const auto& k : c) l.append(py::make_tuple(k.output, k.value, k.tolerance));
  return l;
}

void bind_analysis(py::module_& m) {
  m.def("design_problems", [](const Mission& mission) {
          py::dict d;
          if (mission.target) {
            py::dict t;
            t["free"] = free_list(mission.target->free);
            t["conditions"] = condition_list(mission.target->conditions);
            t["max_iterations"] = mission.target->max_iterations;
            d["target"] = t;
          }
          if (mission.optimise) {
            const OptimiseConfig& o = *mission.optimise;
            py::dict t;
            t["objective"] = o.objective;
            t["maximise"] = o.maximise;
            t["free"] = free_list(o.free);
            t["conditions"] = condition_list(o.conditions);
            py::list b;
            for (const auto& k : o.constraints) b.append(py::make_tuple(k.output, k.lower, k.upper));
            t["constraints"] = b;
            t["method"] = o.method;
            t["max_iterations"] = o.max_iterations;
            d["optimise"] = t;
          }
          return d;
        }, py::arg("mission"), "The [target] and [optimise] sections of the mission file, as dicts (absent: no key).");
  m.def("default_target_tolerance", [](const std::string& name) { return default_target_tolerance(flight_output_from_name(name)); },
        py::arg("output"), "Default tolerance of a target on `output` (docs/targeting.md).");
  m.def("flight_output_names", &output_names, "Names of the end-of-flight outputs (rows of a sensitivity Jacobian).");
  m.def("mission_parameters", [](const Mission& mission) {
          py::list l;
          for (const auto& p : mission_parameters(mission)) l.append(parameter_dict(p));
          return l;
        }, py::arg("mission"), "Every numeric field of the mission: dicts with path, unit, value, differentiable.");
  m.def("get_parameter", &get_parameter, py::arg("mission"), py::arg("path"),
        "Value of the field at key path `path`, in the path's unit. Raises ConfigError for a bad path.");
  m.def("set_parameter", &set_parameter, py::arg("mission"), py::arg("path"), py::arg("value"),
        "Sets the field at key path `path` (value in the path's unit). Raises ConfigError for a bad path.");
  // Each copies the mission before releasing the GIL: another thread may change it meanwhile.
  m.def("compute_sensitivities", [](const Mission& mission, const std::vector<std::string>& parameters) {
          SensitivityReport r;
          const Mission copy = mission;
          {
            py::gil_scoped_release nogil;
            r = compute_sensitivities(copy, parameters);
          }
          return report_dict(r);
        }, py::arg("mission"), py::arg("parameters"),
        "One flight with exact sensitivities to the parameters (key paths): dict of outputs, Jacobian, final state.");
  m.def("flight_outputs", [](const Mission& mission) {
          SensitivityReport r;
          Mission copy = mission;
          copy.output.drop_impacts = false;  // the outputs do not depend on where the stages fall
          {
            py::gil_scoped_release nogil;
            Simulation sim(copy);
            sim.run();
            r = flight_report(sim);
          }
          return report_dict(r);
        }, py::arg("mission"), "One plain flight's end-of-flight outputs (no derivatives).");
  m.def("run_batch",
        [](const Mission& mission, const std::vector<std::string>& parameters, const Eigen::MatrixXd& values,
           int threads, py::object progress, double progress_interval_s) {
          const Mission copy = mission;
          return batch_dict(run_with_progress(threads, progress, progress_interval_s, [&](const BatchOptions& o) {
            return run_batch(copy, parameters, values, o);
          }));
        },
        py::arg("mission"), py::arg("parameters"), py::arg("values"), py::arg("threads") = 0,
        py::arg("progress") = py::none(), py::arg("progress_interval_s") = 0.5,
        "Flies the mission once per row of `values` (runs x parameters) with those key paths set, no trajectory "
        "kept, on `threads` worker threads (0 = all). progress(done, total) is called about every "
        "progress_interval_s; returning False stops. Dict of NumPy arrays (docs/python.md).");
  m.def("set_dispersions",
        [](Mission& mission, const std::string& toml_text, const std::string& name) {
          load_dispersions_string(mission, toml_text, name);
        },
        py::arg("mission"), py::arg("toml_text"), py::arg("name") = "<dispersions>",
        "Replaces the mission's dispersions and correlations with the [[dispersion]] / [[correlation]] entries "
        "of TOML text, checked as in a mission file (ConfigError names the entry's key).");
  m.def("dispersions",
        [](const Mission& mission) {
          py::list out;
          for (const auto& d : mission.dispersions) out.append(dispersion_dict(d));
          py::list corr;
          for (const auto& c : mission.correlations)
            corr.append(py::dict(py::arg("paths") = py::make_tuple(c.first, c.second), py::arg("coefficient") = c.coefficient));
          return py::make_tuple(out, corr);
        },
        py::arg("mission"), "(dispersions, correlations) of the mission as dicts with the file's keys.");
  m.def("dispersion_paths",
        [](const Mission& mission) {
          const DispersionSampler sampler(mission);
          return py::make_tuple(sampler.paths(), sampler.nominal());
        },
        py::arg("mission"), "(paths, nominal values) of the dispersed fields ([*] expanded), the columns of a draw.");
  m.def("draw_dispersions",
        [](const Mission& mission, std::uint64_t seed, std::uint64_t first, std::size_t count) {
          const DispersionSampler sampler(mission);
          return sampler.draw(seed, first, count);
        },
        py::arg("mission"), py::arg("seed"), py::arg("first"), py::arg("count"),
        "Field values drawn for runs first .. first+count-1 with `seed` (runs x paths).");
  m.def("campaign_uniform", &campaign_uniform, py::arg("seed"), py::arg("run"), py::arg("stream"), py::arg("counter"),
        "The counter-based uniform number in (0, 1) behind every draw (docs/monte-carlo.md).");
  m.def("run_campaign",
        [](const Mission& mission, std::uint64_t seed, std::uint64_t first, std::size_t count, int threads,
           py::object progress, double progress_interval_s) {
          const Mission copy = mission;
          const DispersionSampler sampler(copy);
          CampaignChunk c;
          py::dict d = batch_dict(run_with_progress(threads, progress, progress_interval_s, [&](const BatchOptions& o) {
            c = run_campaign(copy, sampler, seed, first, count, o);
            return c.runs;
          }));
          d["seed"] = seed;
          d["first"] = first;
          return d;
        },
        py::arg("mission"), py::arg("seed"), py::arg("first"), py::arg("count"), py::arg("threads") = 0,
        py::arg("progress") = py::none(), py::arg("progress_interval_s") = 0.5,
        "Flies runs first .. first+count-1 of the mission's campaign with `seed` (dispersions drawn per run) on "
        "`threads` worker threads. The run_batch dict plus seed and first.");
  m.def("solve_targets",
        [](const Mission& mission, const std::vector<std::tuple<std::string, double, double>>& free,
           const std::vector<std::tuple<std::string, double, double>>& conditions, int max_iterations,
           const std::string& jacobian, py::object progress) {
          std::vector<FreeParameter> fp;
          for (const auto& [path, lo, hi] : free) fp.push_back({path, lo, hi});
          std::vector<TargetCondition> tc;
          for (const auto& [name, value, tol] : conditions)
            tc.push_back({flight_output_from_name(name, "target." + name), value, tol});
          TargetOptions opt;
          opt.max_iterations = max_iterations;
          if (jacobian == "finite_difference") opt.jacobian = TargetOptions::Jacobian::kFiniteDifference;
          else if (jacobian != "exact")
            throw ConfigError("jacobian must be \"exact\" or \"finite_difference\" (got \"" + jacobian + "\")");
          std::function<void(const TargetIteration&)> report;
          if (!progress.is_none())
            report = [&progress](const TargetIteration& t) {
              py::gil_scoped_acquire gil;
              progress(iteration_dict(t));
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            };
          TargetResult r;
          const Mission copy = mission;
          {
            py::gil_scoped_release nogil;
            r = solve_targets(copy, fp, tc, opt, report);
          }
          py::dict d;
          d["converged"] = r.converged;
          d["message"] = r.message;
          d["mission"] = r.mission;
          py::list h;
          for (const auto& t : r.history) h.append(iteration_dict(t));
          d["history"] = h;
          d["report"] = report_dict(r.report);
          d["runs"] = r.runs;
          d["cpu_time_s"] = r.cpu_time_s;
          return d;
        },
        py::arg("mission"), py::arg("free"), py::arg("conditions"), py::arg("max_iterations") = 30,
        py::arg("jacobian") = "exact", py::arg("progress") = py::none(),
        "Levenberg-Marquardt targeting. free: [(path, lower, upper)], conditions: [(output, value, tolerance)] "
        "(tolerance 0 = default). Returns a dict (converged, message, mission, history, report, runs, cpu_time_s).");
}

}  // namespace mslv_py
