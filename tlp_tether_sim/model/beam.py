"""Finite-difference discretisation of the tether (eqs. 4-14 of the paper, read right).

Nodes x_i = i h, i = 0..N, h = L/N; the anchor node 0 is fixed (u = v = 0, eqs. 9-10). The
unknowns are interleaved, ``q = [u_1, v_1, u_2, v_2, ..., u_N, v_N]`` (shape (2N,)), which keeps
the matrices banded with half-bandwidth 4.

The central differences are those of the discrete energy

    V = sum_j h EA/2 eps_j^2 + sum_i w_i h EI/2 kappa_i^2 + K/2 theta_0^2

with the axial strain on each segment eps_j = (u_{j+1}-u_j)/h + ((v_{j+1}-v_j)/h)^2 / 2 and the
curvature at each node kappa_i = (v_{i+1} - 2 v_i + v_{i-1}) / h^2 (trapezoidal weights w_i,
1/2 at the ends). Differentiating V gives the standard second-order central differences of
[EA (u' + v'^2/2)]' and [EA (u' + v'^2/2) v']' - [EI v'']'' in the interior, and makes the discrete
operator symmetric, so statics, modes and energy come from the same model as the dynamics.

Boundary conditions:

* Torsional spring at the anchor, K v'(0) = EI v''(0) (eq. 11). With the ghost node v_{-1}
  and v_0 = 0: theta_0 = (v_1 - v_{-1}) / 2h, kappa_0 = (v_1 + v_{-1}) / h^2, so
  v_{-1} = r v_1 with r = (K h - 2 EI) / (K h + 2 EI): r = 1 is clamped (K = inf), r = -1 pinned
  (K = 0). (The paper's v_{-1} = v_1 is the clamped case only.)
* Free top, EI v''(L) = 0 (eq. 14): kappa_N = 0.
* Tip mass and end tension (eqs. 12-13 with the tension the paper omits): the top node carries
  half a cell of tether plus M_p, and the tension T acts on it as a boundary force,
  (m h/2 + M_p) u_tt(L) + EA eps_{N-1/2} = T + (load on the half cell). This is exactly the
  ghost-node form of M_p u_tt + EA (u' + v'^2/2) = T at x = L.
* Rotary inertia rho I (v_t')^2 / 2 integrated segment by segment.

Distributed loads (weight, buoyancy, Morison) are integrated over each node's cell
[x_i - h/2, x_i + h/2], wet only below the still water level, so a surface crossing between
nodes converges smoothly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from .._jit import njit

from .banded import HALF_BANDWIDTH
from .morison import morison_coefficients
from .parameters import TetherParameters


@dataclass
class Beam:
    """Discrete tether: geometry, lumped masses and loads for N nodes.

    Attributes
    ----------
    nodes : int
        N.
    h : float
        Node spacing L/N [m].
    x : ndarray, shape (N + 1,)
        Node positions from the anchor [m].
    mass : ndarray, shape (2N,)
        Lumped translational mass per DOF [kg].
    rotary : float
        rho_t I / h, rotary inertia per segment [kg m] (0 when switched off).
    load : ndarray, shape (2N,)
        Static nodal loads from weight and buoyancy (axial DOFs only) [N].
    wet_length : ndarray, shape (N,)
        Length of each node's cell below the still water level [m].
    wet_height : ndarray, shape (N,)
        Height above the sea bed of the centre of the wet part of each cell [m].
    drag, inertia, added : ndarray, shape (N,)
        Morison coefficients times the wet length ([kg/m], [kg], [kg]).
    axial_inertia, axial_added : ndarray, shape (N,)
        rho_f A_f (1 + C_a,x) and rho_f A_f C_a,x times the wet length [kg] of the axial wave
        load (zero without ``axial_wave_load``).
    base_stiffness : float
        Stiffness of the anchor spring and end bending term acting on v_1 [N/m].
    damping : float
        Kelvin-Voigt time constant beta [s]: stresses E (eps + beta eps_t), so each mode gets
        the damping ratio beta omega / 2; set from ``structural_damping_ratio`` at the first
        axial mode.
    ghost_ratio : float
        r in v_{-1} = r v_1.
    motion : bool
        The top node follows the platform (``top_boundary: motion``); the tip mass is then the
        platform's and not carried by the tendon.
    top_stiffness : float
        k_top of the top flex joint on the offset of node N-1 [N/m] (motion only).
    top_ghost_ratio : float
        r_top of the top joint's ghost node (motion only).
    """

    params: TetherParameters
    nodes: int
    h: float
    x: np.ndarray
    mass: np.ndarray
    rotary: float
    load: np.ndarray
    wet_length: np.ndarray
    wet_height: np.ndarray
    drag: np.ndarray
    inertia: np.ndarray
    added: np.ndarray
    base_stiffness: float
    ghost_ratio: float
    damping: float = 0.0
    motion: bool = False
    top_stiffness: float = 0.0
    top_ghost_ratio: float = -1.0
    axial_inertia: np.ndarray | None = None
    axial_added: np.ndarray | None = None

    @classmethod
    def from_parameters(cls, p: TetherParameters) -> "Beam":
        """Discretise the tether described by ``p`` with ``p.nodes`` nodes."""
        n = p.nodes
        h = p.length / n
        x = np.linspace(0.0, p.length, n + 1)
        lo = np.maximum(x[1:] - h / 2.0, 0.0)
        hi = np.minimum(x[1:] + h / 2.0, p.length)
        cell = hi - lo
        swl = p.still_water_level
        wet_hi = np.clip(hi, lo, swl)
        wet = np.maximum(wet_hi - lo, 0.0)
        wet_height = p.anchor_height + np.where(wet > 0, 0.5 * (lo + wet_hi), swl)

        m = p.mass_per_length
        mass = np.empty(2 * n)
        mass[0::2] = m * cell
        mass[1::2] = m * cell
        motion = p.top.prescribed
        if not motion:
            mass[-2:] += p.tip_mass

        load = np.zeros(2 * n)
        load[0::2] = (p.fluid_density * p.displaced_area * wet - m * cell) * p.gravity

        cd, cm, ca = morison_coefficients(
            drag_coefficient=p.drag_coefficient, inertia_coefficient=p.inertia_coefficient,
            added_mass_coefficient=p.added_mass_coefficient, fluid_density=p.fluid_density,
            drag_diameter=p.drag_diameter, buoyancy_diameter=p.buoyancy_diameter)

        r, k0 = spring_ghost(p.base_spring_stiffness, p.bending_stiffness, h)
        r_top, k_top = spring_ghost(p.top_spring_stiffness, p.bending_stiffness, h)
        rotary = p.density * p.second_moment / h if p.rotary_inertia else 0.0
        zeta = p.structural_damping_ratio
        beta = 2.0 * zeta / first_axial_omega(p) if zeta else 0.0
        axial = (p.fluid_density * p.displaced_area * wet if p.axial_wave_load
                 else np.zeros(n))
        cax = p.axial_added_mass_coefficient
        return cls(p, n, h, x, mass, rotary, load, wet, wet_height, cd * wet, cm * wet, ca * wet,
                   k0, r, beta, motion, k_top if motion else 0.0, r_top, (1.0 + cax) * axial,
                   cax * axial)

    # ---- energies (numpy, for checks) ----------------------------------------------------
    def strain_energy(self, q: np.ndarray) -> float:
        """Elastic energy V(q) of the discrete tether [J] (``q`` planar (2N,) or 3-D (3N,))."""
        p = self.params
        u, *sides = _with_anchor(q, self.nodes)
        eps = np.diff(u) / self.h + 0.5 * sum((np.diff(v) / self.h) ** 2 for v in sides)
        bending = sum(np.sum(((v[2:] - 2.0 * v[1:-1] + v[:-2]) / self.h**2) ** 2)
                      for v in sides)
        return float(0.5 * self.h * (p.axial_stiffness * np.sum(eps**2)
                                     + p.bending_stiffness * bending)
                     + 0.5 * self.base_stiffness * sum(v[1] ** 2 for v in sides))

    def kinetic_energy(self, qd: np.ndarray) -> float:
        """Kinetic energy of the tether and tip mass, rotary inertia included [J]."""
        _, *sides = _with_anchor(qd, self.nodes)
        rotation = 0.5 * self.rotary * sum(np.sum(np.diff(vd) ** 2) for vd in sides)
        mass = self.mass if qd.shape[0] == 2 * self.nodes else spatial_dofs(self.mass)
        return float(0.5 * np.sum(mass * qd**2) + rotation)


def first_axial_omega(p: TetherParameters) -> float:
    """First axial natural frequency of the rod as simulated [rad/s].

    Free top with tip mass (``force``): beta tan(beta) = m L / M_p, omega = beta sqrt(EA / m) / L
    (beta = pi/2 without tip mass). Top held by the platform (``motion``): fixed-fixed,
    beta = pi.
    """
    if p.top.prescribed:
        return math.pi * math.sqrt(p.axial_stiffness / p.mass_per_length) / p.length
    ratio = p.mass_per_length * p.length / p.tip_mass if p.tip_mass > 0 else math.inf
    b = math.pi / 2.0
    if not math.isinf(ratio):
        # beta tan(beta) rises from 0 to infinity on (0, pi/2): bisection to the last bit (the
        # simulator node calls this at start, where importing scipy.optimize cost 0.45 s)
        low, b = 0.0, math.pi / 2.0
        for _ in range(64):
            mid = 0.5 * (low + b)
            if mid * math.tan(mid) < ratio:
                low = mid
            else:
                b = mid
    return b * math.sqrt(p.axial_stiffness / p.mass_per_length) / p.length


def _with_anchor(q: np.ndarray, nodes: int) -> list[np.ndarray]:
    """u, v (and w for a 3-D ``q`` of shape (3N,)) at nodes 0..N (anchor included), each shape
    (N + 1,)."""
    dims = q.shape[0] // nodes
    return [np.concatenate(([0.0], q[k::dims])) for k in range(dims)]


@njit(cache=True)
def _segment(q: np.ndarray, j: int, h: float) -> tuple[float, float]:
    """Slope v' and strain u' + v'^2/2 of segment j (between nodes j and j+1; node 0 fixed)."""
    uj = q[2 * j - 2] if j > 0 else 0.0
    vj = q[2 * j - 1] if j > 0 else 0.0
    s = (q[2 * j + 1] - vj) / h
    return s, (q[2 * j] - uj) / h + 0.5 * s * s


@njit(cache=True, inline="always")
def slack_signature(j: int, n: int, strain: float, slack_strain: float) -> float:
    """What segment ``j`` of ``n`` at ``strain`` below ``slack_strain`` (delta) adds to the
    signature of a slack pattern: slack (eps <= -delta) 1 + (n + 1) (j + 1)^2, so the sum is
    count + (n + 1) (sum of squares), exact in a float, and tells patterns apart by both (two
    that share both are taken as one: the kept matrix then serves until Newton slows, which
    refreshes it anyway); in the transition (|eps| < delta) a value that moves with its strain,
    so that the matrix is refreshed at every iteration while a segment is there."""
    base = 1.0 + (j + 1.0) * (j + 1.0) * (n + 1.0)
    return base if strain <= -slack_strain else base * (3.0 + strain / slack_strain)


@njit(cache=True, inline="always")
def tension_only_force(ea: float, strain: float, slack_strain: float) -> tuple[float, float]:
    """(N, dN/deps) [N] of the tension-only law at ``strain`` below ``slack_strain`` delta:
    0 when slack (eps <= -delta); over the transition |eps| < delta the C1 quadratic
    EA (eps + delta)^2 / (4 delta), which meets 0 and the linear EA eps with their slopes.
    Why the transition: with a kink at 0 Newton's iterations at a segment that carries ~0
    (the lowest of a hanging tendon, each at a node's weight over EA) flip it between slack
    and taut without end; delta = P_E / EA (:func:`slack_strain`) keeps the force there below
    the Euler load, what a buckled segment carries."""
    if strain <= -slack_strain:
        return 0.0, 0.0
    x = strain + slack_strain
    return ea * x * x / (4.0 * slack_strain), ea * x / (2.0 * slack_strain)


@njit(cache=True, inline="always")
def _axial_force(ea: float, strain: float, rate: float, j: int, n: int,
                 slack_strain: float) -> tuple[float, float]:
    """(force [N], :func:`slack_signature`) of segment ``j`` of ``n`` at ``strain`` and
    Kelvin-Voigt ``rate`` beta eps_t: EA (eps + rate), or below ``slack_strain`` (never with
    the linear law) N(eps) + N'(eps) rate of :func:`tension_only_force`."""
    if strain < slack_strain and slack_strain > 0.0:
        force, slope = tension_only_force(ea, strain, slack_strain)
        return force + slope * rate, slack_signature(j, n, strain, slack_strain)
    return ea * (strain + rate), 0.0


@njit(cache=True, inline="always")
def _axial_tangent(ea: float, strain: float, slack_strain: float, scale: float,
                   h: float) -> tuple[float, float]:
    """(scale N'/h, scale N/h) of a segment at ``strain``: its material and geometric stiffness
    in the tangent, EA and EA eps, or below ``slack_strain`` the tension-only law's
    (:func:`tension_only_force`; 0 and 0 when slack)."""
    if strain < slack_strain and slack_strain > 0.0:
        force, slope = tension_only_force(ea, strain, slack_strain)
        return scale * slope / h, scale * force / h
    return scale * ea / h, scale * ea * strain / h


@njit(cache=True)
def _add_outer(band: np.ndarray, idx: np.ndarray, w: np.ndarray, c: float) -> None:
    """band[idx, idx] += c w w^T, skipping the fixed anchor DOFs (idx < 0)."""
    bw = (band.shape[1] - 1) // 2
    for a in range(idx.shape[0]):
        if idx[a] < 0:
            continue
        for b in range(idx.shape[0]):
            if idx[b] >= 0:
                band[idx[a], idx[b] - idx[a] + bw] += c * w[a] * w[b]


@njit(cache=True)
def internal_force(q: np.ndarray, n: int, h: float, ea: float, ei: float, k0: float,
                   out: np.ndarray) -> None:
    """out = dV/dq, the elastic restoring force on every DOF [N]; ``q`` shape (2N,)."""
    out[:] = 0.0
    add_section_forces(q, q, n, h, ea, ei, k0, 0.0, out)


@njit(cache=True)
def add_section_forces(q: np.ndarray, qd: np.ndarray, n: int, h: float, ea: float, ei: float,
                       k0: float, beta: float, out: np.ndarray,
                       slack_strain: float = 0.0) -> float:
    """out += dV/dq + beta K(q) qd: elastic forces with Kelvin-Voigt damping.

    The segment force is EA (eps + beta eps_t) and the nodal moment EI (kappa + beta kappa_t),
    so beta = 0 gives the elastic forces alone (``qd`` is then not used). ``slack_strain``
    delta > 0 (``axial_law: tension_only``): below delta the segment force is
    N(eps) + beta N'(eps) eps_t with N of :func:`tension_only_force` (0 when slack); the
    :func:`slack_signature` of those segments is returned (0 when none is).
    """
    slack = 0.0
    for j in range(n):  # segment between node j and j+1
        s, strain = _segment(q, j, h)
        rate = 0.0
        if beta != 0.0:
            duj = qd[2 * j - 2] if j > 0 else 0.0
            dvj = qd[2 * j - 1] if j > 0 else 0.0
            rate = beta * ((qd[2 * j] - duj) / h + s * (qd[2 * j + 1] - dvj) / h)
        axial, signature = _axial_force(ea, strain, rate, j, n, slack_strain)
        slack += signature
        if j > 0:
            out[2 * j - 2] -= axial
            out[2 * j - 1] -= axial * s
        out[2 * j] += axial
        out[2 * j + 1] += axial * s
    for i in range(1, n):  # curvature at interior nodes
        vm = q[2 * i - 3] if i > 1 else 0.0
        curv = q[2 * i + 1] - 2.0 * q[2 * i - 1] + vm
        if beta != 0.0:
            dvm = qd[2 * i - 3] if i > 1 else 0.0
            curv += beta * (qd[2 * i + 1] - 2.0 * qd[2 * i - 1] + dvm)
        moment = ei * curv / (h * h * h)
        if i > 1:
            out[2 * i - 3] += moment
        out[2 * i - 1] -= 2.0 * moment
        out[2 * i + 1] += moment
    out[1] += k0 * (q[1] + beta * qd[1])
    return slack


@njit(cache=True)
def add_tangent(q: np.ndarray, n: int, h: float, ea: float, ei: float, k0: float,
                scale: float, band: np.ndarray, slack_strain: float = 0.0) -> None:
    """band += scale * d(internal_force)/dq (row-wise band, half-bandwidth 4); below
    ``slack_strain`` (``axial_law: tension_only``) with the law's N and N' in place of EA eps
    and EA (:func:`tension_only_force`: nothing from a slack segment)."""
    bw = (band.shape[1] - 1) // 2
    g = np.empty(4)
    idx = np.empty(4, dtype=np.int64)
    for j in range(n):
        s, strain = _segment(q, j, h)
        g[0], g[1], g[2], g[3] = -1.0, -s, 1.0, s
        idx[0], idx[1], idx[2], idx[3] = 2 * j - 2, 2 * j - 1, 2 * j, 2 * j + 1
        material, geo = _axial_tangent(ea, strain, slack_strain, scale, h)
        if material == 0.0:  # slack
            continue
        _add_outer(band, idx, g, material)
        # geometric stiffness N/h on the v-v block
        band[2 * j + 1, bw] += geo
        if j > 0:
            band[2 * j - 1, bw] += geo
            band[2 * j - 1, 2 + bw] -= geo
            band[2 * j + 1, -2 + bw] -= geo
    w = np.array([1.0, -2.0, 1.0])
    rows = np.empty(3, dtype=np.int64)
    for i in range(1, n):
        rows[0], rows[1], rows[2] = 2 * i - 3, 2 * i - 1, 2 * i + 1
        _add_outer(band, rows, w, scale * ei / (h * h * h))
    band[1, bw] += scale * k0


# ---- terms of the equations of motion that belong to the beam --------------------------------
# (the kernels compose them with the Morison load; one copy of each, used by residual and
# tangent alike)

@njit(cache=True)
def top_slope(q: np.ndarray, n: int, h: float) -> float:
    """v'(L) by the backward difference of the top segment [-]."""
    return (q[2 * n - 1] - q[2 * n - 3]) / h


@njit(cache=True)
def add_rotary_inertia(qdd: np.ndarray, n: int, rotary: float, out: np.ndarray) -> None:
    """out += d/dt dT_rot/d(qd): rotary inertia rho I (v_t')^2 / 2 per segment [N]."""
    if rotary == 0.0:
        return
    prev = 0.0
    for j in range(n):
        dv = qdd[2 * j + 1] - prev
        out[2 * j + 1] += rotary * dv
        if j > 0:
            out[2 * j - 1] -= rotary * dv
        prev = qdd[2 * j + 1]


@njit(cache=True)
def add_rotary_inertia_tangent(n: int, rotary: float, scale: float, band: np.ndarray) -> None:
    """band += scale * d(rotary inertia force)/d(qdd)."""
    if rotary == 0.0:
        return
    bw = (band.shape[1] - 1) // 2
    for j in range(n):
        band[2 * j + 1, bw] += scale * rotary
        if j > 0:
            band[2 * j - 1, bw] += scale * rotary
            band[2 * j - 1, bw + 2] -= scale * rotary
            band[2 * j + 1, bw - 2] -= scale * rotary


@njit(cache=True)
def add_end_tension(q: np.ndarray, n: int, h: float, tension: float, follower: bool,
                    out: np.ndarray) -> None:
    """out -= the end tension's force on the top node: T vertical, plus T v'(L) sideways for a
    follower load (tangent to the tendon) [N]."""
    out[2 * n - 2] -= tension
    if follower:
        out[2 * n - 1] -= tension * top_slope(q, n, h)


@njit(cache=True)
def add_end_tension_tangent(n: int, h: float, tension: float, follower: bool, scale: float,
                            band: np.ndarray) -> None:
    """band += scale * d(-end tension force)/dq (only a follower load depends on q)."""
    if follower:
        bw = (band.shape[1] - 1) // 2
        band[2 * n - 1, bw] -= scale * tension / h
        band[2 * n - 1, bw - 2] += scale * tension / h


@njit(cache=True)
def top_joint_offset(q: np.ndarray, n: int, h: float, pitch: float) -> float:
    """w = v_{N-1} - (v_N - theta_p h): the node below the top measured from the connector's
    axis, the only unknown of the top flex joint's energy k_top w^2 / 2 [m]."""
    return q[2 * n - 3] - q[2 * n - 1] + pitch * h


@njit(cache=True)
def add_top_joint(q: np.ndarray, qd: np.ndarray, n: int, h: float, k_top: float, beta: float,
                  pitch: float, pitch_rate: float, out: np.ndarray) -> None:
    """out += the top flex joint's force (a prescribed top only), with Kelvin-Voigt damping.

    The joint is the base spring mirrored: a ghost node v_{N+1} = r_top w eliminated, so the
    joint stiffness K_top and the bending of the last half cell act as k_top on w
    (:func:`top_joint_offset`); k_top = 0 for a free rotation.
    """
    if k_top == 0.0:
        return
    w = top_joint_offset(q, n, h, pitch) + beta * (top_joint_offset(qd, n, h, pitch_rate))
    out[2 * n - 3] += k_top * w
    out[2 * n - 1] -= k_top * w


@njit(cache=True)
def add_top_joint_tangent(n: int, k_top: float, scale: float, band: np.ndarray) -> None:
    """band += scale * d(top joint force)/dq (rows of the prescribed top are replaced later)."""
    if k_top == 0.0:
        return
    bw = (band.shape[1] - 1) // 2
    band[2 * n - 3, bw] += scale * k_top
    band[2 * n - 3, bw + 2] -= scale * k_top
    band[2 * n - 1, bw] += scale * k_top
    band[2 * n - 1, bw - 2] -= scale * k_top


# ---- the tendon in 3-D ---------------------------------------------------------------------
# Three DOFs per node, q = [u_1, v_1, w_1, ..., u_N, v_N, w_N] (u axial along z, v in-plane along
# x, w out-of-plane along y; half-bandwidth 6). The energy is the planar one with both planes:
# eps_j = (u_{j+1} - u_j)/h + (s_v^2 + s_w^2)/2, bending EI/2 (kappa_v^2 + kappa_w^2) (a round
# section: the same EI about both axes), the anchor spring and the top joint isotropic.

@njit(cache=True)
def segment_3d(q: np.ndarray, j: int, h: float) -> tuple[float, float, float]:
    """Slopes v', w' and strain u' + (v'^2 + w'^2)/2 of segment j (nodes j, j+1; node 0 fixed)."""
    uj = q[3 * j - 3] if j > 0 else 0.0
    vj = q[3 * j - 2] if j > 0 else 0.0
    wj = q[3 * j - 1] if j > 0 else 0.0
    sv = (q[3 * j + 1] - vj) / h
    sw = (q[3 * j + 2] - wj) / h
    return sv, sw, (q[3 * j] - uj) / h + 0.5 * (sv * sv + sw * sw)


@njit(cache=True)
def add_section_forces_3d(q: np.ndarray, qd: np.ndarray, n: int, h: float, ea: float,
                          ei: float, k0: float, beta: float, out: np.ndarray,
                          slack_strain: float = 0.0) -> float:
    """:func:`add_section_forces` of a tendon in 3-D (``q`` shape (3N,)): the segment force
    EA (eps + beta eps_t) on both slopes (below ``slack_strain`` the tension-only law's, as
    there; the :func:`slack_signature` of those segments is returned), the bending moments
    and the anchor spring in both planes."""
    slack = 0.0
    for j in range(n):
        sv, sw, strain = segment_3d(q, j, h)
        rate = 0.0
        if beta != 0.0:
            du = qd[3 * j] - (qd[3 * j - 3] if j > 0 else 0.0)
            dv = qd[3 * j + 1] - (qd[3 * j - 2] if j > 0 else 0.0)
            dw = qd[3 * j + 2] - (qd[3 * j - 1] if j > 0 else 0.0)
            rate = beta * (du / h + sv * dv / h + sw * dw / h)
        axial, signature = _axial_force(ea, strain, rate, j, n, slack_strain)
        slack += signature
        if j > 0:
            out[3 * j - 3] -= axial
            out[3 * j - 2] -= axial * sv
            out[3 * j - 1] -= axial * sw
        out[3 * j] += axial
        out[3 * j + 1] += axial * sv
        out[3 * j + 2] += axial * sw
    for plane in (1, 2):  # v, then w: the same stencil, offset by one DOF
        add_bending_3d(q, qd, n, h, ei, k0, beta, out, plane)
    return slack


@njit(cache=True)
def add_tangent_3d(q: np.ndarray, n: int, h: float, ea: float, ei: float, k0: float,
                   scale: float, band: np.ndarray, slack_strain: float = 0.0) -> None:
    """band += scale * d(:func:`add_section_forces_3d`)/dq (row-wise band, half-bandwidth 6);
    below ``slack_strain`` as :func:`add_tangent`."""
    g = np.empty(6)
    idx = np.empty(6, dtype=np.int64)
    for j in range(n):
        sv, sw, strain = segment_3d(q, j, h)
        g[0], g[1], g[2], g[3], g[4], g[5] = -1.0, -sv, -sw, 1.0, sv, sw
        for a in range(6):
            idx[a] = 3 * j - 3 + a
        material, geo = _axial_tangent(ea, strain, slack_strain, scale, h)
        if material == 0.0:  # slack
            continue
        _add_outer(band, idx, g, material)
        for plane in (1, 2):  # geometric stiffness N/h on both transverse blocks
            add_segment_block_3d(band, j, geo, plane)
    for plane in (1, 2):
        add_bending_tangent_3d(n, h, ei, k0, scale, band, plane)


@njit(cache=True)
def top_slopes_3d(q: np.ndarray, n: int, h: float) -> tuple[float, float]:
    """(v'(L), w'(L)) by the backward difference of the top segment [-]."""
    return (q[3 * n - 2] - q[3 * n - 5]) / h, (q[3 * n - 1] - q[3 * n - 4]) / h


@njit(cache=True)
def add_end_tension_3d(q: np.ndarray, n: int, h: float, tension: float, follower: bool,
                       out: np.ndarray) -> None:
    """:func:`add_end_tension` in 3-D: T along z, a follower's T v'(L), T w'(L) sideways."""
    out[3 * n - 3] -= tension
    if follower:
        sv, sw = top_slopes_3d(q, n, h)
        out[3 * n - 2] -= tension * sv
        out[3 * n - 1] -= tension * sw


@njit(cache=True)
def top_joint_offsets(q: np.ndarray, n: int, h: float, pitch: float,
                      roll: float) -> tuple[float, float]:
    """(o_x, o_y): node N-1 measured from the connector's axis in both planes [m],
    o_x = v_{N-1} - v_N + pitch h, o_y = w_{N-1} - w_N - roll h (pitch tilts the axis to +x,
    roll to -y, REP-103)."""
    return (q[3 * n - 5] - q[3 * n - 2] + pitch * h, q[3 * n - 4] - q[3 * n - 1] - roll * h)


@njit(cache=True)
def add_top_joint_3d(q: np.ndarray, qd: np.ndarray, n: int, h: float, k_top: float,
                     beta: float, pitch: float, pitch_rate: float, roll: float,
                     roll_rate: float, out: np.ndarray) -> None:
    """:func:`add_top_joint` in both planes: k_top on each offset of :func:`top_joint_offsets`
    (the joint is isotropic), with Kelvin-Voigt damping."""
    if k_top == 0.0:
        return
    ox, oy = top_joint_offsets(q, n, h, pitch, roll)
    rx, ry = top_joint_offsets(qd, n, h, pitch_rate, roll_rate)
    fx, fy = k_top * (ox + beta * rx), k_top * (oy + beta * ry)
    out[3 * n - 5] += fx
    out[3 * n - 2] -= fx
    out[3 * n - 4] += fy
    out[3 * n - 1] -= fy


# (the planar functions above keep their constant strides: the stride as an argument cost the
# planar step 0.2 us of 2.5 at N = 14; the 3-D ones below take the plane, 1 for v or 2 for w)

@njit(cache=True)
def add_bending_3d(q: np.ndarray, qd: np.ndarray, n: int, h: float, ei: float, k0: float,
                   beta: float, out: np.ndarray, plane: int) -> None:
    """out += the forces of the bending moments EI (kappa + beta kappa_t) at the interior
    nodes and of the anchor spring in one plane of a tendon in 3-D (node i's offset at
    3 (i - 1) + plane)."""
    for i in range(1, n):
        below, at, above = 3 * i - 6 + plane, 3 * i - 3 + plane, 3 * i + plane
        vm = q[below] if i > 1 else 0.0
        curv = q[above] - 2.0 * q[at] + vm
        if beta != 0.0:
            dvm = qd[below] if i > 1 else 0.0
            curv += beta * (qd[above] - 2.0 * qd[at] + dvm)
        moment = ei * curv / (h * h * h)
        if i > 1:
            out[below] += moment
        out[at] -= 2.0 * moment
        out[above] += moment
    out[plane] += k0 * (q[plane] + beta * qd[plane])


@njit(cache=True)
def add_segment_block_3d(band: np.ndarray, j: int, c: float, plane: int) -> None:
    """band += c (e_{j+1} - e_j)(e_{j+1} - e_j)^T on the offsets of nodes j, j+1 in one plane
    of a tendon in 3-D (node 0 fixed): a segment's geometric stiffness N/h, or its rotary
    inertia."""
    bw = (band.shape[1] - 1) // 2
    top = 3 * j + plane
    band[top, bw] += c
    if j > 0:
        band[top - 3, bw] += c
        band[top - 3, bw + 3] -= c
        band[top, bw - 3] -= c


@njit(cache=True)
def add_bending_tangent_3d(n: int, h: float, ei: float, k0: float, scale: float,
                           band: np.ndarray, plane: int) -> None:
    """band += scale * d(:func:`add_bending_3d`)/dq in one plane."""
    bw = (band.shape[1] - 1) // 2
    w = np.array([1.0, -2.0, 1.0])
    rows = np.empty(3, dtype=np.int64)
    for i in range(1, n):
        rows[0], rows[1], rows[2] = 3 * i - 6 + plane, 3 * i - 3 + plane, 3 * i + plane
        _add_outer(band, rows, w, scale * ei / (h * h * h))
    band[plane, bw] += scale * k0


@njit(cache=True)
def add_rotary_inertia_3d(qdd: np.ndarray, n: int, rotary: float, out: np.ndarray) -> None:
    """:func:`add_rotary_inertia` of a tendon in 3-D, both planes."""
    if rotary == 0.0:
        return
    for plane in (1, 2):
        prev = 0.0
        for j in range(n):
            dv = qdd[3 * j + plane] - prev
            out[3 * j + plane] += rotary * dv
            if j > 0:
                out[3 * j - 3 + plane] -= rotary * dv
            prev = qdd[3 * j + plane]


@njit(cache=True)
def add_transverse_tangent_3d(n: int, h: float, rotary: float, k_top: float, tension: float,
                              follower: bool, c_m: float, stiffness: float, c_k: float,
                              band: np.ndarray) -> None:
    """band += the rotary inertia (times c_m), the top joint's stiffness (times ``stiffness``;
    ``k_top`` 0 at a free top) and a follower load's (times c_k; ``tension`` 0 at a held top)
    in both planes of a tendon in 3-D."""
    bw = (band.shape[1] - 1) // 2
    for plane in (1, 2):
        if rotary != 0.0:
            for j in range(n):
                add_segment_block_3d(band, j, c_m * rotary, plane)
        if k_top != 0.0:  # the joint on node N-1 against the top node
            add_segment_block_3d(band, n - 1, stiffness * k_top, plane)
        if follower:
            top = 3 * n - 3 + plane
            band[top, bw] -= c_k * tension / h
            band[top, bw - 3] += c_k * tension / h


def slack_strain(p: TetherParameters) -> float:
    """The strain delta below which a segment follows the tension-only law
    (:func:`tension_only_force`), 0 for ``axial_law: linear``: the Euler load of the tendon
    pinned at both ends over its axial stiffness, delta = pi^2 EI / (L^2 EA) (6.2e-7 for the
    MIT/NREL benchmark's tendon, 931 N against its 3.83 MN; 1.7e-5 for ``tlp_tendon``), so the
    force of a segment in the transition never exceeds the Euler load, the most a buckled
    tube carries."""
    if p.axial_law != "tension_only":
        return 0.0
    return math.pi**2 * p.bending_stiffness / (p.length**2 * p.axial_stiffness)


def spatial_dofs(values: np.ndarray) -> np.ndarray:
    """A planar per-DOF array (2N,) (u, v interleaved) as the 3-D one (3N,): w takes v's
    value (the lumped masses, the same in both transverse directions)."""
    out = np.empty(3 * (values.shape[0] // 2))
    out[0::3], out[1::3], out[2::3] = values[0::2], values[1::2], values[1::2]
    return out


def spring_ghost(stiffness: float, ei: float, h: float) -> tuple[float, float]:
    """(r, k) of a rotational spring at a beam end with the ghost node v_ghost = r v_1.

    r = (K h - 2 EI) / (K h + 2 EI) (1 clamped, -1 pinned) and the stiffness
    k = EI (1 + r)^2 / (2 h^3) + K (1 - r)^2 / (4 h^2) [N/m] that the end's half-cell bending and
    the spring put on the first node's offset.
    """
    if math.isinf(stiffness):
        return 1.0, 2.0 * ei / h**3
    r = (stiffness * h - 2.0 * ei) / (stiffness * h + 2.0 * ei)
    return r, ei * (1.0 + r) ** 2 / (2.0 * h**3) + stiffness * (1.0 - r) ** 2 / (4.0 * h**2)


__all__ = ["Beam", "internal_force", "add_section_forces", "add_tangent", "spatial_dofs",
           "slack_strain", "tension_only_force",
           "first_axial_omega", "spring_ghost", "HALF_BANDWIDTH"]
