#pragma once
/// A mission as plain, editable configuration: vehicle, launch site, environment choices,
/// flight plan, integrator and output settings. SI units and radians throughout; a Simulation
/// builds its models from it. Loaded from TOML by io/mission_loader.hpp or filled in code.

#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mslv/core/interpolation.hpp"
#include "mslv/environment/environment.hpp"
#include "mslv/environment/exponential_atmosphere.hpp"

namespace mslv {

// ---- environment choices ---------------------------------------------------------------
struct Us76AtmosphereConfig {};
struct ExponentialAtmosphereConfig {
  std::vector<ExponentialLayer> layers = ExponentialAtmosphere::paper_layers();
};
struct TableAtmosphereConfig {
  std::string source;  ///< where the rows came from (for messages)
  std::vector<double> alt_m, density_kgpm3, pressure_Pa, temperature_K;
};
using AtmosphereConfig = std::variant<Us76AtmosphereConfig, ExponentialAtmosphereConfig, TableAtmosphereConfig>;

struct Igf1980GravityConfig {};           ///< paper eq. 5: IGF-1980 g0(lat) (R/r)^2
struct PointMassGravityConfig {};         ///< mu / r^2 with the Earth's mu
struct InverseSquareGravityConfig {       ///< g0 (R/r)^2 with a chosen g0 and R
  double g0_mps2 = kG0_mps2;
  double radius_m = kEarthRadius_m;
};
/// Point mass plus zonal harmonics: `j2` (model "j2"), or J2 to J4 (model "zonal", defaults
/// those of WGS-84's EGM96).
struct J2GravityConfig {
  double j2 = kEarthJ2;
  double j3 = 0.0;
  double j4 = 0.0;
};
using GravityConfig = std::variant<Igf1980GravityConfig, PointMassGravityConfig, InverseSquareGravityConfig, J2GravityConfig>;

/// [wind]: how the air moves relative to the Earth (environment/wind.hpp); all empty = calm air.
struct WindConfig {
  std::string source;  ///< the profile's file, if any (for messages)
  /// The steady wind: knots in altitude, speed and the azimuth it blows from; one knot = a
  /// constant wind at every altitude.
  std::vector<double> alt_m, speed_mps, from_azimuth_rad;
  double speed_scale = 1.0;           ///< multiplies the steady speeds (a dispersion)
  double direction_offset_rad = 0.0;  ///< added to the steady directions (a dispersion)
  std::vector<DiscreteGust> gusts;
  std::optional<DrydenTurbulenceSpec> turbulence;
  bool calm() const { return alt_m.empty() && gusts.empty() && !turbulence; }
};

// ---- vehicle -----------------------------------------------------------------------------
struct PaperDragConfig {};
struct ConstantDragConfig { double cd = 0.5; };
struct TableDragConfig {
  std::string source;
  std::variant<Table1D, Table2D> cd;  ///< C_D(M) or C_D(M, alpha [rad])
};
struct AerodynamicsConfig {
  std::variant<PaperDragConfig, ConstantDragConfig, TableDragConfig> drag;
  Table1D lift_slope_per_rad;  ///< dC_L/dalpha against Mach; empty = no lift
  /// C_L(M, alpha >= 0 [rad]), odd in alpha; when given it replaces lift_slope_per_rad.
  Table2D lift_coefficient;
  std::string lift_source;     ///< the CSV lift_coefficient was read from (messages)
  double cd_scale = 1.0;       ///< multiplies C_D, whatever the drag model (a drag dispersion)
};

/// How a body the vehicle drops (spent stage, jettisoned item) flies to the ground: its drag
/// coefficient and reference area. Unset values take defaults (docs/monte-carlo.md, "Drop
/// zones"): a stage its own aerodynamics and reference area, an item C_D = 1 on the reference
/// area of the stage it was dropped from.
struct DropConfig {
  std::optional<double> cd;       ///< constant drag coefficient [-]
  std::optional<double> area_m2;  ///< reference area [m^2]
};

struct StageConfig {
  std::string name;
  double inert_mass_kg = 0.0;
  double propellant_mass_kg = 0.0;
  double isp_vac_s = 0.0;
  Table1D thrust_vac_N;              ///< against burn time [s]; one knot = constant thrust
  std::string thrust_source;         ///< thrust-curve file, if any (for messages)
  /// Thrust dispersions that work for curves too: thrust(t) = thrust_scale / k * curve(t / k)
  /// with k = burn_time_scale, so k stretches the burn and keeps its impulse.
  double thrust_scale = 1.0;
  double burn_time_scale = 1.0;
  double nozzle_exit_area_m2 = 0.0;
  double exit_area_factor = 1.0;     ///< eps_n
  double reference_area_m2 = 0.0;
  AerodynamicsConfig aerodynamics;
  DropConfig drop;                   ///< the spent stage's flight to the ground
};

struct JettisonItemConfig {
  std::string name;
  double mass_kg = 0.0;
  DropConfig drop;
};

struct VehicleConfig {
  std::vector<StageConfig> stages;
  double payload_mass_kg = 0.0;
  std::vector<JettisonItemConfig> jettison_items;
  /// Nose (fairing tip) radius for the stagnation-point heat flux [m]; does not enter the dynamics.
  double nose_radius_m = 0.5;
};

// ---- flight plan ---------------------------------------------------------------------------
/// A condition found by root finding, with its crossing direction.
struct Trigger {
  enum class Kind {
    kDepletion,            ///< propellant of the burning stage exhausted
    kDuration,             ///< value seconds after the phase began
    kTime,                 ///< mission elapsed time reaches value [s]
    kAltitude,             ///< altitude rises through value [m]
    kSpeed,                ///< Earth-relative speed rises through value [m/s]
    kDynamicPressureBelow, ///< q falls through value [Pa]
    kHeatFluxBelow,        ///< free-molecular heat flux rho V^3/2 falls through value [W/m^2]
    kApogee,               ///< gamma falls through zero
    kApogeeAltitude,       ///< osculating apogee altitude rises through value [m] (cut-off)
    kPerigeeAltitude,      ///< osculating perigee altitude rises through value [m] (cut-off)
    kImpact,               ///< altitude falls through value [m]
    kStall,                ///< speed falls through value [m/s] outside the vertical rise
    kMassFraction,         ///< internal: mass fraction rises through value (a steering law's switch)
    kAltitudeCrossing,     ///< internal: altitude crosses value either way (a model's jump)
    kMachCrossing          ///< internal: Mach number crosses value either way (a model's jump)
  };
  Kind kind = Kind::kDepletion;
  double value = 0.0;
};

/// Name of a trigger kind as used in files and event tables.
inline const char* trigger_name(Trigger::Kind k) {
  switch (k) {
    case Trigger::Kind::kDepletion: return "depletion";
    case Trigger::Kind::kDuration: return "duration_s";
    case Trigger::Kind::kTime: return "time_s";
    case Trigger::Kind::kAltitude: return "altitude_m";
    case Trigger::Kind::kSpeed: return "speed_m_s";
    case Trigger::Kind::kDynamicPressureBelow: return "dynamic_pressure_below_Pa";
    case Trigger::Kind::kHeatFluxBelow: return "heat_flux_below_W_m2";
    case Trigger::Kind::kApogee: return "apogee";
    case Trigger::Kind::kApogeeAltitude: return "apogee_altitude_m";
    case Trigger::Kind::kPerigeeAltitude: return "perigee_altitude_m";
    case Trigger::Kind::kImpact: return "impact";
    case Trigger::Kind::kStall: return "stall";
    case Trigger::Kind::kMassFraction: return "mass_fraction";
    case Trigger::Kind::kAltitudeCrossing: return "altitude_crossing";
    case Trigger::Kind::kMachCrossing: return "mach_crossing";
  }
  return "?";
}

struct VerticalRiseConfig {};
struct GravityTurnConfig {};
struct GammaProgramConfig {
  double mu1 = 0.0, mu2 = 1.0;
  std::optional<double> gamma_start_rad;  ///< default: gamma at the start of the phase
  double gamma_end_rad = 0.0;
  double alpha_max_rad = 0.0;             ///< 0 = unlimited
  double tracking_time_s = 2.0;
};
struct AlphaProgramConfig {
  double alpha_m_rad = 0.0, a_ps = 0.1;
  std::optional<double> t1_s;             ///< default: start of the phase
};
struct AttitudeTableConfig {
  Table1D pitch_rad;                      ///< against mission time [s]
  Table1D yaw_rad;                        ///< empty: stay in the velocity plane
};
/// Linear (b = 0) or bilinear tangent: tan(pitch) = (tan(pitch_start) + a tau) / (1 + b tau),
/// tau the time since the phase began; the thrust axis in the vertical plane of the velocity.
struct LinearTangentConfig {
  double pitch_start_rad = 0.0;
  double a_per_s = 0.0;
  double b_per_s = 0.0;
};
struct ExternalSteeringConfig {};         ///< the callback given to Simulation
struct SampledSteeringConfig {};          ///< the command the host sets with Simulation::set_command
using SteeringConfig = std::variant<VerticalRiseConfig, GravityTurnConfig, GammaProgramConfig,
                                    AlphaProgramConfig, AttitudeTableConfig, ExternalSteeringConfig,
                                    LinearTangentConfig, SampledSteeringConfig>;

struct PhaseConfig {
  std::string name;
  bool thrust = false;                    ///< the current stage's engine burns (else coast)
  SteeringConfig steering = GravityTurnConfig{};
  double pitch_kick_rad = 0.0;            ///< gamma decrement applied as the phase begins
  std::vector<Trigger> end;               ///< first to fire ends the phase (+ depletion if thrust)
  bool separate = false;                  ///< drop the current stage when the phase ends
  std::vector<std::string> jettison;      ///< items dropped when the phase ends
  bool terminate = false;                 ///< the flight ends with this phase (later phases unused)
  /// Thrust acceleration limit T/m <= max_thrust_accel_g g0, met by throttling [g0]; 0 = none.
  double max_thrust_accel_g = 0.0;
  /// Throttle schedule against time since the phase began [s] -> [0, 1] (empty: full thrust).
  std::optional<Table1D> throttle_curve;
  std::string throttle_source;            ///< where throttle_curve was read (messages, save_mission)
};

struct JettisonEventConfig {
  std::string item;
  Trigger when;
};

struct FlightPlan {
  std::vector<PhaseConfig> phases;
  std::vector<JettisonEventConfig> jettison_events;  ///< armed in every phase until they fire
  double max_time_s = 10000.0;
  double impact_altitude_m = 0.0;
  double min_perigee_altitude_m = 100e3;  ///< an orbit counts as reached above this perigee
};

// ---- numerics and output -----------------------------------------------------------------
struct IntegratorSettings {
  enum class Method { kAdams, kBdf };
  /// Equations of motion integrated: flight-path (spherical, DESIGN 4.2) or inertial Cartesian
  /// (4.3). Outputs are the same columns either way.
  enum class Formulation { kFlightPath, kInertial };
  /// Which code integrates an Adams run without sensitivities: mslv's own Adams method
  /// (src/adams_integrator.cpp: CVODE's algorithm step for step, without its generic-vector
  /// machinery) or SUNDIALS CVODES. BDF and sensitivity runs always use CVODES.
  enum class Engine { kMslv, kCvode };
  Method method = Method::kAdams;
  Engine engine = Engine::kMslv;
  Formulation formulation = Formulation::kFlightPath;
  double rtol = 1e-10;          ///< chosen from the convergence study in docs/validation.md
  double atol_scale = 1.0;      ///< atol_i = rtol * atol_scale * typical size of component i
  double max_step_s = 0.0;      ///< 0 = unlimited
  long max_steps = 100000;      ///< for the whole run
  int max_order = 0;            ///< 0 = CVODE's default (12 for Adams, 5 for BDF)
  /// Whether the auxiliary integrals (downrange, losses, ideal and frame delta-v) take part in
  /// the error test. On by default. Off, they are treated as the quadratures they are (nothing
  /// depends on them) and follow the steps the flight state needs: 18 % fewer steps on the
  /// default mission, but a larger error at a given rtol (docs/theory.md 13.1).
  bool integrals_in_error_test = true;
  /// Relative tolerance of the dropped bodies' flights to the ground (output.drop_impacts):
  /// 1e-8 puts the impact points within centimetres of an independent 1e-12 integration with
  /// 62 % of the steps 1e-10 takes (docs/monte-carlo.md).
  double drop_rtol = 1e-8;
};

struct OutputSettings {
  double dt_s = 1.0;            ///< fixed output grid spacing
  /// Keep the trajectory rows. Off: only the events and the summary (for sweeps and campaigns);
  /// the grid is still sampled for the summary's row-sampled maxima, so the summary is the same.
  bool record_trajectory = true;
  /// Trajectory columns to record (names of docs/outputs.md, kept in the standard order); empty
  /// = all. Columns not recorded are not computed (the pitch rate costs two model evaluations).
  std::vector<std::string> columns;
  /// Fly every dropped body (spent stages, jettisoned items) ballistically to the ground after
  /// the flight and report where it came down (Summary::drops, the event table).
  bool drop_impacts = true;
  /// Locate the maxima of dynamic pressure and heat flux inside every integrator step (root of
  /// their rates). Off: those two maxima are only sampled at output rows and events, which
  /// saves about a quarter of a run's cost (the dropped bodies' falls run so).
  bool step_maxima = true;
};

/// Where and how the flight starts. The default is at rest on the pad, pointing up; a non-zero
/// initial speed starts the flight in the air (an upper stage, a coast arc, a test case).
struct LaunchSite {
  double latitude_rad = 0.0, longitude_rad = 0.0;
  double altitude_m = 0.0;
  double azimuth_rad = 0.5 * kPi;        ///< initial heading chi, from north towards east
  double speed_mps = 0.0;                ///< initial Earth-relative speed V
  double flight_path_angle_rad = 0.5 * kPi;  ///< initial gamma (must be 90 deg when speed is 0)
  /// Lift-off time, ISO 8601 with a time zone ("2026-12-17T09:30:00Z"); empty = none. Orients the
  /// inertial frame (environment/earth_orientation.hpp): RAAN of date and the node's local time.
  std::string epoch_utc;
};

// ---- design problems (targeting and optimisation, docs/targeting.md) ---------------------------
/// A mission field an iteration may move (key path, bounds in the path's unit).
struct FreeParameterConfig {
  std::string path;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};
/// output == value (within tolerance; 0 = the output's default tolerance).
struct OutputConditionConfig {
  std::string output;  ///< an end-of-flight output name (analysis/sensitivity.hpp)
  double value = 0.0;
  double tolerance = 0.0;
};
/// lower <= output <= upper.
struct OutputBoundConfig {
  std::string output;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};
/// [target]: reach the conditions by moving the free parameters.
struct TargetConfig {
  std::vector<FreeParameterConfig> free;
  std::vector<OutputConditionConfig> conditions;
  int max_iterations = 30;
};
/// [optimise]: maximise or minimise an objective (a key path or an output) subject to
/// conditions and bounds.
struct OptimiseConfig {
  std::string objective;
  bool maximise = true;
  std::vector<FreeParameterConfig> free;
  std::vector<OutputConditionConfig> conditions;
  std::vector<OutputBoundConfig> constraints;
  std::string method = "slsqp";   ///< "slsqp" (exact gradients) or "differential_evolution"
  int max_iterations = 100;
};

// ---- dispersions (Monte Carlo campaigns, docs/monte-carlo.md) ------------------------------
/// [[dispersion]]: how the field at `path` varies from run to run. A draw x changes the nominal
/// value v0 of the field (in the path's unit) to v0 + x (additive), v0 (1 + x) (multiplicative:
/// x is a fraction) or x (absolute). A path may hold `[*]` for "every index" (expanded by the
/// sampler, campaign/dispersion.hpp).
struct DispersionConfig {
  enum class Distribution { kNormal, kUniform, kChoice };
  enum class Mode { kAdditive, kMultiplicative, kAbsolute };
  std::string path;
  Distribution distribution = Distribution::kNormal;
  Mode mode = Mode::kAdditive;
  double mean = 0.0;   ///< normal: mean of x
  double sigma = 0.0;  ///< normal: standard deviation of x (> 0)
  /// normal: x stays within mean +- truncation_sigma sigma (a draw beyond is redrawn); inf = none.
  double truncation_sigma = std::numeric_limits<double>::infinity();
  double lower = 0.0, upper = 0.0;  ///< uniform: x in (lower, upper)
  std::vector<double> values;       ///< choice: x is one of these
  std::vector<double> weights;      ///< choice: relative probabilities (empty: equal)
};
/// [[correlation]]: correlation coefficient of two normal dispersions (by their paths).
struct CorrelationConfig {
  std::string first, second;
  double coefficient = 0.0;  ///< in (-1, 1)
};

struct Mission {
  std::string name = "mission";
  std::string source_file;      ///< file it was loaded from, empty if built in code
  std::vector<std::string> input_files;  ///< files the loader read (mission file, then tables): never overwritten
  EarthConstants earth;
  LaunchSite launch;
  AtmosphereConfig atmosphere = Us76AtmosphereConfig{};
  GravityConfig gravity = J2GravityConfig{};  // IGF-1980 is normal gravity: it double-counts the centrifugal term on a rotating Earth
  WindConfig wind;
  VehicleConfig vehicle;
  FlightPlan flight;
  IntegratorSettings integrator;
  OutputSettings output;
  std::optional<TargetConfig> target;       ///< [target] of the file, if any
  std::optional<OptimiseConfig> optimise;   ///< [optimise] of the file, if any
  /// [[dispersion]] and [[correlation]] of the file: what a campaign varies (a plain run ignores them).
  std::vector<DispersionConfig> dispersions;
  std::vector<CorrelationConfig> correlations;
};

/// Checks a mission built in code or loaded from a file. Throws ConfigError whose key() is
/// the mission-file key path of the bad value (e.g. "vehicle.stage[2].isp_vac_s").
void validate(const Mission& mission);

}  // namespace mslv
