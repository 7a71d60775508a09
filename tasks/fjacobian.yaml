# The chapter's task set with its Fixed-Leg Jacobian (eq. 36, corrected): base orientation,
# swing foot (6-D: the chapter's 3-D position plus orientation, a recorded deviation), hands,
# head and CoM. Weights follow ALGORITHMS.md §10 (CoM and base orientation highest).
jacobian: fjacobian
regularization: 1.0e-6
tasks:
  base_orientation: {weight: 1000.0}
  com: {weight: 1000.0}
  swing_foot: {weight: 100.0}
  left_hand: {weight: 1.0}
  right_hand: {weight: 1.0}
  head: {weight: 1.0}
