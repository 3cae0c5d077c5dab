title: "Accident wind speed of the articulated lorry, laden and empty, beside the rigid lorry"
thesis_section: "4.7.2, 8.6.3-8.6.4, 9.2 (point 1: other vehicle types); part 18 (docs/articulated.md)"
analysis: articulated_lorry
quick: false   # about 5 minutes on 2 cores (the suite stays under 25 min without it): `make studies-all`; `cw study check studies/articulated_lorry.yaml` compares it with its reference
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
  accident run again without wind. As there every vehicle starts on its steady straight course
  in the mean crosswind (simulation.start: steady_course; the combination's solved on its own
  kernel: both units crabbing, the articulation angle held) and the preview driver steers each
  from its own steering response, so the rigid lorry's row is the vehicle-types study's. An articulated lorry's overturning
  is its tractor's or its trailer's load transfer past 0.9 (the units' LTRs); jack-knife is
  searched too. Beside the overturning the hand estimates of each combination's static
  rollover: its trailer alone on its own axles and the whole combination as one rigid body.
config:
  seed: 20140101
  simulation: {time_step: 0.002, distance: 290.0, stop_after_window: true, max_lateral_offset: 2.0, start: steady_course}
  vehicle: {source: two_axle_lorry, speed: 80 km/h}
  driver: {model: preview, reaction_time: 0.25}
  road: {kind: plane, roughness_class: B, length: 409.6}
  wind: {from_side: right, mean_speed: 15.0, gust: null}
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
          wind: {from_side: right, mean_speed: 15.0, gust: {start: 5.0, duration: 2.0, shape: one_minus_cosine, mean_fraction: 0.5}}
          simulation: {time_step: 0.002, duration: 10.0, distance: null, stop_after_window: true, max_lateral_offset: 2.0, start: steady_course}
          assessment: {window: [5.0, 8.0]}
thesis:
  # one entry per vehicle: a preset of `cw vehicles` (or a vehicle file), or {source, label}
  types: [two_axle_lorry, articulated_laden, articulated_empty]
discussion: |
  No thesis value is compared here: the thesis has one rigid lorry. The statements checked
  above are this study's own expectations (the operators' ranking of the empty articulated
  lorry, the hand estimates, the jack-knife criterion's place), and the rigid lorry's row is a
  check of its own: it is the vehicle-types study's, to the 0.1 m/s (23.1, 21.6, 17.4 m/s
  passing the tower; 22.2, 19.7, 17.4 without it; 15.7, 12.5, 10.2 on the ground), the same
  config, driver, roads and seeds giving the same verdicts with the combinations' code in the
  tree.

  The laden combination (40.6 t) is the hardest to blow over of the three: passing the tower
  it overturns at 38.1, 36.9 and 39.4 m/s mean at 60, 80 and 100 km/h (its trailer's load
  transfer past 0.9 as the shielded trailer leaves the tower's shadow), and without the tower
  it holds to 49 m/s or beyond 50 m/s (in a steady wind its trailer's steady load transfer
  stays under 0.9 to about 50 m/s: the hand estimate, trailer alone, 45.6-49.7 m/s at LTR 0.9).
  The tower's wake costs it 10 m/s or more: a sudden re-exposure of a 13.6 m box whose cg stands
  2.27 m high. On the ground under the gust, the driver's course first (30.9 and 23.3 m/s mean
  at 80 and 100 km/h, the preview driver designed in still air: see docs/articulated.md), its
  overturning at 35.7-38.0 m/s mean, gust peaks of 54-57 m/s, 2-18 % above the trailer-alone
  estimate at LTR 1 (52.6, 50.7, 48.5 m/s) and well below the whole combination's (64-67 m/s):
  the trailer goes over about where it would alone, the fifth wheel's roll stiffness
  transferring little of its rolling moment to the tractor before its wheels lift.

  The empty combination (13.6 t) is the most vulnerable, as every operator's rule says: its
  first accident at 5-9 m/s mean is wheel unloading, a trailer wheel set's load reaching zero on
  the Class B road, in 2-6 of 10 realisations already without wind at 60 and 100 km/h (marked,
  not counted): 6 kN per wheel set on a 7 mm tyre deflection, on the laden trailer's springs
  (docs/articulated.md: softer springs do not stop it). Its overturning on the ground comes at
  11.4, 9.1 and 6.1 m/s mean, gust peaks 17.1, 13.7 and 9.2 m/s: within 5 % and 2 % of the
  trailer-alone estimate at LTR 0.9 at 60 and 80 km/h (16.3, 13.4 m/s), 16 % below it at
  100 km/h, where 6 of 10 realisations already fail without wind (the road's bumps under a
  light trailer add their own load transfer): the one cell outside the hand bracket, for that
  reason. On the ground jack-knife (articulation past 30 deg) comes only after the empty trailer is over or
  off its lane (19.9-21.8 m/s mean), never first: in lane keeping the articulation angle stays
  under a degree; the criterion is there for the runs that go further.

  Beside the rigid lorry: the laden combination is 15-22 m/s more robust passing the tower than
  the thesis's 7.5 t lorry (whose rear axle lifts on the road's bumps at 17-23 m/s), and the
  empty one 11-15 m/s less: operating rules that treat "high-sided vehicles" as one class (the
  UK's 40 kn gust closure, studies/site_warnings.md) set one threshold where cw finds the
  combination's load state moving its first accident by about 30 m/s. The combination's
  coefficients are derived from the thesis's lorry tables by area (no measured
  tractor-semitrailer table could be read, docs/research/articulated_aerodynamics_sources.md),
  the tower's shielding ratios are the thesis lorry's, and the empty trailer rides on laden
  springs: these numbers are the model's, within those limits.
