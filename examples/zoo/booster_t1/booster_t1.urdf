<?xml version="1.0"?>
<!-- booster_t1: https://github.com/BoosterRobotics/booster_gym @ da396a06d6eed99e2de72d7749c48ee8748950f9, resources/T1/T1_serial.urdf;
     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->
<robot name="T1">
  <link name="Trunk">
    <inertial>
      <origin xyz="0.0551365401093076 -1.42058017623659E-06 0.105062332707657" rpy="0 0 0" />
      <mass value="11.7" />
      <inertia ixx="0.0915287235057927" ixy="-4.25369739206781E-07" ixz="0.000646360369011163" iyy="0.076778716903413" iyz="5.82340020271393E-07" izz="0.0556171053368987" />
    </inertial>
    <visual>
      <origin xyz="0.0621375 -9.20892e-06 0.113748" rpy="0 0 0" />
      <geometry>
        <box size="0.1819 0.243066 0.330495" />
      </geometry>
      <material name="">
        <color rgba="0.76 0.76 0.76 0.2" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.06 0 0.12" rpy="0 0 0" />
      <geometry>
        <box size="0.15 0.2 0.3" />
      </geometry>
    </collision>
  </link>
  <link name="H1">
    <inertial>
      <origin xyz="-0.000508 -0.001403 0.057432" rpy="0 0 0" />
      <mass value="0.443910" />
      <inertia ixx="0.000224" ixy="0.000003" ixz="0.000001" iyy="0.000241" iyz="-0.000002" izz="0.000150" />
    </inertial>
    <visual>
      <origin xyz="-0.00329685 -0.0005 0.0460492" rpy="0 0 0" />
      <geometry>
        <box size="0.067093 0.062 0.0920984" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
  </link>
  <joint name="AAHead_yaw" type="revolute">
    <origin xyz="0.0625 0 0.243" rpy="0 0 0" />
    <parent link="Trunk" />
    <child link="H1" />
    <axis xyz="0 0 1" />
    <limit lower="-1.57" upper="1.57" effort="7" velocity="12.56" />
  </joint>
  <link name="H2">
    <inertial>
      <origin xyz="0.007802 0.001262 0.098631" rpy="0 0 0" />
      <mass value="0.631019" />
      <inertia ixx="0.002025" ixy="-0.000025" ixz="0.000046" iyy="0.001920" iyz="0.000036" izz="0.001739" />
    </inertial>
    <visual>
      <origin xyz="0.0115429 -0.000500001 0.0789993" rpy="0 0 0" />
      <geometry>
        <box size="0.140112 0.141511 0.218499" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.01 0 0.11" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.08" />
      </geometry>
    </collision>
  </link>
  <joint name="Head_pitch" type="revolute">
    <origin xyz="0 0 0.06185" rpy="0 0 0" />
    <parent link="H1" />
    <child link="H2" />
    <axis xyz="0 1 0" />
    <limit lower="-0.35" upper="1.22" effort="7" velocity="12.56" />
  </joint>
  <link name="AL1">
    <inertial>
      <origin xyz="-0.000677 0.044974 0.000000" rpy="0 0 0" />
      <mass value="0.53" />
      <inertia ixx="0.001293" ixy="-0.000017" ixz="0.000000" iyy="0.000293" iyz="0.000000" izz="0.001367" />
    </inertial>
    <visual>
      <origin xyz="-0.00225 0.03875 9.31323e-10" rpy="0 0 0" />
      <geometry>
        <box size="0.0695 0.0775 0.061" />
      </geometry>
      <material name="">
        <color rgba="0.76 0.76 0.76 0.2" />
      </material>
    </visual>
  </link>
  <joint name="Left_Shoulder_Pitch" type="revolute">
    <origin xyz="0.0575 0.1063 0.219" rpy="0 0.00088113 0" />
    <parent link="Trunk" />
    <child link="AL1" />
    <axis xyz="0 1 0" />
    <limit lower="-3.31" upper="1.22" effort="18" velocity="18.84" />
  </joint>
  <link name="AL2">
    <inertial>
      <origin xyz="0.003862 0.037976 0.000000" rpy="0 0 0" />
      <mass value="0.160" />
      <inertia ixx="0.000345" ixy="0.000008" ixz="0.000000" iyy="0.000177" iyz="0.000000" izz="0.000401" />
    </inertial>
    <visual>
      <origin xyz="0.000249999 0.0175001 -3.72529e-09" rpy="0 0 0" />
      <geometry>
        <box size="0.073 0.0770003 0.0688724" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
  </link>
  <joint name="Left_Shoulder_Roll" type="revolute">
    <origin xyz="0 0.047 0" rpy="0 0 0" />
    <parent link="AL1" />
    <child link="AL2" />
    <axis xyz="1 0 0" />
    <limit lower="-1.74" upper="1.57" effort="18" velocity="18.84" />
  </joint>
  <link name="AL3">
    <inertial>
      <origin xyz="0.000000 0.085353 -0.000099" rpy="0 0 0" />
      <mass value="1.02" />
      <inertia ixx="0.012869" ixy="0.000000" ixz="0.000000" iyy="0.000621" iyz="-0.000024" izz="0.012798" />
    </inertial>
    <visual>
      <origin xyz="0 0.0823 -0.0015" rpy="0 0 0" />
      <geometry>
        <box size="0.0679956 0.1906 0.071" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.05 0" rpy="1.5708 0 0" />
      <geometry>
        <cylinder radius="0.03" length="0.15" />
      </geometry>
    </collision>
  </link>
  <joint name="Left_Elbow_Pitch" type="revolute">
    <origin xyz="0.00025 0.0605 0" rpy="0 0 0" />
    <parent link="AL2" />
    <child link="AL3" />
    <axis xyz="0 1 0" />
    <limit lower="-2.27" upper="2.27" effort="18" velocity="18.84" />
  </joint>
  <link name="left_hand_link">
    <inertial>
      <origin xyz="-0.000108 0.109573 0.000591" rpy="0 0 0" />
      <mass value="0.327214390850251" />
      <inertia ixx="0.008159" ixy="-0.000003" ixz="0.000000" iyy="0.000215" iyz="0.000017" izz="0.008131" />
    </inertial>
    <visual>
      <origin xyz="6.51926e-09 0.10898 0.000250001" rpy="0 0 0" />
      <geometry>
        <box size="0.0599872 0.27496 0.073" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.13 0" rpy="1.5708 0 0" />
      <geometry>
        <cylinder radius="0.03" length="0.175" />
      </geometry>
    </collision>
  </link>
  <joint name="Left_Elbow_Yaw" type="revolute">
    <origin xyz="0 0.1471 0" rpy="0 0 0" />
    <parent link="AL3" />
    <child link="left_hand_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.44" upper="0" effort="18" velocity="18.84" />
  </joint>
  <link name="AR1">
    <inertial>
      <origin xyz="-0.000677 -0.044974 0.000000" rpy="0 0 0" />
      <mass value="0.53" />
      <inertia ixx="0.001293" ixy="-0.000017" ixz="0.000000" iyy="0.000293" iyz="0.000000" izz="0.001367" />
    </inertial>
    <visual>
      <origin xyz="-0.00225 -0.03875 9.31323e-10" rpy="0 0 0" />
      <geometry>
        <box size="0.0695 0.0775 0.061" />
      </geometry>
      <material name="">
        <color rgba="0.76 0.76 0.76 0.2" />
      </material>
    </visual>
  </link>
  <joint name="Right_Shoulder_Pitch" type="revolute">
    <origin xyz="0.0575 -0.1063 0.219" rpy="0 0.00088113 0" />
    <parent link="Trunk" />
    <child link="AR1" />
    <axis xyz="0 1 0" />
    <limit lower="-3.31" upper="1.22" effort="18" velocity="18.84" />
  </joint>
  <link name="AR2">
    <inertial>
      <origin xyz="0.003862 -0.037976 0.000000" rpy="0 0 0" />
      <mass value="0.160" />
      <inertia ixx="0.000345" ixy="-0.000008" ixz="0.000000" iyy="0.000177" iyz="0.000000" izz="0.000401" />
    </inertial>
    <visual>
      <origin xyz="0.000249999 -0.0175001 3.72529e-09" rpy="0 0 0" />
      <geometry>
        <box size="0.073 0.0770003 0.0688724" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
  </link>
  <joint name="Right_Shoulder_Roll" type="revolute">
    <origin xyz="0 -0.047 0" rpy="0 0 0" />
    <parent link="AR1" />
    <child link="AR2" />
    <axis xyz="1 0 0" />
    <limit lower="-1.57" upper="1.74" effort="18" velocity="18.84" />
  </joint>
  <link name="AR3">
    <inertial>
      <origin xyz="0.000000 -0.085353 -0.000099" rpy="0 0 0" />
      <mass value="1.02" />
      <inertia ixx="0.012869" ixy="0.000000" ixz="0.000000" iyy="0.000621" iyz="0.000024" izz="0.012798" />
    </inertial>
    <visual>
      <origin xyz="0 -0.0823 -0.0015" rpy="0 0 0" />
      <geometry>
        <box size="0.0679956 0.1906 0.071" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.05 0" rpy="1.5708 0 0" />
      <geometry>
        <cylinder radius="0.03" length="0.15" />
      </geometry>
    </collision>
  </link>
  <joint name="Right_Elbow_Pitch" type="revolute">
    <origin xyz="0.00025 -0.0605 0" rpy="0 0 0" />
    <parent link="AR2" />
    <child link="AR3" />
    <axis xyz="0 1 0" />
    <limit lower="-2.27" upper="2.27" effort="18" velocity="18.84" />
  </joint>
  <link name="right_hand_link">
    <inertial>
      <origin xyz="-0.000108 -0.109573 0.000591" rpy="0 0 0" />
      <mass value="0.327214390850251" />
      <inertia ixx="0.008159" ixy="0.000003" ixz="0.000000" iyy="0.000215" iyz="-0.000017" izz="0.008131" />
    </inertial>
    <visual>
      <origin xyz="6.51926e-09 -0.10898 0.000250001" rpy="0 0 0" />
      <geometry>
        <box size="0.0599872 0.27496 0.073" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.13 0" rpy="1.5708 0 0" />
      <geometry>
        <cylinder radius="0.03" length="0.175" />
      </geometry>
    </collision>
  </link>
  <joint name="Right_Elbow_Yaw" type="revolute">
    <origin xyz="0 -0.1471 0" rpy="0 0 0" />
    <parent link="AR3" />
    <child link="right_hand_link" />
    <axis xyz="0 0 1" />
    <limit lower="0" upper="2.44" effort="18" velocity="18.84" />
  </joint>
  <link name="Waist">
    <inertial>
      <origin xyz="0.002284 0.000003 0.007301" rpy="0 0 0" />
      <mass value="2.581" />
      <inertia ixx="0.005289" ixy="0.000000" ixz="0.000207" iyy="0.005299" iyz="0.000001" izz="0.004821" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.00359062" rpy="0 0 0" />
      <geometry>
        <box size="0.118 0.106 0.124819" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
  </link>
  <joint name="Waist" type="revolute">
    <origin xyz="0.0625 0 -0.1155" rpy="0 0 0" />
    <parent link="Trunk" />
    <child link="Waist" />
    <axis xyz="0 0 1" />
    <limit lower="-1.57" upper="1.57" effort="30" velocity="10.88" />
  </joint>
  <link name="Hip_Pitch_Left">
    <inertial>
      <origin xyz="0.000534 -0.007296 -0.018083" rpy="0 0 0" />
      <mass value="1.021" />
      <inertia ixx="0.001805" ixy="0.000006" ixz="-0.000015" iyy="0.001421" iyz="0.000080" izz="0.001292" />
    </inertial>
    <visual>
      <origin xyz="-0.0015 -0.00575 -0.0150406" rpy="0 0 0" />
      <geometry>
        <box size="0.073 0.0995 0.0977086" />
      </geometry>
      <material name="">
        <color rgba="0.76 0.76 0.76 0.2" />
      </material>
    </visual>
  </link>
  <joint name="Left_Hip_Pitch" type="revolute">
    <origin xyz="0 0.106 0" rpy="0 0 0" />
    <parent link="Waist" />
    <child link="Hip_Pitch_Left" />
    <axis xyz="0 1 0" />
    <limit lower="-1.8" upper="1.57" effort="45" velocity="12.5" />
  </joint>
  <link name="Hip_Roll_Left">
    <inertial>
      <origin xyz="0.001101 0.000024 -0.053750" rpy="0 0 0" />
      <mass value="0.385" />
      <inertia ixx="0.001517" ixy="0.000000" ixz="0.000017" iyy="0.001743" iyz="0.000000" izz="0.000515" />
    </inertial>
    <visual>
      <origin xyz="-0.00249774 0 -0.0276769" rpy="0 0 0" />
      <geometry>
        <box size="0.100495 0.0953958 0.106354" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
  </link>
  <joint name="Left_Hip_Roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0" />
    <parent link="Hip_Pitch_Left" />
    <child link="Hip_Roll_Left" />
    <axis xyz="1 0 0" />
    <limit lower="-0.2" upper="1.57" effort="30" velocity="10.9" />
  </joint>
  <link name="Hip_Yaw_Left">
    <inertial>
      <origin xyz="-0.007233 0.000206 -0.089184" rpy="0 0 0" />
      <mass value="2.166" />
      <inertia ixx="0.025108" ixy="-0.000007" ixz="0.002094" iyy="0.025733" iyz="-0.000050" izz="0.002787" />
    </inertial>
    <visual>
      <origin xyz="-0.0117304 1.86265e-09 -0.0919987" rpy="0 0 0" />
      <geometry>
        <box size="0.112461 0.089 0.191997" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.05" length="0.16" />
      </geometry>
    </collision>
  </link>
  <joint name="Left_Hip_Yaw" type="revolute">
    <origin xyz="0 0 -0.081854" rpy="0 0 0" />
    <parent link="Hip_Roll_Left" />
    <child link="Hip_Yaw_Left" />
    <axis xyz="0 0 1" />
    <limit lower="-1" upper="1" effort="30" velocity="10.9" />
  </joint>
  <link name="Shank_Left">
    <inertial>
      <origin xyz="-0.006012 0.000259 -0.124318" rpy="0 0 0" />
      <mass value="1.73" />
      <inertia ixx="0.034618" ixy="0.000011" ixz="0.001561" iyy="0.034539" iyz="0.000197" izz="0.001934" />
    </inertial>
    <visual>
      <origin xyz="0.000383696 1.86265e-09 -0.129962" rpy="0 0 0" />
      <geometry>
        <box size="0.0987692 0.086 0.323925" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.05" length="0.15" />
      </geometry>
    </collision>
  </link>
  <joint name="Left_Knee_Pitch" type="revolute">
    <origin xyz="-0.014 0 -0.134" rpy="0 0 0" />
    <parent link="Hip_Yaw_Left" />
    <child link="Shank_Left" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.34" effort="60" velocity="11.7" />
  </joint>
  <link name="Ankle_Cross_Left">
    <inertial>
      <origin xyz="-0.003722 0.000000 -0.007981" rpy="0 0 0" />
      <mass value="0.073" />
      <inertia ixx="0.000012" ixy="0.000000" ixz="0.000003" iyy="0.000029" iyz="0.000000" izz="0.000025" />
    </inertial>
    <visual>
      <origin xyz="-0.0055 0.000250001 -0.00601258" rpy="0 0 0" />
      <geometry>
        <box size="0.073 0.041 0.0299748" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
  </link>
  <joint name="Left_Ankle_Pitch" type="revolute">
    <origin xyz="0 0 -0.28" rpy="0 0 0" />
    <parent link="Shank_Left" />
    <child link="Ankle_Cross_Left" />
    <axis xyz="0 1 0" />
    <limit lower="-0.87" upper="0.35" effort="20" velocity="18.8" />
  </joint>
  <link name="left_foot_link">
    <inertial>
      <origin xyz="-0.000249 0.000000 -0.009140" rpy="0 0 0" />
      <mass value="0.685" />
      <inertia ixx="0.002214" ixy="0" ixz="-0.000114" iyy="0.002385" iyz="0" izz="0.002671" />
    </inertial>
    <visual>
      <origin xyz="0.0103839 2.23517e-08 0.0041" rpy="0 0 0" />
      <geometry>
        <box size="0.224868 0.100248 0.0702" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.015" rpy="0 0 0" />
      <geometry>
        <box size="0.223 0.1 0.03" />
      </geometry>
    </collision>
  </link>
  <joint name="Left_Ankle_Roll" type="revolute">
    <origin xyz="0 0.00025 -0.012" rpy="0 0 0" />
    <parent link="Ankle_Cross_Left" />
    <child link="left_foot_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.44" upper="0.44" effort="15" velocity="12.4" />
  </joint>
  <link name="Hip_Pitch_Right">
    <inertial>
      <origin xyz="0.000534 0.007514 -0.018082" rpy="0 0 0" />
      <mass value="1.021" />
      <inertia ixx="0.001805" ixy="-0.000008" ixz="-0.000015" iyy="0.001421" iyz="-0.000085" izz="0.001292" />
    </inertial>
    <visual>
      <origin xyz="-0.0015 0.00575 -0.0150406" rpy="0 0 0" />
      <geometry>
        <box size="0.073 0.0995 0.0977086" />
      </geometry>
      <material name="">
        <color rgba="0.76 0.76 0.76 0.2" />
      </material>
    </visual>
  </link>
  <joint name="Right_Hip_Pitch" type="revolute">
    <origin xyz="0 -0.106 0" rpy="0 0 0" />
    <parent link="Waist" />
    <child link="Hip_Pitch_Right" />
    <axis xyz="0 1 0" />
    <limit lower="-1.8" upper="1.57" effort="45" velocity="12.5" />
  </joint>
  <link name="Hip_Roll_Right">
    <inertial>
      <origin xyz="0.001099 0.000024 -0.053748" rpy="0 0 0" />
      <mass value="0.385" />
      <inertia ixx="0.001517" ixy="0.000000" ixz="0.000017" iyy="0.001743" iyz="0.000000" izz="0.000515" />
    </inertial>
    <visual>
      <origin xyz="-0.00249774 0 -0.0276769" rpy="0 0 0" />
      <geometry>
        <box size="0.100495 0.0953958 0.106354" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
  </link>
  <joint name="Right_Hip_Roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0" />
    <parent link="Hip_Pitch_Right" />
    <child link="Hip_Roll_Right" />
    <axis xyz="1 0 0" />
    <limit lower="-1.57" upper="0.2" effort="30" velocity="10.9" />
  </joint>
  <link name="Hip_Yaw_Right">
    <inertial>
      <origin xyz="-0.007191 -0.000149 -0.089220" rpy="0 0 0" />
      <mass value="2.17" />
      <inertia ixx="0.025137" ixy="0.000006" ixz="0.002086" iyy="0.025762" iyz="0.000044" izz="0.002787" />
    </inertial>
    <visual>
      <origin xyz="-0.0117304 -1.86265e-09 -0.0919987" rpy="0 0 0" />
      <geometry>
        <box size="0.112461 0.089 0.191997" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.05" length="0.16" />
      </geometry>
    </collision>
  </link>
  <joint name="Right_Hip_Yaw" type="revolute">
    <origin xyz="0 0 -0.081854" rpy="0 0 0" />
    <parent link="Hip_Roll_Right" />
    <child link="Hip_Yaw_Right" />
    <axis xyz="0 0 1" />
    <limit lower="-1" upper="1" effort="30" velocity="10.9" />
  </joint>
  <link name="Shank_Right">
    <inertial>
      <origin xyz="-0.005741 -0.000541 -0.122602" rpy="0 0 0" />
      <mass value="1.79" />
      <inertia ixx="0.035098" ixy="-0.000009" ixz="0.001554" iyy="0.034958" iyz="-0.000086" izz="0.002039" />
    </inertial>
    <visual>
      <origin xyz="0.000383692 -1.86265e-09 -0.129962" rpy="0 0 0" />
      <geometry>
        <box size="0.0987692 0.086 0.323925" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.05" length="0.15" />
      </geometry>
    </collision>
  </link>
  <joint name="Right_Knee_Pitch" type="revolute">
    <origin xyz="-0.014 0 -0.134" rpy="0 0 0" />
    <parent link="Hip_Yaw_Right" />
    <child link="Shank_Right" />
    <axis xyz="0 1 0" />
    <limit lower="0" upper="2.34" effort="60" velocity="11.7" />
  </joint>
  <link name="Ankle_Cross_Right">
    <inertial>
      <origin xyz="-0.003722 0.000000 -0.007981" rpy="0 0 0" />
      <mass value="0.073" />
      <inertia ixx="0.000012" ixy="0.000000" ixz="0.000003" iyy="0.000029" iyz="0.000000" izz="0.000025" />
    </inertial>
    <visual>
      <origin xyz="-0.0055 -0.000250001 -0.00601258" rpy="0 0 0" />
      <geometry>
        <box size="0.073 0.041 0.0299748" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
  </link>
  <joint name="Right_Ankle_Pitch" type="revolute">
    <origin xyz="0 0 -0.28" rpy="0 0 0" />
    <parent link="Shank_Right" />
    <child link="Ankle_Cross_Right" />
    <axis xyz="0 1 0" />
    <limit lower="-0.87" upper="0.35" effort="20" velocity="18.8" />
  </joint>
  <link name="right_foot_link">
    <inertial>
      <origin xyz="-0.000248 0.000000 -0.009140" rpy="0 0 0" />
      <mass value="0.685" />
      <inertia ixx="0.002214" ixy="0" ixz="-0.000114" iyy="0.002385" iyz="0" izz="0.002671" />
    </inertial>
    <visual>
      <origin xyz="0.0103839 2.23517e-08 0.0041" rpy="0 0 0" />
      <geometry>
        <box size="0.224868 0.100248 0.0702" />
      </geometry>
      <material name="">
        <color rgba="0.4 0.4 0.4 0.3" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.01 0 -0.015" rpy="0 0 0" />
      <geometry>
        <box size="0.223 0.1 0.03" />
      </geometry>
    </collision>
  </link>
  <joint name="Right_Ankle_Roll" type="revolute">
    <origin xyz="0 -0.00025 -0.012" rpy="0 0 0" />
    <parent link="Ankle_Cross_Right" />
    <child link="right_foot_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.44" upper="0.44" effort="15" velocity="12.4" />
  </joint>
</robot>
