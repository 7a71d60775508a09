<?xml version="1.0"?>
<!-- fourier_gr3: https://github.com/FFTAI/Wiki-GRx-Models @ 7d96c758f048fe1bf92b3258864d94771ae0c093, GRX/GR3/gr3v2_1_1/basic_urdf/gr3v2_1_1.urdf;
     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->
<robot name="gr3v2_1_1">
  <mujoco>
    <compiler meshdir="../meshes" strippath="false" balanceinertia="true" fusestatic="false" discardvisual="false" />
  </mujoco>
  <link name="base_link">
    <inertial>
      <origin xyz="0.00126521 -3.743E-05 0.02420006" rpy="0 0 0" />
      <mass value="6.19011858" />
      <inertia ixx="0.03462235" ixy="-5.768E-05" ixz="-4.396E-05" iyy="0.03012463" iyz="2.472E-05" izz="0.02221918" />
    </inertial>
    <visual>
      <origin xyz="0.00195179 -2.19792e-07 0.0334407" rpy="0 0 0" />
      <geometry>
        <box size="0.159612 0.193394 0.22478" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.57 0 0" />
      <geometry>
        <cylinder radius="0.065" length="0.15" />
      </geometry>
    </collision>
  </link>
  <link name="waist_yaw_link">
    <inertial>
      <origin xyz="0.01702794 6.721E-05 0.01763605" rpy="0 0 0" />
      <mass value="1.7648565" />
      <inertia ixx="0.00722748" ixy="4.6E-07" ixz="-0.00068076" iyy="0.00392986" iyz="-7.02E-06" izz="0.00730575" />
    </inertial>
    <visual>
      <origin xyz="0.0133615 0 0.0142893" rpy="0 0 0" />
      <geometry>
        <box size="0.163708 0.2412 0.147579" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.075" length="0.1" />
      </geometry>
    </collision>
  </link>
  <joint name="waist_yaw_joint" type="revolute">
    <origin xyz="0 0 0.13633" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="waist_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.618" upper="2.618" effort="140.4" velocity="12.985" />
    <dynamics armature="0.18" friction="0.01" damping="0.01" />
  </joint>
  <link name="waist_roll_link">
    <inertial>
      <origin xyz="-0.00194402 0 4.95E-05" rpy="0 0 0" />
      <mass value="0.20486665" />
      <inertia ixx="1.641E-05" ixy="0" ixz="-1E-08" iyy="0.00011436" iyz="0" izz="0.00011612" />
    </inertial>
    <visual>
      <origin xyz="-1.86265e-09 0 9.31323e-10" rpy="0 0 0" />
      <geometry>
        <box size="0.026 0.037 0.032" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="waist_roll_joint" type="revolute">
    <origin xyz="0 0 0.0561" rpy="0 0 0" />
    <parent link="waist_yaw_link" />
    <child link="waist_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.17453" upper="0.17453" effort="108.6" velocity="14.77" />
    <dynamics armature="0.0825" friction="0.01" damping="0.01" />
  </joint>
  <link name="waist_pitch_link">
    <inertial>
      <origin xyz="-0.0036965 -0.00014711 0.00611145" rpy="0 0 0" />
      <mass value="2.88081135" />
      <inertia ixx="0.01959026" ixy="-4.28E-06" ixz="0.00022178" iyy="0.00325257" iyz="1.26E-06" izz="0.01970109" />
    </inertial>
    <visual>
      <origin xyz="-0.00107644 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.100077 0.236 0.089" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="waist_pitch_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="waist_roll_link" />
    <child link="waist_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.20944" upper="0.5236" effort="108.6" velocity="14.77" />
    <dynamics armature="0.0825" friction="0.01" damping="0.01" />
  </joint>
  <link name="torso_link">
    <inertial>
      <origin xyz="-0.021961 -6.36E-05 -0.0090606" rpy="0 0 0" />
      <mass value="13.694" />
      <inertia ixx="0.18768" ixy="5.801E-05" ixz="0.011146" iyy="0.18007" iyz="7.989E-05" izz="0.10396" />
    </inertial>
    <visual>
      <origin xyz="-0.0331381 -0.000422359 -0.0278852" rpy="0 0 0" />
      <geometry>
        <box size="0.292231 0.298282 0.452359" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.01 0 -0.03" rpy="0 0 0" />
      <geometry>
        <box size="0.2 0.15 0.20" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_joint" type="fixed">
    <origin xyz="0 0 0.19798" rpy="0 0 0" />
    <parent link="waist_pitch_link" />
    <child link="torso_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="head_yaw_link">
    <inertial>
      <origin xyz="0.0012671 0.011829 0.012608" rpy="0 0 0" />
      <mass value="0.20381" />
      <inertia ixx="0.00020713" ixy="-2.25E-06" ixz="-6.5E-06" iyy="0.00016456" iyz="-3.84E-05" izz="8.006E-05" />
    </inertial>
    <visual>
      <origin xyz="0.00142726 0.0115741 0.0277823" rpy="0 0 0" />
      <geometry>
        <box size="0.0393545 0.0596482 0.0555646" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="head_yaw_joint" type="revolute">
    <origin xyz="0.0077592 0 0.18812" rpy="0 0 0" />
    <parent link="torso_link" />
    <child link="head_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.3963" upper="1.3963" effort="17.4" velocity="9.21" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="head_pitch_link">
    <inertial>
      <origin xyz="-0.0022067 0.0014158 0.022733" rpy="0 0 0" />
      <mass value="1.2045" />
      <inertia ixx="0.003928" ixy="-7E-07" ixz="0.00029216" iyy="0.0042584" iyz="3.061E-05" izz="0.004274" />
    </inertial>
    <visual>
      <origin xyz="-0.00107303 1.50502e-06 0.00440122" rpy="0 0 0" />
      <geometry>
        <box size="0.195462 0.191649 0.185961" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.1" />
      </geometry>
    </collision>
  </link>
  <joint name="head_pitch_joint" type="revolute">
    <origin xyz="0.0028545 0 0.037315" rpy="0 0 0" />
    <parent link="head_yaw_link" />
    <child link="head_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.5236" upper="0.1483" effort="17.4" velocity="9.21" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="camera_link">
    <inertial>
      <origin xyz="-0.0006 0 0" rpy="0 0 0" />
      <mass value="0.00156615" />
      <inertia ixx="8E-07" ixy="0" ixz="0" iyy="3E-08" iyz="0" izz="7.7E-07" />
    </inertial>
    <visual>
      <origin xyz="-0.0006 -3.10317e-06 -1.30385e-08" rpy="0 0 0" />
      <geometry>
        <box size="0.00120001 0.0791451 0.0152" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <origin xyz="0.090296 0 0.05116" rpy="0 0.2618 0" />
    <parent link="head_pitch_link" />
    <child link="camera_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="right_upper_arm_pitch_link">
    <inertial>
      <origin xyz="-0.00109222 -0.0432651 7.305E-05" rpy="0 0 0" />
      <mass value="1.40210533" />
      <inertia ixx="0.00334318" ixy="-2.606E-05" ixz="1.51E-06" iyy="0.00138339" iyz="-1.328E-05" izz="0.0031165" />
    </inertial>
    <visual>
      <origin xyz="0.000880156 -0.0642577 0.00308127" rpy="0 0 0" />
      <geometry>
        <box size="0.0862396 0.118515 0.115877" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <origin xyz="-0.017665 -0.11819 0" rpy="-0.53175 -0.16811 -0.2775" />
    <parent link="torso_link" />
    <child link="right_upper_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.9671" upper="2.9671" effort="74.4" velocity="7.75" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_upper_arm_roll_link">
    <inertial>
      <origin xyz="-0.00922224 0.00507521 -0.04401168" rpy="0 0 0" />
      <mass value="1.14984334" />
      <inertia ixx="0.00387156" ixy="-5.101E-05" ixz="0.00039406" iyy="0.0040806" iyz="0.00054528" izz="0.00179979" />
    </inertial>
    <visual>
      <origin xyz="9.31323e-06 0.00123058 -0.0383707" rpy="0 0 0" />
      <geometry>
        <box size="0.121132 0.11926 0.167605" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.05" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <origin xyz="0 -0.0695 0" rpy="0 0 0" />
    <parent link="right_upper_arm_pitch_link" />
    <child link="right_upper_arm_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-1.9199" upper="0.2618" effort="74.4" velocity="7.75" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_upper_arm_yaw_link">
    <inertial>
      <origin xyz="0.00487548 -0.00323214 -0.06703769" rpy="0 0 0" />
      <mass value="1.09369321" />
      <inertia ixx="0.00387487" ixy="4.015E-05" ixz="0.00036967" iyy="0.00381538" iyz="-0.00024676" izz="0.00126043" />
    </inertial>
    <visual>
      <origin xyz="0.00366665 -8.06898e-06 -0.0861713" rpy="0 0 0" />
      <geometry>
        <box size="0.105479 0.0978355 0.184343" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.14" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 0.022594 -0.10473" rpy="0.5236 0 0" />
    <parent link="right_upper_arm_roll_link" />
    <child link="right_upper_arm_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.8326" upper="1.8326" effort="42.9" velocity="6.28" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_lower_arm_pitch_link">
    <inertial>
      <origin xyz="-0.00706017 -0.00106132 -0.02042184" rpy="0 0 0" />
      <mass value="0.87226659" />
      <inertia ixx="0.00137334" ixy="5.84E-06" ixz="-0.00020615" iyy="0.00144177" iyz="1.93E-05" izz="0.00069702" />
    </inertial>
    <visual>
      <origin xyz="-0.0118382 7.47629e-05 -0.0134178" rpy="0 0 0" />
      <geometry>
        <box size="0.0996763 0.0890827 0.102836" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_elbow_pitch_joint" type="revolute">
    <origin xyz="0.01643 0 -0.1385" rpy="0 0 0" />
    <parent link="right_upper_arm_yaw_link" />
    <child link="right_lower_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.2689" upper="0.087266" effort="42.9" velocity="6.28" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_hand_yaw_link">
    <inertial>
      <origin xyz="-0.00029804 0.00296836 -0.06870519" rpy="0 0 0" />
      <mass value="1.21478268" />
      <inertia ixx="0.00310758" ixy="8.05E-06" ixz="-1.747E-05" iyy="0.00297784" iyz="0.00012298" izz="0.00103708" />
    </inertial>
    <visual>
      <origin xyz="-0.000129621 4.42453e-05 -0.092628" rpy="0 0 0" />
      <geometry>
        <box size="0.0908187 0.0918865 0.197656" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.12" />
      </geometry>
    </collision>
  </link>
  <joint name="right_wrist_yaw_joint" type="revolute">
    <origin xyz="-0.01643 0 -0.05" rpy="0 0 0" />
    <parent link="right_lower_arm_pitch_link" />
    <child link="right_hand_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.8326" upper="1.8326" effort="42.9" velocity="6.28" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_hand_pitch_link">
    <inertial>
      <origin xyz="0.00394048 -2.63E-06 7.196E-05" rpy="0 0 0" />
      <mass value="0.57735702" />
      <inertia ixx="0.00032034" ixy="2.1E-07" ixz="-3.4E-07" iyy="0.00034721" iyz="4.7E-07" izz="0.00032025" />
    </inertial>
    <visual>
      <origin xyz="-0.000721008 -0.000300307 -1.49012e-08" rpy="0 0 0" />
      <geometry>
        <box size="0.0665579 0.0699997 0.0716475" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_wrist_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.18" rpy="0 0 0" />
    <parent link="right_hand_yaw_link" />
    <child link="right_hand_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.87266" upper="1.309" effort="17.4" velocity="9.2153" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_hand_roll_link">
    <inertial>
      <origin xyz="0.00765557 -0.00226771 -0.02129629" rpy="0 0 0" />
      <mass value="0.2121397" />
      <inertia ixx="0.00018994" ixy="-3.38E-06" ixz="-2.638E-05" iyy="0.00028438" iyz="-2.011E-05" izz="0.000194" />
    </inertial>
    <visual>
      <origin xyz="-2.30968e-07 -0.00272699 -0.0290151" rpy="0 0 0" />
      <geometry>
        <box size="0.0865928 0.0609977 0.111145" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_wrist_roll_joint" type="revolute">
    <origin xyz="0 -0.00049967 0" rpy="0 0 0" />
    <parent link="right_hand_pitch_link" />
    <child link="right_hand_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-1.2217" upper="1.0472" effort="17.4" velocity="9.2153" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_end_effector_link">
  </link>
  <joint name="right_end_effector_joint" type="fixed">
    <origin xyz="0 0 -0.049" rpy="0 0 0" />
    <parent link="right_hand_roll_link" />
    <child link="right_end_effector_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="left_upper_arm_pitch_link">
    <inertial>
      <origin xyz="-0.00109222 0.0432651 7.305E-05" rpy="0 0 0" />
      <mass value="1.40210533" />
      <inertia ixx="0.00334318" ixy="2.606E-05" ixz="1.51E-06" iyy="0.00138339" iyz="1.328E-05" izz="0.0031165" />
    </inertial>
    <visual>
      <origin xyz="0.000897231 0.0670053 0.00308127" rpy="0 0 0" />
      <geometry>
        <box size="0.0862055 0.11302 0.115877" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <origin xyz="-0.017665 0.11818 0" rpy="0.53175 -0.16811 0.2775" />
    <parent link="torso_link" />
    <child link="left_upper_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.9671" upper="2.9671" effort="74.4" velocity="7.75" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_upper_arm_roll_link">
    <inertial>
      <origin xyz="-0.00922224 -0.00507521 -0.04401168" rpy="0 0 0" />
      <mass value="1.14984334" />
      <inertia ixx="0.00387156" ixy="5.101E-05" ixz="0.00039406" iyy="0.0040806" iyz="-0.00054528" izz="0.00179979" />
    </inertial>
    <visual>
      <origin xyz="9.31323e-06 -0.00123058 -0.0383707" rpy="0 0 0" />
      <geometry>
        <box size="0.121132 0.11926 0.167605" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.05" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <origin xyz="0 0.0695 0" rpy="0 0 0" />
    <parent link="left_upper_arm_pitch_link" />
    <child link="left_upper_arm_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.2618" upper="1.9199" effort="74.4" velocity="7.75" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_upper_arm_yaw_link">
    <inertial>
      <origin xyz="0.00487548 0.00323214 -0.06703769" rpy="0 0 0" />
      <mass value="1.09369321" />
      <inertia ixx="0.00387487" ixy="-4.015E-05" ixz="0.00036967" iyy="0.00381538" iyz="0.00024676" izz="0.00126043" />
    </inertial>
    <visual>
      <origin xyz="0.00366665 8.06898e-06 -0.0861945" rpy="0 0 0" />
      <geometry>
        <box size="0.105479 0.0978355 0.184389" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.14" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 -0.022594 -0.10473" rpy="-0.5236 0 0" />
    <parent link="left_upper_arm_roll_link" />
    <child link="left_upper_arm_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.8326" upper="1.8326" effort="42.9" velocity="6.28" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_lower_arm_pitch_link">
    <inertial>
      <origin xyz="-0.00706017 0.00106132 -0.02042184" rpy="0 0 0" />
      <mass value="0.87226659" />
      <inertia ixx="0.00137334" ixy="-5.84E-06" ixz="-0.00020615" iyy="0.00144177" iyz="-1.93E-05" izz="0.00069702" />
    </inertial>
    <visual>
      <origin xyz="-0.0118382 -7.47629e-05 -0.0134172" rpy="0 0 0" />
      <geometry>
        <box size="0.0996763 0.0890827 0.102834" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_elbow_pitch_joint" type="revolute">
    <origin xyz="0.01643 0 -0.1385" rpy="0 0 0" />
    <parent link="left_upper_arm_yaw_link" />
    <child link="left_lower_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.2689" upper="0.087266" effort="42.9" velocity="6.28" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_hand_yaw_link">
    <inertial>
      <origin xyz="-0.00029804 -0.00296836 -0.06870519" rpy="0 0 0" />
      <mass value="1.21478268" />
      <inertia ixx="0.00310758" ixy="-8.05E-06" ixz="-1.747E-05" iyy="0.00297784" iyz="-0.00012298" izz="0.00103708" />
    </inertial>
    <visual>
      <origin xyz="-0.000129549 -4.42453e-05 -0.092628" rpy="0 0 0" />
      <geometry>
        <box size="0.0908175 0.0918865 0.197656" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.12" />
      </geometry>
    </collision>
  </link>
  <joint name="left_wrist_yaw_joint" type="revolute">
    <origin xyz="-0.01643 0 -0.05" rpy="0 0 0" />
    <parent link="left_lower_arm_pitch_link" />
    <child link="left_hand_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.8326" upper="1.8326" effort="42.9" velocity="6.28" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_hand_pitch_link">
    <inertial>
      <origin xyz="0.00394048 2.63E-06 7.196E-05" rpy="0 0 0" />
      <mass value="0.57735702" />
      <inertia ixx="0.00032034" ixy="-2.1E-07" ixz="-3.4E-07" iyy="0.00034721" iyz="-4.7E-07" izz="0.00032025" />
    </inertial>
    <visual>
      <origin xyz="-0.000721008 -0.000199694 -1.49012e-08" rpy="0 0 0" />
      <geometry>
        <box size="0.0665579 0.0699997 0.0716475" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_wrist_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.18" rpy="0 0 0" />
    <parent link="left_hand_yaw_link" />
    <child link="left_hand_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.87266" upper="1.309" effort="17.4" velocity="9.2153" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_hand_roll_link">
    <inertial>
      <origin xyz="0.00765557 0.00226771 -0.02129629" rpy="0 0 0" />
      <mass value="0.2121397" />
      <inertia ixx="0.00018994" ixy="3.38E-06" ixz="-2.638E-05" iyy="0.00028438" iyz="2.011E-05" izz="0.000194" />
    </inertial>
    <visual>
      <origin xyz="-2.30968e-07 0.00272699 -0.0290151" rpy="0 0 0" />
      <geometry>
        <box size="0.0865928 0.0609977 0.111145" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_wrist_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="left_hand_pitch_link" />
    <child link="left_hand_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-1.0472" upper="1.2217" effort="17.4" velocity="9.2153" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_end_effector_link">

  </link>
  <joint name="left_end_effector_joint" type="fixed">
    <origin xyz="0 0 -0.049" rpy="0 0 0" />
    <parent link="left_hand_roll_link" />
    <child link="left_end_effector_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="right_thigh_pitch_link">
    <inertial>
      <origin xyz="-0.03371257 -0.01478299 -0.00641529" rpy="0 0 0" />
      <mass value="2.11064201" />
      <inertia ixx="0.0037506" ixy="-0.00234201" ixz="-0.00058672" iyy="0.00634445" iyz="-0.00042262" izz="0.0077446" />
    </inertial>
    <visual>
      <origin xyz="-0.01175 -0.0479616 -0.00539976" rpy="0 0 0" />
      <geometry>
        <box size="0.1353 0.0801253 0.105198" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_hip_pitch_joint" type="revolute">
    <origin xyz="0 -0.074191 -0.0064909" rpy="0.087266 0 0" />
    <parent link="base_link" />
    <child link="right_thigh_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.618" upper="2.618" effort="366" velocity="6.49" />
    <dynamics armature="0.592" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_thigh_roll_link">
    <inertial>
      <origin xyz="-0.04311887 -0.00872071 -0.0463606" rpy="0 0 0" />
      <mass value="3.23888801" />
      <inertia ixx="0.01009227" ixy="0.00074153" ixz="0.00661154" iyy="0.01947534" iyz="-0.00041876" izz="0.01518734" />
    </inertial>
    <visual>
      <origin xyz="-0.0383649 -0.00832521 -0.018408" rpy="0 0 0" />
      <geometry>
        <box size="0.235284 0.13923 0.147862" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.045 -0.015 0" rpy="0 0 0" />
      <geometry>
        <box size="0.2 0.02 0.08" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hip_roll_joint" type="revolute">
    <origin xyz="0 -0.0479 -0.015" rpy="-0.087266 0 0" />
    <parent link="right_thigh_pitch_link" />
    <child link="right_thigh_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-1.5708" upper="0.17453" effort="140.4" velocity="12.985" />
    <dynamics armature="0.18" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_thigh_yaw_link">
    <inertial>
      <origin xyz="0.00334277 -0.00252174 -0.12216115" rpy="0 0 0" />
      <mass value="5.4181897" />
      <inertia ixx="0.04069328" ixy="-9.41E-06" ixz="0.00107026" iyy="0.04236917" iyz="-0.00045267" izz="0.01020975" />
    </inertial>
    <visual>
      <origin xyz="-0.00506504 0.00182288 -0.172708" rpy="0 0 0" />
      <geometry>
        <box size="0.169777 0.14282 0.370511" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.055" length="0.22" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hip_yaw_joint" type="revolute">
    <origin xyz="0.0052421 -0.010464 -0.093339" rpy="0 0 0" />
    <parent link="right_thigh_roll_link" />
    <child link="right_thigh_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.5708" upper="0.69813" effort="140.4" velocity="12.985" />
    <dynamics armature="0.18" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_shank_pitch_link">
    <inertial>
      <origin xyz="0.01206312 4.306E-05 -0.19818201" rpy="0 0 0" />
      <mass value="3.19509257" />
      <inertia ixx="0.04100035" ixy="-4.117E-05" ixz="0.00028647" iyy="0.04168073" iyz="-3.7E-06" izz="0.00410335" />
    </inertial>
    <visual>
      <origin xyz="0.00406981 1.11759e-08 -0.191699" rpy="0 0 0" />
      <geometry>
        <box size="0.125073 0.117147 0.495158" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.185" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.055" length="0.25" />
      </geometry>
    </collision>
  </link>
  <joint name="right_knee_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.31499" rpy="0 0 0" />
    <parent link="right_thigh_yaw_link" />
    <child link="right_shank_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.3562" effort="366" velocity="6.49" />
    <dynamics armature="0.592" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_foot_pitch_link">
    <inertial>
      <origin xyz="0 0 -1.223E-05" rpy="0 0 0" />
      <mass value="0.0594926" />
      <inertia ixx="6.77E-06" ixy="0" ixz="0" iyy="6.15E-06" iyz="0" izz="3.74E-06" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0238009 0.0298 0.0350011" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision name="cylinder_foot_1">
      <origin xyz="0.028 -0.02 -0.048" rpy="0 1.57 0" />
      <geometry>
        <cylinder radius="0.02" length="0.24" />
      </geometry>
    </collision>
    <collision name="cylinder_foot_2">
      <origin xyz="0.028 0.02 -0.048" rpy="0 1.57 0" />
      <geometry>
        <cylinder radius="0.02" length="0.24" />
      </geometry>
    </collision>
  </link>
  <joint name="right_ankle_pitch_joint" type="revolute">
    <origin xyz="0.019967 0 -0.425" rpy="0 0 0" />
    <parent link="right_shank_pitch_link" />
    <child link="right_foot_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.7854" upper="0.7854" effort="59.4" velocity="16.76" />
    <dynamics armature="0.062" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_foot_roll_link">
    <inertial>
      <origin xyz="0.00555284 0.00021651 -0.03679271" rpy="0 0 0" />
      <mass value="1.21412398" />
      <inertia ixx="0.0013948" ixy="2.058E-05" ixz="0.00065308" iyy="0.00797003" iyz="-1.129E-05" izz="0.00825114" />
    </inertial>
    <visual>
      <origin xyz="0.0357958 1.47745e-05 -0.0267969" rpy="0 0 0" />
      <geometry>
        <box size="0.290099 0.115626 0.085602" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="right_foot_pitch_link" />
    <child link="right_foot_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.43633" upper="0.43633" effort="59.4" velocity="16.76" />
    <dynamics armature="0.0155" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_thigh_pitch_link">
    <inertial>
      <origin xyz="-0.03371257 0.01478299 -0.00641529" rpy="0 0 0" />
      <mass value="2.11064201" />
      <inertia ixx="0.0037506" ixy="0.00234201" ixz="-0.00058672" iyy="0.00634445" iyz="0.00042262" izz="0.0077446" />
    </inertial>
    <visual>
      <origin xyz="-0.0105 0.0479615 -0.00539828" rpy="0 0 0" />
      <geometry>
        <box size="0.1328 0.0801249 0.105201" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_hip_pitch_joint" type="revolute">
    <origin xyz="0 0.074191 -0.0064909" rpy="-0.087266 0 0" />
    <parent link="base_link" />
    <child link="left_thigh_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.618" upper="2.618" effort="366" velocity="6.49" />
    <dynamics armature="0.592" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_thigh_roll_link">
    <inertial>
      <origin xyz="-0.04311887 0.00872071 -0.0463606" rpy="0 0 0" />
      <mass value="3.23888801" />
      <inertia ixx="0.01009227" ixy="-0.00074153" ixz="0.00661154" iyy="0.01947534" iyz="0.00041876" izz="0.01518734" />
    </inertial>
    <visual>
      <origin xyz="-0.0383562 0.00839583 -0.0184079" rpy="0 0 0" />
      <geometry>
        <box size="0.235301 0.139099 0.147862" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.045 0.015 0" rpy="0 0 0" />
      <geometry>
        <box size="0.2 0.02 0.08" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hip_roll_joint" type="revolute">
    <origin xyz="0 0.0479 -0.015" rpy="0.087266 0 0" />
    <parent link="left_thigh_pitch_link" />
    <child link="left_thigh_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.17453" upper="1.5708" effort="140.4" velocity="12.985" />
    <dynamics armature="0.18" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_thigh_yaw_link">
    <inertial>
      <origin xyz="0.00334277 0.00252174 -0.12216115" rpy="0 0 0" />
      <mass value="5.4181897" />
      <inertia ixx="0.04069328" ixy="9.41E-06" ixz="0.00107026" iyy="0.04236917" iyz="0.00045267" izz="0.01020975" />
    </inertial>
    <visual>
      <origin xyz="-0.00499202 -0.00181716 -0.172732" rpy="0 0 0" />
      <geometry>
        <box size="0.169631 0.142809 0.370464" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.055" length="0.22" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hip_yaw_joint" type="revolute">
    <origin xyz="0.0052421 0.010464 -0.093339" rpy="0 0 0" />
    <parent link="left_thigh_roll_link" />
    <child link="left_thigh_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.69813" upper="1.5708" effort="140.4" velocity="12.985" />
    <dynamics armature="0.18" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_shank_pitch_link">
    <inertial>
      <origin xyz="0.01206312 -4.306E-05 -0.19818201" rpy="0 0 0" />
      <mass value="3.19509257" />
      <inertia ixx="0.04100035" ixy="4.117E-05" ixz="0.00028647" iyy="0.04168073" iyz="3.7E-06" izz="0.00410335" />
    </inertial>
    <visual>
      <origin xyz="0.00408632 -1.11759e-08 -0.191682" rpy="0 0 0" />
      <geometry>
        <box size="0.125074 0.117147 0.495159" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.185" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.055" length="0.25" />
      </geometry>
    </collision>
  </link>
  <joint name="left_knee_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.31499" rpy="0 0 0" />
    <parent link="left_thigh_yaw_link" />
    <child link="left_shank_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.3562" effort="366" velocity="6.49" />
    <dynamics armature="0.592" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_foot_pitch_link">
    <inertial>
      <origin xyz="0 0 -1.223E-05" rpy="0 0 0" />
      <mass value="0.0594926" />
      <inertia ixx="6.77E-06" ixy="0" ixz="0" iyy="6.15E-06" iyz="0" izz="3.74E-06" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0238013 0.0298 0.0350017" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_ankle_pitch_joint" type="revolute">
    <origin xyz="0.020049 0 -0.425" rpy="0 0 0" />
    <parent link="left_shank_pitch_link" />
    <child link="left_foot_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.7854" upper="0.7854" effort="59.4" velocity="16.76" />
    <dynamics armature="0.031" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_foot_roll_link">
    <inertial>
      <origin xyz="0.00555284 -0.00021651 -0.03679271" rpy="0 0 0" />
      <mass value="1.21412398" />
      <inertia ixx="0.0013948" ixy="-2.058E-05" ixz="0.00065308" iyy="0.00797003" iyz="1.129E-05" izz="0.00825114" />
    </inertial>
    <visual>
      <origin xyz="0.0357996 1.47745e-05 -0.0267909" rpy="0 0 0" />
      <geometry>
        <box size="0.290105 0.115626 0.0855869" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision name="cylinder_foot_1">
      <origin xyz="0.028 -0.02 -0.048" rpy="0 1.57 0" />
      <geometry>
        <cylinder radius="0.02" length="0.24" />
      </geometry>
    </collision>
    <collision name="cylinder_foot_2">
      <origin xyz="0.028 0.02 -0.048" rpy="0 1.57 0" />
      <geometry>
        <cylinder radius="0.02" length="0.24" />
      </geometry>
    </collision>
  </link>
  <joint name="left_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="left_foot_pitch_link" />
    <child link="left_foot_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.43633" upper="0.43633" effort="59.4" velocity="16.76" />
    <dynamics armature="0.0155" friction="0.01" damping="0.01" />
  </joint>
  <link name="imu_link">
    <inertial>
      <origin xyz="-0.00016403 0 -4.1E-05" rpy="0 0 0" />
      <mass value="0.03" />
      <inertia ixx="1.44E-06" ixy="0" ixz="0" iyy="1.57E-06" iyz="0" izz="2.61E-06" />
    </inertial>
    <visual>
      <origin xyz="-0.0022 0 -0.0004" rpy="0 0 0" />
      <geometry>
        <box size="0.0296 0.0226 0.0098" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="imu_joint" type="fixed">
    <origin xyz="-0.005 0 -0.069675" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="imu_link" />
    <axis xyz="0 0 0" />
  </joint>
</robot>
