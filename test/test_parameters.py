"""Parameter validation and presets."""

import math

import pytest

from tlp_tether_sim.model import ParameterError, TONNE_FORCE, load_preset
from tlp_tether_sim.model.parameters import SPECS


@pytest.mark.parametrize("name,value,fragment", [
    ("nodes", 3, "nodes"),
    ("youngs_modulus", 0.0, "youngs_modulus"),
    ("youngs_modulus", -1.0, "youngs_modulus"),
    ("length", 0.0, "length"),
    ("density", -7850.0, "density"),
    ("time_step", 0.0, "time_step"),
    ("significant_wave_height", -1.0, "significant_wave_height"),
    ("inner_diameter", 1.0, "inner_diameter"),
    ("inner_diameter", 2.0, "inner_diameter"),
    ("rho_infinity", 1.5, "rho_infinity"),
    ("tension_direction", "sideways", "tension_direction"),
])
def test_bad_values_are_refused_with_name_value_and_range(name, value, fragment):
    with pytest.raises(ParameterError) as err:
        load_preset("tether", **{name: value})
    text = str(err.value)
    assert fragment in text
    assert repr(value) in text or str(value) in text


def test_range_is_in_the_message():
    with pytest.raises(ParameterError, match=r"\[4, 5000\]"):
        load_preset("tether", nodes=3)


def test_unknown_name_is_refused():
    with pytest.raises(ParameterError, match="unknown parameter.*'bogus'"):
        load_preset("tether", bogus=1.0)
    with pytest.raises(ParameterError, match="unknown preset"):
        load_preset("nonexistent")


def test_tether_preset_matches_table_5():
    p = load_preset("tether")
    assert p.axial_stiffness == pytest.approx(1.92e10, rel=5e-3)      # EA = 1.92e7 kN
    assert p.bending_stiffness == pytest.approx(2.26e9, rel=5e-3)     # EI = 2.26e6 kN m^2
    assert p.mass_per_length == pytest.approx(718.0, rel=5e-3)        # 0.718 t/m
    assert p.tension == pytest.approx(1562.5 * TONNE_FORCE)           # pretension
    assert p.base_spring_stiffness == pytest.approx(100e3 * 180 / math.pi)  # 100 kN m/deg


def test_lab_preset_matches_table_2():
    p = load_preset("lab_beam")
    assert (p.length, p.outer_diameter, p.inner_diameter) == (1.27, 0.0254, 0.022)
    assert (p.density, p.youngs_modulus, p.water_depth) == (2770.0, 7.3e10, 1.05)
    assert (p.inertia_coefficient, p.drag_coefficient, p.added_mass_coefficient) == (1.5, 1.0, 1.0)


def test_every_spec_has_unit_and_description():
    for spec in SPECS:
        assert spec.unit and spec.description, spec.name


def test_clamped_base_accepts_infinity():
    p = load_preset("tether", base_spring_stiffness=math.inf)
    assert math.isinf(p.base_spring_stiffness)
