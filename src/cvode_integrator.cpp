// CVODES glue: the only translation unit that includes SUNDIALS. Plain runs use CVODES as
// CVODE; a sensitivity run adds CVODES' forward sensitivities (simultaneous corrector).
#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <exception>
#include <string>

#include "mslv/core/errors.hpp"
#include "mslv/simulation/integrator.hpp"
#include "adams_integrator.hpp"
#include "nvector_kernels.hpp"

namespace mslv {
namespace {

struct ContextDeleter { void operator()(SUNContext c) const { SUNContext_Free(&c); } };
struct VectorDeleter { void operator()(N_Vector v) const { N_VDestroy(v); } };
struct CvodeDeleter { void operator()(void* m) const { CVodeFree(&m); } };
struct NlsDeleter { void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); } };
struct MatrixDeleter { void operator()(SUNMatrix a) const { SUNMatDestroy(a); } };
struct LinSolDeleter { void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); } };

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using CvodePtr = std::unique_ptr<void, CvodeDeleter>;
using NlsPtr = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NlsDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter>;

/// An owned array of N_Vectors (the sensitivity columns and their tolerances).
class VectorArray {
 public:
  VectorArray() = default;
  VectorArray(int count, N_Vector like) : v_(count > 0 ? N_VCloneVectorArray(count, like) : nullptr), count_(count) {
    if (count > 0 && !v_) throw IntegrationError("N_VCloneVectorArray failed", 0.0);
  }
  ~VectorArray() { if (v_) N_VDestroyVectorArray(v_, count_); }
  VectorArray(const VectorArray&) = delete;
  VectorArray& operator=(const VectorArray&) = delete;
  VectorArray& operator=(VectorArray&& o) noexcept {
    std::swap(v_, o.v_);
    std::swap(count_, o.count_);
    return *this;
  }
  N_Vector* get() const { return v_; }
  N_Vector operator[](int j) const { return v_[j]; }

 private:
  N_Vector* v_ = nullptr;
  int count_ = 0;
};

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string out = name ? name : "unknown flag";
  std::free(name);
  return out;
}

}  // namespace

struct Integrator::Impl {
  OdeSystem* system = nullptr;
  std::size_t n = 0;
  int ns = 0;                   // sensitivity columns (free parameters)
  IntegratorSettings settings;
  // Declaration order = reverse destruction order: context freed last.
  ContextPtr ctx;
  VectorPtr y, abstol, dky;
  VectorArray yS, abstolS, dkyS;     // sensitivities: column j = dy/dp_j
  std::vector<double> packed_y, packed_ydot;  // [y, S_1, ..., S_ns] for the system's callback
  double rtol = 0.0;
  double norm_scale = 1.0;      // sqrt(n / components in the error test): the norm over those only
  NlsPtr nls, nls_sens;
  MatrixPtr matrix;
  LinSolPtr linsol;
  CvodePtr mem;
  std::exception_ptr pending;   // exception thrown inside a callback, rethrown after CVode
  std::string last_message;     // CVODE's own error text
  bool initialised = false;
  long reinits = 0;             // restarts after the first start
  bool started = false;
  IntegratorStats done;         // counters of earlier segments (CVodeReInit zeroes CVODE's)

  IntegratorStats current() const {
    IntegratorStats st;
    void* m = mem.get();
    CVodeGetNumSteps(m, &st.steps);
    CVodeGetNumRhsEvals(m, &st.rhs_evaluations);
    if (linsol) {  // BDF: add the difference-quotient Jacobian's evaluations
      long jacobian_rhs = 0;
      CVodeGetNumLinRhsEvals(m, &jacobian_rhs);
      st.rhs_evaluations += jacobian_rhs;
    }
    CVodeGetNumGEvals(m, &st.root_evaluations);
    CVodeGetNumErrTestFails(m, &st.error_test_failures);
    CVodeGetNumNonlinSolvConvFails(m, &st.nonlinear_failures);
    if (ns > 0) {  // the simultaneous corrector counts its failures with the state's
      long sens_rhs = 0;
      CVodeGetSensNumRhsEvals(m, &sens_rhs);
      st.sensitivity_rhs_evaluations = sens_rhs;
    }
    return st;
  }

  void check(int flag, const char* call, double t) {
    if (pending) {
      auto e = pending;
      pending = nullptr;
      std::rethrow_exception(e);
    }
    if (flag < 0) {
      std::string msg = std::string("CVODE ") + call + " failed: " + flag_name(flag);
      if (!last_message.empty()) msg += " (" + last_message + ")";
      throw IntegrationError(msg, t);
    }
  }

  static int rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      const double* yp = N_VGetArrayPointer(y);
      double* dp = N_VGetArrayPointer(ydot);
      self->system->rhs(t, yp, dp);
      for (std::size_t i = 0; i < self->n; ++i)
        if (!std::isfinite(dp[i])) return 1;  // recoverable: CVODE retries with a smaller step
      return 0;
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }
  /// Sensitivity right-hand sides of all columns at once: packs y and the columns into one
  /// vector for the system, unpacks the derivatives.
  static int sens_rhs_cb(int count, sunrealtype t, N_Vector y, N_Vector, N_Vector* yS, N_Vector* ySdot, void* user,
                         N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    try {
      const std::size_t n = self->n;
      double* packed = self->packed_y.data();
      const double* yp = N_VGetArrayPointer(y);
      std::copy(yp, yp + n, packed);
      for (int j = 0; j < count; ++j) {
        const double* sj = N_VGetArrayPointer(yS[j]);
        std::copy(sj, sj + n, packed + n * (1 + static_cast<std::size_t>(j)));
      }
      self->system->sensitivity_rhs(t, packed, self->packed_ydot.data());
      for (int j = 0; j < count; ++j) {
        const double* src = self->packed_ydot.data() + n * (1 + static_cast<std::size_t>(j));
        double* dj = N_VGetArrayPointer(ySdot[j]);
        for (std::size_t i = 0; i < n; ++i) {
          if (!std::isfinite(src[i])) return 1;  // recoverable
          dj[i] = src[i];
        }
      }
      return 0;
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }
  /// Copies the integrator's state and sensitivities (or their dense output) into `out`.
  void pack(N_Vector state, const VectorArray& columns, double* out) const {
    const double* yp = N_VGetArrayPointer(state);
    std::copy(yp, yp + n, out);
    for (int j = 0; j < ns; ++j) {
      const double* sj = N_VGetArrayPointer(columns[j]);
      std::copy(sj, sj + n, out + n * (1 + static_cast<std::size_t>(j)));
    }
  }
  /// Error weights: 1 / (rtol |y_i| + atol_i) times norm_scale, and 0 for a component whose
  /// atol is infinite (out of the error test, as CVODES keeps quadratures with errconQ off).
  static int ewt_cb(N_Vector y, N_Vector ewt, void* user) {
    auto* self = static_cast<Impl*>(user);
    const double* yp = N_VGetArrayPointer(y);
    const double* a = N_VGetArrayPointer(self->abstol.get());
    double* w = N_VGetArrayPointer(ewt);
    for (std::size_t i = 0; i < self->n; ++i) {
      const double d = self->rtol * std::abs(yp[i]) + a[i];
      if (!(d > 0.0)) return -1;
      w[i] = std::isinf(d) ? 0.0 : self->norm_scale / d;
    }
    return 0;
  }
  static int root_cb(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->system->roots(t, N_VGetArrayPointer(y), g);
      return 0;
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }
#if SUNDIALS_VERSION_MAJOR >= 7
  static void err_cb(int, const char*, const char*, const char* msg, SUNErrCode, void* user, SUNContext) {
    static_cast<Impl*>(user)->last_message = msg ? msg : "";
  }
#else
  static void err_cb(int, const char*, const char*, char* msg, void* user) {
    static_cast<Impl*>(user)->last_message = msg ? msg : "";
  }
#endif
};

Integrator::Integrator(OdeSystem& system, std::size_t n, const IntegratorSettings& settings,
                       const std::vector<double>& abs_tol, int sensitivities)
{
  if (settings.engine == IntegratorSettings::Engine::kMslv && settings.method == IntegratorSettings::Method::kAdams &&
      sensitivities == 0 && n == detail::AdamsIntegrator::kSize) {
    native_ = std::make_unique<detail::AdamsIntegrator>(system, settings, abs_tol);
    return;
  }
  impl_ = std::make_unique<Impl>();
  Impl& s = *impl_;
  s.system = &system;
  s.n = n;
  s.ns = sensitivities;
  if (sensitivities < 0 || abs_tol.size() != n * (1 + static_cast<std::size_t>(sensitivities)))
    throw IntegrationError("absolute tolerances do not match the state and its sensitivities", 0.0);
  s.settings = settings;
  SUNContext raw_ctx = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  if (SUNContext_Create(SUN_COMM_NULL, &raw_ctx) != 0) throw IntegrationError("SUNContext_Create failed", 0.0);
#else
  if (SUNContext_Create(nullptr, &raw_ctx) != 0) throw IntegrationError("SUNContext_Create failed", 0.0);
#endif
  s.ctx.reset(raw_ctx);
#if SUNDIALS_VERSION_MAJOR >= 7
  SUNContext_ClearErrHandlers(raw_ctx);
  SUNContext_PushErrHandler(raw_ctx, &Impl::err_cb, &s);
#endif
  const auto len = static_cast<sunindextype>(n);
  s.y.reset(N_VNew_Serial(len, raw_ctx));
  s.abstol.reset(N_VNew_Serial(len, raw_ctx));
  s.dky.reset(N_VNew_Serial(len, raw_ctx));
  if (!s.y || !s.abstol || !s.dky) throw IntegrationError("N_VNew_Serial failed", 0.0);
  for (N_Vector v : {s.y.get(), s.abstol.get(), s.dky.get()}) detail::install_fast_serial_kernels(v);
  double* a = N_VGetArrayPointer(s.abstol.get());
  std::size_t controlled = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = abs_tol.at(i);
    if (!std::isinf(a[i])) ++controlled;
  }
  if (controlled == 0) throw IntegrationError("no state component is in the error test", 0.0);
  s.rtol = settings.rtol;
  s.norm_scale = std::sqrt(static_cast<double>(n) / static_cast<double>(controlled));
  N_VConst(0.0, s.y.get());
  const bool bdf = settings.method == IntegratorSettings::Method::kBdf;
  s.mem.reset(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, raw_ctx));
  if (!s.mem) throw IntegrationError("CVodeCreate failed", 0.0);
#if SUNDIALS_VERSION_MAJOR < 7
  CVodeSetErrHandlerFn(s.mem.get(), &Impl::err_cb, &s);
#endif
  s.check(CVodeInit(s.mem.get(), &Impl::rhs_cb, 0.0, s.y.get()), "CVodeInit", 0.0);
  s.check(CVodeSetUserData(s.mem.get(), &s), "CVodeSetUserData", 0.0);
  if (controlled == n) {
    s.check(CVodeSVtolerances(s.mem.get(), settings.rtol, s.abstol.get()), "CVodeSVtolerances", 0.0);
  } else {
    s.check(CVodeWFtolerances(s.mem.get(), &Impl::ewt_cb), "CVodeWFtolerances", 0.0);
  }
  s.check(CVodeSetMaxNumSteps(s.mem.get(), settings.max_steps), "CVodeSetMaxNumSteps", 0.0);
  if (settings.max_order > 0)
    s.check(CVodeSetMaxOrd(s.mem.get(), settings.max_order), "CVodeSetMaxOrd", 0.0);
  if (settings.max_step_s > 0.0)
    s.check(CVodeSetMaxStep(s.mem.get(), settings.max_step_s), "CVodeSetMaxStep", 0.0);
  if (bdf) {
    s.matrix.reset(SUNDenseMatrix(len, len, raw_ctx));
    s.linsol.reset(SUNLinSol_Dense(s.y.get(), s.matrix.get(), raw_ctx));
    if (!s.matrix || !s.linsol) throw IntegrationError("dense linear solver creation failed", 0.0);
    s.check(CVodeSetLinearSolver(s.mem.get(), s.linsol.get(), s.matrix.get()), "CVodeSetLinearSolver", 0.0);
  } else {
    s.nls.reset(SUNNonlinSol_FixedPoint(s.y.get(), 0, raw_ctx));
    if (!s.nls) throw IntegrationError("SUNNonlinSol_FixedPoint failed", 0.0);
    s.check(CVodeSetNonlinearSolver(s.mem.get(), s.nls.get()), "CVodeSetNonlinearSolver", 0.0);
  }
  if (s.ns > 0) init_sensitivities(abs_tol, bdf);
  s.initialised = true;
}

/// Forward sensitivities (CVODES, simultaneous corrector, the columns in the error test with
/// the state's rtol and their own absolute tolerances; the same fixed-point or Newton iteration
/// as the state).
void Integrator::init_sensitivities(const std::vector<double>& abs_tol, bool bdf) {
  Impl& s = *impl_;
  s.yS = VectorArray(s.ns, s.y.get());
  s.abstolS = VectorArray(s.ns, s.y.get());
  s.dkyS = VectorArray(s.ns, s.y.get());
  s.packed_y.assign(abs_tol.size(), 0.0);
  s.packed_ydot.assign(abs_tol.size(), 0.0);
  for (int j = 0; j < s.ns; ++j) {
    N_VConst(0.0, s.yS[j]);
    double* a = N_VGetArrayPointer(s.abstolS[j]);
    for (std::size_t i = 0; i < s.n; ++i) a[i] = abs_tol[s.n * (1 + static_cast<std::size_t>(j)) + i];
    // The state's norm scale (components out of the test) applies to the columns too:
    // 1 / (rtol |s| + atol) scaled by k is 1 / ((rtol/k) |s| + atol/k).
    N_VScale(1.0 / s.norm_scale, s.abstolS[j], s.abstolS[j]);
  }
  s.check(CVodeSensInit(s.mem.get(), s.ns, CV_SIMULTANEOUS, &Impl::sens_rhs_cb, s.yS.get()), "CVodeSensInit", 0.0);
  s.check(CVodeSensSVtolerances(s.mem.get(), s.rtol / s.norm_scale, s.abstolS.get()), "CVodeSensSVtolerances", 0.0);
  s.check(CVodeSetSensErrCon(s.mem.get(), SUNTRUE), "CVodeSetSensErrCon", 0.0);
  if (!bdf) {  // BDF keeps CVODES' default, Newton on the state's dense linear solver
    s.nls_sens.reset(SUNNonlinSol_FixedPointSens(s.ns + 1, s.y.get(), 0, s.ctx.get()));
    if (!s.nls_sens) throw IntegrationError("SUNNonlinSol_FixedPointSens failed", 0.0);
    s.check(CVodeSetNonlinearSolverSensSim(s.mem.get(), s.nls_sens.get()), "CVodeSetNonlinearSolverSensSim", 0.0);
  }
}

Integrator::~Integrator() = default;

void Integrator::reset(double t0, const double* y0, const std::vector<int>& directions) {
  if (native_) return native_->reset(t0, y0, directions);
  Impl& s = *impl_;
  double* y = N_VGetArrayPointer(s.y.get());
  for (std::size_t i = 0; i < s.n; ++i) y[i] = y0[i];
  for (int j = 0; j < s.ns; ++j) {
    double* sj = N_VGetArrayPointer(s.yS[j]);
    for (std::size_t i = 0; i < s.n; ++i) sj[i] = y0[s.n * (1 + static_cast<std::size_t>(j)) + i];
  }
  const IntegratorStats c = s.current();
  s.done.steps += c.steps;
  s.done.rhs_evaluations += c.rhs_evaluations;
  s.done.root_evaluations += c.root_evaluations;
  s.done.error_test_failures += c.error_test_failures;
  s.done.nonlinear_failures += c.nonlinear_failures;
  s.done.sensitivity_rhs_evaluations += c.sensitivity_rhs_evaluations;
  s.check(CVodeReInit(s.mem.get(), t0, s.y.get()), "CVodeReInit", t0);
  if (s.ns > 0) s.check(CVodeSensReInit(s.mem.get(), CV_SIMULTANEOUS, s.yS.get()), "CVodeSensReInit", t0);
  if (s.started) ++s.reinits;
  s.started = true;
  const int nr = static_cast<int>(directions.size());
  // Freed first: CVodeRootInit with an unchanged count keeps each function's activity, so a
  // function left inactive (zero at the last start) would stay blind through the next step.
  s.check(CVodeRootInit(s.mem.get(), 0, nullptr), "CVodeRootInit", t0);
  s.check(CVodeRootInit(s.mem.get(), nr, nr > 0 ? &Impl::root_cb : nullptr), "CVodeRootInit", t0);
  if (nr > 0) {
    std::vector<int> dirs = directions;
    s.check(CVodeSetRootDirection(s.mem.get(), dirs.data()), "CVodeSetRootDirection", t0);
  }
}

Integrator::Outcome Integrator::step(double t_stop, double& t, double* y_out, std::vector<int>& roots_found) {
  if (native_) return native_->step(t_stop, t, y_out, roots_found);
  Impl& s = *impl_;
  s.last_message.clear();
  double t_reached = t;
  s.check(CVodeSetStopTime(s.mem.get(), t_stop), "CVodeSetStopTime", t);
  const int flag = CVode(s.mem.get(), t_stop, s.y.get(), &t_reached, CV_ONE_STEP);
  s.check(flag, "CVode", t_reached);
  t = t_reached;
  if (s.ns > 0) {
    double t_sens = t;
    s.check(CVodeGetSens(s.mem.get(), &t_sens, s.yS.get()), "CVodeGetSens", t);
  }
  s.pack(s.y.get(), s.yS, y_out);
  if (flag == CV_ROOT_RETURN) {
    if (!roots_found.empty()) s.check(CVodeGetRootInfo(s.mem.get(), roots_found.data()), "CVodeGetRootInfo", t);
    return Outcome::kRoot;
  }
  return flag == CV_TSTOP_RETURN ? Outcome::kStop : Outcome::kStep;
}

void Integrator::dense_output(double t, int k, double* out, Part part) const {
  if (native_) return native_->dense_output(t, k, out);  // no sensitivity columns: the state only
  Impl& s = *impl_;
  s.check(CVodeGetDky(s.mem.get(), t, k, s.dky.get()), "CVodeGetDky", t);
  if (part == Part::kStateOnly) {
    const double* d = N_VGetArrayPointer(s.dky.get());
    std::copy(d, d + s.n, out);
    return;
  }
  if (s.ns > 0) s.check(CVodeGetSensDky(s.mem.get(), t, k, s.dkyS.get()), "CVodeGetSensDky", t);
  s.pack(s.dky.get(), s.dkyS, out);
}

IntegratorStats Integrator::stats() const {
  if (native_) return native_->stats();
  const Impl& s = *impl_;
  IntegratorStats st = s.current();
  st.steps += s.done.steps;
  st.rhs_evaluations += s.done.rhs_evaluations;
  st.root_evaluations += s.done.root_evaluations;
  st.error_test_failures += s.done.error_test_failures;
  st.nonlinear_failures += s.done.nonlinear_failures;
  st.sensitivity_rhs_evaluations += s.done.sensitivity_rhs_evaluations;
  st.reinitialisations = s.reinits;
  return st;
}

}  // namespace mslv
