"""Motion of the platform at the tendon's top connector (``top_boundary: motion``).

A source gives, for any times, the connector's surge x_p, heave z_p (relative to the neutral
position, REP-103: x down-wave, z up) and the platform pitch theta_p (about y, positive when the
connector's axis tips towards +x), with their rates and the accelerations of x_p and z_p, as
rows of the kernels' drive array (``DRIVE_*`` columns of :mod:`.kernels`).

* :class:`HarmonicMotion` -- a sin(omega t + phase) per degree of freedom, from the
  ``surge_*``, ``heave_*`` and ``pitch_*`` parameters.
* :class:`RaoMotion` -- the platform's response amplitude operators applied to the same wave
  components as the tendon's sea, so that platform and tendon see one sea: for each component
  of elevation a cos(omega t - phi) at the tendon, the motion a |H(omega)| cos(omega t - phi +
  eps(omega)) with the complex RAO H = |H| e^{i eps} interpolated linearly in omega (real and
  imaginary parts) and 0 outside the table.
* :class:`SampledMotion` -- timed samples (the simulator node's ``topic`` source, fed by
  ``platform_motion``: surge, sway, heave and the tilt of the connector's axis in pitch and
  roll, see :func:`connector_pose`), interpolated to the integrator's steps.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from .._jit import njit

from .kernels import (DRIVE_COLUMNS, DRIVE_HEAVE, DRIVE_HEAVE_ACCELERATION, DRIVE_HEAVE_RATE,
                      DRIVE_PITCH, DRIVE_PITCH_RATE, DRIVE_ROLL, DRIVE_ROLL_RATE, DRIVE_SURGE,
                      DRIVE_SURGE_ACCELERATION, DRIVE_SURGE_RATE, DRIVE_SWAY,
                      DRIVE_SWAY_ACCELERATION, DRIVE_SWAY_RATE, FAST, ramp_rates)
from .boundary import MotionSource
from .parameters import SPEC_BY_NAME, ParameterError, TetherParameters
from ..files import read_mapping
from ..files import table as numeric_table
from .presets import resolve_config_file
from .statics import static_axial_force

#: The platform's degrees of freedom at the connector, in the order of the RAO file.
DEGREES_OF_FREEDOM = ("surge", "heave", "pitch")
#: What a sampled pose gives the connector (:class:`SampledMotion`, :func:`connector_pose`).
SAMPLED_DEGREES_OF_FREEDOM = ("surge", "sway", "heave", "pitch", "roll")
#: The sampled degrees of freedom only a tendon in 3-D takes.
OUT_OF_PLANE_DEGREES_OF_FREEDOM = ("sway", "roll")
# drive columns (value, rate, acceleration or None) of each degree of freedom
_COLUMNS = {"surge": (DRIVE_SURGE, DRIVE_SURGE_RATE, DRIVE_SURGE_ACCELERATION),
            "sway": (DRIVE_SWAY, DRIVE_SWAY_RATE, DRIVE_SWAY_ACCELERATION),
            "heave": (DRIVE_HEAVE, DRIVE_HEAVE_RATE, DRIVE_HEAVE_ACCELERATION),
            "pitch": (DRIVE_PITCH, DRIVE_PITCH_RATE, None),
            "roll": (DRIVE_ROLL, DRIVE_ROLL_RATE, None)}
#: How far a pose's quaternion may be from unit length and still be taken (then normalised).
QUATERNION_TOLERANCE = 1e-3
#: Bounds of a sampled pose [m, m, m, rad, rad]: those of the harmonic amplitudes (beyond any
#: platform's motion, inside the small-slope model), sway as surge, roll as pitch.
POSE_BOUNDS = {dof: SPEC_BY_NAME[f"{twin}_amplitude"].high for dof, twin in (
    ("surge", "surge"), ("sway", "surge"), ("heave", "heave"), ("pitch", "pitch"),
    ("roll", "pitch"))}
#: Out-of-plane parts a planar tendon takes as zero (rounding of a quaternion) [m or rad].
IN_PLANE_TOLERANCE = 1e-9


def _fill(drive: np.ndarray, dof: str, value: np.ndarray, rate: np.ndarray,
          acceleration: np.ndarray) -> None:
    col_value, col_rate, col_acc = _COLUMNS[dof]
    drive[:, col_value] = value
    drive[:, col_rate] = rate
    if col_acc is not None:
        drive[:, col_acc] = acceleration


@dataclass(frozen=True)
class HarmonicMotion:
    """x(t) = a sin(omega t + phase) for surge [m], heave [m] and pitch [rad]."""

    amplitude: tuple[float, float, float]
    frequency: tuple[float, float, float]  # [rad/s]
    phase: tuple[float, float, float]      # [rad]

    @classmethod
    def from_parameters(cls, p: TetherParameters) -> "HarmonicMotion":
        """The ``surge_*``, ``heave_*`` and ``pitch_*`` parameters."""
        def get(what: str) -> tuple[float, float, float]:
            return tuple(float(getattr(p, f"{d}_{what}")) for d in DEGREES_OF_FREEDOM)

        return cls(get("amplitude"), get("frequency"), get("phase"))

    def continued(self, before: "HarmonicMotion", time: float,
                  phase_changed: tuple[bool, bool, bool]) -> "HarmonicMotion":
        """This motion with each new frequency taking over at ``time`` [s] where ``before``
        left off: the phase of a degree of freedom whose frequency changed (and whose phase
        parameter did not) is shifted so that omega t + phase is continuous, as a signal
        generator changes frequency. Without it a live frequency change jumps the connector by
        up to twice the amplitude in one step.
        """
        phase = list(self.phase)
        for i, (w_old, w_new) in enumerate(zip(before.frequency, self.frequency)):
            if w_new != w_old and not phase_changed[i]:
                arg = w_old * time + before.phase[i]
                phase[i] = math.remainder(arg - w_new * time, 2.0 * math.pi)
        return HarmonicMotion(self.amplitude, self.frequency, tuple(phase))

    def states(self, times: np.ndarray) -> np.ndarray:
        """(value, rate, acceleration) of surge, heave, pitch at ``times`` (S,) [s], shape
        (S, 3, 3) (step, degree of freedom, derivative)."""
        t = np.atleast_1d(np.asarray(times, dtype=float))
        out = np.zeros((t.size, 3, 3))
        for k, (a, w, ph) in enumerate(zip(self.amplitude, self.frequency, self.phase)):
            arg = w * t + ph
            out[:, k, 0] = a * np.sin(arg)
            out[:, k, 1] = a * w * np.cos(arg)
            out[:, k, 2] = -a * w * w * np.sin(arg)
        return out

    def drive(self, times: np.ndarray) -> np.ndarray:
        """Drive rows at ``times`` (S,) [s], shape (S, DRIVE_COLUMNS); the tension column 0."""
        return drive_rows(self.states(times))


@dataclass(frozen=True)
class RaoTable:
    """Response amplitude operators per degree of freedom, from a YAML file.

    File format (``config/rao_example.yaml``)::

        source: where the numbers come from
        surge: [[omega_rad_per_s, amplitude_ratio_m_per_m, phase_deg], ...]
        heave: [[...]]
        pitch: [[omega, amplitude_ratio_rad_per_m, phase_deg], ...]

    The phase is the lead of the motion over the wave elevation at the tendon; frequencies
    strictly increasing. A missing degree of freedom does not move.
    """

    omega: dict[str, np.ndarray]
    response: dict[str, np.ndarray]  # complex RAO at omega
    source: str

    @classmethod
    def load(cls, path: str | Path) -> "RaoTable":
        """Read and check a RAO file; :class:`ParameterError` names what is wrong."""
        where = f"parameter 'rao_file' = {str(path)!r}"
        data = read_mapping(path, where, "a mapping with surge/heave/pitch tables")
        unknown = sorted(map(str, set(data) - set(DEGREES_OF_FREEDOM)
                             - {"source", "platform", "notes"}))
        if unknown:
            raise ParameterError(f"{where}: unknown key(s) {', '.join(unknown)}; known: "
                                 "source, platform, notes, " + ", ".join(DEGREES_OF_FREEDOM))
        omega, response = {}, {}
        for dof in DEGREES_OF_FREEDOM:
            if dof not in data:
                continue
            table = numeric_table(data[dof], f"{where}: '{dof}' must be rows of "
                                  "[omega_rad_per_s, amplitude_ratio, phase_deg]", 3,
                                  min_rows=2)
            if not np.all(np.isfinite(table)) or np.any(table[:, :2] < 0):
                raise ParameterError(f"{where}: '{dof}' needs finite omega >= 0 and ratios >= 0")
            if np.any(np.diff(table[:, 0]) <= 0):
                raise ParameterError(f"{where}: '{dof}' frequencies must increase strictly")
            omega[dof] = table[:, 0]
            response[dof] = table[:, 1] * np.exp(1j * np.radians(table[:, 2]))
        return cls(omega, response, str(data.get("source", "")))

    @classmethod
    def from_response(cls, omega: np.ndarray, response: np.ndarray, source: str) -> "RaoTable":
        """A table of complex RAOs ``response`` (F, 3) at ``omega`` (F,) [rad/s]."""
        w = np.asarray(omega, dtype=float)
        return cls({d: w for d in DEGREES_OF_FREEDOM},
                   {d: np.asarray(response[:, i], complex)
                    for i, d in enumerate(DEGREES_OF_FREEDOM)}, source)

    def save(self, path: str | Path, header: str = "", platform: str = "",
             notes: str = "") -> None:
        """Write the table in the format :meth:`load` reads: ratios to 6 significant digits,
        phases unwrapped to 1e-4 deg."""
        doc = {"source": self.source}
        if platform:
            doc["platform"] = platform
        if notes:
            doc["notes"] = notes
        for dof in DEGREES_OF_FREEDOM:
            h = self.response[dof]
            phase = np.degrees(np.unwrap(np.angle(h)))
            doc[dof] = [[float(f"{w:.6g}"), float(f"{abs(v):.6g}"), round(float(ph), 4)]
                        for w, v, ph in zip(self.omega[dof], h, phase)]
        text = yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=99)
        lines = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines())
        Path(path).write_text(lines + text)

    def at(self, dof: str, omega: np.ndarray) -> np.ndarray:
        """Complex RAO of ``dof`` at ``omega`` (0 outside the table and for a missing DOF)."""
        if dof not in self.omega:
            return np.zeros(np.shape(omega), dtype=complex)
        w, h = self.omega[dof], self.response[dof]
        re = np.interp(omega, w, h.real, left=0.0, right=0.0)
        im = np.interp(omega, w, h.imag, left=0.0, right=0.0)
        return re + 1j * im


@dataclass(frozen=True)
class RaoMotion:
    """The platform's response to the wave components (omega, phi, a) of the tendon's sea."""

    omega: np.ndarray      # (P,) [rad/s]
    phase: np.ndarray      # (P,) [rad]
    response: np.ndarray   # (3, P) complex: a H(omega) per degree of freedom

    @classmethod
    def from_table(cls, table: RaoTable, omega: np.ndarray, phase: np.ndarray,
                   amplitude: np.ndarray) -> "RaoMotion":
        """Apply ``table`` to the components (each shape (P,))."""
        resp = np.vstack([amplitude * table.at(d, omega) for d in DEGREES_OF_FREEDOM])
        return cls(np.asarray(omega, float), np.asarray(phase, float), resp)

    def states(self, times: np.ndarray) -> np.ndarray:
        """(value, rate, acceleration) of surge, heave, pitch at ``times`` (S,) [s], shape
        (S, 3, 3).

        Compiled; on evenly spaced times the phases advance by a rotation (one cosine and
        sine per component every ``_RESYNC`` steps), so a long run costs ~1 us a step.
        """
        t = np.ascontiguousarray(np.atleast_1d(np.asarray(times, dtype=float)))
        sums = np.zeros((t.size, 3, 3))  # (step, dof, value/rate/acceleration)
        _response_sums(t, self.omega, self.phase, np.ascontiguousarray(self.response.real),
                       np.ascontiguousarray(self.response.imag), sums)
        return sums

    def drive(self, times: np.ndarray) -> np.ndarray:
        """Drive rows at ``times`` (S,) [s], shape (S, DRIVE_COLUMNS)."""
        return drive_rows(self.states(times))


_RESYNC = 1000  # steps between direct evaluations of the phases


@njit(cache=True, fastmath=FAST)  # the sums over components vectorised (reassociated)
def _response_sums(t: np.ndarray, omega: np.ndarray, phase: np.ndarray, re: np.ndarray,
                   im: np.ndarray, out: np.ndarray) -> None:
    """out[s, k] = Re sum_p R_kp e^{i theta} times (1, i omega, -omega^2), theta = omega t - phi.
    """
    count = omega.shape[0]
    c, s = np.empty(count), np.empty(count)
    rc, rs = np.empty(count), np.empty(count)
    even = t.shape[0] > 1
    dt = t[1] - t[0] if even else 0.0
    for j in range(2, t.shape[0]):
        if abs(t[j] - t[j - 1] - dt) > 1e-9 * abs(dt):
            even = False
            break
    for p in range(count):
        rc[p], rs[p] = math.cos(omega[p] * dt), math.sin(omega[p] * dt)
    for j in range(t.shape[0]):
        if j % _RESYNC == 0 or not even:
            for p in range(count):
                theta = omega[p] * t[j] - phase[p]
                c[p], s[p] = math.cos(theta), math.sin(theta)
        else:  # theta + omega dt
            for p in range(count):
                cp = c[p]
                c[p] = cp * rc[p] - s[p] * rs[p]
                s[p] = s[p] * rc[p] + cp * rs[p]
        for k in range(re.shape[0]):
            v = r = a = 0.0
            for p in range(count):
                x = re[k, p] * c[p] - im[k, p] * s[p]  # Re(R e^{i theta})
                y = re[k, p] * s[p] + im[k, p] * c[p]  # Im(R e^{i theta})
                w = omega[p]
                v += x
                r -= w * y
                a -= w * w * x
            out[j, k, 0], out[j, k, 1], out[j, k, 2] = v, r, a


def ramped(states: np.ndarray, times: np.ndarray, ramp: float) -> np.ndarray:
    """``states`` (S, 3, 3) at ``times`` (S,) [s] times the build-up factor r(t) of
    :func:`~.kernels.ramp_factor`, the rates and accelerations by the product rule
    (r x)' = r x' + r' x, (r x)'' = r x'' + 2 r' x' + r'' x; unchanged from t = ``ramp`` on."""
    t = np.asarray(times, dtype=float)
    if ramp <= 0.0 or not np.any(t < ramp):
        return states
    early = t < ramp
    r, r1, r2 = (rate[:, None] for rate in ramp_rates(t[early], ramp))
    out = states.copy()
    value, rate, acc = states[early, :, 0], states[early, :, 1], states[early, :, 2]
    out[early, :, 0] = r * value
    out[early, :, 1] = r * rate + r1 * value
    out[early, :, 2] = r * acc + 2.0 * r1 * rate + r2 * value
    return out


def drive_rows(states: np.ndarray) -> np.ndarray:
    """Drive rows (S, DRIVE_COLUMNS) of the connector from its ``states`` (S, 3, 3); the
    tension column 0 (the pitch acceleration has no column: the kernels need none)."""
    out = np.zeros((states.shape[0], DRIVE_COLUMNS))
    for k, dof in enumerate(DEGREES_OF_FREEDOM):
        _fill(out, dof, states[:, k, 0], states[:, k, 1], states[:, k, 2])
    return out


def connector_states(states: np.ndarray, x: float, z: float) -> np.ndarray:
    """The platform's ``states`` (S, 3, 3) at its reference point moved to a connector at
    (x, z) from it [m], to first order in the pitch theta: surge + z theta, heave - x theta,
    the same pitch (a rotation about y that tips +z towards +x); rates and accelerations
    likewise."""
    out = states.copy()
    out[:, 0, :] += z * states[:, 2, :]
    out[:, 1, :] -= x * states[:, 2, :]
    return out


def axis_tilt(qx: float, qy: float, qz: float, qw: float) -> tuple[float, float]:
    """(pitch, roll) [rad] of the connector's axis under the rotation of the unit quaternion
    (qx, qy, qz, qw) (REP-103: roll about x, pitch about y, yaw about z, in any order): the
    body's z axis e = R e_z tilted towards +x by atan2(e_x, e_z) (the kernels' pitch) and
    towards -y by atan2(-e_y, e_z) (their roll).

    Without yaw, the pitch is the roll-pitch-yaw pitch exactly and the roll is to first order;
    a yaw turns the tilt about z (pitch 0.1 rad under 90 deg of yaw tips the axis towards +y:
    a roll of -0.1 rad). Yaw itself does not bend the tendon (torsion is not modelled).
    """
    ex = 2.0 * (qx * qz + qw * qy)
    ey = 2.0 * (qy * qz - qw * qx)
    ez = 1.0 - 2.0 * (qx * qx + qy * qy)
    return math.atan2(ex, ez), math.atan2(-ey, ez)


def connector_pose(position: tuple[float, float, float],
                   orientation: tuple[float, float, float, float], spatial: bool
                   ) -> tuple[str | None, dict[str, float]]:
    """The connector's pose of one ``platform_motion`` sample, or why it is refused.

    Parameters
    ----------
    position : tuple of float
        (x, y, z) of the connector from its neutral position [m]: surge, sway, heave.
    orientation : tuple of float
        The platform's rotation as a quaternion (x, y, z, w), unit within
        :data:`QUATERNION_TOLERANCE` (then normalised).
    spatial : bool
        The tendon is in 3-D; a planar one refuses sway and roll (beyond
        :data:`IN_PLANE_TOLERANCE`).

    Returns
    -------
    error : str or None
        One line naming the component, its value and what is allowed; None if taken.
    pose : dict
        ``SAMPLED_DEGREES_OF_FREEDOM`` -> value [m or rad] (:func:`axis_tilt` for pitch and
        roll); empty if refused.
    """
    values = (*position, *orientation)
    if not all(math.isfinite(v) for v in values):
        return f"platform_motion pose {values!r} is not finite", {}
    norm = math.sqrt(sum(v * v for v in orientation))
    if abs(norm - 1.0) > QUATERNION_TOLERANCE:
        return (f"platform_motion orientation has length {norm:.6g}, not a unit quaternion "
                f"(within {QUATERNION_TOLERANCE:g})"), {}
    pitch, roll = axis_tilt(*(v / norm for v in orientation))
    pose = {"surge": position[0], "sway": position[1], "heave": position[2], "pitch": pitch,
            "roll": roll}
    for dof, value in pose.items():
        bound = POSE_BOUNDS[dof]
        if abs(value) > bound:
            unit = "rad" if dof in ("pitch", "roll") else "m"
            return (f"platform_motion {dof} {value:.6g} {unit} is outside [{-bound:g}, "
                    f"{bound:g}] {unit} (the small-slope model's range)"), {}
    if not spatial:
        out = {d: pose[d] for d in OUT_OF_PLANE_DEGREES_OF_FREEDOM
               if abs(pose[d]) > IN_PLANE_TOLERANCE}
        if out:
            said = ", ".join(f"{d} {v:.6g} {'m' if d == 'sway' else 'rad'}"
                             for d, v in out.items())
            return (f"platform_motion pose leaves the x-z plane ({said}) but the tendon is "
                    "planar: start the node with motion_out_of_plane true (or tendon_model "
                    "'spatial')"), {}
        for d in OUT_OF_PLANE_DEGREES_OF_FREEDOM:
            pose[d] = 0.0
    return None, pose


class SampledMotion:
    """The platform's motion from timed samples (the ``topic`` source of the simulator node).

    Samples (t, surge, heave, pitch, and in 3-D sway and roll) arrive in time order at 10 Hz to
    1 kHz; between them the motion is a cubic Hermite (Catmull-Rom) curve, so position and
    velocity are continuous and the acceleration is that of the curve. After the last sample
    the last pose is held (rates zero); before the first, the neutral pose.

    Parameters
    ----------
    keep : int
        Samples kept (older ones are dropped; the integrator only looks a few back).
    """

    def __init__(self, keep: int = 64) -> None:
        self._t: deque[float] = deque(maxlen=keep)
        self._pose: deque[tuple[float, ...]] = deque(maxlen=keep)  # SAMPLED_DEGREES_OF_FREEDOM
        self.refused = 0

    def clear(self) -> None:
        """Forget every sample (reset)."""
        self._t.clear()
        self._pose.clear()

    @property
    def delay(self) -> float:
        """Two median sample intervals [s]: evaluated that much late, a step of the integrator
        lies between two samples that have arrived (a jitter buffer), not after the newest."""
        if len(self._t) < 2:
            return 0.0
        return 2.0 * float(np.median(np.diff(np.asarray(self._t)[-16:])))

    @property
    def last_time(self) -> float | None:
        """Time of the newest sample [s], None before the first."""
        return self._t[-1] if self._t else None

    def add(self, t: float, surge: float, heave: float, pitch: float, *, sway: float = 0.0,
            roll: float = 0.0) -> str | None:
        """Take one sample (positions [m], the axis' tilts [rad], see :func:`connector_pose`);
        returns why it was refused (and counts it), or None."""
        values = (t, surge, heave, pitch, sway, roll)
        if not all(math.isfinite(v) for v in values):
            reason = f"non-finite platform motion sample {values!r}"
        elif self._t and t <= self._t[-1]:
            reason = (f"platform motion sample at t = {t:.6f} s is not after the last one "
                      f"({self._t[-1]:.6f} s)")
        else:
            self._t.append(float(t))
            self._pose.append((float(surge), float(sway), float(heave), float(pitch),
                               float(roll)))
            return None
        self.refused += 1
        return reason

    def drive(self, times: np.ndarray) -> np.ndarray:
        """Drive rows at ``times`` (S,) [s], shape (S, DRIVE_COLUMNS)."""
        t = np.atleast_1d(np.asarray(times, dtype=float))
        out = np.zeros((t.size, DRIVE_COLUMNS))
        if not self._t:
            return out
        ts = np.asarray(self._t)
        poses = np.asarray(self._pose)  # (K, 5)
        for row, tk in zip(out, t):
            values = self._at(ts, poses, tk)
            for k, dof in enumerate(SAMPLED_DEGREES_OF_FREEDOM):
                col_value, col_rate, col_acc = _COLUMNS[dof]
                row[col_value], row[col_rate] = values[0][k], values[1][k]
                if col_acc is not None:
                    row[col_acc] = values[2][k]
        return out

    @staticmethod
    def _at(ts: np.ndarray, poses: np.ndarray, t: float
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(pose, rate, acceleration) at t from the Catmull-Rom curve through the samples."""
        zero = np.zeros(poses.shape[1])
        if t >= ts[-1] or ts.size == 1:  # held (one sample: the only pose)
            return poses[-1], zero, zero
        if t <= ts[0]:
            return poses[0], zero, zero
        i = int(np.searchsorted(ts, t, side="right")) - 1  # ts[i] <= t < ts[i + 1]

        def slope(j: int) -> np.ndarray:  # tangent at sample j (one-sided at the ends)
            lo, hi = max(j - 1, 0), min(j + 1, ts.size - 1)
            return (poses[hi] - poses[lo]) / (ts[hi] - ts[lo])

        h = ts[i + 1] - ts[i]
        s = (t - ts[i]) / h
        p0, p1, m0, m1 = poses[i], poses[i + 1], slope(i) * h, slope(i + 1) * h
        h00, h10, h01, h11 = (2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2,
                              s**3 - s**2)
        d00, d10 = 6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1
        d01, d11 = -6 * s**2 + 6 * s, 3 * s**2 - 2 * s
        a00, a10, a01, a11 = 12 * s - 6, 6 * s - 4, -12 * s + 6, 6 * s - 2
        pose = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1
        rate = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / h
        acc = (a00 * p0 + a10 * m0 + a01 * p1 + a11 * m1) / h**2
        return pose, rate, acc


class MotionLimiter:
    """Slew limit of a sampled platform motion: the connector moves at most ``speed`` [m/s]
    (surge and sway; heave at most ``heave_speed``) and turns at most ``pitch_rate`` [rad/s]
    (pitch and roll), so a jump in the samples (a first pose far from
    neutral, a glitch, an adversary) becomes a ramp instead of an infinite velocity.

    ``limit(row, dt)`` takes the drive row wanted at the end of the next step and returns the
    row applied, keeping the previous one; ``limited`` counts the steps it changed.
    """

    def __init__(self, speed: float, pitch_rate: float, heave_speed: float | None = None
                 ) -> None:
        self.speed, self.pitch_rate = float(speed), float(pitch_rate)
        self.heave_speed = self.speed if heave_speed is None else min(self.speed,
                                                                      float(heave_speed))
        self.limited = 0
        self.reset()

    def reset(self, row: np.ndarray | None = None) -> None:
        """Start from the drive row ``row`` (the connector's state now), default neutral at
        rest."""
        self._last = np.zeros(DRIVE_COLUMNS) if row is None else np.array(row, dtype=float)

    def limit(self, row: np.ndarray, dt: float) -> np.ndarray:
        out = np.array(row, dtype=float)
        changed = False
        for dof, bound in (("surge", self.speed), ("sway", self.speed),
                           ("heave", self.heave_speed), ("pitch", self.pitch_rate),
                           ("roll", self.pitch_rate)):
            col_value, col_rate, col_acc = _COLUMNS[dof]
            if col_value >= out.size:  # a planar row (PLANAR_DRIVE_COLUMNS): no sway, no roll
                continue
            step = out[col_value] - self._last[col_value]
            if abs(step) > bound * dt:
                rate = math.copysign(bound, step)
                out[col_value] = self._last[col_value] + rate * dt
                out[col_rate] = rate
                if col_acc is not None:
                    out[col_acc] = (rate - self._last[col_rate]) / dt
                changed = True
        self.limited += changed
        self._last = out
        return out


#: Share of the least static tension that a heave stress wave may take away: a velocity step
#: dv at the top sends an axial wave of rho c dv down the tendon, doubled where it reflects at
#: the anchor, so a step of (T_min / A) / (rho c) / 2 would unload the base.
HEAVE_WAVE_SHARE = 0.5


def heave_speed_limit(p: TetherParameters) -> float:
    """Fastest heave of the connector [m/s] whose axial stress wave, doubled at the anchor,
    takes at most :data:`HEAVE_WAVE_SHARE` of the least static tension stress.

    (T_min / A) HEAVE_WAVE_SHARE / (2 rho c), c = sqrt(E / rho): 1.03 m/s for the paper's
    tether, where a surge may go at 5 m/s (a velocity step in surge sends a transverse wave,
    which does not unload the tendon).
    """
    # the static effective tension is piecewise linear: least at an end or at the water line
    least = float(static_axial_force(p, [0.0, p.submerged_length, p.length]).min())
    impedance = math.sqrt(p.youngs_modulus * p.density)  # rho c [Pa s/m]
    return max(least, 0.0) / p.area * HEAVE_WAVE_SHARE / (2.0 * impedance)


def motion_source(p: TetherParameters, omega: np.ndarray, phase: np.ndarray,
                  amplitude: np.ndarray) -> HarmonicMotion | RaoMotion | None:
    """The offline source of ``p``'s moving top (None for ``topic``, where the node feeds the
    samples, and for a force top)."""
    if p.top.source is MotionSource.HARMONIC:
        return HarmonicMotion.from_parameters(p)
    if p.top.source is MotionSource.RAO:
        if not p.rao_file:
            raise ParameterError("parameter 'rao_file' = '': motion_source 'rao' needs a RAO "
                                 "table (see config/rao_example.yaml)")
        return RaoMotion.from_table(RaoTable.load(resolve_config_file(p.rao_file)), omega,
                                    phase, amplitude)
    return None
