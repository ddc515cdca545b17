"""Implicit time stepper: generalized-alpha (Chung & Hulbert 1993) with Newton iterations.

The semi-discrete model is M q_tt + f_int(q) = f_ext(q, q_t, q_tt, t; T), with the Morison load
(relative-velocity drag, inertia, added mass) inside f_ext. Axial waves travel at
sqrt(E/rho) ~ 5 km/s, so an explicit scheme would need dt < h/c (milliseconds for the tether,
tens of microseconds for the lab beam). Generalized-alpha is unconditionally stable and second
order; its numerical damping at high frequencies is set by rho_infinity (1 = none, energy
conserving for the linear part). Each step solves the residual for the new acceleration by
Newton's method on the banded iteration matrix

    J = (1 - alpha_m) (M + M_added) + (1 - alpha_f) (gamma dt C_drag + beta dt^2 K_tangent),

factorised and kept across steps (a modified Newton method, see :mod:`.kernels`). The whole
step is compiled with numba: at N = 14..100 numpy's per-call overhead (10-20 us) would cost more
than the arithmetic, and a step is a few thousand floating-point operations.

In ``top_boundary: motion`` the top node follows the platform's connector (its displacement,
velocity and acceleration are prescribed in every iteration, and its equations give the
connector's force instead), and the top flex joint couples the pitch (and the roll in 3-D).

A tendon is planar (u, v) or in 3-D (u, v, w; ``tendon_model``, :attr:`Stepper.dims`): ``auto``
takes 3-D only when something is out of the x-z plane, so a planar case runs the planar
kernels.

The caller gives the end tension for every step (zero-order hold), so a controller can close
the loop one step at a time (:meth:`Stepper.step`), or a whole tension history can run at
compiled speed (:meth:`Stepper.advance`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .._threads import single_blas
from . import kernels
from .beam import Beam, slack_strain, spatial_dofs
from .boundary import MotionSource, TopBoundary
from .budget import check_memory, describe, stepper_bytes
from .code_check import CodeCheck
from .columns import NamedColumns
from .current import current_drag, node_currents
from .diagnosis import likely_input
from ..errors import SimulationError  # defined there for the command line; re-exported
from .kernels import DRIVE_COLUMNS, DRIVE_TENSION, PLANAR_DRIVE_COLUMNS, Scheme, Tether, Unit
from .motion import (DEGREES_OF_FREEDOM, HarmonicMotion, RaoMotion, drive_rows, motion_source,
                     ramped)
from .parameters import SPEC_BY_NAME, ParameterError, TetherParameters
from .statics import spatial_state, static_equilibrium
from .waves import WaveField, elevation_at

#: Columns of the records returned by :meth:`Stepper.advance`. The tensions along the tendon
#: are effective tensions, EA (u' + v'^2/2): buoyancy enters as a distributed load, so the
#: strain measures the effective tension (wall tension less the hydrostatic pressure-area
#: term); the wall (true) tension T_w = T_e + p_i A_i - p_e A_e has its own columns
#: (:mod:`.pressure`); ``tension`` is the end tension applied at the top. ``utilisation`` is the
#: code check's (:mod:`.code_check`: von Mises with the pressure's hoop and radial stresses, or
#: collapse, the larger), ``utilisation_von_mises`` its von Mises part alone,
#: ``utilisation_axial_bending`` the total stress |sigma_a| + sigma_b over the same allowable.
#: The transverse columns are in the x-z plane (v, rotations about y); the ``out_of_plane``
#: ones and ``top_force_y`` are their y-z counterparts (w, rotations about x: 0 for a planar
#: tendon); the bending stresses come from the resultant curvature.
RECORD_COLUMNS = ("time", "tip_axial_displacement", "tip_transverse_displacement",
                  "max_axial_stress", "max_bending_stress", "max_total_stress", "tension",
                  "wave_elevation", "utilisation", "min_effective_tension",
                  "max_effective_tension", "base_rotation", "top_rotation", "base_moment",
                  "top_force_x", "top_force_z", "utilisation_von_mises",
                  "utilisation_axial_bending", "min_wall_tension", "max_wall_tension",
                  "tip_out_of_plane_displacement", "top_force_y", "base_rotation_out_of_plane",
                  "top_rotation_out_of_plane", "base_moment_out_of_plane")
#: The record columns of the y-z plane: exactly 0 for a planar tendon.
OUT_OF_PLANE_COLUMNS = RECORD_COLUMNS[RECORD_COLUMNS.index("tip_out_of_plane_displacement"):]
RECORD_UNITS = ("s", "m", "m", "Pa", "Pa", "Pa", "N", "m", "-", "N", "N", "rad", "rad", "N*m",
                "N", "N", "-", "-", "N", "N", "m", "N", "rad", "rad", "N*m")


#: Newton stops when its correction of the displacements is below this fraction of the length.
#: 1e-9 L: against a solution to 1e-14 L (tlp_tendon and the tether at N = 100, 80 s) the largest
#: stress moves by 1.6e-6 of itself, the top tension by 0.25 N and the tip by 6e-9 m, 600 times
#: below what halving the time step changes (0.1 %); 1e-10 L needed a second iteration at most
#: steps of a moving top at N >= 100 (1.85 a step against 1.45 now).
NEWTON_TOLERANCE = 1e-9

#: Record column name -> index.
COLUMN = {name: i for i, name in enumerate(RECORD_COLUMNS)}


class Records(NamedColumns):
    """Rows of :meth:`Stepper.advance`, shape (S, len(RECORD_COLUMNS)), whose columns are also
    attributes by name: ``rec.time``, ``rec.max_total_stress`` (each shape (S,), units of
    :data:`RECORD_UNITS`). Slices stay :class:`Records`; it is an ndarray everywhere else."""

    columns = RECORD_COLUMNS
    units = RECORD_UNITS


def csv_column(name: str, unit: str) -> str:
    """Column name with its unit, as in the CSV files: ``max_total_stress_pa``, ``utilisation``."""
    suffix = {"-": "", "N*m": "nm"}.get(unit, unit.replace("/", "_per_").lower())
    return f"{name}_{suffix}" if suffix else name


#: CSV column name -> (record column, unit).
CSV_COLUMNS = {csv_column(c, u): (c, u) for c, u in zip(RECORD_COLUMNS, RECORD_UNITS)}

_FAILURES = {
    kernels.NOT_CONVERGED: "Newton iterations did not converge",
    kernels.NON_FINITE: "the state became non-finite",
    kernels.TOO_LARGE: "the transverse displacement exceeded the tether length (diverging "
                       "solution)",
    kernels.SINGULAR: "the iteration matrix is singular",
    kernels.OVERSTRAINED: "the fibre strain exceeded divergence_strain_factor times the yield "
                          "strain (diverging solution, or far outside the elastic model)",
    kernels.BUCKLED: "the axial compression exceeded the Euler load pi^2 EI / L^2 (buckling: "
                     "the tendon cannot carry it)",
}
_ENERGY_GROWTH = -7
_FAILURES[_ENERGY_GROWTH] = ("the mechanical energy grew with no input (calm sea, constant "
                             "tension): numerical divergence")

#: Steps between two energy checks in :meth:`Stepper.step` (each costs a few microseconds).
ENERGY_CHECK_STEPS = 50
#: Steps a factorised iteration matrix is kept at most (modified Newton; see :mod:`.kernels`).
REFACTOR_EVERY = 16
#: Steps between direct evaluations of the wave phases (rotation in between).
RESYNC_EVERY = 1000


#: The own motion source of a tendon not built yet (a layout drives its tops itself).
_UNBUILT = object()


def _state_array(name: str, value: object, size: int, layout: str) -> np.ndarray:
    """``value`` as a new float array of shape (size,), or ValueError naming ``name`` and the
    ``layout`` of its entries."""
    array = np.asarray(value)
    if array.dtype.kind not in "biuf":
        raise ValueError(f"set_state: {name} must be real numbers, got dtype {array.dtype}")
    if array.shape != (size,):
        raise ValueError(f"set_state: {name} must have shape ({size},) ({layout}), "
                         f"got {array.shape}")
    if not np.all(np.isfinite(array)):
        bad = int(np.sum(~np.isfinite(array)))
        raise ValueError(f"set_state: {name} must be finite; {bad} values are not")
    return np.array(array, dtype=float)


def _same_row(a: np.ndarray | None, b: np.ndarray | None) -> bool:
    """Two start drive rows (or None) are the same."""
    if a is None or b is None:
        return a is b
    return bool(np.array_equal(a, b))


def generalized_alpha_coefficients(rho_infinity: float) -> tuple[float, float, float, float]:
    """(alpha_m, alpha_f, beta, gamma) of Chung & Hulbert for a spectral radius rho_inf in
    [0, 1]."""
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
    out_of_plane: float = 0.0           # w(L) [m]
    out_of_plane_velocity: float = 0.0  # [m/s]


def choose_dims(p: TetherParameters, direction: np.ndarray, *, top_out_of_plane: bool = False,
                rao: bool = False) -> int:
    """DOFs per node from ``tendon_model``: 3 when asked, or (``auto``) when a wave component
    (headings ``direction`` (P,) [rad]) or the current has a heading, or the top moves out of
    the x-z plane (``top_out_of_plane``: the start's sway or roll); else 2.

    Raises
    ------
    ParameterError
        If ``planar`` is asked for a case out of the plane, or the RAO motion source (``rao``)
        for one (its table is the platform's response to head seas).
    """
    reasons = []
    # the planar kernels take every component and the current along +x (a heading of
    # 180 deg is in the plane too, but its signs are the 3-D kernels' business)
    if p.significant_wave_height > 0.0 and np.any(direction != 0.0):
        reasons.append("waves with a heading" if p.spreading == "none"
                       else f"a spread sea (spreading {p.spreading!r})")
    if p.current_speed != 0.0 and p.current_heading != 0.0:
        reasons.append(f"current_heading = {p.current_heading:g} deg")
    if top_out_of_plane:
        reasons.append("a sway or roll of the top")
    if reasons and rao:
        raise ParameterError("motion_source 'rao': the RAO table is the platform's response "
                             "to head seas (surge, heave, pitch); it cannot take "
                             + ", ".join(reasons))
    if p.tendon_model == "planar" and reasons:
        raise ParameterError(f"tendon_model 'planar' cannot take {', '.join(reasons)}: "
                             "use 'auto' or 'spatial'")
    return 3 if p.tendon_model == "spatial" or reasons else 2


class Stepper:
    """Time integrator of one tether (the model's only stateful object).

    Parameters
    ----------
    params : TetherParameters
        Model, sea state and numerics; ``params.tension`` is the initial end tension [N].
    wave_offset : float
        Position of the tendon along the wave direction [m] (a tendon of a layout): every
        component's phase advanced by k x, so the tendon, its elevation record and its own
        motion source see the sea there (the long-crested sea travels towards +x).
    wave_offset_y : float
        Its position along y [m]: a component travelling at heading b sees the phase
        k (x cos b + y sin b) (a tendon in 3-D; a planar one sees k x).
    motion : ndarray, shape (DRIVE_COLUMNS,), optional
        ``motion``: the connector's drive row at t = 0 (see :meth:`reset`).
    waves : WaveField, optional
        The sea's components at x = 0, when the caller has built them already from the same
        sea parameters (the tendons of a layout share one; default: built from ``params``).
    driven : bool
        ``motion``: the caller gives every drive row (a coupled platform's connector), so the
        limits of the tendon's own motion source (the RAO table's head seas) do not apply.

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
    code_check : CodeCheck
        The pressure-aware code check's constants along the tendon (:mod:`.code_check`).
    dims : int
        DOFs per node: 2 (planar, u, v) or 3 (in 3-D, u, v, w), from ``tendon_model``.
    """

    def __init__(self, params: TetherParameters, *, wave_offset: float = 0.0,
                 wave_offset_y: float = 0.0, motion: np.ndarray | None = None,
                 waves: WaveField | None = None, driven: bool = False) -> None:
        #: the caller gives every drive row (a coupled platform), the own motion source unused
        self.driven = bool(driven)
        for name, value in (("wave_offset", wave_offset), ("wave_offset_y", wave_offset_y)):
            if not math.isfinite(value):
                raise ValueError(f"{name} = {value!r} is not finite [m]")
        check_memory(stepper_bytes(params), f"a tendon of {describe(params)}")
        self.wave_offset = float(wave_offset)
        self.wave_offset_y = float(wave_offset_y)
        self.params = params
        self.beam = Beam.from_parameters(params)
        am, af, beta, gamma = generalized_alpha_coefficients(params.rho_infinity)
        self._scheme = Scheme(params.time_step, am, af, beta, gamma,
                              NEWTON_TOLERANCE * params.length, 30, REFACTOR_EVERY, RESYNC_EVERY)
        self._statics: dict[tuple[float, int], np.ndarray] = {}  # see _static_shape
        self._start_motion = motion  # with the sea: whether the tendon is planar
        self._make_waves(waves)
        self.reset(motion=motion)

    # ---- state ----------------------------------------------------------------------------
    @property
    def top(self) -> TopBoundary:
        """The top boundary (force, or motion and its source)."""
        return self.params.top

    @property
    def motion(self) -> bool:
        """True when the top follows the platform (``top_boundary: motion``)."""
        return self.params.top.prescribed

    @property
    def source(self) -> HarmonicMotion | RaoMotion | None:
        """The motion source in use (``motion``: harmonic or RAO, on this tendon's sea; None
        for ``topic``, where the caller gives the motion)."""
        return self._resolved_motion()

    @property
    def scheme(self) -> Scheme:
        """The time integration's coefficients and Newton's settings (for the kernels)."""
        return self._scheme

    @property
    def unit(self) -> Unit:
        """This tendon's compiled model, sea, scratch and state, by name (what a compiled
        block of a tendon set steps it with): the arrays themselves, not copies, so they are
        valid until the next :meth:`reset` or :meth:`update`."""
        return Unit(self._tether, self._sea, self._scratch, self.q, self.qd, self.qdd,
                    self._envelope)

    @property
    def neutral_top(self) -> tuple[float, float]:
        """(axial, transverse) position of the top connector at neutral: where the static top
        tension is the initial tension [m] (its own current drag bends the tendon)."""
        return self._tether.top_u0, self._tether.top_v0

    def share_sea(self, **arrays: np.ndarray) -> None:
        """Use ``arrays`` (fields of :class:`~.kernels.Sea`, each equal to this tendon's own)
        instead of its own copies: tendons of one geometry in one sea share their depth
        factors (see :func:`~.tendon_set.share_sea_arrays`)."""
        for name, value in arrays.items():
            mine = getattr(self._sea, name)
            if value.shape != mine.shape or not np.array_equal(value, mine):
                raise ValueError(f"share_sea: {name} differs from this tendon's own")
        self._sea = self._sea._replace(**arrays)

    def reset(self, seed: int | None = None, *, tension: float | None = None,
              motion: np.ndarray | None = None) -> None:
        """Restart at t = 0 from the initial state (under ``params.tension``).

        Parameters
        ----------
        seed : int, optional
            Seed of the random phases; default: keep the current one.
        tension : float, optional
            Start from the equilibrium under this end tension instead [N] (a tension law
            whose first value is not ``params.tension`` starts without a step).
        motion : ndarray, shape (DRIVE_COLUMNS,), optional
            ``motion``: the connector's drive row at t = 0 (default: the own motion source's).
        """
        p = self.params
        if seed is not None and seed != p.wave_seed:
            self.params = p = p.replace(wave_seed=int(seed))
            self._start_motion = motion
            self._make_waves()  # a new sea; otherwise the one built stays (it is not stepped)
        elif not _same_row(motion, self._start_motion):
            self._start_motion = motion
            if self._choose_dims(self.waves.direction) != self.dims:  # a sway or roll came
                self._make_waves(self._waves_at_origin)  # (or went): the sea for the new dims
        self._scratch = kernels.make_scratch(p.nodes, self._sea, self.dims)
        self._motion = self._own_motion
        self.tension = p.tension if tension is None else float(tension)
        n, dims = p.nodes, self.dims
        static = self._static_shape(self.tension)
        self.q = static.copy() if p.initial_state == "static" else np.zeros(dims * n)
        self.qd = np.zeros(dims * n)
        # the neutral top: where the static top tension is ``tension`` (the force-mode statics,
        # where a free top drifts in the current), or above the anchor at that height
        above_anchor = self.motion and p.motion_reference == "anchor"
        top = static[dims * (n - 1):]
        if above_anchor:
            self._make_tether(float(top[0]), 0.0, 0.0)
        else:
            self._make_tether(float(top[0]), float(top[1]), float(top[2]) if dims == 3 else 0.0)
        if above_anchor and p.initial_state == "static":  # a first guess, relaxed below
            for k in range(1, dims):
                self.q[k::dims] -= self.beam.x[1:] / p.length * top[k]
        self.time = 0.0
        self.steps = 0
        self.iterations = 0
        self.status = "running"
        self.message = ""
        self._energy_ref: float | None = None
        self._envelope = np.empty((4, n + 1))
        self._envelope[0], self._envelope[1:] = np.inf, -np.inf
        self._drive = np.zeros(DRIVE_COLUMNS)
        self._drive[DRIVE_TENSION] = self.tension
        if self.motion:
            if motion is not None:
                self._drive[:] = motion
            elif not self.top.sampled:
                self._drive[:] = self.motion_drive([0.0])[0]
            self._drive[DRIVE_TENSION] = 0.0
            # a connector away from neutral at t = 0: the quasi-static shape of a taut rod, the
            # offsets and their rates growing linearly from the anchor
            along = self.beam.x[1:] / p.length
            d = self._drive
            self._check_in_plane(d[None, :])
            columns = ((kernels.DRIVE_HEAVE, kernels.DRIVE_HEAVE_RATE),
                       (kernels.DRIVE_SURGE, kernels.DRIVE_SURGE_RATE),
                       (kernels.DRIVE_SWAY, kernels.DRIVE_SWAY_RATE))
            for k, (offset, rate) in enumerate(columns[:dims]):
                self.q[k::dims] += along * d[offset]
                self.qd[k::dims] = along * d[rate]
        if above_anchor and p.initial_state == "static" and np.any(top[1:] != 0.0):
            rates = self.qd.copy()
            self.relax()  # the tendon bowed by the current between anchor and connector
            self.qd[:] = rates
        self.qdd = self._acceleration(self.q, self.qd, self.time, self._drive)
        if self.motion:
            self.tension = self.top_tension

    def _static_shape(self, tension: float) -> np.ndarray:
        """The static equilibrium under the end tension ``tension`` [N] and the current's
        drag (dims N,), solved once per tension for the model as it is (a coupled platform's
        static equilibrium resets its tendons a few times each). In 3-D: the planar one turned
        to the current's heading (exact: the tendon is isotropic about its axis)."""
        key = (tension, self.dims)
        shape = self._statics.get(key)
        if shape is None:
            shape = static_equilibrium(self.beam, tension, lateral=self.current_drag())
            if self.dims == 3:
                shape = spatial_state(shape, math.radians(self.params.current_heading))
            self._statics[key] = shape
        return shape

    def relax(self) -> np.ndarray:
        """``motion``: the tendon at rest in its static shape with the connector where it is
        (the drive row of the last :meth:`reset`), instead of the linear offset of
        :meth:`reset`; returns the connector's static force on the tendon (axial, transverse
        x[, y]) (dims,) [N].

        Raises
        ------
        SimulationError
            If the static iteration fails (a connector too far from neutral).
        """
        if not self.motion:
            raise ValueError("relax: only a tendon whose top follows the platform")
        self.qd[:] = 0.0
        code = kernels.relax_static(self._tether, self._sea, self._scheme, self._scratch, self.q,
                                    self._drive, self._scheme.tol, 50)
        if code < 0:
            raise SimulationError(f"the static shape under the connector's offset failed "
                                  f"({_FAILURES.get(code, code)})")
        reaction = self._scratch.top[2:2 + self.dims].copy()
        self.qdd = self._acceleration(self.q, self.qd, self.time, self._drive)
        self.tension = self.top_tension
        return reaction

    def set_state(self, q: np.ndarray, qd: np.ndarray, *, time: float = 0.0) -> None:
        """Impose displacements and velocities (each shape (dims N,), interleaved u, v[, w])
        [m, m/s] at ``time`` [s]; copies of them are stepped.

        Raises
        ------
        ValueError
            If either is not a real array of shape (dims N,) or holds a value that is not finite,
            or ``time`` is not finite (as scipy's integrators check ``y0``); nothing changes
            then (the compiled step trusts these shapes).
        """
        layout = "2N, interleaved u, v" if self.dims == 2 else "3N, interleaved u, v, w"
        arrays = [_state_array(name, value, self.dims * self.params.nodes, layout)
                  for name, value in (("q", q), ("qd", qd))]
        if not math.isfinite(float(time)):
            raise ValueError(f"set_state: time = {time!r} is not finite [s]")
        self.q, self.qd = arrays
        self.time = float(time)
        self._energy_ref = None
        self.qdd = self._acceleration(self.q, self.qd, self.time, self._drive)

    def update(self, **changes) -> None:
        """Apply live-changeable parameters without restarting (sea state, Morison coefficients,
        harmonic platform motion).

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
        if "tension" in changes and self.motion:
            raise ParameterError(f"parameter 'tension' = {changes['tension']!r}: with "
                                 f"top_boundary 'motion' the top tension is a result of the "
                                 "platform's motion, not an input")
        before = self._resolved_motion()
        old = self.params
        new = old.replace(**changes)  # validates
        waves = any(getattr(old, k) != getattr(new, k) for k in (
            "significant_wave_height", "wave_seed", "spectrum", "peak_period",
            "peak_enhancement", "current_speed"))
        if waves:
            self.params, dims = new, self.dims
            if self._choose_dims(WaveField.from_parameters(new).direction) != dims:
                self.params = old
                raise ParameterError("this change would take the tendon between planar and "
                                     "3-D (tendon_model 'auto'); restart with the new values")
        self.params = new
        self._statics.clear()  # the model changes: its static shapes with it
        if "tension" in changes:  # applied from the next step on (a dead-load jump)
            self.tension = self.params.tension
            self._drive[DRIVE_TENSION] = self.tension
        self.beam = Beam.from_parameters(self.params)
        self._energy_ref = None
        if waves:
            self._make_waves()
            self._scratch = kernels.make_scratch(self.params.nodes, self._sea, self.dims)
        self._own_motion = _UNBUILT  # on the new parameters
        self._motion = self._own_motion
        self._resolved_motion()
        if isinstance(before, HarmonicMotion) and isinstance(self._motion, HarmonicMotion):
            moved = tuple(getattr(old, f"{d}_phase") != getattr(self.params, f"{d}_phase")
                          for d in DEGREES_OF_FREEDOM)
            self._motion = self._motion.continued(before, self.time, moved)
        self._make_tether(self._tether.top_u0, self._tether.top_v0, self._tether.top_w0)
        self._scratch.clock[2] = -1.0  # no kept iteration matrix across a change of the model

    @single_blas  # the depth factors' SVD: small (see tlp_tether_sim._threads)
    def _make_waves(self, waves: WaveField | None = None) -> None:
        """The sea of the kernels (the components at this tendon, their depth factors at its
        nodes, the current; x and y factors in 3-D), the tendon's :attr:`dims` on it, and the
        own motion source on it."""
        p = self.params
        self._waves_at_origin = WaveField.from_parameters(p) if waves is None else waves
        self.waves = self._waves_at_origin
        direction = self.waves.direction
        self.dims = self._choose_dims(direction)
        if self.wave_offset or self.wave_offset_y:  # planar: k x (every direction is 0)
            self.waves = replace(self.waves, phase=self.waves.phase_at(self.wave_offset,
                                                                        self.wave_offset_y))
        hor, ver = self.waves.depth_factors(self.beam.wet_height)
        dry = self.beam.wet_length <= 0.0
        hor[dry] = 0.0
        ver[dry] = 0.0
        w = self.waves
        omega, phase, amplitude = w.omega, w.phase, w.amplitude
        self._current = node_currents(p, self.beam)
        if np.any(self._current != 0.0):
            # the steady current as one more component: omega = 0, cos(0) = 1, no elevation
            hor = np.hstack([hor, self._current[:, None]])
            ver = np.hstack([ver, np.zeros((len(ver), 1))])
            omega = np.append(w.omega, 0.0)
            phase = np.append(w.phase, 0.0)
            amplitude = np.append(w.amplitude, 0.0)
            direction = np.append(direction, math.radians(p.current_heading))
        self._sea = kernels.make_sea(omega, phase, amplitude, hor, ver, p.time_step,
                                     self._scheme.alpha_f, self._current, p.ramp_time,
                                     direction if self.dims == 3 else None)
        self._own_motion = _UNBUILT  # built when first asked (a layout drives its tops)

    def _choose_dims(self, direction: np.ndarray) -> int:  # of self.params
        """DOFs per node of this tendon (:func:`choose_dims`, the start's motion included)."""
        start = self._start_motion
        out_of_plane = bool(self.motion and start is not None and np.any(
            np.asarray(start)[list(kernels.OUT_OF_PLANE_DRIVE)] != 0.0))
        return choose_dims(self.params, direction, top_out_of_plane=out_of_plane,
                           rao=(self.motion and not self.driven
                                and self.top.source is MotionSource.RAO))

    def _check_in_plane(self, drive: np.ndarray) -> None:
        """Refuse drive rows with a sway or roll for a planar tendon."""
        if self.dims == 2 and np.any(drive[:, list(kernels.OUT_OF_PLANE_DRIVE)] != 0.0):
            raise ValueError("the platform motion has a sway or roll but the tendon is planar "
                             "(tendon_model: set 'spatial', or 'auto' with it at the start)")

    def _make_tether(self, top_u0: float, top_v0: float, top_w0: float = 0.0) -> None:
        """Pack the model for the kernels, with the neutral top position [m]."""
        p, b = self.params, self.beam
        mass, load = (b.mass, b.load) if self.dims == 2 else (spatial_dofs(b.mass),
                                                               spatial_dofs(b.load))
        limits = np.zeros(kernels.LIMIT_ENTRIES)
        limits[kernels.LIMIT_DISPLACEMENT] = p.length
        limits[kernels.LIMIT_STRAIN] = (p.divergence_strain_factor * p.yield_stress
                                        / p.youngs_modulus)
        # the Euler load of the whole tendon pinned at both ends: a tendon with no lateral support
        # between its ends cannot carry more (a clamped-free column under its own weight buckles
        # at 7.84 EI/L^2 of total weight, below this)
        limits[kernels.LIMIT_COMPRESSION] = math.pi**2 * p.bending_stiffness / p.length**2
        if p.buckling_guard == "averaged":
            # the time scale of the first buckling mode, 1 / omega of the first bending mode of
            # the pinned tendon with no tension, (L / pi)^2 sqrt(m / EI): 3.9 s for the tether
            limits[kernels.LIMIT_AVERAGING_TIME] = ((p.length / math.pi) ** 2 * math.sqrt(
                p.mass_per_length / p.bending_stiffness))
        limits[kernels.LIMIT_HALF_DIAMETER] = 0.5 * p.outer_diameter
        limits[kernels.LIMIT_GHOST] = b.ghost_ratio
        self.code_check = check = CodeCheck.from_parameters(p)
        self._tether = Tether(
            p.nodes, b.h, p.axial_stiffness, p.bending_stiffness, b.base_stiffness, b.damping,
            b.rotary, p.tension_direction == "follower", b.motion, b.top_stiffness,
            b.top_ghost_ratio, top_u0, top_v0, mass, load, b.drag, b.inertia, b.added,
            b.axial_inertia, b.axial_added, p.youngs_modulus, p.outer_diameter, b.ghost_ratio,
            limits, check.table, check.scale, check.inner_ratio, kernels.planes_of(self.dims),
            top_w0, slack_strain(p))

    def current_drag(self) -> np.ndarray:
        """Drag of the steady current on the tether at rest, per node, shape (N,) [N]."""
        return current_drag(self.params, self.beam)

    def _acceleration(self, q: np.ndarray, qd: np.ndarray, t: float, drive: np.ndarray
                      ) -> np.ndarray:
        out = np.zeros(self.dims * self.params.nodes)
        if not kernels.solve_acceleration(self._tether, self._sea, self._scheme, self._scratch,
                                          q, qd, t, drive, out):
            raise SimulationError("the mass matrix is singular")
        return out

    def acceleration(self, q: np.ndarray, qd: np.ndarray, t: float, tension: float) -> np.ndarray:
        """Solve the equations of motion for q_tt at a given state, shape (dims N,)
        [m/s^2]."""
        drive = self._drive.copy()
        drive[DRIVE_TENSION] = tension
        return self._acceleration(q, qd, t, drive)

    # ---- stepping -------------------------------------------------------------------------
    def motion_drive(self, times: np.ndarray) -> np.ndarray:
        """Drive rows of the platform's own motion source at ``times`` (S,) [s], shape
        (S, DRIVE_COLUMNS) (``harmonic`` and ``rao``; ``topic`` needs the rows given)."""
        source = self._resolved_motion()
        if source is None:
            raise ValueError("motion_source 'topic': give the platform motion (motion=...)")
        return drive_rows(ramped(source.states(times), times, self.params.ramp_time))

    def _resolved_motion(self) -> HarmonicMotion | RaoMotion | None:
        """The motion source in use, the own one built on the tendon's sea if not yet (None
        for ``topic``)."""
        if self._motion is _UNBUILT:
            w = self.waves
            self._own_motion = self._motion = motion_source(self.params, w.omega, w.phase,
                                                            w.amplitude)
        return self._motion

    def _drive_rows(self, tensions, steps: int | None, motion: np.ndarray | None) -> np.ndarray:
        """The drive array of an :meth:`advance` call."""
        p = self.params
        if not self.motion:
            if tensions is None:
                raise ValueError("top_boundary 'force' needs the end tensions")
            if np.ndim(tensions) == 0:
                tensions = np.full(int(steps if steps is not None else 1), float(tensions))
            tensions = np.asarray(tensions, dtype=float)
            if not np.all(np.isfinite(tensions)):
                raise ValueError("tensions must be finite [N]")
            drive = np.zeros((tensions.shape[0], DRIVE_COLUMNS))
            drive[:, DRIVE_TENSION] = tensions
            return drive
        if tensions is not None and np.ndim(tensions) and np.any(np.asarray(tensions)
                                                                 != p.tension):
            raise ValueError("top_boundary 'motion': the top tension is a result, not an input "
                             "(give the platform motion)")
        if motion is None:
            count = int(steps if steps is not None else
                        (1 if np.ndim(tensions) == 0 else len(tensions)))
            times = self.time + p.time_step * np.arange(1, count + 1)
            return np.ascontiguousarray(self.motion_drive(times))
        motion = np.asarray(motion, dtype=float)
        if motion.ndim != 2 or motion.shape[1] not in (PLANAR_DRIVE_COLUMNS - 1,
                                                       DRIVE_COLUMNS - 1):
            raise ValueError(f"motion must have shape (steps, {PLANAR_DRIVE_COLUMNS - 1}) or "
                             f"(steps, {DRIVE_COLUMNS - 1}): surge, its rate and acceleration, "
                             "heave likewise, pitch and its rate[, sway likewise, roll and its "
                             "rate]")
        if not np.all(np.isfinite(motion)):
            raise ValueError("the platform motion must be finite")
        drive = np.zeros((motion.shape[0], DRIVE_COLUMNS))
        drive[:, 1:1 + motion.shape[1]] = motion
        self._check_in_plane(drive)
        return drive

    def advance(self, tensions: np.ndarray | float | None = None, steps: int | None = None, *,
                motion: np.ndarray | None = None,
                stress_history: np.ndarray | None = None) -> np.ndarray:
        """Run several steps at compiled speed.

        Parameters
        ----------
        tensions : array_like, shape (S,), or float
            End tension for each step [N] (or one value for ``steps`` steps); in ``motion``
            mode the top tension is a result and this is not used.
        steps : int, optional
            Number of steps when ``tensions`` is a single value (or in ``motion`` mode).
        motion : ndarray, shape (S, 8) or (S, 13), optional
            ``motion`` mode: the connector's surge [m], rate, acceleration, heave [m], rate,
            acceleration, pitch [rad] and rate[, sway [m], rate, acceleration, roll [rad] and
            rate] at the end of each step (the ``DRIVE_*`` columns after the tension); default:
            the platform's own ``motion_source``.
        stress_history : ndarray, shape (S, N + 1), optional
            Filled with the total stress at every node after each step [Pa] (for fatigue at
            the most loaded section).

        Returns
        -------
        Records, shape (S, len(RECORD_COLUMNS))
            One row per step, columns :data:`RECORD_COLUMNS` (units :data:`RECORD_UNITS`),
            also by name (``rec.tension``).

        Raises
        ------
        SimulationError
            If the solution diverges; the rows before are kept in ``error.records``.
        """
        self.check_running()
        drive = self._drive_rows(tensions, steps, motion)
        count = drive.shape[0]
        record = Records(np.zeros((count, len(RECORD_COLUMNS))))
        if np.any(drive != self._drive):
            self._energy_ref = None  # an input: the energy may change
        p = self.params
        if stress_history is None:
            totals = np.zeros((0, p.nodes + 1))
        elif stress_history.shape != (count, p.nodes + 1):
            raise ValueError(f"stress_history must have shape {(count, p.nodes + 1)}")
        else:
            totals = stress_history
        done, iters, code = kernels.run_steps(
            self._tether, self._sea, self._scheme, self._scratch, drive, self.q, self.qd,
            self.qdd, self.time, record, totals, self._envelope)
        self.finish_block(record, drive, done, iters, code)
        return record

    def finish_block(self, record: Records, drive: np.ndarray, done: int, iters: int,
                     code: int) -> None:
        """After a compiled block that did ``done`` rows of ``drive`` (DRIVE_COLUMNS) on
        :attr:`unit` with ``iters`` Newton iterations: finish the rows (the axial-plus-bending
        utilisation, the tensions from the kernel's axial stresses), advance the clock and
        counters, check the energy; raise :class:`SimulationError` (the rows before in
        ``error.records``) if the block stopped on ``code`` < 0 (a kernel's return code)."""
        p = self.params
        rows = record[:done].view(np.ndarray)
        rows[:, COLUMN["utilisation_axial_bending"]] = (rows[:, COLUMN["max_total_stress"]]
                                                        / p.allowable_stress)
        for name in ("min_effective_tension", "max_effective_tension", "min_wall_tension",
                     "max_wall_tension"):
            rows[:, COLUMN[name]] *= p.area  # the kernel wrote axial stresses
        t_start = self.time
        self.steps += done
        self.iterations += iters
        self.time = t_start + done * p.time_step
        if done:
            self._drive[:] = drive[done - 1]
            self.tension = float(record.tension[done - 1])
        if code == 0 and done and not self._energy_ok():
            code = _ENERGY_GROWTH
        if code < 0:
            self._fail(code)
            raise SimulationError(f"{self.message} at t = {self.time:.6g} s; {self.hint}",
                                  records=record[:done])

    def step(self, tension: float | None = None, *, motion: np.ndarray | None = None) -> None:
        """Advance one time step with end tension ``tension`` [N] (default: the last one), or
        in ``motion`` mode under the platform motion at the end of the step (8 or 13 values, see
        :meth:`advance`; default: the platform's own ``motion_source``).

        Raises
        ------
        SimulationError
            If the solution diverges or becomes non-finite; :attr:`status` becomes "failed".
        ValueError
            If ``tension`` is not finite, or is given in ``motion`` mode.
        """
        self.check_running()
        drive = self._drive
        if self.motion:
            if tension is not None:
                raise ValueError("top_boundary 'motion': the top tension is a result, not an "
                                 "input (give the platform motion)")
            row = (self.motion_drive([self.time + self.params.time_step])[0] if motion is None
                   else None)
            if row is None:
                values = np.asarray(motion, dtype=float)
                if (values.shape not in ((PLANAR_DRIVE_COLUMNS - 1,), (DRIVE_COLUMNS - 1,))
                        or not np.all(np.isfinite(values))):
                    raise ValueError(f"motion must be {PLANAR_DRIVE_COLUMNS - 1} or "
                                     f"{DRIVE_COLUMNS - 1} finite values")
                row = np.zeros(DRIVE_COLUMNS)
                row[1:1 + values.shape[0]] = values
                self._check_in_plane(row[None, :])
            if np.any(row != drive):
                self._energy_ref = None
            drive[:] = row
        elif tension is not None:
            if not math.isfinite(tension):
                raise ValueError(f"tension = {tension!r} is not finite [N]")
            if tension != self.tension:
                self._energy_ref = None  # an input: the energy may change
            self.tension = float(tension)
            drive[DRIVE_TENSION] = self.tension
        code = kernels.gen_alpha_step(self._tether, self._sea, self._scheme, self._scratch,
                                      self.q, self.qd, self.qdd, self.time, drive)
        if code >= 0:
            self.steps += 1
            self.iterations += code
            self.time += self.params.time_step
            if self.motion:
                self.tension = self.top_tension
            if self.steps % ENERGY_CHECK_STEPS == 0 and not self._energy_ok():
                code = _ENERGY_GROWTH
        if code < 0:
            self._fail(code)
            raise SimulationError(f"{self.message} at t = {self.time:.6g} s; {self.hint}")

    def _energy_ok(self) -> bool:
        """False if the energy grew while nothing put energy in (calm sea, same tension).

        The measure is the energy above the static equilibrium under the current tension (the
        potential's minimum), referred to its value at the first check after the inputs last
        changed. Drag and numerical damping only remove energy, so growth beyond twice the
        reference plus a floor (a stretch of 1e-6 L) cannot come from the physics, only from a
        diverging solution.
        """
        p = self.params
        if (self.motion or p.tension_direction == "follower" or self.waves.variance > 0.0
                or np.any(self._current != 0.0)):
            # waves, current, a moving top put energy in; a follower is not conservative
            return True
        floor = 0.5 * p.axial_stiffness * p.length * 1e-12
        if self._energy_ref is None:  # first check at these inputs: the reference
            rest = static_equilibrium(self.beam, self.tension)
            self._energy_min = self._potential(rest if self.dims == 2
                                               else spatial_state(rest, 0.0))
            self._energy_ref = max(self.energy() - self._energy_min, 0.0)
            return True
        return self.energy() - self._energy_min <= 2.0 * self._energy_ref + floor

    def check_running(self) -> None:
        """Raise :class:`SimulationError` if the stepper has failed (until :meth:`reset`)."""
        if self.status != "running":
            raise SimulationError(f"stepper has failed ({self.message}); call reset()")

    def _fail(self, code: int) -> None:
        self.status = "failed"
        self.message = _FAILURES.get(code, f"step failed with code {code}")
        if code == kernels.BUCKLED:
            tau = self._tether.limits[kernels.LIMIT_AVERAGING_TIME]
            self.message += (f", on average over {tau:.3g} s (the first buckling mode's time "
                             "scale)" if tau > 0.0 else
                             "; an impulsive start's axial waves do so briefly (buckling_guard "
                             "'averaged' lets them pass)" if self.params.initial_state
                             == "undeformed" else "")
        self.hint = likely_input(code, self.params)  # the inputs that usually cause it

    # ---- outputs --------------------------------------------------------------------------
    @property
    def tip(self) -> Tip:
        """Displacements and velocities of the top node."""
        top, rate = self.q[-self.dims:], self.qd[-self.dims:]
        if self.dims == 2:
            return Tip(float(top[0]), float(top[1]), float(rate[0]), float(rate[1]))
        return Tip(float(top[0]), float(top[1]), float(rate[0]), float(rate[1]), float(top[2]),
                   float(rate[2]))

    @property
    def drive(self) -> np.ndarray:
        """The drive row of the last step (or of the start), shape (DRIVE_COLUMNS,): the end
        tension, or the connector's motion (``kernels.DRIVE_*``)."""
        return self._drive.copy()

    @property
    def top_tension(self) -> float:
        """Axial tension applied at the top now [N] (in ``motion``: the connector's force on
        the tendon along the top segment, at the end of the last step)."""
        return float(kernels.top_tension(self._tether, self._scratch, self.q,
                                         self._drive[DRIVE_TENSION]))

    @property
    def platform_force(self) -> tuple[float, float]:
        """(horizontal x, vertical z) force of the tendon on the platform now [N]."""
        x, _, z = self.platform_force_3d
        return x, z

    @property
    def platform_force_3d(self) -> tuple[float, float, float]:
        """(x, y, z) force of the tendon on the platform now [N] (y = 0 for a planar tendon)."""
        x, y, z = kernels.platform_force(self._tether, self._scratch, self.q,
                                         self._drive[DRIVE_TENSION])
        return float(x), float(y), float(z)

    def stresses(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(axial, bending, total) stress at the nodes 0..N, each shape (N + 1,) [Pa]."""
        kernels.stresses_now(self._tether, self._scratch, self.q)
        prof = self._scratch.profile.copy()
        return prof[0], prof[1], prof[2]

    def stress_maxima(self, stresses: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
                      ) -> tuple[float, float, float]:
        """Largest axial (signed, by magnitude), bending and total stress over the length [Pa]
        (from ``stresses``, :meth:`stresses`' result, when the caller already has it)."""
        axial, bending, total = self.stresses() if stresses is None else stresses
        return float(axial[np.argmax(np.abs(axial))]), float(bending.max()), float(total.max())

    def flex_joints(self) -> tuple[float, float, float]:
        """(rotation at the anchor v'(0) [rad], at the top relative to the connector [rad],
        anchor moment EI v''(0) = K v'(0) [N m]) now; the same formulas as the record columns."""
        return self.flex_joints_3d()[:3]

    def flex_joints_3d(self) -> tuple[float, float, float, float, float, float]:
        """:meth:`flex_joints` in the x-z plane, then in the y-z plane (rotations about x, the
        anchor moment about x; zeros for a planar tendon)."""
        if self.dims == 2:
            return (*kernels.flex_joint_state(self._tether, self.q,
                                              self._drive[kernels.DRIVE_PITCH]), 0.0, 0.0, 0.0)
        return kernels.flex_joint_state_3d(self._tether, self.q,
                                           self._drive[kernels.DRIVE_PITCH],
                                           self._drive[kernels.DRIVE_ROLL])

    def tension_envelope(self) -> tuple[np.ndarray, np.ndarray]:
        """Least and largest effective tension at the nodes 0..N over the steps run by
        :meth:`advance` since the last reset, each shape (N + 1,) [N]."""
        return self._envelope[0] * self.params.area, self._envelope[1] * self.params.area

    def utilisation_envelope(self) -> np.ndarray:
        """Largest utilisation (the code check's) at the nodes 0..N over the steps run by
        :meth:`advance` since the last reset, shape (N + 1,) [-]."""
        governing = self._envelope[3]  # squared; -inf before any step
        return np.where(governing >= 0.0, np.sqrt(np.maximum(governing, 0.0)), governing)

    def utilisation(self, stresses: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
                    ) -> tuple[float, float]:
        """(largest utilisation, least axial force) over the length now.

        ``stresses`` is :meth:`stresses`' result when the caller already has it.

        Returns
        -------
        utilisation : float
            The code check's largest utilisation (:attr:`code_check`) [-].
        min_axial_force : float
            Least axial force EA (u' + v'^2/2) [N] (negative: compression).
        """
        axial, bending, _ = self.stresses() if stresses is None else stresses
        util = self.code_check.utilisation(axial, bending)
        return float(util.max()), float(axial.min()) * self.params.area

    @property
    def wave_elevation(self) -> float:
        """Surface elevation above the anchor now [m]."""
        w = self.waves
        return float(elevation_at(self.time, w.omega, w.phase, w.amplitude))

    def shape(self) -> tuple[np.ndarray, np.ndarray]:
        """Deformed shape: (vertical position x + u, horizontal displacement v), each shape
        (N + 1,) [m]."""
        height, v, _ = self.shape_3d()
        return height, v

    def shape_3d(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Deformed shape in 3-D: (height x + u, displacement v along x, w along y), each shape
        (N + 1,) [m] (w = 0 for a planar tendon)."""
        d = self.dims
        u, v = (np.concatenate(([0.0], self.q[k::d])) for k in (0, 1))
        w = np.concatenate(([0.0], self.q[2::3])) if d == 3 else np.zeros_like(v)
        return self.beam.x + u, v, w

    def _potential(self, q: np.ndarray) -> float:
        """Elastic energy minus the work of the dead-load tension and the static loads [J]."""
        load = self.beam.load if self.dims == 2 else spatial_dofs(self.beam.load)
        return (self.beam.strain_energy(q) - self.tension * float(q[-self.dims])
                - float(load @ q))

    def energy(self) -> float:
        """Kinetic (with the added mass of the water) plus potential energy [J]: elastic, minus
        the work of a constant dead-load tension and of weight and buoyancy."""
        d = self.dims
        added = 0.5 * float(sum(np.sum(self.beam.added * self.qd[k::d] ** 2) for k in range(1, d))
                            + np.sum(self.beam.axial_added * self.qd[0::d] ** 2))
        return self.beam.kinetic_energy(self.qd) + added + self._potential(self.q)
