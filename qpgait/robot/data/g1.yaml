# Unitree G1 (example-robot-data's g1_29dof_rev_1_0.urdf): 29 DOF, no neck joints.
name: g1
description: Unitree G1, 29 DOF (3-DOF waist, 7-DOF arms)
urdf: example-robot-data:g1_description/urdf/g1_29dof_rev_1_0.urdf
limbs:
  left_leg: [left_hip_pitch_joint, left_hip_roll_joint, left_hip_yaw_joint, left_knee_joint, left_ankle_pitch_joint, left_ankle_roll_joint]
  right_leg: [right_hip_pitch_joint, right_hip_roll_joint, right_hip_yaw_joint, right_knee_joint, right_ankle_pitch_joint, right_ankle_roll_joint]
  left_arm: [left_shoulder_pitch_joint, left_shoulder_roll_joint, left_shoulder_yaw_joint, left_elbow_joint, left_wrist_roll_joint, left_wrist_pitch_joint, left_wrist_yaw_joint]
  right_arm: [right_shoulder_pitch_joint, right_shoulder_roll_joint, right_shoulder_yaw_joint, right_elbow_joint, right_wrist_roll_joint, right_wrist_pitch_joint, right_wrist_yaw_joint]
  torso: [waist_yaw_joint, waist_roll_joint, waist_pitch_joint]
  head: []
frames:
  left_foot: left_ankle_roll_link
  right_foot: right_ankle_roll_link
  left_hand: left_rubber_hand
  right_hand: right_rubber_hand
  head: head_point
  base: pelvis
extra_frames:
  # head_link's origin sits at the waist; this point is at the head, so the waist moves it.
  head_point: {parent: head_link, xyz: [0.0, 0.0, 0.45]}
home:
  left_hip_pitch_joint: -0.312
  left_knee_joint: 0.669
  left_ankle_pitch_joint: -0.363
  right_hip_pitch_joint: -0.312
  right_knee_joint: 0.669
  right_ankle_pitch_joint: -0.363
  left_shoulder_roll_joint: 0.2
  left_elbow_joint: 0.6
  right_shoulder_roll_joint: -0.2
  right_elbow_joint: 0.6
