#pragma once
// mslv's own Adams-Moulton integrator (integrator.engine = "mslv"): the variable-order,
// variable-step Adams method in Nordsieck form with fixed-point correction, directional root
// finding and dense output, for the plain (no sensitivity) runs. Internal: Integrator
// (src/cvode_integrator.cpp) is the interface the simulation sees.
//
// It runs the algorithm of CVODE's Adams method step for step: the same predictor and corrector,
// error test, order and step-size selection with the same constants, the same first-step estimate
// and the same root search (Hindmarsh et al., "SUNDIALS: Suite of nonlinear and
// differential/algebraic equation solvers", ACM TOMS 31, 2005, and the CVODE user guide's
// "Mathematical considerations"), with each vector operation written as the element-wise
// expression CVODE's vector kernels (src/nvector_kernels.cpp) evaluate, so that on the same
// problem both engines take the same steps. What it saves is the per-step machinery: the
// Nordsieck array, corrector and error estimates as flat arrays swept in fused loops, instead of
// one generic vector-kernel call per operation (about 20 per step for the prediction alone).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "mslv/core/state.hpp"
#include "mslv/simulation/integrator.hpp"

namespace mslv::detail {

/// For the flight state (kStateSize components: every loop's trip count is known to the
/// compiler). Integrator uses CVODES for any other size.
class AdamsIntegrator {
 public:
  static constexpr std::size_t kSize = kStateSize;
  /// `abs_tol` as Integrator's (an infinite one: out of the error test).
  AdamsIntegrator(OdeSystem& system, const IntegratorSettings& settings, const std::vector<double>& abs_tol);

  void reset(double t0, const double* y0, const std::vector<int>& directions);
  Integrator::Outcome step(double t_stop, double& t, double* y, std::vector<int>& roots_found);
  /// k-th derivative (k = 0, 1) of the interpolant at `t` within the last step.
  void dense_output(double t, int k, double* out) const;
  IntegratorStats stats() const;

  static constexpr int kMaxOrder = 12;

 private:
  static constexpr int kMaxL = kMaxOrder + 1;
  enum class Attempt { kSuccess, kRetry, kConvergenceFailure };

  using Vector = std::array<double, kSize>;
  double* z(int j) { return zn_.data() + static_cast<std::size_t>(j) * kSize; }
  const double* z(int j) const { return zn_.data() + static_cast<std::size_t>(j) * kSize; }
  /// f(t, y) into `ydot`; false if a component is not finite (a recoverable failure).
  bool rhs(double t, const double* y, double* ydot);
  void roots(double t, const double* y, double* g);
  bool set_weights(const double* y);
  double wrms(const double* v) const;
  [[noreturn]] void fail(const std::string& what) const;

  void first_step(double t_stop);
  double initial_step(double tout);
  int ydd_norm(double hg, double& yddnrm);
  void take_step();
  void predict();
  void restore(double saved_t);
  void set_coefficients();
  int correct();
  void adjust_order(int deltaq);
  void rescale();
  void complete_step();
  void prepare_next_step(double dsm);
  void set_eta();
  void choose_eta();
  double eta_lower_order() const;
  double eta_higher_order();
  // Root finding
  void check_roots_at_start();
  bool check_roots_in_step();
  bool find_root();
  void scan_roots(const std::vector<double>& g, bool& zroot, bool& sgnchg, int& imax) const;

  OdeSystem& system_;
  double rtol_;
  double norm_scale_;
  Vector atol_{};
  int qmax_;
  double hmax_inv_;

  std::array<double, (kMaxOrder + 1) * kSize> zn_{};  // Nordsieck array: zn[j] = h^j y^(j) / j!
  Vector ewt_{}, acor_{}, y_{}, tempv_{}, ftemp_{};
  double tn_ = 0.0, h_ = 0.0, hprime_ = 0.0, hscale_ = 0.0, hu_ = 0.0;
  double eta_ = 1.0, etamax_ = 1.0, etaq_ = 0.0, etaqm1_ = 0.0, etaqp1_ = 0.0;
  double saved_tq5_ = 0.0, acnrm_ = 0.0, rl1_ = 0.0;
  double tstop_ = 0.0;
  int q_ = 1, qprime_ = 1, L_ = 2, qwait_ = 2;
  long nst_ = 0;
  std::array<double, kMaxL + 1> tau_{}, tq_{}, l_{};

  // Roots: CVODE's bookkeeping (cvRcheck1, cvRcheck3, cvRootfind).
  int nrt_ = 0;
  std::vector<int> rootdir_, iroots_;
  std::vector<char> gactive_;
  std::vector<double> glo_, ghi_, grout_;
  double tlo_ = 0.0, thi_ = 0.0, trout_ = 0.0, ttol_ = 0.0;
  bool must_reset_ = false;  // after a root (or a throwing root function): reset() first

  // Counters of this segment, and of the earlier ones.
  long nfe_ = 0, netf_ = 0, nnf_ = 0, nge_ = 0;
  IntegratorStats done_;
  long reinits_ = 0;
  bool started_ = false;
};

}  // namespace mslv::detail
