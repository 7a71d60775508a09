<?xml version="1.0"?>
<!-- fourier_gr2: https://github.com/FFTAI/Wiki-GRx-Models @ 7d96c758f048fe1bf92b3258864d94771ae0c093, GRX/GR2/gr2v3_8_7/basic_urdf/gr2v3_8_7.urdf;
     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->
<robot name="gr2v3_8_7">
  <mujoco>
    <compiler meshdir="../meshes" strippath="false" balanceinertia="true" fusestatic="false" discardvisual="false" />
  </mujoco>
  <link name="base_link">
    <inertial>
      <origin xyz="-0.0030357 6.968E-05 -0.087284" rpy="0 0 0" />
      <mass value="6.6598" />
      <inertia ixx="0.048356" ixy="-1.314E-05" ixz="0.00041517" iyy="0.030781" iyz="-3.242E-05" izz="0.041191" />
    </inertial>
    <visual>
      <origin xyz="-0.0166948 -0.000128627 -0.0916268" rpy="0 0 0" />
      <geometry>
        <box size="0.224945 0.349162 0.220277" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.125 0.01" rpy="0 0 0" />
      <geometry>
        <box size="0.18 0.06 0.02" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.125 0.01" rpy="0 0 0" />
      <geometry>
        <box size="0.18 0.06 0.02" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.03 0 -0.08" rpy="1.57 0 0" />
      <geometry>
        <cylinder radius="0.1" length="0.17" />
      </geometry>
    </collision>
  </link>
  <link name="waist_yaw_link">
    <inertial>
      <origin xyz="-2.017E-05 8.88E-05 0.024104" rpy="0 0 0" />
      <mass value="0.67252" />
      <inertia ixx="0.0010622" ixy="9E-08" ixz="-4.3E-07" iyy="0.0010624" iyz="3.7E-07" izz="0.00059099" />
    </inertial>
    <visual>
      <origin xyz="-1.86265e-09 0 0.023165" rpy="0 0 0" />
      <geometry>
        <box size="0.0979117 0.098 0.12853" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="waist_yaw_joint" type="revolute">
    <origin xyz="0 0 -0.0159" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="waist_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.618" upper="2.618" effort="74.45" velocity="7.7568" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="torso_link">
    <inertial>
      <origin xyz="-0.0054214 0.0010624 -0.12326" rpy="0 0 0" />
      <mass value="14.058" />
      <inertia ixx="0.2545" ixy="0.0001127" ixz="-0.0023" iyy="0.21565" iyz="0.00034939" izz="0.1107" />
    </inertial>
    <visual>
      <origin xyz="0.00747518 -6.05807e-05 -0.0873073" rpy="0 0 0" />
      <geometry>
        <box size="0.272794 0.365838 0.585206" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.15" length="0.3" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_joint" type="fixed">
    <origin xyz="0 0 0.39681" rpy="0 0 0" />
    <parent link="waist_yaw_link" />
    <child link="torso_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="head_yaw_link">
    <inertial>
      <origin xyz="0 0.0099543 0.0065646" rpy="0 0 0" />
      <mass value="0.1402" />
      <inertia ixx="0.00012944" ixy="0" ixz="0" iyy="0.00010676" iyz="-3.991E-05" izz="4.821E-05" />
    </inertial>
    <visual>
      <origin xyz="0 0.009375 0.0327851" rpy="0 0 0" />
      <geometry>
        <box size="0.0365 0.05525 0.0593" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="head_yaw_joint" type="revolute">
    <origin xyz="0.001 0 0.11061" rpy="0 0 0" />
    <parent link="torso_link" />
    <child link="head_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.3963" upper="1.3963" effort="17.325" velocity="9.1627" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="head_pitch_link">
    <inertial>
      <origin xyz="0.031582 0.0012059 0.072239" rpy="0 0 0" />
      <mass value="1.6096" />
      <inertia ixx="0.0077257" ixy="-1.346E-05" ixz="-0.00055988" iyy="0.010424" iyz="0.00010711" izz="0.0060799" />
    </inertial>
    <visual>
      <origin xyz="0.0164381 3.16873e-05 0.0826527" rpy="0 0 0" />
      <geometry>
        <box size="0.196535 0.149226 0.231785" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.02 0 0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.09" />
      </geometry>
    </collision>
  </link>
  <joint name="head_pitch_joint" type="revolute">
    <origin xyz="0 0 0.044185" rpy="0 0 0" />
    <parent link="head_yaw_link" />
    <child link="head_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.5236" upper="0.5236" effort="17.325" velocity="9.1627" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="camera_link">
  </link>
  <joint name="camera_joint" type="fixed">
    <origin xyz="0.11296 0 0.09815" rpy="0 0 0" />
    <parent link="head_pitch_link" />
    <child link="camera_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="left_upper_arm_pitch_link">
    <inertial>
      <origin xyz="0.0022312 0.040265 3.797E-05" rpy="0 0 0" />
      <mass value="1.3432" />
      <inertia ixx="0.0031811" ixy="-7.306E-05" ixz="-1.5E-07" iyy="0.0012561" iyz="9E-08" izz="0.0030442" />
    </inertial>
    <visual>
      <origin xyz="-0.00100308 0.0681443 1.97813e-06" rpy="0 0 0" />
      <geometry>
        <box size="0.0859938 0.113589 0.0922973" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <origin xyz="0 0.15115 0" rpy="0 0 0" />
    <parent link="torso_link" />
    <child link="left_upper_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.9671" upper="2.9671" effort="74.45" velocity="7.7568" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_upper_arm_roll_link">
    <inertial>
      <origin xyz="0.0087432 0.0022878 -0.038787" rpy="0 0 0" />
      <mass value="0.96142" />
      <inertia ixx="0.0026111" ixy="1.105E-05" ixz="-0.00033468" iyy="0.0028017" iyz="2.91E-06" izz="0.00091191" />
    </inertial>
    <visual>
      <origin xyz="9.68911e-05 0.00171523 -0.0237218" rpy="0 0 0" />
      <geometry>
        <box size="0.100913 0.0888006 0.133116" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <origin xyz="0 0.078848 0" rpy="0 0 0" />
    <parent link="left_upper_arm_pitch_link" />
    <child link="left_upper_arm_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.5236" upper="2.7925" effort="74.45" velocity="7.7568" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_upper_arm_yaw_link">
    <inertial>
      <origin xyz="-0.00056161 0.0012137 -0.091108" rpy="0 0 0" />
      <mass value="1.3181" />
      <inertia ixx="0.0067903" ixy="3.2E-07" ixz="-5.12E-06" iyy="0.0068059" iyz="9.238E-05" izz="0.0010853" />
    </inertial>
    <visual>
      <origin xyz="-0.00188434 1.35228e-06 -0.0940418" rpy="0 0 0" />
      <geometry>
        <box size="0.0897103 0.0851015 0.208684" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.10" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 0 -0.09438" rpy="0 0 0" />
    <parent link="left_upper_arm_roll_link" />
    <child link="left_upper_arm_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.8326" upper="1.8326" effort="42.75" velocity="6.283" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_lower_arm_pitch_link">
    <inertial>
      <origin xyz="-0.0014862 0.006973 -0.021097" rpy="0 0 0" />
      <mass value="0.45807" />
      <inertia ixx="0.00068974" ixy="-3.65E-06" ixz="-2.99E-06" iyy="0.00057464" iyz="-6.575E-05" izz="0.00038897" />
    </inertial>
    <visual>
      <origin xyz="1.32807e-05 5.97909e-06 -0.00907446" rpy="0 0 0" />
      <geometry>
        <box size="0.0844722 0.0910512 0.0931017" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_elbow_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.16111" rpy="0 -0.3926 0" />
    <parent link="left_upper_arm_yaw_link" />
    <child link="left_lower_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-1.5272" upper="0.47997" effort="42.75" velocity="6.283" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_hand_yaw_link">
    <inertial>
      <origin xyz="0.00027991 0.0038031 -0.062955" rpy="0 0 0" />
      <mass value="1.0855" />
      <inertia ixx="0.0023598" ixy="-9.31E-06" ixz="2.063E-05" iyy="0.002234" iyz="0.00013994" izz="0.00088838" />
    </inertial>
    <visual>
      <origin xyz="3.14228e-06 -6.14487e-06 -0.0812789" rpy="0 0 0" />
      <geometry>
        <box size="0.08703 0.0890063 0.177958" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045" length="0.115" />
      </geometry>
    </collision>
  </link>
  <joint name="left_wrist_yaw_joint" type="revolute">
    <origin xyz="0 0 -0.058525" rpy="0 0 0" />
    <parent link="left_lower_arm_pitch_link" />
    <child link="left_hand_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.8326" upper="1.8326" effort="17.325" velocity="9.1627" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_hand_pitch_link">
    <inertial>
      <origin xyz="0.0038604 2.7474E-05 2.9411E-06" rpy="0 0 0" />
      <mass value="0.45716" />
      <inertia ixx="0.00021943" ixy="-3.7E-07" ixz="-8.6975E-08" iyy="0.00022813" iyz="-2.1E-07" izz="0.00023483" />
    </inertial>
    <visual>
      <origin xyz="0.00125 0.000599999 0" rpy="0 0 0" />
      <geometry>
        <box size="0.0635 0.0692 0.056" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_wrist_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.16102" rpy="0 0 0" />
    <parent link="left_hand_yaw_link" />
    <child link="left_hand_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.61087" upper="0.61087" effort="17.325" velocity="9.1627" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_hand_roll_link">
    <inertial>
      <origin xyz="0.0087325 -2.8386E-05 -0.015719" rpy="0 0 0" />
      <mass value="0.20259" />
      <inertia ixx="0.0001134" ixy="-1.8583E-08" ixz="-2.4468E-05" iyy="0.00019338" iyz="-6.0314E-08" izz="0.0001471" />
    </inertial>
    <visual>
      <origin xyz="-0.0015 3.80445e-06 -0.012" rpy="0 0 0" />
      <geometry>
        <box size="0.0830602 0.0560076 0.08" />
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
    <limit lower="-0.95993" upper="0.95993" effort="17.325" velocity="9.1627" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_end_effector_link">
  </link>
  <joint name="left_end_effector_joint" type="fixed">
    <origin xyz="0 0 -0.045" rpy="0 0 0" />
    <parent link="left_hand_roll_link" />
    <child link="left_end_effector_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="right_upper_arm_pitch_link">
    <inertial>
      <origin xyz="0.0022312 -0.040265 3.797E-05" rpy="0 0 0" />
      <mass value="1.3432" />
      <inertia ixx="0.0031811" ixy="7.306E-05" ixz="-1.5E-07" iyy="0.0012561" iyz="-9E-08" izz="0.0030442" />
    </inertial>
    <visual>
      <origin xyz="-0.00100037 -0.0607943 -1.97813e-06" rpy="0 0 0" />
      <geometry>
        <box size="0.0859993 0.113589 0.0922973" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <origin xyz="0 -0.1585 0" rpy="0 0 0" />
    <parent link="torso_link" />
    <child link="right_upper_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.9671" upper="2.9671" effort="74.45" velocity="7.7568" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_upper_arm_roll_link">
    <inertial>
      <origin xyz="0.0087432 -0.0022878 -0.038787" rpy="0 0 0" />
      <mass value="0.96142" />
      <inertia ixx="0.0026111" ixy="-1.105E-05" ixz="-0.00033468" iyy="0.0028017" iyz="-2.91E-06" izz="0.00091191" />
    </inertial>
    <visual>
      <origin xyz="9.68911e-05 -0.00171531 -0.0237218" rpy="0 0 0" />
      <geometry>
        <box size="0.100913 0.0888008 0.133116" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.045" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <origin xyz="0 -0.071498 0" rpy="0 0 0" />
    <parent link="right_upper_arm_pitch_link" />
    <child link="right_upper_arm_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-2.7925" upper="0.5236" effort="74.45" velocity="7.7568" />
    <dynamics armature="0.606" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_upper_arm_yaw_link">
    <inertial>
      <origin xyz="-0.00056161 -0.0012137 -0.091108" rpy="0 0 0" />
      <mass value="1.3181" />
      <inertia ixx="0.0067903" ixy="-3.2E-07" ixz="-5.12E-06" iyy="0.0068059" iyz="-9.238E-05" izz="0.0010853" />
    </inertial>
    <visual>
      <origin xyz="-0.00188434 -1.35228e-06 -0.0940418" rpy="0 0 0" />
      <geometry>
        <box size="0.0897103 0.0851015 0.208684" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.040" length="0.1" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 0 -0.09438" rpy="0 0 0" />
    <parent link="right_upper_arm_roll_link" />
    <child link="right_upper_arm_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.8326" upper="1.8326" effort="42.75" velocity="6.283" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_lower_arm_pitch_link">
    <inertial>
      <origin xyz="-0.0014862 -0.006973 -0.021097" rpy="0 0 0" />
      <mass value="0.45807" />
      <inertia ixx="0.00068974" ixy="3.65E-06" ixz="-2.99E-06" iyy="0.00057464" iyz="6.575E-05" izz="0.00038897" />
    </inertial>
    <visual>
      <origin xyz="1.32807e-05 -2.42516e-06 -0.00907446" rpy="0 0 0" />
      <geometry>
        <box size="0.0844722 0.0910512 0.0931017" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_elbow_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.16111" rpy="0 -0.39265 0" />
    <parent link="right_upper_arm_yaw_link" />
    <child link="right_lower_arm_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-1.5272" upper="0.47997" effort="42.75" velocity="6.283" />
    <dynamics armature="0.222" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_hand_yaw_link">
    <inertial>
      <origin xyz="0.00027991 -0.0038031 -0.062955" rpy="0 0 0" />
      <mass value="1.0855" />
      <inertia ixx="0.0023598" ixy="9.31E-06" ixz="2.063E-05" iyy="0.002234" iyz="-0.00013994" izz="0.00088838" />
    </inertial>
    <visual>
      <origin xyz="3.13856e-06 6.14487e-06 -0.0812844" rpy="0 0 0" />
      <geometry>
        <box size="0.08703 0.0890063 0.177969" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.045" length="0.1155" />
      </geometry>
    </collision>
  </link>
  <joint name="right_wrist_yaw_joint" type="revolute">
    <origin xyz="0 0 -0.058525" rpy="0 0 0" />
    <parent link="right_lower_arm_pitch_link" />
    <child link="right_hand_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.8326" upper="1.8326" effort="17.325" velocity="9.1627" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_hand_pitch_link">
    <inertial>
      <origin xyz="0.0038604 -2.7474E-05 2.9411E-06" rpy="0 0 0" />
      <mass value="0.45716" />
      <inertia ixx="0.00021943" ixy="3.7E-07" ixz="-8.6975E-08" iyy="0.00022813" iyz="2.1E-07" izz="0.00023483" />
    </inertial>
    <visual>
      <origin xyz="0.00125 -0.000599999 1.86265e-09" rpy="0 0 0" />
      <geometry>
        <box size="0.0635 0.0692 0.056" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_wrist_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.16102" rpy="0 0 0" />
    <parent link="right_hand_yaw_link" />
    <child link="right_hand_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.61087" upper="0.61087" effort="17.325" velocity="9.1627" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_hand_roll_link">
    <inertial>
      <origin xyz="0.0087325 2.8386E-05 -0.015719" rpy="0 0 0" />
      <mass value="0.20259" />
      <inertia ixx="0.0001134" ixy="1.8583E-08" ixz="-2.4468E-05" iyy="0.00019338" iyz="6.0314E-08" izz="0.0001471" />
    </inertial>
    <visual>
      <origin xyz="-0.0015 3.80445e-06 -0.012" rpy="0 0 0" />
      <geometry>
        <box size="0.0830602 0.0560076 0.08" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_wrist_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="right_hand_pitch_link" />
    <child link="right_hand_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.95993" upper="0.95993" effort="17.325" velocity="9.1627" />
    <dynamics armature="0.111" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_end_effector_link">
  </link>
  <joint name="right_end_effector_joint" type="fixed">
    <origin xyz="0 0 -0.045" rpy="0 0 0" />
    <parent link="right_hand_roll_link" />
    <child link="right_end_effector_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="left_thigh_pitch_link">
    <inertial>
      <origin xyz="-0.035065 0.036467 0.0020083" rpy="0 0 0" />
      <mass value="2.61" />
      <inertia ixx="0.0075932" ixy="0.0031974" ixz="-8.035E-05" iyy="0.0085937" iyz="-9.448E-05" izz="0.011716" />
    </inertial>
    <visual>
      <origin xyz="-0.0325317 0.0705 1.02445e-07" rpy="0 0 0" />
      <geometry>
        <box size="0.199322 0.1188 0.114" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_hip_pitch_joint" type="revolute">
    <origin xyz="0 0.076867 -0.12355" rpy="-0.5236 0 0" />
    <parent link="base_link" />
    <child link="left_thigh_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.618" upper="2.618" effort="366.05" velocity="6.4997" />
    <dynamics armature="0.592" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_thigh_roll_link">
    <inertial>
      <origin xyz="0.027776 -0.00010848 -0.0074687" rpy="0 0 0" />
      <mass value="1.3487" />
      <inertia ixx="0.001181" ixy="-5.3E-06" ixz="0.00034163" iyy="0.0026369" iyz="-3.01E-06" izz="0.0027651" />
    </inertial>
    <visual>
      <origin xyz="0.0348542 0 -0.00669068" rpy="0 0 0" />
      <geometry>
        <box size="0.152308 0.099 0.0896201" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_hip_roll_joint" type="revolute">
    <origin xyz="-0.062 0.0729 0" rpy="0.5236 0 0" />
    <parent link="left_thigh_pitch_link" />
    <child link="left_thigh_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.59341" upper="1.5708" effort="95.472" velocity="12.362" />
    <dynamics armature="0.121" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_thigh_yaw_link">
    <inertial>
      <origin xyz="0.0010147 -0.012758 -0.14387" rpy="0 0 0" />
      <mass value="5.1152" />
      <inertia ixx="0.042296" ixy="-8.538E-05" ixz="0.00038855" iyy="0.043183" iyz="0.00098874" izz="0.0099198" />
    </inertial>
    <visual>
      <origin xyz="0.00248233 -0.0102849 -0.204925" rpy="0 0 0" />
      <geometry>
        <box size="0.153739 0.138579 0.368259" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06" length="0.26" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hip_yaw_joint" type="revolute">
    <origin xyz="0.062 0 -0.03495" rpy="0 0 0" />
    <parent link="left_thigh_roll_link" />
    <child link="left_thigh_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.69813" upper="1.5708" effort="54.33" velocity="14.745" />
    <dynamics armature="0.165" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_shank_pitch_link">
    <inertial>
      <origin xyz="0.0045396 0.0037923 -0.17984" rpy="0 0 0" />
      <mass value="3.7232" />
      <inertia ixx="0.036992" ixy="6.79E-05" ixz="-0.00012767" iyy="0.037957" iyz="0.00044476" izz="0.003922" />
    </inertial>
    <visual>
      <origin xyz="0.00961252 0.0138047 -0.187821" rpy="0 0 0" />
      <geometry>
        <box size="0.11701 0.118668 0.465832" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.165" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.05" length="0.18" />
      </geometry>
    </collision>
  </link>
  <joint name="left_knee_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.34305" rpy="0 0 0" />
    <parent link="left_thigh_yaw_link" />
    <child link="left_shank_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.087266" upper="2.3562" effort="366.05" velocity="6.4997" />
    <dynamics armature="0.592" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_foot_pitch_link">
    <inertial>
      <origin xyz="0.028326 1.186E-05 0.0010629" rpy="0 0 0" />
      <mass value="0.18479" />
      <inertia ixx="1.263E-05" ixy="-9E-08" ixz="5.55E-06" iyy="0.0002444" iyz="-1.8E-07" izz="0.00024533" />
    </inertial>
    <visual>
      <origin xyz="0.02785 0 0.00587574" rpy="0 0 0" />
      <geometry>
        <box size="0.1403 0.039 0.0312485" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_ankle_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.406" rpy="0 0 0" />
    <parent link="left_shank_pitch_link" />
    <child link="left_foot_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.7854" upper="0.7854" effort="54.33" velocity="14.745" />
    <dynamics armature="0.165" friction="0.01" damping="0.01" />
  </joint>
  <link name="left_foot_roll_link">
    <inertial>
      <origin xyz="0.027263 0.0064312 -0.032367" rpy="0 0 0" />
      <mass value="1.1125" />
      <inertia ixx="0.0010746" ixy="0.00020984" ixz="0.00016736" iyy="0.0052051" iyz="-0.00019853" izz="0.0056239" />
    </inertial>
    <visual>
      <origin xyz="0.0375679 0.00521359 -0.0213245" rpy="0 0 0" />
      <geometry>
        <box size="0.274293 0.107586 0.0766491" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.06 -0.025 -0.033" rpy="0 1.57 0" />
      <geometry>
        <cylinder radius="0.025" length="0.28" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.06 0.025 -0.033" rpy="0 1.57 0" />
      <geometry>
        <cylinder radius="0.025" length="0.28" />
      </geometry>
    </collision>
  </link>
  <joint name="left_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="left_foot_pitch_link" />
    <child link="left_foot_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.38397" upper="0.38397" effort="29.835" velocity="16.755" />
    <dynamics armature="0.031" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_thigh_pitch_link">
    <inertial>
      <origin xyz="-0.035065 -0.036467 0.0020083" rpy="0 0 0" />
      <mass value="2.61" />
      <inertia ixx="0.0075932" ixy="-0.0031974" ixz="-8.035E-05" iyy="0.0085937" iyz="9.448E-05" izz="0.011716" />
    </inertial>
    <visual>
      <origin xyz="-0.0325317 -0.0705 -1.02445e-07" rpy="0 0 0" />
      <geometry>
        <box size="0.199322 0.1188 0.114" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_hip_pitch_joint" type="revolute">
    <origin xyz="0 -0.076867 -0.12355" rpy="0.5236 0 0" />
    <parent link="base_link" />
    <child link="right_thigh_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-2.618" upper="2.618" effort="366.05" velocity="6.4997" />
    <dynamics armature="0.592" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_thigh_roll_link">
    <inertial>
      <origin xyz="0.027776 0.00010848 -0.0074687" rpy="0 0 0" />
      <mass value="1.3487" />
      <inertia ixx="0.001181" ixy="5.3E-06" ixz="0.00034163" iyy="0.0026369" iyz="3.01E-06" izz="0.0027651" />
    </inertial>
    <visual>
      <origin xyz="0.0343542 0 -0.00665153" rpy="0 0 0" />
      <geometry>
        <box size="0.153308 0.099 0.0896974" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_hip_roll_joint" type="revolute">
    <origin xyz="-0.062 -0.0729 0" rpy="-0.5236 0 0" />
    <parent link="right_thigh_pitch_link" />
    <child link="right_thigh_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-1.5708" upper="0.59341" effort="95.472" velocity="12.362" />
    <dynamics armature="0.121" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_thigh_yaw_link">
    <inertial>
      <origin xyz="0.0010147 0.012758 -0.14387" rpy="0 0 0" />
      <mass value="5.1152" />
      <inertia ixx="0.042296" ixy="8.538E-05" ixz="0.00038855" iyy="0.043183" iyz="-0.00098874" izz="0.0099198" />
    </inertial>
    <visual>
      <origin xyz="0.00248233 0.0102849 -0.204928" rpy="0 0 0" />
      <geometry>
        <box size="0.153739 0.138579 0.368268" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.06" length="0.26" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hip_yaw_joint" type="revolute">
    <origin xyz="0.062 0 -0.03495" rpy="0 0 0" />
    <parent link="right_thigh_roll_link" />
    <child link="right_thigh_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.5708" upper="0.69813" effort="54.33" velocity="14.745" />
    <dynamics armature="0.165" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_shank_pitch_link">
    <inertial>
      <origin xyz="0.0045396 -0.0037923 -0.17984" rpy="0 0 0" />
      <mass value="3.7232" />
      <inertia ixx="0.036992" ixy="-6.79E-05" ixz="-0.00012767" iyy="0.037957" iyz="-0.00044476" izz="0.003922" />
    </inertial>
    <visual>
      <origin xyz="0.00961252 -0.0138244 -0.187872" rpy="0 0 0" />
      <geometry>
        <box size="0.11701 0.118707 0.465847" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.165" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.05" length="0.18" />
      </geometry>
    </collision>
  </link>
  <joint name="right_knee_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.34305" rpy="0 0 0" />
    <parent link="right_thigh_yaw_link" />
    <child link="right_shank_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.087266" upper="2.3562" effort="366.05" velocity="6.4997" />
    <dynamics armature="0.592" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_foot_pitch_link">
    <inertial>
      <origin xyz="0.028326 -1.186E-05 0.0010629" rpy="0 0 0" />
      <mass value="0.18479" />
      <inertia ixx="1.263E-05" ixy="9E-08" ixz="5.55E-06" iyy="0.0002444" iyz="1.8E-07" izz="0.00024533" />
    </inertial>
    <visual>
      <origin xyz="0.02785 0 0.00592632" rpy="0 0 0" />
      <geometry>
        <box size="0.1403 0.039 0.0311474" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_ankle_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.406" rpy="0 0 0" />
    <parent link="right_shank_pitch_link" />
    <child link="right_foot_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.7854" upper="0.7854" effort="54.33" velocity="14.745" />
    <dynamics armature="0.165" friction="0.01" damping="0.01" />
  </joint>
  <link name="right_foot_roll_link">
    <inertial>
      <origin xyz="0.027263 -0.0064312 -0.032367" rpy="0 0 0" />
      <mass value="1.1125" />
      <inertia ixx="0.0010746" ixy="-0.00020984" ixz="0.00016736" iyy="0.0052051" iyz="0.00019853" izz="0.0056239" />
    </inertial>
    <visual>
      <origin xyz="0.0375679 -0.00520198 -0.02132" rpy="0 0 0" />
      <geometry>
        <box size="0.274293 0.107596 0.0766399" />
      </geometry>
      <material name="">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.06 -0.025 -0.033" rpy="0 1.57 0" />
      <geometry>
        <cylinder radius="0.025" length="0.28" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.06 0.025 -0.033" rpy="0 1.57 0" />
      <geometry>
        <cylinder radius="0.025" length="0.28" />
      </geometry>
    </collision>
  </link>
  <joint name="right_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="right_foot_pitch_link" />
    <child link="right_foot_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.38397" upper="0.38397" effort="29.835" velocity="16.755" />
    <dynamics armature="0.031" friction="0.01" damping="0.01" />
  </joint>
  <link name="imu_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="imu_joint" type="fixed">
    <origin xyz="-0.059 0 -0.068" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="imu_link" />
    <axis xyz="0 0 0" />
  </joint>
</robot>
