# Unitree G1 (1 s steps): stand 1 s, walk straight ahead (0.118 m/s), stop.
#   qpgait simulate --online scenarios/g1_walk.yaml --commands examples/online/g1_walk_straight.yaml
# The walker learns the multibody ZMP error of its first steps (its online second preview stage)
# and the G1 stands; without it (WalkerSettings(zmp_learning=False)) it falls after five steps.
events:
  - {t: 0.0, start: true, vx: 0.118}
  - {t: 8.7, stop: true}
