"""A TLP hull as a rigid body in six degrees of freedom, and its linear response to waves.

The platform of a tendon's ``rao`` motion source and of a coupled layout
(:mod:`.coupled_platform`), computed instead of typed in: its response amplitude operators at
the tendon's connector follow from the hull's mass, its hydrodynamics and its own tendons, so a
RAO table can say exactly where each number comes from (``python -m tlp_tether_sim
platform-rao`` writes ``config/*_rao.yaml`` from ``config/*_hull.yaml``).

Frame (REP-103, as the tendon's ``tether_anchor``, and as WAMIT and OpenFAST): origin on the
still water level at the platform's centre, x down-wave at heading 0, y to port, z up. Degrees of
freedom xi = (surge, sway, heave, roll, pitch, yaw) of the origin (:data:`HULL_DOFS`), the
rotations about +x, +y, +z (right-handed: pitch tips +z towards +x). A point r = (x, y, z) of the
hull moves by xi_t + theta x r to first order (:func:`.rigid_motion.rigid_map`; pitch and roll of
a TLP < 1 deg); the second-order connector kinematics of a coupled step are in
:mod:`.rigid_motion`. The planar hull of a head sea is the sub-matrix of (surge, heave, pitch)
(:data:`PLANAR`). A heading beta is the direction the waves travel, from +x towards +y; the
elevation a cos(omega t) at the origin is a cos(omega t - k (x cos beta + y sin beta)) at (x, y).

Hydrodynamics: strip theory on vertical circular columns (what is *not* strip theory is named):

* horizontal: rho A (1 + C_a) a_h(z) per unit length along the wave's direction, times the
  MacCamy-Fuchs diffraction factor (:func:`maccamy_fuchs`, the exact linear diffraction force of
  a bottom-mounted cylinder applied strip by strip: the long-wave Morison force alone
  over-predicts the force on the 18 m column of the MIT/NREL TLP above about 0.8 rad/s, where
  D / lambda > 0.2), and the long-wave added mass rho C_a A in both horizontal directions;
* vertical: the Froude-Krylov pressure on the keel, p(-d) A, plus the keel's added mass
  m_3 = rho D^3 / 6 (half a disc in infinite fluid, (8/3) rho R^3) times the particle
  acceleration there; the keel pressure's first moment, from its phase across the keel, gives a
  pitch and a roll moment;
* no yaw moment and no yaw added mass on a circular column about its own axis (the pressure on
  it passes through the axis): a hull's yaw excitation and added mass come from the columns'
  horizontal forces and added mass about the centre, nil for one central column;
* not strip theory: the radiation damping, from the excitation by the Haskind relation
  (deep-water form, integrated over :data:`HASKIND_HEADINGS` headings; the diagonal only);
  no interaction between columns, no radiation memory (the added mass is the long-wave value, a
  constant) and no wave drift: those need a panel method;
* viscous drag 0.5 rho C_d D |u_r| u_r per unit length (a vector across the column), for the
  frequency domain stochastically linearised for one sea state about the flow along the
  heading (Borgman: b = sqrt(8 / pi) sigma_ur 0.5 rho C_d D along it, half that across it,
  E|u_r| = sqrt(2 / pi) sigma_ur), iterated to a fixed point, as the frequency-domain codes do
  (e.g. NREL's RAFT);
* hydrostatics: the water plane (area and second moments) and the moments of buoyancy and
  weight, as WAMIT writes them (rho g V z_B - m g z_G in roll and pitch, -rho g V x_B + m g x_G in
  roll-yaw, -rho g V y_B + m g y_G in pitch-yaw).

Tendons (the hull's own, each a straight vertical line from its connector to the sea bed, axial
stiffness EA / L, top tension T, lateral stiffness T / L unless given): the springs along the
connector's three displacements, and the moment of the pretension about the origin moving with
the hull, whose lever arm turns with it, (r . F) I - r F^T with F = (0, 0, -T): -T z in roll and
pitch, T x in roll-yaw and T y in pitch-yaw (these two vanish summed over a balanced layout).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from pathlib import Path

import numpy as np
from scipy import special

from .parameters import ParameterError, TetherParameters
from ..files import count_limit, read_mapping
from .rigid_motion import rigid_map
from .waves import depth_ratio, wavenumber

#: Hull degrees of freedom, in the order of the matrices (as WAMIT and OpenFAST).
HULL_DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
#: Indices of surge, heave and pitch: the planar hull of a head sea.
PLANAR = (0, 2, 4)
#: Headings of the Haskind integral [-]: the trapezoidal rule on a periodic integrand, exact for
#: one column's cos^2 directivity, spectrally convergent for several columns.
HASKIND_HEADINGS = 72
#: Most entries of each list of a hull file (masses, columns, tendons).
MAX_PARTS = 256


def maccamy_fuchs(x: np.ndarray) -> np.ndarray:
    """Diffraction factor of the inertia force on a vertical cylinder, k R = ``x`` (F,):
    the MacCamy & Fuchs (1954) force over the long-wave one, 2 / (i pi x^2 H1'(x)) with the
    Hankel function H1 = J1 - i Y1 of the e^{i omega t} convention; 1 as x -> 0, and about
    0.5 with a phase lag of 30 deg at x = 1.5 (D / lambda = 0.48)."""
    x = np.maximum(np.asarray(x, dtype=float), 1e-8)
    hankel = special.jvp(1, x) - 1j * special.yvp(1, x)
    return 2.0 / (1j * math.pi * x * x * hankel)


@dataclass(frozen=True)
class RigidMass:
    """A rigid part of the platform: its mass at (x, y, z) [kg, m] and its own inertia tensor
    about its centre [kg m^2] (products as ElastoDyn's PtfmXYIner: the tensor's entries,
    -integral x y dm)."""

    mass: float
    z: float
    pitch_inertia: float = 0.0
    x: float = 0.0
    y: float = 0.0
    roll_inertia: float = 0.0
    yaw_inertia: float = 0.0
    xy_inertia: float = 0.0
    xz_inertia: float = 0.0
    yz_inertia: float = 0.0

    def inertia(self) -> np.ndarray:
        """The own inertia tensor about the part's centre, (3, 3) [kg m^2]."""
        return np.array([[self.roll_inertia, self.xy_inertia, self.xz_inertia],
                         [self.xy_inertia, self.pitch_inertia, self.yz_inertia],
                         [self.xz_inertia, self.yz_inertia, self.yaw_inertia]])


#: Keys of one of a hull file's ``masses`` (``mass`` and ``z`` required).
MASS_KEYS = tuple(f.name for f in fields(RigidMass))
_INERTIAS = ("roll_inertia", "pitch_inertia", "yaw_inertia")


@dataclass(frozen=True)
class Column:
    """A vertical circular column from its keel at z = -draft up through the water line."""

    x: float          # [m]
    y: float          # [m]
    diameter: float   # [m]
    draft: float      # [m]

    @property
    def area(self) -> float:
        """Water-plane area [m^2]."""
        return math.pi / 4.0 * self.diameter**2

    @property
    def second_moment(self) -> float:
        """Second moment of its water plane about its own axis, pi D^4 / 64 [m^4]."""
        return math.pi / 64.0 * self.diameter**4


@dataclass(frozen=True)
class HullTendon:
    """One of the hull's own tendons: connector at (x, y, z), stiffness EA / L, tension T."""

    x: float
    y: float
    z: float
    stiffness: float  # EA / L [N/m]
    length: float     # [m]
    tension: float    # top tension [N]
    lateral: float | None = None  # horizontal stiffness at the top [N/m]; None: tension / length
    mass: tuple[float, float] = (0.0, 0.0)  # (axial, transverse) inertia moving with the top [kg]

    @property
    def pendulum(self) -> float:
        """Horizontal restoring per metre of top offset [N/m]."""
        return self.tension / self.length if self.lateral is None else self.lateral


def pretension_moment_stiffness(r: np.ndarray, force: np.ndarray) -> np.ndarray:
    """(3, 3) restoring of the rotations [N m/rad] from a constant ``force`` (3,) [N] at the
    point ``r`` (3,) [m] of the hull, its moment taken about the origin moving with the hull
    and its lever arm turning with it: -d/dtheta (theta x r) x F = (r . F) I - r F^T."""
    return float(r @ force) * np.eye(3) - np.outer(r, force)


def _line_matrix(x: float, y: float, moments: tuple[float, float, float],
                 weights: np.ndarray | None = None) -> np.ndarray:
    """(6, 6): integral over the vertical line at (x, y) of f(z) g(z)^T W g(z) dz, g (2, 6) the
    horizontal rows of :func:`rigid_map` at height z, W (2, 2) ``weights`` (the identity:
    the same in both horizontal directions), from the moments of f, integral f z^k dz (k = 0, 1,
    2)."""
    w = np.eye(2) if weights is None else weights
    g0 = rigid_map(x, y, 0.0)[:2]
    g1 = rigid_map(x, y, 1.0)[:2] - g0  # per metre of height
    m0, m1, m2 = moments
    cross = g0.T @ w @ g1
    return m0 * (g0.T @ w @ g0) + m1 * (cross + cross.T) + m2 * (g1.T @ w @ g1)


def coupled_modes(mass: np.ndarray, stiffness: np.ndarray, tol: float = 1e-12
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Undamped modes of ``mass`` (n, n) and ``stiffness`` (n, n): natural periods [s] (n,) and
    mode shapes (n, n), column j the mode dominated by degree of freedom j (by kinetic energy,
    one mode to each).

    The degrees of freedom that neither matrix couples (entries below ``tol`` of the diagonals'
    geometric mean) are solved apart: a symmetric hull's surge-pitch and sway-roll pairs have
    the same periods, and an eigensolver would return any mixture of the two from one joint
    problem. A mode with no restoring has an infinite period.
    """
    # here, not at the top: scipy.optimize costs 0.18 CPU s to import, and the simulators'
    # start-up imports this module without asking for modes
    from scipy.optimize import linear_sum_assignment

    n = mass.shape[0]
    parent = list(range(n))

    def root(i: int) -> int:
        while parent[i] != i:
            i = parent[i]
        return i

    for a in (mass, stiffness):
        for i in range(n):
            for j in range(i + 1, n):
                scale = math.sqrt(abs(a[i, i] * a[j, j]))
                link = abs(a[i, j]) + abs(a[j, i])
                if link > tol * scale if scale > 0.0 else link > 0.0:
                    parent[root(j)] = root(i)
    periods, shapes = np.full(n, math.inf), np.zeros((n, n))
    for group in sorted({root(i) for i in range(n)}):
        idx = [i for i in range(n) if root(i) == group]
        block = np.ix_(idx, idx)
        w2, vec = np.linalg.eig(np.linalg.solve(mass[block], stiffness[block]))
        w2, vec = w2.real, vec.real
        # each mode's kinetic-energy share per degree of freedom, phi_i^2 M_ii / sum: free of
        # the units that mix metres and radians; one mode per degree of freedom, the assignment
        # of largest total share (a mode's largest component alone can name two modes alike)
        energy = vec**2 * np.diag(mass[block])[:, None]
        energy /= energy.sum(axis=0)
        _, order = linear_sum_assignment(energy, maximize=True)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(w2[order] > 0.0, 2.0 * math.pi / np.sqrt(np.abs(w2[order])), math.inf)
        periods[idx] = t
        shapes[np.ix_(idx, idx)] = vec[:, order]
    return periods, shapes


@dataclass(frozen=True)
class Hull:
    """A TLP hull (see the module docstring), from a YAML file (``config/*_hull.yaml``).

    Parameters
    ----------
    masses : tuple of RigidMass
        The rigid parts (hull, tower, rotor-nacelle assembly, ...).
    columns : tuple of Column
    tendons : tuple of HullTendon
    drag_coefficient, added_mass_coefficient : float
        Of the columns [-].
    fluid_density, gravity, water_depth : float
    source : str
    """

    masses: tuple[RigidMass, ...]
    columns: tuple[Column, ...]
    tendons: tuple[HullTendon, ...]
    drag_coefficient: float
    added_mass_coefficient: float
    fluid_density: float
    gravity: float
    water_depth: float
    source: str
    name: str = ""

    # ---- loading ----------------------------------------------------------------------------
    @classmethod
    def load(cls, path: str | Path) -> "Hull":
        """Read a hull file; :class:`ParameterError` names what is wrong.

        A mass needs ``mass`` and ``z``; ``x``, ``y`` (0: on the axis), its own inertias
        ``roll_inertia``, ``pitch_inertia``, ``yaw_inertia`` (>= 0) and products ``xy_inertia``,
        ``xz_inertia``, ``yz_inertia`` about its centre are optional (0: a point mass), so a
        file of the planar hull (``pitch_inertia`` only) still reads.
        """
        where = f"hull file {str(path)!r}"
        data = read_mapping(path, where, "a mapping of masses, columns and tendons")
        known = {"name", "source", "notes", "masses", "columns", "tendons", "water_depth",
                 "fluid_density", "gravity", "drag_coefficient", "added_mass_coefficient",
                 "rao", "sea"}
        unknown = sorted(map(str, set(data) - known))
        if unknown:
            raise ParameterError(f"{where}: unknown key(s) {', '.join(unknown)}; known: "
                                 + ", ".join(sorted(known)))

        def number(value, what: str, low: float = -math.inf, positive: bool = False) -> float:
            try:
                v = float(value)
            except (TypeError, ValueError):
                raise ParameterError(f"{where}: {what} = {repr(value)[:60]} is not a number"
                                     ) from None
            if not math.isfinite(v) or v < low or (positive and v <= 0.0):
                allowed = ("> 0" if positive else f">= {low:g}" if low > -math.inf
                           else "finite")
                raise ParameterError(f"{where}: {what} = {v!r} out of range (allowed: "
                                     f"{allowed})")
            return v

        def rows(key: str, fields_: tuple[str, ...], allowed: tuple[str, ...]) -> list[dict]:
            items = data.get(key)
            if not isinstance(items, list) or not items:
                raise ParameterError(f"{where}: '{key}' must be a non-empty list")
            count_limit(items, MAX_PARTS, where, key)
            out = []
            for i, item in enumerate(items):
                if not isinstance(item, dict) or set(fields_) - set(item):
                    raise ParameterError(f"{where}: {key}[{i}] needs {', '.join(fields_)}")
                extra = sorted(set(item) - set(allowed))
                if extra:
                    raise ParameterError(f"{where}: {key}[{i}]: unknown key(s) "
                                         f"{', '.join(extra)}; known: {', '.join(allowed)}")
                out.append(item)
            return out

        masses = []
        for i, m in enumerate(rows("masses", ("mass", "z"), MASS_KEYS)):
            values = {k: number(m.get(k, 0.0), f"masses[{i}].{k}", 0.0 if k in _INERTIAS
                                else -math.inf) for k in MASS_KEYS if k != "mass"}
            part = RigidMass(number(m["mass"], f"masses[{i}].mass", positive=True), **values)
            tensor = part.inertia()
            if np.linalg.eigvalsh(tensor).min() < -1e-9 * max(np.trace(tensor), 1.0):
                raise ParameterError(f"{where}: masses[{i}]: the inertia tensor "
                                     f"{tensor.tolist()} kg m^2 is not positive semi-definite "
                                     "(products of inertia too large for the moments)")
            masses.append(part)
        columns = tuple(
            Column(number(c["x"], f"columns[{i}].x"), number(c["y"], f"columns[{i}].y"),
                   number(c["diameter"], f"columns[{i}].diameter", positive=True),
                   number(c["draft"], f"columns[{i}].draft", positive=True))
            for i, c in enumerate(rows("columns", ("x", "y", "diameter", "draft"),
                                       ("x", "y", "diameter", "draft"))))
        depth = number(data.get("water_depth"), "water_depth", positive=True)
        tendons = []
        tendon_keys = ("x", "y", "z", "axial_stiffness", "tension")
        for i, t in enumerate(rows("tendons", tendon_keys,
                                   tendon_keys + ("unstretched_length",))):
            z = number(t["z"], f"tendons[{i}].z")
            length = depth + z
            if length <= 0.0:
                raise ParameterError(f"{where}: tendons[{i}].z = {z} is below the sea bed "
                                     f"(allowed: > {-depth:g} m)")
            ea = number(t["axial_stiffness"], f"tendons[{i}].axial_stiffness", positive=True)
            unstretched = number(t.get("unstretched_length", length),
                                 f"tendons[{i}].unstretched_length", positive=True)
            tendons.append(HullTendon(number(t["x"], f"tendons[{i}].x"),
                                      number(t["y"], f"tendons[{i}].y"), z, ea / unstretched,
                                      length, number(t["tension"], f"tendons[{i}].tension", 0.0)))
        return cls(tuple(masses), columns, tuple(tendons),
                   number(data.get("drag_coefficient", 0.0), "drag_coefficient", 0.0),
                   number(data.get("added_mass_coefficient", 1.0), "added_mass_coefficient", 0),
                   number(data.get("fluid_density", 1025.0), "fluid_density", positive=True),
                   number(data.get("gravity", 9.81), "gravity", positive=True), depth,
                   str(data.get("source", "")), str(data.get("name", Path(path).stem)))

    def with_tendon_section(self, p: "TetherParameters") -> "Hull":
        """This hull moored by tendons of ``p``'s section, length and site instead of its own:
        one at each of its tendons' plan positions, connector at the top of ``p``'s tendon
        (z = anchor height + length - water depth), stiffness EA / L, and the tension that
        balances buoyancy and weight shared equally."""
        depth = p.water_depth
        z = p.anchor_height + p.length - depth
        share = self.excess_buoyancy / len(self.tendons)
        if share <= 0.0:
            raise ParameterError(f"hull {self.name}: weight exceeds buoyancy, no tendon tension")
        tendons = tuple(HullTendon(t.x, t.y, z, p.axial_stiffness / p.length, p.length, share)
                        for t in self.tendons)
        return replace(self.moored_by(tendons, f"with {len(tendons)} tendons of EA = "
                                      f"{p.axial_stiffness:.4g} N, L = {p.length:g} m in "
                                      f"{depth:g} m of water"), water_depth=depth)

    def moored_by(self, tendons: tuple[HullTendon, ...], label: str) -> "Hull":
        """This hull with ``tendons`` instead of its own, ``label`` added to its name."""
        return replace(self, tendons=tuple(tendons), name=f"{self.name} {label}")

    # ---- rigid body -------------------------------------------------------------------------
    @property
    def mass(self) -> float:
        """Total mass [kg]."""
        return sum(p.mass for p in self.masses)

    @property
    def centre_of_gravity(self) -> float:
        """z_G [m]."""
        return sum(p.mass * p.z for p in self.masses) / self.mass

    @property
    def centre_of_mass(self) -> np.ndarray:
        """(x_G, y_G, z_G) [m]."""
        return np.array([sum(p.mass * p.x for p in self.masses) / self.mass,
                         sum(p.mass * p.y for p in self.masses) / self.mass,
                         self.centre_of_gravity])

    @property
    def volume(self) -> float:
        """Displaced volume [m^3]."""
        return sum(c.area * c.draft for c in self.columns)

    @property
    def centre_of_buoyancy(self) -> float:
        """z_B [m]."""
        return sum(c.area * c.draft * (-c.draft / 2.0) for c in self.columns) / self.volume

    @property
    def buoyancy_centre(self) -> np.ndarray:
        """(x_B, y_B, z_B) [m]."""
        v = self.volume
        return np.array([sum(c.area * c.draft * c.x for c in self.columns) / v,
                         sum(c.area * c.draft * c.y for c in self.columns) / v,
                         self.centre_of_buoyancy])

    @property
    def excess_buoyancy(self) -> float:
        """Buoyancy - weight [N]: what the tendons carry."""
        return self.fluid_density * self.gravity * self.volume - self.mass * self.gravity

    def static_load(self) -> np.ndarray:
        """Buoyancy and weight on the hull at rest, (6,) [N, N m]: the excess buoyancy up, and
        its moment about the origin when the centres of buoyancy and mass are off the axis."""
        buoyancy = self.fluid_density * self.gravity * self.volume
        weight = self.mass * self.gravity
        xb, yb, _ = self.buoyancy_centre
        xg, yg, _ = self.centre_of_mass
        return np.array([0.0, 0.0, self.excess_buoyancy, buoyancy * yb - weight * yg,
                         -(buoyancy * xb - weight * xg), 0.0])

    def tension_balance(self) -> float:
        """Buoyancy - weight - sum of the tendons' top tensions [N] (0 for a hull in
        equilibrium)."""
        return self.excess_buoyancy - sum(t.tension for t in self.tendons)

    def mass_matrix(self) -> np.ndarray:
        """Rigid-body mass about the origin, (6, 6) [kg, kg m, kg m^2]: sum of m G^T G over
        the parts (G = :func:`rigid_map` at the part's centre) and their own inertia."""
        m = np.zeros((6, 6))
        for p in self.masses:
            g = rigid_map(p.x, p.y, p.z)
            m += p.mass * (g.T @ g)
            m[3:, 3:] += p.inertia()
        return m

    def added_mass(self) -> np.ndarray:
        """Added mass (long-wave limit, frequency-independent), (6, 6): rho C_a A per metre of
        each column in both horizontal directions, the keel's rho D^3 / 6 vertically."""
        rho, ca = self.fluid_density, self.added_mass_coefficient
        a = np.zeros((6, 6))
        for c in self.columns:
            d = c.draft
            a += rho * ca * c.area * _line_matrix(c.x, c.y, (d, -d * d / 2.0, d**3 / 3.0))
            vertical = rigid_map(c.x, c.y, -d)[2]
            a += rho * c.diameter**3 / 6.0 * np.outer(vertical, vertical)
        return a

    def hydrostatic_stiffness(self) -> np.ndarray:
        """Water plane and buoyancy-weight restoring, (6, 6) [N/m, N, N m/rad] (as WAMIT)."""
        rho_g = self.fluid_density * self.gravity
        k = np.zeros((6, 6))
        for c in self.columns:
            vertical = rigid_map(c.x, c.y, 0.0)[2]
            k += rho_g * c.area * np.outer(vertical, vertical)
            k[3, 3] += rho_g * c.second_moment
            k[4, 4] += rho_g * c.second_moment
        buoyancy = rho_g * self.volume
        weight = self.mass * self.gravity
        xb, yb, zb = self.buoyancy_centre
        xg, yg, zg = self.centre_of_mass
        k[3, 3] += buoyancy * zb - weight * zg
        k[4, 4] += buoyancy * zb - weight * zg
        k[3, 5] += -buoyancy * xb + weight * xg
        k[4, 5] += -buoyancy * yb + weight * yg
        return k

    def tendon_stiffness(self) -> np.ndarray:
        """Restoring of the hull's tendons, (6, 6) (module docstring): axial EA / L and the
        lateral stiffness along the connector's displacement, and the pretension's moment."""
        springs, turning = np.zeros((6, 6)), np.zeros((6, 6))
        for t in self.tendons:  # summed apart: each vanishes exactly off a symmetric layout
            g = rigid_map(t.x, t.y, t.z)
            springs += t.stiffness * np.outer(g[2], g[2]) + t.pendulum * (g[:2].T @ g[:2])
            turning[3:, 3:] += pretension_moment_stiffness(np.array([t.x, t.y, t.z]),
                                                           np.array([0.0, 0.0, -t.tension]))
        return springs + turning

    def stiffness(self) -> np.ndarray:
        """Hydrostatic plus tendon restoring, (6, 6)."""
        return self.hydrostatic_stiffness() + self.tendon_stiffness()

    def tendon_inertia(self) -> np.ndarray:
        """The tendons' inertia moving with the hull, (6, 6): each tendon's (axial,
        transverse) ``mass`` at its connector, along its vertical and both horizontal
        displacements."""
        m = np.zeros((6, 6))
        for t in self.tendons:
            axial, transverse = t.mass
            g = rigid_map(t.x, t.y, t.z)
            m += axial * np.outer(g[2], g[2]) + transverse * (g[:2].T @ g[:2])
        return m

    def modes(self) -> tuple[np.ndarray, np.ndarray]:
        """Undamped coupled modes: natural periods [s] (6,) in the order of :data:`HULL_DOFS`
        and the mode shapes (6, 6), column j the mode dominated by DOF j (long-wave added
        mass and the tendons' inertia; :func:`coupled_modes`)."""
        m = self.mass_matrix() + self.added_mass() + self.tendon_inertia()
        empty = [d for j, d in enumerate(HULL_DOFS) if m[j, j] <= 0.0]
        if empty:
            raise ParameterError(f"hull {self.name}: no inertia in {', '.join(empty)} (give "
                                 "the masses' roll_inertia / yaw_inertia)")
        return coupled_modes(m, self.stiffness())

    def natural_periods(self) -> np.ndarray:
        """Undamped natural periods of the coupled modes, sorted longest first [s] (6,)."""
        return np.sort(self.modes()[0])[::-1]

    def excitation(self, omega: np.ndarray, heading: float | np.ndarray = 0.0
                   ) -> tuple[np.ndarray, np.ndarray]:
        """Linear wave excitation per unit wave amplitude, (F, 6) complex [N/m, N m/m], for
        elevation a cos(omega t) at the origin travelling towards ``heading`` [rad] (a scalar
        or one per frequency), and the radiation damping (F, 6, 6) [N s/m, ...] at ``omega``
        (F,) [rad/s]; without drag."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        k = wavenumber(w, self.water_depth, self.gravity)
        return self._inertia_excitation(w, k, self._strips(w, k), heading)

    def drag_strips(self, count: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Gauss-Legendre strips of every column for the time-domain drag: x, y, z [m] and
        0.5 rho C_d D times the strip's length [kg/m], each (columns x ``count``,)."""
        s, weight = np.polynomial.legendre.leggauss(count)
        xs, ys, zs, bs = [], [], [], []
        for c in self.columns:
            half = c.draft / 2.0
            xs.append(np.full(count, c.x))
            ys.append(np.full(count, c.y))
            zs.append(-half + half * s)
            bs.append(0.5 * self.fluid_density * self.drag_coefficient * c.diameter * half
                      * weight)
        return (np.concatenate(xs), np.concatenate(ys), np.concatenate(zs),
                np.concatenate(bs))

    # ---- waves ------------------------------------------------------------------------------
    def _strips(self, w: np.ndarray, k: np.ndarray, count: int = 60
                ) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """For each column: Gauss-Legendre points z (Z,) on [-draft, 0], their weights [m], and
        the horizontal particle velocity there per metre of elevation at the column's axis,
        (F, Z) [1/s]."""
        s, weight = np.polynomial.legendre.leggauss(count)
        h = self.water_depth
        out = []
        for c in self.columns:
            half = c.draft / 2.0
            z = -half + half * s
            out.append((z, half * weight,
                        w[:, None] * depth_ratio(k, z + h, h, kind="cosh").T))
        return out

    def _column_loads(self, w: np.ndarray, k: np.ndarray, strips: list) -> list[tuple]:
        """Each column's excitation per unit wave amplitude at its own axis, independent of
        the heading, each (F,) complex: the horizontal force along the wave [N/m] and its
        moment about z = 0 [N m/m], the keel's vertical force [N/m] and i k p I_keel, the
        first moment of the keel pressure whose phase varies across the keel [N m/m]."""
        h, rho, g = self.water_depth, self.fluid_density, self.gravity
        out = []
        for c, (z, wz, u) in zip(self.columns, strips):
            fx = (rho * c.area * (1.0 + self.added_mass_coefficient) * 1j * w[:, None] * u
                  * maccamy_fuchs(k * c.diameter / 2.0)[:, None])
            # keel: Froude-Krylov pressure cosh(k (h - d)) / cosh(k h) and the keel's added
            # mass times the vertical particle acceleration there
            above_bed = k * (h - c.draft)
            pk = rho * g * np.exp(above_bed - k * h) * (1.0 + np.exp(-2.0 * above_bed)) / (
                1.0 + np.exp(-2.0 * k * h))                                   # p / a
            azk = -w**2 * depth_ratio(k, np.array([h - c.draft]), h, kind="sinh")[0]
            fz = pk * c.area + rho * c.diameter**3 / 6.0 * azk
            out.append((fx @ wz, (fx * z[None, :]) @ wz, fz, 1j * k * pk * c.second_moment))
        return out

    def _excite(self, k: np.ndarray, loads: list[tuple], heading) -> np.ndarray:
        """The hull's excitation (F, 6) from the columns' ``loads`` (:meth:`_column_loads`)
        for waves towards ``heading`` [rad] (scalar or (F,)): each column's phase
        e^{-i k (x cos b + y sin b)}, its horizontal force along (cos b, sin b), the moments
        r x F about the origin."""
        cb, sb = np.cos(heading), np.sin(heading)
        force = np.zeros((k.size, 6), dtype=complex)
        for c, (fh, mh, fz, keel) in zip(self.columns, loads):
            shift = np.exp(-1j * k * (c.x * cb + c.y * sb))
            force[:, 0] += shift * (cb * fh)
            force[:, 1] += shift * (sb * fh)
            force[:, 2] += shift * fz
            # roll y F_z - z F_y, pitch z F_x - x F_z, yaw x F_y - y F_x; the keel pressure's
            # first moment: -i k sin b p I about x, i k cos b p I about y
            force[:, 3] += shift * (c.y * fz - sb * mh - sb * keel)
            force[:, 4] += shift * (cb * mh - c.x * fz + cb * keel)
            force[:, 5] += shift * ((c.x * sb - c.y * cb) * fh)
        return force

    def _inertia_excitation(self, w: np.ndarray, k: np.ndarray, strips: list,
                            heading=0.0) -> tuple[np.ndarray, np.ndarray]:
        """Linear wave excitation per unit wave amplitude towards ``heading``, force (F, 6)
        complex, and radiation damping by Haskind (F, 6, 6) [N s/m, ...], at ``w`` (F,)
        [rad/s] with wavenumbers ``k``; without drag (:meth:`response` adds it)."""
        rho, g = self.fluid_density, self.gravity
        loads = self._column_loads(w, k, strips)
        force = self._excite(k, loads, heading)
        # Haskind, deep water: B_jj = k / (8 pi rho g c_g) integral over headings |X_j|^2
        # (one column: cos^2 directivity in surge and pitch, isotropic in heave)
        power = np.zeros((w.size, 6))
        for beta in np.arange(HASKIND_HEADINGS) * (2.0 * math.pi / HASKIND_HEADINGS):
            power += np.abs(self._excite(k, loads, beta)) ** 2
        power *= 2.0 * math.pi / HASKIND_HEADINGS
        damping = np.zeros((w.size, 6, 6))
        cg = g / (2.0 * np.maximum(w, 1e-12))
        for j in range(6):
            damping[:, j, j] = k * power[:, j] / (8.0 * math.pi * rho * g * cg)
        return force, damping

    def response(self, omega: np.ndarray, spectrum: np.ndarray | None = None,
                 iterations: int = 30, heading: float = 0.0) -> np.ndarray:
        """Complex RAOs of the origin, shape (F, 6) [m/m, m/m, m/m, rad/m, rad/m, rad/m], for
        elevation a cos(omega t) at the origin travelling towards ``heading`` [rad].

        With ``spectrum`` (S(omega) at ``omega`` [m^2 s/rad], omega evenly spaced) the column
        drag is linearised for that sea, iterated until the RAOs change by less than 1e-6.
        """
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        k = wavenumber(w, self.water_depth, self.gravity)
        strips = self._strips(w, k)
        inertia, radiation = self._inertia_excitation(w, k, strips, heading)
        base = (-w[:, None, None] ** 2 * (self.mass_matrix() + self.added_mass())[None]
                + 1j * w[:, None, None] * radiation + self.stiffness())

        def solve(force: np.ndarray, damping: np.ndarray) -> np.ndarray:
            z_mat = base + 1j * w[:, None, None] * damping
            return np.linalg.solve(z_mat, force[:, :, None])[:, :, 0]

        rao = solve(inertia, np.zeros_like(radiation))
        if spectrum is None or self.drag_coefficient <= 0:
            return rao
        weights = np.asarray(spectrum, float) * np.gradient(w)
        along = np.array([math.cos(heading), math.sin(heading)])
        # the linearised drag's weights along and across the flow (module docstring)
        tensor = np.outer(along, along) + 0.5 * (np.eye(2) - np.outer(along, along))
        for _ in range(iterations):
            force, damping = inertia.copy(), np.zeros_like(radiation)
            for c, (z, wz, u), b in zip(self.columns, strips,
                                        self._linear_drag(w, k, weights, strips, rao, heading)):
                # the drag force b (u - body velocity): b u excites, b body velocity damps
                shift = np.exp(-1j * k * (c.x * along[0] + c.y * along[1]))
                drive = shift * ((b[None, :] * u) @ wz)      # along the wave
                moment = shift * ((b[None, :] * u * z[None, :]) @ wz)
                force[:, 0] += along[0] * drive
                force[:, 1] += along[1] * drive
                force[:, 3] -= along[1] * moment
                force[:, 4] += along[0] * moment
                force[:, 5] += (c.x * along[1] - c.y * along[0]) * drive
                damping += _line_matrix(c.x, c.y, (b @ wz, (b * z) @ wz, (b * z * z) @ wz),
                                        tensor)[None]
            previous, rao = rao, solve(force, damping)
            if np.max(np.abs(rao - previous)) <= 1e-6 * np.max(np.abs(rao)):
                break
        return rao

    def _linear_drag(self, w: np.ndarray, k: np.ndarray, weights: np.ndarray, strips: list,
                     rao: np.ndarray, heading: float) -> list[np.ndarray]:
        """b(z) = sqrt(8 / pi) sigma_ur(z) 0.5 rho C_d D on each column's strips, with
        sigma_ur^2 = sum over frequencies of S d omega |u - body velocity|^2, the relative
        velocity along the heading."""
        cb, sb = math.cos(heading), math.sin(heading)
        out = []
        for c, (z, _, u) in zip(self.columns, strips):
            g = rigid_map(c.x, c.y, 0.0)[:2]
            g1 = rigid_map(c.x, c.y, 1.0)[:2] - g
            moving = cb * (g + z[:, None, None] * g1)[:, 0] + sb * (g + z[:, None, None]
                                                                    * g1)[:, 1]  # (Z, 6)
            body = 1j * w[:, None] * (rao @ moving.T)                          # (F, Z)
            relative = u * np.exp(-1j * k * (c.x * cb + c.y * sb))[:, None] - body
            var = (np.abs(relative) ** 2 * weights[:, None]).sum(axis=0)
            out.append(math.sqrt(8.0 / math.pi) * np.sqrt(var) * 0.5 * self.fluid_density
                       * self.drag_coefficient * c.diameter)
        return out

    def connector_rao(self, omega: np.ndarray, x: float, z: float,
                      spectrum: np.ndarray | None = None) -> np.ndarray:
        """RAOs of a tendon connector at (x, 0, z) in a head sea, shape (F, 3): surge x_p,
        heave z_p and pitch, each relative to the wave elevation at the connector's own x (the
        phase convention of :class:`~tlp_tether_sim.model.motion.RaoTable`)."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        rao = self.response(w, spectrum)
        k = wavenumber(w, self.water_depth, self.gravity)
        at = np.exp(1j * k * x)  # the elevation at x lags that at 0 by k x
        surge, heave, pitch = (rao[:, j] for j in PLANAR)
        return np.column_stack([(surge + z * pitch) * at, (heave - x * pitch) * at,
                                pitch * at])


#: Frequencies of a written RAO table [rad/s]: 0.01 rad/s apart, which resolves the surge peak
#: (half-power width about 0.01 rad/s at 0.097 rad/s for the MIT/NREL TLP) and reaches past the
#: wave components of any sea the presets use.
TABLE_OMEGA = np.round(np.arange(0.02, 4.0 + 1e-9, 0.01), 6)


def connector_table(hull: Hull, x: float, z: float, significant_wave_height: float,
                    peak_period: float, peak_enhancement: float,
                    omega: np.ndarray = TABLE_OMEGA):
    """The :class:`~tlp_tether_sim.model.motion.RaoTable` of the connector at (x, z) [m],
    drag linearised for the JONSWAP sea (Hs [m], Tp [s], gamma), with its provenance."""
    from .motion import RaoTable
    from .waves import jonswap_spectrum

    spectrum = jonswap_spectrum(omega, significant_wave_height, peak_period, peak_enhancement)
    response = hull.connector_rao(omega, x, z, spectrum)
    periods = ", ".join(f"{t:.4g}" for t in hull.natural_periods())
    source = (f"computed by tlp_tether_sim.model.hull from {hull.name} ({hull.source}); "
              f"connector at x = {x:g} m, z = {z:g} m; drag linearised for JONSWAP Hs = "
              f"{significant_wave_height:g} m, Tp = {peak_period:g} s, gamma = "
              f"{peak_enhancement:g}; natural periods of the hull {periods} s")
    return RaoTable.from_response(omega, response, source)
