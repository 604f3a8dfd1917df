"""
Compiled core of mslv (use the mslv package, not this module directly).
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AerodynamicsConfig', 'AlphaProgramConfig', 'AtmosphereSample', 'AttitudeTableConfig', 'ConstantDragConfig', 'DiscreteGust', 'DrydenTurbulenceSpec', 'EarthConstants', 'EventRecord', 'ExponentialAtmosphereConfig', 'ExponentialLayer', 'ExponentialLayerList', 'ExternalSteeringConfig', 'FlightConditions', 'FlightPlan', 'GammaProgramConfig', 'GravitySample', 'GravityTurnConfig', 'Igf1980GravityConfig', 'IntegratorSettings', 'InverseSquareGravityConfig', 'J2GravityConfig', 'JettisonEventConfig', 'JettisonEventList', 'JettisonItemConfig', 'JettisonItemList', 'KinematicState', 'LaunchSite', 'LinearTangentConfig', 'Mission', 'NavigationState', 'OutputSettings', 'PaperDragConfig', 'PhaseConfig', 'PhaseList', 'PointMassGravityConfig', 'SampledSteeringConfig', 'Simulation', 'Snapshot', 'StageConfig', 'StageList', 'State', 'Status', 'SteeringCommand', 'SteeringInput', 'Table1D', 'Table2D', 'TableAtmosphereConfig', 'TableDragConfig', 'Trigger', 'TriggerList', 'Us76AtmosphereConfig', 'VehicleConfig', 'VerticalRiseConfig', 'WindConfig', 'campaign_uniform', 'compute_sensitivities', 'default_target_tolerance', 'design_problems', 'dispersion_paths', 'dispersions', 'draw_dispersions', 'events_csv', 'flight_output_names', 'flight_outputs', 'get_parameter', 'load_mission', 'load_mission_string', 'mission_parameters', 'run_batch', 'run_campaign', 'set_dispersions', 'set_parameter', 'solve_targets', 'trajectory_csv', 'validate', 'write_events_csv', 'write_outputs', 'write_summary_json', 'write_trajectory_csv']
class Table1D:
    """
    y(x) by linear interpolation, held constant beyond the end knots.
    """
    @staticmethod
    def constant(value: typing.SupportsFloat | typing.SupportsIndex) -> Table1D:
        """
        A one-knot table: the same value everywhere.
        """
    def __call__(self, x: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Interpolated value.
        """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, x: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], y: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], what: str = 'table') -> None:
        """
        Knots `x` (strictly increasing) and values `y` (same length). Raises ConfigError naming `what`.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def empty(self) -> bool:
        """
        True for a table with no knots (the default).
        """
    @property
    def x(self) -> list[float]:
        """
        Knots (a copy).
        """
    @property
    def y(self) -> list[float]:
        """
        Values (a copy).
        """
class Table2D:
    """
    z(x, y) by bilinear interpolation on a grid, clamped outside it.
    """
    def __call__(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> float:
        ...
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, x: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], y: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], z: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], what: str = 'table') -> None:
        """
        Grid knots `x`, `y` and row-major values z[i * len(y) + j] = z(x_i, y_j).
        """
class EarthConstants:
    """
    Rotating Earth, a sphere or an ellipsoid (file table [earth]).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def flattening(self) -> float:
        """
        Flattening f of the ellipsoid [-]: 0 = sphere, 1/298.257223563 = WGS-84 (shape = "wgs84").
        """
    @flattening.setter
    def flattening(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def g0_mps2(self) -> float:
        """
        Standard gravity converting Isp to exhaust speed [m/s^2].
        """
    @g0_mps2.setter
    def g0_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu_m3ps2(self) -> float:
        """
        Gravitational parameter [m^3/s^2].
        """
    @mu_m3ps2.setter
    def mu_m3ps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius_m(self) -> float:
        """
        Radius of the sphere, or equatorial radius of the ellipsoid [m].
        """
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rotation_radps(self) -> float:
        """
        Rotation rate [rad/s]; 0 = non-rotating.
        """
    @rotation_radps.setter
    def rotation_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LaunchSite:
    """
    Where and how the flight starts (file table [launch]).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def altitude_m(self) -> float:
        """
        Pad altitude above the sphere, or the ellipsoid [m].
        """
    @altitude_m.setter
    def altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def azimuth_deg(self) -> float:
        """
        Launch heading from north towards east [deg].
        """
    @azimuth_deg.setter
    def azimuth_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def azimuth_rad(self) -> float:
        """
        Launch heading from north towards east [rad].
        """
    @azimuth_rad.setter
    def azimuth_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def epoch_utc(self) -> str:
        """
        Lift-off time, ISO 8601 with a time zone ("2026-12-17T09:30:00Z"); "" = none. Gives the summary the node's right ascension of date and its local time.
        """
    @epoch_utc.setter
    def epoch_utc(self, arg1: str) -> None:
        ...
    @property
    def flight_path_angle_deg(self) -> float:
        """
        Initial flight-path angle [deg].
        """
    @flight_path_angle_deg.setter
    def flight_path_angle_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def flight_path_angle_rad(self) -> float:
        """
        Initial flight-path angle [rad] (pi/2 when the speed is 0).
        """
    @flight_path_angle_rad.setter
    def flight_path_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latitude_deg(self) -> float:
        """
        Latitude of the pad [deg]: geocentric on a sphere, geodetic on WGS-84.
        """
    @latitude_deg.setter
    def latitude_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latitude_rad(self) -> float:
        """
        Latitude of the pad [rad]: geocentric on a sphere, geodetic on WGS-84.
        """
    @latitude_rad.setter
    def latitude_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def longitude_deg(self) -> float:
        """
        Longitude of the pad, positive east [deg].
        """
    @longitude_deg.setter
    def longitude_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def longitude_rad(self) -> float:
        """
        Longitude of the pad, positive east [rad].
        """
    @longitude_rad.setter
    def longitude_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        Initial Earth-relative speed [m/s] (0: on the pad).
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ExponentialLayer:
    """
    rho = density_kgpm3 * exp(-alt / scale_height_m) above base_alt_m.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def base_alt_m(self) -> float:
        """
        Lower edge of the layer [m].
        """
    @base_alt_m.setter
    def base_alt_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def density_kgpm3(self) -> float:
        """
        Density extrapolated to alt = 0 [kg/m^3].
        """
    @density_kgpm3.setter
    def density_kgpm3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def scale_height_m(self) -> float:
        """
        Scale height [m].
        """
    @scale_height_m.setter
    def scale_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ExponentialLayerList:
    """
    ExponentialLayer list (list-like; elements by reference).
    """
    def __bool__(self) -> bool:
        ...
    def __delitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __getitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> ExponentialLayer:
        """
        The element by reference: edits stick.
        """
    @typing.overload
    def __getitem__(self, slice: slice) -> ExponentialLayerList:
        """
        Copies of the elements in `slice`.
        """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, items: collections.abc.Iterable) -> None:
        """
        A list of copies of `items`.
        """
    def __iter__(self) -> collections.abc.Iterator[ExponentialLayer]:
        """
        Iterates over the elements by reference.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setitem__(self, index: typing.SupportsInt | typing.SupportsIndex, value: ExponentialLayer) -> None:
        ...
    def append(self, value: ExponentialLayer) -> None:
        """
        Appends a copy of `value`.
        """
    def clear(self) -> None:
        """
        Removes every element.
        """
    def extend(self, items: collections.abc.Iterable) -> None:
        """
        Appends copies of `items`.
        """
    def insert(self, index: typing.SupportsInt | typing.SupportsIndex, value: ExponentialLayer) -> None:
        """
        Inserts a copy of `value` before `index`.
        """
    def pop(self, index: typing.SupportsInt | typing.SupportsIndex = -1) -> ExponentialLayer:
        """
        Removes the element at `index` and returns it (a copy, no longer in the list).
        """
class Us76AtmosphereConfig:
    """
    US Standard Atmosphere 1976 (model = "us76").
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
class ExponentialAtmosphereConfig:
    """
    Piecewise exponential density (model = "exponential").
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def layers(self) -> ExponentialLayerList:
        """
        Density layers (ExponentialLayerList).
        """
    @layers.setter
    def layers(self, arg1: ExponentialLayerList) -> None:
        ...
class TableAtmosphereConfig:
    """
    Tabulated atmosphere (model = "table").
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def alt_m(self) -> list[float]:
        """
        Altitudes [m] (assign a whole list).
        """
    @alt_m.setter
    def alt_m(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def density_kgpm3(self) -> list[float]:
        """
        Densities [kg/m^3].
        """
    @density_kgpm3.setter
    def density_kgpm3(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def pressure_Pa(self) -> list[float]:
        """
        Pressures [Pa].
        """
    @pressure_Pa.setter
    def pressure_Pa(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def source(self) -> str:
        """
        Where the rows came from (for messages).
        """
    @source.setter
    def source(self, arg0: str) -> None:
        ...
    @property
    def temperature_K(self) -> list[float]:
        """
        Temperatures [K].
        """
    @temperature_K.setter
    def temperature_K(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
class Igf1980GravityConfig:
    """
    IGF-1980 g0(lat) (R/r)^2, radial (paper eq. 5).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
class PointMassGravityConfig:
    """
    mu / r^2.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
class InverseSquareGravityConfig:
    """
    g0 (R/r)^2 with a chosen g0 and R.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def g0_mps2(self) -> float:
        """
        Surface gravity [m/s^2].
        """
    @g0_mps2.setter
    def g0_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius_m(self) -> float:
        """
        Reference radius [m].
        """
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class J2GravityConfig:
    """
    Point mass plus J2 (radial and northward components).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def j2(self) -> float:
        """
        Second zonal harmonic [-].
        """
    @j2.setter
    def j2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def j3(self) -> float:
        """
        Third zonal harmonic [-] (0 for model "j2").
        """
    @j3.setter
    def j3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def j4(self) -> float:
        """
        Fourth zonal harmonic [-] (0 for model "j2").
        """
    @j4.setter
    def j4(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DiscreteGust:
    """
    A 1-cosine gust over an altitude band ([[wind.gust]]): (w_max/2)(1 - cos(2 pi (h - h0)/H)).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def base_alt_m(self) -> float:
        """
        h0, where the gust starts [m].
        """
    @base_alt_m.setter
    def base_alt_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def from_azimuth_deg(self) -> float:
        """
        Direction it blows from [deg].
        """
    @from_azimuth_deg.setter
    def from_azimuth_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def from_azimuth_rad(self) -> float:
        """
        Direction it blows from, from north towards east [rad].
        """
    @from_azimuth_rad.setter
    def from_azimuth_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        w_max, its peak speed at h0 + H/2 [m/s].
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thickness_m(self) -> float:
        """
        H, the altitude band it spans [m].
        """
    @thickness_m.setter
    def thickness_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DrydenTurbulenceSpec:
    """
    Frozen Dryden turbulence ([wind.turbulence]): horizontal, a function of altitude.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def min_wavelength_m(self) -> float:
        """
        Shortest wavelength synthesised [m].
        """
    @min_wavelength_m.setter
    def min_wavelength_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def modes(self) -> int:
        """
        Cosines summed per component.
        """
    @modes.setter
    def modes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def scale_length_m(self) -> float:
        """
        Scale length L [m].
        """
    @scale_length_m.setter
    def scale_length_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        Random seed of the realisation.
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_mps(self) -> float:
        """
        Intensity of each horizontal component [m/s].
        """
    @sigma_mps.setter
    def sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def top_alt_m(self) -> float:
        """
        Altitude above which there is none [m].
        """
    @top_alt_m.setter
    def top_alt_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class WindConfig:
    """
    [wind]: steady profile, gusts and turbulence; all empty = calm air. Lists and the
    turbulence are copies: assign a whole list or object to change them.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    def calm(self) -> bool:
        """
        True when no wind is configured.
        """
    @property
    def alt_m(self) -> list[float]:
        """
        Steady profile: altitudes [m] (one knot: a constant wind).
        """
    @alt_m.setter
    def alt_m(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def direction_offset_deg(self) -> float:
        """
        Added to the steady directions [deg].
        """
    @direction_offset_deg.setter
    def direction_offset_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def direction_offset_rad(self) -> float:
        """
        Added to the steady directions [rad].
        """
    @direction_offset_rad.setter
    def direction_offset_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def from_azimuth_rad(self) -> list[float]:
        """
        Steady profile: directions the wind blows from, from north towards east [rad].
        """
    @from_azimuth_rad.setter
    def from_azimuth_rad(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def gusts(self) -> list[DiscreteGust]:
        """
        DiscreteGust list (a copy).
        """
    @gusts.setter
    def gusts(self, arg0: collections.abc.Sequence[DiscreteGust]) -> None:
        ...
    @property
    def source(self) -> str:
        """
        The profile's file (for messages).
        """
    @source.setter
    def source(self, arg0: str) -> None:
        ...
    @property
    def speed_mps(self) -> list[float]:
        """
        Steady profile: speeds [m/s].
        """
    @speed_mps.setter
    def speed_mps(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def speed_scale(self) -> float:
        """
        Multiplies the steady speeds [-].
        """
    @speed_scale.setter
    def speed_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turbulence(self) -> DrydenTurbulenceSpec | None:
        """
        DrydenTurbulenceSpec or None (a copy).
        """
    @turbulence.setter
    def turbulence(self, arg0: DrydenTurbulenceSpec | None) -> None:
        ...
class PaperDragConfig:
    """
    The paper's C_D(M) correlation (drag = "paper").
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
class ConstantDragConfig:
    """
    Constant drag coefficient (drag = "constant").
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def cd(self) -> float:
        """
        Drag coefficient [-].
        """
    @cd.setter
    def cd(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TableDragConfig:
    """
    C_D(M) (Table1D) or C_D(M, alpha [rad]) (Table2D).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def cd(self) -> Table1D | Table2D:
        """
        Table1D over Mach, or Table2D over (Mach, total alpha [rad]) (a copy).
        """
    @cd.setter
    def cd(self, arg1: Table1D | Table2D) -> None:
        ...
    @property
    def source(self) -> str:
        """
        Table file (for messages).
        """
    @source.setter
    def source(self, arg0: str) -> None:
        ...
class AerodynamicsConfig:
    """
    Aerodynamics of the stack while a stage flies.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def cd_scale(self) -> float:
        """
        Multiplies C_D, whatever the drag model [-].
        """
    @cd_scale.setter
    def cd_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drag(self) -> typing.Any:
        """
        PaperDragConfig, ConstantDragConfig or TableDragConfig (returned by reference: edits stick).
        """
    @drag.setter
    def drag(self, arg1: PaperDragConfig | ConstantDragConfig | TableDragConfig) -> None:
        ...
    @property
    def lift_coefficient(self) -> Table2D:
        """
        C_L over (Mach, alpha >= 0 [rad]), odd in alpha (Table2D, a copy; empty = use lift_slope_per_rad).
        """
    @lift_coefficient.setter
    def lift_coefficient(self, arg1: Table2D) -> None:
        ...
    @property
    def lift_slope_per_rad(self) -> Table1D:
        """
        dC_L/dalpha against Mach [1/rad] (Table1D, a copy; empty = no lift).
        """
    @lift_slope_per_rad.setter
    def lift_slope_per_rad(self, arg1: Table1D) -> None:
        ...
class StageConfig:
    """
    One stage ([[vehicle.stage]] in a mission file). SI units.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def aerodynamics(self) -> AerodynamicsConfig:
        """
        AerodynamicsConfig (by reference).
        """
    @aerodynamics.setter
    def aerodynamics(self, arg1: AerodynamicsConfig) -> None:
        ...
    @property
    def burn_time_scale(self) -> float:
        """
        k: thrust(t) = curve(t / k) / k, the burn k times longer at the same impulse [-].
        """
    @burn_time_scale.setter
    def burn_time_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drop_area_m2(self) -> float | None:
        """
        Reference area of the spent stage falling [m^2]; None: its reference area.
        """
    @drop_area_m2.setter
    def drop_area_m2(self, arg1: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def drop_cd(self) -> float | None:
        """
        Drag coefficient of the spent stage falling to the ground [-]; None: its own aerodynamics.
        """
    @drop_cd.setter
    def drop_cd(self, arg1: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def exit_area_factor(self) -> float:
        """
        eps_n, the nozzle-exit-area uncertainty factor [-] (file key nozzle_area_factor).
        """
    @exit_area_factor.setter
    def exit_area_factor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inert_mass_kg(self) -> float:
        """
        Mass left when the propellant is gone [kg].
        """
    @inert_mass_kg.setter
    def inert_mass_kg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def isp_vac_s(self) -> float:
        """
        Vacuum specific impulse [s].
        """
    @isp_vac_s.setter
    def isp_vac_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass_kg(self) -> float:
        """
        Inert + propellant mass [kg].
        """
    @property
    def name(self) -> str:
        """
        Label in events and outputs.
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def nozzle_area_factor(self) -> float:
        """
        Same as exit_area_factor (file name).
        """
    @nozzle_area_factor.setter
    def nozzle_area_factor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def nozzle_exit_area_m2(self) -> float:
        """
        Nozzle exit area A_e [m^2].
        """
    @nozzle_exit_area_m2.setter
    def nozzle_exit_area_m2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def propellant_mass_kg(self) -> float:
        """
        Usable propellant [kg].
        """
    @propellant_mass_kg.setter
    def propellant_mass_kg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reference_area_m2(self) -> float:
        """
        Aerodynamic reference area S [m^2].
        """
    @reference_area_m2.setter
    def reference_area_m2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thrust_curve(self) -> Table1D:
        """
        Vacuum thrust [N] against burn time [s] (Table1D, a copy; one knot = constant thrust).
        """
    @thrust_curve.setter
    def thrust_curve(self, arg1: Table1D) -> None:
        ...
    @property
    def thrust_scale(self) -> float:
        """
        Multiplies the thrust (curve or constant) [-].
        """
    @thrust_scale.setter
    def thrust_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thrust_source(self) -> str:
        """
        Thrust-curve file, if any (for messages).
        """
    @thrust_source.setter
    def thrust_source(self, arg0: str) -> None:
        ...
    @property
    def thrust_vac_N(self) -> typing.Any:
        """
        Constant vacuum thrust [N]; None when the stage has a thrust curve (see thrust_curve). Setting
        None keeps the curve (ConfigError when there is none).
        """
    @thrust_vac_N.setter
    def thrust_vac_N(self, arg1: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
class StageList:
    """
    Stages in burn order (list-like; elements by reference).
    """
    def __bool__(self) -> bool:
        ...
    def __delitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __getitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> StageConfig:
        """
        The element by reference: edits stick.
        """
    @typing.overload
    def __getitem__(self, slice: slice) -> StageList:
        """
        Copies of the elements in `slice`.
        """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, items: collections.abc.Iterable) -> None:
        """
        A list of copies of `items`.
        """
    def __iter__(self) -> collections.abc.Iterator[StageConfig]:
        """
        Iterates over the elements by reference.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setitem__(self, index: typing.SupportsInt | typing.SupportsIndex, value: StageConfig) -> None:
        ...
    def append(self, value: StageConfig) -> None:
        """
        Appends a copy of `value`.
        """
    def clear(self) -> None:
        """
        Removes every element.
        """
    def extend(self, items: collections.abc.Iterable) -> None:
        """
        Appends copies of `items`.
        """
    def insert(self, index: typing.SupportsInt | typing.SupportsIndex, value: StageConfig) -> None:
        """
        Inserts a copy of `value` before `index`.
        """
    def pop(self, index: typing.SupportsInt | typing.SupportsIndex = -1) -> StageConfig:
        """
        Removes the element at `index` and returns it (a copy, no longer in the list).
        """
class JettisonItemConfig:
    """
    An item that can be jettisoned (fairing, interstage).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def drop_area_m2(self) -> float | None:
        """
        Reference area of the item falling [m^2]; None: the reference area of the stage it is dropped from.
        """
    @drop_area_m2.setter
    def drop_area_m2(self, arg1: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def drop_cd(self) -> float | None:
        """
        Drag coefficient of the item falling to the ground [-]; None: 1.
        """
    @drop_cd.setter
    def drop_cd(self, arg1: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def mass_kg(self) -> float:
        """
        Mass removed when dropped [kg].
        """
    @mass_kg.setter
    def mass_kg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def name(self) -> str:
        """
        Name used by phases and jettison events.
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
class JettisonItemList:
    """
    JettisonItemConfig list (list-like; elements by reference).
    """
    def __bool__(self) -> bool:
        ...
    def __delitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __getitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> JettisonItemConfig:
        """
        The element by reference: edits stick.
        """
    @typing.overload
    def __getitem__(self, slice: slice) -> JettisonItemList:
        """
        Copies of the elements in `slice`.
        """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, items: collections.abc.Iterable) -> None:
        """
        A list of copies of `items`.
        """
    def __iter__(self) -> collections.abc.Iterator[JettisonItemConfig]:
        """
        Iterates over the elements by reference.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setitem__(self, index: typing.SupportsInt | typing.SupportsIndex, value: JettisonItemConfig) -> None:
        ...
    def append(self, value: JettisonItemConfig) -> None:
        """
        Appends a copy of `value`.
        """
    def clear(self) -> None:
        """
        Removes every element.
        """
    def extend(self, items: collections.abc.Iterable) -> None:
        """
        Appends copies of `items`.
        """
    def insert(self, index: typing.SupportsInt | typing.SupportsIndex, value: JettisonItemConfig) -> None:
        """
        Inserts a copy of `value` before `index`.
        """
    def pop(self, index: typing.SupportsInt | typing.SupportsIndex = -1) -> JettisonItemConfig:
        """
        Removes the element at `index` and returns it (a copy, no longer in the list).
        """
class VehicleConfig:
    """
    Stages, payload and jettisonable items.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def jettison_items(self) -> JettisonItemList:
        """
        JettisonItemList.
        """
    @jettison_items.setter
    def jettison_items(self, arg1: JettisonItemList) -> None:
        ...
    @property
    def liftoff_mass_kg(self) -> float:
        """
        Payload + every stage + every jettison item [kg].
        """
    @property
    def nose_radius_m(self) -> float:
        """
        Nose (fairing tip) radius for the stagnation-point heat flux [m] (default 0.5; not in the dynamics).
        """
    @nose_radius_m.setter
    def nose_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def payload_mass_kg(self) -> float:
        """
        Payload above the last stage [kg].
        """
    @payload_mass_kg.setter
    def payload_mass_kg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stages(self) -> StageList:
        """
        StageList, burn order (stage 1 first).
        """
    @stages.setter
    def stages(self, arg1: StageList) -> None:
        ...
class Trigger:
    """
    A condition found by root finding (file keys of end = {...}, when = {...}).
    """
    class Kind:
        """
        Trigger kinds, named as the mission-file keys.
        
        Members:
        
          depletion
        
          duration_s
        
          time_s
        
          altitude_m
        
          speed_m_s
        
          dynamic_pressure_below_Pa
        
          heat_flux_below_W_m2
        
          apogee
        
          apogee_altitude_m
        
          perigee_altitude_m
        
          impact
        
          stall
        """
        __members__: typing.ClassVar[dict[str, Trigger.Kind]]
        altitude_m: typing.ClassVar[Trigger.Kind]
        apogee: typing.ClassVar[Trigger.Kind]
        apogee_altitude_m: typing.ClassVar[Trigger.Kind]
        depletion: typing.ClassVar[Trigger.Kind]
        duration_s: typing.ClassVar[Trigger.Kind]
        dynamic_pressure_below_Pa: typing.ClassVar[Trigger.Kind]
        heat_flux_below_W_m2: typing.ClassVar[Trigger.Kind]
        impact: typing.ClassVar[Trigger.Kind]
        perigee_altitude_m: typing.ClassVar[Trigger.Kind]
        speed_m_s: typing.ClassVar[Trigger.Kind]
        stall: typing.ClassVar[Trigger.Kind]
        time_s: typing.ClassVar[Trigger.Kind]
        @typing.overload
        def __eq__(self, other: Trigger.Kind) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: Trigger.Kind) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    @typing.overload
    def __init__(self, kind: Trigger.Kind, value: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    @typing.overload
    def __init__(self, kind: str, value: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Trigger('altitude_m', 200.0): kind by its file name; value in the unit of the name.
        """
    def __repr__(self) -> str:
        ...
    @property
    def kind(self) -> Trigger.Kind:
        """
        Trigger.Kind (a copy: assign to change it).
        """
    @kind.setter
    def kind(self, arg1: Trigger.Kind) -> None:
        ...
    @property
    def name(self) -> str:
        """
        File name of the kind.
        """
    @property
    def value(self) -> float:
        """
        Threshold in the unit of the kind's name (s, m, m/s, Pa, W/m^2).
        """
    @value.setter
    def value(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TriggerList:
    """
    Trigger list (list-like; elements by reference).
    """
    def __bool__(self) -> bool:
        ...
    def __delitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __getitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> Trigger:
        """
        The element by reference: edits stick.
        """
    @typing.overload
    def __getitem__(self, slice: slice) -> TriggerList:
        """
        Copies of the elements in `slice`.
        """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, items: collections.abc.Iterable) -> None:
        """
        A list of copies of `items`.
        """
    def __iter__(self) -> collections.abc.Iterator[Trigger]:
        """
        Iterates over the elements by reference.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setitem__(self, index: typing.SupportsInt | typing.SupportsIndex, value: Trigger) -> None:
        ...
    def append(self, value: Trigger) -> None:
        """
        Appends a copy of `value`.
        """
    def clear(self) -> None:
        """
        Removes every element.
        """
    def extend(self, items: collections.abc.Iterable) -> None:
        """
        Appends copies of `items`.
        """
    def insert(self, index: typing.SupportsInt | typing.SupportsIndex, value: Trigger) -> None:
        """
        Inserts a copy of `value` before `index`.
        """
    def pop(self, index: typing.SupportsInt | typing.SupportsIndex = -1) -> Trigger:
        """
        Removes the element at `index` and returns it (a copy, no longer in the list).
        """
class VerticalRiseConfig:
    """
    law = "vertical": gamma and heading held.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
class GravityTurnConfig:
    """
    law = "gravity_turn": alpha = beta = 0.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
class GammaProgramConfig:
    """
    law = "gamma_program": the paper's gamma(mu), eq. 7.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def alpha_max_deg(self) -> float:
        """
        |alpha| limit [deg]; 0 = none.
        """
    @alpha_max_deg.setter
    def alpha_max_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_max_rad(self) -> float:
        """
        |alpha| limit [rad]; 0 = none.
        """
    @alpha_max_rad.setter
    def alpha_max_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma_end_deg(self) -> float:
        """
        Final gamma [deg].
        """
    @gamma_end_deg.setter
    def gamma_end_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma_end_rad(self) -> float:
        """
        Final gamma [rad].
        """
    @gamma_end_rad.setter
    def gamma_end_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma_start_deg(self) -> typing.Any:
        """
        Initial gamma [deg]; None = gamma at the start of the phase.
        """
    @gamma_start_deg.setter
    def gamma_start_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def gamma_start_rad(self) -> float | None:
        """
        Initial gamma [rad]; None = gamma at the start of the phase.
        """
    @gamma_start_rad.setter
    def gamma_start_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def mu1(self) -> float:
        """
        Mass fraction where the turn starts [-].
        """
    @mu1.setter
    def mu1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu2(self) -> float:
        """
        Mass fraction where it ends [-].
        """
    @mu2.setter
    def mu2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tracking_time_s(self) -> float:
        """
        Deviation correction time [s].
        """
    @tracking_time_s.setter
    def tracking_time_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class AlphaProgramConfig:
    """
    law = "alpha_program": alpha = -4 alpha_m z (1 - z).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def a_ps(self) -> float:
        """
        Decay constant a [1/s] (file key a_per_s).
        """
    @a_ps.setter
    def a_ps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_m_deg(self) -> float:
        """
        Peak |alpha| [deg].
        """
    @alpha_m_deg.setter
    def alpha_m_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_m_rad(self) -> float:
        """
        Peak |alpha| [rad].
        """
    @alpha_m_rad.setter
    def alpha_m_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t1_s(self) -> float | None:
        """
        Start time [s]; None = start of the phase.
        """
    @t1_s.setter
    def t1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
class AttitudeTableConfig:
    """
    law = "attitude_table": pitch (yaw) against time.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def pitch_rad(self) -> Table1D:
        """
        Thrust-axis pitch [rad] against mission time [s] (a copy).
        """
    @pitch_rad.setter
    def pitch_rad(self, arg1: Table1D) -> None:
        ...
    @property
    def yaw_rad(self) -> Table1D:
        """
        Thrust-axis azimuth [rad] (a copy); empty = velocity plane.
        """
    @yaw_rad.setter
    def yaw_rad(self, arg1: Table1D) -> None:
        ...
class LinearTangentConfig:
    """
    law = "linear_tangent": tan(pitch) = (tan(pitch_start) + a tau) / (1 + b tau).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    @property
    def a_per_s(self) -> float:
        """
        Rate of tan(pitch) [1/s].
        """
    @a_per_s.setter
    def a_per_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def b_per_s(self) -> float:
        """
        Denominator rate [1/s]; 0 = linear tangent.
        """
    @b_per_s.setter
    def b_per_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pitch_start_deg(self) -> float:
        """
        Pitch at the phase start [deg].
        """
    @pitch_start_deg.setter
    def pitch_start_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pitch_start_rad(self) -> float:
        """
        Pitch above the horizontal at the phase start [rad].
        """
    @pitch_start_rad.setter
    def pitch_start_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ExternalSteeringConfig:
    """
    law = "external": the steering function given to Simulation/simulate.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
class SampledSteeringConfig:
    """
    law = "sampled": the command the host holds with Simulation.set_command.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
class PhaseConfig:
    """
    One phase of the flight plan ([[flight.phase]]).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def end(self) -> TriggerList:
        """
        TriggerList: the first to fire ends the phase.
        """
    @end.setter
    def end(self, arg1: TriggerList) -> None:
        ...
    @property
    def jettison(self) -> list[str]:
        """
        Items dropped when the phase ends (assign a whole list).
        """
    @jettison.setter
    def jettison(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def max_thrust_accel_g(self) -> float:
        """
        Throttle so that T/m <= this many g0 [g0]; 0 = no limit.
        """
    @max_thrust_accel_g.setter
    def max_thrust_accel_g(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def name(self) -> str:
        """
        Label in events.
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def pitch_kick_deg(self) -> float:
        """
        Gamma decrement as the phase begins [deg].
        """
    @pitch_kick_deg.setter
    def pitch_kick_deg(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pitch_kick_rad(self) -> float:
        """
        Gamma decrement as the phase begins [rad].
        """
    @pitch_kick_rad.setter
    def pitch_kick_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def separate(self) -> bool:
        """
        Drop the current stage when the phase ends.
        """
    @separate.setter
    def separate(self, arg0: bool) -> None:
        ...
    @property
    def steering(self) -> typing.Any:
        """
        Steering law config (VerticalRiseConfig, GravityTurnConfig, GammaProgramConfig, AlphaProgramConfig, AttitudeTableConfig, ExternalSteeringConfig, LinearTangentConfig, SampledSteeringConfig); returned by
        reference.
        """
    @steering.setter
    def steering(self, arg1: VerticalRiseConfig | GravityTurnConfig | GammaProgramConfig | AlphaProgramConfig | AttitudeTableConfig | ExternalSteeringConfig | LinearTangentConfig | SampledSteeringConfig) -> None:
        ...
    @property
    def terminate(self) -> bool:
        """
        The flight ends with this phase.
        """
    @terminate.setter
    def terminate(self, arg0: bool) -> None:
        ...
    @property
    def throttle_curve(self) -> Table1D | None:
        """
        Throttle schedule against time since the phase began (Table1D of values 0-1), or None for full thrust.
        """
    @throttle_curve.setter
    def throttle_curve(self, arg1: Table1D | None) -> None:
        ...
    @property
    def thrust(self) -> bool:
        """
        The current stage's engine burns (else coast).
        """
    @thrust.setter
    def thrust(self, arg0: bool) -> None:
        ...
class PhaseList:
    """
    Phases in flight order (elements by reference).
    """
    def __bool__(self) -> bool:
        ...
    def __delitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __getitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> PhaseConfig:
        """
        The element by reference: edits stick.
        """
    @typing.overload
    def __getitem__(self, slice: slice) -> PhaseList:
        """
        Copies of the elements in `slice`.
        """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, items: collections.abc.Iterable) -> None:
        """
        A list of copies of `items`.
        """
    def __iter__(self) -> collections.abc.Iterator[PhaseConfig]:
        """
        Iterates over the elements by reference.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setitem__(self, index: typing.SupportsInt | typing.SupportsIndex, value: PhaseConfig) -> None:
        ...
    def append(self, value: PhaseConfig) -> None:
        """
        Appends a copy of `value`.
        """
    def clear(self) -> None:
        """
        Removes every element.
        """
    def extend(self, items: collections.abc.Iterable) -> None:
        """
        Appends copies of `items`.
        """
    def insert(self, index: typing.SupportsInt | typing.SupportsIndex, value: PhaseConfig) -> None:
        """
        Inserts a copy of `value` before `index`.
        """
    def pop(self, index: typing.SupportsInt | typing.SupportsIndex = -1) -> PhaseConfig:
        """
        Removes the element at `index` and returns it (a copy, no longer in the list).
        """
class JettisonEventConfig:
    """
    [[flight.jettison]]: drop an item when a trigger fires.
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def item(self) -> str:
        """
        Name of the item.
        """
    @item.setter
    def item(self, arg0: str) -> None:
        ...
    @property
    def when(self) -> Trigger:
        """
        Trigger (by reference).
        """
    @when.setter
    def when(self, arg1: Trigger) -> None:
        ...
class JettisonEventList:
    """
    JettisonEventConfig list (list-like; elements by reference).
    """
    def __bool__(self) -> bool:
        ...
    def __delitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @typing.overload
    def __getitem__(self, index: typing.SupportsInt | typing.SupportsIndex) -> JettisonEventConfig:
        """
        The element by reference: edits stick.
        """
    @typing.overload
    def __getitem__(self, slice: slice) -> JettisonEventList:
        """
        Copies of the elements in `slice`.
        """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, items: collections.abc.Iterable) -> None:
        """
        A list of copies of `items`.
        """
    def __iter__(self) -> collections.abc.Iterator[JettisonEventConfig]:
        """
        Iterates over the elements by reference.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setitem__(self, index: typing.SupportsInt | typing.SupportsIndex, value: JettisonEventConfig) -> None:
        ...
    def append(self, value: JettisonEventConfig) -> None:
        """
        Appends a copy of `value`.
        """
    def clear(self) -> None:
        """
        Removes every element.
        """
    def extend(self, items: collections.abc.Iterable) -> None:
        """
        Appends copies of `items`.
        """
    def insert(self, index: typing.SupportsInt | typing.SupportsIndex, value: JettisonEventConfig) -> None:
        """
        Inserts a copy of `value` before `index`.
        """
    def pop(self, index: typing.SupportsInt | typing.SupportsIndex = -1) -> JettisonEventConfig:
        """
        Removes the element at `index` and returns it (a copy, no longer in the list).
        """
class FlightPlan:
    """
    Phases, jettison events and the flight's limits ([flight]).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def impact_altitude_m(self) -> float:
        """
        Impact altitude [m].
        """
    @impact_altitude_m.setter
    def impact_altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def jettison_events(self) -> JettisonEventList:
        """
        JettisonEventList.
        """
    @jettison_events.setter
    def jettison_events(self, arg1: JettisonEventList) -> None:
        ...
    @property
    def max_time_s(self) -> float:
        """
        The run stops here [s] (status time_limit).
        """
    @max_time_s.setter
    def max_time_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_perigee_altitude_m(self) -> float:
        """
        Perigee altitude above which the flight counts as orbit [m].
        """
    @min_perigee_altitude_m.setter
    def min_perigee_altitude_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phases(self) -> PhaseList:
        """
        PhaseList.
        """
    @phases.setter
    def phases(self, arg1: PhaseList) -> None:
        ...
class IntegratorSettings:
    """
    Integrator settings ([integrator]): method, engine, formulation, tolerances.
    """
    class Method:
        """
        Linear multistep method: Adams (mslv engine or CVODES) or BDF (CVODES).
        
        Members:
        
          adams
        
          bdf
        """
        __members__: typing.ClassVar[dict[str, IntegratorSettings.Method]]
        adams: typing.ClassVar[IntegratorSettings.Method]
        bdf: typing.ClassVar[IntegratorSettings.Method]
        @typing.overload
        def __eq__(self, other: IntegratorSettings.Method) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: IntegratorSettings.Method) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    class Engine:
        """
        Code that integrates an Adams run without sensitivities.
        
        Members:
        
          mslv : mslv's own Adams method (CVODE's algorithm)
        
          cvode : SUNDIALS CVODES
        """
        __members__: typing.ClassVar[dict[str, IntegratorSettings.Engine]]
        cvode: typing.ClassVar[IntegratorSettings.Engine]
        mslv: typing.ClassVar[IntegratorSettings.Engine]
        @typing.overload
        def __eq__(self, other: IntegratorSettings.Engine) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: IntegratorSettings.Engine) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    class Formulation:
        """
        Equations of motion integrated.
        
        Members:
        
          flight_path : spherical flight-path form
        
          inertial : inertial Cartesian form
        """
        __members__: typing.ClassVar[dict[str, IntegratorSettings.Formulation]]
        flight_path: typing.ClassVar[IntegratorSettings.Formulation]
        inertial: typing.ClassVar[IntegratorSettings.Formulation]
        @typing.overload
        def __eq__(self, other: IntegratorSettings.Formulation) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: IntegratorSettings.Formulation) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def atol_scale(self) -> float:
        """
        atol_i = rtol * atol_scale * size_i [-].
        """
    @atol_scale.setter
    def atol_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drop_rtol(self) -> float:
        """
        Relative tolerance of the dropped bodies' flights to the ground [-].
        """
    @drop_rtol.setter
    def drop_rtol(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def engine(self) -> IntegratorSettings.Engine:
        """
        IntegratorSettings.Engine.mslv or .cvode (BDF and sensitivity runs always use CVODES).
        """
    @engine.setter
    def engine(self, arg1: IntegratorSettings.Engine) -> None:
        ...
    @property
    def formulation(self) -> IntegratorSettings.Formulation:
        """
        Equations of motion: IntegratorSettings.Formulation.flight_path or .inertial.
        """
    @formulation.setter
    def formulation(self, arg1: IntegratorSettings.Formulation) -> None:
        ...
    @property
    def integrals_in_error_test(self) -> bool:
        """
        Whether downrange, the losses and the delta-v integrals take part in the error test.
        """
    @integrals_in_error_test.setter
    def integrals_in_error_test(self, arg0: bool) -> None:
        ...
    @property
    def max_order(self) -> int:
        """
        Highest method order; 0 = the method's maximum [-].
        """
    @max_order.setter
    def max_order(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_step_s(self) -> float:
        """
        Largest step [s]; 0 = unlimited.
        """
    @max_step_s.setter
    def max_step_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_steps(self) -> int:
        """
        Most internal steps of the whole run [-].
        """
    @max_steps.setter
    def max_steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def method(self) -> IntegratorSettings.Method:
        """
        IntegratorSettings.Method.adams or .bdf.
        """
    @method.setter
    def method(self, arg1: IntegratorSettings.Method) -> None:
        ...
    @property
    def rtol(self) -> float:
        """
        Relative tolerance [-].
        """
    @rtol.setter
    def rtol(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class OutputSettings:
    """
    Output grid ([output]).
    """
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    @property
    def columns(self) -> list[str]:
        """
        Trajectory columns to record (docs/outputs.md names); empty = all.
        """
    @columns.setter
    def columns(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def drop_impacts(self) -> bool:
        """
        Fly every dropped body (spent stage, jettisoned item) to the ground after the flight.
        """
    @drop_impacts.setter
    def drop_impacts(self, arg0: bool) -> None:
        ...
    @property
    def dt_s(self) -> float:
        """
        Spacing of the fixed output grid [s].
        """
    @dt_s.setter
    def dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def record_trajectory(self) -> bool:
        """
        Keep the trajectory rows (False: events and summary only, the same summary).
        """
    @record_trajectory.setter
    def record_trajectory(self, arg0: bool) -> None:
        ...
    @property
    def step_maxima(self) -> bool:
        """
        Locate max q and max heat flux inside every step (False: sampled at rows and events only).
        """
    @step_maxima.setter
    def step_maxima(self, arg0: bool) -> None:
        ...
class Mission:
    """
    A whole mission: vehicle, launch site, environment, flight plan, numerics, output.
    
    Nested attributes are references into this mission: edits stick. SI units, radians
    (with *_deg properties where the mission file uses degrees).
    """
    @staticmethod
    def from_bytes(data: bytes) -> Mission:
        """
        The mission to_bytes() wrote. Raises ConfigError for other bytes.
        """
    def __copy__(self) -> Mission:
        ...
    def __deepcopy__(self, memo: dict) -> Mission:
        ...
    def __getstate__(self) -> tuple[bytes]:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Creates the object with its defaults, then sets each keyword argument as an attribute.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def copy(self) -> Mission:
        """
        An independent deep copy.
        """
    def to_bytes(self) -> bytes:
        """
        Every field as bytes (bit for bit; private to this mslv version): what pickle uses.
        """
    def uses_external_steering(self) -> bool:
        """
        True if a phase's steering law is 'external' (a function given to the Simulation).
        """
    def validate(self) -> None:
        """
        Checks every value as the file loader does. Raises ConfigError whose key is the mission-file
        key path of the bad value (e.g. 'vehicle.stage[2].isp_vac_s'), without file and line.
        """
    @property
    def atmosphere(self) -> typing.Any:
        """
        Us76AtmosphereConfig, ExponentialAtmosphereConfig or TableAtmosphereConfig (by reference).
        """
    @atmosphere.setter
    def atmosphere(self, arg1: Us76AtmosphereConfig | ExponentialAtmosphereConfig | TableAtmosphereConfig) -> None:
        ...
    @property
    def earth(self) -> EarthConstants:
        """
        EarthConstants.
        """
    @earth.setter
    def earth(self, arg1: EarthConstants) -> None:
        ...
    @property
    def flight(self) -> FlightPlan:
        """
        FlightPlan.
        """
    @flight.setter
    def flight(self, arg1: FlightPlan) -> None:
        ...
    @property
    def gravity(self) -> typing.Any:
        """
        Igf1980GravityConfig, PointMassGravityConfig, InverseSquareGravityConfig or J2GravityConfig.
        """
    @gravity.setter
    def gravity(self, arg1: Igf1980GravityConfig | PointMassGravityConfig | InverseSquareGravityConfig | J2GravityConfig) -> None:
        ...
    @property
    def input_files(self) -> list[str]:
        """
        Files the loader read: the mission file, then each table (outputs never overwrite them).
        """
    @input_files.setter
    def input_files(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def integrator(self) -> IntegratorSettings:
        """
        IntegratorSettings.
        """
    @integrator.setter
    def integrator(self, arg1: IntegratorSettings) -> None:
        ...
    @property
    def launch(self) -> LaunchSite:
        """
        LaunchSite.
        """
    @launch.setter
    def launch(self, arg1: LaunchSite) -> None:
        ...
    @property
    def name(self) -> str:
        """
        Mission label used in outputs.
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def output(self) -> OutputSettings:
        """
        OutputSettings.
        """
    @output.setter
    def output(self, arg1: OutputSettings) -> None:
        ...
    @property
    def phases(self) -> PhaseList:
        """
        Shortcut for flight.phases.
        """
    @phases.setter
    def phases(self, arg1: PhaseList) -> None:
        ...
    @property
    def source_file(self) -> str:
        """
        File it was loaded from ('' if built in code).
        """
    @source_file.setter
    def source_file(self, arg0: str) -> None:
        ...
    @property
    def stages(self) -> StageList:
        """
        Shortcut for vehicle.stages.
        """
    @stages.setter
    def stages(self, arg1: StageList) -> None:
        ...
    @property
    def vehicle(self) -> VehicleConfig:
        """
        VehicleConfig.
        """
    @vehicle.setter
    def vehicle(self, arg1: VehicleConfig) -> None:
        ...
    @property
    def wind(self) -> WindConfig:
        """
        WindConfig (by reference; its lists are copies).
        """
    @wind.setter
    def wind(self, arg1: WindConfig) -> None:
        ...
class SteeringInput:
    """
    What a steering function is given (read-only). Angles in radians, SI otherwise.
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def alt_m(self) -> float:
        """
        Altitude [m].
        """
    @property
    def chi_rad(self) -> float:
        """
        Heading from north towards east [rad].
        """
    @property
    def gamma_deg(self) -> float:
        """
        Flight-path angle [deg].
        """
    @property
    def gamma_rad(self) -> float:
        """
        Flight-path angle [rad].
        """
    @property
    def lat_rad(self) -> float:
        """
        Geocentric latitude [rad].
        """
    @property
    def lon_rad(self) -> float:
        """
        Longitude [rad].
        """
    @property
    def mach(self) -> float:
        """
        Mach number [-].
        """
    @property
    def mass_fraction(self) -> float:
        """
        mu = 1 - m / m_0i of the burning stage [-].
        """
    @property
    def mass_fraction_rate_ps(self) -> float:
        """
        dmu/dt [1/s].
        """
    @property
    def mass_kg(self) -> float:
        """
        Vehicle mass [kg].
        """
    @property
    def phase_time_s(self) -> float:
        """
        Time since the current phase began [s].
        """
    @property
    def q_Pa(self) -> float:
        """
        Dynamic pressure [Pa].
        """
    @property
    def r_m(self) -> float:
        """
        Distance from the Earth's centre [m].
        """
    @property
    def speed_mps(self) -> float:
        """
        Earth-relative speed V [m/s].
        """
    @property
    def t_s(self) -> float:
        """
        Mission elapsed time [s].
        """
    @property
    def thrust_N(self) -> float:
        """
        Thrust at full throttle [N].
        """
    @property
    def vertical_tilt_rad(self) -> float:
        """
        Geodetic minus geocentric latitude [rad] (0 on a sphere): the ellipsoid's vertical is the
        geocentric one tilted north by this angle.
        """
class SteeringCommand:
    """
    What a steering function returns: SteeringCommand(alpha_rad=..., beta_rad=..., throttle=...).
    """
    class Mode:
        """
        How the command is flown.
        
        Members:
        
          attitude : fly alpha_rad, beta_rad as given
        
          flight_path_rate : realise d(gamma)/dt = gamma_rate_radps; alpha solved by the dynamics
        
          hold : gamma and heading frozen, alpha = beta = 0
        """
        __members__: typing.ClassVar[dict[str, SteeringCommand.Mode]]
        attitude: typing.ClassVar[SteeringCommand.Mode]
        flight_path_rate: typing.ClassVar[SteeringCommand.Mode]
        hold: typing.ClassVar[SteeringCommand.Mode]
        @typing.overload
        def __eq__(self, other: SteeringCommand.Mode) -> bool:
            ...
        @typing.overload
        def __eq__(self, other: typing.Any) -> bool:
            ...
        def __getstate__(self) -> int:
            ...
        def __hash__(self) -> int:
            ...
        def __index__(self) -> int:
            ...
        def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __int__(self) -> int:
            ...
        @typing.overload
        def __ne__(self, other: SteeringCommand.Mode) -> bool:
            ...
        @typing.overload
        def __ne__(self, other: typing.Any) -> bool:
            ...
        def __repr__(self) -> str:
            ...
        def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
            ...
        def __str__(self) -> str:
            ...
        @property
        def name(self) -> str:
            ...
        @property
        def value(self) -> int:
            ...
    def __init__(self, *, mode: SteeringCommand.Mode = ..., alpha_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, beta_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, throttle: typing.SupportsFloat | typing.SupportsIndex = 1.0, gamma_rate_radps: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_max_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def alpha_max_rad(self) -> float:
        """
        For flight_path_rate: |alpha| limit [rad] (0 = none).
        """
    @alpha_max_rad.setter
    def alpha_max_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_rad(self) -> float:
        """
        Angle of attack, positive turning the velocity up [rad].
        """
    @alpha_rad.setter
    def alpha_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beta_rad(self) -> float:
        """
        Sideslip/yaw angle, positive towards increasing heading [rad].
        """
    @beta_rad.setter
    def beta_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma_rate_radps(self) -> float:
        """
        For mode flight_path_rate [rad/s].
        """
    @gamma_rate_radps.setter
    def gamma_rate_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mode(self) -> SteeringCommand.Mode:
        """
        SteeringCommand.Mode.
        """
    @mode.setter
    def mode(self, arg0: SteeringCommand.Mode) -> None:
        ...
    @property
    def throttle(self) -> float:
        """
        Scales vacuum thrust and mass flow, in [0, 1].
        """
    @throttle.setter
    def throttle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Status:
    """
    How a flight ended (running = not yet).
    
    Members:
    
      running
    
      orbit
    
      suborbital
    
      impact
    
      stalled
    
      time_limit
    
      no_liftoff
    """
    __members__: typing.ClassVar[dict[str, Status]]
    impact: typing.ClassVar[Status]
    no_liftoff: typing.ClassVar[Status]
    orbit: typing.ClassVar[Status]
    running: typing.ClassVar[Status]
    stalled: typing.ClassVar[Status]
    suborbital: typing.ClassVar[Status]
    time_limit: typing.ClassVar[Status]
    @typing.overload
    def __eq__(self, other: Status) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Status) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class EventRecord:
    """
    One event (phase end, separation, jettison, termination); values before/after the jump.
    """
    def __repr__(self) -> str:
        ...
    @property
    def alpha_after_deg(self) -> float:
        ...
    @property
    def alpha_after_rad(self) -> float:
        ...
    @property
    def alpha_before_deg(self) -> float:
        ...
    @property
    def alpha_before_rad(self) -> float:
        ...
    @property
    def alt_m(self) -> float:
        """
        Altitude [m].
        """
    @property
    def downrange_m(self) -> float:
        """
        Downrange [m] (an impact: range from the pad).
        """
    @property
    def gamma_deg(self) -> float:
        """
        [deg]
        """
    @property
    def gamma_rad(self) -> float:
        """
        Flight-path angle just before [rad].
        """
    @property
    def gamma_rate_after_radps(self) -> float:
        ...
    @property
    def gamma_rate_before_radps(self) -> float:
        ...
    @property
    def lat_deg(self) -> float:
        """
        [deg]
        """
    @property
    def lat_rad(self) -> float:
        """
        Latitude [rad]: geocentric on a sphere, geodetic on WGS-84.
        """
    @property
    def lon_deg(self) -> float:
        """
        Longitude [deg], continuous along the flight (not wrapped: events.csv and events_to_pandas() wrap it to [-180, 180]).
        """
    @property
    def lon_rad(self) -> float:
        """
        Longitude [rad].
        """
    @property
    def mass_after_kg(self) -> float:
        ...
    @property
    def mass_before_kg(self) -> float:
        ...
    @property
    def name(self) -> str:
        """
        Event name, e.g. 'S1 turn end, S1 separation'.
        """
    @property
    def phase_after(self) -> str:
        """
        Phase after the event ('' if the flight ended).
        """
    @property
    def phase_before(self) -> str:
        ...
    @property
    def speed_mps(self) -> float:
        """
        Earth-relative speed [m/s].
        """
    @property
    def stage_after(self) -> int:
        """
        1-based lowest attached stage after.
        """
    @property
    def stage_before(self) -> int:
        """
        1-based lowest attached stage before.
        """
    @property
    def t_s(self) -> float:
        """
        Event time [s].
        """
    @property
    def thrust_after_N(self) -> float:
        ...
    @property
    def thrust_before_N(self) -> float:
        ...
    @property
    def trigger(self) -> str:
        """
        Trigger that fired (file name of the kind).
        """
class State:
    """
    Flight-path state (read-only). Radians, SI; the loss integrals in m/s.
    """
    def __repr__(self) -> str:
        ...
    def to_numpy(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The raw state vector (core/state.hpp order).
        """
    @property
    def chi_deg(self) -> float:
        ...
    @property
    def chi_rad(self) -> float:
        """
        Heading [rad].
        """
    @property
    def downrange_m(self) -> float:
        """
        Downrange [m].
        """
    @property
    def frame_delta_v_mps(self) -> float:
        ...
    @property
    def gamma_deg(self) -> float:
        ...
    @property
    def gamma_rad(self) -> float:
        """
        Flight-path angle [rad].
        """
    @property
    def ideal_delta_v_mps(self) -> float:
        ...
    @property
    def lat_deg(self) -> float:
        ...
    @property
    def lat_rad(self) -> float:
        """
        Geocentric latitude [rad].
        """
    @property
    def lon_deg(self) -> float:
        ...
    @property
    def lon_rad(self) -> float:
        """
        Longitude [rad].
        """
    @property
    def loss_back_pressure_mps(self) -> float:
        ...
    @property
    def loss_drag_mps(self) -> float:
        ...
    @property
    def loss_gravity_mps(self) -> float:
        ...
    @property
    def loss_steering_mps(self) -> float:
        ...
    @property
    def mass_kg(self) -> float:
        """
        Mass [kg].
        """
    @property
    def r_m(self) -> float:
        """
        Distance from the Earth's centre [m].
        """
    @property
    def speed_mps(self) -> float:
        """
        Earth-relative speed [m/s].
        """
class KinematicState:
    """
    Kinematic state in flight-path variables (radians, SI).
    """
    def __repr__(self) -> str:
        ...
    @property
    def chi_rad(self) -> float:
        ...
    @property
    def gamma_rad(self) -> float:
        ...
    @property
    def lat_rad(self) -> float:
        ...
    @property
    def lon_rad(self) -> float:
        ...
    @property
    def mass_kg(self) -> float:
        ...
    @property
    def r_m(self) -> float:
        ...
    @property
    def speed_mps(self) -> float:
        ...
    @property
    def t_s(self) -> float:
        ...
class AtmosphereSample:
    """
    Air at one altitude.
    """
    def __repr__(self) -> str:
        ...
    @property
    def density_kgpm3(self) -> float:
        """
        [kg/m^3]
        """
    @property
    def pressure_Pa(self) -> float:
        """
        [Pa]
        """
    @property
    def speed_of_sound_mps(self) -> float:
        """
        [m/s]
        """
    @property
    def temperature_K(self) -> float:
        """
        [K]
        """
class GravitySample:
    """
    Gravity: radial (towards the centre) and northward [m/s^2].
    """
    def __repr__(self) -> str:
        ...
    @property
    def north_mps2(self) -> float:
        ...
    @property
    def radial_mps2(self) -> float:
        ...
class FlightConditions:
    """
    Everything derived from one state: air, gravity, thrust, steering, forces (read-only).
    """
    def __repr__(self) -> str:
        ...
    @property
    def aero_alpha_rad(self) -> float:
        """
        Angle of attack against the air-relative velocity [rad] (alpha_rad in calm air).
        """
    @property
    def aero_beta_rad(self) -> float:
        """
        Sideslip against the air [rad].
        """
    @property
    def air(self) -> AtmosphereSample:
        """
        AtmosphereSample.
        """
    @property
    def airspeed_mps(self) -> float:
        """
        |v - w| [m/s].
        """
    @property
    def alpha_deg(self) -> float:
        ...
    @property
    def alpha_limited(self) -> bool:
        ...
    @property
    def alpha_rad(self) -> float:
        """
        Angle of attack [rad].
        """
    @property
    def alt_m(self) -> float:
        """
        Altitude [m] (above the ellipsoid on WGS-84).
        """
    @property
    def axial_accel_mps2(self) -> float:
        """
        Sensed acceleration along the thrust axis [m/s^2].
        """
    @property
    def beta_rad(self) -> float:
        """
        Sideslip [rad].
        """
    @property
    def cd(self) -> float:
        ...
    @property
    def cl_alpha_per_rad(self) -> float:
        """
        C_L / alpha [1/rad]: the lift-curve slope, or with a lift table the secant C_L(alpha_t) / alpha_t
        """
    @property
    def drag_N(self) -> float:
        ...
    @property
    def force_along_N(self) -> float:
        """
        F_V [N].
        """
    @property
    def force_normal_N(self) -> float:
        """
        F_N [N].
        """
    @property
    def force_side_N(self) -> float:
        """
        F_S [N].
        """
    @property
    def geodetic_lat_rad(self) -> float:
        """
        Geodetic latitude [rad] (the geocentric one on a sphere).
        """
    @property
    def gravity(self) -> GravitySample:
        """
        GravitySample.
        """
    @property
    def heat_flux_Wpm2(self) -> float:
        """
        Free-molecular heat flux [W/m^2].
        """
    @property
    def lift_N(self) -> float:
        ...
    @property
    def mach(self) -> float:
        """
        Mach number [-].
        """
    @property
    def mass_flow_kgps(self) -> float:
        """
        [kg/s]
        """
    @property
    def mass_fraction(self) -> float:
        """
        mu = 1 - m/m_0i [-].
        """
    @property
    def mode(self) -> SteeringCommand.Mode:
        """
        SteeringCommand.Mode flown.
        """
    @property
    def pitch_rad(self) -> float:
        """
        Thrust-axis elevation above the local horizontal [rad].
        """
    @property
    def q_Pa(self) -> float:
        """
        Dynamic pressure [Pa].
        """
    @property
    def side_force_N(self) -> float:
        ...
    @property
    def throttle(self) -> float:
        """
        [-]
        """
    @property
    def thrust_N(self) -> float:
        """
        Thrust at ambient pressure [N].
        """
    @property
    def thrust_vac_N(self) -> float:
        """
        Vacuum thrust times throttle [N].
        """
    @property
    def wind_east_mps(self) -> float:
        """
        Wind towards the east [m/s].
        """
    @property
    def wind_north_mps(self) -> float:
        """
        Wind towards the north [m/s].
        """
    @property
    def x(self) -> KinematicState:
        """
        KinematicState.
        """
class NavigationState:
    """
    Position, velocity, attitude and specific force in the frames a testbed reads
    (docs/testbed.md, Outputs): ECI (x through Greenwich at t = 0), ECEF, NED of the
    local (geodetic) vertical, body (x along the thrust axis). Read-only.
    """
    def __repr__(self) -> str:
        ...
    @property
    def alt_m(self) -> float:
        """
        Height above the ellipsoid (sphere) [m].
        """
    @property
    def lat_deg(self) -> float:
        ...
    @property
    def lat_rad(self) -> float:
        """
        Geodetic latitude (geocentric on a sphere) [rad].
        """
    @property
    def lon_deg(self) -> float:
        ...
    @property
    def lon_rad(self) -> float:
        """
        Longitude in (-pi, pi] [rad].
        """
    @property
    def pitch_deg(self) -> float:
        ...
    @property
    def pitch_rad(self) -> float:
        """
        Euler pitch: elevation of the thrust axis [rad].
        """
    @property
    def q_eci_from_body(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Attitude quaternion against ECI [w, x, y, z].
        """
    @property
    def q_ned_from_body(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Attitude quaternion [w, x, y, z] (scalar first): v_ned = q v_body q*.
        """
    @property
    def r_ecef_m(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m].
        """
    @property
    def r_eci_m(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [m], shape (3,).
        """
    @property
    def roll_deg(self) -> float:
        ...
    @property
    def roll_rad(self) -> float:
        """
        3-2-1 Euler roll against NED [rad].
        """
    @property
    def specific_force_body_mps2(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        What an accelerometer measures (thrust and aerodynamic force per unit mass), body axes
        [m/s^2].
        """
    @property
    def t_s(self) -> float:
        """
        Mission time [s].
        """
    @property
    def v_ecef_mps(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Earth-relative velocity in ECEF axes [m/s].
        """
    @property
    def v_eci_mps(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Inertial velocity [m/s].
        """
    @property
    def v_ned_mps(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Earth-relative velocity, north/east/down [m/s].
        """
    @property
    def yaw_deg(self) -> float:
        ...
    @property
    def yaw_rad(self) -> float:
        """
        Euler yaw: azimuth of the thrust axis from north [rad].
        """
class Snapshot:
    """
    A saved point of a flight (Simulation.save_state): restore_state puts it back on any
    Simulation and the flight continues bit-identically (docs/testbed.md, Snapshots).
    """
    def __repr__(self) -> str:
        ...
    @property
    def calls(self) -> int:
        """
        Host calls (commands, advances) a restore replays.
        """
    @property
    def mission(self) -> Mission:
        """
        The mission (a copy).
        """
    @property
    def phase_index(self) -> int:
        ...
    @property
    def state(self) -> State:
        """
        State saved.
        """
    @property
    def status(self) -> Status:
        ...
    @property
    def t_s(self) -> float:
        """
        Mission time saved [s].
        """
class Simulation:
    """
    One flight, stepped from Python: advance_to(t) / state / flight_conditions() in a loop,
    or run(). Not thread-safe itself; different Simulations may run on different threads.
    """
    def __init__(self, mission: Mission, steering: typing.Any = None) -> None:
        """
        Validates `mission` (a copy is taken) and builds the models. `steering(SteeringInput) ->
        SteeringCommand | (alpha_rad, beta_rad, throttle)` serves phases with ExternalSteeringConfig.
        Raises ConfigError.
        """
    def advance_to(self, t_s: typing.SupportsFloat | typing.SupportsIndex) -> Status:
        """
        Flies until mission time t_s [s] or an ending; returns the Status (running if not finished).
        """
    def flight_conditions(self) -> FlightConditions:
        """
        FlightConditions at time_s (calls the steering law once).
        """
    def linearise(self, x: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] | None = None, u: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] | None = None) -> dict:
        """
        The equations of motion linearised at time_s (docs/linearisation.md): a dict with A = df/dx
        (14 x 14, the order of mslv.STATE_NAMES) and B = df/du (14 x 3, u = alpha_rad,
        beta_rad, throttle) with the command held, A_closed with the phase's steering law feeding
        back (NaN unless closed_loop), x, xdot = f(t, x, u), u, mode ('attitude' or 'hold'),
        specific_force_body_mps2 (an IMU's output) with C_imu = its d/dx (3 x 14), D_imu = d/du and
        C_imu_closed,
        phase_index, stage_index. x: another state to linearise about (same time and segment);
        u: the command to hold (default: the one realised at x). Exact (automatic differentiation).
        """
    def navigation(self) -> NavigationState:
        """
        NavigationState at time_s: geodetic, ECI/ECEF/NED position and velocity, attitude, specific force.
        """
    def restore_state(self, snapshot: Snapshot) -> None:
        """
        Replaces this flight by the one saved in `snapshot` (its mission; this Simulation's steering
        function), which then continues bit-identically. Costs a replay from t = 0. Raises ConfigError
        if the replay does not reproduce the saved state (a steering function that is not pure).
        """
    def run(self) -> Status:
        """
        Flies to the end of the flight plan (or another ending) and returns the Status. The GIL is
        released while C++ integrates; Ctrl-C raises KeyboardInterrupt. Raises SimulationError.
        """
    def save_state(self) -> Snapshot:
        """
        Snapshot of the flight at time_s (cheap: no copy of the trajectory).
        """
    def set_command(self, *, alpha_deg: typing.SupportsFloat | typing.SupportsIndex | None = None, beta_deg: typing.SupportsFloat | typing.SupportsIndex | None = None, pitch_deg: typing.SupportsFloat | typing.SupportsIndex | None = None, yaw_deg: typing.SupportsFloat | typing.SupportsIndex | None = None, throttle: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        """
        Sets the command a phase with steering law "sampled" holds until the next call (a testbed's
        zero-order hold): the thrust axis by alpha_deg/beta_deg against the Earth-relative velocity, or
        by pitch_deg (above the local horizontal) and yaw_deg (azimuth from north), and the throttle.
        Call it at each tick, then advance_to the next: the integrator stops at every target while a
        sampled phase flies and restarts there when the command changed. Raises ConfigError.
        """
    def summary(self) -> typing.Any:
        """
        The summary as a dict, with the fields of summary.json (degrees, SI; None for non-finite).
        """
    def summary_json(self) -> str:
        """
        The summary as JSON text (what mslv-run --summary writes).
        """
    def trajectory(self) -> dict:
        """
        The recorded time series: {column name: numpy.ndarray} (copies), names with units.
        """
    def trajectory_column(self, name: str) -> numpy.typing.NDArray[numpy.float64]:
        """
        One column as a numpy array (a copy). Raises ConfigError for an unknown name.
        """
    @property
    def command_changes(self) -> int:
        """
        set_command calls that changed the command while a sampled phase flew.
        """
    @property
    def event_table(self) -> list[EventRecord]:
        """
        events followed by the dropped bodies' impacts (what events.csv holds).
        """
    @property
    def events(self) -> list[EventRecord]:
        """
        List of EventRecord (copies).
        """
    @property
    def failed(self) -> bool:
        """
        True once a run raised: the simulation cannot continue.
        """
    @property
    def finished(self) -> bool:
        ...
    @property
    def mission(self) -> Mission:
        """
        The mission flown (a copy).
        """
    @property
    def phase_index(self) -> int:
        """
        0-based phase.
        """
    @property
    def phase_name(self) -> str:
        ...
    @property
    def stage_index(self) -> int:
        """
        0-based lowest attached stage.
        """
    @property
    def state(self) -> State:
        """
        State at time_s (a copy).
        """
    @property
    def status(self) -> Status:
        ...
    @property
    def time_s(self) -> float:
        """
        Mission time [s].
        """
    @property
    def trajectory_names(self) -> list[str]:
        """
        Column names, in CSV order.
        """
    @property
    def trajectory_rows(self) -> int:
        ...
def campaign_uniform(seed: typing.SupportsInt | typing.SupportsIndex, run: typing.SupportsInt | typing.SupportsIndex, stream: typing.SupportsInt | typing.SupportsIndex, counter: typing.SupportsInt | typing.SupportsIndex) -> float:
    """
    The counter-based uniform number in (0, 1) behind every draw (docs/monte-carlo.md).
    """
def compute_sensitivities(mission: Mission, parameters: collections.abc.Sequence[str]) -> dict:
    """
    One flight with exact sensitivities to the parameters (key paths): dict of outputs, Jacobian, final state.
    """
def default_target_tolerance(output: str) -> float:
    """
    Default tolerance of a target on `output` (docs/targeting.md).
    """
def design_problems(mission: Mission) -> dict:
    """
    The [target] and [optimise] sections of the mission file, as dicts (absent: no key).
    """
def dispersion_paths(mission: Mission) -> tuple[list[str], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (paths, nominal values) of the dispersed fields ([*] expanded), the columns of a draw.
    """
def dispersions(mission: Mission) -> tuple[list, list]:
    """
    (dispersions, correlations) of the mission as dicts with the file's keys.
    """
def draw_dispersions(mission: Mission, seed: typing.SupportsInt | typing.SupportsIndex, first: typing.SupportsInt | typing.SupportsIndex, count: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Field values drawn for runs first .. first+count-1 with `seed` (runs x paths).
    """
def events_csv(simulation: Simulation) -> str:
    """
    The event table CSV as text.
    """
def flight_output_names() -> list:
    """
    Names of the end-of-flight outputs (rows of a sensitivity Jacobian).
    """
def flight_outputs(mission: Mission) -> dict:
    """
    One plain flight's end-of-flight outputs (no derivatives).
    """
def get_parameter(mission: Mission, path: str) -> float:
    """
    Value of the field at key path `path`, in the path's unit. Raises ConfigError for a bad path.
    """
def load_mission(path: str, *, confine_tables: bool = False) -> Mission:
    """
    Loads and validates a mission file (TOML). Relative table paths resolve against the file's
    folder; with confine_tables they must lie inside it. Raises ConfigError (file, line, key)
    naming the bad value and what is allowed.
    """
def load_mission_string(text: str, base_dir: str = '.', name: str = '<string>', *, confine_tables: bool = True) -> Mission:
    """
    Same as load_mission, from TOML text; base_dir resolves relative table paths (and confines
    them, unless confine_tables=False), name labels messages.
    """
def mission_parameters(mission: Mission) -> list:
    """
    Every numeric field of the mission: dicts with path, unit, value, differentiable.
    """
def run_batch(mission: Mission, parameters: collections.abc.Sequence[str], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], threads: typing.SupportsInt | typing.SupportsIndex = 0, progress: typing.Any = None, progress_interval_s: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> dict:
    """
    Flies the mission once per row of `values` (runs x parameters) with those key paths set, no trajectory kept, on `threads` worker threads (0 = all). progress(done, total) is called about every progress_interval_s; returning False stops. Dict of NumPy arrays (docs/python.md).
    """
def run_campaign(mission: Mission, seed: typing.SupportsInt | typing.SupportsIndex, first: typing.SupportsInt | typing.SupportsIndex, count: typing.SupportsInt | typing.SupportsIndex, threads: typing.SupportsInt | typing.SupportsIndex = 0, progress: typing.Any = None, progress_interval_s: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> dict:
    """
    Flies runs first .. first+count-1 of the mission's campaign with `seed` (dispersions drawn per run) on `threads` worker threads. The run_batch dict plus seed and first.
    """
def set_dispersions(mission: Mission, toml_text: str, name: str = '<dispersions>') -> None:
    """
    Replaces the mission's dispersions and correlations with the [[dispersion]] / [[correlation]] entries of TOML text, checked as in a mission file (ConfigError names the entry's key).
    """
def set_parameter(mission: Mission, path: str, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
    """
    Sets the field at key path `path` (value in the path's unit). Raises ConfigError for a bad path.
    """
def solve_targets(mission: Mission, free: collections.abc.Sequence[tuple[str, typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex]], conditions: collections.abc.Sequence[tuple[str, typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex]], max_iterations: typing.SupportsInt | typing.SupportsIndex = 30, jacobian: str = 'exact', progress: typing.Any = None) -> dict:
    """
    Levenberg-Marquardt targeting. free: [(path, lower, upper)], conditions: [(output, value, tolerance)] (tolerance 0 = default). Returns a dict (converged, message, mission, history, report, runs, cpu_time_s).
    """
def trajectory_csv(simulation: Simulation) -> str:
    """
    The trajectory CSV as text.
    """
def validate(mission: Mission) -> None:
    """
    Checks a mission as the loader does. Raises ConfigError with the mission-file key path.
    """
def write_events_csv(path: str, simulation: Simulation) -> None:
    """
    Writes the event table CSV atomically (as mslv-run --events).
    """
def write_outputs(simulation: Simulation, *, trajectory: str | None = None, events: str | None = None, summary: str | None = None, inputs: collections.abc.Sequence[str] = []) -> None:
    """
    Writes the given outputs all or nothing (mslv-run's -o, --events, --summary): refuses two outputs
    naming one file or an output naming one of `inputs` before writing; renames the files into place
    only when every one is complete.
    """
def write_summary_json(path: str, simulation: Simulation) -> None:
    """
    Writes the summary JSON atomically (as mslv-run --summary).
    """
def write_trajectory_csv(path: str, simulation: Simulation) -> None:
    """
    Writes the trajectory CSV atomically (as mslv-run -o).
    """
__version__: str = '0.1.0'
