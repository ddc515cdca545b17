# A hybrid, not the benchmark: the tendons of Gadagi & Benaroya (2006) under the hull of the
# MIT/NREL TLP (Matha 2009, NREL/SR-500-45891), read by tlp_tether_sim.model.layout.Layout. The
# benchmark as published, with its own tendons and site, is mit_nrel_tlp_benchmark_layout.yaml.
# Positions from the MAP input file of the OpenFAST
# regression-test model of this platform (github.com/OpenFAST/r-test,
# glue-codes/openfast/5MW_TLP_DLL_WTurb_WavesIrr_WavesMulti/NRELOffshrBsline5MW_MIT_NREL_TLP_MAP.dat,
# commit 6bdd4df91da17969c625c412e2c2982a269d4845): 8 lines, two from each of four fairleads on
# spokes 27 m from the centre at 0, 90, 180 and 270 deg (see config/mit_nrel_tlp_hull.yaml).
# The waves travel along +x, so the spokes are bow (+x, down-wave), port (+y), stern (-x) and
# starboard (-y); the two tendons of a spoke share its fairlead.
name: paper_tendon_mit_nrel_hull
source: >-
  OpenFAST r-test 5MW_TLP_DLL_WTurb_WavesIrr_WavesMulti, MAP input file (commit 6bdd4df9): eight
  tendon positions, two per spoke, fairleads 27 m from the centre; the tendons are the paper's
notes: >-
  Every tendon is the base's: the paper's 260 m tendon at the paper's site (325 m of water) under
  the benchmark platform's hull (tlp_tendon), 7.5 times stiffer axially than the benchmark's own
  lines, each at the tension that balances the hull's buoyancy and weight shared
  eight ways. Coupled (the default): the hull of mit_nrel_tlp_hull.yaml is a rigid body moved by
  the waves, the current and these tendons' forces. Prescribed (layout --platform prescribed):
  the platform's motion is that of its reference point on the still-water level at its centre
  from the RAOs of the same hull moored by eight massless springs of this tendon
  (mit_nrel_tlp_rao_origin.yaml). Either way each connector moves rigidly with the platform,
  55 m below the still-water level.
base: tlp_tendon
platform: coupled
axial_law: linear  # tension_only moves this layout's records at rounding level with no segment slack (not yet explained)
hull: mit_nrel_tlp_hull.yaml
platform_rao: mit_nrel_tlp_rao_origin.yaml
tendons:
  - {name: bow_1, x: 27.0, y: 0.0}
  - {name: bow_2, x: 27.0, y: 0.0}
  - {name: port_1, x: 0.0, y: 27.0}
  - {name: port_2, x: 0.0, y: 27.0}
  - {name: stern_1, x: -27.0, y: 0.0}
  - {name: stern_2, x: -27.0, y: 0.0}
  - {name: starboard_1, x: 0.0, y: -27.0}
  - {name: starboard_2, x: 0.0, y: -27.0}
