"""The parameters of every node of the package that are not model inputs, in one table (no
ROS here: the presets skip these names, the nodes declare them, the README lists them).

Each entry is a :class:`~.parameters.Spec` (name, type, unit, default, range, live or
read-only, description), per node. The simulator and the layout simulator also declare model
parameters (:data:`~.parameters.SPECS`); a parameter file may carry any name of either table
(one preset file serves every node), and any other name is refused as a typo. A default of
None is the node's own (computed when it starts: a bag name from the time, the topics of its
interface).
"""

from __future__ import annotations

import math

from .parameters import SPEC_BY_NAME, ParameterError, Spec

#: The tension laws of the controller (see :mod:`tlp_tether_sim.control.laws`).
MODES = ("constant", "harmonic", "feedback")
#: What moves a layout's tops; '' keeps the layout file's (see :mod:`.layout`).
PLATFORMS = ("prescribed", "coupled")


def _rate(name: str, description: str, default: float, high: float = 1.0e6, *,
          low: float = 1.0e-3, live: bool = True) -> Spec:
    return Spec(name, float, "Hz", description, default=default, low=low, high=high, live=live)


def _flag(name: str, description: str, default: bool = False) -> Spec:
    return Spec(name, bool, "-", description, default=default)


_PRESET = "Preset loaded for the defaults: tether, lab_beam, tlp_tendon"
_REAL_TIME_FACTOR = Spec("real_time_factor", float, "-",
                         "Sim time per wall time; 0 runs as fast as possible", default=1.0,
                         low=0.0, high=1.0e6, live=True)
_DIAGNOSTICS_RATE = _rate("diagnostics_rate", "Rate of /diagnostics in wall time", 1.0, 100.0,
                          low=1.0e-2, live=False)
_FATIGUE_WINDOW = Spec("fatigue_window", float, "s",
                       "Sliding window of the live fatigue damage rate, in sim time",
                       default=600.0, low=10.0, high=86400.0)
_SHAPE_RATE = _rate("shape_rate", "Rate of tether_shape in sim time, 0 to disable", 2.0,
                    low=0.0)
_FRAME = Spec("frame_id", str, "-", "Frame of the published vectors and shapes (REP-103: z up, "
              "x down-wave)", default="tether_anchor")

#: Node name -> its parameters that are not model inputs.
NODE_PARAMETERS: dict[str, tuple[Spec, ...]] = {
    "simulator": (
        Spec("preset", str, "-", _PRESET, default="tether",
             choices=("tether", "lab_beam", "tlp_tendon")),
        _flag("allow_live_limits", "Let tension_min and tension_max change while running "
              "(else they are fixed at start-up, so no other node can lift them)"),
        _REAL_TIME_FACTOR,
        _rate("publish_rate", "Rate of the tip, stress, tension and wave topics, in sim time",
              50.0),
        _FATIGUE_WINDOW,
        _SHAPE_RATE,
        _DIAGNOSTICS_RATE,
        Spec("tick_budget", float, "s", "Most wall time one pacing callback spends stepping, "
             "so services and diagnostics stay responsive", default=0.05, low=1.0e-3,
             high=0.1),
        Spec("motion_timeout", float, "s", "motion_source topic: WARN when no platform_motion "
             "sample came for this long, ERROR (the last pose held) after 10 times it",
             default=0.5, low=1.0e-3, high=3600.0),
        Spec("motion_speed_limit", float, "m/s", "top_boundary motion: fastest the connector "
             "follows its source in surge, sway and heave (a jump becomes a ramp; heave also at "
             "most the speed whose axial stress wave takes a quarter of the least tension)",
             default=5.0, low=1.0e-3, high=100.0),
        Spec("motion_pitch_rate_limit", float, "rad/s", "top_boundary motion: fastest the "
             "connector follows its source in pitch (and roll)", default=0.2, low=1.0e-4,
             high=10.0),
        _flag("motion_out_of_plane", "motion_source topic: platform_motion poses may leave the "
              "x-z plane (sway, roll, yaw): the tendon is built in 3-D at start-up "
              "(tendon_model 'auto' becomes 'spatial'); false keeps a planar tendon, which "
              "refuses sway and roll"),
        Spec("max_steps_per_tick", int, "-", "Most steps taken in one pacing callback",
             default=2000, low=1, high=1000000),
        _flag("publish_clock", "Publish /clock so other nodes can run on sim time "
              "(use_sim_time); always on with sync"),
        _flag("sync", "Lock-step co-simulation: advance one control_period per "
              "tension_command, no wall-clock pacing"),
        Spec("control_period", float, "s", "sync: sim time advanced per command, a whole "
             "number of time steps", default=0.1, low=1.0e-6, high=3600.0),
        Spec("sync_subscribers", int, "-", "sync: subscribers of tip_displacement to wait for "
             "before the first state (the controller, a recorder...)", default=1, low=1,
             high=1000),
        Spec("end_time", float, "s", "sync: sim time at which the run ends (commands after it "
             "are not taken), 0 for none", default=0.0, low=0.0, high=1.0e9),
        _FRAME,
    ),
    "layout_simulator": (
        Spec("layout", str, "-", "Layout file: a path, or a file of the package's config "
             "folder", default="mit_nrel_tlp_benchmark_layout.yaml"),
        Spec("platform", str, "-", "'coupled' or 'prescribed' instead of the layout file's; "
             "'' keeps it", default="", choices=("",) + PLATFORMS),
        _REAL_TIME_FACTOR,
        _rate("publish_rate", "Rate of every tendon's tip, stress, tension and force topics "
              "and of the summary, in sim time", 50.0),
        _SHAPE_RATE,
        Spec("marker_rate", float, "Hz", "Rate of tendons/markers (every tendon and the hull "
             "drawn for RViz or Foxglove) in sim time, 0 to disable", default=2.0, low=0.0,
             high=50.0),
        _FATIGUE_WINDOW,
        _DIAGNOSTICS_RATE,
        Spec("tick_budget", float, "s", "Most wall time one pacing tick spends stepping",
             default=0.05, low=1.0e-3, high=0.1),
        Spec("max_steps_per_tick", int, "-", "Most steps taken in one pacing tick (one "
             "compiled call)", default=50, low=1, high=100000),
        _flag("publish_clock", "Publish /clock so other nodes can run on sim time"),
        _FRAME,
        Spec("failures", str, "-", "Coupled: tendons that break, NAME@TIME [s] or "
             "NAME@>TENSION [N], comma-separated (with the layout file's failures; '' for "
             "none more)", default=""),
    ),
    "controller": (
        Spec("preset", str, "-", "Preset whose tension and limits are the defaults: tether, "
             "lab_beam, tlp_tendon", default="tether",
             choices=("tether", "lab_beam", "tlp_tendon")),
        Spec("mode", str, "-", "Tension law", default="constant", choices=MODES, live=True),
        Spec("amplitude", float, "N", "Harmonic amplitude S in T0 - S cos(omega t)",
             default=0.0, low=0.0, high=1e12, live=True),
        Spec("frequency", float, "rad/s", "Harmonic frequency omega", default=6.0, low=0.0,
             high=1e4, live=True),
        Spec("step_fraction", float, "-", "Feedback step as a fraction of T0", default=0.05,
             low=1e-6, high=0.999, live=True),
        Spec("threshold", float, "m", "Feedback dead band on |v(L)|", default=0.0, low=0.0,
             high=1e6, live=True),
        Spec("feedback_period", float, "s", "Feedback: shortest time between tension changes",
             default=1.0, low=0.0, high=1e6, live=True),
        Spec("max_raise", float, "-", "Feedback: largest tension above T0, as a fraction of "
             "T0", default=0.5, low=0.0, high=100.0, live=True),
        _rate("rate", "Command rate on the node clock", 20.0, 1.0e4, live=False),
        _flag("sync", "Lock-step with the simulator: one command per new tip_displacement, "
              "no timer"),
        Spec("sync_subscribers", int, "-", "sync: subscribers of tension_command (the "
             "simulator...) to wait for before the first answer", default=1,
             low=1, high=1000),
    ),
    "monitor": (),
    "recorder": (
        Spec("output", str, "-", "Bag folder to create (default: tether_<date>_<time>)"),
        Spec("storage", str, "-", "Storage plugin", default="mcap",
             choices=("mcap", "sqlite3")),
        Spec("layout", str, "-", "Record a layout_simulator: the layout file it runs (its "
             "tendons' topics, the summary, the platform's pose); '' records the simulator",
             default=""),
        Spec("topics", list, "-", "Topics to record (relative names resolve in the node's "
             "namespace; default: every recorded topic of the interface)"),
        _flag("overwrite", "Replace an existing bag of the same name"),
        Spec("flush_period", float, "s", "Seconds between flushes to disk: the most a crash "
             "can lose", default=0.5, low=0.05, high=1.0),
        Spec("lock_step_period", float, "s", "Recording a lock-step run (the simulator's "
             "sync): log each message at its header stamp (a topic without a header is "
             "refused with a warning); flush on that log time. 0: log at reception",
             default=0.0, low=0.0, high=3600.0),
    ),
}

#: Parameters rclpy declares on every node itself.
ROS_OWN = ("use_sim_time",)

#: Every name of a node setting: what a parameter file may carry besides the model's.
NODE_ONLY: frozenset[str] = frozenset(
    s.name for specs in NODE_PARAMETERS.values() for s in specs) | frozenset(ROS_OWN)

#: Every parameter name of the package's nodes, model inputs included.
KNOWN_NAMES: frozenset[str] = NODE_ONLY | frozenset(SPEC_BY_NAME)


def node_parameters(node: str) -> dict[str, Spec]:
    """The node settings of ``node`` (a key of :data:`NODE_PARAMETERS`), by name."""
    if node not in NODE_PARAMETERS:
        raise ParameterError(f"unknown node {node!r}; known: {', '.join(NODE_PARAMETERS)}")
    return {s.name: s for s in NODE_PARAMETERS[node]}


def unknown_names(names) -> list[str]:
    """The ``names`` no node of the package knows, sorted (typos in a parameter file)."""
    return sorted(n for n in names if n not in KNOWN_NAMES)


def _check_table() -> None:
    """Every entry well formed (at import: a typo here is a programming error)."""
    for node, specs in NODE_PARAMETERS.items():
        names = [s.name for s in specs]
        if len(set(names)) != len(names):
            raise AssertionError(f"{node}: a parameter twice")
        for s in specs:
            if s.kind not in (float, int, bool, str, list):
                raise AssertionError(f"{node}.{s.name}: kind {s.kind}")
            if s.name in SPEC_BY_NAME:
                raise AssertionError(f"{node}.{s.name} is a model parameter")
            if s.default is not None and s.kind in (float, int):
                if not (s.low <= s.default <= s.high) or not math.isfinite(s.default):
                    raise AssertionError(f"{node}.{s.name}: default outside its range")


_check_table()

__all__ = ["NODE_PARAMETERS", "NODE_ONLY", "KNOWN_NAMES", "MODES", "PLATFORMS", "ROS_OWN",
           "node_parameters", "unknown_names"]
