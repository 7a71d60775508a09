# Task stack for full-size humanoids (Talos, G1): the chapter's blocks with the F-Jacobian, but
# light hand and head tasks. Their targets follow the CoM target as they sit at home; on robots
# with heavy legs the pelvis moves relative to the CoM during a step, so those targets cannot all be
# met: weight 1e-2 keeps them from fighting the CoM and swing foot, and they are not checked.
jacobian: fjacobian
regularization: 1.0e-4  # conditions the QP (iterative backends such as proxsuite converge faster)
tasks:
  base_orientation: {weight: 1000.0}
  com: {weight: 1000.0}
  swing_foot: {weight: 100.0}
  left_hand: {weight: 0.01, converge: false}
  right_hand: {weight: 0.01, converge: false}
  head: {weight: 0.01, converge: false}
