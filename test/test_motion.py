"""The top connector following the platform (``top_boundary: motion``) against closed forms."""

import math

import numpy as np
import pytest
from scipy import integrate

from tlp_tether_sim.model import Beam, Stepper, kernels, load_preset, natural_frequencies
from tlp_tether_sim.model.motion import HarmonicMotion, RaoMotion, RaoTable
from tlp_tether_sim.model.stepper import RECORD_COLUMNS

COL = {name: i for i, name in enumerate(RECORD_COLUMNS)}


def calm_motion(**changes):
    """The tether, calm sea, top held by the platform."""
    return load_preset("tether", significant_wave_height=0.0, top_boundary="motion", **changes)


def taut_string(p, top_offset: float, heave: float = 0.0, iterations: int = 50):
    """(top tension T_L, horizontal force H) of the extensible string with a uniform net axial
    load: T(x) = T_L + w (L - x), slope H / T(x), top held at ``heave`` above its neutral
    height and ``top_offset`` sideways. Small slopes, bending neglected."""
    length, ea = p.length, p.axial_stiffness
    w = (p.fluid_density * p.displaced_area - p.mass_per_length) * p.gravity  # net buoyancy [N/m]
    assert p.submerged_length == length  # the formula's uniform load
    t_top = p.tension
    for _ in range(iterations):
        flex = integrate.quad(lambda x: 1.0 / (t_top + w * (length - x)), 0.0, length)[0]
        h = top_offset / flex
        slope2 = integrate.quad(lambda x: (h / (t_top + w * (length - x))) ** 2, 0.0, length)[0]
        # height of the top = stretch - shortening by the slope: (T_L - T0) L / EA - int v'^2/2
        t_top = p.tension + ea / length * (heave + 0.5 * slope2)
    return t_top, h


def test_slow_surge_offset_matches_the_taut_string():
    # a 10 m offset reached a quarter period into a 4000 s surge: quasi-static
    p = calm_motion(surge_amplitude=10.0, surge_frequency=2 * math.pi / 4000.0)
    rec = Stepper(p).advance(steps=int(round(1000.0 / p.time_step)))
    t_top, h = taut_string(p, 10.0)
    assert t_top > 1.5 * p.tension  # the stretch matters: a real check of EA
    assert rec[-1, COL["tension"]] == pytest.approx(t_top, rel=0.01)
    assert rec[-1, COL["top_force_x"]] == pytest.approx(-h, rel=0.01)
    assert rec[-1, COL["top_force_z"]] == pytest.approx(-t_top, rel=0.01)


def test_set_down_keeps_the_tension():
    # heave the connector down by the geometric set-down of the offset: the tension stays T0
    p = calm_motion()
    s = Stepper(p)
    w = (p.fluid_density * p.displaced_area - p.mass_per_length) * p.gravity
    tension = lambda x: p.tension + w * (p.length - x)  # noqa: E731  T(x) at T_L = T0
    h0 = 1.0 / integrate.quad(lambda x: 1.0 / tension(x), 0.0, p.length)[0]  # H per metre
    c = 0.5 * h0**2 * integrate.quad(lambda x: tension(x) ** -2, 0.0, p.length)[0]  # c x^2
    omega, a = 2 * math.pi / 4000.0, 10.0
    t = p.time_step * np.arange(1, int(round(1000.0 / p.time_step)) + 1)
    x, xd = a * np.sin(omega * t), a * omega * np.cos(omega * t)
    xdd = -(omega**2) * x
    motion = np.zeros((t.size, 8))
    motion[:, 0:3] = np.column_stack([x, xd, xdd])
    motion[:, 3:6] = np.column_stack([-c * x**2, -2 * c * x * xd, -2 * c * (xd**2 + x * xdd)])
    rec = s.advance(motion=motion)
    t_fixed, _ = taut_string(p, 10.0)
    assert abs(rec[-1, COL["tension"]] - p.tension) < 0.01 * (t_fixed - p.tension)
    assert c * a**2 == pytest.approx(0.192, rel=0.02)  # ~ x^2 / 2L for the straight string


def test_quasi_static_heave_changes_the_tension_by_ea_over_l():
    amplitude = 0.05
    p = calm_motion(heave_amplitude=amplitude, heave_frequency=2 * math.pi / 100.0)
    rec = Stepper(p).advance(steps=int(round(100.0 / p.time_step)))
    heave = amplitude * np.sin(2 * math.pi / 100.0 * rec[:, COL["time"]])
    expected = p.tension + p.axial_stiffness / p.length * heave
    scale = p.axial_stiffness / p.length * amplitude
    assert np.max(np.abs(rec[:, COL["tension"]] - expected)) < 0.01 * scale
    assert np.allclose(rec[:, COL["top_force_z"]], -rec[:, COL["tension"]], rtol=1e-6)


def test_modes_in_motion_are_fixed_fixed_and_heave_resonates_there():
    p = calm_motion(nodes=20)
    modes = natural_frequencies(Beam.from_parameters(p), p.tension)
    c = math.sqrt(p.axial_stiffness / p.mass_per_length)
    f1 = modes.axial_hz[0]
    assert f1 == pytest.approx(c / (2 * p.length), rel=0.005)  # fixed-fixed, not fixed-free
    free = natural_frequencies(Beam.from_parameters(p.replace(top_boundary="force")), p.tension)
    assert free.axial_hz[0] < 0.6 * f1

    def tension_amplitude(ratio: float) -> float:
        omega = 2 * math.pi * f1 * ratio
        q = p.replace(time_step=1.0 / (40 * f1), heave_amplitude=1e-4, heave_frequency=omega)
        rec = Stepper(q).advance(steps=40 * 40)
        swing = rec[-400:, COL["tension"]]
        return float(swing.max() - swing.min())

    at = tension_amplitude(1.0)
    assert at > 5 * tension_amplitude(0.85)
    assert at > 5 * tension_amplitude(1.15)


def test_top_flex_joint_shares_the_rotation_with_the_tensioned_beam():
    # a slow pitch theta: the tendon's end turns by phi with K (theta - phi) = sqrt(T EI) phi
    # (a long tensioned beam's end rotational stiffness), so the joint angle phi - theta is
    # -theta sqrt(T EI) / (K + sqrt(T EI))
    base = calm_motion(nodes=300)
    k_beam = math.sqrt(base.tension * base.bending_stiffness)
    theta = 0.02
    for stiffness, expected in ((k_beam, -0.5 * theta), (0.0, -theta), (math.inf, 0.0)):
        p = base.replace(top_spring_stiffness=stiffness, pitch_amplitude=theta,
                         pitch_frequency=2 * math.pi / 400.0)
        rec = Stepper(p).advance(steps=int(round(100.0 / p.time_step)))
        assert rec[-1, COL["top_rotation"]] == pytest.approx(expected, abs=0.03 * theta)


def test_rao_moves_the_top_by_the_rao_times_the_wave_with_its_phase(tmp_path):
    rao = tmp_path / "rao.yaml"
    rao.write_text("source: a test table\n"
                   "surge: [[0.0, 0.5, 30.0], [3.0, 0.5, 30.0]]\n"
                   "heave: [[0.0, 0.1, -45.0], [3.0, 0.1, -45.0]]\n")
    p = load_preset("tether", significant_wave_height=4.0, wave_components=1,
                    top_boundary="motion", motion_source="rao", rao_file=str(rao))
    s = Stepper(p)
    (a,), (omega,), (phi,) = s.waves.amplitude, s.waves.omega, s.waves.phase
    rec = s.advance(steps=2000)
    t = rec[:, COL["time"]]
    surge = 0.5 * a * np.cos(omega * t - phi + math.radians(30.0))
    neutral = s.neutral_top[::-1]
    assert np.allclose(rec[:, COL["tip_transverse_displacement"]] - neutral[0], surge,
                       atol=1e-12)
    heave = 0.1 * a * np.cos(omega * t - phi - math.radians(45.0))
    assert np.allclose(rec[:, COL["tip_axial_displacement"]] - neutral[1], heave, atol=1e-12)
    # and the wave elevation the tendon sees is that same component
    assert np.allclose(rec[:, COL["wave_elevation"]], a * np.cos(omega * t - phi), atol=1e-9)


def test_rao_table_errors_name_the_file_and_the_problem(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("surge: [[1.0, 0.5, 0.0], [0.5, 0.5, 0.0]]\n")
    with pytest.raises(Exception, match="rao_file.*increase strictly"):
        RaoTable.load(bad)
    bad.write_text("yaw: [[1.0, 0.5, 0.0]]\n")
    with pytest.raises(Exception, match="unknown key"):
        RaoTable.load(bad)


def test_harmonic_drive_rates_are_the_derivatives():
    m = HarmonicMotion((2.0, 0.5, 0.01), (0.3, 0.7, 0.2), (0.1, -0.4, 1.0))
    t = np.linspace(0.0, 50.0, 2001)
    d = m.drive(t)
    for value, rate in ((1, 2), (2, 3), (4, 5), (5, 6), (7, 8)):
        slope = np.gradient(d[:, value], t)[1:-1]  # central differences
        assert np.allclose(slope, d[1:-1, rate], atol=1e-3 * np.abs(d[:, rate]).max())
    r = RaoMotion(np.array([0.5]), np.array([0.2]), np.array([[1.0 + 0j], [0j], [0j]]))
    dr = r.drive(t)
    assert np.allclose(np.gradient(dr[:, 2], t)[1:-1], dr[1:-1, 3], atol=1e-3)


def test_motion_step_by_step_equals_advance_and_tension_is_not_an_input():
    p = load_preset("tether", nodes=10, significant_wave_height=8.0, top_boundary="motion",
                    top_spring_stiffness=1e8, surge_amplitude=3.0, surge_frequency=0.3,
                    heave_amplitude=0.2, heave_frequency=0.5, pitch_amplitude=0.01,
                    pitch_frequency=0.2)
    rec = Stepper(p).advance(steps=300)
    s = Stepper(p)
    for _ in range(300):
        s.step()
    assert s.tip.transverse == pytest.approx(rec[-1, COL["tip_transverse_displacement"]],
                                             rel=1e-12)
    assert s.top_tension == pytest.approx(rec[-1, COL["tension"]], rel=1e-9)
    assert s.platform_force[0] == pytest.approx(rec[-1, COL["top_force_x"]], rel=1e-9)
    with pytest.raises(ValueError, match="motion"):
        s.step(p.tension * 1.1)
    topic = Stepper(p.replace(motion_source="topic"))
    with pytest.raises(ValueError, match="topic"):
        topic.advance(steps=3)


def test_sampled_motion_interpolates_refuses_and_holds():
    from tlp_tether_sim.model.motion import SampledMotion

    m = SampledMotion(keep=1000)
    rate = 50.0  # Hz, a motion sensor
    ts = np.arange(0.0, 20.0, 1.0 / rate)
    omega = 0.6
    for t in ts:
        assert m.add(t, 2.0 * math.sin(omega * t), 0.0, 0.01 * math.cos(omega * t)) is None
    assert m.add(ts[-1], 0.0, 0.0, 0.0) is not None          # not after the last one
    assert m.add(ts[-1] + 1.0, math.nan, 0.0, 0.0) is not None  # non-finite
    assert m.refused == 2
    t = np.linspace(5.0, 15.0, 777)  # between samples: the integrator's steps
    d = m.drive(t)
    assert np.allclose(d[:, 1], 2.0 * np.sin(omega * t), atol=2e-6)          # Catmull-Rom O(h^3)
    assert np.allclose(d[:, 2], 2.0 * omega * np.cos(omega * t), atol=2e-4)
    assert np.allclose(d[:, 3], -2.0 * omega**2 * np.sin(omega * t), atol=2e-2)
    assert np.allclose(d[:, 7], 0.01 * np.cos(omega * t), atol=1e-8)
    held = m.drive([ts[-1] + 5.0])[0]
    assert held[1] == pytest.approx(2.0 * math.sin(omega * ts[-1])) and held[2] == 0.0


def test_the_example_rao_table_loads_and_drives_the_tether():
    from tlp_tether_sim.model.presets import config_dir

    table = RaoTable.load(config_dir() / "rao_example.yaml")
    assert "illustrative" in table.source
    assert abs(table.at("surge", np.array([0.05]))[0]) == pytest.approx(1.0)
    p = load_preset("tether", top_boundary="motion", motion_source="rao",
                    rao_file=str(config_dir() / "rao_example.yaml"))
    rec = Stepper(p).advance(steps=500)
    assert np.ptp(rec[:, COL["tip_transverse_displacement"]]) > 0.5  # Hs 15 m moves the top


def test_motion_limiter_turns_a_jump_into_a_ramp():
    from tlp_tether_sim.model.motion import MotionLimiter

    lim, dt = MotionLimiter(speed=5.0, pitch_rate=0.2), 0.02
    wanted = np.zeros(9)
    wanted[1], wanted[7] = 1.5, 0.1  # surge 1.5 m and pitch 0.1 rad at once
    rows = [lim.limit(wanted, dt) for _ in range(40)]
    surge = np.array([r[1] for r in rows])
    assert np.allclose(np.diff(surge[:14]), 5.0 * dt)  # 5 m/s until it is there
    assert surge[-1] == pytest.approx(1.5) and rows[-1][2] == 0.0
    assert rows[10][7] == pytest.approx(11 * 0.2 * dt)    # pitch at 0.2 rad/s
    assert 24 <= lim.limited <= 25  # pitch takes 25 steps (the last may fit), counted once
    p = calm_motion(motion_source="topic")
    s = Stepper(p)
    for r in rows:  # the tendon under the ramp: no buckling, the top where it was sent
        s.step(motion=r[1:])
    assert s.tip.transverse - s.neutral_top[1] == pytest.approx(1.5)


def test_a_live_frequency_change_continues_the_harmonic_without_a_jump():
    # 5 cm of heave at 1 rad/s, then 2 rad/s: with the phase kept, the connector moves at most
    # a w dt in the step of the change (before, it jumped by up to 2a and buckled the tendon)
    p = calm_motion(heave_amplitude=0.05, heave_frequency=1.0)
    s = Stepper(p)
    for _ in range(200):
        s.step()
    before = s.drive[kernels.DRIVE_HEAVE]
    s.update(heave_frequency=2.0)
    s.step()
    assert abs(s.drive[kernels.DRIVE_HEAVE] - before) <= 0.05 * 2.0 * p.time_step
    heave = []
    for _ in range(1000):
        s.step()
        heave.append(s.drive[kernels.DRIVE_HEAVE])
    assert s.status == "running", s.message
    # and it is the new frequency from there on: the heave's rate over the next 20 s is a w
    heave = np.array(heave)
    assert np.max(np.abs(np.diff(heave))) / p.time_step == pytest.approx(0.1, rel=0.01)
    # a change of the phase itself is taken as asked (a jump, for the node's limiter to ramp)
    s.update(heave_phase=1.0, heave_frequency=1.0)
    assert s.source.phase[1] == 1.0


def test_heave_is_limited_to_a_speed_whose_stress_wave_cannot_unload_the_tendon():
    from tlp_tether_sim.model.motion import HEAVE_WAVE_SHARE, MotionLimiter, heave_speed_limit

    p = calm_motion(motion_source="topic")
    # the closed form: this tendon is buoyant under water, so its static tension is least at
    # the still water level, T less the weight of the dry part; over A, a share of it over
    # 2 rho c
    assert p.fluid_density * p.displaced_area > p.mass_per_length
    least = p.tension - p.mass_per_length * p.gravity * (p.length - p.submerged_length)
    expected = least / p.area * HEAVE_WAVE_SHARE / (2.0 * math.sqrt(p.youngs_modulus * p.density))
    assert heave_speed_limit(p) == pytest.approx(expected, rel=1e-12)
    assert 0.5 < expected < 2.0  # about 1 m/s for this tendon

    def heave_down(limiter):  # 10 cm down at once: 40 % of the tension, quasi-statically
        s = Stepper(p)
        limiter.reset(s.drive)
        wanted = s.drive
        wanted[kernels.DRIVE_HEAVE] = -0.1
        try:
            for _ in range(300):
                s.step(motion=limiter.limit(wanted, p.time_step)[1:])
        except Exception:
            pass
        return s

    s = heave_down(MotionLimiter(5.0, 0.2, heave_speed_limit(p)))
    assert s.status == "running", s.message
    assert s.drive[kernels.DRIVE_HEAVE] == pytest.approx(-0.1)
    s = heave_down(MotionLimiter(5.0, 0.2))  # at the surge limit, 5 m/s: the tendon buckles
    assert s.status == "failed" and "compression" in s.message


def test_ramp_factor_is_a_smooth_build_up():
    ramp = 20.0
    t = np.linspace(-1.0, 25.0, 2601)
    r = np.array([kernels.ramp_factor(x, ramp) for x in t])
    assert r[t <= 0].max() == 0.0 and r[t >= ramp].min() == 1.0
    assert kernels.ramp_factor(ramp / 2, ramp) == pytest.approx(0.5, abs=1e-15)
    assert np.all(np.diff(r) >= 0.0)
    rate = np.gradient(r, t)  # no jump in the rate or its derivative at either end
    curvature = np.gradient(rate, t)
    for end in (0.0, ramp):
        near = np.abs(t - end) < 0.05
        assert np.abs(rate[near]).max() < 1e-4 and np.abs(curvature[near]).max() < 2e-3
    assert rate.max() == pytest.approx(1.875 / ramp, rel=1e-4)  # 30/16 at the middle


def test_ramped_motion_rates_are_the_derivatives_of_the_ramped_motion():
    from tlp_tether_sim.model.motion import ramped
    motion = HarmonicMotion((2.0, 0.3, 0.01), (0.6, 0.9, 0.7), (0.4, 1.0, -0.5))
    t = np.linspace(0.0, 12.0, 12001)
    d = ramped(motion.states(t), t, 10.0)
    dt = t[1] - t[0]
    for k in range(3):
        for order in (0, 1):
            scale = np.abs(d[:, k, order + 1]).max()
            slope = np.gradient(d[:, k, order], dt)
            assert np.abs(slope - d[:, k, order + 1])[1:-1].max() < 1e-5 * scale
    assert np.all(d[0] == 0.0)
    late = t >= 10.0
    np.testing.assert_array_equal(d[late], motion.states(t[late]))


def test_ramp_builds_up_the_waves_but_not_the_current():
    p = load_preset("tether", nodes=20, significant_wave_height=6.0)
    ramp = 10.0
    plain = Stepper(p).advance(p.tension, steps=750)
    built = Stepper(p.replace(ramp_time=ramp)).advance(p.tension, steps=750)
    t = plain.time
    r = np.array([kernels.ramp_factor(x, ramp) for x in t])
    np.testing.assert_allclose(built.wave_elevation, r * plain.wave_elevation, rtol=0,
                               atol=1e-12)
    # a current alone (calm sea) is not ramped: the same run with and without a ramp
    calm = p.replace(significant_wave_height=0.0, current_speed=1.0)
    a = Stepper(calm).advance(calm.tension, steps=200)
    b = Stepper(calm.replace(ramp_time=ramp)).advance(calm.tension, steps=200)
    np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-9)  # rounding of r w + (1 - r) w
    assert np.abs(a.tip_transverse_displacement).max() > 0.1  # the current does move it


def test_a_built_up_start_does_not_ring_the_axial_modes():
    # an impulsive start of the platform's RAO motion rings the tendon's undamped axial modes
    # for minutes (a tension ripple in every extreme and every fatigue cycle, and twice the
    # Newton iterations); the shipped build-up removes it. Ripple: rms of the second difference
    # of the top tension, 40 to 60 s
    ripple, iterations = {}, {}
    for ramp in (0.0, 20.0):
        p = load_preset("tlp_tendon", nodes=14, ramp_time=ramp)
        s = Stepper(p)
        tension = s.advance(steps=3000).tension[2000:]
        ripple[ramp] = np.sqrt(np.mean(np.diff(tension, 2) ** 2))
        iterations[ramp] = s.iterations / 3000
    assert load_preset("tlp_tendon").ramp_time == 20.0
    assert ripple[20.0] < 0.05 * ripple[0.0]  # measured 313 N against 12.4 kN
    assert iterations[20.0] < 1.1 < 1.9 < iterations[0.0]  # measured 1.02 and 2.09


@pytest.mark.parametrize("frequency, time_step", [(2.0, None), (3.95, 0.004)])
def test_connector_reaction_under_a_harmonic_heave_is_the_rods_at_its_own_time(frequency,
                                                                               time_step):
    # The continuous rod fixed at the anchor, its top heaved by a sin(w t): u = a sin(k x) /
    # sin(k L) sin(w t), k = w sqrt(m / EA), so the connector's force on the tendon is
    # T0 + a EA k cot(k L) sin(w t) (the tip mass rides with the platform here). At 2 Hz with
    # the default step, and at the first axial mode of the free top (3.95 Hz) with a step
    # fine enough for the scheme's own dispersion (0.4 % at 50 steps a period): the tension
    # stamped t_n+1 is the reaction at t_n+1 (the generalized-alpha time read -6.8 deg and
    # -3.4 deg there). Started on the rod's steady state, so no free vibration rings.
    a, w = 1e-3, 2 * math.pi * frequency
    changes = {"time_step": time_step} if time_step else {}
    p = calm_motion(heave_amplitude=a, heave_frequency=w, **changes)
    s = Stepper(p)
    k = w * math.sqrt(p.mass_per_length / p.axial_stiffness)
    x = np.arange(1, p.nodes + 1) * p.length / p.nodes
    qd = s.qd.copy()
    qd[0::2] = a * w * np.sin(k * x) / math.sin(k * p.length)
    s.set_state(s.q.copy(), qd)
    assert s.top_tension == pytest.approx(p.tension, rel=1e-9)  # before the first step too
    assert s.platform_force[1] == pytest.approx(-p.tension, rel=1e-9)
    rec = s.advance(steps=int(round(40.0 / frequency / p.time_step)))
    t = rec[:, COL["time"]]
    fit = np.linalg.lstsq(np.column_stack([np.ones_like(t), np.sin(w * t), np.cos(w * t)]),
                          rec[:, COL["tension"]], rcond=None)[0]
    exact = a * p.axial_stiffness * k / math.tan(k * p.length)
    assert math.hypot(fit[1], fit[2]) == pytest.approx(abs(exact), rel=0.005)
    assert abs(math.degrees(math.atan2(fit[2], fit[1] * math.copysign(1.0, exact)))) <= 0.5
    assert np.allclose(rec[:, COL["top_force_z"]], -rec[:, COL["tension"]], rtol=1e-6)


def test_motion_reference_anchor_holds_the_connector_above_the_anchor_against_the_current():
    # free_top (the default): the neutral connector is where a free top drifts in a 1 m/s
    # current, with no horizontal force; anchor: straight above the anchor, and the connector
    # holds the tendon with the string's share of the drag, H = C - F(L), where the static
    # tension T(x) carries T v' = C - F(x) (F the drag integrated from the anchor) and
    # v(0) = v(L) = 0 gives C = int F / T dx / int dx / T
    from tlp_tether_sim.model.statics import static_axial_force

    base = dict(current_speed=1.0, current_profile="uniform")
    free = Stepper(calm_motion(**base))
    assert free.neutral_top[1] > 0.5 and abs(free.platform_force[0]) < 1e-6 * free.tension
    s = Stepper(calm_motion(motion_reference="anchor", **base))
    p = s.params
    assert s.neutral_top[1] == 0.0 and s.neutral_top[0] == free.neutral_top[0]
    x = s.beam.x[1:]
    drag = s.current_drag()  # per node [N]
    big_f = np.cumsum(drag)  # drag between the anchor and each node
    t = static_axial_force(p, x)
    c = np.sum(big_f / t) / np.sum(1.0 / t)
    expected = c - big_f[-1]  # the connector's horizontal force on the tendon's top
    assert s.platform_force[0] == pytest.approx(-expected, rel=0.03)  # 1.6 % (bending)
    rec = s.advance(steps=200)  # at rest: it stays there
    assert np.allclose(rec[:, COL["top_force_x"]], s.platform_force[0], rtol=1e-3)
    assert np.max(np.abs(rec[:, COL["tip_transverse_displacement"]])) < 1e-9


# ---- the sampled pose in 3-D ------------------------------------------------------------------
def test_the_axis_tilt_of_a_quaternion_against_closed_forms():
    from scipy.spatial.transform import Rotation

    from tlp_tether_sim.model.motion import axis_tilt

    for roll, pitch, yaw in ((0.0, 0.1, 0.0), (0.1, 0.0, 0.0), (0.07, -0.12, 0.0),
                             (0.0, 0.08, math.pi / 2), (0.03, 0.05, -2.0)):
        q = Rotation.from_euler("ZYX", [yaw, pitch, roll]).as_quat()  # (x, y, z, w)
        e = Rotation.from_quat(q).apply([0.0, 0.0, 1.0])  # the connector's axis
        got_pitch, got_roll = axis_tilt(*q)
        assert got_pitch == pytest.approx(math.atan2(e[0], e[2]), abs=1e-15)
        assert got_roll == pytest.approx(math.atan2(-e[1], e[2]), abs=1e-15)
        if yaw == 0.0:  # the roll-pitch-yaw pitch exactly, the roll to second order
            assert got_pitch == pytest.approx(pitch, abs=1e-15)
            assert abs(got_roll - roll) <= abs(roll) * pitch**2 / 2 * 1.01 + 1e-16
    # 90 deg of yaw turns a pitch into a roll towards +y
    got = axis_tilt(*Rotation.from_euler("ZYX", [math.pi / 2, 0.08, 0.0]).as_quat())
    assert got == pytest.approx((0.0, -0.08), abs=1e-15)


def test_sampled_sway_and_roll_interpolate_and_ramp_like_surge_and_pitch():
    from tlp_tether_sim.control.motion_guard import MotionGuard
    from tlp_tether_sim.model.motion import MotionLimiter, SampledMotion

    m = SampledMotion(keep=1000)
    ts = np.arange(0.0, 20.0, 0.02)
    omega = 0.6
    for t in ts:  # the same signal in sway and roll as in surge and pitch
        s, c = 2.0 * math.sin(omega * t), 0.01 * math.cos(omega * t)
        assert m.add(t, s, 0.0, c, sway=s, roll=c) is None
    assert m.add(ts[-1] + 1.0, 0.0, 0.0, 0.0, roll=math.nan) is not None
    d = m.drive(np.linspace(5.0, 15.0, 333))
    assert np.array_equal(d[:, kernels.DRIVE_SWAY], d[:, kernels.DRIVE_SURGE])
    assert np.array_equal(d[:, kernels.DRIVE_SWAY_RATE], d[:, kernels.DRIVE_SURGE_RATE])
    assert np.array_equal(d[:, kernels.DRIVE_SWAY_ACCELERATION],
                          d[:, kernels.DRIVE_SURGE_ACCELERATION])
    assert np.array_equal(d[:, kernels.DRIVE_ROLL], d[:, kernels.DRIVE_PITCH])
    assert np.array_equal(d[:, kernels.DRIVE_ROLL_RATE], d[:, kernels.DRIVE_PITCH_RATE])

    lim, dt = MotionLimiter(speed=5.0, pitch_rate=0.2), 0.02
    wanted = np.zeros(kernels.DRIVE_COLUMNS)
    wanted[kernels.DRIVE_SWAY], wanted[kernels.DRIVE_ROLL] = -1.5, 0.1
    rows = np.array([lim.limit(wanted, dt) for _ in range(40)])
    assert np.allclose(np.diff(rows[:14, kernels.DRIVE_SWAY]), -5.0 * dt)  # 5 m/s
    assert rows[10, kernels.DRIVE_ROLL] == pytest.approx(11 * 0.2 * dt)    # 0.2 rad/s
    assert rows[-1, kernels.DRIVE_SWAY] == -1.5 and rows[-1, kernels.DRIVE_ROLL] == 0.1

    # the tendon's guard sees the set-down of an offset in any horizontal direction
    g = MotionGuard(calm_motion(motion_source="topic"))
    surge, sway = np.zeros(kernels.DRIVE_COLUMNS), np.zeros(kernels.DRIVE_COLUMNS)
    surge[kernels.DRIVE_SURGE], sway[kernels.DRIVE_SWAY] = 3.0, 3.0
    assert g.stretch(sway) == g.stretch(surge) == pytest.approx(9.0 / (2.0 * g.length))
