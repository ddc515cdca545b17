"""Shared builders for the model tests."""

from tlp_tether_sim.model import load_preset


def vacuum_rod(**changes):
    """A slender steel rod in vacuum without gravity: the closed-form limits of the beam."""
    base = dict(length=100.0, outer_diameter=0.02, inner_diameter=0.0, drag_diameter=0.02,
                buoyancy_diameter=0.02, density=7850.0, youngs_modulus=2.0e11,
                base_spring_stiffness=0.0, tip_mass=0.0, fluid_density=0.0, gravity=0.0,
                significant_wave_height=0.0, rotary_inertia=False, water_depth=200.0,
                anchor_height=0.0, tension=0.0, tension_max=1e12, nodes=100)
    base.update(changes)
    return load_preset("tether", **base)
