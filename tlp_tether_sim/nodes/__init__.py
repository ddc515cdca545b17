"""rclpy nodes: thin layers over :mod:`tlp_tether_sim.model` and :mod:`tlp_tether_sim.control`."""
