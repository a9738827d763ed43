<?xml version="1.0"?>
<!--
  Barrett WAM 7-DOF (with wrist), for mimic (robot plugin `wam`).

  Kinematics: Barrett Technology, "WAM Arm User's Manual", D1001 v AH.00 (2008), Sec. 9.2, Table 5
  "7-DOF WAM frame parameters" (= BarrettTechnology/libbarrett config/wam7w.conf, commit
  109faf6066b3961426f95fd9748a028cef5fcf16), standard (Spong) DH, T_i = Rz(q_i) Tz(d_i) Tx(a_i)
  Rx(alpha_i), theta offsets 0:

    i  joint           a_i [m]   alpha_i   d_i [m]
    1  base_yaw        0         -pi/2     0
    2  shoulder_pitch  0          pi/2     0
    3  shoulder_yaw    0.045     -pi/2     0.55
    4  elbow          -0.045      pi/2     0
    5  wrist_yaw       0         -pi/2     0.3
    6  wrist_pitch     0          pi/2     0
    7  palm_yaw        0          0        0.06   (the manual; libbarrett 0.0609)

  Each row is written as a revolute joint about z of DH frame i-1 (origin identity) and a fixed
  joint <name>_dh from there to DH frame i (xyz = (a, 0, d), rpy = (alpha, 0, 0)), so the link
  wam_link_<i> is Barrett's DH frame i and carries its inertia as Barrett gives it. At q = 0 the arm
  points straight up and the tool plate is at (0, 0, 0.91) m in wam_base (DH frame 0, on the
  base-yaw axis at shoulder height; jhu-lcsr/barrett_model puts it 0.346 m above its base_link).

  Joint limits: the manual's Table 6 (mechanical stops) in radians. Efforts [N m]: the
  jhu-lcsr/barrett_model URDF (commit b58cf4c0fbb0cd32fc0e8729f10a3d57d52715fc). Velocity limits
  are not in these sources: 3 rad/s is a nominal bound chosen for mimic, not Barrett's figure.

  Dynamics: libbarrett config/wam7w.conf, dynamics.moving, "From inertial specifications Sept
  2008": mass, centre of mass and inertia (about the centre of mass, axes of DH frame i) of link i
  in DH frame i.

  Geometry for visual and collision: simple shapes, not the robot's meshes: a cylinder of radius
  0.04 m along every joint's origin offset (on the joint's parent link) and, for the eye only, a
  sphere at every movable joint. The collision cylinders carry no mass (MuJoCo is told not to
  infer inertia from them) and contacts are off in mimic's simulation.
-->
<robot name="wam">
  <!-- DH frame 0 -->
  <link name="wam_base"/>
  <link name="wam_base_yaw_joint">
    <visual>
      <geometry><sphere radius="0.052"/></geometry>
    </visual>
  </link>
  <!-- joint 1: q_1 about z of DH frame 0 -->
  <joint name="base_yaw" type="revolute">
    <parent link="wam_base"/>
    <child link="wam_base_yaw_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="60.0" velocity="3.0"/>
  </joint>
  <!-- DH frame 1 (Barrett link 1) -->
  <link name="wam_link_1">
    <inertial>
      <origin xyz="-0.00443 0.12189 -0.00066" rpy="0.0 0.0 0.0"/>
      <mass value="10.7677"/>
      <inertia ixx="0.13488033" ixy="-0.00213041" ixz="-0.00012485" iyy="0.11328369" iyz="0.00068555" izz="0.0904633"/>
    </inertial>
  </link>
  <!-- DH row 1: a = 0 m, alpha = -0.5 pi, d = 0 m -->
  <joint name="base_yaw_dh" type="fixed">
    <parent link="wam_base_yaw_joint"/>
    <child link="wam_link_1"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="wam_shoulder_pitch_joint">
    <visual>
      <geometry><sphere radius="0.052"/></geometry>
    </visual>
  </link>
  <!-- joint 2: q_2 about z of DH frame 1 -->
  <joint name="shoulder_pitch" type="revolute">
    <parent link="wam_link_1"/>
    <child link="wam_shoulder_pitch_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="60.0" velocity="3.0"/>
  </joint>
  <!-- DH frame 2 (Barrett link 2) -->
  <link name="wam_link_2">
    <inertial>
      <origin xyz="-0.00237 0.03106 0.01542" rpy="0.0 0.0 0.0"/>
      <mass value="3.8749"/>
      <inertia ixx="0.02140958" ixy="0.00027172" ixz="2.461e-05" iyy="0.01377875" iyz="-0.0018192" izz="0.01558906"/>
    </inertial>
  </link>
  <!-- DH row 2: a = 0 m, alpha = 0.5 pi, d = 0 m -->
  <joint name="shoulder_pitch_dh" type="fixed">
    <parent link="wam_shoulder_pitch_joint"/>
    <child link="wam_link_2"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="wam_shoulder_yaw_joint">
    <visual>
      <geometry><sphere radius="0.052"/></geometry>
    </visual>
    <visual>
      <origin xyz="0.0225 0 0.275" rpy="0 0.0816363 0"/>
      <geometry><cylinder radius="0.04" length="0.551838"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0225 0 0.275" rpy="0 0.0816363 0"/>
      <geometry><cylinder radius="0.04" length="0.551838"/></geometry>
    </collision>
  </link>
  <!-- joint 3: q_3 about z of DH frame 2 -->
  <joint name="shoulder_yaw" type="revolute">
    <parent link="wam_link_2"/>
    <child link="wam_shoulder_yaw_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="45.0" velocity="3.0"/>
  </joint>
  <!-- DH frame 3 (Barrett link 3) -->
  <link name="wam_link_3">
    <inertial>
      <origin xyz="-0.03826 0.20751 3e-05" rpy="0.0 0.0 0.0"/>
      <mass value="1.8023"/>
      <inertia ixx="0.05911077" ixy="-0.00249612" ixz="7.38e-06" iyy="0.0032455" iyz="-1.767e-05" izz="0.05927043"/>
    </inertial>
  </link>
  <!-- DH row 3: a = 0.045 m, alpha = -0.5 pi, d = 0.55 m -->
  <joint name="shoulder_yaw_dh" type="fixed">
    <parent link="wam_shoulder_yaw_joint"/>
    <child link="wam_link_3"/>
    <origin xyz="0.045 0.0 0.55" rpy="-1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="wam_elbow_joint">
    <visual>
      <geometry><sphere radius="0.052"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.0225 0 0" rpy="0 1.5708 3.14159"/>
      <geometry><cylinder radius="0.04" length="0.045"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.0225 0 0" rpy="0 1.5708 3.14159"/>
      <geometry><cylinder radius="0.04" length="0.045"/></geometry>
    </collision>
  </link>
  <!-- joint 4: q_4 about z of DH frame 3 -->
  <joint name="elbow" type="revolute">
    <parent link="wam_link_3"/>
    <child link="wam_elbow_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="3.1" effort="30.0" velocity="3.0"/>
  </joint>
  <!-- DH frame 4 (Barrett link 4) -->
  <link name="wam_link_4">
    <inertial>
      <origin xyz="0.00553408 6.822e-05 0.11927695" rpy="0.0 0.0 0.0"/>
      <mass value="2.17266212"/>
      <inertia ixx="0.01067491" ixy="4.503e-05" ixz="-0.00135557" iyy="0.01058659" iyz="-0.00011002" izz="0.00282036"/>
    </inertial>
  </link>
  <!-- DH row 4: a = -0.045 m, alpha = 0.5 pi, d = 0 m -->
  <joint name="elbow_dh" type="fixed">
    <parent link="wam_elbow_joint"/>
    <child link="wam_link_4"/>
    <origin xyz="-0.045 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="wam_wrist_yaw_joint">
    <visual>
      <geometry><sphere radius="0.052"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <!-- joint 5: q_5 about z of DH frame 4 -->
  <joint name="wrist_yaw" type="revolute">
    <parent link="wam_link_4"/>
    <child link="wam_wrist_yaw_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.76" upper="1.24" effort="10.0" velocity="3.0"/>
  </joint>
  <!-- DH frame 5 (Barrett link 5) -->
  <link name="wam_link_5">
    <inertial>
      <origin xyz="5.483e-05 0.02886286 0.00148493" rpy="0.0 0.0 0.0"/>
      <mass value="0.35655692"/>
      <inertia ixx="0.00037112" ixy="-8e-08" ixz="-3e-08" iyy="0.00019434" iyz="-1.613e-05" izz="0.00038209"/>
    </inertial>
  </link>
  <!-- DH row 5: a = 0 m, alpha = -0.5 pi, d = 0.3 m -->
  <joint name="wrist_yaw_dh" type="fixed">
    <parent link="wam_wrist_yaw_joint"/>
    <child link="wam_link_5"/>
    <origin xyz="0.0 0.0 0.3" rpy="-1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="wam_wrist_pitch_joint">
    <visual>
      <geometry><sphere radius="0.052"/></geometry>
    </visual>
  </link>
  <!-- joint 6: q_6 about z of DH frame 5 -->
  <joint name="wrist_pitch" type="revolute">
    <parent link="wam_link_5"/>
    <child link="wam_wrist_pitch_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10.0" velocity="3.0"/>
  </joint>
  <!-- DH frame 6 (Barrett link 6) -->
  <link name="wam_link_6">
    <inertial>
      <origin xyz="-5.923e-05 -0.01686123 0.02419052" rpy="0.0 0.0 0.0"/>
      <mass value="0.40915886"/>
      <inertia ixx="0.00054889" ixy="1.9e-07" ixz="-1e-07" iyy="0.00023846" iyz="-4.43e-05" izz="0.00045133"/>
    </inertial>
  </link>
  <!-- DH row 6: a = 0 m, alpha = 0.5 pi, d = 0 m -->
  <joint name="wrist_pitch_dh" type="fixed">
    <parent link="wam_wrist_pitch_joint"/>
    <child link="wam_link_6"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
  </joint>
  <link name="wam_palm_yaw_joint">
    <visual>
      <geometry><sphere radius="0.052"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>
  <!-- joint 7: q_7 about z of DH frame 6 -->
  <joint name="palm_yaw" type="revolute">
    <parent link="wam_link_6"/>
    <child link="wam_palm_yaw_joint"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="10.0" velocity="3.0"/>
  </joint>
  <!-- DH frame 7 (Barrett link 7) -->
  <link name="wam_link_7">
    <inertial>
      <origin xyz="0.00014836 7.252e-05 -0.00335185" rpy="0.0 0.0 0.0"/>
      <mass value="0.0754827"/>
      <inertia ixx="3.911e-05" ixy="1.9e-07" ixz="0.0" iyy="3.877e-05" iyz="0.0" izz="7.614e-05"/>
    </inertial>
  </link>
  <!-- DH row 7: a = 0 m, alpha = 0.0 pi, d = 0.06 m -->
  <joint name="palm_yaw_dh" type="fixed">
    <parent link="wam_palm_yaw_joint"/>
    <child link="wam_link_7"/>
    <origin xyz="0.0 0.0 0.06" rpy="0.0 0.0 0.0"/>
  </joint>
  <!-- the tool plate: DH frame 7 itself (libbarrett toolplate = identity) -->
  <link name="wam_tool"/>
  <joint name="tool_plate" type="fixed">
    <parent link="wam_link_7"/>
    <child link="wam_tool"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <!-- A table-tennis racket on the tool plate (Sec. V): the blade's centre 0.25 m out along the
       tool's z axis, its face normal along the tool's x. Chosen for mimic (the paper gives no
       dimensions): a kinematic frame only, no mass. -->
  <link name="wam_racket">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.075" length="0.01"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.1"/></geometry>
    </visual>
  </link>
  <joint name="racket_mount" type="fixed">
    <parent link="wam_tool"/>
    <child link="wam_racket"/>
    <origin xyz="0.0 0.0 0.25" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
