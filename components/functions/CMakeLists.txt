# Pure-math function library (OpenSim function types: Constant, LinearFunction,
# PolynomialFunction, PiecewiseLinearFunction, NaturalCubicSpline, SimmSpline,
# MultiplierFunction, StepFunction), and the low-pass filter of coordinates
# (ButterworthLowpass). C++17 standard library only: no Simbody,
# no Eigen, so the XML and SimTK::Function adapters can sit on top of it.
add_library(kneesim_functions SHARED
  ScalarFunction.cpp
  FunctionValidation.cpp
  ConstantFunction.cpp
  LinearFunction.cpp
  PolynomialFunction.cpp
  PiecewiseLinearFunction.cpp
  CubicSplineBase.cpp
  NaturalCubicSpline.cpp
  SimmSpline.cpp
  MultiplierFunction.cpp
  StepFunction.cpp
  ButterworthLowpass.cpp)
target_include_directories(kneesim_functions PUBLIC ${CMAKE_SOURCE_DIR}/components)
target_compile_features(kneesim_functions PUBLIC cxx_std_17)
kneesim_warnings(kneesim_functions)
