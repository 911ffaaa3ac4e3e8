# #2 must imply #1 (table:hash_cond): here #2's lateral bound (0.03 m) is wider than #1's (0.02 m).
name: wide_tolerance
tolerances:
  alignment: {y_m: 0.02, z_m: 0.02, yaw_rad: 0.13}
  docking: {x_m: 0.005, y_m: 0.03, z_m: 0.01, yaw_rad: 0.01}
