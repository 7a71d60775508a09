# The same tasks with the conventional Jacobian of the chapter's eq. 18 (no stance-leg columns in the
# swing, hand and head rows): base orientation,
# swing foot (6-D: the chapter's 3-D position plus orientation, a recorded deviation), hands,
# head and CoM. CoM and base orientation weigh most (the balance and the heading first). A knot is
# solved when the swing foot, CoM and base orientation are within the acceptable error (hands and
# head are tracked but not checked, as in the chapter's counts).
jacobian: conventional
regularization: 1.0e-6
tasks:
  base_orientation: {weight: 1000.0}
  com: {weight: 1000.0}
  swing_foot: {weight: 100.0}
  left_hand: {weight: 1.0, converge: false}
  right_hand: {weight: 1.0, converge: false}
  head: {weight: 1.0, converge: false}
