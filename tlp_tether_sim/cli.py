"""Command line: ``python -m tlp_tether_sim {modes,simulate,...}`` (offline, no ROS needed).

Every model parameter can be set by the name it has in the YAML files, ``--set NAME=VALUE``
(SI units, see README); ``--nodes N`` is a shorthand for ``--set nodes=N``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

import numpy as np

from ._version import __version__
from .arguments import OneLineParser
from .errors import ParameterError, SimulationError
from .files import parse_scalar

# The model (numba, scipy) is imported by the commands that run it, after the arguments are
# parsed: ``--help``, a bad option and the commands without the model start in a fraction of
# the second the model's imports take (README, *Start-up*).
if TYPE_CHECKING:
    from .model import TetherParameters
    from .model.layout import Layout


def _number(kind: type, *, low: float, high: float = math.inf, low_open: bool = False):
    """An argparse ``type`` for a finite number in a range; argparse then exits 2 naming the
    option, the value and the range."""
    def convert(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a {kind.__name__}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"{text} is not a finite number")
        below = value <= low if low_open else value < low
        if below or value > high:
            left = "(" if low_open else "["
            right = ")" if math.isinf(high) else "]"
            raise argparse.ArgumentTypeError(f"{text} is outside {left}{low:g}, {high:g}{right}")
        return value
    convert.__name__ = kind.__name__  # argparse names the type in its messages
    return convert


FINITE = _number(float, low=-math.inf)
POSITIVE = _number(float, low=0.0, low_open=True)
NON_NEGATIVE = _number(float, low=0.0)
COUNT = _number(int, low=1)


def parse_sets(items: Sequence[str]) -> dict[str, Any]:
    """``["nodes=50", "base_spring_stiffness=.inf"]`` -> ``{"nodes": 50, ...}`` (YAML scalars)."""
    out: dict[str, Any] = {}
    for item in items:
        name, sep, text = item.partition("=")
        if not sep or not name:
            raise ParameterError(f"--set expects NAME=VALUE, got {item!r}")
        out[name.strip()] = (parse_scalar(text, f"--set {name.strip()}") if text.strip()
                             else text)
    return out


def _model_changes(args: argparse.Namespace) -> dict[str, Any]:
    """The ``--set`` and ``--nodes`` overrides by parameter name."""
    changes = parse_sets(args.set or [])
    if getattr(args, "nodes", None) is not None:
        changes["nodes"] = args.nodes
    if getattr(args, "heading", None) is not None:
        changes["wave_heading"] = args.heading
    return changes


def load_params(args: argparse.Namespace) -> TetherParameters:
    """Parameters from ``--config`` (or ``--preset``), ``--set`` and ``--nodes``."""
    from .model import load_parameter_file
    from .model.presets import preset_path

    path = args.config or preset_path(args.preset)
    return load_parameter_file(path, _model_changes(args))


def _add_model_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", type=Path, help="ROS 2 parameter file (e.g. config/tether.yaml)")
    p.add_argument("--preset", default="tether", help="preset name when --config is not given "
                   "(tether, lab_beam)")
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="override a parameter by its YAML name, SI units (repeatable)")
    p.add_argument("--nodes", type=COUNT, help="shorthand for --set nodes=N")


def modes_report(params: TetherParameters, count: int = 5) -> dict[str, Any]:
    """Static tip stretch and the lowest natural frequencies, as the JSON of ``modes --json``."""
    from .model import Beam, natural_frequencies
    from .model.current import current_drag
    from .model.statics import static_equilibrium
    from .writers import json_safe, provenance

    beam = Beam.from_parameters(params)
    modes = natural_frequencies(beam, params.tension)
    if not np.all(np.isfinite(modes.transverse_hz[:count])):
        from .model import kernels
        from .model.diagnosis import likely_input

        raise SimulationError("the tendon has no stable static state: its lowest transverse "
                              "frequencies are not real (it buckles under its weight); "
                              + likely_input(kernels.BUCKLED, params))
    static = static_equilibrium(beam, params.tension, lateral=current_drag(params, beam))
    return json_safe({
        **provenance(params),
        "static_tip_axial_displacement_m": float(modes.static[-2]),
        "static_tip_transverse_displacement_m": float(static[-1]),
        "transverse_frequencies_hz": [float(f) for f in modes.transverse_hz[:count]],
        "axial_frequencies_hz": [float(f) for f in modes.axial_hz[:count]],
        "nodes": params.nodes,
    })


def platform_report(layout: "Layout", path: str, pretension: str = "nominal"
                    ) -> dict[str, Any]:
    """The coupled platform's linear modes of ``layout`` read from ``path``
    (``modes --layout``), linearised about the tendons' ``pretension`` tensions ('nominal'
    or 'static', :data:`~.model.coupled_platform.PRETENSIONS`)."""
    from .model.coupled_platform import PRETENSIONS, at_tensions, platform_modes, static_tensions
    from .model.hull import Hull

    if pretension not in PRETENSIONS:
        raise ParameterError(f"--pretension {pretension!r}; allowed: {', '.join(PRETENSIONS)}")
    if layout.hull is None:
        raise ParameterError(f"layout {path!r} names no hull: no platform to analyse")
    from .model.tendon_stiffness import DOFS, METHODS, layout_stiffness

    hull = Hull.load(layout.hull)
    if pretension == "static":  # every linearisation about the coupled static equilibrium
        layout = at_tensions(layout, static_tensions(hull, layout))
    m = platform_modes(hull, layout)

    def per_dof(values) -> dict[str, float]:
        return dict(zip(DOFS, map(float, values)))

    return {"layout": layout.name, "hull": str(layout.hull), "tendons": len(layout.tendons),
            "dofs": list(DOFS),
            "platform_periods_s": per_dof(m.periods),
            "platform_periods_quasi_static_tendons_s": per_dof(m.quasi_static_periods),
            "platform_periods_massless_tendons_s": per_dof(m.massless_periods),
            "tendon_share_of_restoring": per_dof(m.tendon_share),
            "excess_buoyancy_n": m.excess_buoyancy, "pretension_n": m.pretension,
            "pretension_basis": pretension,
            "tendon_tensions_n": {t.name: t.params.tension for t in layout.tendons},
            "tendon_stiffness_6x6": {"dofs": list(DOFS), **{
                method: layout_stiffness(layout, method).tolist() for method in METHODS}}}


def cmd_modes(args: argparse.Namespace) -> int:
    if args.layout:  # the layout's base is the tendon; its hull the platform
        from .model.layout import Layout

        if args.without:  # the damaged condition: the coupled statics without the tendons
            from .model.damaged import damaged_condition

            layout = Layout.load(args.layout, _model_changes(args), platform="coupled")
            damaged = damaged_condition(layout, tuple(args.without))
            params = layout.base
            platform = platform_report(layout.without(*args.without), args.layout,
                                       args.pretension)
            platform["damaged"] = damaged.to_dict()
        else:
            layout = Layout.load(args.layout, _model_changes(args), platform="prescribed")
            params, platform = layout.base, platform_report(layout, args.layout,
                                                            args.pretension)
    elif args.without:
        raise ParameterError("--without needs --layout (a layout file with a hull)")
    else:
        params, platform = load_params(args), None
    report = modes_report(params, args.count)
    if platform is not None:
        report["platform"] = platform
    if args.json:
        json.dump(report, sys.stdout, indent=2, allow_nan=False)
        print()
        return 0
    print(f"tether: L = {params.length:g} m, N = {params.nodes}, T = {params.tension:.6g} N")
    print(f"static tip axial displacement: {report['static_tip_axial_displacement_m']:.6g} m")
    for label, key in (("transverse frequencies [Hz]: ", "transverse_frequencies_hz"),
                       ("axial frequencies [Hz]:      ", "axial_frequencies_hz")):
        print(label + ", ".join(f"{f:.5g}" for f in report[key]))
    if platform is not None:
        periods = platform["platform_periods_s"]
        bare = platform["platform_periods_massless_tendons_s"]
        share = platform["tendon_share_of_restoring"]
        print(f"platform {platform['hull']} held by {platform['tendons']} tendons "
              f"({platform['pretension_n'] / 1e6:.5g} MN pretension, "
              f"{platform['pretension_basis']}, excess buoyancy "
              f"{platform['excess_buoyancy_n'] / 1e6:.5g} MN):")
        quasi = platform["platform_periods_quasi_static_tendons_s"]
        for dof in platform["dofs"]:
            print(f"  {dof:<6} period {periods[dof]:.4g} s (a third of each tendon's mass "
                  f"{quasi[dof]:.4g} s, massless tendons {bare[dof]:.4g} s), tendons' share "
                  f"of the restoring {100 * share[dof]:.2f} %")
        _print_stiffness(platform["tendon_stiffness_6x6"])
        if "damaged" in platform:
            print("\n".join(format_damaged(platform["damaged"])))
    return 0


def format_damaged(damaged: dict[str, Any]) -> list[str]:
    """The text lines of a damaged condition (:meth:`~.model.damaged.DamagedCondition.to_dict`)."""
    off, lin = damaged["static_offset"], damaged["static_offset_linear_prediction"]
    lines = [f"damaged condition without {', '.join(damaged['lost'])}: static offset from the "
             "intact equilibrium (linear prediction K^-1 dF):"]
    for dof, value in off.items():
        unit, scale = ("m", 1.0) if dof in ("surge", "sway", "heave") else ("deg", 180 / math.pi)
        lines.append(f"  {dof:<6} {value * scale:+.5g} {unit} ({lin[dof] * scale:+.5g})"
                     + (f", unbalanced (not solved: planar tendons) "
                        f"{damaged['unbalanced_force_not_solved'][dof]:.4g}"
                        if damaged["unbalanced_force_not_solved"][dof] != 0.0 else ""))
    lines.append("  static top tensions [kN]: " + ", ".join(
        f"{n} {t / 1e3:.1f}" for n, t in damaged["static_tension_n"].items())
        + f"; their vertical pull {damaged['remaining_vertical_pull_n'] / 1e6:.6g} MN against"
        f" the net buoyancy {damaged['net_buoyancy_n'] / 1e6:.6g} MN")
    lines.append("  periods [s]: " + ", ".join(
        f"{d} {p:.4g} (intact {damaged['intact_periods_s'][d]:.4g})"
        for d, p in damaged["periods_s"].items()))
    return lines


def _print_stiffness(report: dict[str, Any]) -> None:
    """The tendons' 6x6 restoring of ``modes --layout``: the springs' matrix, and how far the
    discrete tendons' condensed top stiffness is from it."""
    springs, discrete = np.array(report["springs"]), np.array(report["finite_differences"])
    print("  tendons' 6x6 stiffness about the static equilibrium (" + ", ".join(report["dofs"])
          + "; N/m, N/rad, N m/rad), each tendon EA/L and 1/int ds/T at its fairlead with the"
          " -T z of its tension:")
    for row in springs:
        print("    " + " ".join(f"{v + 0.0:11.4e}" for v in row))
    scale = np.abs(springs).max(axis=1, keepdims=True)
    print("  the discrete tendons' condensed top stiffness (EI, anchor spring, flex joint) "
          f"differs by at most {np.max(np.abs(discrete - springs) / scale):.2g} of its row's "
          "largest entry")


def cmd_platform_rao(args: argparse.Namespace) -> int:
    from .model import load_parameter_file, load_preset
    from .model.hull import Hull, connector_table
    from .model.presets import PRESETS

    hull = Hull.load(args.hull)
    if args.out.exists() and not args.overwrite:
        raise ParameterError(f"{args.out} exists; --overwrite to replace it")
    command = f"python -m tlp_tether_sim platform-rao {args.hull} --x {args.x:g}"
    z = args.z
    if args.tendons:
        tendon = load_preset(args.tendons) if args.tendons in PRESETS else load_parameter_file(
            args.tendons)
        hull = hull.with_tendon_section(tendon)
        z = hull.tendons[0].z if z is None else z
        command += f" --tendons {args.tendons}"
        print(f"tendons of {args.tendons}: tension {hull.tendons[0].tension:.10g} N each")
    if z is None:
        raise ParameterError("--z is needed without --tendons (the connector's height)")
    command += f" --z {z:g} --hs {args.hs:g} --tp {args.tp:g} --gamma {args.gamma:g}"
    table = connector_table(hull, args.x, z, args.hs, args.tp, args.gamma)
    header = (f"Response amplitude operators of a tendon connector of {hull.name},\n"
              f"written by\n  {command}\n"
              "Rows: [omega_rad_per_s, amplitude_ratio, phase_deg]; surge and heave in m/m, "
              "pitch in rad/m;\nthe phase is the lead over the wave elevation at the "
              "connector. Do not edit: regenerate.")
    table.save(args.out, header, platform=hull.name)
    print(f"{args.out}: {len(table.omega['surge'])} frequencies; natural periods "
          + ", ".join(f"{t:.4g}" for t in hull.natural_periods()) + " s")
    return 0


def simulate(params: TetherParameters, duration: float, *, progress: bool = False,
             law=None, control_period: float = 1.0, on_rows=None, keep: bool = True):
    """Run ``duration`` seconds as fast as possible (see :func:`tlp_tether_sim.control.run_law`).

    Returns
    -------
    records : ndarray, shape (S, len(RECORD_COLUMNS))
        Every row (``keep``), else none (``on_rows`` had them).
    stepper : Stepper
        The stepper after the run (its tension envelope).
    fatigue : StreamingFatigue
        Rainflow and Miner at every node, fed as the run went (memory does not grow with it).
    """
    from .analysis.design import fatigue_counter
    from .control import run_law
    from .model import Stepper

    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=int(round(duration / params.time_step)), unit="step", desc="simulate",
                   file=sys.stderr)
    stepper, fatigue = Stepper(params), fatigue_counter(params)
    try:
        records = run_law(stepper, law, duration, control_period=control_period, fatigue=fatigue,
                          on_chunk=bar.update if bar else None, on_rows=on_rows, keep=keep)
    finally:
        if bar:
            bar.close()
    return records, stepper, fatigue


def cmd_simulate(args: argparse.Namespace) -> int:
    from .analysis.design import design_checks, fatigue_counter, format_checks
    from .analysis.extremes import ExtremeRows
    from .control import make_law
    from .control.laws import LAW_PARAMETERS
    from .model import Beam
    from .model.timestep import resolve_time_step
    from .writers import RecordsWriter, output_file

    params = load_params(args)
    output_file(args.out, args.overwrite)
    law = None
    if args.mode != "constant":
        law = make_law(args.mode, t0=params.tension, t_min=params.tension_min,
                       t_max=params.tension_max,
                       **{lp.argument: getattr(args, lp.name) for lp in LAW_PARAMETERS})
    params, step_note = resolve_time_step(params, law.content_hz if law else 0.0,
                                          explicit="time_step" in _model_changes(args))
    if step_note:
        print(f"note: {step_note}", file=sys.stderr)
    writer = RecordsWriter(args.out, args.every)  # the CSV is written while the run goes on
    extremes = ExtremeRows()  # all the checks read of the rows, which are not kept

    def on_rows(rows: np.ndarray) -> None:
        writer.write(rows)
        extremes.feed(rows)

    try:
        _, stepper, fatigue = simulate(params, args.duration, law=law, keep=False,
                                       progress=sys.stderr.isatty(), on_rows=on_rows)
        code = EXIT_OK
    except SimulationError as err:
        print(f"error: {_one_line(err)}", file=sys.stderr)
        stepper, fatigue, code = None, fatigue_counter(params), EXIT_DIVERGED
    finally:
        writer.close()
    records = extremes.records
    extra: dict[str, Any] = {"tension_law": args.mode}
    if step_note:
        extra["time_step_note"] = step_note
    if extremes.count > 8:
        x = Beam.from_parameters(params).x
        extra["design_checks"] = design_checks(
            records, params, x=x, envelope=stepper.tension_envelope() if stepper else None,
            utilisation_envelope=stepper.utilisation_envelope() if stepper else None,
            fatigue=fatigue if stepper else None)
    writer.finish(params, extra)
    if extremes.count:
        print(f"wrote {args.out} ({writer.rows_out} rows, {records.time[-1]:.6g} s): "
              f"max |v(L)| = {np.abs(records.tip_transverse_displacement).max():.4g} m, "
              f"max |u(L)| = {np.abs(records.tip_axial_displacement).max():.4g} m, "
              f"max total stress = {records.max_total_stress.max() / 1e6:.4g} MPa")
    if "design_checks" in extra:
        print("\n".join(format_checks(extra["design_checks"])))
    return code


def cmd_layout(args: argparse.Namespace) -> int:
    from .analysis.design import design_checks, format_checks
    from .layout_run import run_layout
    from .model.coupled_platform import PlatformRecords
    from .model.layout import Layout
    from .model.stepper import COLUMN
    from .model.tendon_set import SUMMARY_COLUMNS, SetSummary
    from .writers import json_safe, output_file, output_folder, write_records, write_table

    layout = Layout.load(args.file, _model_changes(args), platform=args.platform,
                         hydrodynamics=args.hydrodynamics,
                         second_order_loads=(None if args.second_order is None
                                             else args.second_order == "on"))
    failures = None  # the file's
    if args.fail:
        from .model.failure import check_failures, parse_failure

        if not layout.coupled:
            raise ParameterError("--fail: needs a coupled platform (--platform coupled)")
        failures = check_failures(layout.failures + tuple(parse_failure(f) for f in args.fail),
                                  layout.names, "--fail")
    if args.out is not None:
        output_folder(args.out)
        names = ("summary",) + (("platform",) if layout.coupled else ())
        for name in names + tuple(f"tendon_{n}" for n in layout.names):
            output_file(args.out / f"{name}.csv", args.overwrite)
    run = run_layout(layout, args.duration, failures=failures)
    tendons, fatigue, blocks, code = run.tendons, run.fatigue, run.blocks, 0
    if run.error is not None:
        print(f"error: {run.error}", file=sys.stderr)
        code = 3
    if not blocks:
        return code
    records = {n: np.vstack([b.tendons[n] for b in blocks]) for n in layout.names}
    summary = SetSummary(np.vstack([b.summary for b in blocks]))
    platform = (PlatformRecords(np.vstack([b.platform for b in blocks])) if layout.coupled
                else None)
    now = float(summary.time[-1])
    slack = {name: counter.report(now) for name, counter in run.slack.items()}
    failed = None
    if tendons.failures or tendons.broken:
        from .model.damaged import failure_report

        failed = failure_report(tendons, records)
    if args.json:
        json.dump(json_safe(layout_report(layout, tendons, records, platform, failed, code,
                                          slack)),
                  sys.stdout, indent=2, allow_nan=False)
        print()
        return code
    top = ("coupled platform" if layout.coupled else f"{layout.top.kind.value} top"
           + (f", {layout.top.source.value}" if layout.top.source else ""))
    print(f"{layout.name}: {len(layout.tendons)} tendons, {summary.time[-1]:.6g} s ({top})")
    if platform is not None and len(platform):
        from .model.coupled_platform import PLATFORM_DOFS

        c = tendons.coupled
        periods = c.modes.periods if tendons.panel is None else tendons.panel.periods
        if tendons.panel is not None:
            from .model.panel_hull import format_summary

            print("\n".join(format_summary(tendons.panel.summary())))
        print(f"platform natural periods ({', '.join(PLATFORM_DOFS)}): "
              + ", ".join(f"{t:.4g}" for t in periods) + " s; static offset "
              f"{c.static_position[0]:.3f} m")
        for k in c.active:  # the degrees of freedom that move
            name = PLATFORM_DOFS[k]
            unit, scale = ("m", 1.0) if k < 3 else ("deg", 180.0 / math.pi)
            v = getattr(platform, name) * scale
            print(f"  {name:<6} mean {v.mean():+.4g} {unit}, min {v.min():+.4g}, "
                  f"max {v.max():+.4g}, std {v.std():.4g}")
        _print_tension_bands(records, layout, {"heave": periods[2], "pitch": periods[4]})
    if failed is not None:
        print("\n".join(format_failures(failed)))
    print("\n".join(format_slack(slack)))
    print(f"{'tendon':<14}{'x [m]':>8}{'y [m]':>8}{'min T [kN]':>12}{'max T [kN]':>12}"
          f"{'max util':>10}")
    broken = tendons.broken
    for t in layout.tendons:
        r = records[t.name]
        tension = r[:, COLUMN["tension"]]
        print(f"{t.name:<14}{t.x:8.3g}{t.y:8.3g}{tension.min() / 1e3:12.1f}"
              f"{tension.max() / 1e3:12.1f}{np.nanmax(r[:, COLUMN['utilisation']]):10.3f}"
              + (f"  broken at {broken[t.name][0]:.6g} s" if t.name in broken else ""))
    checks = {}
    for t, s in zip(layout.tendons, tendons.steppers):
        if len(records[t.name]) > 8 and s.status == "running" and t.name not in broken:
            checks[t.name] = design_checks(
                records[t.name], t.params, x=s.beam.x, envelope=s.tension_envelope(),
                utilisation_envelope=s.utilisation_envelope(), fatigue=fatigue[t.name])
    if checks:  # the tendon that governs each check, and the checks of the shortest life
        def worst(key: str, field: str, largest: bool = True) -> str:
            pick = max if largest else min
            return pick(checks, key=lambda n: checks[n][key][field])

        life = worst("fatigue", "life_years_at_this_sea", largest=False)
        print(f"governing: utilisation {worst('utilisation', 'max')}, least tension "
              f"{worst('tension', 'min_n', largest=False)}, fatigue {life}; checks of {life}:")
        print("\n".join(f"  {line}" for line in format_checks(checks[life])))
    s = summary
    top = int(s.max_utilisation.argmax())
    low = int(s.min_tension.argmin())
    print(f"most loaded: {layout.names[int(s.most_loaded[top])]}, utilisation "
          f"{s.max_utilisation[top]:.3f} at {s.time[top]:.6g} s; least tension "
          f"{s.min_tension[low] / 1e3:.1f} kN ({layout.names[int(s.least_tensioned[low])]}, "
          f"{s.time[low]:.6g} s)")
    if args.out is not None:
        for t in layout.tendons:
            write_records(args.out / f"tendon_{t.name}.csv", records[t.name], t.params,
                          extra={"layout": str(args.file), "tendon": t.name, "x_m": t.x,
                                 "y_m": t.y, "design_checks": checks.get(t.name)})
        rows = [[t, layout.names[int(most)], u, low_t, layout.names[int(least)]]
                for t, most, u, low_t, least in zip(s.time, s.most_loaded, s.max_utilisation,
                                                    s.min_tension, s.least_tensioned)]
        write_table(args.out / "summary.csv", SUMMARY_COLUMNS, rows, layout.base,
                    layout=str(args.file), tendons=list(layout.names), slack=slack)
        if platform is not None:
            write_table(args.out / "platform.csv",
                        [f"{c} [{u}]" for c, u in zip(PlatformRecords.columns,
                                                       PlatformRecords.units)],
                        platform.tolist(), layout.base, layout=str(args.file),
                        hull=str(layout.hull))
        print(f"wrote {args.out}/summary.csv{', platform.csv' if platform is not None else ''}"
              f" and {len(layout.tendons)} tendon_<name>.csv")
    return code


def layout_report(layout: "Layout", tendons, records: dict, platform, failed: dict | None,
                  code: int, slack: dict[str, dict] | None = None) -> dict[str, Any]:
    """``layout --json``: every tendon's extremes and slack events
    (:meth:`~.model.slack.SlackCounter.report`), the platform's motion and periods (coupled)
    and the failures' report (:func:`~.model.damaged.failure_report`)."""
    from .model.coupled_platform import PLATFORM_DOFS
    from .model.stepper import COLUMN

    out: dict[str, Any] = {"layout": layout.name, "platform": layout.platform,
                           "completed": code == 0, "tendons": {}}
    for t in layout.tendons:
        r = records[t.name]
        out["tendons"][t.name] = {
            "x_m": t.x, "y_m": t.y, "min_tension_n": float(r[:, COLUMN["tension"]].min()),
            "max_tension_n": float(r[:, COLUMN["tension"]].max()),
            "max_utilisation": float(np.nanmax(r[:, COLUMN["utilisation"]]))}
        if slack is not None:
            out["tendons"][t.name]["slack"] = slack[t.name]
    if platform is not None and len(platform):
        c = tendons.coupled
        periods = c.modes.periods if tendons.panel is None else tendons.panel.periods
        out["duration_s"] = float(platform.time[-1])
        out["platform_periods_s"] = dict(zip(PLATFORM_DOFS, map(float, periods)))
        out["static_position"] = dict(zip(PLATFORM_DOFS, map(float, c.static_position)))
        out["motion"] = {PLATFORM_DOFS[k]: {
            "mean": float(getattr(platform, PLATFORM_DOFS[k]).mean()),
            "min": float(getattr(platform, PLATFORM_DOFS[k]).min()),
            "max": float(getattr(platform, PLATFORM_DOFS[k]).max())} for k in c.active}
    if failed is not None:
        out.update(failed)
    return out


def format_slack(slack: dict[str, dict]) -> list[str]:
    """The text lines of the tendons that went slack (:meth:`~.model.slack.SlackCounter.report`;
    none if none did)."""
    lines = []
    for name, r in slack.items():
        if r["events"]:
            lines.append(f"slack {name}: {r['events']} event(s), {r['total_s']:.4g} s in all, "
                         f"longest {r['longest_s']:.4g} s; snap peak "
                         f"{r['snap_peak_n'] / 1e3:.1f} kN = {r['snap_peak_over_static']:.3f} "
                         "x static" + (" (slack at the end)" if r["slack_now"] else ""))
    return lines


def format_failures(report: dict[str, Any]) -> list[str]:
    """The text lines of a run's failures (:func:`~.model.damaged.failure_report`)."""
    lines = []
    for f in report["failures"]:
        when = (f"broke at {f['broken_at_s']:.6g} s with {f['tension_at_break_n'] / 1e3:.1f} kN"
                if f["broken_at_s"] is not None else "did not break")
        lines.append(f"failure {f['given']}: {when}, released over {f['release_time_s']:g} s")
    damaged = report.get("damaged")
    if damaged is None:
        return lines
    lines += format_damaged(damaged)
    if not report["remaining"]:
        lines.append("  no step after the break in the records")
        return lines
    lines.append(f"{'remaining':<14}{'static T [kN]':>14}{'peak T [kN]':>13}"
                 f"{'peak/static':>12}{'rise/static rise':>18}")
    for name, r in report["remaining"].items():
        lines.append(f"{name:<14}{r['damaged_static_tension_n'] / 1e3:14.1f}"
                     f"{r['peak_tension_n'] / 1e3:13.1f}{r['peak_over_damaged_static']:12.3f}"
                     f"{r['dynamic_over_static_rise']:18.3f}")
    return lines


def _print_tension_bands(records: dict, layout, periods: dict[str, float]) -> None:
    """The tendons' tension around the platform's heave and pitch periods (after the sea's
    build-up): where a TLP's tendons spring."""
    from .analysis.spectra import BAND_WIDTH, tension_bands
    from .model.stepper import COLUMN

    time = next(iter(records.values()))[:, COLUMN["time"]]
    late = time >= layout.base.ramp_time
    if late.sum() < 256:
        return
    bands = tension_bands(time[late], {n: r[late, COLUMN["tension"]] for n, r in records.items()},
                          periods)
    print(f"tension around the platform's periods (+-{BAND_WIDTH:.0%} in frequency, Welch): "
          + ", ".join(f"{m} {p:.4g} s" for m, p in periods.items()))
    print(f"{'tendon':<14}{'std [kN]':>10}" + "".join(f"{m + ' band std [kN]':>22}"
                                                   f"{'peak [s]':>10}" for m in periods))
    for name, row in bands.items():
        print(f"{name:<14}{row['std_N'] / 1e3:10.2f}" + "".join(
            f"{row[f'{m}_band_std_N'] / 1e3:22.3f}{row[f'{m}_peak_s']:10.4g}" for m in periods))


#: Fewest samples ``plot`` makes figures and spectra of.
PLOT_SAMPLES = 8


def cmd_plot(args: argparse.Namespace) -> int:
    from .analysis.plots import plot_run
    from .analysis.records import read_run
    from .analysis.statistics import format_summary, summarize
    from .writers import write_json

    rec = read_run(args.run, args.namespace)
    if "tip_axial_displacement" not in rec:
        raise ParameterError(f"{args.run}: no tip_displacement data found")
    if len(rec["tip_axial_displacement"].time) < PLOT_SAMPLES:
        raise ParameterError(f"{args.run}: {len(rec['tip_axial_displacement'].time)} samples "
                             f"of tip_displacement; at least {PLOT_SAMPLES} are needed")
    out = args.out or Path(args.run).with_suffix("")
    if out == Path(args.run):
        out = Path(str(args.run) + "_plots")
    paths = plot_run(rec, out, title=Path(args.run).name)
    summary = summarize(rec, thickness=args.thickness)
    print(format_summary(summary))
    write_json(Path(out) / "summary.json", summary, source=str(args.run))
    print("figures: " + ", ".join(str(p) for p in paths))
    return 0


def _add_parallel_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seeds", type=COUNT, default=3, help="random seas per case (default 3)")
    p.add_argument("--duration", type=POSITIVE, help="simulated seconds per run [s]")
    p.add_argument("--out", type=Path, default=Path("out"), help="output folder")
    p.add_argument("--workers", type=COUNT, help="local processes (default: all cores)")
    p.add_argument("--dask", metavar="ADDRESS", help="run on a Dask scheduler (tcp://host:8786)")


def cmd_study(args: argparse.Namespace) -> int:
    from .reference import run_all
    from .studies import START_NAMES, STUDIES, run_study
    from .sweep import check_run_count
    from .writers import output_folder

    names = list(STUDIES) if args.name == "all" else [args.name]
    check_run_count(args.seeds * max(len(STUDIES[n]().cases) for n in names))
    output_folder(args.out)  # before the runs, not after them
    if args.name == "all":
        outputs, rows = run_all(seeds=args.seeds, out=args.out, duration=args.duration,
                                workers=args.workers, dask_address=args.dask,
                                progress=sys.stderr.isatty())
    else:
        outputs = {args.name: run_study(args.name, seeds=args.seeds, out=args.out,
                                        duration=args.duration, workers=args.workers,
                                        dask_address=args.dask, progress=sys.stderr.isatty())}
        rows = None
    for name, res in outputs.items():
        print(f"{name}: {res['folder']}/summary.md")
        r = res["results"]
        for key, trend in res["study"].trends.items():
            for start in r.starts:
                c = trend.check(r, start)
                print(f"  [{c.verdict()}] {trend.text} ({START_NAMES[start]}): {c.ours()}")
    if rows is not None:
        from .ledger import counts

        c = counts(rows)
        print(f"ledger: {Path(args.out) / 'ledger.md'}: {len(rows)} claims, "
              + ", ".join(f"{n} {v}" for v, n in c.items() if n))
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from .model import load_preset
    from .sweep import (aggregate, check_run_count, check_tasks, make_task, parse_values,
                        read_sweep_file, run_tasks, unique_labels)
    from .writers import output_folder, write_json

    spec = read_sweep_file(args.file) if args.file else {}
    preset = spec.get("preset", args.preset)
    name = spec.get("param", args.param)
    values = spec.get("values") or (parse_values(args.values) if args.values else None)
    if not name or not values:
        raise ParameterError("sweep needs a parameter and values (--param NAME --values LIST, "
                             "or a YAML file with 'param' and 'values')")
    fixed = dict(spec.get("set", {}))
    fixed.update(parse_sets(args.set or []))
    seeds = int(spec.get("seeds", args.seeds))
    duration = float(spec.get("duration", args.duration or 600.0))
    labels = [f"{name}={v:g}" if isinstance(v, float) else f"{name}={v}" for v in values]
    unique_labels(labels, "sweep case")
    for v in values:  # refuse bad values before starting anything
        load_preset(preset, **{**fixed, name: v})
    output_folder(args.out)  # and a bad output folder
    check_run_count(len(values) * seeds)
    tasks = [make_task(preset=preset, duration=duration, seed=seed, changes={**fixed, name: v},
                       label=lab)
             for v, lab in zip(values, labels) for seed in range(1, seeds + 1)]
    check_tasks(tasks, workers=args.workers)
    results = run_tasks(tasks, workers=args.workers, dask_address=args.dask,
                        progress=sys.stderr.isatty())
    agg = aggregate(results, labels)
    from .studies import write_results_csv

    base = load_preset(preset, **fixed)
    sweep = {"preset": preset, "parameter": name, "values": list(values), "seeds": seeds,
             "duration_s": duration}
    write_results_csv(args.out / "sweep_results.csv", results, base, sweep=sweep)
    print(f"{'case':<34}{'max|v(L)| [m]':>16}{'max|u(L)| [m]':>16}{'max stress [MPa]':>18}"
          f"{'utilisation':>13}")
    for lab in labels:
        a = agg[lab]
        u = a["max_utilisation"]["max"]
        v, w, s = (a["max_abs_transverse_displacement"], a["max_abs_axial_displacement"],
                   a["max_total_stress"])
        print(f"{lab:<34}{v['mean']:10.4g} +-{v['std']:<6.2g}{w['mean']:8.4g} +-{w['std']:<6.2g}"
              f"{s['mean'] / 1e6:10.4g} +-{s['std'] / 1e6:<6.2g}"
              f"{u:9.3g}{' > 1: fails' if u > 1 else ''}")
    write_json(args.out / "sweep_summary.json", {"cases": agg}, base, seed=None, sweep=sweep)
    print(f"wrote {args.out / 'sweep_results.csv'} and {args.out / 'sweep_summary.json'}")
    return 0


def _assess_out(args: argparse.Namespace, name: str) -> Path:
    folder = args.out
    if folder.exists() and not folder.is_dir():
        raise ParameterError(f"--out {folder} is a file; give a folder")
    if (folder / f"{name}.json").exists() and not args.overwrite:
        raise ParameterError(f"{folder / (name + '.json')} exists; pass --overwrite to replace it")
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def _write_assessment(folder: Path, name: str, result: dict[str, Any], params: TetherParameters,
                      lines: list[str], figure: Path) -> None:
    """``<name>.json`` (with the version and every parameter) and ``<name>.md``; the table is
    printed."""
    from .writers import write_json

    write_json(folder / f"{name}.json", result, params)
    (folder / f"{name}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines[2:]))
    print(f"wrote {folder / (name + '.json')}, {folder / (name + '.md')}, {figure}")


def cmd_assess_storm(args: argparse.Namespace) -> int:
    from .assess import plot_storm, storm

    if args.layout is not None:
        return _assess_layout_storm(args)
    if args.without:
        raise ParameterError(f"--without {args.without[0]}: needs --layout (a layout file with "
                             "a hull; a single tendon has no platform to lose it from)")
    params = load_params(args)  # refuses bad values before anything runs
    folder = _assess_out(args, "storm")
    res = storm(preset=args.preset, config=str(args.config) if args.config else None,
                changes=_model_changes(args), duration=args.duration, seeds=args.seeds,
                percentile=args.percentile, workers=args.workers, dask_address=args.dask,
                progress=sys.stderr.isatty())
    png = plot_storm(res, folder / "storm_probability.png")
    lines = [f"# Storm extremes: {args.seeds} seeds of {args.duration:g} s, Gumbel fits",
             "", f"| quantity | MPM | P{args.percentile * 100:g} | Gumbel scale | KS D (p) | "
             "probability-plot r |", "| --- | --- | --- | --- | --- | --- |"]
    for q in res["quantities"].values():
        lines.append(f"| {q['label']} [{q['unit']}] | {q['mpm']:.5g} | {q['quantile']:.5g} | "
                     f"{q['scale']:.4g} | {q['ks_statistic']:.3f} ({q['ks_pvalue']:.2f}) | "
                     f"{q['probplot_r']:.4f} |")
    stress = res["quantities"]["max_total_stress"]
    lines += ["", f"Utilisation of the MPM stress: {stress['mpm'] / params.allowable_stress:.3g} "
              f"(allowable {params.allowable_stress / 1e6:.4g} MPa); "
              f"of P{args.percentile * 100:g}:"
              f" {stress['quantile'] / params.allowable_stress:.3g}. The KS p-value is optimistic "
              "(the parameters are fitted to the same maxima)."]
    _write_assessment(folder, "storm", res, params, lines, png)
    return 0


def _assess_layout_storm(args: argparse.Namespace) -> int:
    """``assess storm --layout [--without NAME]``: every tendon's storm extremes and the
    platform's (:func:`~.assess.layout_storm`)."""
    from .assess import layout_storm, layout_storm_plots, plot_storm, storm_layout

    if args.config is not None:
        raise ParameterError(f"--config {args.config} and --layout {args.layout}: give one (the "
                             "layout names its tendons' parameters)")
    without, changes = tuple(args.without or ()), _model_changes(args)
    layout = storm_layout(args.layout, changes, without)[1]  # refusals first
    folder = _assess_out(args, "storm")
    res = layout_storm(args.layout, changes=changes, without=without,
                       duration=args.duration, seeds=args.seeds, percentile=args.percentile,
                       workers=args.workers, dask_address=args.dask,
                       progress=sys.stderr.isatty())
    png = plot_storm(res, folder / "storm_probability.png", layout_storm_plots(res))
    condition = (f"damaged, without {', '.join(without)}" if without else "intact")
    p = args.percentile * 100
    lines = [f"# Storm extremes of {res['layout_name']} ({condition}): {args.seeds} seeds of "
             f"{args.duration:g} s, Gumbel fits (MPM, P{p:g})", "",
             "| tendon | x [m] | y [m] | max total stress [MPa] | max utilisation | "
             "max effective tension [MN] | min effective tension [MN] | max tip offset [m] | "
             "slack events |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    scale = {"Pa": 1e-6, "N": 1e-6}
    for t in res["tendons"]:
        cells = [f"{t[m]['mpm'] * scale.get(q['unit'], 1.0):.4g}, "
                 f"{t[m]['quantile'] * scale.get(q['unit'], 1.0):.4g}"
                 for m, q in res["quantities"].items()]
        lines.append(f"| {t['name']} | {t['x_m']:g} | {t['y_m']:g} | " + " | ".join(cells)
                     + f" | {t['slack_events']} |")
    lines += ["", "Governing tendon (design condition " + res["design_condition"] + "): "
              + "; ".join(f"{q['label']} {res['governing_tendon'][m]}"
                          for m, q in res["quantities"].items()) + "."]
    if res["platform"] is not None:
        lines += ["", "Platform: " + "; ".join(
            f"{q['label']} MPM {q['mpm']:.4g} {q['unit']}, P{p:g} {q['quantile']:.4g}"
            for q in res["platform"].values()) + "."]
    if without:
        d = res["damaged"]
        lines += ["", f"Damaged statics without {', '.join(without)}: static offset "
                  + ", ".join(f"{k} {v:.4g}" for k, v in d["static_offset"].items())
                  + " (m, rad); periods " + ", ".join(f"{k} {v:.4g}" for k, v in
                                                     d["periods_s"].items()) + " s."]
    lines += ["", "The KS p-value is optimistic (the parameters are fitted to the same maxima)."]
    _write_assessment(folder, "storm", res, layout.base, lines, png)
    return 0


def cmd_assess_fatigue(args: argparse.Namespace) -> int:
    from .assess import DivergedStateError

    try:
        return (_assess_tendon_fatigue(args) if args.layout is None
                else _assess_layout_fatigue(args))
    except DivergedStateError as err:
        print(f"error: {err}", file=sys.stderr)
        return 3


def _assess_tendon_fatigue(args: argparse.Namespace) -> int:
    """``assess fatigue`` of a single tendon (:func:`~.assess.fatigue`)."""
    from .assess import fatigue, plot_fatigue, read_scatter

    for option, value in (("--hydrodynamics", args.hydrodynamics),
                          ("--second-order", args.second_order)):
        if value is not None:
            raise ParameterError(f"{option} {value}: only with --layout (a single tendon has "
                                 "no hull)")
    params = load_params(args)
    scatter = read_scatter(args.scatter)
    folder = _assess_out(args, "fatigue")
    res = fatigue(scatter, params, preset=args.preset,
                  config=str(args.config) if args.config else None,
                  changes=_model_changes(args), workers=args.workers, dask_address=args.dask,
                  progress=sys.stderr.isatty())
    png = plot_fatigue(res, folder / "fatigue_damage.png")
    lines = [f"# Fatigue life over {args.scatter.name}: {res['curve']}, SCF "
             f"{res['stress_concentration_factor']:g}, DFF {res['design_fatigue_factor']:g}",
             "", "| sea state | Hs [m] | share of year | damage in the run | annual damage | "
             "share of damage |", "| --- | --- | --- | --- | --- | --- |"]
    for s in res["sea_states"]:
        lines.append(f"| {s['name']} | {s['significant_wave_height']:g} | "
                     f"{s['share_of_year']:.4g} "
                     f"| {s['damage_in_run_at_worst_section']:.3e} | {s['annual_damage']:.3e} | "
                     f"{100 * s['share_of_damage']:.1f} % |")
    lines += ["", f"Most damaged section x = {res['section_x_m']:.4g} m: fatigue life "
              f"{res['fatigue_life_years']:.4g} years, design life {res['design_life_years']:.4g} "
              f"years. Sea: {res['spectrum']}; {res['share_of_year_covered']:.4g} of the year "
              "covered."]
    _write_assessment(folder, "fatigue", res, params, lines, png)
    return 0


#: Columns of ``fatigue_tendons.csv`` for each case of ``assess fatigue --layout``, with the
#: keys of its result.
LAYOUT_FATIGUE_COLUMNS = (("annual_damage", "annual damage [1/yr]"),
                          ("fatigue_life_years", "fatigue life [yr]"),
                          ("design_life_years", "design life [yr]"),
                          ("section_x_m", "section x [m]"))


def _assess_layout_fatigue(args: argparse.Namespace) -> int:
    """``assess fatigue --layout``: every tendon of a layout, with and without the
    sum-frequency loads (:func:`~.assess.layout_fatigue`)."""
    from .assess import layout_cases, layout_fatigue, plot_layout_fatigue, read_scatter
    from .writers import write_table

    if args.config is not None:
        raise ParameterError(f"--config {args.config} and --layout {args.layout}: give one (the "
                             "layout names its tendons' parameters)")
    changes = _model_changes(args)
    layout, _ = layout_cases(args.layout, changes, args.hydrodynamics, args.second_order)
    scatter = read_scatter(args.scatter)
    folder = _assess_out(args, "fatigue")
    res = layout_fatigue(scatter, args.layout, changes=changes,
                         hydrodynamics=args.hydrodynamics, second_order=args.second_order,
                         workers=args.workers, dask_address=args.dask,
                         progress=sys.stderr.isatty())
    png = plot_layout_fatigue(res, folder / "fatigue_damage.png")
    cases, both = res["cases"], "damage_ratio" in res["tendons"][0]
    label = {c: c.replace("_", " ") for c in cases}
    lines = [f"# Fatigue life of {res['layout_name']}'s tendons over {args.scatter.name}: "
             f"{res['curve']}, SCF {res['stress_concentration_factor']:g}, DFF "
             f"{res['design_fatigue_factor']:g}", "",
             "| tendon | x [m] | y [m] | " + " | ".join(
                 f"{label[c]} annual damage | {label[c]} life [yr]" for c in cases)
             + (" | damage ratio |" if both else " |"),
             "| --- | --- | --- | " + " | ".join("--- | ---" for _ in cases)
             + (" | --- |" if both else " |")]
    for t in res["tendons"]:
        lines.append(f"| {t['name']} | {t['x_m']:g} | {t['y_m']:g} | " + " | ".join(
            f"{t[c]['annual_damage']:.3e} | {t[c]['fatigue_life_years']:.4g}" for c in cases)
            + (f" | {t['damage_ratio']:.4g} |" if both else " |"))
    for c in cases:
        worst = next(t for t in res["tendons"] if t["name"] == res["governing_tendon"][c])
        g = worst[c]
        lines += ["", f"{label[c].capitalize()}: governing tendon {worst['name']} at x = "
                  f"{g['section_x_m']:.4g} m, fatigue life {g['fatigue_life_years']:.4g} years, "
                  f"design life {g['design_life_years']:.4g} years; by sea state: " + ", ".join(
                      f"{s['name']} {100 * s['share_of_damage']:.1f} %" for s in g["sea_states"])]
    lines += ["", f"Platform {res['platform']}, hull hydrodynamics "
              f"{res['hydrodynamics'] or 'strip theory'}; sea: {res['spectrum']}; "
              f"{res['duration_per_state_s']:g} s and {res['seeds']} seed(s) a state, "
              f"{res['share_of_year_covered']:.4g} of the year covered."]
    header = ["tendon", "x [m]", "y [m]"] + [f"{c} {h}" for c in cases
                                             for _, h in LAYOUT_FATIGUE_COLUMNS]
    rows = [[t["name"], t["x_m"], t["y_m"]] + [t[c][k] for c in cases
                                               for k, _ in LAYOUT_FATIGUE_COLUMNS]
            + ([t["damage_ratio"]] if both else []) for t in res["tendons"]]
    if both:
        header.append("damage ratio second/first order [-]")
    write_table(folder / "fatigue_tendons.csv", header, rows, layout.base,
                layout=res["layout"], hydrodynamics=res["hydrodynamics"], cases=cases)
    _write_assessment(folder, "fatigue", res, layout.base, lines, png)
    return 0


def cmd_bag_repair(args: argparse.Namespace) -> int:
    from .bag import BagError, repair_bag

    try:
        res = repair_bag(args.bag)
    except BagError as err:
        raise ParameterError(str(err)) from None
    topics = ", ".join(f"{t}: {n}" for t, n in res["topics"].items())
    if res["repaired"]:
        print(f"repaired {args.bag} ({res['storage']}): {res['messages']} messages recovered "
              f"({topics}); the original file is kept as *.damaged")
    else:
        print(f"{args.bag} opens as it is ({res['messages']} messages); nothing to repair")
    return 0


def cmd_hydro(args: argparse.Namespace) -> int:
    from .hydro import run

    return run(args)


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The command line's parser. With ``command`` (the word after the program's name), the
    options of the other commands that need the model's tables (``hydro``, ``simulate``'s laws,
    ``study``'s names) are left out, so parsing imports no numba and no scipy; None: all."""
    def wanted(name: str) -> bool:
        return command is None or command == name

    parser = OneLineParser(prog="python -m tlp_tether_sim", description=__doc__,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=__version__)
    sub = parser.add_subparsers(dest="command", required=True)

    sub.add_parser("live", help="simulator + controller + monitor over ROS 2 in one process "
                   "(options: --duration S, then --ros-args ...)")

    p = sub.add_parser("warm", help="compile every entry point's numba kernels into the cache "
                       "and the package's bytecode now (colcon build and scripts/setup.sh do "
                       "it; about a minute of CPU)")
    p.set_defaults(func=cmd_warm)

    p = sub.add_parser("modes", help="static stretch and natural frequencies")
    _add_model_options(p)
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.add_argument("--count", type=COUNT, default=5, help="frequencies to list of each kind")
    p.add_argument("--layout", help="a layout file with a hull: also the platform's natural "
                   "periods held by its tendons and the tendons' share of the restoring")
    p.add_argument("--without", action="append", metavar="NAME",
                   help="with --layout: the damaged condition, tendon NAME lost (repeatable): "
                   "the static offset (and its linear prediction), the remaining tendons' "
                   "static tensions and the periods without it")
    p.add_argument("--pretension", default="nominal",
                   help="with --layout: the tendons' tensions the periods and the 6x6 "
                   "stiffness are linearised about: 'nominal', the layout's (the benchmark's "
                   "published stiffness: MAP's 3.833 MN), or 'static', those of the coupled "
                   "static equilibrium in calm water (where the coupled hull settles and its "
                   "free decays ring)")
    p.set_defaults(func=cmd_modes)

    p = sub.add_parser("platform-rao", help="a hull's RAOs at a tendon connector, as a "
                       "rao_file (strip theory, drag linearised for a JONSWAP sea)")
    p.add_argument("hull", type=Path, help="hull file (e.g. config/mit_nrel_tlp_hull.yaml)")
    p.add_argument("--x", type=FINITE, required=True, help="connector's x (down-wave) [m]")
    p.add_argument("--z", type=FINITE, help="connector's z (up, 0 at SWL) [m]; default with "
                   "--tendons: the top of that tendon")
    p.add_argument("--tendons", help="moor the hull with tendons of this preset or parameter "
                   "file (section, length, site) instead of its own, tension from the hull's "
                   "balance")
    p.add_argument("--hs", type=POSITIVE, required=True, help="JONSWAP Hs [m]")
    p.add_argument("--tp", type=POSITIVE, required=True, help="JONSWAP Tp [s]")
    p.add_argument("--gamma", type=POSITIVE, default=3.3, help="JONSWAP gamma [-]")
    p.add_argument("--out", type=Path, required=True, help="RAO file to write")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    p.set_defaults(func=cmd_platform_rao)

    p = sub.add_parser("hydro", help="a hull's A(omega), B(omega), X(omega, beta) and "
                       "hydrostatics by the panel method (Capytaine) or from WAMIT files, to "
                       "a .npz file; its radiation fit and natural periods")
    p.set_defaults(func=cmd_hydro)
    if wanted("hydro"):
        from .hydro import DEFAULT_HEADINGS, DEFAULT_OMEGA

        p.add_argument("hull", type=Path, help="hull file (e.g. config/mit_nrel_tlp_hull.yaml)")
        p.add_argument("--out", type=Path, help=".npz file to write")
        p.add_argument("--overwrite", action="store_true", help="replace an existing --out")
        p.add_argument("--omega", default=DEFAULT_OMEGA,
                       help=f"frequencies, 'start:stop:step' or 'a,b,c' [rad/s] ({DEFAULT_OMEGA})")
        p.add_argument("--headings", default=DEFAULT_HEADINGS,
                       help=f"wave headings, 'a,b,c' or 'start:stop:step' [deg] "
                       f"({DEFAULT_HEADINGS})")
        p.add_argument("--panel-size", type=POSITIVE, help="panel size [m] (default: a sixth of "
                       "the shortest wave, at least 24 panels round a column)")
        p.add_argument("--deep", action="store_true", help="infinite depth (default: the hull's)")
        p.add_argument("--no-lid", action="store_true", help="no irregular-frequency lid")
        p.add_argument("--fit-error", type=_number(float, low=0.0, high=1.0, low_open=True),
                       default=0.01, help="radiation memory fit error target (default 0.01)")
        p.add_argument("--wamit", type=Path, metavar="PREFIX", help="read PREFIX.1, PREFIX.3 "
                       "(and PREFIX.hst) instead of solving")
        p.add_argument("--ulen", type=POSITIVE, default=1.0, help="WAMIT's ULEN [m] (default 1)")
        p.add_argument("--data", type=Path, help="report on this .npz file instead of solving")
        p.add_argument("--layout", metavar="LAYOUT", help="also the natural periods with this "
                       "layout's tendons and their dynamics (the coupled hull's on the data)")
        p.add_argument("--convergence", metavar="SIZES", help="mesh convergence instead: panel "
                       "sizes [m] 'a,b,c', at the --omega frequencies; prints a table")
        p.add_argument("--json", action="store_true", help="machine-readable output")

    p = sub.add_parser("simulate", help="time history to CSV, as fast as possible")
    _add_model_options(p)
    p.add_argument("--duration", type=POSITIVE, required=True, help="simulated time [s], > 0")
    p.add_argument("--out", type=Path, required=True, help="CSV file to write")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out file")
    p.add_argument("--every", type=COUNT, default=1, help="write every K-th step (K >= 1)")
    p.add_argument("--mode", choices=("constant", "harmonic", "feedback"), default="constant",
                   help="tension law (T0 = the tension parameter)")
    p.set_defaults(func=cmd_simulate)
    if wanted("simulate"):
        from .control.laws import LAW_PARAMETERS

        for lp in LAW_PARAMETERS:  # the controller node's parameters, same names and defaults
            p.add_argument(f"--{lp.name.replace('_', '-')}", dest=lp.name,
                           type=_number(float, low=lp.low, high=lp.high), default=lp.default,
                           help=f"{lp.description} [{lp.unit}], in [{lp.low:g}, {lp.high:g}]")

    p = sub.add_parser("layout", help="every tendon of a platform's layout together, offline")
    p.add_argument("file", nargs="?", default="mit_nrel_tlp_benchmark_layout.yaml",
                   help="layout YAML (a path or a file in config/; default: the MIT/NREL TLP as "
                   "published)")
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="override a parameter of the layout's base, SI units (repeatable)")
    p.add_argument("--nodes", type=COUNT, help="shorthand for --set nodes=N")
    p.add_argument("--heading", type=float, metavar="DEG",
                   help="shorthand for --set wave_heading=DEG (the direction the waves travel, "
                   "from +x towards +y; not 0: every tendon in 3-D and the hull in six degrees "
                   "of freedom)")
    p.add_argument("--duration", type=POSITIVE, required=True, help="simulated time [s], > 0")
    p.add_argument("--platform", choices=("coupled", "prescribed"),
                   help="coupled: the hull moves with the sea and the tendons' forces; "
                   "prescribed: the base's motion_source moves every top (default: the file's)")
    p.add_argument("--hydrodynamics", metavar="FILE|none",
                   help="coupled: the hull's panel data (a .npz of the hydro command), or none "
                   "for the strip theory (default: the file's)")
    p.add_argument("--second-order", choices=("on", "off"),
                   help="with panel data: the second-order sum-frequency wave loads "
                   "(default: the file's second_order_loads, else off)")
    p.add_argument("--fail", action="append", metavar="NAME@TIME|NAME@>TENSION",
                   help="coupled: tendon NAME breaks at TIME [s], or when its top tension first "
                   "exceeds TENSION [N] (repeatable; with the file's failures)")
    p.add_argument("--json", action="store_true", help="machine-readable output (with the "
                   "failures, the damaged condition and the remaining tendons' peaks)")
    p.add_argument("--out", type=Path, help="folder for summary.csv, platform.csv (coupled) "
                   "and tendon_<name>.csv")
    p.add_argument("--overwrite", action="store_true", help="replace existing CSV files")
    p.set_defaults(func=cmd_layout)

    p = sub.add_parser("assess", help="design assessments: storm extremes, fatigue life")
    assess = p.add_subparsers(dest="assessment", required=True)
    p = assess.add_parser("storm", help="Gumbel fit of per-seed storm extremes")
    _add_model_options(p)
    p.add_argument("--layout", metavar="LAYOUT",
                   help="a layout file (a path or a file in config/): the storms on the whole "
                   "layout, every tendon's extremes and the platform's; --set and --nodes "
                   "change its base, --config and --preset are not used")
    p.add_argument("--without", action="append", metavar="NAME",
                   help="with --layout (coupled): the damaged condition, the tendon NAME "
                   "removed (repeatable); design_condition damaged unless --set gives one")
    p.add_argument("--duration", type=POSITIVE, default=10800.0,
                   help="simulated seconds per storm (default 10800 = 3 h)")
    p.add_argument("--seeds", type=_number(int, low=3), default=10, help="storms (>= 3)")
    p.add_argument("--percentile", type=_number(float, low=0.0, high=0.9999, low_open=True),
                   default=0.9, help="non-exceedance probability reported beside the MPM")
    p.add_argument("--out", type=Path, default=Path("out/storm"), help="output folder")
    p.add_argument("--overwrite", action="store_true", help="replace an earlier storm.json")
    p.add_argument("--workers", type=COUNT, help="local processes (default: all cores)")
    p.add_argument("--dask", metavar="ADDRESS", help="run on a Dask scheduler")
    p.set_defaults(func=cmd_assess_storm)
    p = assess.add_parser("fatigue", help="fatigue life over a scatter diagram")
    _add_model_options(p)
    p.add_argument("--scatter", type=Path, required=True, help="scatter-diagram YAML file")
    p.add_argument("--layout", metavar="LAYOUT",
                   help="a layout file (a path or a file in config/): every tendon of it, each "
                   "sea state run on the whole layout; --set and --nodes change its base, "
                   "--config and --preset are not used")
    p.add_argument("--hydrodynamics", metavar="FILE|none",
                   help="with --layout: the coupled hull's panel data (a .npz of the hydro "
                   "command), or none for the strip theory (default: the file's)")
    p.add_argument("--second-order", choices=("on", "off", "both"),
                   help="with --layout on panel data: the sum-frequency wave loads on, off, or "
                   "both runs side by side with each tendon's damage ratio (default: the "
                   "file's second_order_loads, else off)")
    p.add_argument("--out", type=Path, default=Path("out/fatigue"), help="output folder")
    p.add_argument("--overwrite", action="store_true", help="replace an earlier fatigue.json")
    p.add_argument("--workers", type=COUNT, help="local processes (default: all cores)")
    p.add_argument("--dask", metavar="ADDRESS", help="run on a Dask scheduler")
    p.set_defaults(func=cmd_assess_fatigue)

    p = sub.add_parser("bag-repair", help="make a bag left by a crash (SIGKILL, power loss) "
                       "readable: index, footer and metadata.yaml rebuilt")
    p.add_argument("bag", type=Path, help="bag folder")
    p.set_defaults(func=cmd_bag_repair)

    p = sub.add_parser("plot", help="figures and statistics of a CSV or a rosbag2 bag")
    p.add_argument("run", help="CSV from 'simulate', or a bag folder/file from 'recorder'")
    p.add_argument("--out", type=Path, help="folder for the PNG files (default: beside the run)")
    p.add_argument("--namespace", default="", help="simulator namespace in a bag holding several")
    p.add_argument("--thickness", type=POSITIVE, default=0.03,
                   help="wall thickness for the S-N thickness correction [m]")
    p.set_defaults(func=cmd_plot)

    p = sub.add_parser("study", help="one of the paper's studies (their names: study --help), "
                       "or all")
    if wanted("study"):
        from .studies import STUDIES

        p.add_argument("name", choices=list(STUDIES) + ["all"])
    else:
        p.add_argument("name")
    _add_parallel_options(p)
    p.set_defaults(func=cmd_study)

    p = sub.add_parser("sweep", help="any parameter over a list or range, seeds averaged")
    p.add_argument("--preset", default="tether")
    p.add_argument("--param", help="parameter name (as in the YAML files)")
    p.add_argument("--values", help="'a,b,c' or 'start:stop:count'")
    p.add_argument("--file", type=Path, help="YAML: preset, param, values, seeds, duration, set")
    p.add_argument("--set", action="append", metavar="NAME=VALUE", help="fixed overrides")
    _add_parallel_options(p)
    p.set_defaults(func=cmd_sweep)
    return parser


def cmd_warm(args: argparse.Namespace) -> int:
    from .warm import warm

    print(f"tlp_tether_sim: numba kernels compiled or loaded in {warm():.1f} CPU s")
    return 0


#: Exit codes of every command (README, *Command line*).
EXIT_OK, EXIT_INTERNAL, EXIT_BAD_INPUT, EXIT_DIVERGED, EXIT_INTERRUPTED = 0, 1, 2, 3, 130
#: Set to 1 to see the traceback of an internal error (exit code 1) instead of its one line.
TRACEBACK_VARIABLE = "TLP_TETHER_SIM_TRACEBACK"


def _one_line(err: BaseException) -> str:
    return " ".join(str(err).split()) or type(err).__name__


def main(argv: Sequence[str] | None = None) -> int:
    """Run a command; bad input exits 2 and a model that diverges or has no static state 3,
    each with one line on stderr (``error: ...``), never a traceback."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["live"]:  # ROS arguments pass through untouched
        from .nodes.live import main as live_main

        return live_main(argv[1:])
    # the command's word: only its options need what they are built from (build_parser)
    command = next((a for a in argv if not a.startswith("-")), "")
    args = build_parser(command).parse_args(argv)
    from .bag import BagError

    try:
        return args.func(args)
    except SimulationError as err:
        print(f"error: {_one_line(err)}", file=sys.stderr)
        return EXIT_DIVERGED
    except (ParameterError, BagError, OSError) as err:
        print(f"error: {_one_line(err)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as err:  # noqa: BLE001 - a bug: one line, the trace on request
        if os.environ.get(TRACEBACK_VARIABLE) == "1":
            raise
        print(f"error: internal error ({type(err).__name__}: {_one_line(err)[:300]}); set "
              f"{TRACEBACK_VARIABLE}=1 to see where, and please report it", file=sys.stderr)
        return EXIT_INTERNAL
