title: "Progressive instability of the lorry under a sudden crosswind gust"
thesis_section: "4.7.1"
analysis: progressive_instability
quick: true   # run by `make studies` and checked by `make test` against studies/progressive_instability.reference.json
purpose: |
  The thesis's example of progressive instability: the lorry at 100 km/h on a Class B road
  with roughness in line, no driver, hit by a 30 m/s gust from 5.0 s to 5.5 s. Compared:
  when the upwind wheels leave the road and come back, the largest roll angle, the yaw at
  the end of the gust and the lateral displacement within the gust.
config:
  seed: 20140101
  simulation: {time_step: 0.001, duration: 8.0}
  vehicle: {source: two_axle_lorry, speed: 100 km/h}
  driver: {enabled: false}
  road: {kind: line, roughness_class: B}
  wind: {from_side: right, mean_speed: 0.0, gust: {speed: 30.0, start: 5.0, duration: 0.5}}
  aerodynamics: {vehicle: ground}
thesis:            # section 4.7.1 and the summary of 4.8; times after the gust starts
  w1_lift_off: 0.119
  w2_lift_off: 0.148
  w1_touch_down: 0.234
  w2_touch_down: 0.380
  max_roll_deg: -4.01
  yaw_end_deg: -2.52
  lateral_min: 0.5
  sensitivity:       # an investigation of the differences; none of these is adopted
    - {label: "static loads mirrored front/rear (l1 = 5 m, l2 = 3 m)", set: {vehicle.parameters.cg_to_front_axle: 5.0, vehicle.parameters.cg_to_rear_axle: 3.0}}
    - {label: "cornering stiffness halved (54.45 kN/rad per set)", set: {vehicle.parameters.tyre_cornering_stiffness: 54450.0}}
    - {label: "yaw inertia halved (5e4 kg m^2)", set: {vehicle.parameters.yaw_inertia: 50000.0}}
    - {label: "no lateral suspension flexibility (k_uy x 10)", set: {vehicle.parameters.suspension_lateral_stiffness: 2990000.0}}
    - {label: "Class B roughness in plane", set: {road.kind: plane}}
discussion: |
  The sequence of the thesis is reproduced: both upwind wheels leave the road during the
  gust and come back, the vehicle deviates from its course by more than the criterion,
  and it yaws with its nose into the wind. Two things differ: the rear upwind wheel lifts
  first (the thesis: the front one) and the yaw at the end of the gust is smaller.

  The sensitivity table investigates why. Neither the tyres' cornering stiffness, nor the
  lateral suspension, nor roughness in plane changes the order of the lift-offs or much of
  the yaw. The distribution of the static loads does: with the stated geometry (the centre
  of gravity l1 = 3 m behind the front axle and l2 = 5 m ahead of the rear one, thesis 4.16
  and Table 4.2) the rear axle carries the smaller share of the body weight, both axles have
  the same roll stiffness, and the lighter rear axle unloads first. With l1 and l2 swapped
  the front wheel lifts first and the lift-off times, roll and yaw all come close to the
  thesis's, which suggests that the thesis's own program placed the centre of gravity
  nearer the rear axle. The text states the opposite in two places, so cw keeps the stated
  reading as its default and adopts nothing from this table; the swapped variant is one
  `--set` away (docs/assumptions.md, "Vehicle").
