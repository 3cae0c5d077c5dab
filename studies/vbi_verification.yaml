title: "Verification of the vehicle-bridge interaction: a sprung mass crossing a simply supported beam"
thesis_section: "6.6, 6.7"
analysis: vbi_verification
quick: true   # run by `make studies` and checked by `make test` against studies/vbi_verification.reference.json
purpose: |
  The partitioned scheme of 6.7 (the vehicle's RK4 step and the bridge's Newmark-beta step
  iterated within every time step, the deck under the tyre interpolated with the beam's
  shape functions, the contact force projected on the modes) applied to the textbook case
  of Yang and Yau (1997): a simply supported beam of 25 m (E = 2.87 GPa, I = 2.9 m^4,
  m = 2303 kg/m, 50 FE elements, its first 3 vertical modes) crossed at 100 km/h by a mass
  of 5750 kg on a spring of 1595 kN/m, undamped and with a dashpot; against the monolithic
  ODE of the same system on the exact sine modes (scipy DOP853, rtol 1e-10). And the
  moving-force limit (a very soft suspension, 5 modes) against Fryba's closed-form series.
config: {}
thesis:
  tolerance: 0.001
  case: {length: 25.0, elastic_modulus: 2.87e9, inertia: 2.9, mass_per_length: 2303.0, mass: 5750.0,
         stiffness: 1595.0e3, damping: 2.0e4, speed_kmh: 100.0, time_step: 2.0e-4, modes: 3}
discussion: |
  No thesis values: this is the verification the issue asks for, with stated tolerances
  (0.1 % of the peak for the midspan deflection, 0.2 % for the mass's displacement, 1.5 %
  for the moving-force limit). The FE beam's modes differ from the exact ones by the
  discretisation error of 50 cubic elements (far below the tolerance); the remaining
  difference is the time integration (RK4 and average-acceleration Newmark at 0.2 ms)
  and the within-step interpolation of the deck's motion.
setup: |
  - beam: simply supported, L = 25 m, EI = 2.87e9 x 2.9 N m^2, m = 2303 kg/m, 50 elements (FE file)
  - vehicle: sprung mass 5750 kg, k_v = 1595 kN/m, c_v = 0 and 2e4 N s/m, 100 km/h
  - time step 0.2 ms (RK4 and Newmark average acceleration), iteration tolerance 1e-10
  - the "thesis" column of the comparison holds the closed-form reference
