# The switch as the TRADY makers coded it in early 2023 (their public code, read for its facts):
# - each unit's z allocation scales the rotor thrusts so that the sum of their magnitudes equals the
#   collective force, ignoring the rotors' tilt (the code before the fix that introduced
#   equation:lambda_z), so a hovering unit's z integral term settles near g/η instead of g;
# - at a switch only the z error integral carries over (times the new z gain), x, y and attitude
#   integrals restart at zero;
# - W(t) advances by a = 1/3 per 40 Hz cycle (W = 1 − 1/(c/3 + 1)); the paper writes a = 0.9.
# Everything else: default.yaml. `trady experiment transition` compares this with our defaults.
name: paper_as_flown
controllers:
  unit:
    z_allocation: as_flown
  transition:
    rate_per_cycle: 0.3333333333333333
  carry_over:
    rule: makers
