title: "The driver in a steady crosswind: lane offset of the thesis's driver and of the trim driver"
thesis_section: "4.5, 4.7.1.3, 8.6.1"
analysis: driver_lane_offset
quick: false   # 30 runs of 40 s (about half a minute): `make studies-all`
purpose: |
  The thesis's driver (4.52) steers on the delayed lateral displacement and velocity only.
  In a steady crosswind such a proportional-derivative driver holds the lorry off its lane
  by the offset that makes its steer balance the wind: -steering_ratio delta / lambda1. This
  study measures that offset on a smooth open road (mean wind ramped in over 3 s, no tower)
  at 60, 80 and 100 km/h and 5 to 20 m/s, with the thesis's driver and with cw's trim driver
  (driver.trim_gain: an integral term on the lane offset, delayed like the others), and the
  wind at which each loses the lorry (its cg leaves the lane).
config:
  seed: 20140101
  simulation: {time_step: 0.002, duration: 40.0, max_lateral_offset: 2.0}
  vehicle: {source: two_axle_lorry, speed: 80 km/h}
  driver: {enabled: true, lambda1: 0.2, lambda2: 0.7, reaction_time: 0.25}
  road: {kind: smooth}
  wind: {from_side: right, mean_speed: 15.0, ramp_time: 3.0, gust: null}
  aerodynamics: {vehicle: deck}
  assessment: {window: [0.0, 40.0]}
thesis:
  vehicle_speeds_kmh: [60, 80, 100]
  mean_winds: [5, 10, 15, 17.5, 20]
  trim_gain: 0.05
discussion: |
  The thesis's driver leaves a steady offset that grows with the wind (at 80 km/h about
  0.27 m at 10 m/s, 0.46 m at 15 m/s) and swings at 17.5 m/s; passing a tower in a steady
  wind the lorry therefore enters the tower's window already off its lane, which is why cw
  measures the course deviation from the position on entering the window (docs/assumptions.md).
  The trim driver removes the offset (a few millimetres at 15 m/s), but not the loss of
  control at about 18-20 m/s: there the upwind tyres pass half their friction limit, Dugoff's
  force saturates and the delayed loop diverges whatever the trim; the gain of 0.05 rad/(m s)
  trims within about ten seconds without overshoot. Neither driver slows down, as a real
  driver in such a wind would.
