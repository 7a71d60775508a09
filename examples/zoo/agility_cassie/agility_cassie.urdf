<?xml version="1.0"?>
<!-- agility_cassie: https://github.com/robot-descriptions/cassie_description @ 81a2d8bbd77201cc974afb127adda4e2857a6dbf, urdf/cassie_v4.urdf;
     vendored by examples/zoo/gather.py: every mesh replaced by its bounding box -->
<robot name="cassie_v4">
  <link name="pelvis">
    <inertial>
      <origin rpy="0 0 0" xyz="0.05066 0.000346 0.02841" />
      <mass value="10.33" />
      <inertia ixx="0.0942" ixy="0.000169" ixz="0.015" iyy="0.084" iyz="0.000516" izz="0.113" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.28435 0.399 0.267254" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.0213245 0 0.0269031" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.28435 0.399 0.267254" />
      </geometry>
      <origin xyz="0.0213245 0 0.0269031" rpy="0 0 0" />
    </collision>
  </link>
  <link name="lefthiproll">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.01793 0.0001 0.0257" />
      <mass value="1.965608" />
      <inertia ixx="0.00464" ixy="0" ixz="0" iyy="0.00559" iyz="0" izz="0.00272" />
    </inertial>
  </link>
  <link name="lefthipyaw">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.0557" />
      <mass value="1.316608" />
      <inertia ixx="0.00644" ixy="0" ixz="0" iyy="0.00608" iyz="0" izz="0.000842" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.0969313 0.07 0.117095" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0 0 0.0101151" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.0969313 0.07 0.117095" />
      </geometry>
      <origin xyz="0 0 0.0101151" rpy="0 0 0" />
    </collision>
  </link>
  <link name="lefthippitch">
    <inertial>
      <origin rpy="0 0 0" xyz="0.05946 5e-05 -0.03581" />
      <mass value="5.79228" />
      <inertia ixx="0.018" ixy="0" ixz="-0.0117" iyy="0.0563" iyz="0" izz="0.0498" />
    </inertial>
  </link>
  <link name="leftknee">
    <inertial>
      <origin rpy="0 0 0" xyz="0.045862 0.0412393 -0.0016676" />
      <mass value="1.03008" />
      <inertia ixx="0.00264784327347" ixy="0" ixz="0" iyy="0.00534853175914" iyz="0" izz="0.00764061083179" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.132583 0.144416 0.0568" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.0178393 0.0237679 -0.0011" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.132583 0.144416 0.0568" />
      </geometry>
      <origin xyz="0.0178393 0.0237679 -0.0011" rpy="0 0 0" />
    </collision>
  </link>
  <link name="leftshin">
    <inertial>
      <origin rpy="0 0 0" xyz="0.18338 0.001169 0.0002123" />
      <mass value="0.763" />
      <inertia ixx="0.00036" ixy="0.000334" ixz="0" iyy="0.0341" iyz="0" izz="0.0341" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.48174 0.0689985 0.078175" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.216367 0.00799516 -0.0012875" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.48174 0.0689985 0.078175" />
      </geometry>
      <origin xyz="0.216367 0.00799516 -0.0012875" rpy="0 0 0" />
    </collision>
  </link>
  <link name="lefttarsus">
    <inertial>
      <origin rpy="0 0 0" xyz="0.121147466 -0.02258861359 0.00325857427" />
      <mass value="1.03" />
      <inertia ixx="0.00210029904934" ixy="-0.00254635550557" ixz="0" iyy="0.0255394864105" iyz="0" izz="0.0268199407448" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.445164 0.0883925 0.0536202" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.197398 -0.0196966 -0.000810102" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.445164 0.0883925 0.0536202" />
      </geometry>
      <origin xyz="0.197398 -0.0196966 -0.000810102" rpy="0 0 0" />
    </collision>
  </link>
  <link name="leftheelspring">
    <inertial>
      <origin rpy="0 0 0" xyz="0.081 0.0022 0" />
      <mass value="0.126" />
      <inertia ixx="3.02e-05" ixy="0" ixz="0" iyy="0.00105" iyz="0" izz="0.00103" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.12477 0.0294 0.05" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.0623858 -0.00130206 3.49153e-06" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.12477 0.0294 0.05" />
      </geometry>
      <origin xyz="0.0623858 -0.00130206 3.49153e-06" rpy="0 0 0" />
    </collision>
  </link>
  <link name="leftfoot">
    <inertial>
      <origin rpy="0 0 0" xyz="0.00474 0.02748 -0.00014" />
      <mass value="0.1498" />
      <inertia ixx="0.000287" ixy="0" ixz="0" iyy="0.000171" iyz="0" izz="0.000449" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.147501 0.126919 0.0277" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.0150567 0.0493976 0.00185" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.147501 0.126919 0.0277" />
      </geometry>
      <origin xyz="0.0150567 0.0493976 0.00185" rpy="0 0 0" />
    </collision>
  </link>
  <link name="righthiproll">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.01793 -0.0001 0.0257" />
      <mass value="1.965608" />
      <inertia ixx="0.00464" ixy="0" ixz="0" iyy="0.00559" iyz="0" izz="0.00272" />
    </inertial>
  </link>
  <link name="righthipyaw">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.0557" />
      <mass value="1.316608" />
      <inertia ixx="0.00644" ixy="0" ixz="0" iyy="0.00608" iyz="0" izz="0.000842" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.0969313 0.07 0.117095" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0 3.72529e-09 0.0101151" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.0969313 0.07 0.117095" />
      </geometry>
      <origin xyz="0 3.72529e-09 0.0101151" rpy="0 0 0" />
    </collision>
  </link>
  <link name="righthippitch">
    <inertial>
      <origin rpy="0 0 0" xyz="0.05946 5e-05 0.03581" />
      <mass value="5.79228" />
      <inertia ixx="0.018" ixy="0" ixz="0.0117" iyy="0.0563" iyz="0" izz="0.0498" />
    </inertial>
  </link>
  <link name="rightknee">
    <inertial>
      <origin rpy="0 0 0" xyz="0.045862 0.0412393 0.0016676" />
      <mass value="1.03008" />
      <inertia ixx="0.00264784327347" ixy="0" ixz="0" iyy="0.00534853175914" iyz="0" izz="0.00764061083179" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.132583 0.144416 0.0568" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.0178393 0.0237679 0.0011" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.132583 0.144416 0.0568" />
      </geometry>
      <origin xyz="0.0178393 0.0237679 0.0011" rpy="0 0 0" />
    </collision>
  </link>
  <link name="rightshin">
    <inertial>
      <origin rpy="0 0 0" xyz="0.18338 0.001169 -0.0002123" />
      <mass value="0.763" />
      <inertia ixx="0.00036" ixy="0.000334" ixz="0" iyy="0.0341" iyz="0" izz="0.0341" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.48174 0.0689985 0.078175" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.216367 0.00799516 0.0012875" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.48174 0.0689985 0.078175" />
      </geometry>
      <origin xyz="0.216367 0.00799516 0.0012875" rpy="0 0 0" />
    </collision>
  </link>
  <link name="righttarsus">
    <inertial>
      <origin rpy="0 0 0" xyz="0.121147466 -0.02258861359 -0.00325857427" />
      <mass value="1.03" />
      <inertia ixx="0.00210029904934" ixy="-0.00254635550557" ixz="0" iyy="0.0255394864105" iyz="0" izz="0.0268199407448" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.445164 0.0883925 0.0536202" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.197398 -0.0196966 0.000810102" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.445164 0.0883925 0.0536202" />
      </geometry>
      <origin xyz="0.197398 -0.0196966 0.000810102" rpy="0 0 0" />
    </collision>
  </link>
  <link name="rightheelspring">
    <inertial>
      <origin rpy="0 0 0" xyz="0.081 0.0022 0" />
      <mass value="0.126" />
      <inertia ixx="3.02e-05" ixy="0" ixz="0" iyy="0.00105" iyz="0" izz="0.00103" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.12477 0.0294 0.05" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.0623858 -0.00130206 3.49153e-06" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.12477 0.0294 0.05" />
      </geometry>
      <origin xyz="0.0623858 -0.00130206 3.49153e-06" rpy="0 0 0" />
    </collision>
  </link>
  <link name="rightfoot">
    <inertial>
      <origin rpy="0 0 0" xyz="0.00474 0.02748 0.00014" />
      <mass value="0.1498" />
      <inertia ixx="0.000287" ixy="0" ixz="0" iyy="0.000171" iyz="0" izz="0.000449" />
    </inertial>
    <visual>
      <geometry>
        <box size="0.147501 0.126919 0.0277" />
      </geometry>
      <material name="">
        <color rgba="1.0 0.45 0.15 1" />
      </material>
      <origin xyz="0.0150567 0.0493976 -0.00185" rpy="0 0 0" />
    </visual>
    <collision>
      <geometry>
        <box size="0.147501 0.126919 0.0277" />
      </geometry>
      <origin xyz="0.0150567 0.0493976 -0.00185" rpy="0 0 0" />
    </collision>
  </link>
  <joint name="LeftHipRoll" type="revolute">
    <origin rpy="0 1.570796326794897 0" xyz="-0.049 0.135 0" />
    <axis xyz="0 0 1" />
    <parent link="pelvis" />
    <child link="lefthiproll" />
    <limit effort="4.5" lower="-0.3927" upper="0.3927" velocity="12.15" />
  </joint>
  <joint name="LeftHipYaw" type="revolute">
    <origin rpy="0 -1.570796326794897 0" xyz="0.09 0 0" />
    <axis xyz="0 0 1" />
    <parent link="lefthiproll" />
    <child link="lefthipyaw" />
    <limit effort="4.5" lower="-0.3927" upper="0.3927" velocity="12.15" />
  </joint>
  <joint name="LeftHipPitch" type="revolute">
    <origin rpy="1.57079632679 1.57079632679 0.0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <parent link="lefthipyaw" />
    <child link="lefthippitch" />
    <limit effort="12.2" lower="-0.8727" upper="1.3963" velocity="8.5" />
  </joint>
  <joint name="LeftKneePitch" type="revolute">
    <origin rpy="0 0 0" xyz="0.12 0 0.0045" />
    <axis xyz="0 0 1" />
    <parent link="lefthippitch" />
    <child link="leftknee" />
    <limit effort="12.2" lower="-2.8623" upper="-0.95" velocity="8.5" />
  </joint>
  <joint name="LeftShinPitch" type="revolute">
    <origin rpy="0 0 0" xyz="0.06068 0.04741 0" />
    <axis xyz="0 0 1" />
    <parent link="leftknee" />
    <child link="leftshin" />
    <limit effort="0" lower="-0.3" upper="0.3" velocity="20" />
  </joint>
  <joint name="LeftTarsusPitch" type="revolute">
    <origin rpy="0 0 0" xyz="0.43476 0.020 0" />
    <axis xyz="0 0 1" />
    <parent link="leftshin" />
    <child link="lefttarsus" />
    <limit effort="0" lower="0.75" upper="3.0" velocity="20" />
  </joint>
  <joint name="LeftAchillesSpring" type="revolute">
    <origin rpy="-0.0689428 -0.036956 2.7207121" xyz="-0.01269 -0.03059 0.00092" />
    <axis xyz="0 0 1" />
    <parent link="lefttarsus" />
    <child link="leftheelspring" />
    <limit effort="0" lower="-0.3" upper="0.3" velocity="20" />
  </joint>
  <joint name="LeftFootPitch" type="revolute">
    <origin rpy="0 0 0" xyz="0.408 -0.040 0" />
    <axis xyz="0 0 1" />
    <parent link="lefttarsus" />
    <child link="leftfoot" />
    <limit effort="0.9" lower="-2.4435" upper="-0.5236" velocity="11.52" />
  </joint>
  <joint name="RightHipRoll" type="revolute">
    <origin rpy="0 1.570796326794897 0" xyz="-0.049 -0.135 0.0" />
    <axis xyz="0 0 1" />
    <parent link="pelvis" />
    <child link="righthiproll" />
    <limit effort="4.5" lower="-0.3927" upper="0.3927" velocity="12.15" />
  </joint>
  <joint name="RightHipYaw" type="revolute">
    <origin rpy="0 -1.570796326794897 0" xyz="0.09 0 0" />
    <axis xyz="0 0 1" />
    <parent link="righthiproll" />
    <child link="righthipyaw" />
    <limit effort="4.5" lower="-0.3927" upper="0.3927" velocity="12.15" />
  </joint>
  <joint name="RightHipPitch" type="revolute">
    <origin rpy="1.57079632679 1.57079632679 0.0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <parent link="righthipyaw" />
    <child link="righthippitch" />
    <limit effort="12.2" lower="-0.8727" upper="1.3963" velocity="8.5" />
  </joint>
  <joint name="RightKneePitch" type="revolute">
    <origin rpy="0 0 0" xyz="0.12 0 -0.0045" />
    <axis xyz="0 0 1" />
    <parent link="righthippitch" />
    <child link="rightknee" />
    <limit effort="12.2" lower="-2.8623" upper="-0.95" velocity="8.5" />
  </joint>
  <joint name="RightShinPitch" type="revolute">
    <origin rpy="0 0 0" xyz="0.06068 0.04741 0" />
    <axis xyz="0 0 1" />
    <parent link="rightknee" />
    <child link="rightshin" />
    <limit effort="0" lower="-0.3" upper="0.3" velocity="20" />
  </joint>
  <joint name="RightTarsusPitch" type="revolute">
    <origin rpy="0 0 0" xyz="0.43476 0.020 0" />
    <axis xyz="0 0 1" />
    <parent link="rightshin" />
    <child link="righttarsus" />
    <limit effort="0" lower="0.75" upper="3.0" velocity="20" />
  </joint>
  <joint name="RightAchillesSpring" type="revolute">
    <origin rpy="0.0689428 0.036956 2.7207121" xyz="-0.01269 -0.03059 -0.00092" />
    <axis xyz="0 0 1" />
    <parent link="righttarsus" />
    <child link="rightheelspring" />
    <limit effort="0" lower="-0.3" upper="0.3" velocity="20" />
  </joint>
  <joint name="RightFootPitch" type="revolute">
    <origin rpy="0 0 0" xyz="0.408 -0.040 0" />
    <axis xyz="0 0 1" />
    <parent link="righttarsus" />
    <child link="rightfoot" />
    <limit effort="0.9" lower="-2.4435" upper="-0.5236" velocity="11.52" />
  </joint>
  <transmission name="LeftHipRollTransmission">
    <joint name="LeftHipRoll" />
    <actuator>
      <mechanicalReduction>25</mechanicalReduction>
      <motorInertia>6.1e-05</motorInertia>
    </actuator>
  </transmission>
  <transmission name="LeftHipYawTransmission">
    <joint name="LeftHipYaw" />
    <actuator>
      <mechanicalReduction>25</mechanicalReduction>
      <motorInertia>6.1e-05</motorInertia>
    </actuator>
  </transmission>
  <transmission name="LeftHipPitchTransmission">
    <joint name="LeftHipPitch" />
    <actuator>
      <mechanicalReduction>16</mechanicalReduction>
      <motorInertia>0.000365</motorInertia>
    </actuator>
  </transmission>
  <transmission name="LeftKneePitchTransmission">
    <joint name="LeftKneePitch" />
    <actuator>
      <mechanicalReduction>16</mechanicalReduction>
      <motorInertia>0.000365</motorInertia>
    </actuator>
  </transmission>
  <transmission name="LeftFootPitchTransmission">
    <joint name="LeftFootPitch" />
    <actuator>
      <mechanicalReduction>50</mechanicalReduction>
      <motorInertia>4.9e-06</motorInertia>
    </actuator>
  </transmission>
  <transmission name="RightHipRollTransmission">
    <joint name="RightHipRoll" />
    <actuator>
      <mechanicalReduction>25</mechanicalReduction>
      <motorInertia>6.1e-05</motorInertia>
    </actuator>
  </transmission>
  <transmission name="RightHipYawTransmission">
    <joint name="RightHipYaw" />
    <actuator>
      <mechanicalReduction>25</mechanicalReduction>
      <motorInertia>6.1e-05</motorInertia>
    </actuator>
  </transmission>
  <transmission name="RightHipPitchTransmission">
    <joint name="RightHipPitch" />
    <actuator>
      <mechanicalReduction>16</mechanicalReduction>
      <motorInertia>0.000365</motorInertia>
    </actuator>
  </transmission>
  <transmission name="RightKneePitchTransmission">
    <joint name="RightKneePitch" />
    <actuator>
      <mechanicalReduction>16</mechanicalReduction>
      <motorInertia>0.000365</motorInertia>
    </actuator>
  </transmission>
  <transmission name="RightFootPitchTransmission">
    <joint name="RightFootPitch" />
    <actuator>
      <mechanicalReduction>50</mechanicalReduction>
      <motorInertia>4.9e-06</motorInertia>
    </actuator>
  </transmission>
</robot>
