tip
<?xml version="1.0"?>
<robot name="test">
<link name="base"><inertial><origin xyz="0 0 0.1" rpy="0 0.2 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
<link name="l1"><visual><geometry><box size="1 1 1"/></geometry><material name="m"><texture/></material></visual></link>
<link name="tip"/>
<joint name="j0" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3" rpy="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
<joint name="j1" type="prismatic"><parent link="l1"/><child link="tip"/><origin xyz="0 0 0.3" quat_xyzw="0 0 0 1"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>
