# The MIT/NREL TLP as published (Matha 2009, NREL/SR-500-45891): its hull, its eight tendons and
# its site, read by tlp_tether_sim.model.layout.Layout. Everything from the OpenFAST
# regression-test model of this platform (github.com/OpenFAST/r-test,
# glue-codes/openfast/5MW_TLP_DLL_WTurb_WavesIrr_WavesMulti; files and commits in
# config/mit_nrel_tlp_tendon.yaml and config/mit_nrel_tlp_hull.yaml). MAP input file
# (NRELOffshrBsline5MW_MIT_NREL_TLP_MAP.dat, commit 6bdd4df91da17969c625c412e2c2982a269d4845):
# one line and seven repeats at 270, 180, 90, 0, 270, 180 and 90 deg, two from each of four
# fairleads on spokes 27 m from the centre at z = -47.89 m, each anchored straight below it on
# the sea bed in 200 m of water (MoorDyn file of the same folder: the same 16 points). The waves
# travel along +x, so the spokes are bow (+x, down-wave), port (+y), stern (-x) and starboard
# (-y); the two tendons of a spoke share its fairlead.
name: mit_nrel_tlp
source: >-
  OpenFAST r-test 5MW_TLP_DLL_WTurb_WavesIrr_WavesMulti: MAP and MoorDyn line data, fairlead
  and anchor positions (commit 6bdd4df9), HydroDyn water depth, ElastoDyn masses
notes: >-
  Every tendon is the base's (mit_nrel_tlp_tendon: EA 1.5e9 N, 116.027 kg/m, 151.73 m
  unstretched, pinned at both ends, MAP's 3.833 MN at the fairlead). Coupled (the default): the
  hull of mit_nrel_tlp_hull.yaml is a rigid body moved by the waves, the current and these
  tendons' forces; it starts from its static equilibrium, where it floats 8 mm above the
  fairlead height of r-test's MAP solution (this package's hull displaces 31.33 MN more than it
  weighs, the eight lines of MAP carry 30.67 MN). Prescribed (layout --platform prescribed): the
  platform's motion is that of its reference point on the still-water level at its centre from
  the RAOs of the same hull moored by its own eight lines as massless springs
  (mit_nrel_tlp_benchmark_rao_origin.yaml). Either way each connector moves rigidly with the
  platform.
base: mit_nrel_tlp_tendon
platform: coupled
axial_law: linear  # a beam: brief compression carried, sustained compression stops (the base's buckling_guard: averaged)
hull: mit_nrel_tlp_hull.yaml
platform_rao: mit_nrel_tlp_benchmark_rao_origin.yaml
tendons:
  - {name: bow_1, x: 27.0, y: 0.0}
  - {name: bow_2, x: 27.0, y: 0.0}
  - {name: port_1, x: 0.0, y: 27.0}
  - {name: port_2, x: 0.0, y: 27.0}
  - {name: stern_1, x: -27.0, y: 0.0}
  - {name: stern_2, x: -27.0, y: 0.0}
  - {name: starboard_1, x: 0.0, y: -27.0}
  - {name: starboard_2, x: 0.0, y: -27.0}
