# The 1.27 m aluminium lab beam of Gadagi & Benaroya (2006), Table 2. SI units.
/**:
  ros__parameters:
    preset: lab_beam
    length: 1.27                  # m
    outer_diameter: 0.0254        # m
    inner_diameter: 0.022         # m
    drag_diameter: 0.0254         # m
    buoyancy_diameter: 0.0254     # m
    density: 2770.0               # kg/m^3
    youngs_modulus: 7.3e10        # Pa
    # K and M_p are not given for the lab beam. Both are scaled from the full-size tether so the
    # model keeps its dimensionless base fixity K L / EI = 0.659 (Table 5 values) and tip-mass
    # ratio M_p / (m L) = 0.268 (50 t on 187 t of tether): EI = 652 N m^2, m L = 0.445 kg.
    # No single K reproduces the paper's zero-tension results (docs/studies/lab_base_spring).
    base_spring_stiffness: 338.4  # N m/rad
    tip_mass: 0.119               # kg
    rotary_inertia: true
    tension_direction: vertical
    structural_damping_ratio: 0.0 # the paper: "structural damping is not used"
    yield_stress: 9.65e7          # Pa
    water_depth: 1.05             # m (the top 0.22 m stands in air)
    anchor_height: 0.0            # m
    fluid_density: 999.0          # kg/m^3, fresh water (tank)
    gravity: 9.81                 # m/s^2
    drag_coefficient: 1.0
    inertia_coefficient: 1.5      # as printed in Table 2
    added_mass_coefficient: 1.0
    # The paper's Morison load is transverse only (eq. 1): no wave load along the axis, so its
    # preset keeps none (axial_wave_load is true by default for other tendons).
    axial_wave_load: false
    significant_wave_height: 0.3957  # m, peak frequency 2 rad/s
    wave_components: 100
    wave_energy_fraction: 0.999
    wave_seed: 1
    tension: 0.0                  # N (0B; the paper sweeps 0B..100B, B = buoyancy = 5.2 N)
    tension_min: 0.0              # N
    tension_max: 2000.0           # N
    # slew limit of the applied tension: 100 N/s moves the tension from 0 to 100B (520 N) in
    # about 5 s, the pace of a hand-operated lab tensioner
    tension_rate_limit: 100.0     # N/s
    nodes: 120                    # converged: f1..f3 within 0.1 % for every boundary (docs/studies/convergence.md); the paper used 14
    time_step: 0.002              # s
    rho_infinity: 0.9
    initial_state: static
