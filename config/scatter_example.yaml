# An ILLUSTRATIVE fatigue scatter diagram for `python -m tlp_tether_sim assess fatigue`:
# not the data of any site. Replace it with your site's diagram (Hs, Tp, share of the year).
description: illustrative four-bin diagram, shares add up to one year
curve: D-cathodic                  # DNV-RP-C203 D, seawater with cathodic protection
stress_concentration_factor: 1.0   # on every stress range
design_fatigue_factor: 10.0        # the design life is the fatigue life / DFF
duration: 1800                     # s simulated per sea state (longer: steadier damage)
seeds: 1                           # random seas per sea state, damage averaged
peak_enhancement: 3.3              # JONSWAP gamma (DNV-RP-C205 3.5.5) of the states with a Tp
sea_states:                        # each: Hs [m], Tp [s], and probability or hours_per_year
  - {name: calm, significant_wave_height: 1.0, peak_period: 6.0, probability: 0.45}
  - {name: moderate, significant_wave_height: 3.0, peak_period: 8.5, probability: 0.40}
  - {name: rough, significant_wave_height: 6.0, peak_period: 11.0, probability: 0.14}
  - {name: storm, significant_wave_height: 10.0, peak_period: 14.0, hours_per_year: 87.66}
