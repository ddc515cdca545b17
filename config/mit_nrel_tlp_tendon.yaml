# A tendon of the MIT/NREL TLP as published: the benchmark's own line at the benchmark's own site,
# its top following a fairlead of that platform (config/mit_nrel_tlp_hull.yaml) in a JONSWAP sea
# with current. SI units; one file for the node (--params-file) and the CLI (--config).
#
# Source: the OpenFAST regression-test model of the platform (github.com/OpenFAST/r-test, folder
# glue-codes/openfast/5MW_TLP_DLL_WTurb_WavesIrr_WavesMulti), which implements Matha (2009),
# NREL/SR-500-45891. Files and commits read:
#   MAP  = NRELOffshrBsline5MW_MIT_NREL_TLP_MAP.dat                 (6bdd4df91da17969c625c412e2c2982a269d4845)
#   MAPs = linux-gnu/5MW_TLP_DLL_WTurb_WavesIrr_WavesMulti.MAP.sum   (22aa3c82b9ab118be4d3c573ccd1acef2863af25)
#   MD   = NRELOffshrBsline5MW_MIT_NREL_TLP_MoorDyn.dat             (6bdd4df91da17969c625c412e2c2982a269d4845)
#   FEA  = NRELOffshrBsline5MW_MIT_NREL_TLP_FEAMooring.dat          (8546d7cc389569c73df7f21bc1a5a783c8da1a80)
#   HD   = NRELOffshrBsline5MW_MIT_NREL_TLP_HydroDyn.dat            (26caf0267d0b0a1b543b40218d6448f416bbaa54)
# (the .fst of the case, CompMooring 1, runs MAP; MoorDyn and FEAMooring hold the same line).
#
# The line: EA = 1.5e9 N, 116.027 kg/m in air, diameter 0.127 m (MAP, MD), unstretched length
# 151.73 m from an anchor on the sea bed (z = -200 m, HD WtrDpth) to a fairlead 47.89 m below the
# still water level; MAP's solution (MAPs) is 3.833 MN at the fairlead and 3.680 MN at the anchor,
# 152.11 m between them (FEA LStrLen). MAP and MoorDyn give no section, only EA, the mass and a
# hydrodynamic diameter (MD: EI 0, a cable). The section here is a steel tube chosen to give
# exactly that line:
#   * E = 2.1e11 Pa (steel) and outer diameter = MAP's 0.127 m; the steel area EA / E =
#     7.1429e-3 m^2 sets the inner diameter, sqrt(Do^2 - 4 EA / (pi E)) = 0.0838715 m (wall
#     21.6 mm): EA = 1.5e9 N exactly.
#   * mass: MAP's 116.027 kg/m is 2.07 times the mass of any steel section with this EA (56.1 kg/m)
#     and 17 % more than a solid steel bar of 0.127 m; the line's mass is no steel tube's. It is
#     kept as given, in the density over the steel area: 116.027 / 7.1429e-3 = 16243.78 kg/m^3
#     (the mass moves with the line, it adds no stiffness).
#   * wet weight: buoyancy and drag on MAP's 0.127 m, 12.984 kg/m displaced (FEA LDMassDen): wet
#     weight 1010.85 N/m against MAP's omega 1010.50 N/m (MAPs; +0.03 %).
#   * EI = E pi (Do^4 - Di^4) / 64 = 2.172e6 N m^2: the bending stiffness of that tube. The
#     benchmark's lines have none (MD EI 0) and both ends are pinned here as there
#     (base_spring_stiffness and top_spring_stiffness 0), so the tube's EI only stiffens the
#     slight curvature of a tendon whose tension varies along it: the platform's 6x6 tendon
#     stiffness changes by less than 1e-6 between the solid bar of this area (EI / 2.5) and
#     10 EI; were both ends clamped, the tube's EI would add 0.78 % to the surge stiffness
#     (test/test_tendon_stiffness.py).
# Stress: the strain under the pretension is T / EA = 0.26 % whatever the section, so any steel
# tube with this EA carries 537 MPa at rest. Matha (2009) gives no material; the yield stress is
# that of the strongest common weldable steels (690 MPa: EN 10025-6 S690Q, API 5L X100), and the
# utilisation at rest is then 0.97 of the storm allowable (0.8 Fy). The benchmark's tendons were
# not sized as steel tubes: the design checks on them say what such a tube would see.
/**:
  ros__parameters:
    preset: mit_nrel_tlp_tendon
    top_boundary: motion
    motion_source: rao
    # the bow fairlead's RAOs (x = 27 m, z = -47.89 m) of the hull on its own eight lines as
    # massless springs; the command that writes it is in its header
    rao_file: mit_nrel_tlp_benchmark_rao.yaml
    top_spring_stiffness: 0.0     # N m/rad: pinned at the fairlead, as MAP and MoorDyn's lines
    # The sea and current of the tlp_tendon preset, so that the two compare like for like:
    # r-test's HD WaveHs 6 m, WaveTp 10 s (gamma from DNV-RP-C205 3.5.5.5 for Tp / sqrt(Hs) =
    # 4.08). r-test's case has no current (HD CurrMod 0) and its waves come from 15 deg with
    # cos-2s spreading (HD WaveDir, WaveDirMod 1): the planar tendon takes head seas only; the
    # 0.5 m/s current is this package's assumption (--set current_speed=0 for r-test's)
    spectrum: jonswap
    significant_wave_height: 6.0  # m
    peak_period: 10.0             # s
    peak_enhancement: 2.873
    wave_components: 100
    wave_energy_fraction: 0.999
    wave_seed: 1
    ramp_time: 20.0               # s: build-up over two peak periods (see tlp_tendon.yaml)
    current_speed: 0.5            # m/s at the surface, along the waves
    current_profile: power
    current_exponent: 0.142857142857
    axial_wave_load: true
    axial_added_mass_coefficient: 0.0   # MD CaAx 0
    length: 151.73                # m, unstretched (MAP UnstrLen); stretched 152.11 m at rest
    outer_diameter: 0.127         # m, MAP Diam
    inner_diameter: 0.0838715197  # m: EA / E of steel (header)
    drag_diameter: 0.127          # m
    buoyancy_diameter: 0.127      # m
    density: 16243.78             # kg/m^3: MAP's 116.027 kg/m over the steel area (header)
    youngs_modulus: 2.1e11        # Pa, steel: EA = 1.5e9 N (MAP EA), EI = 2.172e6 N m^2
    base_spring_stiffness: 0.0    # N m/rad: pinned at the anchor
    tip_mass: 0.0                 # kg: MAP and MoorDyn have no point mass at the fairlead
    rotary_inertia: true
    tension_direction: vertical
    # Unloading: the tube carries a brief compression as a beam (its bending modes respond to
    # the mean of an axial force that changes faster than they do); the run stops only when
    # the compression, averaged over the first buckling mode's time scale (19 s here), passes
    # the Euler load pi^2 EI / L^2 = 931 N: a slack event and its snap are run through
    buckling_guard: averaged
    # Internal damping of the line, MD BA = 6.0e6 N s on the strain rate: a Kelvin-Voigt time
    # constant BA / EA = 4.0e-3 s, given here as the damping ratio it makes at the first axial
    # mode of the motion-driven tendon (fixed-fixed, 11.85 Hz): 4.0e-3 * 74.447 / 2
    structural_damping_ratio: 0.148893
    yield_stress: 6.9e8           # Pa (header: stress)
    design_condition: storm       # working-stress allowable (model/code_check.py)
    allowable_fraction_storm: 0.8
    utilisation_trip: 1.0
    water_depth: 200.0            # m, HD WtrDpth; MAP anchors at the sea bed
    anchor_height: 0.0            # m
    fluid_density: 1025.0         # kg/m^3, HD WtrDens
    gravity: 9.81                 # m/s^2, MAPs
    # Morison coefficients of the line: MD Cd 1.6, Ca 1.0 (C_m = 1 + C_a)
    drag_coefficient: 1.6
    inertia_coefficient: 2.0
    added_mass_coefficient: 1.0
    # MAP's fairlead tension at r-test's fairlead and anchor (MAPs "T [N]" of every line); the
    # static stretch it gives this tendon, 0.380 m, puts its top at MAP's fairlead, z = -47.89 m
    tension: 3833338.091          # N; 30.667 MN for eight (the hull's excess buoyancy: 31.33 MN)
    tension_min: 0.0              # N
    tension_max: 4.93e6           # N: the yield load Fy A of the tube
    tension_rate_limit: 1.0e6     # N/s
    nodes: 120
    time_step: 0.02               # s
    rho_infinity: 0.9
    initial_state: static
