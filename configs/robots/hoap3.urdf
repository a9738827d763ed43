<?xml version="1.0"?>
<!--
  Fujitsu HOAP-3 upper body (two arms of 4 DOF), for mimic (robot plugin `hoap3`).

  Kinematics: Fujitsu Automation, "HOAP-3 Instruction Manual", first edition, Table 6.1-2 (modified,
  Craig DH: T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)) and its link lengths (ARM_LINK1 =
  ARM_LINK2 = 0.111 m, BODY_LINK1 = 0.125 m, BODY_LINK2 = 0.035 m), the copy in
  miguelgfierro/hoap3_arm_kinematics docs/HOAP-3_manual.pdf (commit
  6709db74ec90c6d3284139f8e22be73af18fc44f):

    row                     a[i-1] [m]  alpha[i-1]  d[i] [m]              theta[i]
    CHEST (from the body)   -0.035      0           0.125                 0
    ARM_JOINT[0] (fixed)     0          -90 deg     -0.111 right, +0.111 left   0
    ARM_JOINT[1] sh. pitch   0          0           0                     q1
    ARM_JOINT[2] sh. roll    0          90 deg      0                     q2 + 90 deg
    ARM_JOINT[3] sh. torsion 0          90 deg      0.111                 q3 + 90 deg
    ARM_JOINT[4] elbow       0          90 deg      0                     q4

  Root: body, the manual's waist/body frame (x forward, y left, z up). At q = 0 both arms point
  horizontally forward (the manual's Fig. 6.1-3). This reading reproduces chili-epfl
  hoap3_description hoap3.urdf (commit 935bf50766bdc49fe4bf9c0fd6228405e1b07eda) to 2e-11.
  Each revolute row is a fixed joint <name>_dh (Tx(a) Rx(alpha)) and a revolute joint about z with
  origin Tz(d) Rz(offset), so the link <side>_<joint> is the manual's DH frame i.

  End effector r_hand / l_hand: 0.171 m (ARM_LINK3) along +y of DH frame 4. APPROXIMATE: the manual
  defines ARM_LINK3 only in a figure; the direction is the third-party models'.

  Joint limits: the manual's Table 6.4-1 moved 1 degree inside, as the manual asks of software
  limits (right: pitch -91..151, roll -96..1, torsion -91..91, elbow -115..1 deg; left roll
  -1..96). Effort: 3 N m, the manual's peak torque of the TYPE-2 motors (Table 6.5-1; 1.5 N m
  average). Velocity limits are not in the manual: 3 rad/s is a nominal bound chosen for mimic.

  Dynamics (APPROXIMATE, not traceable to Fujitsu): chili-epfl structure.xml = mmmatjaz/SL-hoap3
  LinkParametersSim.cf masses and CoM (in the DH frame of the joint), SL's rounded inertias
  (1e-4 kg m^2 diagonal; forearm 4e-4, 1e-4, 3e-4). Chest 3.26 kg (SL's first variant).

  Geometry for visual and collision: simple shapes, not the robot's meshes: a cylinder of radius
  0.02 m along every joint's origin offset (on the joint's parent link) and, for the eye only, a
  sphere at every movable joint. The collision cylinders carry no mass (MuJoCo is told not to
  infer inertia from them) and contacts are off in mimic's simulation.
-->
<robot name="hoap3">
  <!-- the waist/body frame; chest mass 3.26 kg (SL), CoM and inertia APPROXIMATE (not in the sources) -->
  <link name="body">
    <inertial>
      <origin xyz="0.0 0.0 0.0625" rpy="0.0 0.0 0.0"/>
      <mass value="3.26"/>
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="-0.0175 -0.0555 0.0625" rpy="0 0.749733 -1.87624"/>
      <geometry><cylinder radius="0.02" length="0.170795"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.0175 -0.0555 0.0625" rpy="0 0.749733 -1.87624"/>
      <geometry><cylinder radius="0.02" length="0.170795"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0175 0.0555 0.0625" rpy="0 0.749733 1.87624"/>
      <geometry><cylinder radius="0.02" length="0.170795"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.0175 0.0555 0.0625" rpy="0 0.749733 1.87624"/>
      <geometry><cylinder radius="0.02" length="0.170795"/></geometry>
    </collision>
  </link>
  <!-- DH frame 0 of the right arm (ARM_JOINT[0]) -->
  <link name="r_shoulder_base"/>
  <!-- CHEST row (a = -0.035 m, d = 0.125 m) then ARM_JOINT[0] (alpha = -90 deg, d = -0.111 m) -->
  <joint name="r_shoulder_base_dh" type="fixed">
    <parent link="body"/>
    <child link="r_shoulder_base"/>
    <origin xyz="-0.035 -0.111 0.125" rpy="-1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="r_shoulder_pitch_dh"/>
  <!-- ARM_JOINT[1]: a[i-1] = 0.0 m, alpha[i-1] = 0.0 deg -->
  <joint name="r_shoulder_pitch_dh" type="fixed">
    <parent link="r_shoulder_base"/>
    <child link="r_shoulder_pitch_dh"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <!-- DH frame 1 -->
  <link name="r_shoulder_pitch">
    <inertial>
      <origin xyz="8.28e-05 0.006668 0.006348" rpy="0.0 0.0 0.0"/>
      <mass value="0.21"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.026"/></geometry>
    </visual>
  </link>
  <!-- d[i] = 0.0 m, theta[i] = q1 + 0.0 deg; limits [-90, 150] deg -->
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="r_shoulder_pitch_dh"/>
    <child link="r_shoulder_pitch"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="2.6179938779914944" effort="3.0" velocity="3.0"/>
  </joint>
  <link name="r_shoulder_roll_dh"/>
  <!-- ARM_JOINT[2]: a[i-1] = 0.0 m, alpha[i-1] = 90.0 deg -->
  <joint name="r_shoulder_roll_dh" type="fixed">
    <parent link="r_shoulder_pitch"/>
    <child link="r_shoulder_roll_dh"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <!-- DH frame 2 -->
  <link name="r_shoulder_roll">
    <inertial>
      <origin xyz="-0.000658 -0.04638 -0.003774" rpy="0.0 0.0 0.0"/>
      <mass value="0.234"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.026"/></geometry>
    </visual>
  </link>
  <!-- d[i] = 0.0 m, theta[i] = q2 + 90.0 deg; limits [-95, 0] deg -->
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_roll_dh"/>
    <child link="r_shoulder_roll"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6580627893946132" upper="0.0" effort="3.0" velocity="3.0"/>
  </joint>
  <link name="r_shoulder_torsion_dh">
    <visual>
      <origin xyz="0 0 0.0555" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.111"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0555" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.111"/></geometry>
    </collision>
  </link>
  <!-- ARM_JOINT[3]: a[i-1] = 0.0 m, alpha[i-1] = 90.0 deg -->
  <joint name="r_shoulder_torsion_dh" type="fixed">
    <parent link="r_shoulder_roll"/>
    <child link="r_shoulder_torsion_dh"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <!-- DH frame 3 -->
  <link name="r_shoulder_torsion">
    <inertial>
      <origin xyz="-0.002722 -0.001602 -0.002205" rpy="0.0 0.0 0.0"/>
      <mass value="0.1965"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.026"/></geometry>
    </visual>
  </link>
  <!-- d[i] = 0.111 m, theta[i] = q3 + 90.0 deg; limits [-90, 90] deg -->
  <joint name="r_shoulder_torsion" type="revolute">
    <parent link="r_shoulder_torsion_dh"/>
    <child link="r_shoulder_torsion"/>
    <origin xyz="0.0 0.0 0.111" rpy="0.0 0.0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="3.0" velocity="3.0"/>
  </joint>
  <link name="r_elbow_dh"/>
  <!-- ARM_JOINT[4]: a[i-1] = 0.0 m, alpha[i-1] = 90.0 deg -->
  <joint name="r_elbow_dh" type="fixed">
    <parent link="r_shoulder_torsion"/>
    <child link="r_elbow_dh"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <!-- DH frame 4 -->
  <link name="r_elbow">
    <inertial>
      <origin xyz="0.001002 0.06642 -0.000616" rpy="0.0 0.0 0.0"/>
      <mass value="0.216"/>
      <inertia ixx="0.0004" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0003"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.026"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.0855 0" rpy="0 1.5708 1.5708"/>
      <geometry><cylinder radius="0.02" length="0.171"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.0855 0" rpy="0 1.5708 1.5708"/>
      <geometry><cylinder radius="0.02" length="0.171"/></geometry>
    </collision>
  </link>
  <!-- d[i] = 0.0 m, theta[i] = q4 + 0.0 deg; limits [-114, 0] deg -->
  <joint name="r_elbow" type="revolute">
    <parent link="r_elbow_dh"/>
    <child link="r_elbow"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9896753472735356" upper="0.0" effort="3.0" velocity="3.0"/>
  </joint>
  <!-- end effector, 0.171 m along +y of DH frame 4 (APPROXIMATE) -->
  <link name="r_hand"/>
  <joint name="r_hand_tip" type="fixed">
    <parent link="r_elbow"/>
    <child link="r_hand"/>
    <origin xyz="0.0 0.171 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <!-- DH frame 0 of the left arm (ARM_JOINT[0]) -->
  <link name="l_shoulder_base"/>
  <!-- CHEST row (a = -0.035 m, d = 0.125 m) then ARM_JOINT[0] (alpha = -90 deg, d = 0.111 m) -->
  <joint name="l_shoulder_base_dh" type="fixed">
    <parent link="body"/>
    <child link="l_shoulder_base"/>
    <origin xyz="-0.035 0.111 0.125" rpy="-1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="l_shoulder_pitch_dh"/>
  <!-- ARM_JOINT[1]: a[i-1] = 0.0 m, alpha[i-1] = 0.0 deg -->
  <joint name="l_shoulder_pitch_dh" type="fixed">
    <parent link="l_shoulder_base"/>
    <child link="l_shoulder_pitch_dh"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <!-- DH frame 1 -->
  <link name="l_shoulder_pitch">
    <inertial>
      <origin xyz="-3.64e-05 0.006642 -0.006348" rpy="0.0 0.0 0.0"/>
      <mass value="0.21"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.026"/></geometry>
    </visual>
  </link>
  <!-- d[i] = 0.0 m, theta[i] = q1 + 0.0 deg; limits [-90, 150] deg -->
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="l_shoulder_pitch_dh"/>
    <child link="l_shoulder_pitch"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="2.6179938779914944" effort="3.0" velocity="3.0"/>
  </joint>
  <link name="l_shoulder_roll_dh"/>
  <!-- ARM_JOINT[2]: a[i-1] = 0.0 m, alpha[i-1] = 90.0 deg -->
  <joint name="l_shoulder_roll_dh" type="fixed">
    <parent link="l_shoulder_pitch"/>
    <child link="l_shoulder_roll_dh"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <!-- DH frame 2 -->
  <link name="l_shoulder_roll">
    <inertial>
      <origin xyz="0.000747 -0.04636 -0.003774" rpy="0.0 0.0 0.0"/>
      <mass value="0.234"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.026"/></geometry>
    </visual>
  </link>
  <!-- d[i] = 0.0 m, theta[i] = q2 + 90.0 deg; limits [0, 95] deg -->
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_roll_dh"/>
    <child link="l_shoulder_roll"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.6580627893946132" effort="3.0" velocity="3.0"/>
  </joint>
  <link name="l_shoulder_torsion_dh">
    <visual>
      <origin xyz="0 0 0.0555" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.111"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0555" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.111"/></geometry>
    </collision>
  </link>
  <!-- ARM_JOINT[3]: a[i-1] = 0.0 m, alpha[i-1] = 90.0 deg -->
  <joint name="l_shoulder_torsion_dh" type="fixed">
    <parent link="l_shoulder_roll"/>
    <child link="l_shoulder_torsion_dh"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <!-- DH frame 3 -->
  <link name="l_shoulder_torsion">
    <inertial>
      <origin xyz="-0.00271 0.001602 -0.00209" rpy="0.0 0.0 0.0"/>
      <mass value="0.1965"/>
      <inertia ixx="0.0001" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.026"/></geometry>
    </visual>
  </link>
  <!-- d[i] = 0.111 m, theta[i] = q3 + 90.0 deg; limits [-90, 90] deg -->
  <joint name="l_shoulder_torsion" type="revolute">
    <parent link="l_shoulder_torsion_dh"/>
    <child link="l_shoulder_torsion"/>
    <origin xyz="0.0 0.0 0.111" rpy="0.0 0.0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="3.0" velocity="3.0"/>
  </joint>
  <link name="l_elbow_dh"/>
  <!-- ARM_JOINT[4]: a[i-1] = 0.0 m, alpha[i-1] = 90.0 deg -->
  <joint name="l_elbow_dh" type="fixed">
    <parent link="l_shoulder_torsion"/>
    <child link="l_elbow_dh"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <!-- DH frame 4 -->
  <link name="l_elbow">
    <inertial>
      <origin xyz="0.000962 0.06648 0.000559" rpy="0.0 0.0 0.0"/>
      <mass value="0.216"/>
      <inertia ixx="0.0004" ixy="0.0" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0003"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.026"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.0855 0" rpy="0 1.5708 1.5708"/>
      <geometry><cylinder radius="0.02" length="0.171"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.0855 0" rpy="0 1.5708 1.5708"/>
      <geometry><cylinder radius="0.02" length="0.171"/></geometry>
    </collision>
  </link>
  <!-- d[i] = 0.0 m, theta[i] = q4 + 0.0 deg; limits [-114, 0] deg -->
  <joint name="l_elbow" type="revolute">
    <parent link="l_elbow_dh"/>
    <child link="l_elbow"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9896753472735356" upper="0.0" effort="3.0" velocity="3.0"/>
  </joint>
  <!-- end effector, 0.171 m along +y of DH frame 4 (APPROXIMATE) -->
  <link name="l_hand"/>
  <joint name="l_hand_tip" type="fixed">
    <parent link="l_elbow"/>
    <child link="l_hand"/>
    <origin xyz="0.0 0.171 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
