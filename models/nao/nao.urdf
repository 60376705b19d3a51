<?xml version="1.0"?>
<!-- Written by drake_cpg.nao.urdf from nao_h25_v50.yaml; do not edit by hand. -->
<robot name="nao" xmlns:drake="http://drake.mit.edu">
  <link name="Neck">
    <inertial>
      <origin xyz="-1e-05 0 -0.02742" rpy="0 0 0"/>
      <mass value="0.07842"/>
      <inertia ixx="1.60324e-05" ixy="1.57e-09" ixz="3.16276e-09" iyy="1.70394e-05" iyz="-5.295e-08" izz="5.53372e-06"/>
    </inertial>
    <visual name="Neck_visual0">
      <origin xyz="0 0 -0.012" rpy="0 0 0"/>
      <geometry><drake:capsule radius="0.014" length="0.02"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="Head">
    <inertial>
      <origin xyz="-0.00112 0 0.05258" rpy="0 0 0"/>
      <mass value="0.60533"/>
      <inertia ixx="0.000957766" ixy="8.78814e-06" ixz="5.33702e-06" iyy="0.000816836" iyz="-2.99579e-05" izz="0.000984976"/>
    </inertial>
    <visual name="Head_visual0">
      <origin xyz="-0.004 0 0.055" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <visual name="Head_visual1">
      <origin xyz="0.05871 0 0.06364" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
    <visual name="Head_visual2">
      <origin xyz="0.05071 0 0.01774" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
    <visual name="Head_visual3">
      <origin xyz="0.045 0.028 0.047" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material><color rgba="0.95 0.5 0.1 1"/></material>
    </visual>
    <visual name="Head_visual4">
      <origin xyz="0.045 -0.028 0.047" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material><color rgba="0.95 0.5 0.1 1"/></material>
    </visual>
    <collision name="head_collision">
      <origin xyz="-0.004 0 0.055" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="LPelvis">
    <inertial>
      <origin xyz="-0.00781 -0.01114 0.02661" rpy="0 0 0"/>
      <mass value="0.06981"/>
      <inertia ixx="2.3407e-05" ixy="1.07922e-06" ixz="-1.76003e-06" iyy="4.76355e-05" iyz="2.76058e-06" izz="4.97021e-05"/>
    </inertial>
    <visual name="LPelvis_visual0">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="LHip">
    <inertial>
      <origin xyz="-0.01549 0.00029 -0.00515" rpy="0 0 0"/>
      <mass value="0.14053"/>
      <inertia ixx="2.38445e-05" ixy="-6.53605e-07" ixz="7.12893e-06" iyy="6.08246e-05" iyz="-2.14072e-07" izz="5.43691e-05"/>
    </inertial>
    <visual name="LHip_visual0">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="LThigh">
    <inertial>
      <origin xyz="0.00138 0.00221 -0.05373" rpy="0 0 0"/>
      <mass value="0.38968"/>
      <inertia ixx="0.000509844" ixy="2.11296e-06" ixz="5.64129e-05" iyy="0.000465358" iyz="-7.91029e-06" izz="0.000301098"/>
    </inertial>
    <visual name="LThigh_visual0">
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><drake:capsule radius="0.029" length="0.06"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
  </link>
  <link name="LTibia">
    <inertial>
      <origin xyz="0.00453 0.00225 -0.04936" rpy="0 0 0"/>
      <mass value="0.30142"/>
      <inertia ixx="0.000446171" ixy="3.70584e-06" ixz="-3.09008e-05" iyy="0.000388084" iyz="6.01953e-06" izz="0.000185516"/>
    </inertial>
    <visual name="LTibia_visual0">
      <origin xyz="0 0 -0.052" rpy="0 0 0"/>
      <geometry><drake:capsule radius="0.026" length="0.065"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <visual name="LTibia_visual1">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="LAnklePitch">
    <inertial>
      <origin xyz="0.00045 0.00029 0.00685" rpy="0 0 0"/>
      <mass value="0.13416"/>
      <inertia ixx="3.22034e-05" ixy="-8.83212e-09" ixz="4.27549e-06" iyy="6.7943e-05" iyz="2.84849e-07" izz="5.48269e-05"/>
    </inertial>
    <visual name="LAnklePitch_visual0">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="l_ankle">
    <inertial>
      <origin xyz="0.02542 0.0033 -0.03239" rpy="0 0 0"/>
      <mass value="0.17184"/>
      <inertia ixx="8.72911e-05" ixy="8.71925e-06" ixz="-2.10563e-06" iyy="0.000353024" iyz="3.73459e-07" izz="0.000412846"/>
    </inertial>
    <visual name="l_ankle_visual0">
      <origin xyz="0.005 0 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.055 0.05 0.03"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <visual name="l_ankle_visual1">
      <origin xyz="0.02 0 -0.037" rpy="0 0 0"/>
      <geometry><box size="0.16 0.088 0.012"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <collision name="LFsrFL_collision">
      <origin xyz="0.07025 0.0299 -0.04011" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="LFsrFL_rim_collision">
      <origin xyz="0.095 0.039 -0.03911" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="LFsrFR_collision">
      <origin xyz="0.07025 -0.0231 -0.04011" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="LFsrFR_rim_collision">
      <origin xyz="0.095 -0.039 -0.03911" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="LFsrRL_collision">
      <origin xyz="-0.03025 0.0299 -0.04011" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="LFsrRL_rim_collision">
      <origin xyz="-0.055 0.039 -0.03911" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="LFsrRR_collision">
      <origin xyz="-0.02965 -0.0191 -0.04011" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="LFsrRR_rim_collision">
      <origin xyz="-0.055 -0.039 -0.03911" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
  </link>
  <link name="RPelvis">
    <inertial>
      <origin xyz="-0.00781 0.01114 0.02661" rpy="0 0 0"/>
      <mass value="0.06981"/>
      <inertia ixx="3.18766e-05" ixy="-1.07152e-06" ixz="-1.77295e-06" iyy="5.18361e-05" iyz="-7.00664e-06" izz="5.39657e-05"/>
    </inertial>
    <visual name="RPelvis_visual0">
      <origin xyz="0 -0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.018"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="RHip">
    <inertial>
      <origin xyz="-0.01549 -0.00029 -0.00515" rpy="0 0 0"/>
      <mass value="0.14053"/>
      <inertia ixx="2.38475e-05" ixy="6.12085e-07" ixz="7.10235e-06" iyy="6.0824e-05" iyz="2.12392e-07" izz="5.43727e-05"/>
    </inertial>
    <visual name="RHip_visual0">
      <origin xyz="0 -0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="RThigh">
    <inertial>
      <origin xyz="0.00138 -0.00221 -0.05373" rpy="0 0 0"/>
      <mass value="0.38968"/>
      <inertia ixx="0.000510607" ixy="-2.02799e-06" ixz="5.69893e-05" iyy="0.0004665" iyz="7.09563e-06" izz="0.000301333"/>
    </inertial>
    <visual name="RThigh_visual0">
      <origin xyz="0 -0 -0.05" rpy="0 0 0"/>
      <geometry><drake:capsule radius="0.029" length="0.06"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
  </link>
  <link name="RTibia">
    <inertial>
      <origin xyz="0.00453 -0.00225 -0.04936" rpy="0 0 0"/>
      <mass value="0.30142"/>
      <inertia ixx="0.000446921" ixy="-3.96872e-06" ixz="-3.94009e-05" iyy="0.000387711" iyz="-5.00034e-06" izz="0.000183741"/>
    </inertial>
    <visual name="RTibia_visual0">
      <origin xyz="0 -0 -0.052" rpy="0 0 0"/>
      <geometry><drake:capsule radius="0.026" length="0.065"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <visual name="RTibia_visual1">
      <origin xyz="0 -0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="RAnklePitch">
    <inertial>
      <origin xyz="0.00045 -0.00029 0.00685" rpy="0 0 0"/>
      <mass value="0.13416"/>
      <inertia ixx="3.22017e-05" ixy="4.68321e-08" ixz="4.28821e-06" iyy="6.79885e-05" iyz="-2.71089e-07" izz="5.48747e-05"/>
    </inertial>
    <visual name="RAnklePitch_visual0">
      <origin xyz="0 -0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="r_ankle">
    <inertial>
      <origin xyz="0.02542 -0.0033 -0.03239" rpy="0 0 0"/>
      <mass value="0.17184"/>
      <inertia ixx="8.71513e-05" ixy="-8.53992e-06" ixz="-2.35184e-06" iyy="0.000352156" iyz="-4.81708e-07" izz="0.000412125"/>
    </inertial>
    <visual name="r_ankle_visual0">
      <origin xyz="0.005 -0 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.055 0.05 0.03"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <visual name="r_ankle_visual1">
      <origin xyz="0.02 -0 -0.037" rpy="0 0 0"/>
      <geometry><box size="0.16 0.088 0.012"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <collision name="RFsrFL_collision">
      <origin xyz="0.07025 0.0231 -0.04011" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="RFsrFL_rim_collision">
      <origin xyz="0.095 0.039 -0.03911" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="RFsrFR_collision">
      <origin xyz="0.07025 -0.0299 -0.04011" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="RFsrFR_rim_collision">
      <origin xyz="0.095 -0.039 -0.03911" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="RFsrRL_collision">
      <origin xyz="-0.03025 0.0191 -0.04011" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="RFsrRL_rim_collision">
      <origin xyz="-0.055 0.039 -0.03911" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="RFsrRR_collision">
      <origin xyz="-0.02965 -0.0299 -0.04011" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
    <collision name="RFsrRR_rim_collision">
      <origin xyz="-0.055 -0.039 -0.03911" rpy="0 0 0"/>
      <geometry><sphere radius="0.005"/></geometry>
    </collision>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="-0.00413 0 0.04342" rpy="0 0 0"/>
      <mass value="1.04956"/>
      <inertia ixx="0.00308361" ixy="1.43116e-05" ixz="-3.30211e-05" iyy="0.0028835" iyz="-2.70793e-05" izz="0.0015924"/>
    </inertial>
    <visual name="torso_visual0">
      <origin xyz="-0.008 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.075 0.12 0.17"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <visual name="torso_visual1">
      <origin xyz="0.03 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.012 0.06 0.06"/></geometry>
      <material><color rgba="0.15 0.35 0.75 1"/></material>
    </visual>
    <collision name="torso_collision">
      <origin xyz="-0.008 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.075 0.12 0.17"/></geometry>
    </collision>
  </link>
  <link name="LShoulder">
    <inertial>
      <origin xyz="-0.00165 -0.02663 0.00014" rpy="0 0 0"/>
      <mass value="0.09304"/>
      <inertia ixx="1.83025e-05" ixy="2.06011e-06" ixz="1.88776e-09" iyy="1.39005e-05" iyz="-3.66592e-07" izz="2.01862e-05"/>
    </inertial>
    <visual name="LShoulder_visual0">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="LBicep">
    <inertial>
      <origin xyz="0.02455 0.00563 0.0033" rpy="0 0 0"/>
      <mass value="0.15777"/>
      <inertia ixx="8.7181e-05" ixy="-2.53381e-05" ixz="-1.4213e-05" iyy="0.000274712" iyz="4.71439e-07" izz="0.000241812"/>
    </inertial>
    <visual name="LBicep_visual0">
      <origin xyz="0.055 0 0" rpy="0 1.57079633 0"/>
      <geometry><drake:capsule radius="0.024" length="0.07"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
  </link>
  <link name="LElbow">
    <inertial>
      <origin xyz="-0.02744 0 -0.00014" rpy="0 0 0"/>
      <mass value="0.06483"/>
      <inertia ixx="5.59588e-06" ixy="4.21e-09" ixz="2.92241e-07" iyy="2.66179e-05" iyz="-1.84e-09" izz="2.76294e-05"/>
    </inertial>
    <visual name="LElbow_visual0">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="LForeArm">
    <inertial>
      <origin xyz="0.02556 0.00281 0.00076" rpy="0 0 0"/>
      <mass value="0.07761"/>
      <inertia ixx="2.46746e-05" ixy="3.23152e-06" ixz="1.58221e-06" iyy="3.83837e-05" iyz="1.39194e-07" izz="3.59708e-05"/>
    </inertial>
    <visual name="LForeArm_visual0">
      <origin xyz="0.03 0 0" rpy="0 1.57079633 0"/>
      <geometry><drake:capsule radius="0.021" length="0.03"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
  </link>
  <link name="l_wrist">
    <inertial>
      <origin xyz="0.03434 -0.00088 0.00308" rpy="0 0 0"/>
      <mass value="0.18533"/>
      <inertia ixx="6.86477e-05" ixy="1.15465e-07" ixz="-2.87254e-06" iyy="0.000135756" iyz="2.67539e-06" izz="0.000133228"/>
    </inertial>
    <visual name="l_wrist_visual0">
      <origin xyz="0.045 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.028 0.045"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <visual name="l_wrist_visual1">
      <origin xyz="0.075 0 -0.01" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="l_gripper">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1.1e-09" ixy="0" ixz="0" iyy="1.1e-09" iyz="0" izz="1.1e-09"/>
    </inertial>
  </link>
  <link name="RShoulder">
    <inertial>
      <origin xyz="-0.00165 0.02663 0.00014" rpy="0 0 0"/>
      <mass value="0.09304"/>
      <inertia ixx="1.83025e-05" ixy="-2.06011e-06" ixz="1.88776e-09" iyy="1.39005e-05" iyz="3.66592e-07" izz="2.01862e-05"/>
    </inertial>
    <visual name="RShoulder_visual0">
      <origin xyz="0 -0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="RBicep">
    <inertial>
      <origin xyz="0.02455 -0.00563 0.0033" rpy="0 0 0"/>
      <mass value="0.15777"/>
      <inertia ixx="0.000103401" ixy="5.48849e-05" ixz="-1.32643e-05" iyy="0.00027077" iyz="9.16707e-06" izz="0.000254529"/>
    </inertial>
    <visual name="RBicep_visual0">
      <origin xyz="0.055 -0 0" rpy="0 1.57079633 0"/>
      <geometry><drake:capsule radius="0.024" length="0.07"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
  </link>
  <link name="RElbow">
    <inertial>
      <origin xyz="-0.02744 0 -0.00014" rpy="0 0 0"/>
      <mass value="0.06483"/>
      <inertia ixx="5.59588e-06" ixy="4.21e-09" ixz="2.92241e-07" iyy="2.66179e-05" iyz="-1.84e-09" izz="2.76294e-05"/>
    </inertial>
    <visual name="RElbow_visual0">
      <origin xyz="0 -0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="RForeArm">
    <inertial>
      <origin xyz="0.02556 -0.00281 0.00076" rpy="0 0 0"/>
      <mass value="0.07761"/>
      <inertia ixx="2.47331e-05" ixy="-3.2418e-06" ixz="9.06451e-07" iyy="3.84719e-05" iyz="-1.38804e-07" izz="3.59319e-05"/>
    </inertial>
    <visual name="RForeArm_visual0">
      <origin xyz="0.03 -0 0" rpy="0 1.57079633 0"/>
      <geometry><drake:capsule radius="0.021" length="0.03"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
  </link>
  <link name="r_wrist">
    <inertial>
      <origin xyz="0.03434 0.00088 0.00308" rpy="0 0 0"/>
      <mass value="0.18533"/>
      <inertia ixx="6.86477e-05" ixy="1.13165e-05" ixz="-2.87254e-06" iyy="0.000135756" iyz="3.68003e-06" izz="0.000133228"/>
    </inertial>
    <visual name="r_wrist_visual0">
      <origin xyz="0.045 -0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.028 0.045"/></geometry>
      <material><color rgba="0.93 0.93 0.92 1"/></material>
    </visual>
    <visual name="r_wrist_visual1">
      <origin xyz="0.075 -0 -0.01" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material><color rgba="0.35 0.36 0.38 1"/></material>
    </visual>
  </link>
  <link name="r_gripper">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2e-06"/>
      <inertia ixx="1.1e-09" ixy="0" ixz="0" iyy="1.1e-09" iyz="0" izz="1.1e-09"/>
    </inertial>
  </link>
  <joint name="HeadYaw" type="revolute">
    <parent link="torso"/>
    <child link="Neck"/>
    <origin xyz="0 0 0.1265" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.08567" upper="2.08567" effort="1.8152616" velocity="8.26797"/>
    <dynamics damping="0.218895043"/>
  </joint>
  <joint name="HeadPitch" type="revolute">
    <parent link="Neck"/>
    <child link="Head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.671952" upper="0.514872" effort="2.0924976" velocity="7.19407"/>
    <dynamics damping="0.290862293"/>
  </joint>
  <joint name="LHipYawPitch" type="revolute">
    <parent link="torso"/>
    <child link="LPelvis"/>
    <origin xyz="0 0.05 -0.085" rpy="0 0 0"/>
    <axis xyz="0 0.707106 -0.707106"/>
    <limit lower="-1.14529" upper="0.740718" effort="9.58188" velocity="4.16174"/>
    <dynamics damping="2.30237413"/>
  </joint>
  <joint name="LHipRoll" type="revolute">
    <parent link="LPelvis"/>
    <child link="LHip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.379435" upper="0.79046" effort="9.58188" velocity="4.16174"/>
    <dynamics damping="2.30237413"/>
  </joint>
  <joint name="LHipPitch" type="revolute">
    <parent link="LHip"/>
    <child link="LThigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.53589" upper="0.48398" effort="6.22846" velocity="6.40239"/>
    <dynamics damping="0.972827417"/>
  </joint>
  <joint name="LKneePitch" type="revolute">
    <parent link="LThigh"/>
    <child link="LTibia"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0923279" upper="2.11255" effort="6.22846" velocity="6.40239"/>
    <dynamics damping="0.972827417"/>
  </joint>
  <joint name="LAnklePitch" type="revolute">
    <parent link="LTibia"/>
    <child link="LAnklePitch"/>
    <origin xyz="0 0 -0.1029" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.18944" upper="0.922581" effort="6.22846" velocity="6.40239"/>
    <dynamics damping="0.972827417"/>
  </joint>
  <joint name="LAnkleRoll" type="revolute">
    <parent link="LAnklePitch"/>
    <child link="l_ankle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.397761" upper="0.768992" effort="9.58188" velocity="4.16174"/>
    <dynamics damping="2.30237413"/>
  </joint>
  <joint name="RHipYawPitch" type="revolute">
    <parent link="torso"/>
    <child link="RPelvis"/>
    <origin xyz="0 -0.05 -0.085" rpy="0 0 0"/>
    <axis xyz="0 0.707106 0.707106"/>
    <limit lower="-1.14529" upper="0.740718" effort="3.348" velocity="4.16174"/>
    <mimic joint="LHipYawPitch" multiplier="1" offset="0"/>
  </joint>
  <joint name="RHipRoll" type="revolute">
    <parent link="RPelvis"/>
    <child link="RHip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.79046" upper="0.379435" effort="9.58188" velocity="4.16174"/>
    <dynamics damping="2.30237413"/>
  </joint>
  <joint name="RHipPitch" type="revolute">
    <parent link="RHip"/>
    <child link="RThigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.53589" upper="0.48398" effort="6.22846" velocity="6.40239"/>
    <dynamics damping="0.972827417"/>
  </joint>
  <joint name="RKneePitch" type="revolute">
    <parent link="RThigh"/>
    <child link="RTibia"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0923279" upper="2.11255" effort="6.22846" velocity="6.40239"/>
    <dynamics damping="0.972827417"/>
  </joint>
  <joint name="RAnklePitch" type="revolute">
    <parent link="RTibia"/>
    <child link="RAnklePitch"/>
    <origin xyz="0 0 -0.1029" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.1863" upper="0.932006" effort="6.22846" velocity="6.40239"/>
    <dynamics damping="0.972827417"/>
  </joint>
  <joint name="RAnkleRoll" type="revolute">
    <parent link="RAnklePitch"/>
    <child link="r_ankle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.768992" upper="0.397761" effort="9.58188" velocity="4.16174"/>
    <dynamics damping="2.30237413"/>
  </joint>
  <joint name="LShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="LShoulder"/>
    <origin xyz="0 0.098 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.08567" upper="2.08567" effort="1.8152616" velocity="8.26797"/>
    <dynamics damping="0.218895043"/>
  </joint>
  <joint name="LShoulderRoll" type="revolute">
    <parent link="LShoulder"/>
    <child link="LBicep"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.314159" upper="1.32645" effort="2.0924976" velocity="7.19407"/>
    <dynamics damping="0.290862293"/>
  </joint>
  <joint name="LElbowYaw" type="revolute">
    <parent link="LBicep"/>
    <child link="LElbow"/>
    <origin xyz="0.105 0.015 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.08567" upper="2.08567" effort="1.8152616" velocity="8.26797"/>
    <dynamics damping="0.218895043"/>
  </joint>
  <joint name="LElbowRoll" type="revolute">
    <parent link="LElbow"/>
    <child link="LForeArm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.54462" upper="-0.0349066" effort="2.0924976" velocity="7.19407"/>
    <dynamics damping="0.290862293"/>
  </joint>
  <joint name="LWristYaw" type="revolute">
    <parent link="LForeArm"/>
    <child link="l_wrist"/>
    <origin xyz="0.05595 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.82387" upper="1.82387" effort="0.6113688" velocity="24.6229"/>
    <dynamics damping="0.0248292745"/>
  </joint>
  <joint name="LHand" type="revolute">
    <parent link="l_wrist"/>
    <child link="l_gripper"/>
    <origin xyz="0.05775 0 -0.01231" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1" effort="0.292" velocity="8.33"/>
    <dynamics damping="0.0350540216"/>
  </joint>
  <joint name="RShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="RShoulder"/>
    <origin xyz="0 -0.098 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.08567" upper="2.08567" effort="1.8152616" velocity="8.26797"/>
    <dynamics damping="0.218895043"/>
  </joint>
  <joint name="RShoulderRoll" type="revolute">
    <parent link="RShoulder"/>
    <child link="RBicep"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.32645" upper="0.314159" effort="2.0924976" velocity="7.19407"/>
    <dynamics damping="0.290862293"/>
  </joint>
  <joint name="RElbowYaw" type="revolute">
    <parent link="RBicep"/>
    <child link="RElbow"/>
    <origin xyz="0.105 -0.015 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.08567" upper="2.08567" effort="1.8152616" velocity="8.26797"/>
    <dynamics damping="0.218895043"/>
  </joint>
  <joint name="RElbowRoll" type="revolute">
    <parent link="RElbow"/>
    <child link="RForeArm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0349066" upper="1.54462" effort="2.0924976" velocity="7.19407"/>
    <dynamics damping="0.290862293"/>
  </joint>
  <joint name="RWristYaw" type="revolute">
    <parent link="RForeArm"/>
    <child link="r_wrist"/>
    <origin xyz="0.05595 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.82387" upper="1.82387" effort="0.6113688" velocity="24.6229"/>
    <dynamics damping="0.0248292745"/>
  </joint>
  <joint name="RHand" type="revolute">
    <parent link="r_wrist"/>
    <child link="r_gripper"/>
    <origin xyz="0.05775 0 -0.01213" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1" effort="0.292" velocity="8.33"/>
    <dynamics damping="0.0350540216"/>
  </joint>
  <frame name="gaze" link="Head" xyz="0.05871 0 0.06364" rpy="0 0 0"/>
  <frame name="l_sole" link="l_ankle" xyz="0 0 -0.04511" rpy="0 0 0"/>
  <frame name="r_sole" link="r_ankle" xyz="0 0 -0.04511" rpy="0 0 0"/>
  <frame name="LFootBumperRight_frame" link="l_ankle" xyz="0.0876 -0.014 -0.0353" rpy="0 0 0"/>
  <frame name="RFsrRL_frame" link="r_ankle" xyz="-0.03025 0.0191 -0.04511" rpy="0 0 0"/>
  <frame name="CameraBottom_optical_frame" link="Head" xyz="0.05071 0 0.01774" rpy="-2.26369233 3.12778446e-12 -1.57079633"/>
  <frame name="RFsrRR_frame" link="r_ankle" xyz="-0.02965 -0.0299 -0.04511" rpy="0 0 0"/>
  <frame name="LFsrFR_frame" link="l_ankle" xyz="0.07025 -0.0231 -0.04511" rpy="0 0 0"/>
  <frame name="LHandTouchLeft_frame" link="l_wrist" xyz="0.032 0.025 0.003" rpy="0 0 1.5708"/>
  <frame name="RFootBumperRight_frame" link="r_ankle" xyz="0.0876 -0.019 -0.0353" rpy="0 0 0"/>
  <frame name="RFsrFR_frame" link="r_ankle" xyz="0.07025 -0.0299 -0.04511" rpy="0 0 0"/>
  <frame name="LFsrRR_frame" link="l_ankle" xyz="-0.02965 -0.0191 -0.04511" rpy="0 0 0"/>
  <frame name="ImuTorsoAccelerometer_frame" link="torso" xyz="-0.008 0.00606 0.027" rpy="0 0 0"/>
  <frame name="HeadTouchFront_frame" link="Head" xyz="0.0312 0 0.1014" rpy="0 -1.1861 0"/>
  <frame name="RFootBumperLeft_frame" link="r_ankle" xyz="0.0876 0.014 -0.0353" rpy="0 0 0"/>
  <frame name="RSonar_frame" link="torso" xyz="0.00558253 -0.0192068 0.0623853" rpy="0.00478508 0.0436497 -0.392441"/>
  <frame name="RHandTouchRight_frame" link="r_wrist" xyz="0.035 -0.025 0.0035" rpy="0 0 -1.5708"/>
  <frame name="RHandTouchBack_frame" link="r_wrist" xyz="0.038 0 0.025" rpy="-2.65358979e-06 -1.57079265 -2.65358979e-06"/>
  <frame name="RFsrFL_frame" link="r_ankle" xyz="0.07025 0.0231 -0.04511" rpy="0 0 0"/>
  <frame name="LSonar_frame" link="torso" xyz="0.00558253 0.0192068 0.0623853" rpy="-0.00478508 0.0436497 0.392441"/>
  <frame name="LFsrFL_frame" link="l_ankle" xyz="0.07025 0.0299 -0.04511" rpy="0 0 0"/>
  <frame name="LFsrRL_frame" link="l_ankle" xyz="-0.03025 0.0299 -0.04511" rpy="0 0 0"/>
  <frame name="RHandTouchLeft_frame" link="r_wrist" xyz="0.032 0.025 0.003" rpy="0 0 1.5708"/>
  <frame name="CameraBottom_frame" link="Head" xyz="0.05071 0 0.01774" rpy="0 0.692896 0"/>
  <frame name="CameraTop_frame" link="Head" xyz="0.05871 0 0.06364" rpy="0 0.0209435 0"/>
  <frame name="CameraTop_optical_frame" link="Head" xyz="0.05871 0 0.06364" rpy="-1.59173983 1.02544212e-13 -1.57079633"/>
  <frame name="LHandTouchBack_frame" link="l_wrist" xyz="0.038 0 0.025" rpy="-2.65358979e-06 -1.57079265 -2.65358979e-06"/>
  <frame name="LInfraRed_frame" link="Head" xyz="0.0441 0.0257 0.0466" rpy="0 0 0"/>
  <frame name="ImuTorsoGyrometer_frame" link="torso" xyz="-0.008 0.006 0.029" rpy="0 0 0"/>
  <frame name="HeadTouchRear_frame" link="Head" xyz="-0.0257 0 0.1045" rpy="3.14159 -1.33319 -3.14159"/>
  <frame name="HeadTouchMiddle_frame" link="Head" xyz="0.001 0 0.1099" rpy="3.14159 -1.57079 -3.14159"/>
  <frame name="RInfraRed_frame" link="Head" xyz="0.0441 -0.0257 0.0466" rpy="0 0 0"/>
  <frame name="ChestButton_frame" link="torso" xyz="0.049871 0.001588 0.055163" rpy="0 0 0"/>
  <frame name="LFootBumperLeft_frame" link="l_ankle" xyz="0.0876 0.019 -0.0353" rpy="0 0 0"/>
  <frame name="LHandTouchRight_frame" link="l_wrist" xyz="0.035 -0.025 0.0035" rpy="0 0 -1.5708"/>
  <transmission name="HeadYaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="HeadYaw">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="HeadYaw">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="150.27"/>
    </actuator>
  </transmission>
  <transmission name="HeadPitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="HeadPitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="HeadPitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="173.22"/>
    </actuator>
  </transmission>
  <transmission name="LShoulderPitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LShoulderPitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LShoulderPitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="150.27"/>
    </actuator>
  </transmission>
  <transmission name="LShoulderRoll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LShoulderRoll">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LShoulderRoll">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="173.22"/>
    </actuator>
  </transmission>
  <transmission name="LElbowYaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LElbowYaw">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LElbowYaw">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="150.27"/>
    </actuator>
  </transmission>
  <transmission name="LElbowRoll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LElbowRoll">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LElbowRoll">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="173.22"/>
    </actuator>
  </transmission>
  <transmission name="LWristYaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LWristYaw">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LWristYaw">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="50.61"/>
    </actuator>
  </transmission>
  <transmission name="LHand_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LHand">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LHand">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="36.24"/>
    </actuator>
  </transmission>
  <transmission name="LHipYawPitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LHipYawPitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LHipYawPitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="201.3"/>
    </actuator>
  </transmission>
  <transmission name="LHipRoll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LHipRoll">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LHipRoll">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="201.3"/>
    </actuator>
  </transmission>
  <transmission name="LHipPitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LHipPitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LHipPitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="130.85"/>
    </actuator>
  </transmission>
  <transmission name="LKneePitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LKneePitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LKneePitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="130.85"/>
    </actuator>
  </transmission>
  <transmission name="LAnklePitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LAnklePitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LAnklePitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="130.85"/>
    </actuator>
  </transmission>
  <transmission name="LAnkleRoll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="LAnkleRoll">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="LAnkleRoll">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="201.3"/>
    </actuator>
  </transmission>
  <transmission name="RHipRoll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RHipRoll">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RHipRoll">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="201.3"/>
    </actuator>
  </transmission>
  <transmission name="RHipPitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RHipPitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RHipPitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="130.85"/>
    </actuator>
  </transmission>
  <transmission name="RKneePitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RKneePitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RKneePitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="130.85"/>
    </actuator>
  </transmission>
  <transmission name="RAnklePitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RAnklePitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RAnklePitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="130.85"/>
    </actuator>
  </transmission>
  <transmission name="RAnkleRoll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RAnkleRoll">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RAnkleRoll">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="201.3"/>
    </actuator>
  </transmission>
  <transmission name="RShoulderPitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RShoulderPitch">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RShoulderPitch">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="150.27"/>
    </actuator>
  </transmission>
  <transmission name="RShoulderRoll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RShoulderRoll">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RShoulderRoll">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="173.22"/>
    </actuator>
  </transmission>
  <transmission name="RElbowYaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RElbowYaw">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RElbowYaw">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="150.27"/>
    </actuator>
  </transmission>
  <transmission name="RElbowRoll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RElbowRoll">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RElbowRoll">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="173.22"/>
    </actuator>
  </transmission>
  <transmission name="RWristYaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RWristYaw">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RWristYaw">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="50.61"/>
    </actuator>
  </transmission>
  <transmission name="RHand_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="RHand">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="RHand">
      <drake:rotor_inertia value="1.2e-07"/>
      <drake:gear_ratio value="36.24"/>
    </actuator>
  </transmission>
</robot>
