# The default TRADY mission: the paper's robot and protocol with a documented model error, gusts,
# sensor noise and downwash on. Embedded in the trady library; it lists every scenario key with
# the value of MissionConfig::paper_default(). Other scenarios need only the keys they change.
# Units are in the key names (_s, _m, _n, _rad, ...). FACTS: the project's sheet of published numbers.

name: default
seed: 1                        # of every random stream of the run
semantics: continuous          # continuous: guards by rootfinding | sampled: checked at position_period_s ticks
end_time_s: 120
terminal_dwell_s: 2            # keep simulating this long after Complete or Abort
output_period_s: 0.01          # trace samples
solver: {method: erk_dormand_prince, relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}   # ARKODE ERK (erk_dormand_prince, erk_bogacki_shampine, erk_verner) or CVODE (adams_fixed_point, adams, bdf)

units:
  female:
    # The controllers' model (table:op_param): 1.1 kg with the mechanism, CoG at the rotor square's centre.
    # The mass is the sum of the parts (trady_unit_body()), which rounds to 1.1 minus one ulp: stated
    # as such, so that this file and MissionConfig::paper_default() are the same scenario to the bit.
    mass_kg: 1.0999999999999999
    inertia_kgm2: [[0.004809333333333333, 0, 0], [0, 0.01049024761904762, 0], [0, 0, 0.014879580952380954]]
    center_of_mass_m: [0, 0, 0]
    rotors:                    # table:op_result; numbering and spins: docs/modeling.md
      positions_m: [[0.12, 0.12, 0], [-0.12, 0.12, 0], [-0.12, -0.12, 0], [0.12, -0.12, 0]]
      alpha_rad: [0.45, 0.52, 0.52, 0.45]   # polar angle from +z
      beta_rad: [0.73, -2.1, 2.1, -0.73]    # azimuth about +z from +x
      # Or, instead of alpha_rad and beta_rad, directions: [[x, y, z], ...], the unit thrust vectors
      # (a run's scenario.yaml gives these, exact to the bit; a vector not of unit length is normalised).
      spins: [-1, 1, -1, 1]
      counter_torque_m: -0.011              # σ (table:op_param)
    # The plant's deviation from the model (sec. System Switching): 3 % heavy, inertia 5 % high.
    mass_scale: 1.03
    inertia_scale: 1.05
    efficiency: [0.97, 1.0, 0.98, 1.02]     # true / commanded thrust per rotor
    position_bias_m: [0, 0, 0]              # motion-capture calibration error (a fault to inject)
    start_position_m: [0, 0, 1]
    start_yaw_rad: 0
  male:
    mass_kg: 1.0999999999999999
    inertia_kgm2: [[0.004809333333333333, 0, 0], [0, 0.01049024761904762, 0], [0, 0, 0.014879580952380954]]
    center_of_mass_m: [0, 0, 0]
    rotors:
      positions_m: [[0.12, 0.12, 0], [-0.12, 0.12, 0], [-0.12, -0.12, 0], [0.12, -0.12, 0]]
      alpha_rad: [0.45, 0.52, 0.52, 0.45]
      beta_rad: [0.73, -2.1, 2.1, -0.73]
      spins: [-1, 1, -1, 1]
      counter_torque_m: -0.011
    mass_scale: 0.98                        # 2 % light
    inertia_scale: 1.05
    efficiency: [1.01, 0.96, 1.02, 0.99]
    position_bias_m: [0, 0, 0]
    start_position_m: [1.0, 0.3, 1.0]
    start_yaw_rad: 3.141592653589793        # π: faces the female (equation:standby, ψ = −π)

motors: {time_constant_s: 0.05, max_thrust_n: 7}   # first-order lag; λ_max (table:op_param)

controllers:
  control_period_s: 0.005      # attitude loops and the assembled controller (200 Hz)
  position_period_s: 0.025     # the units' position loops, 40 Hz (FACTS); a multiple of control_period_s
  unit:                        # under-actuated flight control
    position: {kp: [3, 3, 4], ki: [1, 1, 2], kd: [2.5, 2.5, 3], integral_limit: [2, 2, 19.62], output_limit: null}
    attitude: {angle: [300, 300, 250], rate: [1, 1, 50], integral: [2, 2, 20], input: 1, force: [100, 100, 100]}  # LQI weights (FACTS; yaw integral 20, see docs/modeling.md)
    max_target_tilt_rad: 0.5
    attitude_integral_limit_rad_s: [0.5, 0.5, 0.5]
    # equation: λ_z = f_z/(m g) λ_s (equation:lambda_z); as_flown: Σλ_z = f_z, the rotors' tilt
    # ignored (the makers' code before equation:lambda_z; scenarios/paper_as_flown.yaml)
    z_allocation: equation
  assembled:                   # fully-actuated flight control, pseudo-inverse allocation (equation:Qinv)
    position: {kp: [4, 4, 4], ki: [2, 2, 2], kd: [3, 3, 3], integral_limit: [2, 2, 19.62], output_limit: null}
    attitude: {kp: [60, 60, 30], ki: [40, 40, 15], kd: [12, 12, 10], integral_limit: [10, 10, 10], output_limit: null}
    pseudo_inverse_tolerance: 1.0e-4   # FACTS
  # equation:trans_lambda with W = 1 − 1/(a k + 1) (equation:weight_func), a = 0.9 per 0.025 s cycle;
  # the transition locations end at W = 0.99 (110 cycles, 2.75 s).
  transition: {enabled: true, rate_per_cycle: 0.9, cycle_s: 0.025, settle_weight: 0.99}
  # ours: the position integral term as an acceleration (here: only the gravity-holding one);
  # makers: only the z error integral, times the new z gain
  carry_over: {rule: ours, position: true, attitude: false}

disturbances:
  gust: {enabled: true, scale: 1, mean_n: [0, 0, 0], sigma_n: [0.03, 0.03, 0.02], correlation_time_s: 1.0}
  noise: {enabled: true, scale: 1, position_sigma_m: 0.0005, velocity_sigma_mps: 0.005, attitude_sigma_rad: 0.003, angular_rate_sigma_radps: 0.01}
  interaction: {enabled: true, scale: 1, gain_n: 2.0, range_m: 0.8, softening_m: 0.05}   # downwash stand-in
  impulses: []                 # e.g. [{time_s: 20, duration_s: 0.3, unit: male, force_n: [0, 2, 0]}]

tolerances:                    # table:hash_cond; #2 ⇒ #1 must hold
  standby_distance_m: 0.6      # d_st (equation:standby): #1's target
  docked_distance_m: 0.40      # CoG to CoG when docked: #2's target
  alignment: {y_m: 0.02, z_m: 0.02, yaw_rad: 0.13}             # #1 (equation:hash_1); x free
  docking: {x_m: 0.005, y_m: 0.01, z_m: 0.01, yaw_rad: 0.01}   # #2 (equation:hash_2)

mechanism:                     # drogue on the female, probe with pegs on the male
  drogue_radius_m: 0.05        # FACTS
  capture_radius_m: 0.025      # lateral error the cone absorbs (FACTS: ±2.5 cm)
  drogue_depth_m: 0.03
  guidance_stiffness_n_per_m: 40
  guidance_damping_n_s_per_m: 4
  magnet_force_n: 3
  magnet_range_m: 0.01
  seat_stiffness_n_per_m: 3000   # the magnet presses the probe 1 mm into the seat (#2 allows ±5 mm)
  seat_damping_n_s_per_m: 60
  magnet_time_s: 0.3
  pegs_time_s: 0.5

timeline:
  assemble_at_s: 3             # separated flight → Standby
  approach_speed_mps: 0.05
  hold_s: 8                    # assembled before disassembly starts
  separation_speed_mps: 0.1
  separation_distance_m: 0.55  # mission complete at this distance (> docked, ≤ standby)

safety:                        # hazards and timeouts that lead to Abort
  floor_m: 0.3
  ceiling_m: 2.5
  max_tilt_rad: 1.0            # FACTS: the flight stack lands above 1 rad
  min_separation_m: 0.30
  standby_timeout_s: 20
  approach_timeout_s: 30
  docking_timeout_s: 3
  assembly_timeout_s: 60       # from the assemble command to capture, over all retries
  separation_timeout_s: 15
  abort_descent_mps: 0.3
  abort_altitude_m: 0.5
  abort_retreat_m: 0.8

# Operator commands and faults at given times, each applied at the first 5 ms control tick at or after
# time_s: assemble, disassemble, abort, servo_fault, servo_repaired, dropout (ticks), push (ticks, unit,
# force_n [N] in {W}), e.g. [{time_s: 9, command: push, ticks: 60, unit: male, force_n: [0, 3, 0]}].
inputs: []
