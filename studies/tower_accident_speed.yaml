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
  simulation: {time_step: 0.002, distance: 290.0, stop_after_window: true, max_lateral_offset: 2.0}
  vehicle: {source: two_axle_lorry, speed: 80 km/h}
  driver: {enabled: true, lambda1: 0.2, lambda2: 0.7, reaction_time: 0.25}
  road: {kind: plane, roughness_class: B, length: 409.6}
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
    label: passing the tower (practical method, 8.6.3)
    realisations: 10
    comparisons:
      - group: critical_no_tower
        label: the same without the tower (shielding off, the same window and wind)
        set:
          towers.varying_coefficients: false
      - group: critical_ground
        label: on the open ground (sudden 0.5 s gust of the same speed, Figure 4.30)
        outer_path: wind.gust.speed
        set:
          sweep.realisations: 30
          towers: null
          wind: {from_side: right, mean_speed: 0.0, ramp_time: 0.0, gust: {speed: 30.0, start: 5.0, duration: 0.5}}
          aerodynamics: {vehicle: ground}
          driver: {enabled: false}
          road: {kind: line, roughness_class: B}
          simulation: {time_step: 0.002, duration: 10.0, distance: null, stop_after_window: true}
          assessment: {window: gust}
thesis: {}
discussion: |
  Figure 8.28 is a plot; its findings are checked on the medians of ten road realisations
  (thirty for the ground comparison, as configs/ground.yaml). A two-seed check made once
  for this release (not repeated by this study; studies/critical_realisations.md does it
  for the ground) moved the ten realisations' medians of the tower's course deviation by
  2 km/h and the 'lost' speeds not at all; the axle and wheel criteria by up to 8 km/h,
  and at 10 m/s one seed's median axle overturning was the other's 'none'.
  Two definitions changed the tower's verdicts from the earlier table, where course deviation
  read "<=20" (the range's first speed) for every wind from 15 m/s. The course deviation is
  now measured from the cg's position on entering the tower's window: the thesis's
  proportional driver holds the lorry 0.3-0.5 m off its lane in the steady wind before the
  tower (studies/driver_lane_offset.md), and that offset is the driver's, not the tower's.
  And a lorry that leaves its lane before the tower is reported as lost (the 'lost' column)
  instead of as a course deviation: from about 18 m/s at 80 km/h the delayed driver loop
  diverges in the steady wind, with or without a tower, so at 25 and 30 m/s the lorry never
  reaches the tower in its lane at any speed of the range ('lost' in every column); the
  thesis's driver cannot hold a lane in such winds, and neither can cw's trim driver. At
  15 m/s the tower brings the course deviation down to about 100 km/h against about 130 km/h
  for the same window without the tower, which is what the tower adds; course deviation
  still comes before overturning, as the thesis finds. Counting the accidents the thesis
  counts (overturning and course deviation) and the loss of the lorry, the tower's first
  comes at or below the ground's under the sudden 0.5 s gust of the same speed at every
  wind (the finding gives the numbers). Counting the axle and wheel criteria too, it does
  not: on the ground the axle overturning (LTR_f or LTR_r, on a road in line without a
  driver) comes at lower median speeds (the last finding's evidence). The
  comparison mixes three differences (the steady wind against a gust, the driver, the
  coefficient set), which is why cw now also reports the no-tower
  baseline. The thesis's accident gust speed of 23.36 m/s at 80 km/h comes from its
  turbulent realisation of 8.6.1 (studies/tower_passage.md) and is not a value of this table.
