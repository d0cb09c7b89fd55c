<?xml version="1.0"?>
<!-- Written for the tests (no origin elsewhere): a torso turning about z on a fixed base, and two
     three-joint arms on its shoulders, ending in "left_tool" and "right_tool". -->
<robot name="bimanual">
  <link name="base"><inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="torso"><inertial><origin xyz="0 0 0.2"/><mass value="3"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.02"/></inertial></link>
  <joint name="torso_joint" type="revolute">
    <parent link="base"/><child link="torso"/><origin xyz="0 0 0.8" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="1.5"/>
  </joint>
  <link name="left_shoulder_link"/>
  <joint name="left_mount" type="fixed">
    <parent link="torso"/><child link="left_shoulder_link"/><origin xyz="0.05 0.25 0.4" rpy="-0.3 0 0.2"/>
  </joint>
  <link name="right_shoulder_link"/>
  <joint name="right_mount" type="fixed">
    <parent link="torso"/><child link="right_shoulder_link"/><origin xyz="0.05 -0.25 0.4" rpy="0.3 0 -0.2"/>
  </joint>
  <link name="left_upper"><inertial><origin xyz="0 0 -0.15"/><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.004"/></inertial></link>
  <link name="left_fore"><inertial><origin xyz="0.12 0 0"/><mass value="1.5"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="left_hand"><inertial><origin xyz="0.03 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="left_tool"/>
  <joint name="left_shoulder" type="revolute">
    <parent link="left_shoulder_link"/><child link="left_upper"/><origin xyz="0 0.05 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper"/><child link="left_fore"/><origin xyz="0 0 -0.3" rpy="0 0.4 0"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="40" velocity="2"/>
  </joint>
  <joint name="left_wrist" type="prismatic">
    <parent link="left_fore"/><child link="left_hand"/><origin xyz="0.25 0 0"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-0.1" upper="0.1" effort="20" velocity="0.5"/>
  </joint>
  <joint name="left_tool_joint" type="fixed">
    <parent link="left_hand"/><child link="left_tool"/><origin xyz="0.08 0 0" rpy="0 0 0.5"/>
  </joint>
  <link name="right_upper"><inertial><origin xyz="0 0 -0.15"/><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.004"/></inertial></link>
  <link name="right_fore"><inertial><origin xyz="0.12 0 0"/><mass value="1.5"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="right_hand"><inertial><origin xyz="0.03 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="right_tool"/>
  <joint name="right_shoulder" type="revolute">
    <parent link="right_shoulder_link"/><child link="right_upper"/><origin xyz="0 -0.05 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="right_elbow" type="continuous">
    <parent link="right_upper"/><child link="right_fore"/><origin xyz="0 0 -0.3" rpy="0 0.4 0"/><axis xyz="1 0 0"/>
    <limit effort="40" velocity="2"/>
  </joint>
  <joint name="right_wrist" type="revolute">
    <parent link="right_fore"/><child link="right_hand"/><origin xyz="0.25 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="20" velocity="3"/>
  </joint>
  <joint name="right_tool_joint" type="fixed">
    <parent link="right_hand"/><child link="right_tool"/><origin xyz="0.08 0 0"/>
  </joint>
</robot>
