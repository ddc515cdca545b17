"""Run the simulator, a controller and the monitor in one process (no launch needed).

``python -m tlp_tether_sim live [--duration S] [ROS args]`` is what the launch file does, for
installations without ROS 2 launch: the three nodes share one executor, and ROS arguments
(``--ros-args -p mode:=feedback``, ``--params-file``) reach all of them.
"""

from __future__ import annotations

import signal
import sys
import time

import rclpy
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor

from ..arguments import OneLineParser
from ..model import ParameterError


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    ros_args = rclpy.utilities.remove_ros_args(["live"] + list(argv))[1:]
    parser = OneLineParser(prog="python -m tlp_tether_sim live", description=__doc__)
    parser.add_argument("--duration", type=float, default=0.0,
                        help="stop after this many wall seconds (0 = until Ctrl-C)")
    opts = parser.parse_args(ros_args)

    from .controller import Controller
    from .monitor import Monitor
    from .ros_parameters import params_file_error
    from .simulator import Simulator

    problem = params_file_error(argv)
    if problem:
        print(f"live: {problem}", file=sys.stderr)
        return 2

    rclpy.init(args=["live"] + list(argv))
    nodes = []
    executor = SingleThreadedExecutor()
    try:
        nodes = [Simulator(), Controller(), Monitor()]
        for n in nodes:
            executor.add_node(n)
        end = time.monotonic() + opts.duration if opts.duration > 0 else float("inf")
        while rclpy.ok() and time.monotonic() < end:
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (ParameterError, ParameterException, FileNotFoundError, ValueError) as err:
        print(f"live: {err}", file=sys.stderr)
        return 2
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C: no traceback in clean-up
        for n in nodes:
            executor.remove_node(n)
            n.destroy_node()
        rclpy.try_shutdown()
    return 0
