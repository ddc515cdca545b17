"""The compiled kernels of the time stepper, with their arguments packed.

Four packed arguments carry everything a step needs (numba compiles named tuples of scalars and
arrays as structs, so packing costs nothing at run time):

* :class:`Tether` -- the discrete model (the :class:`~.beam.Beam` and its boundary conditions,
  and the physical limits checked after every step);
* :class:`Sea` -- the wave components and the steady current, with the depth factors in
  low-rank form and the per-step rotation of their phases;
* :class:`Scheme` -- the generalized-alpha coefficients, the step and Newton's settings;
* :class:`Scratch` -- work arrays and the state carried from step to step (the phases' cosines
  and sines, the factorised iteration matrix and its age, the top's reaction).

A step is :func:`begin_step`, :func:`newton_iteration` until converged, :func:`finish_step`
(:func:`gen_alpha_step` runs them); a coupled platform interleaves its own solve between the
iterations of all its tendons (:mod:`.coupled_platform`).

The input of a step is one row of a *drive* array (``DRIVE_*`` columns): the end tension in
``force`` mode, or the top connector's surge, heave, sway, pitch and roll with their rates in
``motion`` mode.

A tendon is planar (2 DOFs per node, u, v, half-bandwidth 4) or in 3-D (3: u, v, w,
half-bandwidth 6; :mod:`.beam` and :mod:`.morison` hold its terms); :func:`tether_dims` says which,
a constant of the compiled type of its :class:`Tether` (``Tether.planes``). The step machinery is
the same for both; the residual, the iteration matrix, the checks and the record branch on it,
the planar branch is the planar model's code, unchanged, and a planar tendon's kernels are
compiled without the 3-D branch.

:func:`run_steps` and :func:`gen_alpha_step` are the only two ways to advance, and the first
calls the second, so stepping one at a time and in blocks give the same numbers.

Cost per step (what makes it fast):

* the iteration matrix is factorised once and kept across steps (a modified Newton method); it
  is refreshed every ``Scheme.refactor_every`` steps, when the end tension has moved by more
  than ``REFACTOR_TENSION_CHANGE``, and whenever Newton needs more than ``SLOW_ITERATIONS``;
* the wave phases advance by a rotation (cos, sin of omega dt precomputed) instead of a cosine
  and a sine per component, resynchronised every ``Scheme.resync_every`` steps;
* the depth factors a omega cosh(k z)/sinh(k d) over nodes x components are a smooth kernel of
  numerical rank ~10, stored as a truncated SVD (relative cut-off ``DEPTH_RANK_TOLERANCE``; the
  velocities change by less than that fraction of the largest), so the kinematics cost
  O((N + P) r) instead of O(N P); the accelerations use the same factors on the phases
  weighted by omega, so each factor is read once a step;
* the arrays are borrowed (:func:`~tlp_tether_sim._jit.borrow`) by the kernels that loop
  over steps (:func:`run_steps`, the coupled platform's): numba's atomic reference counts on
  every array of the packed arguments, at each of the ~20 calls of a step, had taken 54 % of
  a step at N = 14.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from .._jit import borrow, njit

from .banded import HALF_BANDWIDTH, HALF_BANDWIDTH_3D, band_lu, band_solve, band_solve_3d
from .beam import (_segment, add_end_tension, add_end_tension_3d, add_end_tension_tangent,
                   add_rotary_inertia, add_rotary_inertia_3d, add_rotary_inertia_tangent,
                   add_section_forces, add_section_forces_3d, add_tangent, add_tangent_3d,
                   add_top_joint, add_top_joint_3d, add_top_joint_tangent,
                   add_transverse_tangent_3d, segment_3d, top_joint_offset, top_joint_offsets,
                   top_slope, top_slopes_3d)
from .code_check import CHECK_COLLAPSE, CHECK_WALL, node_von_mises_squared
from .morison import morison_load, morison_load_3d
from .waves import heading_cosines

# Return codes of a step (< 0).
NOT_CONVERGED, NON_FINITE, TOO_LARGE, SINGULAR, OVERSTRAINED, BUCKLED = -1, -2, -3, -4, -5, -6

#: Entries of ``Tether.limits`` (see :func:`check_and_profile`); the averaging time is 0 for
#: the Euler guard (``buckling_guard: euler``).
(LIMIT_DISPLACEMENT, LIMIT_STRAIN, LIMIT_COMPRESSION, LIMIT_HALF_DIAMETER, LIMIT_GHOST,
 LIMIT_AVERAGING_TIME) = range(6)
LIMIT_ENTRIES = 6

#: Columns of a drive row: the end tension [N] (``force``); the connector's surge (x) [m], its
#: rate [m/s] and acceleration [m/s^2], heave (z) likewise, the platform's pitch (about y) [rad]
#: and its rate [rad/s], the connector's sway (y) with its rate and acceleration, the roll (about
#: x) and its rate, relative to the neutral position (``motion``), all at the end of the step.
#: Pitch tilts the connector's axis towards +x, roll towards -y. Yaw does not bend the tendon
#: (torsion is not modelled) and has no column. A planar tendon takes no sway and no roll.
(DRIVE_TENSION, DRIVE_SURGE, DRIVE_SURGE_RATE, DRIVE_SURGE_ACCELERATION, DRIVE_HEAVE,
 DRIVE_HEAVE_RATE, DRIVE_HEAVE_ACCELERATION, DRIVE_PITCH, DRIVE_PITCH_RATE, DRIVE_SWAY,
 DRIVE_SWAY_RATE, DRIVE_SWAY_ACCELERATION, DRIVE_ROLL, DRIVE_ROLL_RATE) = range(14)
DRIVE_COLUMNS = 14
#: The columns a planar motion gives (tension, surge, heave, pitch with their rates).
PLANAR_DRIVE_COLUMNS = 9
#: The columns only a tendon in 3-D takes.
OUT_OF_PLANE_DRIVE = (DRIVE_SWAY, DRIVE_SWAY_RATE, DRIVE_SWAY_ACCELERATION, DRIVE_ROLL,
                      DRIVE_ROLL_RATE)

# Entries of ``Scratch.clock``: the time of the phases in ``Scratch.trig``, steps since they were
# computed directly, steps since the iteration matrix was factorised (-1: none valid), the end
# tension at that factorisation, how many of ``Scratch.work[7:9]`` hold the accelerations of the
# steps before (0, 1, 2).
# Within a step (:func:`begin_step` to :func:`finish_step`): whether the kept matrix serves,
# whether it was factorised at this step (1; a coupled platform sets 2 once it has condensed
# it), the end tension, the pitch and its rate, the roll and its rate at the generalized-alpha
# time. Across steps: the largest compression of a segment averaged over
# ``LIMIT_AVERAGING_TIME`` [N]; the slack segments' signature (:func:`~.beam.slack_signature`,
# ``axial_law: tension_only``) at the iterate the kept matrix was factorised at.
(_TRIG_TIME, _TRIG_AGE, _FACTOR_AGE, _FACTOR_TENSION, _PREVIOUS, _KEPT, _FRESH, _TENSION,
 _PITCH_ALPHA, _PITCH_RATE_ALPHA, _ROLL_ALPHA, _ROLL_RATE_ALPHA, _BUCKLING,
 _FACTOR_SLACK) = range(14)
CLOCK_ENTRIES = 14
# Entries of ``Scratch.top``: pitch and pitch rate of the platform now, the force of the
# connector on the tendon's top node (axial u along z, transverse v along x, w along y) at the
# last step [N], roll and roll rate now.
_PITCH, _PITCH_RATE, _REACTION_U, _REACTION_V, _REACTION_W, _ROLL, _ROLL_RATE = range(7)
#: The connector's force on the tendon's top node in ``Scratch.top``: along z, x, y [N] (a
#: planar tendon has the first two).
TOP_REACTION = (_REACTION_U, _REACTION_V, _REACTION_W)

#: LLVM's reassociation and fused multiply-add for the sums of the kinematics and the residual
#: (vectorised; no assumption about NaN or inf, so the finiteness checks stay).
FAST = {"reassoc", "contract"}
#: Newton iterations with a kept matrix after which it is refreshed at the current iterate.
SLOW_ITERATIONS = 4
#: Relative change of the end tension that refreshes the kept matrix.
REFACTOR_TENSION_CHANGE = 0.02
#: Singular values of the depth factors kept, relative to the largest.
DEPTH_RANK_TOLERANCE = 1e-11


class Tether(NamedTuple):
    """The discrete tether (from :class:`~.beam.Beam` and its parameters)."""

    n: int                 # nodes N above the anchor
    h: float               # node spacing [m]
    ea: float              # EA [N]
    ei: float              # EI [N m^2]
    k0: float              # anchor spring and end bending on v_1 [N/m]
    damping: float         # Kelvin-Voigt time constant [s]
    rotary: float          # rho I / h [kg m]
    follower: bool         # end tension along the tangent
    motion: bool           # top prescribed by the platform
    k_top: float           # top flex joint on the offset of node N-1 [N/m]
    top_ghost: float       # r_top of the top joint's ghost node
    top_u0: float          # neutral position of the top connector, axial [m]
    top_v0: float          # and transverse [m]
    mass: np.ndarray       # (2N,) lumped mass [kg]
    load: np.ndarray       # (2N,) weight and buoyancy [N]
    drag: np.ndarray       # (N,) Morison coefficients times the wet length
    inertia: np.ndarray    # (N,)
    added: np.ndarray      # (N,)
    axial_inertia: np.ndarray  # (N,) rho A_f (1 + C_a,x) wet length [kg]
    axial_added: np.ndarray    # (N,) rho A_f C_a,x wet length [kg]
    youngs_modulus: float  # E [Pa]
    outer_diameter: float  # D_o [m]
    ghost_ratio: float     # r of the anchor's ghost node
    limits: np.ndarray     # (LIMIT_ENTRIES,) see LIMIT_*
    check: np.ndarray      # (CHECK_ROWS, N + 1) the code check's constants (code_check.CHECK_*)
    check_scale: float     # utilisation per Pa of (shifted) effective axial stress [1/Pa]
    check_inner: float     # D_i / D_o
    planes: tuple = (1,)   # offsets of the transverse DOFs in a node: (1,) planar (v), (1, 2)
    #                        in 3-D (v, w); its length is part of the compiled type
    top_w0: float = 0.0    # neutral position of the top connector, out of plane [m]
    slack_strain: float = 0.0  # axial_law tension_only: the strain delta = P_E / EA below
    #                            which the tension-only law holds (0: the linear law;
    #                            :func:`~.beam.tension_only_force`)


@njit(cache=True, inline="always")
def tether_dims(tether: Tether) -> int:
    """DOFs per node, 2 planar or 3 in 3-D: one more than ``Tether.planes`` has entries, a
    constant of the tether's compiled type, so the kernels compiled for a planar tendon hold no
    3-D branch (numba compiles them once per type)."""
    return len(tether.planes) + 1


def planes_of(dims: int) -> tuple:
    """``Tether.planes`` for ``dims`` DOFs per node."""
    return (1,) if dims == 2 else (1, 2)


class Sea(NamedTuple):
    """Wave components (the steady current as one more with omega = 0) for the nodes."""

    omega: np.ndarray        # (P,) [rad/s]
    phase: np.ndarray        # (P,) [rad]
    amplitude: np.ndarray    # (P,) [m]
    hor_left: np.ndarray     # (N, r_h): horizontal depth factors = hor_left @ hor_right
    hor_right: np.ndarray    # (r_h, P); a sea with y for a tendon in 3-D: (2 r_h, P), the
    #                          factors times each component's cos(direction), then sin
    ver_left: np.ndarray     # (N, r_v)
    ver_right: np.ndarray    # (r_v, P)
    rotation: np.ndarray     # (2, P) cos, sin of omega dt
    elevation: np.ndarray    # (2, P) a cos, a sin of omega alpha_f dt
    current: np.ndarray      # (N,) the steady current's velocity at the nodes [m/s]; with y:
    #                          (2N,), along x then along y
    ramp: float              # build-up: the waves grow from 0 over this time [s] (0: at once)
    lag: float               # alpha_f dt: from the kinematics' time to the step's end [s]


class Scheme(NamedTuple):
    """Generalized-alpha coefficients and Newton's settings."""

    dt: float
    alpha_m: float
    alpha_f: float
    beta: float
    gamma: float
    tol: float            # on the displacement increment [m]
    max_iter: int
    refactor_every: int   # steps a factorised iteration matrix is kept at most
    resync_every: int     # steps between direct evaluations of the phases


class Scratch(NamedTuple):
    """Work arrays and the state carried between steps."""

    work: np.ndarray     # (10, D) (D = dims N); rows 7, 8: the accelerations one and two steps
    #                      before, row 9: each DOF's rule of extrapolation (0, 1, 2)
    kin: np.ndarray      # (5, N): w_y, w_x, dw_y, dw_x, relative velocity (horizontal x,
    #                      vertical, their rates, relative x); in 3-D (8, N): then y, its rate,
    #                      relative y
    band: np.ndarray     # (D, 2 bw + 1) the (factorised) iteration matrix
    profile: np.ndarray  # (4, N + 1) axial, bending, total stress [Pa], (von Mises / scale)^2
    trig: np.ndarray     # (4, P) cos, sin of the phases at clock[_TRIG_TIME], and times omega
    reduced: np.ndarray  # (4, max(rows of hor_right, r_v))
    clock: np.ndarray    # (CLOCK_ENTRIES,) see _TRIG_TIME...
    top: np.ndarray      # (7,) see _PITCH...
    coupling: np.ndarray  # (dims, 2 bw + 1) the rows of a prescribed top in the iteration
    #                       matrix


def low_rank(factors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(left (M, r), right (r, P)) with left @ right = ``factors`` (M, P) to
    ``DEPTH_RANK_TOLERANCE`` of its largest singular value, or (identity, factors) when that
    is not cheaper (a short tendon, few components)."""
    m, count = factors.shape
    if not np.any(factors):
        return np.zeros((m, 1)), np.zeros((1, count))
    u, s, vt = np.linalg.svd(factors, full_matrices=False)
    r = max(1, int(np.sum(s > DEPTH_RANK_TOLERANCE * s[0])))
    if r * (m + count) >= m * count + m * m:
        return np.eye(m), np.ascontiguousarray(factors)
    return np.ascontiguousarray(u[:, :r] * s[:r]), np.ascontiguousarray(vt[:r])


def make_sea(omega: np.ndarray, phase: np.ndarray, amplitude: np.ndarray, hor: np.ndarray,
             ver: np.ndarray, dt: float, alpha_f: float, current: np.ndarray | None = None,
             ramp: float = 0.0, direction: np.ndarray | None = None) -> Sea:
    """Pack the components and the (N, P) depth factors for the kernels; ``current`` (N,)
    is the part of the omega = 0 component (the steady current) that ``ramp`` leaves alone.

    ``direction`` (P,) [rad], each component's heading (from +x towards +y), makes a sea for a
    tendon in 3-D: the horizontal velocity along x is the factor times cos(direction), along y
    times sin(direction), on the same low-rank left factor (the depth profile does not depend
    on the direction); ``current`` then splits likewise by the last component's direction.
    The y parts are stacked under the x parts of ``hor_right`` and ``current`` (the kernels'
    arguments keep their number: each array in a packed argument costs every call), and left
    out when nothing moves along y."""
    hl, hr = low_rank(hor)
    vl, vr = low_rank(ver)
    rotation = np.vstack([np.cos(omega * dt), np.sin(omega * dt)])
    elevation = np.vstack([amplitude * np.cos(omega * alpha_f * dt),
                           amplitude * np.sin(omega * alpha_f * dt)])
    current = np.zeros(hor.shape[0]) if current is None else np.asarray(current, float)
    if direction is not None:
        c, s = heading_cosines(direction)
        last = omega.shape[0] and omega[-1] == 0.0  # the current is the last component
        cx, cy = (c[-1], s[-1]) if last else (1.0, 0.0)
        if np.any(s):
            hr = np.ascontiguousarray(np.vstack([hr * c, hr * s]))
            current = np.concatenate([current * cx, current * cy])
        else:  # nothing moves along y: no kinematics to compute for it
            hr = np.ascontiguousarray(hr * c)
            current = current * cx
    return Sea(omega, phase, amplitude, hl, hr, vl, vr, rotation, elevation, current,
               float(ramp), alpha_f * dt)


@njit(cache=True)
def ramp_factor(t: float, ramp: float) -> float:
    """The build-up of the waves and of the platform's motion at time ``t`` [s]: the quintic
    smoothstep r = s^3 (10 - 15 s + 6 s^2), s = t / ``ramp``, from 0 to 1 with no jump in its
    rate or its second derivative at either end (an impulsive start rings the tendon's stiff
    axial modes); 1 from ``ramp`` on."""
    if t >= ramp:
        return 1.0
    if t <= 0.0:
        return 0.0
    x = t / ramp
    return x * x * x * (10.0 + x * (6.0 * x - 15.0))


def ramp_rates(t: np.ndarray, ramp: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`ramp_factor` r at times ``t`` (any shape, 0 <= t <= ``ramp``) [s] with its first
    and second time derivatives r' [1/s], r'' [1/s^2] (for the platform's ramped motion)."""
    x = np.clip(np.asarray(t, dtype=float), 0.0, ramp) / ramp
    return (x**3 * (10.0 + x * (6.0 * x - 15.0)), 30.0 * x**2 * (1.0 - x) ** 2 / ramp,
            60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / ramp**2)


def make_scratch(n: int, sea: Sea, dims: int = 2) -> Scratch:
    """Fresh work arrays for N nodes, ``dims`` DOFs per node and this sea (no kept matrix,
    phases to compute)."""
    p = sea.omega.shape[0]
    rank = max(sea.hor_right.shape[0], sea.ver_right.shape[0])
    clock = np.zeros(CLOCK_ENTRIES)
    clock[_FACTOR_AGE] = -1.0
    width = 2 * (HALF_BANDWIDTH if dims == 2 else HALF_BANDWIDTH_3D) + 1
    rows = 5 if dims == 2 else 8
    return Scratch(np.zeros((10, dims * n)), np.zeros((rows, n)), np.zeros((dims * n, width)),
                   np.zeros((4, n + 1)), np.zeros((4, p)), np.zeros((4, rank)), clock,
                   np.zeros(7), np.zeros((dims, width)))


# ---- kinematics -------------------------------------------------------------------------------
@njit(cache=True, fastmath=FAST)
def _project(factor: np.ndarray, x: np.ndarray, y: np.ndarray, out_x: np.ndarray,
             out_y: np.ndarray) -> None:
    """out_x = factor @ x, out_y = factor @ y in one pass over ``factor``: the depth factors'
    right factor (r, P) on the phases, then their left factor (N, r) on the result."""
    for k in range(factor.shape[0]):
        a = 0.0
        b = 0.0
        for p in range(factor.shape[1]):  # x, y may be longer (the reduced rows' width)
            a += factor[k, p] * x[p]
            b += factor[k, p] * y[p]
        out_x[k] = a
        out_y[k] = b


@njit(cache=True, fastmath=FAST)
def sea_kinematics(sea: Sea, scheme: Scheme, scratch: Scratch, t: float) -> None:
    """Fill ``scratch.kin[0:4]`` with w_y, w_x, dw_y, dw_x at the nodes at time ``t``.

    The phases advance by one rotation when ``t`` is one step after the last call (exact to
    rounding; resynchronised every ``resync_every`` steps), else they are computed directly.
    """
    c, s, wc, ws = scratch.trig[0], scratch.trig[1], scratch.trig[2], scratch.trig[3]
    clock = scratch.clock
    count = sea.omega.shape[0]
    follows = abs(t - clock[_TRIG_TIME] - scheme.dt) <= 1e-9 * scheme.dt
    if follows and 0.0 < clock[_TRIG_AGE] < scheme.resync_every:
        rc, rs = sea.rotation[0], sea.rotation[1]
        for p in range(count):
            cp = c[p]
            c[p] = cp * rc[p] + s[p] * rs[p]
            s[p] = s[p] * rc[p] - cp * rs[p]
        clock[_TRIG_AGE] += 1.0
    else:
        for p in range(count):
            theta = sea.phase[p] - sea.omega[p] * t
            c[p] = math.cos(theta)
            s[p] = math.sin(theta)
        clock[_TRIG_AGE] = 1.0
    clock[_TRIG_TIME] = t
    omega = sea.omega
    for p in range(count):  # the accelerations' weights: each factor is read once
        wc[p] = omega[p] * c[p]
        ws[p] = omega[p] * s[p]
    red = scratch.reduced
    _project(sea.hor_right, c, ws, red[0], red[1])  # W_y ~ cos, dW_y ~ omega sin
    _project(sea.ver_right, s, wc, red[2], red[3])  # W_x ~ sin, dW_x ~ omega cos
    kin = scratch.kin
    _project(sea.hor_left, red[0], red[1], kin[0], kin[2])
    _project(sea.ver_left, red[2], red[3], kin[1], kin[3])
    for i in range(kin.shape[1]):
        kin[3, i] = -kin[3, i]  # dW_x = -sum omega a sinh/sinh cos
    rank = sea.hor_left.shape[1]
    spatial = sea.hor_right.shape[0] > rank
    if spatial:  # along y: the factors times sin(direction), projected with those along x
        _project(sea.hor_left, red[0, rank:], red[1, rank:], kin[5], kin[6])
    if t < sea.ramp:  # the waves' part grows; the steady current is there from the start
        r = ramp_factor(t, sea.ramp)
        for i in range(kin.shape[1]):
            kin[0, i] = r * kin[0, i] + (1.0 - r) * sea.current[i]
            for row in range(1, 4):
                kin[row, i] *= r
            if spatial:
                kin[5, i] = r * kin[5, i] + (1.0 - r) * sea.current[kin.shape[1] + i]
                kin[6, i] *= r


@njit(cache=True, fastmath=FAST)
def elevation_after_step(sea: Sea, scratch: Scratch) -> float:
    """Surface elevation at the end of the step whose kinematics are in ``scratch`` [m] (the
    phases are at t + (1 - alpha_f) dt; the elevation is alpha_f dt later)."""
    c, s = scratch.trig[0], scratch.trig[1]
    eta = 0.0
    for p in range(sea.omega.shape[0]):
        eta += sea.elevation[0, p] * c[p] + sea.elevation[1, p] * s[p]
    return eta * ramp_factor(scratch.clock[_TRIG_TIME] + sea.lag, sea.ramp)


# ---- the equations of motion ----------------------------------------------------------------
@njit(cache=True)
def _slope(q: np.ndarray, i: int, n: int, h: float) -> float:
    """v' at node i (1..N): central inside, backward at the top."""
    if i == n:
        return top_slope(q, n, h)
    vm = q[2 * i - 3] if i > 1 else 0.0
    return (q[2 * i + 1] - vm) / (2.0 * h)


@njit(cache=True)
def _slopes_3d(q: np.ndarray, i: int, n: int, h: float) -> tuple[float, float]:
    """(v', w') at node i (1..N) of a tendon in 3-D: central inside, backward at the top."""
    if i == n:
        return top_slopes_3d(q, n, h)
    vm = q[3 * i - 5] if i > 1 else 0.0
    wm = q[3 * i - 4] if i > 1 else 0.0
    return (q[3 * i + 1] - vm) / (2.0 * h), (q[3 * i + 2] - wm) / (2.0 * h)


@njit(cache=True, fastmath=FAST)
def residual(tether: Tether, kin: np.ndarray, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray,
             tension: float, pitch: float, pitch_rate: float, out: np.ndarray,
             roll: float = 0.0, roll_rate: float = 0.0) -> float:
    """out = M qdd + f_int(q) + f_damp(q, qd) - f_ext(q, qd, qdd) [N]; ``kin[4]`` gets the
    relative velocities (in 3-D ``kin[4]`` and ``kin[7]``, along x and y). In ``motion`` the
    end tension is not applied (the top is held). Returns the slack segments' signature
    (:func:`~.beam.slack_signature`; 0 when none is slack or the law is linear)."""
    n, h, dims = tether.n, tether.h, tether_dims(tether)
    out[:] = 0.0
    # the linear law calls the beam's terms without the slack strain: their specialisation
    # for it omitted is the linear code alone, compiled as before the law existed (bit for bit)
    slack = 0.0
    if dims == 3 and tether.slack_strain > 0.0:
        slack = add_section_forces_3d(q, qd, n, h, tether.ea, tether.ei, tether.k0,
                                      tether.damping, out, tether.slack_strain)
    elif dims == 3:
        add_section_forces_3d(q, qd, n, h, tether.ea, tether.ei, tether.k0, tether.damping, out)
    elif tether.slack_strain > 0.0:
        slack = add_section_forces(q, qd, n, h, tether.ea, tether.ei, tether.k0, tether.damping,
                                   out, tether.slack_strain)
    else:
        add_section_forces(q, qd, n, h, tether.ea, tether.ei, tether.k0, tether.damping, out)
    for k in range(dims * n):
        out[k] += tether.mass[k] * qdd[k] - tether.load[k]
    if dims == 3:
        add_rotary_inertia_3d(qdd, n, tether.rotary, out)
    else:
        add_rotary_inertia(qdd, n, tether.rotary, out)
    if tether.motion and dims == 3:
        add_top_joint_3d(q, qd, n, h, tether.k_top, tether.damping, pitch, pitch_rate, roll,
                         roll_rate, out)
    elif tether.motion:
        add_top_joint(q, qd, n, h, tether.k_top, tether.damping, pitch, pitch_rate, out)
    elif dims == 3:
        add_end_tension_3d(q, n, h, tension, tether.follower, out)
    else:
        add_end_tension(q, n, h, tension, tether.follower, out)
    if dims == 3:
        _fluid_load_3d(tether, kin, q, qd, qdd, out)
        return slack
    drag, inertia, added = tether.drag, tether.inertia, tether.added
    for i in range(1, n + 1):
        c = i - 1
        if tether.axial_inertia[c] != 0.0:  # along the axis: Froude-Krylov and added mass
            s = _slope(q, i, n, h)
            out[2 * i - 2] -= (tether.axial_inertia[c] * (kin[3, c] + s * kin[2, c])
                               - tether.axial_added[c] * qdd[2 * i - 2])
        if drag[c] == 0.0 and inertia[c] == 0.0 and added[c] == 0.0:
            kin[4, c] = 0.0
            continue
        s = _slope(q, i, n, h)
        kin[4, c] = kin[0, c] + qd[2 * i - 2] * s - kin[1, c] * s - qd[2 * i - 1]
        out[2 * i - 1] -= morison_load(kin[0, c], kin[1, c], kin[2, c], kin[3, c], qd[2 * i - 2],
                                       qd[2 * i - 1], qdd[2 * i - 2], qdd[2 * i - 1], s,
                                       drag[c], inertia[c], added[c])
    return slack


@njit(cache=True, fastmath=FAST)
def _fluid_load_3d(tether: Tether, kin: np.ndarray, q: np.ndarray, qd: np.ndarray,
                   qdd: np.ndarray, out: np.ndarray) -> None:
    """out -= the water's load on a tendon in 3-D (``kin`` (8, N)): the Morison drag on the
    normal relative velocity as one vector (:func:`~.morison.morison_load_3d`; ``kin[4]`` and
    ``kin[7]`` get its x and y components), inertia, added mass, the axial Froude-Krylov."""
    n, h = tether.n, tether.h
    drag, inertia, added = tether.drag, tether.inertia, tether.added
    for i in range(1, n + 1):
        c = i - 1
        a = 3 * i - 3  # u_i; v_i, w_i follow
        wet = drag[c] != 0.0 or inertia[c] != 0.0 or added[c] != 0.0
        if not wet and tether.axial_inertia[c] == 0.0:
            kin[4, c] = 0.0
            kin[7, c] = 0.0
            continue
        sv, sw = _slopes_3d(q, i, n, h)
        if tether.axial_inertia[c] != 0.0:  # along the axis: Froude-Krylov and added mass
            out[a] -= (tether.axial_inertia[c] * (kin[3, c] + sv * kin[2, c] + sw * kin[6, c])
                       - tether.axial_added[c] * qdd[a])
        if not wet:
            kin[4, c] = 0.0
            kin[7, c] = 0.0
            continue
        fx, fy, kin[4, c], kin[7, c] = morison_load_3d(
            kin[0, c], kin[5, c], kin[1, c], kin[2, c], kin[6, c], kin[3, c], qd[a], qd[a + 1],
            qd[a + 2], qdd[a], qdd[a + 1], qdd[a + 2], sv, sw, drag[c], inertia[c], added[c])
        out[a + 1] -= fx
        out[a + 2] -= fy


@njit(cache=True)
def _fluid_matrix_3d(tether: Tether, kin: np.ndarray, q: np.ndarray, c_m: float, c_c: float,
                     band: np.ndarray) -> None:
    """band += the water's part of the iteration matrix of a tendon in 3-D: the drag's exact
    2x2 d(|u_n| u_n)/du_n = |u_n| I + u_n u_n^T / |u_n| on (v, w) and its coupling to u_t
    through the slopes, the added masses (as the planar one)."""
    n, h = tether.n, tether.h
    bw = (band.shape[1] - 1) // 2
    for i in range(1, n + 1):
        c = i - 1
        a = 3 * i - 3
        sv, sw = _slopes_3d(q, i, n, h)
        band[a, bw] += c_m * tether.axial_added[c]
        rx, ry = kin[4, c], kin[7, c]
        speed = math.sqrt(rx * rx + ry * ry)
        dxx = dyy = c_m * tether.added[c] + c_c * tether.drag[c] * speed
        dxy = 0.0
        if speed > 0.0:
            g = c_c * tether.drag[c] / speed
            dxx += g * rx * rx
            dyy += g * ry * ry
            dxy = g * rx * ry
        band[a + 1, bw] += dxx
        band[a + 1, bw + 1] += dxy
        band[a + 2, bw - 1] += dxy
        band[a + 2, bw] += dyy
        band[a + 1, bw - 1] -= dxx * sv + dxy * sw
        band[a + 2, bw - 2] -= dxy * sv + dyy * sw


@njit(cache=True)
def iteration_matrix(tether: Tether, kin: np.ndarray, q: np.ndarray, tension: float,
                     c_m: float, c_c: float, c_k: float, band: np.ndarray,
                     coupling: np.ndarray) -> None:
    """band = c_m dR/dqdd + c_c dR/dqd + c_k dR/dq (the leading terms), row-wise band; the rows
    of a prescribed top are the identity, and ``coupling`` gets what they were (the
    connector's reaction changes by them times a correction)."""
    n, h, dims = tether.n, tether.h, tether_dims(tether)
    bw = (band.shape[1] - 1) // 2
    band[:, :] = 0.0
    stiffness = c_k + c_c * tether.damping  # Kelvin-Voigt: d/dqd of the damping is beta K
    if stiffness != 0.0 and dims == 3 and tether.slack_strain > 0.0:
        add_tangent_3d(q, n, h, tether.ea, tether.ei, tether.k0, stiffness, band,
                       tether.slack_strain)
    elif stiffness != 0.0 and dims == 3:  # (the linear law's specialisation, as residual's)
        add_tangent_3d(q, n, h, tether.ea, tether.ei, tether.k0, stiffness, band)
    elif stiffness != 0.0 and tether.slack_strain > 0.0:
        add_tangent(q, n, h, tether.ea, tether.ei, tether.k0, stiffness, band,
                    tether.slack_strain)
    elif stiffness != 0.0:
        add_tangent(q, n, h, tether.ea, tether.ei, tether.k0, stiffness, band)
    if dims == 3:
        k_top = tether.k_top if tether.motion else 0.0
        add_transverse_tangent_3d(n, h, tether.rotary, k_top, tension,
                                  tether.follower and not tether.motion, c_m, stiffness, c_k,
                                  band)
    elif tether.motion:
        add_top_joint_tangent(n, tether.k_top, stiffness, band)
    else:
        add_end_tension_tangent(n, h, tension, tether.follower, c_k, band)
    for k in range(dims * n):
        band[k, bw] += c_m * tether.mass[k]
    if dims == 3:
        _fluid_matrix_3d(tether, kin, q, c_m, c_c, band)
    else:
        add_rotary_inertia_tangent(n, tether.rotary, c_m, band)
        for i in range(1, n + 1):
            c = i - 1
            s = _slope(q, i, n, h)
            band[2 * i - 2, bw] += c_m * tether.axial_added[c]
            d = c_m * tether.added[c] + c_c * 2.0 * tether.drag[c] * abs(kin[4, c])
            band[2 * i - 1, bw] += d
            band[2 * i - 1, bw - 1] -= d * s
    if tether.motion:
        for r in range(dims):
            k = dims * (n - 1) + r
            coupling[r, :] = band[k, :]
            band[k, :] = 0.0
            band[k, bw] = 1.0


@njit(cache=True)
def check_and_profile(tether: Tether, scratch: Scratch, q: np.ndarray, pitch: float,
                      dt: float = 0.0) -> int:
    """``scratch.profile`` = axial, bending and total stress at the nodes 0..N [Pa] and the
    code check's von Mises utilisation there, squared and over its scale
    (:func:`~.code_check.node_von_mises_squared`), and in the same
    pass the physical checks: 0 if the state is physical, else the failure code.

    Checks every segment's axial force against the Euler load, and the largest fibre strain
    |eps_axial| + (D_o/2) |v''| at every node against the strain limit; then |v| < L. The
    stresses: sigma_a = E (u' + v'^2/2) averaged from the two adjacent segments (one at the
    ends), sigma_b = E D_o/2 |v''| (v''(0) from the anchor's ghost node, v''(L) from
    :func:`top_bend`), total |sigma_a| + sigma_b, the largest fibre stress. The profile is
    complete whatever the code (the first failure found is returned).

    Compression: the Euler guard stops at the first segment beyond the Euler load. The averaged
    guard (``LIMIT_AVERAGING_TIME`` tau > 0) averages the largest compression of a segment over
    the ``dt`` [s] of each step, exponentially with time constant tau, and stops when that mean
    exceeds the Euler load. tau is the time scale of the first buckling mode: the bending modes
    feel the mean of an axial force that oscillates faster than they respond, so the axial
    waves of an impulsive start, which compress the tendon for a fraction of each axial period
    about a tensile mean, pass; a compression that lasts, or rings about a compressive mean,
    stops the run within about tau P_E / P. (``dt`` = 0: no time passes, no mean updated.)

    ``Tether.slack_strain`` > 0 (``axial_law: tension_only``): a slack segment carries no axial
    force, so no guard on compression; its strain is max(eps, 0) (a slack segment's shorter
    chord is its lateral waviness, no fibre's strain) in the stresses and the strain check; the
    strain and displacement checks stay.

    A tendon in 3-D (:func:`_check_and_profile_3d`): the same with the resultant curvature.
    """
    if tether_dims(tether) == 3:
        return _check_and_profile_3d(tether, scratch, q, pitch, scratch.top[_ROLL], dt)
    n, h, limits = tether.n, tether.h, tether.limits
    max_strain, max_comp = limits[LIMIT_STRAIN], limits[LIMIT_COMPRESSION]
    half_d, ghost = limits[LIMIT_HALF_DIAMETER], limits[LIMIT_GHOST]
    tau = limits[LIMIT_AVERAGING_TIME]
    euler_guard = tau == 0.0 and tether.slack_strain == 0.0
    prev = 0.0
    code = 0
    largest = -math.inf  # the largest compression of a segment [N] (< 0: all in tension)
    for j in range(n):  # segment j (nodes j, j + 1) and node j
        eps = _segment(q, j, h)[1]
        vj = q[2 * j - 1] if j > 0 else 0.0
        vm = q[2 * j - 3] if j > 1 else (0.0 if j == 1 else ghost * q[1])
        curv = abs(q[2 * j + 1] - 2.0 * vj + vm) / (h * h)
        largest = max(largest, -tether.ea * eps)
        eps = _carried(tether, eps)
        code = _check_segment(tether, code, j, prev, eps, curv, euler_guard, max_strain,
                              max_comp, half_d)
        _node_stress(tether, scratch, j, prev, eps, curv)
        prev = eps
    curv = abs(top_bend(tether, q, pitch)) / (h * h)
    if code == 0 and tether.motion and abs(prev) + half_d * curv > max_strain:
        code = OVERSTRAINED
    _node_stress(tether, scratch, n, prev, 0.0, curv)
    if (tau != 0.0 and tether.slack_strain == 0.0 and dt > 0.0
            and _averaged_compression(scratch, largest, tau, dt) > max_comp):
        code = BUCKLED  # the compression's own failure, before the strain it causes
    if code == 0:
        for i in range(n):
            if abs(q[2 * i + 1]) > limits[LIMIT_DISPLACEMENT]:
                return TOO_LARGE
    return code


@njit(cache=True, inline="always")
def _carried(tether: Tether, eps: float) -> float:
    """The fibre strain of a segment of strain ``eps``: max(eps, 0) under ``tension_only``,
    else eps."""
    return max(eps, 0.0) if tether.slack_strain > 0.0 else eps


@njit(cache=True, inline="always")
def _check_segment(tether: Tether, code: int, j: int, prev: float, eps: float, curv: float,
                   euler_guard: bool, max_strain: float, max_comp: float, half_d: float) -> int:
    """``code``, or the first failure of segment ``j`` (strain ``eps``; ``prev`` the one
    below) and node ``j`` (curvature ``curv`` [1/m]): beyond the Euler load (the Euler guard),
    or the strain limit."""
    if code != 0:
        return code
    strain = abs(eps) if j == 0 else 0.5 * (abs(prev) + abs(eps))
    if euler_guard and tether.ea * eps < -max_comp:
        return BUCKLED
    if strain + half_d * curv > max_strain or abs(eps) > max_strain:
        return OVERSTRAINED
    return 0


@njit(cache=True, inline="always")
def _node_stress(tether: Tether, scratch: Scratch, j: int, below: float, above: float,
                 curv: float) -> None:
    """``scratch.profile[:, j]`` at node ``j`` of ``n``: the axial stress E eps of its segment
    (``above`` at the anchor, ``below`` at the top, their mean inside), the bending stress
    E D_o/2 ``curv``, their total and the code check's squared von Mises."""
    e, n = tether.youngs_modulus, tether.n
    half = tether.limits[LIMIT_HALF_DIAMETER] * e
    axial = scratch.profile[0]
    if j == 0:
        axial[j] = e * above
    elif j == n:
        axial[j] = e * below
    else:
        axial[j] = 0.5 * e * (below + above)
    scratch.profile[1, j] = half * curv
    scratch.profile[2, j] = abs(axial[j]) + scratch.profile[1, j]
    scratch.profile[3, j] = node_von_mises_squared(tether.check, tether.check_inner, j,
                                                   axial[j], scratch.profile[1, j])


@njit(cache=True)
def _averaged_compression(scratch: Scratch, largest: float, tau: float, dt: float) -> float:
    """The largest compression of a segment [N] averaged exponentially over ``tau`` [s], moved
    on by the ``largest`` of this step of ``dt`` [s]."""
    mean = scratch.clock[_BUCKLING]
    mean += (1.0 - math.exp(-dt / tau)) * (largest - mean)
    scratch.clock[_BUCKLING] = mean
    return mean


@njit(cache=True)
def _check_and_profile_3d(tether: Tether, scratch: Scratch, q: np.ndarray, pitch: float,
                          roll: float, dt: float = 0.0) -> int:
    """:func:`check_and_profile` of a tendon in 3-D: the strain u' + (v'^2 + w'^2)/2, the
    bending stress from the resultant curvature sqrt(v''^2 + w''^2) (a round section bends
    about the axis normal to it: its extreme fibre is in that plane, so the code check's von
    Mises takes that bending stress as the planar one does), the displacement limit on
    sqrt(v^2 + w^2)."""
    n, h, limits = tether.n, tether.h, tether.limits
    max_strain, max_comp = limits[LIMIT_STRAIN], limits[LIMIT_COMPRESSION]
    half_d, ghost = limits[LIMIT_HALF_DIAMETER], limits[LIMIT_GHOST]
    tau = limits[LIMIT_AVERAGING_TIME]
    euler_guard = tau == 0.0 and tether.slack_strain == 0.0
    prev = 0.0
    code = 0
    largest = -math.inf  # the largest compression of a segment [N] (< 0: all in tension)
    for j in range(n):
        eps = segment_3d(q, j, h)[2]
        cv = q[3 * j + 1] + (-2.0 * q[3 * j - 2] if j > 0 else 0.0)
        cw = q[3 * j + 2] + (-2.0 * q[3 * j - 1] if j > 0 else 0.0)
        if j > 1:
            cv += q[3 * j - 5]
            cw += q[3 * j - 4]
        elif j == 0:  # the anchor's ghost node
            cv += ghost * q[1]
            cw += ghost * q[2]
        curv = math.sqrt(cv * cv + cw * cw) / (h * h)
        largest = max(largest, -tether.ea * eps)
        eps = _carried(tether, eps)
        code = _check_segment(tether, code, j, prev, eps, curv, euler_guard, max_strain,
                              max_comp, half_d)
        _node_stress(tether, scratch, j, prev, eps, curv)
        prev = eps
    bx, by = top_bends_3d(tether, q, pitch, roll)
    curv = math.sqrt(bx * bx + by * by) / (h * h)
    if code == 0 and tether.motion and abs(prev) + half_d * curv > max_strain:
        code = OVERSTRAINED
    _node_stress(tether, scratch, n, prev, 0.0, curv)
    if (tau != 0.0 and tether.slack_strain == 0.0 and dt > 0.0
            and _averaged_compression(scratch, largest, tau, dt) > max_comp):
        code = BUCKLED
    if code == 0:
        reach = limits[LIMIT_DISPLACEMENT] * limits[LIMIT_DISPLACEMENT]
        for i in range(n):
            if q[3 * i + 1] * q[3 * i + 1] + q[3 * i + 2] * q[3 * i + 2] > reach:
                return TOO_LARGE
    return code


@njit(cache=True)
def top_bends_3d(tether: Tether, q: np.ndarray, pitch: float,
                 roll: float) -> tuple[float, float]:
    """h^2 (v''(L), w''(L)) of a tendon in 3-D: 0 at a free top, (1 + r_top) times the joint's
    offsets (:func:`~.beam.top_joint_offsets`) with a top flex joint [m]."""
    if not tether.motion:
        return 0.0, 0.0
    ox, oy = top_joint_offsets(q, tether.n, tether.h, pitch, roll)
    return (1.0 + tether.top_ghost) * ox, (1.0 + tether.top_ghost) * oy


@njit(cache=True)
def flex_joint_state_3d(tether: Tether, q: np.ndarray, pitch: float, roll: float
                        ) -> tuple[float, float, float, float, float, float]:
    """:func:`flex_joint_state` of a tendon in 3-D in both planes: (v'(0), top rotation in x,
    anchor moment in x, w'(0), top rotation in y, anchor moment in y) [rad, rad, N m, ...]; the
    moments are EI times the curvature in each plane (about y for x, about x for y)."""
    n, h, g = tether.n, tether.h, tether.ghost_ratio
    if tether.motion:
        ox, oy = top_joint_offsets(q, n, h, pitch, roll)
        tx = (tether.top_ghost - 1.0) * ox / (2.0 * h)
        ty = (tether.top_ghost - 1.0) * oy / (2.0 * h)
    else:
        tx, ty = top_slopes_3d(q, n, h)
    scale = tether.ei * (1.0 + g) / (h * h)
    base = (1.0 - g) / (2.0 * h)
    return base * q[1], tx, scale * q[1], base * q[2], ty, scale * q[2]


@njit(cache=True)
def top_joint_moments(tether: Tether, q: np.ndarray, qd: np.ndarray, pitch: float,
                      roll: float, pitch_rate: float, roll_rate: float) -> tuple[float, float]:
    """(M_x, M_y): the moment of the top flex joint on the platform about x and y [N m], minus
    the derivative of the joint's energy k_top / 2 (o_x^2 + o_y^2) (Kelvin-Voigt damped) by the
    roll and the pitch (:func:`~.beam.top_joint_offsets`); zero at a free top. A planar tendon
    has M_x = 0."""
    if not tether.motion or tether.k_top == 0.0:
        return 0.0, 0.0
    n, h, tau, k = tether.n, tether.h, tether.damping, tether.k_top
    if tether_dims(tether) == 2:
        o = top_joint_offset(q, n, h, pitch) + tau * top_joint_offset(qd, n, h, pitch_rate)
        return 0.0, -k * h * o
    ox, oy = top_joint_offsets(q, n, h, pitch, roll)
    rx, ry = top_joint_offsets(qd, n, h, pitch_rate, roll_rate)
    return k * h * (oy + tau * ry), -k * h * (ox + tau * rx)


@njit(cache=True)
def top_bend(tether: Tether, q: np.ndarray, pitch: float) -> float:
    """h^2 v''(L): 0 at a free top, (1 + r_top) w with a top flex joint [m]."""
    if not tether.motion:
        return 0.0
    return (1.0 + tether.top_ghost) * top_joint_offset(q, tether.n, tether.h, pitch)


@njit(cache=True)
def flex_joint_state(tether: Tether, q: np.ndarray, pitch: float) -> tuple[float, float, float]:
    """(rotation at the anchor v'(0) [rad], rotation of the top relative to the connector
    v'(L) - theta_p [rad], the anchor's moment EI v''(0) = K v'(0) [N m]).

    The anchor's rotation comes from the spring's ghost node; at a free top v'(L) is the
    backward difference, at a top flex joint the mirrored ghost node's central difference.
    """
    n, h, g = tether.n, tether.h, tether.ghost_ratio
    if tether.motion:
        top = (tether.top_ghost - 1.0) * top_joint_offset(q, n, h, pitch) / (2.0 * h)
    else:
        top = top_slope(q, n, h)
    return (1.0 - g) * q[1] / (2.0 * h), top, tether.ei * (1.0 + g) * q[1] / (h * h)


@njit(cache=True)
def top_tension(tether: Tether, scratch: Scratch, q: np.ndarray, tension: float) -> float:
    """The axial tension applied at the top [N]: the command in ``force``, in ``motion`` the
    connector's force on the tendon projected on the top segment's tangent."""
    if not tether.motion:
        return tension
    top = scratch.top
    if tether_dims(tether) == 3:
        sv, sw = top_slopes_3d(q, tether.n, tether.h)
        return ((top[_REACTION_U] + top[_REACTION_V] * sv + top[_REACTION_W] * sw)
                / math.sqrt(1.0 + sv * sv + sw * sw))
    s = top_slope(q, tether.n, tether.h)
    return ((scratch.top[_REACTION_U] + scratch.top[_REACTION_V] * s)
            / math.sqrt(1.0 + s * s))


@njit(cache=True)
def platform_force(tether: Tether, scratch: Scratch, q: np.ndarray, tension: float
                   ) -> tuple[float, float, float]:
    """(x, y, z) force of the tendon on the platform [N] (REP-103: x surge, y sway, z up; y is
    0 for a planar tendon)."""
    top = scratch.top
    if tether.motion:
        side = -top[_REACTION_W] if tether_dims(tether) == 3 else 0.0
        return -top[_REACTION_V], side, -top[_REACTION_U]
    if not tether.follower:
        return -0.0, -0.0, -tension
    if tether_dims(tether) == 3:
        sv, sw = top_slopes_3d(q, tether.n, tether.h)
        return -tension * sv, -tension * sw, -tension
    return -(tension * top_slope(q, tether.n, tether.h)), -0.0, -tension


@njit(cache=True)
def _correct_reaction(scratch: Scratch, correction: np.ndarray, first: int) -> None:
    """The connector's reaction (``scratch.top``) plus the top rows of the iteration matrix
    times a Newton correction of the accelerations: the reaction at the corrected iterate."""
    coupling = scratch.coupling
    bw = (coupling.shape[1] - 1) // 2
    for r in range(coupling.shape[0]):
        k = first + r
        change = 0.0
        for c in range(coupling.shape[1]):
            j = k - bw + c
            if 0 <= j < first:
                change += coupling[r, c] * correction[j]
        scratch.top[_REACTION_U + r] += change


@njit(cache=True)
def condense_top(scratch: Scratch, influence: np.ndarray, stiffness: np.ndarray) -> None:
    """The top's influence vectors and condensed dynamic stiffness, for a platform solved
    together with its tendons, from the iteration matrix as factorised (top rows the identity)
    and the top rows saved in ``Scratch.coupling``.

    Parameters
    ----------
    scratch : Scratch
        Of a prescribed top (``motion``) whose matrix was just factorised.
    influence : ndarray, shape (dims, dims N)
        Gets the accelerations of every DOF per unit top acceleration along u, v[, w] (the
        interior's response, 1 on the top DOF itself).
    stiffness : ndarray, shape (dims, dims)
        Gets the change of the connector's reaction (u, v[, w]) per unit top acceleration
        [N s^2/m]: the saved top rows times the influence vectors.
    """
    band, coupling = scratch.band, scratch.coupling
    dims, count = coupling.shape[0], band.shape[0]
    first = count - dims
    bw = (coupling.shape[1] - 1) // 2
    for c in range(dims):
        vec = influence[c]
        vec[:] = 0.0
        vec[first + c] = 1.0
        if dims == 3:
            band_solve_3d(band, vec)
        else:
            band_solve(band, vec)
    for r in range(dims):
        k = first + r
        for c in range(dims):
            total = 0.0
            for col in range(coupling.shape[1]):
                j = k - bw + col
                if 0 <= j < count:
                    total += coupling[r, col] * influence[c, j]
            stiffness[r, c] = total


@njit(cache=True)
def connector_reaction(tether: Tether, scratch: Scratch, q: np.ndarray, qd: np.ndarray,
                       qdd: np.ndarray, pitch: float, pitch_rate: float, lag: float,
                       roll: float = 0.0, roll_rate: float = 0.0) -> None:
    """``scratch.top``'s reaction = the connector's force on the tendon (``motion``) at the
    state (q, qd, qdd) of one instant, not at the generalized-alpha time of the step's balance.

    ``scratch.kin`` holds the sea's kinematics ``lag`` [s] before that instant (alpha_f dt after
    a step): the velocities are moved to it by their rates (second order in the lag), the
    accelerations kept (first order: the top node's Froude-Krylov and added-mass share of
    the reaction). A tendon in 3-D gets all three components (z, x, y) under the platform's
    ``roll`` [rad] and ``roll_rate`` [rad/s] too. Overwrites ``scratch.kin`` (the next step
    computes it anew) and ``scratch.work[4]``."""
    kin = scratch.kin
    dims = tether_dims(tether)
    if lag != 0.0:
        for i in range(kin.shape[1]):
            kin[0, i] += lag * kin[2, i]
            kin[1, i] += lag * kin[3, i]
            if dims == 3:  # the velocity along y by its rate
                kin[5, i] += lag * kin[6, i]
    res = scratch.work[4]
    if dims == 3:
        residual(tether, kin, q, qd, qdd, 0.0, pitch, pitch_rate, res, roll, roll_rate)
    else:
        residual(tether, kin, q, qd, qdd, 0.0, pitch, pitch_rate, res)
    first = dims * (tether.n - 1)
    for r in range(dims):
        scratch.top[_REACTION_U + r] = res[first + r]


# ---- one step ---------------------------------------------------------------------------------
@njit(cache=True)
def _prescribed(tether: Tether, drive: np.ndarray, k: int) -> tuple[float, float, float]:
    """(displacement, velocity, acceleration) of top DOF k (dims (N-1) axial, then transverse
    x, then (3-D) y)."""
    r = k - tether_dims(tether) * (tether.n - 1)
    if r == 0:
        return (tether.top_u0 + drive[DRIVE_HEAVE], drive[DRIVE_HEAVE_RATE],
                drive[DRIVE_HEAVE_ACCELERATION])
    if r == 1:
        return (tether.top_v0 + drive[DRIVE_SURGE], drive[DRIVE_SURGE_RATE],
                drive[DRIVE_SURGE_ACCELERATION])
    return (tether.top_w0 + drive[DRIVE_SWAY], drive[DRIVE_SWAY_RATE],
            drive[DRIVE_SWAY_ACCELERATION])


@njit(cache=True, inline="always")
def _solve(tether: Tether, band: np.ndarray, rhs: np.ndarray) -> None:
    """Solve in place with the factorised iteration matrix of ``tether``'s bandwidth."""
    if tether_dims(tether) == 3:
        band_solve_3d(band, rhs)
    else:
        band_solve(band, rhs)


@njit(cache=True)
def extrapolate(current: np.ndarray, previous: np.ndarray, before: np.ndarray,
                choice: np.ndarray, out: np.ndarray, count: int) -> None:
    """out[:count] = each acceleration extrapolated from this step's, the last and the one
    before by its rule in ``choice``: 0 linear 2 a0 - a1, 1 quadratic 3 (a0 - a1) + a2 (of
    order (omega dt)^3: a top that follows the waves, where the linear rule left the first
    correction at the tolerance), 2 a0 + a1 - a2, exact for a trend plus an alternating
    ripple (the shortest modes, barely damped, which the other two amplify four and eight
    times)."""
    for k in range(count):
        c = choice[k]
        if c == 0.0:
            out[k] = 2.0 * current[k] - previous[k]
        elif c == 1.0:
            out[k] = 3.0 * (current[k] - previous[k]) + before[k]
        else:
            out[k] = current[k] + previous[k] - before[k]


@njit(cache=True)
def choose_rules(result: np.ndarray, current: np.ndarray, previous: np.ndarray,
                 before: np.ndarray, choice: np.ndarray, count: int) -> None:
    """choice[:count] = the rule of :func:`extrapolate` that would have come closest to
    ``result`` (the step's converged accelerations) from the three before it."""
    for k in range(count):
        linear = abs(result[k] - 2.0 * current[k] + previous[k])
        quadratic = abs(result[k] - 3.0 * (current[k] - previous[k]) - before[k])
        ripple = abs(result[k] - current[k] - previous[k] + before[k])
        if linear <= quadratic and linear <= ripple:
            choice[k] = 0.0
        else:
            choice[k] = 1.0 if quadratic <= ripple else 2.0


@njit(cache=True)
def _correction(tether: Tether, band: np.ndarray, res: np.ndarray, unknowns: np.ndarray,
                first: int) -> float:
    """Newton's correction: res = -band^-1 res (``band`` factorised), added to unknowns[:first];
    returns its largest magnitude (not finite if the solution is not)."""
    for k in range(res.shape[0]):
        res[k] = -res[k]
    _solve(tether, band, res)
    largest = 0.0
    for k in range(first):
        unknowns[k] += res[k]
        if abs(res[k]) > largest:
            largest = abs(res[k])
    return largest


@njit(cache=True)
def begin_step(tether: Tether, sea: Sea, scheme: Scheme, scratch: Scratch, q: np.ndarray,
               qd: np.ndarray, qdd: np.ndarray, t: float, drive: np.ndarray) -> None:
    """The first part of a step from t under ``drive``: the sea's kinematics at the
    generalized-alpha time, whether the kept matrix serves, the predicted accelerations
    (``Scratch.work[0]``) and the Newmark predictors (rows 5, 6)."""
    n = tether.n
    dof = tether_dims(tether) * n
    dt, af = scheme.dt, scheme.alpha_f
    a_new = scratch.work[0]
    sea_kinematics(sea, scheme, scratch, t + (1.0 - af) * dt)
    tension = drive[DRIVE_TENSION]
    top = scratch.top
    clock = scratch.clock
    clock[_TENSION] = tension
    clock[_PITCH_ALPHA] = (1.0 - af) * drive[DRIVE_PITCH] + af * top[_PITCH]
    clock[_PITCH_RATE_ALPHA] = (1.0 - af) * drive[DRIVE_PITCH_RATE] + af * top[_PITCH_RATE]
    clock[_ROLL_ALPHA] = (1.0 - af) * drive[DRIVE_ROLL] + af * top[_ROLL]
    clock[_ROLL_RATE_ALPHA] = (1.0 - af) * drive[DRIVE_ROLL_RATE] + af * top[_ROLL_RATE]
    first = dof - tether_dims(tether) if tether.motion else dof  # DOFs from here on are prescribed
    kept = clock[_FACTOR_AGE] >= 0.0 and clock[_FACTOR_AGE] < scheme.refactor_every
    if kept and not tether.motion:
        ref = clock[_FACTOR_TENSION]
        kept = abs(tension - ref) <= REFACTOR_TENSION_CHANGE * max(abs(ref), 1.0)
    clock[_KEPT] = 1.0 if kept else 0.0
    clock[_FRESH] = 0.0  # iterations since the matrix was last factorised at this step's
    previous, before, choice = scratch.work[7], scratch.work[8], scratch.work[9]
    if clock[_PREVIOUS] > 1.0:
        extrapolate(qdd, previous, before, choice, a_new, dof)
    elif clock[_PREVIOUS] > 0.0:
        for k in range(dof):
            a_new[k] = 2.0 * qdd[k] - previous[k]
    else:
        a_new[:] = qdd
    for k in range(first, dof):
        a_new[k] = _prescribed(tether, drive, k)[2]
    bdt2 = scheme.beta * dt * dt
    gdt = scheme.gamma * dt
    # the Newmark predictors: q1 = q_pred + beta dt^2 a1, v1 = v_pred + gamma dt a1
    q_pred, v_pred = scratch.work[5], scratch.work[6]
    for k in range(first):
        q_pred[k] = q[k] + dt * qd[k] + dt * dt * (0.5 - scheme.beta) * qdd[k]
        v_pred[k] = qd[k] + dt * (1.0 - scheme.gamma) * qdd[k]
    for k in range(first, dof):
        q1k, v1k, _ = _prescribed(tether, drive, k)
        q_pred[k] = q1k - bdt2 * a_new[k]
        v_pred[k] = v1k - gdt * a_new[k]


@njit(cache=True)
def newton_iteration(tether: Tether, scheme: Scheme, scratch: Scratch, q: np.ndarray,
                     qd: np.ndarray, qdd: np.ndarray, it: int) -> float:
    """Newton iteration ``it`` (1, 2, ...) of the step begun by :func:`begin_step`: the
    residual at the iterate, the connector's reaction (``motion``), the kept matrix
    refreshed when needed, the correction of the accelerations (in ``Scratch.work[0]``).

    Returns the largest correction of a displacement [m] (times beta dt^2), or a code < 0;
    ``Scratch.clock[_FACTOR_AGE]`` is 0 when the matrix was factorised in this iteration.
    """
    n = tether.n
    dof = tether_dims(tether) * n
    dt, am, af = scheme.dt, scheme.alpha_m, scheme.alpha_f
    a_new, qa, va, aa, res = (scratch.work[0], scratch.work[1], scratch.work[2], scratch.work[3],
                              scratch.work[4])
    q_pred, v_pred = scratch.work[5], scratch.work[6]
    clock = scratch.clock
    top = scratch.top
    tension = clock[_TENSION]
    first = dof - tether_dims(tether) if tether.motion else dof
    bdt2 = scheme.beta * dt * dt
    gdt = scheme.gamma * dt
    for k in range(dof):
        qa[k] = (1.0 - af) * (q_pred[k] + bdt2 * a_new[k]) + af * q[k]
        va[k] = (1.0 - af) * (v_pred[k] + gdt * a_new[k]) + af * qd[k]
        aa[k] = (1.0 - am) * a_new[k] + am * qdd[k]
    slack = residual(tether, scratch.kin, qa, va, aa, tension, clock[_PITCH_ALPHA],
                     clock[_PITCH_RATE_ALPHA], res, clock[_ROLL_ALPHA], clock[_ROLL_RATE_ALPHA])
    for k in range(first, dof):
        top[_REACTION_U + k - first] = res[k]
        res[k] = 0.0
    # a segment gone slack or taut since the factorisation: its axial stiffness EA/h, 10^3-10^5
    # times a step's inertia c_m m, is in the kept matrix but not in the residual (or the
    # reverse), and the modified Newton would crawl; refactorise at this iterate
    if (clock[_KEPT] == 0.0 or (clock[_FRESH] == 0.0 and it > SLOW_ITERATIONS)
            or slack != clock[_FACTOR_SLACK]):
        iteration_matrix(tether, scratch.kin, qa, tension, 1.0 - am, (1.0 - af) * gdt,
                         (1.0 - af) * bdt2, scratch.band, scratch.coupling)
        if not band_lu(scratch.band):
            clock[_FACTOR_AGE] = -1.0
            return SINGULAR
        clock[_KEPT] = 1.0
        clock[_FRESH] = 1.0
        clock[_FACTOR_AGE] = 0.0
        clock[_FACTOR_TENSION] = tension
        clock[_FACTOR_SLACK] = slack
    largest = _correction(tether, scratch.band, res, a_new, first)
    if not math.isfinite(largest):
        clock[_FACTOR_AGE] = -1.0
        return NON_FINITE
    if tether.motion:  # the reaction at the corrected iterate, to first order
        _correct_reaction(scratch, res, first)
    return largest * bdt2


@njit(cache=True)
def finish_step(tether: Tether, scheme: Scheme, scratch: Scratch, q: np.ndarray,
                qd: np.ndarray, qdd: np.ndarray, drive: np.ndarray) -> int:
    """The last part of a converged step: the predictor's rules, the new state from the
    accelerations in ``Scratch.work[0]``, the physical checks; 0 or a code < 0 (the stresses
    of the new state are then in ``scratch.profile``)."""
    n = tether.n
    dof = tether_dims(tether) * n
    dt = scheme.dt
    a_new = scratch.work[0]
    q_pred, v_pred = scratch.work[5], scratch.work[6]
    previous, before, choice = scratch.work[7], scratch.work[8], scratch.work[9]
    clock = scratch.clock
    top = scratch.top
    first = dof - tether_dims(tether) if tether.motion else dof
    bdt2 = scheme.beta * dt * dt
    gdt = scheme.gamma * dt
    clock[_FACTOR_AGE] += 1.0
    if clock[_PREVIOUS] > 1.0:  # which rule would have come closest to this step's result
        choose_rules(a_new, qdd, previous, before, choice, first)
    before[:] = previous
    previous[:] = qdd
    clock[_PREVIOUS] = min(clock[_PREVIOUS] + 1.0, 2.0)
    for k in range(dof):
        if k < first:
            q[k] = q_pred[k] + bdt2 * a_new[k]
            qd[k] = v_pred[k] + gdt * a_new[k]
        else:
            q[k], qd[k], _ = _prescribed(tether, drive, k)
        qdd[k] = a_new[k]
        if not (math.isfinite(q[k]) and math.isfinite(qd[k])):
            return NON_FINITE
    top[_PITCH] = drive[DRIVE_PITCH]
    top[_PITCH_RATE] = drive[DRIVE_PITCH_RATE]
    top[_ROLL] = drive[DRIVE_ROLL]
    top[_ROLL_RATE] = drive[DRIVE_ROLL_RATE]
    if tether.motion:  # the reaction at the step's end, the time its outputs carry
        connector_reaction(tether, scratch, q, qd, qdd, top[_PITCH], top[_PITCH_RATE],
                           scheme.alpha_f * dt, top[_ROLL], top[_ROLL_RATE])
    return check_and_profile(tether, scratch, q, top[_PITCH], dt)


@njit(cache=True)
def gen_alpha_step(tether: Tether, sea: Sea, scheme: Scheme, scratch: Scratch, q: np.ndarray,
                   qd: np.ndarray, qdd: np.ndarray, t: float, drive: np.ndarray) -> int:
    """Advance (q, qd, qdd) from t to t + dt in place under ``drive`` (one row, ``DRIVE_*``):
    :func:`begin_step`, :func:`newton_iteration` until the correction is below the
    tolerance, :func:`finish_step`.

    Returns the Newton iterations used, or a code < 0; the stresses of the new state are then
    in ``scratch.profile`` (:func:`check_and_profile`).
    """
    begin_step(tether, sea, scheme, scratch, q, qd, qdd, t, drive)
    for it in range(1, scheme.max_iter + 1):
        largest = newton_iteration(tether, scheme, scratch, q, qd, qdd, it)
        if largest < 0.0:
            return int(largest)
        if largest <= scheme.tol:
            break
    else:
        scratch.clock[_FACTOR_AGE] = -1.0
        return NOT_CONVERGED
    code = finish_step(tether, scheme, scratch, q, qd, qdd, drive)
    return code if code < 0 else it


@njit(cache=True)
def solve_acceleration(tether: Tether, sea: Sea, scheme: Scheme, scratch: Scratch,
                       q: np.ndarray, qd: np.ndarray, t: float, drive: np.ndarray,
                       out: np.ndarray) -> bool:
    """out = q_tt from the equations of motion at a given state (a prescribed top takes the
    drive's accelerations); False if the mass matrix is singular. Leaves no kept matrix."""
    n = tether.n
    sea_kinematics(sea, scheme, scratch, t)
    scratch.clock[_TRIG_AGE] = 0.0  # the next step computes its phases directly
    zero = scratch.work[3]
    zero[:] = 0.0
    residual(tether, scratch.kin, q, qd, zero, drive[DRIVE_TENSION], drive[DRIVE_PITCH],
             drive[DRIVE_PITCH_RATE], out, drive[DRIVE_ROLL], drive[DRIVE_ROLL_RATE])
    dof = tether_dims(tether) * n
    first = dof - tether_dims(tether) if tether.motion else dof
    for k in range(first, dof):
        out[k] = 0.0
    iteration_matrix(tether, scratch.kin, q, drive[DRIVE_TENSION], 1.0, 0.0, 0.0, scratch.band,
                     scratch.coupling)
    scratch.clock[_FACTOR_AGE] = -1.0
    scratch.clock[_PREVIOUS] = 0.0  # a new state: no previous step to extrapolate from
    if not band_lu(scratch.band):
        return False
    for k in range(dof):
        out[k] = -out[k]
    _solve(tether, scratch.band, out)
    for k in range(first, dof):
        out[k] = _prescribed(tether, drive, k)[2]
    scratch.top[_PITCH] = drive[DRIVE_PITCH]
    scratch.top[_PITCH_RATE] = drive[DRIVE_PITCH_RATE]
    scratch.top[_ROLL] = drive[DRIVE_ROLL]
    scratch.top[_ROLL_RATE] = drive[DRIVE_ROLL_RATE]
    if tether.motion:  # the reaction at this state: the outputs before the first step
        connector_reaction(tether, scratch, q, qd, out, drive[DRIVE_PITCH],
                           drive[DRIVE_PITCH_RATE], 0.0, drive[DRIVE_ROLL],
                           drive[DRIVE_ROLL_RATE])
    return True


@njit(cache=True)
def relax_static(tether: Tether, sea: Sea, scheme: Scheme, scratch: Scratch, q: np.ndarray,
                 drive: np.ndarray, tol: float, max_iter: int) -> int:
    """``q`` = the static shape with the top held where ``drive`` puts it (``motion``): the
    steady current's drag, weight and buoyancy at rest, by Newton on the tangent stiffness.
    Leaves the connector's static reaction in ``scratch.top`` and no kept matrix; returns the
    iterations, or a code < 0."""
    n = tether.n
    dof = tether_dims(tether) * n
    first = dof - tether_dims(tether)
    sea_kinematics(sea, scheme, scratch, 0.0)
    scratch.clock[_TRIG_AGE] = 0.0
    scratch.clock[_FACTOR_AGE] = -1.0
    scratch.clock[_PREVIOUS] = 0.0
    zero, res = scratch.work[3], scratch.work[4]
    zero[:] = 0.0
    for k in range(first, dof):
        q[k] = _prescribed(tether, drive, k)[0]
    for it in range(1, max_iter + 1):
        residual(tether, scratch.kin, q, zero, zero, 0.0, drive[DRIVE_PITCH], 0.0, res,
                 drive[DRIVE_ROLL], 0.0)
        for k in range(first, dof):
            scratch.top[_REACTION_U + k - first] = res[k]
            res[k] = 0.0
        iteration_matrix(tether, scratch.kin, q, 0.0, 0.0, 0.0, 1.0, scratch.band,
                         scratch.coupling)
        if not band_lu(scratch.band):
            return SINGULAR
        largest = _correction(tether, scratch.band, res, q, first)
        if not math.isfinite(largest):
            return NON_FINITE
        if largest <= tol:
            residual(tether, scratch.kin, q, zero, zero, 0.0, drive[DRIVE_PITCH], 0.0, res,
                     drive[DRIVE_ROLL], 0.0)
            for k in range(first, dof):
                scratch.top[_REACTION_U + k - first] = res[k]
            return it
    return NOT_CONVERGED


# ---- many steps -------------------------------------------------------------------------------
@njit(cache=True)
def stresses_now(tether: Tether, scratch: Scratch, q: np.ndarray) -> None:
    """``scratch.profile`` = axial, bending and total stress at the nodes 0..N [Pa]."""
    check_and_profile(tether, scratch, q, scratch.top[_PITCH], 0.0)


@njit(cache=True)
def _record_step(tether: Tether, sea: Sea, scratch: Scratch, q: np.ndarray, drive: np.ndarray,
                 t_end: float, row: np.ndarray, envelope: np.ndarray) -> None:
    """One row of the record columns after a step that left its stresses in
    ``scratch.profile`` (the axial-plus-bending utilisation empty, effective and wall tensions
    as axial stresses [Pa]), and the envelope (4, N + 1) of the least and largest axial
    stress, the largest total stress and the largest utilisation, squared (von Mises or
    collapse)."""
    n = tether.n
    axial, bending, total = scratch.profile[0], scratch.profile[1], scratch.profile[2]
    mises, wall = scratch.profile[3], tether.check[CHECK_WALL]
    collapse, scale2 = tether.check[CHECK_COLLAPSE], tether.check_scale * tether.check_scale
    least, most, worst, governing = envelope[0], envelope[1], envelope[2], envelope[3]
    amax, bmax, tmax, vmax, cmax = 0.0, bending[0], total[0], 0.0, 0.0  # vmax squared
    low, high = axial[0], axial[0]
    low_wall, high_wall = axial[0] + wall[0], axial[0] + wall[0]
    for i in range(n + 1):  # one pass: the step's extremes and the envelope
        a = axial[i]
        if abs(a) > abs(amax):
            amax = a
        low, high = min(low, a), max(high, a)
        low_wall, high_wall = min(low_wall, a + wall[i]), max(high_wall, a + wall[i])
        bmax, tmax, vmax = max(bmax, bending[i]), max(tmax, total[i]), max(vmax, mises[i])
        cmax = max(cmax, collapse[i])
        least[i] = min(least[i], a)
        most[i] = max(most[i], a)
        worst[i] = max(worst[i], total[i])
        governing[i] = max(governing[i], scale2 * mises[i], collapse[i] * collapse[i])
    row[0] = t_end
    if tether_dims(tether) == 3:
        row[1], row[2], row[20] = q[3 * n - 3], q[3 * n - 2], q[3 * n - 1]
        (row[11], row[12], row[13], row[22], row[23],
         row[24]) = flex_joint_state_3d(tether, q, drive[DRIVE_PITCH], drive[DRIVE_ROLL])
    else:
        row[1], row[2], row[20] = q[2 * n - 2], q[2 * n - 1], 0.0
        row[11], row[12], row[13] = flex_joint_state(tether, q, drive[DRIVE_PITCH])
        row[22], row[23], row[24] = 0.0, 0.0, 0.0
    row[3] = amax
    row[4] = bmax
    row[5] = tmax
    row[6] = top_tension(tether, scratch, q, drive[DRIVE_TENSION])
    row[7] = elevation_after_step(sea, scratch)
    row[9] = low
    row[10] = high
    row[14], row[21], row[15] = platform_force(tether, scratch, q, drive[DRIVE_TENSION])
    row[16] = tether.check_scale * math.sqrt(vmax)
    row[8] = max(row[16], cmax)  # the larger of each node's two is the larger of their maxima
    row[18] = low_wall
    row[19] = high_wall


@njit(cache=True, nogil=True)  # without the GIL: a writer thread formats the last block meanwhile
def run_steps(tether: Tether, sea: Sea, scheme: Scheme, scratch: Scratch, drive: np.ndarray,
              q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, t0: float, record: np.ndarray,
              totals: np.ndarray, envelope: np.ndarray) -> tuple[int, int, int]:
    """Run len(drive) steps, writing one row of the record columns per step into ``record``
    (:func:`_record_step`), and, when ``totals`` has rows, the total stress at every node
    (S, N + 1) into it; ``envelope`` (4, N + 1) keeps the least and largest axial stress, the
    largest total stress and the largest utilisation at every node.

    Returns (steps done, total Newton iterations, code of the failing step or 0).
    """
    # every array borrowed (:func:`~tlp_tether_sim._jit.borrow`): the caller keeps them alive,
    # and the steps' reference counting cost more than their arithmetic at N = 14
    tether, sea, scratch, drive, q, qd, qdd = (borrow(tether), borrow(sea), borrow(scratch),
                                               borrow(drive), borrow(q), borrow(qd),
                                               borrow(qdd))
    record, totals, envelope = borrow(record), borrow(totals), borrow(envelope)
    iters = 0
    for s in range(drive.shape[0]):
        t = t0 + s * scheme.dt
        code = gen_alpha_step(tether, sea, scheme, scratch, q, qd, qdd, t, drive[s])
        if code < 0:
            return s, iters, code
        iters += code  # the step left the stresses in scratch.profile
        if totals.shape[0] > 0:
            totals[s, :] = scratch.profile[2]
        _record_step(tether, sea, scratch, q, drive[s], t + scheme.dt, record[s], envelope)
    return drive.shape[0], iters, 0


class Unit(NamedTuple):
    """One tendon of a set, everything :func:`run_set_steps` steps it with."""

    tether: Tether
    sea: Sea
    scratch: Scratch
    q: np.ndarray         # (2N,) [m]
    qd: np.ndarray        # (2N,) [m/s]
    qdd: np.ndarray       # (2N,) [m/s^2]
    envelope: np.ndarray  # (4, N + 1) [Pa], the last row squared [-]


@njit(cache=True, nogil=True)
def run_set_steps(units, scheme: Scheme, drives, count: int, t0: float, records, totals,
                  iterations: np.ndarray, done: np.ndarray) -> tuple[int, int]:
    """:func:`run_steps` of several tendons in one call, ``count`` steps. ``units``,
    ``drives`` (>= count, DRIVE_COLUMNS) and ``records`` are typed lists with one item per
    tendon (one compiled kernel for any number of tendons; the lists and their arrays may be
    longer buffers kept between calls), so is ``totals``: each tendon's total stress at every
    node (S, N + 1), when it has rows; ``iterations`` and ``done`` (T,) get each tendon's
    Newton iterations and steps.

    Tendon by tendon through the block: while the platform's motion is prescribed no tendon
    depends on another, and one tendon's working set stays in the cache (stepping all tendons
    step by step cost 4-27 % more); a coupled platform interleaves them
    (:mod:`.coupled_platform`).

    Returns (code of the failing step or 0, index of the failing tendon or -1); the tendons
    after a failing one have not started.
    """
    for i in range(len(units)):
        u = units[i]
        total = totals[i]
        done[i], iterations[i], code = run_steps(u.tether, u.sea, scheme, u.scratch,
                                                 drives[i][:count], u.q, u.qd, u.qdd, t0,
                                                 records[i][:count], total[:count], u.envelope)
        if code < 0:
            return code, i
    return 0, -1
