#pragma once
/// Everything derived from one state: air, gravity, thrust, steering, forces. Computed once per
/// right-hand-side call and reused for outputs, so the CSV shows exactly what was integrated.
/// Written once for the scalar T: double for plain runs, AutoDiff for sensitivities.

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "mslv/core/autodiff.hpp"
#include "mslv/core/constants.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/core/sin_cos.hpp"
#include "mslv/dynamics/rotating_frame_terms.hpp"
#include "mslv/environment/environment.hpp"
#include "mslv/environment/wind.hpp"
#include "mslv/guidance/steering.hpp"
#include "mslv/vehicle/vehicle.hpp"

namespace mslv {

/// What stays constant between two discontinuities (events): the active configuration.
template <class T>
struct FlightSegmentT {
  const StageT<T>* stage = nullptr;        ///< lowest attached stage (area, aerodynamics, engine)
  bool thrusting = false;                  ///< its engine burns
  T ignition_time_s = 0.0;                 ///< of the current stage (thrust-curve clock)
  T stage_ignition_mass_kg = 1.0;          ///< m_0i, mass at the stage's ignition (for mu)
  T burnout_mass_kg = 0.0;                 ///< mass when the stage's propellant is exhausted
  T phase_start_time_s = 0.0;
  const SteeringT<T>* steering = nullptr;
  double max_thrust_accel_mps2 = 0.0;      ///< throttle so that T/m stays below (0 = no limit)
  const Table1D* throttle_curve = nullptr; ///< throttle against time since the phase began
};
using FlightSegment = FlightSegmentT<double>;

/// Kinematic state in flight-path variables (the inertial form converts to these first).
template <class T>
struct KinematicStateT {
  T t_s = 0.0, r_m = 0.0, lon_rad = 0.0, lat_rad = 0.0;
  T speed_mps = 0.0, gamma_rad = 0.0, chi_rad = 0.0, mass_kg = 0.0;
};
using KinematicState = KinematicStateT<double>;

template <class T>
struct FlightConditionsT {
  KinematicStateT<T> x;
  T alt_m = 0.0;                     ///< above the sphere, or the ellipsoid (geodetic height)
  T geodetic_lat_rad = 0.0;          ///< the geocentric x.lat_rad on a sphere
  AtmosphereSampleT<T> air;
  WindSampleT<T> wind;               ///< wind at the vehicle (zero in calm air)
  AirVelocityT<T> air_velocity;      ///< v - w in the velocity frame; its speed_mps is the airspeed
  T mach = 0.0, q_Pa = 0.0, heat_flux_Wpm2 = 0.0;  ///< on the airspeed; heat flux: free-molecular rho V_a^3 / 2
  GravitySampleT<T> gravity;
  T thrust_vac_N = 0.0, thrust_N = 0.0, mass_flow_kgps = 0.0, throttle = 0.0;
  /// The steering law's throttle, clamped to [0, 1], before the phase's schedule and
  /// thrust-acceleration limit (throttle is the lower of the two).
  T commanded_throttle = 0.0;
  T mass_fraction = 0.0;
  SteeringMode mode = SteeringMode::kAttitude;
  T alpha_rad = 0.0, beta_rad = 0.0;
  bool alpha_limited = false;        ///< the commanded flight-path rate needed |alpha| > alpha_max
  T cd = 0.0;
  /// C_L / alpha [1/rad]: the lift-curve slope of a linear lift, the secant C_L(alpha_t) / alpha_t
  /// of a tabulated one (its slope at 0 when alpha_t = 0).
  T cl_alpha_per_rad = 0.0;
  /// Angles of the thrust axis to the air-relative velocity (alpha, beta measured in the frame
  /// of v - w as alpha_rad and beta_rad are in the frame of v): equal to them in calm air.
  T aero_alpha_rad = 0.0, aero_beta_rad = 0.0;
  /// Drag (along -(v - w)), lift and side force (in the frame of v - w) [N].
  T drag_N = 0.0, lift_N = 0.0, side_force_N = 0.0;
  /// The aerodynamic force in the frame of the Earth-relative velocity [N]: (-D, L, Y) in calm air.
  T aero_along_N = 0.0, aero_normal_N = 0.0, aero_side_N = 0.0;
  T force_along_N = 0.0, force_normal_N = 0.0, force_side_N = 0.0;  ///< F_V, F_N, F_S
  RotatingFrameTermsT<T> frame;      ///< gravity/centrifugal/Coriolis accelerations
  /// Sines and cosines of the state's angles and of the attitude, evaluated once here and used
  /// by the equations of motion, the loss integrals and the output columns.
  T sin_gamma = 0.0, cos_gamma = 1.0, sin_chi = 0.0, cos_chi = 1.0, sin_lat = 0.0, cos_lat = 1.0;
  T sin_alpha = 0.0, cos_alpha = 1.0, sin_beta = 0.0, cos_beta = 1.0;
  bool hold() const { return mode == SteeringMode::kHold; }
};
using FlightConditions = FlightConditionsT<double>;

/// Solves T sin(alpha) + k alpha = f for alpha (Newton; k = q S C_L_alpha >= 0), limited to
/// |alpha| <= alpha_max (pi/2 when alpha_max <= 0). Sets `limited` when the limit binds.
/// Newton on values from the root of the cubic T (a - a^3/6) + k a = f, stopped when the next
/// step's quadratic-convergence estimate T |sin a| h^2 / (2 g') is below 2^-54 |alpha| (a
/// quarter to a half unit in its last place): one or two iterations at the gamma programs'
/// angles. With AutoDiff the derivative is the implicit function's, -(dg/dp) / (dg/dalpha) at
/// the converged alpha, and the value is the plain iteration's.
template <class T>
T solve_alpha(const T& thrust_N, const T& k_N, const T& f_N, const T& alpha_max_rad, bool& limited) {
  const double th = value_of(thrust_N), k = value_of(k_N), f = value_of(f_N);
  const T cap = value_of(alpha_max_rad) > 0.0 ? alpha_max_rad : T(0.5 * kPi);
  const double cap_v = value_of(cap);
  limited = false;
  if (th + k <= 1e-9) {
    limited = f != 0.0;
    return T(0.0);
  }
  // The largest force within the limit is T sin(cap) + k cap, and sin(cap) >= 2 cap / pi up to
  // pi/2 (Jordan): below that bound no sine is needed to know the limit does not bind. The bound
  // is lowered by 2^-50 so that its own rounding (at cap = pi/2 it equals T sin(cap) in exact
  // arithmetic) can never put it above the force.
  const double bound = cap_v <= 0.5 * kPi ? (th * (2.0 / kPi) + k) * cap_v * (1.0 - 0x1p-50) : 0.0;
  if (!(std::abs(f) < bound) && std::abs(f) >= th * std::sin(cap_v) + k * cap_v) {
    limited = true;
    return f > 0.0 ? cap : T(-cap);
  }
  double a = f / (th + k);
  if (std::abs(a) < 0.5) a += th * a * a * a / (6.0 * (th + k));
  // Near pi/2 without lift the root is nearly double (the slope T cos a vanishes) and Newton
  // only halves the error per step: hence the generous cap on iterations.
  for (int i = 0; i < 64; ++i) {
    double s = 0.0, c = 1.0;
    sin_cos(a, s, c);
    const double dg = th * c + k;
    const double step = (th * s + k * a - f) / dg;
    a -= step;
    if (std::abs(step) < 1e-15 ||
        th * (std::abs(s) + std::abs(step)) * step * step <= 0x1p-54 * 2.0 * dg * std::abs(a))
      break;
  }
  if (a > cap_v) return cap;
  if (a < -cap_v) return T(-cap);
  if constexpr (std::is_same_v<T, double>) {
    return a;
  } else {
    using std::sin;
    double s = 0.0, c = 1.0;
    sin_cos(a, s, c);  // the slope at the converged alpha, not at the last iterate
    const T at = T(a);
    const T g = thrust_N * sin(at) + k_N * at - f_N;
    return make_autodiff(a, T(at - g / (th * c + k)).derivatives());
  }
}

/// Solves T sin(alpha) + q S C_L(M, |alpha|) sign(alpha) = f for alpha with a tabulated lift,
/// |alpha| <= alpha_max (pi/2 when alpha_max <= 0): Newton kept inside a bracket (bisection when
/// a step leaves it; C_L is piecewise linear), on values; then one Newton step in T, so that an
/// AutoDiff alpha carries the implicit-function derivative. Sets `limited` when the limit binds
/// (the force is taken as increasing with alpha up to alpha_max, i.e. no stall inside it).
template <class T>
T solve_alpha_tabulated(const T& thrust_N, const T& qs, const Lift& lift, const T& mach, const T& f_N,
                        const T& alpha_max_rad, bool& limited) {
  using std::abs;
  using std::cos;
  using std::sin;
  const double cap = value_of(alpha_max_rad) > 0.0 ? value_of(alpha_max_rad) : 0.5 * kPi;
  const double th = value_of(thrust_N), q = value_of(qs), m = value_of(mach), f = value_of(f_N);
  limited = false;
  if (th + q * std::abs(lift.slope(m)) <= 1e-9) {  // neither thrust nor lift to turn with
    limited = f != 0.0;
    return T(0.0);
  }
  const double sign = f >= 0.0 ? 1.0 : -1.0, target = std::abs(f);
  auto force = [&](double a) { return th * std::sin(a) + q * lift.coefficient(m, a); };  // a >= 0
  if (!(force(cap) > target)) {
    limited = true;
    return value_of(alpha_max_rad) > 0.0 ? T(sign * alpha_max_rad) : T(sign * cap);  // d/d(alpha_max) kept
  }
  double lo = 0.0, hi = cap, a = target / std::max(th + q * lift.slope(m), 1e-300);
  for (int i = 0; i < 60 && target > 0.0; ++i) {
    if (!(a > lo && a < hi)) a = 0.5 * (lo + hi);
    const double g = force(a) - target;
    if (g == 0.0) break;
    (g < 0.0 ? lo : hi) = a;
    const double dg = th * std::cos(a) + q * lift.coefficient_slope(m, a);
    const double next = dg > 0.0 ? a - g / dg : 0.5 * (lo + hi);
    if (std::abs(next - a) <= 1e-15 * std::max(1.0, a) || hi - lo <= 1e-15) {
      a = next;
      break;
    }
    a = next;
  }
  if (target == 0.0) a = 0.0;
  else if (!(a >= lo && a <= hi)) a = 0.5 * (lo + hi);
  // One Newton step in T at the converged value: the value moves by rounding only, the
  // derivative becomes -(dg/dp) / (dg/dalpha).
  const T at = T(sign * a);
  const T aa = T(a);
  const T cl = lift.coefficient(mach, aa);
  const T g = thrust_N * sin(at) + qs * (sign > 0.0 ? cl : T(-cl)) - f_N;
  const T dg = thrust_N * cos(at) + qs * lift.coefficient_slope(mach, aa);
  return value_of(dg) > 0.0 ? T(at - g / dg) : at;
}

/// Angle between the thrust axis (alpha, beta in the velocity frame) and the velocity [rad]:
/// atan2(|(sin a, cos a sin b)|, cos a cos b). At zero the derivative is taken as zero (the
/// angle has a corner there).
template <class T>
T total_angle_of_attack(const T& alpha_rad, const T& beta_rad, const T& sin_alpha, const T& cos_alpha,
                        const T& sin_beta, const T& cos_beta) {
  using std::atan2;
  using std::sqrt;
  if (value_of(alpha_rad) == 0.0 && value_of(beta_rad) == 0.0) return T(0.0);
  // In the plane of alpha (beta = 0, its derivative there is zero too) the angle is |alpha|.
  if (value_of(beta_rad) == 0.0 && std::abs(value_of(alpha_rad)) <= kPi) return alpha_rad < 0.0 ? T(-alpha_rad) : alpha_rad;
  const T off_axis = sqrt(sin_alpha * sin_alpha + cos_alpha * cos_alpha * sin_beta * sin_beta);
  return atan2(off_axis, T(cos_alpha * cos_beta));
}
template <class T>
T total_angle_of_attack(const T& alpha_rad, const T& beta_rad) {
  T sa, ca, sb, cb;
  sin_cos(alpha_rad, sa, ca);
  sin_cos(beta_rad, sb, cb);
  return total_angle_of_attack(alpha_rad, beta_rad, sa, ca, sb, cb);
}

/// sin and cos of `a`; at a = 0 exactly 0 and 1, derivative included (sin' = cos = 1, cos' = 0).
template <class T>
void sin_cos_exact_at_zero(const T& a, T& s, T& c) {
  if (value_of(a) != 0.0) {
    sin_cos(a, s, c);
  } else {
    s = a;
    c = T(1.0);
  }
}

/// Total angle of attack from which a lift-curve slope's lift fades out (30 deg) [rad].
inline constexpr double kLinearLiftFadeStart_rad = kPi / 6.0;

/// Sines and cosines of alpha and beta (sin_cos_exact_at_zero), the aerodynamic angles, coefficients and forces, and F_V, F_N, F_S, for the
/// thrust angles fc.alpha_rad, fc.beta_rad. In calm air the aerodynamic angles are the thrust
/// angles and the forces act along -V, in the plane of alpha and across it. With wind the thrust
/// axis u = (cos a cos b, sin a, cos a sin b) is resolved in the frame of the air-relative velocity
/// (e_Va; e_Sa = unit(e_Va x up); e_Na = e_Sa x e_Va, up in its vertical plane),
/// giving aero_alpha = asin(u . e_Na), aero_beta = atan2(u . e_Sa, u . e_Va); drag acts along -e_Va,
/// lift along e_Na, side force along e_Sa, and the sum is resolved back in the frame of V.
template <class T>
void apply_aerodynamics(FlightConditionsT<T>& fc, const StageT<T>& stage, const T& qs, const Lift& lift) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  sin_cos_exact_at_zero(fc.alpha_rad, fc.sin_alpha, fc.cos_alpha);
  sin_cos_exact_at_zero(fc.beta_rad, fc.sin_beta, fc.cos_beta);
  const T ca = fc.cos_alpha;
  const AirVelocityT<T>& air = fc.air_velocity;
  const bool wind = value_of(fc.wind.north_mps) != 0.0 || value_of(fc.wind.east_mps) != 0.0;
  // Components (along V, normal, side) of the air frame's unit vectors (set with wind only).
  T ev[3], en[3], es[3];
  T sa = fc.sin_alpha, caa = ca, sb = fc.sin_beta, cb = fc.cos_beta;
  fc.aero_alpha_rad = fc.alpha_rad;
  fc.aero_beta_rad = fc.beta_rad;
  if (wind) {
    ev[0] = T(1.0), ev[1] = T(0.0), ev[2] = T(0.0);
    en[0] = T(0.0), en[1] = T(1.0), en[2] = T(0.0);
    es[0] = T(0.0), es[1] = T(0.0), es[2] = T(1.0);
  }
  if (wind && value_of(air.speed_mps) > 0.0) {
    for (int i = 0; i < 3; ++i) ev[i] = (i == 0 ? air.along : i == 1 ? air.normal : air.side) / air.speed_mps;
    // In (V, N, S) components: e_Sa = unit(e_Va x up), e_Na = e_Sa x e_Va, with up = (sin g, cos g, 0).
    const T& sg = fc.sin_gamma;
    const T& cg = fc.cos_gamma;
    T sv[3] = {T(-cg * ev[2]), T(sg * ev[2]), T(cg * ev[0] - sg * ev[1])};  // e_Va x up
    const T norm = sqrt(sv[0] * sv[0] + sv[1] * sv[1] + sv[2] * sv[2]);
    if (value_of(norm) > 1e-12) {
      for (T& c : sv) c = c / norm;
      for (int i = 0; i < 3; ++i) es[i] = sv[i];
      en[0] = -(ev[1] * es[2] - ev[2] * es[1]);
      en[1] = -(ev[2] * es[0] - ev[0] * es[2]);
      en[2] = -(ev[0] * es[1] - ev[1] * es[0]);
    }  // else: the air moves along the local vertical; the frame of V names the directions
    const T u[3] = {T(ca * fc.cos_beta), fc.sin_alpha, T(ca * fc.sin_beta)};
    const T uv = u[0] * ev[0] + u[1] * ev[1] + u[2] * ev[2];
    const T un = u[0] * en[0] + u[1] * en[1] + u[2] * en[2];
    const T us = u[0] * es[0] + u[1] * es[1] + u[2] * es[2];
    const T across = sqrt(uv * uv + us * us);
    const bool off_axis = value_of(across) > 1e-12;  // else the axis is across the flow: beta_a is undefined, taken as 0
    fc.aero_alpha_rad = atan2(un, across);
    fc.aero_beta_rad = off_axis ? T(atan2(us, uv)) : T(0.0);
    sa = un;
    caa = across;
    sb = off_axis ? T(us / across) : T(0.0);
    cb = off_axis ? T(uv / across) : T(1.0);
  }
  const T total_alpha = total_angle_of_attack(fc.aero_alpha_rad, fc.aero_beta_rad, sa, caa, sb, cb);
  fc.cd = stage.cd_scale * stage.aerodynamics->drag_coefficient(fc.mach, total_alpha);
  fc.drag_N = qs * fc.cd;
  if (!lift.linear()) {  // the normal force C_L(M, alpha_t) q S in the plane of alpha_t
    const T cl = lift.coefficient(fc.mach, total_alpha);
    if (value_of(total_alpha) > 0.0) fc.cl_alpha_per_rad = cl / total_alpha;  // the secant C_L / alpha_t
  } else if (value_of(total_alpha) > kLinearLiftFadeStart_rad) {
    // A lift-curve slope holds at small angles; from 30 deg the linear lift fades to nothing at
    // 90 deg (a body broadside to the flow), C1 at both ends: cos^2 over 30..90 deg.
    using std::cos;
    const T x = (total_alpha - kLinearLiftFadeStart_rad) / (0.5 * kPi - kLinearLiftFadeStart_rad);
    const T c = value_of(x) < 1.0 ? T(cos(0.5 * kPi * x)) : T(0.0);
    fc.cl_alpha_per_rad = fc.cl_alpha_per_rad * c * c;
  }
  fc.lift_N = qs * fc.cl_alpha_per_rad * fc.aero_alpha_rad;
  fc.side_force_N = qs * fc.cl_alpha_per_rad * fc.aero_beta_rad;
  if (wind) {
    fc.aero_along_N = -fc.drag_N * ev[0] + fc.lift_N * en[0] + fc.side_force_N * es[0];
    fc.aero_normal_N = -fc.drag_N * ev[1] + fc.lift_N * en[1] + fc.side_force_N * es[1];
    fc.aero_side_N = -fc.drag_N * ev[2] + fc.lift_N * en[2] + fc.side_force_N * es[2];
  } else {
    fc.aero_along_N = -fc.drag_N;
    fc.aero_normal_N = fc.lift_N;
    fc.aero_side_N = fc.side_force_N;
  }
  fc.force_along_N = fc.thrust_N * ca * fc.cos_beta + fc.aero_along_N;
  fc.force_normal_N = fc.thrust_N * fc.sin_alpha + fc.aero_normal_N;
  fc.force_side_N = fc.thrust_N * ca * fc.sin_beta + fc.aero_side_N;
}

/// Solves g(alpha) = 0 for alpha in [-alpha_max, alpha_max] (pi/2 when alpha_max <= 0), g
/// increasing: a secant iteration kept inside the bracket (Illinois), on values; then one Newton
/// step in T with the slope of the values, so that an AutoDiff alpha carries the
/// implicit-function derivative. Sets `limited` when no root lies inside the limit.
template <class T, class G>
T solve_alpha_general(G&& g, const T& alpha_max_rad, bool& limited) {
  const double cap = value_of(alpha_max_rad) > 0.0 ? value_of(alpha_max_rad) : 0.5 * kPi;
  auto gv = [&](double a) { return value_of(g(T(a))); };
  limited = false;
  double lo = -cap, hi = cap, g_lo = gv(lo), g_hi = gv(hi);
  if (!(g_hi > 0.0) || !(g_lo < 0.0)) {
    limited = true;
    const bool up = g_hi <= 0.0;
    if (value_of(alpha_max_rad) > 0.0) return up ? alpha_max_rad : T(-alpha_max_rad);
    return T(up ? cap : -cap);
  }
  double a = 0.0;
  int side = 0;
  for (int i = 0; i < 100; ++i) {
    a = lo - g_lo * (hi - lo) / (g_hi - g_lo);
    if (!(a > lo && a < hi)) a = 0.5 * (lo + hi);
    const double ga = gv(a);
    if (ga == 0.0 || hi - lo <= 1e-15 * std::max(1.0, std::abs(a))) break;
    if (ga < 0.0) {
      lo = a;
      g_lo = ga;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      hi = a;
      g_hi = ga;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
    if (std::abs(ga) <= 1e-13 * (std::abs(g_lo) + std::abs(g_hi))) break;
  }
  const double h = 1e-7 * std::max(1.0, std::abs(a));
  const double slope = (gv(a + h) - gv(a - h)) / (2.0 * h);
  const T at = T(a);
  return slope > 0.0 ? T(at - g(at) / slope) : at;
}

namespace detail {
/// compute_flight_conditions, with the sines and cosines of `trig` or (null) of k's angles.
template <class T>
FlightConditionsT<T> flight_conditions(const KinematicStateT<T>& k, const KinematicTrigT<T>* trig,
                                       const FlightSegmentT<T>& seg, const Environment& env) {
  using std::abs;
  FlightConditionsT<T> fc;
  fc.x = k;
  if (trig) {
    fc.sin_gamma = trig->sin_gamma;
    fc.cos_gamma = trig->cos_gamma;
    fc.sin_chi = trig->sin_chi;
    fc.cos_chi = trig->cos_chi;
    fc.sin_lat = trig->sin_lat;
    fc.cos_lat = trig->cos_lat;
  } else {
    sin_cos(k.gamma_rad, fc.sin_gamma, fc.cos_gamma);
    sin_cos(k.chi_rad, fc.sin_chi, fc.cos_chi);
    sin_cos(k.lat_rad, fc.sin_lat, fc.cos_lat);
  }
  if (env.earth.flattening == 0.0) {
    fc.alt_m = k.r_m - env.earth.radius_m;
    fc.geodetic_lat_rad = k.lat_rad;
  } else {
    const GeodeticPointT<T> g = geodetic_from_geocentric(k.r_m, k.lat_rad, env.earth.radius_m, env.earth.flattening);
    fc.alt_m = g.alt_m;
    fc.geodetic_lat_rad = g.lat_rad;
  }
  fc.air = env.atmosphere->sample(fc.alt_m);
  fc.gravity = env.gravity->at_trig(k.r_m, k.lat_rad, fc.sin_lat, fc.cos_lat);
  const T& v = k.speed_mps;
  if (env.wind) {
    fc.wind = env.wind->at(fc.alt_m);
    fc.air_velocity = air_velocity(v, fc.sin_gamma, fc.cos_gamma, fc.sin_chi, fc.cos_chi, fc.wind);
  } else {
    fc.air_velocity.along = v;
    fc.air_velocity.speed_mps = abs(v);
  }
  const T& va = fc.air_velocity.speed_mps;
  fc.mach = va / fc.air.speed_of_sound_mps;
  fc.q_Pa = env.wind ? T(0.5 * fc.air.density_kgpm3 * va * va) : T(0.5 * fc.air.density_kgpm3 * v * v);
  fc.heat_flux_Wpm2 = env.wind ? T(fc.q_Pa * va) : T(0.5 * fc.air.density_kgpm3 * abs(v) * v * v);
  fc.mass_fraction = 1.0 - k.mass_kg / seg.stage_ignition_mass_kg;

  const StageT<T>& stage = *seg.stage;
  const T t_vac_full = seg.thrusting ? stage.engine.thrust_vac(k.t_s - seg.ignition_time_s) : T(0.0);
  const T mdot_full = seg.thrusting ? stage.engine.mass_flow(t_vac_full, env.earth.g0_mps2) : T(0.0);

  SteeringInputT<T> in;
  in.t_s = k.t_s;
  in.phase_time_s = k.t_s - seg.phase_start_time_s;
  in.r_m = k.r_m;
  in.lon_rad = k.lon_rad;
  in.lat_rad = k.lat_rad;
  in.vertical_tilt_rad = fc.geodetic_lat_rad - k.lat_rad;
  in.alt_m = fc.alt_m;
  in.speed_mps = v;
  in.gamma_rad = k.gamma_rad;
  in.chi_rad = k.chi_rad;
  in.mass_kg = k.mass_kg;
  in.mass_fraction = fc.mass_fraction;
  // The phase's own throttle, before the steering law (which sees the thrust and mass flow it
  // will get): its schedule, then the thrust-acceleration limit T/m = (eta T_vac - eps A_e p) / m
  // <= a_max. The law's own throttle can only lower it further.
  T phase_throttle = seg.thrusting ? T(1.0) : T(0.0);
  if (seg.thrusting && seg.throttle_curve) {
    const T scheduled = (*seg.throttle_curve)(T(k.t_s - seg.phase_start_time_s));
    if (scheduled < phase_throttle) phase_throttle = scheduled < 0.0 ? T(0.0) : scheduled;
  }
  if (seg.thrusting && seg.max_thrust_accel_mps2 > 0.0 && t_vac_full > 0.0) {
    const T back = stage.engine.exit_area_factor * stage.engine.nozzle_exit_area_m2 * fc.air.pressure_Pa;
    const T cap = (seg.max_thrust_accel_mps2 * k.mass_kg + back) / t_vac_full;
    if (cap < phase_throttle) phase_throttle = cap < 0.0 ? T(0.0) : cap;
  }
  const bool full = value_of(phase_throttle) == 1.0;
  in.mass_fraction_rate_ps = (full ? mdot_full : T(phase_throttle * mdot_full)) / seg.stage_ignition_mass_kg;
  in.mach = fc.mach;
  in.q_Pa = fc.q_Pa;
  in.thrust_N = stage.engine.thrust(full ? t_vac_full : T(phase_throttle * t_vac_full), fc.air.pressure_Pa);
  const SteeringCommandT<T> cmd = seg.steering->command(in);

  fc.mode = cmd.mode;
  fc.throttle = cmd.throttle < 0.0 ? T(0.0) : cmd.throttle > 1.0 ? T(1.0) : cmd.throttle;
  fc.commanded_throttle = fc.throttle;
  if (phase_throttle < fc.throttle || !seg.thrusting) fc.throttle = phase_throttle;
  fc.thrust_vac_N = fc.throttle * t_vac_full;
  fc.mass_flow_kgps = fc.throttle * mdot_full;
  // At the phase's throttle the thrust is the one the steering law was given (plain runs; with
  // AutoDiff the throttle may carry a derivative).
  if constexpr (std::is_same_v<T, double>) {
    fc.thrust_N = fc.throttle == phase_throttle ? in.thrust_N : stage.engine.thrust(fc.thrust_vac_N, fc.air.pressure_Pa);
  } else {
    fc.thrust_N = stage.engine.thrust(fc.thrust_vac_N, fc.air.pressure_Pa);
  }
  fc.frame = rotating_frame_terms(k.r_m, v, fc.sin_gamma, fc.cos_gamma, fc.sin_chi, fc.cos_chi, fc.sin_lat,
                                  fc.cos_lat, fc.gravity.radial_mps2, fc.gravity.north_mps2,
                                  env.earth.rotation_radps);

  const T qs = fc.q_Pa * stage.reference_area_m2;
  const Lift& lift = stage.aerodynamics->lift();
  fc.cl_alpha_per_rad = lift.slope(fc.mach);
  switch (cmd.mode) {
    case SteeringMode::kHold:
      break;
    case SteeringMode::kAttitude:
      fc.alpha_rad = cmd.alpha_rad;
      fc.beta_rad = cmd.beta_rad;
      break;
    case SteeringMode::kFlightPathRate: {
      const T f_required = k.mass_kg * (v * cmd.gamma_rate_radps - fc.frame.normal);
      if (env.wind && value_of(fc.thrust_N + qs * abs(fc.cl_alpha_per_rad)) <= 1e-9) {  // nothing to turn with
        fc.alpha_limited = value_of(f_required) != 0.0;
        fc.alpha_rad = T(0.0);
      } else if (env.wind) {  // the aerodynamic normal force depends on alpha through the air-relative angles
        FlightConditionsT<T> trial = fc;
        const T lift_slope = fc.cl_alpha_per_rad;
        fc.alpha_rad = solve_alpha_general<T>(
            [&](const T& a) {
              trial.alpha_rad = a;
              trial.beta_rad = T(0.0);
              trial.cl_alpha_per_rad = lift_slope;
              apply_aerodynamics(trial, stage, qs, lift);
              return T(trial.force_normal_N - f_required);
            },
            cmd.alpha_max_rad, fc.alpha_limited);
      } else {
        fc.alpha_rad = lift.linear() ? solve_alpha(fc.thrust_N, T(qs * fc.cl_alpha_per_rad), f_required,
                                                   cmd.alpha_max_rad, fc.alpha_limited)
                                     : solve_alpha_tabulated(fc.thrust_N, qs, lift, fc.mach, f_required,
                                                             cmd.alpha_max_rad, fc.alpha_limited);
      }
      break;
    }
  }
  apply_aerodynamics(fc, stage, qs, lift);
  return fc;
}

}  // namespace detail

/// Evaluates the flight conditions of kinematic state `k` in segment `seg`. Pure and
/// allocation-free; the steering law is called once.
template <class T>
FlightConditionsT<T> compute_flight_conditions(const KinematicStateT<T>& k, const FlightSegmentT<T>& seg,
                                               const Environment& env) {
  return detail::flight_conditions(k, static_cast<const KinematicTrigT<T>*>(nullptr), seg, env);
}
/// The same, given the sines and cosines of k's angles (`trig`; the inertial form has them from
/// the Cartesian components, docs/theory.md 3.1).
template <class T>
FlightConditionsT<T> compute_flight_conditions(const KinematicStateT<T>& k, const KinematicTrigT<T>& trig,
                                               const FlightSegmentT<T>& seg, const Environment& env) {
  return detail::flight_conditions(k, &trig, seg, env);
}

/// "name = nan" / "name = inf" / "name = -inf" for a value that is not finite (for messages).
inline std::string non_finite_text(const char* name, double v) {
  return std::string(name) + " = " + (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
}

/// The first quantity of `fc` (altitude, air, gravity, thrust, steering, coefficients, forces,
/// frame terms, in that order) that is not finite, as "name = nan" / "inf" / "-inf", or "" when
/// all are: what a failed integration step reports instead of the integrator's flag alone.
inline std::string first_non_finite(const FlightConditions& fc) {
  const std::pair<const char*, double> quantities[] = {
      {"altitude_m", fc.alt_m}, {"density_kg_m3", fc.air.density_kgpm3}, {"pressure_Pa", fc.air.pressure_Pa},
      {"temperature_K", fc.air.temperature_K}, {"speed_of_sound_m_s", fc.air.speed_of_sound_mps},
      {"mach", fc.mach}, {"q_Pa", fc.q_Pa}, {"gravity_radial_m_s2", fc.gravity.radial_mps2},
      {"gravity_north_m_s2", fc.gravity.north_mps2}, {"thrust_vac_N", fc.thrust_vac_N}, {"thrust_N", fc.thrust_N},
      {"mass_flow_kg_s", fc.mass_flow_kgps}, {"throttle", fc.throttle}, {"alpha_rad", fc.alpha_rad},
      {"beta_rad", fc.beta_rad}, {"cd", fc.cd}, {"cl_alpha_per_rad", fc.cl_alpha_per_rad}, {"drag_N", fc.drag_N},
      {"lift_N", fc.lift_N}, {"side_force_N", fc.side_force_N}, {"force_along_N", fc.force_along_N},
      {"force_normal_N", fc.force_normal_N}, {"force_side_N", fc.force_side_N},
      {"frame_term_along_m_s2", fc.frame.along}, {"frame_term_normal_m_s2", fc.frame.normal},
      {"frame_term_side_m_s2", fc.frame.side}};
  for (const auto& [name, v] : quantities)
    if (!std::isfinite(v)) return non_finite_text(name, v);
  return "";
}

}  // namespace mslv
