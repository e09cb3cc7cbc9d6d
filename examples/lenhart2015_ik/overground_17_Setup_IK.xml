<?xml version="1.0" encoding="UTF-8"?>
<!-- Inverse kinematics of lenhart2015's overground trial 17 (real data in ../shared/data, not part of this project),
     with JAM's settings (lenhart2015/examples/walking/inputs/comak_inverse_kinematics_settings.xml) where they apply:
     its marker tasks and weights, ik_constraint_weight Inf, ik_accuracy 1e-5, time_range 0 2.36.
     Run: kneesim run examples/lenhart2015_ik/overground_17_Setup_IK.xml, with the option results-dir OUT
     and, until the muscles are merged, skip-type Millard2012EquilibriumMuscle (README.md beside this
     file has the command line); forces play no part in IK.
     Differences from JAM's COMAKInverseKinematicsTool, which made overground_17_ik.mot:
     - JAM first sweeps the knee through flexion in a forward simulation and makes the knee's and patella's
       secondary coordinates functions of knee_flex_r (secondary_coordinates, secondary_constraint_function_file).
       KneeSim has no such step: the secondary coordinates are held at their defaults (locked_coordinates).
     - JAM's tasks R_HJC and L_HJC (weight 0), R.Scapula, L.Scapula, R.TH4, L.SH4 and L.MT1 name markers that
       the model or overground_17.trc lacks: apply is false here (KneeSim stops on such a task otherwise). -->
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="overground_17">
    <model_file>../../../shared/data/lenhart2015/lenhart2015.osim</model_file>
    <constraint_weight>Infinity</constraint_weight>
    <accuracy>1e-5</accuracy>
    <IKTaskSet name="walking">
      <objects>
      <IKMarkerTask name="S2"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="R.ASIS"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="R.PSIS"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="L.ASIS"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="L.PSIS"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="R.Clavicle"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="L.Clavicle"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="R.Shoulder"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="L.Shoulder"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="R.Bicep"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="R.Elbow"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="R.Forearm"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="R.Wrist"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="L.Bicep"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="L.Elbow"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="L.Forearm"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="L.Wrist"><apply>true</apply><weight>1</weight></IKMarkerTask>
      <IKMarkerTask name="R.Knee"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="R.TH1"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R.TH2"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R.TH3"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R.Ankle"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="R.SH1"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R.SH2"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R.SH3"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R.SH4"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R.MT5"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R.Heel"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.Knee"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="L.TH1"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.TH2"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.TH3"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.TH4"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.Ankle"><apply>true</apply><weight>10</weight></IKMarkerTask>
      <IKMarkerTask name="L.SH1"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.SH2"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.SH3"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.Heel"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="L.MT5"><apply>true</apply><weight>5</weight></IKMarkerTask>
      <IKMarkerTask name="R_HJC"><apply>false</apply><weight>0</weight></IKMarkerTask>
      <IKMarkerTask name="L_HJC"><apply>false</apply><weight>0</weight></IKMarkerTask>
      <IKMarkerTask name="R.Scapula"><apply>false</apply><weight>0</weight></IKMarkerTask>
      <IKMarkerTask name="L.Scapula"><apply>false</apply><weight>0</weight></IKMarkerTask>
      <IKMarkerTask name="R.TH4"><apply>false</apply><weight>0</weight></IKMarkerTask>
      <IKMarkerTask name="L.SH4"><apply>false</apply><weight>0</weight></IKMarkerTask>
      <IKMarkerTask name="L.MT1"><apply>false</apply><weight>0</weight></IKMarkerTask>
      </objects>
      <groups />
    </IKTaskSet>
    <marker_file>../../../shared/data/lenhart2015/motion_data/overground_17.trc</marker_file>
    <time_range>0 2.36</time_range>
    <report_errors>true</report_errors>
    <output_motion_file>overground_17_ik.mot</output_motion_file>
    <results_directory>results</results_directory>
    <!-- KneeSim: JAM's secondary_coordinates, held at their defaults; and the left patella's, which no marker fixes. -->
    <locked_coordinates>knee_add_r knee_rot_r knee_tx_r knee_ty_r knee_tz_r pf_flex_r pf_rot_r pf_tilt_r pf_tx_r pf_ty_r pf_tz_r pf_l_r3 pf_l_tx pf_l_ty</locked_coordinates>
  </InverseKinematicsTool>
</OpenSimDocument>
