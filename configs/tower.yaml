# Accident vehicle speed of the high-sided lorry passing a bridge tower, against the
# crosswind speed, by each criterion, and the same on the open ground (thesis Figure 8.28).
#   passing the tower, by the practical method of 8.6.3: the lorry on the ground with the
#   tower at 250 m, under a steady crosswind (ramped in over 3 s, then held), driver
#   (0.2, 0.7), Class B roughness in plane; near the tower its coefficients are the deck
#   set's (Table 6.4) times the shielding ratios of the reconstructed 'thesis_tower' set
#   (8.5-8.8); the criteria are evaluated while the cg is within 3 tower widths (30 m)
#   around the tower (8.5), where the steady crosswind is also the largest instantaneous
#   wind speed, the thesis's accident gust speed;
#   on the open ground (/critical_ground): the Figure 4.30 case of configs/ground.yaml, a
#   sudden 0.5 s gust of the same speed, no driver, Class B in line.
#   without the tower (/critical_no_tower): the same practical method with the shielding
#   off, so that the table shows what the tower adds;
#   the course deviation is measured from the cg's position on entering the window (the
#   deviation the tower causes); a lorry that leaves its lane before the tower is 'lost'.
# `cw sweep configs/tower.yaml` writes results/tower.h5: /critical and /points (tower),
# /critical_no_tower, /points_no_tower, /critical_ground and /points_ground (ground).
seed: 20140101
simulation:
  time_step: 0.002           # s (studies/time_step_convergence.md: within 0.1 % of 0.001 s)
  distance: 290.0            # m: 40 m past the tower
  stop_after_window: true    # the verdicts only look inside the tower's window
  max_lateral_offset: 2.0    # m: a lorry this far off its lane has left it (lost): nothing after counts
vehicle:
  source: two_axle_lorry     # thesis Table 4.2
  speed: 80 km/h
driver: {enabled: true, lambda1: 0.2, lambda2: 0.7, reaction_time: 0.25}
road: {kind: plane, roughness_class: B, length: 409.6}   # m: the run's 290 m on one period
wind:
  from_side: right
  mean_speed: 15.0           # m/s, the swept steady crosswind
  ramp_time: 3.0             # s
  gust: null
aerodynamics:
  vehicle: deck              # Table 6.4: the far-field set the shielding ratios refer to
towers:
  positions: [250.0]         # m along the road (practical method: the tower on open ground)
  width: 10.0                # m, B_T = L_V / 1.35 (thesis 7.2)
  shielding: thesis_tower
  window_widths: 3.0
assessment:
  window: towers
sweep:
  kind: critical
  outer: {path: wind.mean_speed, values: [10, 15, 20, 25, 30]}
  vehicle_speed: {start: 20 km/h, stop: 150 km/h, step: 5 km/h}
  resolution: 1 km/h
  criteria: [overturning, axle_overturning, wheel_unloading, course_deviation, rotation]
  label: passing the tower (practical method, 8.6.3)
  realisations: 10          # road realisations: median and 10-90 % band (studies/critical_realisations.md)
  comparisons:
    - group: critical_no_tower
      label: the same without the tower (shielding off, the same window and wind)
      set:
        towers.varying_coefficients: false
    - group: critical_ground
      label: on the open ground (sudden 0.5 s gust of the same speed, Figure 4.30)
      outer_path: wind.gust.speed
      set:
        sweep.realisations: 30   # as configs/ground.yaml (studies/critical_realisations.md)
        towers: null
        wind: {from_side: right, mean_speed: 0.0, ramp_time: 0.0, gust: {speed: 30.0, start: 5.0, duration: 0.5}}
        aerodynamics: {vehicle: ground}
        driver: {enabled: false}
        road: {kind: line, roughness_class: B}
        simulation: {time_step: 0.002, duration: 10.0, distance: null, stop_after_window: true}
        assessment: {window: gust}
