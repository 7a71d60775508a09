# The chapter's task set with its Fixed-Leg Jacobian (eq. 36, corrected): base orientation,
# swing foot (6-D: the chapter's 3-D position plus orientation, a recorded deviation), hands,
# head and CoM. CoM and base orientation weigh most (the balance and the heading first). A knot is
# solved when the swing foot, CoM and base orientation are within the acceptable error (hands and
# head are tracked but not checked, as in the chapter's counts).
jacobian: fjacobian
regularization: 1.0e-6
tasks:
  base_orientation: {weight: 1000.0}
  com: {weight: 1000.0}
  swing_foot: {weight: 100.0}
  left_hand: {weight: 1.0, converge: false}
  right_hand: {weight: 1.0, converge: false}
  head: {weight: 1.0, converge: false}
