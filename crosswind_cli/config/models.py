"""Configuration models of a cw case (thesis chapters 4, 6 and 8) and of its sweep (4.7.2,
8.6.4, 9.2).

Every field has a default, bounds and a description stating its unit. Defaults are the
thesis's case (chapter 4): the Table 4.2 lorry, a Class B road, the middle-skill driver
(lambda1, lambda2, reaction time) = (0.2, 0.7, 0.25 s) of section 4.7.3, and the sudden
crosswind gust of section 4.6.1 (on at 5.0 s, held 0.5 s).

Interchangeable models are tagged unions (``kind:``); data that users swap (vehicle,
aerodynamic coefficient sets) are packaged presets or the user's own files, resolved here
with the config file's folder as the base of relative paths.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import (
    Discriminator,
    Field,
    Tag,
    ValidationInfo,
    field_validator,
    model_serializer,
    model_validator,
)

from ..constants import COMBINATION_CRITERIA, CRITERIA
from .articulated import ArticulatedParameters
from .base import StrictModel, or_string
from .bridge import BridgeConfig
from .driver import DriverConfig
from .towers import TowersConfig
from .traffic import TYPE_CHECKS, TrafficConfig
from .units import Speed, from_kmh

# --------------------------------------------------------------------------------------
# Simulation
# --------------------------------------------------------------------------------------


class SimulationConfig(StrictModel):
    """Time integration (fixed-step fourth-order Runge-Kutta, thesis 4.6.1)."""

    time_step: float = Field(
        0.001, gt=0.0, le=0.05, description="RK4 time step [s]; the driver's reaction time must be a whole number of steps."
    )
    duration: float = Field(
        10.0, gt=0.0, le=3600.0, description="Simulated time from the start [s]."
    )
    distance: float | None = Field(
        None,
        gt=0,
        le=1e6,
        description="Distance driven; when given the run lasts distance / vehicle speed instead of `duration` [m].",
    )
    stop_after_window: bool = Field(
        False,
        description="End each run at the end of the assessment window when that comes before `duration` [-]; "
        "the safety verdicts only look inside the window.",
    )
    rollover_angle: float | None = Field(
        None,
        gt=0.0,
        le=1.5,
        description="|Roll| at which the vehicle has rolled over and the run ends (the model has no body-road "
        "contact beyond it); null for the static tipping angle atan(b_1 / (h_a + h_1)) of the vehicle, where its "
        "cg passes over the downwind tyres [rad].",
    )
    start: Literal["rest", "steady_course"] = Field(
        "rest", description="How a run starts: 'rest', the static equilibrium in still air, the mean wind coming in "
        "from wind.onset over wind.ramp_time (the thesis's start, 4.6.1); 'steady_course', already on the steady straight "
        "course in the mean wind (the wind on from t = 0, wind.onset and ramp_time not used for it), the driver holding "
        "it with the steady steer (the preview driver keeps it as his trim): a steady crosswind without a start-up "
        "transient [-].")
    max_lateral_offset: float = Field(
        10.0,
        gt=0.0,
        le=100.0,
        description="Offset of the cg from the driver's target line (the lane centre) at which the vehicle has left "
        "the road and the run ends [m].",
    )


# --------------------------------------------------------------------------------------
# Vehicle
# --------------------------------------------------------------------------------------


    @model_serializer(mode="wrap")
    def _dump(self, handler: Any) -> Any:
        # the thesis's start leaves no trace (configs written before `start` keep their hash)
        data = handler(self)
        if isinstance(data, dict) and self.start == "rest":
            data.pop("start", None)
        return data


class VehicleParameters(StrictModel):
    """Physical parameters of the two-axle lorry (thesis 4.2.1, Table 4.2), SI units.

    Masses, suspension and tyre properties are per wheel-tyre set (four sets).
    """

    body_mass: float = Field(4480.0, gt=0, description="Sprung (body) mass m_vb [kg].")
    pitch_inertia: float = Field(5516.0, gt=0, description="Body pitch moment of inertia I_yy [kg m^2].")
    roll_inertia: float = Field(1349.0, gt=0, description="Body roll moment of inertia I_xx [kg m^2].")
    yaw_inertia: float = Field(1.0e5, gt=0, description="Body yaw moment of inertia I_zz [kg m^2].")
    roll_yaw_product_inertia: float = Field(
        1000.0, ge=-1e6, le=1e6, description="Body roll-yaw product of inertia I_xz [kg m^2]."
    )
    front_wheel_mass: float = Field(800.0, gt=0, description="Mass of one front wheel-tyre set m_w [kg].")
    rear_wheel_mass: float = Field(710.0, gt=0, description="Mass of one rear wheel-tyre set m_w [kg].")
    suspension_vertical_stiffness: float = Field(
        399.0e3, gt=0, description="Vertical suspension stiffness k_uz per set [N/m]."
    )
    suspension_lateral_stiffness: float = Field(
        299.0e3, gt=0, description="Lateral suspension stiffness k_uy per set [N/m]."
    )
    suspension_vertical_damping: float = Field(
        23.21e3, ge=0, description="Vertical suspension damping c_uz per set [N s/m]."
    )
    suspension_lateral_damping: float = Field(
        23.21e3, ge=0, description="Lateral suspension damping c_uy per set [N s/m]."
    )
    tyre_vertical_stiffness: float = Field(
        351.0e3, gt=0, description="Tyre vertical (radial) stiffness k_lz per set [N/m]."
    )
    tyre_vertical_damping: float = Field(
        800.0, ge=0, description="Tyre vertical damping c_lz per set [N s/m]."
    )
    tyre_friction_coefficient: float = Field(
        0.60, gt=0, le=2.0, description="Tyre-road static friction coefficient mu of the front tyres, and of the rear "
        "ones unless `rear_tyre_friction_coefficient` is given [-]."
    )
    tyre_cornering_stiffness: float = Field(
        108.9e3, gt=0, description="Cornering stiffness C_y of one front tyre, and of one rear tyre unless "
        "`rear_tyre_cornering_stiffness` is given; a wheel set of `front_tyres` (`rear_tyres`) tyres has that many "
        "times it (with one tyre a set, as the thesis's Table 4.2, the set's C_y) [N/rad]."
    )
    rear_tyre_cornering_stiffness: float | None = Field(
        None, gt=0, description="Cornering stiffness of one rear tyre; null for `tyre_cornering_stiffness` [N/rad]."
    )
    rear_tyre_friction_coefficient: float | None = Field(
        None, gt=0, le=2.0, description="Friction coefficient of the rear tyres; null for `tyre_friction_coefficient` [-]."
    )
    front_tyres: Literal[1, 2] = Field(
        1, description="Tyres of each front wheel set: 1 single, 2 twin (dual) tyres sharing the set's load [-]."
    )
    rear_tyres: Literal[1, 2] = Field(
        1, description="Tyres of each rear wheel set: 1 single, 2 twin (dual) tyres sharing the set's load, e.g. a "
        "coach's or a lorry's driven axle [-]."
    )
    cg_to_front_axle: float = Field(3.00, gt=0, le=20, description="Centre of gravity to front axle l_1 [m].")
    cg_to_rear_axle: float = Field(5.00, gt=0, le=20, description="Centre of gravity to rear axle l_2 [m].")
    half_track: float = Field(1.10, gt=0, le=3, description="Centre plane to wheel centre b_1 [m].")
    cg_to_suspension_height: float = Field(
        0.80, gt=0, le=5, description="Height of the centre of gravity above the suspension points h_1 [m]."
    )
    tyre_radius: float = Field(0.40, gt=0, le=2, description="Undeformed tyre radius h_a [m].")
    seat_x: float = Field(2.50, ge=-20, le=20, description="Driver seat ahead of the centre of gravity l_3 [m].")
    seat_y: float = Field(0.0, ge=-3, le=3, description="Driver seat to the left of the centre plane b_2 [m].")
    seat_z: float = Field(1.00, ge=-5, le=5, description="Driver seat above the centre of gravity h_2 [m].")
    reference_area: float = Field(10.50, gt=0, description="Aerodynamic reference area A_f [m^2].")
    reference_length: float = Field(13.45, gt=0, description="Aerodynamic reference length L_v [m].")

    @model_serializer(mode="wrap")
    def _dump(self, handler: Any) -> Any:
        # the per-axle tyre keys leave no trace where they say what the defaults say (the rear
        # tyres the front ones, one tyre a set): every config written before they existed keeps
        # its resolved YAML and config hash
        data = handler(self)
        if isinstance(data, dict):
            for key, front in (("rear_tyre_cornering_stiffness", self.tyre_cornering_stiffness),
                               ("rear_tyre_friction_coefficient", self.tyre_friction_coefficient)):
                if getattr(self, key) in (None, front):
                    data.pop(key, None)
            for key in ("front_tyres", "rear_tyres"):
                if getattr(self, key) == 1:
                    data.pop(key, None)
        return data

    def axle_tyres(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """The cornering stiffness of one wheel set [N/rad] (its tyres' count times one tyre's)
        and the friction coefficient [-] of the front and of the rear sets:
        ``((C_front_set, mu_front), (C_rear_set, mu_rear))``."""
        c_rear = self.rear_tyre_cornering_stiffness
        mu_rear = self.rear_tyre_friction_coefficient
        front = (self.front_tyres * self.tyre_cornering_stiffness, self.tyre_friction_coefficient)
        rear = (self.rear_tyres * (c_rear if c_rear is not None else self.tyre_cornering_stiffness),
                mu_rear if mu_rear is not None else self.tyre_friction_coefficient)
        return front, rear


def _vehicle_kind(value: Any) -> str:
    """The tag of ``vehicle.parameters``: an articulated lorry's mapping has its units'."""
    if isinstance(value, ArticulatedParameters):
        return "articulated"
    if isinstance(value, dict) and any(k in value for k in ("tractor", "trailer", "coupling")):
        return "articulated"
    return "rigid"


class VehicleConfig(StrictModel):
    """The vehicle (thesis 4.2): a preset (or the user's own file) and its forward speed; a
    rigid two-axle vehicle (the thesis lorry and the part-12 types) or an articulated lorry
    (part 18, docs/articulated.md), told apart by its file's parameters."""

    source: str = Field(
        "two_axle_lorry",
        description="Vehicle data: a packaged preset name (two_axle_lorry, the other rigid types and the "
        "articulated lorries articulated_laden, articulated_empty: `cw vehicles`) or the path of a vehicle YAML "
        "file (format in docs/presets.md) [-].",
    )
    speed: Speed = Field(
        from_kmh(100.0),
        gt=0.0,
        le=100.0,
        description="Constant forward speed [m/s]; also accepts strings such as '100 km/h'.",
    )
    parameters: Annotated[
        Annotated[VehicleParameters, Tag("rigid")] | Annotated[ArticulatedParameters, Tag("articulated")],
        Discriminator(_vehicle_kind),
    ] = Field(
        default_factory=dict,  # type: ignore[arg-type]
        description="Physical parameters; keys given here override the source's values (an articulated lorry's "
        "per unit: tractor, trailer, coupling, each key merged into the source's; SI units, see each key).",
    )

    @property
    def articulated(self) -> bool:
        """Whether the vehicle is an articulated lorry (a tractor and a semi-trailer)."""
        return isinstance(self.parameters, ArticulatedParameters)

    @field_validator("source")
    @classmethod
    def _check_source(cls, value: str, info: ValidationInfo) -> str:
        from .presets import load_vehicle_source

        load_vehicle_source(value, _base_dir(info))  # raises, reported under vehicle.source
        return value

    @field_validator("parameters", mode="before")
    @classmethod
    def _merge_source(cls, value: Any, info: ValidationInfo) -> Any:
        from .presets import load_vehicle_source

        source = info.data.get("source")
        if source is None:  # the source itself failed; its error is reported
            return value if value is not None else {}
        if isinstance(value, (VehicleParameters, ArticulatedParameters)):
            return value
        if value is None:
            value = {}
        if not isinstance(value, dict):
            return value  # let the model report the type
        return _merged(load_vehicle_source(source, _base_dir(info)), value)


def _merged(base: dict, given: dict) -> dict:
    """``base`` with ``given``'s keys over it, nested mappings merged key by key (an
    articulated lorry's ``trailer: {body_mass: ...}`` changes that one entry; a list, such as
    a unit's ``axles``, is replaced whole)."""
    out = dict(base)
    for key, value in given.items():
        old = out.get(key)
        out[key] = _merged(old, value) if isinstance(old, dict) and isinstance(value, dict) else value
    return out


# --------------------------------------------------------------------------------------
# Road roughness
# --------------------------------------------------------------------------------------

RoughnessClass = Literal["A", "B", "C", "D", "E", "F", "G", "H"]


class _RoughnessCommon(StrictModel):
    roughness_class: RoughnessClass = Field(
        "B", description="ISO 8608 road class A..H, giving G(Omega0) at Omega0 = 1 rad/m (thesis 4.4.1) [-]."
    )
    reference_psd: float | None = Field(
        None,
        gt=0,
        le=1.0,
        description="Overrides the class: displacement PSD G(Omega0) at Omega0 = 1 rad/m, one-sided in angular "
        "spatial frequency [m^3]; ISO 8608's Gd(n0) at n0 = 0.1 cycle/m equals this times 1/(2 pi n0^2) = 15.9.",
    )
    min_spatial_frequency: float = Field(
        0.0691, gt=0, le=10, description="Lowest angular spatial frequency simulated, ISO 8608's 0.011 cycle/m [rad/m]."
    )
    max_spatial_frequency: float = Field(
        17.78, gt=0, le=200, description="Highest angular spatial frequency simulated, ISO 8608's 2.83 cycle/m [rad/m]."
    )
    length: float = Field(
        1024.0,
        gt=10,
        le=100000,
        description="Length of the generated road [m]; the profile is periodic with this period "
        "(the vehicle's wheels wrap round past the end).",
    )
    grid_spacing: float = Field(
        0.05, gt=0.001, le=1.0, description="Spacing of the road grid along the road [m]."
    )

    @model_validator(mode="after")
    def _check_band(self):
        if self.max_spatial_frequency <= self.min_spatial_frequency:
            raise ValueError("max_spatial_frequency must exceed min_spatial_frequency")
        cells = self.length / self.grid_spacing
        if abs(cells - round(cells)) > 1e-6 * max(1.0, cells):
            raise ValueError(
                f"length {self.length} m is not a whole number of grid_spacing {self.grid_spacing} m"
            )
        nyquist = 3.141592653589793 / self.grid_spacing
        if self.max_spatial_frequency >= nyquist:
            raise ValueError(
                f"max_spatial_frequency {self.max_spatial_frequency} rad/m is not below the grid's Nyquist "
                f"frequency pi/grid_spacing = {nyquist:.3g} rad/m"
            )
        return self


class SmoothRoad(StrictModel):
    """A perfectly smooth, level road (thesis 4.4 without roughness)."""

    kind: Literal["smooth"] = Field("smooth", description="Road model tag [-].")


class LineRoughness(_RoughnessCommon):
    """Roughness in line: one ISO 8608 profile under both wheel tracks (thesis 4.4.1, eq. 4.44)."""

    kind: Literal["line"] = Field("line", description="Road model tag [-].")


class PlaneRoughness(_RoughnessCommon):
    """Roughness in plane: parallel lines with coherence exp(-rho_r c Omega) (thesis 4.4.2, eq. 4.46-4.51)."""

    kind: Literal["plane"] = Field("plane", description="Road model tag [-].")
    line_spacing: float = Field(0.1, gt=0.01, le=2.0, description="Lateral spacing of the profile lines [m].")
    width: float = Field(
        6.0, gt=0.1, le=40.0, description="Width covered by the lines, centred on Y = 0 [m]; beyond it the edge line is used."
    )
    coherence_decay: float = Field(
        4.0, gt=0, le=50, description="Coherence parameter rho_r of r = exp(-rho_r c Omega), Bogsjo (2008) range 3.1-5.5 [-]."
    )


RoadConfig = Annotated[SmoothRoad | LineRoughness | PlaneRoughness, Field(discriminator="kind")]


# --------------------------------------------------------------------------------------
# Wind
# --------------------------------------------------------------------------------------


class GustConfig(StrictModel):
    """Sharp-edged crosswind gust from zero (or the mean) to ``speed`` (thesis 4.6.1)."""

    speed: float = Field(30.0, ge=0, le=100, description="Gust wind speed added to the mean, normal to the road (its "
                         "peak for a 1-cosine gust) [m/s].")
    start: float = Field(5.0, ge=0, description="Time the gust comes on, after the settling period [s].")
    duration: float = Field(0.5, gt=0, description="Time the gust is held (sharp) or lasts (1-cosine) [s].")
    shape: Literal["sharp", "one_minus_cosine"] = Field(
        "sharp", description="'sharp': on at `speed` for `duration` (the thesis's, after Baker 1986); "
        "'one_minus_cosine': speed (1 - cos(2 pi (t - start) / duration)) / 2, rising smoothly to its peak at "
        "mid-duration and back (the discrete gust of aeronautics and of cross-wind assessments on a mean wind) [-].")
    mean_fraction: float | None = Field(
        None, ge=0, le=5, description="The gust's peak as a fraction of wind.mean_speed, used instead of `speed` (a "
        "gust that scales with the mean wind swept, e.g. 0.5); null: `speed` [-].")

    @model_serializer(mode="wrap")
    def _dump(self, handler: Any) -> Any:
        # the thesis's gust leaves no trace of the newer keys (configs keep their hash)
        data = handler(self)
        if isinstance(data, dict):
            if self.shape == "sharp":
                data.pop("shape", None)
            if self.mean_fraction is None:
                data.pop("mean_fraction", None)
        return data


class KaimalSpectrum(StrictModel):
    """Kaimal spectrum of the along-wind (here: normal to the road) fluctuation u (thesis 4.3.1, eq. 4.34):
    n S(n) / u*^2 = 200 f / (1 + 50 f)^(5/3), f = n z / U(z)."""

    kind: Literal["kaimal"] = Field("kaimal", description="Spectrum tag [-].")


class LumleyPanofskySpectrum(StrictModel):
    """Lumley-Panofsky spectrum of the vertical fluctuation w (thesis 4.3.1, equation 4.35)."""

    kind: Literal["lumley_panofsky"] = Field("lumley_panofsky", description="Spectrum tag [-].")
    form: Literal["literature", "as_printed"] = Field(
        "literature",
        description="'literature': n S / u*^2 = 3.36 f / (1 + 10 f^(5/3)) (Lumley and Panofsky 1964; variance "
        "1.67 u*^2); 'as_printed': 3.36 f / (1 + 10 f)^(5/3) as equation 4.35 prints it (variance 0.50 u*^2) [-].",
    )


class TurbulenceConfig(StrictModel):
    """Stationary Gaussian turbulence along the road by the spectral representation with the
    closed-form triangular coherence factor (thesis 4.3.1, equations 4.29 to 4.33): by its
    AR(1) recursion with single-indexed frequencies (default) or with the thesis's
    double-indexed frequencies."""

    height: float | None = Field(
        None, gt=0.1, le=500, description="Height z at which wind.mean_speed holds and the spectra are evaluated; "
        "null for the wind's (wind.height: the deck's on a bridge, 3 m on the ground); on a bridge it must be the "
        "deck's height (a field at 3 m under a deck 50 m up is refused) [m]."
    )
    roughness_length: float = Field(0.05, gt=0, le=5, description="Terrain roughness length z0 of u* = K U / ln(z/z0) [m].")
    von_karman: float = Field(0.4, gt=0.2, le=0.6, description="Von Karman constant K [-].")
    coherence_decay: float = Field(
        7.0, gt=0, le=50, description="Decay lambda of the coherence exp(-lambda omega Delta / (2 pi U)) (4.31) [-]."
    )
    spacing: float = Field(
        5.0, gt=0, le=500, description="Distance Delta between simulation points along the road [m]. The vehicles "
        "and the deck's nodes are not read between them by interpolation: the field is sampled where it acts, exact "
        "in distribution given its points (wind.sampling; docs/assumptions.md \"The wind the vehicle meets (part "
        "16)\"), so the spacing sets the cost (linear in the points) and what two places share, not the variance.")
    time_step: float = Field(
        0.05, gt=0.001, le=1.0, description="Time step of the simulated histories [s]; the vehicle meets the field at "
        "every RK4 stage and the deck at a quarter of it (the band-limited field's exact values).")
    cutoff_frequency: float | None = Field(
        None, gt=0, description="Highest frequency simulated; null for the Nyquist frequency 1/(2 time_step) [Hz]."
    )
    length: float | None = Field(
        None, gt=0, le=1e5, description="Length of road covered from X = 0; null to cover the run [m]."
    )
    duration: float | None = Field(
        None, gt=0, le=1e5, description="Duration covered from t = 0; null to cover the run [s]. Give length and "
        "duration to let every point of a sweep drive through the same field."
    )
    spectrum_u: KaimalSpectrum = Field(default_factory=KaimalSpectrum, description="Spectrum of u, tag 'kind' [-].")
    spectrum_w: LumleyPanofskySpectrum | None = Field(
        default_factory=LumleyPanofskySpectrum, description="Spectrum of w, tag 'kind'; null for no vertical turbulence [-]."
    )
    method: Literal["recursive", "double_indexed"] = Field(
        "recursive",
        description="Simulation method [-] (4.3.1): 'recursive', single-indexed frequencies k d_omega with the "
        "triangular factor of 4.30 as its recursion along the road and random complex amplitudes, cost linear in "
        "the number of points; 'double_indexed', the thesis's double-indexed frequencies (4.32) with random phases, "
        "cost quadratic in the number of points. Both give the target cross-spectrum S(omega) C^|j-m| (4.29-4.31).",
    )

    @model_validator(mode="after")
    def _cutoff(self):
        nyquist = 0.5 / self.time_step
        if self.cutoff_frequency is not None and self.cutoff_frequency > nyquist * (1 + 1e-9):
            raise ValueError(
                f"cutoff_frequency {self.cutoff_frequency} Hz exceeds the Nyquist frequency {nyquist:g} Hz of time_step"
            )
        return self


class LogProfile(StrictModel):
    """The log law of the neutral surface layer: U(z) = (u* / K) ln(z / z0), the law of the
    turbulence's u* (thesis 4.34c)."""

    kind: Literal["log"] = Field("log", description="Profile tag [-].")
    roughness_length: float | None = Field(
        None, gt=0, le=5, description="Terrain roughness length z0; null for wind.turbulence.roughness_length, or "
        "0.05 m without turbulence [m].")


class PowerProfile(StrictModel):
    """The power law U(z) = U(z_ref) (z / z_ref)^alpha (e.g. alpha 0.16 for open country, 0.12 over
    water; ESDU and codes give it per terrain)."""

    kind: Literal["power"] = Field("power", description="Profile tag [-].")
    exponent: float = Field(0.16, gt=0.05, le=0.6, description="Exponent alpha [-].")


WindProfile = Annotated[LogProfile | PowerProfile, Field(discriminator="kind")]


class WindConfig(StrictModel):
    """The wind (thesis 4.3, 4.6.1): a steady mean, an optional sudden gust and optional
    turbulence, all along one horizontal direction, by default the thesis's crosswind normal to
    the road (``direction``, or the compass ``bearing`` with the ``road_bearing``; docs/config.md
    "Wind direction")."""

    from_side: Literal["right", "left"] = Field(
        "right",
        description="Side the wind blows from, seen by the driver [-]; 'right' makes W1 and W2 the upwind wheels "
        "as in the thesis. With `bearing` and `road_bearing` the bearings decide it (a side given must agree).",
    )
    direction: float | None = Field(
        None, ge=0, le=180,
        description="Angle between the vehicle's direction of travel (+X) and the direction the wind comes from, "
        "turned towards `from_side`: 0 a head wind along the road, 90 the thesis's crosswind normal to the road, "
        "180 a tail wind; null for 90 (docs/config.md \"Wind direction\") [deg].",
    )
    bearing: float | None = Field(
        None, ge=0, lt=360,
        description="Compass bearing the wind comes from (an anemometer's direction, clockwise from north), "
        "given with `road_bearing` instead of `direction`: they decide `direction` and `from_side`; null for none "
        "[deg].",
    )
    road_bearing: float | None = Field(
        None, ge=0, lt=360,
        description="Compass bearing of the road's direction of travel +X (the heading of the forward lanes, "
        "clockwise from north), given with `bearing`; null for none [deg].",
    )
    mean_speed: float = Field(
        0.0, ge=0, le=100,
        description="Steady wind speed, along the wind's direction (normal to the road for the default crosswind) "
        "[m/s].",
    )
    vertical_speed: float = Field(0.0, ge=-50, le=50, description="Steady vertical wind speed, upward positive [m/s].")
    gust: GustConfig | None = Field(
        default_factory=GustConfig, description="Sudden gust on top of the mean; null for none."
    )
    turbulence: TurbulenceConfig | None = Field(
        None, description="Turbulent fluctuations u, w on top of the mean (thesis 4.3.1); null for none."
    )
    onset: float = Field(
        0.0, ge=0, description="Time from which the mean wind and the turbulence act (the thesis: 5.0 s) [s]."
    )
    ramp_time: float = Field(
        0.0, ge=0, le=600, description="The mean wind rises linearly from zero at the onset to its full speed over "
        "this time; 0 for a step [s]."
    )
    air_density: float = Field(1.225, gt=0.5, le=2.0, description="Air density rho [kg/m^3].")
    reference_height: float | None = Field(
        None, gt=0.1, le=500,
        description="Height at which wind.mean_speed is given, e.g. an anemometer's 10 m; the profile carries it "
        "to wind.height, where the wind acts (a gust's speed holds there); null for wind.height itself [m].",
    )
    profile: WindProfile = Field(
        default_factory=LogProfile, description="Mean wind profile from reference_height to the wind's height, tag "
        "'kind': log (z0) or power (alpha) [-].")
    height: float | None = Field(
        None, gt=0.1, le=500,
        description="Height above the ground (or water) where the wind acts on the vehicles and the deck: "
        "wind.mean_speed holds there and the turbulence's spectra are evaluated there; null for the deck's height "
        "on a bridge (bridge.model.deck_level), else wind.turbulence.height, else 3 m (docs/assumptions.md \"The "
        "wind's height\") [m].",
    )

    @model_validator(mode="before")
    @classmethod
    def _bearings(cls, data: Any) -> Any:
        # the bearings decide the direction and the side; a direction or a side given beside them
        # must agree (the resolved config, which writes all three, reads back unchanged)
        if not isinstance(data, dict) or (data.get("bearing") is None and data.get("road_bearing") is None):
            return data
        wind, road = data.get("bearing"), data.get("road_bearing")
        if wind is None or road is None:
            raise ValueError("bearing, road_bearing: they go together (the wind's compass bearing and the "
                             "road's); give both, or `direction` instead")
        if not all(isinstance(b, int | float) and not isinstance(b, bool) and 0 <= b < 360 for b in (wind, road)):
            return data  # (the fields' own validation reports it)
        delta = (float(wind) - float(road)) % 360.0
        side = "right" if delta < 180.0 else "left"
        angle = delta if delta <= 180.0 else 360.0 - delta
        data = dict(data)
        given = data.get("direction")
        if given is not None and not (isinstance(given, int | float) and abs(float(given) - angle) <= 1e-9):
            raise ValueError(f"direction: {given!r}, but bearing {wind:g} and road_bearing {road:g} "
                             f"put the wind at {angle:g} deg to the road; give either the direction or the bearings")
        given = data.get("from_side")
        if given is not None and given != side and angle not in (0.0, 180.0):
            raise ValueError(f"from_side: {given!r}, but bearing {wind:g} and road_bearing {road:g} "
                             f"put the wind on the driver's {side}; leave from_side out or give {side!r}")
        data["direction"] = angle
        if angle not in (0.0, 180.0) or given is None:
            data["from_side"] = side
        return data

    @model_serializer(mode="wrap")
    def _dump(self, handler: Any) -> Any:
        # the crosswind of the thesis leaves no trace of the direction's keys (configs keep their hash)
        data = handler(self)
        if isinstance(data, dict):
            for key in ("direction", "bearing", "road_bearing", "height", "reference_height"):
                if getattr(self, key) is None:
                    data.pop(key, None)
            if self.profile == LogProfile():
                data.pop("profile", None)
        return data

    def speed_factor(self, height: float | None) -> float:
        """U(height) / U(reference_height) of the profile [-]; exactly 1 without a reference
        height (the speeds hold where the wind acts).

        Parameters
        ----------
        height : float or None
            Where the wind acts [m] (:attr:`CaseConfig.wind_height`).
        """
        z_ref = self.reference_height
        if z_ref is None or height is None or height == z_ref:
            return 1.0
        prof = self.profile
        if prof.kind == "power":
            return (height / z_ref) ** prof.exponent
        z0 = self.roughness_length
        return math.log(height / z0) / math.log(z_ref / z0)

    @property
    def roughness_length(self) -> float:
        """z0 of the log profile [m]: the profile's, the turbulence's, or 0.05."""
        prof = self.profile
        if prof.kind == "log" and prof.roughness_length is not None:
            return prof.roughness_length
        return self.turbulence.roughness_length if self.turbulence is not None else 0.05

    @property
    def road_angle(self) -> float:
        """The angle between the direction of travel and the direction the wind comes from,
        turned towards ``from_side`` [deg]: ``direction``, 90 (the crosswind) when null."""
        return 90.0 if self.direction is None else float(self.direction)

    def mirrored(self) -> WindConfig:
        """The wind as a vehicle travelling the other way (-X) sees it: from the other side, at
        180 deg less the angle (a head wind becomes a tail wind); the bearings left out (they are
        the forward lanes')."""
        angle = self.road_angle
        return self.model_copy(update={"from_side": "left" if self.from_side == "right" else "right",
                                       "direction": None if self.direction is None else 180.0 - angle,
                                       "bearing": None, "road_bearing": None})


# --------------------------------------------------------------------------------------
# Aerodynamics
# --------------------------------------------------------------------------------------

CoefficientName = Literal["S", "L", "P", "Y", "R"]
COEFFICIENT_NAMES: tuple[str, ...] = ("S", "L", "P", "Y", "R")


class CoefficientSet(StrictModel):
    """Quasi-steady aerodynamic coefficients as cubic polynomials in yaw (thesis 4.3.3, eq. 4.42-4.43).

    C_i(alpha, beta) = C_i(alpha) + C_i'(alpha) beta, with C_i(alpha) = c0 + c1 alpha + c2 alpha^2
    + c3 alpha^3, alpha the yaw angle in ``yaw_unit`` and beta the incidence in radians.
    """

    name: str = Field("custom", description="Name of the set [-].")
    source: str = Field("", description="Where the numbers come from [-].")
    yaw_unit: Literal["deg", "rad"] = Field("deg", description="Unit of alpha in the polynomials [-].")
    yaw_range: tuple[float, float] = Field(
        (0.0, 90.0), description="Yaw range the fit is valid on; alpha is clipped to it [yaw_unit]."
    )
    coefficients: dict[CoefficientName, list[float]] = Field(
        ..., description="Polynomial constants [c0, c1, c2, c3] per coefficient S, L, P, Y, R [-/yaw_unit^k]."
    )
    beta_derivatives: dict[CoefficientName, list[float]] = Field(
        default_factory=dict,
        description="Constants of C_i'(alpha), the derivative with respect to the incidence beta, same form "
        "[1/rad/yaw_unit^k]; missing ones are zero.",
    )

    @field_validator("coefficients", "beta_derivatives")
    @classmethod
    def _cubic(cls, value: dict[str, list[float]], info: ValidationInfo) -> dict[str, list[float]]:
        for name, constants in value.items():
            if len(constants) != 4:
                raise ValueError(f"{name}: expected 4 polynomial constants [c0, c1, c2, c3], got {len(constants)}")
        if info.field_name == "coefficients":
            missing = [n for n in COEFFICIENT_NAMES if n not in value]
            if missing:
                raise ValueError(f"missing coefficients {missing}; a set needs all of S, L, P, Y, R")
        return value

    @model_validator(mode="after")
    def _range(self):
        if self.yaw_range[1] <= self.yaw_range[0]:
            raise ValueError("yaw_range must be increasing")
        return self


def _load_coefficients(value: Any, info: ValidationInfo) -> Any:
    if isinstance(value, str):
        from .presets import load_coefficient_source

        return load_coefficient_source(value, _base_dir(info))
    return value


class SpatialAverageAdmittance(StrictModel):
    """The vehicle's loads from the turbulence averaged over its length (part 16): the field
    sampled at ``points`` places along the body moving with it (jointly, with the field's own
    cross-spectra) and their mean fed to the quasi-steady loads, where the thesis takes one
    point. The admittance it makes is the field's own coherence over the body (Davenport's
    spatial averaging), with no constant borrowed from another vehicle."""

    kind: Literal["spatial_average"] = Field("spatial_average", description="Admittance tag [-].")
    points: int = Field(5, ge=2, le=16, description="Places along the body the field is sampled at, the centres of "
                        "equal strips of `length` [-].")
    length: float | None = Field(
        None, gt=0, le=60, description="Length averaged over, centred on the centre of gravity; null for the "
        "vehicle's reference_length L_v [m].")


class FirstOrderAdmittance(StrictModel):
    """Baker's one-parameter aerodynamic weighting function (Baker 2010; Sterling et al. 2009):
    the turbulence reaches the loads through X(n) = 1 / (1 + i n / a), n = f L / U_rel the
    reduced frequency on the length L and the mean relative wind speed, i.e. an exponential
    weighting function of time constant L / (2 pi a U_rel). cw carries no measured ``decay`` for
    any road vehicle: it is the user's, from tests of their vehicle (docs/assumptions.md)."""

    kind: Literal["first_order"] = Field("first_order", description="Admittance tag [-].")
    decay: float = Field(..., gt=0, le=100, description="a: the reduced frequency f L / U_rel at which |X|^2 = 1/2 "
                         "(the weighting function's decay constant) [-].")
    length: float | None = Field(
        None, gt=0, le=60, description="Length L of the reduced frequency; null for the vehicle's reference_length "
        "L_v [m].")


VehicleAdmittance = Annotated[SpatialAverageAdmittance | FirstOrderAdmittance, Field(discriminator="kind")]


class AerodynamicsConfig(StrictModel):
    """Aerodynamic coefficient sets of the vehicle (thesis 4.3.3, 6.5) and how its loads take
    the turbulence (quasi-steady at one point as in the thesis, or through an admittance)."""

    vehicle: CoefficientSet = Field(
        "ground",  # type: ignore[arg-type]
        description="Coefficient set of the vehicle: preset name ('ground' = Table 4.1, 'deck' = Table 6.4, the "
        "others `cw vehicles` lists), the path of a YAML or CSV file (docs/presets.md), or the set inline; when not "
        "given, the vehicle file's own `aerodynamics.vehicle`, else 'ground' [-].",
        json_schema_extra=or_string("ground", "deck", what="a preset ('ground', 'deck') or a YAML / CSV file's path"),
    )
    vehicle_on_deck: CoefficientSet = Field(
        "deck",  # type: ignore[arg-type]
        description="Coefficient set of the vehicle moving on a bridge deck (thesis 6.5, Table 6.4), used when "
        "bridge.crossing.vehicle_coefficients is 'deck'; same forms as `vehicle`; when not given, the vehicle "
        "file's own `aerodynamics.vehicle_on_deck`, else 'deck' [-].",
        json_schema_extra=or_string("deck", "ground", what="a preset ('ground', 'deck') or a YAML / CSV file's path"),
    )

    trailer: CoefficientSet | None = Field(
        None, description="An articulated lorry's semi-trailer's coefficient set (its `vehicle` set is then the "
        "tractor's); same forms as `vehicle`; when not given, the vehicle file's own `aerodynamics.trailer`; null "
        "for a rigid vehicle [-].")
    trailer_on_deck: CoefficientSet | None = Field(
        None, description="The semi-trailer's set on a bridge deck; when not given, the vehicle file's own "
        "`aerodynamics.trailer_on_deck`, else `trailer` [-].")

    admittance: VehicleAdmittance | None = Field(
        None, description="How the vehicle's loads take the turbulence, tag 'kind': null for the thesis's "
        "quasi-steady loads on the wind at one point (4.3.3); 'spatial_average' the field averaged over the body; "
        "'first_order' Baker's weighting function (docs/config.md \"Vehicle aerodynamic admittance\") [-].")

    @field_validator("vehicle", "vehicle_on_deck", "trailer", "trailer_on_deck", mode="before")
    @classmethod
    def _resolve(cls, value: Any, info: ValidationInfo) -> Any:
        return value if value is None else _load_coefficients(value, info)

    @model_serializer(mode="wrap")
    def _dump(self, handler: Any) -> Any:
        # no admittance, no trailer leave no trace (the config hash of every config written
        # before they existed)
        data = handler(self)
        if isinstance(data, dict):
            for key in ("admittance", "trailer", "trailer_on_deck"):
                if getattr(self, key) is None:
                    data.pop(key, None)
        return data


def check_vehicle_type(ref: str, base_dir=None) -> None:
    """Check a traffic vehicle type as a run takes it: its parameters (a ``VehicleConfig`` of
    that source) and the coefficient sets its file names for itself (its ``aerodynamics``, each
    loaded and validated: a NaN constant, a missing CSV), the checks ``vehicle.source`` gets
    (part 15). Installed as one of :data:`crosswind_cli.config.traffic.TYPE_CHECKS`, run for
    every type ``traffic.vehicles[i].type``, a stream's ``mix`` and ``traffic.drivers`` name.

    Raises
    ------
    ValueError
        Naming the type, the key inside it and the problem.
    """
    from pydantic import ValidationError

    from .presets import load_vehicle_aerodynamics

    ctx = {"base_dir": base_dir}
    own = load_vehicle_aerodynamics(ref, base_dir)
    checks = [("", lambda: VehicleConfig.model_validate({"source": ref}, context=ctx))]
    if own:
        checks.append(("aerodynamics.", lambda: AerodynamicsConfig.model_validate(own, context=ctx)))
    for prefix, validate in checks:
        try:
            validate()
        except ValidationError as exc:
            problems = []
            for err in exc.errors():
                loc = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in err.get("loc", ())).lstrip(".")
                line = f"{prefix}{loc}: {err.get('msg', 'invalid').removeprefix('Value error, ')}"
                if "input" in err and not isinstance(err["input"], dict | list):
                    line += f" (got {err['input']!r})"
                problems.append(line)
            raise ValueError(f"vehicle type {ref!r}: " + "; ".join(problems)) from None
    if VehicleConfig.model_validate({"source": ref}, context=ctx).articulated:
        raise ValueError(f"vehicle type {ref!r}: an articulated lorry is not in traffic yet (it runs alone on the "
                         "ground, past towers and crossing the bridge: vehicle.source); give a rigid type")


# --------------------------------------------------------------------------------------
# Assessment
# --------------------------------------------------------------------------------------


class Thresholds(StrictModel):
    """Accident criteria (thesis 4.6.1, after Baker 1986 and Cheli et al. 2006)."""

    ltr: float = Field(0.9, gt=0, le=1.0, description="Overturning when |LTR| exceeds this [-].")
    lateral_deviation: float = Field(
        0.5, gt=0, le=10,
        description="Course deviation when the cg's lateral displacement from its reference "
        "(assessment.deviation_reference) exceeds this [m].",
    )
    yaw: float = Field(0.2, gt=0, le=3.2, description="Rotation accident when |yaw| exceeds this [rad].")
    wheel_load: float = Field(0.0, ge=0, description="Wheel unloading when a wheel's normal force falls to or below this [N].")


class AssessmentConfig(StrictModel):
    """Where and how the safety criteria are evaluated (thesis 4.6.1, 8.5)."""

    window: Literal["gust", "all", "towers"] | tuple[float, float] = Field(
        "gust",
        description="Assessment window: 'gust' (the gust's on-time), 'all' (the whole run), 'towers' (while the cg "
        "is within towers.window_widths tower widths around a tower, thesis 8.5) or [start, end] [s].",
    )
    thresholds: Thresholds = Field(default_factory=Thresholds, description="Criteria thresholds (units per key).")
    deviation_reference: Literal["window_entry", "lane_centre"] = Field(
        "window_entry",
        description="What the course deviation is measured from: 'window_entry', the cg's lateral position on "
        "entering the assessment window (each tower's window its own), i.e. the deviation the gust or the tower "
        "causes (Baker 1986, thesis 4.6.1); 'lane_centre', the lane centre, so that a steady offset held before "
        "the window counts too. The offset from the lane centre is always reported as max_lane_offset [-].",
    )
    lane_width: float = Field(
        3.75,
        gt=0.5,
        le=10.0,
        description="Width of the vehicle's lane: a vehicle whose cg leaves the lane (offset beyond half of it) "
        "before the assessment window is reported as lost, and its comfort is not evaluated [m].",
    )

    @field_validator("window")
    @classmethod
    def _window(cls, value):
        if isinstance(value, tuple) and not (0 <= value[0] < value[1]):
            raise ValueError("window [start, end] needs 0 <= start < end")
        return value


class ComfortConfig(StrictModel):
    """Ride comfort at the driver's seat by ISO 2631-1:1997 (thesis 2.5.2, 4.6.2)."""

    enabled: bool = Field(False, description="Evaluate ride comfort in every run and sweep point [-].")
    start_distance: float = Field(
        1000.0, ge=0, description="Start of the evaluation window, distance driven from the start (4.7.3) [m]."
    )
    end_distance: float | None = Field(
        None, gt=0, description="End of the evaluation window; null for the end of the run [m]."
    )
    k_y: float = Field(1.0, gt=0, le=10, description="Multiplying factor k_y of a_wy in a_v (4.55) [-].")
    k_z: float = Field(1.0, gt=0, le=10, description="Multiplying factor k_z of a_wz in a_v (4.55) [-].")
    method: Literal["weighting", "bands"] = Field(
        "weighting",
        description="'weighting': the standard's transfer functions applied to the spectrum; 'bands': "
        "one-third-octave band r.m.s. times the weighting at the band centre, summed (2.5.2) [-].",
    )

    @model_validator(mode="after")
    def _window(self):
        if self.end_distance is not None and self.end_distance <= self.start_distance:
            raise ValueError("end_distance must exceed start_distance")
        return self


# --------------------------------------------------------------------------------------
# Sweeps
# --------------------------------------------------------------------------------------


class ValueRange(StrictModel):
    """An inclusive arithmetic range start, start + step, ..., stop (the swept values of the
    parameter studies, e.g. thesis 4.7.2)."""

    start: float | str = Field(..., description="First value [unit of the swept key; speeds accept km/h strings].")
    stop: float | str = Field(..., description="Last value, included when on the grid [same unit].")
    step: float | str = Field(..., description="Increment, positive [same unit].")


class SweepParameter(StrictModel):
    """One swept config key, by dotted path, with its values (e.g. the gust speeds of thesis
    4.7.2)."""

    path: str = Field(..., description="Dotted path of the config key, e.g. 'wind.gust.speed' [-].")
    values: list[Any] | None = Field(None, description="Explicit values [unit of the key].")
    range: ValueRange | None = Field(None, description="Values as a range [unit of the key].")

    @model_validator(mode="after")
    def _one(self):
        if (self.values is None) == (self.range is None):
            raise ValueError("give exactly one of 'values' or 'range'")
        if self.values is not None and len(self.values) == 0:
            raise ValueError("'values' is empty")
        return self


class GridSweep(StrictModel):
    """Every combination (or the zip) of the swept parameters' values (cw's own study; the
    thesis's parameter studies, e.g. 4.7.1, vary one key at a time)."""

    kind: Literal["grid"] = Field("grid", description="Sweep kind tag [-].")
    parameters: list[SweepParameter] = Field(..., min_length=1, description="Swept keys and their values.")
    combine: Literal["product", "zip"] = Field("product", description="Cartesian product or element-wise zip [-].")
    max_points: int = Field(
        20_000, ge=1, le=100_000_000,
        description="Most points the sweep may plan (refused beyond, with the count); raise it for a larger study [-].",
    )


Criterion = Literal[CRITERIA + COMBINATION_CRITERIA]  # the names of constants.CRITERIA and COMBINATION_CRITERIA
ALL_CRITERIA: tuple[str, ...] = CRITERIA  # the default searched (a rigid vehicle's); jackknife when named


class CriticalComparison(StrictModel):
    """A second critical sweep of the same outer values on a variant of the config, written
    beside the first (e.g. the open ground against a tower passage, thesis 8.6.4, Figure 8.28)."""

    group: str = Field(
        "critical_ground", pattern=r"^critical_[a-z0-9_]+$",
        description="Results group of the comparison, 'critical_<name>'; its points go to '/points_<name>' [-].",
    )
    label: str = Field("on the open ground", description="What the comparison is, for tables and plots [-].")
    set: dict[str, Any] = Field(
        default_factory=dict, description="Dotted-path overrides that make the comparison's config [-]."
    )
    outer_path: str | None = Field(
        None, description="The comparison's outer parameter, taking the same values; null for the same path [-]."
    )

    @model_validator(mode="after")
    def _no_nested_comparisons(self):
        # (comparisons in a comparison were silently ignored: a comparison has none of its own)
        for key in self.set:
            if key == "sweep" or str(key) == "sweep.comparisons" or str(key).startswith("sweep.comparisons."):
                raise ValueError(f"set: {key!r}: a comparison has no comparisons of its own and does not replace "
                                 "the sweep (it may set the sweep's realisations or search; comparisons go in "
                                 "sweep.comparisons of the main config)")
        return self


SEARCHED_QUANTITY: dict[str, tuple[str, str]] = {
    "vehicle.speed": ("accident_vehicle_speed", "km/h"),
    "wind.gust.speed": ("accident_wind_speed", "m/s"),
    "wind.mean_speed": ("accident_wind_speed", "m/s"),
}
"""The keys a critical sweep can search (``sweep.search.path``) and what its table then holds:
the columns' name (``<name>_<criterion>``) and unit."""


class CriticalSearch(StrictModel):
    """The key a critical sweep searches, for each outer value, for the lowest value at which
    each criterion fails: the vehicle speed (the thesis's accident vehicle speed, 4.7.2) or a
    wind speed (the accident wind speed at a given vehicle speed, the inverse table). The search
    takes a larger value as the more dangerous one (docs/assumptions.md)."""

    path: Literal["vehicle.speed", "wind.gust.speed", "wind.mean_speed"] = Field(
        ..., description="Dotted path of the searched key: the vehicle speed, the gust's or the steady wind's speed [-]."
    )
    range: ValueRange = Field(
        ..., description="Coarse grid scanned for the first failure [m/s; speed strings such as '20 km/h' accepted]."
    )
    resolution: float | str = Field(
        ..., description="Bisection resolution of the accident value [m/s; speed strings such as '1 km/h' accepted].",
    )

    @field_validator("resolution")
    @classmethod
    def _positive(cls, value: float | str) -> float | str:
        from .units import parse_speed

        if not parse_speed(value) > 0:
            raise ValueError(f"must be positive, got {value!r}")
        return value


class CriticalSweep(StrictModel):
    """Accident vehicle speed for each value of an outer parameter (thesis 4.7.2, Figure 4.30),
    or, with ``search``, the accident value of another key (e.g. the accident wind speed for
    each vehicle speed)."""

    kind: Literal["critical"] = Field("critical", description="Sweep kind tag [-].")
    outer: SweepParameter = Field(
        default_factory=lambda: SweepParameter(path="wind.gust.speed", values=[10, 15, 20, 25, 30]),
        description="Outer parameter, by default the gust speed [unit of the key].",
    )
    vehicle_speed: ValueRange = Field(
        default_factory=lambda: ValueRange(start="20 km/h", stop="150 km/h", step="5 km/h"),
        description="Coarse grid of vehicle speeds scanned for the first failure [m/s or km/h strings].",
    )
    resolution: Speed = Field(
        from_kmh(1.0), gt=0, description="Bisection resolution of the accident vehicle speed [m/s; accepts '1 km/h']."
    )
    search: CriticalSearch | None = Field(
        None,
        description="The searched key, its coarse grid and resolution, e.g. {path: wind.gust.speed, range: {start: 5, "
        "stop: 40, step: 2.5}, resolution: 0.1}: the table then holds the accident wind speed [m/s] for each outer "
        "value (e.g. outer vehicle.speed); null searches the vehicle speed over `vehicle_speed` to `resolution` "
        "(give either, not both) [-].",
    )
    criteria: list[Criterion] = Field(
        default_factory=lambda: list(ALL_CRITERIA), min_length=1, description="Criteria searched [-]."
    )
    label: str = Field("", description="What the main sweep is, for tables and plots (e.g. 'passing the tower') [-].")
    max_points: int = Field(
        20_000, ge=1, le=100_000_000,
        description="Most points the sweep may plan (refused beyond, with the count); raise it for a larger study [-].",
    )
    comparisons: list[CriticalComparison] = Field(
        default_factory=list,
        max_length=8,
        description="Further critical sweeps of the same outer values on variants of the config, each written "
        "beside the first (units per key); `comparison: {...}` is accepted for a single one.",
    )
    realisations: int = Field(
        1,
        ge=1,
        le=200,
        description="Realisations of the random inputs (the road, and the turbulent wind where there is one): each "
        "runs its own accident-speed search; the table gives the median accident speed across them and the band "
        "between the `band` quantiles. 1 is the single-realisation table [-].",
    )
    band: tuple[float, float] = Field(
        (0.1, 0.9),
        description="Lower and upper quantiles of the accident speeds across realisations that the table reports "
        "as the band (empirical, inverted CDF; 'none in range' counts as above every speed) [-].",
    )
    baseline: Literal["no_wind", "none"] = Field(
        "no_wind",
        description="'no_wind': every accident found is run again without wind (no mean wind, gust or turbulence; "
        "the same road and seed), and a criterion that fails there too is reported as failing without wind "
        "(status fails_without_wind, no accident value): it is the road's or the driver's, not the wind's; 'none' "
        "skips the check [-].",
    )

    @model_validator(mode="before")
    @classmethod
    def _single_comparison(cls, data: Any) -> Any:
        if isinstance(data, dict) and "comparison" in data:
            data = dict(data)
            single = data.pop("comparison")
            if "comparisons" in data:
                raise ValueError("give either 'comparison' or 'comparisons', not both")
            data["comparisons"] = [] if single is None else [single]
        return data

    @model_validator(mode="before")
    @classmethod
    def _vehicle_speed_search(cls, data: Any) -> Any:
        # `search` of the vehicle speed is the default search: written either way, one config
        # (the same resolved YAML and hash)
        if not isinstance(data, dict) or data.get("search") is None:
            return data
        given = [k for k in ("vehicle_speed", "resolution") if k in data]
        if given:
            raise ValueError(f"give the searched key's grid either as `search` or as `vehicle_speed` and "
                             f"`resolution` (the vehicle speed's), not both ({', '.join(given)} given with search)")
        search = data["search"]
        if isinstance(search, CriticalSearch):
            search = search.model_dump()
        if not (isinstance(search, dict) and search.get("path") == "vehicle.speed"
                and set(search) == {"path", "range", "resolution"}):
            return data  # another key searched, or a search the field's own validation reports on
        data = {k: v for k, v in data.items() if k != "search"}
        data["vehicle_speed"] = search["range"]
        data["resolution"] = search["resolution"]
        return data

    @model_serializer(mode="wrap")
    def _dump(self, handler: Any) -> Any:
        # the default search leaves no trace (the resolved YAML and config hash of every
        # critical sweep written before `search` existed are unchanged); another search
        # leaves out the vehicle-speed grid it does not use
        data = handler(self)
        if isinstance(data, dict):
            if self.baseline == "no_wind":  # (the default: configs keep their hash)
                data.pop("baseline", None)
            if self.search is None:
                data.pop("search", None)
            else:
                data.pop("vehicle_speed", None)
                data.pop("resolution", None)
        return data

    @model_validator(mode="after")
    def _check(self):
        lo, hi = self.band
        if not 0.0 <= lo < 0.5 < hi <= 1.0:
            raise ValueError(f"band {list(self.band)}: needs 0 <= low < 0.5 < high <= 1")
        groups = [c.group for c in self.comparisons]
        if len(set(groups)) != len(groups):
            raise ValueError(f"comparisons: every comparison needs its own group, got {groups}")
        return self


class FragilityGroup(StrictModel):
    """One family of fragility curves in a fragility sweep with groups (part 17: one vehicle class
    in one wind direction sector of a site): dotted-path overrides of the case, and its own
    vehicle speeds."""

    name: str = Field(..., min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$",
                      description="The group's name, unique; its table is /fragility_<name> [-].")
    set: dict[str, Any] = Field(..., min_length=1, description="Dotted-path overrides that make the group's case, "
                                "e.g. {vehicle.source: van, wind.bearing: 30}; every group sets the same keys "
                                "[unit of each key].")
    vehicle_speeds: list[Speed] | None = Field(
        None, min_length=1, max_length=20,
        description="The group's vehicle speeds; null for the sweep's vehicle_speeds [m/s; accepts '80 km/h'].")

    @field_validator("set")
    @classmethod
    def _keys(cls, value: dict[str, Any]) -> dict[str, Any]:
        for key in value:
            if key == "vehicle.speed" or key == "sweep" or str(key).startswith("sweep."):
                raise ValueError(f"{key!r}: a group sets neither the vehicle speed (its vehicle_speeds) nor the sweep")
            if isinstance(value[key], dict | list):
                raise ValueError(f"{key!r}: a group's value is a number or a string (a point id holds it)")
        return value


class FragilitySweep(StrictModel):
    """Monte Carlo accident fragility (thesis 9.2, point 4): for each vehicle speed and mean
    wind speed, N turbulent wind realisations; the probability of each accident with its
    binomial confidence interval and a lognormal fragility curve per criterion."""

    kind: Literal["fragility"] = Field("fragility", description="Sweep kind tag [-].")
    wind: SweepParameter = Field(
        default_factory=lambda: SweepParameter(path="wind.mean_speed", values=[10, 15, 20, 25]),
        description="The wind-speed parameter the curves are drawn against [unit of the key].",
    )
    vehicle_speeds: list[Speed] = Field(
        default_factory=lambda: [from_kmh(80)], min_length=1, max_length=20,
        description="Vehicle speeds, one family of curves each [m/s; accepts '80 km/h'].",
    )
    realisations: int = Field(100, ge=2, le=100000, description="Turbulent realisations per wind and vehicle speed [-].")
    max_points: int = Field(
        20_000, ge=1, le=100_000_000,
        description="Most points the sweep may plan (refused beyond, with the count); raise it for a larger study [-].",
    )
    vary_road: bool = Field(
        False, description="Draw a new road roughness for every realisation too; false keeps the case's road "
        "(common) and varies the wind only [-]."
    )
    criteria: list[Criterion] = Field(
        default_factory=lambda: ["overturning", "course_deviation"], min_length=1, description="Criteria [-]."
    )
    confidence: float = Field(0.95, gt=0.5, lt=1.0, description="Level of the Clopper-Pearson intervals [-].")
    probability_levels: list[Annotated[float, Field(gt=0, lt=1)]] = Field(
        default_factory=lambda: [0.1, 0.5], min_length=1,
        description="Accident probabilities whose wind speed the table reports [-].",
    )
    groups: list[FragilityGroup] = Field(
        default_factory=list, max_length=2000,
        description="Families of curves, each the case with its own overrides and vehicle speeds (a site's "
        "classes x sectors, part 17); empty: the case itself [-].",
    )

    @model_validator(mode="after")
    def _groups(self):
        if not self.groups:
            return self
        names = [g.name for g in self.groups]
        if len(set(names)) != len(names):
            dup = next(n for n in names if names.count(n) > 1)
            raise ValueError(f"groups: the name {dup!r} is given twice; each group's name is unique")
        keys = list(self.groups[0].set)
        for i, g in enumerate(self.groups):
            if list(g.set) != keys:
                raise ValueError(f"groups[{i}].set: keys {list(g.set)}, groups[0] sets {keys}: every group sets the "
                                 "same keys, in the same order (they are the points' columns)")
            if self.wind.path in g.set:
                raise ValueError(f"groups[{i}].set: {self.wind.path!r} is the swept wind")
        return self


SweepConfig = Annotated[GridSweep | CriticalSweep | FragilitySweep, Field(discriminator="kind")]


# --------------------------------------------------------------------------------------
# The case
# --------------------------------------------------------------------------------------


GROUND_WIND_HEIGHT = 3.0
"""Where the wind acts on a vehicle on open ground when the config does not say [m]: the
height of the ground turbulence fields of the thesis's chapter 4 as cw has read them
(studies/comfort_speed_ground.yaml: the thesis does not state it)."""

DECK_HEIGHT_TOLERANCE = 5.0
"""How far a given turbulence height may lie from the deck's (a vehicle's height above the
deck, the deck's depth) before it contradicts it [m]."""


class CaseConfig(StrictModel):
    """A cw case: one simulation (the vehicle on the ground, thesis chapter 4; crossing a bridge,
    chapter 6; passing towers, chapter 8; or the bridge alone, 6.4), and optionally the sweep
    that varies it."""

    seed: int = Field(20140101, ge=0, le=2**63 - 1, description="Root random seed of the case [-].")
    seed_mode: Literal["common", "per_point"] = Field(
        "common",
        description="'common': every sweep point sees the same random road (common random numbers); "
        "'per_point': each point's streams derive from the seed and the point's id [-].",
    )
    simulation: SimulationConfig = Field(default_factory=SimulationConfig, description="Time integration.")
    vehicle: VehicleConfig | None = Field(
        default_factory=VehicleConfig, description="The vehicle; null for the bridge alone under wind (needs `bridge`)."
    )
    driver: DriverConfig = Field(default_factory=DriverConfig, description="The driver model.")
    road: RoadConfig = Field(default_factory=LineRoughness, description="Road surface model, tag 'kind'.")
    wind: WindConfig = Field(default_factory=WindConfig, description="Crosswind.")
    aerodynamics: AerodynamicsConfig = Field(default_factory=AerodynamicsConfig, description="Aerodynamic coefficients.")
    assessment: AssessmentConfig = Field(default_factory=AssessmentConfig, description="Safety assessment.")
    comfort: ComfortConfig = Field(default_factory=ComfortConfig, description="Ride comfort (ISO 2631-1).")
    bridge: BridgeConfig | None = Field(None, description="The long-span bridge (thesis 6.3); null on the ground.")
    towers: TowersConfig | None = Field(
        None, description="Bridge towers the vehicle passes and their shielding (thesis 8.4); null for none."
    )
    traffic: TrafficConfig | None = Field(
        None, description="Several vehicles at once on the bridge (part 12): lanes, vehicles, streams; needs `bridge` "
        "and `vehicle: null` (units per key)."
    )
    sweep: SweepConfig | None = Field(None, description="The study the sweep command runs; tag 'kind'.")

    @model_validator(mode="before")
    @classmethod
    def _vehicle_aerodynamics(cls, data: Any, info: ValidationInfo) -> Any:
        # the vehicle file's own coefficient sets where the config gives none (docs/presets.md)
        from .presets import with_vehicle_aerodynamics

        return with_vehicle_aerodynamics(data, _base_dir(info), VehicleConfig.model_fields["source"].default)

    @model_validator(mode="after")
    def _consistency(self):
        dt = self.simulation.time_step
        if dt >= self.run_duration():
            raise ValueError(f"simulation.time_step: {dt:g} s is not shorter than the run "
                             f"({self.run_duration():g} s, simulation.duration or distance / vehicle.speed)")
        _check_driver_delay("driver", self.driver, dt)
        if self.assessment.window == "gust" and self.wind.gust is None:
            raise ValueError("assessment.window is 'gust' but wind.gust is null; give an explicit [start, end] window")
        if self.assessment.window == "towers" and (self.towers is None or self.vehicle is None):
            raise ValueError("assessment.window is 'towers' but the config has no towers (or no vehicle)")
        if self.towers is not None:
            if self.towers.positions == "pylons" and (self.bridge is None or self.bridge.model.kind != "cable_stayed"):
                raise ValueError("towers.positions: 'pylons' needs a cable_stayed bridge; give the tower positions [m]")
        start, end = self.window_bounds()
        if start >= self.run_duration():
            raise ValueError(
                f"the assessment window starts at {start} s, not before the end of the run at {self.run_duration():g} s"
            )
        if self.traffic is not None:
            if self.bridge is None:
                raise ValueError("traffic needs a bridge (the vehicles cross it)")
            if self.vehicle is not None:
                raise ValueError("traffic: set vehicle: null (each vehicle of the traffic names its type and speed)")
            if self.sweep is not None:
                raise ValueError("traffic: a sweep of traffic runs is not supported (a point's metrics are one "
                                 "vehicle's); run each case with `cw run`, or from Python with Case.with_values")
            if self.simulation.distance is not None:
                raise ValueError("traffic: simulation.distance is one vehicle's; give simulation.duration (the run's "
                                 "length in time) and set distance: null")
            for where, drv in self.traffic.all_drivers():
                _check_driver_delay(where, drv, dt)
        if self.vehicle is None:
            if self.bridge is None:
                raise ValueError("vehicle: null needs a bridge (the bridge alone under wind)")
            if self.comfort.enabled and self.traffic is None:
                raise ValueError("comfort.enabled needs a vehicle")
            if self.sweep is not None and self.sweep.kind in ("critical", "fragility"):
                raise ValueError(f"a {self.sweep.kind} sweep needs a vehicle")
        if self.sweep is not None and self.sweep.kind == "fragility" and self.wind.turbulence is None:
            raise ValueError("a fragility sweep draws turbulent realisations: give wind.turbulence")
        if self.comfort.enabled and self.vehicle is not None:  # (traffic: over the deck, per vehicle)
            distance = self.vehicle.speed * self.end_time()
            end = self.comfort.end_distance if self.comfort.end_distance is not None else distance
            if end > distance * (1 + 1e-9) or self.comfort.start_distance >= end:
                raise ValueError(
                    f"comfort.start_distance, comfort.end_distance: the window {self.comfort.start_distance:g}-{end:g} m does not lie within the run's "
                    f"{distance:.6g} m (simulation.distance or duration x speed)"
                )
        if self.wind.turbulence is not None and self.wind.mean_speed <= 0:
            raise ValueError("wind.turbulence needs a positive wind.mean_speed (the spectra scale with it)")
        self._check_articulated()
        return self

    def _check_articulated(self) -> None:
        """What an articulated lorry needs of the case, and a rigid vehicle must not be given."""
        aero = self.aerodynamics
        if self.vehicle is None or not self.vehicle.articulated:
            for key in ("trailer", "trailer_on_deck"):
                if getattr(aero, key) is not None:
                    raise ValueError(f"aerodynamics.{key}: the vehicle ({self.vehicle.source if self.vehicle else 'none'}) "
                                     "has no semi-trailer; give it only for an articulated lorry")
            return
        if aero.trailer is None:
            raise ValueError(f"aerodynamics.trailer: the articulated lorry ({self.vehicle.source}) needs its "
                             "semi-trailer's coefficient set (its file names none)")
        if aero.trailer_on_deck is None:
            aero.trailer_on_deck = aero.trailer
        if self.aerodynamics.admittance is not None:
            raise ValueError("aerodynamics.admittance: the articulated lorry takes its loads quasi-steadily on the "
                             "wind at each unit (the thesis's, 4.3.3); give admittance: null")

    @model_validator(mode="after")
    def _heights(self):
        # the turbulence is evaluated where the wind acts: on a bridge the deck's height (part 16)
        wind, turb = self.wind, self.wind.turbulence
        prof = wind.profile
        if (prof.kind == "log" and prof.roughness_length is not None and turb is not None
                and prof.roughness_length != turb.roughness_length):
            raise ValueError(f"wind.profile.roughness_length: {prof.roughness_length:g} m, but "
                             f"wind.turbulence.roughness_length is {turb.roughness_length:g} m: one terrain has one "
                             "z0; give it once (the profile takes the turbulence's when null)")
        if wind.reference_height is not None and prof.kind == "log":
            z0 = wind.roughness_length
            for key, z in (("wind.reference_height", wind.reference_height), ("wind.height", self.wind_height)):
                if z is not None and z <= z0:
                    raise ValueError(f"{key}: {z:g} m is not above the roughness length z0 = {z0:g} m of the log "
                                     "profile")
        if turb is None:
            return self
        deck = self.bridge.model.deck_level if self.bridge is not None else None
        z = self.wind_height
        if turb.height is None:
            if z is None:
                raise ValueError("wind.turbulence.height: the deck's height is not known (bridge.model.deck_level is "
                                 "null for a bridge of the user's FE or modes file) and the turbulence is evaluated "
                                 "there; give bridge.model.deck_level or wind.height [m]")
            turb.height = z  # the resolved config states the height the spectra use
        elif self.wind.height is not None and turb.height != self.wind.height:
            raise ValueError(f"wind.turbulence.height: {turb.height:g} m, but wind.height says the wind acts at "
                             f"{self.wind.height:g} m; give one of them")
        elif self.wind.height is None and deck is not None and abs(turb.height - deck) > DECK_HEIGHT_TOLERANCE:
            raise ValueError(f"wind.turbulence.height: {turb.height:g} m, but the deck is {deck:g} m up "
                             "(bridge.model.deck_level) and its wind and the vehicles' on it act there (a field at "
                             f"{turb.height:g} m has another intensity); leave turbulence.height out to follow the "
                             "deck, or set wind.height to say where the wind acts")
        return self

    @property
    def mean_wind_speed(self) -> float:
        """The mean wind speed where the wind acts (:attr:`wind_height`) [m/s]: ``wind.mean_speed``
        carried by ``wind.profile`` from ``wind.reference_height``; ``wind.mean_speed`` itself
        without a reference height."""
        factor = self.wind.speed_factor(self.wind_height)
        return self.wind.mean_speed if factor == 1.0 else self.wind.mean_speed * factor

    @property
    def wind_height(self) -> float | None:
        """Where the wind acts on the vehicles and the deck [m]: ``wind.height``; else on a bridge
        the deck's (``bridge.model.deck_level``, then ``wind.turbulence.height``); on the ground
        ``wind.turbulence.height``, else 3 m (the height of the thesis's ground turbulence
        fields, docs/assumptions.md); None on a bridge of unknown deck level without either."""
        if self.wind.height is not None:
            return self.wind.height
        turb = self.wind.turbulence
        given = turb.height if turb is not None else None
        if self.bridge is not None:
            deck = self.bridge.model.deck_level
            return deck if deck is not None else given
        return given if given is not None else GROUND_WIND_HEIGHT

    @model_serializer(mode="wrap")
    def _dump(self, handler: Any) -> Any:
        # a case without traffic leaves no trace of the key (the resolved YAML and config hash
        # of every config written before traffic existed are unchanged)
        data = handler(self)
        if isinstance(data, dict) and self.traffic is None:
            data.pop("traffic", None)
        return data

    def window_bounds(self) -> tuple[float, float]:
        """Start and end of the assessment window [s]."""
        if self.assessment.window == "gust":
            gust = self.wind.gust
            return (gust.start, gust.start + gust.duration)
        if self.assessment.window == "all":
            return (0.0, self.run_duration())
        if self.assessment.window == "towers":
            # nominal times (cg at the vehicle speed from X = 0) of the first window's start and
            # the last one's end; the run itself selects by the cg's position
            half = 0.5 * self.towers.window_widths * self.towers.width
            xs = self.tower_positions()
            v = self.vehicle.speed
            return (max(0.0, (xs[0] - half) / v), (xs[-1] + half) / v * 1.01)
        return tuple(self.assessment.window)  # type: ignore[return-value]

    def tower_positions(self) -> list[float]:
        """Tower centres along the road from the start [m]; 'pylons' resolved on the bridge."""
        if self.towers is None:
            return []
        if self.towers.positions != "pylons":
            return list(self.towers.positions)
        m = self.bridge.model
        x0 = self.bridge.crossing.approach_length
        return [x0 + m.side_span, x0 + m.side_span + m.main_span]

    def run_duration(self) -> float:
        """Simulated time before any early stop: distance / speed when a distance is given [s]."""
        if self.simulation.distance is not None and self.vehicle is not None:
            return self.simulation.distance / self.vehicle.speed
        return self.simulation.duration

    def end_time(self) -> float:
        """Time at which a run stops [s]."""
        end = self.run_duration()
        if self.simulation.stop_after_window:
            end = min(end, self.window_bounds()[1])
        return end


def _check_driver_delay(where: str, driver: DriverConfig, dt: float) -> None:
    """The driver's reaction time a whole number of time steps, and at least one for the
    preview driver's lag (it advances the lagged angle from the delayed history)."""
    if not driver.enabled:
        return
    steps = driver.reaction_time / dt
    if abs(steps - round(steps)) > 1e-6:
        raise ValueError(f"{where}.reaction_time {driver.reaction_time} s is not a whole number of "
                         f"simulation.time_step {dt} s steps")
    if driver.model == "preview" and driver.preview.neuromuscular_lag > 0 and round(steps) < 1:
        raise ValueError(f"{where}.reaction_time: the preview driver's neuromuscular lag needs a reaction time of at "
                         f"least one simulation.time_step ({dt} s), got {driver.reaction_time} s")


def _base_dir(info: ValidationInfo):
    ctx = info.context or {}
    return ctx.get("base_dir")


# a traffic type is checked as vehicle.source is (config.traffic cannot import the models it needs)
TYPE_CHECKS[:] = [c for c in TYPE_CHECKS if getattr(c, "__name__", "") != "check_vehicle_type"] + [check_vehicle_type]
