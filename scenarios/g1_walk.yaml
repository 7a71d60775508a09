# Unitree G1 (29 DOF, no neck, leg 0.676 m hip centre to sole; example-robot-data) walking 9 steps forward.
# Steps are scaled from the chapter's robot to the G1's legs: step_length = 0.18 x leg, lift =
# 0.07 x leg, feet as wide apart as at home. Timing: 0.8 s single + 0.2 s double support (at the
# chapter's 0.54 s per step the preview CoM swings too fast and most knots fail), 60 knots per
# step so that the swing ankle moves about 5 mm per knot (7 mm at most).
#
#     qpgait run scenarios/g1_walk.yaml
#
# Needs example-robot-data (pip install -e ".[robots]"). Units are SI (m, s, rad).
name: g1_walk
description: Unitree G1 walks 9 steps forward (0.94 m), steps scaled to its legs

robot: g1

gait:
  steps: 9
  step_length: 0.118      # [m] 0.18 x its 0.656 m hip-to-ankle; forward; 8 x 0.118 = 0.94 m walked
  step_width: from_home   # [m] 0.237 m at home
  lift: 0.046             # [m] 0.07 x leg
  single_support: 0.8     # [s]
  double_support: 0.2     # [s]
  knots_per_step: 60      # 1.0 s / 60 = 16.7 ms per knot
  hold_knots: 6           # 6 x 16.7 ms = half the double support
  tension: 2.0
  yaw_per_step: 0.0
  first_swing: right
  start_standing: 1.0
  end_standing: 1.0

com:
  z_c: from_home          # [m] 0.635 m at home
  offset: from_home
  dt: 0.005
  horizon: 1.6
  weights: {zmp: 1.0, jerk: 1.0e-6}

# tasks/fjacobian.yaml except the head: the G1 has no neck, its "head" point rides on the 3-DOF
# waist and cannot hold its home offset from the CoM. In the chapter's mode (--chapter: no
# posture pull) a weight-1 head task that must converge drags the whole solution (524 of 540
# knots fail, the CoM 1.2 mm off); the default mode's posture pull copes with it. Tiny weight,
# not required to converge.
tasks:
  jacobian: fjacobian
  regularization: 1.0e-6
  tasks:
    base_orientation: {weight: 1000.0}
    com: {weight: 1000.0}
    swing_foot: {weight: 100.0}
    left_hand: {weight: 1.0}
    right_hand: {weight: 1.0}
    head: {weight: 1.0e-3, converge: false}

solver: qp
tolerance_mm: 0.2
max_updates_per_knot: 50
strict: false
