"""The ROS interface of the simulator, in one place (no rclpy: readers use it too).

Every topic's name (relative, so namespaces and remaps work), type and meaning; the nodes
create their endpoints from these names, the recorder records the ones marked ``recorded``,
the bag reader maps their fields to record series, and a test checks the README documents
every one and the simulator publishes exactly the ``pub`` ones.

Every scalar (a bare ``std_msgs/Float64``, for plain plots) has its step on the stamped
companion :data:`VALUES` (``sensor_msgs/JointState``: ``name[i]`` the scalar's topic,
``position[i]`` its value, the header stamped with the sim time of the state it was computed
from); the companion is what the recorder records, so no log time is made up.
"""

from __future__ import annotations

from dataclasses import dataclass, replace


@dataclass(frozen=True)
class Topic:
    """One topic of the simulator.

    Attributes
    ----------
    name : str
        Relative name (absolute for ``/clock`` and ``/diagnostics``).
    type : str
        Message type, ``package/msg/Type``.
    direction : str
        ``"pub"`` (the simulator publishes it) or ``"sub"`` (it subscribes).
    meaning : str
        What it carries, with its unit.
    fields : tuple of (str, str, str)
        Record series read from it by :func:`tlp_tether_sim.analysis.records.read_bag`:
        (series name, message attribute path, SI unit).
    recorded : bool
        Recorded by the recorder by default.
    """

    name: str
    type: str
    direction: str
    meaning: str
    fields: tuple[tuple[str, str, str], ...] = ()
    recorded: bool = True


TIP_DISPLACEMENT = "tip_displacement"
STRESS_TOTAL, STRESS_BENDING, STRESS_AXIAL = "stress/total", "stress/bending", "stress/axial"
TENSION = "tension"
WAVE_ELEVATION = "wave_elevation"
UTILISATION = "utilisation"
DAMAGE_RATE = "fatigue/damage_rate"
TETHER_SHAPE = "tether_shape"
TENSION_COMMAND = "tension_command"
#: The stamped companion of every scalar topic (and of the tension commands taken).
VALUES = "values"
TOP_FORCE = "top_force"
PLATFORM_MOTION = "platform_motion"
CLOCK = "/clock"
DIAGNOSTICS = "/diagnostics"

_F64 = "std_msgs/msg/Float64"
_JOINT_STATE = "sensor_msgs/msg/JointState"


def _scalar(name: str, meaning: str, series: str, unit: str) -> Topic:
    """A bare scalar topic (std_msgs/Float64, for plain plots): not recorded, its stamped
    companion :data:`VALUES` is."""
    return Topic(name, _F64, "pub", meaning, ((series, "data", unit),), recorded=False)


def companion(name: str, scalars: tuple[Topic, ...], meaning: str) -> Topic:
    """The stamped companion ``name`` of ``scalars`` (sensor_msgs/JointState): ``name[i]``
    is a scalar's topic, ``position[i]`` its value [its SI unit]; its record series are
    theirs, read from ``position[<topic>]``."""
    return Topic(name, _JOINT_STATE, "pub", meaning, tuple(
        (series, f"position[{t.name}]", unit) for t in scalars for series, _, unit in t.fields))


SCALARS: tuple[Topic, ...] = (
    _scalar(STRESS_TOTAL, "largest total stress over the length now [Pa]",
            "max_total_stress", "Pa"),
    _scalar(STRESS_BENDING, "largest bending stress over the length now [Pa]",
            "max_bending_stress", "Pa"),
    _scalar(STRESS_AXIAL, "axial stress of largest magnitude now [Pa]", "max_axial_stress",
            "Pa"),
    _scalar(TENSION, "end tension applied now [N]", "tension", "N"),
    _scalar(WAVE_ELEVATION, "surface elevation above the anchor [m]", "wave_elevation", "m"),
    _scalar(UTILISATION, "the code check's largest utilisation now [-]", "utilisation", "-"),
    _scalar(DAMAGE_RATE, "Miner damage rate at the most loaded section over fatigue_window "
            "[1/s]", "fatigue_damage_rate", "1/s"),
)
#: The tension commands a simulator takes; the companion carries each at the sim time from
#: which it applies (a bare Float64 from any node has no step of its own).
_COMMAND = Topic(TENSION_COMMAND, _F64, "sub",
                 "requested end tension [N] (top_boundary force; refused in motion)",
                 (("tension_command", "data", "N"),), recorded=False)
_VALUES_MEANING = ("the scalars' stamped companion: name[i] a scalar topic, position[i] its "
                   "value, stamped with the sim time of the state it is from; a taken "
                   "tension_command at the sim time it applies from")

TOPICS: tuple[Topic, ...] = (
    Topic(TIP_DISPLACEMENT, "geometry_msgs/msg/Vector3Stamped", "pub",
          "z = u(L) axial, x = v(L) transverse, y = w(L) out of plane (0 for a planar tendon) "
          "[m], sim-time stamp, frame tether_anchor",
          (("tip_axial_displacement", "vector.z", "m"),
           ("tip_transverse_displacement", "vector.x", "m"),
           ("tip_out_of_plane_displacement", "vector.y", "m"))),
    *SCALARS,
    companion(VALUES, SCALARS + (_COMMAND,), _VALUES_MEANING),
    Topic(TETHER_SHAPE, "nav_msgs/msg/Path", "pub",
          "deformed shape (x = v, y = w, z = x + u) [m]"),
    Topic(TOP_FORCE, "geometry_msgs/msg/Vector3Stamped", "pub",
          "force of the tendon on the platform at the connector, x and y horizontal, z "
          "vertical [N]",
          (("top_force_x", "vector.x", "N"), ("top_force_y", "vector.y", "N"),
           ("top_force_z", "vector.z", "N"))),
    _COMMAND,
    Topic(PLATFORM_MOTION, "geometry_msgs/msg/PoseStamped", "sub",
          "connector pose relative to neutral (top_boundary motion, motion_source topic): "
          "position.x surge, position.z heave [m], orientation the pitch about y; stamps on "
          "the node clock",
          (("platform_surge", "pose.position.x", "m"),
           ("platform_heave", "pose.position.z", "m"))),
    Topic(CLOCK, "rosgraph_msgs/msg/Clock", "pub", "sim time, when publish_clock is true",
          recorded=False),
    Topic(DIAGNOSTICS, "diagnostic_msgs/msg/DiagnosticArray", "pub",
          "real-time factor, limits, design checks, health", recorded=False),
)

TOPIC_BY_NAME: dict[str, Topic] = {t.name: t for t in TOPICS}

# ---- the layout simulator (every tendon of a platform in one node) ---------------------------
#: Each tendon's topics are under this namespace, relative to the node's.
TENDON_NAMESPACE = "tendon_{name}"
#: The simulator's topics that the layout simulator has for every tendon, under its namespace.
TENDON_TOPICS = (TIP_DISPLACEMENT, STRESS_TOTAL, STRESS_BENDING, STRESS_AXIAL, TENSION,
                 UTILISATION, WAVE_ELEVATION, DAMAGE_RATE, VALUES, TOP_FORCE, TETHER_SHAPE,
                 TENSION_COMMAND)
TENDONS_SUMMARY = "tendons/summary"
TENDONS_MAX_UTILISATION = "tendons/max_utilisation"
TENDONS_MIN_TENSION = "tendons/min_tension"
TENDONS_VALUES = "tendons/values"
PLATFORM_POSE = "platform_pose"
TENDONS_MARKERS = "tendons/markers"
#: Each tendon's service (std_srvs/Trigger, under its namespace): it breaks at the next step
#: (a coupled layout; :mod:`tlp_tether_sim.model.failure`).
FAIL = "fail"

_AGGREGATE = (
    _scalar(TENDONS_MAX_UTILISATION, "utilisation of the most loaded tendon now [-]",
            "max_utilisation", "-"),
    _scalar(TENDONS_MIN_TENSION, "least top tension over all tendons now [N]", "min_tension",
            "N"),
)

LAYOUT_TOPICS: tuple[Topic, ...] = tuple(
    Topic(f"{TENDON_NAMESPACE}/{t.name}", t.type, t.direction, t.meaning, t.fields, t.recorded)
    for name in TENDON_TOPICS for t in (TOPIC_BY_NAME[name],)) + (
    Topic(TENDONS_SUMMARY, "diagnostic_msgs/msg/DiagnosticArray", "pub",
          "the aggregate at its step (one status): level by the worst tendon, values time_s, "
          "most_loaded, "
          "max_utilisation, min_tension_n, least_tensioned"),
    *_AGGREGATE,
    companion(TENDONS_VALUES, _AGGREGATE, "the aggregate scalars' stamped companion"),
    Topic(PLATFORM_POSE, "geometry_msgs/msg/PoseStamped", "pub",
          "platform: coupled: its reference point's surge, sway, heave (position) [m] and "
          "roll, pitch, yaw (orientation: R = Rz(yaw) Ry(pitch) Rx(roll)), frame frame_id",
          (("platform_surge", "pose.position.x", "m"),
           ("platform_sway", "pose.position.y", "m"),
           ("platform_heave", "pose.position.z", "m"))),
    Topic(TENDONS_MARKERS, "visualization_msgs/msg/MarkerArray", "pub",
          "every tendon (LINE_STRIP, coloured by utilisation) and the hull's columns "
          "(CYLINDER) in frame_id, at marker_rate", recorded=False),
    TOPIC_BY_NAME[CLOCK],
    replace(TOPIC_BY_NAME[DIAGNOSTICS], meaning="one status per tendon, the platform's and "
            "the run's"),
)


def tendon_topic(tendon: str, topic: str) -> str:
    """The relative name of a tendon's ``topic`` in the layout simulator."""
    return f"{TENDON_NAMESPACE.format(name=tendon)}/{topic}"



def layout_topic_types(tendons: tuple[str, ...] | list[str]) -> dict[str, str]:
    """Relative name -> type of every recorded topic of a layout simulator running
    ``tendons`` (their names): each tendon's, the aggregate and the platform's pose."""
    out = {}
    for t in LAYOUT_TOPICS:
        if not t.recorded:
            continue
        if TENDON_NAMESPACE in t.name:
            out.update({t.name.format(name=n): t.type for n in tendons})
        else:
            out[t.name] = t.type
    return out
