<?xml version="1.0"?>
<!-- unitree_h2: https://github.com/unitreerobotics/unitree_ros @ d6f13aad60320ce1d60a07b82a76b5a553f2a0a9, robots/h2_description/H2.urdf;
     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->
<robot name="H2">
  <material name="dark">
    <color rgba="0.4 0.4 0.4 1" />
  </material>
  <material name="white">
    <color rgba="0.7 0.7 0.7 1" />
  </material>
  <mujoco>
    <compiler meshdir="meshes" discardvisual="false" />
  </mujoco>
  <link name="pelvis">
    <inertial>
      <origin xyz="0.00027091 -0.00003310 -0.01452551" rpy="0 0 0" />
      <mass value="8.5477" />
      <inertia ixx="0.03527375" ixy="-0.00014759" ixz="0.00011770" iyy="0.02269029" iyz="0.00000842" izz="0.02723664" />
    </inertial>
    <visual>
      <origin xyz="-4.22448e-06 0.0015099 -0.00765139" rpy="0 0 0" />
      <geometry>
        <box size="0.155749 0.216318 0.196378" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-4.22448e-06 0.0015099 -0.00765139" rpy="0 0 0" />
      <geometry>
        <box size="0.155749 0.216318 0.196378" />
      </geometry>
    </collision>
  </link>
  <link name="left_hip_pitch_link">
    <inertial>
      <origin xyz=" 0.00294368 0.06110195 -0.01735095" rpy="0 0 0" />
      <mass value="2.8737" />
      <inertia ixx="0.00536755" ixy="-0.00009879" ixz="0.00001138" iyy="0.00387519" iyz="0.00024886" izz="0.00403077" />
    </inertial>
    <visual>
      <origin xyz="3.06219e-06 0.0622476 -0.0101853" rpy="0 0 0" />
      <geometry>
        <box size="0.105993 0.124495 0.144371" />
      </geometry>
      <material name="dark" />
    </visual>
  </link>
  <joint name="left_hip_pitch_joint" type="revolute">
    <origin xyz="0 0.08038 -0.046407" rpy="-0.5236 0 0" />
    <parent link="pelvis" />
    <child link="left_hip_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.4525975" upper="2.7754225" effort="360" velocity="20" />
  </joint>
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="-0.01757892 -0.00607425 -0.04131500" rpy="0 0 0" />
      <mass value="0.78507858" />
      <inertia ixx="0.00157952" ixy="-0.00002654" ixz="-0.00020864" iyy="0.00203649" iyz="-0.00012615" izz="0.00228152" />
    </inertial>
    <visual>
      <origin xyz="-0.0337718 -0.00778608 -0.0103452" rpy="0 0 0" />
      <geometry>
        <box size="0.141828 0.129677 0.126716" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.020 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.05" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hip_roll_joint" type="revolute">
    <origin xyz="0.041774 0.0635 -0.019" rpy="0.5236 0 0" />
    <parent link="left_hip_pitch_link" />
    <child link="left_hip_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.467441" upper="2.1688605" effort="360" velocity="20" />
  </joint>
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0.00069408 -0.01086587 -0.11301456" rpy="0 0 0" />
      <mass value="7.0875" />
      <inertia ixx="0.05058" ixy="-5.547E-05" ixz="0.0014668" iyy="0.051105" iyz="-0.003122" izz="0.013319" />
    </inertial>
    <visual>
      <origin xyz="-0.00389308 0.00388227 -0.179377" rpy="0 0 0" />
      <geometry>
        <box size="0.145059 0.129776 0.354405" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.00389308 0.00388227 -0.179377" rpy="0 0 0" />
      <geometry>
        <box size="0.145059 0.129776 0.354405" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hip_yaw_joint" type="revolute">
    <origin xyz="-0.028187 -0.0095 -0.0737" rpy="0 0 0" />
    <parent link="left_hip_roll_link" />
    <child link="left_hip_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.827" upper="2.827" effort="360" velocity="20" />
  </joint>
  <link name="left_knee_link">
    <inertial>
      <origin xyz="0.00461331 -0.022549 -0.16715459" rpy="0 0 0" />
      <mass value="4.35340244" />
      <inertia ixx="0.05108514" ixy="-0.00000720" ixz="-0.00041631" iyy="0.05123842" iyz="0.00001339" izz="0.00334361" />
    </inertial>
    <visual>
      <origin xyz="0.0144793 -0.0230184 -0.230181" rpy="0 0 0" />
      <geometry>
        <box size="0.118795 0.0867128 0.563951" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="0.01 -0.022549 -0.25" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.025" length="0.35" />
      </geometry>
    </collision>
  </link>
  <joint name="left_knee_joint" type="revolute">
    <origin xyz="-0.010308 0.022549 -0.31959" rpy="0 0 0" />
    <parent link="left_hip_yaw_link" />
    <child link="left_knee_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.08725" upper="2.53025" effort="360" velocity="20" />
  </joint>
  <link name="left_ankle_roll_link">
    <inertial>
      <origin xyz="-0.01740632 0.00006424 -0.00021460" rpy="0 0 0" />
      <mass value="0.12318157" />
      <inertia ixx="0.00003432" ixy="0.00000012" ixz="0.00000002" iyy="0.00001450" iyz="-0.00000002" izz="0.00004005" />
    </inertial>
    <visual>
      <origin xyz="-0.0145156 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.008 0.0746 0.00795618" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="left_ankle_roll_joint" type="revolute">
    <origin xyz="0.032719 -0.023002 -0.49662" rpy="0 0 0" />
    <parent link="left_knee_link" />
    <child link="left_ankle_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.3490658503" upper="0.296705972783" effort="19" velocity="100.7" />
  </joint>
  <link name="left_ankle_pitch_link">
    <inertial>
      <origin xyz="0.03205900 0.03700531 -0.02882818" rpy="0 0 0" />
      <mass value="0.89496747" />
      <inertia ixx="0.00060825" ixy="0.00000046" ixz="0.00017671" iyy="0.00410964" iyz="-0.00000001" izz="0.00437490" />
    </inertial>
    <visual>
      <origin xyz="0.04 0.0376 -0.01765" rpy="0 0 0" />
      <geometry>
        <box size="0.24 0.0855573 0.0733" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <origin xyz="0.04 0.0376 -0.01765" rpy="0 0 0" />
      <geometry>
        <box size="0.24 0.0855573 0.0733" />
      </geometry>
    </collision>
  </link>
  <joint name="left_ankle_pitch_joint" type="revolute">
    <origin xyz="-0.014516 -0.0373 0" rpy="0 0 0" />
    <parent link="left_ankle_roll_link" />
    <child link="left_ankle_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-1.13446401358" upper="0.61086523808" effort="66.88" velocity="28.61" />
  </joint>
  <link name="right_hip_pitch_link">
    <inertial>
      <origin xyz="0.00294368 -0.06110195 -0.01735095" rpy="0 0 0" />
      <mass value="2.8737" />
      <inertia ixx="0.00536755" ixy="0.00009879" ixz="0.00001138" iyy="0.00387519" iyz="-0.00024886" izz="0.00403077" />
    </inertial>
    <visual>
      <origin xyz="3.06219e-06 -0.0622476 -0.0101853" rpy="0 0 0" />
      <geometry>
        <box size="0.105993 0.124495 0.144371" />
      </geometry>
      <material name="dark" />
    </visual>
  </link>
  <joint name="right_hip_pitch_joint" type="revolute">
    <origin xyz="0 -0.08038 -0.046407" rpy="0.5236 0 0" />
    <parent link="pelvis" />
    <child link="right_hip_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.4525975" upper="2.7754225" effort="360" velocity="20" />
  </joint>
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="-0.01757892 0.00607425 -0.04131500" rpy="0 0 0" />
      <mass value="0.75122" />
      <inertia ixx="0.00157952" ixy="0.00002654" ixz="-0.00020864" iyy="0.00203649" iyz="0.00012615" izz="0.00228152" />
    </inertial>
    <visual>
      <origin xyz="-0.0337718 0.00778921 -0.0103454" rpy="0 0 0" />
      <geometry>
        <box size="0.141828 0.12967 0.126717" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.038 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.05" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hip_roll_joint" type="revolute">
    <origin xyz="0.041774 -0.0635 -0.019" rpy="-0.5236 0 0" />
    <parent link="right_hip_pitch_link" />
    <child link="right_hip_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-2.1688605" upper="0.467441" effort="360" velocity="20" />
  </joint>
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="0.00069408 0.01086587 -0.11301456" rpy="0 0 0" />
      <mass value="7.0875" />
      <inertia ixx="0.05058" ixy="5.547E-05" ixz="0.0014668" iyy="0.051105" iyz="0.003122" izz="0.013319" />
    </inertial>
    <visual>
      <origin xyz="-0.00389329 -0.00388227 -0.179378" rpy="0 0 0" />
      <geometry>
        <box size="0.14506 0.129776 0.354407" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.00389329 -0.00388227 -0.179378" rpy="0 0 0" />
      <geometry>
        <box size="0.14506 0.129776 0.354407" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hip_yaw_joint" type="revolute">
    <origin xyz="-0.028187 0.0095 -0.0737" rpy="0 0 0" />
    <parent link="right_hip_roll_link" />
    <child link="right_hip_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.827" upper="2.827" effort="360" velocity="20" />
  </joint>
  <link name="right_knee_link">
    <inertial>
      <origin xyz="0.00461331 0.022549 -0.16715459" rpy="0 0 0" />
      <mass value="4.35340244" />
      <inertia ixx="0.05108514" ixy="0.00000720" ixz="-0.00041631" iyy="0.05123842" iyz="-0.00001339" izz="0.00334361" />
    </inertial>
    <visual>
      <origin xyz="0.0144766 0.0230184 -0.230181" rpy="0 0 0" />
      <geometry>
        <box size="0.1188 0.0867128 0.563951" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="0.01 0.022549 -0.25" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.025" length="0.35" />
      </geometry>
    </collision>
  </link>
  <joint name="right_knee_joint" type="revolute">
    <origin xyz="-0.010308 -0.022549 -0.31959" rpy="0 0 0" />
    <parent link="right_hip_yaw_link" />
    <child link="right_knee_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.08725" upper="2.53025" effort="360" velocity="20" />
  </joint>
  <link name="right_ankle_roll_link">
    <inertial>
      <origin xyz="-0.01740632 -0.00006424 -0.00021460" rpy="0 0 0" />
      <mass value="0.12318157" />
      <inertia ixx="0.00003432" ixy="-0.00000012" ixz="0.00000002" iyy="0.00001450" iyz="0.00000002" izz="0.00004005" />
    </inertial>
    <visual>
      <origin xyz="-0.0145156 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.008 0.0746 0.00795618" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="right_ankle_roll_joint" type="revolute">
    <origin xyz="0.032719 0.023002 -0.49662" rpy="0 0 0" />
    <parent link="right_knee_link" />
    <child link="right_ankle_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.296705972783" upper="0.3490658503" effort="19" velocity="100.7" />
  </joint>
  <link name="right_ankle_pitch_link">
    <inertial>
      <origin xyz="0.03205900 -0.03700531 -0.02882818" rpy="0 0 0" />
      <mass value="0.89496747" />
      <inertia ixx="0.00060825" ixy="-0.00000046" ixz="0.00017671" iyy="0.00410964" iyz="0.00000001" izz="0.00437490" />
    </inertial>
    <visual>
      <origin xyz="0.04 -0.0376 -0.01765" rpy="0 0 0" />
      <geometry>
        <box size="0.24 0.0855573 0.0733" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <origin xyz="0.04 -0.0376 -0.01765" rpy="0 0 0" />
      <geometry>
        <box size="0.24 0.0855573 0.0733" />
      </geometry>
    </collision>
  </link>
  <joint name="right_ankle_pitch_joint" type="revolute">
    <origin xyz="-0.014516 0.0373 0" rpy="0 0 0" />
    <parent link="right_ankle_roll_link" />
    <child link="right_ankle_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-1.13446401358" upper="0.61086523808" effort="66.88" velocity="28.61" />
  </joint>
  <link name="waist_yaw_link">
    <inertial>
      <origin xyz="0.00648295 0.00001018 0.01760634" rpy="0 0 0" />
      <mass value="0.31293574" />
      <inertia ixx="0.00012048" ixy="-0.00000003" ixz="0.00000809" iyy="0.00028436" iyz="0.00000003" izz="0.00033861" />
    </inertial>
    <visual>
      <origin xyz="0.00696639 -6.13919e-05 0.0236953" rpy="0 0 0" />
      <geometry>
        <box size="0.0748714 0.0608772 0.0473906" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="waist_yaw_joint" type="revolute">
    <origin xyz="0 0 0.090537" rpy="0 0 0" />
    <parent link="pelvis" />
    <child link="waist_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.7453" upper="1.7453" effort="120" velocity="28.375" />
  </joint>
  <link name="waist_roll_link">
    <inertial>
      <origin xyz="0 0.00061119 0" rpy="0 0 0" />
      <mass value="0.13841947" />
      <inertia ixx="0.00001668" ixy="0" ixz="0" iyy="1.509E-05" iyz="0" izz="0.00002304" />
    </inertial>
    <visual>
      <origin xyz="0 4.65661e-10 0" rpy="0 0 0" />
      <geometry>
        <box size="0.05 0.008 0.00787846" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="waist_roll_joint" type="revolute">
    <origin xyz="0 0 0.0325" rpy="0 0 0" />
    <parent link="waist_yaw_link" />
    <child link="waist_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.5236" upper="0.5236" effort="180" velocity="28.375" />
  </joint>
  <link name="torso_link">
    <inertial>
      <origin xyz="0.00740421 0.00628045 0.21557476" rpy="0 0 0" />
      <mass value="18.532" />
      <inertia ixx="0.28724318" ixy="0.00098980" ixz="0.00314913" iyy="0.26211219" iyz="-0.01080762" izz="0.09419831" />
    </inertial>
    <visual>
      <origin xyz="-0.000613485 0 0.221501" rpy="0 0 0" />
      <geometry>
        <box size="0.195893 0.255047 0.467001" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.000613485 0 0.221501" rpy="0 0 0" />
      <geometry>
        <box size="0.195893 0.255047 0.467001" />
      </geometry>
    </collision>
  </link>
  <joint name="waist_pitch_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="waist_roll_link" />
    <child link="torso_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.43633" upper="0.5236" effort="180" velocity="28.375" />
  </joint>
  <link name="head_pitch_link">
    <inertial>
      <origin xyz="0.000126 0.018817 0.052939" rpy="0 0 0" />
      <mass value="1.82" />
      <inertia ixx="0.005386858" ixy="-0.000000033" ixz="0.000020867" iyy="0.005324406" iyz="-0.000007491" izz="0.001409942" />
    </inertial>
    <visual>
      <origin xyz="0 0.0225 0.04825" rpy="0 0 0" />
      <geometry>
        <box size="0.072 0.0782 0.1685" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="head_pitch_joint" type="revolute">
    <origin xyz="-0.0001147 -0.0189 0.4218" rpy="0 0 0" />
    <parent link="torso_link" />
    <child link="head_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.5236" upper="0.83775" effort="50" velocity="10" />
  </joint>
  <link name="head_yaw_link">
    <inertial>
      <origin xyz="0.023654 -0.000734 0.042315" rpy="0 0 0" />
      <mass value="1.3" />
      <inertia ixx="0.004367405" ixy="-0.00000739" ixz="0.000456883" iyy="0.005352667" iyz="0.000007463" izz="0.004136928" />
    </inertial>
    <visual>
      <origin xyz="0.0149276 1.08778e-06 0.015768" rpy="0 0 0" />
      <geometry>
        <box size="0.1657 0.134962 0.202726" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="0.0149276 1.08778e-06 0.015768" rpy="0 0 0" />
      <geometry>
        <box size="0.1657 0.134962 0.202726" />
      </geometry>
    </collision>
  </link>
  <joint name="head_yaw_joint" type="revolute">
    <origin xyz="0 0.0189 0.1335" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="head_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.7453" upper="1.7453" effort="50" velocity="10" />
  </joint>
  <link name="left_shoulder_pitch_link">
    <inertial>
      <origin xyz="-0.0027817 0.050393 -0.023914" rpy="0 0 0" />
      <mass value="1.1927" />
      <inertia ixx="0.0017479" ixy="2.142E-05" ixz="-1.982E-05" iyy="0.0014061" iyz="0.0003514" izz="0.0010767" />
    </inertial>
    <visual>
      <origin xyz="-0.00162222 0.0500132 -0.0130286" rpy="0 0 0" />
      <geometry>
        <box size="0.104226 0.100028 0.133851" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.00162222 0.0500132 -0.0130286" rpy="0 0 0" />
      <geometry>
        <box size="0.104226 0.100028 0.133851" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <origin xyz="0.0030848 0.11 0.36008" rpy="0.26914 0 0" />
    <parent link="torso_link" />
    <child link="left_shoulder_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.618" upper="1.833" effort="130" velocity="21.9" />
  </joint>
  <link name="left_shoulder_roll_link">
    <inertial>
      <origin xyz="-0.00126759 0.00399799 -0.06652669" rpy="0 0 0" />
      <mass value="1.10982649" />
      <inertia ixx="0.00176503" ixy="6.24E-06" ixz="-7.05E-06" iyy="0.00193755" iyz="2.293E-05" izz="0.00106446" />
    </inertial>
    <visual>
      <origin xyz="-0.00109119 0.000549372 -0.0296572" rpy="0 0 0" />
      <geometry>
        <box size="0.0861523 0.087076 0.14911" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.00109119 0.000549372 -0.0296572" rpy="0 0 0" />
      <geometry>
        <box size="0.0861523 0.087076 0.14911" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <origin xyz="-0.0032074 0.059938 -0.039865" rpy="-0.26914 0 0" />
    <parent link="left_shoulder_pitch_link" />
    <child link="left_shoulder_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.517" upper="2.494" effort="60" velocity="18.7" />
  </joint>
  <link name="left_shoulder_yaw_link">
    <inertial>
      <origin xyz="0.00265957 0.01234537 -0.05962197" rpy="0 0 0" />
      <mass value="0.35273875" />
      <inertia ixx="0.00084582" ixy="-2.693E-05" ixz="6.664E-05" iyy="0.00084388" iyz="0.00017031" izz="0.00034964" />
    </inertial>
    <visual>
      <origin xyz="0.00691195 0.000995351 -0.0837112" rpy="0 0 0" />
      <geometry>
        <box size="0.0941858 0.0804555 0.163139" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="0.00691195 0.000995351 -0.0837112" rpy="0 0 0" />
      <geometry>
        <box size="0.0941858 0.0804555 0.163139" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <origin xyz="-0.0025601 0.0036752 -0.10421" rpy="0 0 0" />
    <parent link="left_shoulder_roll_link" />
    <child link="left_shoulder_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.618" upper="2.618" effort="60" velocity="18.7" />
  </joint>
  <link name="left_elbow_link">
    <inertial>
      <origin xyz="0.05067666 -0.02161732 -0.00672238" rpy="0 0 0" />
      <mass value="1.70611556" />
      <inertia ixx="0.00120435" ixy="-2.735E-05" ixz="0.00058516" iyy="0.00521721" iyz="9.64E-06" izz="0.00513912" />
    </inertial>
    <visual>
      <origin xyz="0.0451843 -0.022215 -0.00572908" rpy="0 0 0" />
      <geometry>
        <box size="0.168262 0.0804468 0.0892698" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="0.0451843 -0.022215 -0.00572908" rpy="0 0 0" />
      <geometry>
        <box size="0.168262 0.0804468 0.0892698" />
      </geometry>
    </collision>
  </link>
  <joint name="left_elbow_joint" type="revolute">
    <origin xyz="0.016655 0.02211 -0.12792" rpy="0 0 0" />
    <parent link="left_shoulder_yaw_link" />
    <child link="left_elbow_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.986" upper="3.071" effort="60" velocity="18.7" />
  </joint>
  <link name="left_wrist_roll_link">
    <inertial>
      <origin xyz="0.03591503 -0.00154506 0.00012879" rpy="0 0 0" />
      <mass value="0.77425984" />
      <inertia ixx="0.00065434" ixy="1.222E-05" ixz="5.9E-07" iyy="0.00063941" iyz="-2.24E-06" izz="0.00071548" />
    </inertial>
    <visual>
      <origin xyz="0.0464565 2.37301e-06 -9.87202e-08" rpy="0 0 0" />
      <geometry>
        <box size="0.0931225 0.0810379 0.073855" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="left_wrist_roll_joint" type="revolute">
    <origin xyz="0.13119 -0.021497 -0.013769" rpy="0 0 0" />
    <parent link="left_elbow_link" />
    <child link="left_wrist_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-2.618" upper="2.618" effort="60" velocity="18.7" />
  </joint>
  <link name="left_wrist_pitch_link">
    <inertial>
      <origin xyz="0.06510927 -0.03176065 0.00235463" rpy="0 0 0" />
      <mass value="0.61525753" />
      <inertia ixx="0.00040102" ixy="-9.65E-06" ixz="3.88E-06" iyy="0.00041766" iyz="-9.3E-07" izz="0.000419" />
    </inertial>
    <visual>
      <origin xyz="0.062196 -0.0310198 -0.000524893" rpy="0 0 0" />
      <geometry>
        <box size="0.0723456 0.0701271 0.0629262" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="left_wrist_pitch_joint" type="revolute">
    <origin xyz="0.037994 0.031144 0.00045104" rpy="0 0 0" />
    <parent link="left_wrist_roll_link" />
    <child link="left_wrist_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.576" upper="0.576" effort="10" velocity="37.7" />
  </joint>
  <link name="left_wrist_yaw_link">
    <inertial>
      <origin xyz="0.02744548 -0.00000876 0.00236406" rpy="0 0 0" />
      <mass value="0.19722487" />
      <inertia ixx="0.00021241" ixy="-0.00000006" ixz="0.00000719" iyy="0.0002574" iyz="0.00000020" izz="0.00016801" />
    </inertial>
    <visual>
      <origin xyz="0.0132351 -1.39913e-05 2.30074e-05" rpy="0 0 0" />
      <geometry>
        <box size="0.0891766 0.0592283 0.0769304" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <origin xyz="0.0132351 -1.39913e-05 2.30074e-05" rpy="0 0 0" />
      <geometry>
        <box size="0.0891766 0.0592283 0.0769304" />
      </geometry>
    </collision>
  </link>
  <joint name="left_wrist_yaw_joint" type="revolute">
    <origin xyz="0.069283 -0.031045 -0.0006247" rpy="0 0 0" />
    <parent link="left_wrist_pitch_link" />
    <child link="left_wrist_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.22" upper="1.22" effort="10" velocity="37.7" />
  </joint>
  <link name="left_hand_link">
    <inertial>
      <origin xyz="0.04731758 -0.00706118 0.00403301" rpy="0 0 0" />
      <mass value="0.41885723" />
      <inertia ixx="0.00032660" ixy="0.00009631" ixz="-0.00000380" iyy="0.00079378" iyz="0.00004300" izz="0.00068092" />
    </inertial>
    <visual>
      <origin xyz="0.069455 -0.0177355 0.0177529" rpy="0 0 0" />
      <geometry>
        <box size="0.16405 0.0858821 0.114235" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <origin xyz="0.069455 -0.0177355 0.0177529" rpy="0 0 0" />
      <geometry>
        <box size="0.16405 0.0858821 0.114235" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hand_joint" type="fixed" dont_collapse="true">
    <origin xyz="0.05771524 0 -0.00014865" rpy="0 0 0" />
    <parent link="left_wrist_yaw_link" />
    <child link="left_hand_link" />
  </joint>
  <link name="right_shoulder_pitch_link">
    <inertial>
      <origin xyz="-0.0027814 -0.050393 -0.023914" rpy="0 0 0" />
      <mass value="1.1927" />
      <inertia ixx="0.0017479" ixy="-2.144E-05" ixz="-1.982E-05" iyy="0.0014061" iyz="-0.0003514" izz="0.0010767" />
    </inertial>
    <visual>
      <origin xyz="-0.00162292 -0.0500135 -0.0130286" rpy="0 0 0" />
      <geometry>
        <box size="0.104228 0.100027 0.133851" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.00162292 -0.0500135 -0.0130286" rpy="0 0 0" />
      <geometry>
        <box size="0.104228 0.100027 0.133851" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <origin xyz="0.0030848 -0.11 0.36008" rpy="-0.26914 0 0" />
    <parent link="torso_link" />
    <child link="right_shoulder_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.618" upper="1.833" effort="130" velocity="21.9" />
  </joint>
  <link name="right_shoulder_roll_link">
    <inertial>
      <origin xyz="-0.00126782 -0.0039981 -0.06652608" rpy="0 0 0" />
      <mass value="1.10982142" />
      <inertia ixx="0.0017651" ixy="-6.25E-06" ixz="-7.02E-06" iyy="0.00193757" iyz="-2.292E-05" izz="0.00106446" />
    </inertial>
    <visual>
      <origin xyz="-0.00109119 -0.000542548 -0.0296555" rpy="0 0 0" />
      <geometry>
        <box size="0.0861523 0.0870897 0.149113" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="-0.00109119 -0.000542548 -0.0296555" rpy="0 0 0" />
      <geometry>
        <box size="0.0861523 0.0870897 0.149113" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <origin xyz="-0.0032074 -0.059938 -0.039865" rpy="0.26914 0 0" />
    <parent link="right_shoulder_pitch_link" />
    <child link="right_shoulder_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-2.494" upper="0.517" effort="60" velocity="18.7" />
  </joint>
  <link name="right_shoulder_yaw_link">
    <inertial>
      <origin xyz="0.00266059 -0.01234515 -0.05962337" rpy="0 0 0" />
      <mass value="0.35274186" />
      <inertia ixx="0.0008458" ixy="2.693E-05" ixz="6.664E-05" iyy="0.00084389" iyz="-0.0001703" izz="0.00034963" />
    </inertial>
    <visual>
      <origin xyz="0.00691195 -0.00099444 -0.0837112" rpy="0 0 0" />
      <geometry>
        <box size="0.0941858 0.0804537 0.163139" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="0.00691195 -0.00099444 -0.0837112" rpy="0 0 0" />
      <geometry>
        <box size="0.0941858 0.0804537 0.163139" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <origin xyz="-0.0025601 -0.0036752 -0.10421" rpy="0 0 0" />
    <parent link="right_shoulder_roll_link" />
    <child link="right_shoulder_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.618" upper="2.618" effort="60" velocity="18.7" />
  </joint>
  <link name="right_elbow_link">
    <inertial>
      <origin xyz="0.05067838 0.02161708 -0.00672338" rpy="0 0 0" />
      <mass value="1.7061723" />
      <inertia ixx="0.00120445" ixy="2.737E-05" ixz="0.00058525" iyy="0.00521744" iyz="-9.65E-06" izz="0.00513933" />
    </inertial>
    <visual>
      <origin xyz="0.0451865 0.0225128 -0.00572775" rpy="0 0 0" />
      <geometry>
        <box size="0.168263 0.0804513 0.0892614" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <origin xyz="0.0451865 0.0225128 -0.00572775" rpy="0 0 0" />
      <geometry>
        <box size="0.168263 0.0804513 0.0892614" />
      </geometry>
    </collision>
  </link>
  <joint name="right_elbow_joint" type="revolute">
    <origin xyz="0.016655 -0.02211 -0.12792" rpy="0 0 0" />
    <parent link="right_shoulder_yaw_link" />
    <child link="right_elbow_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.986" upper="3.071" effort="60" velocity="18.7" />
  </joint>
  <link name="right_wrist_roll_link">
    <inertial>
      <origin xyz="0.03591366 0.00155865 0.00014187" rpy="0 0 0" />
      <mass value="0.77426501" />
      <inertia ixx="0.00065477" ixy="-1.231E-05" ixz="5.5E-07" iyy="0.00063944" iyz="2.62E-06" izz="0.00071586" />
    </inertial>
    <visual>
      <origin xyz="0.0464565 -6.69993e-06 -9.87202e-08" rpy="0 0 0" />
      <geometry>
        <box size="0.0931225 0.0810293 0.073855" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="right_wrist_roll_joint" type="revolute">
    <origin xyz="0.13119 0.021497 -0.013769" rpy="0 0 0" />
    <parent link="right_elbow_link" />
    <child link="right_wrist_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-2.618" upper="2.618" effort="60" velocity="18.7" />
  </joint>
  <link name="right_wrist_pitch_link">
    <inertial>
      <origin xyz="0.06511306 0.03175232 0.00231986" rpy="0 0 0" />
      <mass value="0.61583659" />
      <inertia ixx="0.00040172" ixy="9.63E-06" ixz="4E-06" iyy="0.0004185" iyz="9.4E-07" izz="0.00041927" />
    </inertial>
    <visual>
      <origin xyz="0.062196 0.0310198 -0.000524893" rpy="0 0 0" />
      <geometry>
        <box size="0.0723456 0.0701271 0.0629262" />
      </geometry>
      <material name="white" />
    </visual>
  </link>
  <joint name="right_wrist_pitch_joint" type="revolute">
    <origin xyz="0.037994 -0.031144 0.00045104" rpy="0 0 0" />
    <parent link="right_wrist_roll_link" />
    <child link="right_wrist_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.576" upper="0.576" effort="10" velocity="37.7" />
  </joint>
  <link name="right_wrist_yaw_link">
    <inertial>
      <origin xyz="0.02744548 -0.00000876 0.00236406" rpy="0 0 0" />
      <mass value="0.19722487" />
      <inertia ixx="0.00021241" ixy="0.00000006" ixz="0.00000721" iyy="0.00025742" iyz="-0.00000019" izz="0.00016802" />
    </inertial>
    <visual>
      <origin xyz="0.00994731 1.7764e-05 0.000188846" rpy="0 0 0" />
      <geometry>
        <box size="0.0891707 0.0592283 0.0769304" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <origin xyz="0.00994731 1.7764e-05 0.000188846" rpy="0 0 0" />
      <geometry>
        <box size="0.0891707 0.0592283 0.0769304" />
      </geometry>
    </collision>
  </link>
  <joint name="right_wrist_yaw_joint" type="revolute">
    <origin xyz="0.069283 0.031045 -0.0006247" rpy="0 0 0" />
    <parent link="right_wrist_pitch_link" />
    <child link="right_wrist_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.22" upper="1.22" effort="10" velocity="37.7" />
  </joint>
  <link name="right_hand_link">
    <inertial>
      <origin xyz="0.04731758 0.00706118 0.00403301" rpy="0 0 0" />
      <mass value="0.41885723" />
      <inertia ixx="0.00032660" ixy="-0.00009631" ixz="-0.00000380" iyy="0.00079378" iyz="-0.00004300" izz="0.00068092" />
    </inertial>
    <visual>
      <origin xyz="0.069455 0.0177355 0.0177529" rpy="0 0 0" />
      <geometry>
        <box size="0.16405 0.0858821 0.114235" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <origin xyz="0.069455 0.0177355 0.0177529" rpy="0 0 0" />
      <geometry>
        <box size="0.16405 0.0858821 0.114235" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hand_joint" type="fixed" dont_collapse="true">
    <origin xyz="0.05824125 0 -0.00017221" rpy="0 0 0" />
    <parent link="right_wrist_yaw_link" />
    <child link="right_hand_link" />
  </joint>
</robot>
