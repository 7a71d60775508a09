# The chapter's robot and gait, turning: every step also turns the walk by 0.1 rad (5.7 deg), so
# the 9 steps (8 regular advances of 0.05 m) turn it by 0.8 rad while it walks backwards on an
# arc. The swing foot is still given relative to the stance foot (the chapter's relative input),
# now including the relative yaw, and the base heading follows the mean heading of the feet.
#
#     qpgait run scenarios/paper24_turn.yaml
#
# Units are SI (m, s, rad), except tolerance_mm.
name: paper24_turn
description: The chapter's 24-DOF robot walking 9 steps backwards while turning 0.1 rad per step

robot: paper24

gait:
  steps: 9
  step_length: -0.05      # [m] chord advanced by the feet midpoint per regular step
  step_width: from_home   # [m]
  lift: 0.02              # [m]
  single_support: 0.42    # [s]
  double_support: 0.12    # [s]
  knots_per_step: 27
  hold_knots: 3
  tension: 2.0
  yaw_per_step: 0.1       # [rad] heading change per step (|yaw_per_step| < pi/2); > 0 turns left
  first_swing: right
  start_standing: 1.0
  end_standing: 1.0
  # Instead of step_length / yaw_per_step, the landing footholds can be listed, one per step,
  # sides alternating from first_swing (the planner checks that the feet never cross):
  # footholds:
  #   - {side: right, x: -0.05, y: -0.04, yaw: 0.0}
  #   - ...

com:
  z_c: from_home
  offset: from_home
  dt: 0.005
  horizon: 1.6
  weights: {zmp: 1.0, jerk: 1.0e-6}

tasks: fjacobian
solver: qp
tolerance_mm: 0.2
max_updates_per_knot: 50
strict: false
