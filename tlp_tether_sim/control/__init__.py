"""End-tension laws (constant, harmonic, feedback) as plain classes, no rclpy."""

from .laws import (ConstantTension, FeedbackTension, HarmonicTension, TensionLaw, make_law,
                   run_law)

__all__ = ["ConstantTension", "FeedbackTension", "HarmonicTension", "TensionLaw", "make_law",
           "run_law"]
