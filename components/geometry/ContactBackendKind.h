#pragma once
// Which evaluator computes a contact's ray queries: the CPU, a CUDA GPU, or the GPU when one is usable
// (ContactBackend.h has the factory and the interface). Its own header so that layers without the geometry
// library (the model's build options, the command line) can name the choice.
#include <cstdint>

namespace kneesim::geometry {

enum class ContactBackend : std::uint8_t { Cpu, Gpu, Auto };

}  // namespace kneesim::geometry
