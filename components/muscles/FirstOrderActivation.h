#pragma once
// First-order activation dynamics shared by Thelen2003Muscle and Millard2012EquilibriumMuscle (Thelen 2003,
// Eq. 1; OpenSim MuscleFirstOrderActivationDynamicModel, which both muscles use):
//
//   da/dt = (u - a) / tau(u, a),   tau = activation_time_constant   (0.5 + 1.5 a)   if u > a,
//                                  tau = deactivation_time_constant / (0.5 + 1.5 a)   otherwise,
//
// with the excitation u and the activation a first clamped to [minimum_activation, 1] (OpenSim: the floor keeps
// the equilibrium equations away from their a -> 0 singularity). Activation rises faster when already high and
// falls slower, the paper's asymmetry.
namespace kneesim::muscles {

struct FirstOrderActivationParameters {
  double activation_time_constant = 0.015;    // [s] (Thelen 2003; OpenSim Thelen2003Muscle)
  double deactivation_time_constant = 0.050;  // [s] (Thelen 2003; OpenSim Thelen2003Muscle)
  double minimum_activation = 0.01;           // [1] floor of u and a (OpenSim)
};

// OpenSim's defaults per muscle: Thelen2003Muscle 0.015 / 0.050 / 0.01; Millard2012EquilibriumMuscle
// 0.010 / 0.040 / 0.01 (constructProperties of each).
constexpr FirstOrderActivationParameters thelen2003ActivationDefaults() { return {0.015, 0.050, 0.01}; }
constexpr FirstOrderActivationParameters millard2012ActivationDefaults() { return {0.010, 0.040, 0.01}; }

// Throws std::invalid_argument naming the property when a time constant is not > 0 or the floor not in [0, 1).
void validateActivation(const FirstOrderActivationParameters& parameters);

// da/dt [1/s] for excitation u and activation a.
double activationRate(const FirstOrderActivationParameters& parameters, double excitation, double activation);

}  // namespace kneesim::muscles
