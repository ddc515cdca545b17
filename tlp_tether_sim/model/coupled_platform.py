"""The platform as a rigid body moved by the sea and held by its tendons (``platform: coupled``).

Degrees of freedom xi = (surge, sway, heave, roll, pitch, yaw) of the platform's reference point
on the still-water level above its centre (the frame of :mod:`.hull` and of the tendon's
``tether_anchor``, REP-103: x down-wave at heading 0, y to port, z up; the rotations are the
fixed-axis roll-pitch-yaw of :mod:`.rigid_motion`). Its equation, with the tendons' top forces
on the right::

    (M + A) xi'' + B xi' + C_hs xi = F_wave(t) + F_drag(u - v) + F_0 + F_extra(t) + F_memory
                                     + sum_i Q_i(tendon i)

* M, A: rigid-body mass and long-wave added mass of the hull, 6 x 6 (:meth:`.Hull.mass_matrix`,
  :meth:`.Hull.added_mass`);
* C_hs: water plane and the moments of buoyancy and weight (:meth:`.Hull.hydrostatic_stiffness`);
  F_0: the excess buoyancy the pretension carries (:meth:`.Hull.static_load`);
* F_wave: the hull's linear excitation (strip theory with MacCamy-Fuchs diffraction on the
  columns, the keel's Froude-Krylov pressure and added mass: :meth:`.Hull.excitation`) applied to
  the layout's own wave components, each at its own heading, so hull and tendons see one sea.
  The hull's documented excitation RAOs are those of r-test's WAMIT model, which is not public
  here; this strip theory is the one the package's RAO tables come from (``config/*_rao.yaml``),
  so a coupled run and a prescribed RAO-driven run differ only by the coupling;
* B: radiation damping, the Haskind value at each degree of freedom's own natural frequency
  (a constant; the memory of the radiated waves can be added as F_memory, below);
* F_drag: quadratic Morison drag on the columns' Gauss strips, 0.5 rho C_d D |u_r| u_r with the
  horizontal relative velocity (a vector) of the waves plus the current against the hull's
  own: the hybrid potential-flow-plus-drag model of OpenFAST HydroDyn, it gives the mean offset
  in current and the drag damping of the slow surge, sway and yaw;
* F_extra, F_memory: hooks for what a panel model adds (:mod:`.radiation`-style data of another
  module): :attr:`CoupledPlatform.extra_forces`, callables of time giving forces (e.g. the
  second-order wave loads), and :class:`MemoryStates`, a linear state-space system driven by the
  platform's velocity (a fit of the radiation memory, Cummins), integrated exactly over each
  step in the same implicit step (its force enters the residual and the Jacobian);
* Q_i: each tendon's force on its connector at r_i from the reference point, whose motion is
  R(theta) r_i - r_i to second order in the rotations plus the translation
  (:func:`.rigid_motion.point_motion`; the tendon's own geometry gives the set-down under an
  offset); its moment about the moving reference point uses the turned lever arm, which gives
  the pretension's -T z roll and pitch stiffness; and the top flex joint's moments, one per
  vertical plane the tendon bends in.

The coupled step (:func:`run_coupled_steps`) is one generalized-alpha step of the whole system
(the tendons' scheme, the same coefficients for the platform) solved by modified Newton
iterations condensed on the platform's unknowns (its active degrees of freedom: all six, or
surge, heave and pitch when the tendons are planar and nothing is out of the plane). With the
platform's acceleration predicted, each iteration: every tendon still active evaluates its
residual under its connector's motion and corrects its interior with its kept factorisation
(its reaction with it); the platform's residual then has the tendons' top forces, and its
Jacobian their condensed dynamic top stiffness S = J_tt - J_ti J_ii^-1 J_it (banded solves
with each tendon's factorisation, redone when that is refreshed); the platform's correction
moves each tendon by its connector's share (to the kinematics' order) and the interior response
-J_ii^-1 J_it. A tendon stays active while its own or its connector's correction exceeds
Newton's tolerance. Tendons and platform therefore satisfy one implicit step together, at
1.0-1.6 Newton iterations a tendon-step (as many as under a prescribed top).

Before the first step (:meth:`CoupledPlatform.settle`) the platform is put where it is in
static equilibrium in the current, every tendon in its static shape under its connector
(an impulsive start there rings the stiff coupled heave and the tendons' axial modes, which
have almost no damping).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable, NamedTuple

import numpy as np
from scipy.linalg import expm

from .._jit import borrow, borrow_list, njit
from .._threads import single_blas
from .hull import HULL_DOFS, PLANAR, Hull, HullTendon, coupled_modes, pretension_moment_stiffness
from .impedance import TendonDynamics
from .tendon_stiffness import rigid_body_stiffness, tendon_lateral_stiffness
from .kernels import (_FRESH, _PITCH, _PITCH_ALPHA, _PITCH_RATE, _PITCH_RATE_ALPHA, _ROLL,
                      _ROLL_ALPHA, _ROLL_RATE, _ROLL_RATE_ALPHA, _REACTION_U, _REACTION_V,
                      DRIVE_COLUMNS, DRIVE_HEAVE, DRIVE_HEAVE_ACCELERATION, DRIVE_HEAVE_RATE,
                      DRIVE_PITCH, DRIVE_PITCH_RATE, DRIVE_ROLL, DRIVE_ROLL_RATE, DRIVE_SURGE,
                      DRIVE_SURGE_ACCELERATION, DRIVE_SURGE_RATE, DRIVE_SWAY,
                      DRIVE_SWAY_ACCELERATION, DRIVE_SWAY_RATE, NOT_CONVERGED,
                      Scheme, _record_step, begin_step, choose_rules, condense_top, extrapolate,
                      finish_step, newton_iteration, ramp_rates, top_tension)
from .failure import (FAILURE_REACTION, break_now, due_at, frozen_record, intact_row,
                      is_broken, overloaded, release_left)
from .layout import Layout
from .beam import Beam
from .columns import NamedColumns
from .current import current_velocities
from .motion import _response_sums
from .rigid_motion import FIRST_ORDER, SECOND_ORDER, point_motion, rigid_map, \
    rotation_second_order
from .diagnosis import static_failure
from .stepper import COLUMN, SimulationError, choose_dims, generalized_alpha_coefficients
from .waves import WaveField, depth_ratio, wavenumber

_TENSION_COLUMN = COLUMN["tension"]  # the record's top tension (a failure's overload)
#: The platform's degrees of freedom, in the order of its state and matrices (the hull's).
PLATFORM_DOFS = HULL_DOFS
_DOF_UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "rad", "pitch": "rad",
              "yaw": "rad"}
#: Columns of the platform's record: its reference point's motion after each step.
PLATFORM_COLUMNS = (("time",) + PLATFORM_DOFS
                    + tuple(f"{d}_velocity" for d in PLATFORM_DOFS))
#: Units of :data:`PLATFORM_COLUMNS`.
PLATFORM_UNITS = (("s",) + tuple(_DOF_UNITS[d] for d in PLATFORM_DOFS)
                  + tuple(f"{_DOF_UNITS[d]}/s" for d in PLATFORM_DOFS))
#: Rows of :attr:`CoupledPlatform.state`: displacement, velocity, acceleration, the
#: accelerations one and two steps before, how many of those exist (entry 0) and each degree
#: of freedom's rule of extrapolation (see :func:`run_coupled_steps`).
STATE_ROWS = ("displacement", "velocity", "acceleration", "previous", "before", "history",
              "rule")


class PlatformRecords(NamedColumns):
    """The platform's rows of a coupled run, columns :data:`PLATFORM_COLUMNS` by name
    (``platform.surge``)."""

    columns = PLATFORM_COLUMNS
    units = PLATFORM_UNITS


#: Gauss strips per column for the hull's drag (the velocity profile over a 48 m draft is a
#: smooth exponential: 12 points integrate it to 1e-10 for every sea component)
DRAG_STRIPS = 12
#: The platform's translations (x, y, z) each of a planar tendon's top unknowns moves along:
#: its axial u (vertical) and transverse v (along x).
PLANAR_TOP_AXES = (2, 0)
#: A planar tendon's top flex joint: the platform's rotation it bends with (pitch) and its sign.
PLANAR_JOINTS = ((4, 1.0),)
#: A tendon in 3-D: its top unknowns u, v, w move along z, x, y.
SPATIAL_TOP_AXES = (2, 0, 1)
#: Its flex joint bends in x-z with the pitch and in y-z with minus the roll
#: (:func:`~.beam.top_joint_offsets`: o_y = w_{N-1} - w_N - roll h).
SPATIAL_JOINTS = ((4, 1.0), (3, -1.0))


class Body(NamedTuple):
    """The platform for the compiled step (see the module docstring)."""

    mass: np.ndarray        # (6, 6) M + A [kg, kg m, kg m^2]
    damping: np.ndarray     # (6, 6) B
    stiffness: np.ndarray   # (6, 6) C_hs
    static: np.ndarray      # (6,) F_0 [N, N m]
    strip_x: np.ndarray     # (Z,) plan positions of the drag strips [m]
    strip_y: np.ndarray     # (Z,)
    strip_z: np.ndarray     # (Z,) heights of the drag strips [m]
    strip_drag: np.ndarray  # (Z,) 0.5 rho C_d D dz [kg/m]
    active: np.ndarray      # (A,) int64: the degrees of freedom solved (the others stay 0)
    order: int              # connector kinematics: FIRST_ORDER or SECOND_ORDER
    memory_phi: np.ndarray  # (R, R) the memory states' transition over a step
    memory_g0: np.ndarray   # (R, 6) their input from the velocity at the step's start
    memory_g1: np.ndarray   # (R, 6) and at its end
    memory_c: np.ndarray    # (6, R) their force on the platform [N, N m per state]


class Link(NamedTuple):
    """One tendon's attachment to the platform and its coupling work arrays."""

    x: float                # connector at rest from the reference point [m]
    y: float
    z: float
    axes: np.ndarray        # (T,) int64: the platform translation each top unknown moves along
    g: np.ndarray           # (T, 6) first-order displacement of each top unknown per DOF
    joints: np.ndarray      # (J, 2) the rotation each top flex joint bends with, and its sign
    influence: np.ndarray   # (T, n) accelerations per unit top acceleration
    stiffness: np.ndarray   # (T, T) condensed dynamic top stiffness [N s^2/m]
    failure: np.ndarray     # (FAILURE_ENTRIES,) when it breaks, and its break (:mod:`.failure`)


@njit(cache=True)
def _condense(unit, link) -> None:
    """The tendon's top influence vectors and condensed stiffness from its factorised
    iteration matrix (top rows the identity) and the saved top rows."""
    condense_top(unit.scratch, link.influence, link.stiffness)


@njit(cache=True)
def _connector_drive(x: float, y: float, z: float, order: int, xi: np.ndarray,
                     xid: np.ndarray, xidd: np.ndarray, row: np.ndarray,
                     spatial: bool = False) -> None:
    """The connector's drive row from the platform's state (to the kinematics' ``order``);
    ``spatial``: a tendon in 3-D, which takes the sway and the roll too."""
    motion = np.empty((3, 3))
    point_motion(x, y, z, xi, xid, xidd, order, motion)
    row[:] = 0.0
    row[DRIVE_SURGE] = motion[0, 0]
    row[DRIVE_SURGE_RATE] = motion[1, 0]
    row[DRIVE_SURGE_ACCELERATION] = motion[2, 0]
    row[DRIVE_HEAVE] = motion[0, 2]
    row[DRIVE_HEAVE_RATE] = motion[1, 2]
    row[DRIVE_HEAVE_ACCELERATION] = motion[2, 2]
    row[DRIVE_PITCH] = xi[4]
    row[DRIVE_PITCH_RATE] = xid[4]
    if spatial:
        row[DRIVE_SWAY] = motion[0, 1]
        row[DRIVE_SWAY_RATE] = motion[1, 1]
        row[DRIVE_SWAY_ACCELERATION] = motion[2, 1]
        row[DRIVE_ROLL] = xi[3]
        row[DRIVE_ROLL_RATE] = xid[3]


@njit(cache=True)
def _solve(a: np.ndarray, b: np.ndarray, idx: np.ndarray, out: np.ndarray) -> bool:
    """out[idx] = a[idx, idx]^-1 b[idx] by Gaussian elimination with partial pivoting (the
    other entries of ``out`` are left)."""
    n = idx.shape[0]
    m = np.empty((n, n))
    r = np.empty(n)
    x = np.empty(n)
    for i in range(n):
        r[i] = b[idx[i]]
        for j in range(n):
            m[i, j] = a[idx[i], idx[j]]
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(m[i, k]) > abs(m[p, k]):
                p = i
        if m[p, k] == 0.0 or not math.isfinite(m[p, k]):
            return False
        if p != k:
            for j in range(n):
                m[k, j], m[p, j] = m[p, j], m[k, j]
            r[k], r[p] = r[p], r[k]
        for i in range(k + 1, n):
            f = m[i, k] / m[k, k]
            for j in range(k, n):
                m[i, j] -= f * m[k, j]
            r[i] -= f * r[k]
    for k in range(n - 1, -1, -1):
        s = r[k]
        for j in range(k + 1, n):
            s -= m[k, j] * x[j]
        x[k] = s / m[k, k]
    for i in range(n):
        out[idx[i]] = x[i]
    return True


# ---- the tendons' parts of a coupled step -------------------------------------------------------
# Independent of each other, but stepped on one core: numba's parallel loops over them gained
# 10 % at 16 tendons on this 2-core machine, and OpenMP's idle threads spinning between the 150
# regions a second of a real-time node took more than half a core.
# A tendon's row of the contributions (T, CONTRIBUTION) one pass over the tendons leaves for the
# platform's solve: its T top reactions, its condensed stiffness (T x T, by rows), its top
# joint's k_top, node spacing and time constant, then per joint plane the offset at the
# generalized-alpha level without the platform's rotation (v_{N-1} - v_N, with its rate term).
#: Entries of a contribution row at most (three top unknowns, two joint planes).
CONTRIBUTION = 17
#: The degrees of freedom a point's displacement along x, y and z depends on (the nonzero
#: entries of each row of :func:`.rigid_motion.rigid_map`).
_ROW_X, _ROW_Y, _ROW_Z = (0, 4, 5), (1, 3, 5), (2, 3, 4)
_ROWS = (_ROW_X, _ROW_Y, _ROW_Z)


@njit(cache=True)
def _contribute(unit, link, scheme: Scheme, row: np.ndarray) -> None:
    """The tendon's row of the contributions at its iterate now."""
    top = unit.scratch.top
    t = link.axes.shape[0]
    for c in range(t):  # the reaction along u, v[, w] (kernels.TOP_REACTION)
        row[c] = top[_REACTION_U + c]
    sm = link.stiffness
    for r in range(t):
        for c in range(t):
            row[t + r * t + c] = sm[r, c]
    base = t + t * t
    tether = unit.tether
    row[base], row[base + 1] = tether.k_top, tether.h
    row[base + 2] = tether.damping
    if tether.k_top == 0.0:
        row[base + 3] = 0.0
        return
    dt, af = scheme.dt, scheme.alpha_f
    bdt2, gdt = scheme.beta * dt * dt, scheme.gamma * dt
    w = unit.scratch.work
    if t == 2:
        offset = 0.0
        for k, sign in ((2 * tether.n - 3, 1.0), (2 * tether.n - 1, -1.0)):
            qa = (1.0 - af) * (w[5, k] + bdt2 * w[0, k]) + af * unit.q[k]
            va = (1.0 - af) * (w[6, k] + gdt * w[0, k]) + af * unit.qd[k]
            offset += sign * (qa + tether.damping * va)
        row[base + 3] = offset
        return
    for p in range(2):  # in 3-D: v (x-z plane), then w (y-z plane) of nodes N-1 and N
        offset = 0.0
        for k, sign in ((3 * tether.n - 5 + p, 1.0), (3 * tether.n - 2 + p, -1.0)):
            qa = (1.0 - af) * (w[5, k] + bdt2 * w[0, k]) + af * unit.q[k]
            va = (1.0 - af) * (w[6, k] + gdt * w[0, k]) + af * unit.qd[k]
            offset += sign * (qa + tether.damping * va)
        row[base + 3 + p] = offset


@njit(cache=True)
def _released(link, t: float, row: np.ndarray) -> None:
    """A broken tendon's row of the contributions at time ``t`` [s]: its reaction at the break
    times the share still carried (:func:`.failure.release_left`), no stiffness, no flex
    joint (:mod:`.failure`: a force-controlled release)."""
    row[:] = 0.0
    left = release_left(link.failure, t)
    for c in range(link.axes.shape[0]):
        row[c] = left * link.failure[FAILURE_REACTION + c]


@njit(cache=True)
def _iterate(unit, link, scheme: Scheme, count: int) -> float:
    """Newton iteration ``count`` of one tendon, a fresh factorisation condensed at once."""
    largest = newton_iteration(unit.tether, scheme, unit.scratch, unit.q, unit.qd, unit.qdd,
                               count)
    if unit.scratch.clock[_FRESH] == 1.0:  # factorised in this iteration
        _condense(unit, link)
        unit.scratch.clock[_FRESH] = 2.0
    return largest


@njit(cache=True)
def _share(link, delta: np.ndarray, c: int) -> float:
    """The first-order move of the tendon's top unknown ``c`` per platform correction
    ``delta`` (6,)."""
    total = 0.0
    for k in range(6):
        total += link.g[c, k] * delta[k]
    return total


@njit(cache=True)
def _correct(unit, link, delta: np.ndarray, xi1: np.ndarray, v1: np.ndarray, af: float,
             order: int, bdt2: float, work: np.ndarray) -> None:
    """The tendon's accelerations moved by its connector's share of the platform's correction
    ``delta`` of the acceleration and the interior response to it (the influence vectors), its
    reaction by its condensed stiffness, its generalized-alpha rotation to the corrected
    platform's. The second-order share: the connector's displacement B(theta, theta) r moves
    by bdt2 (2 B(theta_1, delta) - bdt2 B(delta, delta)) r with theta_1 the corrected angles,
    so its top stays on R(theta_1) r to rounding (:mod:`.rigid_motion`)."""
    t = link.axes.shape[0]
    d0 = _share(link, delta, 0)
    d1 = _share(link, delta, 1)
    d2 = _share(link, delta, 2) if t > 2 else 0.0
    if order >= SECOND_ORDER:
        rotation_second_order(xi1[3:6], delta[3:6], link.x, link.y, link.z, work[0])
        rotation_second_order(delta[3:6], delta[3:6], link.x, link.y, link.z, work[1])
        extra = np.empty(3)
        for a in range(3):
            extra[a] = 2.0 * work[0, a] - bdt2 * work[1, a]
        d0 += extra[link.axes[0]]
        d1 += extra[link.axes[1]]
        if t > 2:
            d2 += extra[link.axes[2]]
    inf = link.influence
    a_new = unit.scratch.work[0]
    if t > 2:
        for k in range(a_new.shape[0]):
            a_new[k] += inf[0, k] * d0 + inf[1, k] * d1 + inf[2, k] * d2
    else:
        for k in range(a_new.shape[0]):
            a_new[k] += inf[0, k] * d0 + inf[1, k] * d1
    sm = link.stiffness
    top = unit.scratch.top
    clock = unit.scratch.clock
    if t > 2:
        for r in range(3):
            top[_REACTION_U + r] += sm[r, 0] * d0 + sm[r, 1] * d1 + sm[r, 2] * d2
        clock[_ROLL_ALPHA] = (1.0 - af) * xi1[3] + af * top[_ROLL]
        clock[_ROLL_RATE_ALPHA] = (1.0 - af) * v1[3] + af * top[_ROLL_RATE]
    else:
        top[_REACTION_U] += sm[0, 0] * d0 + sm[0, 1] * d1
        top[_REACTION_V] += sm[1, 0] * d0 + sm[1, 1] * d1
    clock[_PITCH_ALPHA] = (1.0 - af) * xi1[4] + af * top[_PITCH]
    clock[_PITCH_RATE_ALPHA] = (1.0 - af) * v1[4] + af * top[_PITCH_RATE]


@njit(cache=True)
def _platform_system(body: Body, links, contributions: np.ndarray, forcing_row: np.ndarray,
                     xi: np.ndarray, xid: np.ndarray, xidd: np.ndarray, xi1: np.ndarray,
                     v1: np.ndarray, a_p: np.ndarray, memory: np.ndarray, scheme: Scheme,
                     res: np.ndarray, jac: np.ndarray) -> None:
    """The platform's residual ``res`` (6,) at the generalized-alpha level and its Jacobian
    ``jac`` (6, 6) with respect to its acceleration, the tendons condensed on it (their
    ``contributions``); ``memory`` (2, R): the memory states at the step's start, and (set
    here) at its end."""
    dt, am, af = scheme.dt, scheme.alpha_m, scheme.alpha_f
    bdt2, gdt = scheme.beta * dt * dt, scheme.gamma * dt
    c_m, c_c, c_k = 1.0 - am, (1.0 - af) * gdt, (1.0 - af) * bdt2
    xa, va, aa = np.empty(6), np.empty(6), np.empty(6)
    for k in range(6):
        xa[k] = (1.0 - af) * xi1[k] + af * xi[k]
        va[k] = (1.0 - af) * v1[k] + af * xid[k]
        aa[k] = (1.0 - am) * a_p[k] + am * xidd[k]
    for r in range(6):
        total = -forcing_row[r] - body.static[r]
        for c in range(6):
            total += (body.mass[r, c] * aa[c] + body.damping[r, c] * va[c]
                      + body.stiffness[r, c] * xa[c])
            jac[r, c] = (c_m * body.mass[r, c] + c_c * body.damping[r, c]
                         + c_k * body.stiffness[r, c])
        res[r] = total
    states = memory.shape[1]
    if states:  # the memory states at the step's end, exact for a velocity linear in time
        for s in range(states):
            total = 0.0
            for j in range(states):
                total += body.memory_phi[s, j] * memory[0, j]
            for k in range(6):
                total += body.memory_g0[s, k] * xid[k] + body.memory_g1[s, k] * v1[k]
            memory[1, s] = total
        for r in range(6):
            for s in range(states):
                res[r] -= body.memory_c[r, s] * ((1.0 - af) * memory[1, s] + af * memory[0, s])
                for c in range(6):
                    jac[r, c] -= c_c * body.memory_c[r, s] * body.memory_g1[s, c]
    nz = body.strip_z.shape[0]
    for j in range(nz):  # the columns' drag on the horizontal relative velocity
        x, y, z = body.strip_x[j], body.strip_y[j], body.strip_z[j]
        ux = forcing_row[6 + j] - va[0] - z * va[4] + y * va[5]
        uy = forcing_row[6 + nz + j] - va[1] + z * va[3] - x * va[5]
        b = body.strip_drag[j]
        if uy == 0.0:  # along x only (a head sea; sway, roll and yaw at rest)
            speed = abs(ux)
            dxx = c_c * 2.0 * b * speed
            dyy, dxy = c_c * b * speed, 0.0
        else:
            speed = math.hypot(ux, uy)
            dxx = c_c * b * (speed + ux * ux / speed)
            dyy = c_c * b * (speed + uy * uy / speed)
            dxy = c_c * b * ux * uy / speed
        fx, fy = b * speed * ux, b * speed * uy
        res[0] -= fx
        res[1] -= fy
        res[3] += z * fy
        res[4] -= z * fx
        res[5] -= x * fy - y * fx
        # d(-f)/d(acceleration) = c_c b (|u| I + u u^T / |u|) mapped by the strip's rows, each
        # with three entries: x (surge, pitch, yaw), y (sway, roll, yaw)
        vx = (1.0, z, -y)
        vy = (1.0, -z, x)
        for a in range(3):
            for c in range(3):
                jac[_ROW_X[a], _ROW_X[c]] += dxx * vx[a] * vx[c]
                jac[_ROW_Y[a], _ROW_Y[c]] += dyy * vy[a] * vy[c]
                if dxy != 0.0:
                    jac[_ROW_X[a], _ROW_Y[c]] += dxy * vx[a] * vy[c]
                    jac[_ROW_Y[a], _ROW_X[c]] += dxy * vy[a] * vx[c]
    active = body.active
    theta = xa[3:6]
    lever = np.empty(3)
    second = np.empty(3)
    force = np.empty(3)
    for i in range(contributions.shape[0]):
        row, link = contributions[i], links[i]
        t = link.axes.shape[0]
        force[:] = 0.0
        for c in range(t):
            force[link.axes[c]] = -row[c]  # the tendon's force on the hull
        x, y, z = link.x, link.y, link.z
        # the lever arm turned with the hull: r + theta x r (+ B(theta, theta) r)
        lever[0] = x + theta[1] * z - theta[2] * y
        lever[1] = y + theta[2] * x - theta[0] * z
        lever[2] = z + theta[0] * y - theta[1] * x
        if body.order >= SECOND_ORDER:
            rotation_second_order(theta, theta, x, y, z, second)
            for a in range(3):
                lever[a] += second[a]
        res[0] -= force[0]
        res[1] -= force[1]
        res[2] -= force[2]
        res[3] -= lever[1] * force[2] - lever[2] * force[1]
        res[4] -= lever[2] * force[0] - lever[0] * force[2]
        res[5] -= lever[0] * force[1] - lever[1] * force[0]
        # the condensed stiffness S through the connector's rows g (three entries each)
        if t == 2:  # planar: on the active degrees of freedom, as the planar step summed it
            for r in active:
                for c in active:
                    jac[r, c] += (link.g[0, r] * (row[2] * link.g[0, c] + row[3] * link.g[1, c])
                                  + link.g[1, r] * (row[4] * link.g[0, c]
                                                    + row[5] * link.g[1, c]))
        else:
            for a in range(t):
                ra = _ROWS[link.axes[a]]
                for b in range(t):
                    rb = _ROWS[link.axes[b]]
                    sab = row[t + a * t + b]
                    for i in range(3):
                        scale = sab * link.g[a, ra[i]]
                        for j in range(3):
                            jac[ra[i], rb[j]] += scale * link.g[b, rb[j]]
        # the moment's lever arm turning: (r . F) I - r F^T on the rotations
        rf = x * force[0] + y * force[1] + z * force[2]
        arm = (x, y, z)
        for a in range(3):
            for b in range(3):
                jac[3 + a, 3 + b] += c_k * ((rf if a == b else 0.0) - arm[a] * force[b])
        base = t + t * t
        if row[base] != 0.0:  # each flex joint's moment d/dtheta of k_top w^2 / 2
            k_top, h, tau = row[base], row[base + 1], row[base + 2]
            for p in range(link.joints.shape[0]):
                dof, sign = int(link.joints[p, 0]), link.joints[p, 1]
                offset = row[base + 3 + p] + sign * (xa[dof] + tau * va[dof]) * h
                res[dof] += sign * k_top * h * offset
                jac[dof, dof] += (c_k + c_c * tau) * k_top * h * h


@njit(cache=True, nogil=True)
def run_coupled_steps(units, links, body: Body, scheme: Scheme, forcing: np.ndarray,
                      state: np.ndarray, memory: np.ndarray, t0: float, drives, records, totals,
                      platform: np.ndarray, iterations: np.ndarray, done: np.ndarray
                      ) -> tuple[int, int]:
    """Advance the platform and its tendons together by len(forcing) steps.

    Each step is one Newton iteration of the whole system, condensed on the platform: every
    tendon still active iterates (residual, interior correction from its kept factorisation,
    reaction corrected with it), the platform solves for its acceleration with the tendons'
    condensed top stiffness, every tendon takes its connector's share of that correction and
    the interior response (influence vectors). A tendon stays active while its own or its
    connector's correction exceeds Newton's tolerance; the step is converged when none is.
    One pass over the tendons between two solves of the platform: the correction, then the
    next iteration of the active ones. A tendon breaks (``Link.failure``, :mod:`.failure`) at
    the start of the step at or after its time, or after the step whose top tension exceeds
    its limit; from then on it is frozen and the platform feels its released force only.

    Parameters
    ----------
    units, links : typed lists of :class:`~.kernels.Unit` and :class:`Link`, one per tendon
    forcing : ndarray, shape (S, 6 + 2 Z)
        At each step's generalized-alpha time: the wave excitation and extra forces (6), the
        water's horizontal velocity along x and along y (waves and current) at the Z drag
        strips.
    state : ndarray, shape (7, 6)
        The platform's displacement, velocity, acceleration, the accelerations one and two
        steps before, (row 5, entry 0) how many of those exist (0, 1, 2) and (row 6) each
        degree of freedom's rule of extrapolation; updated in place.
    memory : ndarray, shape (2, R)
        The memory states (row 0; row 1 is work); updated in place.
    drives, records, totals : typed lists per tendon
        Get each tendon's connector drive rows (>= S, DRIVE_COLUMNS), its record rows and
        (when it has rows) its total stress at every node.
    platform : ndarray, shape (S, len(PLATFORM_COLUMNS))
    iterations, done : ndarray, shape (T,)
        Each tendon's Newton iterations and steps.

    Returns
    -------
    (code of the failing step or 0, index of the failing tendon or -1, or the tendon count
    when the platform's own solve failed)
    """
    dt, af = scheme.dt, scheme.alpha_f
    beta, gamma = scheme.beta, scheme.gamma
    bdt2, gdt = beta * dt * dt, gamma * dt
    count = len(units)
    # every array borrowed (:func:`~tlp_tether_sim._jit.borrow`; the caller keeps them alive):
    # each item taken from a typed list otherwise counts references to its 30-odd arrays
    units, links = borrow_list(units), borrow_list(links)
    drives, records, totals = borrow_list(drives), borrow_list(records), borrow_list(totals)
    body, forcing, state, platform = borrow(body), borrow(forcing), borrow(state), borrow(platform)
    memory = borrow(memory)
    xi, xid, xidd, prev, before = state[0], state[1], state[2], state[3], state[4]
    choice = state[6]
    active = body.active
    order = body.order
    xi_pred, v_pred, a_p = np.zeros(6), np.zeros(6), np.zeros(6)
    xi1, v1 = np.zeros(6), np.zeros(6)
    res, jac, delta = np.zeros(6), np.zeros((6, 6)), np.zeros(6)
    work = np.zeros((2, 3))
    counts = np.zeros(count, dtype=np.int64)
    largest = np.zeros(count)
    contributions = np.zeros((count, CONTRIBUTION))
    for s in range(forcing.shape[0]):
        t = t0 + s * dt
        # each of the platform's accelerations extrapolated by the rule that came closest on
        # the last step, as the tendons' (:func:`~.kernels.extrapolate`)
        if state[5, 0] > 1.0:
            extrapolate(xidd, prev, before, choice, a_p, 6)
        elif state[5, 0] > 0.0:
            for k in range(6):
                a_p[k] = 2.0 * xidd[k] - prev[k]
        else:
            a_p[:] = xidd
        for k in range(6):
            xi_pred[k] = xi[k] + dt * xid[k] + dt * dt * (0.5 - beta) * xidd[k]
            v_pred[k] = xid[k] + dt * (1.0 - gamma) * xidd[k]
            xi1[k] = xi_pred[k] + bdt2 * a_p[k]
            v1[k] = v_pred[k] + gdt * a_p[k]
        # every tendon's step begun under the predicted connector motion, its first iteration;
        # a tendon due to break breaks at the step's start, a broken one adds its released force
        for i in range(count):
            u, link = units[i], links[i]
            row = drives[i][s]
            _connector_drive(link.x, link.y, link.z, order, xi1, v1, a_p, row,
                             link.axes.shape[0] > 2)
            if due_at(link.failure, t, dt):
                break_now(link.failure, t, top_tension(u.tether, u.scratch, u.q, 0.0),
                          u.scratch.top[_REACTION_U:])
            if is_broken(link.failure):
                _released(link, t + (1.0 - af) * dt, contributions[i])
                counts[i], largest[i] = 0, 0.0
                continue
            begin_step(u.tether, u.sea, scheme, u.scratch, u.q, u.qd, u.qdd, t, row)
            counts[i] = 1
            largest[i] = _iterate(u, link, scheme, 1)
            if largest[i] < 0.0:
                return int(largest[i]), i
            _contribute(u, link, scheme, contributions[i])
        converged = False
        for _ in range(scheme.max_iter):
            _platform_system(body, links, contributions, forcing[s], xi, xid, xidd, xi1, v1,
                             a_p, memory, scheme, res, jac)
            for k in range(6):
                res[k] = -res[k]
            if not _solve(jac, res, active, delta):
                return NOT_CONVERGED, count
            for k in active:
                a_p[k] += delta[k]
                xi1[k] = xi_pred[k] + bdt2 * a_p[k]
                v1[k] = v_pred[k] + gdt * a_p[k]
            still = 0
            for i in range(count):  # who must iterate again: its own or its connector's move
                link = links[i]
                if is_broken(link.failure):
                    continue
                moved = 0.0
                for c in range(link.axes.shape[0]):
                    moved = max(moved, abs(_share(link, delta, c)))
                moved *= bdt2
                if not math.isfinite(moved):
                    return NOT_CONVERGED, count
                if largest[i] > scheme.tol or moved > scheme.tol:
                    still += 1
                    largest[i] = math.inf  # marks it active for the pass below
            if still == 0:
                converged = True
                break
            for i in range(count):  # the correction, and the next iteration of the active
                u, link = units[i], links[i]
                if is_broken(link.failure):
                    continue
                _correct(u, link, delta, xi1, v1, af, order, bdt2, work)
                if largest[i] == math.inf:
                    counts[i] += 1
                    largest[i] = _iterate(u, link, scheme, counts[i])
                    if largest[i] < 0.0:
                        return int(largest[i]), i
                else:
                    largest[i] = 0.0
                _contribute(u, link, scheme, contributions[i])
        if not converged:
            return NOT_CONVERGED, count
        for i in range(count):
            iterations[i] += counts[i]
        # accept: the platform, then every tendon with the last (small) correction, finished
        if state[5, 0] > 1.0:  # which rule would have come closest
            choose_rules(a_p, xidd, prev, before, choice, 6)
        for k in range(6):
            before[k] = prev[k]
            prev[k] = xidd[k]
            xi[k] = xi1[k]
            xid[k] = v1[k]
            xidd[k] = a_p[k]
        state[5, 0] = min(state[5, 0] + 1.0, 2.0)
        for j in range(memory.shape[1]):
            memory[0, j] = memory[1, j]
        platform[s, 0] = t + dt
        for k in range(6):
            platform[s, 1 + k] = xi[k]
            platform[s, 7 + k] = xid[k]
        failed, first_code = -1, 0
        for i in range(count):
            u, link = units[i], links[i]
            row = drives[i][s]
            _connector_drive(link.x, link.y, link.z, order, xi, xid, xidd, row,
                             link.axes.shape[0] > 2)
            if is_broken(link.failure):  # frozen: its released force, NaN for the rest
                frozen_record(link.failure, t + dt, records[i][s])
                if totals[i].shape[0] > 0:
                    totals[i][s, :] = math.nan
                continue
            _correct(u, link, delta, xi1, v1, af, order, bdt2, work)
            code = finish_step(u.tether, scheme, u.scratch, u.q, u.qd, u.qdd, row)
            if code < 0 and failed < 0:
                failed, first_code = i, code
            if totals[i].shape[0] > 0:
                totals[i][s, :] = u.scratch.profile[2]
            _record_step(u.tether, u.sea, u.scratch, u.q, row, t + dt, records[i][s],
                         u.envelope)
            if overloaded(link.failure, records[i][s][_TENSION_COLUMN]):  # breaks at t + dt
                break_now(link.failure, t + dt, records[i][s][_TENSION_COLUMN],
                          u.scratch.top[_REACTION_U:])
        if failed >= 0:  # the platform has moved on: the step stays, this tendon fails
            return first_code, failed
        for i in range(count):
            done[i] = s + 1
    return 0, -1


def layout_tendons(layout: Layout) -> tuple[HullTendon, ...]:
    """The layout's tendons as the hull's linear springs: at each connector, EA / L, the top
    tension, the string's lateral stiffness and, for the periods, the inertia a quasi-static
    tendon moves with its top (a rod and a string whose displacement grows linearly from the
    anchor: a third of its mass; across the axis with its added mass too)."""
    out = []
    for t in layout.tendons:
        p = t.params
        beam = Beam.from_parameters(p)  # the lumped masses of the discrete tendon
        along = beam.x[1:] / p.length
        axial = float(np.sum(beam.mass[0::2] * along**2) + np.sum(beam.axial_added * along**2))
        transverse = float(np.sum((beam.mass[1::2] + beam.added) * along**2))
        out.append(HullTendon(t.x, t.y, t.connector_height, p.axial_stiffness / p.length,
                              p.length, p.tension, tendon_lateral_stiffness(p),
                              (axial, transverse)))
    return tuple(out)



@dataclass
class PlatformModes:
    """The coupled platform's linear modes and its tendons' share of the restoring; every
    array in the order of :data:`PLATFORM_DOFS`."""

    periods: np.ndarray         # (6,) with the tendons' dynamic top stiffness [s]
    quasi_static_periods: np.ndarray  # (6,) springs and a third of each tendon's mass [s]
    massless_periods: np.ndarray  # (6,) springs, massless tendons [s]
    stiffness: np.ndarray       # (6, 6) hydrostatic + tendons (springs)
    tendon_stiffness: np.ndarray  # (6, 6) the tendons' (springs) [N/m, N, N m/rad]
    tendon_share: np.ndarray    # (6,) tendons' part of each diagonal restoring [-]
    excess_buoyancy: float      # [N]
    pretension: float           # sum of the tendons' top tensions [N]


def dynamic_stiffness(layout: Layout, omega: float,
                      dynamics: dict | None = None) -> np.ndarray:
    """The layout's tendons' restoring of the platform at ``omega`` [rad/s], (6, 6): each
    tendon's :class:`~.impedance.TendonDynamics` (its discrete model condensed on its top, inertia
    included) along its connector's vertical and both horizontal displacements with the flex
    joint's rotation in each vertical plane (pitch in x-z, minus the roll in y-z), and the
    pretension's turning moment (:func:`~.tendon_stiffness.rigid_body_stiffness`), the
    connectors where the coupled step has them (the layout's z_top). ``dynamics`` caches one
    model per distinct tendon."""
    dynamics = {} if dynamics is None else dynamics
    k = np.zeros((6, 6))
    tops: dict = {}  # the tendons of a layout mostly share one section: one condensation each
    for t in layout.tendons:
        top = tops.get(t.params)
        if top is None:
            model = dynamics.get(t.params)
            if model is None:
                model = dynamics[t.params] = TendonDynamics(t.params)
            top = tops[t.params] = model.at(omega)
        k += rigid_body_stiffness(np.array([t.x, t.y, t.connector_height]), top.axial,
                                  top.transverse, t.params.tension)
    return k


#: The tendons' tensions a linearisation of the platform takes (:func:`platform_modes`):
#: 'nominal', each tendon's ``tension`` as the layout gives it (the benchmark's: MAP's 3.833 MN
#: at the fairlead, the basis of its published stiffness), or 'static', the top tensions of
#: the coupled static equilibrium in calm water (:func:`static_tensions`), where the coupled
#: hull settles and its free decays ring.
PRETENSIONS = ("nominal", "static")


def static_tensions(hull: Hull, layout: Layout) -> np.ndarray:
    """The tendons' top tensions [N] (T,) at the coupled static equilibrium in calm water.

    The hull's unbalanced static load (its excess buoyancy and the moments of buoyancy and
    weight, less the tendons' nominal tensions and their moments) moves it by
    xi = K^-1 F (K: hydrostatics and the tendons' springs, :meth:`.Hull.stiffness`), which
    stretches each tendon by its connector's vertical displacement: T = T_0 + (EA / L) dz.
    First order in xi (the benchmark: 8 mm of rise, 2.2 % of tension; the neglected terms are
    of order dz / L ~ 5e-5 of it).
    """
    springs = layout_tendons(layout)
    moored = hull.moored_by(springs, "")
    load = np.array(hull.static_load(), dtype=float)
    for t in springs:  # the nominal tensions pull each connector down
        pull = np.array([0.0, 0.0, -t.tension])
        load[:3] += pull
        load[3:] += np.cross([t.x, t.y, t.z], pull)
    xi = np.linalg.lstsq(moored.stiffness(), load, rcond=None)[0]
    return np.array([t.tension + t.stiffness * float(rigid_map(t.x, t.y, t.z)[2] @ xi)
                     for t in springs])


def at_tensions(layout: Layout, tensions: np.ndarray) -> Layout:
    """``layout`` with tendon i's ``tension`` ``tensions[i]`` [N]."""
    return replace(layout, tendons=tuple(replace(t, params=t.params.replace(tension=float(f)))
                                         for t, f in zip(layout.tendons, tensions)))


@single_blas  # ~270 dense solves of a tendon's interior: 4.7 CPU s on busy cores, 0.08 on one
def platform_modes(hull: Hull, layout: Layout,
                   tendons: tuple[HullTendon, ...] | None = None,
                   tolerance: float = 1e-10, iterations: int = 60,
                   pretension: str = "nominal") -> PlatformModes:
    """Natural periods of ``hull`` held by ``layout``'s tendons (linear, long-wave added
    mass) and the tendons' share of the restoring; ``tendons`` are :func:`layout_tendons`
    when the caller has them already (nominal tensions only).

    ``periods``: each mode's frequency omega_j a fixed point of the hull's eigenproblem with
    the tendons' dynamic stiffness at omega_j (:func:`dynamic_stiffness`), from the
    quasi-static period (springs and a third of each tendon's mass), to ``tolerance``.
    ``pretension`` (:data:`PRETENSIONS`): the tendons' tensions the linearisation takes.
    """
    if pretension not in PRETENSIONS:
        raise ValueError(f"pretension {pretension!r}; allowed: {', '.join(PRETENSIONS)}")
    if pretension == "static":
        layout, tendons = at_tensions(layout, static_tensions(hull, layout)), None
    tendons = layout_tendons(layout) if tendons is None else tendons
    moored = hull.moored_by(tendons, f"held by the {len(tendons)} tendons of {layout.name}")
    massless = hull.moored_by(tuple(HullTendon(t.x, t.y, t.z, t.stiffness, t.length, t.tension,
                                               t.lateral) for t in tendons), "")
    k = moored.stiffness()
    springs = moored.tendon_stiffness()
    share = np.diag(springs) / np.diag(k)
    quasi = moored.modes()[0]
    mass = hull.mass_matrix() + hull.added_mass()
    hydrostatic = hull.hydrostatic_stiffness()
    cache: dict = {}
    periods = quasi.copy()
    for j in range(6):
        if math.isfinite(quasi[j]):
            periods[j] = 2.0 * math.pi / _dynamic_frequency(
                lambda w: coupled_modes(mass, hydrostatic
                                        + dynamic_stiffness(layout, w, cache))[0][j],
                2.0 * math.pi / quasi[j], tolerance, iterations,
                f"{PLATFORM_DOFS[j]} period of layout {layout.name!r}")
    return PlatformModes(periods, quasi, massless.modes()[0], k, springs, share,
                         hull.excess_buoyancy, sum(t.tension for t in tendons))


def layout_failure(hull: Hull, layout: Layout, forces: list[np.ndarray] | None = None,
                   position: np.ndarray | None = None) -> str:
    """The likely input of a coupled layout whose modes or static state were not found
    (:func:`.diagnosis.static_failure`): ``forces`` the tendons' last static top forces
    (axial, transverse) [N] and ``position`` (6,) the platform's last try, when there were."""
    tendons = layout.tendons
    return static_failure([t.name for t in tendons], [(t.x, t.y) for t in tendons],
                          [t.connector_height for t in tendons],
                          [t.params.tension for t in tendons],
                          None if forces is None else
                          [f[0] - t.params.tension for t, f in zip(tendons, forces)],
                          hull.excess_buoyancy,
                          None if position is None else (position[0], position[2], position[4]),
                          max(math.hypot(h.x, h.y) for h in hull.tendons))


def _dynamic_frequency(period: Callable[[float], float], start: float, tolerance: float,
                       iterations: int, what: str) -> float:
    """omega = 2 pi / period(omega) [rad/s] from ``start``: the fixed-point iteration while it
    converges, Brent's method once two iterates bracket the root (where the tendons' inertia
    grows fast with the frequency, as in yaw, the iteration alone oscillates)."""
    from scipy.optimize import brentq  # here: 0.18 CPU s to import, the modes' only

    def gap(w: float) -> float:
        t = period(w)
        return (2.0 * math.pi / t if math.isfinite(t) else 0.0) - w

    w, h = start, gap(start)
    for _ in range(iterations):
        nxt = w + h
        if nxt <= 0.0:
            break
        h_next = gap(nxt)
        if abs(nxt - w) <= tolerance * nxt:
            return nxt
        if h * h_next < 0.0:  # bracketed
            root = brentq(gap, min(w, nxt), max(w, nxt), xtol=tolerance * min(w, nxt),
                          rtol=4.0 * np.finfo(float).eps)
            if abs(gap(root)) <= 1e-6 * root:  # a root, not a tendon's resonance (a pole)
                return root
            break
        w, h = nxt, h_next
    raise SimulationError(f"the {what} found no fixed point with the tendons' dynamic "
                          "stiffness (a mode near a tendon's own resonance)")


@dataclass(frozen=True)
class MemoryStates:
    """A linear system driven by the platform's velocity v (6,) that adds a force to its
    equation: s' = a s + b v, F = c s (e.g. a state-space fit of the radiation memory,
    Cummins: then F = -integral K(t - tau) v(tau) d tau), integrated exactly over each step
    with the velocity linear in time (first-order hold), in the same implicit step.

    Parameters
    ----------
    a : ndarray, shape (R, R) [1/s]
    b : ndarray, shape (R, 6)
    c : ndarray, shape (6, R) [N or N m per unit state]
    """

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray

    def discretised(self, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(phi, g0, g1): s_{n+1} = phi s_n + g0 v_n + g1 v_{n+1} over a step ``dt`` [s]:
        phi = e^{a dt}, and the integrals of e^{a (dt - tau)} b times (1 - tau / dt) and
        tau / dt, from one matrix exponential of the augmented system."""
        r = self.a.shape[0]
        aug = np.zeros((r + 12, r + 12))
        aug[:r, :r] = self.a * dt
        aug[:r, r:r + 6] = self.b * dt
        aug[r:r + 6, r + 6:] = np.eye(6)  # the input's slope over the step
        e = expm(aug)
        phi, first, second = e[:r, :r], e[:r, r:r + 6], e[:r, r + 6:]
        return phi, first - second, second


def _matrix(value: np.ndarray, name: str) -> np.ndarray:
    """A finite (6, 6) float array, or ValueError naming ``name``."""
    a = np.array(value, dtype=float)
    if a.shape != (6, 6) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: need a finite (6, 6) matrix, got shape {a.shape}")
    return a


class CoupledPlatform:
    """The hull of a coupled layout, its sea and its state, packed for
    :func:`run_coupled_steps`.

    Parameters
    ----------
    hull : Hull
    layout : Layout
        Its tendons hold the hull; its base gives the sea, the current and the scheme.
    sea : WaveField, optional
        The layout's sea at x = 0 when the caller has it (default: built from the base).
    kinematics : int
        The connectors' kinematics: :data:`~.rigid_motion.SECOND_ORDER` (the default: the
        rotations' second-order terms kept) or :data:`~.rigid_motion.FIRST_ORDER`.
    memory : MemoryStates, optional
        Extra states driven by the platform's velocity (e.g. radiation memory; also
        :meth:`set_hydrodynamics`).

    Attributes
    ----------
    extra_forces : list of callables
        Each f(times (S,) [s]) -> (S, 6) [N, N m], a force on the platform at the step's
        generalized-alpha times, added to the wave excitation (a hook for, e.g., second-order
        wave loads).
    active : ndarray
        The degrees of freedom solved: surge, heave and pitch with planar tendons (nothing
        leaves the x-z plane), all six with tendons in 3-D.
    """

    def __init__(self, hull: Hull, layout: Layout, sea: WaveField | None = None,
                 kinematics: int = SECOND_ORDER, memory: MemoryStates | None = None) -> None:
        base = layout.base
        self.dt = base.time_step
        self.alpha_f = generalized_alpha_coefficients(base.rho_infinity)[1]
        if kinematics not in (FIRST_ORDER, SECOND_ORDER):
            raise ValueError(f"kinematics = {kinematics!r}; allowed: {FIRST_ORDER} (first "
                             f"order), {SECOND_ORDER} (second order in the rotations)")
        if abs(base.water_depth - hull.water_depth) > 1e-6 * hull.water_depth:
            # the hull's hydrodynamics (keel pressure, kinematics) are for its own depth
            hull = replace(hull, fluid_density=base.fluid_density, gravity=base.gravity,
                           water_depth=base.water_depth)
        self.hull = hull
        self.layout = layout
        self.kinematics = kinematics
        if sea is None:
            sea = WaveField.from_parameters(base)  # the reference point's sea: x = 0
        #: DOFs per tendon node (``tendon_model``, as each tendon's :class:`.Stepper` chooses):
        #: 2, planar tendons, nothing leaves the x-z plane and the platform moves in surge,
        #: heave and pitch; 3, tendons in 3-D and all six degrees of freedom
        self.dims = max(choose_dims(t.params, sea.direction) for t in layout.tendons)
        self.active = (np.arange(6, dtype=np.int64) if self.dims == 3
                       else np.array(PLANAR, dtype=np.int64))
        self.extra_forces: list[Callable[[np.ndarray], np.ndarray]] = []
        self._springs = layout_tendons(layout)  # the tendons as linear springs, once
        try:
            self.modes = platform_modes(hull, layout, self._springs)
        except SimulationError as err:  # a layout that cannot hold the hull: say why
            raise SimulationError(f"{err}; {layout_failure(hull, layout)}") from None
        wet = sea.amplitude > 0.0  # a calm sea has components of zero frequency and height
        self.omega, self.phase = sea.omega[wet], sea.phase[wet]
        #: the wave components' headings (P,) [rad]
        self.heading = heading = np.asarray(getattr(sea, "direction",
                                                    np.zeros(sea.omega.size)))[wet]
        self._amplitude = amplitude = sea.amplitude[wet]
        # radiation damping at each degree of freedom's own natural frequency (the
        # quasi-static periods: the Haskind values there and at the dynamic ones differ
        # little, and the planar records stay those of the three-degree-of-freedom step); a
        # degree of freedom without restoring (an infinite period, or one beyond 1e6 s: a
        # single tendon's sway, whose wavenumber underflows to 0 and the strips' kinematics to
        # NaN) takes it at 1 rad/s
        periods = self.modes.quasi_static_periods
        natural = np.where(np.isfinite(periods) & (periods < 1e6), 2.0 * math.pi / periods, 1.0)
        _, radiation = hull.excitation(natural)
        damping = np.diag([radiation[j, j, j] for j in range(6)])
        sx, sy, sz, sb = hull.drag_strips(DRAG_STRIPS)
        if self.omega.size:
            k = wavenumber(self.omega, hull.water_depth, hull.gravity)
            cb, sbeta = np.cos(heading), np.sin(heading)
            speed = (self.omega[None, :] * depth_ratio(k, sz + hull.water_depth,
                                                       hull.water_depth, kind="cosh")
                     * np.exp(-1j * k[None, :] * (sx[:, None] * cb[None, :]
                                                  + sy[:, None] * sbeta[None, :])))
            strips = np.vstack([speed * cb[None, :], speed * sbeta[None, :]]) * amplitude[None, :]
        else:
            strips = np.zeros((2 * sz.size, 0), dtype=complex)
        # per wave component: the excitation (6 rows, :meth:`set_hydrodynamics`) and the water's
        # velocity along x and y at the drag strips, for the sums of :meth:`forcing`
        self._re = np.zeros((6 + 2 * sz.size, self.omega.size))
        self._im = np.zeros_like(self._re)
        self._re[6:], self._im[6:] = strips.real, strips.imag
        along = math.radians(getattr(base, "current_heading", 0.0))
        current = current_velocities(base, sz + hull.water_depth)
        self._current = np.concatenate([current * math.cos(along), current * math.sin(along)])
        empty = np.zeros((0, 0))
        self.body = Body(hull.mass_matrix() + hull.added_mass(), damping,
                         hull.hydrostatic_stiffness(), hull.static_load(), sx, sy, sz, sb,
                         self.active, int(kinematics), empty, np.zeros((0, 6)),
                         np.zeros((0, 6)), np.zeros((6, 0)))
        #: rows :data:`STATE_ROWS` x degrees of freedom :data:`PLATFORM_DOFS`: at rest at the
        #: neutral position until :meth:`settle`
        self.state = np.zeros((len(STATE_ROWS), len(PLATFORM_DOFS)))
        self.memory = np.zeros((2, 0))
        self.set_hydrodynamics(excitation=hull.excitation(self.omega, heading)[0],
                               memory=memory)
        #: the static position of :meth:`settle` (6,) [m, rad]
        self.static_position = np.zeros(len(PLATFORM_DOFS))

    @property
    def position(self) -> np.ndarray:
        """The platform's displacement now, per :data:`PLATFORM_DOFS` (a copy) [m, rad]."""
        return self.state[STATE_ROWS.index("displacement")].copy()

    @property
    def velocity(self) -> np.ndarray:
        """The platform's velocity now, per :data:`PLATFORM_DOFS` (a copy) [m/s, rad/s]."""
        return self.state[STATE_ROWS.index("velocity")].copy()

    def set_hydrodynamics(self, *, added_mass: np.ndarray | None = None,
                          damping: np.ndarray | None = None,
                          excitation: np.ndarray | None = None,
                          memory: MemoryStates | None = None) -> None:
        """Replace the hull's strip-theory hydrodynamics in the step (each None keeps what is
        there), e.g. by a panel model's: ``added_mass`` (6, 6) [kg, kg m, kg m^2] in place of
        the long-wave one (with memory states: the infinite-frequency one), ``damping``
        (6, 6) [N s/m, ...] in place of the Haskind values, ``excitation`` (P, 6) complex per
        metre of wave amplitude at the sea's components (:attr:`omega`, :attr:`heading`, the
        phase of :meth:`.Hull.excitation`: elevation a cos(omega t) at the reference point),
        ``memory`` the states of :class:`MemoryStates` (started at rest). Call before
        :meth:`settle`, or between blocks of steps."""
        hull = self.hull
        if added_mass is not None:
            self.body = self.body._replace(mass=hull.mass_matrix() + _matrix(added_mass,
                                                                             "added_mass"))
        if damping is not None:
            self.body = self.body._replace(damping=_matrix(damping, "damping"))
        if excitation is not None:
            x = np.asarray(excitation, dtype=complex)
            if x.shape != (self.omega.size, 6) or not np.all(np.isfinite(x)):
                raise ValueError(f"excitation: shape {x.shape}, need finite ({self.omega.size},"
                                 " 6), one row per wave component")
            scaled = x.T * self._amplitude[None, :]
            self._re[:6], self._im[:6] = scaled.real, scaled.imag
        if memory is not None:
            phi, g0, g1 = memory.discretised(self.dt)
            self.body = self.body._replace(memory_phi=phi, memory_g0=g0, memory_g1=g1,
                                           memory_c=np.ascontiguousarray(memory.c, dtype=float))
            #: the memory states (row 0) and their work row
            self.memory = np.zeros((2, phi.shape[0]))

    def _strip_drag(self) -> np.ndarray:
        """The current's drag on the hull at rest, (6,) [N, N m]."""
        b = self.body
        z = b.strip_z.size
        ux, uy = self._current[:z], self._current[z:]
        speed = np.hypot(ux, uy)
        fx, fy = b.strip_drag * speed * ux, b.strip_drag * speed * uy
        return np.array([fx.sum(), fy.sum(), 0.0, -(b.strip_z * fy).sum(),
                         (b.strip_z * fx).sum(), (b.strip_x * fy - b.strip_y * fx).sum()])

    def _hull_load(self) -> np.ndarray:
        """The hull's own static load (6,) [N, N m]: the excess buoyancy and the current's
        drag on the columns at rest."""
        return self.body.static + self._strip_drag()

    def _sub(self, k: np.ndarray) -> np.ndarray:
        """The active degrees of freedom's block of ``k`` (6, 6)."""
        return k[np.ix_(self.active, self.active)]

    def static_offset(self, tops: list[np.ndarray]) -> np.ndarray:
        """The platform's static position (6,) [m, rad] in the current, to first order
        about the tendons' neutral shapes: the excess buoyancy less the pretension and the
        current's drag on the hull, against the hydrostatic and the tendons' restoring.

        ``tops`` are the tendons' neutral top deflections (x, y) [m] (their own current drag
        bends them; a tendon inclined by v(L) / L stretches by v(L) / L per metre its top
        moves down-current, so its axial stiffness couples the offset to heave and the
        rotations), plus the set-down d^2 / (2 L) of a taut tendon whose top moves by d.
        """
        load = self._hull_load()
        load[2] -= self.modes.pretension
        xi = np.zeros(6)
        xi[self.active] = np.linalg.solve(self._sub(self._static_stiffness(tops)),
                                          load[self.active])
        drop = []
        for t in self.layout.tendons:  # the connector's horizontal offset, to first order
            z = t.connector_height
            dx = xi[0] + z * xi[4] - t.y * xi[5]
            dy = xi[1] - z * xi[3] + t.x * xi[5]
            drop.append((dx ** 2 + dy ** 2) / (2.0 * t.params.length))
        xi[2] -= float(np.mean(drop))
        return xi

    def _static_stiffness(self, tops: list[np.ndarray]) -> np.ndarray:
        """The restoring (6, 6) of :meth:`static_offset`."""
        k = self.hull.hydrostatic_stiffness()
        across = self.active.size == 6  # the tendons resist along y too
        for t, h, top in zip(self.layout.tendons, self._springs, tops):
            g = rigid_map(t.x, t.y, t.connector_height)
            e = g[2] + top[0] / t.params.length * g[0]
            if across:
                e = e + top[1] / t.params.length * g[1]
            k += h.stiffness * np.outer(e, e) + h.pendulum * np.outer(g[0], g[0])
            if across:
                k += h.pendulum * np.outer(g[1], g[1])
            k[3:, 3:] += pretension_moment_stiffness(np.array([t.x, t.y, t.connector_height]),
                                                     np.array([0.0, 0.0, -h.tension]))
        return k

    @single_blas
    def settle(self, steppers, tolerance: float = 1.0, iterations: int = 10) -> None:
        """The coupled static equilibrium in the current: the platform at rest where the
        hull's loads balance the tendons' static forces, each tendon in its static shape
        under its connector (:meth:`.Stepper.relax`), by Newton on the platform's position
        with the first-order stiffness of :meth:`static_offset`.

        ``tolerance`` [N] bounds the force left on the platform (moment: per metre of lever).
        """
        tops = [np.array([s.neutral_top[1], s.unit.tether.top_w0]) for s in steppers]
        xi = self.static_offset(tops)
        load = self._hull_load()
        k = self._sub(self._static_stiffness(tops))
        hydrostatic = self._sub(self.hull.hydrostatic_stiffness())
        active = self.active
        limit = tolerance * np.array([1.0, 1.0, 1.0, 100.0, 100.0, 100.0])[active]
        second = np.empty(3)
        forces = None  # no static shape yet
        left = np.full(6, np.nan)

        def failed(cause: str) -> SimulationError:
            return SimulationError(f"the coupled platform found no static equilibrium ({cause});"
                                   f" {layout_failure(self.hull, self.layout, forces, xi)}")

        for _ in range(iterations):
            try:
                placed = self._place(steppers, xi)
            except SimulationError as err:  # a tendon with no static shape under its top
                raise failed(str(err)) from None
            forces = placed
            left = np.zeros(6)
            left[active] = load[active] - hydrostatic @ xi[active]
            for t, s, reaction in zip(self.layout.tendons, steppers, forces):
                force = np.zeros(3)
                for c, axis in enumerate(self._top_axes):
                    force[axis] = -reaction[c]
                x, y, z = t.x, t.y, t.connector_height
                lever = np.array([x + xi[4] * z - xi[5] * y, y + xi[5] * x - xi[3] * z,
                                  z + xi[3] * y - xi[4] * x])
                if self.kinematics >= SECOND_ORDER:
                    rotation_second_order(xi[3:6], xi[3:6], x, y, z, second)
                    lever += second
                left[:3] += force
                left[3:] += np.cross(lever, force)
                tether = s.unit.tether  # the flex joint's moment, as in the coupled step
                n, h, d = tether.n, tether.h, self.dims
                for p, (dof, sign) in enumerate(self._joints):  # v, then w, of nodes N-1, N
                    left[dof] -= sign * tether.k_top * h * (
                        s.q[d * n - 2 * d + 1 + p] - s.q[d * n - d + 1 + p]
                        + sign * xi[dof] * h)
            if np.all(np.abs(left[active]) <= limit):
                self.static_position = xi.copy()
                return
            xi = xi.copy()
            xi[active] = xi[active] + np.linalg.solve(k, left[active])
        raise failed(f"{iterations} iterations, force left "
                     + ", ".join(f"{v:.4g}" for v in left[active])
                     + f" N or N m in {', '.join(PLATFORM_DOFS[j] for j in active)}")

    def displace(self, steppers, offset: np.ndarray) -> None:
        """Start from the static position moved by ``offset`` (6,) [m, rad] at rest, each
        tendon in its static shape under its moved connector (a free-decay test)."""
        offset = np.asarray(offset, dtype=float)
        idle = [PLATFORM_DOFS[j] for j in range(6)
                if offset[j] != 0.0 and j not in self.active]
        if idle:
            raise ValueError(f"displace: {', '.join(idle)} need tendons in 3-D (these are "
                             "planar: the platform moves in surge, heave and pitch only)")
        self._place(steppers, self.static_position + offset)

    def _place(self, steppers, position: np.ndarray) -> list[np.ndarray]:
        """The platform at rest at ``position`` (6,), every tendon in its static shape under
        its connector there; their static forces on the connectors (axial, transverse) [N]."""
        self.state[:] = 0.0
        self.state[0] = position
        self.memory[:] = 0.0
        out = []
        for t, s, row in zip(self.layout.tendons, steppers, self.drive_rows()):
            s.reset(motion=row)
            try:
                out.append(s.relax())
            except SimulationError as err:
                raise SimulationError(f"tendon {t.name}: {err}") from None
        return out

    def forcing(self, t0: float, steps: int) -> np.ndarray:
        """The excitation (and extra forces) and the strips' water velocity along x and y at
        the generalized-alpha times of the next ``steps`` steps from ``t0`` [s], shape
        (steps, 6 + 2 Z)."""
        dt = self.dt
        times = t0 + dt * (np.arange(steps) + 1.0 - self.alpha_f)
        sums = np.zeros((steps, self._re.shape[0], 3))
        if self._re.shape[1]:
            _response_sums(np.ascontiguousarray(times), self.omega, self.phase, self._re,
                           self._im, sums)
        out = sums[:, :, 0].copy()
        ramp = self.layout.base.ramp_time
        if ramp > 0.0:
            out *= ramp_rates(np.minimum(times, ramp), ramp)[0][:, None]
        out[:, 6:] += self._current[None, :]
        for force in self.extra_forces:
            out[:, :6] += np.asarray(force(times), dtype=float).reshape(steps, 6)
        return out

    def drive_rows(self) -> np.ndarray:
        """Each connector's drive row (T, DRIVE_COLUMNS) at the platform's present state."""
        xi, xid, xidd = self.state[0], self.state[1], self.state[2]
        out = np.zeros((len(self.layout.tendons), DRIVE_COLUMNS))
        for row, t in zip(out, self.layout.tendons):
            _connector_drive(float(t.x), float(t.y), float(t.connector_height),
                             int(self.kinematics), xi, xid, xidd, row, self.dims == 3)
        return out

    @property
    def _top_axes(self) -> tuple[int, ...]:
        """The platform translation each tendon top unknown moves along."""
        return SPATIAL_TOP_AXES if self.dims == 3 else PLANAR_TOP_AXES

    @property
    def _joints(self) -> tuple[tuple[int, float], ...]:
        """Each top flex joint's rotation and sign."""
        return SPATIAL_JOINTS if self.dims == 3 else PLANAR_JOINTS

    def links(self, steppers) -> list[Link]:
        """One :class:`Link` per tendon, its condensed stiffness to be computed on its first
        factorisation (every tendon starts without a kept matrix)."""
        out = []
        axes = np.array(self._top_axes, dtype=np.int64)
        joints = np.array(self._joints, dtype=float)
        for t, s in zip(self.layout.tendons, steppers):
            if s.dims != self.dims:
                raise ValueError(f"tendon {t.name}: {s.dims} DOFs a node, the coupled platform "
                                 f"was built for {self.dims} (tendon_model)")
            n = self.dims * s.params.nodes
            x, y, z = float(t.x), float(t.y), float(t.connector_height)
            out.append(Link(x, y, z, axes, np.ascontiguousarray(rigid_map(x, y, z)[axes]),
                            joints, np.zeros((axes.size, n)), np.zeros((axes.size, axes.size)),
                            intact_row()))
        return out


__all__ = ["CoupledPlatform", "MemoryStates", "PlatformModes", "PlatformRecords",
           "dynamic_stiffness", "platform_modes", "static_tensions", "at_tensions",
           "PRETENSIONS", "run_coupled_steps", "PLATFORM_COLUMNS",
           "PLATFORM_DOFS", "PLATFORM_UNITS", "STATE_ROWS", "layout_tendons",
           "tendon_lateral_stiffness"]
