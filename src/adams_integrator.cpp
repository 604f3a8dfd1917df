// mslv's own Adams-Moulton integrator: see adams_integrator.hpp. Names and constants follow the
// CVODE description (Nordsieck array zn, step ratio eta, test quantities tq, order q, L = q + 1)
// so that each part can be read side by side with the method's documentation.
#include "adams_integrator.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <type_traits>

#include "mslv/core/errors.hpp"

namespace mslv::detail {
namespace {

constexpr double kUnitRoundoff = DBL_EPSILON;
constexpr double kFuzzFactor = 100.0;    // time fuzz of stop, output and root tests [units of roundoff]
constexpr double kHlbFactor = 100.0;     // first step: lower bound [units of roundoff of t]
constexpr double kHubFactor = 0.1;       // first step: upper bound as a fraction of the interval
constexpr double kHBias = 0.5;           // first step: safety factor
constexpr int kHinIterations = 4;
constexpr double kCorrectorCoefficient = 0.1;  // corrector convergence test constant
constexpr double kEtaMaxFixed = 1.5;     // step ratios below this keep h
constexpr double kEtaMaxFirst = 10000.0; // largest growth after the first step
constexpr double kEtaMaxGrowth = 10.0;   // largest growth after later steps
constexpr double kEtaMin = 0.1;          // smallest ratio after a successful step
constexpr double kEtaMaxErrorFail = 0.2; // largest ratio after the second error-test failure
constexpr double kEtaMinErrorFail = 0.1; // smallest ratio after an error-test failure
constexpr double kEtaConvFail = 0.25;    // ratio after a corrector failure
constexpr int kSmallErrorFails = 2;
constexpr double kAddon = 1e-6;
constexpr double kBias1 = 6.0, kBias2 = 6.0, kBias3 = 10.0;  // order q-1, q, q+1 error biases
constexpr int kLongWait = 10;
constexpr int kMaxConvFails = 10;
constexpr int kMaxErrorFails = 7;
constexpr int kErrorFailsBeforeOrderCut = 3;
constexpr int kMaxCorrections = 3;
constexpr double kRateDecay = 0.3;       // convergence-rate estimate decay
constexpr double kDivergence = 2.0;      // a correction this much larger than the last: diverging

/// CVODE's SUNMAX and SUNMIN (a > b ? a : b, a < b ? a : b): the same choice as std::max(b, a)
/// and std::min(b, a), which matters only for a NaN.
double sun_max(double a, double b) { return a > b ? a : b; }
double sun_min(double a, double b) { return a < b ? a : b; }

/// base^exponent for a positive base, 0 otherwise (as CVODE's SUNRpowerR).
double power(double base, double exponent) { return base <= 0.0 ? 0.0 : std::pow(base, exponent); }
/// base^k by repeated multiplication, k >= 0 (as SUNRpowerI).
double power(double base, int k) {
  double p = 1.0;
  for (int i = 1; i <= k; ++i) p *= base;
  return p;
}
/// sum over i = 0..iend of (-1)^i a[i] / (i + k): the integral from -1 to 0 of x^(k-1) times the
/// polynomial with coefficients a.
double alternating_sum(int iend, const double* a, int k) {
  if (iend < 0) return 0.0;
  double sum = 0.0;
  int sign = 1;
  for (int i = 0; i <= iend; ++i) {
    sum += sign * (a[i] / (i + k));
    sign = -sign;
  }
  return sum;
}

/// The Nordsieck array times the Pascal triangle matrix for order Q (Add: the prediction) or the
/// same sweep subtracting (its undoing after a failed attempt): for k = 1..Q, j = Q..k,
/// zn[j-1] += zn[j]. Each component's sums are done in that order (so the results are those of
/// the sweep by whole vectors), in registers, with the order known to the compiler.
template <int Q, bool Add>
void pascal_sweep(double* zn) {
  constexpr std::size_t n = AdamsIntegrator::kSize;
  static_assert(n % 2 == 0, "components are swept in pairs");
  // Two components at a time (GCC's vector extension: SSE2 pairs on x86-64, the same IEEE
  // additions as the scalar code).
  typedef double Pair __attribute__((vector_size(16)));
  for (std::size_t i = 0; i < n; i += 2) {
    Pair a[Q + 1];
    for (int j = 0; j <= Q; ++j) std::memcpy(&a[j], zn + static_cast<std::size_t>(j) * n + i, sizeof(Pair));
    for (int k = 1; k <= Q; ++k)
      for (int j = Q; j >= k; --j) a[j - 1] = Add ? a[j - 1] + a[j] : a[j - 1] - a[j];
    for (int j = 0; j < Q; ++j) std::memcpy(zn + static_cast<std::size_t>(j) * n + i, &a[j], sizeof(Pair));
  }
}

/// The interpolant's k-th derivative times h^k at s = (t - tn) / h for order Q:
/// out = sum over j = Q..K of j!/(j-K)! s^(j-K) zn[j], highest j first (the order of the vector
/// kernels' linear combination), two components at a time.
template <int Q, int K>
void nordsieck_combination(const double* zn, double s, double* out) {
  constexpr std::size_t n = AdamsIntegrator::kSize;
  typedef double Pair __attribute__((vector_size(16)));
  double c[Q + 1];
  for (int j = Q, v = 0; j >= K; --j, ++v) {
    double cj = 1.0;
    for (int i = j; i >= j - K + 1; --i) cj *= i;
    for (int i = 0; i < j - K; ++i) cj *= s;
    c[v] = cj;
  }
  for (std::size_t i = 0; i < n; i += 2) {
    Pair zj;
    std::memcpy(&zj, zn + static_cast<std::size_t>(Q) * n + i, sizeof(Pair));
    Pair acc = c[0] * zj;
    for (int j = Q - 1, v = 1; j >= K; --j, ++v) {
      std::memcpy(&zj, zn + static_cast<std::size_t>(j) * n + i, sizeof(Pair));
      acc += c[v] * zj;
    }
    std::memcpy(out + i, &acc, sizeof(Pair));
  }
}

/// Calls f(std::integral_constant<int, q>{}): the order q (1 to 12) as a compile-time constant for
/// the sweeps above (one switch, a jump table, for every caller).
template <class F>
void at_order(int q, F&& f) {
  static_assert(AdamsIntegrator::kMaxOrder == 12, "at_order() dispatches orders 1 to 12");
  switch (q) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    case 6: return f(std::integral_constant<int, 6>{});
    case 7: return f(std::integral_constant<int, 7>{});
    case 8: return f(std::integral_constant<int, 8>{});
    case 9: return f(std::integral_constant<int, 9>{});
    case 10: return f(std::integral_constant<int, 10>{});
    case 11: return f(std::integral_constant<int, 11>{});
    case 12: return f(std::integral_constant<int, 12>{});
    default: return;
  }
}

}  // namespace

AdamsIntegrator::AdamsIntegrator(OdeSystem& system, const IntegratorSettings& settings,
                                 const std::vector<double>& abs_tol)
    : system_(system), rtol_(settings.rtol) {
  if (abs_tol.size() != kSize) throw IntegrationError("absolute tolerances do not match the state", 0.0);
  std::copy(abs_tol.begin(), abs_tol.end(), atol_.begin());
  std::size_t controlled = 0;
  for (double a : atol_)
    if (!std::isinf(a)) ++controlled;
  if (controlled == 0) throw IntegrationError("no state component is in the error test", 0.0);
  norm_scale_ = std::sqrt(static_cast<double>(kSize) / static_cast<double>(controlled));
  qmax_ = settings.max_order > 0 ? std::min(settings.max_order, kMaxOrder) : kMaxOrder;
  hmax_inv_ = settings.max_step_s > 0.0 ? 1.0 / settings.max_step_s : 0.0;
}

void AdamsIntegrator::fail(const std::string& what) const {
  char where[96];
  std::snprintf(where, sizeof where, "at t = %.17g s and h = %.6g s, ", tn_, h_);
  throw IntegrationError(std::string("Adams integrator: ") + where + what, tn_);
}

bool AdamsIntegrator::rhs(double t, const double* y, double* ydot) {
  ++nfe_;
  system_.rhs(t, y, ydot);
  for (std::size_t i = 0; i < kSize; ++i)
    if (!std::isfinite(ydot[i])) return false;
  return true;
}

void AdamsIntegrator::roots(double t, const double* y, double* g) {
  ++nge_;
  system_.roots(t, y, g);
}

bool AdamsIntegrator::set_weights(const double* y) {
  for (std::size_t i = 0; i < kSize; ++i) {
    const double d = rtol_ * std::abs(y[i]) + atol_[i];
    if (!(d > 0.0)) return false;
    ewt_[i] = std::isinf(d) ? 0.0 : norm_scale_ / d;
  }
  return true;
}

double AdamsIntegrator::wrms(const double* v) const {
  double s = 0.0;
  for (std::size_t i = 0; i < kSize; ++i) {
    const double p = v[i] * ewt_[i];
    s += p * p;
  }
  return std::sqrt(s / static_cast<double>(kSize));
}

void AdamsIntegrator::reset(double t0, const double* y0, const std::vector<int>& directions) {
  done_.steps += nst_;
  done_.rhs_evaluations += nfe_;
  done_.root_evaluations += nge_;
  done_.error_test_failures += netf_;
  done_.nonlinear_failures += nnf_;
  nst_ = nfe_ = netf_ = nnf_ = nge_ = 0;
  if (started_) ++reinits_;
  started_ = true;
  tn_ = t0;
  std::copy(y0, y0 + kSize, z(0));
  q_ = 1;
  L_ = 2;
  qwait_ = L_;
  etamax_ = kEtaMaxFirst;
  hu_ = 0.0;
  must_reset_ = false;
  nrt_ = static_cast<int>(directions.size());
  rootdir_ = directions;
  iroots_.assign(directions.size(), 0);
  gactive_.assign(directions.size(), 1);
  glo_.assign(directions.size(), 0.0);
  ghi_.assign(directions.size(), 0.0);
  grout_.assign(directions.size(), 0.0);
}

IntegratorStats AdamsIntegrator::stats() const {
  IntegratorStats st = done_;
  st.steps += nst_;
  st.rhs_evaluations += nfe_;
  st.root_evaluations += nge_;
  st.error_test_failures += netf_;
  st.nonlinear_failures += nnf_;
  st.reinitialisations = reinits_;
  return st;
}

Integrator::Outcome AdamsIntegrator::step(double t_stop, double& t, double* y, std::vector<int>& roots_found) {
  // Every root ends a segment in the simulation (it restarts there), so the search never has to
  // resume inside a step after a root was returned.
  if (must_reset_) fail("a step was asked for after a root (or a failed root function) without a restart");
  if (nst_ > 0 && (t_stop - tn_) * h_ < 0.0) fail("the stop time " + std::to_string(t_stop) + " s is behind");
  tstop_ = t_stop;
  const auto stop_tests = [&]() -> bool {
    const double troundoff = kFuzzFactor * kUnitRoundoff * (std::abs(tn_) + std::abs(h_));
    if (std::abs(tn_ - tstop_) <= troundoff) {
      dense_output(tstop_, 0, y);
      t = tstop_;
      return true;
    }
    if ((tn_ + hprime_ - tstop_) * h_ > 0.0) {
      hprime_ = (tstop_ - tn_) * (1.0 - 4.0 * kUnitRoundoff);
      eta_ = hprime_ / h_;
    }
    return false;
  };
  if (nst_ == 0) {
    first_step(t_stop);
  } else if (stop_tests()) {
    return Integrator::Outcome::kStop;
  }
  if (nst_ > 0 && !set_weights(z(0))) fail("an error weight is not positive (a component's tolerance)");
  if (kUnitRoundoff * wrms(z(0)) > 1.0) fail("too much accuracy requested");
  take_step();
  const double troundoff = kFuzzFactor * kUnitRoundoff * (std::abs(tn_) + std::abs(h_));
  if (std::abs(tn_ - tstop_) <= troundoff) tn_ = tstop_;
  bool rooted = false;
  try {
    rooted = nrt_ > 0 && check_roots_in_step();
  } catch (...) {
    must_reset_ = true;  // the step is taken but its roots were not checked
    throw;
  }
  if (rooted) {
    must_reset_ = true;
    t = tlo_;
    std::copy(y_.begin(), y_.end(), y);
    std::copy(iroots_.begin(), iroots_.end(), roots_found.begin());
    return Integrator::Outcome::kRoot;
  }
  if (stop_tests()) return Integrator::Outcome::kStop;
  t = tn_;
  std::copy(z(0), z(0) + kSize, y);
  return Integrator::Outcome::kStep;
}

void AdamsIntegrator::first_step(double t_stop) {
  if (!set_weights(z(0))) fail("an initial error weight is not positive (a component's tolerance)");
  if (!rhs(tn_, z(0), z(1))) fail("the right-hand side is not finite at the first call");
  if ((t_stop - tn_) * (t_stop - tn_) <= 0.0) fail("the stop time equals the start time");
  h_ = initial_step(t_stop);
  const double rh = std::abs(h_) * hmax_inv_;
  if (rh > 1.0) h_ /= rh;
  if ((tn_ + h_ - tstop_) * h_ > 0.0) h_ = (tstop_ - tn_) * (1.0 - 4.0 * kUnitRoundoff);
  hscale_ = h_;
  hprime_ = h_;
  double* z1 = z(1);
  for (std::size_t i = 0; i < kSize; ++i) z1[i] = h_ * z1[i];
  if (nrt_ > 0) check_roots_at_start();
}

/// The first step's size (CVODE's cvHin): the geometric mean of a lower bound (roundoff) and an
/// upper bound (at most a tenth of the interval, and a forward Euler step that changes no
/// component by more than a tenth of itself), refined up to four times from the second
/// derivative estimated by a difference of f, then halved.
double AdamsIntegrator::initial_step(double tout) {
  const double tdiff = tout - tn_;
  if (tdiff == 0.0) fail("the stop time is too close to the start");
  const int sign = tdiff > 0.0 ? 1 : -1;
  const double tdist = std::abs(tdiff);
  const double tround = kUnitRoundoff * sun_max(std::abs(tn_), std::abs(tout));
  if (tdist < 2.0 * tround) fail("the stop time is too close to the start");
  const double hlb = kHlbFactor * tround;
  // Upper bound: |y0| / |y0'| with the weights as a floor on |y0|, and a tenth of the interval.
  const double* z0 = z(0);
  const double* z1 = z(1);
  double hub_inv = 0.0;
  for (std::size_t i = 0; i < kSize; ++i) {
    const double floor = kHubFactor * std::abs(z0[i]) + 1.0 * (1.0 / ewt_[i]);
    hub_inv = std::max(hub_inv,  // the max norm of the vector kernels
                        std::abs(std::abs(z1[i]) / floor));
  }
  double hub = kHubFactor * tdist;
  if (hub * hub_inv > 1.0) hub = 1.0 / hub_inv;
  double hg = std::sqrt(hlb * hub);
  if (hub < hlb) return sign == -1 ? -hg : hg;
  double hs = hg, hnew = hg, yddnrm = 0.0;
  for (int count1 = 1; count1 <= kHinIterations; ++count1) {
    bool hg_ok = false;
    for (int count2 = 1; count2 <= kHinIterations; ++count2) {
      if (ydd_norm(hg * sign, yddnrm) == 0) {
        hg_ok = true;
        break;
      }
      hg *= 0.2;
    }
    if (!hg_ok) {
      if (count1 <= 2) fail("the right-hand side is not finite near the start (repeatedly)");
      hnew = hs;  // a previous estimate that passed through f
      break;
    }
    hs = hg;
    hnew = (yddnrm * hub * hub > 2.0) ? std::sqrt(2.0 / yddnrm) : std::sqrt(hg * hub);
    if (count1 == kHinIterations) break;
    const double hrat = hnew / hg;
    if (hrat > 0.5 && hrat < 2.0) break;
    if (count1 > 1 && hrat > 2.0) {
      hnew = hg;
      break;
    }
    hg = hnew;
  }
  double h0 = kHBias * hnew;
  if (h0 < hlb) h0 = hlb;
  if (h0 > hub) h0 = hub;
  return sign == -1 ? -h0 : h0;
}

/// Weighted norm of the second derivative estimated from f at t + hg (Euler step from y0).
int AdamsIntegrator::ydd_norm(double hg, double& yddnrm) {
  const double* z0 = z(0);
  const double* z1 = z(1);
  for (std::size_t i = 0; i < kSize; ++i) y_[i] = hg * z1[i] + 1.0 * z0[i];
  if (!rhs(tn_ + hg, y_.data(), tempv_.data())) return 1;
  const double a = 1.0 / hg, b = -1.0 / hg;
  for (std::size_t i = 0; i < kSize; ++i) tempv_[i] = a * tempv_[i] + b * z1[i];
  yddnrm = wrms(tempv_.data());
  return 0;
}

void AdamsIntegrator::take_step() {
  if (nst_ > 0 && hprime_ != h_) {
    if (qprime_ != q_) {
      adjust_order(qprime_ - q_);
      q_ = qprime_;
      L_ = q_ + 1;
      qwait_ = L_;
    }
    rescale();
  }
  const double saved_t = tn_;
  int ncf = 0, nef = 0;
  double dsm = 0.0;
  bool predicted = false;  // zn holds a prediction (undone if the right-hand side throws)
  try {
  for (;;) {
    predict();
    predicted = true;
    set_coefficients();
    if (correct() != 0) {  // the corrector did not converge (or f was not finite): smaller step
      restore(saved_t);
      predicted = false;
      ++ncf;
      etamax_ = 1.0;
      if (ncf == kMaxConvFails)
        fail("the corrector convergence test failed repeatedly (or the right-hand side was not finite)");
      eta_ = kEtaConvFail;
      rescale();
      continue;
    }
    dsm = acnrm_ * tq_[2];
    if (dsm <= 1.0) break;
    // Error test failed: a smaller step, after three failures a lower order, at order 1 a fresh
    // start of the history from f.
    ++nef;
    ++netf_;
    restore(saved_t);
    predicted = false;
    if (nef == kMaxErrorFails) fail("the error test failed repeatedly");
    etamax_ = 1.0;
    if (nef <= kErrorFailsBeforeOrderCut) {
      eta_ = 1.0 / (power(kBias2 * dsm, 1.0 / L_) + kAddon);
      eta_ = sun_max(kEtaMinErrorFail, sun_max(eta_, 0.0));
      if (nef >= kSmallErrorFails) eta_ = sun_min(eta_, kEtaMaxErrorFail);
      rescale();
      continue;
    }
    if (q_ > 1) {
      eta_ = kEtaMinErrorFail;
      adjust_order(-1);
      L_ = q_;
      --q_;
      qwait_ = L_;
      rescale();
      continue;
    }
    eta_ = kEtaMinErrorFail;
    h_ *= eta_;
    hscale_ = h_;
    qwait_ = kLongWait;
    if (!rhs(tn_, z(0), tempv_.data())) fail("the right-hand side is not finite and the step cannot recover");
    double* z1 = z(1);
    for (std::size_t i = 0; i < kSize; ++i) z1[i] = h_ * tempv_[i];
  }
  } catch (...) {
    if (predicted) restore(saved_t);
    throw;
  }
  complete_step();
  prepare_next_step(dsm);
  etamax_ = kEtaMaxGrowth;
}

/// tn += h and zn times the Pascal triangle matrix: the predicted history at the new time.
void AdamsIntegrator::predict() {
  tn_ += h_;
  if ((tn_ - tstop_) * h_ > 0.0) tn_ = tstop_;  // every step() call sets the stop time
  double* zn = zn_.data();
  at_order(q_, [zn](auto order) { pascal_sweep<decltype(order)::value, true>(zn); });
}

/// Undoes predict() after a failed attempt.
void AdamsIntegrator::restore(double saved_t) {
  tn_ = saved_t;
  double* zn = zn_.data();
  at_order(q_, [zn](auto order) { pascal_sweep<decltype(order)::value, false>(zn); });
}

/// The Adams corrector polynomial's coefficients l and the test quantities tq for the current
/// order and step history (tq[1..3]: error constants at orders q-1, q, q+1; tq[4]: the
/// corrector's convergence test; tq[5]: for the order q+1 estimate).
void AdamsIntegrator::set_coefficients() {
  if (q_ == 1) {
    l_[0] = l_[1] = tq_[1] = tq_[5] = 1.0;
    tq_[2] = 0.5;
    tq_[3] = 1.0 / 12.0;
    tq_[4] = kCorrectorCoefficient / tq_[2];
  } else {
    std::array<double, kMaxL> m{};
    double hsum = h_;
    m[0] = 1.0;
    for (int i = 1; i <= q_; ++i) m[static_cast<std::size_t>(i)] = 0.0;
    for (int j = 1; j < q_; ++j) {
      if (j == q_ - 1 && qwait_ == 1) {
        const double sum = alternating_sum(q_ - 2, m.data(), 2);
        tq_[1] = q_ * sum / m[static_cast<std::size_t>(q_ - 2)];
      }
      const double xi_inv = h_ / hsum;
      for (int i = j; i >= 1; --i) m[static_cast<std::size_t>(i)] += m[static_cast<std::size_t>(i - 1)] * xi_inv;
      hsum += tau_[static_cast<std::size_t>(j)];
    }
    const double M0 = alternating_sum(q_ - 1, m.data(), 1);
    const double M1 = alternating_sum(q_ - 1, m.data(), 2);
    const double M0_inv = 1.0 / M0;
    l_[0] = 1.0;
    for (int i = 1; i <= q_; ++i) l_[static_cast<std::size_t>(i)] = M0_inv * (m[static_cast<std::size_t>(i - 1)] / i);
    const double xi = hsum / h_;
    const double xi_inv = 1.0 / xi;
    tq_[2] = M1 * M0_inv / xi;
    tq_[5] = xi / l_[static_cast<std::size_t>(q_)];
    if (qwait_ == 1) {
      for (int i = q_; i >= 1; --i) m[static_cast<std::size_t>(i)] += m[static_cast<std::size_t>(i - 1)] * xi_inv;
      const double M2 = alternating_sum(q_, m.data(), 2);
      tq_[3] = M2 * M0_inv / L_;
    }
    tq_[4] = kCorrectorCoefficient / tq_[2];
  }
  rl1_ = 1.0 / l_[1];
}

/// Fixed-point iteration on the correction acor = y_n - zn[0]: acor <- (h f(tn, zn[0] + acor) -
/// zn[1]) / l1, at most three times, with CVODE's convergence-rate test. 0 = converged.
int AdamsIntegrator::correct() {
  double crate = 1.0, delp = 0.0;  // convergence-rate estimate, the last change's norm
  std::fill(acor_.begin(), acor_.end(), 0.0);
  const double* z0 = z(0);
  const double* z1 = z(1);
  const double tol = tq_[4];
  for (int m = 0; m < kMaxCorrections; ++m) {
    for (std::size_t i = 0; i < kSize; ++i) y_[i] = z0[i] + acor_[i];
    if (!rhs(tn_, y_.data(), ftemp_.data())) {
      ++nnf_;
      return 1;
    }
    double s = 0.0;  // weighted norm of the change of the correction
    for (std::size_t i = 0; i < kSize; ++i) {
      const double updated = rl1_ * (h_ * ftemp_[i] + -1.0 * z1[i]);
      const double p = (updated - acor_[i]) * ewt_[i];
      s += p * p;
      acor_[i] = updated;
    }
    const double del = std::sqrt(s / static_cast<double>(kSize));
    if (m > 0) crate = sun_max(kRateDecay * crate, del / delp);
    const double dcon = del * sun_min(1.0, crate) / tol;
    if (dcon <= 1.0) {
      acnrm_ = m == 0 ? del : wrms(acor_.data());
      for (std::size_t i = 0; i < kSize; ++i) y_[i] = z0[i] + acor_[i];
      return 0;
    }
    if (m >= 1 && del > kDivergence * delp) break;
    delp = del;
  }
  ++nnf_;
  return 1;
}

/// The history after an order change by deltaq = +1 (a zero column) or -1 (each column adjusted
/// by a multiple of zn[q]; the polynomial q * integral_0^x u (u + xi_1) ... (u + xi_{q-2}) du).
void AdamsIntegrator::adjust_order(int deltaq) {
  if (q_ == 2 && deltaq != 1) return;
  if (deltaq == 1) {
    std::fill(z(L_), z(L_) + kSize, 0.0);
    return;
  }
  std::array<double, kMaxL + 1> c{};
  c.fill(0.0);
  c[1] = 1.0;
  double hsum = 0.0;
  for (int j = 1; j <= q_ - 2; ++j) {
    hsum += tau_[static_cast<std::size_t>(j)];
    const double xi = hsum / hscale_;
    for (int i = j + 1; i >= 1; --i) c[static_cast<std::size_t>(i)] = c[static_cast<std::size_t>(i)] * xi + c[static_cast<std::size_t>(i - 1)];
  }
  for (int j = 1; j <= q_ - 2; ++j) c[static_cast<std::size_t>(j + 1)] = q_ * (c[static_cast<std::size_t>(j)] / (j + 1));
  const double* zq = z(q_);
  for (int j = 2; j < q_; ++j) {
    const double a = -c[static_cast<std::size_t>(j)];
    double* zj = z(j);
    for (std::size_t i = 0; i < kSize; ++i) zj[i] = a * zq[i] + zj[i];
  }
}

/// zn[j] *= eta^j and h = hscale * eta.
void AdamsIntegrator::rescale() {
  double c = eta_;
  for (int j = 1; j <= q_; ++j) {
    double* zj = z(j);
    for (std::size_t i = 0; i < kSize; ++i) zj[i] = c * zj[i];
    c = eta_ * c;
  }
  h_ = hscale_ * eta_;
  hscale_ = h_;
}

void AdamsIntegrator::complete_step() {
  ++nst_;
  hu_ = h_;
  for (int i = q_; i >= 2; --i) tau_[static_cast<std::size_t>(i)] = tau_[static_cast<std::size_t>(i - 1)];
  if (q_ == 1 && nst_ > 1) tau_[2] = tau_[1];
  tau_[1] = h_;
  for (int j = 0; j <= q_; ++j) {
    const double a = l_[static_cast<std::size_t>(j)];
    double* zj = z(j);
    for (std::size_t i = 0; i < kSize; ++i) zj[i] = a * acor_[i] + zj[i];
  }
  --qwait_;
  if (qwait_ == 1 && q_ != qmax_) {  // keep this correction for the order q+1 estimate
    std::copy(acor_.begin(), acor_.end(), z(qmax_));
    saved_tq5_ = tq_[5];
  }
}

/// The next step's ratio eta and order: every q+1 steps the largest of the ratios the error
/// estimates at orders q-1, q and q+1 allow, otherwise order q's.
void AdamsIntegrator::prepare_next_step(double dsm) {
  if (etamax_ == 1.0) {  // after a failure in this step: no change
    qwait_ = std::max(qwait_, 2);
    qprime_ = q_;
    hprime_ = h_;
    eta_ = 1.0;
    return;
  }
  etaq_ = 1.0 / (power(kBias2 * dsm, 1.0 / L_) + kAddon);
  if (qwait_ != 0) {
    eta_ = etaq_;
    qprime_ = q_;
    set_eta();
    return;
  }
  qwait_ = 2;
  etaqm1_ = eta_lower_order();
  etaqp1_ = eta_higher_order();
  choose_eta();
  set_eta();
}

void AdamsIntegrator::set_eta() {
  if (eta_ > 0.0 && eta_ < kEtaMaxFixed) {  // within the dead band: keep h
    eta_ = 1.0;
    hprime_ = h_;
    return;
  }
  if (eta_ >= kEtaMaxFixed) {
    eta_ = sun_min(eta_, etamax_);
    eta_ /= sun_max(1.0, std::abs(h_) * hmax_inv_ * eta_);
  } else {
    eta_ = sun_max(eta_, kEtaMin);
    eta_ = sun_max(eta_, 0.0 / std::abs(h_));
  }
  hprime_ = h_ * eta_;
}

double AdamsIntegrator::eta_lower_order() const {
  if (q_ <= 1) return 0.0;
  const double ddn = wrms(z(q_)) * tq_[1];
  return 1.0 / (power(kBias1 * ddn, 1.0 / q_) + kAddon);
}

double AdamsIntegrator::eta_higher_order() {
  if (q_ == qmax_ || saved_tq5_ == 0.0) return 0.0;
  const double cquot = (tq_[5] / saved_tq5_) * power(h_ / tau_[2], L_);
  const double* saved = z(qmax_);
  const double a = -cquot;
  for (std::size_t i = 0; i < kSize; ++i) tempv_[i] = a * saved[i] + 1.0 * acor_[i];
  const double dup = wrms(tempv_.data()) * tq_[3];
  return 1.0 / (power(kBias3 * dup, 1.0 / (L_ + 1)) + kAddon);
}

void AdamsIntegrator::choose_eta() {
  const double etam = sun_max(etaqm1_, sun_max(etaq_, etaqp1_));
  if (etam > 0.0 && etam < kEtaMaxFixed) {
    eta_ = 1.0;
    qprime_ = q_;
  } else if (etam == etaq_) {
    eta_ = etaq_;
    qprime_ = q_;
  } else if (etam == etaqm1_) {
    eta_ = etaqm1_;
    qprime_ = q_ - 1;
  } else {
    eta_ = etaqp1_;
    qprime_ = q_ + 1;
  }
}

void AdamsIntegrator::dense_output(double t, int k, double* out) const {
  double tfuzz = kFuzzFactor * kUnitRoundoff * (std::abs(tn_) + std::abs(hu_));
  if (hu_ < 0.0) tfuzz = -tfuzz;
  const double tp = tn_ - hu_ - tfuzz, tn1 = tn_ + tfuzz;
  if ((t - tp) * (t - tn1) > 0.0) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "dense output at t = %.17g s outside the last step [%.17g, %.17g] s", t, tn_ - hu_, tn_);
    throw IntegrationError(std::string("Adams integrator: ") + msg, t);
  }
  if (k < 0 || k > 1) throw IntegrationError("Adams integrator: dense output of a derivative other than 0 or 1", t);
  const double s = (t - tn_) / h_;
  const double* zn = zn_.data();
  if (k == 0) {
    at_order(q_, [&](auto order) { nordsieck_combination<decltype(order)::value, 0>(zn, s, out); });
    return;
  }
  at_order(q_, [&](auto order) { nordsieck_combination<decltype(order)::value, 1>(zn, s, out); });
  const double r = 1.0 / power(h_, k);
  for (std::size_t i = 0; i < kSize; ++i) out[i] = r * out[i];
}

/// At a start: a root function exactly zero there is inactive until it moves off zero (checked a
/// small step ahead along the Euler direction), so a restart on a root does not stop again.
void AdamsIntegrator::check_roots_at_start() {
  std::fill(iroots_.begin(), iroots_.end(), 0);
  tlo_ = tn_;
  ttol_ = (std::abs(tn_) + std::abs(h_)) * kUnitRoundoff * 100.0;
  roots(tlo_, z(0), glo_.data());
  bool zroot = false;
  for (int i = 0; i < nrt_; ++i)
    if (std::abs(glo_[static_cast<std::size_t>(i)]) == 0.0) {
      zroot = true;
      gactive_[static_cast<std::size_t>(i)] = 0;
    }
  if (!zroot) return;
  const double hratio = sun_max(ttol_ / std::abs(h_), 0.1);
  const double smallh = hratio * h_;
  const double tplus = tlo_ + smallh;
  const double* z0 = z(0);
  const double* z1 = z(1);
  for (std::size_t i = 0; i < kSize; ++i) y_[i] = 1.0 * z0[i] + hratio * z1[i];
  roots(tplus, y_.data(), ghi_.data());
  for (std::size_t i = 0; i < static_cast<std::size_t>(nrt_); ++i)
    if (!gactive_[i] && std::abs(ghi_[i]) != 0.0) {
      gactive_[i] = 1;
      glo_[i] = ghi_[i];
    }
}

/// After a step: the root functions at its end, and a root search on the interpolant where one
/// changed sign in its direction. True with the root in trout/tlo, y_ and iroots_.
bool AdamsIntegrator::check_roots_in_step() {
  thi_ = tn_;
  std::copy(z(0), z(0) + kSize, y_.begin());
  roots(thi_, y_.data(), ghi_.data());
  ttol_ = (std::abs(tn_) + std::abs(h_)) * kUnitRoundoff * 100.0;
  const bool found = find_root();
  for (std::size_t i = 0; i < static_cast<std::size_t>(nrt_); ++i)
    if (!gactive_[i] && grout_[i] != 0.0) gactive_[i] = 1;
  tlo_ = trout_;
  glo_ = grout_;
  if (!found) return false;
  dense_output(trout_, 0, y_.data());
  return true;
}

/// Which active root functions go from glo_ to `g` across zero in their direction (`sgnchg`,
/// with the one of largest |g / (g - glo)| in `imax`, unchanged when none does) and whether one
/// that may fire is exactly zero at `g` (`zroot`).
void AdamsIntegrator::scan_roots(const std::vector<double>& g, bool& zroot, bool& sgnchg, int& imax) const {
  double maxfrac = 0.0;
  zroot = sgnchg = false;
  for (std::size_t i = 0; i < static_cast<std::size_t>(nrt_); ++i) {
    if (!gactive_[i]) continue;
    const double lo = glo_[i], dir = static_cast<double>(rootdir_[i]);
    if (std::abs(g[i]) == 0.0) {
      if (dir * lo <= 0.0) zroot = true;
    } else if (lo * g[i] < 0.0 && dir * lo <= 0.0) {
      const double gfrac = std::abs(g[i] / (g[i] - lo));
      if (gfrac > maxfrac) {
        sgnchg = true;
        maxfrac = gfrac;
        imax = static_cast<int>(i);
      }
    }
  }
}

/// The Illinois-modified secant search of CVODE's cvRootfind on [tlo, thi], to ttol.
bool AdamsIntegrator::find_root() {
  const auto active = [&](int i) { return gactive_[static_cast<std::size_t>(i)] != 0; };
  const auto dir = [&](int i) { return static_cast<double>(rootdir_[static_cast<std::size_t>(i)]); };
  int imax = 0;
  bool zroot = false, sgnchg = false;
  scan_roots(ghi_, zroot, sgnchg, imax);
  if (!sgnchg) {
    trout_ = thi_;
    grout_ = ghi_;
    if (!zroot) return false;
    for (int i = 0; i < nrt_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      iroots_[u] = 0;
      if (!active(i)) continue;
      if (std::abs(ghi_[u]) == 0.0 && dir(i) * glo_[u] <= 0.0) iroots_[u] = glo_[u] > 0 ? -1 : 1;
    }
    return true;
  }
  double alph = 1.0;
  int side = 0, sideprev = -1;
  for (;;) {
    if (std::abs(thi_ - tlo_) <= ttol_) break;
    alph = sideprev == side ? (side == 2 ? alph * 2.0 : alph * 0.5) : 1.0;
    const auto im = static_cast<std::size_t>(imax);
    double tmid = thi_ - (thi_ - tlo_) * ghi_[im] / (ghi_[im] - alph * glo_[im]);
    if (std::abs(tmid - tlo_) < 0.5 * ttol_) {
      const double fracint = std::abs(thi_ - tlo_) / ttol_;
      const double fracsub = fracint > 5.0 ? 0.1 : 0.5 / fracint;
      tmid = tlo_ + fracsub * (thi_ - tlo_);
    }
    if (std::abs(thi_ - tmid) < 0.5 * ttol_) {
      const double fracint = std::abs(thi_ - tlo_) / ttol_;
      const double fracsub = fracint > 5.0 ? 0.1 : 0.5 / fracint;
      tmid = thi_ - fracsub * (thi_ - tlo_);
    }
    dense_output(tmid, 0, y_.data());
    roots(tmid, y_.data(), grout_.data());
    sideprev = side;
    scan_roots(grout_, zroot, sgnchg, imax);
    if (sgnchg) {  // the sign change is in (tlo, tmid)
      thi_ = tmid;
      ghi_ = grout_;
      side = 1;
      if (std::abs(thi_ - tlo_) <= ttol_) break;
      continue;
    }
    if (zroot) {  // a zero at tmid
      thi_ = tmid;
      ghi_ = grout_;
      break;
    }
    tlo_ = tmid;  // the sign change is in (tmid, thi)
    glo_ = grout_;
    side = 2;
    if (std::abs(thi_ - tlo_) <= ttol_) break;
  }
  trout_ = thi_;
  for (int i = 0; i < nrt_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    grout_[u] = ghi_[u];
    iroots_[u] = 0;
    if (!active(i)) continue;
    if (std::abs(ghi_[u]) == 0.0 && dir(i) * glo_[u] <= 0.0) iroots_[u] = glo_[u] > 0 ? -1 : 1;
    if (glo_[u] * ghi_[u] < 0.0 && dir(i) * glo_[u] <= 0.0) iroots_[u] = glo_[u] > 0 ? -1 : 1;
  }
  return true;
}

}  // namespace mslv::detail
