title: "Natural frequencies of the lorry by linearisation of the kernel"
thesis_section: "4.7.3.1"
analysis: natural_frequencies
quick: true   # run by `make studies` and checked by `make test` against studies/natural_frequencies.reference.json
purpose: |
  The thesis quotes the lowest natural frequencies of the vehicle as 1.94 Hz (vertical)
  and 2.54 Hz (rotating, i.e. roll) when it explains the peaks of the seat-acceleration
  spectra. Here the kernel's own right-hand side is linearised by central differences
  about the static equilibrium at 60 km/h on a smooth road (driver off) and its complex
  eigenvalues give the damped and undamped frequencies; each mode is named by the body
  coordinate that dominates its eigenvector.
config:
  simulation: {time_step: 0.001, duration: 10.0}
  vehicle: {source: two_axle_lorry, speed: 60 km/h}
  driver: {enabled: false}
  road: {kind: smooth}
  wind: {gust: null}
  assessment: {window: [0.0, 10.0]}
thesis:
  vertical_hz: 1.94
  roll_hz: 2.54
discussion: |
  Both frequencies agree with the thesis (see the relative column), which supports the
  project's reading of Table 4.2: masses, stiffnesses and dampings per wheel-tyre set and
  the cornering stiffness in kN/rad. The roll mode is not a pure body roll: it carries
  lateral and wheel motion and is damped much more than the bounce mode, because the
  lateral suspension acts at h_1 below the centre of gravity. The thesis does not say how
  its frequencies were obtained (spectral peaks or an eigen-analysis); the damped and
  undamped values of this model bracket it either way for the roll mode.
