#pragma once
/// Physical constants and Earth defaults (SI units throughout).

namespace mslv {

/// WGS-84 equatorial radius [m]; the default radius of the spherical Earth.
inline constexpr double kEarthRadius_m = 6378137.0;
/// Earth rotation rate [rad/s].
inline constexpr double kEarthRotation_radps = 7.292115e-5;
/// Earth gravitational parameter [m^3/s^2].
inline constexpr double kEarthMu_m3ps2 = 3.986004418e14;
/// Second zonal harmonic J2 [-].
inline constexpr double kEarthJ2 = 1.08263e-3;
/// Zonal harmonics of WGS-84's gravity model EGM96, J_n = -sqrt(2n + 1) C_n0 from its normalised
/// coefficients C20 = -0.484166774985e-3 (the WGS-84 defining value), C30 = 0.957254173792e-6,
/// C40 = 0.539873863789e-6 [-].
inline constexpr double kWgs84J2 = 1.0826298890e-3;
inline constexpr double kWgs84J3 = -2.5326564853e-6;
inline constexpr double kWgs84J4 = -1.6196215914e-6;
/// Standard gravity, used to convert specific impulse [m/s^2].
inline constexpr double kG0_mps2 = 9.80665;
/// Ratio of specific heats of air [-].
inline constexpr double kGammaAir = 1.4;
/// Specific gas constant of air (US76: R* / M0) [J/(kg K)].
inline constexpr double kGasConstantAir_JpkgK = 8314.32 / 28.9644;
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace mslv
