# The chapter's 24-DOF kid-size robot (legs 6+6, arms 4+4, torso 2, head 2; leg length 281 mm),
# written by qpgait as a URDF (see make_paper24.py next to this file).
name: paper24
description: the chapter's 24-DOF biped (leg 281 mm, ~5 kg)
urdf: paper24.urdf
limbs:
  left_leg: [l_hip_yaw, l_hip_roll, l_hip_pitch, l_knee, l_ankle_pitch, l_ankle_roll]
  right_leg: [r_hip_yaw, r_hip_roll, r_hip_pitch, r_knee, r_ankle_pitch, r_ankle_roll]
  left_arm: [l_shoulder_pitch, l_shoulder_roll, l_elbow_yaw, l_elbow_pitch]
  right_arm: [r_shoulder_pitch, r_shoulder_roll, r_elbow_yaw, r_elbow_pitch]
  torso: [torso_yaw, torso_pitch]
  head: [neck_yaw, neck_pitch]
frames:
  left_foot: l_sole
  right_foot: r_sole
  left_hand: l_hand
  right_hand: r_hand
  head: head
  base: pelvis
home:  # bent knees, away from the straight-leg singularity
  l_hip_pitch: -0.35
  l_knee: 0.7
  l_ankle_pitch: -0.35
  r_hip_pitch: -0.35
  r_knee: 0.7
  r_ankle_pitch: -0.35
  l_shoulder_roll: 0.15
  r_shoulder_roll: -0.15
  l_elbow_pitch: -0.5
  r_elbow_pitch: -0.5
