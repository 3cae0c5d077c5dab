title: "Roughness in plane against in line, and Class C against Class B"
thesis_section: "4.7.1.1, 4.7.1.2"
analysis: roughness_effects
quick: true   # run by `make studies` and checked by `make test` against studies/roughness_effects.reference.json
purpose: |
  The 4.7.1 case (100 km/h, 30 m/s gust from 5.0 s to 5.5 s, no driver) run three times on
  the same random road: ISO 8608 Class B roughness in line (both wheel tracks equal), Class
  B roughness in plane (lines 0.1 m apart with coherence exp(-rho_r c Omega), rho_r = 4.0),
  and Class C in plane. With the common seed the Class C road is the Class B road scaled by
  2 (four times the PSD), so the comparison isolates the class.
config:
  seed: 20140101
  simulation: {time_step: 0.001, duration: 6.0}
  vehicle: {source: two_axle_lorry, speed: 100 km/h}
  driver: {enabled: false}
  road: {kind: plane, roughness_class: B, line_spacing: 0.1, width: 6.0, coherence_decay: 4.0}
  wind: {from_side: right, mean_speed: 0.0, gust: {speed: 30.0, start: 5.0, duration: 0.5}}
  aerodynamics: {vehicle: ground}
thesis: {}
discussion: |
  The thesis states these effects qualitatively (Figures 4.16 to 4.24 are not tabulated),
  so the comparison is of the findings. A single random road is used for each class; the
  thesis's W3 lift-off at about 4.2 s on Class C is a property of its own road realisation,
  and whether a wheel lifts before the gust on another realisation is a matter of chance,
  which is why the finding is checked as "some wheel lifts", not "W3 at 4.2 s".
