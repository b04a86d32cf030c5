<?xml version="1.0"?>
<!-- A full-size humanoid's legs written for tst_urdfhonest (ROS frame: x forward, y left, z up), 59 kg: pelvis 9 kg
     and a torso 30 kg fixed on it, both with their COM 36 mm behind the hips; per leg thigh 6 kg, shank 3 kg, foot
     1 kg. Hips at (0, +-0.1, 0) with yaw and roll brackets (no <inertial>) above the pitch joint; thigh 0.42, shank
     0.42, ankle 0.08 above the sole; foot box 0.22 long from 0.07 behind the ankle to 0.15 ahead. Actuators: hip
     pitch 200 N m, knee 300 N m, ankle 150 N m, 8 rad/s. A robot file keeps the torso's COM height, not its offset:
     dropped, it moves the whole-body COM 39 x 36 / 59 = 23.8 mm forward, 11 % of the 0.22 m sole. -->
<robot name="fullsize">
  <link name="pelvis"><inertial><origin xyz="-0.036 0 0.05"/><mass value="9"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial><collision><origin xyz="0 0 0.08"/><geometry><box size="0.2 0.3 0.16"/></geometry></collision></link>
  <joint name="torso_fixed" type="fixed"><parent link="pelvis"/><child link="torso"/><origin xyz="0 0 0.16"/></joint>
  <link name="torso"><inertial><origin xyz="-0.036 0 0.2"/><mass value="30"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial><collision><origin xyz="0 0 0.25"/><geometry><box size="0.25 0.4 0.5"/></geometry></collision></link>
  <joint name="l_hip_yaw" type="revolute"><parent link="pelvis"/><child link="l_hip_yaw_link"/><origin xyz="0 0.1 0"/><axis xyz="0 0 1"/><limit lower="-0.5" upper="0.5" effort="100" velocity="8"/></joint>
  <link name="l_hip_yaw_link"/>
  <joint name="l_hip_roll" type="revolute"><parent link="l_hip_yaw_link"/><child link="l_hip_roll_link"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="200" velocity="8"/></joint>
  <link name="l_hip_roll_link"/>
  <joint name="l_hip_pitch" type="revolute"><parent link="l_hip_roll_link"/><child link="l_thigh"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="0.8" effort="200" velocity="8"/></joint>
  <link name="l_thigh"><inertial><origin xyz="0 0 -0.18"/><mass value="6"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="l_knee" type="revolute"><parent link="l_thigh"/><child link="l_shank"/><origin xyz="0 0 -0.42"/><axis xyz="0 1 0"/><limit lower="0" upper="2.4" effort="300" velocity="8"/></joint>
  <link name="l_shank"><inertial><origin xyz="0 0 -0.17"/><mass value="3"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="l_ankle_pitch" type="revolute"><parent link="l_shank"/><child link="l_foot"/><origin xyz="0 0 -0.42"/><axis xyz="0 1 0"/><limit lower="-0.8" upper="0.8" effort="150" velocity="8"/></joint>
  <link name="l_foot"><inertial><origin xyz="0.03 0 -0.05"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial><collision><origin xyz="0.04 0 -0.065"/><geometry><box size="0.22 0.12 0.03"/></geometry></collision></link>
  <joint name="r_hip_yaw" type="revolute"><parent link="pelvis"/><child link="r_hip_yaw_link"/><origin xyz="0 -0.1 0"/><axis xyz="0 0 1"/><limit lower="-0.5" upper="0.5" effort="100" velocity="8"/></joint>
  <link name="r_hip_yaw_link"/>
  <joint name="r_hip_roll" type="revolute"><parent link="r_hip_yaw_link"/><child link="r_hip_roll_link"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="200" velocity="8"/></joint>
  <link name="r_hip_roll_link"/>
  <joint name="r_hip_pitch" type="revolute"><parent link="r_hip_roll_link"/><child link="r_thigh"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="0.8" effort="200" velocity="8"/></joint>
  <link name="r_thigh"><inertial><origin xyz="0 0 -0.18"/><mass value="6"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="r_knee" type="revolute"><parent link="r_thigh"/><child link="r_shank"/><origin xyz="0 0 -0.42"/><axis xyz="0 1 0"/><limit lower="0" upper="2.4" effort="300" velocity="8"/></joint>
  <link name="r_shank"><inertial><origin xyz="0 0 -0.17"/><mass value="3"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="r_ankle_pitch" type="revolute"><parent link="r_shank"/><child link="r_foot"/><origin xyz="0 0 -0.42"/><axis xyz="0 1 0"/><limit lower="-0.8" upper="0.8" effort="150" velocity="8"/></joint>
  <link name="r_foot"><inertial><origin xyz="0.03 0 -0.05"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial><collision><origin xyz="0.04 0 -0.065"/><geometry><box size="0.22 0.12 0.03"/></geometry></collision></link>
</robot>
