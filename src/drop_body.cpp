// Dropped bodies flown to the ground (include/mslv/simulation/drop_body.hpp).
#include "mslv/simulation/drop_body.hpp"

#include <cmath>
#include <limits>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/simulation/simulation.hpp"

namespace mslv {
namespace {

double wrap_pi(double a) { return std::remainder(a, 2.0 * kPi); }  // (-pi, pi]

}  // namespace

Mission drop_mission(const Mission& parent, const DroppedBody& body) {
  Mission c;
  c.name = parent.name + ": " + body.name;
  c.earth = parent.earth;
  c.atmosphere = parent.atmosphere;
  c.gravity = parent.gravity;
  c.wind = parent.wind;  // a body falls through the same air
  // The launch site is geodetic on an ellipsoid: the body's geocentric position converted.
  const GeodeticPointT<double> at = geodetic_from_geocentric(body.x[kRadius], body.x[kLatitude], parent.earth.radius_m,
                                                            parent.earth.flattening);
  c.launch.latitude_rad = at.lat_rad;
  c.launch.longitude_rad = wrap_pi(body.x[kLongitude]);
  c.launch.altitude_m = at.alt_m;
  c.launch.azimuth_rad = wrap_pi(body.x[kHeading]);
  c.launch.speed_mps = body.x[kSpeed];
  c.launch.flight_path_angle_rad = body.x[kFlightPathAngle];

  StageConfig s;
  s.name = body.name;
  s.inert_mass_kg = body.mass_kg;
  s.propellant_mass_kg = 0.0;
  s.reference_area_m2 = body.area_m2;
  s.aerodynamics = body.aerodynamics;
  s.aerodynamics.lift_slope_per_rad = Table1D();  // no lift: a tumbling body
  s.aerodynamics.lift_coefficient = Table2D();
  c.vehicle.stages.push_back(s);

  PhaseConfig fall;
  fall.name = "fall";
  fall.thrust = false;
  fall.steering = GravityTurnConfig{};
  fall.end.push_back(Trigger{Trigger::Kind::kImpact, 0.0});
  c.flight.phases.push_back(fall);
  c.flight.max_time_s = kDropMaxFlightTime_s;
  c.flight.impact_altitude_m = -1e3;  // the phase end at 0 m comes first
  c.flight.min_perigee_altitude_m = -1e300;  // any ending at the ground is the plan completed

  c.integrator = parent.integrator;
  c.integrator.formulation = IntegratorSettings::Formulation::kInertial;
  c.integrator.rtol = parent.integrator.drop_rtol;
  c.output.record_trajectory = false;
  c.output.dt_s = 60.0;  // rows are not kept; the grid only samples maxima nobody reads
  c.output.drop_impacts = false;
  c.output.step_maxima = false;  // nobody reads a fall's max q
  return c;
}

DropImpact fly_drop_body(const Mission& parent, const DroppedBody& body) {
  DropImpact d;
  d.name = body.name;
  d.kind = body.kind;
  d.separation_t_s = body.t_s;
  d.separation_alt_m = parent.earth.altitude_m(body.x[kRadius], body.x[kLatitude]);
  d.separation_lat_rad =
      geodetic_from_geocentric(body.x[kRadius], body.x[kLatitude], parent.earth.radius_m, parent.earth.flattening).lat_rad;
  d.separation_lon_rad = body.x[kLongitude];
  d.separation_speed_mps = body.x[kSpeed];
  d.separation_gamma_rad = body.x[kFlightPathAngle];
  d.separation_chi_rad = body.x[kHeading];
  d.mass_kg = body.mass_kg;
  d.area_m2 = body.area_m2;
  d.cd = body.cd;
  try {
    Simulation sim(drop_mission(parent, body));
    const Status st = sim.run();
    const Summary s = sim.summary();
    if (st == Status::kOrbit || st == Status::kSuborbital) {  // the fall's end: altitude 0
      d.impacted = true;
      d.t_s = body.t_s + s.t_final_s;
      d.lat_rad = s.lat_rad;
      d.lon_rad = s.lon_rad;
      d.speed_mps = s.speed_mps;
      d.gamma_rad = s.gamma_rad;
      const double lat0 = parent.launch.latitude_rad, lon0 = parent.launch.longitude_rad;
      const double h = std::pow(std::sin(0.5 * (s.lat_rad - lat0)), 2) +
                       std::cos(lat0) * std::cos(s.lat_rad) * std::pow(std::sin(0.5 * (s.lon_rad - lon0)), 2);
      d.range_m = 2.0 * parent.earth.radius_m * std::asin(std::min(1.0, std::sqrt(h)));
    } else if (st == Status::kTimeLimit) {
      d.message = "still flying " + std::to_string(static_cast<int>(kDropMaxFlightTime_s / 3600)) +
                  " h after separation" +
                  (std::isfinite(s.perigee_alt_m) && s.perigee_alt_m > 0.0
                       ? " (in orbit: perigee " + std::to_string(static_cast<long>(s.perigee_alt_m / 1e3)) + " km)"
                       : std::string());
    } else {
      d.message = std::string("fall ended as ") + status_name(st) + ": " + s.message;
    }
  } catch (const std::exception& e) {  // never out of the parent's run: the body is reported
    d.message = std::string("could not be flown: ") + e.what();
  }
  return d;
}

}  // namespace mslv
