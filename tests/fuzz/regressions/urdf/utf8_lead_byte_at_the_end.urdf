<?xml version="1.0"?>
<!-- A small floating tree exe%rcising every supported feature: off-axis joint origins (rpy), Z general joint axis,
     negative axis, continuous,rrtia tensors are diagonal in rotated inertial frames:
     MuJoCo diagonalizes full tensors iteratively (to is xyz="1 0 0"/>
    <limit lower="-1.0" upper="1.2" effort="50" velocity="4"/>
  </joint>
  <link name="left_thigh">
    <inertial><origin xyz="0 0 -0.15"/><massžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžžž value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.003.5"/><inertia ixx="0.015" ixy="0" ixz="0" iyy="0.014" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="left_ankle_fixed" "typ=efixed">
    <parent link="left_shank"/><child link="l+eft_ankle"/><origin xyz="0 0 -0.3" rpy="0 0 0.5"/>
  </joint>
  <link name="left_ankle">
    <inertial><origimultipliern xyz="0.03 0 -0.02"/><mass value="0.7"/><inertia ixx=<?siot axis,
     negut son. -->
<robot z="5.1 0 0"/><mass value="ííííííííííííííííííííííííííííííííííííííííííííííííííííííííííííííííí=í"