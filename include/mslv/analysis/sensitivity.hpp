#pragma once
/// Sensitivities of the quantities users target (orbit reached, injection state, final mass,
/// max q) to free mission parameters: exact derivatives through every event, from a
/// Simulation that integrates the forward sensitivity equations (docs/targeting.md).

#include "mslv/environment/earth_shape.hpp"
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mslv/analysis/orbit.hpp"
#include "mslv/core/autodiff.hpp"
#include "mslv/core/frames.hpp"
#include "mslv/core/state.hpp"
#include "mslv/simulation/simulation.hpp"

namespace mslv {

/// The end-of-flight quantities a target or an objective can name, with their units.
enum class FlightOutput {
  kTimeFinal,        ///< t_final_s: time the flight ended (injection)
  kAltitude,         ///< alt_m: altitude at the end
  kSpeed,            ///< speed_m_s: Earth-relative speed at the end
  kInertialSpeed,    ///< inertial_speed_m_s
  kGamma,            ///< gamma_deg: flight-path angle at the end
  kMass,             ///< mass_kg: mass at the end
  kPerigeeAltitude,  ///< perigee_alt_m
  kApogeeAltitude,   ///< apogee_alt_m
  kSemiMajorAxis,    ///< semi_major_axis_m
  kEccentricity,     ///< eccentricity [-]
  kInclination,      ///< inclination_deg
  kMaxQ,             ///< max_q_Pa: maximum dynamic pressure
  kMinJettisonAltitude,  ///< min_jettison_alt_m: lowest altitude of a jettison (+inf if none)
  kMaxAxialLoad,     ///< max_axial_accel_g: maximum axial load factor (thrust and aerodynamic forces / m g0)
  kMaxAlpha,         ///< max_alpha_deg: maximum total angle of attack
  kMaxQAlpha,        ///< max_q_alpha_Pa_deg: maximum of q times the total angle of attack
  kCount
};
inline constexpr int kFlightOutputCount = static_cast<int>(FlightOutput::kCount);

/// Name of an output as files, CSV columns and Python use it ("perigee_alt_m", ...).
const char* flight_output_name(FlightOutput o);
/// The output called `name`; throws ConfigError (naming `key`, with the nearest name) otherwise.
FlightOutput flight_output_from_name(const std::string& name, const std::string& key = "target");

/// The end-of-flight outputs as functions of the final state, its time, max q, the lowest
/// jettison altitude and the sampled maxima of axial load, angle of attack and q alpha (T: double
/// or AutoDiff). `mu` is the Keplerian gravitational parameter, R the Earth's (equatorial)
/// radius, f its flattening (the final altitude is geodetic on an ellipsoid), omega its rotation.
template <class T>
std::array<T, kFlightOutputCount> flight_outputs(const T& t_s, const T* x, const T& max_q_Pa, const T& min_jettison_alt_m,
                                                 const T& max_axial_accel_g, const T& max_alpha_rad,
                                                 const T& max_q_alpha_Pa_rad, double mu, double radius_m,
                                                 double flattening, double omega_radps) {
  const InertialStateT<T> is = inertial_from_flight_path(t_s, x[kRadius], x[kLongitude], x[kLatitude], x[kSpeed],
                                                         x[kFlightPathAngle], x[kHeading], omega_radps);
  const OrbitElementsT<T> o = orbit_elements(is, mu);
  std::array<T, kFlightOutputCount> out;
  out[static_cast<int>(FlightOutput::kTimeFinal)] = t_s;
  out[static_cast<int>(FlightOutput::kAltitude)] =
      flattening == 0.0 ? T(x[kRadius] - radius_m)
                        : geodetic_from_geocentric(x[kRadius], x[kLatitude], radius_m, flattening).alt_m;
  out[static_cast<int>(FlightOutput::kSpeed)] = x[kSpeed];
  out[static_cast<int>(FlightOutput::kInertialSpeed)] = is.v_I.norm();
  out[static_cast<int>(FlightOutput::kGamma)] = x[kFlightPathAngle] * kRadToDeg;
  out[static_cast<int>(FlightOutput::kMass)] = x[kMass];
  out[static_cast<int>(FlightOutput::kPerigeeAltitude)] = o.periapsis_radius_m - radius_m;
  out[static_cast<int>(FlightOutput::kApogeeAltitude)] = o.apoapsis_radius_m - radius_m;
  out[static_cast<int>(FlightOutput::kSemiMajorAxis)] = o.semi_major_axis_m;
  out[static_cast<int>(FlightOutput::kEccentricity)] = o.eccentricity;
  out[static_cast<int>(FlightOutput::kInclination)] = o.inclination_rad * kRadToDeg;
  out[static_cast<int>(FlightOutput::kMaxQ)] = max_q_Pa;
  out[static_cast<int>(FlightOutput::kMinJettisonAltitude)] = min_jettison_alt_m;
  out[static_cast<int>(FlightOutput::kMaxAxialLoad)] = max_axial_accel_g;
  out[static_cast<int>(FlightOutput::kMaxAlpha)] = max_alpha_rad * kRadToDeg;
  out[static_cast<int>(FlightOutput::kMaxQAlpha)] = max_q_alpha_Pa_rad * kRadToDeg;
  return out;
}

/// Outputs of a flight and, when it integrated them, their derivatives.
struct SensitivityReport {
  Status status = Status::kRunning;
  std::string message;
  std::vector<MissionParameter> parameters;    ///< columns (values in the paths' units)
  Eigen::VectorXd values;                      ///< the outputs, in FlightOutput order
  Eigen::MatrixXd jacobian;                    ///< d(output)/d(parameter): kFlightOutputCount x n
  Eigen::Matrix<double, kStateSize, Eigen::Dynamic> final_state;  ///< d(final state)/d(parameter)
  double cpu_time_s = 0.0;
};

/// The outputs of a finished flight (jacobian and final_state empty without sensitivities).
SensitivityReport flight_report(const Simulation& sim);
/// Runs `mission` with sensitivities to `parameters` (key paths) and reports. Throws
/// ConfigError (bad path, non-differentiable field), IntegrationError.
SensitivityReport compute_sensitivities(const Mission& mission, const std::vector<std::string>& parameters);

}  // namespace mslv
