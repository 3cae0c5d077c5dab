title: "Ride comfort against vehicle speed on the open road (Figure 4.40)"
thesis_section: "4.7.3.3"
analysis: comfort_speed
purpose: |
  The lorry drives 2376 m at 20 to 100 km/h (step 10) under turbulent crosswind of 10 m/s
  mean, on a Class B road with roughness in plane, steered by the middle-skill driver
  (0.2, 0.7); the first 1000 m settle it and the last 1376 m are evaluated by ISO 2631-1:
  a_wy (Wd), a_wz (Wk) and a_v (4.55, k = 1). Every speed drives the same road through the
  same wind field (common random numbers). This is `configs/comfort_ground.yaml`.
config:
  seed: 20140101
  seed_mode: common
  simulation: {time_step: 0.001, distance: 2376.0}
  vehicle: {source: two_axle_lorry, speed: 60 km/h}
  driver: {enabled: true, lambda1: 0.2, lambda2: 0.7, reaction_time: 0.25}
  road: {kind: plane, roughness_class: B, length: 2400.0}
  wind:
    from_side: right
    mean_speed: 10.0
    gust: null
    turbulence: {method: double_indexed, height: 3.0, roughness_length: 0.05, coherence_decay: 7.0, spacing: 5.0, time_step: 0.05,
                 length: 2400.0, duration: 430.0}
  assessment: {window: all}
  comfort: {enabled: true, start_distance: 1000.0, end_distance: 2376.0}
  sweep:
    kind: grid
    parameters:
      - path: vehicle.speed
        values: [20 km/h, 30 km/h, 40 km/h, 50 km/h, 60 km/h, 70 km/h, 80 km/h, 90 km/h, 100 km/h]
thesis:
  category_low_speed: [fairly uncomfortable, uncomfortable]
  category_high_speed: [very uncomfortable, extremely uncomfortable]
discussion: |
  Figure 4.40 is printed as a plot; its trends and the comfort categories the text names
  are compared. The thesis does not state the wind field's height, terrain roughness,
  coherence decay or spacing, nor the seat model (cw evaluates the kinematic acceleration
  of the seat point, no cushion); the values chosen are in the study's config and in
  docs/assumptions.md, and the weighted values depend on them while the trends with speed
  do not. The lateral value does not level off here: it keeps rising with speed up to
  90 km/h. At 100 km/h the driver loses the lorry in this wind realisation: it leaves its
  lane (and then the road), so cw reports no comfort for that run ('not evaluated:
  left_lane') instead of a number that would measure an accident rather than a ride; the
  thesis's category at 100 km/h therefore cannot be compared. The light, high-sided lorry
  of Table 4.2 has little tyre force in reserve against the gusts at that speed; the thesis
  reports comfort values only.
