title: "Accident vehicle speed against gust speed on the open road (Figure 4.30)"
thesis_section: "4.7.2"
analysis: accident_speed
quick: true   # run by `make studies` and checked by `make test` against studies/accident_speed_ground.reference.json
purpose: |
  For gust speeds of 10 to 30 m/s the lowest vehicle speed, between 20 and 150 km/h, at
  which each accident criterion fails within the 0.5 s gust: overturning by LTR_v,
  overturning by LTR_f / LTR_r, zero load on a wheel, course deviation (0.5 m) and
  rotation (0.2 rad). The coarse grid is the thesis's 5 km/h; each bracket is bisected
  to 1 km/h. This is the config `configs/ground.yaml` that `make demo` runs.
config:
  seed: 20140101
  simulation: {time_step: 0.001, duration: 10.0, stop_after_window: true}
  vehicle: {source: two_axle_lorry, speed: 100 km/h}
  driver: {enabled: false}
  road: {kind: line, roughness_class: B}
  wind: {from_side: right, mean_speed: 0.0, gust: {speed: 30.0, start: 5.0, duration: 0.5}}
  aerodynamics: {vehicle: ground}
  assessment: {window: gust}
  sweep:
    kind: critical
    outer: {path: wind.gust.speed, values: [10, 15, 20, 25, 30]}
    vehicle_speed: {start: 20 km/h, stop: 150 km/h, step: 5 km/h}
    resolution: 1 km/h
    criteria: [overturning, axle_overturning, wheel_unloading, course_deviation, rotation]
thesis: {}
discussion: |
  Figure 4.30 is printed as a plot only, so its curves cannot be compared number by number;
  the thesis's findings about it are checked instead. The accident speeds here are for one
  realisation of the Class B road: near a threshold a bump under an unloaded wheel can
  decide the verdict, which is why some criteria are not monotone in vehicle speed (the
  table marks them). Rotation (0.2 rad of yaw within 0.5 s) does not occur in the range,
  consistent with the thesis reporting only overturning and course deviation.
