# Accident vehicle speed of the high-sided lorry under a sudden crosswind gust on the
# open road: the thesis's Figure 4.30 study (section 4.7.2).
#   gust speed 10..30 m/s step 5; vehicle speed 20..150 km/h step 5, bisected to 1 km/h
#   road: ISO 8608 Class B roughness in line; no driver (as in the 4.7.1 case the study
#   follows: within the 0.5 s gust a driver with a 0.25 s delay barely acts, 4.7.1.3)
#   criteria within the 0.5 s gust: |LTR_v| > 0.9, |LTR_f| or |LTR_r| > 0.9,
#   a wheel load at zero, lateral deviation > 0.5 m, |yaw| > 0.2 rad (thesis 4.6.1)
seed: 20140101
simulation:
  time_step: 0.002          # s (studies/time_step_convergence.md: within 0.1 % of 0.001 s)
  duration: 10.0            # s
  stop_after_window: true   # the verdicts only look inside the gust window
vehicle:
  source: two_axle_lorry    # thesis Table 4.2
  speed: 100 km/h
driver:
  enabled: false
road:
  kind: line
  roughness_class: B
wind:
  from_side: right
  mean_speed: 0.0
  gust: {speed: 30.0, start: 5.0, duration: 0.5}
aerodynamics:
  vehicle: ground           # thesis Table 4.1
assessment:
  window: gust
sweep:
  kind: critical
  outer: {path: wind.gust.speed, values: [10, 15, 20, 25, 30]}
  vehicle_speed: {start: 20 km/h, stop: 150 km/h, step: 5 km/h}
  resolution: 1 km/h
  criteria: [overturning, axle_overturning, wheel_unloading, course_deviation, rotation]
  realisations: 30         # road realisations: median and 10-90 % band (studies/critical_realisations.md)
