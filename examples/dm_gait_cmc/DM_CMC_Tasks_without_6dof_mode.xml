<?xml version="1.0" encoding="UTF-8"?>
<!-- For a CMCTool without the 6-dof mode (no prescribed_coordinates; run_trial.sh picks it then): the
     coordinates DM_Setup_CMC.xml prescribes are tracked instead, with the same gains as the thesis' four
     (DM_CMC_Tasks.xml), by their reserve actuators; only the knee's secondary coordinates and the right
     patella's are left free.
     Gains, for every task: kp = 100 s^-2 and kv = 20 s^-1, those of OpenSim's gait2354_CMC_Tasks.xml (the CMC
     example of walking this project reproduces, ../shared/data/gait2354/pipeline): kv = 2 sqrt(kp), a critically
     damped error, whose time constant 1/sqrt(kp) = 0.1 s is ten cmc_time_windows. The thesis (5-2-4, Eq. 7) gives
     no values. ka = 1: the measured acceleration fed forward in full (Eq. 7). weight 1: used only by the slow
     target (use_fast_optimization_target false). -->
<OpenSimDocument Version="40000">
  <CMC_TaskSet name="DM_gait_tracked_all">
    <objects>
    <CMC_Joint name="pelvis_tilt">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pelvis_tilt</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pelvis_list">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pelvis_list</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pelvis_rot">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pelvis_rot</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pelvis_tx">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pelvis_tx</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pelvis_ty">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pelvis_ty</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pelvis_tz">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pelvis_tz</coordinate>
    </CMC_Joint>
    <CMC_Joint name="lumbar_ext">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>lumbar_ext</coordinate>
    </CMC_Joint>
    <CMC_Joint name="lumbar_latbend">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>lumbar_latbend</coordinate>
    </CMC_Joint>
    <CMC_Joint name="lumbar_rot">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>lumbar_rot</coordinate>
    </CMC_Joint>
    <CMC_Joint name="neck_ext">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>neck_ext</coordinate>
    </CMC_Joint>
    <CMC_Joint name="neck_latbend">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>neck_latbend</coordinate>
    </CMC_Joint>
    <CMC_Joint name="neck_rot">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>neck_rot</coordinate>
    </CMC_Joint>
    <CMC_Joint name="arm_add_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>arm_add_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="arm_flex_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>arm_flex_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="arm_rot_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>arm_rot_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="elbow_flex_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>elbow_flex_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pro_sup_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pro_sup_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="wrist_flex_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>wrist_flex_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="arm_add_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>arm_add_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="arm_flex_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>arm_flex_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="arm_rot_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>arm_rot_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="elbow_flex_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>elbow_flex_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pro_sup_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pro_sup_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="wrist_flex_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>wrist_flex_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="hip_flex_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>hip_flex_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="hip_add_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>hip_add_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="hip_rot_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>hip_rot_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="knee_flex_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>knee_flex_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="ankle_flex_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>ankle_flex_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="subt_angle_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>subt_angle_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="mtp_angle_r">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>mtp_angle_r</coordinate>
    </CMC_Joint>
    <CMC_Joint name="hip_flex_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>hip_flex_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="hip_add_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>hip_add_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="hip_rot_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>hip_rot_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="knee_flex_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>knee_flex_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pf_l_r3">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pf_l_r3</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pf_l_tx">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pf_l_tx</coordinate>
    </CMC_Joint>
    <CMC_Joint name="pf_l_ty">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>pf_l_ty</coordinate>
    </CMC_Joint>
    <CMC_Joint name="ankle_flex_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>ankle_flex_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="subt_angle_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>subt_angle_l</coordinate>
    </CMC_Joint>
    <CMC_Joint name="mtp_angle_l">
      <on>true</on>
      <weight>1 1 1</weight>
      <active>true false false</active>
      <kp>100 1 1</kp>
      <kv>20 1 1</kv>
      <ka>1 1 1</ka>
      <coordinate>mtp_angle_l</coordinate>
    </CMC_Joint>
    </objects>
    <groups />
  </CMC_TaskSet>
</OpenSimDocument>
