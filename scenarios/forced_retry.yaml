# A forced retry: a 3 N lateral gust on the male for 0.3 s at t = 14 s, during Approach, meant to push
# it out of #1 (|y| ≤ 0.02 m, table:hash_cond) so that the FSM returns to Standby and approaches again.
# Everything else: default.yaml.
name: forced_retry
disturbances:
  impulses:
    - {time_s: 10, duration_s: 0.3, unit: male, force_n: [0, 3, 0]}   # [s], [s], [N] in {W}
