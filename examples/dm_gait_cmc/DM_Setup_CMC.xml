<?xml version="1.0" encoding="UTF-8"?>
<!-- Computed muscle control of one Grand Challenge DM gait trial with the knee free (issue 17; thesis ch. 5): the
     implant's tibiofemoral and patellofemoral contacts (DM.osim's two Smith2018ArticularContactForce), its 149
     Blankevoort1991Ligament bundles, its 44 Millard2012EquilibriumMuscle, DM_reserve_actuators.xml and the trial's
     measured ground reactions on the feet. run_trial.sh fills in the @...@ fields (the result is
     OUT_FOLDER/TRIAL_NAME_Setup_CMC.xml); nothing here is particular to one trial.
     Coordinates (thesis 5-2-4, 5-2-5):
       tracked (task_set_file DM_CMC_Tasks.xml): hip_flex_r hip_add_r knee_flex_r ankle_flex_r, as the thesis;
       prescribed (follow IK exactly): the pelvis, as the thesis prescribed it; the upper body and the left leg,
         which the thesis' lower-extremity model (pelvis and right leg) did not have; hip_rot_r, which the thesis
         neither tracked nor lists as free; subtalar and mtp of the right foot, which its 1-dof ankle did not have;
       free (driven by the loads alone): tibiofemoral adduction, rotation and translations (the thesis:
         "unconstrained ... evolved naturally as a function of the external and internal loads") and the right
         patella's sagittal-plane motion pf_flex_r, pf_tx_r, pf_ty_r; their reserve actuators are excluded
         (actuators_to_exclude) so that nothing but the muscles, ligaments, contacts and springs moves them;
       held (prescribed from IK, which holds them at DM.osim's defaults): the right patella's out-of-plane
         coordinates pf_rot_r (about the femur's anterior x), pf_tilt_r (about its superior y) and pf_tz_r (its
         medio-lateral translation). The thesis' patellofemoral joint had one d.o.f.: "allowed for patella glide to
         occur as a result of patellar tendon stretch, but did not allow for medio-lateral translation and tilt.
         These choices were made for computational reasons" (thesis, discussion of ch. 5; its q lists only the
         "superior patella translation", 5-2-4). Why pf_flex_r and pf_tx_r stay free with pf_ty_r: DM.osim's pf_r
         joint hangs the patella on the femur, so its glide along the trochlea with the knee's 0-65 deg of flexion in
         a cycle is a curve in (pf_flex_r, pf_tx_r, pf_ty_r), tens of degrees and millimetres; the thesis' q has no
         patellar rotation, so its patella's orientation followed the knee flexion kinematically (our reading: as in
         Arnold et al. 2010's model it started from, 5-2-3), a function DM.osim does not give (and KneeSim's IK
         holds the patella); held at DM.osim's default it could not follow the flexion: at og1's heel strike
         already the settle moves pf_flex_r from 9.3 to 2.1 deg and pf_ty_r by 10 mm.
         Cost (bench/README.md, "DM forward dynamics", session 24): these three held cut
         CVODE's steps 2.7x where the unheld patella limits the step (the knee collapsing without muscles), and by a
         quarter from the CMC's own state (230 against 299 steps in 30 ms).
         What the hold costs: at og1's heel strike the settle with all six free moved pf_rot_r by 5 deg, pf_tilt_r
         by 1.2 deg and pf_tz_r by 2.1 mm from DM.osim's defaults (examples/dm_gait_cmc/README.md);
       zero acceleration (q_x, thesis Eq. 8): the knee's three translations, the patella's superior translation
         (pf_ty_r, along the femur's y: a CustomJoint translates along its parent's axes, plugins/opensim_basics/
         CustomJoint.h, so the patella's own long axis, turned by pf_flex_r, is cos(pf_flex) pf_ty +- sin(pf_flex)
         pf_tx), as the thesis, and the knee's adduction knee_add_r, which the thesis left free. Why adduction: in
         this implant it is held, as the translations are, by the insert's elasticity under the two condyles (the
         thesis' reason for q_x, 5-4: the "translational stiffness arising from ligament stretch and cartilage
         elasticity"), and left outside q_x it takes what the held translations may not do (H8, README: +129 rad/s^2
         of projected adduction at a settled start) and swings from window to window: on og1's whole cycle
         (examples/dm_gait_cmc/README.md, "Contact in early stance") knee_add_r moved 0.126 deg per window in stance
         and the medial share of the contact 15 points (the implant's: 3.5), in q_x 0.050 deg and 5 points; the total
         contact's RMS error 0.786 BW against 0.837, medial/lateral 0.43/0.42 against 0.48/0.61; tracking RMS hip
         flexion 1.07 against 1.18, hip adduction 0.28 against 0.26, knee 1.87 against 1.66, ankle 3.59 against 4.10
         deg. Measured and not kept (each against the thesis' q_x): knee_rot_r too (0.759 BW, but the ankle 5.5 deg
         RMS; rotation is held by the ligaments and the insert's conformity, not by compression), the patella's
         pf_tx_r or pf_flex_r too (0.90-1.13 BW: the quadriceps then work against the hamstrings from mid-stance
         through swing).
     Without the 6-dof mode (a CMCTool that does not know prescribed_coordinates), run_trial.sh deletes the three
     lines marked 6dof below, tracks the prescribed coordinates instead (DM_CMC_Tasks_without_6dof_mode.xml) and
     adds DM_left_patella_reserves.xml; the right patella is then free in all six coordinates (as before
     session 24), since holding it needs prescribed_coordinates. -->
<OpenSimDocument Version="40000">
  <CMCTool name="@NAME@">
    <model_file>@MODEL@</model_file>
    <replace_force_set>false</replace_force_set>
    <force_set_files>@FORCE_SET_FILES@</force_set_files>
    <results_directory>@OUT@</results_directory>
    <!-- 8 digits: forces to 1e-8 N, times to 1e-8 s -->
    <output_precision>8</output_precision>
    <initial_time>@T0@</initial_time>
    <final_time>@TF@</final_time>
    <!-- fibre lengths in equilibrium at initial_time (OpenSim's equilibrateMuscles): the default ones would jerk the first windows -->
    <solve_for_equilibrium_for_auxiliary_states>true</solve_for_equilibrium_for_auxiliary_states>
    <!-- CVODE (SUNDIALS BDF): the thesis integrated with SUNDIALS' implicit routine (Hindmarsh et al. 2005, 5-2-4); the
         implant contact is stiff (an explicit method takes steps of microseconds) -->
    <integrator>CVODE</integrator>
    <!-- CVODE's own BDF orders 1-5 and no stability-limit detection (KneeSim's defaults, simulation/StepIntegrator.h):
         on DM the detection lowered no order (0 reductions, the same 3,169 steps) and an order cap of 2 took 18 % more
         steps (bench/README.md, "DM forward dynamics"): the patella's step is set by accuracy, not by BDF's
         stability, so neither is a setting here -->
    <!-- 1e-5: OpenSim's CMC default (gait2354's setup); bench/ measures the sensitivity of the forces to it -->
    <integrator_error_tolerance>1e-5</integrator_error_tolerance>
    <!-- no step limits of our own: a window is 0.01 s and the steps per window are bounded by the tolerance -->
    <maximum_number_of_integrator_steps>30000</maximum_number_of_integrator_steps>
    <minimum_integrator_step_size>1e-10</minimum_integrator_step_size>
    <maximum_integrator_step_size>1</maximum_integrator_step_size>
    <external_loads_file>@EXTERNAL_LOADS@</external_loads_file>
    <desired_kinematics_file>@IK_MOT@</desired_kinematics_file>
    <task_set_file>@TASKS@</task_set_file>
    <!-- 6 Hz: the usual cut-off of walking kinematics (Winter, Biomechanics and Motor Control of Human Movement, 4th ed.,
         ch. 2: the signal of gait kinematics lies below 6 Hz), as OpenSim's CMC examples filter IK -->
    <lowpass_cutoff_frequency>6</lowpass_cutoff_frequency>
    <!-- T = 0.01 s: the thesis' (5-2-4) and OpenSim's recommendation for CMC -->
    <cmc_time_window>0.01</cmc_time_window>
    <!-- the fast target: the thesis' Eq. 12 (desired accelerations met) with Eq. 13's cost -->
    <use_fast_optimization_target>true</use_fast_optimization_target>
    <optimizer_algorithm>ipopt</optimizer_algorithm>
    <!-- 1e-3: KneeSim's default (tools/CMCTool.h), with which its CMC of gait2354 meets every window's accelerations
         to ~1e-11 (examples/cmc_gait2354/README.md) -->
    <optimizer_convergence_criterion>1e-3</optimizer_convergence_criterion>
    <!-- 2000: OpenSim's examples (gait2354's setup) -->
    <optimizer_max_iterations>2000</optimizer_max_iterations>
    <!-- the free coordinates' reserves (see above) -->
    <actuators_to_exclude>knee_add_r_reserve knee_rot_r_reserve knee_tx_r_reserve knee_ty_r_reserve knee_tz_r_reserve pf_flex_r_reserve pf_rot_r_reserve pf_tilt_r_reserve pf_tx_r_reserve pf_ty_r_reserve pf_tz_r_reserve</actuators_to_exclude>
    <!-- stop at a failed window (OpenSim's behaviour); the results up to it stay in results_directory -->
    <on_failure>stop</on_failure>
    <prescribed_coordinates>pelvis_* lumbar_* neck_* arm_*_r elbow_flex_r pro_sup_r wrist_flex_r arm_*_l elbow_flex_l pro_sup_l wrist_flex_l hip_rot_r subt_angle_r mtp_angle_r hip_*_l knee_flex_l pf_l_* ankle_flex_l subt_angle_l mtp_angle_l pf_rot_r pf_tilt_r pf_tz_r</prescribed_coordinates> <!-- 6dof -->
    <free_coordinates>knee_add_r knee_rot_r knee_t?_r pf_flex_r pf_tx_r pf_ty_r</free_coordinates> <!-- 6dof -->
    <zero_acceleration_coordinates>knee_add_r knee_tx_r knee_ty_r knee_tz_r pf_ty_r</zero_acceleration_coordinates> <!-- 6dof -->
  </CMCTool>
</OpenSimDocument>
