"""Conversions between simulated seconds and ROS time messages."""

from builtin_interfaces.msg import Time


def to_msg(seconds: float) -> Time:
    """Simulated time [s] as builtin_interfaces/Time."""
    sec = int(seconds // 1)
    nanosec = int(round((seconds - sec) * 1e9))
    if nanosec >= 1_000_000_000:
        sec, nanosec = sec + 1, nanosec - 1_000_000_000
    return Time(sec=sec, nanosec=nanosec)


def from_msg(stamp: Time) -> float:
    """builtin_interfaces/Time as seconds."""
    return stamp.sec + stamp.nanosec * 1e-9
