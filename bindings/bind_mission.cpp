// Mission configuration (include/mslv/simulation/mission.hpp) as editable Python objects.
// Attributes of nested structs and list elements are returned by reference into the owning
// Mission, so `mission.vehicle.stages[0].isp_vac_s = 285.0` edits the mission; lifetime.hpp keeps
// those references valid through every change of the mission's shape. SI units; angles are
// radians in the C++ members (`*_rad`), with `*_deg` properties beside them where the mission
// file uses degrees.
#include <optional>
#include <sstream>
#include <variant>

#include "bindings.hpp"
#include "mslv/io/mission_archive.hpp"
#include "lifetime.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/environment/earth_orientation.hpp"

namespace mslv_py {
namespace {

using namespace mslv;

std::string trigger_repr(const Trigger& t) {
  std::ostringstream os;
  os << "Trigger('" << trigger_name(t.kind) << "', " << t.value << ")";
  return os.str();
}

Trigger::Kind trigger_kind_from_name(const std::string& name) {
  for (int k = 0; k <= static_cast<int>(Trigger::Kind::kStall); ++k) {
    const auto kind = static_cast<Trigger::Kind>(k);
    if (name == trigger_name(kind)) return kind;
  }
  std::string known;
  for (int k = 0; k <= static_cast<int>(Trigger::Kind::kStall); ++k)
    known += (known.empty() ? "" : ", ") + std::string(trigger_name(static_cast<Trigger::Kind>(k)));
  throw ConfigError("unknown trigger '" + name + "' (allowed: " + known + ")");
}

}  // namespace

namespace {

/// drop_cd / drop_area_m2 of a stage or an item: None = the default.
template <class C>
void def_drop(py::class_<C>& c, const char* body, const char* cd_default, const char* area_default) {
  c.def_property(
       "drop_cd", [](const C& x) { return x.drop.cd; }, [](C& x, std::optional<double> v) { x.drop.cd = v; },
       (std::string("Drag coefficient of ") + body + " falling to the ground [-]; None: " + cd_default + ".").c_str())
      .def_property(
          "drop_area_m2", [](const C& x) { return x.drop.area_m2; },
          [](C& x, std::optional<double> v) { x.drop.area_m2 = v; },
          (std::string("Reference area of ") + body + " falling [m^2]; None: " + area_default + ".").c_str());
}

}  // namespace

void bind_mission(py::module_& m) {
  // ---- tables ------------------------------------------------------------------------------
  py::class_<Table1D> t1(m, "Table1D", "y(x) by linear interpolation, held constant beyond the end knots.");
  t1.def(py::init<>())
      .def(py::init<std::vector<double>, std::vector<double>, const std::string&>(), py::arg("x"), py::arg("y"),
           py::arg("what") = "table",
           "Knots `x` (strictly increasing) and values `y` (same length). Raises ConfigError naming `what`.")
      .def_static("constant", [](double v) { return Table1D({0.0}, {v}); }, py::arg("value"),
                  "A one-knot table: the same value everywhere.")
      .def_property_readonly("x", &Table1D::x, "Knots (a copy).")
      .def_property_readonly("y", &Table1D::y, "Values (a copy).")
      .def("empty", &Table1D::empty, "True for a table with no knots (the default).")
      .def("__len__", [](const Table1D& t) { return t.x().size(); })
      .def("__call__", [](const Table1D& t, double x) { return t(x); }, py::arg("x"), "Interpolated value.")
      .def("__repr__", [](const Table1D& t) {
        std::ostringstream os;
        os << "Table1D(" << t.x().size() << " knots";
        if (t.x().size() == 1) os << ", value " << t.y().front();
        os << ")";
        return os.str();
      });
  py::class_<Table2D>(m, "Table2D", "z(x, y) by bilinear interpolation on a grid, clamped outside it.")
      .def(py::init<>())
      .def(py::init<std::vector<double>, std::vector<double>, std::vector<double>, const std::string&>(),
           py::arg("x"), py::arg("y"), py::arg("z"), py::arg("what") = "table",
           "Grid knots `x`, `y` and row-major values z[i * len(y) + j] = z(x_i, y_j).")
      .def("__call__", [](const Table2D& t, double x, double y) { return t(x, y); }, py::arg("x"), py::arg("y"));

  // ---- Earth and launch site -----------------------------------------------------------------
  py::class_<EarthConstants> earth(m, "EarthConstants", "Rotating Earth, a sphere or an ellipsoid (file table [earth]).");
  def_kwargs_init(earth);
  earth.def_readwrite("radius_m", &EarthConstants::radius_m, "Radius of the sphere, or equatorial radius of the ellipsoid [m].")
      .def_readwrite("flattening", &EarthConstants::flattening,
                     "Flattening f of the ellipsoid [-]: 0 = sphere, 1/298.257223563 = WGS-84 (shape = \"wgs84\").")
      .def_readwrite("mu_m3ps2", &EarthConstants::mu_m3ps2, "Gravitational parameter [m^3/s^2].")
      .def_readwrite("rotation_radps", &EarthConstants::rotation_radps, "Rotation rate [rad/s]; 0 = non-rotating.")
      .def_readwrite("g0_mps2", &EarthConstants::g0_mps2, "Standard gravity converting Isp to exhaust speed [m/s^2].");

  py::class_<LaunchSite> launch(m, "LaunchSite", "Where and how the flight starts (file table [launch]).");
  def_kwargs_init(launch);
  launch.def_readwrite("latitude_rad", &LaunchSite::latitude_rad, "Latitude of the pad [rad]: geocentric on a sphere, geodetic on WGS-84.")
      .def_readwrite("longitude_rad", &LaunchSite::longitude_rad, "Longitude of the pad, positive east [rad].")
      .def_readwrite("altitude_m", &LaunchSite::altitude_m, "Pad altitude above the sphere, or the ellipsoid [m].")
      .def_readwrite("azimuth_rad", &LaunchSite::azimuth_rad, "Launch heading from north towards east [rad].")
      .def_readwrite("speed_mps", &LaunchSite::speed_mps, "Initial Earth-relative speed [m/s] (0: on the pad).")
      .def_readwrite("flight_path_angle_rad", &LaunchSite::flight_path_angle_rad,
                     "Initial flight-path angle [rad] (pi/2 when the speed is 0).")
      .def_property(
          "epoch_utc", [](const LaunchSite& l) { return l.epoch_utc; },
          [](LaunchSite& l, const std::string& text) {
            std::string why;
            if (!text.empty() && !parse_utc_julian_date(text, why))
              throw py::value_error("launch.epoch_utc: invalid launch epoch \"" + text + "\": " + why);
            l.epoch_utc = text;
          },
          "Lift-off time, ISO 8601 with a time zone (\"2026-12-17T09:30:00Z\"); \"\" = none. Gives the summary the "
          "node's right ascension of date and its local time.");
  def_degrees(launch, "latitude_deg", &LaunchSite::latitude_rad, "Latitude of the pad [deg]: geocentric on a sphere, geodetic on WGS-84.");
  def_degrees(launch, "longitude_deg", &LaunchSite::longitude_rad, "Longitude of the pad, positive east [deg].");
  def_degrees(launch, "azimuth_deg", &LaunchSite::azimuth_rad, "Launch heading from north towards east [deg].");
  def_degrees(launch, "flight_path_angle_deg", &LaunchSite::flight_path_angle_rad, "Initial flight-path angle [deg].");

  // ---- environment choices -------------------------------------------------------------------
  py::class_<ExponentialLayer> layer(m, "ExponentialLayer",
                                     "rho = density_kgpm3 * exp(-alt / scale_height_m) above base_alt_m.");
  def_kwargs_init(layer);
  layer.def_readwrite("base_alt_m", &ExponentialLayer::base_alt_m, "Lower edge of the layer [m].")
      .def_readwrite("density_kgpm3", &ExponentialLayer::density_kgpm3, "Density extrapolated to alt = 0 [kg/m^3].")
      .def_readwrite("scale_height_m", &ExponentialLayer::scale_height_m, "Scale height [m].");
  bind_list<ExponentialLayer>(m, "ExponentialLayerList", "ExponentialLayer list (list-like; elements by reference).");

  py::class_<Us76AtmosphereConfig> us76(m, "Us76AtmosphereConfig", "US Standard Atmosphere 1976 (model = \"us76\").");
  def_kwargs_init(us76);
  py::class_<ExponentialAtmosphereConfig> expo(m, "ExponentialAtmosphereConfig",
                                               "Piecewise exponential density (model = \"exponential\").");
  def_kwargs_init(expo);
  def_member(expo, "layers", &ExponentialAtmosphereConfig::layers, "Density layers (ExponentialLayerList).");
  py::class_<TableAtmosphereConfig> tatm(m, "TableAtmosphereConfig", "Tabulated atmosphere (model = \"table\").");
  def_kwargs_init(tatm);
  tatm.def_readwrite("source", &TableAtmosphereConfig::source, "Where the rows came from (for messages).")
      .def_readwrite("alt_m", &TableAtmosphereConfig::alt_m, "Altitudes [m] (assign a whole list).")
      .def_readwrite("density_kgpm3", &TableAtmosphereConfig::density_kgpm3, "Densities [kg/m^3].")
      .def_readwrite("pressure_Pa", &TableAtmosphereConfig::pressure_Pa, "Pressures [Pa].")
      .def_readwrite("temperature_K", &TableAtmosphereConfig::temperature_K, "Temperatures [K].");

  py::class_<Igf1980GravityConfig> igf(m, "Igf1980GravityConfig", "IGF-1980 g0(lat) (R/r)^2, radial (paper eq. 5).");
  def_kwargs_init(igf);
  py::class_<PointMassGravityConfig> pm(m, "PointMassGravityConfig", "mu / r^2.");
  def_kwargs_init(pm);
  py::class_<InverseSquareGravityConfig> isq(m, "InverseSquareGravityConfig", "g0 (R/r)^2 with a chosen g0 and R.");
  def_kwargs_init(isq);
  isq.def_readwrite("g0_mps2", &InverseSquareGravityConfig::g0_mps2, "Surface gravity [m/s^2].")
      .def_readwrite("radius_m", &InverseSquareGravityConfig::radius_m, "Reference radius [m].");
  py::class_<J2GravityConfig> j2(m, "J2GravityConfig", "Point mass plus J2 (radial and northward components).");
  def_kwargs_init(j2);
  j2.def_readwrite("j2", &J2GravityConfig::j2, "Second zonal harmonic [-].")
      .def_readwrite("j3", &J2GravityConfig::j3, "Third zonal harmonic [-] (0 for model \"j2\").")
      .def_readwrite("j4", &J2GravityConfig::j4, "Fourth zonal harmonic [-] (0 for model \"j2\").");

  // ---- wind ----------------------------------------------------------------------------------
  py::class_<DiscreteGust> gust(m, "DiscreteGust",
                                "A 1-cosine gust over an altitude band ([[wind.gust]]): (w_max/2)(1 - cos(2 pi (h - h0)/H)).");
  def_kwargs_init(gust);
  gust.def_readwrite("base_alt_m", &DiscreteGust::base_alt_m, "h0, where the gust starts [m].")
      .def_readwrite("thickness_m", &DiscreteGust::thickness_m, "H, the altitude band it spans [m].")
      .def_readwrite("speed_mps", &DiscreteGust::speed_mps, "w_max, its peak speed at h0 + H/2 [m/s].")
      .def_readwrite("from_azimuth_rad", &DiscreteGust::from_azimuth_rad,
                     "Direction it blows from, from north towards east [rad].");
  def_degrees(gust, "from_azimuth_deg", &DiscreteGust::from_azimuth_rad, "Direction it blows from [deg].");
  py::class_<DrydenTurbulenceSpec> dry(m, "DrydenTurbulenceSpec",
                                       "Frozen Dryden turbulence ([wind.turbulence]): horizontal, a function of altitude.");
  def_kwargs_init(dry);
  dry.def_readwrite("sigma_mps", &DrydenTurbulenceSpec::sigma_mps, "Intensity of each horizontal component [m/s].")
      .def_readwrite("scale_length_m", &DrydenTurbulenceSpec::scale_length_m, "Scale length L [m].")
      .def_readwrite("min_wavelength_m", &DrydenTurbulenceSpec::min_wavelength_m, "Shortest wavelength synthesised [m].")
      .def_readwrite("top_alt_m", &DrydenTurbulenceSpec::top_alt_m, "Altitude above which there is none [m].")
      .def_readwrite("seed", &DrydenTurbulenceSpec::seed, "Random seed of the realisation.")
      .def_readwrite("modes", &DrydenTurbulenceSpec::modes, "Cosines summed per component.");
  py::class_<WindConfig> wind(m, "WindConfig",
                              "[wind]: steady profile, gusts and turbulence; all empty = calm air. Lists and the\n"
                              "turbulence are copies: assign a whole list or object to change them.");
  def_kwargs_init(wind);
  wind.def_readwrite("source", &WindConfig::source, "The profile's file (for messages).")
      .def_readwrite("alt_m", &WindConfig::alt_m, "Steady profile: altitudes [m] (one knot: a constant wind).")
      .def_readwrite("speed_mps", &WindConfig::speed_mps, "Steady profile: speeds [m/s].")
      .def_readwrite("from_azimuth_rad", &WindConfig::from_azimuth_rad,
                     "Steady profile: directions the wind blows from, from north towards east [rad].")
      .def_readwrite("speed_scale", &WindConfig::speed_scale, "Multiplies the steady speeds [-].")
      .def_readwrite("direction_offset_rad", &WindConfig::direction_offset_rad, "Added to the steady directions [rad].")
      .def_readwrite("gusts", &WindConfig::gusts, "DiscreteGust list (a copy).")
      .def_readwrite("turbulence", &WindConfig::turbulence, "DrydenTurbulenceSpec or None (a copy).")
      .def("calm", &WindConfig::calm, "True when no wind is configured.");
  def_degrees(wind, "direction_offset_deg", &WindConfig::direction_offset_rad, "Added to the steady directions [deg].");

  // ---- vehicle -----------------------------------------------------------------------------
  py::class_<PaperDragConfig> pd(m, "PaperDragConfig", "The paper's C_D(M) correlation (drag = \"paper\").");
  def_kwargs_init(pd);
  py::class_<ConstantDragConfig> cd(m, "ConstantDragConfig", "Constant drag coefficient (drag = \"constant\").");
  def_kwargs_init(cd);
  cd.def_readwrite("cd", &ConstantDragConfig::cd, "Drag coefficient [-].");
  py::class_<TableDragConfig> td(m, "TableDragConfig", "C_D(M) (Table1D) or C_D(M, alpha [rad]) (Table2D).");
  def_kwargs_init(td);
  td.def_readwrite("source", &TableDragConfig::source, "Table file (for messages).")
;
  def_value(td, "cd", &TableDragConfig::cd, "Table1D over Mach, or Table2D over (Mach, total alpha [rad]) (a copy).");

  py::class_<AerodynamicsConfig> aero(m, "AerodynamicsConfig", "Aerodynamics of the stack while a stage flies.");
  def_kwargs_init(aero);
  def_variant(aero, "drag", &AerodynamicsConfig::drag,
              "PaperDragConfig, ConstantDragConfig or TableDragConfig (returned by reference: edits stick).");
  def_value(aero, "lift_slope_per_rad", &AerodynamicsConfig::lift_slope_per_rad,
            "dC_L/dalpha against Mach [1/rad] (Table1D, a copy; empty = no lift).");
  aero.def_property(
      "lift_coefficient", [](const AerodynamicsConfig& a) { return a.lift_coefficient; },
      [](AerodynamicsConfig& a, const Table2D& t) {
        a.lift_coefficient = t;
        a.lift_source.clear();
      },
      "C_L over (Mach, alpha >= 0 [rad]), odd in alpha (Table2D, a copy; empty = use lift_slope_per_rad).");
  aero.def_readwrite("cd_scale", &AerodynamicsConfig::cd_scale, "Multiplies C_D, whatever the drag model [-].");

  py::class_<StageConfig> stage(m, "StageConfig", "One stage ([[vehicle.stage]] in a mission file). SI units.");
  def_kwargs_init(stage);
  stage.def_readwrite("name", &StageConfig::name, "Label in events and outputs.")
      .def_readwrite("inert_mass_kg", &StageConfig::inert_mass_kg, "Mass left when the propellant is gone [kg].")
      .def_readwrite("propellant_mass_kg", &StageConfig::propellant_mass_kg, "Usable propellant [kg].")
      .def_readwrite("isp_vac_s", &StageConfig::isp_vac_s, "Vacuum specific impulse [s].")
      .def_property(
          "thrust_vac_N",
          [](const StageConfig& s) -> py::object {
            if (s.thrust_vac_N.x().size() == 1) return py::float_(s.thrust_vac_N.y().front());
            return py::none();
          },
          [](StageConfig& s, std::optional<double> v) {
            if (!v) {  // None: the thrust is the curve's; there must be one
              if (s.thrust_vac_N.x().size() > 1) return;
              throw ConfigError("thrust_vac_N = None: the stage '" + s.name +
                                    "' has no thrust curve to use instead; set thrust_curve = Table1D(times_s, "
                                    "thrust_N) (or thrust_vac_N to a number)",
                                "", "thrust_vac_N");
            }
            s.thrust_vac_N = Table1D({0.0}, {*v}, "thrust_vac_N");
            s.thrust_source.clear();
          },
          "Constant vacuum thrust [N]; None when the stage has a thrust curve (see thrust_curve). Setting\n"
          "None keeps the curve (ConfigError when there is none).")
      .def_readwrite("thrust_source", &StageConfig::thrust_source, "Thrust-curve file, if any (for messages).")
      .def_readwrite("nozzle_exit_area_m2", &StageConfig::nozzle_exit_area_m2, "Nozzle exit area A_e [m^2].")
      .def_readwrite("exit_area_factor", &StageConfig::exit_area_factor,
                     "eps_n, the nozzle-exit-area uncertainty factor [-] (file key nozzle_area_factor).")
      .def_readwrite("nozzle_area_factor", &StageConfig::exit_area_factor, "Same as exit_area_factor (file name).")
      .def_readwrite("reference_area_m2", &StageConfig::reference_area_m2, "Aerodynamic reference area S [m^2].")
      .def_readwrite("thrust_scale", &StageConfig::thrust_scale, "Multiplies the thrust (curve or constant) [-].")
      .def_readwrite("burn_time_scale", &StageConfig::burn_time_scale,
                     "k: thrust(t) = curve(t / k) / k, the burn k times longer at the same impulse [-].")
      .def_property_readonly("mass_kg", [](const StageConfig& s) { return s.inert_mass_kg + s.propellant_mass_kg; },
                             "Inert + propellant mass [kg].");
  def_value(stage, "thrust_curve", &StageConfig::thrust_vac_N,
            "Vacuum thrust [N] against burn time [s] (Table1D, a copy; one knot = constant thrust).");
  def_member(stage, "aerodynamics", &StageConfig::aerodynamics, "AerodynamicsConfig (by reference).");
  def_drop(stage, "the spent stage", "its own aerodynamics", "its reference area");
  bind_list<StageConfig>(m, "StageList", "Stages in burn order (list-like; elements by reference).");

  py::class_<JettisonItemConfig> item(m, "JettisonItemConfig", "An item that can be jettisoned (fairing, interstage).");
  def_kwargs_init(item);
  item.def_readwrite("name", &JettisonItemConfig::name, "Name used by phases and jettison events.")
      .def_readwrite("mass_kg", &JettisonItemConfig::mass_kg, "Mass removed when dropped [kg].");
  def_drop(item, "the item", "1", "the reference area of the stage it is dropped from");
  bind_list<JettisonItemConfig>(m, "JettisonItemList", "JettisonItemConfig list (list-like; elements by reference).");

  py::class_<VehicleConfig> veh(m, "VehicleConfig", "Stages, payload and jettisonable items.");
  def_kwargs_init(veh);
  def_member(veh, "stages", &VehicleConfig::stages, "StageList, burn order (stage 1 first).");
  def_member(veh, "jettison_items", &VehicleConfig::jettison_items, "JettisonItemList.");
  veh.def_readwrite("payload_mass_kg", &VehicleConfig::payload_mass_kg, "Payload above the last stage [kg].")
      .def_readwrite("nose_radius_m", &VehicleConfig::nose_radius_m,
                     "Nose (fairing tip) radius for the stagnation-point heat flux [m] (default 0.5; not in the dynamics).")
      .def_property_readonly(
          "liftoff_mass_kg",
          [](const VehicleConfig& v) {
            double mass = v.payload_mass_kg;
            for (const auto& s : v.stages) mass += s.inert_mass_kg + s.propellant_mass_kg;
            for (const auto& j : v.jettison_items) mass += j.mass_kg;
            return mass;
          },
          "Payload + every stage + every jettison item [kg].");

  // ---- flight plan ---------------------------------------------------------------------------
  py::class_<Trigger> trig(m, "Trigger", "A condition found by root finding (file keys of end = {...}, when = {...}).");
  py::enum_<Trigger::Kind> kind(trig, "Kind", "Trigger kinds, named as the mission-file keys.");
  for (int k = 0; k <= static_cast<int>(Trigger::Kind::kStall); ++k)
    kind.value(trigger_name(static_cast<Trigger::Kind>(k)), static_cast<Trigger::Kind>(k));
  trig.def(py::init([](Trigger::Kind k, double v) { return Trigger{k, v}; }), py::arg("kind"), py::arg("value") = 0.0)
      .def(py::init([](const std::string& name, double v) { return Trigger{trigger_kind_from_name(name), v}; }),
           py::arg("kind"), py::arg("value") = 0.0,
           "Trigger('altitude_m', 200.0): kind by its file name; value in the unit of the name.")
      .def_readwrite("value", &Trigger::value, "Threshold in the unit of the kind's name (s, m, m/s, Pa, W/m^2).")
      .def_property_readonly("name", [](const Trigger& t) { return std::string(trigger_name(t.kind)); },
                             "File name of the kind.")
      .def("__repr__", &trigger_repr);
  def_value(trig, "kind", &Trigger::kind, "Trigger.Kind (a copy: assign to change it).");
  bind_list<Trigger>(m, "TriggerList", "Trigger list (list-like; elements by reference).");

  py::class_<VerticalRiseConfig> vr(m, "VerticalRiseConfig", "law = \"vertical\": gamma and heading held.");
  def_kwargs_init(vr);
  py::class_<GravityTurnConfig> gt(m, "GravityTurnConfig", "law = \"gravity_turn\": alpha = beta = 0.");
  def_kwargs_init(gt);
  py::class_<GammaProgramConfig> gp(m, "GammaProgramConfig", "law = \"gamma_program\": the paper's gamma(mu), eq. 7.");
  def_kwargs_init(gp);
  gp.def_readwrite("mu1", &GammaProgramConfig::mu1, "Mass fraction where the turn starts [-].")
      .def_readwrite("mu2", &GammaProgramConfig::mu2, "Mass fraction where it ends [-].")
      .def_readwrite("gamma_start_rad", &GammaProgramConfig::gamma_start_rad,
                     "Initial gamma [rad]; None = gamma at the start of the phase.")
      .def_property(
          "gamma_start_deg",
          [](const GammaProgramConfig& g) -> py::object {
            if (!g.gamma_start_rad) return py::none();
            return py::float_(*g.gamma_start_rad * 180.0 / kPi);
          },
          [](GammaProgramConfig& g, std::optional<double> deg) {
            g.gamma_start_rad = deg ? std::optional<double>(*deg * kPi / 180.0) : std::nullopt;
          },
          "Initial gamma [deg]; None = gamma at the start of the phase.")
      .def_readwrite("gamma_end_rad", &GammaProgramConfig::gamma_end_rad, "Final gamma [rad].")
      .def_readwrite("alpha_max_rad", &GammaProgramConfig::alpha_max_rad, "|alpha| limit [rad]; 0 = none.")
      .def_readwrite("tracking_time_s", &GammaProgramConfig::tracking_time_s, "Deviation correction time [s].");
  def_degrees(gp, "gamma_end_deg", &GammaProgramConfig::gamma_end_rad, "Final gamma [deg].");
  def_degrees(gp, "alpha_max_deg", &GammaProgramConfig::alpha_max_rad, "|alpha| limit [deg]; 0 = none.");
  py::class_<AlphaProgramConfig> ap(m, "AlphaProgramConfig", "law = \"alpha_program\": alpha = -4 alpha_m z (1 - z).");
  def_kwargs_init(ap);
  ap.def_readwrite("alpha_m_rad", &AlphaProgramConfig::alpha_m_rad, "Peak |alpha| [rad].")
      .def_readwrite("a_ps", &AlphaProgramConfig::a_ps, "Decay constant a [1/s] (file key a_per_s).")
      .def_readwrite("t1_s", &AlphaProgramConfig::t1_s, "Start time [s]; None = start of the phase.");
  def_degrees(ap, "alpha_m_deg", &AlphaProgramConfig::alpha_m_rad, "Peak |alpha| [deg].");
  py::class_<AttitudeTableConfig> at(m, "AttitudeTableConfig", "law = \"attitude_table\": pitch (yaw) against time.");
  def_kwargs_init(at);
  def_value(at, "pitch_rad", &AttitudeTableConfig::pitch_rad, "Thrust-axis pitch [rad] against mission time [s] (a copy).");
  def_value(at, "yaw_rad", &AttitudeTableConfig::yaw_rad, "Thrust-axis azimuth [rad] (a copy); empty = velocity plane.");
  py::class_<LinearTangentConfig> lt(m, "LinearTangentConfig",
                                     "law = \"linear_tangent\": tan(pitch) = (tan(pitch_start) + a tau) / (1 + b tau).");
  def_kwargs_init(lt);
  lt.def_readwrite("pitch_start_rad", &LinearTangentConfig::pitch_start_rad, "Pitch above the horizontal at the phase start [rad].")
      .def_readwrite("a_per_s", &LinearTangentConfig::a_per_s, "Rate of tan(pitch) [1/s].")
      .def_readwrite("b_per_s", &LinearTangentConfig::b_per_s, "Denominator rate [1/s]; 0 = linear tangent.");
  def_degrees(lt, "pitch_start_deg", &LinearTangentConfig::pitch_start_rad, "Pitch at the phase start [deg].");
  py::class_<ExternalSteeringConfig> ex(m, "ExternalSteeringConfig",
                                        "law = \"external\": the steering function given to Simulation/simulate.");
  def_kwargs_init(ex);

  py::class_<SampledSteeringConfig> sampled(m, "SampledSteeringConfig",
                                            "law = \"sampled\": the command the host holds with Simulation.set_command.");
  def_kwargs_init(sampled);

  py::class_<PhaseConfig> phase(m, "PhaseConfig", "One phase of the flight plan ([[flight.phase]]).");
  def_kwargs_init(phase);
  phase.def_readwrite("name", &PhaseConfig::name, "Label in events.")
      .def_readwrite("thrust", &PhaseConfig::thrust, "The current stage's engine burns (else coast).");
  def_variant(phase, "steering", &PhaseConfig::steering,
              "Steering law config (VerticalRiseConfig, GravityTurnConfig, GammaProgramConfig, AlphaProgramConfig, "
              "AttitudeTableConfig, ExternalSteeringConfig, LinearTangentConfig, SampledSteeringConfig); returned by\n"
              "reference.");
  phase.def_readwrite("pitch_kick_rad", &PhaseConfig::pitch_kick_rad, "Gamma decrement as the phase begins [rad].")
      .def_readwrite("separate", &PhaseConfig::separate, "Drop the current stage when the phase ends.")
      .def_readwrite("jettison", &PhaseConfig::jettison, "Items dropped when the phase ends (assign a whole list).")
      .def_readwrite("terminate", &PhaseConfig::terminate, "The flight ends with this phase.")
      .def_readwrite("max_thrust_accel_g", &PhaseConfig::max_thrust_accel_g,
                     "Throttle so that T/m <= this many g0 [g0]; 0 = no limit.")
      .def_property(
          "throttle_curve", [](const PhaseConfig& p) { return p.throttle_curve; },
          [](PhaseConfig& p, std::optional<Table1D> t) {
            p.throttle_curve = std::move(t);
            p.throttle_source.clear();
          },
          "Throttle schedule against time since the phase began (Table1D of values 0-1), or None for full thrust.");
  def_member(phase, "end", &PhaseConfig::end, "TriggerList: the first to fire ends the phase.");
  def_degrees(phase, "pitch_kick_deg", &PhaseConfig::pitch_kick_rad, "Gamma decrement as the phase begins [deg].");
  bind_list<PhaseConfig>(m, "PhaseList", "Phases in flight order (elements by reference).");

  py::class_<JettisonEventConfig> je(m, "JettisonEventConfig", "[[flight.jettison]]: drop an item when a trigger fires.");
  def_kwargs_init(je);
  je.def_readwrite("item", &JettisonEventConfig::item, "Name of the item.")
;
  def_member(je, "when", &JettisonEventConfig::when, "Trigger (by reference).");
  bind_list<JettisonEventConfig>(m, "JettisonEventList", "JettisonEventConfig list (list-like; elements by reference).");

  py::class_<FlightPlan> fp(m, "FlightPlan", "Phases, jettison events and the flight's limits ([flight]).");
  def_kwargs_init(fp);
  def_member(fp, "phases", &FlightPlan::phases, "PhaseList.");
  def_member(fp, "jettison_events", &FlightPlan::jettison_events, "JettisonEventList.");
  fp.def_readwrite("max_time_s", &FlightPlan::max_time_s, "The run stops here [s] (status time_limit).")
      .def_readwrite("impact_altitude_m", &FlightPlan::impact_altitude_m, "Impact altitude [m].")
      .def_readwrite("min_perigee_altitude_m", &FlightPlan::min_perigee_altitude_m,
                     "Perigee altitude above which the flight counts as orbit [m].");

  // ---- numerics and output -----------------------------------------------------------------
  py::class_<IntegratorSettings> integ(m, "IntegratorSettings", "Integrator settings ([integrator]): method, engine, formulation, tolerances.");
  def_kwargs_init(integ);
  py::enum_<IntegratorSettings::Method>(integ, "Method", "Linear multistep method: Adams (mslv engine or CVODES) or BDF (CVODES).")
      .value("adams", IntegratorSettings::Method::kAdams)
      .value("bdf", IntegratorSettings::Method::kBdf);
  def_value(integ, "method", &IntegratorSettings::method, "IntegratorSettings.Method.adams or .bdf.");
  py::enum_<IntegratorSettings::Engine>(integ, "Engine", "Code that integrates an Adams run without sensitivities.")
      .value("mslv", IntegratorSettings::Engine::kMslv, "mslv's own Adams method (CVODE's algorithm)")
      .value("cvode", IntegratorSettings::Engine::kCvode, "SUNDIALS CVODES");
  def_value(integ, "engine", &IntegratorSettings::engine,
            "IntegratorSettings.Engine.mslv or .cvode (BDF and sensitivity runs always use CVODES).");
  integ.def_readwrite("rtol", &IntegratorSettings::rtol, "Relative tolerance [-].")
      .def_readwrite("atol_scale", &IntegratorSettings::atol_scale, "atol_i = rtol * atol_scale * size_i [-].")
      .def_readwrite("max_step_s", &IntegratorSettings::max_step_s, "Largest step [s]; 0 = unlimited.")
      .def_readwrite("max_steps", &IntegratorSettings::max_steps, "Most internal steps of the whole run [-].")
      .def_readwrite("max_order", &IntegratorSettings::max_order, "Highest method order; 0 = the method's maximum [-].")
      .def_readwrite("integrals_in_error_test", &IntegratorSettings::integrals_in_error_test,
                     "Whether downrange, the losses and the delta-v integrals take part in the error test.")
      .def_readwrite("drop_rtol", &IntegratorSettings::drop_rtol,
                     "Relative tolerance of the dropped bodies' flights to the ground [-].");
  py::enum_<IntegratorSettings::Formulation>(integ, "Formulation", "Equations of motion integrated.")
      .value("flight_path", IntegratorSettings::Formulation::kFlightPath, "spherical flight-path form")
      .value("inertial", IntegratorSettings::Formulation::kInertial, "inertial Cartesian form");
  def_value(integ, "formulation", &IntegratorSettings::formulation,
            "Equations of motion: IntegratorSettings.Formulation.flight_path or .inertial.");

  py::class_<OutputSettings> out(m, "OutputSettings", "Output grid ([output]).");
  def_kwargs_init(out);
  out.def_readwrite("dt_s", &OutputSettings::dt_s, "Spacing of the fixed output grid [s].")
      .def_readwrite("record_trajectory", &OutputSettings::record_trajectory,
                     "Keep the trajectory rows (False: events and summary only, the same summary).")
      .def_readwrite("columns", &OutputSettings::columns,
                     "Trajectory columns to record (docs/outputs.md names); empty = all.")
      .def_readwrite("drop_impacts", &OutputSettings::drop_impacts,
                     "Fly every dropped body (spent stage, jettisoned item) to the ground after the flight.")
      .def_readwrite("step_maxima", &OutputSettings::step_maxima,
                     "Locate max q and max heat flux inside every step (False: sampled at rows and events only).");

  // ---- mission -----------------------------------------------------------------------------
  py::class_<Mission> mis(m, "Mission",
                          "A whole mission: vehicle, launch site, environment, flight plan, numerics, output.\n\n"
                          "Nested attributes are references into this mission: edits stick. SI units, radians\n"
                          "(with *_deg properties where the mission file uses degrees).");
  def_kwargs_init(mis);
  mis.def_readwrite("name", &Mission::name, "Mission label used in outputs.")
      .def_readwrite("source_file", &Mission::source_file, "File it was loaded from ('' if built in code).")
      .def_readwrite("input_files", &Mission::input_files,
                     "Files the loader read: the mission file, then each table (outputs never overwrite them).");
  def_member(mis, "earth", &Mission::earth, "EarthConstants.");
  def_member(mis, "launch", &Mission::launch, "LaunchSite.");
  def_variant(mis, "atmosphere", &Mission::atmosphere,
              "Us76AtmosphereConfig, ExponentialAtmosphereConfig or TableAtmosphereConfig (by reference).");
  def_variant(mis, "gravity", &Mission::gravity,
              "Igf1980GravityConfig, PointMassGravityConfig, InverseSquareGravityConfig or J2GravityConfig.");
  def_member(mis, "wind", &Mission::wind, "WindConfig (by reference; its lists are copies).");
  def_member(mis, "vehicle", &Mission::vehicle, "VehicleConfig.");
  def_member(mis, "flight", &Mission::flight, "FlightPlan.");
  def_member(mis, "integrator", &Mission::integrator, "IntegratorSettings.");
  def_member(mis, "output", &Mission::output, "OutputSettings.");
  def_member_at(mis, "stages", [](Mission& mm) -> std::vector<StageConfig>& { return mm.vehicle.stages; },
                "Shortcut for vehicle.stages.");
  def_member_at(mis, "phases", [](Mission& mm) -> std::vector<PhaseConfig>& { return mm.flight.phases; },
                "Shortcut for flight.phases.");
  mis.def("validate", [](const Mission& mm) { validate(mm); },
          "Checks every value as the file loader does. Raises ConfigError whose key is the mission-file\n"
          "key path of the bad value (e.g. 'vehicle.stage[2].isp_vac_s'), without file and line.")
      .def("copy", [](const Mission& mm) { return Mission(mm); }, "An independent deep copy.")
      .def("__copy__", [](const Mission& mm) { return Mission(mm); })
      .def("__deepcopy__", [](const Mission& mm, py::dict) { return Mission(mm); }, py::arg("memo"))
      .def("uses_external_steering",
           [](const Mission& mm) {
             for (const auto& p : mm.flight.phases)
               if (std::holds_alternative<ExternalSteeringConfig>(p.steering)) return true;
             return false;
           },
           "True if a phase's steering law is 'external' (a function given to the Simulation).")
      .def("to_bytes", [](const Mission& mm) { return py::bytes(mission_to_bytes(mm)); },
           "Every field as bytes (bit for bit; private to this mslv version): what pickle uses.")
      .def_static("from_bytes", [](const py::bytes& b) { return mission_from_bytes(std::string(b)); }, py::arg("data"),
                  "The mission to_bytes() wrote. Raises ConfigError for other bytes.")
      .def(py::pickle([](const Mission& mm) { return py::make_tuple(py::bytes(mission_to_bytes(mm))); },
                      [](const py::tuple& t) {
                        if (t.size() != 1) throw ConfigError("cannot unpickle a Mission from this state");
                        return mission_from_bytes(t[0].cast<std::string>());
                      }));
}

}  // namespace mslv_py
