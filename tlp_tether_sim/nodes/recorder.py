"""``recorder`` node: writes topics into a rosbag2 bag (MCAP or sqlite3) with ``rosbags``.

Subscribes with ``raw=True`` so rclpy hands over the CDR bytes as they came off the wire, and
writes them unchanged: the bag opens in ``ros2 bag`` and every rosbag2 tool. Every message
received is written (the node counts both); the bag is closed and readable after Ctrl-C or
SIGTERM. An existing bag is never overwritten unless ``overwrite`` is true.

    ros2 run tlp_tether_sim recorder --ros-args -p output:=run1 [-p storage:=sqlite3]
        [-p topics:="['tip_displacement', 'tension']"] [-p overwrite:=true]
"""

from __future__ import annotations

import shutil
import sys
import time
from pathlib import Path
from typing import Any

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node
from rclpy.qos import QoSProfile

from .spin import spin_node

#: The simulator's topics (relative) and their types.
DEFAULT_TOPICS = {
    "tip_displacement": "geometry_msgs/msg/Vector3Stamped",
    "stress/total": "std_msgs/msg/Float64",
    "stress/bending": "std_msgs/msg/Float64",
    "stress/axial": "std_msgs/msg/Float64",
    "tension": "std_msgs/msg/Float64",
    "tension_command": "std_msgs/msg/Float64",
    "wave_elevation": "std_msgs/msg/Float64",
    "tether_shape": "nav_msgs/msg/Path",
}


class RecorderError(RuntimeError):
    """The bag cannot be written (e.g. it exists and ``overwrite`` is false)."""


def _import_type(name: str):
    pkg, kind, cls = name.split("/")
    module = __import__(f"{pkg}.{kind}", fromlist=[cls])
    return getattr(module, cls)


class Recorder(Node):
    """Records topics into a bag; ``counts[topic]`` are the messages received and written."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("recorder", **kwargs)
        ro = dict(read_only=True)
        output = self.declare_parameter("output", f"tether_{time.strftime('%Y%m%d_%H%M%S')}",
                                        ParameterDescriptor(description="Bag folder to create", **ro)).value
        storage = self.declare_parameter("storage", "mcap", ParameterDescriptor(
            description="Storage plugin: mcap or sqlite3", **ro)).value
        topics = self.declare_parameter("topics", list(DEFAULT_TOPICS), ParameterDescriptor(
            description="Topics to record (relative names resolve in the node's namespace)",
            **ro)).value
        overwrite = self.declare_parameter("overwrite", False, ParameterDescriptor(
            description="Replace an existing bag of the same name", **ro)).value
        if storage not in ("mcap", "sqlite3"):
            raise RecorderError(f"storage {storage!r}: allowed mcap, sqlite3")

        from rosbags.rosbag2 import StoragePlugin, Writer
        from rosbags.typesys import Stores, get_typestore

        path = Path(output)
        if path.exists():
            if not overwrite:
                raise RecorderError(f"bag {path} exists; set overwrite:=true to replace it")
            shutil.rmtree(path) if path.is_dir() else path.unlink()
        self.path = path
        self._store = get_typestore(Stores.ROS2_JAZZY)
        plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
        self._writer = Writer(path, version=9, storage_plugin=plugin)
        self._writer.open()
        self._pending = {}
        self.received: dict[str, int] = {}
        self.written: dict[str, int] = {}
        self._connections: dict[str, Any] = {}
        for topic in topics:
            name = self.resolve_topic_name(topic)
            self._pending[name] = DEFAULT_TOPICS.get(topic.lstrip("/"))
        self._subscribe_known()
        self._graph_timer = self.create_timer(0.5, self._subscribe_known)
        self.get_logger().info(f"recording {', '.join(self._pending)} into {path} ({storage})")

    def _subscribe_known(self) -> None:
        """Subscribe each topic once its type is known (from the defaults or the graph)."""
        graph = dict(self.get_topic_names_and_types())
        for name, msgtype in list(self._pending.items()):
            if msgtype is None and name in graph:
                msgtype = graph[name][0]
            if msgtype is None:
                continue
            del self._pending[name]
            self._connections[name] = self._writer.add_connection(name, msgtype, typestore=self._store)
            self.received[name] = self.written[name] = 0
            self.create_subscription(_import_type(msgtype), name,
                                     lambda data, n=name: self._on_message(n, data),
                                     QoSProfile(depth=1000), raw=True)

    def _on_message(self, topic: str, data: bytes) -> None:
        self.received[topic] += 1
        self._writer.write(self._connections[topic], self.get_clock().now().nanoseconds, data)
        self.written[topic] += 1

    def close(self) -> None:
        """Close the bag (idempotent); after this it is complete and readable."""
        if self._writer is not None:
            self._writer.close()
            self._writer = None
            total = sum(self.written.values())
            self.get_logger().info(f"closed {self.path}: {total} messages "
                                   + ", ".join(f"{t}: {n}" for t, n in self.written.items()))


def main(args: list[str] | None = None) -> int:
    """Entry point of ``ros2 run tlp_tether_sim recorder``."""
    return spin_node(Recorder, args, name="recorder", errors=(RecorderError,))


if __name__ == "__main__":
    sys.exit(main())
