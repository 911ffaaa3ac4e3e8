# A misspelt key: `safety.celing_m` instead of `safety.ceiling_m`.
name: unknown_key
safety:
  floor_m: 0.3
  celing_m: 2.5
