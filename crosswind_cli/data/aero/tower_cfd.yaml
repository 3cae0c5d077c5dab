# The lorry moving past a bridge tower on the upwind first lane: CFD with a dynamic mesh,
# thesis Table 7.5 (section 7.4.4), and the geometry of sections 7.2, 7.4 (full scale = model x 25).
# Coefficients on the vehicle's A_f and L_v as in Table 4.1. z_vt (Z_V): distance from the
# tower's downstream (right) boundary to the vehicle's head; Z_V = 0 head at that boundary,
# Z_V = L_V the tail at it. These are the only numbers the thesis prints for the passage;
# the shape between and around them is described in words (Figure 7.16).
source: "thesis Table 7.5; sections 7.2, 7.4"
vehicle_length: 13.5          # m, L_V (0.54 m model)
tower_width: 10.0             # m, B_T = L_V / 1.35
cfd_range: [-94.5, 94.5]      # m, Z_V range of the moving-vehicle CFD (+-3.78 m model)
positions: [0.0, 13.5, 27.0]  # m, Z_V = 0, L_V, 2 L_V
yaw30:                        # alpha_WV = 30 deg
  S: [0.889, 2.742, 2.785]
  L: [0.516, 1.405, 1.342]
  D: [-1.036, -1.241, -1.274]
  P: [0.069, 0.065, 0.091]
  Y: [-0.243, -0.210, -0.284]
  R: [-0.059, -0.179, -0.159]
yaw60:                        # alpha_WV = 60 deg
  S: [1.671, 5.361, 5.160]
  L: [0.302, 1.668, 0.766]
  D: [-0.268, -0.407, -0.441]
  P: [-0.022, 0.098, -0.080]
  Y: [-0.492, -0.620, -0.556]
  R: [-0.264, -0.283, -0.096]
