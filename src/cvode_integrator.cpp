// CVODE glue: the only translation unit that includes SUNDIALS.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>

#include "mslv/core/errors.hpp"
#include "mslv/simulation/integrator.hpp"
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
  IntegratorSettings settings;
  // Declaration order = reverse destruction order: context freed last.
  ContextPtr ctx;
  VectorPtr y, abstol, dky;
  double rtol = 0.0;
  double norm_scale = 1.0;      // sqrt(n / components in the error test): the norm over those only
  NlsPtr nls;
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
                       const std::vector<double>& abs_tol)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.system = &system;
  s.n = n;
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
  s.initialised = true;
}

Integrator::~Integrator() = default;

void Integrator::reset(double t0, const double* y0, const std::vector<int>& directions) {
  Impl& s = *impl_;
  double* y = N_VGetArrayPointer(s.y.get());
  for (std::size_t i = 0; i < s.n; ++i) y[i] = y0[i];
  const IntegratorStats c = s.current();
  s.done.steps += c.steps;
  s.done.rhs_evaluations += c.rhs_evaluations;
  s.done.root_evaluations += c.root_evaluations;
  s.done.error_test_failures += c.error_test_failures;
  s.done.nonlinear_failures += c.nonlinear_failures;
  s.check(CVodeReInit(s.mem.get(), t0, s.y.get()), "CVodeReInit", t0);
  if (s.started) ++s.reinits;
  s.started = true;
  const int nr = static_cast<int>(directions.size());
  s.check(CVodeRootInit(s.mem.get(), nr, nr > 0 ? &Impl::root_cb : nullptr), "CVodeRootInit", t0);
  if (nr > 0) {
    std::vector<int> dirs = directions;
    s.check(CVodeSetRootDirection(s.mem.get(), dirs.data()), "CVodeSetRootDirection", t0);
  }
}

Integrator::Outcome Integrator::step(double t_stop, double& t, double* y_out, std::vector<int>& roots_found) {
  Impl& s = *impl_;
  s.last_message.clear();
  double t_reached = t;
  s.check(CVodeSetStopTime(s.mem.get(), t_stop), "CVodeSetStopTime", t);
  const int flag = CVode(s.mem.get(), t_stop, s.y.get(), &t_reached, CV_ONE_STEP);
  s.check(flag, "CVode", t_reached);
  t = t_reached;
  const double* y = N_VGetArrayPointer(s.y.get());
  for (std::size_t i = 0; i < s.n; ++i) y_out[i] = y[i];
  if (flag == CV_ROOT_RETURN) {
    if (!roots_found.empty()) s.check(CVodeGetRootInfo(s.mem.get(), roots_found.data()), "CVodeGetRootInfo", t);
    return Outcome::kRoot;
  }
  return flag == CV_TSTOP_RETURN ? Outcome::kStop : Outcome::kStep;
}

void Integrator::interpolate(double t, double* y_out) const {
  Impl& s = *impl_;
  s.check(CVodeGetDky(s.mem.get(), t, 0, s.dky.get()), "CVodeGetDky", t);
  const double* d = N_VGetArrayPointer(s.dky.get());
  for (std::size_t i = 0; i < s.n; ++i) y_out[i] = d[i];
}

void Integrator::interpolate_rate(double t, double* ydot_out) const {
  Impl& s = *impl_;
  s.check(CVodeGetDky(s.mem.get(), t, 1, s.dky.get()), "CVodeGetDky", t);
  const double* d = N_VGetArrayPointer(s.dky.get());
  for (std::size_t i = 0; i < s.n; ++i) ydot_out[i] = d[i];
}

IntegratorStats Integrator::stats() const {
  const Impl& s = *impl_;
  IntegratorStats st = s.current();
  st.steps += s.done.steps;
  st.rhs_evaluations += s.done.rhs_evaluations;
  st.root_evaluations += s.done.root_evaluations;
  st.error_test_failures += s.done.error_test_failures;
  st.nonlinear_failures += s.done.nonlinear_failures;
  st.reinitialisations = s.reinits;
  return st;
}

}  // namespace mslv
