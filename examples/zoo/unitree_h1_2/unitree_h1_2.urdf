<?xml version="1.0"?>
<!-- unitree_h1_2: https://github.com/unitreerobotics/unitree_ros @ d6f13aad60320ce1d60a07b82a76b5a553f2a0a9, robots/h1_2_description/h1_2_handless.urdf;
     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->
<robot name="h1_2">
  <mujoco>
    <compiler meshdir="meshes" discardvisual="false" />
  </mujoco>
  <link name="pelvis">
    <inertial>
      <origin xyz="-0.0004 3.7E-05 -0.046864" rpy="0 0 0" />
      <mass value="5.983" />
      <inertia ixx="49168.411E-06" ixy="-19.869E-06" ixz="-48.460E-06" iyy="9025.844E-06" iyz="3.431E-06" izz="53155.891E-06" />
    </inertial>
    <visual>
      <origin xyz="-9.81614e-06 0 -0.038525" rpy="0 0 0" />
      <geometry>
        <box size="0.13798 0.306806 0.09245" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-9.81614e-06 0 -0.038525" rpy="0 0 0" />
      <geometry>
        <box size="0.13798 0.306806 0.09245" />
      </geometry>
    </collision>
  </link>
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0 -0.026197 0.006647" rpy="0 0 0" />
      <mass value="2.829" />
      <inertia ixx="4553.605E-06" ixy="0.005E-06" ixz="0.817E-06" iyy="5688.730E-06" iyz="-345.157E-06" izz="3548.907E-06" />
    </inertial>
    <visual>
      <origin xyz="0 -0.0079 0.00775" rpy="0 0 0" />
      <geometry>
        <box size="0.129347 0.1218 0.1445" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_hip_yaw_joint" type="revolute">
    <origin xyz="0 0.0875 -0.1632" rpy="0 0 0" />
    <parent link="pelvis" />
    <child link="left_hip_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.43" upper="0.43" effort="200" velocity="23" />
  </joint>
  <link name="left_hip_pitch_link">
    <inertial>
      <origin xyz="-0.00781 -0.004724 -0.000063" rpy="0 0 0" />
      <mass value="2.920" />
      <inertia ixx="5594.7E-06" ixy="143.308E-06" ixz="-11.847E-06" iyy="3862.581E-06" iyz="-9.607E-06" izz="4450.563E-06" />
    </inertial>
    <visual>
      <origin xyz="-0.002125 -0.00325 0" rpy="0 0 0" />
      <geometry>
        <box size="0.11025 0.1355 0.129327" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.002125 -0.00325 0" rpy="0 0 0" />
      <geometry>
        <box size="0.11025 0.1355 0.129327" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hip_pitch_joint" type="revolute">
    <origin xyz="0 0.0755 0" rpy="0 0 0" />
    <parent link="left_hip_yaw_link" />
    <child link="left_hip_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-3.14" upper="2.5" effort="200" velocity="23" />
  </joint>
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0.004171 -0.008576 -0.194509" rpy="0 0 0" />
      <mass value="4.962" />
      <inertia ixx="46305.869E-06" ixy="-322.626E-06" ixz="-1199.703E-06" iyy="47955.402E-06" iyz="288.147E-06" izz="8914.518E-06" />
    </inertial>
    <visual>
      <origin xyz="0.000380334 -0.00331969 -0.200963" rpy="0 0 0" />
      <geometry>
        <box size="0.133717 0.114312 0.501893" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.000380334 -0.00331969 -0.200963" rpy="0 0 0" />
      <geometry>
        <box size="0.133717 0.114312 0.501893" />
      </geometry>
    </collision>
  </link>
  <joint name="left_hip_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="left_hip_pitch_link" />
    <child link="left_hip_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.43" upper="3.14" effort="200" velocity="23" />
  </joint>
  <link name="left_knee_link">
    <inertial>
      <origin xyz="0.000179 0.000121 -0.168936" rpy="0 0 0" />
      <mass value="3.839" />
      <inertia ixx="39002.363e-6" ixy="-72.364e-6" ixz="-794.506e-6" iyy="39042.376e-6" iyz="-18.663e-6" izz="5029.829e-6" />
    </inertial>
    <visual>
      <origin xyz="0.000784665 0 -0.183298" rpy="0 0 0" />
      <geometry>
        <box size="0.0991654 0.0878 0.457203" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.2" />
      </geometry>
    </collision>
  </link>
  <joint name="left_knee_joint" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0" />
    <parent link="left_hip_roll_link" />
    <child link="left_knee_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.12" upper="2.19" effort="300" velocity="14" />
  </joint>
  <link name="left_ankle_pitch_link">
    <inertial>
      <origin xyz="-0.000294 0 -0.010794" rpy="0 0 0" />
      <mass value="0.102" />
      <inertia ixx="0.000023944" ixy="0" ixz="0.000000121" iyy="0.000021837" iyz="0" izz="0.000013414" />
    </inertial>
    <visual>
      <origin xyz="-0.00370622 0 -0.00806379" rpy="0 0 0" />
      <geometry>
        <box size="0.0304054 0.0399924 0.0478724" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_ankle_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0" />
    <parent link="left_knee_link" />
    <child link="left_ankle_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.897334" upper="0.523598" effort="60" velocity="9" />
  </joint>
  <link name="left_ankle_roll_link">
    <inertial>
      <origin xyz="0.029589 0 -0.015973" rpy="0 0 0" />
      <mass value="0.747" />
      <inertia ixx="648.830e-6" ixy="0" ixz="158.380e-6" iyy="3435.339e-6" iyz="0" izz="3583.259e-6" />
    </inertial>
    <visual>
      <origin xyz="0.044 0 -0.00767626" rpy="0 0 0" />
      <geometry>
        <box size="0.26 0.086 0.0746475" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.044 0 -0.00767626" rpy="0 0 0" />
      <geometry>
        <box size="0.26 0.086 0.0746475" />
      </geometry>
    </collision>
  </link>
  <joint name="left_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0" />
    <parent link="left_ankle_pitch_link" />
    <child link="left_ankle_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.261799" upper="0.261799" effort="40" velocity="9" />
  </joint>
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="0 0.026197 0.006647" rpy="0 0 0" />
      <mass value="2.829" />
      <inertia ixx="4553.605E-06" ixy="-0.005E-06" ixz="0.817E-06" iyy="5688.730E-06" iyz="345.157E-06" izz="3548.907E-06" />
    </inertial>
    <visual>
      <origin xyz="0 0.0079 0.00775" rpy="0 0 0" />
      <geometry>
        <box size="0.129347 0.1218 0.1445" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_hip_yaw_joint" type="revolute">
    <origin xyz="0 -0.0875 -0.1632" rpy="0 0 0" />
    <parent link="pelvis" />
    <child link="right_hip_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-0.43" upper="0.43" effort="200" velocity="23" />
  </joint>
  <link name="right_hip_pitch_link">
    <inertial>
      <origin xyz="-0.00781 0.004724 -0.000063" rpy="0 0 0" />
      <mass value="2.920" />
      <inertia ixx="5594.7E-06" ixy="-143.308E-06" ixz="-11.847E-06" iyy="3862.581E-06" iyz="9.607E-06" izz="4450.563E-06" />
    </inertial>
    <visual>
      <origin xyz="-0.002125 0.00325001 0" rpy="0 0 0" />
      <geometry>
        <box size="0.11025 0.1355 0.129327" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.002125 0.00325001 0" rpy="0 0 0" />
      <geometry>
        <box size="0.11025 0.1355 0.129327" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hip_pitch_joint" type="revolute">
    <origin xyz="0 -0.0755 0" rpy="0 0 0" />
    <parent link="right_hip_yaw_link" />
    <child link="right_hip_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-3.14" upper="2.5" effort="200" velocity="23" />
  </joint>
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0.004171 0.008576 -0.194509" rpy="0 0 0" />
      <mass value="4.962" />
      <inertia ixx="46305.869E-06" ixy="322.626E-06" ixz="-1199.703E-06" iyy="47955.402E-06" iyz="-288.147E-06" izz="8914.518E-06" />
    </inertial>
    <visual>
      <origin xyz="0.000380334 0.00325444 -0.200963" rpy="0 0 0" />
      <geometry>
        <box size="0.133717 0.114442 0.501893" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.000380334 0.00325444 -0.200963" rpy="0 0 0" />
      <geometry>
        <box size="0.133717 0.114442 0.501893" />
      </geometry>
    </collision>
  </link>
  <joint name="right_hip_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="right_hip_pitch_link" />
    <child link="right_hip_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-3.14" upper="0.43" effort="200" velocity="23" />
  </joint>
  <link name="right_knee_link">
    <inertial>
      <origin xyz="0.000179 -0.000121 -0.168936" rpy="0 0 0" />
      <mass value="3.839" />
      <inertia ixx="39002.363e-6" ixy="72.364e-6" ixz="-794.506e-6" iyy="39042.376e-6" iyz="18.663e-6" izz="5029.829e-6" />
    </inertial>
    <visual>
      <origin xyz="0.000784665 0 -0.183298" rpy="0 0 0" />
      <geometry>
        <box size="0.0991654 0.0878 0.457203" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.04" length="0.2" />
      </geometry>
    </collision>
  </link>
  <joint name="right_knee_joint" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0" />
    <parent link="right_hip_roll_link" />
    <child link="right_knee_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.12" upper="2.19" effort="300" velocity="14" />
  </joint>
  <link name="right_ankle_pitch_link">
    <inertial>
      <origin xyz="-0.000294 0 -0.010794" rpy="0 0 0" />
      <mass value="0.102" />
      <inertia ixx="0.000023944" ixy="0" ixz="0.000000121" iyy="0.000021837" iyz="0" izz="0.000013414" />
    </inertial>
    <visual>
      <origin xyz="-0.00370622 0 -0.00806379" rpy="0 0 0" />
      <geometry>
        <box size="0.0304054 0.0399924 0.0478724" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_ankle_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0" />
    <parent link="right_knee_link" />
    <child link="right_ankle_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.897334" upper="0.523598" effort="60" velocity="9" />
  </joint>
  <link name="right_ankle_roll_link">
    <inertial>
      <origin xyz="0.029589 0 -0.015973" rpy="0 0 0" />
      <mass value="0.747" />
      <inertia ixx="648.830e-6" ixy="0" ixz="158.380e-6" iyy="3435.339e-6" iyz="0" izz="3583.259e-6" />
    </inertial>
    <visual>
      <origin xyz="0.044 0 -0.00767626" rpy="0 0 0" />
      <geometry>
        <box size="0.26 0.086 0.0746475" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.044 0 -0.00767626" rpy="0 0 0" />
      <geometry>
        <box size="0.26 0.086 0.0746475" />
      </geometry>
    </collision>
  </link>
  <joint name="right_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0" />
    <parent link="right_ankle_pitch_link" />
    <child link="right_ankle_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.261799" upper="0.261799" effort="40" velocity="9" />
  </joint>
  <link name="torso_link">
    <inertial>
      <origin xyz="0.000489 0.002797 0.20484" rpy="0 0 0" />
      <mass value="17.789" />
      <inertia ixx="0.4873" ixy="-0.00053763" ixz="0.0020276" iyy="0.40963" iyz="-0.00074582" izz="0.12785" />
    </inertial>
    <visual>
      <origin xyz="0.0261017 0 0.378923" rpy="0 0 0" />
      <geometry>
        <box size="0.198203 0.31799 0.761846" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0261017 0 0.378923" rpy="0 0 0" />
      <geometry>
        <box size="0.198203 0.31799 0.761846" />
      </geometry>
    </collision>
  </link>
  <joint name="torso_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="pelvis" />
    <child link="torso_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.35" upper="2.35" effort="200" velocity="23" />
  </joint>
  <link name="left_shoulder_pitch_link">
    <inertial>
      <origin xyz="0.003053 0.06042 -0.0059" rpy="0 0 0" />
      <mass value="1.327" />
      <inertia ixx="0.00058661" ixy="-2.0157E-05" ixz="2.985E-06" iyy="0.0003989" iyz="2.238E-05" izz="0.00052936" />
    </inertial>
    <visual>
      <origin xyz="-0.0028 0.0507489 -0.00600182" rpy="0 0 0" />
      <geometry>
        <box size="0.0744 0.1145 0.0919973" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0028 0.0507489 -0.00600182" rpy="0 0 0" />
      <geometry>
        <box size="0.0744 0.1145 0.0919973" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <origin xyz="0 0.14806 0.42333" rpy="0.2618 0 0" />
    <parent link="torso_link" />
    <child link="left_shoulder_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-3.14" upper="1.57" effort="40" velocity="9" />
  </joint>
  <link name="left_shoulder_roll_link">
    <inertial>
      <origin xyz="-0.030932 -1E-06 -0.10609" rpy="0 0 0" />
      <mass value="1.393" />
      <inertia ixx="0.0018408" ixy="3.98E-07" ixz="-0.00048324" iyy="0.001934638" iyz="1.61E-07" izz="0.000617733" />
    </inertial>
    <visual>
      <origin xyz="-0.034 6.14673e-08 -0.0508021" rpy="0 0 0" />
      <geometry>
        <box size="0.092 0.092 0.1896" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.034 6.14673e-08 -0.0508021" rpy="0 0 0" />
      <geometry>
        <box size="0.092 0.092 0.1896" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <origin xyz="0.0342 0.061999 -0.0060011" rpy="-0.2618 0 0" />
    <parent link="left_shoulder_pitch_link" />
    <child link="left_shoulder_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-0.38" upper="3.4" effort="40" velocity="9" />
  </joint>
  <link name="left_shoulder_yaw_link">
    <inertial>
      <origin xyz="0.004583 0.001128 -0.001128" rpy="0 0 0" />
      <mass value="1.505" />
      <inertia ixx="0.004199" ixy="-1.7786E-05" ixz="0.00018372" iyy="0.0043139" iyz="9.278E-05" izz="0.00065755" />
    </inertial>
    <visual>
      <origin xyz="0.00619973 -4.14811e-06 -0.112497" rpy="0 0 0" />
      <geometry>
        <box size="0.0919995 0.0799916 0.23099" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.00619973 -4.14811e-06 -0.112497" rpy="0 0 0" />
      <geometry>
        <box size="0.0919995 0.0799916 0.23099" />
      </geometry>
    </collision>
  </link>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <origin xyz="-0.0342 0 -0.1456" rpy="0 0 0" />
    <parent link="left_shoulder_roll_link" />
    <child link="left_shoulder_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-2.66" upper="3.01" effort="18" velocity="20" />
  </joint>
  <link name="left_elbow_link">
    <inertial>
      <origin xyz="0.077092 -0.028751 -0.009714 " rpy="0 0 0" />
      <mass value="0.691" />
      <inertia ixx="0.000318491" ixy="0.000224554" ixz="6.62076E-05" iyy="0.000861224" iyz="-2.3329E-05" izz="0.000897899" />
    </inertial>
    <visual>
      <origin xyz="0.03995 -0.0293999 -2.11224e-06" rpy="0 0 0" />
      <geometry>
        <box size="0.1675 0.073 0.088" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.03995 -0.0293999 -2.11224e-06" rpy="0 0 0" />
      <geometry>
        <box size="0.1675 0.073 0.088" />
      </geometry>
    </collision>
  </link>
  <joint name="left_elbow_joint" type="revolute">
    <origin xyz="0.006 0.0329 -0.182" rpy="0 0 0" />
    <parent link="left_shoulder_yaw_link" />
    <child link="left_elbow_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.95" upper="3.18" effort="18" velocity="20" />
  </joint>
  <link name="left_wrist_roll_link">
    <inertial>
      <origin xyz="0.035281 -0.002320 0.000337" rpy="0 0 0" />
      <mass value="0.683" />
      <inertia ixx="0.000313275" ixy="0.000016521" ixz="-0.000002501" iyy="0.000310412" iyz="0.000005435" izz="0.000345998" />
    </inertial>
    <visual>
      <origin xyz="0.0499932 -0.000785979 1.86265e-09" rpy="0 0 0" />
      <geometry>
        <box size="0.0999864 0.071572 0.066" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <geometry>
        <box size="0.0999864 0.071572 0.066" />
      </geometry>
      <origin xyz="0.0499932 -0.000785979 1.86265e-09" rpy="0 0 0" />
    </collision>
  </link>
  <joint name="left_wrist_roll_joint" type="revolute">
    <origin xyz="0.121 -0.0329 -0.011" rpy="0 0 0" />
    <parent link="left_elbow_link" />
    <child link="left_wrist_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-3.01" upper="2.75" effort="19" velocity="31.4" />
  </joint>
  <link name="left_wrist_pitch_link">
    <inertial>
      <origin xyz="0.020395 0.000036 -0.002973" rpy="0 0 0" />
      <mass value="0.484" />
      <inertia ixx="0.000071364" ixy="0.000000308" ixz="0.000001485" iyy="0.000069915" iyz="-0.000000088" izz="0.000070702" />
    </inertial>
    <visual>
      <origin xyz="0.02 0 0.00115" rpy="0 0 0" />
      <geometry>
        <box size="0.066 0.07 0.0607" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <geometry>
        <box size="0.066 0.07 0.0607" />
      </geometry>
      <origin xyz="0.02 0 0.00115" rpy="0 0 0" />
    </collision>
  </link>
  <joint name="left_wrist_pitch_joint" type="revolute">
    <origin xyz="0.087 0 0" rpy="0 0 0" />
    <parent link="left_wrist_roll_link" />
    <child link="left_wrist_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.4625" upper="0.4625" effort="19" velocity="31.4" />
  </joint>
  <link name="left_wrist_yaw_link">
    <inertial>
      <origin xyz="0.027967 0.000096 0.000739" rpy="0 0 0" />
      <mass value="0.124" />
      <inertia ixx="137.3e-6" ixy="-0.171e-6" ixz="2.942e-6" iyy="169.998e-6" iyz="-0.025e-6" izz="84.808e-6" />
    </inertial>
    <visual>
      <origin xyz="0.0215 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.083 0.0560004 0.085" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
  </link>
  <joint name="left_wrist_yaw_joint" type="revolute">
    <origin xyz="0.020 0 0" rpy="0 0 0" />
    <parent link="left_wrist_pitch_link" />
    <child link="left_wrist_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.27" upper="1.27" effort="19" velocity="31.4" />
  </joint>
  <link name="right_shoulder_pitch_link">
    <inertial>
      <origin xyz="0.003053 -0.06042 -0.0059" rpy="0 0 0" />
      <mass value="1.327" />
      <inertia ixx="0.00058661" ixy="2.0157E-05" ixz="2.985E-06" iyy="0.0003989" iyz="-2.238E-05" izz="0.00052936" />
    </inertial>
    <visual>
      <origin xyz="-0.0028 -0.0507489 -0.00600182" rpy="0 0 0" />
      <geometry>
        <box size="0.0744 0.1145 0.0919973" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0028 -0.0507489 -0.00600182" rpy="0 0 0" />
      <geometry>
        <box size="0.0744 0.1145 0.0919973" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <origin xyz="0 -0.14806 0.42333" rpy="-0.2618 0 0" />
    <parent link="torso_link" />
    <child link="right_shoulder_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-3.14" upper="1.57" effort="40" velocity="9" />
  </joint>
  <link name="right_shoulder_roll_link">
    <inertial>
      <origin xyz="-0.030932 1E-06 -0.10609" rpy="0 0 0" />
      <mass value="1.393" />
      <inertia ixx="0.0018408" ixy="-3.98E-07" ixz="-0.00048324" iyy="0.001934638" iyz="-1.61E-07" izz="0.000617733" />
    </inertial>
    <visual>
      <origin xyz="-0.034 -6.14673e-08 -0.0508021" rpy="0 0 0" />
      <geometry>
        <box size="0.092 0.092 0.1896" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.034 -6.14673e-08 -0.0508021" rpy="0 0 0" />
      <geometry>
        <box size="0.092 0.092 0.1896" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <origin xyz="0.0342 -0.061999 -0.0060011" rpy="0.2618 0 0" />
    <parent link="right_shoulder_pitch_link" />
    <child link="right_shoulder_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-3.4" upper="0.38" effort="40" velocity="9" />
  </joint>
  <link name="right_shoulder_yaw_link">
    <inertial>
      <origin xyz="0.004583 -0.001128 -0.001128" rpy="0 0 0" />
      <mass value="1.505" />
      <inertia ixx="0.004199" ixy="1.7786E-05" ixz="0.00018372" iyy="0.0043139" iyz="-9.278E-05" izz="0.00065755" />
    </inertial>
    <visual>
      <origin xyz="0.00619974 4.14811e-06 -0.112497" rpy="0 0 0" />
      <geometry>
        <box size="0.0919995 0.0799916 0.23099" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.00619974 4.14811e-06 -0.112497" rpy="0 0 0" />
      <geometry>
        <box size="0.0919995 0.0799916 0.23099" />
      </geometry>
    </collision>
  </link>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <origin xyz="-0.0342 0 -0.1456" rpy="0 0 0" />
    <parent link="right_shoulder_roll_link" />
    <child link="right_shoulder_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-3.01" upper="2.66" effort="18" velocity="20" />
  </joint>
  <link name="right_elbow_link">
    <inertial>
      <origin xyz="0.077092 0.028751 -0.009714 " rpy="0 0 0" />
      <mass value="0.691" />
      <inertia ixx="0.000318491" ixy="-0.000224554" ixz="6.62076E-05" iyy="0.000861224" iyz="2.3329E-05" izz="0.000897899" />
    </inertial>
    <visual>
      <origin xyz="0.03995 0.0293999 -2.11224e-06" rpy="0 0 0" />
      <geometry>
        <box size="0.1675 0.073 0.088" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.03995 0.0293999 -2.11224e-06" rpy="0 0 0" />
      <geometry>
        <box size="0.1675 0.073 0.088" />
      </geometry>
    </collision>
  </link>
  <joint name="right_elbow_joint" type="revolute">
    <origin xyz="0.006 -0.0329 -0.182" rpy="0 0 0" />
    <parent link="right_shoulder_yaw_link" />
    <child link="right_elbow_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.95" upper="3.18" effort="18" velocity="20" />
  </joint>
  <link name="right_wrist_roll_link">
    <inertial>
      <origin xyz="0.035281 -0.002320 0.000337" rpy="0 0 0" />
      <mass value="0.683" />
      <inertia ixx="0.000313275" ixy="0.000016521" ixz="-0.000002501" iyy="0.000310412" iyz="0.000005435" izz="0.000345998" />
    </inertial>
    <visual>
      <origin xyz="0.0499932 0.000785979 1.86265e-09" rpy="0 0 0" />
      <geometry>
        <box size="0.0999864 0.071572 0.066" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <geometry>
        <box size="0.0999864 0.071572 0.066" />
      </geometry>
      <origin xyz="0.0499932 0.000785979 1.86265e-09" rpy="0 0 0" />
    </collision>
  </link>
  <joint name="right_wrist_roll_joint" type="revolute">
    <origin xyz="0.121 0.0329 -0.011" rpy="0 0 0" />
    <parent link="right_elbow_link" />
    <child link="right_wrist_roll_link" />
    <axis xyz="1 0 0" />
    <limit lower="-2.75" upper="3.01" effort="19" velocity="31.4" />
  </joint>
  <link name="right_wrist_pitch_link">
    <inertial>
      <origin xyz="0.020395 0.000036 -0.002973" rpy="0 0 0" />
      <mass value="0.484" />
      <inertia ixx="0.000071364" ixy="0.000000308" ixz="0.000001485" iyy="0.000069915" iyz="-0.000000088" izz="0.000070702" />
    </inertial>
    <visual>
      <origin xyz="0.02 0 0.00115" rpy="0 0 0" />
      <geometry>
        <box size="0.066 0.07 0.0607" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
    <collision>
      <geometry>
        <box size="0.066 0.07 0.0607" />
      </geometry>
      <origin xyz="0.02 0 0.00115" rpy="0 0 0" />
    </collision>
  </link>
  <joint name="right_wrist_pitch_joint" type="revolute">
    <origin xyz="0.087 0 0" rpy="0 0 0" />
    <parent link="right_wrist_roll_link" />
    <child link="right_wrist_pitch_link" />
    <axis xyz="0 1 0" />
    <limit lower="-0.4625" upper="0.4625" effort="19" velocity="31.4" />
  </joint>
  <link name="right_wrist_yaw_link">
    <inertial>
      <origin xyz="0.027967 -0.000096 0.000739" rpy="0 0 0" />
      <mass value="0.124" />
      <inertia ixx="137.3e-6" ixy="0.171e-6" ixz="2.942e-6" iyy="169.998e-6" iyz="0.025e-6" izz="84.808e-6" />
    </inertial>
    <visual>
      <origin xyz="0.0215 0 0" rpy="0 0 0" />
      <geometry>
        <box size="0.083 0.0560004 0.085" />
      </geometry>
      <material>
        <color rgba="0.1 0.1 0.1 1" />
      </material>
    </visual>
  </link>
  <joint name="right_wrist_yaw_joint" type="revolute">
    <origin xyz="0.020 0 0" rpy="0 0 0" />
    <parent link="right_wrist_pitch_link" />
    <child link="right_wrist_yaw_link" />
    <axis xyz="0 0 1" />
    <limit lower="-1.27" upper="1.27" effort="19" velocity="31.4" />
  </joint>
  <link name="logo_link">
    <visual>
      <origin xyz="0 0.00130987 0.369391" rpy="0 0 0" />
      <geometry>
        <box size="0.147 0.144402 0.0838296" />
      </geometry>
      <material>
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <joint name="logo_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <parent link="torso_link" />
    <child link="logo_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="imu_link" />
  <joint name="imu_joint" type="fixed">
    <origin xyz="-0.04452 -0.01891 0.27756" rpy="0 0 0" />
    <parent link="torso_link" />
    <child link="imu_link" />
  </joint>
  <link name="camera_link" />
  <joint name="camera_joint" type="fixed">
    <origin xyz="0.11109 0.01750 0.68789" rpy="0 0.8859291283123216 0" />
    <parent link="torso_link" />
    <child link="camera_link" />
  </joint>
  <link name="lidar_link" />
  <joint name="lidar_joint" type="fixed">
    <origin xyz="0.04874 0 0.67980" rpy="0 0.24015730507441985 0" />
    <parent link="torso_link" />
    <child link="lidar_link" />
  </joint>
</robot>
