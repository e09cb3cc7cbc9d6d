<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis' frontal-plane alignment study (ch. 5, 5-2-6; issue 19) on DM trial @TRIAL@, written by write_batch.sh
     from alignment_batch_template.xml (README.md beside it has the results and the time).

     The thesis: "we first re-ran the inverse kinematics routine with fixed knee valgus angles 2 deg greater and less
     than that measured (4 deg valgus) ... we re-oriented the femoral component and tibia insert by counter-rotating
     each surface by 1 deg in the coronal plane, such that they were aligned and just contacting with the model in the
     upright standing configuration. We then used CMC to regenerate dynamic simulations ... tibiofemoral adduction and
     rotation were not fixed". Here, per case: IK (ik_setup.xml: the knee's secondary coordinates locked at the case
     model's defaults), CMC with the knee free (cmc_setup.xml, on the case's IK motion), the tibiofemoral forces
     (forces_setup.xml, from the case's CMC states); all three run the case's model.

     The one varied quantity, valgus_change [deg]: -2, 0, +2, i.e. 2, 4 (DM.osim as it is) and 6 deg valgus.
     Conventions (DM.osim, a right knee): the femur's and the tibia's frames have X anterior, Y superior, Z lateral
     (right); knee_r's knee_add_r turns the tibia about X (its rotation2 axis 1 0 0; with knee_flex_r ~ 0 in standing
     that is the femur's X), positive = adduction = varus (the distal tibia moves medially, -Z), as in OpenSim. Its
     default, the value IK holds, is -0.0715 rad = -4.10 deg: the measured 4 deg valgus. So a valgus change dv moves
     knee_add_r by -dv.
     The implant surfaces: the contact meshes femur_implant and tibia_implant (/contactgeometryset) sit on the
     PhysicalOffsetFrames /bodyset/femur_r/femur_implant and /bodyset/tibia_r/tibia_implant. Their orientation is an
     X-Y-Z body-fixed sequence (R = Rx(a) Ry(b) Rz(c)), so adding d to orientation[0] gives Rx(d) R: a turn by d about the
     PARENT body's X axis (the coronal-plane, anterior-posterior axis of the femur and of the tibia), whatever the mesh
     frame's own axes, about the frame's origin.
     Counter-rotating: with the tibia turned by -dv relative to the femur (knee_add_r), the insert is turned by +dv/2 in
     the tibia and the femoral component by -dv/2 in the femur; in standing both are then turned by -dv/2 from their
     measured pose in the femur's frame, together, so they stay aligned. "Just contacting" needs both turned about the
     same point: the one knee_add_r turns the tibia about, the tibia's origin (knee_r's child frame, tibia_r_offset, at
     the tibia's origin; in the femur at femur_r_offset's origin plus the knee's default translations, IK's held values:
     c = (-0.010656, -0.418692, -0.010943) m). A frame turned by d about X through c instead of through its origin t
     also moves by (Rx(d) - I)(t - c) = d (0, -(t - c)_z, (t - c)_y) to first order (the second-order rest is under
     (1 - cos 1 deg) x 20 mm = 3 nm):
       femoral component: t - c = (0.018657, 0.000687, 0.006945) m (t: its frame's translation in the femur);
       tibial insert:     t - c = (0.010001, -0.040007, 0.003999) m (c: the tibia's origin, 0 0 0).
     Turned about their own origins instead, the insert would slide 0.70 mm medio-laterally per 1 deg (its frame's
     origin is 40 mm below the joint line).
     Hence every entry's factor, per degree of valgus change dv (additive: the value times the factor is added):
       knee_add_r default_value    -pi/180                        = -0.017453292519943295 rad
       femur_implant orientation[0] -pi/360                       = -0.008726646259971648 rad
       femur_implant translation[1] -pi/360 x -(t - c)_z = +6.0603068e-05 m
       femur_implant translation[2] -pi/360 x  (t - c)_y = -5.9952060e-06 m
       tibia_implant orientation[0] +pi/360                       = +0.008726646259971648 rad
       tibia_implant translation[1] +pi/360 x -(t - c)_z = -3.4902047e-05 m
       tibia_implant translation[2] +pi/360 x  (t - c)_y = -3.4913043e-04 m
     What the turn leaves out: the patella's out-of-plane coordinates are held at DM.osim's defaults in CMC
     (cmc_setup.xml), and the trochlea turns with the femoral component by dv/2 about c, moving the patellar groove
     medio-laterally by dv/2 (in rad) times its height above c (not measured here).

     Metrics (tibiofemoral_forces.csv: time,medial_N,lateral_N,total_N; the stance @T0@ (heel strike) to @TOE_OFF@ s
     (toe-off) from the force plate; the peaks as the DM knee report picks them, tools/KneeGaitReport.h stancePeaks: the
     largest total in the first half of stance and in the second). -->
<OpenSimDocument Version="40000">
  <BatchTool name="alignment_@TRIAL@">
    <base_setup_file>ik_setup.xml</base_setup_file>
    <next_setup_files>cmc_setup.xml forces_setup.xml</next_setup_files>
    <results_directory>results</results_directory>
    <variations>
      <Variation name="valgus_change">
        <properties>model:/jointset/knee_r/knee_add_r/default_value
                    model:/bodyset/femur_r/femur_implant/orientation[0] model:/bodyset/femur_r/femur_implant/translation[1] model:/bodyset/femur_r/femur_implant/translation[2]
                    model:/bodyset/tibia_r/tibia_implant/orientation[0] model:/bodyset/tibia_r/tibia_implant/translation[1] model:/bodyset/tibia_r/tibia_implant/translation[2]</properties>
        <additive>true</additive>
        <factors>-0.017453292519943295 -0.008726646259971648 6.0603068e-05 -5.9952060e-06 0.008726646259971648 -3.4902047e-05 -3.4913043e-04</factors>
        <values>-2 0 2</values>
      </Variation>
    </variations>
    <metrics>
      <!-- heel strike: the first row of the CMC (initial_time = the plate's heel strike) -->
      <Metric name="medial_hs_N"><file>tibiofemoral_forces.csv</file><column>medial_N</column><statistic>at_time</statistic><time>@T0@</time></Metric>
      <Metric name="lateral_hs_N"><file>tibiofemoral_forces.csv</file><column>lateral_N</column><statistic>at_time</statistic><time>@T0@</time></Metric>
      <Metric name="total_hs_N"><file>tibiofemoral_forces.csv</file><column>total_N</column><statistic>at_time</statistic><time>@T0@</time></Metric>
      <Metric name="medial_share_hs"><file>tibiofemoral_forces.csv</file><column>medial_N</column><divide_by>total_N</divide_by><statistic>at_time</statistic><time>@T0@</time></Metric>
      <!-- the first peak of the total -->
      <Metric name="total_peak1_N"><file>tibiofemoral_forces.csv</file><column>total_N</column><statistic>max</statistic><stance>@T0@ @TOE_OFF@</stance><stance_peak>first</stance_peak></Metric>
      <Metric name="time_peak1_s"><file>tibiofemoral_forces.csv</file><column>time</column><statistic>at_peak_of</statistic><event_column>total_N</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>first</stance_peak></Metric>
      <Metric name="medial_peak1_N"><file>tibiofemoral_forces.csv</file><column>medial_N</column><statistic>at_peak_of</statistic><event_column>total_N</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>first</stance_peak></Metric>
      <Metric name="lateral_peak1_N"><file>tibiofemoral_forces.csv</file><column>lateral_N</column><statistic>at_peak_of</statistic><event_column>total_N</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>first</stance_peak></Metric>
      <Metric name="medial_share_peak1"><file>tibiofemoral_forces.csv</file><column>medial_N</column><divide_by>total_N</divide_by><statistic>at_peak_of</statistic><event_column>total_N</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>first</stance_peak></Metric>
      <!-- the second peak of the total -->
      <Metric name="total_peak2_N"><file>tibiofemoral_forces.csv</file><column>total_N</column><statistic>max</statistic><stance>@T0@ @TOE_OFF@</stance><stance_peak>second</stance_peak></Metric>
      <Metric name="time_peak2_s"><file>tibiofemoral_forces.csv</file><column>time</column><statistic>at_peak_of</statistic><event_column>total_N</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>second</stance_peak></Metric>
      <Metric name="medial_peak2_N"><file>tibiofemoral_forces.csv</file><column>medial_N</column><statistic>at_peak_of</statistic><event_column>total_N</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>second</stance_peak></Metric>
      <Metric name="lateral_peak2_N"><file>tibiofemoral_forces.csv</file><column>lateral_N</column><statistic>at_peak_of</statistic><event_column>total_N</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>second</stance_peak></Metric>
      <Metric name="medial_share_peak2"><file>tibiofemoral_forces.csv</file><column>medial_N</column><divide_by>total_N</divide_by><statistic>at_peak_of</statistic><event_column>total_N</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>second</stance_peak></Metric>
      <!-- the knee's adduction in stance (CMC's states; rad): more valgus alignment, more abduction (thesis Figure 35) -->
      <Metric name="knee_add_mean_stance_rad"><file>@TRIAL@_states.sto</file><column>/jointset/knee_r/knee_add_r/value</column><statistic>mean</statistic><window>@T0@ @TOE_OFF@</window></Metric>
    </metrics>
  </BatchTool>
</OpenSimDocument>
