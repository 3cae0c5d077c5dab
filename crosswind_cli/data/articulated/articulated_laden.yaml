# Articulated lorry, laden: a 4x2 tractor and a 13.6 m three-axle semi-trailer, 40.6 t gross (the
# European 40 t five-axle combination, Directive 96/53/EC). Sources and every conversion:
# docs/research/articulated_parameters_sources.md; the derived entries: docs/assumptions.md,
# "The articulated lorry (part 18)".
#   L  LHV tool default data (TomLousberg/LHVTool2016a, Files/custom_model/Tractor_initialize.m,
#      Trailer_nodoll_initialize.m, fill_in_trailer_nodoll_model.m @ c4377a0): geometry, axle
#      loads, unsprung masses, roll stiffness per axle, dampers, tracks, payload and its height.
#   S  GOPS 7-DoF semitruck model (Tsinghua iDLab): the tractor's sprung cg height and radii of
#      gyration, the fifth wheel's roll stiffness (no publication named: weak).
#   T  Goodyear G275 MSA 335/65R22.5 MF-Tyre 5.0 file, Calspan (projectchrono/chrono
#      data/vehicle/feda/tires/335_65R22_5_G275MSA_95psi.tir): radius, vertical stiffness and
#      damping, cornering stiffness K = |PKY1| FNOMIN sin(2 atan(F_z / (PKY2 FNOMIN))) at each
#      tyre's static load (the only measured truck tyre found; not the 315/80 or 385/65 sizes).
# Per set: an axle's right or left wheel set (a twin pair one set). Springs per set from the
# axle's roll stiffness K_phi at the set's half-track b: k = K_phi / (2 b^2) (two springs at +-b);
# lateral springs 0.75 of the vertical (thesis Table 4.2's ratio), lateral dampers the vertical's.
# Friction 0.60 for every tyre, as every cw vehicle (thesis Table 4.2, the road of its case).
name: articulated_laden
kind: articulated
source: "LHV tool defaults (geometry, loads, suspensions), GOPS (tractor cg height and inertia radii, fifth-wheel roll stiffness), Goodyear 335/65R22.5 MF-Tyre file (tyres); derived: spring rates from roll stiffness, trailer inertia of a uniform payload box (docs/assumptions.md 'The articulated lorry')"
parameters:
  tractor:
    body_mass: 6875.0                 # kg, derived (L): laden axle loads 7500 + 11500 kg less the king-pin load 10650 kg (the trailer's 31050 sprung + 1200 unsprung - 21600 on its axles) less the unsprung 475 + 1000 kg
    roll_inertia: 3523.1              # kg m^2, derived (S): I1xx 2283 over sprung 4455 kg, radius of gyration kept: x 6875 / 4455
    pitch_inertia: 54632.7            # kg m^2, derived (S): I1yy 35402 x 6875 / 4455
    yaw_inertia: 41539.6              # kg m^2, derived (S): I1zz 34802.6 of the whole 5760 kg, radius kept: x 6875 / 5760
    roll_yaw_product_inertia: 2509.3  # kg m^2, derived (S): I1xz 1626 x 6875 / 4455
    cg_height: 1.175                  # m, S: "h1 = 1.175  # Height of the CG of the sprung mass for the tractor"
    reference_area: 10.20             # m^2, the combination's frontal area 2.55 x 4.00 (96/53/EC envelope)
    reference_length: 16.50           # m, the combination's length (96/53/EC)
    moment_point: 1.0534              # m, derived: the middle of the tractor's exposed 2.9 m (16.5 - 13.6), 1.45 m behind its front, which is 2.5034 m ahead of the cg
    moment_point_height: 0.0          # m, the coefficients' moments are about a road-level point (crosswind_cli/data/aero/tractor_ground.yaml)
    head: 2.5034                      # m, derived: front overhang 1.44 m (16.5 - 12.0 king pin to rear - 3.06 front axle to fifth wheel, L) + the cg 1.0634 m behind the front axle
    axles:
      - position: 1.0634              # m, derived (L): sprung cg 1.0634 m behind the front axle (moments of the laden axle loads, the king pin at 3.06 m, the unsprung masses at their axles; wheelbase 3.80 m)
        half_track: 1.0               # m, L: axle1_trackwidth=2
        wheel_mass: 237.5             # kg, L: axle1_mass=475 per axle
        suspension_vertical_stiffness: 100000.0   # N/m, derived: L axle1_kroll=200000 N m/rad / (2 x 1.0^2)
        suspension_vertical_damping: 15000.0      # N s/m, L: axle1_bdamper=15000 (read per spring)
        suspension_lateral_stiffness: 75000.0     # N/m, derived: 0.75 of the vertical (Table 4.2's ratio)
        suspension_lateral_damping: 15000.0       # N s/m, derived: the vertical's
        tyres: 1
        tyre_vertical_stiffness: 848550.0         # N/m per tyre, T
        tyre_vertical_damping: 50.0               # N s/m per tyre, T
        tyre_radius: 0.499                        # m, T: UNLOADED_RADIUS
        tyre_cornering_stiffness: 228578.0        # N/rad per tyre, derived (T) at F_z = 7500 x 9.81 / 2 = 36788 N
        steered: true
      - position: -2.7366             # m, derived: 3.80 - 1.0634 behind the cg
        half_track: 1.075             # m, L: axle2_trackwidth=2.15 (between the twin pairs' centres)
        wheel_mass: 500.0             # kg, L: axle2_mass=1000 per axle
        suspension_vertical_stiffness: 216333.0   # N/m, derived: L axle2_kroll=500000 / (2 x 1.075^2)
        suspension_vertical_damping: 15000.0      # N s/m, L
        suspension_lateral_stiffness: 162250.0    # N/m, derived: 0.75 of the vertical
        suspension_lateral_damping: 15000.0       # N s/m, derived
        tyres: 2                                  # twin tyres (the drive axle)
        tyre_vertical_stiffness: 848550.0         # N/m per tyre, T
        tyre_vertical_damping: 50.0               # N s/m per tyre, T
        tyre_radius: 0.499                        # m, T
        tyre_cornering_stiffness: 191031.0        # N/rad per tyre, derived (T) at F_z = 11500 x 9.81 / 4 = 28204 N
  trailer:
    body_mass: 31050.0                # kg, L: payload 27000 + body 4050 (sprung_mass = mass + chassismass)
    roll_inertia: 32297.4             # kg m^2, derived: the payload a uniform box 13.6 x 2.55 x 2.224 m (350 kg/m^3, L) at 2.41 m, the body a slab 13.6 x 2.55 m at the 1.3 m floor (L), parallel axes to their common cg
    pitch_inertia: 494056.2           # kg m^2, derived: as the roll inertia
    yaw_inertia: 495409.2             # kg m^2, derived: as the roll inertia (radius of gyration 3.99 m; Ghandriz et al. 2020's 13.6 m semi-trailer 3.57 m)
    roll_yaw_product_inertia: 0.0     # kg m^2, a body symmetric fore and aft of its roll axis
    cg_height: 2.2652                 # m, derived (L): (27000 x 2.41 + 4050 x 1.3) / 31050, the empty body's cg taken at the floor
    reference_area: 10.20             # m^2, as the tractor's
    reference_length: 16.50           # m, as the tractor's
    moment_point: 0.3681              # m, derived: the box's middle, 6.8 m behind its front (5.2 m behind the king pin), the cg 5.5681 m behind the king pin
    moment_point_height: 0.0          # m, road level (crosswind_cli/data/aero/trailer_ground.yaml)
    head: 7.1681                      # m, derived: the king pin 1.6 m behind the trailer's front (L fronttoconnection_x=1.6) + 5.5681
    axles:
      - position: -1.5069             # m, derived (L): king pin to first axle 7.075 m, less 5.5681 (the sprung cg from the loads: 20400 kg of 31050 on the tridem centre 8.475 m behind the king pin)
        half_track: 1.0               # m, L: axle1_trackwidth=2
        wheel_mass: 200.0             # kg, L: axle1_mass=400 per axle
        suspension_vertical_stiffness: 758000.0   # N/m, derived: L axle1_kroll=1516000 / (2 x 1.0^2)
        suspension_vertical_damping: 20000.0      # N s/m, L: axle1_bdamper=20000
        suspension_lateral_stiffness: 568500.0    # N/m, derived: 0.75 of the vertical
        suspension_lateral_damping: 20000.0       # N s/m, derived
        tyres: 1                                  # single wide tyres (L: a 385-wide tyre)
        tyre_vertical_stiffness: 848550.0         # N/m, T
        tyre_vertical_damping: 50.0               # N s/m, T
        tyre_radius: 0.499                        # m, T
        tyre_cornering_stiffness: 222939.0        # N/rad, derived (T) at F_z = 7200 x 9.81 / 2 = 35316 N
      - position: -2.9069             # m, derived (L): spacing 1.4 m (axle2_xpos=1.4)
        half_track: 1.0
        wheel_mass: 200.0
        suspension_vertical_stiffness: 758000.0
        suspension_vertical_damping: 20000.0
        suspension_lateral_stiffness: 568500.0
        suspension_lateral_damping: 20000.0
        tyres: 1
        tyre_vertical_stiffness: 848550.0
        tyre_vertical_damping: 50.0
        tyre_radius: 0.499
        tyre_cornering_stiffness: 222939.0
      - position: -4.3069             # m, derived (L): axle3_xpos=1.4
        half_track: 1.0
        wheel_mass: 200.0
        suspension_vertical_stiffness: 758000.0
        suspension_vertical_damping: 20000.0
        suspension_lateral_stiffness: 568500.0
        suspension_lateral_damping: 20000.0
        tyres: 1
        tyre_vertical_stiffness: 848550.0
        tyre_vertical_damping: 50.0
        tyre_radius: 0.499
        tyre_cornering_stiffness: 222939.0
  coupling:
    tractor_position: -1.9966         # m, derived (L): connection_xpos=3.06 behind the front axle, 0.74 m ahead of the rear axle
    trailer_position: 5.5681          # m, derived: as the trailer's axles
    height: 1.15                      # m, L: connection_zpos=1.15
    roll_stiffness: 3.5503e6          # N m/rad, S: "ka = 3.5503e6  # Roll stiffness of the articulation joint"
    roll_damping: 22370.0             # N m s/rad, derived: damping ratio 0.1 on the tractor's roll inertia, 2 x 0.1 x sqrt(3.5503e6 x 3523.1); no source found
    roll_lash: 0.0                    # rad, no source found (docs/research/articulated_parameters_sources.md: MISSING)
aerodynamics:
  vehicle: tractor_ground             # the tractor's sets; derived from thesis Table 4.1 (docs/research/articulated_aerodynamics_sources.md)
  vehicle_on_deck: tractor_deck       # derived from thesis Table 6.4
  trailer: trailer_ground
  trailer_on_deck: trailer_deck
