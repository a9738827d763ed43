<?xml version="1.0"?>
<!--
  iCub upper body (torso 3 + two arms of 7 DOF), v1 arms, for mimic (robot plugin `icub`).

  Kinematics: robotology/icub-main src/libraries/iKin/src/iKinFwd.cpp, iCubArm::allocate for
  "right" and "left" (v1.0), commit 24c1a0030f30a6fc82967527e0c39500a1f559f7 (arm values last
  changed in c3df3ca86f7108eefe897f4cdc8881b43318eaed), standard DH, iKinLink(A, D, Alpha, Offset,
  Min, Max), T_i = Rz(q_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i), after the base transform H0 =
  [[0,-1,0,0],[0,0,-1,0],[1,0,0,0],[0,0,0,1]] from root_link (the waist; x backward, y right, z
  up). Both arm chains share links 0-1 and joint 2 (torso_yaw); link 2's fixed part differs per arm.
  These are iKin's corrected v1 values: the 2010 code of the paper's time had d_1 = 0 and a_5 = 0
  (corrected 2011 for the same hardware, < 1.5 cm at the hand) and other software limits.
  The iKin DH chains reproduce robotology/icub-models iCubLisboa01 (a v1 robot) to 0.16 mm.

  Each row is a revolute joint about z of DH frame i-1 (origin identity, so q_i = 0 is iKin's
  zero) and a fixed joint <name>_dh to DH frame i with origin Rz(offset) Tz(d) Tx(a) Rx(alpha). The
  links torso_1, torso_2, r_shoulder_base / l_shoulder_base, r_upper_arm_1 ... are the DH frames,
  and r_hand / l_hand is DH frame 9, iKin's end effector (the palm, HN = identity).

  Joint limits: iKin's nominal defaults (degrees in the source, radians here). Efforts [N m]: the
  icub-models iCubLisboa01 URDF (commit dca8c618c264be70ce285bad38040411725e3551). Velocity limits
  are not in these sources: 2 rad/s is a nominal bound chosen for mimic.

  Dynamics: robotology/icub-main src/libraries/iDyn/src/iDyn.cpp, iCubArmDyn (v1 arm; CoM and
  inertia in the DH frame of the link; the torso links have zero mass there) and iCubTorsoDyn's
  chest (4.81 kg, CoM in the DH frame 2 of iKin's iCubTorso chain, the neck base, here
  neck_base). Masses are iDyn's, good enough for simulation, not identified values.

  Geometry for visual and collision: simple shapes, not the robot's meshes: a cylinder of radius
  0.025 m along every joint's origin offset (on the joint's parent link) and, for the eye only, a
  sphere at every movable joint. The collision cylinders carry no mass (MuJoCo is told not to
  infer inertia from them) and contacts are off in mimic's simulation.
-->
<robot name="icub">
  <!-- the waist: x backward, y right, z up -->
  <link name="root_link"/>
  <!-- DH frame 0 of iKin's chains (H0 from root_link) -->
  <link name="torso_base"/>
  <!-- H0 = [[0,-1,0,0],[0,0,-1,0],[1,0,0,0],[0,0,0,1]] -->
  <joint name="torso_base_h0" type="fixed">
    <parent link="root_link"/>
    <child link="torso_base"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -1.5707963267948966 0.0"/>
  </joint>
  <link name="torso_pitch_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0.016 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.025" length="0.032"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.016 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.025" length="0.032"/></geometry>
    </collision>
  </link>
  <!-- link 0: q_0 about z of the base frame torso_base -->
  <joint name="torso_pitch" type="revolute">
    <parent link="torso_base"/>
    <child link="torso_pitch_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3839724354387525" upper="1.4660765716752369" effort="36.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 0 (zero mass in iCubArmDyn) -->
  <link name="torso_1"/>
  <!-- DH row 0: a = 0.032 m, d = 0.0 m, alpha = 0.5 pi, offset = 0.0 deg; limits [-22, 84] deg -->
  <joint name="torso_pitch_dh" type="fixed">
    <parent link="torso_pitch_joint"/>
    <child link="torso_1"/>
    <origin xyz="0.032 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="torso_roll_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.00275" rpy="0 3.14159 0"/>
      <geometry><cylinder radius="0.025" length="0.0055"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00275" rpy="0 3.14159 0"/>
      <geometry><cylinder radius="0.025" length="0.0055"/></geometry>
    </collision>
  </link>
  <!-- link 1: q_1 about z of DH frame 0 -->
  <joint name="torso_roll" type="revolute">
    <parent link="torso_1"/>
    <child link="torso_roll_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6806784082777885" upper="0.6806784082777885" effort="80.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 1 (zero mass in iCubArmDyn) -->
  <link name="torso_2"/>
  <!-- DH row 1: a = 0.0 m, d = -0.0055 m, alpha = 0.5 pi, offset = -90.0 deg; limits [-39, 39] deg -->
  <joint name="torso_roll_dh" type="fixed">
    <parent link="torso_roll_joint"/>
    <child link="torso_2"/>
    <origin xyz="0.0 0.0 -0.0055" rpy="1.5707963267948966 0.0 -1.5707963267948966"/>
  </joint>
  <!-- torso_yaw rotated frame (DH frame 1 turned by q_2) -->
  <link name="chest">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 -0.001155 -0.09665" rpy="0 3.12964 -1.5708"/>
      <geometry><cylinder radius="0.025" length="0.193314"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.001155 -0.09665" rpy="0 3.12964 -1.5708"/>
      <geometry><cylinder radius="0.025" length="0.193314"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.00302361 0.0112843 -0.07165" rpy="0 2.97997 1.309"/>
      <geometry><cylinder radius="0.025" length="0.145192"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.00302361 0.0112843 -0.07165" rpy="0 2.97997 1.309"/>
      <geometry><cylinder radius="0.025" length="0.145192"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.00302361 0.0112843 -0.07165" rpy="0 2.97997 1.8326"/>
      <geometry><cylinder radius="0.025" length="0.145192"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.00302361 0.0112843 -0.07165" rpy="0 2.97997 1.8326"/>
      <geometry><cylinder radius="0.025" length="0.145192"/></geometry>
    </collision>
  </link>
  <!-- link 2: q_2 about z of DH frame 1, shared by both arms -->
  <joint name="torso_yaw" type="revolute">
    <parent link="torso_2"/>
    <child link="chest"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0297442586766543" upper="1.0297442586766543" effort="80.0" velocity="2.0"/>
  </joint>
  <!-- iKin iCubTorso DH frame 2 (neck base); iCubTorsoDyn chest mass (its debug value, inertia not given) -->
  <link name="neck_base">
    <inertial>
      <origin xyz="-8.102e-05 -0.1183 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="4.81"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0"/>
    </inertial>
  </link>
  <!-- iCubTorso link 2: a = 0.00231 m, d = -0.1933 m, alpha = -0.5 pi, offset = -90 deg -->
  <joint name="neck_base_dh" type="fixed">
    <parent link="chest"/>
    <child link="neck_base"/>
    <origin xyz="0.0 -0.00231 -0.1933" rpy="-1.5707963267948966 0.0 -1.5707963267948966"/>
  </joint>
  <!-- DH frame 2 of the right arm chain -->
  <link name="r_shoulder_base"/>
  <!-- DH row 2: a = -0.0233647 m, d = -0.1433 m, alpha = 0.5 pi, offset = -105.0 deg; limits [-59, 59] deg -->
  <joint name="r_torso_yaw_dh" type="fixed">
    <parent link="chest"/>
    <child link="r_shoulder_base"/>
    <origin xyz="0.006047229343106869 0.022568567153496193 -0.1433" rpy="1.5707963267948966 0.0 -1.8325957145940461"/>
  </joint>
  <link name="r_shoulder_pitch_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.05387" rpy="0 3.14159 0"/>
      <geometry><cylinder radius="0.025" length="0.10774"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05387" rpy="0 3.14159 0"/>
      <geometry><cylinder radius="0.025" length="0.10774"/></geometry>
    </collision>
  </link>
  <!-- link 3: q_3 about z of DH frame 2 -->
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="r_shoulder_base"/>
    <child link="r_shoulder_pitch_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6667894356545847" upper="0.08726646259971647" effort="84.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 3 -->
  <link name="r_link_3">
    <inertial>
      <origin xyz="5e-06 0.0187 0.00119" rpy="0.0 0.0 0.0"/>
      <mass value="0.189"/>
      <inertia ixx="0.000123" ixy="2.1e-08" ixz="-1e-09" iyy="2.44e-05" iyz="4.22e-06" izz="0.000113"/>
    </inertial>
  </link>
  <!-- DH row 3: a = 0 m, d = -0.10774 m, alpha = 0.5 pi, offset = -90.0 deg; limits [-95.5, 5] deg -->
  <joint name="r_shoulder_pitch_dh" type="fixed">
    <parent link="r_shoulder_pitch_joint"/>
    <child link="r_link_3"/>
    <origin xyz="0.0 0.0 -0.10774" rpy="1.5707963267948966 0.0 -1.5707963267948966"/>
  </joint>
  <link name="r_shoulder_roll_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
  </link>
  <!-- link 4: q_4 about z of DH frame 3 -->
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_link_3"/>
    <child link="r_shoulder_roll_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="2.806489437206882" effort="84.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 4 -->
  <link name="r_link_4">
    <inertial>
      <origin xyz="-9.4e-05 -0.00627 -0.0166" rpy="0.0 0.0 0.0"/>
      <mass value="0.179"/>
      <inertia ixx="0.000137" ixy="-4.53e-07" ixz="2.03e-07" iyy="8.3e-05" iyz="2.07e-05" izz="9.93e-05"/>
    </inertial>
  </link>
  <!-- DH row 4: a = 0 m, d = 0 m, alpha = -0.5 pi, offset = -90.0 deg; limits [0, 160.8] deg -->
  <joint name="r_shoulder_roll_dh" type="fixed">
    <parent link="r_shoulder_roll_joint"/>
    <child link="r_link_4"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 -1.5707963267948966"/>
  </joint>
  <link name="r_shoulder_yaw_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0.00194114 0.00724444 -0.07614" rpy="0 3.04341 1.309"/>
      <geometry><cylinder radius="0.025" length="0.153017"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.00194114 0.00724444 -0.07614" rpy="0 3.04341 1.309"/>
      <geometry><cylinder radius="0.025" length="0.153017"/></geometry>
    </collision>
  </link>
  <!-- link 5: q_5 about z of DH frame 4 -->
  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="r_link_4"/>
    <child link="r_shoulder_yaw_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6457718232379019" upper="1.7453292519943295" effort="34.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 5 -->
  <link name="r_link_5">
    <inertial>
      <origin xyz="0.00179 -0.0629 6.4e-05" rpy="0.0 0.0 0.0"/>
      <mass value="0.884"/>
      <inertia ixx="0.000743" ixy="6.39e-05" ixz="8.51e-07" iyy="0.000336" iyz="-3.61e-06" izz="0.000735"/>
    </inertial>
  </link>
  <!-- DH row 5: a = -0.015 m, d = -0.15228 m, alpha = -0.5 pi, offset = -105.0 deg; limits [-37, 100] deg -->
  <joint name="r_shoulder_yaw_dh" type="fixed">
    <parent link="r_shoulder_yaw_joint"/>
    <child link="r_link_5"/>
    <origin xyz="0.003882285676537813 0.014488887394336025 -0.15228" rpy="-1.5707963267948966 0.0 -1.8325957145940461"/>
  </joint>
  <link name="r_elbow_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0.0075 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.025" length="0.015"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0075 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.025" length="0.015"/></geometry>
    </collision>
  </link>
  <!-- link 6: q_6 about z of DH frame 5 -->
  <joint name="r_elbow" type="revolute">
    <parent link="r_link_5"/>
    <child link="r_elbow_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.09599310885968812" upper="1.8500490071139892" effort="20.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 6 -->
  <link name="r_link_6">
    <inertial>
      <origin xyz="-0.0137 -0.00371 0.00105" rpy="0.0 0.0 0.0"/>
      <mass value="0.074"/>
      <inertia ixx="2.84e-05" ixy="-5.02e-07" ixz="-3.99e-07" iyy="9.24e-06" iyz="-3.71e-07" izz="2.99e-05"/>
    </inertial>
  </link>
  <!-- DH row 6: a = 0.015 m, d = 0 m, alpha = 0.5 pi, offset = 0.0 deg; limits [5.5, 106] deg -->
  <joint name="r_elbow_dh" type="fixed">
    <parent link="r_elbow_joint"/>
    <child link="r_link_6"/>
    <origin xyz="0.015 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="r_wrist_prosup_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.06865" rpy="0 3.14159 0"/>
      <geometry><cylinder radius="0.025" length="0.1373"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06865" rpy="0 3.14159 0"/>
      <geometry><cylinder radius="0.025" length="0.1373"/></geometry>
    </collision>
  </link>
  <!-- link 7: q_7 about z of DH frame 6 -->
  <joint name="r_wrist_prosup" type="revolute">
    <parent link="r_link_6"/>
    <child link="r_wrist_prosup_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8726646259971648" upper="0.8726646259971648" effort="0.45" velocity="2.0"/>
  </joint>
  <!-- DH frame 7 -->
  <link name="r_link_7">
    <inertial>
      <origin xyz="-0.000347 0.0713 -0.00476" rpy="0.0 0.0 0.0"/>
      <mass value="0.525"/>
      <inertia ixx="0.000766" ixy="5.66e-06" ixz="1.4e-06" iyy="0.000164" iyz="1.82e-05" izz="0.000699"/>
    </inertial>
  </link>
  <!-- DH row 7: a = 0 m, d = -0.1373 m, alpha = 0.5 pi, offset = -90.0 deg; limits [-50, 50] deg -->
  <joint name="r_wrist_prosup_dh" type="fixed">
    <parent link="r_wrist_prosup_joint"/>
    <child link="r_link_7"/>
    <origin xyz="0.0 0.0 -0.1373" rpy="1.5707963267948966 0.0 -1.5707963267948966"/>
  </joint>
  <link name="r_wrist_pitch_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
  </link>
  <!-- link 8: q_8 about z of DH frame 7 -->
  <joint name="r_wrist_pitch" type="revolute">
    <parent link="r_link_7"/>
    <child link="r_wrist_pitch_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.1344640137963142" upper="0.17453292519943295" effort="0.65" velocity="2.0"/>
  </joint>
  <!-- DH frame 8 -->
  <link name="r_link_8"/>
  <!-- DH row 8: a = 0 m, d = 0 m, alpha = 0.5 pi, offset = 90.0 deg; limits [-65, 10] deg -->
  <joint name="r_wrist_pitch_dh" type="fixed">
    <parent link="r_wrist_pitch_joint"/>
    <child link="r_link_8"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 1.5707963267948966"/>
  </joint>
  <link name="r_wrist_yaw_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.03125 0 0.008" rpy="0 1.32018 3.14159"/>
      <geometry><cylinder radius="0.025" length="0.0645155"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.03125 0 0.008" rpy="0 1.32018 3.14159"/>
      <geometry><cylinder radius="0.025" length="0.0645155"/></geometry>
    </collision>
  </link>
  <!-- link 9: q_9 about z of DH frame 8 -->
  <joint name="r_wrist_yaw" type="revolute">
    <parent link="r_link_8"/>
    <child link="r_wrist_yaw_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="0.65" velocity="2.0"/>
  </joint>
  <!-- DH frame 9 (the hand: iKin's end effector) -->
  <link name="r_hand">
    <inertial>
      <origin xyz="0.00773 -0.00805 -0.009" rpy="0.0 0.0 0.0"/>
      <mass value="0.213"/>
      <inertia ixx="0.000154" ixy="1.26e-05" ixz="-6.08e-06" iyy="0.00025" iyz="1.76e-05" izz="0.000378"/>
    </inertial>
  </link>
  <!-- DH row 9: a = 0.0625 m, d = 0.016 m, alpha = 0.0 pi, offset = 180.0 deg; limits [-25, 25] deg -->
  <joint name="r_wrist_yaw_dh" type="fixed">
    <parent link="r_wrist_yaw_joint"/>
    <child link="r_hand"/>
    <origin xyz="-0.0625 0.0 0.016" rpy="0.0 0.0 3.141592653589793"/>
  </joint>
  <!-- DH frame 2 of the left arm chain -->
  <link name="l_shoulder_base"/>
  <!-- DH row 2: a = 0.0233647 m, d = -0.1433 m, alpha = -0.5 pi, offset = 105.0 deg; limits [-59, 59] deg -->
  <joint name="l_torso_yaw_dh" type="fixed">
    <parent link="chest"/>
    <child link="l_shoulder_base"/>
    <origin xyz="-0.006047229343106869 0.022568567153496193 -0.1433" rpy="-1.5707963267948966 0.0 1.8325957145940461"/>
  </joint>
  <link name="l_shoulder_pitch_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.05387" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.10774"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05387" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.10774"/></geometry>
    </collision>
  </link>
  <!-- link 3: q_3 about z of DH frame 2 -->
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="l_shoulder_base"/>
    <child link="l_shoulder_pitch_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6667894356545847" upper="0.08726646259971647" effort="84.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 3 -->
  <link name="l_link_3">
    <inertial>
      <origin xyz="-4e-06 0.014915 -1.9e-05" rpy="0.0 0.0 0.0"/>
      <mass value="0.13"/>
      <inertia ixx="5.4421e-05" ixy="9e-09" ixz="0.0" iyy="9.331e-06" iyz="-1.7e-08" izz="5.4862e-05"/>
    </inertial>
  </link>
  <!-- DH row 3: a = 0 m, d = 0.10774 m, alpha = -0.5 pi, offset = 90.0 deg; limits [-95.5, 5] deg -->
  <joint name="l_shoulder_pitch_dh" type="fixed">
    <parent link="l_shoulder_pitch_joint"/>
    <child link="l_link_3"/>
    <origin xyz="0.0 0.0 0.10774" rpy="-1.5707963267948966 0.0 1.5707963267948966"/>
  </joint>
  <link name="l_shoulder_roll_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
  </link>
  <!-- link 4: q_4 about z of DH frame 3 -->
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_link_3"/>
    <child link="l_shoulder_roll_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="2.806489437206882" effort="84.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 4 -->
  <link name="l_link_4">
    <inertial>
      <origin xyz="9.7e-05 -0.006271 0.016622" rpy="0.0 0.0 0.0"/>
      <mass value="0.178"/>
      <inertia ixx="0.0001372" ixy="4.66e-07" ixz="3.65e-07" iyy="8.2927e-05" iyz="-2.0524e-05" izz="9.9274e-05"/>
    </inertial>
  </link>
  <!-- DH row 4: a = 0 m, d = 0 m, alpha = 0.5 pi, offset = -90.0 deg; limits [0, 160.8] deg -->
  <joint name="l_shoulder_roll_dh" type="fixed">
    <parent link="l_shoulder_roll_joint"/>
    <child link="l_link_4"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 -1.5707963267948966"/>
  </joint>
  <link name="l_shoulder_yaw_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0.00194114 0.00724444 0.07614" rpy="0 0.098186 1.309"/>
      <geometry><cylinder radius="0.025" length="0.153017"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.00194114 0.00724444 0.07614" rpy="0 0.098186 1.309"/>
      <geometry><cylinder radius="0.025" length="0.153017"/></geometry>
    </collision>
  </link>
  <!-- link 5: q_5 about z of DH frame 4 -->
  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="l_link_4"/>
    <child link="l_shoulder_yaw_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6457718232379019" upper="1.7453292519943295" effort="34.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 5 -->
  <link name="l_link_5">
    <inertial>
      <origin xyz="-0.001769 0.063302 -8.4e-05" rpy="0.0 0.0 0.0"/>
      <mass value="0.894"/>
      <inertia ixx="0.000748531" ixy="6.334e-05" ixz="-9.03e-07" iyy="0.000338109" iyz="-4.031e-06" izz="0.000741022"/>
    </inertial>
  </link>
  <!-- DH row 5: a = 0.015 m, d = 0.15228 m, alpha = -0.5 pi, offset = 75.0 deg; limits [-37, 100] deg -->
  <joint name="l_shoulder_yaw_dh" type="fixed">
    <parent link="l_shoulder_yaw_joint"/>
    <child link="l_link_5"/>
    <origin xyz="0.003882285676537811 0.014488887394336025 0.15228" rpy="-1.5707963267948966 0.0 1.3089969389957472"/>
  </joint>
  <link name="l_elbow_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.0075 0 0" rpy="0 1.5708 3.14159"/>
      <geometry><cylinder radius="0.025" length="0.015"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.0075 0 0" rpy="0 1.5708 3.14159"/>
      <geometry><cylinder radius="0.025" length="0.015"/></geometry>
    </collision>
  </link>
  <!-- link 6: q_6 about z of DH frame 5 -->
  <joint name="l_elbow" type="revolute">
    <parent link="l_link_5"/>
    <child link="l_elbow_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.09599310885968812" upper="1.8500490071139892" effort="20.0" velocity="2.0"/>
  </joint>
  <!-- DH frame 6 -->
  <link name="l_link_6">
    <inertial>
      <origin xyz="0.013718 0.003712 -0.001046" rpy="0.0 0.0 0.0"/>
      <mass value="0.074"/>
      <inertia ixx="2.8389e-05" ixy="-5.15e-07" ixz="-4.08e-07" iyy="9.244e-06" iyz="-3.71e-07" izz="2.9968e-05"/>
    </inertial>
  </link>
  <!-- DH row 6: a = -0.015 m, d = 0 m, alpha = 0.5 pi, offset = 0.0 deg; limits [5.5, 106] deg -->
  <joint name="l_elbow_dh" type="fixed">
    <parent link="l_elbow_joint"/>
    <child link="l_link_6"/>
    <origin xyz="-0.015 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="l_wrist_prosup_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.06865" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.1373"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.06865" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.1373"/></geometry>
    </collision>
  </link>
  <!-- link 7: q_7 about z of DH frame 6 -->
  <joint name="l_wrist_prosup" type="revolute">
    <parent link="l_link_6"/>
    <child link="l_wrist_prosup_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8726646259971648" upper="0.8726646259971648" effort="0.45" velocity="2.0"/>
  </joint>
  <!-- DH frame 7 -->
  <link name="l_link_7">
    <inertial>
      <origin xyz="0.000264 -0.071327 0.004672" rpy="0.0 0.0 0.0"/>
      <mass value="0.525"/>
      <inertia ixx="0.000765393" ixy="4.337e-06" ixz="2.39e-07" iyy="0.000164578" iyz="1.9381e-05" izz="0.00069806"/>
    </inertial>
  </link>
  <!-- DH row 7: a = 0 m, d = 0.1373 m, alpha = 0.5 pi, offset = -90.0 deg; limits [-50, 50] deg -->
  <joint name="l_wrist_prosup_dh" type="fixed">
    <parent link="l_wrist_prosup_joint"/>
    <child link="l_link_7"/>
    <origin xyz="0.0 0.0 0.1373" rpy="1.5707963267948966 0.0 -1.5707963267948966"/>
  </joint>
  <link name="l_wrist_pitch_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
  </link>
  <!-- link 8: q_8 about z of DH frame 7 -->
  <joint name="l_wrist_pitch" type="revolute">
    <parent link="l_link_7"/>
    <child link="l_wrist_pitch_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.1344640137963142" upper="0.17453292519943295" effort="0.65" velocity="2.0"/>
  </joint>
  <!-- DH frame 8 -->
  <link name="l_link_8"/>
  <!-- DH row 8: a = 0 m, d = 0 m, alpha = 0.5 pi, offset = 90.0 deg; limits [-65, 10] deg -->
  <joint name="l_wrist_pitch_dh" type="fixed">
    <parent link="l_wrist_pitch_joint"/>
    <child link="l_link_8"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 1.5707963267948966"/>
  </joint>
  <link name="l_wrist_yaw_joint">
    <visual>
      <geometry><sphere radius="0.0325"/></geometry>
    </visual>
    <visual>
      <origin xyz="0.03125 0 -0.008" rpy="0 1.82141 0"/>
      <geometry><cylinder radius="0.025" length="0.0645155"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.03125 0 -0.008" rpy="0 1.82141 0"/>
      <geometry><cylinder radius="0.025" length="0.0645155"/></geometry>
    </collision>
  </link>
  <!-- link 9: q_9 about z of DH frame 8 -->
  <joint name="l_wrist_yaw" type="revolute">
    <parent link="l_link_8"/>
    <child link="l_wrist_yaw_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="0.65" velocity="2.0"/>
  </joint>
  <!-- DH frame 9 (the hand: iKin's end effector) -->
  <link name="l_hand">
    <inertial>
      <origin xyz="0.007851 -0.008319 0.009284" rpy="0.0 0.0 0.0"/>
      <mass value="0.214"/>
      <inertia ixx="0.000157143" ixy="1.278e-05" ixz="4.823e-06" iyy="0.000247995" iyz="-1.8188e-05" izz="0.000380535"/>
    </inertial>
  </link>
  <!-- DH row 9: a = 0.0625 m, d = -0.016 m, alpha = 0.0 pi, offset = 0.0 deg; limits [-25, 25] deg -->
  <joint name="l_wrist_yaw_dh" type="fixed">
    <parent link="l_wrist_yaw_joint"/>
    <child link="l_hand"/>
    <origin xyz="0.0625 0.0 -0.016" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
