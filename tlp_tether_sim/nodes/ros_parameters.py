"""Declaring model parameters on a node from the one table in :mod:`..model.parameters`."""

from __future__ import annotations

import math
from typing import Any, Iterable

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.node import Node

from ..model.parameters import SPEC_BY_NAME, Spec


def descriptor(spec: Spec, *, read_only: bool | None = None) -> ParameterDescriptor:
    """ROS descriptor of a :class:`Spec`: description with unit and range, read-only unless live."""
    d = ParameterDescriptor(
        description=f"{spec.description} [{spec.unit}]; allowed {spec.range_text()}",
        read_only=(not spec.live) if read_only is None else read_only,
        # so that `-p significant_wave_height:=9` (an integer) works: the node's own check
        # converts numbers and refuses anything else with the reason
        dynamic_typing=spec.kind is float)
    if spec.kind is float and (math.isfinite(spec.low) or math.isfinite(spec.high)):
        d.floating_point_range = [FloatingPointRange(
            from_value=float(spec.low) if math.isfinite(spec.low) else -1.0e308,
            to_value=float(spec.high), step=0.0)]
    elif spec.kind is int:
        d.integer_range = [IntegerRange(from_value=int(spec.low), to_value=int(min(spec.high, 2**62)),
                                        step=1)]
    if spec.choices:
        d.additional_constraints = "one of: " + ", ".join(spec.choices)
    return d


def ros_value(spec: Spec, value: Any) -> Any:
    """The value in the Python type ROS expects for the spec (so 0 declares a double as 0.0)."""
    return spec.kind(value)


def declare_specs(node: Node, names: Iterable[str], defaults: dict[str, Any]) -> dict[str, Any]:
    """Declare ``names`` with defaults (overridden by --params-file / -p); return their values."""
    out = {}
    for name in names:
        spec = SPEC_BY_NAME[name]
        value = node.declare_parameter(name, ros_value(spec, defaults[name]), descriptor(spec)).value
        out[name] = value
    return out
