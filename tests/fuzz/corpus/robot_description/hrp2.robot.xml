<?xml version="1.0"?>
<!--
  Robot description of the HRP-2-like humanoid: what a controller needs beside the URDF.
  Format (version 1), documented in robots/hrp2/README.md. Units SI, angles in radians. Every frame named here
  is a link of the URDF (fixed frames included); contact geometry is given in the contact frame.

  <robot_description name version>
    <urdf file/>                        URDF path, relative to this file
    <contacts>
      <surface name frame link>         a flat contact patch; frame z = 0 is the contact plane, z points
                                        into the robot; link is the moving link that carries the frame
        <rectangle x_min x_max y_min y_max/>   extents of the patch in the frame [m]
        <corner name xyz collision/>    a vertex of the patch in the frame [m] (z = 0) and the name of the
                                        URDF collision sphere that touches the ground there
    <frames>
      <hand side frame/>                end-effector point of each hand
      <torso frame/>                    frame for torso orientation tasks and pushes
      <camera name frame optical_axis/> camera frame; optical_axis names the frame axis it looks along
      <imu frame/>, <force_sensor name frame/>
    <posture name default>              named configuration: base pose plus every actuated joint by name
      <base xyz quaternion_xyzw/>       root link (BODY) origin in the world and its orientation (x, y, z, w)
      <joint name q/>                   one line per joint; all 30 joints must be listed
    <controller_defaults>
      <contact_friction force torsional/>   Coulomb coefficients used in the controller's contact cones
      <com_height value/>                   CoM height of the walking preview model [m]
-->
<robot_description name="hrp2" version="1">
  <urdf file="hrp2.urdf"/>

  <contacts>
    <!-- Sole rectangles about the ankle axis (published, sot-torque-control RIGHT/LEFT_FOOT_SIZES). -->
    <surface name="right_sole" frame="r_sole" link="RLEG_LINK5">
      <rectangle x_min="-0.100" x_max="0.130" y_min="-0.075" y_max="0.056"/>
      <corner name="front_right" xyz=" 0.130 -0.075 0" collision="r_sole_corner_fr"/>
      <corner name="front_left"  xyz=" 0.130  0.056 0" collision="r_sole_corner_fl"/>
      <corner name="back_left"   xyz="-0.100  0.056 0" collision="r_sole_corner_bl"/>
      <corner name="back_right"  xyz="-0.100 -0.075 0" collision="r_sole_corner_br"/>
    </surface>
    <surface name="left_sole" frame="l_sole" link="LLEG_LINK5">
      <rectangle x_min="-0.100" x_max="0.130" y_min="-0.056" y_max="0.075"/>
      <corner name="front_right" xyz=" 0.130 -0.056 0" collision="l_sole_corner_fr"/>
      <corner name="front_left"  xyz=" 0.130  0.075 0" collision="l_sole_corner_fl"/>
      <corner name="back_left"   xyz="-0.100  0.075 0" collision="l_sole_corner_bl"/>
      <corner name="back_right"  xyz="-0.100 -0.056 0" collision="l_sole_corner_br"/>
    </surface>
  </contacts>

  <frames>
    <hand side="right" frame="r_hand"/>
    <hand side="left" frame="l_hand"/>
    <torso frame="torso"/>
    <camera name="head_camera" frame="gaze" optical_axis="x"/>
    <imu frame="imu"/>
    <force_sensor name="right_ankle" frame="r_ankle_ft"/>
    <force_sensor name="left_ankle" frame="l_ankle_ft"/>
  </frames>

  <!-- Published half-sitting (sot-hrp2 hrp2_14/robot.py.in): both soles flat on z = 0. -->
  <posture name="half_sitting" default="true">
    <base xyz="0 0 0.648702" quaternion_xyzw="0 0 0 1"/>
    <joint name="RLEG_JOINT0" q="0"/>          <!-- hip yaw -->
    <joint name="RLEG_JOINT1" q="0"/>          <!-- hip roll -->
    <joint name="RLEG_JOINT2" q="-0.453786"/>  <!-- hip pitch, -26 deg -->
    <joint name="RLEG_JOINT3" q="0.872665"/>   <!-- knee, 50 deg -->
    <joint name="RLEG_JOINT4" q="-0.418879"/>  <!-- ankle pitch, -24 deg -->
    <joint name="RLEG_JOINT5" q="0"/>          <!-- ankle roll -->
    <joint name="LLEG_JOINT0" q="0"/>
    <joint name="LLEG_JOINT1" q="0"/>
    <joint name="LLEG_JOINT2" q="-0.453786"/>
    <joint name="LLEG_JOINT3" q="0.872665"/>
    <joint name="LLEG_JOINT4" q="-0.418879"/>
    <joint name="LLEG_JOINT5" q="0"/>
    <joint name="CHEST_JOINT0" q="0"/>         <!-- chest yaw -->
    <joint name="CHEST_JOINT1" q="0"/>         <!-- chest pitch -->
    <joint name="HEAD_JOINT0" q="0"/>          <!-- head yaw -->
    <joint name="HEAD_JOINT1" q="0"/>          <!-- head pitch -->
    <joint name="RARM_JOINT0" q="0.261799"/>   <!-- shoulder pitch, 15 deg -->
    <joint name="RARM_JOINT1" q="-0.17453"/>   <!-- shoulder roll, -10 deg -->
    <joint name="RARM_JOINT2" q="0"/>          <!-- shoulder yaw -->
    <joint name="RARM_JOINT3" q="-0.523599"/>  <!-- elbow, -30 deg -->
    <joint name="RARM_JOINT4" q="0"/>          <!-- wrist yaw -->
    <joint name="RARM_JOINT5" q="0"/>          <!-- wrist pitch -->
    <joint name="RARM_JOINT6" q="0.1"/>        <!-- gripper -->
    <joint name="LARM_JOINT0" q="0.261799"/>
    <joint name="LARM_JOINT1" q="0.17453"/>
    <joint name="LARM_JOINT2" q="0"/>
    <joint name="LARM_JOINT3" q="-0.523599"/>
    <joint name="LARM_JOINT4" q="0"/>
    <joint name="LARM_JOINT5" q="0"/>
    <joint name="LARM_JOINT6" q="0.1"/>
  </posture>

  <controller_defaults>
    <!-- Published contact model of the HRP-2 controllers (sot-torque-control test_balance_ctrl_sim_conf.py). -->
    <contact_friction force="0.3" torsional="0.1"/>
    <!-- Half-sitting CoM height of this model (HRP-2 controllers use 0.81 standing, 0.814 walking). -->
    <com_height value="0.8145"/>
  </controller_defaults>
</robot_description>
