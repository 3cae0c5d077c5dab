title: "Accident vehicle speed passing a tower against the open ground (Figure 8.28)"
thesis_section: "8.6.4"
analysis: tower_accident_speed
quick: true   # run by `make studies` and checked by `make test` against studies/tower_accident_speed.reference.json
purpose: |
  `configs/tower.yaml`: the accident vehicle speed by each criterion for the lorry passing
  a tower by the practical method of 8.6.3 (the tower on open ground at 250 m, a steady
  crosswind of 10 to 30 m/s ramped in over 3 s, driver (0.2, 0.7), Class B in plane, the
  criteria within 3 tower widths of the tower), against the open ground under a sudden
  0.5 s gust of the same speed (the Figure 4.30 case of configs/ground.yaml).
config:
  seed: 20140101
  simulation: {time_step: 0.001, distance: 290.0, stop_after_window: true}
  vehicle: {source: two_axle_lorry, speed: 80 km/h}
  driver: {enabled: true, lambda1: 0.2, lambda2: 0.7, reaction_time: 0.25}
  road: {kind: plane, roughness_class: B}
  wind: {from_side: right, mean_speed: 15.0, ramp_time: 3.0, gust: null}
  aerodynamics: {vehicle: deck}
  towers: {positions: [250.0], width: 10.0, shielding: thesis_tower, window_widths: 3.0}
  assessment: {window: towers}
  sweep:
    kind: critical
    outer: {path: wind.mean_speed, values: [10, 15, 20, 25, 30]}
    vehicle_speed: {start: 20 km/h, stop: 150 km/h, step: 5 km/h}
    resolution: 1 km/h
    criteria: [overturning, axle_overturning, wheel_unloading, course_deviation, rotation]
    comparison:
      group: critical_ground
      label: on the open ground (sudden 0.5 s gust of the same speed, Figure 4.30)
      outer_path: wind.gust.speed
      set:
        towers: null
        wind: {from_side: right, mean_speed: 0.0, ramp_time: 0.0, gust: {speed: 30.0, start: 5.0, duration: 0.5}}
        aerodynamics: {vehicle: ground}
        driver: {enabled: false}
        road: {kind: line, roughness_class: B}
        simulation: {time_step: 0.001, duration: 10.0, distance: null, stop_after_window: true}
        assessment: {window: gust}
thesis: {}
discussion: |
  Figure 8.28 is a plot; its two findings are checked. Passing the tower the lorry meets a
  steady crosswind (its speed is the instantaneous wind in the window, the thesis's
  accident gust speed) and its driver, whose proportional steering leaves a steady lane
  offset growing with the wind (about 0.5 m at 15 m/s): course deviation comes at the
  lowest vehicle speed of the range from 15 m/s on, so the course-deviation accident
  speeds mostly measure that offset plus the tower's push, not the tower alone. On the
  ground the 0.5 s gust gives the driver no time to act (the Figure 4.30 case has none).
