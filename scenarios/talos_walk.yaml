# PAL Robotics Talos (30 DOF, leg 0.812 m; example-robot-data) walking 9 steps forward.
# Steps are scaled from the chapter's robot to Talos' legs: step_length = 0.18 x leg, lift =
# 0.07 x leg, the feet as wide apart as at the half-sitting home posture. Timing is slower than
# the chapter's 0.54 s per step (a 90 kg robot): 0.8 s single + 0.2 s double support, and 70 knots
# per step so that the swing ankle moves about 5 mm per knot (7.5 mm at most), as in the chapter.
#
#     qpgait run scenarios/talos_walk.yaml
#
# Needs example-robot-data (pip install -e ".[robots]"). Units are SI (m, s, rad).
name: talos_walk
description: Talos walks 9 steps forward (1.17 m), steps scaled to its legs

robot: talos

gait:
  steps: 9
  step_length: 0.146      # [m] 0.18 x 0.812 m leg; forward; 8 x 0.146 = 1.17 m walked
  step_width: from_home   # [m] 0.170 m at the home posture
  lift: 0.057             # [m] 0.07 x leg
  single_support: 0.8     # [s]
  double_support: 0.2     # [s]
  knots_per_step: 70      # 1.0 s / 70 = 14.3 ms per knot
  hold_knots: 7           # 7 x 14.3 ms = half the double support: the foot rests on the ground
  tension: 2.0
  yaw_per_step: 0.0
  first_swing: right
  start_standing: 1.0
  end_standing: 1.0

com:
  z_c: from_home          # [m] 0.877 m at the half-sitting posture
  offset: from_home
  dt: 0.005
  horizon: 1.6
  weights: {zmp: 1.0, jerk: 1.0e-6}

# The task stack of tasks/fjacobian.yaml, except the head: its target (kept at its home offset
# from the CoM) is not reachable with Talos' neck, whose yaw joint then sits on its -0.26 rad
# limit, and a weight-1 head task then pulls the CoM and the hands off their targets for 50
# updates per knot. So the head gets a tiny weight and is not required to converge.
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
