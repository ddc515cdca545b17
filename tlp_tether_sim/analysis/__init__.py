"""Reading recorded runs, spectra, statistics, fatigue and figures (no rclpy)."""
