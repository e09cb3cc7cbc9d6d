kneesim_add_test(NAME functions_tests
  SOURCES
    basic_functions_test.cpp
    piecewise_linear_test.cpp
    natural_cubic_spline_test.cpp
    simm_spline_test.cpp
    gait2354_knee_spline_test.cpp
    finite_difference_test.cpp
    invalid_input_test.cpp
    allocation_test.cpp
    butterworth_lowpass_test.cpp
  LIBS kneesim_functions kneesim_allocation_counter)
