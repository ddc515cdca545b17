"""Figures of a run (matplotlib, Agg): tip histories, tension, stress, PSDs."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .records import Record  # noqa: E402
from .spectra import psd  # noqa: E402


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_run(rec: Record, out_dir: str | Path, *, title: str = "") -> list[Path]:
    """Write tip.png, tension.png, stress.png and psd.png into ``out_dir``; return the paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    u, v = rec["tip_axial_displacement"], rec["tip_transverse_displacement"]
    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    ax[0].plot(u.time, u.values, lw=0.7)
    ax[0].set_ylabel("axial tip displacement u(L) [m]")
    ax[1].plot(v.time, v.values, lw=0.7, color="C1")
    ax[1].set_ylabel("transverse tip displacement v(L) [m]")
    ax[1].set_xlabel("time [s]")
    ax[0].set_title(title or "(a) axial, (b) transverse tip response")
    paths.append(_save(fig, out / "tip.png"))
    if "tension" in rec:
        t = rec["tension"]
        fig, ax = plt.subplots(figsize=(9, 3))
        ax.plot(t.time, t.values / 9810.0, lw=0.7, color="C2")
        ax.set_ylabel("end tension [t]")
        ax.set_xlabel("time [s]")
        paths.append(_save(fig, out / "tension.png"))
    fig, ax = plt.subplots(figsize=(9, 3.5))
    for name, label in (("max_total_stress", "total"), ("max_bending_stress", "bending"),
                        ("max_axial_stress", "axial")):
        if name in rec:
            s = rec[name]
            ax.plot(s.time, s.values / 1e6, lw=0.7, label=label)
    ax.set_ylabel("max stress over the length [MPa]")
    ax.set_xlabel("time [s]")
    ax.legend()
    paths.append(_save(fig, out / "stress.png"))
    fig, ax = plt.subplots(2, 1, figsize=(9, 6))
    for a, s, label in ((ax[0], u, "axial u(L)"), (ax[1], v, "transverse v(L)")):
        f, p = psd(s.time, s.values)
        a.semilogy(f[1:], p[1:], lw=0.8)
        a.set_ylabel(f"PSD of {label} [m^2/Hz]")
        a.set_xlabel("frequency [Hz]")
    paths.append(_save(fig, out / "psd.png"))
    return paths
