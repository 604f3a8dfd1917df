// Fast serial N_Vector kernels: plain loops the compiler optimises (see nvector_kernels.hpp).
#include "nvector_kernels.hpp"

#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>

#include "mslv/core/state.hpp"

namespace mslv::detail {
namespace {

using Real = sunrealtype;
// The element-wise loops below may write their output over an input (CVODE calls z = x + y
// with z == x) but never over part of one: each element depends on the same element only, so
// vectorising is safe and the compiler is told so (MSLV_VECTOR_LOOP) instead of falling back to
// scalar code after its run-time overlap check fails on z == x.
// (GCC only: clang's assume_safety pragma warns wherever its vectoriser is off, e.g. at -O1 in
// the sanitizer build, and the release build is GCC's.)
#if defined(__GNUC__) && !defined(__clang__)
#define MSLV_VECTOR_LOOP _Pragma("GCC ivdep")
#else
#define MSLV_VECTOR_LOOP
#endif
inline Real* data(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype size(N_Vector v) { return NV_LENGTH_S(v); }

// Nearly every vector is the flight state (14 components). For that length each loop is also
// compiled with its trip count known, which the compiler unrolls completely: no alignment
// prologue, remainder loop or loop control, about a third of the instructions of the general
// loop (measured: 84 instructions per 14-component linear sum before). Same operations in the
// same order, so the same results (on targets where the compiler does not contract a*x + b*y
// into a fused multiply-add: the default x86-64 build; with -march flags that enable FMA the two
// lengths may round differently).
constexpr sunindextype kStateLength = kStateSize;
template <class Body>
inline void for_each(sunindextype n, Body body) {
  if (n == kStateLength) {
    MSLV_VECTOR_LOOP
    for (sunindextype i = 0; i < kStateLength; ++i) body(i);
  } else {
    MSLV_VECTOR_LOOP
    for (sunindextype i = 0; i < n; ++i) body(i);
  }
}
/// Reductions keep their order (element 0 first), so the compiler does not vectorise them.
template <class Body>
inline void for_each_in_order(sunindextype n, Body body) {
  if (n == kStateLength) {
    for (sunindextype i = 0; i < kStateLength; ++i) body(i);
  } else {
    for (sunindextype i = 0; i < n; ++i) body(i);
  }
}

void linear_sum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  const sunindextype n = size(z);
  // CVODE's prediction and restore sweep the Nordsieck array with a = b = 1 and a = 1, b = -1
  // (q(q+1)/2 calls per step): plain sums there, the same results.
  if (a == Real(1) && b == Real(1)) {
    for_each(n, [&](sunindextype i) { zd[i] = xd[i] + yd[i]; });
  } else if (a == Real(1) && b == Real(-1)) {
    for_each(n, [&](sunindextype i) { zd[i] = xd[i] - yd[i]; });
  } else {
    for_each(n, [&](sunindextype i) { zd[i] = a * xd[i] + b * yd[i]; });
  }
}
void constant(Real c, N_Vector z) {
  Real* zd = data(z);
  for_each(size(z), [&](sunindextype i) { zd[i] = c; });
}
void prod(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  for_each(size(z), [&](sunindextype i) { zd[i] = xd[i] * yd[i]; });
}
void div(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  for_each(size(z), [&](sunindextype i) { zd[i] = xd[i] / yd[i]; });
}
void scale(Real c, N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for_each(size(z), [&](sunindextype i) { zd[i] = c * xd[i]; });
}
void abs(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for_each(size(z), [&](sunindextype i) { zd[i] = std::abs(xd[i]); });
}
void inv(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for_each(size(z), [&](sunindextype i) { zd[i] = Real(1) / xd[i]; });
}
void add_const(N_Vector x, Real b, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for_each(size(z), [&](sunindextype i) { zd[i] = xd[i] + b; });
}
Real dot_prod(N_Vector x, N_Vector y) {
  const Real *xd = data(x), *yd = data(y);
  Real s = 0;
  for_each_in_order(size(x), [&](sunindextype i) { s += xd[i] * yd[i]; });
  return s;
}
Real max_norm(N_Vector x) {
  const Real* xd = data(x);
  Real m = 0;
  for_each_in_order(size(x), [&](sunindextype i) { m = std::max(m, std::abs(xd[i])); });
  return m;
}
Real wsqr_sum(N_Vector x, N_Vector w) {
  const Real *xd = data(x), *wd = data(w);
  Real s = 0;
  for_each_in_order(size(x), [&](sunindextype i) {
    const Real p = xd[i] * wd[i];
    s += p * p;
  });
  return s;
}
Real wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(wsqr_sum(x, w) / static_cast<Real>(size(x))); }
Real min_value(N_Vector x) {
  const Real* xd = data(x);
  Real m = xd[0];
  for (sunindextype i = 1, n = size(x); i < n; ++i) m = std::min(m, xd[i]);
  return m;
}
void compare(Real c, N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for_each(size(z), [&](sunindextype i) { zd[i] = std::abs(xd[i]) >= c ? Real(1) : Real(0); });
}
booleantype inv_test(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  booleantype ok = SUNTRUE;
  for (sunindextype i = 0, n = size(z); i < n; ++i) {
    if (xd[i] == Real(0)) ok = SUNFALSE;
    else zd[i] = Real(1) / xd[i];
  }
  return ok;
}
int linear_combination(int nv, Real* c, N_Vector* xs, N_Vector z) {
  if (nv < 1) return -1;
  Real* zd = data(z);
  const sunindextype n = size(z);
  // The flight state (CVODE's dense output, q + 1 - k terms): the sum of each element is built in
  // registers and stored once, instead of z being read and written once per term. Each element
  // is c0 x0 + c1 x1 + ... in the same order as the general loop below, so the same results.
  // Every input is read before z is written, so z may be any of the terms.
  if (n == kStateLength) {
    Real acc[kStateLength];
    const Real* x0 = data(xs[0]);
    const Real c0 = c[0];
    for (sunindextype i = 0; i < kStateLength; ++i) acc[i] = c0 * x0[i];
    for (int k = 1; k < nv; ++k) {
      const Real* xk = data(xs[k]);
      const Real ck = c[k];
      for (sunindextype i = 0; i < kStateLength; ++i) acc[i] += ck * xk[i];
    }
    for (sunindextype i = 0; i < kStateLength; ++i) zd[i] = acc[i];
    return 0;
  }
  // z may be xs[0] (CVODE uses that form): accumulate in place. (z must not be another term.)
  if (xs[0] == z) {
    if (c[0] != Real(1))
      for_each(n, [&](sunindextype i) { zd[i] *= c[0]; });
  } else {
    const Real* x0 = data(xs[0]);
    for_each(n, [&](sunindextype i) { zd[i] = c[0] * x0[i]; });
  }
  for (int k = 1; k < nv; ++k) {
    const Real* xk = data(xs[k]);
    const Real ck = c[k];
    for_each(n, [&](sunindextype i) { zd[i] += ck * xk[i]; });
  }
  return 0;
}
int scale_add_multi(int nv, Real* a, N_Vector x, N_Vector* ys, N_Vector* zs) {
  const Real* xd = data(x);
  const sunindextype n = size(x);
  for (int k = 0; k < nv; ++k) {
    const Real* yk = data(ys[k]);
    Real* zk = data(zs[k]);
    const Real ak = a[k];
    for_each(n, [&](sunindextype i) { zk[i] = ak * xd[i] + yk[i]; });
  }
  return 0;
}

// Vector-array forms (CVODES' sensitivity columns): the same kernels, one call per array
// instead of SUNDIALS' generic fall-back of one operation call per column.
int linear_sum_array(int nv, Real a, N_Vector* x, Real b, N_Vector* y, N_Vector* z) {
  for (int j = 0; j < nv; ++j) linear_sum(a, x[j], b, y[j], z[j]);
  return 0;
}
int scale_array(int nv, Real* c, N_Vector* x, N_Vector* z) {
  for (int j = 0; j < nv; ++j) scale(c[j], x[j], z[j]);
  return 0;
}
int const_array(int nv, Real c, N_Vector* z) {
  for (int j = 0; j < nv; ++j) constant(c, z[j]);
  return 0;
}
int wrms_norm_array(int nv, N_Vector* x, N_Vector* w, Real* norms) {
  for (int j = 0; j < nv; ++j) norms[j] = wrms_norm(x[j], w[j]);
  return 0;
}
/// z[k][j] = a[k] x[j] + y[k][j] for k < nsum, j < nv.
int scale_add_multi_array(int nv, int nsum, Real* a, N_Vector* x, N_Vector** y, N_Vector** z) {
  for (int j = 0; j < nv; ++j)
    for (int k = 0; k < nsum; ++k) linear_sum(a[k], x[j], Real(1), y[k][j], z[k][j]);
  return 0;
}
/// z[j] = sum_k c[k] x[k][j] for j < nv.
int linear_combination_array(int nv, int nsum, Real* c, N_Vector** x, N_Vector* z) {
  constexpr int kMaxTerms = 16;  // CVODES combines at most q + 2 <= 14 vectors
  if (nsum > kMaxTerms) return -1;
  N_Vector terms[kMaxTerms];
  for (int j = 0; j < nv; ++j) {
    for (int k = 0; k < nsum; ++k) terms[k] = x[k][j];
    linear_combination(nsum, c, terms, z[j]);
  }
  return 0;
}

}  // namespace

void install_fast_serial_kernels(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = prod;
  ops->nvdiv = div;
  ops->nvscale = scale;
  ops->nvabs = abs;
  ops->nvinv = inv;
  ops->nvaddconst = add_const;
  ops->nvdotprod = dot_prod;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvmin = min_value;
  ops->nvcompare = compare;
  ops->nvinvtest = inv_test;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvdotprodlocal = dot_prod;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = min_value;
  ops->nvinvtestlocal = inv_test;
  ops->nvwsqrsumlocal = wsqr_sum;
  ops->nvlinearsumvectorarray = linear_sum_array;
  ops->nvscalevectorarray = scale_array;
  ops->nvconstvectorarray = const_array;
  ops->nvwrmsnormvectorarray = wrms_norm_array;
  ops->nvscaleaddmultivectorarray = scale_add_multi_array;
  ops->nvlinearcombinationvectorarray = linear_combination_array;
}

}  // namespace mslv::detail
