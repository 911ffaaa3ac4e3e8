# The cart-pole balancing from the upright, pushed once at a random time with a random impulse.
parameters:
  theta0_rad: 0
inputs:
  - input: push
    time_s: uniform(1, 6)
    arguments:
      impulse_ns: uniform(-8, 8)
