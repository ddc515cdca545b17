"""``layout_simulator`` node: every tendon of a platform's layout in one node, paced to the
wall clock.

The layout file (``layout``: ``config/mit_nrel_tlp_benchmark_layout.yaml`` by default) names
the tendons, their positions and the platform: ``coupled`` (the hull moves with the sea and
the tendons' forces) or ``prescribed`` (the base's ``motion_source`` moves every top). All
tendons advance in one compiled call per tick
(:class:`~tlp_tether_sim.model.tendon_set.TendonSet`).

Publishes, relative names (:mod:`tlp_tether_sim.interface`): for every tendon, under
``tendon_<name>/``, the single simulator's ``tip_displacement``, ``stress/total``,
``stress/bending``, ``stress/axial``, ``tension``, ``utilisation``, ``wave_elevation``,
``top_force`` (at ``publish_rate``), ``fatigue/damage_rate`` (the live Miner damage rate at
its most damaged section over ``fatigue_window``, every 10 s of sim time), their stamped
companion ``values`` (sensor_msgs/JointState, as the simulator's) and ``tether_shape`` (at
``shape_rate``); the aggregate ``tendons/summary`` (diagnostic_msgs/DiagnosticArray of one
status, stamped at its step: the most loaded tendon, its utilisation, the least top tension and
which) with
``tendons/max_utilisation`` and ``tendons/min_tension`` (std_msgs/Float64, for plots) and
their stamped companion ``tendons/values``; ``platform_pose`` (geometry_msgs/PoseStamped) when
coupled (the full pose: surge, sway, heave and the roll-pitch-yaw quaternion);
``tendons/markers`` (visualization_msgs/MarkerArray: every tendon and the hull's columns in
``frame_id``, at ``marker_rate``, for RViz or Foxglove); ``/clock`` with ``publish_clock``;
``/diagnostics`` (one status per tendon, the platform's and the run's). Each tendon's vectors
and shape are in a frame at its own anchor (``<frame_id>_<name>``), which ``/tf_static``
places in ``frame_id`` when tf2_msgs is importable. A coupled layout's tendon breaks at a time
or above a tension (the layout file's ``failures`` and the start-up ``failures`` parameter,
:mod:`tlp_tether_sim.model.failure`) or when its service ``tendon_<name>/fail``
(std_srvs/Trigger) is called: from then on it publishes only its released ``tension`` (and on
``values``) and ``top_force`` (zero once released), ``/diagnostics`` has it ERROR ("broken")
with the break's time and tension, and every remaining tendon's peak top tension since the
break (and its ratio to its intact static tension); the damaged statics (the platform's static
offset and six periods without the broken tendons, each remaining tendon's damaged static
tension and its peak over it: :mod:`tlp_tether_sim.model.damaged`) follow on ``/diagnostics``
once computed, in a worker thread beside the paced steps (``damaged_statics``: computing, then
``without NAME``); ``reset`` restores it and arms the failures again. Subscribes
``tendon_<name>/tension_command`` (std_msgs/Float64 [N]): in
``top_boundary: force`` each through its own
:class:`~tlp_tether_sim.control.guard.TensionGuard` and refused outside that tendon's
[tension_min, tension_max]; in ``motion`` refused with a throttled warning (the top tension is
a result). Services ``reset`` (std_srvs/Trigger) and ``pause`` (std_srvs/SetBool).

What the layout shares (sea, current, step, build-up) is a start-up parameter of this node, as
on the single simulator, read-only: no node on the graph can change the physics of a running
layout. A diverging tendon stops the run before anything of that step is published, with ERROR
on ``/diagnostics`` naming it, until ``reset``.
"""

from __future__ import annotations

import math
import sys
from typing import Any

import numpy as np

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped, Vector3Stamped
from nav_msgs.msg import Path
from rclpy.exceptions import ParameterException
from rclpy.qos import QoSProfile
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from .. import interface as ifc
from ..analysis.design import UNLOADING_BASIS, fatigue_counter
from ..analysis.fatigue import DamageRate
from ..control.guard import TensionGuard
from ..model import ParameterError, SimulationError, TetherParameters
from ..model.coupled_platform import PLATFORM_DOFS
from ..model.damaged import DamagedInBackground
from ..model.failure import check_failures, parse_failure
from ..model.hull import Hull
from ..model.layout import PLATFORMS, SHARED, Layout
from ..model.node_parameters import node_parameters
from ..model.rigid_motion import quaternion
from ..model.slack import feed_slack, slack_counters, slack_values
from ..model.stepper import COLUMN
from ..model.tendon_set import SetRecords, TendonSet
from .markers import PlatformMarkers
from .messages import StampedValues, damage_values, shape_path
from .paced import PacedNode
from .ros_parameters import declare_specs, locked, refuse_unknown_overrides
from .ros_time import to_msg
from .spin import spin_node

#: Each tendon's scalar topics published at publish_rate and their record columns.
VALUE_COLUMNS = {ifc.STRESS_TOTAL: "max_total_stress", ifc.STRESS_BENDING: "max_bending_stress",
                 ifc.STRESS_AXIAL: "max_axial_stress", ifc.TENSION: "tension",
                 ifc.UTILISATION: "utilisation", ifc.WAVE_ELEVATION: "wave_elevation"}
DEFAULT_LAYOUT = node_parameters("layout_simulator")["layout"].default
#: Parameters of the layout's base that this node declares (start-up only): what all tendons
#: share, and the node count.
BASE_PARAMETERS = tuple(name for name in SHARED if name != "top_boundary") + ("nodes",)


class _TendonOutputs:
    """One tendon's publishers and their messages (built once, refilled)."""

    def __init__(self, node: "LayoutSimulator", name: str, frame: str) -> None:
        def pub(msg_type, topic):
            return node.publisher(msg_type, ifc.tendon_topic(name, topic), QoSProfile(depth=10))

        self.tip = pub(Vector3Stamped, ifc.TIP_DISPLACEMENT)
        self.stamped = StampedValues(pub(JointState, ifc.VALUES), {
            t: pub(Float64, t) for t in (*VALUE_COLUMNS, ifc.DAMAGE_RATE)})
        self.force = pub(Vector3Stamped, ifc.TOP_FORCE)
        self.shape = pub(Path, ifc.TETHER_SHAPE)
        self.frame = frame  # the tendon's own anchor frame (tendon_frame)
        self.msg_tip, self.msg_force = Vector3Stamped(), Vector3Stamped()
        self.msg_tip.header.frame_id = frame
        self.msg_force.header = self.msg_tip.header
        self.shape_msg: Path | None = None


def tendon_frame(frame: str, name: str) -> str:
    """The frame at a tendon's anchor, ``<frame_id>_<name>``: the same axes as ``frame_id``
    (REP-103, z up, x down-wave) at (x, y) of the layout, on the sea bed; a tendon's vectors
    and shape are in it, so RViz draws a layout as a layout (with TF, :func:`anchor_tf`)."""
    return f"{frame}_{name}"


def anchor_tf(node: "LayoutSimulator") -> Any:
    """A latched publisher of /tf_static with every tendon's anchor frame in ``frame_id``,
    when tf2_msgs is importable (a ROS 2 install has it; the PyPI wheels do not: then None,
    and the anchors are the x_m, y_m of each tendon's /diagnostics)."""
    try:
        from geometry_msgs.msg import TransformStamped
        from tf2_msgs.msg import TFMessage
    except ImportError:
        return None
    from rclpy.qos import DurabilityPolicy

    publisher = node.create_publisher(
        TFMessage, "/tf_static", QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    message = TFMessage()
    for t in node.layout.tendons:
        tf = TransformStamped()
        tf.header.stamp = node.get_clock().now().to_msg()
        tf.header.frame_id = node._frame
        tf.child_frame_id = tendon_frame(node._frame, t.name)
        tf.transform.translation.x, tf.transform.translation.y = t.x, t.y
        tf.transform.rotation.w = 1.0
        message.transforms.append(tf)
    publisher.publish(message)
    return publisher


class LayoutSimulator(PacedNode):
    """Every tendon of a layout in one node (see the module docstring for its interface)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("layout_simulator", **kwargs)
        path = self.declare_setting("layout")
        platform = self.declare_setting("platform")
        if platform not in ("",) + PLATFORMS:
            raise ParameterError(f"parameter 'platform' = {platform!r}; allowed: '' (the "
                                 f"layout file's), {', '.join(PLATFORMS)}")
        file_base = Layout.load(path, platform=platform or None).base.to_dict()
        changes = declare_specs(self, BASE_PARAMETERS, file_base, fixed=True)
        changes = {k: v for k, v in changes.items() if v != file_base[k]}
        self.declare_settings()
        self._frame = self.frame_setting()
        refuse_unknown_overrides(self)
        self.layout = Layout.load(path, changes, platform=platform or None)
        failures = self._failures(str(self.setting("failures")))
        self.announce_compiling()
        self.tendons = TendonSet(self.layout, failures=failures)
        self.top = self.tendons.top
        self.motion = self.top.prescribed
        self.failure = ""          # the divergence that stopped the run
        # the damaged statics of the tendons broken, computed beside the paced steps
        self._damaged = (DamagedInBackground(self.layout, self.tendons.coupled.kinematics)
                         if self.tendons.coupled is not None else None)
        self._new_guards()
        self._new_fatigue()

        self.outputs = [_TendonOutputs(self, n, tendon_frame(self._frame, n))
                        for n in self.layout.names]
        self.pub_tf_static = anchor_tf(self)
        for name in self.layout.names:
            self.create_subscription(
                Float64, ifc.tendon_topic(name, ifc.TENSION_COMMAND),
                lambda msg, n=name: self._on_command(n, msg), QoSProfile(depth=10))
            self.create_service(Trigger, ifc.tendon_topic(name, ifc.FAIL),
                                lambda req, resp, n=name: self._on_fail(n, req, resp))
        # a DiagnosticArray for its header: the summary's step, so a lock-step recorder takes it
        self.pub_summary = self.publisher(DiagnosticArray, ifc.TENDONS_SUMMARY)
        self.aggregate = StampedValues(self.publisher(JointState, ifc.TENDONS_VALUES), {
            t: self.publisher(Float64, t)
            for t in (ifc.TENDONS_MAX_UTILISATION, ifc.TENDONS_MIN_TENSION)})
        self.pub_pose = (self.publisher(PoseStamped, ifc.PLATFORM_POSE)
                         if self.tendons.coupled is not None else None)
        rate = float(self.setting("marker_rate"))
        self._marker_every = (max(1, int(round(1.0 / (rate * self.layout.base.time_step))))
                              if rate > 0.0 else 0)
        self.pub_markers = (self.publisher(MarkerArray, ifc.TENDONS_MARKERS)
                            if self._marker_every else None)
        self._markers = (self._new_markers() if self._marker_every else None)
        self.pub_diag = self.publisher(DiagnosticArray, ifc.DIAGNOSTICS)
        self.pub_clock = (self.publisher(ClockMsg, ifc.CLOCK) if self.setting("publish_clock")
                          else None)
        self._msg_pose = PoseStamped()
        self._msg_pose.header.frame_id = self._frame
        self.add_post_set_parameters_callback(self._apply_rate_parameters)

        self._run = self._no_extremes()  # since start or reset
        self._no_break()
        self._level = DiagnosticStatus.OK  # the worst of the last /diagnostics published
        self._start_paced(self.layout.base.time_step)
        base = self.layout.base
        self.get_logger().info(
            f"layout '{self.layout.name}': {len(self.layout.tendons)} tendons "
            f"({', '.join(self.layout.names)}), platform {self.layout.platform}, "
            f"N = {base.nodes}, dt = {base.time_step:g} s, Hs = "
            f"{base.significant_wave_height:g} m, top {self.top}, "
            f"real_time_factor = {self.rtf:g}")

    # ---- state -------------------------------------------------------------------------------
    def _failures(self, text: str) -> tuple | None:
        """The ``failures`` parameter with the layout file's (None: the file's alone)."""
        items = [t for t in (s.strip() for s in text.split(",")) if t]
        if not items:
            return None
        if not self.layout.coupled:
            raise ParameterError(f"parameter 'failures' = {text!r}: needs a coupled layout "
                                 "(platform coupled)")
        return check_failures(self.layout.failures + tuple(parse_failure(t) for t in items),
                              self.layout.names, f"parameter 'failures' = {text!r}")

    def _new_guards(self) -> None:
        """A tension guard and the last good command for every tendon (``force`` tops), and
        each tendon's utilisation and least effective tension now (the guards' inputs)."""
        self.commands = {t.name: t.params.tension for t in self.layout.tendons}
        self._state = {t.name: s.utilisation(s.stresses())
                       for t, s in zip(self.layout.tendons, self.tendons.steppers)}
        self.tension_guards = ({} if self.motion else
                               {t.name: TensionGuard(t.params) for t in self.layout.tendons})

    def _new_fatigue(self) -> None:
        """A streaming rainflow counter at every section of every tendon, and its live rate."""
        self._damage = {t.name: DamageRate(fatigue_counter(t.params))
                        for t in self.layout.tendons}
        self._slack = slack_counters(self.layout.names, self.tendons.steppers)

    def _no_extremes(self) -> dict[str, dict[str, float]]:
        """Each tendon's largest utilisation and least effective tension [N], none yet."""
        return {n: {"utilisation": 0.0, "min_tension": math.inf} for n in self.layout.names}

    def _new_window(self) -> None:
        """The wall-time window of the achieved real-time factor, and its extremes."""
        super()._new_window()
        self._worst = self._no_extremes()

    # ---- pacing ------------------------------------------------------------------------------
    @property
    def sim_time(self) -> float:
        return self.tendons.time

    def _stop(self, reason: str) -> None:
        self.failure = reason

    def _step_due(self) -> None:
        if self.motion:  # the due steps in one compiled call
            self.pacer.run_block(self.tendons.time, self._advance)
        else:  # step by step: each tendon's guard sees every step's state
            self.pacer.run(self.tendons.time, lambda: self._advance(1) == 1)

    def _advance(self, steps: int) -> int:
        """``steps`` steps of every tendon in one compiled call, then the outputs due; the
        steps taken (0 when a tendon diverged: nothing of that block is published)."""
        ts = self.tendons
        if not self.motion:  # each tendon's guarded command (the block is one step)
            for s, t in zip(ts.steppers, self.layout.tendons):
                util, low = self._state[t.name]
                s.tension = self.tension_guards[t.name].next(self.commands[t.name], util, low)
        try:
            block = ts.advance(steps, stresses=True)
        except SimulationError as err:
            self.failure = str(err)
            self.get_logger().error(f"simulation stopped: {err}; publishing stops until "
                                    "'reset'")
            self._diagnostics()
            return 0
        first = ts.steppers[0].steps - steps  # steps since start or reset before the block
        broken = ts.broken
        if broken:  # the remaining tendons' peaks since the first break
            self._since_break = min(when for when, _ in broken.values())
            self._damaged.ask(tuple(broken))
        feed_slack(self._slack, {n: r for n, r in block.tendons.items() if n not in broken})
        for name, rec in block.tendons.items():
            if self._since_break < math.inf:
                after = rec[:, COLUMN["time"]] > self._since_break
                if after.any() and name not in broken:
                    tension = rec[after, COLUMN["tension"]]
                    self._peaks[name] = max(self._peaks.get(name, 0.0), float(tension.max()))
                    self._lows[name] = min(self._lows.get(name, math.inf), float(tension.min()))
            if name in broken and np.isnan(rec[-1, COLUMN["utilisation"]]):
                if len(block.stresses[name]):  # its stresses until it broke
                    self._damage[name].counter.feed(block.stresses[name])
                continue  # frozen: no extremes, no guard state
            w, r = self._worst[name], self._run[name]
            util = float(rec[:, COLUMN["utilisation"]].max())
            low = float(rec[:, COLUMN["min_effective_tension"]].min())
            self._state[name] = (float(rec[-1, COLUMN["utilisation"]]),
                                 float(rec[-1, COLUMN["min_effective_tension"]]))
            w["utilisation"] = max(w["utilisation"], util)
            w["min_tension"] = min(w["min_tension"], low)
            r["utilisation"] = max(r["utilisation"], util)
            r["min_tension"] = min(r["min_tension"], low)
            self._damage[name].counter.feed(block.stresses[name])
        if (first + steps) // self._damage_every > first // self._damage_every:
            self._sample_damage()
        if self._level != DiagnosticStatus.ERROR and any(
                self._alarming(t.params, self._worst[t.name]) for t in self.layout.tendons):
            self._diagnostics()  # the ERROR goes out before the first value that causes it
        times = block.summary.time
        for k in range(steps):
            if self.pub_clock is not None:
                self.pub_clock.publish(ClockMsg(clock=to_msg(float(times[k]))))
            if (first + k + 1) % self._every == 0:
                self._publish(block, k)
        # the shapes are those after the block: once if a shape fell due within it
        if self._shape_every and ((first + steps) // self._shape_every
                                  > first // self._shape_every):
            self._publish_shapes(float(times[-1]))
        if self._marker_every and ((first + steps) // self._marker_every
                                   > first // self._marker_every):
            self._publish_markers(float(times[-1]))
        return steps

    # ---- outputs -----------------------------------------------------------------------------
    def _sample_damage(self) -> None:
        """Every tendon's damage rate over the sliding window, published."""
        window = float(self.get_parameter("fatigue_window").value)
        stamp = to_msg(self.tendons.time)  # the rates are of the state after the block
        for out, name in zip(self.outputs, self.layout.names):
            out.stamped.publish(stamp, {
                ifc.DAMAGE_RATE: self._damage[name].sample(self.tendons.time, window)})

    def _publish(self, block: SetRecords, k: int) -> None:
        summary = block.summary
        stamp = to_msg(float(summary.time[k]))
        for out, (name, rec) in zip(self.outputs, block.tendons.items()):
            row = rec[k]
            out.msg_tip.header.stamp = stamp  # shared with msg_force
            if math.isnan(row[COLUMN["utilisation"]]):  # broken: its released force alone
                out.stamped.publish(stamp, {ifc.TENSION: row[COLUMN["tension"]]})
                out.msg_force.vector.x = float(row[COLUMN["top_force_x"]])
                out.msg_force.vector.z = float(row[COLUMN["top_force_z"]])
                out.force.publish(out.msg_force)
                continue
            out.msg_tip.vector.x = float(row[COLUMN["tip_transverse_displacement"]])
            out.msg_tip.vector.y = float(row[COLUMN["tip_out_of_plane_displacement"]])
            out.msg_tip.vector.z = float(row[COLUMN["tip_axial_displacement"]])
            out.tip.publish(out.msg_tip)
            out.stamped.publish(stamp, {topic: row[COLUMN[column]]
                                        for topic, column in VALUE_COLUMNS.items()})
            out.msg_force.vector.x = float(row[COLUMN["top_force_x"]])
            out.msg_force.vector.y = float(row[COLUMN["top_force_y"]])
            out.msg_force.vector.z = float(row[COLUMN["top_force_z"]])
            out.force.publish(out.msg_force)
        names = self.layout.names
        status = DiagnosticStatus(name="tendons", hardware_id=self.layout.name)
        most = names[int(summary.most_loaded[k])]
        least = names[int(summary.least_tensioned[k])]
        utilisation, tension = float(summary.max_utilisation[k]), float(summary.min_tension[k])
        status.level, status.message = self._summary_level(utilisation, tension, most, least)
        status.values = [KeyValue(key="time_s", value=f"{summary.time[k]:.6f}"),
                         KeyValue(key="most_loaded", value=most),
                         KeyValue(key="max_utilisation", value=f"{utilisation:.6g}"),
                         KeyValue(key="min_tension_n", value=f"{tension:.6g}"),
                         KeyValue(key="least_tensioned", value=least)]
        summary_msg = DiagnosticArray(status=[status])
        summary_msg.header.stamp = stamp
        summary_msg.header.frame_id = self._frame
        self.pub_summary.publish(summary_msg)
        self.aggregate.publish(stamp, {ifc.TENDONS_MAX_UTILISATION: utilisation,
                                       ifc.TENDONS_MIN_TENSION: tension})
        if self.pub_pose is not None and block.platform is not None:
            p = block.platform
            surge, sway, heave = float(p.surge[k]), float(p.sway[k]), float(p.heave[k])
            roll, pitch, yaw = float(p.roll[k]), float(p.pitch[k]), float(p.yaw[k])
            pose = self._msg_pose
            pose.header.stamp = stamp
            p, o = pose.pose.position, pose.pose.orientation
            p.x, p.y, p.z = surge, sway, heave
            o.x, o.y, o.z, o.w = quaternion(roll, pitch, yaw)  # REP-103 roll-pitch-yaw
            self.pub_pose.publish(pose)

    @staticmethod
    def _alarming(p: TetherParameters, worst: dict[str, float]) -> bool:
        """A tendon's extremes are an ERROR of /diagnostics: above yield, or unloading."""
        return (worst["utilisation"] * p.allowable_stress > p.yield_stress
                or worst["min_tension"] <= 0.0)

    def _summary_level(self, utilisation: float, tension: float, most: str, least: str
               ) -> tuple[bytes, str]:
        """The summary's level and message from the most loaded and the least tensioned."""
        if tension <= 0.0:
            return DiagnosticStatus.ERROR, (f"tendon {least} unloaded: top tension "
                                            f"{tension:.4g} N ({UNLOADING_BASIS})")
        if utilisation > 1.0:
            return DiagnosticStatus.WARN, f"tendon {most} over the allowable: {utilisation:.3g}"
        return DiagnosticStatus.OK, (f"most loaded {most}: utilisation {utilisation:.3g}; "
                                     f"least tension {tension / 1e3:.1f} kN ({least})")

    def _publish_shapes(self, t: float) -> None:
        stamp = to_msg(t)
        for out, s in zip(self.outputs, self.tendons.steppers):
            z, x, y = s.shape_3d()
            out.shape_msg = shape_path(out.shape_msg, z, x, out.frame, stamp, y)
            out.shape.publish(out.shape_msg)

    def _new_markers(self) -> PlatformMarkers:
        """The MarkerArray of the tendons and the hull (a prescribed layout's hull file too)."""
        c = self.tendons.coupled
        hull = c.hull if c is not None else (Hull.load(self.layout.hull) if self.layout.hull
                                             else None)
        neutral = [tuple(s.neutral_top) + (0.0,) * (3 - len(s.neutral_top))
                   for s in self.tendons.steppers]
        return PlatformMarkers(self.layout, hull, self._frame, neutral)

    def _publish_markers(self, t: float) -> None:
        """Every tendon's shape and the hull at the platform's pose now."""
        shapes = []
        for s in self.tendons.steppers:
            shape = s.shape_3d() if hasattr(s, "shape_3d") else s.shape()
            shapes.append(shape if len(shape) == 3 else (*shape, np.zeros_like(shape[0])))
        c = self.tendons.coupled
        if c is not None:
            xi = c.position
        elif self.motion:  # the prescribed platform's pose
            surge, heave, pitch = self.tendons.platform_states(np.array([t]))[0, :, 0]
            xi = np.array([surge, 0.0, heave, 0.0, pitch, 0.0])
        else:
            xi = None
        utilisation = [self._state[n][0] for n in self.layout.names]
        self.pub_markers.publish(self._markers.update(to_msg(t), shapes, utilisation, xi))

    @locked
    def _diagnostics(self) -> None:
        self._measure_window()
        worst, self._worst = self._worst, self._no_extremes()
        prefix = self.get_fully_qualified_name()
        statuses = []
        broken = self.tendons.broken
        damaged = self._damaged.result() if broken else None
        for t, s in zip(self.layout.tendons, self.tendons.steppers):
            w, r = worst[t.name], self._run[t.name]
            st = DiagnosticStatus(name=f"{prefix}: tendon {t.name}", hardware_id=t.name)
            if t.name in broken:
                when, tension = broken[t.name]
                st.level = DiagnosticStatus.ERROR
                st.message = (f"broken at t = {when:.6g} s with {tension:.6g} N; the platform "
                              "is in the damaged condition; reset restores it")
                st.values = [KeyValue(key=k, value=v) for k, v in {
                    "x_m": f"{t.x:g}", "y_m": f"{t.y:g}", "broken_at_s": f"{when:.6f}",
                    "tension_at_break_n": f"{tension:.6g}",
                    "tension_n": f"{s.tension:.6g}"}.items()]
                statuses.append(st)
                continue
            if s.status != "running":
                st.level, st.message = DiagnosticStatus.ERROR, f"diverged: {s.message}; reset"
            elif w["min_tension"] <= 0.0:
                st.level, st.message = DiagnosticStatus.ERROR, (
                    f"unloading: effective tension {w['min_tension']:.4g} N <= 0")
            elif w["utilisation"] * t.params.allowable_stress > t.params.yield_stress:
                st.level, st.message = DiagnosticStatus.ERROR, (
                    f"stress above the yield stress: utilisation {w['utilisation']:.3g}")
            elif w["utilisation"] > 1.0:
                st.level, st.message = DiagnosticStatus.WARN, (
                    f"utilisation {w['utilisation']:.3g} > 1")
            else:
                st.level, st.message = DiagnosticStatus.OK, "running"
            st.values = [KeyValue(key=k, value=v) for k, v in {
                "x_m": f"{t.x:g}", "y_m": f"{t.y:g}", "tension_n": f"{s.tension:.6g}",
                "utilisation": f"{w['utilisation']:.4g}",
                "min_effective_tension_n": f"{w['min_tension']:.6g}",
                "peak_utilisation": f"{r['utilisation']:.4g}",
                "min_effective_tension_since_start_n": f"{r['min_tension']:.6g}",
                "newton_iterations_per_step": f"{s.iterations / max(s.steps, 1):.3g}",
                **slack_values(self._slack[t.name].report(self.tendons.time)),
                **damage_values(self._damage[t.name], s.beam.x),
                **({} if self.motion else {
                    "tension_command_n": f"{self.commands[t.name]:.6g}"}),
                **({} if t.name not in self._peaks else {
                    "peak_tension_since_break_n": f"{self._peaks[t.name]:.6g}",
                    "least_tension_since_break_n": f"{self._lows[t.name]:.6g}",
                    "peak_over_intact_static":
                        f"{self._peaks[t.name] / self._static[t.name]:.4g}"}),
                **self._damaged_tendon_values(t.name, damaged),
            }.items()]
            statuses.append(st)
        c = self.tendons.coupled
        if c is not None:
            st = DiagnosticStatus(name=f"{prefix}: platform", hardware_id=self.layout.name)
            xi = c.position
            st.level, st.message = ((DiagnosticStatus.ERROR, f"stopped: {self.failure}")
                                    if self.failure else (DiagnosticStatus.OK, "coupled"))
            dofs = PLATFORM_DOFS
            st.values = [KeyValue(key=k, value=v) for k, v in {
                **{f"{d}_m": f"{v:.6g}" for d, v in zip(dofs[:3], xi[:3])},
                **{f"{d}_deg": f"{math.degrees(v):.6g}" for d, v in zip(dofs[3:], xi[3:])},
                "static_surge_m": f"{c.static_position[0]:.6g}",
                "broken": ", ".join(broken) or "none",
                **{f"{d}_period_s": f"{t:.4g}" for d, t in zip(dofs, c.modes.periods)},
                **self._damaged_platform_values(damaged)}.items()]
            statuses.append(st)
        st = DiagnosticStatus(name=f"{prefix}: layout simulation", hardware_id=self.layout.name)
        st.level, st.message = self._run_status() or (DiagnosticStatus.OK, "running")
        st.values = [KeyValue(key=k, value=v) for k, v in {
            **self._run_values(), "tendons": str(len(self.outputs)),
            "platform": self.layout.platform}.items()]
        statuses.append(st)
        msg = DiagnosticArray(status=statuses)
        msg.header.stamp = self.get_clock().now().to_msg()
        self.pub_diag.publish(msg)
        self._level = max(st.level for st in statuses)

    def _damaged_platform_values(self, damaged: Any) -> dict[str, str]:
        """The platform's damaged statics once a tendon broke (``damaged``:
        :meth:`.DamagedInBackground.result`): offsets and periods, or how far it got."""
        if not self.tendons.broken:
            return {}
        if damaged is None:
            return {"damaged_statics": "computing"}
        if isinstance(damaged, Exception):
            return {"damaged_statics": f"failed: {damaged}"}
        dofs, offset = PLATFORM_DOFS, damaged.offset
        return {"damaged_statics": f"without {', '.join(damaged.lost)}",
                **{f"damaged_static_offset_{d}_m": f"{v:.6g}"
                   for d, v in zip(dofs[:3], offset[:3])},
                **{f"damaged_static_offset_{d}_deg": f"{math.degrees(v):.6g}"
                   for d, v in zip(dofs[3:], offset[3:])},
                **{f"damaged_{d}_period_s": f"{t:.4g}" for d, t in zip(dofs, damaged.periods)}}

    def _damaged_tendon_values(self, name: str, damaged: Any) -> dict[str, str]:
        """A remaining tendon's damaged static tension and its extreme tension since the break
        over it: the largest where the loss raises its static tension, the least where it
        lowers it (as :func:`~.model.damaged.failure_report`)."""
        if damaged is None or isinstance(damaged, Exception) or name not in damaged.tensions:
            return {}
        static = damaged.tensions[name]
        extreme = (self._peaks if static >= self._static[name] else self._lows).get(name)
        return {"damaged_static_tension_n": f"{static:.6g}", **({} if extreme is None else {
            "peak_over_damaged_static": f"{extreme / static:.4g}"})}

    # ---- inputs ------------------------------------------------------------------------------
    @locked
    def _on_command(self, name: str, msg: Float64) -> None:
        index = self.layout.names.index(name)
        p = self.layout.tendons[index].params
        if self._command_taken(ifc.tendon_topic(name, ifc.TENSION_COMMAND), msg.data, p,
                               self.commands[name]):
            self.commands[name] = float(msg.data)
            # it applies from the state now: its step, for bags and plots
            self.outputs[index].stamped.publish(to_msg(self.tendons.time),
                                                {ifc.TENSION_COMMAND: msg.data}, bare=False)

    def _no_break(self) -> None:
        """No tendon broken yet: the intact static tensions, no peaks since a break."""
        self._since_break = math.inf  # the first break's time [s]
        self._peaks: dict[str, float] = {}  # remaining tendon -> its peak tension since [N]
        self._lows: dict[str, float] = {}   # remaining tendon -> its least tension since [N]
        self._static = {n: s.tension for n, s in zip(self.layout.names, self.tendons.steppers)}

    @locked
    def _on_fail(self, name: str, request: Trigger.Request, response: Trigger.Response
                 ) -> Trigger.Response:
        """``tendon_<name>/fail``: the tendon breaks at the next step (coupled only)."""
        broken = self.tendons.broken
        response.success = False
        if self.tendons.coupled is None:
            response.message = (f"tendon {name}: only a coupled layout's tendon can fail "
                                f"(platform {self.layout.platform})")
        elif name in broken:
            response.message = f"tendon {name} broke already, at t = {broken[name][0]:.6g} s"
        else:
            self.tendons.fail(name)
            response.success = True
            response.message = (f"tendon {name} breaks at the next step (t = "
                                f"{self.tendons.time:.6g} s), its force released over "
                                "its release time")
            self.get_logger().warning(response.message)
        return response

    def _restart(self) -> str:
        self.tendons.reset()  # on the sea, the hull and the typed lists built at start
        if self._damaged is not None:
            self._damaged.clear()
        self._no_break()
        self.failure = ""
        self._new_guards()
        self._new_fatigue()
        self._run = self._no_extremes()
        self._level = DiagnosticStatus.OK  # a new run: its first ERROR goes out at once
        return f"reset to t = 0 ({len(self.outputs)} tendons)"

    def destroy_node(self) -> None:
        """Stop the pacing thread and the damaged statics' worker, then destroy the node."""
        if self._damaged is not None:
            self._damaged.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    """Entry point of ``ros2 run tlp_tether_sim layout_simulator``."""
    return spin_node(LayoutSimulator, args, name="layout_simulator",
                     errors=(ParameterError, ParameterException, FileNotFoundError))


__all__ = ["LayoutSimulator", "main"]

if __name__ == "__main__":
    sys.exit(main())
