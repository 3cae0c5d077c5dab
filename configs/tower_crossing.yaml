# The lorry passing the towers of the cable-stayed bridge by the full road vehicle-bridge-wind
# method (thesis 8.6.1): 80 km/h on the upwind first lane, turbulent crosswind of 15 m/s mean,
# Class B roughness in plane, driver (0.2, 0.7), starting 277.8 m before the deck (on the deck
# at 12.501 s, the left tower's centre at 27.981 s, the right one's at 58.941 s, off at
# 74.421 s). Near each tower the vehicle's deck coefficients (Table 6.4) are multiplied by the
# shielding ratios of the reconstructed 'thesis_tower' set; the criteria are evaluated within
# 3 tower widths around each tower (8.5).
seed: 20140601
vehicle: {source: two_axle_lorry, speed: 80 km/h}
driver: {enabled: true, lambda1: 0.2, lambda2: 0.7, reaction_time: 0.25}
road: {kind: plane, roughness_class: B, length: 2048.0}
wind: {from_side: right, mean_speed: 15.0, gust: null, turbulence: {}}
aerodynamics: {vehicle: ground, vehicle_on_deck: deck}
bridge:
  model: {kind: cable_stayed}
  n_modes: 50
  time_step: 0.001
  crossing: {approach_length: 277.8, lane_side: upwind, lane_offset: 11.0}
towers: {positions: pylons, width: 10.0, shielding: thesis_tower, window_widths: 3.0}
simulation: {time_step: 0.001, distance: 1693.8}
assessment: {window: towers}
