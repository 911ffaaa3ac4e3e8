# The cart-pole balancing at the upright with its default masses, length and force limit, pushed
# once at t = 1 s with an impulse between 0 and 8 N s.
parameters:
  theta0_rad: 0
  cart_mass_kg: 1
  pole_mass_kg: 0.1
  pole_length_m: 0.5
  force_limit_n: 50
inputs:
  - input: push
    time_s: 1
    arguments:
      impulse_ns: uniform(0, 8)
