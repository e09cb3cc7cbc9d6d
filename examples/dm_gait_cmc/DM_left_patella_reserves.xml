<?xml version="1.0" encoding="UTF-8"?>
<!-- Reserve actuators for the left patella's coordinates, which DM_reserve_actuators.xml lacks. Only for a CMCTool
     without the 6-dof mode (run_trial.sh adds this file then), where those coordinates are tracked instead of
     prescribed: nothing else acts on the left patella of DM.osim (its muscles, ligaments and contact are the right
     leg's), so without them its coordinates could not follow the kinematics. optimal_force 1 and unbounded
     controls: as every reserve of DM_reserve_actuators.xml. -->
<OpenSimDocument Version="40000">
  <ForceSet>
    <objects>
      <CoordinateActuator name="pf_l_r3_reserve"><min_control>-Inf</min_control><max_control>Inf</max_control><coordinate>pf_l_r3</coordinate><optimal_force>1</optimal_force></CoordinateActuator>
      <CoordinateActuator name="pf_l_tx_reserve"><min_control>-Inf</min_control><max_control>Inf</max_control><coordinate>pf_l_tx</coordinate><optimal_force>1</optimal_force></CoordinateActuator>
      <CoordinateActuator name="pf_l_ty_reserve"><min_control>-Inf</min_control><max_control>Inf</max_control><coordinate>pf_l_ty</coordinate><optimal_force>1</optimal_force></CoordinateActuator>
    </objects>
    <groups />
  </ForceSet>
</OpenSimDocument>
