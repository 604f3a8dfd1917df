#pragma once
/// ODE integrator with root finding and forward sensitivities: mslv's own Adams engine
/// (src/adams_integrator.cpp) or CVODES, behind a firewall (no SUNDIALS types here).

#include <memory>
#include <vector>

#include "mslv/simulation/mission.hpp"

namespace mslv {

namespace detail {
class AdamsIntegrator;
}

/// The system integrated: right-hand side and root functions. Implementations must not throw
/// from these (mslv's engine lets an exception propagate after restoring its history; CVODES
/// stores it and rethrows after CVode returns; cheaper not to).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  virtual void roots(double t, const double* y, double* g) = 0;
  /// Sensitivity right-hand sides (only for an integrator built with sensitivities): `y` holds
  /// the state (n values) followed by the columns S_j = dy/dp_j (n values each); write
  /// dS_j/dt = f_y S_j + f_p_j after the first n entries of `ydot` (its first n are ignored).
  virtual void sensitivity_rhs(double t, const double* y, double* ydot) {
    (void)t, (void)y, (void)ydot;
  }
};

/// Counters accumulated over the whole run.
struct IntegratorStats {
  long steps = 0, rhs_evaluations = 0, root_evaluations = 0, error_test_failures = 0;
  long nonlinear_failures = 0, reinitialisations = 0;
  long sensitivity_rhs_evaluations = 0;  ///< calls of the sensitivity right-hand side (all columns)
};

/// Variable-order, variable-step integrator (CVODE's Adams method in mslv's engine or CVODES, or
/// CVODES' BDF) with directional root finding
/// and dense output. One per Simulation; not shared between threads.
class Integrator {
 public:
  enum class Outcome { kStep, kRoot, kStop };
  /// `abs_tol[i]` is component i's absolute tolerance; an infinite one keeps the component out
  /// of the error test and the corrector's convergence test (as CVODES treats quadratures with
  /// errconQ off): its value follows the steps the others choose, and the weighted norm is taken
  /// over the other components only.
  ///
  /// With `sensitivities` = k > 0 the integrator also carries k columns of forward
  /// sensitivities (CVODES, simultaneous corrector, in the error test). Every vector this class
  /// takes or gives is then packed as [y (n), S_1 (n), ..., S_k (n)]: `abs_tol` (n (1 + k)
  /// entries, the columns' own absolute tolerances), `reset`'s y0, and the outputs of `step`
  /// and `interpolate`.
  Integrator(OdeSystem& system, std::size_t n, const IntegratorSettings& settings,
             const std::vector<double>& abs_tol, int sensitivities = 0);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// (Re)starts at (t0, y0) with `directions.size()` root functions (+1 rising, -1 falling).
  void reset(double t0, const double* y0, const std::vector<int>& directions);
  /// Takes one internal step, never past `t_stop`; stops early at a root. Returns the time
  /// reached in `t`, the state in `y` and, on kRoot, which roots fired in `roots_found`
  /// (sized to the number of roots; +1/-1 = fired rising/falling, 0 = not).
  Outcome step(double t_stop, double& t, double* y, std::vector<int>& roots_found);
  /// What dense output fills: the packed state and sensitivities, or the state's n values only
  /// (cheaper on a sensitivity run: the columns are not interpolated).
  enum class Part { kAll, kStateOnly };
  /// Interpolated state at `t` within the last step (dense output).
  void interpolate(double t, double* y, Part part = Part::kAll) const { dense_output(t, 0, y, part); }
  /// Time derivative of the interpolant at `t` within the last step.
  void interpolate_rate(double t, double* ydot, Part part = Part::kAll) const { dense_output(t, 1, ydot, part); }
  IntegratorStats stats() const;

 private:
  void init_sensitivities(const std::vector<double>& abs_tol, bool bdf);
  /// k-th time derivative of the interpolant at t (k = 0, 1), packed as the class says.
  void dense_output(double t, int k, double* out, Part part) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;                       // CVODES
  std::unique_ptr<detail::AdamsIntegrator> native_;  // or mslv's own Adams method (engine "mslv")
};

}  // namespace mslv
