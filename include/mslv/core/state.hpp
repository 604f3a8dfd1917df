#pragma once
/// Layout of the flight-path state vector and named access to it.

#include <array>
#include <cstddef>

namespace mslv {

/// Components of the flight-path (spherical) state. Angles in radians, SI otherwise.
enum StateIndex : std::size_t {
  kRadius = 0,          ///< r, distance from the Earth's centre [m]
  kLongitude,           ///< lon, Earth-fixed longitude [rad]
  kLatitude,            ///< lat, geocentric latitude [rad]
  kSpeed,               ///< V, Earth-relative speed [m/s]
  kFlightPathAngle,     ///< gamma, angle of V above the local horizontal [rad]
  kHeading,             ///< chi, azimuth of V from north, positive towards east [rad]
  kMass,                ///< m, vehicle mass [kg]
  kDownrange,           ///< ground distance along the track at the Earth's radius [m]
  kLossGravity,         ///< integral of g_r sin(gamma) [m/s]
  kLossDrag,            ///< integral of D/m [m/s]
  kLossSteering,        ///< integral of T (1 - cos(alpha) cos(beta)) / m [m/s]
  kLossBackPressure,    ///< integral of (T_vac - T) / m [m/s]
  kIdealDeltaV,         ///< integral of T_vac / m (Tsiolkovsky delta-v) [m/s]
  kFrameDeltaV,         ///< integral of the rotating-frame and north-gravity terms of dV/dt [m/s]
  kStateSize
};

using StateVector = std::array<double, kStateSize>;

/// Name of each component, with its unit (for messages).
inline constexpr const char* kStateNames[kStateSize] = {
    "r_m", "lon_rad", "lat_rad", "speed_m_s", "gamma_rad", "chi_rad", "mass_kg", "downrange_m",
    "gravity_loss_m_s", "drag_loss_m_s", "steering_loss_m_s", "back_pressure_loss_m_s", "ideal_delta_v_m_s",
    "frame_delta_v_m_s"};

/// Typical magnitude of each component, used to scale absolute tolerances (atol = rtol * scale).
inline constexpr StateVector kStateScale = {1.0e3, 1.0e-4, 1.0e-4, 1.0, 1.0e-4, 1.0e-4, 1.0,
                                            1.0e3, 1.0,    1.0,    1.0, 1.0,    1.0, 1.0};

}  // namespace mslv
