"""``monitor`` node: prints the tip displacement, stress and tension once a second (wall time)."""

from __future__ import annotations

import sys
from typing import Any

from geometry_msgs.msg import Vector3Stamped
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Float64

from .. import interface as ifc
from ..model import TONNE_FORCE
from .spin import spin_node
from .ros_time import from_msg


class Monitor(Node):
    """Subscribes the simulator's topics and logs one line a second."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("monitor", **kwargs)
        self.latest: dict[str, float] = {}
        self.create_subscription(Vector3Stamped, ifc.TIP_DISPLACEMENT, self._on_tip, 10)
        for topic in (ifc.STRESS_TOTAL, ifc.STRESS_BENDING, ifc.STRESS_AXIAL, ifc.TENSION,
                      ifc.TENSION_COMMAND, ifc.UTILISATION):
            self.create_subscription(Float64, topic,
                                     lambda m, key=topic: self.latest.__setitem__(key, m.data), 10)
        self.lines = 0
        self.create_timer(1.0, self._print, clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _on_tip(self, msg: Vector3Stamped) -> None:
        self.latest["t"] = from_msg(msg.header.stamp)
        self.latest["u"] = msg.vector.z
        self.latest["v"] = msg.vector.x

    def line(self) -> str | None:
        """The status line, or None before the first message."""
        d = self.latest
        if "t" not in d:
            return None
        return (f"t = {d['t']:8.2f} s | tip u = {d['u']:+.4f} m, v = {d['v']:+.4f} m | "
                f"stress total {d.get(ifc.STRESS_TOTAL, float('nan')) / 1e6:7.2f} MPa "
                f"(bending {d.get(ifc.STRESS_BENDING, float('nan')) / 1e6:6.2f}) | "
                f"tension {d.get(ifc.TENSION, float('nan')) / TONNE_FORCE:8.1f} t | "
                f"utilisation {d.get(ifc.UTILISATION, float('nan')):.3f}")

    def _print(self) -> None:
        text = self.line()
        if text is None:
            self.get_logger().info("waiting for tip_displacement ...")
            return
        self.lines += 1
        print(text, flush=True)


def main(args: list[str] | None = None) -> int:
    """Entry point of ``ros2 run tlp_tether_sim monitor``."""
    return spin_node(Monitor, args, name="monitor", errors=())


if __name__ == "__main__":
    sys.exit(main())
