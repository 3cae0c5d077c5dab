# The 'thesis_tower' shielding set (towers.shielding: thesis_tower): shielding ratios SR_i of the
# lorry passing a bridge tower, reconstructed from thesis Table 7.5 over Table 6.4 with the shape the
# thesis describes for Figure 7.16 (docs/assumptions.md, "Towers").
#
# Derived data, shipped so that loading a config computes nothing: written by
# crosswind_cli.aerodynamics.tower_shielding.thesis_preset_yaml() from
# reconstruct_thesis_shielding(); tests/unit/test_tower_shielding.py checks that the derivation
# still gives these numbers. SR_i = SR_i0(z) + SR_i1(z) alpha_w [deg] (8.7); each part an offset
# plus Gaussian peaks (A, zc, w): area A [m] (per degree for sr1), centre zc [m], full width at half
# maximum w [m] (8.8; config.towers.GaussianPeaks).
name: thesis_tower
source: reconstructed from thesis Table 7.5 (moving-vehicle CFD at Z_V = 0, L_V, 2 L_V; 30 and 60 deg)
  over Table 6.4 and the shape described for Figure 7.16 (crosswind_cli.aerodynamics.tower_shielding.reconstruct_thesis_shielding;
  docs/assumptions.md)
position_range: [-94.5, 94.5]
yaw_range: [30.0, 60.0]
ratios:
  S:
    sr0:
      offset: 1.0
      peaks:
      - [-9.360892610453895, 0.0, 13.5]
      - [16.157320625840676, 20.25, 27.00000130856818]
      - [4.03932996069207, -16.75, 13.5]
    sr1:
      offset: 0.0
      peaks:
      - [-0.0041135521363854415, 0.0, 13.5]
      - [-0.1018000333204948, 20.25, 27.00000130856818]
      - [-0.02545000709667668, -16.75, 13.5]
  L:
    sr0:
      offset: 1.0
      peaks:
      - [-7.24005560836347, 0.0, 13.5]
      - [1.1361010510322083, 20.25, 27.00000130856818]
      - [0.28402524899262976, -16.75, 13.5]
    sr1:
      offset: 0.0
      peaks:
      - [-0.05419187183533063, 0.0, 13.5]
      - [0.07569902835020971, 20.25, 27.00000130856818]
      - [0.01892475617035488, -16.75, 13.5]
  Y:
    sr0:
      offset: 1.0
      peaks:
      - [1.924913831272976, 0.0, 13.5]
      - [-1.2192082210296218, 20.25, 53.99999788269221]
      - [-0.15240103360425633, -16.75, 13.5]
    sr1:
      offset: 0.0
      peaks:
      - [-0.06252995669838515, 0.0, 13.5]
      - [0.2934297575858327, 20.25, 53.99999788269221]
      - [0.03667872113637986, -16.75, 13.5]
  R:
    sr0:
      offset: 1.0
      peaks:
      - [-27.485062877913382, 0.0, 13.5]
      - [53.57983136640437, 20.25, 53.99999788269221]
      - [6.69747918340471, -16.75, 13.5]
    sr1:
      offset: 0.0
      peaks:
      - [0.5395994103111778, 0.0, 13.5]
      - [-1.05116537010535, 20.25, 53.99999788269221]
      - [-0.13139567641511485, -16.75, 13.5]
