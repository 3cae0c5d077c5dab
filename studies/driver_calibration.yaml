title: "Driver parameters by lane change, and the steering ratio"
thesis_section: "4.7.1.3"
analysis: driver_calibration
quick: true   # run by `make studies` and checked by `make test` against studies/driver_calibration.reference.json
purpose: |
  The thesis calibrates the driver of equation 4.52 with a 3.75 m lane change without
  wind: lambda1 and lambda2 each in 0.2, 0.4, ..., 1.0; a pair passes when the lateral
  position converges to the new lane and the steer angle never exceeds 90 degrees. It
  reports the passing pairs (0.2, 0.4), (0.2, 0.6), (0.2, 0.8) and (0.2, 1.0). This study
  repeats the calibration at 100 km/h twice: with the driver's delta read as the front
  road-wheel angle (steering ratio 1), and as the steering-wheel angle of a lorry with a
  steering ratio of 20 (cw's default). It is the calibration behind that default.
config:
  seed: 1
  simulation: {time_step: 0.002, duration: 40.0}
  vehicle: {source: two_axle_lorry, speed: 100 km/h}
  driver: {enabled: true, reaction_time: 0.25}
  road: {kind: smooth}
  wind: {gust: null}
  assessment: {window: [0.0, 40.0]}
thesis:
  passing_pairs: [[0.2, 0.4], [0.2, 0.6], [0.2, 0.8], [0.2, 1.0]]
  calibration:
    values: [0.2, 0.4, 0.6, 0.8, 1.0]
    lane_width: 3.75
    settle_band: 0.05          # m: converged when within this of the new lane ...
    settle_time: 10.0          # s: ... over the last 10 s
    max_steering_wheel_deg: 90.0
    steering_ratios: [1.0, 20.0]
discussion: |
  Read as the road-wheel angle, the driver's output is far too strong for a lorry at
  speed: with the 0.25 s delay the closed loop is unstable for every pair and the lane
  change never settles. The thesis's criterion of 90 degrees on the steer angle, and its
  wording (the driver rotates the steering wheel), fit a steering-wheel angle; with a
  steering ratio of 20, within the usual range of heavy vehicles, the passing set is the
  thesis's. The speed of the thesis's calibration is not stated; 100 km/h is the speed of
  its gust example. The default steering_ratio of 20 comes from this study and is recorded
  in docs/assumptions.md; set driver.steering_ratio to 1 for the literal reading.
