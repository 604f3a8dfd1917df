#pragma once
/// The equations of motion linearised about a state of the flight: A = df/dx and B = df/du of
/// xdot = f(t, x, u), exact (automatic differentiation of the same right-hand side the
/// integrator flies, core/autodiff.hpp), for guidance and control design. docs/linearisation.md.
///
/// x is the whole state vector (core/state.hpp): r, longitude, latitude, V, gamma, chi, m, then
/// the running integrals (downrange, the losses, ideal and frame delta-v), which never feed back:
/// their columns of A are zero. u = (alpha [rad], beta [rad], throttle [-]) is the command held:
/// the angles as realised at the state (alpha solved under a flight-path-rate law) and the
/// steering law's throttle, on which the phase's throttle schedule and thrust-acceleration limit
/// act as in flight (where the limit binds, B's throttle column is zero and A carries the
/// limit's dependence on mass). The equations are the flight-path ones whatever the
/// integrator's formulation (the inertial form flies the same dynamics in other variables).
///
/// Two linearisations are given:
///  - open loop, A and B: the command held (u an input): what a controller that sets alpha, beta
///    and the throttle acts on;
///  - closed loop, A_closed: the phase's own steering law evaluated at the perturbed state (its
///    feedback included, e.g. a gamma programme's tracking), what the nominal flies. For laws
///    that cannot be differentiated (Python or host-sampled commands) it is not available.
/// Both hold within the current segment of the flight; events (staging, phase switches) are
/// jumps that the linear model does not cross. In a vertical rise gamma and chi are held, so
/// their rows and the alpha, beta columns of B are zero. At full throttle B's throttle column is
/// the derivative as if the throttle could rise above 1 (only decreases are flyable).

#include <array>

#include <Eigen/Core>

#include "mslv/core/state.hpp"
#include "mslv/guidance/steering.hpp"

namespace mslv {

inline constexpr int kInputSize = 3;
inline constexpr const char* kInputNames[kInputSize] = {"alpha_rad", "beta_rad", "throttle"};

struct Linearisation {
  double t_s = 0.0;
  int phase_index = 0;                  ///< 0-based, as Simulation::phase_index()
  int stage_index = 0;                  ///< 0-based lowest attached stage
  StateVector x{};                      ///< the state linearised about
  StateVector xdot{};                   ///< f(t, x, u) there
  std::array<double, kInputSize> u{};   ///< held: alpha [rad], beta [rad], the law's throttle [-]
  SteeringMode mode = SteeringMode::kAttitude;  ///< kHold in a vertical rise, else kAttitude
  Eigen::Matrix<double, kStateSize, kStateSize> A = Eigen::Matrix<double, kStateSize, kStateSize>::Zero();
  Eigen::Matrix<double, kStateSize, kInputSize> B = Eigen::Matrix<double, kStateSize, kInputSize>::Zero();
  /// df/dx with the phase's steering law feeding back; NaN when not available (closed_loop).
  Eigen::Matrix<double, kStateSize, kStateSize> A_closed = Eigen::Matrix<double, kStateSize, kStateSize>::Zero();
  /// An IMU's output: the specific force in body axes (navigation_state.hpp) y = f_b(t, x, u) [m/s^2],
  /// its Jacobians C = dy/dx with the command held, D = dy/du, and C_closed with the law
  /// feeding back (NaN unless closed_loop). Columns beyond the flight state (the integrals) are 0.
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, kStateSize> C_imu = Eigen::Matrix<double, 3, kStateSize>::Zero();
  Eigen::Matrix<double, 3, kInputSize> D_imu = Eigen::Matrix<double, 3, kInputSize>::Zero();
  Eigen::Matrix<double, 3, kStateSize> C_imu_closed = Eigen::Matrix<double, 3, kStateSize>::Zero();
  bool closed_loop = false;             ///< A_closed was computed
};

}  // namespace mslv
