# Muscle curve mathematics (issue 15, first step): Millard 2012 quintic Bézier curves, Thelen 2003 curves,
# first-order activation, fixed-width pennation. C++17 standard library only: no Simbody, no Eigen; the muscle
# components sit on top of it.
add_library(kneesim_muscle_curves SHARED
  QuinticBezierCurve.cpp
  ActiveForceLengthCurve.cpp
  ForceVelocityCurve.cpp
  ForceVelocityInverseCurve.cpp
  FiberForceLengthCurve.cpp
  TendonForceLengthCurve.cpp
  Thelen2003Curves.cpp
  FirstOrderActivation.cpp
  FixedWidthPennation.cpp
  Millard2012Equilibrium.cpp)
target_include_directories(kneesim_muscle_curves PUBLIC ${CMAKE_SOURCE_DIR}/components)
target_compile_features(kneesim_muscle_curves PUBLIC cxx_std_17)
kneesim_warnings(kneesim_muscle_curves)
