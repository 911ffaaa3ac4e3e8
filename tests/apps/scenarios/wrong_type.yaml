# A string where a number is expected.
name: wrong_type
timeline:
  assemble_at_s: soon
