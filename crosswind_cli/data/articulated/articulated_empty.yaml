# Articulated lorry, empty: the laden combination's tractor and 13.6 m three-axle semi-trailer
# (articulated_laden.yaml) without the 27 t payload, 13.6 t in all; the tractor as laden. Sources and every conversion:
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
name: articulated_empty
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
        tyre_cornering_stiffness: 190557.0        # N/rad per tyre, derived (T) at F_z = 5730.8 x 9.81 / 2 = 28110 N (the tractor's 6875 kg sprung at 1.0634 m behind the axle, the empty trailer's 1565 kg on the king pin, 475 kg unsprung)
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
        tyre_cornering_stiffness: 78225.0         # N/rad per tyre, derived (T) at F_z = 4184.2 x 9.81 / 4 = 10262 N
  trailer:
    body_mass: 4050.0                 # kg, L: chassis_mass=4050, the empty body
    roll_inertia: 2194.6              # kg m^2, derived: a slab 13.6 x 2.55 m, 4050 x 2.55^2 / 12 (no source gives the empty body's)
    pitch_inertia: 62424.0            # kg m^2, derived: 4050 x 13.6^2 / 12
    yaw_inertia: 64618.6              # kg m^2, derived: 4050 x (13.6^2 + 2.55^2) / 12
    roll_yaw_product_inertia: 0.0     # kg m^2
    cg_height: 1.3                    # m, derived: at the floor (L load_z=1.3); no source gives the empty body's cg
    reference_area: 10.20             # m^2, as the laden's (the box's outside is the same)
    reference_length: 16.50           # m
    moment_point: 0.0                 # m, derived: the box's middle, 5.2 m behind the king pin, where the empty body's cg is taken
    moment_point_height: 0.0          # m, road level
    head: 6.8                         # m, derived: 1.6 + 5.2
    axles:
      - position: -1.875              # m, derived (L): king pin to first axle 7.075 m, less 5.2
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
        tyre_cornering_stiffness: 46511.0         # N/rad, derived (T) at F_z = 1228.3 x 9.81 / 2 = 6025 N (an axle's 828.3 kg sprung share + 400 kg; below the file's FZMIN 8852 N: extrapolated)
      - position: -3.275              # m, derived (L): spacing 1.4 m (axle2_xpos=1.4)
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
        tyre_cornering_stiffness: 46511.0
      - position: -4.675              # m, derived (L): axle3_xpos=1.4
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
        tyre_cornering_stiffness: 46511.0
  coupling:
    tractor_position: -1.9966         # m, derived (L): connection_xpos=3.06 behind the front axle, 0.74 m ahead of the rear axle
    trailer_position: 5.2             # m, derived: the empty body's cg at the box's middle
    height: 1.15                      # m, L: connection_zpos=1.15
    roll_stiffness: 3.5503e6          # N m/rad, S: "ka = 3.5503e6  # Roll stiffness of the articulation joint"
    roll_damping: 22370.0             # N m s/rad, derived: damping ratio 0.1 on the tractor's roll inertia, 2 x 0.1 x sqrt(3.5503e6 x 3523.1); no source found
    roll_lash: 0.0                    # rad, no source found (docs/research/articulated_parameters_sources.md: MISSING)
aerodynamics:
  vehicle: tractor_ground             # the tractor's sets; derived from thesis Table 4.1 (docs/research/articulated_aerodynamics_sources.md)
  vehicle_on_deck: tractor_deck       # derived from thesis Table 6.4
  trailer: trailer_ground
  trailer_on_deck: trailer_deck
