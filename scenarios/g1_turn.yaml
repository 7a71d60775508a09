# Unitree G1 turning: the G1 scenario (scenarios/g1_walk.yaml) with 0.08 m steps that turn 15 degrees
# each (to the left). Its narrow 60 mm soles make it the hardest of the shipped walks to keep up in
# MuJoCo; tests/test_balance.py replays it open loop and requires it upright.
#
#     qpgait run scenarios/g1_turn.yaml && qpgait simulate runs/g1_turn-qp-fjacobian
#
# Needs example-robot-data (pip install -e ".[robots]"). Units are SI (m, s, rad).
name: g1_turn
description: Unitree G1 walks 9 steps turning 15 degrees a step (120 degrees in all), 0.08 m steps

robot: g1

gait:
  steps: 9
  step_length: 0.08        # [m] forward, along the turning heading
  step_width: from_home   # [m] 0.237 m at home
  lift: 0.046             # [m] 0.07 x leg
  single_support: 0.8     # [s]
  double_support: 0.2     # [s]
  knots_per_step: 60      # 1.0 s / 60 = 16.7 ms per knot
  hold_knots: 6           # 6 x 16.7 ms = half the double support
  tension: 2.0
  yaw_per_step: 0.2618     # [rad] 15 degrees a step, to the left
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
# waist and cannot hold its home offset from the CoM; as a weight-1 task that must converge it
# drags the whole solution (hands off by decimetres). Tiny weight, not required to converge.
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
