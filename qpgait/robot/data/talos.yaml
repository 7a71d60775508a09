# PAL Robotics Talos (example-robot-data's talos_reduced.urdf), grippers locked: 30 DOF.
name: talos
description: PAL Robotics Talos, reduced model (grippers locked)
urdf: example-robot-data:talos_data/robots/talos_reduced.urdf
limbs:
  left_leg: [leg_left_1_joint, leg_left_2_joint, leg_left_3_joint, leg_left_4_joint, leg_left_5_joint, leg_left_6_joint]
  right_leg: [leg_right_1_joint, leg_right_2_joint, leg_right_3_joint, leg_right_4_joint, leg_right_5_joint, leg_right_6_joint]
  left_arm: [arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint, arm_left_5_joint, arm_left_6_joint, arm_left_7_joint]
  right_arm: [arm_right_1_joint, arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint, arm_right_6_joint, arm_right_7_joint]
  torso: [torso_1_joint, torso_2_joint]
  head: [head_1_joint, head_2_joint]
frames:
  left_foot: left_sole_link
  right_foot: right_sole_link
  left_hand: gripper_left_base_link
  right_hand: gripper_right_base_link
  head: rgbd_link
  base: base_link
home:  # the usual "half-sitting" posture
  leg_left_3_joint: -0.411354
  leg_left_4_joint: 0.859395
  leg_left_5_joint: -0.448041
  leg_left_6_joint: -0.001708
  leg_right_3_joint: -0.411354
  leg_right_4_joint: 0.859395
  leg_right_5_joint: -0.448041
  leg_right_6_joint: -0.001708
  torso_2_joint: 0.006761
  arm_left_1_joint: 0.25847
  arm_left_2_joint: 0.173046
  arm_left_3_joint: -0.0002
  arm_left_4_joint: -0.525366
  arm_left_7_joint: 0.1
  arm_right_1_joint: -0.25847
  arm_right_2_joint: -0.173046
  arm_right_3_joint: 0.0002
  arm_right_4_joint: -0.525366
  arm_right_7_joint: 0.1
locked: [gripper_left_joint, gripper_right_joint]
