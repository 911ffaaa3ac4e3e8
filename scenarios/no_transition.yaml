# Ablation of the thrust transition (equation:trans_lambda): the new controller's thrusts are applied
# at once when the units dock. The paper saw the total thrust jump by about 5 N, rotors exceed their
# limit and the pair rise about 0.39 m (0.065 m with the transition). Everything else: default.yaml.
name: no_transition
controllers:
  transition:
    enabled: false
