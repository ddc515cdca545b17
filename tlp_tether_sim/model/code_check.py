"""The pressure-aware code check of the tendon's sections (no rclpy).

At every node, at every step, the utilisation is the larger of two checks:

* **von Mises** at the inner and the outer fibre, bending of either sign: the wall's axial
  stress sigma_z = T_w / A +/- sigma_b (sigma_b = E (D/2) |v''| at the outer fibre, times
  D_i / D_o at the inner), with the Lamé hoop and radial stresses of the sea's and the bore's
  pressure (:mod:`.pressure`); no shear (no torsion in the model). Since sigma_h + sigma_r = 2a
  at every radius, sigma_vm^2 = (sigma_z - a)^2 + 3 (b / r^2)^2, and for a tube whose displaced
  area is its own (A_e = pi D_o^2 / 4) sigma_z - a = T_e / A +/- sigma_b: the effective
  tension's stress, plus the pressure's deviatoric part in quadrature.
* **Hydrostatic collapse**, DNV-OS-F101 (2000 and 2010 editions, Sec. 5 D401; DNVGL-ST-F101
  (2017) 5.4.4): the characteristic collapse pressure p_c solves
  (p_c - p_el)(p_c^2 - p_p^2) = p_c p_el p_p f_0 D / t with the elastic collapse pressure
  p_el = 2 E (t / D)^3 / (1 - nu^2), the plastic one p_p = 2 f_y alpha_fab t / D and the ovality
  f_0 (``ovality``, not below 0.005 in F101); the criterion is (p_e - p_i) <= p_c / (gamma_m
  gamma_SC). The code's text was not at hand here: the equation is as quoted by public
  secondary sources (code-check manuals, open pipeline-design codes); t is the nominal wall
  (F101's t_1 also takes off the fabrication tolerance and corrosion: give that wall).

The two combine as the larger (each is a limit state of its own; the governing one is
reported). DNV-OS-F101's combined-loading criterion (its interaction of bending, effective
tension and external overpressure) is *not* implemented.

Formats (``check_format``):

* ``working_stress`` (API RP 2T's allowable-stress basis, with the fractions of API RP 2A-WSD
  / DNV-OS-C201): utilisation = sigma_vm / (fraction x f_y), fraction per ``design_condition``
  (``allowable_fraction_operating`` 0.6, ``_storm`` 0.8, ``_damaged`` 1.0), and collapse
  (p_e - p_i) / (``collapse_usage_factor`` p_c). API RP 2T's and DNV-OS-C201's own tables were
  not at hand: the fractions are parameters.
* ``partial_factor`` (DNV-OS-C105 / F201 LRFD): the functional part of each stress (the static
  state of the straight tendon in calm water under the pretension: weight, buoyancy, pressure)
  times ``load_factor_functional`` gamma_F, the rest (waves, current, platform motion) times
  ``load_factor_environmental`` gamma_E; sigma_vm of those design stresses over
  f_y / (gamma_m gamma_SC) (``material_factor``, ``safety_class_factor``); collapse
  (p_e - p_i) gamma_m gamma_SC / p_c. ``damaged`` is the accidental limit state: load factors 1.
  Default factors are DNV-OS-F201's ULS values for safety class normal as quoted publicly
  (1.1, 1.3, 1.15, 1.14); check them against your edition.

Cost per step: the pressure terms are constants of the geometry, packed once per node
(:data:`CHECK_ROWS` rows, :meth:`CodeCheck.table`), so a step adds two squares and a few
comparisons per node (:func:`node_von_mises_squared`, inlined in the kernels' stress profile)
and two square roots.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._jit import njit
from .parameters import TetherParameters
from .pressure import (external_pressure, internal_pressure, lame_coefficients,
                       pressure_end_force)

#: Rows of :meth:`CodeCheck.table`: the shift of the effective axial stress [Pa], the squared
#: deviatoric pressure stress at the outer and the inner fibre [Pa^2] (all in units of the
#: scaled design stress), the collapse utilisation [-], and the wall's axial stress above the
#: effective one, (p_i A_i - p_e A_e) / A [Pa].
CHECK_SHIFT, CHECK_OUTER, CHECK_INNER, CHECK_COLLAPSE, CHECK_WALL = range(5)
CHECK_ROWS = 5

BASIS = {
    "working_stress": ("working stress (API RP 2T allowable-stress basis; fractions of yield "
                       "per condition as API RP 2A-WSD / DNV-OS-C201: 0.6 operating, 0.8 storm, "
                       "1.0 damaged by default): von Mises at the inner and outer fibre with the "
                       "Lame hoop and radial stresses, over fraction x f_y; hydrostatic collapse "
                       "DNV-OS-F101 Sec. 5 D401 over collapse_usage_factor x p_c; the larger "
                       "governs"),
    "partial_factor": ("partial factor (DNV-OS-C105 / F201 LRFD): functional stresses x gamma_F,"
                       " environmental x gamma_E, von Mises at the inner and outer fibre over "
                       "f_y / (gamma_m gamma_SC); hydrostatic collapse DNV-OS-F101 Sec. 5 D401, "
                       "(p_e - p_i) gamma_m gamma_SC / p_c; the larger governs; damaged: load "
                       "factors 1 (ALS)"),
}
NOT_AT_HAND = ("the texts of API RP 2T, DNV-OS-C105/C201/F201/F101 were not at hand: the "
               "equations and default factors are as publicly quoted, every factor is a "
               "parameter; DNV-OS-F101's combined-loading criterion is not implemented")


def collapse_pressures(p: TetherParameters) -> tuple[float, float, float]:
    """(p_c, p_el, p_p) of DNV-OS-F101 Sec. 5 D401 for the section [Pa] (module docstring);
    a solid rod (D_i = 0) does not collapse: (inf, inf, inf)."""
    if p.inner_diameter <= 0.0:
        return math.inf, math.inf, math.inf
    d, t = p.outer_diameter, p.wall_thickness
    p_el = 2.0 * p.youngs_modulus * (t / d) ** 3 / (1.0 - p.poissons_ratio**2)
    p_p = 2.0 * p.yield_stress * p.fabrication_factor * t / d
    upper = min(p_el, p_p)
    k = p_el * p_p * p.ovality * d / t
    if k == 0.0:
        return upper, p_el, p_p

    return _middle_root(p_el / upper, p_p / upper, k / upper**2) * upper, p_el, p_p


def _middle_root(a: float, b: float, c: float) -> float:
    """The root in (0, 1) of (x - a)(x^2 - b^2) = c x, i.e. of x^3 - a x^2 - (b^2 + c) x +
    a b^2 (x = p_c / min(p_el, p_p), so max(a, b) >= min(a, b) = 1, c > 0): positive at 0,
    negative at 1, the product of the roots -a b^2 < 0, so three real roots, one below 0,
    one in (0, 1), one above 1. Viete's trigonometric form of the three, then one Newton step
    against its rounding (4-14 ulps on the presets' sections, 0 after it)."""
    # x = y + a / 3: y^3 + p y + q = 0, p < 0 (three real roots)
    p = -(b * b + c) - a * a / 3.0
    q = -2.0 * a**3 / 27.0 - a * (b * b + c) / 3.0 + a * b * b
    r = 2.0 * math.sqrt(-p / 3.0)
    phase = math.acos(max(-1.0, min(1.0, 3.0 * q / (p * r)))) / 3.0
    # r cos(phase - 2 pi k / 3), k = 0, 1, 2: the largest, the middle and the smallest root
    x = r * math.cos(phase - 2.0 * math.pi / 3.0) + a / 3.0
    residual = (x - a) * (x * x - b * b) - c * x
    slope = (x * x - b * b) + 2.0 * x * (x - a) - c  # < 0 at the middle root
    return x - residual / slope


def section_centres(p: TetherParameters) -> np.ndarray:
    """Where the kernels' nodal axial stress of a straight tendon is exact, shape (N + 1,) [m]:
    the nodes, and the first and the last segment's midpoints at the ends (one segment's
    strain there)."""
    x = np.linspace(0.0, p.length, p.nodes + 1)
    h = p.length / p.nodes
    x[0], x[-1] = 0.5 * h, p.length - 0.5 * h
    return x


@dataclass(frozen=True)
class CodeCheck:
    """The code check's constants along the tendon (nodes 0..N), with what they came from.

    Attributes
    ----------
    check_format, design_condition : str
        The format and condition (``TetherParameters``).
    allowable_stress : float
        Allowable von Mises stress [Pa] (of the design stresses in ``partial_factor``).
    scale : float
        Utilisation per pascal of effective axial stress at most, gamma_E / allowable
        (1 / allowable in working stress) [1/Pa]: the guard's bound (the von Mises term's slope
        in the axial stress is at most 1, the collapse term has none).
    inner_ratio : float
        D_i / D_o, the inner fibre's share of the bending stress [-].
    x : ndarray, shape (N + 1,)
        Node heights above the anchor [m].
    external, internal : ndarray, shape (N + 1,)
        p_e and p_i at the nodes [Pa].
    hoop, radial : ndarray, shape (2, N + 1)
        Lamé sigma_h and sigma_r at the inner (row 0) and the outer fibre (row 1) [Pa].
    collapse_pressure, elastic_collapse_pressure, plastic_collapse_pressure : float
        p_c, p_el, p_p [Pa].
    table : ndarray, shape (CHECK_ROWS, N + 1)
        The kernels' constants (:data:`CHECK_SHIFT` ...).
    factors : dict
        The factors in use, by name.
    """

    check_format: str
    design_condition: str
    allowable_stress: float
    scale: float
    inner_ratio: float
    x: np.ndarray
    external: np.ndarray
    internal: np.ndarray
    hoop: np.ndarray
    radial: np.ndarray
    collapse_pressure: float
    elastic_collapse_pressure: float
    plastic_collapse_pressure: float
    table: np.ndarray
    factors: dict

    @classmethod
    def from_parameters(cls, p: TetherParameters) -> "CodeCheck":
        """The constants of ``p``'s check at its ``p.nodes + 1`` nodes."""
        from .statics import static_axial_force  # statics imports the beam, not this

        x = np.linspace(0.0, p.length, p.nodes + 1)
        p_e, p_i = external_pressure(p, x), internal_pressure(p, x)
        a, b = lame_coefficients(p, p_i, p_e)
        r_o, r_i = 0.5 * p.outer_diameter, 0.5 * p.inner_diameter
        radii = np.array([[r_i if r_i > 0.0 else r_o], [r_o]])
        hoop, radial = a + b / radii**2, a - b / radii**2
        wall = pressure_end_force(p, x) / p.area  # sigma_z - sigma_eff [Pa]
        partial = p.check_format == "partial_factor"
        damaged = p.design_condition == "damaged"
        g_f = p.load_factor_functional if partial and not damaged else 1.0
        g_e = p.load_factor_environmental if partial and not damaged else 1.0
        resistance = p.material_factor * p.safety_class_factor
        functional = static_axial_force(p, section_centres(p)) / p.area
        # design sigma_z - a = g_e sigma_eff + (g_f - g_e) sigma_F + g_f (wall - a); divided by
        # g_e, so that the kernel takes sigma_eff as it is and ``scale`` carries g_e
        table = np.empty((CHECK_ROWS, p.nodes + 1))
        table[CHECK_SHIFT] = ((g_f - g_e) * functional + g_f * (wall - a)) / g_e
        table[CHECK_INNER] = 3.0 * (g_f * b / radii[0, 0] ** 2 / g_e) ** 2
        table[CHECK_OUTER] = 3.0 * (g_f * b / r_o**2 / g_e) ** 2
        p_c, p_el, p_p = collapse_pressures(p)
        allowed = p_c / resistance if partial else p.collapse_usage_factor * p_c
        table[CHECK_COLLAPSE] = np.maximum(p_e - p_i, 0.0) / allowed
        table[CHECK_WALL] = wall
        factors: dict[str, Any] = (
            {"load_factor_functional": g_f, "load_factor_environmental": g_e,
             "material_factor": p.material_factor,
             "safety_class_factor": p.safety_class_factor} if partial else
            {"allowable_stress_fraction": p.allowable_stress_fraction,
             "collapse_usage_factor": p.collapse_usage_factor})
        return cls(p.check_format, p.design_condition, p.allowable_stress,
                   g_e / p.allowable_stress, r_i / r_o, x, p_e, p_i, hoop, radial, p_c, p_el,
                   p_p, table, factors)

    @property
    def basis(self) -> str:
        """The check's basis, one sentence."""
        return BASIS[self.check_format]

    def utilisation(self, axial: np.ndarray, bending: np.ndarray, *,
                    collapse: bool = True) -> np.ndarray:
        """The combined utilisation at the nodes from the effective axial and the bending
        stress there (each shape (N + 1,)) [Pa], shape (N + 1,) [-]; ``collapse=False``: the
        von Mises part alone."""
        out = np.empty(self.x.shape[0])
        utilisation_profile(self.table, self.scale, self.inner_ratio,
                            np.ascontiguousarray(axial, dtype=float),
                            np.ascontiguousarray(bending, dtype=float), collapse, out)
        return out


def utilisation_per_axial_stress(p: TetherParameters) -> float:
    """:attr:`CodeCheck.scale` of ``p`` without the tables [1/Pa]."""
    partial = p.check_format == "partial_factor" and p.design_condition != "damaged"
    return (p.load_factor_environmental if partial else 1.0) / p.allowable_stress


@njit(cache=True, inline="always")  # in the kernels' loop over the nodes, not a call per node
def node_von_mises_squared(table: np.ndarray, inner: float, i: int, axial: float,
                           bending: float) -> float:
    """(von Mises utilisation / scale)^2 at node ``i`` from its effective axial stress and its
    bending stress [Pa], at the worse fibre and sign of bending [Pa^2]: squared, so that a step
    takes one square root for the largest over the nodes, not one per node; the utilisation
    is scale times its root, the combined one the larger of that and
    ``table[CHECK_COLLAPSE, i]``."""
    m = abs(axial + table[CHECK_SHIFT, i])
    outer = m + bending
    in_ = m + inner * bending
    return max(outer * outer + table[CHECK_OUTER, i], in_ * in_ + table[CHECK_INNER, i])


@njit(cache=True)
def utilisation_profile(table: np.ndarray, scale: float, inner: float, axial: np.ndarray,
                        bending: np.ndarray, collapse: bool, out: np.ndarray) -> None:
    """``out`` = the von Mises utilisation at every node (shapes (N + 1,)), the larger of it
    and the collapse utilisation if ``collapse``."""
    for i in range(out.shape[0]):
        out[i] = scale * math.sqrt(node_von_mises_squared(table, inner, i, axial[i],
                                                          bending[i]))
        if collapse:
            out[i] = max(out[i], table[CHECK_COLLAPSE, i])
