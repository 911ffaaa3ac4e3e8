# A forced snag: the motion capture reports the male 3 cm to the side of where it really is. The FSM
# and the male's controller see r + bias, so #1 and #2 hold on the measured pose while the real probe
# is 3 cm off the drogue's axis: it meets the drogue outside the 2.5 cm capture radius and snags on
# the rim, as in the paper's two failed trials. Everything else: default.yaml.
name: forced_snag
units:
  male:
    position_bias_m: [0, 0.03, 0]   # [m] in {W}
