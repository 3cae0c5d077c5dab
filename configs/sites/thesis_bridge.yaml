# A site's wind-warning table (part 17): `cw warnings configs/sites/thesis_bridge.yaml` runs the fleet
# past a tower of the thesis's bridge (configs/site_tower.yaml, the practical method of thesis
# 8.6.3 at the deck's 50 m) in winds from 8 directions, and gives per class and sector the
# anemometer wind from which an advisory speed, then closure, is needed; the hours a year each
# costs in the example climate below; the accidents a year of unrestricted traffic.
# studies/site_warnings.md sets it beside four published operating rules.
name: thesis bridge (example site)
case: ../site_tower.yaml
road_bearing: 0.0            # deg from north: the forward lanes head north (the westerlies cross it)
anemometer:
  height: 10.0               # m: the WMO's standard mast beside the bridge head
  roughness_length: 0.03     # m: open flat land (WMO exposure)
  mean_time: 600.0           # s: 10-min means
  gust_time: 3.0             # s: 3-s gusts
  reports: both
fleet:                       # shares: an example mix (docs/assumptions.md "The example site")
  - {vehicle: car, share: 0.70, legal_speed: 110 km/h, advisory_speeds: [60 km/h]}
  - {vehicle: van, share: 0.12, legal_speed: 100 km/h, advisory_speeds: [60 km/h]}
  - {vehicle: two_axle_lorry, share: 0.04, legal_speed: 80 km/h, advisory_speeds: [60 km/h, 40 km/h]}
  - {vehicle: empty_box_lorry, share: 0.02, legal_speed: 80 km/h, advisory_speeds: [60 km/h, 40 km/h]}
  - {vehicle: articulated_laden, share: 0.04, legal_speed: 80 km/h, advisory_speeds: [60 km/h, 40 km/h]}
  - {vehicle: articulated_empty, share: 0.02, legal_speed: 80 km/h, advisory_speeds: [60 km/h, 40 km/h]}
  - {vehicle: coach, share: 0.06, legal_speed: 100 km/h, advisory_speeds: [60 km/h, 40 km/h]}
sectors: 8
wind_speeds: [8, 11, 14, 17, 20, 23, 26]   # m/s: the anemometer's 10-min means the fragilities are run at
realisations: 20
criteria: [overturning, course_deviation]
acceptance:
  probability: 1.0e-3        # an accident in 1000 crossings at that wind is the most a class may run at
  confidence: upper          # the cautious reading: the fragility's upper 95 % bound
  level: 0.95
  max_dispersion: 0.5
crossings_per_year: 1.1e7    # 30 000 vehicles a day (Storebælt carries about 35 000)
climate:                     # an example climate, not a measured one (docs/assumptions.md "The example site"):
  kind: weibull              # 10-min means at 10 m, 6.1 m/s a year on average, storms from the south-west to west
  first_centre: 0.0
  sectors:
    - {frequency: 0.08, shape: 2.0, scale: 6.0}    # N
    - {frequency: 0.08, shape: 2.0, scale: 5.5}    # NE
    - {frequency: 0.10, shape: 2.1, scale: 5.5}    # E
    - {frequency: 0.10, shape: 2.1, scale: 6.0}    # SE
    - {frequency: 0.14, shape: 2.1, scale: 7.0}    # S
    - {frequency: 0.20, shape: 2.2, scale: 8.0}    # SW
    - {frequency: 0.18, shape: 2.2, scale: 8.0}    # W
    - {frequency: 0.12, shape: 2.0, scale: 7.0}    # NW
