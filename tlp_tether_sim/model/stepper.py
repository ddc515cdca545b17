"""Implicit time stepper: generalized-alpha (Chung & Hulbert 1993) with Newton iterations.

The semi-discrete model is M q_tt + f_int(q) = f_ext(q, q_t, q_tt, t; T), with the Morison load
(relative-velocity drag, inertia, added mass) inside f_ext. Axial waves travel at
sqrt(E/rho) ~ 5 km/s, so an explicit scheme would need dt < h/c (milliseconds for the tether,
tens of microseconds for the lab beam). Generalized-alpha is unconditionally stable and second
order; its numerical damping at high frequencies is set by rho_infinity (1 = none, energy
conserving for the linear part). Each step solves the residual for the new acceleration by
Newton's method on the banded iteration matrix

    J = (1 - alpha_m) (M + M_added) + (1 - alpha_f) (gamma dt C_drag + beta dt^2 K_tangent),

refreshed once per step. The whole step is compiled with numba: at N = 14..100 numpy's
per-call overhead (10-20 us) would cost more than the arithmetic, and a step is a few thousand
floating-point operations.

The caller gives the end tension for every step (zero-order hold), so a controller can close
the loop one step at a time (:meth:`Stepper.step`), or a whole tension history can run at
compiled speed (:meth:`Stepper.advance`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from .banded import HALF_BANDWIDTH, band_lu, band_solve
from .beam import Beam, add_section_forces, add_tangent, stress_profile
from .current import current_velocities
from .morison import morison_load
from .parameters import SPEC_BY_NAME, ParameterError, TetherParameters
from .statics import static_equilibrium
from .waves import WaveField, elevation_at, node_kinematics

#: Columns of the records returned by :meth:`Stepper.advance`. The tensions along the tendon
#: are effective tensions, EA (u' + v'^2/2): buoyancy enters as a distributed load, so the
#: strain measures the effective tension (wall tension less the hydrostatic pressure-area
#: term); ``tension`` is the end tension applied at the top.
RECORD_COLUMNS = ("time", "tip_axial_displacement", "tip_transverse_displacement",
                  "max_axial_stress", "max_bending_stress", "max_total_stress", "tension",
                  "wave_elevation", "utilisation", "min_effective_tension",
                  "max_effective_tension", "base_rotation", "top_rotation", "base_moment")
RECORD_UNITS = ("s", "m", "m", "Pa", "Pa", "Pa", "N", "m", "-", "N", "N", "rad", "rad", "N*m")


def csv_column(name: str, unit: str) -> str:
    """Column name with its unit, as in the CSV files: ``max_total_stress_pa``, ``utilisation``."""
    suffix = {"-": "", "N*m": "nm"}.get(unit, unit.replace("/", "_per_").lower())
    return f"{name}_{suffix}" if suffix else name


#: CSV column name -> (record column, unit).
CSV_COLUMNS = {csv_column(c, u): (c, u) for c, u in zip(RECORD_COLUMNS, RECORD_UNITS)}

# Return codes of the compiled step.
_NOT_CONVERGED, _NON_FINITE, _TOO_LARGE, _SINGULAR, _OVERSTRAINED, _BUCKLED = -1, -2, -3, -4, -5, -6
_FAILURES = {
    _NOT_CONVERGED: "Newton iterations did not converge",
    _NON_FINITE: "the state became non-finite",
    _TOO_LARGE: "the transverse displacement exceeded the tether length (diverging solution)",
    _SINGULAR: "the iteration matrix is singular",
    _OVERSTRAINED: "the fibre strain exceeded divergence_strain_factor times the yield strain "
                   "(diverging solution, or far outside the elastic model)",
    _BUCKLED: "the axial compression exceeded the Euler load pi^2 EI / L^2 (buckling: the "
              "tendon cannot carry it)",
}
_ENERGY_GROWTH = -7
_FAILURES[_ENERGY_GROWTH] = ("the mechanical energy grew with no input (calm sea, constant "
                             "tension): numerical divergence")

#: Entries of the ``limits`` array of the compiled step (one packed argument, not five).
LIMIT_DISPLACEMENT, LIMIT_STRAIN, LIMIT_COMPRESSION, LIMIT_HALF_DIAMETER, LIMIT_GHOST = range(5)


#: Steps between two energy checks in :meth:`Stepper.step` (each costs a few microseconds).
ENERGY_CHECK_STEPS = 50


class SimulationError(RuntimeError):
    """The solution diverged or became non-finite; the stepper must be reset."""


@njit(cache=True)
def _slope(q: np.ndarray, i: int, n: int, h: float) -> float:
    """v' at node i (1..N): central inside, backward at the top."""
    if i == n:
        return (q[2 * n - 1] - q[2 * n - 3]) / h
    vm = q[2 * i - 3] if i > 1 else 0.0
    return (q[2 * i + 1] - vm) / (2.0 * h)


@njit(cache=True)
def check_limits(q: np.ndarray, n: int, h: float, ea: float, limits: np.ndarray) -> int:
    """0 if the state is physical, else the failure code (see ``LIMIT_*`` for ``limits``).

    Checks every segment's axial force against the Euler load, and the largest fibre strain
    |eps_axial| + (D_o/2) |v''| at every node against the strain limit; then |v| < L.
    """
    max_strain, max_comp = limits[LIMIT_STRAIN], limits[LIMIT_COMPRESSION]
    half_d, ghost = limits[LIMIT_HALF_DIAMETER], limits[LIMIT_GHOST]
    prev = 0.0
    for j in range(n):
        uj = q[2 * j - 2] if j > 0 else 0.0
        vj = q[2 * j - 1] if j > 0 else 0.0
        slope = (q[2 * j + 1] - vj) / h
        eps = (q[2 * j] - uj) / h + 0.5 * slope * slope
        if ea * eps < -max_comp:
            return _BUCKLED
        vm = q[2 * j - 3] if j > 1 else (0.0 if j == 1 else ghost * q[1])
        v0 = q[2 * j - 1] if j > 0 else 0.0
        curv = abs(q[2 * j + 1] - 2.0 * v0 + vm) / (h * h)
        axial = abs(eps) if j == 0 else 0.5 * (abs(prev) + abs(eps))
        if axial + half_d * curv > max_strain or abs(eps) > max_strain:
            return _OVERSTRAINED
        prev = eps
    for i in range(n):
        if abs(q[2 * i + 1]) > limits[LIMIT_DISPLACEMENT]:
            return _TOO_LARGE
    return 0


@njit(cache=True)
def flex_joint_state(q: np.ndarray, n: int, h: float, ei: float, ghost: float
                     ) -> tuple[float, float, float]:
    """(v'(0) from the spring's ghost node [rad], v'(L) at the free top [rad], the anchor's
    moment EI v''(0) = K v'(0) by the boundary condition [N m])."""
    return ((1.0 - ghost) * q[1] / (2.0 * h), (q[2 * n - 1] - q[2 * n - 3]) / h,
            ei * (1.0 + ghost) * q[1] / (h * h))


@njit(cache=True)
def residual(q, qd, qdd, tension, follower, n, h, ea, ei, k0, damping, mass, rotary, load, drag,
             inertia, added, w_y, w_x, dw_y, dw_x, out, w_rel):
    """out = M qdd + f_int(q) + f_damp(q, qd) - f_ext(q, qd, qdd) [N]; w_rel (N,) gets the
    relative velocities."""
    out[:] = 0.0
    add_section_forces(q, qd, n, h, ea, ei, k0, damping, out)
    for k in range(2 * n):
        out[k] += mass[k] * qdd[k] - load[k]
    if rotary != 0.0:
        prev = 0.0
        for j in range(n):
            dv = qdd[2 * j + 1] - prev
            out[2 * j + 1] += rotary * dv
            if j > 0:
                out[2 * j - 1] -= rotary * dv
            prev = qdd[2 * j + 1]
    out[2 * n - 2] -= tension
    if follower:
        out[2 * n - 1] -= tension * _slope(q, n, n, h)
    for i in range(1, n + 1):
        c = i - 1
        if drag[c] == 0.0 and inertia[c] == 0.0 and added[c] == 0.0:
            w_rel[c] = 0.0
            continue
        s = _slope(q, i, n, h)
        w_rel[c] = w_y[c] + qd[2 * i - 2] * s - w_x[c] * s - qd[2 * i - 1]
        out[2 * i - 1] -= morison_load(w_y[c], w_x[c], dw_y[c], dw_x[c], qd[2 * i - 2],
                                       qd[2 * i - 1], qdd[2 * i - 2], qdd[2 * i - 1], s,
                                       drag[c], inertia[c], added[c])


@njit(cache=True)
def iteration_matrix(q, tension, follower, n, h, ea, ei, k0, damping, mass, rotary, drag, added,
                     w_rel, c_m, c_c, c_k, band):
    """band = c_m dR/dqdd + c_c dR/dqd + c_k dR/dq (the leading terms), row-wise band."""
    bw = (band.shape[1] - 1) // 2
    band[:, :] = 0.0
    if c_k != 0.0 or c_c * damping != 0.0:
        # stiffness-proportional damping: its velocity derivative is damping * K
        add_tangent(q, n, h, ea, ei, k0, c_k + c_c * damping, band)
        if follower:
            band[2 * n - 1, bw] -= c_k * tension / h
            band[2 * n - 1, bw - 2] += c_k * tension / h
    for k in range(2 * n):
        band[k, bw] += c_m * mass[k]
    if rotary != 0.0:
        for j in range(n):
            band[2 * j + 1, bw] += c_m * rotary
            if j > 0:
                band[2 * j - 1, bw] += c_m * rotary
                band[2 * j - 1, bw + 2] -= c_m * rotary
                band[2 * j + 1, bw - 2] -= c_m * rotary
    for i in range(1, n + 1):
        c = i - 1
        s = _slope(q, i, n, h)
        band[2 * i - 1, bw] += c_m * added[c] + c_c * 2.0 * drag[c] * abs(w_rel[c])
        band[2 * i - 1, bw - 1] -= (c_m * added[c] + c_c * 2.0 * drag[c] * abs(w_rel[c])) * s


@njit(cache=True)
def gen_alpha_step(q, qd, qdd, t, dt, tension, follower, n, h, ea, ei, k0, damping, mass,
                   rotary, load, drag, inertia, added, omega, phase, hor, ver, alpha_m, alpha_f,
                   beta, gamma, tol, max_iter, limits, work, nwork, band):
    """Advance (q, qd, qdd) from t to t + dt in place. Returns iterations used, or a code < 0.

    ``limits`` is the packed physical bounds of :func:`check_limits` (shape (5,));
    ``work`` is (5, 2N) scratch, ``nwork`` (7, max(N, P)) scratch, ``band`` (2N, 9).
    """
    dof = 2 * n
    a_new, qa, va, aa, res = work[0], work[1], work[2], work[3], work[4]
    w_y, w_x, dw_y, dw_x = nwork[0, :n], nwork[1, :n], nwork[2, :n], nwork[3, :n]
    w_rel = nwork[4, :n]
    p_count = omega.shape[0]
    node_kinematics(t + (1.0 - alpha_f) * dt, omega, phase, hor, ver, w_y, w_x, dw_y, dw_x,
                    nwork[5, :p_count], nwork[6, :p_count])
    a_new[:] = qdd
    bdt2 = beta * dt * dt
    gdt = gamma * dt
    for it in range(1, max_iter + 1):
        for k in range(dof):
            q1k = q[k] + dt * qd[k] + dt * dt * (0.5 - beta) * qdd[k] + bdt2 * a_new[k]
            v1k = qd[k] + dt * (1.0 - gamma) * qdd[k] + gdt * a_new[k]
            qa[k] = (1.0 - alpha_f) * q1k + alpha_f * q[k]
            va[k] = (1.0 - alpha_f) * v1k + alpha_f * qd[k]
            aa[k] = (1.0 - alpha_m) * a_new[k] + alpha_m * qdd[k]
        residual(qa, va, aa, tension, follower, n, h, ea, ei, k0, damping, mass, rotary, load,
                 drag, inertia, added, w_y, w_x, dw_y, dw_x, res, w_rel)
        if it == 1:
            iteration_matrix(qa, tension, follower, n, h, ea, ei, k0, damping, mass, rotary, drag,
                             added, w_rel, 1.0 - alpha_m, (1.0 - alpha_f) * gdt,
                             (1.0 - alpha_f) * bdt2, band)
            if not band_lu(band):
                return _SINGULAR
        for k in range(dof):
            res[k] = -res[k]
        band_solve(band, res)
        largest = 0.0
        for k in range(dof):
            a_new[k] += res[k]
            if abs(res[k]) > largest:
                largest = abs(res[k])
        if not math.isfinite(largest):
            return _NON_FINITE
        if largest * bdt2 <= tol:
            break
    else:
        return _NOT_CONVERGED
    for k in range(dof):
        q1k = q[k] + dt * qd[k] + dt * dt * (0.5 - beta) * qdd[k] + bdt2 * a_new[k]
        qd[k] = qd[k] + dt * (1.0 - gamma) * qdd[k] + gdt * a_new[k]
        q[k] = q1k
        qdd[k] = a_new[k]
        if not (math.isfinite(q1k) and math.isfinite(qd[k])):
            return _NON_FINITE
    code = check_limits(q, n, h, ea, limits)
    return code if code < 0 else it


@njit(cache=True)
def run_steps(tensions, q, qd, qdd, t0, dt, follower, n, h, ea, ei, k0, damping, mass, rotary,
              load, drag, inertia, added, omega, phase, amplitude, hor, ver, alpha_m, alpha_f,
              beta, gamma, tol, max_iter, limits, e, outer_diameter, ghost_ratio, work, nwork, band,
              profile, record, totals, envelope):
    """Run len(tensions) steps, writing one row of RECORD_COLUMNS per step into ``record``
    (the utilisation column empty, the effective tensions as axial stresses [Pa]: the caller
    scales them), and, when ``totals`` has rows, the total stress at every node (S, N + 1)
    into it; ``envelope`` (3, N + 1) keeps the least and largest axial stress and the largest
    total stress at every node.

    Returns (steps done, total Newton iterations, code of the failing step or 0).
    """
    iters = 0
    for s in range(tensions.shape[0]):
        t = t0 + s * dt
        code = gen_alpha_step(q, qd, qdd, t, dt, tensions[s], follower, n, h, ea, ei, k0,
                              damping, mass, rotary, load, drag, inertia, added, omega, phase,
                              hor, ver, alpha_m, alpha_f, beta, gamma, tol, max_iter, limits, work,
                              nwork, band)
        if code < 0:
            return s, iters, code
        iters += code
        stress_profile(q, n, h, e, outer_diameter, ghost_ratio, profile[0], profile[1],
                       profile[2])
        amax = 0.0
        for i in range(n + 1):
            if abs(profile[0, i]) > abs(amax):
                amax = profile[0, i]
        record[s, 0] = t + dt
        record[s, 1] = q[2 * n - 2]
        record[s, 2] = q[2 * n - 1]
        record[s, 3] = amax
        record[s, 4] = profile[1].max()
        record[s, 5] = profile[2].max()
        if totals.shape[0] > 0:
            totals[s, :] = profile[2]
        record[s, 6] = tensions[s]
        record[s, 7] = elevation_at(t + dt, omega, phase, amplitude)
        low, high = profile[0, 0], profile[0, 0]
        for i in range(n + 1):
            a = profile[0, i]
            low, high = min(low, a), max(high, a)
            envelope[0, i] = min(envelope[0, i], a)
            envelope[1, i] = max(envelope[1, i], a)
            envelope[2, i] = max(envelope[2, i], profile[2, i])
        record[s, 9] = low
        record[s, 10] = high
        record[s, 11], record[s, 12], record[s, 13] = flex_joint_state(q, n, h, ei, ghost_ratio)
    return tensions.shape[0], iters, 0


def generalized_alpha_coefficients(rho_infinity: float) -> tuple[float, float, float, float]:
    """(alpha_m, alpha_f, beta, gamma) of Chung & Hulbert for a spectral radius rho_inf in [0, 1]."""
    r = rho_infinity
    alpha_m = (2.0 * r - 1.0) / (r + 1.0)
    alpha_f = r / (r + 1.0)
    gamma = 0.5 - alpha_m + alpha_f
    beta = 0.25 * (1.0 - alpha_m + alpha_f) ** 2
    return alpha_m, alpha_f, beta, gamma


@dataclass
class Tip:
    """Tip state: axial u(L) and transverse v(L) displacement [m] and velocity [m/s]."""

    axial: float
    transverse: float
    axial_velocity: float
    transverse_velocity: float


class Stepper:
    """Time integrator of one tether (the model's only stateful object).

    Parameters
    ----------
    params : TetherParameters
        Model, sea state and numerics; ``params.tension`` is the initial end tension [N].

    Attributes
    ----------
    status : str
        ``"running"`` or ``"failed"`` (after a divergence; :meth:`reset` recovers).
    message : str
        Why it failed, empty otherwise.
    steps, iterations : int
        Steps taken and Newton iterations used since the last reset.
    time : float
        Simulated time [s].
    """

    def __init__(self, params: TetherParameters) -> None:
        self.params = params
        self.beam = Beam.from_parameters(params)
        self._alpha = generalized_alpha_coefficients(params.rho_infinity)
        n = params.nodes
        self._work = np.zeros((5, 2 * n))
        self._nwork = np.zeros((7, max(n, params.wave_components + 1)))  # + the current
        self._band = np.zeros((2 * n, 2 * HALF_BANDWIDTH + 1))
        self._profile = np.zeros((3, n + 1))
        self._make_limits()
        self.reset(params.wave_seed)

    # ---- state ----------------------------------------------------------------------------
    def reset(self, seed: int | None = None, *, tension: float | None = None) -> None:
        """Restart at t = 0 from the initial state (under ``params.tension``).

        Parameters
        ----------
        seed : int, optional
            Seed of the random phases; default: keep the current one.
        tension : float, optional
            Start from the equilibrium under this end tension instead [N] (a tension law
            whose first value is not ``params.tension`` starts without a step).
        """
        p = self.params
        if seed is not None and seed != p.wave_seed:
            self.params = p = p.replace(wave_seed=int(seed))
        self._make_waves()
        self.tension = p.tension if tension is None else float(tension)
        n = p.nodes
        if p.initial_state == "static":
            self.q = static_equilibrium(self.beam, self.tension, lateral=self.current_drag())
        else:
            self.q = np.zeros(2 * n)
        self.qd = np.zeros(2 * n)
        self.time = 0.0
        self.steps = 0
        self.iterations = 0
        self.status = "running"
        self.message = ""
        self._energy_ref: float | None = None
        self._envelope = np.empty((3, n + 1))
        self._envelope[0], self._envelope[1:] = np.inf, -np.inf
        self.qdd = self.acceleration(self.q, self.qd, self.time, self.tension)

    def set_state(self, q: np.ndarray, qd: np.ndarray, *, time: float = 0.0) -> None:
        """Impose displacements and velocities (each shape (2N,), interleaved u, v) [m, m/s]."""
        self.q = np.array(q, dtype=float)
        self.qd = np.array(qd, dtype=float)
        self.time = float(time)
        self._energy_ref = None
        self.qdd = self.acceleration(self.q, self.qd, self.time, self.tension)

    def update(self, **changes) -> None:
        """Apply live-changeable parameters without restarting (sea state, Morison coefficients).

        Raises
        ------
        ParameterError
            If a value is invalid, or the parameter cannot change while running (see
            ``Spec.live``); nothing is changed then.
        """
        frozen = [k for k in changes if k in SPEC_BY_NAME and not SPEC_BY_NAME[k].live]
        if frozen:
            raise ParameterError(f"parameter(s) {', '.join(frozen)} cannot change while running; "
                                 "restart with the new value")
        old = self.params
        self.params = old.replace(**changes)  # validates
        self.beam = Beam.from_parameters(self.params)
        self._make_limits()
        self._energy_ref = None
        if any(getattr(old, k) != getattr(self.params, k) for k in (
                "significant_wave_height", "wave_seed", "spectrum", "peak_period",
                "peak_enhancement", "current_speed")):
            self._make_waves()

    def _make_waves(self) -> None:
        p = self.params
        common = dict(depth=p.water_depth, components=p.wave_components,
                      energy_fraction=p.wave_energy_fraction, seed=p.wave_seed, gravity=p.gravity)
        if p.spectrum == "jonswap":
            self.waves = WaveField.jonswap(p.significant_wave_height, p.peak_period,
                                           peak_enhancement=p.peak_enhancement, **common)
        else:
            self.waves = WaveField.pierson_moskowitz(p.significant_wave_height, **common)
        hor, ver = self.waves.depth_factors(self.beam.wet_height)
        dry = self.beam.wet_length <= 0.0
        hor[dry] = 0.0
        ver[dry] = 0.0
        w = self.waves
        self._omega, self._phase, self._amplitude = w.omega, w.phase, w.amplitude
        self._current = current_velocities(p, self.beam.wet_height)
        self._current[dry] = 0.0
        if np.any(self._current != 0.0):
            # the steady current as one more component: omega = 0, cos(0) = 1, no elevation
            hor = np.hstack([hor, self._current[:, None]])
            ver = np.hstack([ver, np.zeros((len(ver), 1))])
            self._omega = np.append(w.omega, 0.0)
            self._phase = np.append(w.phase, 0.0)
            self._amplitude = np.append(w.amplitude, 0.0)
        self._hor, self._ver = np.ascontiguousarray(hor), np.ascontiguousarray(ver)

    def current_drag(self) -> np.ndarray:
        """Drag of the steady current on the tether at rest, per node, shape (N,) [N]."""
        return self.beam.drag * np.abs(self._current) * self._current
    def acceleration(self, q: np.ndarray, qd: np.ndarray, t: float, tension: float) -> np.ndarray:
        """Solve the equations of motion for q_tt at a given state, shape (2N,) [m/s^2]."""
        b, p = self.beam, self.params
        n = p.nodes
        kin = np.zeros((4, n))
        cbuf, sbuf = np.zeros(len(self._omega)), np.zeros(len(self._omega))
        node_kinematics(t, self._omega, self._phase, self._hor, self._ver,
                        kin[0], kin[1], kin[2], kin[3], cbuf, sbuf)
        res, w_rel, zero = np.zeros(2 * n), np.zeros(n), np.zeros(2 * n)
        residual(q, qd, zero, tension, *self._model_args(), kin[0], kin[1], kin[2], kin[3], res,
                 w_rel)
        band = np.zeros((2 * n, 2 * HALF_BANDWIDTH + 1))
        iteration_matrix(q, tension, p.tension_direction == "follower", n, b.h,
                         p.axial_stiffness, p.bending_stiffness, b.base_stiffness, b.damping,
                         b.mass, b.rotary, b.drag, b.added, w_rel, 1.0, 0.0, 0.0, band)
        band_lu(band)
        rhs = -res
        band_solve(band, rhs)
        return rhs

    # ---- stepping -------------------------------------------------------------------------
    def _model_args(self) -> tuple:
        """The tether's arguments of the compiled kernels, from ``follower`` to ``added``."""
        b, p = self.beam, self.params
        return (p.tension_direction == "follower", p.nodes, b.h, p.axial_stiffness,
                p.bending_stiffness, b.base_stiffness, b.damping, b.mass, b.rotary, b.load,
                b.drag, b.inertia, b.added)

    def _tolerance(self) -> tuple[float, int]:
        return 1e-10 * self.params.length, 30

    def _make_limits(self) -> None:
        """Physical bounds checked after every step (see :func:`check_limits`)."""
        p = self.params
        self._limits = np.zeros(5)
        self._limits[LIMIT_DISPLACEMENT] = p.length
        self._limits[LIMIT_STRAIN] = p.divergence_strain_factor * p.yield_stress / p.youngs_modulus
        # the Euler load of the whole tendon pinned at both ends: a tendon with no lateral support
        # between its ends cannot carry more (a clamped-free column under its own weight buckles
        # at 7.84 EI/L^2 of total weight, below this)
        self._limits[LIMIT_COMPRESSION] = math.pi**2 * p.bending_stiffness / p.length**2
        self._limits[LIMIT_HALF_DIAMETER] = 0.5 * p.outer_diameter
        self._limits[LIMIT_GHOST] = self.beam.ghost_ratio

    def advance(self, tensions: np.ndarray | float, steps: int | None = None, *,
                stress_history: np.ndarray | None = None) -> np.ndarray:
        """Run several steps at compiled speed.

        Parameters
        ----------
        tensions : array_like, shape (S,), or float
            End tension for each step [N] (or one value for ``steps`` steps).
        steps : int, optional
            Number of steps when ``tensions`` is a single value.
        stress_history : ndarray, shape (S, N + 1), optional
            Filled with the total stress at every node after each step [Pa] (for fatigue at
            the most loaded section).

        Returns
        -------
        ndarray, shape (S, len(RECORD_COLUMNS))
            One row per step, columns :data:`RECORD_COLUMNS` (units :data:`RECORD_UNITS`).

        Raises
        ------
        SimulationError
            If the solution diverges; the rows before are kept in ``error.records``.
        """
        self._check_running()
        if np.ndim(tensions) == 0:
            tensions = np.full(int(steps if steps is not None else 1), float(tensions))
        tensions = np.ascontiguousarray(tensions, dtype=float)
        if not np.all(np.isfinite(tensions)):
            raise ValueError("tensions must be finite [N]")
        record = np.zeros((tensions.shape[0], len(RECORD_COLUMNS)))
        if np.any(tensions != self.tension):
            self._energy_ref = None  # an input: the energy may change
        p, b = self.params, self.beam
        if stress_history is None:
            totals = np.zeros((0, p.nodes + 1))
        elif stress_history.shape != (tensions.shape[0], p.nodes + 1):
            raise ValueError(f"stress_history must have shape {(tensions.shape[0], p.nodes + 1)}")
        else:
            totals = stress_history
        am, af, beta, gamma = self._alpha
        tol, max_iter = self._tolerance()
        done, iters, code = run_steps(
            tensions, self.q, self.qd, self.qdd, self.time, p.time_step, *self._model_args(),
            self._omega, self._phase, self._amplitude, self._hor,
            self._ver, am, af, beta, gamma, tol, max_iter, self._limits, p.youngs_modulus,
            p.outer_diameter, b.ghost_ratio, self._work, self._nwork, self._band, self._profile,
            record, totals, self._envelope)
        record[:done, 8] = record[:done, 5] / p.allowable_stress
        record[:done, 9:11] *= p.area
        t_start = self.time
        self.steps += done
        self.iterations += iters
        self.time = t_start + done * p.time_step
        if done:
            self.tension = float(tensions[done - 1])
        if code == 0 and done and not self._energy_ok():
            code = _ENERGY_GROWTH
        if code < 0:
            self._fail(code)
            err = SimulationError(f"{self.message} at t = {self.time:.6g} s")
            err.records = record[:done]
            raise err
        return record

    def step(self, tension: float | None = None) -> None:
        """Advance one time step with end tension ``tension`` [N] (default: the last one).

        Raises
        ------
        SimulationError
            If the solution diverges or becomes non-finite; :attr:`status` becomes "failed".
        ValueError
            If ``tension`` is not finite.
        """
        self._check_running()
        if tension is not None:
            if not math.isfinite(tension):
                raise ValueError(f"tension = {tension!r} is not finite [N]")
            if tension != self.tension:
                self._energy_ref = None  # an input: the energy may change
            self.tension = float(tension)
        p = self.params
        am, af, beta, gamma = self._alpha
        tol, max_iter = self._tolerance()
        code = gen_alpha_step(
            self.q, self.qd, self.qdd, self.time, p.time_step, self.tension, *self._model_args(),
            self._omega, self._phase, self._hor, self._ver, am, af, beta,
            gamma, tol, max_iter, self._limits, self._work, self._nwork, self._band)
        if code >= 0:
            self.steps += 1
            self.iterations += code
            self.time += p.time_step
            if self.steps % ENERGY_CHECK_STEPS == 0 and not self._energy_ok():
                code = _ENERGY_GROWTH
        if code < 0:
            self._fail(code)
            raise SimulationError(f"{self.message} at t = {self.time:.6g} s")

    def _energy_ok(self) -> bool:
        """False if the energy grew while nothing put energy in (calm sea, same tension).

        The measure is the energy above the static equilibrium under the current tension (the
        potential's minimum), referred to its value at the first check after the inputs last
        changed. Drag and numerical damping only remove energy, so growth beyond twice the
        reference plus a floor (a stretch of 1e-6 L) cannot come from the physics, only from a
        diverging solution.
        """
        p = self.params
        if (self.waves.variance > 0.0 or p.tension_direction == "follower"
                or np.any(self._current != 0.0)):
            return True  # waves and current put energy in; a follower load is not conservative
        floor = 0.5 * p.axial_stiffness * p.length * 1e-12
        if self._energy_ref is None:  # first check at these inputs: the reference
            self._energy_min = self._potential(static_equilibrium(self.beam, self.tension))
            self._energy_ref = max(self.energy() - self._energy_min, 0.0)
            return True
        return self.energy() - self._energy_min <= 2.0 * self._energy_ref + floor

    def _check_running(self) -> None:
        if self.status != "running":
            raise SimulationError(f"stepper has failed ({self.message}); call reset()")

    def _fail(self, code: int) -> None:
        self.status = "failed"
        self.message = _FAILURES.get(code, f"step failed with code {code}")

    # ---- outputs --------------------------------------------------------------------------
    @property
    def tip(self) -> Tip:
        """Displacements and velocities of the top node."""
        return Tip(float(self.q[-2]), float(self.q[-1]), float(self.qd[-2]), float(self.qd[-1]))

    def stresses(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(axial, bending, total) stress at the nodes 0..N, each shape (N + 1,) [Pa]."""
        p, b = self.params, self.beam
        prof = np.zeros((3, p.nodes + 1))
        stress_profile(self.q, p.nodes, b.h, p.youngs_modulus, p.outer_diameter, b.ghost_ratio,
                       prof[0], prof[1], prof[2])
        return prof[0], prof[1], prof[2]

    def stress_maxima(self, stresses: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
                      ) -> tuple[float, float, float]:
        """Largest axial (signed, by magnitude), bending and total stress over the length [Pa]
        (from ``stresses``, :meth:`stresses`' result, when the caller already has it)."""
        axial, bending, total = self.stresses() if stresses is None else stresses
        return float(axial[np.argmax(np.abs(axial))]), float(bending.max()), float(total.max())

    def flex_joints(self) -> tuple[float, float, float]:
        """(rotation at the anchor v'(0) [rad], at the top v'(L) [rad], anchor moment
        EI v''(0) = K v'(0) [N m]) now; the same formulas as the record columns."""
        p, b = self.params, self.beam
        return flex_joint_state(self.q, p.nodes, b.h, p.bending_stiffness, b.ghost_ratio)

    def tension_envelope(self) -> tuple[np.ndarray, np.ndarray]:
        """Least and largest effective tension at the nodes 0..N over the steps run by
        :meth:`advance` since the last reset, each shape (N + 1,) [N]."""
        return self._envelope[0] * self.params.area, self._envelope[1] * self.params.area

    def utilisation_envelope(self) -> np.ndarray:
        """Largest utilisation at the nodes 0..N over the steps run by :meth:`advance` since the
        last reset, shape (N + 1,) [-]."""
        return self._envelope[2] / self.params.allowable_stress

    def utilisation(self, stresses: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
                    ) -> tuple[float, float]:
        """(largest utilisation, least axial force) over the length now.

        ``stresses`` is :meth:`stresses`' result when the caller already has it.

        Returns
        -------
        utilisation : float
            Max total stress / ``params.allowable_stress`` [-].
        min_axial_force : float
            Least axial force EA (u' + v'^2/2) [N] (negative: compression).
        """
        axial, _, total = self.stresses() if stresses is None else stresses
        p = self.params
        return float(total.max()) / p.allowable_stress, float(axial.min()) * p.area

    @property
    def wave_elevation(self) -> float:
        """Surface elevation above the anchor now [m]."""
        w = self.waves
        return float(elevation_at(self.time, w.omega, w.phase, w.amplitude))

    def shape(self) -> tuple[np.ndarray, np.ndarray]:
        """Deformed shape: (vertical position x + u, horizontal displacement v), each (N + 1,) [m]."""
        u = np.concatenate(([0.0], self.q[0::2]))
        v = np.concatenate(([0.0], self.q[1::2]))
        return self.beam.x + u, v

    def _potential(self, q: np.ndarray) -> float:
        """Elastic energy minus the work of the dead-load tension and the static loads [J]."""
        return (self.beam.strain_energy(q) - self.tension * float(q[-2])
                - float(self.beam.load @ q))

    def energy(self) -> float:
        """Kinetic (with the added mass of the water) plus potential energy [J]: elastic, minus
        the work of a constant dead-load tension and of weight and buoyancy."""
        added = 0.5 * float(np.sum(self.beam.added * self.qd[1::2] ** 2))
        return self.beam.kinetic_energy(self.qd) + added + self._potential(self.q)
