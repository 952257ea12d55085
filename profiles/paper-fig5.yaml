# The paper's profile, also planning the hip without the backward arm motion so that
# `stepover plot` can draw the paper's Fig. 5 (CoG with and without the arm motion).
# Omitted fields take the values of profiles/paper.yaml.
name: paper-fig5
step_over:
  record_without_arms: true
