"""``simulator`` node: integrates the tether model in wall-clock-paced steps.

Publishes (relative names, so namespaces and remaps work): ``tip_displacement``
(geometry_msgs/Vector3Stamped, z = u(L), x = v(L) in frame ``tether_anchor``),
``stress/total``, ``stress/bending``, ``stress/axial``, ``tension``, ``wave_elevation``,
``utilisation``, ``fatigue/damage_rate`` (std_msgs/Float64) and their stamped companion
``values`` (sensor_msgs/JointState: each step's values under the step's sim time, and every
tension command taken at the sim time it applies from), ``tether_shape`` (nav_msgs/Path),
``top_force`` (geometry_msgs/Vector3Stamped, force on the platform [N]), and ``/clock`` (when
``publish_clock``) and ``/diagnostics``. Subscribes ``tension_command`` (std_msgs/Float64 [N];
refused in ``top_boundary: motion``, where the top tension is a result) and, with
``motion_source: topic``, ``platform_motion`` (geometry_msgs/PoseStamped: surge, sway, heave
and the tilt of the connector's axis; sway and roll on a tendon built in 3-D at start-up,
``motion_out_of_plane``). Services ``reset``
(std_srvs/Trigger) and ``pause`` (std_srvs/SetBool). The names are those of
:mod:`tlp_tether_sim.interface`.

Lock-step (``sync``): no wall-clock pacing. Once ``sync_subscribers`` nodes listen to
``tip_displacement`` and a node publishes ``tension_command``, the simulator publishes the state
at t = 0 (and /clock); then every ``tension_command`` releases exactly one ``control_period``
(the command applied over it, or refused and the last good one kept), at whose end the state
is published once. The controller answers each new state once, so the run is the same whatever
the machine's load; ``end_time`` ends it.

Safety (what any node on the graph can and cannot do): a command outside [tension_min,
tension_max] or not finite is refused; the limits are read-only unless ``allow_live_limits``
was set at start-up; the applied tension follows commands through
:class:`~tlp_tether_sim.control.guard.TensionGuard` (slew limit, stress and unloading guard).
A solution that leaves the physics (strain, buckling, energy, non-finite) stops the run before
anything is published, with ERROR on ``/diagnostics``, until ``reset``. Stepping is paced by
:class:`~tlp_tether_sim.pacing.Pacer`: bounded work per callback, backlog dropped and counted.
"""

from __future__ import annotations

import math
import sys
import time
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped, Vector3Stamped
from nav_msgs.msg import Path
from rcl_interfaces.msg import SetParametersResult
from rclpy.exceptions import ParameterException
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile
from rclpy.qos_overriding_options import QoSOverridingOptions
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64

from ..analysis.design import UNLOADING_BASIS, fatigue_counter
from ..analysis.fatigue import DamageRate
from ..control.guard import TensionGuard
from ..control.motion_guard import MotionGuard
from ..model import ParameterError, SimulationError, Stepper, TetherParameters
from ..model.timestep import resolve_time_step
from ..model.current import current_velocities
from ..model.parameters import SPECS
from ..model.motion import MotionLimiter, SampledMotion, connector_pose, heave_speed_limit
from ..model.presets import load_preset
from .. import interface as ifc
from .messages import StampedValues, damage_values, shape_path
from .paced import RATE_PARAMETERS, PacedNode
from .ros_parameters import declare_specs, locked, refuse_unknown_overrides
from .spin import spin_node
from .ros_time import to_msg

LIMITS = ("tension_min", "tension_max")
#: A platform_motion stamp further than this from the node's clock is refused [s] (a clock
#: that far off is not the platform's; samples are used two sample intervals late).
MOTION_STAMP_WINDOW = 2.0
class Simulator(PacedNode):
    """The tether simulator node (see the module docstring for its interface)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("simulator", **kwargs)
        preset = self.declare_setting("preset")
        self.allow_live_limits = self.declare_setting("allow_live_limits")
        out_of_plane = self.declare_setting("motion_out_of_plane")
        defaults = load_preset(preset).to_dict()
        values = declare_specs(self, [s.name for s in SPECS], defaults,
                               writable=LIMITS if self.allow_live_limits else ())
        self.params = TetherParameters(**values)  # refuses bad values with the reason
        self.top = self.params.top
        if out_of_plane:  # the tendon's dimension is fixed when it is built, not by a message
            self.params = spatial_for_poses(self.params)
        resolve_time_step(self.params, explicit=True)  # a harmonic platform motion it resolves

        self.declare_settings()
        self.sync = self.setting("sync")
        self._frame = self.frame_setting()
        refuse_unknown_overrides(self)

        self.announce_compiling()
        self.stepper = Stepper(self.params)
        motion = self.top.prescribed
        # in 'motion' the top tension is a result: no command to guard
        self.guard = None if motion else TensionGuard(self.params)
        self.command = self.params.tension  # last good command [N]
        self.sampled = SampledMotion() if self.top.sampled else None
        self.limiter = MotionLimiter(self.get_parameter("motion_speed_limit").value,
                                     self.get_parameter("motion_pitch_rate_limit").value,
                                     heave_speed_limit(self.params))
        self.limiter.reset(self.stepper.drive)
        # platform_motion from any node: its positions through the tendon's own guard
        self.motion_guard = MotionGuard(self.params) if self.sampled is not None else None
        if self.motion_guard is not None:
            self.motion_guard.reset(self.stepper.drive)
        self._motion_received = time.monotonic()  # steady time of the last sample (or start)
        self._start_checks()

        # one profile per entity: rclpy writes the QoS overrides into the profile it is given
        qos = lambda: QoSProfile(depth=10)  # noqa: E731
        over = QoSOverridingOptions.with_default_policies()

        def pub(msg_type, name):
            return self.publisher(msg_type, name, qos(), qos_overriding_options=over)

        self.pub_tip = pub(Vector3Stamped, ifc.TIP_DISPLACEMENT)
        self.pub_total = pub(Float64, ifc.STRESS_TOTAL)
        self.pub_bending = pub(Float64, ifc.STRESS_BENDING)
        self.pub_axial = pub(Float64, ifc.STRESS_AXIAL)
        self.pub_tension = pub(Float64, ifc.TENSION)
        self.pub_wave = pub(Float64, ifc.WAVE_ELEVATION)
        self.pub_utilisation = pub(Float64, ifc.UTILISATION)
        self.pub_damage_rate = pub(Float64, ifc.DAMAGE_RATE)
        self.pub_shape = pub(Path, ifc.TETHER_SHAPE)
        self.pub_top_force = pub(Vector3Stamped, ifc.TOP_FORCE)
        # the outgoing messages, built once and refilled (see _publish)
        self.stamped = StampedValues(pub(JointState, ifc.VALUES), {
            ifc.STRESS_TOTAL: self.pub_total, ifc.STRESS_BENDING: self.pub_bending,
            ifc.STRESS_AXIAL: self.pub_axial, ifc.TENSION: self.pub_tension,
            ifc.WAVE_ELEVATION: self.pub_wave, ifc.UTILISATION: self.pub_utilisation,
            ifc.DAMAGE_RATE: self.pub_damage_rate})
        self._shape_msg: Path | None = None
        self._msg_tip, self._msg_force = Vector3Stamped(), Vector3Stamped()
        self._msg_value = Float64()
        self._msg_tip.header.frame_id = self._frame
        self._msg_force.header = self._msg_tip.header
        self.pub_diag = self.publisher(DiagnosticArray, ifc.DIAGNOSTICS)
        self.pub_clock = (self.publisher(ClockMsg, ifc.CLOCK)
                          if self.setting("publish_clock") or self.sync else None)
        self._command_topic = self.resolve_topic_name(ifc.TENSION_COMMAND)
        self.create_subscription(Float64, ifc.TENSION_COMMAND, self._on_command, qos(),
                                 qos_overriding_options=over)
        # always there (one interface); samples count only with motion_source 'topic'
        self.create_subscription(PoseStamped, ifc.PLATFORM_MOTION, self._on_motion,
                                 QoSProfile(depth=100), qos_overriding_options=over)
        self.refused_motion_samples = 0
        self._motion_refusal = ""  # why the last platform_motion sample was refused
        self._cut = ""  # which guard cuts the command now ('', stress, unloading): said once
        self._level = DiagnosticStatus.OK  # of the last /diagnostics published
        self._pending: dict[str, Any] = {}  # model changes not yet given to the stepper
        self.add_on_set_parameters_callback(self._validate_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)

        self._period_steps = 0
        self._start_paced(self.params.time_step, paced=not self.sync)
        if self.sync:
            self._setup_sync()
        self.get_logger().info(
            f"preset '{preset}': L = {self.params.length:g} m, N = {self.params.nodes}, "
            f"dt = {self.params.time_step:g} s, Hs = {self.params.significant_wave_height:g} m, "
            f"T = {self.command:.6g} N in [{self.params.tension_min:.6g}, "
            f"{self.params.tension_max:.6g}] N, slew <= {self.params.tension_rate_limit:.3g} N/s, "
            f"utilisation trip {self.params.utilisation_trip:g}, top {self.top}"
            + (f", lock-step every {self._period_steps * self.params.time_step:g} s" if self.sync
               else f", real_time_factor = {self.rtf:g}"))

    # ---- pacing -------------------------------------------------------------------------------
    @property
    def sim_time(self) -> float:
        return self.stepper.time

    @property
    def failure(self) -> str:
        s = self.stepper
        return "" if s.status == "running" else s.message

    def _stop(self, reason: str) -> None:
        self.stepper.status = "failed"
        self.stepper.message = reason

    def _anchor(self) -> None:
        """Tie sim time to the node clock now (start, reset, resume, a new rate): the pacer's
        reference, and the map of platform_motion stamps to sim time."""
        self._clock_anchor = (self.get_clock().now().nanoseconds * 1e-9, self.stepper.time)
        super()._anchor()

    def _stamp_to_sim(self, stamp: float) -> float:
        """Sim time [s] of a node-clock time [s]: the same on sim time (use_sim_time with our
        /clock), else through the anchor and the real-time factor."""
        if self.get_parameter("use_sim_time").value:
            return stamp
        clock0, sim0 = self._clock_anchor
        return sim0 + (stamp - clock0) * (self.rtf if self.rtf > 0 else 1.0)

    def _apply_rates(self) -> None:
        super()._apply_rates()
        if self._period_steps:
            self._every = self._period_steps  # lock-step: the state once per period

    # ---- lock-step ------------------------------------------------------------------------------
    def _setup_sync(self) -> None:
        dt = self.params.time_step
        period = float(self.get_parameter("control_period").value)
        steps = int(round(period / dt))
        if steps < 1 or abs(steps * dt - period) > 1e-9 * period:
            raise ParameterError(f"parameter 'control_period' = {period!r} [s] must be a whole "
                                 f"number (>= 1) of time steps (time_step = {dt:g} s)")
        self._period_steps = steps
        self._every = steps  # the state once per period, at its end
        self._end_time = float(self.get_parameter("end_time").value)
        self._sync_started = False
        self._sync_timer = self.create_timer(0.02, self._sync_start, clock=self._steady)

    @locked
    def _sync_start(self) -> None:
        """Publish the first state once its listeners and a commander are there (reliable
        QoS delivers everything published after the match)."""
        wanted = int(self.get_parameter("sync_subscribers").value)
        if (self.pub_tip.get_subscription_count() < wanted
                or self.count_publishers(self._command_topic) < 1):
            return
        self._sync_timer.cancel()
        self._sync_started = True
        self._publish_state()

    def _publish_state(self) -> None:
        """The state now, on /clock and every output (the lock-step handshake)."""
        self.pub_clock.publish(ClockMsg(clock=to_msg(self.stepper.time)))
        self._publish()
        if self._shape_every:
            self._publish_shape()

    def _advance_period(self) -> None:
        """One control period of steps (outputs at its end), unless ended, paused or failed."""
        s = self.stepper
        if (not self._sync_started or self.paused or s.status != "running"
                or (self._end_time > 0 and s.time >= self._end_time - 1e-9)):
            return
        for _ in range(self._period_steps):
            if not self._step_once():
                return

    def _step_due(self) -> None:
        self.pacer.run(self.stepper.time, self._step_once)

    def _start_checks(self) -> None:
        """Design checks from the initial state (start and reset)."""
        p = self.params
        self.peak_utilisation = 0.0     # since start or reset
        self.min_tension_run = math.inf  # least effective tension since start or reset [N]
        self._extremes = self._no_extremes()  # since the last diagnostics
        self.fatigue = fatigue_counter(p)
        self._damage = DamageRate(self.fatigue)
        self._check_state()

    @staticmethod
    def _no_extremes() -> dict[str, float]:
        return {"utilisation": 0.0, "min_tension": math.inf, "base": 0.0, "top": 0.0,
                "moment": 0.0}

    def _check_state(self) -> None:
        """Stresses of the state now, computed once: guard inputs, design-check extremes,
        fatigue counting, and the maxima published."""
        s = self.stepper
        self._stresses = s.stresses()
        self._utilisation, self._low = s.utilisation(self._stresses)
        base, top, moment = s.flex_joints()
        w = self._extremes
        w["utilisation"] = max(w["utilisation"], self._utilisation)
        w["min_tension"] = min(w["min_tension"], self._low)
        w["base"], w["top"] = max(w["base"], abs(base)), max(w["top"], abs(top))
        w["moment"] = max(w["moment"], abs(moment))
        self.peak_utilisation = max(self.peak_utilisation, self._utilisation)
        self.min_tension_run = min(self.min_tension_run, self._low)
        self.fatigue.feed(self._stresses[2])

    def _alarming(self) -> bool:
        """The state now is an ERROR of /diagnostics: above the yield stress, or unloading."""
        p = self.params
        return self._utilisation * p.allowable_stress > p.yield_stress or self._low <= 0.0

    @property
    def damage_rate(self) -> tuple[float, int]:
        """The live fatigue damage rate [1/s] at the most loaded section, and its index."""
        return self._damage.rate, self._damage.section

    def _sample_damage(self) -> None:
        """Damage rate over the sliding window, from the closed rainflow cycles."""
        self._damage.sample(self.stepper.time, float(self.get_parameter("fatigue_window").value))
        # stamped at the sample's step; the bare value in lock-step goes out with the state
        self.stamped.publish(to_msg(self.stepper.time), {ifc.DAMAGE_RATE: self.damage_rate[0]},
                            bare=not self.sync)

    def _apply_pending(self) -> None:
        """The model changes set since the last step, in one update of the stepper."""
        if self._pending:
            changes, self._pending = self._pending, {}
            try:
                self.stepper.update(**changes)
            except ParameterError as err:  # validated when set: a stepper's own refusal
                self.get_logger().error(f"parameter change not applied: {err}")

    def _step_once(self) -> bool:
        """One guarded step, then the outputs that are due; False once the solution failed."""
        s = self.stepper
        try:
            self._apply_pending()
            if self.guard is None:  # the platform's motion drives the top
                # every source through the slew limit: a live change of a harmonic amplitude
                # would jump the connector as surely as a bad sample
                dt = self.params.time_step
                if self.sampled is not None:
                    wanted = self.sampled.drive([s.time + dt - self.sampled.delay])[0]
                else:
                    wanted = s.motion_drive([s.time + dt])[0]
                row = self.limiter.limit(wanted, dt)
                if self.motion_guard is not None:  # an outside stream: the tendon's guard
                    row = self.motion_guard.limit(row, dt, self._utilisation, self._low)
                    if self.motion_guard.guard.limited:
                        self.limiter.reset(row)  # the next ramp starts where the top is
                s.step(motion=row[1:])
            else:
                s.step(self.guard.next(self.command, self._utilisation, self._low))
        except SimulationError as err:
            self._report_failure(str(err))
            return False
        if self.pub_clock is not None:  # once per step taken: every value once, in order
            self.pub_clock.publish(ClockMsg(clock=to_msg(s.time)))
        self._check_state()
        if self._alarming() and self._level != DiagnosticStatus.ERROR:
            self._diagnostics()  # the ERROR goes out before the first value that causes it
        if s.steps % self._damage_every == 0:
            self._sample_damage()
        if s.steps % self._every == 0:
            self._publish()
            if self.sync and self._shape_every:  # lock-step: the shape with the state
                self._publish_shape()
        if not self.sync and self._shape_every and s.steps % self._shape_every == 0:
            self._publish_shape()
        return True

    def _report_failure(self, text: str) -> None:
        self.get_logger().error(f"simulation stopped: {text}; publishing stops until 'reset'")
        self._diagnostics()

    # ---- outputs ------------------------------------------------------------------------------
    def _publish(self) -> None:
        # the messages are built once and refilled: publish serialises them before it returns
        s = self.stepper
        tip, force, value = self._msg_tip, self._msg_force, self._msg_value
        stamp = tip.header.stamp = to_msg(s.time)  # the header object is shared with force
        end = s.tip
        tip.vector.x = end.transverse
        tip.vector.y = end.out_of_plane
        tip.vector.z = end.axial
        self.pub_tip.publish(tip)
        axial, bending, total = s.stress_maxima(self._stresses)
        self.stamped.publish(stamp, {
            ifc.STRESS_TOTAL: total, ifc.STRESS_BENDING: bending, ifc.STRESS_AXIAL: axial,
            ifc.TENSION: s.tension, ifc.WAVE_ELEVATION: s.wave_elevation,
            ifc.UTILISATION: self._utilisation})
        if self.sync:
            value.data = float(self.damage_rate[0])
            self.pub_damage_rate.publish(value)
        force.vector.x, force.vector.y, force.vector.z = s.platform_force_3d
        self.pub_top_force.publish(force)

    def _publish_shape(self) -> None:
        z, x, y = self.stepper.shape_3d()
        path = self._shape_msg = shape_path(self._shape_msg, z, x, self._frame,
                                            to_msg(self.stepper.time), y)
        self.pub_shape.publish(path)

    @locked
    def _diagnostics(self) -> None:
        now = time.monotonic()
        self._measure_window()
        st = DiagnosticStatus(name=f"{self.get_fully_qualified_name()}: tether simulation",
                              hardware_id=self.setting("preset"))
        s, p = self.stepper, self.params
        w, self._extremes = self._extremes, self._no_extremes()
        utilisation = w["utilisation"]
        timeout = float(self.get_parameter("motion_timeout").value)
        motion_age = (None if self.sampled is None or self.paused
                      else now - self._motion_received)
        over_yield = utilisation * p.allowable_stress > p.yield_stress
        if s.status != "running":
            st.level, st.message = DiagnosticStatus.ERROR, f"diverged: {s.message}; call reset"
        elif w["min_tension"] <= 0.0:
            st.level, st.message = DiagnosticStatus.ERROR, (
                f"tendon unloading: effective tension {w['min_tension']:.4g} N <= 0 "
                f"({UNLOADING_BASIS})")
        elif over_yield:
            st.level, st.message = DiagnosticStatus.ERROR, (
                f"stress above the yield stress: utilisation {utilisation:.3g} "
                f"(yield at {p.yield_stress / p.allowable_stress:.3g})")
        elif utilisation > 1.0:
            st.level, st.message = DiagnosticStatus.WARN, (
                f"utilisation {utilisation:.3g} > 1: stress above the allowable "
                f"{p.allowable_stress / 1e6:.4g} MPa")
        elif motion_age is not None and motion_age > 10.0 * timeout:
            st.level, st.message = DiagnosticStatus.ERROR, (
                f"no platform_motion for {motion_age:.3g} s (> 10 x motion_timeout): holding "
                "the last pose")
        elif motion_age is not None and motion_age > timeout:
            st.level, st.message = DiagnosticStatus.WARN, (
                f"no platform_motion for {motion_age:.3g} s (> motion_timeout {timeout:g} s): "
                "holding the last pose")
        elif self.paused or self.sync:  # lock-step: no wall-clock rate to keep
            st.level, st.message = DiagnosticStatus.OK, "paused" if self.paused else "running"
        else:
            st.level, st.message = self._run_status() or (DiagnosticStatus.OK, "running")
        per_step = s.iterations / s.steps if s.steps else 0.0
        values = {
            **self._run_values(),
            "steps": str(s.steps), "newton_iterations_per_step": f"{per_step:.3g}",
            "tension_n": f"{s.tension:.6g}", "tension_command_n": f"{self.command:.6g}",
            **({} if self.guard is None else {
                "rate_limited_steps": str(self.guard.counters.rate_limited),
                "stress_limited_steps": str(self.guard.counters.stress_limited),
                "unloading_limited_steps": str(self.guard.counters.unloading_limited)}),
            "utilisation": f"{utilisation:.4g}",
            "peak_utilisation": f"{self.peak_utilisation:.4g}",
            "min_effective_tension_n": f"{w['min_tension']:.6g}",
            "min_effective_tension_since_start_n": f"{self.min_tension_run:.6g}",
            "unloaded_since_start": str(self.min_tension_run <= 0.0).lower(),
            "base_rotation_deg": f"{math.degrees(w['base']):.4g}",
            "top_rotation_deg": f"{math.degrees(w['top']):.4g}",
            "base_moment_nm": f"{w['moment']:.6g}",
            **damage_values(self._damage, self.stepper.beam.x),
            "top_boundary": self.top.kind.value,
            "tendon_model": "spatial" if s.dims == 3 else "planar",
            **{f"top_force_{a}_n": f"{f:.6g}" for a, f in zip("xyz", s.platform_force_3d)},
            "status": s.status,
        }
        if self.top.prescribed:
            values["motion_source"] = self.top.source.value
        values["refused_motion_samples"] = str(self.refused_motion_samples)
        if self.top.prescribed:
            values["motion_rate_limited_steps"] = str(self.limiter.limited)
        if self.motion_guard is not None:
            counters = self.motion_guard.guard.counters
            values["motion_stress_limited_steps"] = str(counters.stress_limited)
            values["motion_unloading_limited_steps"] = str(counters.unloading_limited)
            values["last_refused_motion_sample"] = self._motion_refusal
        if self.sampled is not None:
            values["platform_motion_age_s"] = f"{motion_age or 0.0:.3g}"
        st.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg = DiagnosticArray(status=[st])
        msg.header.stamp = self.get_clock().now().to_msg()
        self.pub_diag.publish(msg)
        self._level = st.level

    # ---- inputs -------------------------------------------------------------------------------
    @locked
    def _on_command(self, msg: Float64) -> None:
        self._take_command(msg)
        if self.sync:  # each command, taken or refused, releases one control period
            self._advance_period()

    def _take_command(self, msg: Float64) -> None:
        if self._command_taken(ifc.TENSION_COMMAND, msg.data, self.params, self.command):
            self.command = float(msg.data)
            self._report_cut(self.command)
            # the command applies from the state now: its step, for bags and plots
            self.stamped.publish(to_msg(self.stepper.time), {ifc.TENSION_COMMAND: self.command},
                                bare=False)

    def _report_cut(self, command: float) -> None:
        """Say once, when a command starts to be cut, what the guard will let through: the
        stress guard stops a rise near the quasi-static tension of the utilisation trip, the
        unloading guard a fall near the tension that takes the least axial force to zero."""
        g = self.guard
        applied = g.applied
        high = applied + max(g.trip - self._utilisation, 0.0) / g.per_newton
        low = applied - max(self._low, 0.0)
        kind = "stress" if command > high else "unloading" if command < low else ""
        if kind and kind != self._cut:  # once, until a command the guard passes
            self.get_logger().warning(
                f"tension_command {command:.6g} N: the stress guard holds the tension below "
                f"about {high:.6g} N (utilisation trip {g.trip:g})" if kind == "stress" else
                f"tension_command {command:.6g} N: the unloading guard holds the tension "
                f"above about {low:.6g} N (where the least axial force reaches 0)")
        self._cut = kind

    @locked
    def _on_motion(self, msg: PoseStamped) -> None:
        """A platform_motion sample: stamp to sim time, surge, sway, heave and the tilt of the
        connector's axis from the orientation (:func:`~..model.motion.connector_pose`)."""
        if self.sampled is None:
            self.refused_motion_samples += 1
            self.get_logger().warning(
                f"platform_motion refused: the top is {self.top} (it needs motion (topic))",
                throttle_duration_sec=2.0)
            return
        p, o = msg.pose.position, msg.pose.orientation
        error, pose = connector_pose((p.x, p.y, p.z), (o.x, o.y, o.z, o.w),
                                     spatial=self.stepper.dims == 3)
        stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        now = self.get_clock().now().nanoseconds * 1e-9
        if stamp == 0.0:  # not stamped (e.g. ros2 topic pub): taken as received now
            stamp = now
        if error is None and abs(stamp - now) > MOTION_STAMP_WINDOW:
            # refused, not kept: one sample an hour ahead made every later one "not after it"
            error = (f"platform_motion stamp {stamp:.6f} s is {stamp - now:+.3g} s from the "
                     f"node's clock (allowed within {MOTION_STAMP_WINDOW:g} s)")
        if error is None:
            error = self.sampled.add(self._stamp_to_sim(stamp), pose["surge"], pose["heave"],
                                     pose["pitch"], sway=pose["sway"], roll=pose["roll"])
        if error:
            self.refused_motion_samples += 1
            self._motion_refusal = error
            self.get_logger().warning(f"{error}; refused", throttle_duration_sec=2.0)
            return
        self._motion_received = time.monotonic()

    def _restart(self) -> str:
        self._apply_pending()
        self.stepper.reset(tension=self.params.tension)  # a live change of it included
        self.command = self.stepper.tension
        if self.guard is not None:
            self.guard.reset(self.command)
        if self.sampled is not None:
            self.sampled.clear()
        self.limiter.reset(self.stepper.drive)
        if self.motion_guard is not None:
            self.motion_guard.reset(self.stepper.drive)
        self._start_checks()
        self._level = DiagnosticStatus.OK  # a new run: its first ERROR goes out at once
        if self.sync and self._sync_started:
            self._publish_state()  # the controller answers the new initial state
        return f"reset to t = 0 (seed {self.stepper.params.wave_seed})"

    # ---- parameters ---------------------------------------------------------------------------
    def _validate_parameters(self, params: list[Parameter]) -> SetParametersResult:
        """Refuse a set of changes as a whole if any value is bad or would leave the state
        inconsistent (a limit that excludes the tension now applied or commanded)."""
        if not hasattr(self, "stepper"):  # declarations at start-up: checked as a whole then
            return SetParametersResult(successful=True)
        changes = {p.name: p.value for p in params if p.name in self.params.to_dict()}
        try:
            candidate = self.params.replace(**changes)
            if "current_speed" in changes:  # a table profile reads its file: check it now
                current_velocities(candidate, self.stepper.beam.wet_height)
            if any(name.endswith(("_frequency", "_amplitude")) for name in changes):
                resolve_time_step(candidate, explicit=True)  # the step must resolve the motion
        except ParameterError as err:
            return SetParametersResult(successful=False, reason=str(err))
        if any(name in changes for name in LIMITS):
            for what, value in (("applied tension", self.stepper.tension),
                                ("tension command", self.command)):
                if not candidate.tension_min <= value <= candidate.tension_max:
                    return SetParametersResult(successful=False, reason=(
                        f"the {what} {value:.6g} N would be outside the new limits "
                        f"[{candidate.tension_min:.6g}, {candidate.tension_max:.6g}] N"))
        return SetParametersResult(successful=True)

    def _apply_parameters(self, params: list[Parameter]) -> None:
        model = {p.name: p.value for p in params if p.name in self.params.to_dict()}
        if model:
            self.params = self.params.replace(**model)
            # the tension is a command: the guard takes it there at its slew rate
            physics = {k: v for k, v in model.items() if k not in LIMITS + ("tension",)}
            # applied before the next step, once for all the changes until then: a sea
            # rebuilt per value made one request of 500 wave heights stall stepping for 57 s
            self._pending.update(physics)
            if "tension" in model:
                self.command = float(model["tension"])
            self.get_logger().info("applied " + ", ".join(f"{k} = {v}" for k, v in model.items()))
        if any(p.name in RATE_PARAMETERS for p in params):
            self._apply_rates()
            self._anchor()


def spatial_for_poses(params: TetherParameters) -> TetherParameters:
    """``params`` with the tendon in 3-D for ``motion_out_of_plane`` (poses with sway, roll
    and yaw on ``platform_motion``): ``tendon_model`` 'auto' becomes 'spatial'.

    Raises
    ------
    ParameterError
        If the top does not take ``platform_motion`` or ``tendon_model`` is 'planar'.
    """
    if not params.top.sampled:
        raise ParameterError(f"parameter 'motion_out_of_plane' = True needs top_boundary "
                             f"'motion' with motion_source 'topic' (the top is {params.top})")
    if params.tendon_model == "planar":
        raise ParameterError("parameter 'motion_out_of_plane' = True needs a tendon in 3-D: "
                             "tendon_model 'planar' cannot take sway or roll ('auto' or "
                             "'spatial')")
    return params.replace(tendon_model="spatial")


def main(args: list[str] | None = None) -> int:
    """Entry point of ``ros2 run tlp_tether_sim simulator``."""
    return spin_node(Simulator, args, name="simulator",
                     errors=(ParameterError, ParameterException, FileNotFoundError))


if __name__ == "__main__":
    sys.exit(main())
