<?xml version="1.0"?>
<!-- draco3: https://github.com/shbang91/draco3_description @ 5afd19733d7b3e9f1135ba93e0aad90ed1a24cc7, urdf/draco3.urdf;
     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->
<robot name="draco_3">
  <material name="dark_gray">
    <color rgba="0.3 0.3 0.3 1" />
  </material>
  <material name="gray">
    <color rgba="0.5 0.5 0.5 1.0" />
  </material>
  <material name="light_blue">
    <color rgba="0.52 0.73 1 1" />
  </material>
  <material name="black">
    <color rgba="0 0 0 1" />
  </material>
  <material name="white">
    <color rgba="0.8 0.8 0.8 1" />
  </material>
  <link name="torso_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0310745 -0.000497416 0.137484" />
      <mass value="6.41443" />
      <inertia ixx="0.171435" ixy="6.32882e-05" ixz="0.0271615" iyy="0.175671" iyz="0.000581149" izz="0.036373" />
    </inertial>
  </link>
  <joint name="torso_com" type="fixed">
    <origin rpy="0 0 0" xyz="-0.0310745 -0.000497416 0.137484" />
    <parent link="torso_link" />
    <child link="torso_com_link" />
  </joint>
  <link name="torso_com_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="neck_pitch" type="revolute">
    <origin rpy="0 0 0" xyz="-0.0025 0 0.352" />
    <parent link="torso_link" />
    <child link="neck_pitch_link" />
    <axis xyz="0 1 0" />
    <limit effort="8.8" lower="-0.523599" upper="1.309" velocity="82.8" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="neck_pitch_link">
    <visual>
      <origin rpy="0 0 0" xyz="0.016474 0 0.0465" />
      <geometry>
        <box size="0.112052 0.129104 0.137" />
      </geometry>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.0133603 -0.00105814 0.0772145" />
      <mass value="1.22948" />
      <inertia ixx="0.00233791" ixy="-2.09082e-05" ixz="-0.000158016" iyy="0.00192287" iyz="-9.56707e-05" izz="0.00275375" />
    </inertial>
  </link>
  <joint name="camera_frame" type="fixed">
    <origin rpy="0 0 0" xyz="0.08 0 0.08" />
    <parent link="neck_pitch_link" />
    <child link="camera" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="camera">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <sphere radius="0.001" />
      </geometry>
    </visual>
  </link>
  <joint name="l_shoulder_fe" type="revolute">
    <origin rpy="0.523599 0 0" xyz="-0.05 0.156 0.2625" />
    <parent link="torso_link" />
    <child link="l_shoulder_fe_link" />
    <axis xyz="0 1 0" />
    <limit effort="18" lower="-2.26893" upper="0.698132" velocity="30" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_shoulder_fe_link">
    <visual>
      <origin rpy="-0.523599 0 0" xyz="-0.0502014 -0.0303813 -0.00078248" />
      <geometry>
        <box size="0.138189 0.144167 0.124929" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0270089 -0.0272215 0" />
      <mass value="1.02127" />
      <inertia ixx="0.003" ixy="0.000188" ixz="-1.077e-04" iyy="0.002" iyz="-4.214e-07" izz="0.002" />
    </inertial>
  </link>
  <joint name="l_shoulder_aa" type="revolute">
    <origin rpy="-0.523599 0 0" xyz="0 0 0" />
    <parent link="l_shoulder_fe_link" />
    <child link="l_shoulder_aa_link" />
    <axis xyz="1 0 0" />
    <limit effort="18" lower="0" upper="2.0944" velocity="30" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_shoulder_aa_link">
    <visual>
      <origin rpy="0 -0 0" xyz="0.0198862 3.05306e-05 0.00245422" />
      <geometry>
        <box size="0.150772 0.0982197 0.0723716" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.0189446 0.000135529 0.00688183" />
      <mass value="0.880498" />
      <inertia ixx="0.00104194" ixy="5.17675e-06" ixz="-0.000110264" iyy="0.00190054" iyz="6.87354e-06" izz="0.00224159" />
    </inertial>
  </link>
  <joint name="l_shoulder_ie" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_shoulder_aa_link" />
    <child link="l_shoulder_ie_link" />
    <axis xyz="0 0 1" />
    <limit effort="18" lower="-1.48353" upper="1.48353" velocity="30" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_shoulder_ie_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.0010635 0.034997 -0.151421" />
      <geometry>
        <box size="0.108987 0.102994 0.252722" />
      </geometry>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00401807 0.0300008 -0.137263" />
      <mass value="1.21235" />
      <inertia ixx="0.00490878" ixy="4.35994e-05" ixz="-6.63613e-05" iyy="0.00459797" iyz="3.61794e-05" izz="0.00207282" />
    </inertial>
  </link>
  <joint name="l_elbow_fe" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 -0.25" />
    <parent link="l_shoulder_ie_link" />
    <child link="l_elbow_fe_link" />
    <axis xyz="0 1 0" />
    <limit effort="10" lower="-2.0944" upper="0.0872665" velocity="37.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_elbow_fe_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.01725 0.00600001 -0.0411696" />
      <geometry>
        <box size="0.1455 0.1035 0.146261" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0190443 0 -0.0633779" />
      <mass value="0.989887" />
      <inertia ixx="0.00220347" ixy="-2.91162e-08" ixz="-0.000310918" iyy="0.00297439" iyz="2.27665e-07" izz="0.0021045" />
    </inertial>
  </link>
  <joint name="l_wrist_ps" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_elbow_fe_link" />
    <child link="l_wrist_ps_link" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-1.5708" upper="1.5708" velocity="44.5" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_wrist_ps_link">
    <visual>
      <origin rpy="0 0 0" xyz="0.00761045 0.00797384 -0.139971" />
      <geometry>
        <box size="0.0917355 0.0980523 0.0806571" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.000433726 0.0158433 -0.154" />
      <mass value="0.64434" />
      <inertia ixx="0.001" ixy="1.05504e-05" ixz="-5.41208e-06" iyy="0.001" iyz="4.65277e-05" izz="0.001" />
    </inertial>
  </link>
  <joint name="l_wrist_pitch" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 -0.1578" />
    <parent link="l_wrist_ps_link" />
    <child link="l_wrist_pitch_link" />
    <axis xyz="0 1 0" />
    <limit effort="8.8" lower="-1.5708" upper="1.5708" velocity="82.8" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_wrist_pitch_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="l_wrist_mount" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_wrist_pitch_link" />
    <child link="l_sake_gripper_link" />
  </joint>
  <link name="l_sake_gripper_link">
    <visual>
      <origin rpy="0 0 0" xyz="0 -0.00442212 -0.0247647" />
      <geometry>
        <box size="0.0596063 0.117031 0.0927838" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="5.4498e-05 0.000382544 -0.0372594" />
      <mass value="0.145" />
      <inertia ixx="0.001" ixy="3.07738e-09" ixz="2.26958e-07" iyy="0.0004628" iyz="-6.35882e-06" izz="0.001" />
    </inertial>
  </link>
  <joint name="l_wrist_mount2" type="fixed">
    <origin rpy="0 1.57 0" xyz="0 0 -0.053" />
    <parent link="l_wrist_pitch_link" />
    <child link="left_ezgripper_palm_link" />
  </joint>
  <link name="left_ezgripper_palm_link">
    <visual>
      <origin rpy="0 0 0" xyz="0.0432623 0 -0.0127656" />
      <geometry>
        <box size="0.0865245 0.0816739 0.0750438" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <mass value=".3" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <link name="left_ezgripper_finger_L1_1">
    <visual>
      <origin rpy="0 0 0" xyz="0.0259206 0 -0.000449967" />
      <geometry>
        <box size="0.0701535 0.03 0.0224097" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <mass value=".025" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <link name="left_ezgripper_finger_L1_2">
    <visual>
      <origin rpy="0 0 0" xyz="0.0259206 0 -0.000449967" />
      <geometry>
        <box size="0.0701535 0.03 0.0224097" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <mass value=".025" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <link name="left_ezgripper_finger_L2_1">
    <visual>
      <origin rpy="0 0 0" xyz="0.0226898 0 -0.00022711" />
      <geometry>
        <box size="0.0694098 0.03 0.0220458" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0.0226898 0 -0.00022711" />
      <geometry>
        <box size="0.0694098 0.03 0.0220458" />
      </geometry>
      <material name="white" />
    </collision>
    <inertial>
      <mass value=".025" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <link name="left_ezgripper_finger_L2_2">
    <visual>
      <origin rpy="0 0 0" xyz="0.0226898 0 -0.00022711" />
      <geometry>
        <box size="0.0694098 0.03 0.0220458" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0.0226898 0 -0.00022711" />
      <geometry>
        <box size="0.0694098 0.03 0.0220458" />
      </geometry>
      <material name="white" />
    </collision>
    <inertial>
      <mass value=".025" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <joint name="left_ezgripper_knuckle_palm_L1_1" type="fixed">
    <parent link="left_ezgripper_palm_link" />
    <child link="left_ezgripper_finger_L1_1" />
    <origin rpy="-1.5708 0 1.57075" xyz="0.072569 0.03 0" />
    <axis xyz="0 1 0" />
    <limit effort="1" lower="0" upper="1.94" velocity="3.67" />
  </joint>
  <joint name="left_ezgripper_knuckle_palm_L1_2" type="fixed">
    <parent link="left_ezgripper_palm_link" />
    <child link="left_ezgripper_finger_L1_2" />
    <origin rpy="1.5708 0 -1.57075" xyz="0.072569 -0.03 0" />
    <axis xyz="0 1 0" />
    <limit effort="1" lower="0" upper="1.94" velocity="3.67" />
  </joint>
  <joint name="left_ezgripper_knuckle_L1_L2_1" type="fixed">
    <parent link="left_ezgripper_finger_L1_1" />
    <child link="left_ezgripper_finger_L2_1" />
    <origin rpy="0 0 0" xyz="0.052 0 0" />
    <axis xyz="0 1 0" />
    <limit effort="1" lower="0" upper="1.94" velocity="3.67" />
  </joint>
  <joint name="left_ezgripper_knuckle_L1_L2_2" type="fixed">
    <parent link="left_ezgripper_finger_L1_2" />
    <child link="left_ezgripper_finger_L2_2" />
    <origin rpy="0 0 0" xyz="0.052 0 0" />
    <axis xyz="0 1 0" />
    <limit effort="1" lower="0" upper="1.94" velocity="3.67" />
  </joint>
  <joint name="l_hand_contact_frame" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
    <parent link="l_sake_gripper_link" />
    <child link="l_hand_contact" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="l_hand_contact">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <sphere radius="0.001" />
      </geometry>
    </visual>
  </link>
  <joint name="r_shoulder_fe" type="revolute">
    <origin rpy="-0.523599 0 0" xyz="-0.05 -0.156 0.2625" />
    <parent link="torso_link" />
    <child link="r_shoulder_fe_link" />
    <axis xyz="0 1 0" />
    <limit effort="18" lower="-2.26893" upper="0.698132" velocity="30" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_shoulder_fe_link">
    <visual>
      <origin rpy="0.523599 0 0" xyz="-0.0502489 0.0303772 -0.00078489" />
      <geometry>
        <box size="0.138302 0.144176 0.124929" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0825089 0.0272215 6.40505e-05" />
      <mass value="1.02127" />
      <inertia ixx="0.003" ixy="-0.000198378" ixz="3.31293e-05" iyy="0.002" iyz="-3.00004e-06" izz="0.002" />
    </inertial>
  </link>
  <joint name="r_shoulder_aa" type="revolute">
    <origin rpy="0.523599 0 0" xyz="0 0 0" />
    <parent link="r_shoulder_fe_link" />
    <child link="r_shoulder_aa_link" />
    <axis xyz="1 0 0" />
    <limit effort="18" lower="-2.0944" upper="0" velocity="30" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_shoulder_aa_link">
    <visual>
      <origin rpy="0 -0 0" xyz="0.0198862 3.05306e-05 0.00245422" />
      <geometry>
        <box size="0.150772 0.0982197 0.0723716" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.0189446 0.000135529 0.00688183" />
      <mass value="0.880498" />
      <inertia ixx="0.00104194" ixy="5.17675e-06" ixz="-0.000110264" iyy="0.00190054" iyz="6.87354e-06" izz="0.00224159" />
    </inertial>
  </link>
  <joint name="r_shoulder_ie" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_shoulder_aa_link" />
    <child link="r_shoulder_ie_link" />
    <axis xyz="0 0 1" />
    <limit effort="18" lower="-1.48353" upper="1.48353" velocity="30" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_shoulder_ie_link">
    <visual>
      <origin rpy="0 0 0" xyz="-0.0010635 -0.034997 -0.151476" />
      <geometry>
        <box size="0.108987 0.102994 0.252829" />
      </geometry>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00404627 -0.029987 -0.137257" />
      <mass value="1.21235" />
      <inertia ixx="0.00490973" ixy="-4.37742e-05" ixz="-6.62765e-05" iyy="0.00459809" iyz="-3.39569e-05" izz="0.002074" />
    </inertial>
  </link>
  <joint name="r_elbow_fe" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 -0.25" />
    <parent link="r_shoulder_ie_link" />
    <child link="r_elbow_fe_link" />
    <axis xyz="0 1 0" />
    <limit effort="10" lower="-2.0944" upper="0.0872665" velocity="37.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_elbow_fe_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.01725 -0.006 -0.0411696" />
      <geometry>
        <box size="0.1455 0.1035 0.146261" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0190415 1.75896e-05 -0.0633849" />
      <mass value="0.990031" />
      <inertia ixx="0.00220407" ixy="-2.9063e-08" ixz="-0.000310786" iyy="0.00297478" iyz="2.27528e-07" izz="0.00210481" />
    </inertial>
  </link>
  <joint name="r_wrist_ps" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_elbow_fe_link" />
    <child link="r_wrist_ps_link" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-1.5708" upper="1.5708" velocity="44.5" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_wrist_ps_link">
    <visual>
      <origin rpy="0 -0 0" xyz="0.00761045 -0.00402617 -0.139971" />
      <geometry>
        <box size="0.0917355 0.0980523 0.0806571" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.000229308 0.0158433 -0.154481" />
      <mass value="0.64434" />
      <inertia ixx="0.001" ixy="5.23851e-06" ixz="-4.22277e-06" iyy="0.001" iyz="3.40912e-05" izz="0.001" />
    </inertial>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 -0.1578" />
    <parent link="r_wrist_ps_link" />
    <child link="r_wrist_pitch_link" />
    <axis xyz="0 1 0" />
    <limit effort="8.8" lower="-1.5708" upper="1.5708" velocity="82.8" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_wrist_pitch_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="r_wrist_mount" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_wrist_pitch_link" />
    <child link="r_sake_gripper_link" />
  </joint>
  <link name="r_sake_gripper_link">
    <visual>
      <origin rpy="0 0 0" xyz="0 -0.00442212 -0.0247647" />
      <geometry>
        <box size="0.0596063 0.117031 0.0927838" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="5.4498e-05 0.000382544 -0.0372594" />
      <mass value="0.145" />
      <inertia ixx="0.001" ixy="3.07738e-09" ixz="2.26958e-07" iyy="0.0004628" iyz="-6.35882e-06" izz="0.001" />
    </inertial>
  </link>
  <joint name="r_wrist_mount2" type="fixed">
    <origin rpy="0 1.57 0" xyz="0 0 -0.053" />
    <parent link="r_wrist_pitch_link" />
    <child link="right_ezgripper_palm_link" />
  </joint>
  <link name="right_ezgripper_palm_link">
    <visual>
      <origin rpy="0 0 0" xyz="0.0432623 0 -0.0127656" />
      <geometry>
        <box size="0.0865245 0.0816739 0.0750438" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <mass value=".3" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <link name="right_ezgripper_finger_L1_1">
    <visual>
      <origin rpy="0 0 0" xyz="0.0259206 0 -0.000449967" />
      <geometry>
        <box size="0.0701535 0.03 0.0224097" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <mass value=".025" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <link name="right_ezgripper_finger_L1_2">
    <visual>
      <origin rpy="0 0 0" xyz="0.0259206 0 -0.000449967" />
      <geometry>
        <box size="0.0701535 0.03 0.0224097" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <mass value=".025" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <link name="right_ezgripper_finger_L2_1">
    <visual>
      <origin rpy="0 0 0" xyz="0.0226898 0 -0.00022711" />
      <geometry>
        <box size="0.0694098 0.03 0.0220458" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0.0226898 0 -0.00022711" />
      <geometry>
        <box size="0.0694098 0.03 0.0220458" />
      </geometry>
      <material name="white" />
    </collision>
    <inertial>
      <mass value=".025" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <link name="right_ezgripper_finger_L2_2">
    <visual>
      <origin rpy="0 0 0" xyz="0.0226898 0 -0.00022711" />
      <geometry>
        <box size="0.0694098 0.03 0.0220458" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0.0226898 0 -0.00022711" />
      <geometry>
        <box size="0.0694098 0.03 0.0220458" />
      </geometry>
      <material name="white" />
    </collision>
    <inertial>
      <mass value=".025" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <joint name="right_ezgripper_knuckle_palm_L1_1" type="fixed">
    <parent link="right_ezgripper_palm_link" />
    <child link="right_ezgripper_finger_L1_1" />
    <origin rpy="-1.5708 0 1.57075" xyz="0.072569 0.03 0" />
    <axis xyz="0 1 0" />
    <limit effort="1" lower="0" upper="1.94" velocity="3.67" />
  </joint>
  <joint name="right_ezgripper_knuckle_palm_L1_2" type="fixed">
    <parent link="right_ezgripper_palm_link" />
    <child link="right_ezgripper_finger_L1_2" />
    <origin rpy="1.5708 0 -1.57075" xyz="0.072569 -0.03 0" />
    <axis xyz="0 1 0" />
    <limit effort="1" lower="0" upper="1.94" velocity="3.67" />
  </joint>
  <joint name="right_ezgripper_knuckle_L1_L2_1" type="fixed">
    <parent link="right_ezgripper_finger_L1_1" />
    <child link="right_ezgripper_finger_L2_1" />
    <origin rpy="0 0 0" xyz="0.052 0 0" />
    <axis xyz="0 1 0" />
    <limit effort="1" lower="0" upper="1.94" velocity="3.67" />
  </joint>
  <joint name="right_ezgripper_knuckle_L1_L2_2" type="fixed">
    <parent link="right_ezgripper_finger_L1_2" />
    <child link="right_ezgripper_finger_L2_2" />
    <origin rpy="0 0 0" xyz="0.052 0 0" />
    <axis xyz="0 1 0" />
    <limit effort="1" lower="0" upper="1.94" velocity="3.67" />
  </joint>
  <joint name="r_hand_contact_frame" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
    <parent link="r_sake_gripper_link" />
    <child link="r_hand_contact" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="r_hand_contact">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <sphere radius="0.001" />
      </geometry>
    </visual>
  </link>
  <joint name="l_hip_ie" type="revolute">
    <origin rpy="0.523599 0 0" xyz="0 0.06 -0.0893782" />
    <parent link="torso_link" />
    <child link="l_hip_ie_link" />
    <axis xyz="0 0 1" />
    <limit effort="44" lower="-0.872665" upper="0.872665" velocity="8.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_hip_ie_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.0048939 3.90206e-05 -0.0470338" />
      <geometry>
        <box size="0.0919825 0.0551368 0.0940676" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00699855 0.00580214 -0.0245826" />
      <mass value="0.139743" />
      <inertia ixx="0.000107251" ixy="-6.29131e-06" ixz="5.03369e-06" iyy="0.000199571" iyz="-2.59816e-07" izz="0.00015888" />
    </inertial>
  </link>
  <joint name="l_hip_aa" type="revolute">
    <origin rpy="-0.523599 0 0" xyz="0 0 -0.07" />
    <parent link="l_hip_ie_link" />
    <child link="l_hip_aa_link" />
    <axis xyz="1 0 0" />
    <limit effort="56" lower="-0.261799" upper="0.785398" velocity="5.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_hip_aa_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.00613428 -0.00425671 -0.00995225" />
      <geometry>
        <box size="0.117368 0.0987211 0.0929045" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.00107664 0.00164809 -0.00149004" />
      <mass value="0.77975" />
      <inertia ixx="0.001" ixy="1.93711e-05" ixz="-1.45347e-06" iyy="0.001" iyz="2.96392e-05" izz="0.001" />
    </inertial>
  </link>
  <joint name="l_hip_fe" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_hip_aa_link" />
    <child link="l_hip_fe_link" />
    <axis xyz="0 1 0" />
    <limit effort="59.6" lower="-1.52716" upper="0.523599" velocity="36.7" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_hip_fe_link">
    <visual>
      <origin rpy="0 0 0" xyz="0 -0.0064375 -0.171445" />
      <geometry>
        <box size="0.198 0.129745 0.415571" />
      </geometry>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.00057 -0.00303734 -0.164021" />
      <mass value="4.549" />
      <inertia ixx="0.0497956" ixy="0.000306806" ixz="0.000744022" iyy="0.0552997" iyz="0.00394109" izz="0.0129964" />
    </inertial>
  </link>
  <joint name="l_knee_fe_jp" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 -0.324231" />
    <parent link="l_hip_fe_link" />
    <child link="l_knee_fe_lp" />
    <axis xyz="0 1 0" />
    <limit effort="40.85" lower="-0.0872665" upper="1.52716" velocity="13.35" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_knee_fe_lp">
    <visual>
      <origin rpy="0 -0 0" xyz="0.00507283 0.00874131 -0.0652608" />
      <geometry>
        <box size="0.0946472 0.116483 0.195915" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-4.80156e-09 0.00425279 -0.0291238" />
      <mass value="0.135683" />
      <inertia ixx="0.00048051" ixy="4.39106e-11" ixz="3.91495e-11" iyy="0.000329965" iyz="-3.71846e-05" izz="0.000282787" />
    </inertial>
  </link>
  <joint name="l_knee_adj" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 -0.0557693" />
    <parent link="l_knee_fe_lp" />
    <child link="l_knee_adj_link" />
    <axis xyz="0 1 0" />
    <limit effort="72.62" lower="-0.174533" upper="3.05432" velocity="7.5" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_knee_adj_link">
    <visual>
      <origin rpy="0 -0 0" xyz="0 0.006 -0.0280788" />
      <geometry>
        <box size="0.0445 0.102061 0.0961049" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0.006 -0.0323676" />
      <mass value="0.090042" />
      <inertia ixx="0.000230283" ixy="7.86884e-09" ixz="-1.29921e-20" iyy="7.20839e-05" iyz="-1.23413e-18" izz="0.000195694" />
    </inertial>
  </link>
  <joint name="l_knee_fe_jd" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 -0.1115386" />
    <parent link="l_knee_fe_lp" />
    <child link="l_knee_fe_ld" />
    <axis xyz="0 1 0" />
    <limit effort="40.85" lower="-0.0872665" upper="1.52716" velocity="13.35" />
  </joint>
  <link name="l_knee_fe_ld">
    <visual>
      <origin rpy="0 -0 0" xyz="0.009818 0.0051825 -0.108884" />
      <geometry>
        <box size="0.153816 0.111635 0.336228" />
      </geometry>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.00392246 0.00238405 -0.07941" />
      <mass value="2.55664" />
      <inertia ixx="0.011" ixy="-0.000259001" ixz="-0.000169" iyy="0.013" iyz="0.001" izz="0.005" />
    </inertial>
  </link>
  <joint name="l_ankle_fe" type="revolute">
    <origin rpy="0 0 0" xyz="0 0.00599 -0.248231" />
    <parent link="l_knee_fe_ld" />
    <child link="l_ankle_fe_link" />
    <axis xyz="0 1 0" />
    <limit effort="44" lower="-1.5708" upper="1.0472" velocity="8.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_ankle_fe_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.00175791 0.011 -0.00101195" />
      <geometry>
        <box size="0.0755158 0.0794 0.0639317" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="2.67715e-05 0.0277455 -0.000699218" />
      <mass value="0.183143" />
      <inertia ixx="8.90758e-05" ixy="2.90654e-07" ixz="-2.26413e-06" iyy="5.81098e-05" iyz="1.95082e-07" izz="0.000101604" />
    </inertial>
  </link>
  <joint name="l_ankle_ie" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_ankle_fe_link" />
    <child link="l_ankle_ie_link" />
    <axis xyz="1 0 0" />
    <limit effort="30" lower="-0.785398" upper="0.261799" velocity="11.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="l_ankle_ie_link">
    <visual>
      <origin rpy="0 -0 0" xyz="0.01 0.0173083 0.0344968" />
      <geometry>
        <box size="0.22 0.102383 0.218994" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin rpy="0 -0 0" xyz="0 -0.005 -0.046" />
      <geometry>
        <box size="0.25 0.15 0.0591" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00320518 -0.0068186 -0.0444808" />
      <mass value="0.436553" />
      <inertia ixx="0.000962376" ixy="-2.58627e-05" ixz="0.000122026" iyy="0.00165909" iyz="0.000188621" izz="0.00108264" />
    </inertial>
  </link>
  <joint name="l_foot_contact_frame" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 -0.076" />
    <parent link="l_ankle_ie_link" />
    <child link="l_foot_contact" />
  </joint>
  <link name="l_foot_contact">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="r_hip_ie" type="revolute">
    <origin rpy="-0.523599 0 0" xyz="0 -0.06 -0.0893782" />
    <parent link="torso_link" />
    <child link="r_hip_ie_link" />
    <axis xyz="0 0 1" />
    <limit effort="44" lower="-0.872665" upper="0.872665" velocity="8.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_hip_ie_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.0048973 0.000401048 -0.0469576" />
      <geometry>
        <box size="0.091973 0.0560062 0.0939151" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00703461 -0.00580298 -0.0246181" />
      <mass value="0.139506" />
      <inertia ixx="0.000107149" ixy="6.38614e-06" ixz="5.12641e-06" iyy="0.000199317" iyz="2.66262e-07" izz="0.000158733" />
    </inertial>
  </link>
  <joint name="r_hip_aa" type="revolute">
    <origin rpy="0.523599 0 0" xyz="0 0 -0.07" />
    <parent link="r_hip_ie_link" />
    <child link="r_hip_aa_link" />
    <axis xyz="1 0 0" />
    <limit effort="56" lower="-0.785398" upper="0.261799" velocity="5.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_hip_aa_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.00590933 0.00425 -0.0111972" />
      <geometry>
        <box size="0.116918 0.0985 0.0953944" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.000513526 -0.0019221 -0.00112805" />
      <mass value="0.849423" />
      <inertia ixx="0.000807304" ixy="-2.90747e-05" ixz="1.16932e-05" iyy="0.000791593" iyz="-2.47696e-05" izz="0.000937825" />
    </inertial>
  </link>
  <joint name="r_hip_fe" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_hip_aa_link" />
    <child link="r_hip_fe_link" />
    <axis xyz="0 1 0" />
    <limit effort="59.6" lower="-1.52716" upper="0.523599" velocity="36.7" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_hip_fe_link">
    <visual>
      <origin rpy="0 -0 0" xyz="0 0.006514 -0.171226" />
      <geometry>
        <box size="0.198 0.129592 0.415987" />
      </geometry>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.00121565 -0.000254558 -0.171535" />
      <mass value="4.983" />
      <inertia ixx="0.057" ixy="-0.0003353" ixz="0.001" iyy="0.063" iyz="-0.004" izz="0.015" />
    </inertial>
  </link>
  <joint name="r_knee_fe_jp" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 -0.324231" />
    <parent link="r_hip_fe_link" />
    <child link="r_knee_fe_lp" />
    <axis xyz="0 1 0" />
    <limit effort="40.85" lower="-0.0872665" upper="1.52716" velocity="13.35" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_knee_fe_lp">
    <visual>
      <origin rpy="0 -0 0" xyz="0.00507283 -0.00874131 -0.0652608" />
      <geometry>
        <box size="0.0946472 0.116483 0.195915" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="4.28378e-09 -0.000374047 -0.0259832" />
      <mass value="0.152083" />
      <inertia ixx="0.001" ixy="4.75046e-11" ixz="-3.71034e-11" iyy="0.000343441" iyz="2.06816e-05" izz="0.000321184" />
    </inertial>
  </link>
  <joint name="r_knee_adj" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 -0.0557693" />
    <parent link="r_knee_fe_lp" />
    <child link="r_knee_adj_link" />
    <axis xyz="0 1 0" />
    <limit effort="72.62" lower="-0.174533" upper="3.05432" velocity="7.5" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_knee_adj_link">
    <visual>
      <origin rpy="0 -0 0" xyz="0 -0.006 -0.0280788" />
      <geometry>
        <box size="0.0445 0.102061 0.0961049" />
      </geometry>
      <material name="black" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0 -0.006 -0.0323676" />
      <mass value="0.090042" />
      <inertia ixx="0.000230283" ixy="7.86884e-09" ixz="2.52488e-19" iyy="7.20839e-05" iyz="-8.07064e-19" izz="0.000195694" />
    </inertial>
  </link>
  <joint name="r_knee_fe_jd" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 -0.1115386" />
    <parent link="r_knee_fe_lp" />
    <child link="r_knee_fe_ld" />
    <axis xyz="0 1 0" />
    <limit effort="40.85" lower="-0.0872665" upper="1.52716" velocity="13.35" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_knee_fe_ld">
    <visual>
      <origin rpy="0 -0 0" xyz="0.007323 -0.0051825 -0.108322" />
      <geometry>
        <box size="0.148824 0.111635 0.33505" />
      </geometry>
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0.00388972 -0.00235124 -0.0784681" />
      <mass value="2.58619" />
      <inertia ixx="0.0110576" ixy="0.00025372" ixz="-0.000138968" iyy="0.0125163" iyz="-0.001" izz="0.005" />
    </inertial>
  </link>
  <joint name="r_ankle_fe" type="revolute">
    <origin rpy="0 0 0" xyz="0 -0.006 -0.248231" />
    <parent link="r_knee_fe_ld" />
    <child link="r_ankle_fe_link" />
    <axis xyz="0 1 0" />
    <limit effort="44" lower="-1.5708" upper="1.0472" velocity="8.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_ankle_fe_link">
    <visual>
      <origin rpy="0 -0 0" xyz="-0.00175791 -0.011 -0.000722004" />
      <geometry>
        <box size="0.0755158 0.0794 0.0645116" />
      </geometry>
      <material name="white" />
    </visual>
    <inertial>
      <origin rpy="0 0 0" xyz="0 -0.0277456 -0.000698932" />
      <mass value="0.183145" />
      <inertia ixx="8.9077e-05" ixy="-5.7205e-07" ixz="-2.14649e-06" iyy="5.81093e-05" iyz="-1.95113e-07" izz="0.000101603" />
    </inertial>
  </link>
  <joint name="r_ankle_ie" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_ankle_fe_link" />
    <child link="r_ankle_ie_link" />
    <axis xyz="1 0 0" />
    <limit effort="30" lower="-0.261799" upper="0.785398" velocity="11.1" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="r_ankle_ie_link">
    <visual>
      <origin rpy="0 -0 0" xyz="0.01 -0.0173021 0.0344694" />
      <geometry>
        <box size="0.22 0.102396 0.218939" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin rpy="0 -0 0" xyz="0 0.005 -0.046" />
      <geometry>
        <box size="0.25 0.15 0.0591" />
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00300438 0.00685638 -0.0443499" />
      <mass value="0.437539" />
      <inertia ixx="0.000967631" ixy="2.37588e-05" ixz="0.000131807" iyy="0.00163004" iyz="-0.000128971" izz="0.00111644" />
    </inertial>
  </link>
  <joint name="r_foot_contact_frame" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 -0.076" />
    <parent link="r_ankle_ie_link" />
    <child link="r_foot_contact" />
  </joint>
  <link name="r_foot_contact">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
</robot>
