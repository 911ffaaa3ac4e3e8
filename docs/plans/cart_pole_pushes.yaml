# The cart-pole swinging up from hanging down (its default), pushed once between 6 and 12 s (it is
# balancing from 5.5 s) with an impulse of either sign up to 6 N s.
parameters:
  theta0_rad: 3.141592653589793
  cart_mass_kg: 1
  pole_mass_kg: 0.1
  pole_length_m: 0.5
  force_limit_n: 50
inputs:
  - input: push
    time_s: uniform(6, 12)
    arguments:
      impulse_ns: uniform(-6, 6)
