<?xml version="1.0"?>
<!-- fourier_gr1t1: https://github.com/FFTAI/Wiki-GRx-Models @ 7d96c758f048fe1bf92b3258864d94771ae0c093, GRX/GR1/gr1t1/basic_urdf/gr1t1.urdf;
     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->
<robot name="gr1t2">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.06584 -9.765E-5 -0.01434" rpy="0 0 0" />
      <mass value="3.84" />
      <inertia ixx="0.03190" ixy="-3.35E-6" ixz="-0.001722" iyy="0.01048" iyz="-1.394E-5" izz="0.03496" />
    </inertial>
    <visual>
      <origin xyz="-0.0408761 3.89889e-05 -0.00636243" rpy="0 0 0" />
      <geometry>
        <box size="0.207957 0.315241 0.147762" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="base_link.STL">
      <origin xyz="-0.0425828586396115 0.0003700415157537537 0.009210089875386126" rpy="-1.5715560967510487 0.006752722386712318 -0.006757854813246755" />
      <geometry>
        <cylinder radius="0.12239433188500067" length="0.1371007021179978" />
      </geometry>
    </collision>
  </link>
  <link name="left_thigh_roll_link">
    <inertial>
      <origin xyz="-0.0327 9.169E-5 0.002323" rpy="0 0 0" />
      <mass value="1.45" />
      <inertia ixx="0.001545" ixy="8.2E-7" ixz="-2.999E-5" iyy="0.002427" iyz="-7.46E-6" izz="0.002505" />
    </inertial>
    <visual>
      <origin xyz="-0.0312687 1.86265e-09 0.00337878" rpy="0 0 0" />
      <geometry>
        <box size="0.142784 0.1 0.0969584" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="left_hip_roll_joint" type="revolute">
    <origin xyz="-0.0025 0.105 -0.0276" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="left_thigh_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.09" upper="0.79" effort="48" velocity="12.15" />
  </joint>
  <link name="left_thigh_yaw_link">
    <inertial>
      <origin xyz="-0.00019288 0.03547 -0.1073" rpy="0 0 0" />
      <mass value="3.17" />
      <inertia ixx="0.01555" ixy="-0.0001138" ixz="0.0001964" iyy="0.01777" iyz="0.003461" izz="0.006507" />
    </inertial>
    <visual>
      <origin xyz="-2.00868e-05 0.0244549 -0.103131" rpy="0 0 0" />
      <geometry>
        <box size="0.179808 0.133693 0.254724" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="left_hip_yaw_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="left_thigh_roll_link" />
    <child link="left_thigh_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.7" upper="0.7" effort="66" velocity="16.76" />
  </joint>
  <link name="left_thigh_pitch_link">
    <inertial>
      <origin xyz="0.001419 -0.02869 -0.05999" rpy="0 0 0" />
      <mass value="7.99" />
      <inertia ixx="0.07222" ixy="-7.201e-5" ixz="0.001533" iyy="0.07244" iyz="-0.003014" izz="0.02139" />
    </inertial>
    <visual>
      <origin xyz="1.7982e-05 -0.0232547 -0.167213" rpy="0 0 0" />
      <geometry>
        <box size="0.180236 0.155497 0.482844" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="left_thigh_pitch_link.STL">
      <origin xyz="0.0007000513673618543 -0.03015965784976181 -0.1670560397414535" rpy="0 0 0 " />
      <geometry>
        <cylinder radius="0.08587689590118133" length="0.24982894507630515" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hip_pitch_joint" type="revolute">
    <origin xyz="0 0.0223 -0.1405" rpy="0 0 0" />
    <parent link="left_thigh_yaw_link" />
    <child link="left_thigh_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-1.75" upper="0.7" effort="225" velocity="37.38" />
  </joint>
  <link name="left_shank_pitch_link">
    <inertial>
      <origin xyz="0.001724 -3.024E-5 -0.1128" rpy="0 0 0" />
      <mass value="1.93" />
      <inertia ixx="0.009915" ixy="-2.24E-6" ixz="-1.716E-5" iyy="0.009913" iyz="-0.0001199" izz="0.0009499" />
    </inertial>
    <visual>
      <origin xyz="3.85754e-06 -1.01887e-06 -0.151394" rpy="0 0 0" />
      <geometry>
        <box size="0.0679923 0.0714283 0.400204" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="left_shank_pitch_link.STL">
      <origin xyz="-1.659010853856773e-05 -0.000842546786771745 -0.17469107292397335" rpy="-3.1410836913690487 0.0024586308191354433 -2.733338485212507" />
      <geometry>
        <cylinder radius="0.05332138187428352" length="0.18076995129198576" />
      </geometry>
    </collision>
  </link>
  <joint name="left_knee_pitch_joint" type="revolute">
    <origin xyz="0 -0.0213 -0.36" rpy="0 0 0" />
    <parent link="left_thigh_pitch_link" />
    <child link="left_shank_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.09" upper="1.92" effort="225" velocity="37.38" />
  </joint>
  <link name="left_foot_pitch_link">
    <inertial>
      <origin xyz="0.0284 0.00121 -0.0293" rpy="0 0 0" />
      <mass value="0.538" />
      <inertia ixx="0.000394" ixy="-9.64E-6" ixz="0.000173" iyy="0.00232" iyz="4.36E-6" izz="0.002474" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0298 0.0238 0.029" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="left_ankle_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.34" rpy="0 0 0" />
    <parent link="left_shank_pitch_link" />
    <child link="left_foot_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-1.05" upper="0.52" effort="15" velocity="20.32" />
  </joint>
  <link name="left_foot_roll_link">
    <inertial>
      <origin xyz="0.0284 0.00121 -0.0293" rpy="0 0 0" />
      <mass value="0.538" />
      <inertia ixx="0.000394" ixy="-9.64E-6" ixz="0.000173" iyy="0.00232" iyz="4.36E-6" izz="0.002474" />
    </inertial>
    <visual>
      <origin xyz="0.0457436 0.00224793 -0.0130619" rpy="0 0 0" />
      <geometry>
        <box size="0.251369 0.0962405 0.0738761" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="l_foot_1">
      <origin rpy="0 1.5708 0" xyz="0.05 0.02 -0.035" />
      <geometry>
        <cylinder length="0.24" radius="0.02" />
      </geometry>
    </collision>
    <collision name="l_foot_2">
      <origin rpy="0 1.5708 0" xyz="0.05 -0.02 -0.035" />
      <geometry>
        <cylinder length="0.24" radius="0.02" />
      </geometry>
    </collision>
  </link>
  <joint name="left_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="left_foot_pitch_link" />
    <child link="left_foot_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.44" upper="0.44" effort="30" velocity="20.32" />
  </joint>
  <link name="right_thigh_roll_link">
    <inertial>
      <origin xyz="-0.0325 -7.432E-5 0.002322" rpy="0 0 0" />
      <mass value="1.45" />
      <inertia ixx="0.001545" ixy="8.68E-6" ixz="-3.071E-5" iyy="0.002445" iyz="7.47E-6" izz="0.002523" />
    </inertial>
    <visual>
      <origin xyz="-0.0308244 1.86265e-09 0.00337878" rpy="0 0 0" />
      <geometry>
        <box size="0.141676 0.1 0.0969584" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="right_hip_roll_joint" type="revolute">
    <origin xyz="-0.0025 -0.105 -0.0276" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="right_thigh_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.79" upper="0.09" effort="48" velocity="12.15" />
  </joint>
  <link name="right_thigh_yaw_link">
    <inertial>
      <origin xyz="-0.0001289 -0.03547 -0.1132" rpy="0 0 0" />
      <mass value="3.17" />
      <inertia ixx="0.01555" ixy="8.397E-5" ixz="5.579E-5" iyy="0.01777" iyz="-0.003462" izz="0.006503" />
    </inertial>
    <visual>
      <origin xyz="-0.000100307 -0.0303872 -0.10339" rpy="0 0 0" />
      <geometry>
        <box size="0.179891 0.14561 0.254464" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="right_hip_yaw_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="right_thigh_roll_link" />
    <child link="right_thigh_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.7" upper="0.7" effort="66" velocity="16.76" />
  </joint>
  <link name="right_thigh_pitch_link">
    <inertial>
      <origin xyz="0.00151 0.02868 -0.0598" rpy="0 0 0" />
      <mass value="7.99" />
      <inertia ixx="0.07228" ixy="5.837E-5" ixz="0.001505" iyy="0.07250" iyz="0.002950" izz="0.0214" />
    </inertial>
    <visual>
      <origin xyz="9.08449e-05 0.023255 -0.165592" rpy="0 0 0" />
      <geometry>
        <box size="0.180088 0.155497 0.480623" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="right_thigh_pitch_link.STL">
      <origin xyz="-0.0021232671369708286 0.0301596122658223 -0.16705638592" rpy="0.005397062281218166 0.014125499755146664 3.8118827309907216e-05" />
      <geometry>
        <cylinder radius="0.0858779947877418" length="0.24982123520352716" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hip_pitch_joint" type="revolute">
    <origin xyz="0 -0.0223 -0.1405" rpy="0 0 0" />
    <parent link="right_thigh_yaw_link" />
    <child link="right_thigh_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-1.75" upper="0.7" effort="225" velocity="37.38" />
  </joint>
  <link name="right_shank_pitch_link">
    <inertial>
      <origin xyz="0.00172 3.024E-5 -0.1128" rpy="0 0 0" />
      <mass value="1.93" />
      <inertia ixx="0.009905" ixy="2.58E-6" ixz="-5.473E-5" iyy="0.009913" iyz="0.0001198" izz="0.0009603" />
    </inertial>
    <visual>
      <origin xyz="3.85754e-06 -1.81794e-06 -0.1514" rpy="0 0 0" />
      <geometry>
        <box size="0.0679923 0.0714273 0.400213" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="right_shank_pitch_link.STL">
      <origin xyz="-1.6590107921902e-5 -0.000842557381796573 -0.17469872467626" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.053321055277056" length="0.180768239886" />
      </geometry>
    </collision>
  </link>
  <joint name="right_knee_pitch_joint" type="revolute">
    <origin xyz="0 0.0213 -0.36" rpy="0 0 0" />
    <parent link="right_thigh_pitch_link" />
    <child link="right_shank_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.09" upper="1.92" effort="225" velocity="37.38" />
  </joint>
  <link name="right_foot_pitch_link">
    <inertial>
      <origin xyz="0.0284 -0.00121 -0.0293" rpy="0 0 0" />
      <mass value="0.538" />
      <inertia ixx="0.000394" ixy="9.6E-6" ixz="0.000173" iyy="0.00232" iyz="-4.36E-6" izz="0.00247" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0298 0.0238 0.029" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="right_ankle_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.34" rpy="0 0 0" />
    <parent link="right_shank_pitch_link" />
    <child link="right_foot_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-1.05" upper="0.52" effort="15" velocity="20.32" />
  </joint>
  <link name="right_foot_roll_link">
    <inertial>
      <origin xyz="0.0284 -0.00121 -0.0293" rpy="0 0 0" />
      <mass value="0.538" />
      <inertia ixx="0.000394" ixy="9.6E-6" ixz="0.000173" iyy="0.00232" iyz="-4.36E-6" izz="0.00247" />
    </inertial>
    <visual>
      <origin xyz="0.0457278 -0.00224793 -0.0130619" rpy="0 0 0" />
      <geometry>
        <box size="0.251337 0.0962405 0.0738761" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="r_foot_1">
      <origin rpy="0 1.5708 0" xyz="0.05 0.02 -0.035" />
      <geometry>
        <cylinder length="0.24" radius="0.02" />
      </geometry>
    </collision>
    <collision name="r_foot_2">
      <origin rpy="0 1.5708 0" xyz="0.05 -0.02 -0.035" />
      <geometry>
        <cylinder length="0.24" radius="0.02" />
      </geometry>
    </collision>
  </link>
  <joint name="right_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="right_foot_pitch_link" />
    <child link="right_foot_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.44" upper="0.44" effort="30" velocity="20.32" />
  </joint>
  <link name="waist_yaw_link">
    <inertial>
      <origin xyz="-0.002641 -0.009332 0.05066" rpy="0 0 0" />
      <mass value="1.49" />
      <inertia ixx="0.00302" ixy="3.832E-5" ixz="1.016E-5" iyy="0.002711" iyz="0.0005105" izz="0.001679" />
    </inertial>
    <visual>
      <origin xyz="-0.020827 -0.00211714 0.0516201" rpy="0 0 0" />
      <geometry>
        <box size="0.167089 0.107557 0.13896" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="waist_yaw_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="waist_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.05" upper="1.05" effort="66" velocity="16.76" />
  </joint>
  <link name="waist_pitch_link">
    <inertial>
      <origin xyz="0.00451 -0.00439 0.0406" rpy="0 0 0" />
      <mass value="1.62" />
      <inertia ixx="0.00456" ixy="-2.99E-5" ixz="-0.0002541" iyy="0.004563" iyz="-0.0002748" izz="0.001855" />
    </inertial>
    <visual>
      <origin xyz="-2.25361e-05 3.87933e-05 0.0405" rpy="0 0 0" />
      <geometry>
        <box size="0.0927724 0.0927241 0.1738" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="waist_pitch_joint" type="revolute">
    <origin xyz="0 0 0.0873" rpy="0 0 0" />
    <parent link="waist_yaw_link" />
    <child link="waist_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.52" upper="1.22" effort="66" velocity="16.76" />
  </joint>
  <link name="waist_roll_link">
    <inertial>
      <origin xyz="0.01038 -1.48E-6 0.01312" rpy="0 0 0" />
      <mass value="0.91" />
      <inertia ixx="0.001" ixy="-1E-8" ixz="0.0001508" iyy="0.001226" iyz="8E-8" izz="0.001087" />
    </inertial>
    <visual>
      <origin xyz="-0.002995 1.04308e-07 0.01585" rpy="0 0 0" />
      <geometry>
        <box size="0.10559 0.0850003 0.0993" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="waist_roll_joint" type="revolute">
    <origin xyz="0 0 0.081" rpy="0 0 0" />
    <parent link="waist_pitch_link" />
    <child link="waist_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.7" upper="0.7" effort="66" velocity="16.76" />
  </joint>
  <link name="torso_link">
    <inertial>
      <origin xyz="-0.00667 0.0001533 0.01837" rpy="0 0 0" />
      <mass value="6.40" />
      <inertia ixx="0.04162" ixy="2.011E-5" ixz="-0.001691" iyy="0.03127" iyz="1.097E-5" izz="0.02553" />
    </inertial>
    <visual>
      <origin xyz="-0.00779867 -0.000186801 0.0134918" rpy="0 0 0" />
      <geometry>
        <box size="0.22604 0.278597 0.360564" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="torso_link.STL">
      <origin xyz="-0.0158159258618006 0.005195369607133852 -0.01252051000214107" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.12742740516179015" length="0.1603859984881334" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_joint" type="fixed">
    <origin xyz="-0.00414 0 0.16071" rpy="0 0 0" />
    <parent link="waist_roll_link" />
    <child link="torso_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="left_upper_arm_pitch_link">
    <inertial>
      <origin xyz="0.00323 0.05324 0.000192" rpy="0 0 0" />
      <mass value="0.81" />
      <inertia ixx="0.002024" ixy="-9.67E-5" ixz="-4.2E-7" iyy="0.0005" iyz="1.71E-6" izz="0.001957" />
    </inertial>
    <visual>
      <origin xyz="-1.49012e-08 0.0577341 -0.000172662" rpy="0 0 0" />
      <geometry>
        <box size="0.0805405 0.148831 0.0808859" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <origin xyz="0 0.10111 0.047149" rpy="0.43633 0 0" />
    <parent link="torso_link" />
    <child link="left_upper_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.79" upper="1.92" effort="38" velocity="9.11" />
  </joint>
  <link name="left_upper_arm_roll_link">
    <inertial>
      <origin xyz="0.003427 0.01466 -0.02316" rpy="0 0 0" />
      <mass value="0.5" />
      <inertia ixx="0.0008749" ixy="-1.593E-5" ixz="2.96E-6" iyy="0.0006958" iyz="0.0002863" izz="0.0004119" />
    </inertial>
    <visual>
      <origin xyz="0.0063889 0.0198135 -0.0333294" rpy="0 0 0" />
      <geometry>
        <box size="0.0645935 0.092373 0.119619" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <origin xyz="0 0.09515 0" rpy="-0.43633 0 0" />
    <parent link="left_upper_arm_pitch_link" />
    <child link="left_upper_arm_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.57" upper="3.27" effort="38" velocity="9.11" />
  </joint>
  <link name="left_upper_arm_yaw_link">
    <inertial>
      <origin xyz="5.47E-5 0.002013 -0.0852" rpy="0 0 0" />
      <mass value="0.55" />
      <inertia ixx="0.003544" ixy="-1.8E-7" ixz="-1.75E-6" iyy="0.003537" iyz="9.928E-5" izz="0.0002512" />
    </inertial>
    <visual>
      <origin xyz="0 0.000261242 -0.0938392" rpy="0 0 0" />
      <geometry>
        <box size="0.062 0.0625355 0.218528" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="left_upper_arm_yaw_link.STL">
      <origin xyz="3.948544275722503e-05 -0.0008942898235348745 -0.079340036492981" rpy="-3.1255954464984725 0.0015124792767218231 -0.1885285227575202" />
      <geometry>
        <cylinder radius="0.03623321337242011" length="0.1698839909625244" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 0.04 -0.07095" rpy="0 0 0" />
    <parent link="left_upper_arm_roll_link" />
    <child link="left_upper_arm_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.97" upper="2.97" effort="30" velocity="7.33" />
  </joint>
  <link name="left_lower_arm_pitch_link">
    <inertial>
      <origin xyz="3.31E-6 0.007846 -0.02549" rpy="0 0 0" />
      <mass value="0.32" />
      <inertia ixx="0.0002916" ixy="1E-8" ixz="-6E-8" iyy="0.0002848" iyz="-4.858E-5" izz="0.0001090" />
    </inertial>
    <visual>
      <origin xyz="0 0.00388003 -0.0253436" rpy="0 0 0" />
      <geometry>
        <box size="0.0519494 0.0596594 0.102664" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="left_elbow_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.1751" rpy="0 0 0" />
    <parent link="left_upper_arm_yaw_link" />
    <child link="left_lower_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.27" upper="2.27" effort="30" velocity="7.33" />
  </joint>
  <link name="left_hand_yaw_link">
    <inertial>
      <origin xyz="-2.923E-5 0.002124 -0.06117" rpy="0 0 0" />
      <mass value="0.89" />
      <inertia ixx="0.001867" ixy="3.1E-7" ixz="1.064E-5" iyy="0.001863" iyz="1.649E-5" izz="0.0003211" />
    </inertial>
    <visual>
      <origin xyz="8.15475e-05 0 -0.0911175" rpy="0 0 0" />
      <geometry>
        <box size="0.0621631 0.0620103 0.213073" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="left_hand_yaw_link.STL">
      <origin xyz="0.0010892501812804515 -0.0015411136604867 -0.07604285011805535" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04157192402358859" length="0.1391873595177893" />
      </geometry>
    </collision>
  </link>
  <joint name="left_wrist_yaw_joint" type="revolute">
    <origin xyz="0 5.033E-05 -0.05395" rpy="0 0 0" />
    <parent link="left_lower_arm_pitch_link" />
    <child link="left_hand_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.97" upper="2.97" effort="10.2" velocity="24.4" />
  </joint>
  <link name="left_hand_roll_link">
    <inertial>
      <origin xyz="0 0.001292 -0.01174" rpy="0 0 0" />
      <mass value="0.02955" />
      <inertia ixx="5.38E-6" ixy="0" ixz="0" iyy="1E-5" iyz="-4.6E-7" izz="8.92E-6" />
    </inertial>
    <visual>
      <origin xyz="0 -0.0005 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0344 0.011 0.01" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="left_wrist_roll_joint" type="revolute">
    <origin xyz="0 0 -0.18765" rpy="0 0 0" />
    <parent link="left_hand_yaw_link" />
    <child link="left_hand_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.87" upper="0.96" effort="3.95" velocity="27.96" />
  </joint>
  <link name="left_hand_pitch_link">
    <inertial>
      <origin xyz="0 0.001292 -0.01174" rpy="0 0 0" />
      <mass value="0.02955" />
      <inertia ixx="5.38E-6" ixy="0" ixz="0" iyy="1E-5" iyz="-4.6E-7" izz="8.92E-6" />
    </inertial>
    <visual>
      <origin xyz="9.31323e-10 0 -0.011" rpy="0 0 0" />
      <geometry>
        <box size="0.05104 0.045 0.036" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="left_wrist_pitch_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="left_hand_roll_link" />
    <child link="left_hand_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.61" upper="0.61" effort="3.95" velocity="27.96" />
  </joint>
  <link name="left_end_effector_link">
  </link>
  <joint name="left_end_effector_joint" type="fixed">
    <origin xyz="0 0 -0.023" rpy="0 0 0" />
    <parent link="left_hand_pitch_link" />
    <child link="left_end_effector_link" />
  </joint>
  <link name="right_upper_arm_pitch_link">
    <inertial>
      <origin xyz="0.00324 -0.0533 0.000185" rpy="0 0 0" />
      <mass value="0.81" />
      <inertia ixx="0.00203" ixy="0.000104" ixz="2.96E-7" iyy="0.000499" iyz="-1.1E-6" izz="0.001960" />
    </inertial>
    <visual>
      <origin xyz="2.27671e-05 -0.0577649 0" rpy="0 0 0" />
      <geometry>
        <box size="0.080495 0.148769 0.0805405" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <origin xyz="0 -0.10111 0.047149" rpy="-0.43633 0 0" />
    <parent link="torso_link" />
    <child link="right_upper_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.79" upper="1.92" effort="38" velocity="9.11" />
  </joint>
  <link name="right_upper_arm_roll_link">
    <inertial>
      <origin xyz="0.00342 -0.0147 -0.0232" rpy="0 0 0" />
      <mass value="0.5" />
      <inertia ixx="0.000875" ixy="1.598E-5" ixz="2.96E-6" iyy="0.000696" iyz="-0.0002866" izz="0.0004121" />
    </inertial>
    <visual>
      <origin xyz="0.0062944 -0.0198142 -0.0335881" rpy="0 0 0" />
      <geometry>
        <box size="0.0644112 0.0923717 0.120179" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <origin xyz="0 -0.09515 0" rpy="0.43633 0 0" />
    <parent link="right_upper_arm_pitch_link" />
    <child link="right_upper_arm_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-3.27" upper="0.57" effort="38" velocity="9.11" />
  </joint>
  <link name="right_upper_arm_yaw_link">
    <inertial>
      <origin xyz="7.6E-5 -0.002032 -0.08519" rpy="0 0 0" />
      <mass value="0.55" />
      <inertia ixx="0.003543" ixy="-1.9E-7" ixz="-1.49E-6" iyy="0.003536" iyz="-9.89E-5" izz="0.0002512" />
    </inertial>
    <visual>
      <origin xyz="0 0.000261242 -0.0938376" rpy="0 0 0" />
      <geometry>
        <box size="0.062 0.0625355 0.218525" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="right_upper_arm_yaw_link.STL">
      <origin xyz="3.948544275722503e-05 0.0008942898235348745 -0.079340036492981" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.03623321337242011" length="0.1698839909625244" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 -0.04 -0.07095" rpy="0 0 0" />
    <parent link="right_upper_arm_roll_link" />
    <child link="right_upper_arm_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.97" upper="2.97" effort="30" velocity="7.33" />
  </joint>
  <link name="right_lower_arm_pitch_link">
    <inertial>
      <origin xyz="-1.69E-6 -0.007855 -0.02549" rpy="0 0 0" />
      <mass value="0.32" />
      <inertia ixx="0.0002914" ixy="2E-8" ixz="1E-8" iyy="0.0002847" iyz="4.85E-5" izz="0.000109" />
    </inertial>
    <visual>
      <origin xyz="-1.21882e-05 -0.00388006 -0.0251093" rpy="0 0 0" />
      <geometry>
        <box size="0.0518583 0.0596593 0.102218" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="right_elbow_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.1751" rpy="0 0 0" />
    <parent link="right_upper_arm_yaw_link" />
    <child link="right_lower_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.27" upper="2.27" effort="30" velocity="7.33" />
  </joint>
  <link name="right_hand_yaw_link">
    <inertial>
      <origin xyz="3.90E-5 -0.00212 -0.06117" rpy="0 0 0" />
      <mass value="0.89" />
      <inertia ixx="0.001866" ixy="3E-7" ixz="-1.091E-5" iyy="0.001862" iyz="-1.679E-5" izz="0.0003211" />
    </inertial>
    <visual>
      <origin xyz="-8.15475e-05 0 -0.0911248" rpy="0 0 0" />
      <geometry>
        <box size="0.0621631 0.0620103 0.213058" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="right_hand_yaw_link.STL">
      <origin xyz="0.0010892501812804515 0.0006411136604867 -0.07604285011805535" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04157192402358859" length="0.1391873595177893" />
      </geometry>
    </collision>
  </link>
  <joint name="right_wrist_yaw_joint" type="revolute">
    <origin xyz="0 -5.033E-05 -0.05395" rpy="0 0 0" />
    <parent link="right_lower_arm_pitch_link" />
    <child link="right_hand_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.97" upper="2.97" effort="10.2" velocity="24.4" />
  </joint>
  <link name="right_hand_roll_link">
    <inertial>
      <origin xyz="0 -0.00129 -0.0117" rpy="0 0 0" />
      <mass value="0.0295" />
      <inertia ixx="5.38E-6" ixy="0" ixz="0" iyy="1E-5" iyz="4.6E-7" izz="8.92E-6" />
    </inertial>
    <visual>
      <origin xyz="0 0.0005 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0344 0.011 0.01" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="right_wrist_roll_joint" type="revolute">
    <origin xyz="0 0 -0.18765" rpy="0 0 0" />
    <parent link="right_hand_yaw_link" />
    <child link="right_hand_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.96" upper="0.87" effort="3.95" velocity="27.96" />
  </joint>
  <link name="right_hand_pitch_link">
    <inertial>
      <origin xyz="0 -0.00129 -0.0117" rpy="0 0 0" />
      <mass value="0.0295" />
      <inertia ixx="5.38E-6" ixy="0" ixz="0" iyy="1E-5" iyz="4.6E-7" izz="8.92E-6" />
    </inertial>
    <visual>
      <origin xyz="-9.31323e-10 0 -0.011" rpy="0 0 0" />
      <geometry>
        <box size="0.05104 0.045 0.036" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="right_wrist_pitch_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="right_hand_roll_link" />
    <child link="right_hand_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.61" upper="0.61" effort="3.95" velocity="27.96" />
  </joint>
  <link name="right_end_effector_link">
  </link>
  <joint name="right_end_effector_joint" type="fixed">
    <origin xyz="0 0 -0.023" rpy="0 0 0" />
    <parent link="right_hand_pitch_link" />
    <child link="right_end_effector_link" />
  </joint>
  <link name="head_yaw_link">
    <inertial>
      <origin xyz="-0.0001367 -0.0001340 0.05313" rpy="0 0 0" />
      <mass value="0.45" />
      <inertia ixx="0.0007357" ixy="-8.7E-7" ixz="1.075E-5" iyy="0.0007692" iyz="1.54E-6" izz="0.0001691" />
    </inertial>
    <visual>
      <origin xyz="2.14204e-07 1.25002e-05 0.0688336" rpy="0 0 0" />
      <geometry>
        <box size="0.0582004 0.051975 0.170893" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="head_yaw_joint" type="revolute">
    <origin xyz="0 0 0.17339" rpy="0 0 0" />
    <parent link="torso_link" />
    <child link="head_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.71" upper="2.71" effort="3.95" velocity="27.96" />
  </joint>
  <link name="head_roll_link">
    <inertial>
      <origin xyz="-3E-5 0.01418 -0.00267" rpy="0 0 0" />
      <mass value="0.1267" />
      <inertia ixx="1.95e-5" ixy="-1.57e-6" ixz="-1.33e-6" iyy="1.746e-5" iyz="-1.44e-6" izz="1.961e-5" />
    </inertial>
    <visual>
      <origin xyz="0 4.09782e-08 -0.00625" rpy="0 0 0" />
      <geometry>
        <box size="0.0498 0.0440001 0.0525" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="head_roll_joint" type="revolute">
    <origin xyz="0 -0.00105 0.14195" rpy="0 0 0" />
    <parent link="head_yaw_link" />
    <child link="head_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.35" upper="0.35" effort="3.95" velocity="27.96" />
  </joint>
  <link name="head_pitch_link">
    <inertial>
      <origin xyz="0.02654 0.002225 -0.01063" rpy="0 0 0" />
      <mass value="0.45" />
      <inertia ixx="0.001107" ixy="1.689E-5" ixz="0.0002775" iyy="0.001414" iyz="-8.33E-6" izz="0.001518" />
    </inertial>
    <visual>
      <origin xyz="0.0107685 2.46223e-05 -0.0341521" rpy="0 0 0" />
      <geometry>
        <box size="0.163459 0.123518 0.169954" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
    <collision name="head_pitch_link.STL">
      <origin xyz="0.018281080808229797 0 -0.01336201800288447" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.1086868692306477" />
      </geometry>
    </collision>
  </link>
  <joint name="head_pitch_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="head_roll_link" />
    <child link="head_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.87" upper="0.87" effort="3.95" velocity="27.96" />
  </joint>
  <link name="IMU_link">
    <inertial>
      <origin xyz="-0.0003275 0 -0.005737" rpy="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="1.122E-5" ixy="0" ixz="-1.8E-7" iyy="1.199E-5" iyz="0" izz="1.442E-5" />
    </inertial>
    <visual>
      <origin xyz="-0.00305534 0 -0.0035" rpy="0 0 0" />
      <geometry>
        <box size="0.0539454 0.0478909 0.041" />
      </geometry>
      <material name="">
        <color rgba="0.752941176470588 0.752941176470588 0.752941176470588 1" />
      </material>
    </visual>
  </link>
  <joint name="IMU_joint" type="fixed">
    <origin xyz="-0.064772 0 -0.0596" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="IMU_link" />
    <axis xyz="0 0 0" />
  </joint>
</robot>
