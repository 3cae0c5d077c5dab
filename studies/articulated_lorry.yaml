title: "Accident wind speed of the articulated lorry, laden and empty, beside the rigid lorry"
thesis_section: "4.7.2, 8.6.3-8.6.4, 9.2 (point 1: other vehicle types); part 18 (docs/articulated.md)"
analysis: articulated_lorry
quick: false   # about 10 minutes on 2 cores: `cw study run studies/articulated_lorry.yaml`; its reference is checked by `cw study check`
purpose: |
  Crash records and operators' rules single out the articulated heavy goods vehicle, above all
  the empty semi-trailer, as the vehicle most often blown over. This study puts cw's two
  packaged tractor-semitrailers (articulated_laden, 40.6 t, and articulated_empty, 13.6 t: a 4x2
  tractor and a three-axle semi-trailer, docs/articulated.md) beside the thesis's rigid lorry
  in the three cases of the vehicle-types study (studies/vehicle_types.md): (a) passing a tower
  by the practical method of 8.6.3 (the tower at 250 m, the criteria within 3 tower widths, each
  unit's own on-deck set times the thesis tower's shielding ratios in its own window), (b) the
  same window without the tower, (c) on the open ground under the same mean wind with a
  1-cosine gust of half the mean over 2 s. The critical sweep searches the mean wind speed for
  each vehicle speed (coarse scan, then bisection to 0.1 m/s) over ten road realisations, every
  accident run again without wind. Unlike the vehicle-types study every vehicle starts from
  rest in still air with the mean wind ramped in over 4 s (the combination's steady course in
  the wind is not solved yet, so the rigid lorry starts the same way here: like with like). The
  preview driver steers each from its own steering response. An articulated lorry's overturning
  is its tractor's or its trailer's load transfer past 0.9 (the units' LTRs); jack-knife is
  searched too. Beside the overturning the hand estimates of each combination's static
  rollover: its trailer alone on its own axles and the whole combination as one rigid body.
config:
  seed: 20140101
  simulation: {time_step: 0.002, distance: 290.0, stop_after_window: true, max_lateral_offset: 2.0}
  vehicle: {source: two_axle_lorry, speed: 80 km/h}
  driver: {model: preview, reaction_time: 0.25}
  road: {kind: plane, roughness_class: B, length: 409.6}
  wind: {from_side: right, mean_speed: 15.0, gust: null, ramp_time: 4.0}
  aerodynamics: {vehicle: deck}
  towers: {positions: [250.0], width: 10.0, shielding: thesis_tower, window_widths: 3.0}
  assessment: {window: towers}
  sweep:
    kind: critical
    outer: {path: vehicle.speed, values: [60 km/h, 80 km/h, 100 km/h]}
    search: {path: wind.mean_speed, range: {start: 5.0, stop: 50.0, step: 2.5}, resolution: 0.1}
    criteria: [overturning, axle_overturning, wheel_unloading, course_deviation, rotation, jackknife]
    label: passing the tower (practical method, 8.6.3)
    realisations: 10
    comparisons:
      - group: critical_no_tower
        label: the same window without the tower (shielding off)
        set:
          towers.varying_coefficients: false
      - group: critical_ground
        label: on the open ground (the same mean wind, a 1-cosine gust of half the mean over 2 s)
        set:
          towers: null
          aerodynamics: {}
          wind: {from_side: right, mean_speed: 15.0, ramp_time: 4.0, gust: {start: 6.0, duration: 2.0, shape: one_minus_cosine, mean_fraction: 0.5}}
          simulation: {time_step: 0.002, duration: 11.0, distance: null, stop_after_window: true, max_lateral_offset: 2.0}
          assessment: {window: [6.0, 9.0]}
thesis:
  # one entry per vehicle: a preset of `cw vehicles` (or a vehicle file), or {source, label}
  types: [two_axle_lorry, articulated_laden, articulated_empty]
discussion: |
  (written from the run)
