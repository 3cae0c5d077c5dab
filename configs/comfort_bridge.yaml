# Ride comfort of the lorry crossing the cable-stayed bridge at 20 to 100 km/h (thesis 6.8.3,
# Figure 6.36): turbulent crosswind of 10 m/s mean, Class B roughness in plane, driver
# (0.2, 0.7), Lane 1 upwind; ISO 2631-1 a_wy, a_wz, a_v over the deck's 1376 m. Every speed
# drives the same road through the same wind field (seed_mode common, fixed field size).
# `cw sweep configs/comfort_bridge.yaml` writes results/comfort_bridge.h5 (/points); the
# study studies/comfort_bridge_ground.yaml adds the same on the ground.
seed: 20140601
seed_mode: common
vehicle: {source: two_axle_lorry, speed: 60 km/h}
driver: {enabled: true, lambda1: 0.2, lambda2: 0.7, reaction_time: 0.25}
road: {kind: plane, roughness_class: B, length: 2048.0}
wind:
  from_side: right
  mean_speed: 10.0
  gust: null
  turbulence: {length: 1720.0, duration: 306.0}
aerodynamics: {vehicle: ground, vehicle_on_deck: deck}
bridge:
  model: {kind: cable_stayed}
  n_modes: 50
  time_step: 0.001
  crossing: {approach_length: 277.8, lane_side: upwind, lane_offset: 11.0}
simulation: {time_step: 0.001, distance: 1693.8}
assessment: {window: all}
comfort: {enabled: true, start_distance: 277.8, end_distance: 1653.8}
sweep:
  kind: grid
  parameters:
  - path: vehicle.speed
    values: [20 km/h, 30 km/h, 40 km/h, 50 km/h, 60 km/h, 70 km/h, 80 km/h, 90 km/h, 100 km/h]
