# A unit mass must be > 0.
name: negative_mass
units:
  male:
    mass_kg: -1.1
