title: "How many road realisations make the accident speeds stable"
thesis_section: "4.7.2, 9.2"
analysis: critical_realisations
quick: false   # four ground sweeps (about a minute on 2 cores): `make studies-all`
purpose: |
  The accident speeds of Figure 4.30 come from one realisation of the Class B road: which
  bump lies under a wheel during the 0.5 s gust decides a verdict near its threshold (the
  thesis recommends more samples for a reliability analysis, 9.2 point 4). cw's critical
  sweep runs N realisations of the road, each its own accident-speed search, and reports the
  median accident speed with the 10-90 % band. This study runs configs/ground.yaml for two
  seeds with one realisation and with the config's thirty, and compares the tables.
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
thesis:
  seeds: [20140101, 7]
  stable_within_kmh: {overturning: 3, course_deviation: 3, rotation: 3, axle_overturning: 10, wheel_unloading: 10}
discussion: |
  With one realisation the verdicts of the two seeds differ by up to 19 km/h wherever a
  threshold is crossed within a bump's reach, and one seed finds an overturning at 10 m/s
  that the other does not. With thirty the medians of overturning and course deviation,
  which integrate the gust's push over the whole 0.5 s, move by a couple of km/h. The axle
  and wheel criteria move by up to about ten: at 15 and 20 m/s their per-realisation accident
  speeds fall into two groups (a bump under the upwind rear wheel at the gust's onset or
  not; the 10-90 % band spans 40-50 km/h there), so their median sits between the groups
  and shifts with the draw; more realisations narrow it only as one over the square root of
  their number (ten gave shifts of up to 31 km/h). The band is the statement to act on for
  those criteria. configs/ground.yaml therefore uses thirty realisations (about 27 s on 2
  cores); the tower's two sweeps in configs/tower.yaml use ten, where the course deviation
  decides (studies/tower_accident_speed.md), and its ground comparison thirty, as
  configs/ground.yaml.
