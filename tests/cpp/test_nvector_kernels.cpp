// The integrator's vector kernels (src/nvector_kernels.cpp) against plain loops written here, bit
// for bit: for the 14-component flight state (the unrolled paths) and another length (the
// general loops), including the in-place forms CVODE uses.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_version.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "catch_compat.hpp"
#include "nvector_kernels.hpp"  // src/

namespace {

struct ContextDeleter {
  void operator()(SUNContext c) const {
    SUNContext tmp = c;
    SUNContext_Free(&tmp);
  }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;

Context make_context() {
  SUNContext c = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  SUNContext_Create(SUN_COMM_NULL, &c);
#else
  SUNContext_Create(nullptr, &c);
#endif
  return Context(c);
}

bool same_bits(const double* a, const std::vector<double>& b) {
  return std::memcmp(a, b.data(), b.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("vector kernels: every operation the same bits as a plain loop, for 14 components and for 5", "[integrator]") {
  Context ctx = make_context();
  REQUIRE(ctx);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const sunindextype n : {sunindextype(14), sunindextype(5)}) {
    INFO("length " << n);
    constexpr int kVectors = 15;
    std::vector<Vector> v;
    for (int k = 0; k < kVectors; ++k) {
      v.emplace_back(N_VNew_Serial(n, ctx.get()));
      REQUIRE(v.back());
      mslv::detail::install_fast_serial_kernels(v.back().get());
    }
    auto fill = [&]() {
      for (auto& x : v)
        for (sunindextype i = 0; i < n; ++i) NV_Ith_S(x.get(), i) = u(rng) * std::pow(10.0, static_cast<int>(rng() % 7) - 3);
    };
    auto values = [&](int k) { return std::vector<double>(NV_DATA_S(v[k].get()), NV_DATA_S(v[k].get()) + n); };
    for (int trial = 0; trial < 50; ++trial) {
      fill();
      const std::vector<double> x = values(0), y = values(1), w = values(2);
      std::vector<double> e(static_cast<std::size_t>(n));
      // Linear sums: the three branches, and z == x (CVODE's prediction sweep).
      for (const auto& [a, b] : {std::pair{1.0, 1.0}, std::pair{1.0, -1.0}, std::pair{0.37, -2.5}}) {
        for (sunindextype i = 0; i < n; ++i) e[i] = a == 1.0 && b == 1.0 ? x[i] + y[i] : a == 1.0 && b == -1.0 ? x[i] - y[i] : a * x[i] + b * y[i];
        N_VLinearSum(a, v[0].get(), b, v[1].get(), v[3].get());
        CHECK(same_bits(NV_DATA_S(v[3].get()), e));
        N_VScale(1.0, v[0].get(), v[4].get());
        N_VLinearSum(a, v[4].get(), b, v[1].get(), v[4].get());
        CHECK(same_bits(NV_DATA_S(v[4].get()), e));
      }
      N_VScale(-1.7, v[0].get(), v[3].get());
      for (sunindextype i = 0; i < n; ++i) e[i] = -1.7 * x[i];
      CHECK(same_bits(NV_DATA_S(v[3].get()), e));
      // Reductions in element order.
      double dot = 0.0, wsq = 0.0, mx = 0.0;
      for (sunindextype i = 0; i < n; ++i) {
        dot += x[i] * y[i];
        const double p = x[i] * w[i];
        wsq += p * p;
        mx = std::max(mx, std::abs(x[i]));
      }
      CHECK(N_VDotProd(v[0].get(), v[1].get()) == dot);
      CHECK(N_VWrmsNorm(v[0].get(), v[2].get()) == std::sqrt(wsq / static_cast<double>(n)));
      CHECK(N_VMaxNorm(v[0].get()) == mx);
      // Linear combinations of 1 to 13 terms, into a separate vector and in place (z = xs[0]).
      for (int nv = 1; nv <= 13; ++nv) {
        std::vector<double> c(static_cast<std::size_t>(nv));
        for (auto& ci : c) ci = u(rng);
        if (nv > 2) c[1] = 0.0;  // zero coefficients (dense output at the step's end) add +-0
        std::vector<N_Vector> terms;
        for (int k = 0; k < nv; ++k) terms.push_back(v[static_cast<std::size_t>(k + 1)].get());
        for (sunindextype i = 0; i < n; ++i) {
          double s = c[0] * NV_Ith_S(terms[0], i);
          for (int k = 1; k < nv; ++k) s += c[static_cast<std::size_t>(k)] * NV_Ith_S(terms[static_cast<std::size_t>(k)], i);
          e[i] = s;
        }
        N_VLinearCombination(nv, c.data(), terms.data(), v[0].get());
        CHECK(same_bits(NV_DATA_S(v[0].get()), e));
        const std::vector<double> first = values(1);
        N_VLinearCombination(nv, c.data(), terms.data(), terms[0]);
        CHECK(same_bits(NV_DATA_S(terms[0]), e));
        std::memcpy(NV_DATA_S(terms[0]), first.data(), first.size() * sizeof(double));  // restore x1
      }
      // z_k = a_k x + y_k (CVODE's Nordsieck update), z_k == y_k.
      {
        const int nv = 6;
        const std::vector<double> x0 = values(0);  // (overwritten by the combinations above)
        std::vector<double> a(nv);
        for (auto& ak : a) ak = u(rng);
        std::vector<N_Vector> ys, zs;
        std::vector<std::vector<double>> expect;
        for (int k = 0; k < nv; ++k) {
          ys.push_back(v[static_cast<std::size_t>(k + 2)].get());
          zs.push_back(ys.back());
          std::vector<double> ek(static_cast<std::size_t>(n));
          for (sunindextype i = 0; i < n; ++i) ek[i] = a[static_cast<std::size_t>(k)] * x0[i] + NV_Ith_S(ys.back(), i);
          expect.push_back(ek);
        }
        N_VScaleAddMulti(nv, a.data(), v[0].get(), ys.data(), zs.data());
        for (int k = 0; k < nv; ++k) CHECK(same_bits(NV_DATA_S(zs[static_cast<std::size_t>(k)]), expect[static_cast<std::size_t>(k)]));
      }
    }
  }
}
