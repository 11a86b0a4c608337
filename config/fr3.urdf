<?xml version="1.0"?>
<!--
  Franka Research 3 (FR3), kinematics only, with the Franka Hand TCP.

  Written from Franka's published modified-DH (Craig) table, not copied from
  franka_description. Each row i of that table gives a_{i-1}, d_i, alpha_{i-1}, and the
  transform from link i-1 to link i is

      Rot_x(alpha) * Trans_x(a) * Rot_z(q_i) * Trans_z(d).

  Rot_z(q) and Trans_z(d) commute, so this equals

      Trans(a, -d*sin(alpha), d*cos(alpha)) * Rot_x(alpha) * Rot_z(q),

  which is a URDF joint with origin xyz="a  -d*sin(alpha)  d*cos(alpha)",
  rpy="alpha 0 0" and axis "0 0 1". Angles are written out to full f64 precision
  (pi/2 = 1.5707963267948966, pi/4 = 0.7853981633974483) because plain URDF has no
  expressions. The test `kinematics::tests::fk_matches_dh_product` checks this file against
  the DH product numerically.

      joint   a        d       alpha
      1       0        0.333   0
      2       0        0       -pi/2
      3       0        0.316   pi/2
      4       0.0825   0       pi/2
      5      -0.0825   0.384   -pi/2
      6       0        0       pi/2
      7       0.088    0       pi/2
      flange  0        0.107   0        (fixed, fr3_link7 -> fr3_link8)

  Position limits (rad) are those of franka_description for the FR3; velocity limits
  (rad/s) and effort limits (N m) are the FR3 datasheet values.

  The TCP is the Franka Hand's: from the flange, rotate -pi/4 about z, then move 0.1034 m
  along z (SPEC.md, Frames). A probe offset, when there is one, is configured in code on
  top of this frame, not here.

  Links carry no inertia or geometry: this file serves forward/inverse kinematics only.
-->
<robot name="fr3">
  <link name="fr3_link0"/>
  <link name="fr3_link1"/>
  <link name="fr3_link2"/>
  <link name="fr3_link3"/>
  <link name="fr3_link4"/>
  <link name="fr3_link5"/>
  <link name="fr3_link6"/>
  <link name="fr3_link7"/>
  <link name="fr3_link8"/>
  <link name="fr3_hand_tcp"/>

  <!-- 1: a=0, d=0.333, alpha=0 -->
  <joint name="fr3_joint1" type="revolute">
    <parent link="fr3_link0"/>
    <child link="fr3_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7437" upper="2.7437" velocity="2.62" effort="87"/>
  </joint>

  <!-- 2: a=0, d=0, alpha=-pi/2 -->
  <joint name="fr3_joint2" type="revolute">
    <parent link="fr3_link1"/>
    <child link="fr3_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7837" upper="1.7837" velocity="2.62" effort="87"/>
  </joint>

  <!-- 3: a=0, d=0.316, alpha=pi/2: y = -0.316*sin(pi/2) -->
  <joint name="fr3_joint3" type="revolute">
    <parent link="fr3_link2"/>
    <child link="fr3_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9007" upper="2.9007" velocity="2.62" effort="87"/>
  </joint>

  <!-- 4: a=0.0825, d=0, alpha=pi/2 -->
  <joint name="fr3_joint4" type="revolute">
    <parent link="fr3_link3"/>
    <child link="fr3_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0421" upper="-0.1518" velocity="2.62" effort="87"/>
  </joint>

  <!-- 5: a=-0.0825, d=0.384, alpha=-pi/2: y = -0.384*sin(-pi/2) -->
  <joint name="fr3_joint5" type="revolute">
    <parent link="fr3_link4"/>
    <child link="fr3_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8065" upper="2.8065" velocity="5.26" effort="12"/>
  </joint>

  <!-- 6: a=0, d=0, alpha=pi/2 -->
  <joint name="fr3_joint6" type="revolute">
    <parent link="fr3_link5"/>
    <child link="fr3_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.5445" upper="4.5169" velocity="4.18" effort="12"/>
  </joint>

  <!-- 7: a=0.088, d=0, alpha=pi/2 -->
  <joint name="fr3_joint7" type="revolute">
    <parent link="fr3_link6"/>
    <child link="fr3_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0159" upper="3.0159" velocity="5.26" effort="12"/>
  </joint>

  <!-- flange: d=0.107 -->
  <joint name="fr3_joint8" type="fixed">
    <parent link="fr3_link7"/>
    <child link="fr3_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>

  <!-- Franka Hand TCP: Rot_z(-pi/4) then 0.1034 m along z. A translation along z is the
       same before or after a rotation about z, so one origin carries both. -->
  <joint name="fr3_hand_tcp_joint" type="fixed">
    <parent link="fr3_link8"/>
    <child link="fr3_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 -0.7853981633974483"/>
  </joint>
</robot>
