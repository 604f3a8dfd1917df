// Levenberg-Marquardt targeting on exact sensitivities.
#include "mslv/analysis/targeting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>

#include "mslv/core/errors.hpp"
#include "mslv/simulation/mission_parameters.hpp"
#include "mslv/simulation/model_factory.hpp"

namespace mslv {
namespace {

std::string num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// A flight at one parameter point: outputs and (exact or finite-difference) Jacobian.
struct Point {
  Eigen::VectorXd p;          ///< parameters
  Eigen::VectorXd y;          ///< all outputs (FlightOutput order)
  Eigen::MatrixXd jacobian;   ///< all outputs x parameters (empty until computed)
  Status status = Status::kRunning;
  bool usable = false;        ///< the flight ended so that its outputs mean something
  SensitivityReport report;
};

/// Outputs worth targeting exist only for a flight that flew its plan or ended by impact.
bool usable(Status s) { return s == Status::kOrbit || s == Status::kSuborbital || s == Status::kImpact; }

class Solver {
 public:
  Solver(const Mission& m, const std::vector<FreeParameter>& free, const std::vector<TargetCondition>& conditions,
         const TargetOptions& options)
      : mission_(m), free_(free), conditions_(conditions), options_(options) {
    if (free.empty()) throw ConfigError("targeting needs at least one free parameter", m.source_file, "target.free");
    if (conditions.empty()) throw ConfigError("targeting needs at least one end condition", m.source_file, "target.conditions");
    for (const auto& f : free) {
      const MissionParameter p = find_parameter(m, f.path);  // throws for a bad path
      if (!p.differentiable && options.jacobian == TargetOptions::Jacobian::kExact)
        throw ConfigError("cannot be a free parameter of targeting (not differentiable)", m.source_file, f.path);
      if (!(f.lower <= f.upper))
        throw ConfigError("bounds [" + num(f.lower, 6) + ", " + num(f.upper, 6) + "] are empty", m.source_file, f.path);
      paths_.push_back(f.path);
      // Scale: the parameter's size, or its bound width, or 1.
      double s = std::abs(p.value);
      if (std::isfinite(f.upper - f.lower)) s = std::max(s, 1e-3 * (f.upper - f.lower));
      scale_.push_back(s > 0.0 ? s : 1.0);
    }
    for (auto& c : conditions_) {
      if (c.tolerance < 0.0 || !std::isfinite(c.tolerance) || !std::isfinite(c.value))
        throw ConfigError("target value and tolerance must be finite, tolerance >= 0", m.source_file,
                          std::string("target.") + flight_output_name(c.output));
      if (c.tolerance == 0.0) c.tolerance = default_target_tolerance(c.output);
    }
  }

  TargetResult solve(const std::function<void(const TargetIteration&)>& progress) {
    TargetResult out;
    const auto n = static_cast<Eigen::Index>(free_.size());
    Eigen::VectorXd p(n);
    for (Eigen::Index j = 0; j < n; ++j) p(j) = clamp(j, get_parameter(mission_, paths_[static_cast<std::size_t>(j)]));
    Point cur = evaluate(p, true);
    if (!cur.usable)
      throw IntegrationError("targeting cannot start: the initial flight ended '" + std::string(status_name(cur.status)) +
                                 "' (" + cur.report.message + ")", 0.0);
    double lambda = options_.initial_damping;
    report(out, 0, cur, 0.0, lambda, progress);
    bool stalled = false;
    for (int it = 1; it <= options_.max_iterations && !converged(cur); ++it) {
      const Eigen::MatrixXd J = scaled_jacobian(cur);
      const Eigen::VectorXd r = scaled_residual(cur);
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      const Eigen::VectorXd g = J.transpose() * r;
      bool accepted = false;
      double step_norm = 0.0;
      for (int tries = 0; tries < 12 && !accepted; ++tries) {
        Eigen::MatrixXd A = JtJ;
        for (Eigen::Index j = 0; j < n; ++j) A(j, j) += lambda * std::max(JtJ(j, j), 1e-12);
        const Eigen::VectorXd dz = A.ldlt().solve(-g);  // step in scaled parameters
        Eigen::VectorXd trial = cur.p;
        for (Eigen::Index j = 0; j < n; ++j) trial(j) = clamp(j, cur.p(j) + dz(j) * scale_[static_cast<std::size_t>(j)]);
        step_norm = ((trial - cur.p).array() / Eigen::Map<const Eigen::ArrayXd>(scale_.data(), n)).matrix().norm();
        if (step_norm < 1e-14) break;  // pinned at bounds, or no descent left
        Point next = evaluate(trial, true);
        if (next.usable && scaled_residual(next).norm() < r.norm()) {
          cur = std::move(next);
          lambda = std::max(lambda / 3.0, 1e-9);
          accepted = true;
        } else {
          lambda *= 4.0;
        }
      }
      if (!accepted) {
        stalled = true;
        break;
      }
      report(out, it, cur, step_norm, lambda, progress);
    }
    out.converged = converged(cur);
    out.mission = mission_at(cur.p);
    out.report = cur.report;
    out.runs = runs_;
    out.cpu_time_s = cpu_s_;
    out.message = out.converged ? "targets reached in " + std::to_string(out.history.size() - 1) + " iterations (" +
                                      std::to_string(runs_) + " flights): " + describe(cur)
                                : unreachable_message(cur, stalled);
    return out;
  }

 private:
  double clamp(Eigen::Index j, double v) const {
    const auto& f = free_[static_cast<std::size_t>(j)];
    return std::min(std::max(v, f.lower), f.upper);
  }

  Mission mission_at(const Eigen::VectorXd& p) const {
    Mission m = mission_;
    m.output.drop_impacts = false;  // no output of a design problem depends on where stages fall
    for (Eigen::Index j = 0; j < p.size(); ++j) set_parameter(m, paths_[static_cast<std::size_t>(j)], p(j));
    return m;
  }

  Point evaluate(const Eigen::VectorXd& p, bool with_jacobian) {
    Point pt;
    pt.p = p;
    const bool exact = options_.jacobian == TargetOptions::Jacobian::kExact;
    try {
      const Mission m = mission_at(p);
      if (exact && with_jacobian) {
        Simulation sim(m, paths_);
        sim.run();
        pt.report = flight_report(sim);
        pt.jacobian = pt.report.jacobian;
      } else {
        Simulation sim(m);
        sim.run();
        pt.report = flight_report(sim);
      }
    } catch (const Error& e) {
      // A trial point that cannot be flown (a value out of its range, a failed integration) is
      // a point to step back from, not the end of the solve.
      ++runs_;
      pt.report.message = e.what();
      pt.y = Eigen::VectorXd::Constant(kFlightOutputCount, std::nan(""));
      pt.status = Status::kRunning;
      pt.usable = false;
      return pt;
    }
    ++runs_;
    cpu_s_ += pt.report.cpu_time_s;
    pt.y = pt.report.values;
    pt.status = pt.report.status;
    pt.usable = usable(pt.status);  // the targeted outputs must be finite too
    for (const auto& c : conditions_) pt.usable = pt.usable && std::isfinite(pt.y(static_cast<int>(c.output)));
    if (!exact && with_jacobian && pt.usable) {  // forward differences
      pt.jacobian.resize(kFlightOutputCount, p.size());
      for (Eigen::Index j = 0; j < p.size(); ++j) {
        Eigen::VectorXd q = p;
        const double h = 1e-6 * scale_[static_cast<std::size_t>(j)];
        q(j) += h;
        const Point side = evaluate(q, false);
        pt.jacobian.col(j) = (side.y - pt.y) / h;
      }
    }
    return pt;
  }

  Eigen::VectorXd scaled_residual(const Point& pt) const {
    Eigen::VectorXd r(static_cast<Eigen::Index>(conditions_.size()));
    for (std::size_t i = 0; i < conditions_.size(); ++i) {
      const auto& c = conditions_[i];
      r(static_cast<Eigen::Index>(i)) = (pt.y(static_cast<int>(c.output)) - c.value) / c.tolerance;
    }
    return r;
  }
  Eigen::MatrixXd scaled_jacobian(const Point& pt) const {
    Eigen::MatrixXd J(static_cast<Eigen::Index>(conditions_.size()), pt.p.size());
    for (std::size_t i = 0; i < conditions_.size(); ++i)
      for (Eigen::Index j = 0; j < pt.p.size(); ++j)
        J(static_cast<Eigen::Index>(i), j) = pt.jacobian(static_cast<int>(conditions_[i].output), j) *
                                              scale_[static_cast<std::size_t>(j)] / conditions_[i].tolerance;
    return J;
  }
  bool converged(const Point& pt) const { return scaled_residual(pt).cwiseAbs().maxCoeff() <= 1.0; }

  void report(TargetResult& out, int it, const Point& pt, double step, double lambda,
              const std::function<void(const TargetIteration&)>& progress) const {
    TargetIteration ti;
    ti.iteration = it;
    ti.parameters = pt.p;
    ti.outputs.resize(static_cast<Eigen::Index>(conditions_.size()));
    ti.residuals.resize(ti.outputs.size());
    for (std::size_t i = 0; i < conditions_.size(); ++i) {
      ti.outputs(static_cast<Eigen::Index>(i)) = pt.y(static_cast<int>(conditions_[i].output));
      ti.residuals(static_cast<Eigen::Index>(i)) = ti.outputs(static_cast<Eigen::Index>(i)) - conditions_[i].value;
    }
    ti.scaled_norm = scaled_residual(pt).norm();
    ti.step_norm = step;
    ti.damping = lambda;
    ti.status = status_name(pt.status);
    out.history.push_back(ti);
    if (progress) progress(ti);
  }

  std::string describe(const Point& pt) const {
    std::string s;
    for (const auto& c : conditions_) {
      const double v = pt.y(static_cast<int>(c.output));
      s += (s.empty() ? "" : ", ") + std::string(flight_output_name(c.output)) + " = " + num(v, 6);
    }
    return s;
  }

  /// Why the targets were not met: the closest flight, the parameters pinned at a bound, and
  /// for orbit targets the energy shortfall as a delta-v.
  std::string unreachable_message(const Point& pt, bool stalled) const {
    std::string msg = std::string("targets not reached") + (stalled ? " (no step reduces the miss further)" : " (iteration limit)") +
                      ": closest flight ended '" + status_name(pt.status) + "' with ";
    for (std::size_t i = 0; i < conditions_.size(); ++i) {
      const auto& c = conditions_[i];
      msg += (i ? ", " : "") + std::string(flight_output_name(c.output)) + " = " + num(pt.y(static_cast<int>(c.output)), 6) +
             " (target " + num(c.value, 6) + ")";
    }
    std::string pinned;
    for (Eigen::Index j = 0; j < pt.p.size(); ++j) {
      const auto& f = free_[static_cast<std::size_t>(j)];
      if (pt.p(j) <= f.lower || pt.p(j) >= f.upper)
        pinned += (pinned.empty() ? "" : ", ") + f.path + " = " + num(pt.p(j), 6) + (pt.p(j) <= f.lower ? " (lower bound)" : " (upper bound)");
    }
    if (!pinned.empty()) msg += "; at a bound: " + pinned;
    // Energy: the orbit asked for against the one flown, as a delta-v at the injection speed.
    double ra = -1.0, rp = -1.0, a = -1.0;
    const double R = mission_.earth.radius_m;
    for (const auto& c : conditions_) {
      if (c.output == FlightOutput::kApogeeAltitude) ra = R + c.value;
      if (c.output == FlightOutput::kPerigeeAltitude) rp = R + c.value;
      if (c.output == FlightOutput::kSemiMajorAxis) a = c.value;
    }
    if (a < 0.0 && ra > 0.0 && rp > 0.0) a = 0.5 * (ra + rp);
    if (a > 0.0) {
      const double mu = keplerian_mu(mission_);
      const double e_target = -mu / (2.0 * a), e_flown = -mu / (2.0 * pt.y(static_cast<int>(FlightOutput::kSemiMajorAxis)));
      const double v = pt.y(static_cast<int>(FlightOutput::kInertialSpeed));
      if (std::isfinite(e_flown) && e_target > e_flown && v > 0.0)
        msg += "; the vehicle lacks about " + num((e_target - e_flown) / v, 0) +
               " m/s of delta-v for that orbit (energy short by " + num((e_target - e_flown) / 1e3, 1) + " kJ/kg)";
    }
    return msg;
  }

  Mission mission_;
  std::vector<FreeParameter> free_;
  std::vector<TargetCondition> conditions_;
  TargetOptions options_;
  std::vector<std::string> paths_;
  std::vector<double> scale_;
  int runs_ = 0;
  double cpu_s_ = 0.0;
};

}  // namespace

double default_target_tolerance(FlightOutput o) {
  switch (o) {
    case FlightOutput::kTimeFinal: return 1e-3;
    case FlightOutput::kAltitude:
    case FlightOutput::kPerigeeAltitude:
    case FlightOutput::kApogeeAltitude:
    case FlightOutput::kSemiMajorAxis: return 100.0;
    case FlightOutput::kSpeed:
    case FlightOutput::kInertialSpeed: return 0.01;
    case FlightOutput::kGamma:
    case FlightOutput::kInclination: return 1e-4;
    case FlightOutput::kMass: return 0.01;
    case FlightOutput::kEccentricity: return 1e-6;
    case FlightOutput::kMaxQ: return 1.0;
    case FlightOutput::kMinJettisonAltitude: return 100.0;
    case FlightOutput::kMaxAxialLoad: return 1e-3;
    case FlightOutput::kMaxAlpha: return 1e-4;
    case FlightOutput::kMaxQAlpha: return 1.0;
    case FlightOutput::kCount: break;
  }
  return 1.0;
}

TargetResult solve_targets(const Mission& mission, TargetOptions options,
                           const std::function<void(const TargetIteration&)>& progress) {
  if (!mission.target) throw ConfigError("the mission has no [target] section", mission.source_file, "target");
  std::vector<FreeParameter> free;
  for (const auto& f : mission.target->free) free.push_back({f.path, f.lower, f.upper});
  std::vector<TargetCondition> conditions;
  for (const auto& c : mission.target->conditions)
    conditions.push_back({flight_output_from_name(c.output, "target." + c.output), c.value, c.tolerance});
  options.max_iterations = mission.target->max_iterations;
  return solve_targets(mission, free, conditions, options, progress);
}

TargetResult solve_targets(const Mission& mission, const std::vector<FreeParameter>& free,
                           const std::vector<TargetCondition>& conditions, const TargetOptions& options,
                           const std::function<void(const TargetIteration&)>& progress) {
  Solver s(mission, free, conditions, options);
  return s.solve(progress);
}

}  // namespace mslv
