"""Analysis: fatigue against a hand count, spectra, reading runs back, the plot command."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tlp_tether_sim.analysis.fatigue import DNV_D_CATHODIC, miner_damage
from tlp_tether_sim.analysis.records import read_csv
from tlp_tether_sim.analysis.spectra import dominant_frequencies, psd

ROOT = Path(__file__).resolve().parents[1]


def test_miner_damage_of_a_constant_amplitude_history_by_hand():
    # 1000 full cycles of 100 MPa range about 200 MPa; t = 25 mm (no thickness correction)
    t = np.linspace(0, 1000, 1000 * 40 + 1)
    stress = 200e6 + 50e6 * np.sin(2 * np.pi * t)
    res = miner_damage(stress, duration=1000.0, thickness=0.025)
    n_fail = 10 ** 11.764 * 100.0 ** -3  # N < 1e6: slope 3 branch
    assert res.cycles == pytest.approx(1000, abs=1)
    assert res.max_range == pytest.approx(100e6, rel=1e-3)
    assert res.damage == pytest.approx(1000 / n_fail, rel=2e-3)
    assert "DNV-RP-C203" in res.curve


def test_sn_curve_is_continuous_at_the_knee_and_thickness_raises_damage():
    s_knee = (10 ** 11.764 / 1e6) ** (1 / 3)
    lo = DNV_D_CATHODIC.cycles_to_failure(np.array([s_knee * 1.00001]), 0.025)[0]
    hi = DNV_D_CATHODIC.cycles_to_failure(np.array([s_knee * 0.99999]), 0.025)[0]
    # the published log a values are rounded: continuous to 0.2 %
    assert lo == pytest.approx(1e6, rel=2e-3) and hi == pytest.approx(1e6, rel=2e-3)
    thin = DNV_D_CATHODIC.cycles_to_failure(np.array([50.0]), 0.025)[0]
    thick = DNV_D_CATHODIC.cycles_to_failure(np.array([50.0]), 0.030)[0]
    assert thick < thin


def test_dominant_frequency_of_a_two_tone_signal():
    t = np.arange(0, 600, 0.05)
    x = 2.0 * np.sin(2 * np.pi * 0.1 * t) + 0.5 * np.sin(2 * np.pi * 1.3 * t)
    f = dominant_frequencies(t, x, 2)
    assert f[0] == pytest.approx(0.1, abs=0.01) and f[1] == pytest.approx(1.3, abs=0.01)
    fr, p = psd(t, x)
    # Parseval: the PSD integrates to the variance
    assert np.trapezoid(p, fr) == pytest.approx(np.var(x), rel=0.05)


def test_plot_command_on_a_csv(tmp_path):
    csv = tmp_path / "run.csv"
    from cli_helpers import cli

    # the run through simulate's entry in-process (test_cli starts it whole); plot as a process
    assert cli("simulate", "--duration", "200", "--out", csv, cwd=ROOT).returncode == 0
    env_run = [sys.executable, "-m", "tlp_tether_sim"]
    out = subprocess.run(env_run + ["plot", str(csv), "--out", str(tmp_path / "fig")], check=True,
                         capture_output=True, text=True, cwd=ROOT, timeout=300).stdout
    for name in ("tip.png", "tension.png", "stress.png", "psd.png", "summary.json"):
        assert (tmp_path / "fig" / name).stat().st_size > 1000 or name == "summary.json"
    summary = json.loads((tmp_path / "fig" / "summary.json").read_text())
    rec = read_csv(csv)
    v = rec["tip_transverse_displacement"].values
    assert summary["tip_transverse_displacement"]["max_abs"] == pytest.approx(np.abs(v).max())
    assert summary["tip_transverse_displacement"]["rms"] == pytest.approx(np.std(v))
    assert "DNV-RP-C203" in summary["fatigue"]["curve"] and summary["fatigue"]["miner_damage"] > 0
    assert "Miner damage" in out and "dominant" in out
