"""Pierson-Moskowitz spectrum, Borgman discretisation, dispersion and kinematics."""

import math

import numpy as np
import pytest
from scipy import integrate, signal

from tlp_tether_sim.model import kernels
from tlp_tether_sim.model.waves import (WaveField, equal_area_frequencies,
                                        pm_cumulative, pm_peak_frequency, pm_spectrum, wavenumber)

G = 9.81


@pytest.mark.parametrize("hs", [0.3957, 9.0, 15.0, 20.0])
def test_spectrum_integral_is_hs2_over_16(hs):
    total, _ = integrate.quad(lambda w: pm_spectrum(np.array([w]), hs)[0], 0, np.inf, limit=400)
    assert total == pytest.approx(hs**2 / 16, rel=1e-6)


@pytest.mark.parametrize("hs", [0.3957, 15.0])
def test_peak_frequency_closed_form_and_numeric(hs):
    w = np.linspace(0.01, 20, 400001)
    numeric = w[np.argmax(pm_spectrum(w, hs))]
    assert numeric == pytest.approx(pm_peak_frequency(hs), rel=1e-4)
    # 0.4 sqrt(g/Hs) is the textbook form of (4B/5)^(1/4)
    assert pm_peak_frequency(hs) == pytest.approx((0.8 * 4 * 0.0081 * G**2 / hs**2) ** 0.25)


def test_lab_sea_peaks_at_2_rad_s_as_the_paper_says():
    assert pm_peak_frequency(0.3957) == pytest.approx(2.0, abs=0.005)


def test_equal_area_bands_have_equal_area():
    edges, band_var = equal_area_frequencies(15.0, 50, energy_fraction=0.999)
    areas = np.diff(pm_cumulative(edges, 15.0))
    assert np.allclose(areas, band_var, rtol=1e-10)
    assert pm_cumulative(edges[-1:], 15.0)[0] == pytest.approx(0.999 * 15.0**2 / 16, rel=1e-12)


def test_discrete_variance_and_synthesised_record():
    hs = 15.0
    sea = WaveField.pierson_moskowitz(hs, depth=325.0, components=200, seed=7)
    assert sea.variance == pytest.approx(0.999 * hs**2 / 16, rel=1e-12)
    fs = 4.0
    t = np.arange(0, 40000.0, 1 / fs)
    eta = sea.elevation(t)
    # sample variance of one long record: within 3 % of Hs^2/16
    assert np.var(eta) == pytest.approx(hs**2 / 16, rel=0.03)
    # Welch's estimate of the record's spectrum holds the PM energy between 0.5 and 2 w_peak
    f, pxx = signal.welch(eta, fs=fs, nperseg=8192)
    w, s = 2 * np.pi * f, pxx / (2 * np.pi)
    wp = pm_peak_frequency(hs)
    band = (w >= 0.5 * wp) & (w <= 2 * wp)
    measured = np.trapezoid(s[band], w[band])
    expected = float(np.diff(pm_cumulative(np.array([0.5 * wp, 2 * wp]), hs))[0])
    assert measured == pytest.approx(expected, rel=0.05)
    assert w[np.argmax(s)] == pytest.approx(wp, rel=0.15)


def test_independent_phases_reproducible_by_seed():
    a = WaveField.pierson_moskowitz(9.0, depth=325.0, seed=3)
    b = WaveField.pierson_moskowitz(9.0, depth=325.0, seed=3)
    c = WaveField.pierson_moskowitz(9.0, depth=325.0, seed=4)
    assert np.array_equal(a.phase, b.phase)
    assert not np.array_equal(a.phase, c.phase)
    assert np.unique(a.phase).size == a.phase.size  # one phase per component


def test_dispersion_limits_and_residual():
    w = np.array([1.0, 2.0, 5.0])
    assert np.allclose(wavenumber(w, 5000.0), w**2 / G, rtol=1e-12)          # deep
    ws = np.array([0.001, 0.002])
    assert np.allclose(wavenumber(ws, 10.0), ws / np.sqrt(G * 10.0), rtol=1e-5)  # shallow
    w = np.linspace(0.05, 3.0, 50)
    k = wavenumber(w, 325.0)
    assert np.allclose(G * k * np.tanh(k * 325.0), w**2, rtol=1e-12)


def test_kinematics_derivatives_and_compiled_form():
    sea = WaveField.pierson_moskowitz(15.0, depth=325.0, components=60, seed=2)
    z = np.array([10.0, 150.0, 270.0, 324.0, 330.0])
    t, dt = 123.4, 1e-4
    wy, wx, dwy, dwx = sea.kinematics(t, z)
    wy_p, wx_p, _, _ = sea.kinematics(t + dt, z)
    wy_m, wx_m, _, _ = sea.kinematics(t - dt, z)
    assert np.allclose(dwy, (wy_p - wy_m) / (2 * dt), rtol=1e-6, atol=1e-9)
    assert np.allclose(dwx, (wx_p - wx_m) / (2 * dt), rtol=1e-6, atol=1e-9)
    assert wy[-1] == wx[-1] == dwy[-1] == dwx[-1] == 0.0  # above the surface
    assert abs(wy[-2]) > abs(wy[0])                        # decays with depth
    # the compiled kernel: depth factors in low-rank form, phases advanced by rotation over
    # 3000 steps (three resynchronisations), elevation alpha_f dt after the kinematics' time
    hor, ver = sea.depth_factors(np.linspace(10.0, 324.0, 40))
    step, alpha_f = 0.02, 0.45
    packed = kernels.make_sea(sea.omega, sea.phase, sea.amplitude, hor, ver, step, alpha_f)
    assert packed.hor_left.shape[1] < 20  # the rank is low: that is what makes it cheap
    scheme = kernels.Scheme(step, 0.0, alpha_f, 0.25, 0.5, 1e-9, 10, 16, 1000)
    scratch = kernels.make_scratch(40, packed)
    scale = np.abs(hor).sum(axis=1).max()
    for s in range(3001):
        tk = t + s * step
        kernels.sea_kinematics(packed, scheme, scratch, tk)
    ref = sea.kinematics(tk, np.linspace(10.0, 324.0, 40))
    for mine, exact, unit in zip(scratch.kin[:4], ref, (1.0, 1.0, sea.omega.max(),
                                                        sea.omega.max())):
        assert np.allclose(mine, exact, rtol=0.0, atol=1e-10 * scale * unit)
    eta = kernels.elevation_after_step(packed, scratch)
    assert eta == pytest.approx(float(sea.elevation(tk + alpha_f * step)), abs=1e-12)


def test_surface_velocity_matches_elevation_rate_in_deep_water():
    # Linear theory, deep water: W_y at the surface = omega * a cos(theta); check against eqs. 2-3
    sea = WaveField.pierson_moskowitz(5.0, depth=3000.0, components=40, seed=5)
    theta = sea.phases(10.0)
    wy = sea.kinematics(10.0, np.array([3000.0]))[0][0]
    assert wy == pytest.approx(np.sum(sea.amplitude * sea.omega * np.cos(theta)), rel=1e-9)


def test_calm_sea_is_zero():
    sea = WaveField.pierson_moskowitz(0.0, depth=100.0, seed=1)
    assert sea.variance == 0.0
    assert np.all(sea.elevation(np.linspace(0, 10, 5)) == 0.0)
    assert math.isfinite(float(np.sum(sea.depth_factors(np.array([50.0]))[0])))


# ---- JONSWAP (DNV-RP-C205 3.5.5) -------------------------------------------------------------
@pytest.mark.parametrize("gamma,tol", [(1.0, 1e-5), (3.3, 3e-3), (7.0, 2e-2)])
def test_jonswap_integral_is_hs2_over_16_and_peaks_at_2pi_over_tp(gamma, tol):
    from scipy.integrate import quad

    from tlp_tether_sim.model.waves import jonswap_spectrum

    hs, tp = 8.0, 12.0
    m0 = quad(lambda w: float(jonswap_spectrum(np.array([w]), hs, tp, gamma)[0]), 0.0, 20.0,
              limit=400)[0]
    # DNV's A_gamma normalises to within ~1 % over 1..7 (measured 0, 0.24 %, 1.75 %)
    assert m0 == pytest.approx(hs**2 / 16.0, rel=tol)
    w = np.linspace(0.05, 3.0, 200001)
    assert w[np.argmax(jonswap_spectrum(w, hs, tp, gamma))] == pytest.approx(2 * math.pi / tp,
                                                                              abs=2e-5)


def test_jonswap_with_gamma_1_draws_the_pierson_moskowitz_sea_of_the_same_seed():
    # the docstring's claim: with the PM peak period, gamma = 1 is the PM spectrum, and the
    # numerical equal-area bands (the tail beyond the grid included) are Borgman's closed-form
    # ones; the tail left out had moved the cut-off band by 0.13 % and the record by 6 % of Hs
    from tlp_tether_sim.model.waves import pm_peak_frequency

    hs = 6.0
    pm = WaveField.pierson_moskowitz(hs, depth=300.0, seed=3)
    j = WaveField.jonswap(hs, 2 * math.pi / pm_peak_frequency(hs), depth=300.0, seed=3,
                          peak_enhancement=1.0)
    assert np.array_equal(j.phase, pm.phase)
    assert np.allclose(j.omega, pm.omega, rtol=1e-6, atol=0.0)
    assert np.allclose(j.amplitude, pm.amplitude, rtol=1e-9, atol=0.0)
    t = np.linspace(0.0, 600.0, 3001)
    assert np.max(np.abs(j.elevation(t) - pm.elevation(t))) < 1e-5 * hs


def test_jonswap_record_has_the_spectrums_variance_and_peak():
    from scipy.signal import welch

    from tlp_tether_sim.model.waves import jonswap_spectrum

    hs, tp = 6.0, 10.0
    sea = WaveField.jonswap(hs, tp, depth=325.0, components=400, seed=5)
    t = np.arange(0.0, 20000.0, 0.25)
    eta = sea.elevation(t)
    m0 = 0.999 * np.trapezoid(jonswap_spectrum(np.linspace(0, 6, 60001), hs, tp),
                              np.linspace(0, 6, 60001))
    assert sea.variance == pytest.approx(m0, rel=1e-3)
    assert np.var(eta) == pytest.approx(m0, rel=0.03)  # one finite record
    f, pxx = welch(eta, fs=4.0, nperseg=8192)
    assert 2 * math.pi * f[np.argmax(pxx)] == pytest.approx(2 * math.pi / tp, rel=0.04)


def test_spectrum_choice_is_live_and_the_papers_presets_keep_pm():
    from tlp_tether_sim.model import Stepper, load_preset

    for name in ("tether", "lab_beam"):
        assert load_preset(name).spectrum == "pierson_moskowitz"
    s = Stepper(load_preset("tether", nodes=8))
    pm = s.waves.omega.copy()
    s.update(spectrum="jonswap", peak_period=16.0)  # Hs 15 m: Tp >= 15.5 s (steepness)
    assert not np.allclose(s.waves.omega, pm)
    assert s.waves.variance == pytest.approx(15.0**2 / 16 * 0.999, rel=5e-3)
    s.step()
    assert s.status == "running"


# ---- steady current ---------------------------------------------------------------------------
def _current_closed_form(p, q_line):
    """Tip deflection of EI v'''' - T v'' = q (uniform T and q) with v(0) = 0,
    EI v''(0) = K v'(0), v''(L) = 0 and T v'(L) - EI v'''(L) = 0 (free top, vertical T)."""
    ei, t, k, length = p.bending_stiffness, p.tension, p.base_spring_stiffness, p.length
    lam = math.sqrt(t / ei)
    sh, ch = math.sinh(lam * length), math.cosh(lam * length)
    # v = A + B x + C cosh(lam x) + D sinh(lam x) - q x^2 / (2T)
    rows = [[1, 0, 1, 0],
            [0, -k, ei * lam**2, -k * lam],                      # EI v''(0) - K v'(0) = q EI/T
            [0, 0, lam**2 * ch, lam**2 * sh],                     # v''(L) = q/T
            [0, t, 0, 0]]                                          # T v'(L) - EI v'''(L) = 0
    rhs = [0.0, q_line * ei / t, q_line / t, q_line * length]
    a, b, c, d = np.linalg.solve(np.array(rows, dtype=float), rhs)
    return a + b * length + c * ch + d * sh - q_line * length**2 / (2 * t)


def test_uniform_current_deflects_the_tether_as_a_tensioned_beam_under_uniform_load():
    from tlp_tether_sim.model import Stepper, load_preset

    errors = []
    for nodes in (50, 100):
        # no weight or buoyancy (gravity 0): uniform tension; fully submerged: uniform drag
        p = load_preset("tether", nodes=nodes, gravity=0.0, significant_wave_height=0.0,
                        current_speed=0.5, tension=1.0e6)
        s = Stepper(p)
        q_line = 0.5 * p.fluid_density * p.drag_coefficient * p.drag_diameter * 0.5 * 0.5
        want = _current_closed_form(p, q_line)
        errors.append(abs(s.q[-1] / want - 1))
        assert np.allclose(s.current_drag()[:-1], q_line * p.length / nodes, rtol=1e-12)
    assert errors[1] < 2e-5 and errors[1] < 0.35 * errors[0], errors  # measured 4.0e-6, x4
    # the current enters the dynamics too: the tether stays at its deflected rest
    s.advance(p.tension, steps=200)
    assert s.q[-1] / want == pytest.approx(1.0, abs=5e-3)


def test_current_profiles_power_and_table(tmp_path):
    from tlp_tether_sim.model import ParameterError, load_preset
    from tlp_tether_sim.model.current import current_velocities

    p = load_preset("tether", current_speed=1.2, current_profile="power")
    h = np.array([0.0, p.water_depth / 2, p.water_depth, p.water_depth + 5.0])
    assert current_velocities(p, h) == pytest.approx([0.0, 1.2 * 0.5 ** (1 / 7), 1.2, 0.0])
    table = tmp_path / "current.yaml"
    table.write_text("profile: [[0, 1.0], [100, 0.5], [300, 0.0]]\n")
    p = load_preset("tether", current_speed=-2.0, current_profile="table",
                    current_table=str(table))
    assert current_velocities(p, p.water_depth - np.array([0.0, 50.0, 200.0, 400.0])) == \
        pytest.approx([-2.0, -1.5, -0.5, 0.0])
    table.write_text("profile: [[10, 1.0], [5, 0.5]]\n")
    with pytest.raises(ParameterError, match="increase"):
        current_velocities(p, h)
    with pytest.raises(ParameterError, match="needs current_table"):
        current_velocities(load_preset("tether", current_profile="table", current_speed=1.0), h)


def test_modes_json_reports_the_static_deflection_under_current():
    import json

    from cli_helpers import cli  # the command's entry in-process (test_cli starts it whole)

    out = cli("modes", "--json", "--set", "current_speed=1.0")
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    assert report["static_tip_transverse_displacement_m"] > 0.05  # down-current
    out = cli("modes", "--json")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["static_tip_transverse_displacement_m"] == 0.0


def test_axial_wave_load_on_a_fixed_vertical_cylinder_is_the_froude_krylov_force():
    # one wave component; the tendon held at rest (q = 0): the axial wave forces on the nodes add
    # up to int rho A_f dw_x/dt dz = -rho A_f a w^2 (cosh k z2 - cosh k z1) / (k sinh k d) cos;
    # the cells' midpoint rule converges to it at second order
    from tlp_tether_sim.model import Stepper, load_preset

    def axial_wave_forces(p, t):
        s = Stepper(p)
        n = p.nodes
        out = np.zeros(2 * n)
        u = s.unit
        kernels.sea_kinematics(u.sea, s.scheme, u.scratch, t)
        kernels.residual(u.tether, u.scratch.kin, np.zeros(2 * n), np.zeros(2 * n),
                         np.zeros(2 * n), 0.0, 0.0, 0.0, out)
        return -(out[0::2] + s.beam.load[0::2]), s.waves

    base = load_preset("tether", significant_wave_height=6.0, wave_components=1,
                       axial_wave_load=True, drag_coefficient=0.0)
    z1, z2 = base.anchor_height, base.anchor_height + base.length
    for t in (0.0, 3.7, 11.1):
        errors = []
        for n in (100, 200, 400):
            wave, sea = axial_wave_forces(base.replace(nodes=n), t)
            (a,), (omega,), (phi,), (k,) = sea.amplitude, sea.omega, sea.phase, sea.k
            exact = (-base.fluid_density * base.displaced_area * a * omega**2
                     * (math.cosh(k * z2) - math.cosh(k * z1)) / (k * math.sinh(k * sea.depth))
                     * math.cos(phi - omega * t))
            errors.append(abs(wave.sum() / exact - 1.0))
        assert errors[-1] < 1e-3                                   # N = 400: 1e-3
        assert 3.5 < errors[0] / errors[1] < 4.5 and 3.5 < errors[1] / errors[2] < 4.5
    wave, _ = axial_wave_forces(base.replace(axial_wave_load=False, nodes=50), 3.7)
    assert np.all(wave == 0.0)  # the paper's model: none
