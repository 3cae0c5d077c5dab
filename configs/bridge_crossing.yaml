# The coupled road vehicle-bridge-wind case of thesis 6.8: the lorry crossing the cable-stayed
# bridge (344 + 688 + 344 m) in Lane 1, the upwind outer lane, at 60 km/h under a 10 m/s mean
# turbulent crosswind, Class B roughness in plane, driver (0.2, 0.7). It starts 277.8 m before
# the deck (on the deck at 16.668 s, midspan 57.947 s, off at 99.227 s) and runs 40 m past it.
# `cw run configs/bridge_crossing.yaml -o results/crossing.h5` writes /history (with
# vehicle_on_deck), /bridge (midspan histories and spectra), /modes and, with comfort on,
# /comfort over the deck.
seed: 20140601
vehicle:
  speed: 60 km/h
driver: {enabled: true, lambda1: 0.2, lambda2: 0.7}
road: {kind: plane, roughness_class: B, length: 2048.0}
wind:
  mean_speed: 10.0   # m/s
  gust: null
  turbulence: {}
aerodynamics:
  vehicle: ground          # on the approach roads (Table 4.1)
  vehicle_on_deck: deck    # on the deck (Table 6.4)
bridge:
  model: {kind: cable_stayed}
  n_modes: 50
  time_step: 0.001         # s, equal to simulation.time_step
  crossing:
    approach_length: 277.8 # m
    lane_side: upwind
    lane_offset: 11.0      # m
    vehicle_coefficients: deck
    deck_influence: true
simulation:
  time_step: 0.001         # s
  distance: 1693.8         # m: 277.8 approach + 1376 deck + 40
assessment: {window: all}
comfort:
  enabled: true
  start_distance: 277.8    # m: the deck's start
  end_distance: 1653.8     # m: its end
