kneesim_add_test(NAME tools_tests SOURCES forward_tool_test.cpp cmc_plan_test.cpp auxiliary_state_dynamics_test.cpp quasi_static_settler_test.cpp cmc_tool_test.cpp cmc_gait2354_test.cpp zero_translation_potentials_test.cpp gait_events_test.cpp tibiofemoral_force_csv_test.cpp inverse_dynamics_test.cpp inverse_kinematics_test.cpp model_threads_test.cpp LIBS kneesim_test_support kneesim_knee_generator)
kneesim_add_test(NAME ik_real_data_tests SOURCES inverse_kinematics_real_data_test.cpp LIBS kneesim_test_support)
# The real models load whole: their muscles need the ligaments (GeometryPath) and muscles plugins.
add_dependencies(tools_tests kneesim_ligaments kneesim_muscles kneesim_contact)
add_dependencies(ik_real_data_tests kneesim_ligaments kneesim_muscles)
kneesim_add_test(NAME cartilage_tool_tests SOURCES cartilage_from_bone_tool_test.cpp LIBS kneesim_test_support)
add_dependencies(cartilage_tool_tests kneesim_ligaments kneesim_muscles kneesim_contact)
# The knee co-simulation's outputs and report on a synthetic results folder (seconds).
kneesim_add_test(NAME knee_report_tests SOURCES knee_report_test.cpp SyntheticKneeResults.cpp LIBS kneesim_test_support)
# CMC's initial settle on the generated knee (contact and ligaments).
kneesim_add_test(NAME cmc_settle_tests SOURCES cmc_initial_settle_test.cpp LIBS kneesim_test_support kneesim_knee_generator)
add_dependencies(cmc_settle_tests kneesim_ligaments kneesim_contact)
# Issue 17's test (b): 6-dof CMC tracks knee flexion on the generated knee with quadriceps and hamstrings.
kneesim_add_test(NAME cmc_knee_flexion_tests SOURCES knee_flexion_tracking_test.cpp LIBS kneesim_test_support kneesim_knee_generator)
add_dependencies(cmc_knee_flexion_tests kneesim_ligaments kneesim_muscles kneesim_contact)
