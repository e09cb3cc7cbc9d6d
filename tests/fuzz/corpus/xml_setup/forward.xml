<?xml version="1.0"?>
<OpenSimDocument Version="40000">
<ForwardTool name="walk">
<model_file>knee.osim</model_file>
<initial_time>0</initial_time>
<final_time>1.5</final_time>
<plugins>a.so b.so</plugins>
<solve_for_equilibrium_for_auxiliary_states>true</solve_for_equilibrium_for_auxiliary_states>
<maximum_number_of_integrator_steps>100</maximum_number_of_integrator_steps>
</ForwardTool>
</OpenSimDocument>
