// Mission configuration -> model objects.
#include "mslv/simulation/model_factory.hpp"

#include <type_traits>

#include "mslv/environment/exponential_atmosphere.hpp"
#include "mslv/environment/igf1980_gravity.hpp"
#include "mslv/environment/j2_gravity.hpp"
#include "mslv/environment/point_mass_gravity.hpp"
#include "mslv/environment/table_atmosphere.hpp"
#include "mslv/environment/us76_atmosphere.hpp"
#include "mslv/guidance/alpha_program.hpp"
#include "mslv/guidance/attitude_table.hpp"
#include "mslv/guidance/gamma_program.hpp"
#include "mslv/guidance/gravity_turn.hpp"
#include "mslv/guidance/linear_tangent.hpp"
#include "mslv/guidance/vertical_rise.hpp"
#include "mslv/vehicle/constant_aerodynamics.hpp"
#include "mslv/vehicle/paper_drag_correlation.hpp"
#include "mslv/vehicle/table_aerodynamics.hpp"

namespace mslv {
namespace {
template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

std::shared_ptr<const Atmosphere> make_atmosphere(const AtmosphereConfig& config) {
  return std::visit(Overloaded{
      [](const Us76AtmosphereConfig&) -> std::shared_ptr<const Atmosphere> {
        return std::make_shared<Us76Atmosphere>();
      },
      [](const ExponentialAtmosphereConfig& c) -> std::shared_ptr<const Atmosphere> {
        return std::make_shared<ExponentialAtmosphere>(c.layers);
      },
      [](const TableAtmosphereConfig& c) -> std::shared_ptr<const Atmosphere> {
        return std::make_shared<TableAtmosphere>(c.alt_m, c.density_kgpm3, c.pressure_Pa, c.temperature_K,
                                                 c.source.empty() ? "atmosphere table" : c.source);
      }}, config);
}

std::shared_ptr<const Gravity> make_gravity(const GravityConfig& config, const EarthConstants& earth) {
  return std::visit(Overloaded{
      [&](const Igf1980GravityConfig&) -> std::shared_ptr<const Gravity> {
        return std::make_shared<Igf1980Gravity>(earth.radius_m);
      },
      [&](const PointMassGravityConfig&) -> std::shared_ptr<const Gravity> {
        return std::make_shared<PointMassGravity>(earth.mu_m3ps2);
      },
      [&](const InverseSquareGravityConfig& c) -> std::shared_ptr<const Gravity> {
        return std::make_shared<PointMassGravity>(PointMassGravity::from_surface(c.g0_mps2, c.radius_m));
      },
      [&](const J2GravityConfig& c) -> std::shared_ptr<const Gravity> {
        return std::make_shared<J2Gravity>(earth.mu_m3ps2, earth.radius_m, c.j2, c.j3, c.j4);
      }}, config);
}

std::shared_ptr<const Wind> make_wind(const WindConfig& config) {
  if (config.calm()) return nullptr;
  std::vector<double> north, east;
  for (std::size_t i = 0; i < config.alt_m.size(); ++i) {
    const WindSample w =
        wind_from(config.speed_scale * config.speed_mps[i], config.from_azimuth_rad[i] + config.direction_offset_rad);
    north.push_back(w.north_mps);
    east.push_back(w.east_mps);
  }
  Table1D north_table, east_table;
  if (!north.empty()) {
    north_table = Table1D(config.alt_m, north, "wind profile");
    east_table = Table1D(config.alt_m, east, "wind profile");
  }
  std::shared_ptr<const DrydenTurbulence> turbulence;
  if (config.turbulence) turbulence = std::make_shared<DrydenTurbulence>(*config.turbulence);
  return std::make_shared<Wind>(std::move(north_table), std::move(east_table), config.gusts, std::move(turbulence));
}

Environment make_environment(const Mission& mission) {
  return {mission.earth, make_atmosphere(mission.atmosphere), make_gravity(mission.gravity, mission.earth),
          make_wind(mission.wind)};
}

double keplerian_mu(const Mission& mission) {
  if (const auto* g = std::get_if<InverseSquareGravityConfig>(&mission.gravity))
    return g->g0_mps2 * g->radius_m * g->radius_m;
  return mission.earth.mu_m3ps2;
}

std::shared_ptr<const Aerodynamics> make_aerodynamics(const AerodynamicsConfig& config) {
  const Lift lift = config.lift_coefficient.empty() ? Lift(config.lift_slope_per_rad) : Lift(config.lift_coefficient);
  return std::visit(Overloaded{
      [&](const PaperDragConfig&) -> std::shared_ptr<const Aerodynamics> {
        return std::make_shared<PaperDragCorrelation>(lift);
      },
      [&](const ConstantDragConfig& c) -> std::shared_ptr<const Aerodynamics> {
        return std::make_shared<ConstantAerodynamics>(c.cd, lift);
      },
      [&](const TableDragConfig& c) -> std::shared_ptr<const Aerodynamics> {
        return std::visit([&](const auto& table) -> std::shared_ptr<const Aerodynamics> {
          return std::make_shared<TableAerodynamics>(table, lift);
        }, c.cd);
      }}, config.drag);
}

namespace {

/// A configuration number as the scalar T: itself for double, seeded for AutoDiff.
struct PlainNumbers {
  double operator()(const double& field) const { return field; }
};

template <class T, class Numbers>
VehicleT<T> build_vehicle(const VehicleConfig& config, const Numbers& number) {
  VehicleT<T> v;
  v.payload_mass_kg = number(config.payload_mass_kg);
  for (const auto& s : config.stages) {
    StageT<T> st;
    st.name = s.name;
    st.inert_mass_kg = number(s.inert_mass_kg);
    st.propellant_mass_kg = number(s.propellant_mass_kg);
    st.reference_area_m2 = number(s.reference_area_m2);
    st.engine.isp_vac_s = number(s.isp_vac_s);
    st.engine.nozzle_exit_area_m2 = number(s.nozzle_exit_area_m2);
    st.engine.exit_area_factor = number(s.exit_area_factor);
    st.engine.thrust_vac_N = s.thrust_vac_N;
    st.engine.time_scale = number(s.burn_time_scale);
    st.engine.thrust_scale = number(s.thrust_scale) / st.engine.time_scale;  // the impulse stays with burn_time_scale
    if (s.thrust_vac_N.y().size() == 1 && s.thrust_vac_N.y()[0] != 0.0)  // constant thrust: its value may be free
      st.engine.thrust_scale = st.engine.thrust_scale * (number(s.thrust_vac_N.y()[0]) / s.thrust_vac_N.y()[0]);
    st.cd_scale = number(s.aerodynamics.cd_scale);
    st.aerodynamics = make_aerodynamics(s.aerodynamics);
    v.stages.push_back(std::move(st));
  }
  for (const auto& j : config.jettison_items) v.jettison_items.push_back({j.name, number(j.mass_kg)});
  return v;
}

template <class T, class Numbers>
std::unique_ptr<SteeringT<T>> build_steering(const SteeringConfig& config, const SteeringStartT<T>& start,
                                             const Numbers& number) {
  return std::visit(Overloaded{
      [](const VerticalRiseConfig&) -> std::unique_ptr<SteeringT<T>> { return std::make_unique<VerticalRiseT<T>>(); },
      [](const GravityTurnConfig&) -> std::unique_ptr<SteeringT<T>> { return std::make_unique<GravityTurnT<T>>(); },
      [&](const GammaProgramConfig& c) -> std::unique_ptr<SteeringT<T>> {
        typename GammaProgramT<T>::Parameters p;
        p.mu1 = number(c.mu1);
        p.mu2 = number(c.mu2);
        p.gamma_start_rad = c.gamma_start_rad ? T(number(*c.gamma_start_rad)) : start.gamma_rad;
        p.gamma_end_rad = number(c.gamma_end_rad);
        p.alpha_max_rad = number(c.alpha_max_rad);
        p.tracking_time_s = number(c.tracking_time_s);
        p.branch = start.branch;
        return std::make_unique<GammaProgramT<T>>(p);
      },
      [&](const AlphaProgramConfig& c) -> std::unique_ptr<SteeringT<T>> {
        return std::make_unique<AlphaProgramT<T>>(number(c.alpha_m_rad), number(c.a_ps),
                                                  c.t1_s ? T(number(*c.t1_s)) : start.t_s);
      },
      [&](const LinearTangentConfig& c) -> std::unique_ptr<SteeringT<T>> {
        return std::make_unique<LinearTangentT<T>>(start.t_s, number(c.pitch_start_rad), number(c.a_per_s),
                                                   number(c.b_per_s));
      },
      [](const AttitudeTableConfig& c) -> std::unique_ptr<SteeringT<T>> {
        return std::make_unique<AttitudeTableT<T>>(c.pitch_rad, c.yaw_rad);
      },
      [&](const SampledSteeringConfig&) -> std::unique_ptr<SteeringT<T>> {
        if constexpr (std::is_same_v<T, double>) {
          return std::make_unique<SampledSteering>(start.sampled);
        } else {
          throw ConfigError("sensitivities are not available through a 'sampled' steering law (the host's "
                            "commands cannot be differentiated)");
        }
      },
      [&](const ExternalSteeringConfig&) -> std::unique_ptr<SteeringT<T>> {
        if constexpr (std::is_same_v<T, double>) {
          if (!start.external || !*start.external)
            throw ConfigError("steering law 'external' needs a callback given to the Simulation");
          return std::make_unique<ExternalSteering>(*start.external);
        } else {
          throw ConfigError("sensitivities are not available through an 'external' steering law (a host "
                            "callback cannot be differentiated)");
        }
      }}, config);
}

}  // namespace

Vehicle make_vehicle(const VehicleConfig& config) { return build_vehicle<double>(config, PlainNumbers{}); }
VehicleT<AutoDiff> make_vehicle(const VehicleConfig& config, const ParameterSeeds& seeds) {
  return build_vehicle<AutoDiff>(config, seeds);
}

std::unique_ptr<Steering> make_steering(const SteeringConfig& config, const SteeringStart& start) {
  return build_steering<double>(config, start, PlainNumbers{});
}
std::unique_ptr<SteeringT<AutoDiff>> make_steering(const SteeringConfig& config, const SteeringStartT<AutoDiff>& start,
                                                   const ParameterSeeds& seeds) {
  return build_steering<AutoDiff>(config, start, seeds);
}

}  // namespace mslv
