"""Typed, validated parameters of the tether model (SI units throughout).

One table, :data:`SPECS`, describes every input: its type, unit, allowed range, whether it may
change while a simulation runs, and what it means. The same table drives validation here, the
``--set`` option of the command line and the ROS parameter descriptors of the simulator node, so
a name means the same thing everywhere.

Conventions (Gadagi & Benaroya 2006, read as in ``design.md`` §2): ``x`` runs up the tether from
the anchor (x = 0) to the top (x = L); ``u`` is the axial and ``v`` the transverse displacement;
waves travel along the horizontal ``y``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import cached_property
from typing import Any, Mapping

from ..errors import ParameterError  # defined there for tlp_tether_sim.files; re-exported
from .boundary import TopBoundary
from .breaking import check_sea_state
from .current_table import read_current_table

#: 1 tonne-force in newtons (the paper's "tons"), with g = 9.81 m/s^2.
TONNE_FORCE = 9810.0



@dataclass(frozen=True)
class Spec:
    """Description of one parameter.

    Attributes
    ----------
    name : str
        Name used in YAML files, on the command line (``--set``) and as a ROS parameter.
    kind : type
        ``float``, ``int``, ``bool`` or ``str``.
    unit : str
        SI unit, ``"-"`` for dimensionless.
    description : str
        One line for humans.
    default : Any
        Value used when a preset does not give one; ``None`` means the preset must give it.
    low, high : float
        Inclusive range for numbers (``low_open``/``high_open`` make an end exclusive).
    choices : tuple of str
        Allowed values for strings.
    live : bool
        Whether the running simulator may apply a change without a restart.
    allow_inf : bool
        Whether +inf is a meaningful value (a rigid spring); otherwise numbers must be finite.
    """

    name: str
    kind: type
    unit: str
    description: str
    default: Any = None
    low: float = -math.inf
    high: float = math.inf
    low_open: bool = False
    high_open: bool = False
    choices: tuple[str, ...] = ()
    live: bool = False
    allow_inf: bool = False

    def range_text(self) -> str:
        """Human-readable allowed range, e.g. ``(0, inf)``."""
        if self.choices:
            return "one of " + ", ".join(repr(c) for c in self.choices)
        if self.kind is bool:
            return "true or false"
        if self.kind is str:
            return "any text"
        left = "(" if self.low_open or math.isinf(self.low) else "["
        right = ")" if self.high_open or (math.isinf(self.high) and not self.allow_inf) else "]"
        return f"{left}{self.low:g}, {self.high:g}{right}"

    def check(self, value: Any) -> Any:
        """Return ``value`` converted to this parameter's type, or raise
        :class:`ParameterError`."""
        where = f"parameter '{self.name}' = {repr(value)[:60]}"  # bounded: a value from a file
        if self.kind is bool:
            if isinstance(value, bool):
                return value
            if isinstance(value, str) and value.lower() in ("true", "false"):
                return value.lower() == "true"
            raise ParameterError(f"{where}: expected true or false")
        if self.kind is str:
            if not isinstance(value, str) or (self.choices and value not in self.choices):
                raise ParameterError(f"{where}: allowed {self.range_text()}")
            return value
        if isinstance(value, bool):
            raise ParameterError(f"{where}: expected a number [{self.unit}]")
        try:
            number = self.kind(value) if not isinstance(value, str) else self.kind(float(value))
        except (TypeError, ValueError):
            raise ParameterError(f"{where}: expected a number [{self.unit}]") from None
        if self.kind is int and float(value) != number:
            raise ParameterError(f"{where}: expected a whole number")
        if math.isnan(number):
            raise ParameterError(f"{where}: not a number")
        if math.isinf(number) and not (self.allow_inf and number > 0):
            raise ParameterError(
                f"{where} [{self.unit}] must be finite; allowed {self.range_text()}")
        below = number <= self.low if self.low_open else number < self.low
        above = number >= self.high if self.high_open else number > self.high
        if below or above:
            raise ParameterError(
                f"{where} [{self.unit}] is outside the allowed range {self.range_text()}")
        return number


_POS = dict(low=0.0, low_open=True)
_NONNEG = dict(low=0.0)

#: Every parameter of the model, in the order they are documented.
SPECS: tuple[Spec, ...] = (
    # --- geometry and material -------------------------------------------------------------
    Spec("length", float, "m", "Tether length L from the anchor to the top", **_POS),
    Spec("outer_diameter", float, "m", "Outer diameter D_o (stress fibre distance D_o/2)", **_POS),
    Spec("inner_diameter", float, "m", "Inner diameter D_i (0 for a solid rod)", **_NONNEG),
    Spec("drag_diameter", float, "m", "Diameter used in the Morison drag term", **_POS),
    Spec("buoyancy_diameter", float, "m",
         "Diameter of the displaced fluid (buoyancy, Morison inertia and added mass)", **_POS),
    Spec("density", float, "kg/m^3", "Density rho_t of the tether material", **_POS),
    Spec("youngs_modulus", float, "Pa", "Young's modulus E", **_POS),
    Spec("base_spring_stiffness", float, "N*m/rad",
         "Torsional spring K at the anchor: 0 is pinned, .inf is clamped", allow_inf=True,
         **_NONNEG),
    Spec("tip_mass", float, "kg", "Tip mass M_p (inertia only; its weight is inside the tension)",
         **_NONNEG),
    Spec("rotary_inertia", bool, "-", "Include the rotary inertia rho*I of the cross-section",
         default=True),
    Spec("tension_direction", str, "-",
         "Direction of the end tension: 'vertical' (dead load) or 'follower' (along the tangent)",
         default="vertical", choices=("vertical", "follower")),
    Spec("yield_stress", float, "Pa", "Yield stress of the tendon steel", **_POS),
    Spec("sn_curve", str, "-", "S-N curve of the fatigue check (DNV-RP-C203)",
         default="D-cathodic", choices=("D-cathodic", "D-air", "D-free-corrosion")),
    Spec("stress_concentration_factor", float, "-",
         "Stress concentration factor on every stress range of the fatigue check", default=1.0,
         low=1.0, high=10.0),
    Spec("design_fatigue_factor", float, "-",
         "Design fatigue factor: the reported design life is the fatigue life divided by it",
         default=1.0, low=1.0, high=100.0),
    Spec("divergence_strain_factor", float, "-",
         "Fibre strain, in multiples of the yield strain, beyond which the solution is taken as "
         "diverged (the elastic model no longer holds) and stepping stops", default=3.0, low=1.0,
         high=100.0),
    Spec("structural_damping_ratio", float, "-",
         "Kelvin-Voigt structural damping, fraction of critical at the first axial mode "
         "(stiffness-proportional; the paper uses none)", default=0.0, low=0.0, high=1.0,
         high_open=True),
    Spec("buckling_guard", str, "-",
         "What stops a run for axial compression: 'euler', any segment beyond the Euler load "
         "pi^2 EI/L^2 (a tendon must not unload); 'averaged', the largest compression averaged "
         "over the first buckling mode's time scale (L/pi)^2 sqrt(m/EI) beyond it (the brief "
         "compressive axial waves of an impulsive start pass)",
         default="euler", choices=("euler", "averaged")),
    Spec("axial_law", str, "-",
         "The axial force of a segment: 'linear', EA eps in tension and compression (the "
         "paper's; a compression beyond the Euler load stops the run, buckling_guard); "
         "'tension_only', EA max(eps, 0): a slack segment carries none (it buckles at "
         "pi^2 EI/L^2, kN against the MN of its tension) and the run goes on through the slack "
         "and the snap that follows",
         default="linear", choices=("linear", "tension_only")),
    # (the pressure-aware code check: model/code_check.py names the basis of each)
    Spec("poissons_ratio", float, "-",
         "Poisson's ratio nu of the tendon material (steel 0.3): the pressure's effect on the "
         "static stretch", default=0.3, low=0.0, high=0.5, high_open=True),
    Spec("internal_pressure", float, "Pa",
         "Gauge pressure inside the tendon at the top connector; 0: sealed at atmospheric "
         "pressure and air-filled (a TLP tendon: its buoyancy); the sea's pressure at the top "
         "with flooded: true is a free-flooding tendon", default=0.0, low=-101325.0),
    Spec("flooded", bool, "-",
         "Tendon filled with sea water: the contents' head adds to internal_pressure down the "
         "tendon, and their mass to its weight and inertia", default=False),
    Spec("ovality", float, "-",
         "Out-of-roundness f_0 = (D_max - D_min) / D of the collapse check (DNV-OS-F101: not "
         "less than 0.005)", default=0.005, low=0.0, high=0.1),
    Spec("fabrication_factor", float, "-",
         "Fabrication factor alpha_fab on the plastic collapse pressure (DNV-OS-F101: 1.0 "
         "seamless, 0.93 UOE, 0.85 UO/TRB)", default=1.0, low=0.5, high=1.0),
    Spec("check_format", str, "-",
         "Code check: 'working_stress' (von Mises over an allowable fraction of yield per "
         "design_condition; API RP 2T / 2A-WSD, DNV-OS-C201) or 'partial_factor' (factored "
         "loads, von Mises over yield_stress / (material_factor * safety_class_factor); "
         "DNV-OS-C105 / F201 / F101)", default="working_stress",
         choices=("working_stress", "partial_factor")),
    Spec("design_condition", str, "-",
         "Design condition of the check: 'operating', 'storm' or 'damaged' (one tendon "
         "removed): the allowable fraction in working_stress; load factors 1 (ALS) for "
         "'damaged' in partial_factor", default="storm",
         choices=("operating", "storm", "damaged")),
    *(Spec(f"allowable_fraction_{condition}", float, "-",
           f"Working stress: allowable von Mises stress as a fraction of yield_stress in the "
           f"{condition} condition ({why})", default=value, low=0.0, low_open=True, high=1.0)
      for condition, value, why in (
          ("operating", 0.6, "API RP 2A-WSD basic allowable, safety factor 1.67"),
          ("storm", 0.8, "the one-third increase for storm loads, safety factor 1.25"),
          ("damaged", 1.0, "accidental, post-damage: yield"))),
    Spec("collapse_usage_factor", float, "-",
         "Working stress: allowable external overpressure p_e - p_i as a fraction of the "
         "collapse pressure p_c (API RP 1111's collapse factor for seamless or ERW pipe)",
         default=0.7, low=0.0, low_open=True, high=1.0),
    Spec("load_factor_functional", float, "-",
         "Partial factor gamma_F on the functional load effects (pretension, weight, "
         "buoyancy, pressure; DNV-OS-F201 ULS)", default=1.1, low=0.5, high=3.0),
    Spec("load_factor_environmental", float, "-",
         "Partial factor gamma_E on the environmental load effects (waves, current, platform "
         "motion: the change from the functional static state; DNV-OS-F201 ULS)", default=1.3,
         low=0.5, high=3.0),
    Spec("material_factor", float, "-",
         "Material resistance factor gamma_m of the partial-factor format (DNV-OS-F101/F201 "
         "ULS)", default=1.15, low=1.0, high=3.0),
    Spec("safety_class_factor", float, "-",
         "Safety class resistance factor gamma_SC of the partial-factor format (DNV-OS-F201: "
         "1.04 low, 1.14 normal, 1.26 high)", default=1.14, low=1.0, high=3.0),
    # --- environment -------------------------------------------------------------------------
    Spec("water_depth", float, "m", "Water depth d from the sea bed to the still water level",
         **_POS),
    Spec("anchor_height", float, "m", "Height of the anchor (tether base) above the sea bed",
         default=0.0, **_NONNEG),
    Spec("fluid_density", float, "kg/m^3", "Sea water density rho_f (0 runs the tether in vacuum)",
         default=1025.0, **_NONNEG),
    Spec("gravity", float, "m/s^2",
         "Acceleration of gravity g (0 switches weight and buoyancy off)",
         default=9.81, **_NONNEG),
    Spec("drag_coefficient", float, "-", "Morison drag coefficient C_d", default=1.0, **_NONNEG,
         live=True),
    Spec("inertia_coefficient", float, "-", "Morison inertia coefficient C_m", default=2.0,
         **_NONNEG, live=True),
    Spec("added_mass_coefficient", float, "-", "Added mass coefficient C_a", default=1.0,
         **_NONNEG),
    Spec("axial_wave_load", bool, "-",
         "Wave load along the tendon's axis: Froude-Krylov rho A_f (1 + C_a,x) a_x and the axial "
         "added mass C_a,x rho A_f (the paper has none)", default=True),
    Spec("axial_added_mass_coefficient", float, "-",
         "Axial added mass coefficient C_a,x of the tendon (a slender cylinder: 0, DNV-RP-C205 "
         "gives end effects only)", default=0.0, **_NONNEG),
    # --- sea state ---------------------------------------------------------------------------
    Spec("significant_wave_height", float, "m", "Significant wave height H_s (0 for calm water)",
         default=0.0, **_NONNEG, live=True),
    Spec("spectrum", str, "-",
         "Sea spectrum: 'pierson_moskowitz' (the paper's, from H_s alone) or 'jonswap' "
         "(DNV-RP-C205 3.5.5, with peak_period and peak_enhancement)",
         default="pierson_moskowitz", choices=("pierson_moskowitz", "jonswap"), live=True),
    Spec("peak_period", float, "s", "Spectral peak period T_p of the JONSWAP sea", default=12.0,
         low=1.0, high=40.0, live=True),
    Spec("peak_enhancement", float, "-",
         "JONSWAP peak enhancement factor gamma (DNV-RP-C205: 1 to 7; 1 is Pierson-Moskowitz)",
         default=3.3, low=1.0, high=7.0, live=True),
    Spec("ramp_time", float, "s",
         "Build-up: the wave kinematics and the platform's own motion (harmonic, rao) grow from "
         "0 to full over this time (a quintic smoothstep), as in OrcaFlex's build-up stage; the "
         "current and the tension act from the start. 0: an impulsive start (the paper)",
         default=0.0, low=0.0, high=3600.0),
    Spec("current_speed", float, "m/s",
         "Steady current at the surface along the wave direction (signed: + down-wave); it "
         "enters the Morison drag through the relative velocity", default=0.0, low=-5.0,
         high=5.0, live=True),
    Spec("current_profile", str, "-",
         "Current profile over depth: 'uniform', 'power' (U0 (h/d)^current_exponent) or "
         "'table' (fractions of U0 against depth in current_table)", default="uniform",
         choices=("uniform", "power", "table")),
    Spec("current_exponent", float, "-", "Exponent of the power-law current profile",
         default=1.0 / 7.0, low=0.0, low_open=True, high=1.0),
    Spec("current_table", str, "-",
         "YAML file of the 'table' current profile: profile: [[depth_m, fraction], ...]",
         default=""),
    Spec("wave_components", int, "-", "Number P of equal-area wave components", default=100,
         low=1, high=10000),
    Spec("wave_energy_fraction", float, "-",
         "Fraction of the spectrum's energy below the cut-off frequency omega_P", default=0.999,
         low=0.5, high=1.0, high_open=True),
    Spec("wave_seed", int, "-", "Seed of the random phases (same seed, same sea)", default=1,
         low=0, high=2**31 - 1, live=True),
    Spec("wave_heading", float, "deg",
         "Direction the waves travel, from +x towards +y (REP-103: y to port)", default=0.0,
         low=-180.0, high=180.0),
    Spec("spreading", str, "-",
         "Directional spreading of the sea: 'none' (long-crested) or 'cos2s' (DNV-RP-C205 "
         "3.5.8: D = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^2s((theta - wave_heading) / 2), "
         "integral 1)", default="none", choices=("none", "cos2s")),
    Spec("spreading_exponent", float, "-",
         "Exponent s of the cos-2s spreading (4: the width at the peak of cos^2, a wind sea; "
         "larger is narrower)", default=4.0, low=0.0, low_open=True, high=100.0),
    Spec("wave_directions", int, "-",
         "Equal-energy direction bins of a cos-2s sea: each wave component travels in one "
         "bin's median direction, every wave_directions neighbouring components one of each",
         default=10, low=1, high=1000),
    Spec("current_heading", float, "deg",
         "Direction the current flows, from +x towards +y", default=0.0, low=-180.0,
         high=180.0),
    # --- end tension -------------------------------------------------------------------------
    Spec("tension", float, "N",
         "End tension T applied until a command arrives; within [tension_min, tension_max]",
         default=0.0, live=True, **_NONNEG),
    Spec("tension_min", float, "N", "Smallest tension command accepted (set at start-up)",
         default=0.0, **_NONNEG),
    Spec("tension_max", float, "N", "Largest tension command accepted (set at start-up)",
         default=1.0e9, **_NONNEG),
    Spec("tension_rate_limit", float, "N/s",
         "Fastest change of the applied tension: commands are followed at most at this rate "
         "(the tensioner's slew rate)", default=1.0e6, **_POS),
    Spec("utilisation_trip", float, "-",
         "Stress guard: a tension command that would take the utilisation above this level is "
         "limited (and counted)", default=1.0, low=0.0, low_open=True, high=10.0),
    # --- top boundary: a force (the paper) or the platform's motion ---------------------------
    Spec("top_boundary", str, "-",
         "Top of the tendon: 'force' (the end tension at a free top, the paper's model) or "
         "'motion' (the top connector follows the platform: surge, heave, pitch)",
         default="force", choices=("force", "motion")),
    Spec("top_spring_stiffness", float, "N*m/rad",
         "Rotational stiffness of the top flex joint in 'motion': 0 is a free rotation, .inf "
         "clamped to the platform's pitch", default=0.0, allow_inf=True, **_NONNEG),
    Spec("motion_source", str, "-",
         "Platform motion in 'motion': 'harmonic' (the surge/heave/pitch amplitudes below), "
         "'rao' (rao_file applied to the tendon's own sea) or 'topic' (platform_motion "
         "messages; the simulator node only)", default="harmonic",
         choices=("harmonic", "rao", "topic")),
    Spec("rao_file", str, "-",
         "YAML table of the platform's response amplitude operators for 'rao' (a path, or "
         "a file name in the config folder: mit_nrel_tlp_rao.yaml, rao_example.yaml)",
         default=""),
    Spec("motion_reference", str, "-",
         "The neutral connector of a single tendon in 'motion', from which surge and heave "
         "count: 'free_top' where a free top drifts in the current (no horizontal force at "
         "rest), or 'anchor' straight above the anchor (the connector holds the tendon "
         "against the current)", default="free_top", choices=("free_top", "anchor")),
    # (amplitude bounds: beyond any platform's motion, inside the small-slope model)
    *(spec for dof, unit, bound in (("surge", "m", 200.0), ("heave", "m", 50.0),
                                    ("pitch", "rad", 0.5)) for spec in (
        Spec(f"{dof}_amplitude", float, unit,
             f"Harmonic {dof} of the top connector, a sin(omega t + phase): amplitude",
             default=0.0, low=-bound, high=bound, live=True),
        Spec(f"{dof}_frequency", float, "rad/s", f"Harmonic {dof}: angular frequency omega",
             default=0.0, low=0.0, high=1.0e3, live=True),
        Spec(f"{dof}_phase", float, "rad", f"Harmonic {dof}: phase", default=0.0,
             low=-2.0 * math.pi, high=2.0 * math.pi, live=True))),
    # --- numerics ----------------------------------------------------------------------------
    Spec("nodes", int, "-", "Number N of finite-difference nodes above the anchor", default=120,
         low=4, high=5000),
    Spec("time_step", float, "s", "Time step of the implicit integrator", default=0.02, **_POS),
    Spec("rho_infinity", float, "-",
         "Spectral radius at infinite frequency of the generalized-alpha scheme "
         "(1 = no numerical damping)", default=0.9, low=0.0, high=1.0),
    Spec("initial_state", str, "-",
         "Start from the 'static' equilibrium under the initial tension, or 'undeformed' (paper)",
         default="static", choices=("static", "undeformed")),
    Spec("tendon_model", str, "-",
         "Tendon kinematics: 'planar' (u, v in the x-z plane), 'spatial' (u, v, w: bending "
         "both ways) or 'auto' (spatial when anything is out of the plane: a wave or current "
         "heading, a spread sea, a sway or roll of the top at the start)",
         default="auto", choices=("auto", "planar", "spatial")),
)

SPEC_BY_NAME: dict[str, Spec] = {s.name: s for s in SPECS}

#: Parameters that were replaced, with what to give instead.
RENAMED = {"allowable_stress_fraction": "give design_condition (operating, storm, damaged) and "
                                        "allowable_fraction_<condition> [-]"}


def _default(name: str) -> Any:
    """The default of parameter ``name``: the one in :data:`SPECS` (the only place a default
    is written)."""
    default = SPEC_BY_NAME[name].default
    if default is None:
        raise TypeError(f"parameter {name!r} has no default: the presets must give it")
    return default


@dataclass(frozen=True, kw_only=True)
class TetherParameters:
    """All inputs of the tether model, validated on construction.

    Every attribute is described in :data:`SPECS` (name, unit, range). Build one from a preset
    with :func:`tlp_tether_sim.model.presets.load_preset`, change it with :meth:`replace`.

    Raises
    ------
    ParameterError
        If a value is missing, unknown or outside its range; the message names the parameter,
        the value and the allowed range.
    """

    length: float
    outer_diameter: float
    inner_diameter: float
    drag_diameter: float
    buoyancy_diameter: float
    density: float
    youngs_modulus: float
    base_spring_stiffness: float
    tip_mass: float
    yield_stress: float
    water_depth: float
    sn_curve: str = _default("sn_curve")
    stress_concentration_factor: float = _default("stress_concentration_factor")
    design_fatigue_factor: float = _default("design_fatigue_factor")
    divergence_strain_factor: float = _default("divergence_strain_factor")
    rotary_inertia: bool = _default("rotary_inertia")
    tension_direction: str = _default("tension_direction")
    structural_damping_ratio: float = _default("structural_damping_ratio")
    buckling_guard: str = _default("buckling_guard")
    axial_law: str = _default("axial_law")
    poissons_ratio: float = _default("poissons_ratio")
    internal_pressure: float = _default("internal_pressure")
    flooded: bool = _default("flooded")
    ovality: float = _default("ovality")
    fabrication_factor: float = _default("fabrication_factor")
    check_format: str = _default("check_format")
    design_condition: str = _default("design_condition")
    allowable_fraction_operating: float = _default("allowable_fraction_operating")
    allowable_fraction_storm: float = _default("allowable_fraction_storm")
    allowable_fraction_damaged: float = _default("allowable_fraction_damaged")
    collapse_usage_factor: float = _default("collapse_usage_factor")
    load_factor_functional: float = _default("load_factor_functional")
    load_factor_environmental: float = _default("load_factor_environmental")
    material_factor: float = _default("material_factor")
    safety_class_factor: float = _default("safety_class_factor")
    anchor_height: float = _default("anchor_height")
    fluid_density: float = _default("fluid_density")
    gravity: float = _default("gravity")
    drag_coefficient: float = _default("drag_coefficient")
    inertia_coefficient: float = _default("inertia_coefficient")
    added_mass_coefficient: float = _default("added_mass_coefficient")
    axial_wave_load: bool = _default("axial_wave_load")
    axial_added_mass_coefficient: float = _default("axial_added_mass_coefficient")
    significant_wave_height: float = _default("significant_wave_height")
    spectrum: str = _default("spectrum")
    peak_period: float = _default("peak_period")
    peak_enhancement: float = _default("peak_enhancement")
    ramp_time: float = _default("ramp_time")
    current_speed: float = _default("current_speed")
    current_profile: str = _default("current_profile")
    current_exponent: float = _default("current_exponent")
    current_table: str = _default("current_table")
    wave_components: int = _default("wave_components")
    wave_energy_fraction: float = _default("wave_energy_fraction")
    wave_seed: int = _default("wave_seed")
    wave_heading: float = _default("wave_heading")
    spreading: str = _default("spreading")
    spreading_exponent: float = _default("spreading_exponent")
    wave_directions: int = _default("wave_directions")
    current_heading: float = _default("current_heading")
    tension: float = _default("tension")
    tension_min: float = _default("tension_min")
    tension_max: float = _default("tension_max")
    tension_rate_limit: float = _default("tension_rate_limit")
    utilisation_trip: float = _default("utilisation_trip")
    top_boundary: str = _default("top_boundary")
    top_spring_stiffness: float = _default("top_spring_stiffness")
    motion_source: str = _default("motion_source")
    rao_file: str = _default("rao_file")
    motion_reference: str = _default("motion_reference")
    surge_amplitude: float = _default("surge_amplitude")
    surge_frequency: float = _default("surge_frequency")
    surge_phase: float = _default("surge_phase")
    heave_amplitude: float = _default("heave_amplitude")
    heave_frequency: float = _default("heave_frequency")
    heave_phase: float = _default("heave_phase")
    pitch_amplitude: float = _default("pitch_amplitude")
    pitch_frequency: float = _default("pitch_frequency")
    pitch_phase: float = _default("pitch_phase")
    nodes: int = _default("nodes")
    time_step: float = _default("time_step")
    rho_infinity: float = _default("rho_infinity")
    initial_state: str = _default("initial_state")
    tendon_model: str = _default("tendon_model")

    def __post_init__(self) -> None:
        for spec in SPECS:
            object.__setattr__(self, spec.name, spec.check(getattr(self, spec.name)))
        if self.inner_diameter >= self.outer_diameter:
            raise ParameterError(
                f"parameter 'inner_diameter' = {self.inner_diameter!r} must be smaller than "
                f"'outer_diameter' = {self.outer_diameter!r} [m]")
        if self.tension_min > self.tension_max:
            raise ParameterError(
                f"parameter 'tension_min' = {self.tension_min!r} must not exceed "
                f"'tension_max' = {self.tension_max!r} [N]")
        if not self.tension_min <= self.tension <= self.tension_max:
            raise ParameterError(
                f"parameter 'tension' = {self.tension!r} [N] is outside the command limits "
                f"['tension_min', 'tension_max'] = [{self.tension_min:g}, {self.tension_max:g}] N")
        if self.anchor_height >= self.water_depth:
            raise ParameterError(
                f"parameter 'anchor_height' = {self.anchor_height!r} must be below the surface, "
                f"'water_depth' = {self.water_depth!r} [m]")
        check_sea_state(self.significant_wave_height, self.water_depth, self.spectrum,
                        self.peak_period, self.gravity)
        if self.current_profile == "table":  # the file it names, read now, not at first use
            if not self.current_table:
                raise ParameterError("parameter 'current_profile' = 'table' needs "
                                     "current_table (a YAML file)")
            read_current_table(self.current_table)

    # ---- construction -------------------------------------------------------------------------
    @classmethod
    def from_mapping(cls, values: Mapping[str, Any], *,
                     ignore: tuple[str, ...] = ()) -> "TetherParameters":
        """Build from a mapping of parameter names to values (e.g. a YAML file's contents).

        Parameters
        ----------
        values : mapping
            Parameter names and values; every name must be in :data:`SPECS` or ``ignore``.
        ignore : tuple of str
            Names that belong to another layer (e.g. node settings) and are skipped.
        """
        unknown_keys = [k for k in values if k not in SPEC_BY_NAME and k not in ignore]
        for old, new in RENAMED.items():
            if old in unknown_keys:
                raise ParameterError(f"parameter '{old}' = {values[old]!r} is no longer read: "
                                     f"{new}")
        # repr: the keys of a file may be numbers; the first 10 are enough
        unknown = sorted(map(repr, unknown_keys))
        if unknown:
            raise ParameterError(
                f"unknown parameter(s) {', '.join(u[:40] for u in unknown[:10])}"
                f"{', ...' if len(unknown) > 10 else ''}; known: "
                + ", ".join(s.name for s in SPECS))
        missing = [s.name for s in SPECS if s.default is None and s.name not in values]
        if missing:
            raise ParameterError(f"missing parameter(s): {', '.join(missing)}")
        return cls(**{k: v for k, v in values.items() if k in SPEC_BY_NAME})

    def replace(self, **changes: Any) -> "TetherParameters":
        """Return a validated copy with some values changed."""
        unknown = sorted(k for k in changes if k not in SPEC_BY_NAME)
        if unknown:
            raise ParameterError(f"unknown parameter(s) {', '.join(map(repr, unknown))}")
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        """Every value, by name (SI)."""
        return dataclasses.asdict(self)

    # ---- derived -----------------------------------------------------------------------------
    @cached_property
    def top(self) -> TopBoundary:
        """The top boundary, ``top_boundary`` and ``motion_source`` decided once."""
        return TopBoundary.of(self.top_boundary, self.motion_source)

    @property
    def area(self) -> float:
        """Steel cross-section A_t [m^2]."""
        return math.pi / 4.0 * (self.outer_diameter**2 - self.inner_diameter**2)

    @property
    def second_moment(self) -> float:
        """Second moment of area I [m^4]."""
        return math.pi / 64.0 * (self.outer_diameter**4 - self.inner_diameter**4)

    @property
    def axial_stiffness(self) -> float:
        """EA [N]."""
        return self.youngs_modulus * self.area

    @property
    def bending_stiffness(self) -> float:
        """EI [N m^2]."""
        return self.youngs_modulus * self.second_moment

    @property
    def mass_per_length(self) -> float:
        """rho_t A_t, plus the sea water inside, rho_f A_i, when ``flooded`` [kg/m]."""
        contents = self.fluid_density * self.inner_area if self.flooded else 0.0
        return self.density * self.area + contents

    @property
    def inner_area(self) -> float:
        """A_i = pi D_i^2 / 4, the bore [m^2]."""
        return math.pi / 4.0 * self.inner_diameter**2

    @property
    def allowable_stress_fraction(self) -> float:
        """The working-stress allowable fraction of yield of ``design_condition`` [-]."""
        return getattr(self, f"allowable_fraction_{self.design_condition}")

    @property
    def allowable_stress(self) -> float:
        """Allowable von Mises stress of the check in use [Pa]: allowable_stress_fraction *
        yield_stress (working stress), yield_stress / (material_factor * safety_class_factor)
        (partial factor; the stresses are then factored)."""
        if self.check_format == "partial_factor":
            return self.yield_stress / (self.material_factor * self.safety_class_factor)
        return self.allowable_stress_fraction * self.yield_stress

    @property
    def wall_thickness(self) -> float:
        """(D_o - D_i) / 2 [m], for the S-N curve's thickness correction."""
        return 0.5 * (self.outer_diameter - self.inner_diameter)

    @property
    def displaced_area(self) -> float:
        """A_f, the displaced fluid cross-section [m^2]."""
        return math.pi / 4.0 * self.buoyancy_diameter**2

    @property
    def still_water_level(self) -> float:
        """Height of the still water level above the anchor, in tether coordinates x [m]."""
        return self.water_depth - self.anchor_height

    @property
    def submerged_length(self) -> float:
        """Length of tether below the still water level [m]."""
        return min(self.length, self.still_water_level)

    @property
    def buoyancy_force(self) -> float:
        """Buoyancy of the submerged part, rho_f g A_f min(L, d) [N] (the paper's unit B)."""
        return self.fluid_density * self.gravity * self.displaced_area * self.submerged_length

