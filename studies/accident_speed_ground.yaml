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
  simulation: {time_step: 0.002, duration: 10.0, stop_after_window: true}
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
    realisations: 30
thesis: {}
discussion: |
  Figure 4.30 is printed as a plot only, so its curves cannot be compared number by number;
  the thesis's findings about it are checked instead, on the medians of thirty road
  realisations (each its own accident-speed search; the band in brackets is their 10-90 %
  range). One realisation of the Class B road decided a verdict near its threshold: at a
  30 m/s gust overturning failed at 40 km/h, passed from 45 to 60 and failed again from
  65 km/h. Across realisations the axle and wheel criteria, whose thresholds a bump under
  one wheel crosses, have bands of 20-50 km/h; overturning and course deviation, which
  integrate the gust's push, are narrow. The '*' still marks rows where some realisation's
  grid passes again above its first failure. There is no wind before the gust, so the
  course deviation measured from the window's entry is the thesis's (the lateral position
  at the gust's onset is the lane centre within millimetres). Rotation (0.2 rad of yaw
  within 0.5 s) does not occur in the range, consistent with the thesis reporting only
  overturning and course deviation. The time step is 0.002 s (studies/time_step_convergence.md).
