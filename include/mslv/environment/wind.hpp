#pragma once
/// Wind: the velocity of the air relative to the rotating Earth, as a function of altitude
/// (docs/theory.md 5.5). A steady profile (a constant wind or a table of speed and direction),
/// discrete 1-cosine gusts and frozen Dryden turbulence (environment/dryden_turbulence.hpp), all
/// horizontal, summed. The aerodynamics sees the air-relative velocity v - w.

#include <cmath>
#include <memory>
#include <vector>

#include "mslv/core/autodiff.hpp"
#include "mslv/core/constants.hpp"
#include "mslv/core/interpolation.hpp"
#include "mslv/environment/dryden_turbulence.hpp"

namespace mslv {

/// Wind velocity at one point [m/s]: the direction the air moves towards (north and east
/// components; a wind "from the west" has east_mps > 0). T is double or AutoDiff.
template <class T>
struct WindSampleT {
  T north_mps = 0.0;
  T east_mps = 0.0;
};
using WindSample = WindSampleT<double>;

/// Components of a wind of `speed_mps` blowing from azimuth `from_azimuth_rad` (meteorological
/// convention: measured from north towards east, the direction the wind comes from).
inline WindSample wind_from(double speed_mps, double from_azimuth_rad) {
  return {-speed_mps * std::cos(from_azimuth_rad), -speed_mps * std::sin(from_azimuth_rad)};
}

/// A discrete gust: w(h) = (w_max / 2) (1 - cos(2 pi (h - h_0) / H)) for h_0 <= h <= h_0 + H, zero
/// elsewhere, along the direction it blows from; continuous with its slope at both ends.
struct DiscreteGust {
  double base_alt_m = 0.0;     ///< h_0, where the gust starts
  double thickness_m = 1.0;    ///< H, the altitude band it spans (> 0)
  double speed_mps = 0.0;      ///< w_max, its peak at h_0 + H/2
  double from_azimuth_rad = 0.0;
};

/// The wind model handed to the dynamics: immutable, thread-safe, never NaN for a finite
/// altitude. Steady profile (north and east components against altitude, linear between knots and
/// held beyond the first and last: Table1D), plus gusts, plus turbulence.
class Wind {
 public:
  /// `north_mps`, `east_mps`: the steady components against altitude [m/s] (empty: none).
  Wind(Table1D north_mps, Table1D east_mps, std::vector<DiscreteGust> gusts,
       std::shared_ptr<const DrydenTurbulence> turbulence)
      : north_(std::move(north_mps)), east_(std::move(east_mps)), gusts_(std::move(gusts)),
        turbulence_(std::move(turbulence)) {
    for (const DiscreteGust& g : gusts_) gust_dir_.push_back(wind_from(1.0, g.from_azimuth_rad));
  }

  WindSample at(double alt_m) const { return evaluate(alt_m); }
  WindSampleT<AutoDiff> at(const AutoDiff& alt_m) const { return evaluate(alt_m); }
  const DrydenTurbulence* turbulence() const { return turbulence_.get(); }

 private:
  template <class T>
  WindSampleT<T> evaluate(const T& alt_m) const {
    using std::cos;
    WindSampleT<T> w;
    if (!north_.empty()) w = {north_(alt_m), east_(alt_m)};
    const double h = value_of(alt_m);
    for (std::size_t k = 0; k < gusts_.size(); ++k) {
      const DiscreteGust& g = gusts_[k];
      if (!(h > g.base_alt_m && h < g.base_alt_m + g.thickness_m)) continue;
      const T shape = 0.5 * g.speed_mps * (1.0 - cos(2.0 * kPi * (alt_m - g.base_alt_m) / g.thickness_m));
      w.north_mps += shape * gust_dir_[k].north_mps;
      w.east_mps += shape * gust_dir_[k].east_mps;
    }
    if (turbulence_) {
      T n = 0.0, e = 0.0;
      turbulence_->at(alt_m, n, e);
      w.north_mps += n;
      w.east_mps += e;
    }
    return w;
  }

  Table1D north_, east_;
  std::vector<DiscreteGust> gusts_;
  std::vector<WindSample> gust_dir_;  ///< unit vector of each gust's direction of motion
  std::shared_ptr<const DrydenTurbulence> turbulence_;
};

/// Air-relative velocity v_air = v - w in the frame of the Earth-relative velocity: `along` V,
/// `normal` (in the vertical plane, up) and `side` (towards increasing heading), and its
/// magnitude, the airspeed [m/s]. sg..cc: sines and cosines of gamma and chi.
template <class T>
struct AirVelocityT {
  T along = 0.0, normal = 0.0, side = 0.0, speed_mps = 0.0;
};
template <class T>
AirVelocityT<T> air_velocity(const T& v, const T& sg, const T& cg, const T& sc, const T& cc, const WindSampleT<T>& w) {
  using std::abs;
  using std::sqrt;
  const T horizontal = cc * w.north_mps + sc * w.east_mps;  // wind along the velocity's azimuth
  AirVelocityT<T> a;
  a.along = v - cg * horizontal;
  a.normal = sg * horizontal;
  a.side = sc * w.north_mps - cc * w.east_mps;
  const T square = a.along * a.along + a.normal * a.normal + a.side * a.side;
  a.speed_mps = value_of(square) > 0.0 ? T(sqrt(square)) : T(abs(a.along));  // at rest: no 0 * inf derivative
  return a;
}

}  // namespace mslv
