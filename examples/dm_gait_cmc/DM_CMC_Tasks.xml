<?xml version="1.0" encoding="UTF-8"?>
<!-- The tracked coordinates of the DM gait CMC, as the thesis tracked them (5-2-4, 5-2-5): right hip flexion,
     hip adduction, knee flexion and ankle dorsiflexion. The other coordinates are prescribed or free
     (DM_Setup_CMC.xml).
     Gains, for every task: kp = 100 s^-2 and kv = 20 s^-1, those of OpenSim's gait2354_CMC_Tasks.xml (the CMC
     example of walking this project reproduces, ../shared/data/gait2354/pipeline): kv = 2 sqrt(kp), a critically
     damped error, whose time constant 1/sqrt(kp) = 0.1 s is ten cmc_time_windows. The thesis (5-2-4, Eq. 7) gives
     no values. ka = 1: the measured acceleration fed forward in full (Eq. 7). weight 1: used only by the slow
     target (use_fast_optimization_target false). -->
<OpenSimDocument Version="40000">
  <CMC_TaskSet name="DM_gait_tracked">
    <objects>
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
    </objects>
    <groups />
  </CMC_TaskSet>
</OpenSimDocument>
