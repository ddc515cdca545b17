"""``simulator`` node: integrates the tether model in wall-clock-paced steps.

Publishes (relative names, so namespaces and remaps work): ``tip_displacement``
(geometry_msgs/Vector3Stamped, z = u(L), x = v(L) in frame ``tether_anchor``), ``stress/total``,
``stress/bending``, ``stress/axial``, ``tension``, ``wave_elevation`` (std_msgs/Float64),
``tether_shape`` (nav_msgs/Path), and ``/clock`` (when ``publish_clock``) and ``/diagnostics``.
Subscribes ``tension_command`` (std_msgs/Float64 [N]). Services ``reset`` (std_srvs/Trigger) and
``pause`` (std_srvs/SetBool).
"""

from __future__ import annotations

import math
import sys
import time
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped, Vector3Stamped
from nav_msgs.msg import Path
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile
from rclpy.qos_overriding_options import QoSOverridingOptions
from rosgraph_msgs.msg import Clock as ClockMsg
from std_msgs.msg import Float64
from std_srvs.srv import SetBool, Trigger

from ..model import ParameterError, SimulationError, Stepper, TetherParameters
from ..model.parameters import SPECS
from ..model.presets import PRESETS, load_preset
from .ros_parameters import declare_specs
from .spin import spin_node
from .ros_time import to_msg

TICK_PERIOD = 0.005  # s of wall time between pacing callbacks


def _float_range(low: float, high: float) -> list[FloatingPointRange]:
    return [FloatingPointRange(from_value=low, to_value=high, step=0.0)]


class Simulator(Node):
    """The tether simulator node (see the module docstring for its interface)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("simulator", **kwargs)
        preset = self.declare_parameter(
            "preset", "tether", ParameterDescriptor(
                description=f"Preset loaded for the defaults: {', '.join(PRESETS)}",
                read_only=True)).value
        defaults = load_preset(preset).to_dict()
        values = declare_specs(self, [s.name for s in SPECS], defaults)
        self.params = TetherParameters(**values)  # refuses bad values with the reason

        node_params = (
            ("real_time_factor", 1.0, "Sim time per wall time; 0 runs as fast as possible [-]",
             _float_range(0.0, 1.0e6), False),
            ("publish_rate", 50.0, "Rate of the tip, stress, tension and wave topics, in sim time [Hz]",
             _float_range(1.0e-3, 1.0e6), False),
            ("shape_rate", 2.0, "Rate of tether_shape in sim time, 0 to disable [Hz]",
             _float_range(0.0, 1.0e6), False),
            ("diagnostics_rate", 1.0, "Rate of /diagnostics in wall time [Hz]",
             _float_range(1.0e-2, 100.0), True),
            ("max_steps_per_tick", 2000, "Most steps taken in one pacing callback [-]", None, True),
        )
        for name, default, text, rng, ro in node_params:
            d = ParameterDescriptor(description=text, read_only=ro)
            if rng:
                d.floating_point_range = rng
            self.declare_parameter(name, default, d)
        self.declare_parameter("publish_clock", False, ParameterDescriptor(
            description="Publish /clock so other nodes can run on sim time (use_sim_time)",
            read_only=True))
        self.declare_parameter("frame_id", "tether_anchor", ParameterDescriptor(
            description="Frame of the published vectors and shape (REP-103: z up, x downwave)",
            read_only=True))
        self._frame = self.get_parameter("frame_id").value

        self.stepper = Stepper(self.params)
        self.tension_now = self.params.tension
        self.paused = False
        self.refused_commands = 0
        self.overruns = 0

        # one profile per entity: rclpy writes the QoS overrides into the profile it is given
        qos = lambda: QoSProfile(depth=10)  # noqa: E731
        over = QoSOverridingOptions.with_default_policies()
        pub = lambda t, n: self.create_publisher(t, n, qos(), qos_overriding_options=over)  # noqa: E731
        self.pub_tip = pub(Vector3Stamped, "tip_displacement")
        self.pub_total = pub(Float64, "stress/total")
        self.pub_bending = pub(Float64, "stress/bending")
        self.pub_axial = pub(Float64, "stress/axial")
        self.pub_tension = pub(Float64, "tension")
        self.pub_wave = pub(Float64, "wave_elevation")
        self.pub_shape = pub(Path, "tether_shape")
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.pub_clock = (self.create_publisher(ClockMsg, "/clock", 10)
                          if self.get_parameter("publish_clock").value else None)
        self.create_subscription(Float64, "tension_command", self._on_command, qos(),
                                 qos_overriding_options=over)
        self.create_service(Trigger, "reset", self._on_reset)
        self.create_service(SetBool, "pause", self._on_pause)

        self.add_on_set_parameters_callback(self._validate_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)

        self._apply_rates()
        self._steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._anchor()
        self._window = (time.monotonic(), self.stepper.time)
        self._achieved = 0.0
        self.create_timer(TICK_PERIOD, self._tick, clock=self._steady)
        self.create_timer(1.0 / self.get_parameter("diagnostics_rate").value, self._diagnostics,
                          clock=self._steady)
        self.get_logger().info(
            f"preset '{preset}': L = {self.params.length:g} m, N = {self.params.nodes}, "
            f"dt = {self.params.time_step:g} s, Hs = {self.params.significant_wave_height:g} m, "
            f"T = {self.tension_now:.6g} N, real_time_factor = {self.rtf:g}")

    # ---- pacing -------------------------------------------------------------------------------
    def _anchor(self) -> None:
        """Tie the current sim time to the current wall time (after start, reset, resume...)."""
        self._wall0 = time.monotonic()
        self._sim0 = self.stepper.time

    def _apply_rates(self) -> None:
        dt = self.params.time_step
        self.rtf = float(self.get_parameter("real_time_factor").value)
        self._every = max(1, int(round(1.0 / (self.get_parameter("publish_rate").value * dt))))
        rate = self.get_parameter("shape_rate").value
        self._shape_every = max(1, int(round(1.0 / (rate * dt)))) if rate > 0 else 0
        self._max_steps = int(self.get_parameter("max_steps_per_tick").value)

    def _tick(self) -> None:
        if self.paused or self.stepper.status != "running":
            return
        dt = self.params.time_step
        if self.rtf > 0.0:
            target = self._sim0 + (time.monotonic() - self._wall0) * self.rtf
            due = int(math.floor((target - self.stepper.time) / dt + 1e-9))
            if due > self._max_steps or (due - 1) * dt > 0.5 * self.rtf:
                # cannot keep up: say so, drop the backlog rather than burst to catch up
                self.overruns += 1
                due = min(due, self._max_steps)
                self._advance(due)
                self._anchor()
                return
            self._advance(due)
        else:
            deadline = time.monotonic() + 0.02
            while time.monotonic() < deadline and self.stepper.status == "running":
                self._advance(10)
        if self.pub_clock is not None:
            self.pub_clock.publish(ClockMsg(clock=to_msg(self.stepper.time)))

    def _advance(self, steps: int) -> None:
        for _ in range(steps):
            try:
                self.stepper.step(self.tension_now)
            except SimulationError as err:
                self._report_failure(str(err))
                return
            n = self.stepper.steps
            if n % self._every == 0:
                self._publish()
            if self._shape_every and n % self._shape_every == 0:
                self._publish_shape()

    def _report_failure(self, text: str) -> None:
        self.get_logger().error(f"simulation stopped: {text}; publishing stops until 'reset'")
        self._diagnostics()

    # ---- outputs ------------------------------------------------------------------------------
    def _publish(self) -> None:
        s = self.stepper
        stamp = to_msg(s.time)
        tip = Vector3Stamped()
        tip.header.stamp = stamp
        tip.header.frame_id = self._frame
        tip.vector.x = s.tip.transverse
        tip.vector.z = s.tip.axial
        self.pub_tip.publish(tip)
        axial, bending, total = s.stress_maxima()
        self.pub_total.publish(Float64(data=total))
        self.pub_bending.publish(Float64(data=bending))
        self.pub_axial.publish(Float64(data=axial))
        self.pub_tension.publish(Float64(data=s.tension))
        self.pub_wave.publish(Float64(data=s.wave_elevation))

    def _publish_shape(self) -> None:
        z, x = self.stepper.shape()
        path = Path()
        path.header.stamp = to_msg(self.stepper.time)
        path.header.frame_id = self._frame
        for zi, xi in zip(z, x):
            pose = PoseStamped()
            pose.header = path.header
            pose.pose.position.x = float(xi)
            pose.pose.position.z = float(zi)
            pose.pose.orientation.w = 1.0
            path.poses.append(pose)
        self.pub_shape.publish(path)

    def _diagnostics(self) -> None:
        now = time.monotonic()
        wall0, sim0 = self._window
        if now > wall0:
            self._achieved = (self.stepper.time - sim0) / (now - wall0)
        self._window = (now, self.stepper.time)
        st = DiagnosticStatus(name=f"{self.get_fully_qualified_name()}: tether simulation",
                              hardware_id=self.get_parameter("preset").value)
        s = self.stepper
        if s.status != "running":
            st.level, st.message = DiagnosticStatus.ERROR, f"diverged: {s.message}; call reset"
        elif self.paused:
            st.level, st.message = DiagnosticStatus.OK, "paused"
        elif self.rtf > 0 and self._achieved < 0.9 * self.rtf:
            st.level, st.message = DiagnosticStatus.WARN, (
                f"falling behind: achieved real-time factor {self._achieved:.3g} "
                f"< target {self.rtf:g}")
        else:
            st.level, st.message = DiagnosticStatus.OK, "running"
        per_step = s.iterations / s.steps if s.steps else 0.0
        values = {
            "sim_time_s": f"{s.time:.6f}", "target_real_time_factor": f"{self.rtf:g}",
            "achieved_real_time_factor": f"{self._achieved:.4g}", "overruns": str(self.overruns),
            "steps": str(s.steps), "newton_iterations_per_step": f"{per_step:.3g}",
            "tension_n": f"{s.tension:.6g}", "refused_commands": str(self.refused_commands),
            "status": s.status, "paused": str(self.paused).lower(),
        }
        st.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg = DiagnosticArray(status=[st])
        msg.header.stamp = self.get_clock().now().to_msg()
        self.pub_diag.publish(msg)

    # ---- inputs -------------------------------------------------------------------------------
    def _command_error(self, value: float) -> str | None:
        p = self.stepper.params
        if not math.isfinite(value):
            return f"tension command {value!r} is not finite"
        if not p.tension_min <= value <= p.tension_max:
            return (f"tension command {value:.6g} N is outside "
                    f"[{p.tension_min:.6g}, {p.tension_max:.6g}] N")
        return None

    def _on_command(self, msg: Float64) -> None:
        error = self._command_error(msg.data)
        if error:
            self.refused_commands += 1
            self.get_logger().warning(f"{error}; keeping {self.tension_now:.6g} N",
                                      throttle_duration_sec=2.0)
            return
        self.tension_now = float(msg.data)

    def _on_reset(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        self.stepper.reset()
        self.tension_now = self.stepper.tension
        self._anchor()
        self._window = (time.monotonic(), 0.0)
        response.success = True
        response.message = f"reset to t = 0 (seed {self.stepper.params.wave_seed})"
        self.get_logger().info(response.message)
        return response

    def _on_pause(self, request: SetBool.Request, response: SetBool.Response) -> SetBool.Response:
        self.paused = bool(request.data)
        if not self.paused:
            self._anchor()
        response.success = True
        response.message = "paused" if self.paused else "running"
        return response

    # ---- parameters ---------------------------------------------------------------------------
    def _validate_parameters(self, params: list[Parameter]) -> SetParametersResult:
        if not hasattr(self, "stepper"):  # declarations at start-up: checked as a whole then
            return SetParametersResult(successful=True)
        changes = {p.name: p.value for p in params if p.name in self.params.to_dict()}
        try:
            candidate = self.stepper.params.replace(**changes)
        except ParameterError as err:
            return SetParametersResult(successful=False, reason=str(err))
        if "tension" in changes and not (
                math.isfinite(candidate.tension)
                and candidate.tension_min <= candidate.tension <= candidate.tension_max):
            return SetParametersResult(successful=False, reason=(
                f"tension = {candidate.tension!r} N must be finite and within "
                f"[{candidate.tension_min:.6g}, {candidate.tension_max:.6g}] N"))
        return SetParametersResult(successful=True)

    def _apply_parameters(self, params: list[Parameter]) -> None:
        model = {p.name: p.value for p in params if p.name in self.params.to_dict()}
        if model:
            self.stepper.update(**model)
            self.params = self.stepper.params
            if "tension" in model:
                self.tension_now = float(model["tension"])
            self.get_logger().info("applied " + ", ".join(f"{k} = {v}" for k, v in model.items()))
        if any(p.name in ("real_time_factor", "publish_rate", "shape_rate") for p in params):
            self._apply_rates()
            self._anchor()


def main(args: list[str] | None = None) -> int:
    """Entry point of ``ros2 run tlp_tether_sim simulator``."""
    return spin_node(Simulator, args, name="simulator",
                     errors=(ParameterError, ParameterException, FileNotFoundError))


if __name__ == "__main__":
    sys.exit(main())
