#pragma once
// The elastic foundation's material: a cartilage layer's Young's modulus and Poisson's ratio, and the
// confined-compression modulus K that the pressure laws take (PressureLaw.h: the laws, their cap, the two
// formulations of a contact pair and the energy, written once for the CPU and the GPU).
//
// K = (1 - ν) E / ((1 + ν)(1 - 2ν)) [Pa]: a layer bonded to rigid bone and compressed normally cannot expand
// sideways (Blankevoort et al. 1991; An et al. 1990).
#include "geometry/PressureLaw.h"

namespace kneesim::geometry {

struct ElasticMaterial {
  double youngsModulus = 5.0e6;  // E [Pa], > 0; 5 MPa for knee cartilage (thesis ch. 6; Blankevoort 1991)
  double poissonsRatio = 0.45;   // ν [1], in (-1, 0.5); 0.45 (thesis ch. 6)
};

// K = (1 - ν) E / ((1 + ν)(1 - 2ν)) [Pa]. Throws std::invalid_argument naming the property when E <= 0 or ν is
// outside (-1, 0.5).
double confinedModulus(const ElasticMaterial& material);

}  // namespace kneesim::geometry
