<?xml version="1.0" encoding="UTF-8"?>
<!-- Thesis ch. 6's cartilage thickness study on gait (issue 19): lenhart2015's natural knee walking (trial overground_17,
     the right leg's gait cycle @T0@ to @TF@ s), written by write_batch.sh from thickness_gait_batch_template.xml
     (README.md beside it has the results, the time and how they compare with the thesis).
     Each case runs the CMC of cmc_setup.xml (examples/lenhart2015_gait_cmc/run_gait.sh's: the knee free, DM's CMC
     settings and tasks, lenhart2015's reserves, the trial's ground reactions) on the reference IK motion (the thickness
     changes no marker or joint: IK runs once, in reference/) with the case's model:
       total tibiofemoral cartilage thickness 2, 4, 6, 8, 10 mm, the femoral and the tibial layer each half of it (the
         thesis' five cases; lenhart2015 gives each 3 mm, total 6 mm: the middle case is its own thickness);
       E = 5 MPa, nu = 0.45 for both layers (thesis ch. 6; lenhart2015 has 10 MPa, 0.45);
       the logarithmic law (JAM's "nonlinear"; the thesis' ch. 6 law) for the tibiofemoral contact.
     What this moves beyond the tibiofemoral contact: femur_cartilage is also the patellofemoral contact's target
     (lenhart2015's pf_contact), and JAM's lumped model (use_lumped_contact_model) combines both meshes' thicknesses and
     moduli, so the patellofemoral contact stiffens and softens with the femoral layer too (the patella's own layer
     stays 3 mm, 10 MPa). The geometry does not change: thickness enters the elastic-foundation law only, as in the
     thesis' study (its meshes were not re-grown either).
     Metrics, on the tibiofemoral contact tf_contact (overground_17_forces.sto, one row per window; its force's
     magnitude): at heel strike (@T0@ s), and over stance, heel strike to toe-off (@TOE_OFF@ s, the plate's): the peak
     force, the contact area and the mean of the top 5 % of pressures at that peak, the peak pressure, and the first and
     second peaks with their times, as the thesis compares its five cases (6-2, 6-3). Stance only: over swing this
     pipeline's CMC does not track lenhart2015's knee (README.md beside this file: the knee 37 deg off at 2.0 s), so
     swing's forces are not a result; every peak the thesis reports lies in stance. -->
<OpenSimDocument Version="40000">
  <BatchTool name="thickness_gait_overground_17">
    <base_setup_file>cmc_setup.xml</base_setup_file>
    <results_directory>results</results_directory>
    <variations>
      <Variation name="total_thickness">
        <properties>model:/contactgeometryset/femur_cartilage/thickness model:/contactgeometryset/tibia_cartilage/thickness</properties>
        <factors>0.5 0.5</factors>
        <values>0.002 0.004 0.006 0.008 0.010</values>
      </Variation>
      <Variation name="modulus">
        <properties>model:/contactgeometryset/femur_cartilage/elastic_modulus model:/contactgeometryset/tibia_cartilage/elastic_modulus</properties>
        <fixed>5e6</fixed>
      </Variation>
      <Variation name="poisson">
        <properties>model:/contactgeometryset/femur_cartilage/poissons_ratio model:/contactgeometryset/tibia_cartilage/poissons_ratio</properties>
        <fixed>0.45</fixed>
      </Variation>
      <Variation name="law">
        <properties>model:/forceset/tf_contact/elastic_foundation_formulation</properties>
        <fixed>nonlinear</fixed>
      </Variation>
    </variations>
    <metrics>
      <!-- heel strike: the first row (initial_time is the plate's heel strike) -->
      <Metric name="force_at_heel_strike"><file>overground_17_forces.sto</file><column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</column><statistic>at_time</statistic><time>@T0@</time></Metric>
      <Metric name="area_at_heel_strike"><file>overground_17_forces.sto</file><column>tf_contact.contact_area</column><statistic>at_time</statistic><time>@T0@</time></Metric>
      <Metric name="top5_pressure_at_heel_strike"><file>overground_17_forces.sto</file><column>tf_contact.top5_mean_pressure</column><statistic>at_time</statistic><time>@T0@</time></Metric>
      <!-- the peak load of stance, and the area and top-5 % pressure at it (the thesis' Figures 40, 42, 43) -->
      <Metric name="peak_force"><file>overground_17_forces.sto</file><column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</column><statistic>max</statistic><window>@T0@ @TOE_OFF@</window></Metric>
      <Metric name="time_of_peak"><file>overground_17_forces.sto</file><column>time</column><statistic>at_peak_of</statistic><event_column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</event_column><window>@T0@ @TOE_OFF@</window></Metric>
      <Metric name="area_at_peak"><file>overground_17_forces.sto</file><column>tf_contact.contact_area</column><statistic>at_peak_of</statistic><event_column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</event_column><window>@T0@ @TOE_OFF@</window></Metric>
      <Metric name="top5_pressure_at_peak"><file>overground_17_forces.sto</file><column>tf_contact.top5_mean_pressure</column><statistic>at_peak_of</statistic><event_column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</event_column><window>@T0@ @TOE_OFF@</window></Metric>
      <Metric name="max_pressure"><file>overground_17_forces.sto</file><column>tf_contact.max_pressure</column><statistic>max</statistic><window>@T0@ @TOE_OFF@</window></Metric>
      <!-- the first and the second peak of stance, and their times (the thesis compares their timing) -->
      <Metric name="first_peak_force"><file>overground_17_forces.sto</file><column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</column><statistic>max</statistic><stance>@T0@ @TOE_OFF@</stance><stance_peak>first</stance_peak></Metric>
      <Metric name="time_of_first_peak"><file>overground_17_forces.sto</file><column>time</column><statistic>at_peak_of</statistic><event_column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>first</stance_peak></Metric>
      <Metric name="second_peak_force"><file>overground_17_forces.sto</file><column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</column><statistic>max</statistic><stance>@T0@ @TOE_OFF@</stance><stance_peak>second</stance_peak></Metric>
      <Metric name="time_of_second_peak"><file>overground_17_forces.sto</file><column>time</column><statistic>at_peak_of</statistic><event_column>tf_contact.force_x tf_contact.force_y tf_contact.force_z</event_column><stance>@T0@ @TOE_OFF@</stance><stance_peak>second</stance_peak></Metric>
    </metrics>
  </BatchTool>
</OpenSimDocument>
