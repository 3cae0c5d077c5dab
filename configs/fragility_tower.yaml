# Monte Carlo accident fragility of the lorry passing a bridge tower (issue 7; thesis 9.2,
# point 4): the practical method of 8.6.3 (the tower on open ground at 250 m, the
# reconstructed shielding, driver (0.2, 0.7), Class B in plane), under turbulent crosswind
# of mean speed 6 to 20 m/s, at 60, 80 and 100 km/h; 40 wind realisations per point (the
# road is one realisation for all). For each accident type: its probability with a 95 %
# Clopper-Pearson interval, a lognormal fragility curve (median, beta), and the mean wind
# speed at which the probability reaches 10 % and 50 %.
# `cw sweep configs/fragility_tower.yaml` writes results/fragility_tower.h5 (/points, /fragility).
seed: 20140101
simulation: {time_step: 0.001, distance: 290.0, stop_after_window: true}
vehicle: {source: two_axle_lorry, speed: 80 km/h}
driver: {enabled: true, lambda1: 0.2, lambda2: 0.7, reaction_time: 0.25}
road: {kind: plane, roughness_class: B, length: 512.0}
wind:
  from_side: right
  mean_speed: 15.0
  ramp_time: 3.0
  gust: null
  turbulence: {}
aerodynamics: {vehicle: deck}
towers: {positions: [250.0], width: 10.0, shielding: thesis_tower, window_widths: 3.0}
assessment: {window: towers}
sweep:
  kind: fragility
  wind: {path: wind.mean_speed, values: [6, 8, 10, 12, 14, 16, 18, 20]}
  vehicle_speeds: [60 km/h, 80 km/h, 100 km/h]
  realisations: 40
  criteria: [overturning, course_deviation]
  confidence: 0.95
  probability_levels: [0.1, 0.5]
