// US76 above 86 km from the standard's own equations (U.S. Standard Atmosphere 1976, NOAA-S/T
// 76-1562, section 1.3): the kinetic temperature segments, the number densities of N2, O, O2,
// Ar and He by integrating the diffusion/hydrostatic equations upward from 86 km, and atomic
// hydrogen from its flux solution above 150 km (RK4, 62.5 m steps to 150 km, 500 m above; a few
// milliseconds). The build runs this once (src/tools/us76_table_gen.cpp) and compiles
// its result into the library as a table (src/us76_atmosphere.cpp), so that no process pays for
// it; the library does not contain this file: the tests compile it to check the table.
#include "us76_upper_integration.hpp"

#include <array>
#include <cmath>

namespace mslv {
namespace {

// Species, in the standard's order.
enum Gas { kN2, kO, kO2, kAr, kHe, kH, kGases };

constexpr double kBoltzmann = 1.380622e-23;  // N m / K (the standard's value)
constexpr double kAvogadro = 6.022169e26;    // 1 / kmol
constexpr double kRstar = Us76Atmosphere::kRstar;
constexpr double kM0 = Us76Atmosphere::kM0;
constexpr double kG0 = Us76Atmosphere::kG0;
constexpr double kR0 = Us76Atmosphere::kR0_m;

constexpr std::array<double, kGases> kMolecularWeight = {28.0134, 15.9994, 31.9988, 39.948, 4.0026, 1.00797};
// Number densities at 86 km (N2 .. He) and of H at 500 km [1/m^3].
constexpr std::array<double, kGases> kBaseDensity = {1.129794e20, 8.6e16, 3.030898e19, 1.3514e18, 7.58173e14, 8.0e10};
constexpr std::array<double, kGases> kThermalDiffusion = {0.0, 0.0, 0.0, 0.0, -0.40, -0.25};  // alpha_i
// Molecular diffusion D_i = a_i (T / 273.15)^b_i / n [m^2/s] (O, O2, Ar, He, H).
constexpr std::array<double, kGases> kDiffA = {0.0, 6.986e20, 4.863e20, 4.487e20, 1.700e21, 3.305e21};
constexpr std::array<double, kGases> kDiffB = {0.0, 0.750, 0.750, 0.870, 0.691, 0.500};
// Vertical transport term nu_i / (D_i + K) = Q (z - U)^2 exp(-W (z - U)^3) [1/m] (O, O2, Ar, He),
// plus for O below 97 km q (u - z)^2 exp(-w (u - z)^3).
constexpr std::array<double, kGases> kFluxQ = {0.0, -5.809644e-13, 1.366212e-13, 9.434079e-14, -2.457369e-13, 0.0};
constexpr std::array<double, kGases> kFluxU = {0.0, 56903.11, 86000.0, 86000.0, 86000.0, 0.0};
constexpr std::array<double, kGases> kFluxW = {0.0, 2.706240e-14, 8.333333e-14, 8.333333e-14, 6.666667e-13, 0.0};
constexpr double kFluxOq = -3.416248e-12, kFluxOu = 97000.0, kFluxOw = 5.008765e-13;
constexpr double kHydrogenFlux = 7.2e11;  // phi [1/(m^2 s)]

constexpr double kZ7 = 86000.0, kT7 = 186.8673;
constexpr double kZ8 = 91000.0, kZ9 = 110000.0, kZ10 = 120000.0, kZ11 = 500000.0, kZ12 = 1000000.0;
constexpr double kMixingTop = 100000.0;   // below: the mean molecular weight M0 in the N2 equation
constexpr double kEddyTop = 115000.0;     // eddy diffusion ends
constexpr double kHydrogenBase = 150000.0;

/// Kinetic temperature [K] and its gradient [K/m] at geometric altitude z >= 86 km. At 110 km
/// the standard's rounded constants leave a step of 2.7e-4 K (the elliptical segment ends at
/// 239.99973 K, the linear one starts at 240 K): `upper_side` picks the segment there.
void temperature(double z, double& t, double& dt_dz, bool upper_side) {
  if (z < kZ8) {
    t = kT7;
    dt_dz = 0.0;
  } else if (z < kZ9 || (z == kZ9 && !upper_side)) {
    const double a = 19942.9, b = (z - kZ8) / a, root = std::sqrt(1.0 - b * b);
    t = 263.1905 - 76.3232 * root;
    dt_dz = 76.3232 * b / (a * root);
  } else if (z < kZ10) {
    t = 240.0 + 0.012 * (z - kZ9);
    dt_dz = 0.012;
  } else {
    const double xi = (z - kZ10) * (kR0 + kZ10) / (kR0 + z);
    const double excess = (1000.0 - 360.0) * std::exp(-1.875e-5 * xi);
    t = 1000.0 - excess;
    const double dxi_dz = (kR0 + kZ10) * (kR0 + kZ10) / ((kR0 + z) * (kR0 + z));
    dt_dz = 1.875e-5 * excess * dxi_dz;
  }
}

double gravity(double z) { return kG0 * (kR0 / (kR0 + z)) * (kR0 / (kR0 + z)); }

/// Eddy-diffusion coefficient K [m^2/s].
double eddy(double z) {
  if (z < 95000.0) return 120.0;
  if (z >= kEddyTop) return 0.0;
  const double a = 4.0e8, d = z - 95000.0;
  return 120.0 * std::exp(1.0 - a / (a - d * d));
}

double transport(int gas, double z) {
  const double d = z - kFluxU[gas];
  double v = kFluxQ[gas] * d * d * std::exp(-kFluxW[gas] * d * d * d);
  if (gas == kO && z < kFluxOu) {
    const double e = kFluxOu - z;
    v += kFluxOq * e * e * std::exp(-kFluxOw * e * e * e);
  }
  return v;
}

/// Integration state: ln n of N2 .. He, tau (the hydrogen scale integral from 150 km) and W (the
/// hydrogen flux integral from 150 km, before its e^{-tau(500 km)} factor).
struct Column {
  std::array<double, 5> ln_n{};
  double tau = 0.0, w = 0.0;
};

/// d/dz of the column at z. `upper_side` picks the branch at the standard's switch altitudes
/// (100, 110, 115 and 150 km): the side of the integration step being taken.
Column derivative(double z, const Column& c, bool upper_side) {
  double t = 0.0, dt_dz = 0.0;
  temperature(z, t, dt_dz, upper_side);
  const double g = gravity(z), k = eddy(z);
  std::array<double, 5> n{};
  for (int i = 0; i < 5; ++i) n[i] = std::exp(c.ln_n[i]);
  const bool mixed = z < kMixingTop || (z == kMixingTop && !upper_side);
  const bool diffusing = z < kEddyTop || (z == kEddyTop && !upper_side);
  Column d;
  // N2: hydrostatic with the mean molecular weight below 100 km, its own above.
  const double m_n2 = mixed ? kM0 : kMolecularWeight[kN2];
  d.ln_n[kN2] = -(m_n2 * g / (kRstar * t) + dt_dz / t);
  for (int i = kO; i <= kHe; ++i) {
    // The background gas: N2 for O and O2, N2 + O + O2 for Ar and He.
    const int last = i <= kO2 ? kN2 : kO2;
    double sum_n = 0.0, sum_nm = 0.0;
    for (int j = kN2; j <= last; ++j) {
      sum_n += n[j];
      sum_nm += n[j] * kMolecularWeight[j];
    }
    const double m = mixed ? kM0 : sum_nm / sum_n;
    const double thermal = kThermalDiffusion[i] * kRstar * dt_dz / g;
    double f = 0.0;
    if (diffusing) {
      const double diff = kDiffA[i] * std::pow(t / 273.15, kDiffB[i]) / sum_n;
      f = diff * (kMolecularWeight[i] + m * k / diff + thermal) / (diff + k);
    } else {
      f = kMolecularWeight[i] + thermal;
    }
    d.ln_n[i] = -(g * f / (kRstar * t) + transport(i, z) + dt_dz / t);
  }
  const bool hydrogen = z > kHydrogenBase || (z == kHydrogenBase && upper_side);
  if (hydrogen) {
    d.tau = g * kMolecularWeight[kH] / (kRstar * t);
    if (z < kZ11 || (z == kZ11 && !upper_side)) {
      double sum_n = 0.0;
      for (int j = kN2; j <= kHe; ++j) sum_n += n[j];
      const double diff = kDiffA[kH] * std::pow(t / 273.15, kDiffB[kH]) / sum_n;
      const double t11 = 999.2356;  // the standard's T(500 km)
      d.w = kHydrogenFlux / diff * std::pow(t / t11, 1.0 + kThermalDiffusion[kH]) * std::exp(c.tau);
    }
  }
  return d;
}

Column axpy(const Column& c, double h, const Column& d) {
  Column out;
  for (int i = 0; i < 5; ++i) out.ln_n[i] = c.ln_n[i] + h * d.ln_n[i];
  out.tau = c.tau + h * d.tau;
  out.w = c.w + h * d.w;
  return out;
}

}  // namespace

Us76UpperProfile integrate_us76_upper_profile() {
  // Integration steps of 62.5 m up to 150 km and 500 m above (the profile's scale heights grow
  // from 5 to 60 km; every switch altitude is a node); each sampling cell is two steps.
  constexpr double kFineStep_m = 62.5;
  constexpr int kFineSteps = static_cast<int>((Us76UpperProfile::kSplit_m - kZ7) / kFineStep_m);
  constexpr int kSteps = kFineSteps + static_cast<int>((kZ12 - Us76UpperProfile::kSplit_m) / 500.0);
  constexpr int kPerCell = 2;  // integration steps per sampling cell
  static_assert(kFineSteps / kPerCell == static_cast<int>(Us76UpperProfile::kFineCells));
  static_assert(kFineStep_m * kPerCell == Us76UpperProfile::kFineCell_m && 500.0 * kPerCell == Us76UpperProfile::kCoarseCell_m);
  auto altitude = [](int s) {
    return s <= kFineSteps ? kZ7 + kFineStep_m * s : Us76UpperProfile::kSplit_m + 500.0 * (s - kFineSteps);
  };
  std::vector<Column> col(kSteps + 1);
  for (int i = 0; i < 5; ++i) col[0].ln_n[i] = std::log(kBaseDensity[i]);
  for (int s = 0; s < kSteps; ++s) {  // classical RK4; the branch is that of the step's side
    const double z = altitude(s), h = altitude(s + 1) - z;
    const Column k1 = derivative(z, col[s], true);
    const Column k2 = derivative(z + 0.5 * h, axpy(col[s], 0.5 * h, k1), true);
    const Column k3 = derivative(z + 0.5 * h, axpy(col[s], 0.5 * h, k2), true);
    const Column k4 = derivative(z + h, axpy(col[s], h, k3), false);
    Column next = col[s];
    for (int i = 0; i < 5; ++i)
      next.ln_n[i] += h / 6.0 * (k1.ln_n[i] + 2.0 * k2.ln_n[i] + 2.0 * k3.ln_n[i] + k4.ln_n[i]);
    next.tau += h / 6.0 * (k1.tau + 2.0 * k2.tau + 2.0 * k3.tau + k4.tau);
    next.w += h / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
    col[s + 1] = next;
  }
  const int node500 = kFineSteps + static_cast<int>((kZ11 - Us76UpperProfile::kSplit_m) / 500.0);
  const double tau500 = col[node500].tau, w500 = col[node500].w;

  Us76UpperProfile p;
  p.hydrogen_tau_integral = tau500;
  p.hydrogen_flux_integral_m3 = w500 * std::exp(-tau500);
  // Densities and log-slopes at node s, seen from the side `upper_side` (they differ only
  // at 100 km, where the N2 equation changes its molecular weight, at 110 km, where the
  // temperature steps, and at 150 km, where H starts).
  auto node = [&](int s, bool upper_side, std::array<double, kGases>& n, double& ln_rho, double& dln_rho,
                  double& ln_p, double& dln_p) {
    const double z = altitude(s);
    double t = 0.0, dt_dz = 0.0;
    temperature(z, t, dt_dz, upper_side);
    const Column d = derivative(z, col[s], upper_side);
    std::array<double, kGases> dln{};
    for (int i = 0; i < 5; ++i) {
      n[i] = std::exp(col[s].ln_n[i]);
      dln[i] = d.ln_n[i];
    }
    n[kH] = 0.0;
    if (z > kHydrogenBase || (z == kHydrogenBase && upper_side)) {
      const double t11 = 999.2356, e = 1.0 + kThermalDiffusion[kH];
      const double flux_part = z < kZ11 ? (w500 - col[s].w) * std::exp(-tau500) : 0.0;
      const double j = kBaseDensity[kH] + flux_part;
      const double scale = std::pow(t11 / t, e) * std::exp(tau500 - col[s].tau);
      n[kH] = j * scale;
      const double dj = z < kZ11 || (z == kZ11 && !upper_side) ? -d.w * std::exp(-tau500) : 0.0;
      dln[kH] = dj / j - e * dt_dz / t - d.tau;
    }
    double sum_n = 0.0, sum_nm = 0.0, sum_dn = 0.0, sum_dnm = 0.0;
    for (int i = 0; i < kGases; ++i) {
      sum_n += n[i];
      sum_nm += n[i] * kMolecularWeight[i];
      sum_dn += n[i] * dln[i];
      sum_dnm += n[i] * kMolecularWeight[i] * dln[i];
    }
    ln_rho = std::log(sum_nm / kAvogadro);
    dln_rho = sum_dnm / sum_nm;
    ln_p = std::log(sum_n * kBoltzmann * t);
    dln_p = sum_dn / sum_n + dt_dz / t;
  };
  const int cells = kSteps / kPerCell;
  p.cells.resize(static_cast<std::size_t>(cells));
  std::array<double, kGases> n{};
  for (int c = 0; c < cells; ++c) {
    Us76UpperProfile::Cell& cell = p.cells[static_cast<std::size_t>(c)];
    node(c * kPerCell, true, n, cell.ln_rho[0], cell.dln_rho[0], cell.ln_p[0], cell.dln_p[0]);
    node((c + 1) * kPerCell, false, n, cell.ln_rho[1], cell.dln_rho[1], cell.ln_p[1], cell.dln_p[1]);
  }
  p.number_density_m3.resize(static_cast<std::size_t>(cells) + 1);
  for (int c = 0; c <= cells; ++c) {
    double a, b, e, f;
    node(c * kPerCell, true, n, a, b, e, f);
    p.number_density_m3[static_cast<std::size_t>(c)] = n;
  }
  return p;
}

}  // namespace mslv
