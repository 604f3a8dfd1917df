#pragma once
/// Columnar trajectory: one vector per output column, names carrying units.

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/core/state.hpp"
#include "mslv/dynamics/flight_conditions.hpp"

namespace mslv {

/// Everything one output row is made from.
struct TrajectoryRow {
  const FlightConditions* fc = nullptr;
  const StateVector* x = nullptr;
  const StateVector* xdot = nullptr;
  int phase = 0, stage = 0, event = 0;  ///< event: 0 on grid rows, k on the rows of event k (1-based)
  double inertial_speed_mps = 0.0;
  double pitch_rate_radps = 0.0;
  /// Instantaneous impact point (analysis/impact_point.hpp) [rad]; NaN when there is none.
  double iip_lat_rad = std::numeric_limits<double>::quiet_NaN(), iip_lon_rad = std::numeric_limits<double>::quiet_NaN();
  double g0_mps2 = kG0_mps2;
  double knudsen = 0.0;                      ///< Knudsen number on the vehicle's reference diameter
  double stagnation_heat_flux_Wpm2 = 0.0;    ///< Sutton-Graves stagnation-point heat flux
};

/// The functions below read the sines and cosines that compute_flight_conditions stores in the
/// flight conditions: give them its output (a FlightConditions edited by hand must keep them).
/// Sensed (non-gravitational) acceleration along the thrust axis and normal to it [m/s^2].
/// Axial (along the thrust axis) acceleration from thrust and aerodynamic forces [m/s^2]; T is
/// double or AutoDiff (the sensitivity of the maximum axial load).
template <class T>
T axial_acceleration(const FlightConditionsT<T>& fc) {
  const T& m = fc.x.mass_kg;
  const T& ca = fc.cos_alpha;
  return (fc.force_along_N * ca * fc.cos_beta + fc.force_normal_N * fc.sin_alpha +
          fc.force_side_N * ca * fc.sin_beta) / m;
}
inline void body_accelerations(const FlightConditions& fc, double& axial, double& normal) {
  const double m = fc.x.mass_kg;
  const double av = fc.force_along_N / m, an = fc.force_normal_N / m, as = fc.force_side_N / m;
  const double ca = fc.cos_alpha;
  const double ux = ca * fc.cos_beta, uy = fc.sin_alpha, uz = ca * fc.sin_beta;
  axial = axial_acceleration(fc);
  const double nx = av - axial * ux, ny = an - axial * uy, nz = as - axial * uz;
  normal = std::sqrt(nx * nx + ny * ny + nz * nz);
}

/// Longitude in degrees, wrapped to [-180, 180] (the state's longitude accumulates).
inline double wrap_longitude_deg(double lon_rad) { return std::remainder(lon_rad, 2.0 * kPi) * kRadToDeg; }
/// Heading in degrees, wrapped to [0, 360).
inline double wrap_heading_deg(double chi_rad) {
  const double d = std::fmod(chi_rad * kRadToDeg, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}

/// Elevation of the thrust axis above the local horizontal [rad] (the ellipsoid's on a WGS-84
/// Earth): gamma + alpha when beta = 0 on a sphere.
inline double pitch_angle(const FlightConditions& fc) {
  const double ca = fc.cos_alpha, sa = fc.sin_alpha;
  const double sg = fc.sin_gamma, cg = fc.cos_gamma;
  const double ux = ca * fc.cos_beta, uz = ca * fc.sin_beta;  // along V, side
  const double up = ux * sg + sa * cg;
  const double horiz_v = ux * cg - sa * sg;  // horizontal part in the velocity's vertical plane
  const double tilt = fc.geodetic_lat_rad - fc.x.lat_rad;
  if (tilt == 0.0) return std::atan2(up, std::sqrt(horiz_v * horiz_v + uz * uz));
  // Components north and east (geocentric), then the up of the ellipsoid's normal.
  const double north = horiz_v * fc.cos_chi - uz * fc.sin_chi, east = horiz_v * fc.sin_chi + uz * fc.cos_chi;
  const double up_d = up * std::cos(tilt) + north * std::sin(tilt);
  const double north_d = north * std::cos(tilt) - up * std::sin(tilt);
  return std::atan2(up_d, std::hypot(north_d, east));
}

/// Number of output columns (for_each_column's calls).
inline constexpr std::size_t kTrajectoryColumnCount = 54;

/// The single definition of the output columns: calls f(name, value) for each, in order.
/// Documented in docs/outputs.md.
template <class F>
void for_each_column(const TrajectoryRow& row, F&& f) {
  const FlightConditions& fc = *row.fc;
  const StateVector& x = *row.x;
  const StateVector& xd = *row.xdot;
  double axial = 0.0, normal = 0.0;
  body_accelerations(fc, axial, normal);
  f("t_s", fc.x.t_s);
  f("phase", row.phase);
  f("stage", row.stage);
  f("event", row.event);
  f("alt_m", fc.alt_m);
  f("r_m", x[kRadius]);
  f("lat_deg", fc.geodetic_lat_rad * kRadToDeg);
  f("lon_deg", wrap_longitude_deg(x[kLongitude]));
  f("downrange_m", x[kDownrange]);
  f("speed_m_s", x[kSpeed]);
  f("inertial_speed_m_s", row.inertial_speed_mps);
  f("airspeed_m_s", fc.air_velocity.speed_mps);
  f("gamma_deg", x[kFlightPathAngle] * kRadToDeg);
  f("chi_deg", wrap_heading_deg(x[kHeading]));
  f("gamma_rate_deg_s", xd[kFlightPathAngle] * kRadToDeg);
  f("mass_kg", x[kMass]);
  f("mass_fraction", fc.mass_fraction);
  f("thrust_N", fc.thrust_N);
  f("thrust_vac_N", fc.thrust_vac_N);
  f("mass_flow_kg_s", fc.mass_flow_kgps);
  f("drag_N", fc.drag_N);
  f("lift_N", fc.lift_N);
  f("side_force_N", fc.side_force_N);
  f("cd", fc.cd);
  f("alpha_deg", fc.alpha_rad * kRadToDeg);
  f("beta_deg", fc.beta_rad * kRadToDeg);
  f("alpha_limited", fc.alpha_limited ? 1.0 : 0.0);
  f("aero_alpha_deg", fc.aero_alpha_rad * kRadToDeg);
  f("aero_beta_deg", fc.aero_beta_rad * kRadToDeg);
  f("pitch_deg", pitch_angle(fc) * kRadToDeg);
  f("pitch_rate_deg_s", row.pitch_rate_radps * kRadToDeg);
  f("mach", fc.mach);
  f("q_Pa", fc.q_Pa);
  f("heat_flux_W_m2", fc.heat_flux_Wpm2);
  f("stagnation_heat_flux_W_m2", row.stagnation_heat_flux_Wpm2);
  f("knudsen", row.knudsen);
  f("density_kg_m3", fc.air.density_kgpm3);
  f("pressure_Pa", fc.air.pressure_Pa);
  f("temperature_K", fc.air.temperature_K);
  f("speed_of_sound_m_s", fc.air.speed_of_sound_mps);
  f("wind_north_m_s", fc.wind.north_mps);
  f("wind_east_m_s", fc.wind.east_mps);
  f("gravity_m_s2", fc.gravity.radial_mps2);
  f("gravity_north_m_s2", fc.gravity.north_mps2);
  f("axial_accel_g", axial / row.g0_mps2);
  f("normal_accel_g", normal / row.g0_mps2);
  f("loss_gravity_m_s", x[kLossGravity]);
  f("loss_drag_m_s", x[kLossDrag]);
  f("loss_steering_m_s", x[kLossSteering]);
  f("loss_back_pressure_m_s", x[kLossBackPressure]);
  f("ideal_delta_v_m_s", x[kIdealDeltaV]);
  f("frame_delta_v_m_s", x[kFrameDeltaV]);
  f("iip_lat_deg", row.iip_lat_rad * kRadToDeg);
  f("iip_lon_deg", row.iip_lon_rad * kRadToDeg);
}

/// Names of every output column, in order (docs/outputs.md).
inline const std::vector<std::string>& trajectory_column_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    const FlightConditions fc{};
    const StateVector x{}, xd{};
    TrajectoryRow row;
    row.fc = &fc;
    row.x = &x;
    row.xdot = &xd;
    for_each_column(row, [&](const char* name, double) { n.emplace_back(name); });
    if (n.size() != kTrajectoryColumnCount) throw std::logic_error("kTrajectoryColumnCount is not the columns' count");
    return n;
  }();
  return names;
}

/// The recorded time series, column by column: every column, or those selected.
class Trajectory {
 public:
  /// Records only the columns named (in the standard order; empty = all). Throws ConfigError
  /// for a name that is not a column. Call before the first row.
  void select(const std::vector<std::string>& columns) {
    const auto& all = trajectory_column_names();
    keep_.assign(all.size(), columns.empty() ? 1 : 0);
    for (const auto& c : columns) {
      const auto it = std::find(all.begin(), all.end(), c);
      if (it == all.end()) throw ConfigError("no trajectory column '" + c + "'", "", "output.columns");
      keep_[static_cast<std::size_t>(it - all.begin())] = 1;
    }
    names_.clear();
    columns_.clear();
    source_.clear();
    for (std::size_t i = 0; i < all.size(); ++i)
      if (keep_[i]) {
        source_.push_back(i);
        names_.push_back(all[i]);
        columns_.emplace_back();
      }
  }
  /// Room for `rows` rows in every recorded column (the rows still grow past it).
  void reserve(std::size_t rows) {
    if (keep_.empty()) select({});
    for (auto& c : columns_) c.reserve(rows);
  }
  /// Whether column `name` is recorded.
  bool records(const char* name) const {
    if (keep_.empty()) return true;
    const auto& all = trajectory_column_names();
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i] == name) return keep_[i] != 0;
    return false;
  }
  void append(const TrajectoryRow& row) {
    if (keep_.empty()) select({});
    double values[kTrajectoryColumnCount];
    std::size_t i = 0;
    for_each_column(row, [&](const char*, double value) { values[i++] = value; });
    assert(i == kTrajectoryColumnCount);
    for (std::size_t j = 0; j < columns_.size(); ++j) columns_[j].push_back(values[source_[j]]);
  }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::vector<double>>& columns() const { return columns_; }
  /// Column by name; throws ConfigError naming the available columns if absent.
  const std::vector<double>& column(const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return columns_[i];
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError("no trajectory column '" + name + "' (columns: " + known + ")");
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::vector<char> keep_;   // per standard column: recorded (empty until select or the first row)
  std::vector<std::size_t> source_;  // per recorded column: its index among all the columns
};

}  // namespace mslv
