"""A TLP's tendons: where each one is and how it differs from the others (a layout file).

File format (``config/mit_nrel_tlp_benchmark_layout.yaml``)::

    name: mit_nrel_tlp
    source: where the positions come from
    base: tlp_tendon            # a preset or a parameter file: every tendon starts from it
    platform_rao: file.yaml     # motion_source rao: the RAOs of the platform's reference point
    platform: coupled           # or prescribed: the base's motion_source moves every top
    hull: file_hull.yaml        # the rigid platform of ``platform: coupled`` (model/hull.py)
    hydrodynamics: file.npz     # optional: the coupled hull's panel data (model/panel_hull.py)
    second_order_loads: false   # with them: the sum-frequency wave loads too (default false)
    axial_law: linear           # optional: the base's axial_law unless --set gives one
                                # (tension_only: a slack segment carries no force)
    failures:                   # optional (coupled): tendons that break (model/failure.py)
      - {tendon: bow_1, time: 100.0}            # at 100 s
      - {tendon: stern_1, tension: 8.0e6}       # when its top tension first exceeds 8 MN
    tendons:
      - {name: bow_1, x: 27.0, y: 0.0}
      - {name: stern_1, x: -27.0, y: 0.0, overrides: {tension: 4.0e6}}

Positions are horizontal, in the platform's frame at rest (REP-103: x along the waves, which
are long-crested along x, y to port; y only names a tendon). ``overrides`` changes any of the
tendon's own parameters (section, length, tension, node count, ...); what the whole layout shares
cannot be overridden: the sea, the current, the site, the time step and the platform's motion.

The platform's motion (surge, heave, pitch from ``motion_source``) is that of its reference
point on the still-water level above the platform's centre (the point of the RAO table); each
tendon's top connector is at (x, z_top), z_top = anchor_height + length - water_depth, and moves
with the rigid platform (:func:`~.platform.connector_states`). With ``platform: coupled`` that
motion is not prescribed but solved with the tendons' forces (:mod:`.coupled_platform`).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Mapping

from .boundary import TopBoundary
from .failure import Failure, read_failures
from .node_parameters import PLATFORMS
from .parameters import SPEC_BY_NAME, ParameterError, TetherParameters
from ..files import read_mapping
from .presets import PRESETS, load_parameter_file, load_preset, resolve_config_file

#: Parameters one layout shares: one sea, one site, one clock, one platform.
SHARED = ("significant_wave_height", "spectrum", "peak_period", "peak_enhancement",
          "wave_components", "wave_energy_fraction", "wave_seed", "wave_heading", "spreading",
          "spreading_exponent", "wave_directions", "current_heading", "current_speed",
          "current_profile", "current_exponent", "current_table", "water_depth",
          "fluid_density", "gravity", "time_step", "rho_infinity", "ramp_time", "tendon_model",
          "top_boundary", "motion_source", "rao_file", "surge_amplitude", "surge_frequency",
          "surge_phase", "heave_amplitude", "heave_frequency", "heave_phase", "pitch_amplitude",
          "pitch_frequency", "pitch_phase")
#: A tendon's name: it names its ROS sub-namespace (``tendon_<name>``).
NAME = re.compile(r"[a-z][a-z0-9_]{0,31}")
#: Horizontal positions beyond this are no platform's [m].
MAX_RADIUS = 500.0
#: Most tendons of a layout (a TLP has 4 to 16; each is a stepper and its topics).
MAX_TENDONS = 64
_KEYS = {"name", "source", "notes", "base", "platform_rao", "platform", "hull", "tendons",
         "hydrodynamics", "second_order_loads", "failures", "axial_law"}
_TENDON_KEYS = {"name", "x", "y", "overrides"}


@dataclass(frozen=True)
class Tendon:
    """One tendon of a layout: its name, plan position [m] and its parameters."""

    name: str
    x: float
    y: float
    params: TetherParameters

    @property
    def connector_height(self) -> float:
        """z of the top connector above the still-water level [m] (negative: below)."""
        p = self.params
        return p.anchor_height + p.length - p.water_depth


@dataclass(frozen=True)
class Layout:
    """The tendons of one platform, sharing a sea, a clock and the platform's motion."""

    name: str
    source: str
    base: TetherParameters
    tendons: tuple[Tendon, ...]
    platform: str = "prescribed"
    hull: Path | None = None   # the hull file of a coupled platform
    #: the coupled hull's panel data (:mod:`.panel_hull`); None: the strip theory of the hull
    hydrodynamics: Path | None = None
    #: with panel data: the second-order sum-frequency wave loads too (off unless asked:
    #: :mod:`.panel_hull` says why)
    second_order_loads: bool = False
    #: tendons that break during a run (:mod:`.failure`; a coupled platform only)
    failures: tuple[Failure, ...] = ()

    @classmethod
    def load(cls, path: str | Path, changes: Mapping[str, Any] | None = None,
             platform: str | None = None, hydrodynamics: str | None = None,
             second_order_loads: bool | None = None) -> "Layout":
        """Read and check a layout file (a path, or a file name in the config folder);
        ``changes`` apply to the base before the tendons' overrides (``--set``); ``platform``
        (``prescribed`` or ``coupled``), ``hydrodynamics`` (a file, or ``none``: the strip
        theory) and ``second_order_loads`` replace the file's.

        Raises
        ------
        ParameterError
            Naming the file, the tendon and what is wrong.
        """
        path = resolve_config_file(path)
        where = f"layout {str(path)!r}"
        data = read_mapping(path, where, "a mapping with a 'tendons' list")
        unknown = sorted(map(str, set(data) - _KEYS))
        if unknown:
            raise ParameterError(f"{where}: unknown key(s) {', '.join(unknown)}; known: "
                                 f"{', '.join(sorted(_KEYS))}")
        base_name = data.get("base", "tlp_tendon")
        for key, value in (("base", base_name), ("platform", data.get("platform") or ""),
                           ("platform_rao", data.get("platform_rao") or ""),
                           ("hull", data.get("hull") or "")):
            if not isinstance(value, str):
                raise ParameterError(f"{where}: '{key}' must be text (a name or a file)")
        base_changes = dict(changes or {})
        if "axial_law" in data:  # else the base's own (tension_only does not yet converge in
            law = data["axial_law"]  # the coupled step at a hanging slack segment: README)
            if law not in SPEC_BY_NAME["axial_law"].choices:
                raise ParameterError(f"{where}: axial_law = {law!r}; allowed: "
                                     + ", ".join(SPEC_BY_NAME["axial_law"].choices))
            base_changes.setdefault("axial_law", law)
        folder = path.parent  # the files a layout names are relative to it
        if data.get("platform_rao"):
            base_changes.setdefault("rao_file",
                                    str(resolve_config_file(str(data["platform_rao"]), folder)))
        try:
            base = (load_preset(base_name, **base_changes) if base_name in PRESETS
                    else load_parameter_file(resolve_config_file(base_name, folder),
                                             base_changes))
        except (ParameterError, OSError) as e:
            raise ParameterError(f"{where}: base {base_name!r}: {e}") from None
        tendons = data.get("tendons")
        if not isinstance(tendons, list) or not tendons:
            raise ParameterError(f"{where}: 'tendons' must be a non-empty list of "
                                 "{name, x, y[, overrides]}")
        platform = platform or data.get("platform", "prescribed")
        if platform not in PLATFORMS:
            raise ParameterError(f"{where}: platform = {platform!r}; allowed: "
                                 + ", ".join(PLATFORMS))
        hull = None
        if data.get("hull"):
            hull = resolve_config_file(str(data["hull"]), folder)
            if not hull.is_file():
                raise ParameterError(f"{where}: hull file {str(hull)!r} not found")
        if platform == "coupled":
            if hull is None:
                raise ParameterError(f"{where}: platform coupled needs 'hull' (a hull file)")
            if not base.top.prescribed:
                raise ParameterError(f"{where}: platform coupled needs top_boundary motion "
                                     f"(the base has {base.top_boundary!r})")
        if len(tendons) > MAX_TENDONS:
            raise ParameterError(f"{where}: {len(tendons)} tendons, more than the limit of "
                                 f"{MAX_TENDONS}")
        for key in ("name", "source"):
            if not isinstance(data.get(key, ""), str):
                raise ParameterError(f"{where}: '{key}' must be text")
        panel = data.get("hydrodynamics") if hydrodynamics is None else hydrodynamics
        if panel is not None and str(panel).lower() != "none":
            panel = resolve_config_file(str(panel))
            if not panel.is_file():
                raise ParameterError(f"{where}: hydrodynamics file {str(panel)!r} not found")
        else:
            panel = None
        second = (data.get("second_order_loads", False) if second_order_loads is None
                  else second_order_loads)
        if not isinstance(second, bool):
            raise ParameterError(f"{where}: second_order_loads = {second!r}; allowed: true, "
                                 "false")
        seen: set[str] = set()  # the names so far: the duplicate check is linear
        members = tuple(_tendon(where, i, t, base, seen) for i, t in enumerate(tendons))
        failures = read_failures(data.get("failures"), where, (t.name for t in members))
        if failures and platform != "coupled":
            raise ParameterError(f"{where}: failures need platform coupled (a prescribed "
                                 "platform's motion cannot answer a lost tendon)")
        return cls(str(data.get("name", path.stem)), str(data.get("source", "")), base,
                   members, platform, hull, panel, second, failures)

    @classmethod
    def single(cls, params: TetherParameters, x: float = 0.0, name: str = "tendon") -> "Layout":
        """One tendon of ``params`` at (x, 0)."""
        return cls(name, "", params, (Tendon(name, float(x), 0.0, params),))

    def without(self, *names: str) -> "Layout":
        """This layout less the tendons ``names`` (the damaged condition: :mod:`.damaged`),
        with no failures."""
        unknown = [n for n in names if n not in self.names]
        if unknown:
            raise ParameterError(f"without: tendon(s) {', '.join(map(repr, unknown))} not in "
                                 f"layout {self.name!r}; its tendons: {', '.join(self.names)}")
        kept = tuple(t for t in self.tendons if t.name not in names)
        if not kept:
            raise ParameterError(f"without {', '.join(names)}: layout {self.name!r} would have "
                                 "no tendon left")
        return replace(self, name=f"{self.name} without {', '.join(names)}", tendons=kept,
                       failures=())

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(t.name for t in self.tendons)

    @property
    def coupled(self) -> bool:
        """True when the platform's motion is solved with the tendons."""
        return self.platform == "coupled"

    @property
    def top(self) -> TopBoundary:
        """Every tendon's top boundary: the base's, its motion from the hull when coupled."""
        return self.base.top.coupled() if self.coupled else self.base.top


def _tendon(where: str, index: int, entry: Any, base: TetherParameters,
            seen: set[str]) -> Tendon:
    """Check one entry of the list; ``seen`` holds the names before it (a duplicate is
    refused) and gets this one."""
    if not isinstance(entry, dict):
        raise ParameterError(f"{where}: tendon {index + 1} must be a mapping "
                             "{name, x, y[, overrides]}, got " + repr(entry)[:60])
    name = entry.get("name")
    label = f"{where}: tendon {index + 1} ({repr(name)[:40]})"
    unknown = sorted(map(str, set(entry) - _TENDON_KEYS))
    if unknown:
        raise ParameterError(f"{label}: unknown key(s) {', '.join(unknown)}; known: "
                             f"{', '.join(sorted(_TENDON_KEYS))}")
    if not isinstance(name, str) or not NAME.fullmatch(name):
        raise ParameterError(f"{label}: name must match {NAME.pattern} (it names the ROS "
                             "namespace tendon_<name>)")
    if name in seen:
        raise ParameterError(f"{label}: duplicate name {name!r}")
    seen.add(name)
    position = []
    for axis in ("x", "y"):
        value = entry.get(axis)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ParameterError(f"{label}: {axis} must be a number [m], got {repr(value)[:40]}")
        if not math.isfinite(value) or abs(value) > MAX_RADIUS:
            raise ParameterError(f"{label}: {axis} = {value!r} is outside "
                                 f"[-{MAX_RADIUS:g}, {MAX_RADIUS:g}] m")
        position.append(float(value))
    overrides = entry.get("overrides") or {}
    if not isinstance(overrides, dict):
        raise ParameterError(f"{label}: overrides must be a mapping of parameter: value")
    bad = sorted(map(str, (k for k in overrides if k not in SPEC_BY_NAME)))
    if bad:
        raise ParameterError(f"{label}: unknown override(s) {', '.join(bad)} (the parameter "
                             "names of the YAML files)")
    shared = sorted(k for k in overrides if k in SHARED)
    if shared:
        raise ParameterError(f"{label}: {', '.join(shared)} cannot differ between tendons "
                             "(one sea, site, time step and platform motion per layout)")
    try:
        params = base.replace(**overrides)
    except ParameterError as e:
        raise ParameterError(f"{label}: {e}") from None
    return Tendon(name, position[0], position[1], params)


__all__ = ["Layout", "Tendon", "SHARED", "PLATFORMS"]
