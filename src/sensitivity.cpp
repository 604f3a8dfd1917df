// End-of-flight outputs and their sensitivities.
#include "mslv/analysis/sensitivity.hpp"

#include "mslv/core/errors.hpp"
#include "mslv/simulation/model_factory.hpp"
#include "suggestion.hpp"

namespace mslv {

const char* flight_output_name(FlightOutput o) {
  switch (o) {
    case FlightOutput::kTimeFinal: return "t_final_s";
    case FlightOutput::kAltitude: return "alt_m";
    case FlightOutput::kSpeed: return "speed_m_s";
    case FlightOutput::kInertialSpeed: return "inertial_speed_m_s";
    case FlightOutput::kGamma: return "gamma_deg";
    case FlightOutput::kMass: return "mass_kg";
    case FlightOutput::kPerigeeAltitude: return "perigee_alt_m";
    case FlightOutput::kApogeeAltitude: return "apogee_alt_m";
    case FlightOutput::kSemiMajorAxis: return "semi_major_axis_m";
    case FlightOutput::kEccentricity: return "eccentricity";
    case FlightOutput::kInclination: return "inclination_deg";
    case FlightOutput::kMaxQ: return "max_q_Pa";
    case FlightOutput::kMinJettisonAltitude: return "min_jettison_alt_m";
    case FlightOutput::kMaxAxialLoad: return "max_axial_accel_g";
    case FlightOutput::kMaxAlpha: return "max_alpha_deg";
    case FlightOutput::kMaxQAlpha: return "max_q_alpha_Pa_deg";
    case FlightOutput::kCount: break;
  }
  return "?";
}

FlightOutput flight_output_from_name(const std::string& name, const std::string& key) {
  std::vector<std::string> names;
  for (int i = 0; i < kFlightOutputCount; ++i) {
    names.push_back(flight_output_name(static_cast<FlightOutput>(i)));
    if (names.back() == name) return static_cast<FlightOutput>(i);
  }
  std::string all;
  for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
  throw ConfigError("unknown output '" + name + "'" + detail::suggest(name, names) + " (outputs: " + all + ")", "", key);
}

SensitivityReport flight_report(const Simulation& sim) {
  const Mission& m = sim.mission();
  const double mu = keplerian_mu(m), radius = m.earth.radius_m, omega = m.earth.rotation_radps;
  const double flattening = m.earth.flattening;
  const Summary s = sim.summary();
  SensitivityReport r;
  r.status = s.status;
  r.message = s.message;
  r.cpu_time_s = s.cpu_time_s;
  const StateVector& x = sim.state();
  const auto values = flight_outputs(sim.time_s(), x.data(), s.max_q_Pa.value, s.min_jettison_alt_m,
                                     s.max_axial_accel_g.value, s.max_alpha_rad.value, s.max_q_alpha_Pa_rad.value, mu,
                                     radius, flattening, omega);
  r.values = Eigen::Map<const Eigen::VectorXd>(values.data(), kFlightOutputCount);
  FlightSensitivities fs;
  try {
    fs = sim.sensitivities();
  } catch (const ConfigError&) {
    return r;  // a plain run: values only
  }
  const auto np = static_cast<Eigen::Index>(fs.parameters.size());
  r.parameters = fs.parameters;
  r.final_state = fs.final_state;
  std::array<AutoDiff, kStateSize> xa;
  for (std::size_t i = 0; i < kStateSize; ++i)
    xa[i] = AutoDiff(x[i], derivative_from(fs.final_state.row(static_cast<Eigen::Index>(i)).transpose()));
  const AutoDiff t(sim.time_s(), derivative_from(fs.final_time_s.transpose()));
  const AutoDiff q(s.max_q_Pa.value, derivative_from(fs.max_q_Pa.transpose()));
  const AutoDiff jet(s.min_jettison_alt_m, derivative_from(fs.min_jettison_alt_m.transpose()));
  const AutoDiff g(s.max_axial_accel_g.value, derivative_from(fs.max_axial_accel_g.transpose()));
  const AutoDiff al(s.max_alpha_rad.value, derivative_from(fs.max_alpha_rad.transpose()));
  const AutoDiff qa(s.max_q_alpha_Pa_rad.value, derivative_from(fs.max_q_alpha_Pa_rad.transpose()));
  const auto outs = flight_outputs(t, xa.data(), q, jet, g, al, qa, mu, radius, flattening, omega);
  r.jacobian.resize(kFlightOutputCount, np);
  for (int i = 0; i < kFlightOutputCount; ++i)
    for (Eigen::Index j = 0; j < np; ++j) r.jacobian(i, j) = derivative_of(outs[static_cast<std::size_t>(i)], static_cast<int>(j));
  return r;
}

SensitivityReport compute_sensitivities(const Mission& mission, const std::vector<std::string>& parameters) {
  Mission m = mission;
  m.output.drop_impacts = false;  // none of the outputs depends on where the stages fall
  Simulation sim(std::move(m), parameters);
  sim.run();
  return flight_report(sim);
}

}  // namespace mslv
