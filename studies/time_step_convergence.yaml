title: "Time step of the critical sweeps: 0.002 s against 0.001 s"
thesis_section: "4.6.1"
analysis: time_step_convergence
quick: false   # three ground sweeps and single runs (about 20 s): `make studies-all`
purpose: |
  The thesis integrates the lorry by fourth-order Runge-Kutta with a fixed step; cw used
  0.001 s. Its RK4 stability limit is 0.0093 s (the stiffest mode, the wheels' lateral
  motion on their suspensions; `crosswind_cli.vehicle.stability`), and cw refuses a larger
  step. Running the critical sweeps with ten road realisations at 0.002 s halves their cost;
  this study measures what the step changes: the Figure 4.30 table (one realisation) and
  single runs at 80 km/h at 0.001, 0.002 and 0.0025 s.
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
thesis:
  time_steps: [0.001, 0.002, 0.0025]
  chosen: 0.002
  table_within_kmh: 2.0
discussion: |
  At 0.002 s the accident speeds stay within a bisection step or two of the 0.001 s table
  and the peak load transfer ratios agree to a few parts in ten thousand; configs/ground.yaml
  and configs/tower.yaml use 0.002 s. The road's shortest wavelength (0.35 m) is then still
  sampled four times per wavelength at 150 km/h (0.083 m per step).
